/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Allocation over a whole manoeuvre (hqkit/allocation/horizon.h): Mehrotra's predictor-
 * corrector interior point (S. Mehrotra, SIAM J. Optim. 2(4), 1992; J. Nocedal, S. J. Wright,
 * "Numerical optimization", 2nd ed., 2006, section 16.6 and algorithm 16.4; S. J. Wright,
 * "Primal-dual interior-point methods", SIAM 1997, ch. 10) on the convex QP
 *
 *   min f(x) = 1/2 x' P x + q' x   subject to  G x + s = h, s >= 0   (dual z >= 0),
 *
 * x = (u_0, .., u_{N-1}), f the header's objective halved and scaled by fs (below). G has four
 * groups of n = N m rows (index j = k m + i): upper and lower bounds (at k = 0 the box within
 * uprev -+ rate dt) and, for k >= 1, the rate bounds +-(x_j - x_{j-m}) <= rate_i dt. The rows
 * of the rate groups at k = 0 exist in the storage only, with s = 1, z = 0 and no step.
 *
 * With residuals r_d = P x + q + G' z, r_p = G x + s - h and r_c = s z - sigma mu (+ the
 * corrector's ds_aff dz_aff), the Newton step after eliminating ds and dz is
 *
 *   (P + G' (Z/S) G) dx = -r_d - G' t,  t = (z r_p - r_c) / s,
 *   ds = -r_p - G dx,  dz = (z (G dx + r_p) - r_c) / s,
 *
 * its matrix written as the augmented system of horizon_internal.h (the moment part kept apart,
 * as the normal equations would square its conditioning) and factorised once per iteration by
 * the chosen route, for the predictor and the corrector, each solve with one step of iterative
 * refinement against the system's own product (the barrier weights z/s grow without limit as
 * bounds are met; the product takes differences before it multiplies by them).
 *
 * Scaling: the objective is divided by the largest diagonal entry of its Hessian, so that the
 * Hessian's entries are at most 1 and the multipliers and residuals are in one scale whatever
 * gamma; the moment residual is computed as B u - v before it is weighted (q is never formed:
 * at gamma 1e6 it is the difference of large numbers).
 *
 * The start is strictly interior: every step at the middle of step 0's box (no rate used, every
 * slack positive) and z = mu0 / s (on the central path). The step is the same for primal and
 * dual, 0.995 of the way to the boundary (or the full step), sigma = (mu_aff / mu)^3. Stop when
 * the predictor (the Newton step to the optimum itself) moves no deflection by more than
 * tol (1 + |h|), with |r_p| within the same and s' z <= tol (1 + |f|): a test in rad, as the
 * distance left, where a test on r_d would have to be read through the Hessian's condition.
 * The best iterate is kept should rounding stop the progress first.
 * WIP: at gamma 1e5..1e6 some factorisations still break down (see tests/allocation). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "horizon_internal.h"

#define NG 4              /* constraint groups: upper, lower, rate up, rate down */
#define HQ_HORIZON_TAU 0.995 /* the fraction of the step to the boundary */
#define HQ_HORIZON_STALL 5   /* iterations without a better merit before giving up */
#define HQ_HORIZON_REFINE 3  /* refinement steps per solve, at most */
#define HQ_HORIZON_ROUNDING 100 /* a stalled iteration within this many tol of the test is met */

struct hq_horizon {
  int N, m, n, na, solver;
  hq_horizon_kkt *kkt;
  double fs, sm;                  /* objective scale; the smoothness weight scaled */
  double w2[HQ_ALLOC_MAX], ud[HQ_ALLOC_MAX], rdt[HQ_ALLOC_MAX];
  double cm[HQ_ALLOC_NAXES * HQ_ALLOC_MAX]; /* sqrt(fs gamma) W_v B */
  double swv[HQ_ALLOC_NAXES];     /* sqrt(fs gamma) W_v */
  double *x, *lo, *hi, *g, *rd, *hd, *hy, *dx, *xb;          /* n each */
  double *mr;                     /* N x 3: sqrt(fs gamma) W_v (B u_k - v_k) */
  double *rhs, *sol, *res, *cor;  /* N (m + 3) each */
  double *s, *z, *rp, *gdx, *ds, *dz, *dsa, *dza, *t, *sb, *zb; /* NG n each */
};

static const char *const axis_name[HQ_ALLOC_NAXES] = {"roll", "pitch", "yaw"};

