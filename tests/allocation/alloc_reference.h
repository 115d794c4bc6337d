/* SPDX-License-Identifier: GPL-3.0-or-later */
/* An independent reference for the box-constrained least squares of hqkit's allocation, written
 * here apart from the library, in long double, on the stacked problem min 0.5 ||A u - b||^2,
 * A = [sqrt(gamma) W_v B; W_u], b = [sqrt(gamma) W_v v; W_u u_d], over the box:
 *  1. a primal-dual interior point (Mehrotra's predictor-corrector, as in Nocedal & Wright,
 *     "Numerical Optimization", 2nd ed., section 16.6) on the normal equations H = A'A, which
 *     knows nothing of active sets, to a complementarity of 1e-24 of the Hessian's scale; its
 *     near-zero slacks name the active bounds;
 *  2. a polish: the free variables' least squares solved exactly by a full Householder QR of
 *     the stacked (3 + m) x nf columns (not the library's reduction to 3 columns), the set
 *     corrected until the point is feasible and every held variable's multiplier is >= 0.
 */
#ifndef HQKIT_TESTS_ALLOC_REFERENCE_H
#define HQKIT_TESTS_ALLOC_REFERENCE_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "alloc_random.h"

typedef long double ld;

/* ---- the stacked problem ---- */
static void ref_stack(const ref_case *c, ld A[REF_ROWS][REF_MAXM], ld b[REF_ROWS])
{
  const int m = c->m;
  ld s = sqrtl((ld)c->gamma);
  for (int r = 0; r < 3 + m; r++) {
    for (int j = 0; j < m; j++) A[r][j] = r < 3 ? s * c->wv[r] * c->B[r * m + j] : (r - 3 == j ? (ld)c->wu[j] : 0);
    b[r] = r < 3 ? s * c->wv[r] * c->v[r] : (ld)c->wu[r - 3] * c->ud[r - 3];
  }
}

static void ref_grad(const ref_case *c, const ld A[REF_ROWS][REF_MAXM], const ld b[REF_ROWS], const ld *u, ld *g)
{
  ld res[REF_ROWS];
  for (int r = 0; r < 3 + c->m; r++) {
    ld t = -b[r];
    for (int j = 0; j < c->m; j++) t += A[r][j] * u[j];
    res[r] = t;
  }
  for (int j = 0; j < c->m; j++) {
    ld t = 0;
    for (int r = 0; r < 3 + c->m; r++) t += A[r][j] * res[r];
    g[j] = t;
  }
}

/* least squares over the columns F (others fixed at u) by Householder QR: x[F] receives it */
static void ref_free_ls(const ref_case *c, const ld A[REF_ROWS][REF_MAXM], const ld b[REF_ROWS], const int *F, int nf,
                        const ld *u, ld *x)
{
  const int rows = 3 + c->m;
  static ld M[REF_ROWS][REF_MAXM];
  ld rhs[REF_ROWS];
  int isf[REF_MAXM] = {0};
  for (int k = 0; k < nf; k++) isf[F[k]] = 1;
  for (int r = 0; r < rows; r++) {
    ld t = b[r];
    for (int j = 0; j < c->m; j++)
      if (!isf[j]) t -= A[r][j] * u[j];
    rhs[r] = t;
    for (int k = 0; k < nf; k++) M[r][k] = A[r][F[k]];
  }
  for (int k = 0; k < nf; k++) {
    ld norm = 0;
    for (int r = k; r < rows; r++) norm += M[r][k] * M[r][k];
    norm = sqrtl(norm);
    if (norm == 0) continue;
    ld alpha = M[k][k] > 0 ? -norm : norm;
    ld v[REF_ROWS];
    for (int r = k; r < rows; r++) v[r] = M[r][k];
    v[k] -= alpha;
    ld vv = 0;
    for (int r = k; r < rows; r++) vv += v[r] * v[r];
    for (int j = k; j < nf; j++) {
      ld dot = 0;
      for (int r = k; r < rows; r++) dot += v[r] * M[r][j];
      dot *= 2 / vv;
      for (int r = k; r < rows; r++) M[r][j] -= dot * v[r];
    }
    ld dot = 0;
    for (int r = k; r < rows; r++) dot += v[r] * rhs[r];
    dot *= 2 / vv;
    for (int r = k; r < rows; r++) rhs[r] -= dot * v[r];
  }
  ld y[REF_MAXM];
  for (int k = nf - 1; k >= 0; k--) {
    ld t = rhs[k];
    for (int j = k + 1; j < nf; j++) t -= M[k][j] * y[j];
    y[k] = t / M[k][k];
  }
  for (int k = 0; k < nf; k++) x[F[k]] = y[k];
}

