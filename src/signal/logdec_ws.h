/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The logarithmic-decrement workspace, shared by the peak analysis (logdec.c) and the
 * damped-sinusoid fit (dsfit.c). Internal to the signal module. */
#ifndef HQKIT_SIGNAL_LOGDEC_WS_H
#define HQKIT_SIGNAL_LOGDEC_WS_H

#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include "hqkit/signal.h"

/* Per-extremum working data: the local polynomial x - slope u = sum c_k u^k, u = t - tc. */
typedef struct {
  int idx, sign;
  double tc, c[5], slope;
  double tx;               /* vertex of the parabola */
} hq_logdec_ext_;

struct hq_logdec_workspace {
  size_t nmax, ecap;
  double *buf;              /* nmax: scratch for medians */
  hq_logdec_ext_ *ext;      /* ecap candidate extrema */
  hq_logdec_peak *peaks;    /* ecap */
  double *dd;               /* ecap: mean-free second differences of the extrema */
  double *tk, *ek;          /* ecap: times and values of the extrema being analysed */
  /* damped-sinusoid fit */
  gsl_multifit_nlinear_workspace *fit;
  gsl_vector *p0;
  gsl_matrix *covar;
  const double *ft, *fx;    /* data of the current fit */
  size_t fm;                /* samples in the current fit (rows beyond are zero) */
  double ft0;
};

#define HQ_DSFIT_NPAR 6

/* Fit x(t) on samples [i0, i0+m) starting from the peak analysis in res; fills res->fit_*. */
void hq_logdec_fit_(hq_logdec_workspace *w, const double *t, const double *x, size_t i0, size_t m,
                    int maxiter, hq_logdec_result *res);

#endif