void hq_horizon_free(hq_horizon *h)
{
  if (!h) return;
  if (h->kkt) h->kkt->ops->free(h->kkt);
  double **all[] = {&h->x, &h->lo, &h->hi, &h->g, &h->rd, &h->hd, &h->hy, &h->dx, &h->xb, &h->mr, &h->rhs, &h->sol,
                    &h->res, &h->cor, &h->s, &h->z, &h->rp, &h->gdx, &h->ds, &h->dz, &h->dsa, &h->dza, &h->t, &h->sb, &h->zb};
  for (size_t i = 0; i < sizeof all / sizeof *all; i++) free(*all[i]);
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
  /* CHOLMOD's int version indexes the factor's entries with int: N (2 m + 3) columns of at
   * most 3 m + 4 entries each; the dense route's matrix is (N (2 m + 3))^2 doubles */
  if ((double)N * (2 * m + HQ_ALLOC_NAXES) * (3.0 * m + 4) > 2e9 ||
      (solver == HQ_HORIZON_DENSE && (double)N * (2 * m + HQ_ALLOC_NAXES) > 46000)) {
    hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: %d steps x %d surfaces is too large for the %s route", N, m,
                solver == HQ_HORIZON_DENSE ? "dense" : "sparse");
    return NULL;
  }
  hq_horizon *h = calloc(1, sizeof *h);
  if (!h) { hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "horizon allocation: out of memory"); return NULL; }
  h->N = N, h->m = m, h->n = N * m, h->na = N * (2 * m + HQ_ALLOC_NAXES), h->solver = solver;
  const size_t n = (size_t)h->n, na = (size_t)h->na, nc = NG * n;
  double **vn[] = {&h->x, &h->lo, &h->hi, &h->g, &h->rd, &h->hd, &h->hy, &h->dx, &h->xb};
  double **va[] = {&h->rhs, &h->sol, &h->res, &h->cor};
  double **vc[] = {&h->s, &h->z, &h->rp, &h->gdx, &h->ds, &h->dz, &h->dsa, &h->dza, &h->t, &h->sb, &h->zb};
  int ok = (h->mr = calloc((size_t)N * HQ_ALLOC_NAXES, sizeof(double))) != NULL;
  for (size_t i = 0; i < sizeof vn / sizeof *vn; i++) ok &= (*vn[i] = calloc(n, sizeof(double))) != NULL;
  for (size_t i = 0; i < sizeof va / sizeof *va; i++) ok &= (*va[i] = calloc(na, sizeof(double))) != NULL;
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

static hq_status not_finite(hq_diag *d, const char *what, int i, double value)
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
      if (!isfinite(p->uprev[i])) return not_finite(d, "previous deflection of surface", i, p->uprev[i]);
      if (p->uprev[i] < lo || p->uprev[i] > hi)
        return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: previous deflection of surface %d (%g) is outside its stops %g, %g",
                           i, p->uprev[i], lo, hi);
    }
    if (p->ud && !isfinite(p->ud[i])) return not_finite(d, "preferred deflection of surface", i, p->ud[i]);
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

/* y (NG groups) = G x: the bounds' rows and the steps' differences */
static void mul_G(const hq_horizon *h, const double *x, double *y)
{
  const int n = h->n, m = h->m;
  for (int j = 0; j < n; j++) {
    double dlt = j >= m ? x[j] - x[j - m] : 0;
    y[j] = x[j], y[n + j] = -x[j], y[2 * n + j] = dlt, y[3 * n + j] = -dlt;
  }
}

/* y += G' w */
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

/* g = P x + q (the gradient of the scaled objective), the moment residuals into h->mr first */
static void gradient(hq_horizon *h, const hq_horizon_problem *p, const double *x, double *g)
{
  const int N = h->N, m = h->m, n = h->n;
  for (int k = 0; k < N; k++) {
    const double *u = x + (size_t)k * m;
    double *r = h->mr + (size_t)k * HQ_ALLOC_NAXES;
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
      double acc = -p->v[3 * k + a];
      for (int i = 0; i < m; i++) acc += p->B[a * m + i] * u[i];
      r[a] = h->swv[a] * acc;
    }
    for (int i = 0; i < m; i++) {
      double acc = h->w2[i] * (u[i] - h->ud[i]);
      for (int a = 0; a < HQ_ALLOC_NAXES; a++) acc += h->cm[a * m + i] * r[a];
      g[(size_t)k * m + i] = acc;
    }
  }
  if (h->sm > 0)
    for (int j = m; j < n; j++) {
      double dlt = h->sm * (x[j] - x[j - m]);
      g[j] += dlt;
      g[j - m] -= dlt;
    }
}

