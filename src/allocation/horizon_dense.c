/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The horizon allocation's two systems (horizon_internal.h) as dense matrices, for the tests
 * and the benchmark: the ADMM matrix by LAPACK's Cholesky (dpotrf, dpotrs per iteration), the
 * polishing KKT system by the symmetric indefinite factorisation with Bunch-Kaufman pivoting
 * (dsytrf, dsytrs). It pivots where the sparse route relies on the quasi-definite order, so the
 * two share the algorithm but not the elimination. O((N m)^3) per factorisation, (N m)^2 and
 * (N (2 m + 3))^2 doubles. */
#include <lapacke.h>
#include <stdlib.h>
#include <string.h>

#include "horizon_internal.h"

typedef struct {
  hq_horizon_kkt base;
  int N, m, n, nk; /* nk: the ADMM matrix's order, N m */
  lapack_int lwork;
  double *a, *work, *kk; /* column-major, upper triangles */
  lapack_int *ipiv;
} dense_kkt;

static hq_status dense_kfactor(hq_horizon_kkt *kp, const double *blk, const double *off, hq_diag *d)
{
  dense_kkt *k = (dense_kkt *)kp;
  const int N = k->N, m = k->m;
  const size_t n = (size_t)k->nk;
  memset(k->kk, 0, n * n * sizeof *k->kk);
  for (int s = 0; s < N; s++) {
    const size_t o = (size_t)s * m;
    const int deg = (s > 0) + (s + 1 < N);
    for (int i = 0; i < m; i++) {
      for (int r = 0; r <= i; r++) k->kk[(o + i) * n + o + r] = blk[r * m + i];
      k->kk[(o + i) * n + o + i] += deg * off[i];
      if (s > 0) k->kk[(o + i) * n + o - m + i] = -off[i];
    }
  }
  lapack_int info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', (lapack_int)n, k->kk, (lapack_int)n);
  if (info) return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "horizon allocation: dense Cholesky failed (dpotrf info %d)", (int)info);
  return HQ_OK;
}

static hq_status dense_ksolve(hq_horizon_kkt *kp, double *x, hq_diag *d)
{
  dense_kkt *k = (dense_kkt *)kp;
  lapack_int info = LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'U', k->nk, 1, k->kk, k->nk, x, k->nk);
  if (info) return hq_diag_set(d, HQ_EINTERNAL, NULL, 0, 0, "horizon allocation: dpotrs info %d", (int)info);
  return HQ_OK;
}

static hq_status dense_factor(hq_horizon_kkt *kp, const double *hd, const double *hy, const double *cm, const unsigned char *fix,
                              hq_diag *d)
{
  dense_kkt *k = (dense_kkt *)kp;
  const int N = k->N, m = k->m, b = 2 * m + HQ_ALLOC_NAXES;
  const size_t n = (size_t)k->n;
  memset(k->a, 0, n * n * sizeof *k->a);
  for (int s = 0; s < N; s++) {
    const size_t l0 = (size_t)s * b, u0 = l0 + HQ_ALLOC_NAXES, y0 = u0 + m, j0 = (size_t)s * m;
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) k->a[(l0 + a) * n + l0 + a] = -1;
    for (int i = 0; i < m; i++) {
      if (!(fix[j0 + i] & HQ_HZ_FIXED))
        for (int a = 0; a < HQ_ALLOC_NAXES; a++) k->a[(u0 + i) * n + l0 + a] = cm[a * m + i];
      k->a[(u0 + i) * n + u0 + i] = hd[j0 + i];
    }
    for (int i = 0; i < m; i++) {
      const unsigned char f = s > 0 ? fix[j0 + i] : 0;
      if (f & HQ_HZ_COUPLED) {
        if (!(fix[j0 - m + i] & HQ_HZ_FIXED)) k->a[(y0 + i) * n + u0 - b + i] = -1;
        if (!(f & HQ_HZ_FIXED)) k->a[(y0 + i) * n + u0 + i] = 1;
      }
      k->a[(y0 + i) * n + y0 + i] = s > 0 ? -hy[j0 + i] : -1;
    }
  }
  lapack_int info = LAPACKE_dsytrf_work(LAPACK_COL_MAJOR, 'U', (lapack_int)n, k->a, (lapack_int)n, k->ipiv, k->work, k->lwork);
  if (info)
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "horizon allocation: dense LDL' failed (dsytrf info %d of %d)", (int)info, k->n);
  return HQ_OK;
}

static hq_status dense_solve(hq_horizon_kkt *kp, double *x, hq_diag *d)
{
  dense_kkt *k = (dense_kkt *)kp;
  lapack_int info = LAPACKE_dsytrs_work(LAPACK_COL_MAJOR, 'U', k->n, 1, k->a, k->n, k->ipiv, x, k->n);
  if (info) return hq_diag_set(d, HQ_EINTERNAL, NULL, 0, 0, "horizon allocation: dsytrs info %d", (int)info);
  return HQ_OK;
}

static void dense_free(hq_horizon_kkt *kp)
{
  dense_kkt *k = (dense_kkt *)kp;
  if (!k) return;
  free(k->a), free(k->kk), free(k->work), free(k->ipiv);
  free(k);
}

static const hq_horizon_kkt_ops dense_ops = {dense_kfactor, dense_ksolve, dense_factor, dense_solve, dense_free};

hq_horizon_kkt *hq_horizon_dense_alloc(int N, int m, hq_diag *d)
{
  const size_t n = (size_t)N * (size_t)(2 * m + HQ_ALLOC_NAXES), nk = (size_t)N * m;
  dense_kkt *k = calloc(1, sizeof *k);
  if (k) {
    k->base.ops = &dense_ops;
    k->N = N, k->m = m, k->n = (int)n, k->nk = (int)nk;
    k->a = malloc(n * n * sizeof *k->a);
    k->kk = malloc(nk * nk * sizeof *k->kk);
    k->ipiv = malloc(n * sizeof *k->ipiv);
  }
  if (k && k->a && k->kk && k->ipiv) { /* the workspace LAPACK asks for */
    double q = 0;
    if (LAPACKE_dsytrf_work(LAPACK_COL_MAJOR, 'U', (lapack_int)n, k->a, (lapack_int)n, k->ipiv, &q, -1) == 0) {
      k->lwork = (lapack_int)q > 1 ? (lapack_int)q : 1;
      k->work = malloc((size_t)k->lwork * sizeof *k->work);
    }
  }
  if (!k || !k->a || !k->kk || !k->ipiv || !k->work) {
    dense_free(k ? &k->base : NULL);
    hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "horizon allocation: out of memory for the dense %zu x %zu system", n, n);
    return NULL;
  }
  return &k->base;
}
