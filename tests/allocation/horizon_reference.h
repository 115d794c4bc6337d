/* SPDX-License-Identifier: GPL-3.0-or-later */
/* An independent reference for the horizon allocation (hqkit/allocation/horizon.h), written
 * here apart from the library: a primal active-set method (Nocedal & Wright, "Numerical
 * optimization", 2nd ed., algorithm 16.3) on the same QP, in long double, each equality-
 * constrained step solved from the full dense KKT matrix [P A'; A 0] by Gaussian elimination
 * with partial pivoting. It knows nothing of interior points, barrier weights, scaling or the
 * library's block structure; its P and q are formed directly (long double keeps the digits that
 * the normal equations lose at gamma 1e6). For small cases only: O((2 N m)^3) per step. */
#ifndef HQKIT_TESTS_HORIZON_REFERENCE_H
#define HQKIT_TESTS_HORIZON_REFERENCE_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "horizon_cases.h"

typedef long double hr_ld;

/* constraint c of the 4 n layout (upper, lower, rate up, rate down): a' x <= b, a with at most
 * two entries (index ia[0..na-1], value va) */
typedef struct {
  int na, ia[2];
  hr_ld va[2], b;
} hr_con;

/* Solve; u (N m) receives the optimum. Returns the active-set iterations, -1 if none found. */
static int horizon_reference(const horizon_case *c, int with_uprev, double *u_out)
{
  const int N = c->N, m = c->m, n = N * m;
  const hr_ld gamma = c->gamma;
  hr_ld *P = calloc((size_t)n * n, sizeof *P), *q = calloc((size_t)n, sizeof *q), *x = calloc((size_t)n, sizeof *x);
  hr_con *con = calloc((size_t)4 * n, sizeof *con);
  int *inW = calloc((size_t)4 * n, sizeof *inW), *W = calloc((size_t)4 * n, sizeof *W);
  const int nk = 5 * n; /* KKT rows at most n + 4 n */
  hr_ld *K = malloc((size_t)nk * nk * sizeof *K), *rhs = malloc((size_t)nk * sizeof *rhs), *g = malloc((size_t)n * sizeof *g);
  int ncon = 0, nw = 0, iter = -1;
  if (!P || !q || !x || !con || !inW || !W || !K || !rhs || !g) goto done;
  /* P, q */
  for (int k = 0; k < N; k++)
    for (int i = 0; i < m; i++) {
      int r = k * m + i;
      for (int j = 0; j < m; j++) {
        hr_ld acc = 0;
        for (int a = 0; a < 3; a++) acc += (hr_ld)c->B[a * m + i] * c->wv[a] * c->wv[a] * c->B[a * m + j];
        P[(size_t)r * n + k * m + j] = gamma * acc + (i == j ? (hr_ld)c->wu[i] * c->wu[i] : 0);
      }
      hr_ld acc = (hr_ld)c->wu[i] * c->wu[i] * c->ud[i];
      for (int a = 0; a < 3; a++) acc += gamma * c->B[a * m + i] * c->wv[a] * c->wv[a] * c->v[3 * k + a];
      q[r] = -acc;
    }
  if (c->smooth > 0)
    for (int r = m; r < n; r++) {
      P[(size_t)r * n + r] += c->smooth, P[(size_t)(r - m) * n + r - m] += c->smooth;
      P[(size_t)r * n + r - m] -= c->smooth, P[(size_t)(r - m) * n + r] -= c->smooth;
    }
  /* constraints */
  for (int j = 0; j < n; j++) {
    int i = j % m;
    hr_ld lo = c->lo[i], hi = c->hi[i], rdt = (hr_ld)c->rate[i] * c->dt;
    if (j < m && with_uprev) lo = fmaxl(lo, c->uprev[i] - rdt), hi = fminl(hi, c->uprev[i] + rdt);
    con[ncon++] = (hr_con){1, {j, 0}, {1, 0}, hi};
    con[ncon++] = (hr_con){1, {j, 0}, {-1, 0}, -lo};
    if (j >= m) {
      con[ncon++] = (hr_con){2, {j, j - m}, {1, -1}, rdt};
      con[ncon++] = (hr_con){2, {j, j - m}, {-1, 1}, rdt};
    }
  }
  /* feasible start: every step at the middle of step 0's box */
  for (int j = 0; j < n; j++) x[j] = 0.5L * (con[2 * (j % m)].b - con[2 * (j % m) + 1].b);
  int full = 0;
  for (int it = 0; it < 20000; it++) {
    for (int r = 0; r < n; r++) {
      hr_ld acc = q[r];
      for (int j = 0; j < n; j++) acc += P[(size_t)r * n + j] * x[j];
      g[r] = acc;
    }
    const int nt = n + nw;
    for (int r = 0; r < nt; r++)
      for (int j = 0; j < nt; j++) K[(size_t)r * nt + j] = r < n && j < n ? P[(size_t)r * n + j] : 0;
    for (int w = 0; w < nw; w++) {
      const hr_con *a = &con[W[w]];
      for (int e = 0; e < a->na; e++) K[(size_t)(n + w) * nt + a->ia[e]] = K[(size_t)a->ia[e] * nt + n + w] = a->va[e];
    }
    for (int r = 0; r < nt; r++) rhs[r] = r < n ? -g[r] : 0;
    /* Gaussian elimination with partial pivoting */
    for (int col = 0; col < nt; col++) {
      int piv = col;
      for (int r = col + 1; r < nt; r++)
        if (fabsl(K[(size_t)r * nt + col]) > fabsl(K[(size_t)piv * nt + col])) piv = r;
      if (K[(size_t)piv * nt + col] == 0) goto done; /* dependent active constraints: give up */
      if (piv != col) {
        for (int j = 0; j < nt; j++) {
          hr_ld t = K[(size_t)col * nt + j];
          K[(size_t)col * nt + j] = K[(size_t)piv * nt + j], K[(size_t)piv * nt + j] = t;
        }
        hr_ld t = rhs[col];
        rhs[col] = rhs[piv], rhs[piv] = t;
      }
      for (int r = col + 1; r < nt; r++) {
        hr_ld f = K[(size_t)r * nt + col] / K[(size_t)col * nt + col];
        if (f == 0) continue;
        for (int j = col; j < nt; j++) K[(size_t)r * nt + j] -= f * K[(size_t)col * nt + j];
        rhs[r] -= f * rhs[col];
      }
    }
    for (int r = nt - 1; r >= 0; r--) {
      hr_ld acc = rhs[r];
      for (int j = r + 1; j < nt; j++) acc -= K[(size_t)r * nt + j] * rhs[j];
      rhs[r] = acc / K[(size_t)r * nt + r];
    }
    hr_ld pmax = 0, xmax = 1;
    for (int j = 0; j < n; j++) pmax = fmaxl(pmax, fabsl(rhs[j])), xmax = fmaxl(xmax, fabsl(x[j]));
    if (full || pmax <= 1e-15L * xmax) {
      /* x minimises over the working set: the multipliers rhs[n + w] must be >= 0 */
      int worst = -1;
      hr_ld wl = 0, lscale = 1e-300L;
      for (int r = 0; r < n; r++) lscale = fmaxl(lscale, fabsl(g[r]));
      for (int w = 0; w < nw; w++)
        if (rhs[n + w] < -1e-14L * lscale && rhs[n + w] < wl) wl = rhs[n + w], worst = w;
      if (worst < 0) { iter = it; break; }
      inW[W[worst]] = 0;
      W[worst] = W[--nw];
      full = 0;
      continue;
    }
    /* the step to the first blocking constraint */
    hr_ld alpha = 1;
    int block = -1;
    for (int k = 0; k < ncon; k++) {
      if (inW[k]) continue;
      const hr_con *a = &con[k];
      hr_ld ap = 0, ax = 0;
      for (int e = 0; e < a->na; e++) ap += a->va[e] * rhs[a->ia[e]], ax += a->va[e] * x[a->ia[e]];
      if (ap > 0) {
        hr_ld t = (a->b - ax) / ap;
        if (t < 0) t = 0;
        if (t < alpha) alpha = t, block = k;
      }
    }
    for (int j = 0; j < n; j++) x[j] += alpha * rhs[j];
    if (block >= 0) inW[block] = 1, W[nw++] = block, full = 0;
    else full = 1;
  }
done:
  if (iter >= 0)
    for (int j = 0; j < n; j++) u_out[j] = (double)x[j];
  free(P), free(q), free(x), free(con), free(inW), free(W), free(K), free(rhs), free(g);
  return iter;
}

#endif