/* The scaled objective f at x, from the moment residuals gradient() left for x. */
static double objective(const hq_horizon *h, const double *x)
{
  const int N = h->N, m = h->m;
  double f = 0;
  for (int k = 0; k < N; k++)
    for (int i = 0; i < m; i++) {
      double t = x[(size_t)k * m + i] - h->ud[i];
      f += h->w2[i] * t * t;
      if (k > 0) {
        double dlt = x[(size_t)k * m + i] - x[(size_t)(k - 1) * m + i];
        f += h->sm * dlt * dlt;
      }
    }
  for (int c = 0; c < N * HQ_ALLOC_NAXES; c++) f += h->mr[c] * h->mr[c];
  return 0.5 * f;
}

/* y = K v, K the augmented system (horizon_internal.h) for the present weights, from its parts */
static void mul_K(const hq_horizon *h, const double *v, double *y)
{
  const int N = h->N, m = h->m, b = 2 * m + HQ_ALLOC_NAXES, L = 0, U = HQ_ALLOC_NAXES, Y = HQ_ALLOC_NAXES + m;
  for (int k = 0; k < N; k++) {
    const double *vk = v + (size_t)k * b, *vp = vk - b;
    double *yk = y + (size_t)k * b;
    for (int i = 0; i < m; i++) {
      double acc = h->hd[(size_t)k * m + i] * vk[U + i];
      for (int a = 0; a < HQ_ALLOC_NAXES; a++) acc += h->cm[a * m + i] * vk[L + a];
      if (k > 0) acc += vk[Y + i];
      if (k + 1 < N) acc -= vk[b + Y + i];
      yk[U + i] = acc;
    }
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
      double acc = -vk[L + a];
      for (int i = 0; i < m; i++) acc += h->cm[a * m + i] * vk[U + i];
      yk[L + a] = acc;
    }
    for (int i = 0; i < m; i++) {
      const double yv = vk[Y + i];
      yk[Y + i] = k > 0 ? vk[U + i] - vp[U + i] - h->hy[(size_t)k * m + i] * yv : -yv;
    }
  }
}

/* The Newton direction (dx, ds, dz) for r_c = s z + (corr: dsa dza) - sigma_mu, with the
 * factorisation done. */
static hq_status direction(hq_horizon *h, double sigma_mu, int corr, hq_diag *d)
{
  const int n = h->n, m = h->m, b = 2 * m + HQ_ALLOC_NAXES, na = h->na;
  for (int c = 0; c < NG * n; c++) {
    if (h->z[c] == 0) { h->t[c] = 0; continue; } /* the rate rows at k = 0 */
    double rc = h->s[c] * h->z[c] + (corr ? h->dsa[c] * h->dza[c] : 0) - sigma_mu;
    h->t[c] = -(h->z[c] * h->rp[c] - rc) / h->s[c];
  }
  for (int j = 0; j < n; j++) h->dx[j] = -h->rd[j];
  add_Gt(h, h->t, h->dx); /* -r_d - G' t */
  memset(h->rhs, 0, (size_t)na * sizeof *h->rhs);
  for (int j = 0; j < n; j++) h->rhs[(size_t)(j / m) * b + HQ_ALLOC_NAXES + j % m] = h->dx[j];
  memcpy(h->sol, h->rhs, (size_t)na * sizeof *h->sol);
  hq_status st = h->kkt->ops->solve(h->kkt, h->sol, d);
  if (st) return st;
  /* iterative refinement against the product of the parts, while it gains */
  double last = INFINITY;
  for (int r = 0; r < HQ_HORIZON_REFINE; r++) {
    mul_K(h, h->sol, h->res);
    double rn = 0;
    for (int c = 0; c < na; c++) h->cor[c] = h->rhs[c] - h->res[c], rn = fmax(rn, fabs(h->cor[c]));
    if (!(rn < 0.5 * last) || rn == 0) break;
    last = rn;
    if ((st = h->kkt->ops->solve(h->kkt, h->cor, d))) return st;
    for (int c = 0; c < na; c++) h->sol[c] += h->cor[c];
  }
  for (int j = 0; j < n; j++) h->dx[j] = h->sol[(size_t)(j / m) * b + HQ_ALLOC_NAXES + j % m];
  mul_G(h, h->dx, h->gdx);
  for (int c = 0; c < NG * n; c++) {
    if (h->z[c] == 0) { h->ds[c] = h->dz[c] = 0; continue; }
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

/* the problem's scaled data into the workspace: weights, bounds, the moment rows */
static void prepare(hq_horizon *h, const hq_horizon_problem *p)
{
  const int N = h->N, m = h->m;
  const double gamma = p->gamma > 0 ? p->gamma : HQ_ALLOC_GAMMA_DEFAULT;
  double pmax = 0;
  for (int i = 0; i < m; i++) {
    double w = p->wu ? p->wu[i] : 1, acc = w * w + 2 * p->smooth;
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
      double t = (p->wv ? p->wv[a] : 1) * p->B[a * m + i];
      acc += gamma * t * t;
    }
    pmax = fmax(pmax, acc);
  }
  h->fs = 1 / pmax;
  h->sm = h->fs * p->smooth;
  const double sg = sqrt(h->fs * gamma);
  for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
    h->swv[a] = sg * (p->wv ? p->wv[a] : 1);
    for (int i = 0; i < m; i++) h->cm[a * m + i] = h->swv[a] * p->B[a * m + i];
  }
  for (int i = 0; i < m; i++) {
    double w = p->wu ? p->wu[i] : 1;
    h->w2[i] = h->fs * w * w;
    h->ud[i] = p->ud ? p->ud[i] : 0;
    h->rdt[i] = p->rate[i] * p->dt;
  }
  for (int k = 0; k < N; k++)
    for (int i = 0; i < m; i++) {
      double lo = p->umin[i], hi = p->umax[i];
      if (k == 0 && p->uprev) lo = fmax(lo, p->uprev[i] - h->rdt[i]), hi = fmin(hi, p->uprev[i] + h->rdt[i]);
      h->lo[(size_t)k * m + i] = lo, h->hi[(size_t)k * m + i] = hi;
    }
}