/* Cholesky solve of M x = r (n x n, long double, in place); 0, or -1 when not positive definite */
static int ref_cholesky(ld M[REF_MAXM][REF_MAXM], int n, ld *r)
{
  for (int j = 0; j < n; j++) {
    ld t = M[j][j];
    for (int k = 0; k < j; k++) t -= M[j][k] * M[j][k];
    if (!(t > 0)) return -1;
    M[j][j] = sqrtl(t);
    for (int i = j + 1; i < n; i++) {
      ld q = M[i][j];
      for (int k = 0; k < j; k++) q -= M[i][k] * M[j][k];
      M[i][j] = q / M[j][j];
    }
  }
  for (int i = 0; i < n; i++) {
    ld t = r[i];
    for (int k = 0; k < i; k++) t -= M[i][k] * r[k];
    r[i] = t / M[i][i];
  }
  for (int i = n - 1; i >= 0; i--) {
    ld t = r[i];
    for (int k = i + 1; k < n; k++) t -= M[k][i] * r[k];
    r[i] = t / M[i][i];
  }
  return 0;
}

/* Mehrotra predictor-corrector interior point on the box QP 0.5 u'Hu - c'u over the variables
 * that can move (locked ones fixed): an estimate of the solution and of its active set
 * (act: -1 on lo, +1 on hi, 0 free). Returns the iterations, or -1. */
static int ref_interior_point(const ref_case *c, const ld A[REF_ROWS][REF_MAXM], const ld b[REF_ROWS], ld *u, int *act)
{
  const int m = c->m, rows = 3 + m;
  static ld H[REF_MAXM][REF_MAXM], M[REF_MAXM][REF_MAXM];
  ld cv[REF_MAXM], s1[REF_MAXM], s2[REF_MAXM], z1[REF_MAXM], z2[REF_MAXM], rd[REF_MAXM];
  ld du[REF_MAXM], dz1[REF_MAXM], dz2[REF_MAXM], r[REF_MAXM], dua[REF_MAXM], dz1a[REF_MAXM], dz2a[REF_MAXM];
  int V[REF_MAXM], n = 0;
  for (int j = 0; j < m; j++) {
    act[j] = 0;
    if (c->lo[j] == c->hi[j]) { u[j] = c->lo[j]; act[j] = 1; }
    else { V[n++] = j; u[j] = 0.5L * ((ld)c->lo[j] + c->hi[j]); }
  }
  for (int p = 0; p < n; p++) {
    for (int q = 0; q < n; q++) {
      ld t = 0;
      for (int k = 0; k < rows; k++) t += A[k][V[p]] * A[k][V[q]];
      H[p][q] = t;
    }
    ld t = 0;
    for (int k = 0; k < rows; k++) {
      ld bk = b[k];
      for (int j = 0; j < m; j++)
        if (c->lo[j] == c->hi[j]) bk -= A[k][j] * u[j];
      t += A[k][V[p]] * bk;
    }
    cv[p] = t;
  }
  ld hscale = 1;
  for (int p = 0; p < n; p++) hscale = fmaxl(hscale, H[p][p]);
  for (int p = 0; p < n; p++) {
    int j = V[p];
    s1[p] = u[j] - c->lo[j], s2[p] = c->hi[j] - u[j];
    z1[p] = z2[p] = hscale;
  }
  for (int it = 1; it <= 300; it++) {
    ld mu = 0, rn = 0;
    for (int p = 0; p < n; p++) {
      ld t = -cv[p] - z1[p] + z2[p];
      for (int q = 0; q < n; q++) t += H[p][q] * u[V[q]];
      rd[p] = t;
      rn = fmaxl(rn, fabsl(t));
      mu += s1[p] * z1[p] + s2[p] * z2[p];
    }
    mu /= 2 * (n ? n : 1);
    if (n == 0 || (rn <= 1e-16L * hscale && mu <= 1e-24L * hscale)) {
      for (int p = 0; p < n; p++) {
        int j = V[p];
        act[j] = s1[p] < z1[p] / hscale ? -1 : s2[p] < z2[p] / hscale ? 1 : 0;
      }
      return it;
    }
    for (int pass = 0; pass < 2; pass++) { /* 0: affine predictor, 1: centred corrector */
      ld sigma = 0;
      if (pass) {
        ld ap = 1, ad = 1;
        for (int p = 0; p < n; p++) {
          if (dua[p] < 0) ap = fminl(ap, -s1[p] / dua[p]);
          if (dua[p] > 0) ap = fminl(ap, s2[p] / dua[p]);
          if (dz1a[p] < 0) ad = fminl(ad, -z1[p] / dz1a[p]);
          if (dz2a[p] < 0) ad = fminl(ad, -z2[p] / dz2a[p]);
        }
        ld a = fminl(ap, ad), maff = 0;
        for (int p = 0; p < n; p++)
          maff += (s1[p] + a * dua[p]) * (z1[p] + a * dz1a[p]) + (s2[p] - a * dua[p]) * (z2[p] + a * dz2a[p]);
        maff /= 2 * n;
        sigma = powl(maff / mu, 3);
      }
      for (int p = 0; p < n; p++) {
        ld c1 = sigma * mu - s1[p] * z1[p] - (pass ? dua[p] * dz1a[p] : 0);
        ld c2 = sigma * mu - s2[p] * z2[p] + (pass ? dua[p] * dz2a[p] : 0);
        for (int q = 0; q < n; q++) M[p][q] = H[p][q];
        M[p][p] += z1[p] / s1[p] + z2[p] / s2[p];
        r[p] = -rd[p] + c1 / s1[p] - c2 / s2[p];
        dz1[p] = c1, dz2[p] = c2; /* kept until du is known */
      }
      if (ref_cholesky(M, n, r)) return -1;
      for (int p = 0; p < n; p++) {
        du[p] = r[p];
        dz1[p] = (dz1[p] - z1[p] * du[p]) / s1[p];
        dz2[p] = (dz2[p] + z2[p] * du[p]) / s2[p];
      }
      if (!pass) memcpy(dua, du, sizeof du), memcpy(dz1a, dz1, sizeof dz1), memcpy(dz2a, dz2, sizeof dz2);
    }
    ld a = 1;
    for (int p = 0; p < n; p++) {
      if (du[p] < 0) a = fminl(a, -0.995L * s1[p] / du[p]);
      if (du[p] > 0) a = fminl(a, 0.995L * s2[p] / du[p]);
      if (dz1[p] < 0) a = fminl(a, -0.995L * z1[p] / dz1[p]);
      if (dz2[p] < 0) a = fminl(a, -0.995L * z2[p] / dz2[p]);
    }
    for (int p = 0; p < n; p++) {
      int j = V[p];
      u[j] += a * du[p];
      s1[p] = u[j] - c->lo[j], s2[p] = c->hi[j] - u[j];
      if (!(s1[p] > 0)) s1[p] = 1e-30L;
      if (!(s2[p] > 0)) s2[p] = 1e-30L;
      z1[p] += a * dz1[p], z2[p] += a * dz2[p];
    }
  }
  return -1;
}

