/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The horizon allocation's KKT system (horizon_internal.h) as a dense matrix, factorised by
 * LAPACK's symmetric indefinite factorisation with Bunch-Kaufman pivoting (dsytrf, then dsytrs
 * for each right-hand side): the reference route of the tests and the benchmark. It pivots
 * where the sparse route relies on the quasi-definite order, so the two share the interior
 * point but not the elimination; it costs O((N (2 m + 3))^3) per iteration and (N (2 m + 3))^2
 * doubles. */
#include <lapacke.h>
#include <stdlib.h>
#include <string.h>

#include "horizon_internal.h"

typedef struct {
  hq_horizon_kkt base;
  int N, m, n;
  lapack_int lwork;
  double *a, *work; /* a: column-major, upper triangle */
  lapack_int *ipiv;
} dense_kkt;

static hq_status dense_factor(hq_horizon_kkt *kk, const double *hd, const double *hy, const double *cm, hq_diag *d)
{
  dense_kkt *k = (dense_kkt *)kk;
  const int N = k->N, m = k->m, b = 2 * m + HQ_ALLOC_NAXES;
  const size_t n = (size_t)k->n;
  memset(k->a, 0, n * n * sizeof *k->a);
  for (int s = 0; s < N; s++) {
    const size_t l0 = (size_t)s * b, u0 = l0 + HQ_ALLOC_NAXES, y0 = u0 + m;
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) k->a[(l0 + a) * n + l0 + a] = -1;
    for (int i = 0; i < m; i++) {
      for (int a = 0; a < HQ_ALLOC_NAXES; a++) k->a[(u0 + i) * n + l0 + a] = cm[a * m + i];
      k->a[(u0 + i) * n + u0 + i] = hd[(size_t)s * m + i];
    }
    for (int i = 0; i < m; i++) {
      if (s > 0) k->a[(y0 + i) * n + u0 - b + i] = -1, k->a[(y0 + i) * n + u0 + i] = 1;
      k->a[(y0 + i) * n + y0 + i] = s > 0 ? -hy[(size_t)s * m + i] : -1;
    }
  }
  lapack_int info = LAPACKE_dsytrf_work(LAPACK_COL_MAJOR, 'U', (lapack_int)n, k->a, (lapack_int)n, k->ipiv, k->work, k->lwork);
  if (info)
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "horizon allocation: dense LDL' failed (dsytrf info %d of %d)", (int)info, k->n);
  return HQ_OK;
}

static hq_status dense_solve(hq_horizon_kkt *kk, double *x, hq_diag *d)
{
  dense_kkt *k = (dense_kkt *)kk;
  lapack_int info = LAPACKE_dsytrs_work(LAPACK_COL_MAJOR, 'U', k->n, 1, k->a, k->n, k->ipiv, x, k->n);
  if (info) return hq_diag_set(d, HQ_EINTERNAL, NULL, 0, 0, "horizon allocation: dsytrs info %d", (int)info);
  return HQ_OK;
}

static void dense_free(hq_horizon_kkt *kk)
{
  dense_kkt *k = (dense_kkt *)kk;
  if (!k) return;
  free(k->a), free(k->work), free(k->ipiv);
  free(k);
}

static const hq_horizon_kkt_ops dense_ops = {dense_factor, dense_solve, dense_free};

hq_horizon_kkt *hq_horizon_dense_alloc(int N, int m, hq_diag *d)
{
  const size_t n = (size_t)N * (size_t)(2 * m + HQ_ALLOC_NAXES);
  dense_kkt *k = calloc(1, sizeof *k);
  if (k) {
    k->base.ops = &dense_ops;
    k->N = N, k->m = m, k->n = (int)n;
    k->a = malloc(n * n * sizeof *k->a);
    k->ipiv = malloc(n * sizeof *k->ipiv);
  }
  if (k && k->a && k->ipiv) { /* the workspace LAPACK asks for */
    double q = 0;
    if (LAPACKE_dsytrf_work(LAPACK_COL_MAJOR, 'U', (lapack_int)n, k->a, (lapack_int)n, k->ipiv, &q, -1) == 0) {
      k->lwork = (lapack_int)q > 1 ? (lapack_int)q : 1;
      k->work = malloc((size_t)k->lwork * sizeof *k->work);
    }
  }
  if (!k || !k->a || !k->ipiv || !k->work) {
    dense_free(k ? &k->base : NULL);
    hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "horizon allocation: out of memory for the dense %zu x %zu system", n, n);
    return NULL;
  }
  return &k->base;
}
