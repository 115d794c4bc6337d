/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The least-squares problem over the free surfaces, by hqkit's own small dense QR (no LAPACK:
 * the problem is at most 32 x 3 and is solved thousands of times a second).
 *
 * With q = W_u (u_F - u_d,F) the free problem is min ||q||^2 + ||C q - r||^2, C = s W_v B_F
 * W_u,F^-1 (3 x nf), r = s W_v (v - B_A u_A - B_F u_d,F), s = sqrt(gamma). A Householder QR
 * C' = Q [R; 0] (k = min(nf, 3) reflectors, R k x 3) and q = Q [y; z] turn it into
 * min ||y||^2 + ||z||^2 + ||R' y - r||^2: z = 0, and y the solution of the stacked (3 + k) x k
 * problem [R'; I] y = [r; 0], solved by a second Householder QR. Both steps are orthogonal, so
 * the conditioning is that of [C; I] (about s |C|), not the square the normal equations
 * C C' + I would have. The limit as s grows (exact), when R has rank 3: R' y = r by forward
 * substitution, the minimum-norm solution of C q = r. */
#include <math.h>

#include "allocation_internal.h"

/* Householder reflector for x (n entries, stride st): on return x[0] holds -sign(x0) |x| (the
 * new diagonal), x[1..] the vector's tail (v[0] = 1 implied), and *tau the factor in
 * H = I - tau v v'. tau 0 (H = I) when the tail is zero. */
static double reflector(double *x, int n, int st, double *tau)
{
  double alpha = x[0], t = 0;
  for (int i = 1; i < n; i++) t += x[i * st] * x[i * st];
  if (t == 0) { *tau = 0; return alpha; }
  double norm = sqrt(alpha * alpha + t);
  double beta = alpha > 0 ? -norm : norm;
  *tau = (beta - alpha) / beta;
  double scale = 1.0 / (alpha - beta);
  for (int i = 1; i < n; i++) x[i * st] *= scale;
  x[0] = beta;
  return beta;
}

/* apply H = I - tau v v' (v[0] = 1, v[1..] at vtail with stride vs) to y (n entries, stride ys) */
static void apply(const double *vtail, int vs, double tau, double *y, int ys, int n)
{
  if (tau == 0) return;
  double dot = y[0];
  for (int i = 1; i < n; i++) dot += vtail[(i - 1) * vs] * y[i * ys];
  dot *= tau;
  y[0] -= dot;
  for (int i = 1; i < n; i++) y[i * ys] -= dot * vtail[(i - 1) * vs];
}

/* The scaled moment residual rho = C q - r of the regularised solution, from y (not from
 * C q - r itself: at a large s that difference of large numbers has lost the digits that carry
 * the multipliers). The optimum has y = -R rho, so rho is determined by y in range(R') and by
 * the direct difference rho_d = R'y - r in its complement: rho = rho_d + z with z the
 * minimum-norm solution of R z = -y - R rho_d, by a QR of R' (3 x k) whose negligible pivots
 * (rank below k: B_F with zero or parallel rows) are left out. */
void hq_alloc_free_residual(const hq_alloc_free_factors *ff, double rho[HQ_ALLOC_NAXES])
{
  enum { N = HQ_ALLOC_NAXES };
  const int k = ff->k < 0 ? 0 : ff->k;
  const double *y = ff->y, *r = ff->r, *Ct = &ff->R[0][0];
  if (ff->k < 0) { rho[0] = rho[1] = rho[2] = 0; return; }
  double rd[N], e[N], T[N + 1][N] = {{0}}, big = 0; /* a row past the end: the last reflector's empty tail */
  for (int a = 0; a < N; a++) {
    double t = -r[a];
    for (int c = 0; c < k && c <= a; c++) t += Ct[c * N + a] * y[c];
    rd[a] = t;
    for (int c = 0; c < k; c++) {
      T[a][c] = c <= a ? Ct[c * N + a] : 0.0; /* R' */
      if (fabs(T[a][c]) > big) big = fabs(T[a][c]);
    }
  }
  for (int c = 0; c < k; c++) {
    double t = -y[c];
    for (int a = c; a < N; a++) t -= Ct[c * N + a] * rd[a];
    e[c] = t;
  }
  /* R' = Q3 U (Householder, U k x k upper triangular); R z = e is U' (Q3' z) = e */
  double tau[N], w[N] = {0, 0, 0}, z[N] = {0, 0, 0};
  for (int c = 0; c < k; c++) {
    reflector(&T[c][c], N - c, N, &tau[c]);
    for (int j = c + 1; j < k; j++) apply(&T[c + 1][c], N, tau[c], &T[c][j], N, N - c);
  }
  for (int c = 0; c < k; c++) { /* U' w = e, forward; a negligible pivot leaves its component out */
    double t = e[c];
    for (int j = 0; j < c; j++) t -= T[j][c] * w[j];
    w[c] = fabs(T[c][c]) > 1e-12 * big ? t / T[c][c] : 0.0;
  }
  for (int c = 0; c < k; c++) z[c] = w[c];
  for (int c = k - 1; c >= 0; c--) apply(&T[c + 1][c], N, tau[c], &z[c], 1, N - c);
  for (int a = 0; a < N; a++) rho[a] = rd[a] + z[a];
}

int hq_alloc_free_solve(int nf, double *Ct, const double r[HQ_ALLOC_NAXES], double *q, hq_alloc_free_factors *ff, int exact)
{
  enum { N = HQ_ALLOC_NAXES };
  if (ff) {
    ff->k = 0;
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) ff->r[a] = r[a], ff->y[a] = 0;
  }
  if (nf <= 0) return 0;
  const int k = nf < N ? nf : N;
  double tau[N];
  /* QR of Ct (nf x 3): reflector c on column c, rows c..nf-1 */
  for (int c = 0; c < k; c++) {
    reflector(&Ct[c * N + c], nf - c, N, &tau[c]);
    for (int j = c + 1; j < N; j++) apply(&Ct[(c + 1) * N + c], N, tau[c], &Ct[c * N + j], N, nf - c);
  }
  /* R[c][j] = Ct[c * 3 + j] for j >= c; R' (3 x k) is lower trapezoidal: R'[a][c] = R[c][a] */
  double y[N] = {0, 0, 0};
  int took_exact = 0;
  if (exact && k == N) {
    double big = 0;
    for (int c = 0; c < N; c++)
      for (int j = c; j < N; j++)
        if (fabs(Ct[c * N + j]) > big) big = fabs(Ct[c * N + j]);
    int full = big > 0;
    for (int c = 0; c < N; c++) full = full && fabs(Ct[c * N + c]) > 1e-12 * big;
    if (full) {
      for (int a = 0; a < N; a++) { /* R' y = r, forward substitution */
        double t = r[a];
        for (int c = 0; c < a; c++) t -= Ct[c * N + a] * y[c];
        y[a] = t / Ct[a * N + a];
      }
      took_exact = 1;
    }
  }
  if (!took_exact) {
    /* stacked M = [R'; I_k] ((3 + k) x k), rhs [r; 0]: Householder QR column by column */
    double M[2 * N][N], b[2 * N];
    const int rows = N + k;
    for (int i = 0; i < rows; i++) {
      for (int c = 0; c < k; c++) M[i][c] = i < N ? (c <= i ? Ct[c * N + i] : 0.0) : (i - N == c ? 1.0 : 0.0);
      b[i] = i < N ? r[i] : 0.0;
    }
    for (int c = 0; c < k; c++) {
      double t;
      reflector(&M[c][c], rows - c, N, &t);
      for (int j = c + 1; j < k; j++) apply(&M[c + 1][c], N, t, &M[c][j], N, rows - c);
      apply(&M[c + 1][c], N, t, &b[c], 1, rows - c);
    }
    for (int c = k - 1; c >= 0; c--) { /* back substitution; the diagonal is at least 1 in size */
      double t = b[c];
      for (int j = c + 1; j < k; j++) t -= M[c][j] * y[j];
      y[c] = t / M[c][c];
    }
  }
  if (ff) {
    ff->k = took_exact ? -1 : k;
    for (int c = 0; c < k; c++)
      for (int a = 0; a < N; a++) ff->R[c][a] = Ct[c * N + a];
    for (int a = 0; a < N; a++) ff->y[a] = y[a];
  }
  /* q = Q [y; 0] = H_0 H_1 ... H_{k-1} [y; 0] */
  for (int j = 0; j < nf; j++) q[j] = j < k ? y[j] : 0.0;
  for (int c = k - 1; c >= 0; c--) apply(&Ct[(c + 1) * N + c], N, tau[c], &q[c], 1, nf - c);
  return took_exact;
}

