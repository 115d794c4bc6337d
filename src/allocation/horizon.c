/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Allocation over a whole manoeuvre (hqkit/allocation/horizon.h): Mehrotra's predictor-
 * corrector interior point on the QP
 *
 *   min 1/2 x' P x + q' x   subject to  G x + s = h, s >= 0   (dual z >= 0),
 *
 * x = (u_0, .., u_{N-1}), P = blockdiag(W_u^2 + gamma B' W_v^2 B) + smooth D' D (D the steps'
 * differences), q_k = -(W_u^2 u_d + gamma B' W_v^2 v_k): half the objective of the header, up
 * to a constant. The constraints come in four groups of N m (index j = k m + i): the upper and
 * lower bounds (s = umax - x_j, s = x_j - umin; at k = 0 the box intersected with uprev +- rate
 * dt), and for k >= 1 the rate bounds (s = rate dt -+ (x_j - x_{j-m})). The Newton step
 * (Wright 1997, ch. 10; Nocedal & Wright 2006, eq. 16.58 ff.) with residuals r_d = P x + q + G' z,
 * r_p = G x + s - h and r_c = s z - sigma mu (+ the corrector's ds_aff dz_aff):
 *
 *   (P + G' (Z/S) G) dx = -r_d - G' t,  t = (z r_p - r_c) / s,
 *   ds = -r_p - G dx,  dz = (z (G dx + r_p) - r_c) / s,
 *
 * its matrix block tridiagonal (horizon_internal.h), factorised once per iteration by the
 * chosen route and used for the predictor and the corrector. The start is strictly feasible
 * (every step at the middle of step 0's box: no rate is used), the step the same for primal
 * and dual, 0.99 of the way to the boundary (1 once the full step keeps every s and z
 * positive), sigma = (mu_aff / mu)^3. Stop when r_d, r_p and the duality gap s' z are within
 * tol of their scales (|q|, the bounds, 1 + the objective). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "horizon_internal.h"

#define NG 4 /* constraint groups: upper, lower, rate up, rate down */
#define HQ_HORIZON_REFINE 3 /* steps of iterative refinement per Newton solve */

struct hq_horizon {
  int N, m, n, solver;
  hq_horizon_kkt *kkt;
  double *P0;                    /* m x m: W_u^2 + gamma B' W_v^2 B */
  double *D, *e;                 /* the Newton matrix's blocks (N m m, n) */
  double *x, *q, *rd, *rhs, *dx, *res, *lo, *hi;      /* n each */
  double *s, *z, *rp, *gdx, *ds, *dz, *dsa, *dza, *t; /* NG n each */
  double *xb, *sb, *zb;          /* the best iterate (n, NG n, NG n) */
  double rdt[HQ_ALLOC_MAX];      /* rate dt per surface */
};

static const char *const axis_name[HQ_ALLOC_NAXES] = {"roll", "pitch", "yaw"};

void hq_horizon_free(hq_horizon *h)
{
  if (!h) return;
  if (h->kkt) h->kkt->ops->free(h->kkt);
  free(h->P0), free(h->D), free(h->e);
  free(h->x), free(h->q), free(h->rd), free(h->rhs), free(h->dx), free(h->res), free(h->lo), free(h->hi);
  free(h->s), free(h->z), free(h->rp), free(h->gdx), free(h->ds), free(h->dz), free(h->dsa), free(h->dza), free(h->t);
  free(h->xb), free(h->sb), free(h->zb);
  free(h);
}

hq_horizon *hq_horizon_alloc(int N, int m, int solver, hq_diag *d)
{
  if (N < 1) { hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: %d time steps (need at least 1)", N); return NULL; }
  if (m < 1 || m > HQ_ALLOC_MAX) {
    hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: %d surfaces (need 1 to %d)", m, HQ_ALLOC_MAX);
    return NULL;
  }
  if (solver != HQ_HORIZON_SPARSE && solver != HQ_HORIZON_DENSE) {
    hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: unknown solver %d (HQ_HORIZON_SPARSE or HQ_HORIZON_DENSE)", solver);
    return NULL;
  }
  if ((double)N * m > 2e9 / NG) {
    hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: %d steps x %d surfaces is too large", N, m);
    return NULL;
  }
  hq_horizon *h = calloc(1, sizeof *h);
  if (!h) { hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "horizon allocation: out of memory"); return NULL; }
  h->N = N, h->m = m, h->n = N * m, h->solver = solver;
  const size_t n = (size_t)h->n, nc = NG * n;
  h->P0 = malloc((size_t)m * m * sizeof(double));
  h->D = malloc(n * m * sizeof(double));
  h->e = malloc(n * sizeof(double));
  double **vn[] = {&h->x, &h->q, &h->rd, &h->rhs, &h->dx, &h->res, &h->lo, &h->hi, &h->xb};
  double **vc[] = {&h->s, &h->z, &h->rp, &h->gdx, &h->ds, &h->dz, &h->dsa, &h->dza, &h->t, &h->sb, &h->zb};
  int ok = h->P0 && h->D && h->e;
  for (size_t i = 0; i < sizeof vn / sizeof *vn; i++) ok &= (*vn[i] = calloc(n, sizeof(double))) != NULL;
  for (size_t i = 0; i < sizeof vc / sizeof *vc; i++) ok &= (*vc[i] = calloc(nc, sizeof(double))) != NULL;
  if (!ok) {
    hq_horizon_free(h);
    hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "horizon allocation: out of memory (%d steps x %d surfaces)", N, m);
    return NULL;
  }
  h->kkt = solver == HQ_HORIZON_SPARSE ? hq_horizon_sparse_alloc(N, m, d) : hq_horizon_dense_alloc(N, m, d);
  if (!h->kkt) { hq_horizon_free(h); return NULL; }
  return h;
}

static hq_status bad(hq_diag *d, const char *what, int i, double value)
{
  return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: %s %d is not finite (%g)", what, i, value);
}

hq_status hq_horizon_check(const hq_horizon *h, const hq_horizon_problem *p, hq_diag *d)
{
  if (!h || !p) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: no %s", h ? "problem" : "workspace");
  if (p->N < 1) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: %d time steps (need at least 1)", p->N);
  if (p->N != h->N || p->m != h->m)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: the workspace is for %d steps x %d surfaces, the problem has %d x %d",
                       h->N, h->m, p->N, p->m);
  if (!p->B || !p->v || !p->umin || !p->umax || !p->rate)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: B, v, umin, umax and rate are required");
  const int m = p->m, N = p->N;
  if (!(p->dt > 0) || !isfinite(p->dt))
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: the time step dt must be positive and finite (%g s)", p->dt);
  for (int k = 0; k < N; k++)
    for (int a = 0; a < HQ_ALLOC_NAXES; a++)
      if (!isfinite(p->v[3 * k + a]))
        return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: the %s command at step %d is not finite (%g)", axis_name[a],
                           k, p->v[3 * k + a]);
  for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
    double w = p->wv ? p->wv[a] : 1;
    if (!(w > 0) || !isfinite(w))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: the %s weight must be positive and finite (%g)", axis_name[a], w);
    for (int i = 0; i < m; i++)
      if (!isfinite(p->B[a * m + i]))
        return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: B (%s, surface %d) is not finite (%g)", axis_name[a], i,
                           p->B[a * m + i]);
  }
  for (int i = 0; i < m; i++) {
    double lo = p->umin[i], hi = p->umax[i], r = p->rate[i];
    if (!isfinite(lo) || !isfinite(hi))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: surface %d has no limit (umin %g, umax %g)", i, lo, hi);
    if (!(lo < hi))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0,
                         "horizon allocation: surface %d has umin %g >= umax %g (a locked surface is no unknown: leave it out)", i, lo, hi);
    if (!(r > 0) || !isfinite(r))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: surface %d has rate limit %g rad/s (need > 0 and finite)", i, r);
    if (p->uprev) {
      if (!isfinite(p->uprev[i])) return bad(d, "previous deflection of surface", i, p->uprev[i]);
      if (p->uprev[i] < lo || p->uprev[i] > hi)
        return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: previous deflection of surface %d (%g) is outside its stops %g, %g",
                           i, p->uprev[i], lo, hi);
    }
    if (p->ud && !isfinite(p->ud[i])) return bad(d, "preferred deflection of surface", i, p->ud[i]);
    double w = p->wu ? p->wu[i] : 1;
    if (!(w > 0) || !isfinite(w))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: weight of surface %d must be positive and finite (%g)", i, w);
  }
  if (!(p->gamma >= 0) || !isfinite(p->gamma))
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: gamma must be positive and finite (%g; 0 for the default)", p->gamma);
  if (!(p->smooth >= 0) || !isfinite(p->smooth))
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: the smoothness weight must be >= 0 and finite (%g)", p->smooth);
  if (p->max_iter < 0) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: max_iter %d is negative", p->max_iter);
  if (!(p->tol >= 0 && p->tol < 1))
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: tol %g is not in [0, 1) (0 for the default)", p->tol);
  return HQ_OK;
}

