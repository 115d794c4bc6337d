/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The horizon allocation's Newton matrix factorised by CHOLMOD (SuiteSparse): the upper
 * triangle of the block-tridiagonal matrix in compressed columns, its pattern analysed once
 * (natural ordering, no postordering: the matrix is banded with bandwidth 2 m - 1 and its
 * factor fills only the band; a fill-reducing ordering would gain nothing and would make
 * cholmod_factorize permute a copy of the matrix at every call), a simplicial LDL'
 * factorisation refactorised in place, and cholmod_solve2 into dense workspaces kept from the
 * first solve. With natural ordering and the upper triangle (stype > 0) cholmod_factorize uses
 * the matrix as it is: nothing is allocated after hq_horizon_sparse_alloc. */
#include <cholmod.h>
#include <stdlib.h>
#include <string.h>

#include "horizon_internal.h"

typedef struct {
  hq_horizon_kkt base;
  int N, m, n;
  cholmod_common c;
  cholmod_sparse *A;   /* upper triangle; column j = k m + c: row (k-1) m + c (k >= 1), rows k m .. k m + c */
  cholmod_factor *L;
  cholmod_dense *b, *x, *y, *e;
} sparse_kkt;

static hq_status sparse_factor(hq_horizon_kkt *kk, const double *D, const double *e, hq_diag *d)
{
  sparse_kkt *k = (sparse_kkt *)kk;
  const int N = k->N, m = k->m;
  double *ax = k->A->x;
  size_t q = 0;
  for (int s = 0; s < N; s++)
    for (int c = 0; c < m; c++) {
      if (s > 0) ax[q++] = e[(size_t)(s - 1) * m + c];
      const double *Ds = D + (size_t)s * m * m;
      for (int r = 0; r <= c; r++) ax[q++] = Ds[r * m + c];
    }
  if (!cholmod_factorize(k->A, k->L, &k->c) || k->c.status != CHOLMOD_OK || k->L->minor < k->L->n)
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0,
                       "horizon allocation: CHOLMOD factorisation failed (status %d, column %d of %d not positive definite)",
                       k->c.status, (int)k->L->minor, k->n);
  return HQ_OK;
}

static hq_status sparse_solve(hq_horizon_kkt *kk, double *x, hq_diag *d)
{
  sparse_kkt *k = (sparse_kkt *)kk;
  memcpy(k->b->x, x, (size_t)k->n * sizeof *x);
  if (!cholmod_solve2(CHOLMOD_A, k->L, k->b, NULL, &k->x, NULL, &k->y, &k->e, &k->c))
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "horizon allocation: CHOLMOD solve failed (status %d)", k->c.status);
  memcpy(x, k->x->x, (size_t)k->n * sizeof *x);
  return HQ_OK;
}

static void sparse_free(hq_horizon_kkt *kk)
{
  sparse_kkt *k = (sparse_kkt *)kk;
  if (!k) return;
  cholmod_free_dense(&k->b, &k->c);
  cholmod_free_dense(&k->x, &k->c);
  cholmod_free_dense(&k->y, &k->c);
  cholmod_free_dense(&k->e, &k->c);
  cholmod_free_factor(&k->L, &k->c);
  cholmod_free_sparse(&k->A, &k->c);
  cholmod_finish(&k->c);
  free(k);
}

static const hq_horizon_kkt_ops sparse_ops = {sparse_factor, sparse_solve, sparse_free};

hq_horizon_kkt *hq_horizon_sparse_alloc(int N, int m, hq_diag *d)
{
  sparse_kkt *k = calloc(1, sizeof *k);
  if (!k) { hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "horizon allocation: out of memory"); return NULL; }
  k->base.ops = &sparse_ops;
  k->N = N, k->m = m, k->n = N * m;
  cholmod_start(&k->c);
  k->c.print = 0;                          /* failures are reported through hq_diag */
  k->c.nmethods = 1;
  k->c.method[0].ordering = CHOLMOD_NATURAL;
  k->c.postorder = 0;
  k->c.supernodal = CHOLMOD_SIMPLICIAL;
  k->c.final_asis = 1;
  const size_t n = (size_t)k->n, nnz = (size_t)N * (size_t)m * (size_t)(m + 1) / 2 + (size_t)(N - 1) * (size_t)m;
  k->A = cholmod_allocate_sparse(n, n, nnz, 1, 1, 1, CHOLMOD_REAL, &k->c);
  k->b = cholmod_zeros(n, 1, CHOLMOD_REAL, &k->c);
  if (!k->A || !k->b) goto fail;
  int *ap = k->A->p, *ai = k->A->i;
  size_t q = 0;
  for (int s = 0; s < N; s++)
    for (int c = 0; c < m; c++) {
      ap[s * m + c] = (int)q;
      if (s > 0) ai[q++] = (s - 1) * m + c;
      for (int r = 0; r <= c; r++) ai[q++] = s * m + r;
    }
  ap[n] = (int)q;
  k->L = cholmod_analyze(k->A, &k->c);
  if (!k->L) goto fail;
  /* a first factorisation (of the identity's pattern-complete stand-in) and solve, so that the
   * factor's values and the solve's workspaces exist before the first iteration */
  double *D = calloc((size_t)N * m * m, sizeof *D), *e = calloc(n, sizeof *e), *r = calloc(n, sizeof *r);
  hq_status st = HQ_ENOMEM;
  if (D && e && r) {
    for (size_t j = 0; j < n; j++) D[j * m + j % (size_t)m] = 4, r[j] = 1;
    for (size_t j = 0; j + m < n; j++) e[j] = -1;
    st = sparse_factor(&k->base, D, e, d);
    if (!st) st = sparse_solve(&k->base, r, d);
  }
  free(D), free(e), free(r);
  if (st == HQ_ENOMEM) goto fail;
  if (st) { sparse_free(&k->base); return NULL; }
  return &k->base;
fail:
  hq_diag_set(d, k->c.status == CHOLMOD_OUT_OF_MEMORY || k->c.status == CHOLMOD_OK ? HQ_ENOMEM : HQ_ENUMERIC, NULL, 0, 0,
              "horizon allocation: CHOLMOD could not set up the %d x %d system (status %d)", k->n, k->n, k->c.status);
  sparse_free(&k->base);
  return NULL;
}