void hq_alloc_prepare(const hq_alloc_problem *p, hq_alloc_prepared *q)
{
  const int m = p->m;
  const double s = sqrt(hq_alloc_gamma(p));
  for (int a = 0; a < HQ_ALLOC_NAXES; a++) q->swv[a] = s * hq_alloc_wv(p, a);
  for (int i = 0; i < m; i++) {
    q->wu[i] = hq_alloc_wu(p, i);
    q->ud[i] = hq_alloc_ud(p, i);
    double inv = 1.0 / q->wu[i];
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) q->col[i][a] = q->swv[a] * p->B[a * m + i] * inv;
  }
}

int hq_alloc_free_optimum(const hq_alloc_problem *p, const hq_alloc_prepared *pp, const int *free, int nf, const double *u,
                          double *uopt, hq_alloc_free_factors *ff, int exact)
{
  const int m = p->m;
  double Ct[HQ_ALLOC_MAX * HQ_ALLOC_NAXES], r[HQ_ALLOC_NAXES], q[HQ_ALLOC_MAX];
  /* the demand left for the free surfaces about their preferred deflections: v - B_A u_A - B_F ud_F,
   * as u with the free surfaces at u_d */
  double w[HQ_ALLOC_MAX];
  for (int i = 0; i < m; i++) w[i] = u[i];
  for (int j = 0; j < nf; j++) w[free[j]] = pp->ud[free[j]];
  for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
    const double *Ba = &p->B[a * m];
    double s = p->v[a];
    for (int i = 0; i < m; i++) s -= Ba[i] * w[i];
    r[a] = pp->swv[a] * s;
  }
  for (int j = 0; j < nf; j++)
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) Ct[j * HQ_ALLOC_NAXES + a] = pp->col[free[j]][a];
  int took = hq_alloc_free_solve(nf, Ct, r, q, ff, exact);
  for (int j = 0; j < nf; j++) {
    int i = free[j];
    uopt[i] = pp->ud[i] + q[j] / pp->wu[i];
  }
  return took;
}
