/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/allocation: the least-squares problem over the free surfaces, shared by the
 * active set (wls.c) and the redistributed pseudo-inverse (rpi.c). */
#ifndef HQKIT_ALLOCATION_INTERNAL_H
#define HQKIT_ALLOCATION_INTERNAL_H

#include "hqkit/allocation.h"

/* The free problem min ||q||^2 + ||C q - r||^2 over q (nf entries), C (3 x nf) given by its
 * transpose Ct (nf x 3, row-major: Ct[j * 3 + a] = C[a][j]), which is overwritten. With exact
 * set, and C of rank 3, the limit of the problem as C grows: the minimum-norm solution of
 * C q = r (the pseudo-inverse). Returns 1 when the exact solution was taken, 0 for the
 * regularised one (always when exact is 0, or C has rank below 3). rho (may be NULL) receives
 * the scaled moment residual C q - r of the regularised solution, computed so that it keeps its
 * digits at a large C (zero for the exact one). */
int hq_alloc_free_solve(int nf, double *Ct, const double r[HQ_ALLOC_NAXES], double *q, double *rho, int exact);

/* B u - v */
void hq_alloc_residual(const hq_alloc_problem *p, const double *u, double res[HQ_ALLOC_NAXES]);

/* The problem's gamma, ud, wv, wu entries with their defaults. */
static inline double hq_alloc_gamma(const hq_alloc_problem *p) { return p->gamma > 0 ? p->gamma : HQ_ALLOC_GAMMA_DEFAULT; }
static inline double hq_alloc_ud(const hq_alloc_problem *p, int i) { return p->ud ? p->ud[i] : 0.0; }
static inline double hq_alloc_wv(const hq_alloc_problem *p, int a) { return p->wv ? p->wv[a] : 1.0; }
static inline double hq_alloc_wu(const hq_alloc_problem *p, int i) { return p->wu ? p->wu[i] : 1.0; }

/* The free problem of surfaces free[0..nf-1] with the others at u: their optimum (written into
 * uopt at those surfaces) for weight s = sqrt(gamma), and rho = s W_v (B u_opt - v) (may be
 * NULL). Returns what hq_alloc_free_solve returns. */
int hq_alloc_free_optimum(const hq_alloc_problem *p, double s, const int *free, int nf, const double *u, double *uopt,
                          double *rho, int exact);

#endif
