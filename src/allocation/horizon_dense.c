/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The horizon allocation's Newton matrix as a dense N m x N m matrix, factorised by LAPACK's
 * Cholesky (dpotrf, then dpotrs for each right-hand side: dposv split so that the predictor and
 * the corrector share one factorisation): the reference route of the tests and the benchmark,
 * O((N m)^3) per iteration and (N m)^2 doubles. */
#include <lapacke.h>
#include <stdlib.h>
#include <string.h>

#include "horizon_internal.h"

typedef struct {
  hq_horizon_kkt base;
  int N, m, n;
  double *a; /* column-major, upper triangle */
} dense_kkt;

static hq_status dense_factor(hq_horizon_kkt *kk, const double *D, const double *e, hq_diag *d)
{
  dense_kkt *k = (dense_kkt *)kk;
  const int N = k->N, m = k->m;
  const size_t n = (size_t)k->n;
  memset(k->a, 0, n * n * sizeof *k->a);
  for (int s = 0; s < N; s++)
    for (int c = 0; c < m; c++) {
      size_t col = (size_t)s * m + c;
      for (int r = 0; r <= c; r++) k->a[col * n + (size_t)s * m + r] = D[((size_t)s * m + r) * m + c];
      if (s > 0) k->a[col * n + col - m] = e[col - m];
    }
  lapack_int info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', (lapack_int)n, k->a, (lapack_int)n);
  if (info)
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "horizon allocation: dense Cholesky failed (dpotrf info %d of %d)",
                       (int)info, k->n);
  return HQ_OK;
}

static hq_status dense_solve(hq_horizon_kkt *kk, double *x, hq_diag *d)
{
  dense_kkt *k = (dense_kkt *)kk;
  lapack_int info = LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'U', k->n, 1, k->a, k->n, x, k->n);
  if (info) return hq_diag_set(d, HQ_EINTERNAL, NULL, 0, 0, "horizon allocation: dpotrs info %d", (int)info);
  return HQ_OK;
}

static void dense_free(hq_horizon_kkt *kk)
{
  dense_kkt *k = (dense_kkt *)kk;
  if (!k) return;
  free(k->a);
  free(k);
}

static const hq_horizon_kkt_ops dense_ops = {dense_factor, dense_solve, dense_free};

hq_horizon_kkt *hq_horizon_dense_alloc(int N, int m, hq_diag *d)
{
  dense_kkt *k = calloc(1, sizeof *k);
  const size_t n = (size_t)N * (size_t)m;
  if (k) k->a = malloc(n * n * sizeof *k->a);
  if (!k || !k->a) {
    free(k);
    hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "horizon allocation: out of memory for the dense %zu x %zu matrix", n, n);
    return NULL;
  }
  k->base.ops = &dense_ops;
  k->N = N, k->m = m, k->n = (int)n;
  return &k->base;
}