/* y = P x (block diagonal P0 plus the smoothness) */
static void mul_P(const hq_horizon *h, double smooth, const double *x, double *y)
{
  const int N = h->N, m = h->m;
  for (int k = 0; k < N; k++) {
    const double *xk = x + (size_t)k * m;
    double *yk = y + (size_t)k * m;
    for (int r = 0; r < m; r++) {
      double acc = 0;
      for (int c = 0; c < m; c++) acc += h->P0[r * m + c] * xk[c];
      yk[r] = acc;
    }
  }
  if (smooth > 0)
    for (int j = m; j < h->n; j++) {
      double dlt = smooth * (x[j] - x[j - m]);
      y[j] += dlt;
      y[j - m] -= dlt;
    }
}

/* y = K x = P x + G' (Z/S) G x, K the Newton matrix, in this form and not from its blocks: a
 * rate bound about to be met has a weight z/s that grows without limit, and its contribution
 * w (x_j - x_{j-m}) keeps its digits only when the difference is taken first */
static void mul_K(const hq_horizon *h, double smooth, const double *x, double *y)
{
  const int n = h->n, m = h->m;
  mul_P(h, smooth, x, y);
  for (int j = 0; j < n; j++) {
    y[j] += (h->z[j] / h->s[j] + h->z[n + j] / h->s[n + j]) * x[j];
    if (j >= m) {
      double w = h->z[2 * n + j] / h->s[2 * n + j] + h->z[3 * n + j] / h->s[3 * n + j], t = w * (x[j] - x[j - m]);
      y[j] += t;
      y[j - m] -= t;
    }
  }
}

