/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/allocation: the Newton (KKT) system of the horizon allocation (horizon.c) and
 * its two factorisations, CHOLMOD's sparse one (horizon_sparse.c) and LAPACK's dense one
 * (horizon_dense.c).
 *
 * The system is an augmented one, not the normal equations: per step k (b = 2 m + 3 unknowns)
 * the 3 moment multipliers l_k, the m deflections u_k and the m multipliers y_k of the rate
 * rows between steps k - 1 and k, index k b + a, k b + 3 + i and k b + 3 + m + i:
 *
 *   [ -I  C   0  ] [dl]   [0]
 *   [ C'  H   D' ] [du] = [r],   C = blockdiag(c, .., c), c = sqrt(gamma') W_v B (3 x m),
 *   [ 0   D  -Y  ] [dy]   [0]    D the steps' differences (u_k,i - u_k-1,i),
 *
 * H diagonal (hd[k m + i]: the deflection weight and the position bounds' barrier weights), Y
 * diagonal (hy[k m + i] = 1 / (the rate bounds' barrier weights + the smoothness), k >= 1; the
 * rows y_0 are placeholders, hy 1, no coupling). Eliminating dy gives the normal equations
 * (H + C'C + D' Y^-1 D) du = r, which are not formed: a rate bound about to be met has a weight
 * 1 / Y without limit, and D' Y^-1 D would lose every digit of the small entries beside it
 * (their Schur complement a difference of huge numbers); kept apart, a met rate bound is a row
 * D du - Y dy = 0 with Y -> 0, an equality, with no cancellation. The order (per step the
 * multipliers l, the deflections, then y) is the one in which an LDL' without pivoting is
 * stable: l's pivots are -1 against entries of c at most 1 (the objective's scaling), so the
 * deflections' pivots become H + c'c, a sum of positive terms (not H first: with the moment
 * part's weight gamma |B|^2 / w_u^2 up to 1e10, the multipliers' pivots after it would be
 * differences of numbers 1e10 apart), and y's pivots -(Y + D S^-1 D') are sums of negative
 * terms. The matrix is symmetric quasi-definite, so the factorisation exists in any order. */
#ifndef HQKIT_ALLOCATION_HORIZON_INTERNAL_H
#define HQKIT_ALLOCATION_HORIZON_INTERNAL_H

#include "hqkit/allocation.h"

/* A factorisation: its operations, first member of each route's workspace. */
typedef struct hq_horizon_kkt hq_horizon_kkt;
typedef struct {
  /* Factorise the system of (hd, hy, c) (N m, N m, row-major 3 x m): HQ_OK, or HQ_ENUMERIC
   * when a pivot vanishes or is not finite. */
  hq_status (*factor)(hq_horizon_kkt *k, const double *hd, const double *hy, const double *c, hq_diag *d);
  /* Solve with the last factorisation: x (N (2 m + 3)) is the right-hand side on entry, the
   * solution on return. */
  hq_status (*solve)(hq_horizon_kkt *k, double *x, hq_diag *d);
  void (*free)(hq_horizon_kkt *k);
} hq_horizon_kkt_ops;
struct hq_horizon_kkt {
  const hq_horizon_kkt_ops *ops;
};

/* The routes' workspaces (the sparse route's pattern analysed, one factorisation and solve done
 * so that the later ones reuse their storage); NULL with d set. */
hq_horizon_kkt *hq_horizon_sparse_alloc(int N, int m, hq_diag *d);
hq_horizon_kkt *hq_horizon_dense_alloc(int N, int m, hq_diag *d);

#endif