/* The reference solution (u, m entries): the interior point's active set, polished by solving
 * the free variables' least squares exactly (QR, long double) and correcting the set until the
 * solution is feasible and every held variable's multiplier has the right sign. Returns the
 * interior point's iterations, or -1 when either stage fails. */
static int ref_solve(const ref_case *c, double *u_out)
{
  const int m = c->m;
  static ld A[REF_ROWS][REF_MAXM];
  ld b[REF_ROWS], u[REF_MAXM], g[REF_MAXM], x[REF_MAXM];
  int act[REF_MAXM];
  ref_stack(c, A, b);
  int its = ref_interior_point(c, A, b, u, act);
  if (its < 0) return -1;
  for (int pass = 0; pass < 4 * m + 10; pass++) {
    int F[REF_MAXM], nf = 0;
    for (int j = 0; j < m; j++) {
      if (act[j]) u[j] = act[j] < 0 ? c->lo[j] : c->hi[j];
      else F[nf++] = j;
    }
    if (nf) ref_free_ls(c, A, b, F, nf, u, x);
    int changed = 0;
    for (int k = 0; k < nf; k++) { /* a free variable past its bound joins the set there */
      int j = F[k];
      if (x[j] < c->lo[j]) act[j] = -1, changed = 1;
      else if (x[j] > c->hi[j]) act[j] = 1, changed = 1;
    }
    if (changed) continue;
    for (int k = 0; k < nf; k++) u[F[k]] = x[F[k]];
    ref_grad(c, A, b, u, g);
    int worst = -1;
    ld wl = 0;
    for (int j = 0; j < m; j++) {
      if (!act[j] || c->lo[j] == c->hi[j]) continue;
      ld scale = 0;
      for (int r = 0; r < 3 + m; r++) scale += fabsl(A[r][j]) * (fabsl(b[r]) + fabsl(A[r][j] * u[j]));
      ld lambda = -act[j] * g[j];
      if (lambda < -1e-15L * scale && (worst < 0 || lambda < wl)) worst = j, wl = lambda;
    }
    if (worst < 0) {
      for (int j = 0; j < m; j++) u_out[j] = (double)u[j];
      return its;
    }
    act[worst] = 0;
  }
  return -1;
}

#endif