/* y (4 groups) = G x */
static void mul_G(const hq_horizon *h, const double *x, double *y)
{
  const int n = h->n, m = h->m;
  for (int j = 0; j < n; j++) {
    double dlt = j >= m ? x[j] - x[j - m] : 0;
    y[j] = x[j], y[n + j] = -x[j], y[2 * n + j] = dlt, y[3 * n + j] = -dlt;
  }
}

/* y += G' w (4 groups) */
static void add_Gt(const hq_horizon *h, const double *w, double *y)
{
  const int n = h->n, m = h->m;
  for (int j = 0; j < n; j++) {
    y[j] += w[j] - w[n + j];
    if (j >= m) {
      double r = w[2 * n + j] - w[3 * n + j];
      y[j] += r;
      y[j - m] -= r;
    }
  }
}

/* the number of constraints of group g at index j (the rate groups start at k = 1) */
static inline int active_c(const hq_horizon *h, int g, int j) { return g < 2 || j >= h->m; }

/* The Newton direction for r_c = s z + (corr: dsa dza) - sigma_mu, with the factorisation done. */
static hq_status direction(hq_horizon *h, double smooth, double sigma_mu, int corr, hq_diag *d)
{
  const int n = h->n;
  for (int g = 0; g < NG; g++)
    for (int j = 0; j < n; j++) {
      size_t c = (size_t)g * n + j;
      if (!active_c(h, g, j)) { h->t[c] = 0; continue; }
      double rc = h->s[c] * h->z[c] + (corr ? h->dsa[c] * h->dza[c] : 0) - sigma_mu;
      h->t[c] = (h->z[c] * h->rp[c] - rc) / h->s[c];
    }
  for (int j = 0; j < n; j++) h->dx[j] = -h->rd[j];
  for (int j = 0; j < NG * n; j++) h->t[j] = -h->t[j];
  add_Gt(h, h->t, h->dx); /* dx = -r_d - G' t */
  memcpy(h->rhs, h->dx, (size_t)n * sizeof(double));
  hq_status st = h->kkt->ops->solve(h->kkt, h->dx, d);
  if (st) return st;
  /* iterative refinement: the barrier weights z/s of the bounds about to be met grow without
   * limit, and a Cholesky solve is accurate only relative to them; a step of the residual
   * computed from the blocks themselves restores the digits the free surfaces need */
  for (int r = 0; r < HQ_HORIZON_REFINE; r++) {
    mul_K(h, smooth, h->dx, h->res);
    for (int j = 0; j < n; j++) h->res[j] = h->rhs[j] - h->res[j];
    if ((st = h->kkt->ops->solve(h->kkt, h->res, d))) return st;
    for (int j = 0; j < n; j++) h->dx[j] += h->res[j];
  }
  mul_G(h, h->dx, h->gdx);
  for (int g = 0; g < NG; g++)
    for (int j = 0; j < n; j++) {
      size_t c = (size_t)g * n + j;
      if (!active_c(h, g, j)) { h->ds[c] = h->dz[c] = 0; continue; }
      double rc = h->s[c] * h->z[c] + (corr ? h->dsa[c] * h->dza[c] : 0) - sigma_mu;
      h->ds[c] = -h->rp[c] - h->gdx[c];
      h->dz[c] = (h->z[c] * (h->gdx[c] + h->rp[c]) - rc) / h->s[c];
    }
  return HQ_OK;
}

