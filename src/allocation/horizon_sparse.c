/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The horizon allocation's KKT system (horizon_internal.h) factorised by CHOLMOD (SuiteSparse,
 * T. A. Davis; "Direct methods for sparse linear systems", SIAM 2006, ch. 4 and 6): the upper
 * triangle in compressed columns, its pattern analysed once, a simplicial LDL' refactorised in
 * place at each interior-point iteration, cholmod_solve2 into dense workspaces kept from the
 * first solve.
 *
 * Natural ordering, no postordering: the system is banded (bandwidth about 3 m in the order of
 * horizon_internal.h), its factor fills only the band, and that order is the one in which a
 * quasi-definite LDL' without pivoting is safe (each step's deflections first); a fill-reducing
 * order might put a multiplier first, whose pivot -1 is small against the rest, and would make
 * cholmod_factorize permute a copy at every call. Simplicial and not supernodal because the
 * supernodal factorisation is LL' only, and the matrix is indefinite. With natural ordering and
 * the upper triangle (stype > 0), cholmod_factorize reads the matrix as it is and cholmod_solve2
 * reuses its workspaces: nothing is allocated after hq_horizon_sparse_alloc (tests/allocation
 * counts SuiteSparse's allocations to check it). */
#include <cholmod.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "horizon_internal.h"

typedef struct {
  hq_horizon_kkt base;
  int N, m, n;
  cholmod_common c;
  cholmod_sparse *A; /* upper triangle, column by column in the order of horizon_internal.h */
  cholmod_factor *L;
  cholmod_dense *b, *x, *y, *e;
} sparse_kkt;

static hq_status sparse_factor(hq_horizon_kkt *kk, const double *hd, const double *hy, const double *cm, hq_diag *d)
{
  sparse_kkt *k = (sparse_kkt *)kk;
  const int N = k->N, m = k->m;
  double *ax = k->A->x;
  size_t q = 0;
  for (int s = 0; s < N; s++) {
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) ax[q++] = -1;
    for (int i = 0; i < m; i++) {
      for (int a = 0; a < HQ_ALLOC_NAXES; a++) ax[q++] = cm[a * m + i];
      ax[q++] = hd[(size_t)s * m + i];
    }
    for (int i = 0; i < m; i++) {
      if (s > 0) ax[q++] = -1, ax[q++] = 1; /* u_k-1,i and u_k,i */
      ax[q++] = s > 0 ? -hy[(size_t)s * m + i] : -1;
    }
  }
  if (!cholmod_factorize(k->A, k->L, &k->c) || k->c.status != CHOLMOD_OK || k->L->minor < k->L->n)
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "horizon allocation: CHOLMOD LDL' failed (status %d, pivot %d of %d)", k->c.status,
                       (int)k->L->minor, k->n);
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
  const int b = 2 * m + HQ_ALLOC_NAXES;
  k->N = N, k->m = m, k->n = N * b;
  cholmod_start(&k->c);
  k->c.print = 0; /* failures are reported through hq_diag */
  k->c.nmethods = 1;
  k->c.method[0].ordering = CHOLMOD_NATURAL;
  k->c.postorder = 0;
  k->c.supernodal = CHOLMOD_SIMPLICIAL;
  k->c.final_ll = 0;
  k->c.final_asis = 1;
  const size_t n = (size_t)k->n;
  const size_t nnz = (size_t)N * m * 2 + (size_t)(N - 1) * m * 2 + (size_t)N * HQ_ALLOC_NAXES * (size_t)(m + 1);
  k->A = cholmod_allocate_sparse(n, n, nnz, 1, 1, 1, CHOLMOD_REAL, &k->c);
  k->b = cholmod_zeros(n, 1, CHOLMOD_REAL, &k->c);
  if (!k->A || !k->b) goto fail;
  int *ap = k->A->p, *ai = k->A->i;
  size_t q = 0;
  for (int s = 0; s < N; s++) {
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
      ap[s * b + a] = (int)q;
      ai[q++] = s * b + a;
    }
    for (int i = 0; i < m; i++) {
      ap[s * b + HQ_ALLOC_NAXES + i] = (int)q;
      for (int a = 0; a < HQ_ALLOC_NAXES; a++) ai[q++] = s * b + a;
      ai[q++] = s * b + HQ_ALLOC_NAXES + i;
    }
    for (int i = 0; i < m; i++) {
      ap[s * b + HQ_ALLOC_NAXES + m + i] = (int)q;
      if (s > 0) ai[q++] = (s - 1) * b + HQ_ALLOC_NAXES + i, ai[q++] = s * b + HQ_ALLOC_NAXES + i;
      ai[q++] = s * b + HQ_ALLOC_NAXES + m + i;
    }
  }
  ap[n] = (int)q;
  k->L = cholmod_analyze(k->A, &k->c);
  if (!k->L) goto fail;
  /* a first factorisation and solve (of a quasi-definite stand-in with the whole pattern), so
   * that the factor's values and the solve's workspaces exist before the first iteration */
  double *hd = malloc((size_t)N * m * sizeof *hd), *he = malloc((size_t)N * m * sizeof *he), *r = malloc(n * sizeof *r);
  double cm[HQ_ALLOC_NAXES * HQ_ALLOC_MAX];
  hq_status st = HQ_ENOMEM;
  if (hd && he && r) {
    for (int j = 0; j < N * m; j++) hd[j] = 2, he[j] = 1;
    for (int j = 0; j < HQ_ALLOC_NAXES * m; j++) cm[j] = 0.5;
    for (size_t j = 0; j < n; j++) r[j] = 1;
    st = sparse_factor(&k->base, hd, he, cm, d);
    if (!st) st = sparse_solve(&k->base, r, d);
  }
  free(hd), free(he), free(r);
  if (st == HQ_ENOMEM) goto fail;
  if (st) { sparse_free(&k->base); return NULL; }
  return &k->base;
fail:
  hq_diag_set(d, k->c.status == CHOLMOD_OUT_OF_MEMORY || k->c.status == CHOLMOD_OK ? HQ_ENOMEM : HQ_ENUMERIC, NULL, 0, 0,
              "horizon allocation: CHOLMOD could not set up the %d x %d system (status %d)", k->n, k->n, k->c.status);
  sparse_free(&k->base);
  return NULL;
}
