/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/allocation: the Newton matrix of the horizon allocation (horizon.c) and its two
 * factorisations, CHOLMOD's sparse one (horizon_sparse.c) and LAPACK's dense one
 * (horizon_dense.c). The matrix is symmetric block tridiagonal for N steps of m surfaces:
 * diagonal blocks D_k (m x m, row-major, both triangles filled: D[(k m + r) m + c]) and diagonal
 * blocks beside them, the entry (k m + i, (k - 1) m + i) = e[(k - 1) m + i], k = 1..N-1. */
#ifndef HQKIT_ALLOCATION_HORIZON_INTERNAL_H
#define HQKIT_ALLOCATION_HORIZON_INTERNAL_H

#include "hqkit/allocation.h"

/* A factorisation: its operations, first member of each route's workspace. */
typedef struct hq_horizon_kkt hq_horizon_kkt;
typedef struct {
  /* Factorise the matrix (D, e): HQ_OK, or HQ_ENUMERIC when it is not positive definite to
   * working precision. */
  hq_status (*factor)(hq_horizon_kkt *k, const double *D, const double *e, hq_diag *d);
  /* Solve with the last factorisation: x (N m) is the right-hand side on entry, the solution
   * on return. */
  hq_status (*solve)(hq_horizon_kkt *k, double *x, hq_diag *d);
  void (*free)(hq_horizon_kkt *k);
} hq_horizon_kkt_ops;
struct hq_horizon_kkt {
  const hq_horizon_kkt_ops *ops;
};

/* The routes' workspaces (the pattern analysed, one factorisation and solve done so that the
 * later ones reuse their storage); NULL with d set. */
hq_horizon_kkt *hq_horizon_sparse_alloc(int N, int m, hq_diag *d);
hq_horizon_kkt *hq_horizon_dense_alloc(int N, int m, hq_diag *d);

#endif