/* the largest step in (0, 1] that keeps s + a ds and z + a dz >= 0 */
static double max_step(const hq_horizon *h)
{
  double a = 1;
  for (int c = 0; c < NG * h->n; c++) {
    if (h->ds[c] < 0 && -h->s[c] / h->ds[c] < a) a = -h->s[c] / h->ds[c];
    if (h->dz[c] < 0 && -h->z[c] / h->dz[c] < a) a = -h->z[c] / h->dz[c];
  }
  return a;
}

/* the objective of the header (not halved) at x */
static double cost_of(const hq_horizon *h, const hq_horizon_problem *p, const double *x)
{
  const int m = p->m;
  const double gamma = p->gamma > 0 ? p->gamma : HQ_ALLOC_GAMMA_DEFAULT;
  double f = 0;
  for (int k = 0; k < p->N; k++) {
    const double *u = x + (size_t)k * m;
    for (int i = 0; i < m; i++) {
      double w = p->wu ? p->wu[i] : 1, t = w * (u[i] - (p->ud ? p->ud[i] : 0));
      f += t * t;
    }
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
      double r = -p->v[3 * k + a];
      for (int i = 0; i < m; i++) r += p->B[a * m + i] * u[i];
      r *= p->wv ? p->wv[a] : 1;
      f += gamma * r * r;
    }
    if (k > 0)
      for (int i = 0; i < m; i++) f += p->smooth * (u[i] - u[i - m]) * (u[i] - u[i - m]);
  }
  (void)h;
  return f;
}

