/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/allocation: the two linear systems of the horizon allocation (horizon.c) and
 * their factorisations, CHOLMOD's sparse ones (horizon_sparse.c) and LAPACK's dense ones
 * (horizon_dense.c).
 *
 * 1. The ADMM system K = P + sigma I + rho A'A in the n = N m (scaled) deflections, positive
 *    definite and block tridiagonal: per step the dense m x m block `blk` (the same at every
 *    step) plus off_i deg_k on the diagonal (deg_k the rate rows touching step k: 1 at the ends,
 *    2 between), and -off_i between u_k-1,i and u_k,i. Factorised once (again only when rho
 *    changes), one solve per ADMM iteration.
 *
 * 2. The polishing KKT system, an augmented quasi-definite one: per step k (b = 2 m + 3
 *    unknowns) the 3 moment residuals l_k, the m deflections u_k and the m multipliers y_k of
 *    the rate rows between steps k - 1 and k, index k b + a, k b + 3 + i and k b + 3 + m + i:
 *
 *      [ -I  C   0  ] [l]   C = blockdiag(c, .., c), c = sqrt(gamma') W_v B (3 x m),
 *      [ C'  H   D' ] [u]   D the steps' differences (u_k,i - u_k-1,i),
 *      [ 0   D  -Y  ] [y]   H, Y diagonal (hd, hy; the rows y_0 are placeholders, Y = 1).
 *
 *    fix[j] bit HQ_HZ_FIXED: deflection j is on a stop, an unknown no more: its column of C and
 *    D is zero (horizon.c moves it to the right-hand side) and H_jj = 1; bit HQ_HZ_COUPLED (j
 *    >= m): rate row j has its D entries (an active rate bound, Y = a small regularisation, or
 *    the smoothness, Y = 1 / smooth); without it the row is y_j = 0. Kept apart from the normal
 *    equations so that nothing is squared (gamma |B|^2 / w_u^2 reaches 1e10). In this order
 *    (l, u, y per step) an LDL' without pivoting is stable: the matrix is quasi-definite. */
#ifndef HQKIT_ALLOCATION_HORIZON_INTERNAL_H
#define HQKIT_ALLOCATION_HORIZON_INTERNAL_H

#include "hqkit/allocation.h"

enum { HQ_HZ_FIXED = 1, HQ_HZ_COUPLED = 2 };

/* A route: its operations, first member of each route's workspace. */
typedef struct hq_horizon_kkt hq_horizon_kkt;
typedef struct {
  /* Factorise K (1. above) from blk (m x m, row-major) and off (m): HQ_OK or HQ_ENUMERIC. */
  hq_status (*kfactor)(hq_horizon_kkt *k, const double *blk, const double *off, hq_diag *d);
  /* Solve K x = b in place (x: N m). */
  hq_status (*ksolve)(hq_horizon_kkt *k, double *x, hq_diag *d);
  /* Factorise the KKT system (2. above) of (hd, hy, c, fix) (N m, N m, row-major 3 x m, N m):
   * HQ_OK, or HQ_ENUMERIC when a pivot vanishes or is not finite. */
  hq_status (*factor)(hq_horizon_kkt *k, const double *hd, const double *hy, const double *c, const unsigned char *fix,
                      hq_diag *d);
  /* Solve with the last KKT factorisation: x (N (2 m + 3)) is the right-hand side on entry,
   * the solution on return. */
  hq_status (*solve)(hq_horizon_kkt *k, double *x, hq_diag *d);
  void (*free)(hq_horizon_kkt *k);
} hq_horizon_kkt_ops;
struct hq_horizon_kkt {
  const hq_horizon_kkt_ops *ops;
};

/* The routes' workspaces (the sparse route's patterns analysed, one factorisation and solve of
 * each system done so that the later ones reuse their storage); NULL with d set. */
hq_horizon_kkt *hq_horizon_sparse_alloc(int N, int m, hq_diag *d);
hq_horizon_kkt *hq_horizon_dense_alloc(int N, int m, hq_diag *d);

#endif
