/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/allocation: the least-squares problem over the free surfaces, shared by the
 * active set (wls.c) and the redistributed pseudo-inverse (rpi.c). */
#ifndef HQKIT_ALLOCATION_INTERNAL_H
#define HQKIT_ALLOCATION_INTERNAL_H

#include "hqkit/allocation.h"

/* What the free solve leaves for the residual: R (k x 3, k 0..3, -1 for the exact solution),
 * y and r. */
typedef struct {
  int k;
  double R[HQ_ALLOC_NAXES][HQ_ALLOC_NAXES], y[HQ_ALLOC_NAXES], r[HQ_ALLOC_NAXES];
} hq_alloc_free_factors;

/* The free problem min ||q||^2 + ||C q - r||^2 over q (nf entries), C (3 x nf) given by its
 * transpose Ct (nf x 3, row-major: Ct[j * 3 + a] = C[a][j]), which is overwritten. With exact
 * set, and C of rank 3, the limit of the problem as C grows: the minimum-norm solution of
 * C q = r (the pseudo-inverse). Returns 1 when the exact solution was taken, 0 for the
 * regularised one (always when exact is 0, or C has rank below 3). ff (may be NULL) keeps
 * what hq_alloc_free_residual needs. */
int hq_alloc_free_solve(int nf, double *Ct, const double r[HQ_ALLOC_NAXES], double *q, hq_alloc_free_factors *ff, int exact);

/* The scaled moment residual rho = C q - r of the last free solve, computed so that it keeps
 * its digits at a large C (zero for the exact solution). Only needed at a feasible optimum of
 * the free problem, so apart from the solve. */
void hq_alloc_free_residual(const hq_alloc_free_factors *ff, double rho[HQ_ALLOC_NAXES]);

/* B u - v */
void hq_alloc_residual(const hq_alloc_problem *p, const double *u, double res[HQ_ALLOC_NAXES]);

/* The problem's gamma, ud, wv, wu entries with their defaults. */
static inline double hq_alloc_gamma(const hq_alloc_problem *p) { return p->gamma > 0 ? p->gamma : HQ_ALLOC_GAMMA_DEFAULT; }
static inline double hq_alloc_ud(const hq_alloc_problem *p, int i) { return p->ud ? p->ud[i] : 0.0; }
static inline double hq_alloc_wv(const hq_alloc_problem *p, int a) { return p->wv ? p->wv[a] : 1.0; }
static inline double hq_alloc_wu(const hq_alloc_problem *p, int i) { return p->wu ? p->wu[i] : 1.0; }

/* A problem prepared once per call: the scaled columns c_i = s W_v B_i / wu_i (s = sqrt(gamma)),
 * s W_v, and the weights and preferred deflections with their defaults. */
typedef struct {
  double col[HQ_ALLOC_MAX][HQ_ALLOC_NAXES];
  double swv[HQ_ALLOC_NAXES];
  double wu[HQ_ALLOC_MAX], ud[HQ_ALLOC_MAX];
} hq_alloc_prepared;

void hq_alloc_prepare(const hq_alloc_problem *p, hq_alloc_prepared *q);

/* The free problem of surfaces free[0..nf-1] with the others at u: their optimum (written into
 * uopt at those surfaces), with ff (may be NULL) for hq_alloc_free_residual, which gives
 * rho = s W_v (B u_opt - v). Returns what hq_alloc_free_solve returns. */
int hq_alloc_free_optimum(const hq_alloc_problem *p, const hq_alloc_prepared *pp, const int *free, int nf, const double *u,
                          double *uopt, hq_alloc_free_factors *ff, int exact);

#endif