/* the right-hand sides h of G x <= h */
static double bound_of(const hq_horizon *h, int g, int j)
{
  return g == 0 ? h->hi[j] : g == 1 ? -h->lo[j] : h->rdt[j % h->m];
}

hq_status hq_horizon_solve(hq_horizon *h, const hq_horizon_problem *p, double *u, hq_horizon_info *info, hq_diag *d)
{
  hq_status st = hq_horizon_check(h, p, d);
  if (st) return st;
  const int m = h->m, n = h->n;
  const double tol = p->tol > 0 ? p->tol : HQ_HORIZON_TOL_DEFAULT;
  const int max_iter = p->max_iter > 0 ? p->max_iter : HQ_HORIZON_ITER_DEFAULT;
  const int nc = 2 * n + 2 * (n - m);
  prepare(h, p);
  double hnorm = 0;
  for (int j = 0; j < n; j++) hnorm = fmax(hnorm, fmax(fabs(h->lo[j]), fabs(h->hi[j])));
  for (int i = 0; i < m; i++) hnorm = fmax(hnorm, h->rdt[i]);

  /* strictly interior start: every step at the middle of step 0's box, z on the central path */
  for (int j = 0; j < n; j++) h->x[j] = 0.5 * (h->lo[j % m] + h->hi[j % m]);
  mul_G(h, h->x, h->gdx);
  double smean = 0;
  for (int g = 0; g < NG; g++)
    for (int j = 0; j < n; j++) {
      size_t c = (size_t)g * n + j;
      h->s[c] = g < 2 || j >= m ? bound_of(h, g, j) - h->gdx[c] : 1;
      if (g < 2 || j >= m) smean += h->s[c];
    }
  smean /= nc;
  gradient(h, p, h->x, h->g);
  double g0 = 0;
  for (int j = 0; j < n; j++) g0 = fmax(g0, fabs(h->g[j]));
  const double mu0 = fmax(g0, 1e-3) * smean;
  for (int g = 0; g < NG; g++)
    for (int j = 0; j < n; j++) {
      size_t c = (size_t)g * n + j;
      h->z[c] = g < 2 || j >= m ? mu0 / h->s[c] : 0;
    }

  int iter = 0, converged = 0, since_best = 0;
  double gap = 0, best = INFINITY, best_gap = 0;
  while (1) {
    /* residuals */
    gradient(h, p, h->x, h->g);
    const double f = objective(h, h->x);
    for (int j = 0; j < n; j++) h->rd[j] = h->g[j];
    add_Gt(h, h->z, h->rd);
    mul_G(h, h->x, h->rp);
    double rpn = 0;
    gap = 0;
    for (int g = 0; g < NG; g++)
      for (int j = 0; j < n; j++) {
        size_t c = (size_t)g * n + j;
        if (g >= 2 && j < m) { h->rp[c] = 0; continue; }
        h->rp[c] += h->s[c] - bound_of(h, g, j);
        rpn = fmax(rpn, fabs(h->rp[c]));
        gap += h->s[c] * h->z[c];
      }
    if (iter >= max_iter) break;
    /* the system: H = the scaled W_u^2 plus the position bounds' barrier weights, Y = 1 / (the
     * rate bounds' weights + the smoothness) */
    for (int j = 0; j < n; j++) h->hd[j] = h->w2[j % m] + h->z[j] / h->s[j] + h->z[n + j] / h->s[n + j];
    for (int j = m; j < n; j++) h->hy[j] = 1 / (h->z[2 * n + j] / h->s[2 * n + j] + h->z[3 * n + j] / h->s[3 * n + j] + h->sm);
    if ((st = h->kkt->ops->factor(h->kkt, h->hd, h->hy, h->cm, d))) break;
    /* predictor: the Newton step to the optimum itself; how far it moves the deflections is the
     * distance left, in rad, and with the feasibility and the gap the stopping test */
    if ((st = direction(h, 0, 0, d))) break;
    double aa = max_step(h), mu = gap / nc, mua = 0, dxn = 0;
    for (int j = 0; j < n; j++) dxn = fmax(dxn, fabs(h->dx[j]));
    const double merit = fmax(fmax(rpn, dxn) / (1 + hnorm), gap / (1 + fabs(f)));
    if (merit <= tol) { /* converged: take the predictor as far as it stays inside */
      double a = fmin(1, HQ_HORIZON_TAU * aa);
      for (int j = 0; j < n; j++) h->x[j] += a * h->dx[j];
      for (int c = 0; c < NG * n; c++) h->s[c] += a * h->ds[c], h->z[c] += a * h->dz[c];
      gap = 0;
      for (int c = 0; c < NG * n; c++) gap += h->s[c] * h->z[c];
      converged = 1;
      break;
    }
    if (merit < best) {
      best = merit, best_gap = gap, since_best = 0;
      memcpy(h->xb, h->x, (size_t)n * sizeof(double));
    } else if (gap <= tol * (1 + fabs(f)) && ++since_best >= HQ_HORIZON_STALL)
      break; /* complementarity met, and no better point: rounding has taken over the steps */
    iter++;
    for (int c = 0; c < NG * n; c++) mua += (h->s[c] + aa * h->ds[c]) * (h->z[c] + aa * h->dz[c]);
    mua /= nc;
    double ratio = mu > 0 ? fmax(0, mua / mu) : 0, sigma = ratio >= 1 ? 1 : ratio * ratio * ratio;
    memcpy(h->dsa, h->ds, (size_t)NG * n * sizeof(double));
    memcpy(h->dza, h->dz, (size_t)NG * n * sizeof(double));
    /* corrector */
    if ((st = direction(h, sigma * mu, 1, d))) break;
    double a = fmin(1, HQ_HORIZON_TAU * max_step(h));
    for (int j = 0; j < n; j++) h->x[j] += a * h->dx[j];
    for (int c = 0; c < NG * n; c++) h->s[c] += a * h->ds[c], h->z[c] += a * h->dz[c];
  }

  if (!converged && !st && iter > 0) { /* the best iterate met */
    memcpy(h->x, h->xb, (size_t)n * sizeof(double));
    gap = best_gap;
    converged = best <= HQ_HORIZON_ROUNDING * tol; /* where rounding stopped it */
  }
  /* the iterates are strictly inside in s; x itself within rounding of r_p: clip to the box */
  for (int j = 0; j < n; j++) h->x[j] = fmin(h->hi[j], fmax(h->lo[j], h->x[j]));
  memcpy(u, h->x, (size_t)n * sizeof *u);
  if (info) {
    gradient(h, p, u, h->g);
    info->iterations = iter;
    info->converged = converged;
    info->cost = 2 * objective(h, u) / h->fs;
    info->gap = gap / h->fs;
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
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0,
                       "horizon allocation: not converged to %g in %d interior-point iterations (best merit %g)", tol, iter, best);
  return HQ_OK;
}