hq_status hq_horizon_solve(hq_horizon *h, const hq_horizon_problem *p, double *u, hq_horizon_info *info, hq_diag *d)
{
  hq_status st = hq_horizon_check(h, p, d);
  if (st) return st;
  const int N = h->N, m = h->m, n = h->n;
  const double gamma = p->gamma > 0 ? p->gamma : HQ_ALLOC_GAMMA_DEFAULT;
  const double tol = p->tol > 0 ? p->tol : HQ_HORIZON_TOL_DEFAULT;
  const int max_iter = p->max_iter > 0 ? p->max_iter : HQ_HORIZON_ITER_DEFAULT;
  const int nc = 2 * n + 2 * (n - m);
  double wv2[HQ_ALLOC_NAXES];
  for (int a = 0; a < HQ_ALLOC_NAXES; a++) wv2[a] = p->wv ? p->wv[a] * p->wv[a] : 1;

  /* P0 = W_u^2 + gamma B' W_v^2 B; q_k = -(W_u^2 u_d + gamma B' W_v^2 v_k) */
  for (int r = 0; r < m; r++)
    for (int c = 0; c < m; c++) {
      double acc = 0;
      for (int a = 0; a < HQ_ALLOC_NAXES; a++) acc += p->B[a * m + r] * wv2[a] * p->B[a * m + c];
      h->P0[r * m + c] = gamma * acc + (r == c ? (p->wu ? p->wu[r] * p->wu[r] : 1) : 0);
    }
  double qnorm = 0, hnorm = 0;
  for (int k = 0; k < N; k++)
    for (int i = 0; i < m; i++) {
      double w2 = p->wu ? p->wu[i] * p->wu[i] : 1, acc = w2 * (p->ud ? p->ud[i] : 0);
      for (int a = 0; a < HQ_ALLOC_NAXES; a++) acc += gamma * p->B[a * m + i] * wv2[a] * p->v[3 * k + a];
      h->q[(size_t)k * m + i] = -acc;
      qnorm = fmax(qnorm, fabs(acc));
    }
  /* the bounds: step 0's box within uprev -+ rate dt */
  for (int i = 0; i < m; i++) h->rdt[i] = p->rate[i] * p->dt;
  for (int k = 0; k < N; k++)
    for (int i = 0; i < m; i++) {
      double lo = p->umin[i], hi = p->umax[i];
      if (k == 0 && p->uprev) lo = fmax(lo, p->uprev[i] - h->rdt[i]), hi = fmin(hi, p->uprev[i] + h->rdt[i]);
      h->lo[(size_t)k * m + i] = lo, h->hi[(size_t)k * m + i] = hi;
      hnorm = fmax(hnorm, fmax(fabs(lo), fabs(hi)));
    }
  for (int i = 0; i < m; i++) hnorm = fmax(hnorm, h->rdt[i]);

  /* strictly feasible start: every step at the middle of step 0's box; z from the gradient's size */
  for (int j = 0; j < n; j++) h->x[j] = 0.5 * (h->lo[j % m] + h->hi[j % m]);
  mul_P(h, p->smooth, h->x, h->rd);
  double z0 = 1;
  for (int j = 0; j < n; j++) z0 = fmax(z0, fabs(h->rd[j] + h->q[j]));
  for (int g = 0; g < NG; g++)
    for (int j = 0; j < n; j++) {
      size_t c = (size_t)g * n + j;
      h->z[c] = active_c(h, g, j) ? z0 : 0;
      h->s[c] = 0;
    }
  for (int j = 0; j < n; j++) {
    h->s[j] = h->hi[j] - h->x[j];
    h->s[n + j] = h->x[j] - h->lo[j];
    if (j >= m) {
      double dlt = h->x[j] - h->x[j - m];
      h->s[2 * n + j] = h->rdt[j % m] - dlt;
      h->s[3 * n + j] = h->rdt[j % m] + dlt;
    }
  }

  int iter = 0, converged = 0;
  double gap = 0, best = 0, best_gap = 0;
  while (1) {
    /* residuals */
    mul_P(h, p->smooth, h->x, h->rd);
    double pxnorm = 0;
    for (int j = 0; j < n; j++) pxnorm = fmax(pxnorm, fabs(h->rd[j])), h->rd[j] += h->q[j];
    add_Gt(h, h->z, h->rd);
    mul_G(h, h->x, h->rp);
    double rdn = 0, rpn = 0;
    gap = 0;
    for (int j = 0; j < n; j++) rdn = fmax(rdn, fabs(h->rd[j]));
    for (int g = 0; g < NG; g++)
      for (int j = 0; j < n; j++) {
        size_t c = (size_t)g * n + j;
        if (!active_c(h, g, j)) { h->rp[c] = 0; continue; }
        double hh = g == 0 ? h->hi[j] : g == 1 ? -h->lo[j] : h->rdt[j % m];
        h->rp[c] += h->s[c] - hh;
        rpn = fmax(rpn, fabs(h->rp[c]));
        gap += h->s[c] * h->z[c];
      }
    double fhalf = 0.5 * cost_of(h, p, h->x);
    double merit = fmax(rdn / fmax(1, fmax(qnorm, pxnorm)), fmax(rpn / fmax(1, hnorm), gap / (1 + fhalf)));
    if (merit <= tol) { converged = 1; break; }
    if (iter == 0 || merit < best) {
      best = merit, best_gap = gap;
      memcpy(h->xb, h->x, (size_t)n * sizeof(double));
      memcpy(h->sb, h->s, (size_t)NG * n * sizeof(double));
      memcpy(h->zb, h->z, (size_t)NG * n * sizeof(double));
    } else if (merit > 1e3 * best) break; /* rounding has taken over the steps: back to the best */
    if (iter >= max_iter) break;
    iter++;
    /* the Newton matrix: P plus G' (Z/S) G */
    for (int k = 0; k < N; k++) memcpy(h->D + (size_t)k * m * m, h->P0, (size_t)m * m * sizeof(double));
    for (int j = 0; j < n; j++) h->D[(size_t)j * m + j % m] += h->z[j] / h->s[j] + h->z[n + j] / h->s[n + j];
    for (int j = m; j < n; j++) {
      double w = h->z[2 * n + j] / h->s[2 * n + j] + h->z[3 * n + j] / h->s[3 * n + j] + p->smooth;
      h->D[(size_t)j * m + j % m] += w;
      h->D[(size_t)(j - m) * m + j % m] += w;
      h->e[j - m] = -w;
    }
    if ((st = h->kkt->ops->factor(h->kkt, h->D, h->e, d))) break;
    /* predictor */
    if ((st = direction(h, p->smooth, 0, 0, d))) break;
    double aa = max_step(h), mu = gap / nc, mua = 0;
    for (int c = 0; c < NG * n; c++) mua += (h->s[c] + aa * h->ds[c]) * (h->z[c] + aa * h->dz[c]);
    mua /= nc;
    double sigma = pow(mua / mu, 3);
    if (sigma > 1) sigma = 1;
    memcpy(h->dsa, h->ds, (size_t)NG * n * sizeof(double));
    memcpy(h->dza, h->dz, (size_t)NG * n * sizeof(double));
    /* corrector */
    if ((st = direction(h, p->smooth, sigma * mu, 1, d))) break;
    double a = max_step(h);
    a = a >= 1 ? 1 : 0.99 * a;
    for (int j = 0; j < n; j++) h->x[j] += a * h->dx[j];
    for (int c = 0; c < NG * n; c++) h->s[c] += a * h->ds[c], h->z[c] += a * h->dz[c];
  }

  if (!converged && iter > 0 && !st) { /* the best iterate met */
    memcpy(h->x, h->xb, (size_t)n * sizeof(double));
    gap = best_gap;
  }
  memcpy(u, h->x, (size_t)n * sizeof *u);
  if (info) {
    info->iterations = iter;
    info->converged = converged;
    info->cost = cost_of(h, p, u);
    info->gap = gap;
    info->max_rate_use = info->max_violation = info->max_deflection = 0;
    for (int j = 0; j < n; j++) {
      info->max_deflection = fmax(info->max_deflection, fabs(u[j]));
      info->max_violation = fmax(info->max_violation, fmax(u[j] - h->hi[j], h->lo[j] - u[j]));
      if (j >= m) {
        double dlt = fabs(u[j] - u[j - m]);
        info->max_rate_use = fmax(info->max_rate_use, dlt / h->rdt[j % m]);
        info->max_violation = fmax(info->max_violation, dlt - h->rdt[j % m]);
      } else if (p->uprev)
        info->max_rate_use = fmax(info->max_rate_use, fabs(u[j] - p->uprev[j]) / h->rdt[j]);
    }
  }
  if (st) return st;
  if (!converged)
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "horizon allocation: not converged to %g in %d interior-point iterations (best %g, gap %g)",
                       tol, iter, best, gap);
  return HQ_OK;
}
