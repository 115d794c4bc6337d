/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The horizon allocation's two systems (horizon_internal.h) factorised by CHOLMOD (SuiteSparse,
 * T. A. Davis; "Direct methods for sparse linear systems", SIAM 2006, ch. 4 and 6): each upper
 * triangle in compressed columns, its pattern analysed once here, refactorised in place,
 * cholmod_solve2 into dense workspaces kept from the first solve.
 *
 * Natural ordering, no postordering: both matrices are banded (the ADMM matrix K's bandwidth is
 * m, the KKT system's about 3 m in the order of horizon_internal.h), their factors fill only
 * the band, O(N m^2) work; and that order is the one in which the quasi-definite KKT system's
 * LDL' without pivoting is safe (a fill-reducing order might put a multiplier first). K is
 * positive definite: LL'. The KKT system is indefinite: simplicial LDL' (the supernodal
 * factorisation is LL' only). The pattern holds every entry the polishing may use; entries of a
 * deflection on a stop or an inactive rate row are stored as zeros. With natural ordering and the
 * upper triangle, cholmod_factorize reads the matrices as they are and cholmod_solve2 reuses its
 * workspaces: nothing is allocated after hq_horizon_sparse_alloc. */
#include <cholmod.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "horizon_internal.h"

typedef struct {
  hq_horizon_kkt base;
  int N, m, n, nk;
  cholmod_common c;
  cholmod_sparse *A, *K; /* upper triangles: the KKT system (horizon_internal.h's order), K */
  cholmod_factor *L, *LK;
  cholmod_dense *b, *x, *y, *e, *kb, *kx, *ky, *ke;
} sparse_kkt;

static hq_status sparse_kfactor(hq_horizon_kkt *kp, const double *blk, const double *off, hq_diag *d)
{
  sparse_kkt *k = (sparse_kkt *)kp;
  const int N = k->N, m = k->m;
  double *kx = k->K->x;
  size_t q = 0;
  for (int s = 0; s < N; s++) {
    const int deg = (s > 0) + (s + 1 < N);
    for (int i = 0; i < m; i++) {
      if (s > 0) kx[q++] = -off[i];
      for (int r = 0; r < i; r++) kx[q++] = blk[r * m + i];
      kx[q++] = blk[i * m + i] + deg * off[i];
    }
  }
  k->c.final_ll = 1;
  if (!cholmod_factorize(k->K, k->LK, &k->c) || k->c.status != CHOLMOD_OK || k->LK->minor < k->LK->n)
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "horizon allocation: CHOLMOD LL' failed (status %d, pivot %d of %d)", k->c.status,
                       (int)k->LK->minor, k->nk);
  return HQ_OK;
}

static hq_status sparse_ksolve(hq_horizon_kkt *kp, double *x, hq_diag *d)
{
  sparse_kkt *k = (sparse_kkt *)kp;
  memcpy(k->kb->x, x, (size_t)k->nk * sizeof *x);
  if (!cholmod_solve2(CHOLMOD_A, k->LK, k->kb, NULL, &k->kx, NULL, &k->ky, &k->ke, &k->c))
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "horizon allocation: CHOLMOD solve failed (status %d)", k->c.status);
  memcpy(x, k->kx->x, (size_t)k->nk * sizeof *x);
  return HQ_OK;
}

static hq_status sparse_factor(hq_horizon_kkt *kp, const double *hd, const double *hy, const double *cm, const unsigned char *fix,
                               hq_diag *d)
{
  sparse_kkt *k = (sparse_kkt *)kp;
  const int N = k->N, m = k->m;
  double *ax = k->A->x;
  size_t q = 0;
  for (int s = 0; s < N; s++) {
    const size_t j0 = (size_t)s * m;
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) ax[q++] = -1;
    for (int i = 0; i < m; i++) {
      const int fixed = fix[j0 + i] & HQ_HZ_FIXED;
      for (int a = 0; a < HQ_ALLOC_NAXES; a++) ax[q++] = fixed ? 0 : cm[a * m + i];
      ax[q++] = hd[j0 + i];
    }
    for (int i = 0; i < m; i++) {
      if (s > 0) {
        const int cpl = fix[j0 + i] & HQ_HZ_COUPLED;
        ax[q++] = cpl && !(fix[j0 - m + i] & HQ_HZ_FIXED) ? -1 : 0; /* u_k-1,i */
        ax[q++] = cpl && !(fix[j0 + i] & HQ_HZ_FIXED) ? 1 : 0;      /* u_k,i */
      }
      ax[q++] = s > 0 ? -hy[j0 + i] : -1;
    }
  }
  k->c.final_ll = 0;
  if (!cholmod_factorize(k->A, k->L, &k->c) || k->c.status != CHOLMOD_OK || k->L->minor < k->L->n)
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "horizon allocation: CHOLMOD LDL' failed (status %d, pivot %d of %d)", k->c.status,
                       (int)k->L->minor, k->n);
  return HQ_OK;
}

static hq_status sparse_solve(hq_horizon_kkt *kp, double *x, hq_diag *d)
{
  sparse_kkt *k = (sparse_kkt *)kp;
  memcpy(k->b->x, x, (size_t)k->n * sizeof *x);
  if (!cholmod_solve2(CHOLMOD_A, k->L, k->b, NULL, &k->x, NULL, &k->y, &k->e, &k->c))
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "horizon allocation: CHOLMOD solve failed (status %d)", k->c.status);
  memcpy(x, k->x->x, (size_t)k->n * sizeof *x);
  return HQ_OK;
}

static void sparse_free(hq_horizon_kkt *kp)
{
  sparse_kkt *k = (sparse_kkt *)kp;
  if (!k) return;
  cholmod_dense **dn[] = {&k->b, &k->x, &k->y, &k->e, &k->kb, &k->kx, &k->ky, &k->ke};
  for (size_t i = 0; i < sizeof dn / sizeof *dn; i++) cholmod_free_dense(dn[i], &k->c);
  cholmod_free_factor(&k->L, &k->c);
  cholmod_free_factor(&k->LK, &k->c);
  cholmod_free_sparse(&k->A, &k->c);
  cholmod_free_sparse(&k->K, &k->c);
  cholmod_finish(&k->c);
  free(k);
}

static const hq_horizon_kkt_ops sparse_ops = {sparse_kfactor, sparse_ksolve, sparse_factor, sparse_solve, sparse_free};

hq_horizon_kkt *hq_horizon_sparse_alloc(int N, int m, hq_diag *d)
{
  sparse_kkt *k = calloc(1, sizeof *k);
  if (!k) { hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "horizon allocation: out of memory"); return NULL; }
  k->base.ops = &sparse_ops;
  const int b = 2 * m + HQ_ALLOC_NAXES;
  k->N = N, k->m = m, k->n = N * b, k->nk = N * m;
  cholmod_start(&k->c);
  k->c.print = 0; /* failures are reported through hq_diag */
  k->c.nmethods = 1;
  k->c.method[0].ordering = CHOLMOD_NATURAL;
  k->c.postorder = 0;
  k->c.supernodal = CHOLMOD_SIMPLICIAL;
  k->c.final_ll = 0;
  k->c.final_asis = 0;
  k->c.final_super = 0;
  const size_t n = (size_t)k->n, nk = (size_t)k->nk;
  const size_t nnz = (size_t)N * m * 2 + (size_t)(N - 1) * m * 2 + (size_t)N * HQ_ALLOC_NAXES * (size_t)(m + 1);
  const size_t nnzk = (size_t)N * m * (m + 1) / 2 + (size_t)(N - 1) * m;
  k->A = cholmod_allocate_sparse(n, n, nnz, 1, 1, 1, CHOLMOD_REAL, &k->c);
  k->K = cholmod_allocate_sparse(nk, nk, nnzk, 1, 1, 1, CHOLMOD_REAL, &k->c);
  k->b = cholmod_zeros(n, 1, CHOLMOD_REAL, &k->c);
  k->kb = cholmod_zeros(nk, 1, CHOLMOD_REAL, &k->c);
  if (!k->A || !k->K || !k->b || !k->kb) goto fail;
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
  int *kp = k->K->p, *ki = k->K->i;
  q = 0;
  for (int s = 0; s < N; s++)
    for (int i = 0; i < m; i++) {
      kp[s * m + i] = (int)q;
      if (s > 0) ki[q++] = (s - 1) * m + i;
      for (int r = 0; r <= i; r++) ki[q++] = s * m + r;
    }
  kp[nk] = (int)q;
  k->L = cholmod_analyze(k->A, &k->c);
  k->LK = cholmod_analyze(k->K, &k->c);
  if (!k->L || !k->LK) goto fail;
  /* a first factorisation and solve of each (stand-ins with the whole pattern), so that the
   * factors' values and the solves' workspaces exist before the first iteration */
  double *hd = malloc(nk * sizeof *hd), *he = malloc(nk * sizeof *he), *r = malloc(n * sizeof *r);
  unsigned char *fix = malloc(nk);
  double cm[HQ_ALLOC_NAXES * HQ_ALLOC_MAX], blk[HQ_ALLOC_MAX * HQ_ALLOC_MAX], off[HQ_ALLOC_MAX];
  hq_status st = HQ_ENOMEM;
  if (hd && he && r && fix) {
    for (size_t j = 0; j < nk; j++) hd[j] = 2, he[j] = 1, fix[j] = HQ_HZ_COUPLED;
    for (int j = 0; j < HQ_ALLOC_NAXES * m; j++) cm[j] = 0.5;
    for (int i = 0; i < m; i++) {
      off[i] = 0.5;
      for (int j = 0; j < m; j++) blk[i * m + j] = i == j ? 2 : 0;
    }
    for (size_t j = 0; j < n; j++) r[j] = 1;
    st = sparse_factor(&k->base, hd, he, cm, fix, d);
    if (!st) st = sparse_solve(&k->base, r, d);
    if (!st) st = sparse_kfactor(&k->base, blk, off, d);
    if (!st) st = sparse_ksolve(&k->base, r, d);
  }
  free(hd), free(he), free(r), free(fix);
  if (st == HQ_ENOMEM) goto fail;
  if (st) { sparse_free(&k->base); return NULL; }
  return &k->base;
fail:
  hq_diag_set(d, k->c.status == CHOLMOD_OUT_OF_MEMORY || k->c.status == CHOLMOD_OK ? HQ_ENOMEM : HQ_ENUMERIC, NULL, 0, 0,
              "horizon allocation: CHOLMOD could not set up the %d x %d system (status %d)", k->n, k->n, k->c.status);
  sparse_free(&k->base);
  return NULL;
}
