/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Allocation over a whole manoeuvre (hqkit/allocation/horizon.h): ADMM with polishing, the
 * method of OSQP (B. Stellato, G. Banjac, P. Goulart, A. Bemporad, S. Boyd, "OSQP: an operator
 * splitting solver for quadratic programs", Math. Prog. Comp. 12, 2020, algorithm 1, sections
 * 3.4 (stopping), 5.2 (rho) and 4 (polishing)), written here from the paper, on
 *
 *   min 1/2 x' P x + q' x   subject to  l <= A x <= h,   A = [I; D],
 *
 * x = (u_0, .., u_{N-1}), the header's objective halved and scaled by fs (P's largest diagonal
 * entry 1 whatever gamma), D the rate rows u_k - u_k-1 (k >= 1; step 0's rate to uprev folded
 * into its box). Constraint rows: the boxes at index j = k m + i, the rate rows at n + j (j >=
 * m; the storage for j < m unused).
 *
 * Scaling: the deflections are solved for as x^ = x / S, S_i = 1 / sqrt(P_ii) per surface, so
 * that P^ = S P S has a unit diagonal; A keeps its form (each row holds one surface) with its
 * bounds divided by S_i: the equilibration of the paper's section 5.1 in closed form here.
 *
 * ADMM (alpha 1.6, sigma 1e-6): K = P^ + sigma I + rho A'A factorised once, again only when
 * rho moves by 5 or more (rho from the ratio of the residuals, the paper's 5.2, looked at every
 * 50 iterations); each iteration one solve with K and vector updates. Stop when the primal and
 * dual residuals are within tol (absolute and relative, on the scaled problem), then polish:
 * the constraints the iterate holds active (the paper's rule, from z and the sign of y) define
 * an equality-constrained QP, the stopped deflections eliminated, the rate rows equalities,
 * solved from the quasi-definite KKT system of horizon_internal.h regularised by 1e-9 and refined
 * against the exact one. The polished point is accepted only when it is a KKT point of the
 * whole problem: feasible (1e-13 rad) with multipliers of the right sign (to a wrong one that
 * would move it 1e-9 rad: its size over the least curvature, W_u^2); this proves it
 * the optimum (the QP is strictly convex). Otherwise the active set is corrected (violated
 * bounds added, wrong-signed ones dropped, a few rounds) and, failing that, ADMM goes on with a
 * tolerance 10 times tighter before the next polish. After three polishes (or max_iter) a
 * primal active-set method finishes from the ADMM iterate made feasible, each of its steps the
 * same KKT system: at gamma 1e5..1e6 ADMM approaches slowly along the directions B does not see
 * (their curvature is W_u^2, 1e-5 of the rest), so its active set there can be far off, and a
 * method that changes one bound at a time and always lowers the cost is the one sure to end.
 * A rate row between two stopped deflections
 * joined by other active rate rows would make the KKT system singular: it is left out and only
 * checked. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "horizon_internal.h"

#define HQ_HZ_SIGMA 1e-6   /* ADMM's proximal term */
#define HQ_HZ_ALPHA 1.6    /* over-relaxation */
#define HQ_HZ_RHO 0.1      /* the first rho */
#define HQ_HZ_CHECK 10     /* iterations between residual checks */
#define HQ_HZ_RHO_EVERY 50 /* iterations between looks at rho */
#define HQ_HZ_DELTA 1e-9   /* the polishing system's regularisation */
#define HQ_HZ_REFINE 12    /* refinement steps, at most */
#define HQ_HZ_ROUNDS 10    /* active-set corrections per polish */
#define HQ_HZ_FEAS 1e-13   /* a polished point's feasibility, rad */
#define HQ_HZ_DUAL 1e-9    /* a polished point's stationarity (scaled, relative to |q|) */
#define HQ_HZ_SIGN 1e-9    /* a wrong sign that moves the optimum this much (rad) is one */
#define HQ_HZ_POLISHES 3   /* polishes (at tol, tol / 10, tol / 100) before the active-set method */
#define HQ_HZ_ASM_STEPS 5000 /* the active-set method's steps, at most */
#define HQ_HZ_EQ 4         /* fix[j]: rate row j is an equality of the polishing system */

struct hq_horizon {
  int N, m, n, na, solver;
  hq_horizon_kkt *kkt;
  double fs, sm, rho, qn, sign;
  double w2[HQ_ALLOC_MAX], ud[HQ_ALLOC_MAX], rdt[HQ_ALLOC_MAX], sc[HQ_ALLOC_MAX], rh[HQ_ALLOC_MAX];
  double cm[HQ_ALLOC_NAXES * HQ_ALLOC_MAX]; /* sqrt(fs gamma) W_v B */
  double swv[HQ_ALLOC_NAXES];     /* sqrt(fs gamma) W_v */
  double blk[HQ_ALLOC_MAX * HQ_ALLOC_MAX], off[HQ_ALLOC_MAX]; /* K's parts */
  double *lo, *hi, *lh, *hh, *q, *g, *xh, *xt, *w, *x, *hd, *hy, *lam; /* n each */
  double *z, *y;                  /* 2 n each */
  double *mr;                     /* N x 3: sqrt(fs gamma) W_v (B u_k - v_k) */
  double *rhs, *sol, *res, *cor;  /* N (2 m + 3) each */
  signed char *act;               /* 2 n: -1 lower bound active, +1 upper, 0 neither */
  unsigned char *fix;             /* n: horizon_internal.h's flags, and HQ_HZ_EQ */
  int *cyc;                       /* n: for a rate row left out, the step of the stop it would close on */
};

void hq_horizon_free(hq_horizon *h)
{
  if (!h) return;
  if (h->kkt) h->kkt->ops->free(h->kkt);
  double **all[] = {&h->lo, &h->hi, &h->lh, &h->hh, &h->q, &h->g, &h->xh, &h->xt, &h->w, &h->x, &h->hd, &h->hy, &h->lam,
                    &h->z, &h->y, &h->mr, &h->rhs, &h->sol, &h->res, &h->cor};
  for (size_t i = 0; i < sizeof all / sizeof *all; i++) free(*all[i]);
  free(h->act), free(h->fix), free(h->cyc);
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
   * most 3 m + 4 entries each; the dense route's KKT matrix is (N (2 m + 3))^2 doubles */
  if ((double)N * (2 * m + HQ_ALLOC_NAXES) * (3.0 * m + 4) > 2e9 ||
      (solver == HQ_HORIZON_DENSE && (double)N * (2 * m + HQ_ALLOC_NAXES) > 46000)) {
    hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "horizon allocation: %d steps x %d surfaces is too large for the %s route", N, m,
                solver == HQ_HORIZON_DENSE ? "dense" : "sparse");
    return NULL;
  }
  hq_horizon *h = calloc(1, sizeof *h);
  if (!h) { hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "horizon allocation: out of memory"); return NULL; }
  h->N = N, h->m = m, h->n = N * m, h->na = N * (2 * m + HQ_ALLOC_NAXES), h->solver = solver;
  const size_t n = (size_t)h->n, na = (size_t)h->na;
  double **vn[] = {&h->lo, &h->hi, &h->lh, &h->hh, &h->q, &h->g, &h->xh, &h->xt, &h->w, &h->x, &h->hd, &h->hy, &h->lam};
  double **va[] = {&h->rhs, &h->sol, &h->res, &h->cor};
  int ok = (h->mr = calloc((size_t)N * HQ_ALLOC_NAXES, sizeof(double))) != NULL;
  ok &= (h->z = calloc(2 * n, sizeof(double))) != NULL && (h->y = calloc(2 * n, sizeof(double))) != NULL;
  ok &= (h->act = calloc(2 * n, 1)) != NULL && (h->fix = calloc(n, 1)) != NULL && (h->cyc = calloc(n, sizeof(int))) != NULL;
  for (size_t i = 0; i < sizeof vn / sizeof *vn; i++) ok &= (*vn[i] = calloc(n, sizeof(double))) != NULL;
  for (size_t i = 0; i < sizeof va / sizeof *va; i++) ok &= (*va[i] = calloc(na, sizeof(double))) != NULL;
  if (!ok) {
    hq_horizon_free(h);
    hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "horizon allocation: out of memory (%d steps x %d surfaces)", N, m);
    return NULL;
  }
  h->kkt = solver == HQ_HORIZON_SPARSE ? hq_horizon_sparse_alloc(N, m, d) : hq_horizon_dense_alloc(N, m, d);
  if (!h->kkt) { hq_horizon_free(h); return NULL; }
  return h;
}

static const char *const axis_name[HQ_ALLOC_NAXES] = {"roll", "pitch", "yaw"};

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

/* g = P x + q (the gradient of the scaled objective), the moment residuals into h->mr first;
 * q is never formed (at gamma 1e6 it is the difference of large numbers) */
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

/* the problem's scaled data into the workspace: weights, bounds, the moment rows, the
 * deflections' scales */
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
    double pii = h->w2[i] + (N > 1 ? 2 * h->sm : 0);
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) pii += h->cm[a * m + i] * h->cm[a * m + i];
    h->sc[i] = 1 / sqrt(pii);
    h->rh[i] = h->rdt[i] / h->sc[i];
  }
  for (int k = 0; k < N; k++)
    for (int i = 0; i < m; i++) {
      double lo = p->umin[i], hi = p->umax[i];
      if (k == 0 && p->uprev) lo = fmax(lo, p->uprev[i] - h->rdt[i]), hi = fmin(hi, p->uprev[i] + h->rdt[i]);
      const size_t j = (size_t)k * m + i;
      h->lo[j] = lo, h->hi[j] = hi, h->lh[j] = lo / h->sc[i], h->hh[j] = hi / h->sc[i];
    }
}

/* K's parts for the present rho: the scaled step block S (W_u^2 + C'C) S + (sigma + rho) I and
 * the rate rows' coupling rho + smooth S^2 */
static hq_status factor_admm(hq_horizon *h, hq_diag *d)
{
  const int m = h->m;
  for (int i = 0; i < m; i++) {
    for (int j = 0; j < m; j++) {
      double acc = i == j ? h->w2[i] : 0;
      for (int a = 0; a < HQ_ALLOC_NAXES; a++) acc += h->cm[a * m + i] * h->cm[a * m + j];
      h->blk[i * m + j] = h->sc[i] * acc * h->sc[j] + (i == j ? HQ_HZ_SIGMA + h->rho : 0);
    }
    h->off[i] = h->rho + h->sm * h->sc[i] * h->sc[i];
  }
  return h->kkt->ops->kfactor(h->kkt, h->blk, h->off, d);
}

/* g^ = P^ x^ + q^ = S g(S x^) (h->x receives S x^) */
static void gradient_hat(hq_horizon *h, const hq_horizon_problem *p, const double *xh, double *gh)
{
  const int n = h->n, m = h->m;
  for (int j = 0; j < n; j++) h->x[j] = h->sc[j % m] * xh[j];
  gradient(h, p, h->x, gh);
  for (int j = 0; j < n; j++) gh[j] *= h->sc[j % m];
}

/* y += A' w (w: 2 n, the rate rows at n + j) */
static void add_At(const hq_horizon *h, const double *w, double *y)
{
  const int n = h->n, m = h->m;
  for (int j = 0; j < n; j++) {
    y[j] += w[j];
    if (j >= m) y[j] += w[n + j], y[j - m] -= w[n + j];
  }
}

/* y = K v, the exact polishing KKT system (no regularisation) for the masks in h->fix */
static void mul_kkt(const hq_horizon *h, const double *v, double *y)
{
  const int N = h->N, m = h->m, b = 2 * m + HQ_ALLOC_NAXES, L = 0, U = HQ_ALLOC_NAXES, Y = HQ_ALLOC_NAXES + m;
  for (int k = 0; k < N; k++) {
    const double *vk = v + (size_t)k * b, *vp = vk - b;
    double *yk = y + (size_t)k * b;
    const size_t j0 = (size_t)k * m;
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
      double acc = -vk[L + a];
      for (int i = 0; i < m; i++)
        if (!(h->fix[j0 + i] & HQ_HZ_FIXED)) acc += h->cm[a * m + i] * vk[U + i];
      yk[L + a] = acc;
    }
    for (int i = 0; i < m; i++) {
      const size_t j = j0 + i;
      if (h->fix[j] & HQ_HZ_FIXED) { yk[U + i] = h->hd[j] * vk[U + i]; continue; }
      double acc = h->hd[j] * vk[U + i];
      for (int a = 0; a < HQ_ALLOC_NAXES; a++) acc += h->cm[a * m + i] * vk[L + a];
      if (k > 0 && (h->fix[j] & HQ_HZ_COUPLED)) acc += vk[Y + i];
      if (k + 1 < N && (h->fix[j + m] & HQ_HZ_COUPLED)) acc -= vk[b + Y + i];
      yk[U + i] = acc;
    }
    for (int i = 0; i < m; i++) {
      const size_t j = j0 + i;
      if (k == 0 || !(h->fix[j] & HQ_HZ_COUPLED)) { yk[Y + i] = -(k > 0 ? h->hy[j] : 1) * vk[Y + i]; continue; }
      double acc = h->fix[j] & HQ_HZ_EQ ? 0 : -h->hy[j] * vk[Y + i];
      if (!(h->fix[j] & HQ_HZ_FIXED)) acc += vk[U + i];
      if (!(h->fix[j - m] & HQ_HZ_FIXED)) acc -= vp[U + i];
      yk[Y + i] = acc;
    }
  }
}

/* The masks, factorisation, right-hand side and refined solution of the polishing system for
 * the active set h->act; the deflections into h->x, the rate rows' multipliers into h->lam.
 * HQ_OK, or the factorisation's failure. */
static hq_status polish_solve(hq_horizon *h, const hq_horizon_problem *p, hq_diag *d)
{
  const int N = h->N, m = h->m, n = h->n, b = 2 * m + HQ_ALLOC_NAXES, na = h->na;
  for (int j = 0; j < n; j++) {
    h->fix[j] = h->act[j] ? HQ_HZ_FIXED : 0;
    h->hd[j] = h->act[j] ? 1 : h->w2[j % m];
    h->hy[j] = 1;
  }
  /* a rate row that would join two stopped deflections through active rate rows is dependent:
   * left out of the system, its multiplier found afterwards (polish) */
  for (int j = 0; j < n; j++) h->cyc[j] = -1;
  for (int i = 0; i < m; i++) {
    int last = h->act[i] ? 0 : -1; /* the step of the present chain's last stop */
    for (int k = 1; k < N; k++) {
      const int j = k * m + i;
      if (!h->act[n + j]) { last = h->act[j] ? k : -1; continue; }
      if (last >= 0 && h->act[j]) h->cyc[j] = last;
      if (h->act[j]) last = k;
    }
  }
  for (int j = m; j < n; j++) {
    if (h->act[n + j] && h->cyc[j] < 0) h->fix[j] |= HQ_HZ_COUPLED | HQ_HZ_EQ, h->hy[j] = HQ_HZ_DELTA;
    else if (h->sm > 0) h->fix[j] |= HQ_HZ_COUPLED, h->hy[j] = 1 / h->sm;
  }
  hq_status st = h->kkt->ops->factor(h->kkt, h->hd, h->hy, h->cm, h->fix, d);
  if (st) return st;
  memset(h->rhs, 0, (size_t)na * sizeof *h->rhs);
  for (int k = 0; k < N; k++) {
    double *r = h->rhs + (size_t)k * b;
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) r[a] = h->swv[a] * p->v[3 * k + a];
    for (int i = 0; i < m; i++) {
      const int j = k * m + i;
      const double xb = h->act[j] > 0 ? h->hi[j] : h->lo[j];
      if (h->act[j]) {
        r[HQ_ALLOC_NAXES + i] = xb;
        for (int a = 0; a < HQ_ALLOC_NAXES; a++) r[a] -= h->cm[a * m + i] * xb;
      } else
        r[HQ_ALLOC_NAXES + i] = h->w2[i] * h->ud[i];
      if (k == 0 || !(h->fix[j] & HQ_HZ_COUPLED)) continue;
      double t = h->fix[j] & HQ_HZ_EQ ? h->act[n + j] * h->rdt[i] : 0;
      if (h->act[j]) t -= xb;
      if (h->act[j - m]) t += h->act[j - m] > 0 ? h->hi[j - m] : h->lo[j - m];
      r[HQ_ALLOC_NAXES + m + i] = t;
    }
  }
  memcpy(h->sol, h->rhs, (size_t)na * sizeof *h->sol);
  if ((st = h->kkt->ops->solve(h->kkt, h->sol, d))) return st;
  /* iterative refinement against the exact system, while it gains */
  double last = INFINITY;
  for (int r = 0; r < HQ_HZ_REFINE; r++) {
    mul_kkt(h, h->sol, h->res);
    double rn = 0;
    for (int c = 0; c < na; c++) h->cor[c] = h->rhs[c] - h->res[c], rn = fmax(rn, fabs(h->cor[c]));
    if (!(rn < 0.9 * last) || rn == 0) break;
    last = rn;
    if ((st = h->kkt->ops->solve(h->kkt, h->cor, d))) return st;
    for (int c = 0; c < na; c++) h->sol[c] += h->cor[c];
  }
  for (int j = 0; j < n; j++) {
    const size_t o = (size_t)(j / m) * b;
    h->x[j] = h->act[j] ? (h->act[j] > 0 ? h->hi[j] : h->lo[j]) : h->sol[o + HQ_ALLOC_NAXES + j % m];
    h->lam[j] = 0;
  }
  for (int j = m; j < n; j++)
    if (h->fix[j] & HQ_HZ_EQ) h->lam[j] = h->sol[(size_t)(j / m) * b + HQ_ALLOC_NAXES + m + j % m] - h->sm * (h->x[j] - h->x[j - m]);
  return HQ_OK;
}

/* A left-out rate row closes a cycle stop - rate rows - stop: its multipliers are those
 * found plus any t along the cycle (the stops' take -t at one end, +t at the other); t is
 * the one nearest 0 that gives every one its sign, if there is one. */
static void cycle_multipliers(hq_horizon *h)
{
  const int n = h->n, m = h->m;
  for (int j = m; j < n; j++) {
    if (h->cyc[j] < 0) continue;
    const int i = j % m, a = h->cyc[j] * m + i;
    double tlo = -INFINITY, thi = INFINITY;
    for (int r = a + m; r <= j; r += m)
      if (h->act[n + r] > 0) tlo = fmax(tlo, -h->lam[r]);
      else thi = fmin(thi, -h->lam[r]);
    const double mua = -(h->g[a] + h->lam[a] - h->lam[a + m]), mub = -(h->g[j] + h->lam[j] - (j + m < n ? h->lam[j + m] : 0));
    if (h->act[a] > 0) tlo = fmax(tlo, -mua);
    else thi = fmin(thi, -mua);
    if (h->act[j] > 0) thi = fmin(thi, mub);
    else tlo = fmax(tlo, mub);
    const double t = tlo <= thi ? fmin(thi, fmax(tlo, 0)) : 0.5 * (tlo + thi);
    for (int r = a + m; r <= j; r += m) h->lam[r] += t;
  }
}

/* Polish (above) from the active set in h->act: 1 when h->x is a KKT point of the whole
 * problem, 0 when not found in HQ_HZ_ROUNDS corrections; *kkt the largest stationarity or
 * sign error of the last one. */
static int polish(hq_horizon *h, const hq_horizon_problem *p, double *kkt, hq_diag *d)
{
  const int n = h->n, m = h->m;
  const double dual = HQ_HZ_DUAL * fmax(1, h->qn), sign = h->sign;
  for (int round = 0; round < HQ_HZ_ROUNDS; round++) {
    if (polish_solve(h, p, d)) return 0;
    gradient(h, p, h->x, h->g);
    cycle_multipliers(h);
    /* the largest wrong sign first: the stops and rate rows whose multipliers are off by a tenth
     * of it or more are dropped this round (the smaller ones may come right with them) */
    double wrong = 0;
    for (int j = 0; j < n; j++) {
      if (h->act[j]) wrong = fmax(wrong, h->act[j] * (h->g[j] + h->lam[j] - (j + m < n ? h->lam[j + m] : 0)));
      if (j >= m && h->act[n + j]) wrong = fmax(wrong, -h->act[n + j] * h->lam[j]);
    }
    const double drop = fmax(sign, 0.1 * wrong);
    double worst = 0;
    int changed = 0;
    for (int j = 0; j < n; j++) {
      const double r = h->g[j] + h->lam[j] - (j + m < n ? h->lam[j + m] : 0);
      if (!h->act[j]) {
        worst = fmax(worst, fabs(r));
        if (h->x[j] > h->hi[j] + HQ_HZ_FEAS) h->act[j] = 1, changed = 1;
        else if (h->x[j] < h->lo[j] - HQ_HZ_FEAS) h->act[j] = -1, changed = 1;
      } else if (h->act[j] * -r < -sign) { /* the stop's multiplier -r has the wrong sign */
        worst = fmax(worst, fabs(r));
        if (h->act[j] * -r <= -drop) h->act[j] = 0, changed = 1;
      }
    }
    for (int j = m; j < n; j++) {
      const int i = j % m;
      const double dlt = h->x[j] - h->x[j - m];
      if (h->cyc[j] >= 0 && fabs(dlt - h->act[n + j] * h->rdt[i]) > HQ_HZ_FEAS) /* the cycle does not close: free a stop */
        h->act[j] = 0, changed = 1;
      else if (!h->act[n + j]) {
        if (dlt > h->rdt[i] + HQ_HZ_FEAS) h->act[n + j] = 1, changed = 1;
        else if (dlt < -h->rdt[i] - HQ_HZ_FEAS) h->act[n + j] = -1, changed = 1;
      } else if (h->act[n + j] * h->lam[j] < -sign) {
        worst = fmax(worst, fabs(h->lam[j]));
        if (h->act[n + j] * h->lam[j] <= -drop) h->act[n + j] = 0, changed = 1;
      }
    }
    *kkt = worst;
    if (worst > fmax(dual, sign) && !changed) return 0; /* not a rounding of the active set: numerics */
    if (!changed) return 1;
  }
  return 0;
}

/* The primal active-set method (J. Nocedal, S. J. Wright, "Numerical optimization", 2nd ed.,
 * 2006, algorithm 16.3) from the ADMM iterate made feasible (each step clipped to its box and to
 * its rate from the step before), its working set the bounds met there; each iteration the
 * polishing system for the working set. For where polishing's corrections do not find the
 * active set: at gamma 1e5..1e6 ADMM approaches slowly along the directions B does not see (their
 * curvature is W_u^2, 1e-5 of the rest), and its iterate's active set can be far off. 1 when
 * the optimum was found within max_steps. */
static int active_set_method(hq_horizon *h, const hq_horizon_problem *p, int max_steps, int *steps, double *kkt, hq_diag *d)
{
  const int N = h->N, m = h->m, n = h->n;
  const double dual = HQ_HZ_DUAL * fmax(1, h->qn);
  double *xc = h->w; /* the iterate, feasible */
  for (int k = 0; k < N; k++)
    for (int i = 0; i < m; i++) {
      const int j = k * m + i;
      double lo = h->lo[j], hi = h->hi[j];
      if (k > 0) lo = fmax(lo, xc[j - m] - h->rdt[i]), hi = fmin(hi, xc[j - m] + h->rdt[i]);
      xc[j] = fmin(hi, fmax(lo, h->sc[i] * h->xh[j]));
      h->act[j] = xc[j] == h->hi[j] ? 1 : xc[j] == h->lo[j] ? -1 : 0;
      h->act[n + j] = 0;
      if (k > 0) {
        const double dlt = xc[j] - xc[j - m];
        h->act[n + j] = fabs(dlt - h->rdt[i]) <= 1e-15 ? 1 : fabs(dlt + h->rdt[i]) <= 1e-15 ? -1 : 0;
      }
    }
  for (*steps = 0; *steps < max_steps; ++*steps) {
    if (polish_solve(h, p, d)) return 0;
    double pmax = 0;
    for (int j = 0; j < n; j++) pmax = fmax(pmax, fabs(h->x[j] - xc[j]));
    if (pmax <= HQ_HZ_FEAS) { /* xc minimises over the working set: the multipliers' signs */
      gradient(h, p, h->x, h->g);
      cycle_multipliers(h);
      double wrong = h->sign, st = 0;
      int c = -1;
      for (int j = 0; j < n; j++) {
        const double r = h->g[j] + h->lam[j] - (j + m < n ? h->lam[j + m] : 0);
        if (!h->act[j]) st = fmax(st, fabs(r));
        else if (h->act[j] * r > wrong) wrong = h->act[j] * r, c = j;
        if (j >= m && h->act[n + j] && -h->act[n + j] * h->lam[j] > wrong) wrong = -h->act[n + j] * h->lam[j], c = n + j;
      }
      *kkt = st;
      if (c < 0) return st <= dual;
      h->act[c] = 0;
      continue;
    }
    /* towards the working set's minimiser, to the first bound it meets */
    double alpha = 1;
    int block = -1, side = 0;
    for (int j = 0; j < n; j++) {
      const double pj = h->x[j] - xc[j];
      if (!h->act[j] && pj != 0) {
        const double t = pj > 0 ? (h->hi[j] - xc[j]) / pj : (h->lo[j] - xc[j]) / pj;
        if (t < alpha) alpha = fmax(t, 0), block = j, side = pj > 0 ? 1 : -1;
      }
      if (j >= m && !h->act[n + j]) {
        const double dp = pj - (h->x[j - m] - xc[j - m]), dx = xc[j] - xc[j - m], r = h->rdt[j % m];
        if (dp == 0) continue;
        const double t = dp > 0 ? (r - dx) / dp : (-r - dx) / dp;
        if (t < alpha) alpha = fmax(t, 0), block = n + j, side = dp > 0 ? 1 : -1;
      }
    }
    for (int j = 0; j < n; j++) xc[j] += alpha * (h->x[j] - xc[j]);
    if (block >= 0) {
      h->act[block] = (signed char)side;
      if (block < n) xc[block] = side > 0 ? h->hi[block] : h->lo[block];
    }
  }
  return 0;
}

/* The active set of the ADMM iterate (the paper's rule: a bound within the dual's reach) */
static void active_set(hq_horizon *h)
{
  const int n = h->n, m = h->m;
  for (int j = 0; j < n; j++) {
    h->act[j] = h->z[j] - h->lh[j] < -h->y[j] ? -1 : h->hh[j] - h->z[j] < h->y[j] ? 1 : 0;
    if (j < m) { h->act[n + j] = 0; continue; }
    const double r = h->rh[j % m], zr = h->z[n + j], yr = h->y[n + j];
    h->act[n + j] = zr + r < -yr ? -1 : r - zr < yr ? 1 : 0;
  }
}

hq_status hq_horizon_solve(hq_horizon *h, const hq_horizon_problem *p, double *u, hq_horizon_info *info, hq_diag *d)
{
  hq_status st = hq_horizon_check(h, p, d);
  if (st) return st;
  const int m = h->m, n = h->n;
  double tol = p->tol > 0 ? p->tol : HQ_HORIZON_TOL_DEFAULT;
  const int max_iter = p->max_iter > 0 ? p->max_iter : HQ_HORIZON_ITER_DEFAULT;
  prepare(h, p);
  /* q^ = S q, from the gradient at 0 */
  memset(h->xh, 0, (size_t)n * sizeof *h->xh);
  gradient_hat(h, p, h->xh, h->q);
  h->qn = 0;
  for (int j = 0; j < n; j++) h->qn = fmax(h->qn, fabs(h->q[j] / h->sc[j % m]));
  /* a multiplier mu of the wrong sign moves the optimum by about mu / (the least curvature, the
   * least of W_u^2 scaled): that to HQ_HZ_SIGN rad, but not below the multipliers' rounding */
  double w2min = INFINITY;
  for (int i = 0; i < m; i++) w2min = fmin(w2min, h->w2[i]);
  h->sign = fmax(HQ_HZ_SIGN * w2min, 1e-14 * fmax(1, h->qn));
  h->rho = HQ_HZ_RHO;
  int nfact = 1, iter = 0, polished = 0, npolish = 0, asm_steps = 0;
  double kkt = INFINITY;
  if ((st = factor_admm(h, d))) goto out;
  /* start: every step at the middle of step 0's box (feasible: no rate used), no multipliers */
  for (int j = 0; j < n; j++) h->xh[j] = 0.5 * (h->lh[j % m] + h->hh[j % m]);
  for (int j = 0; j < n; j++) h->z[j] = h->xh[j], h->z[n + j] = 0, h->y[j] = h->y[n + j] = 0;
  const double rho_min = 1e-6, rho_max = 1e6, al = HQ_HZ_ALPHA;
  while (iter < max_iter) {
    iter++;
    /* x~ = K^-1 (sigma x - q + A' (rho z - y)) */
    for (int j = 0; j < n; j++) h->w[j] = HQ_HZ_SIGMA * h->xh[j] - h->q[j];
    for (int j = 0; j < n; j++) {
      h->w[j] += h->rho * h->z[j] - h->y[j];
      if (j >= m) {
        const double t = h->rho * h->z[n + j] - h->y[n + j];
        h->w[j] += t, h->w[j - m] -= t;
      }
    }
    memcpy(h->xt, h->w, (size_t)n * sizeof *h->xt);
    if ((st = h->kkt->ops->ksolve(h->kkt, h->xt, d))) goto out;
    /* z and y from z~ = A x~, relaxed */
    for (int c = 0; c < 2 * n; c++) {
      const int j = c < n ? c : c - n;
      if (c >= n && j < m) continue;
      const double zt = c < n ? h->xt[j] : h->xt[j] - h->xt[j - m];
      const double lo = c < n ? h->lh[j] : -h->rh[j % m], hi = c < n ? h->hh[j] : h->rh[j % m];
      const double zr = al * zt + (1 - al) * h->z[c];
      const double zn = fmin(hi, fmax(lo, zr + h->y[c] / h->rho));
      h->y[c] += h->rho * (zr - zn);
      h->z[c] = zn;
    }
    for (int j = 0; j < n; j++) h->xh[j] = al * h->xt[j] + (1 - al) * h->xh[j];
    if (iter % HQ_HZ_CHECK && iter < max_iter) continue;
    /* residuals: primal |A x - z|, dual |P x + q + A' y| */
    double rp = 0, axn = 0, zn = 0, rd = 0, pxn = 0, aty = 0, qn = 0;
    for (int c = 0; c < 2 * n; c++) {
      const int j = c < n ? c : c - n;
      if (c >= n && j < m) continue;
      const double ax = c < n ? h->xh[j] : h->xh[j] - h->xh[j - m];
      rp = fmax(rp, fabs(ax - h->z[c])), axn = fmax(axn, fabs(ax)), zn = fmax(zn, fabs(h->z[c]));
    }
    gradient_hat(h, p, h->xh, h->g);
    memset(h->w, 0, (size_t)n * sizeof *h->w);
    add_At(h, h->y, h->w);
    for (int j = 0; j < n; j++) {
      rd = fmax(rd, fabs(h->g[j] + h->w[j])), pxn = fmax(pxn, fabs(h->g[j] - h->q[j]));
      aty = fmax(aty, fabs(h->w[j])), qn = fmax(qn, fabs(h->q[j]));
    }
    const double ep = tol * (1 + fmax(axn, zn)), ed = tol * (1 + fmax(pxn, fmax(aty, qn)));
    if (rp <= ep && rd <= ed) {
      active_set(h);
      npolish++;
      if (polish(h, p, &kkt, d)) { polished = 1; break; }
      if (npolish >= HQ_HZ_POLISHES) break; /* the active-set method from here */
      tol *= 0.1; /* a closer iterate's active set next time */
    }
    if (iter % HQ_HZ_RHO_EVERY == 0 && rp > 0 && rd > 0) {
      const double pr = rp / fmax(fmax(axn, zn), 1e-30), du = rd / fmax(fmax(pxn, fmax(aty, qn)), 1e-30);
      const double rn = fmin(rho_max, fmax(rho_min, h->rho * sqrt(pr / du)));
      if (rn > 5 * h->rho || rn < 0.2 * h->rho) {
        h->rho = rn;
        nfact++;
        if ((st = factor_admm(h, d))) goto out;
      }
    }
  }
  if (!polished && !st) {
    polished = active_set_method(h, p, HQ_HZ_ASM_STEPS, &asm_steps, &kkt, d);
    npolish += asm_steps;
  }
  if (!polished)
    for (int j = 0; j < n; j++) h->x[j] = h->sc[j % m] * h->xh[j];
out:
  if (st) for (int j = 0; j < n; j++) h->x[j] = h->sc[j % m] * h->xh[j];
  /* the polished point is on its stops exactly and within the rest to 1e-13; ADMM's within tol */
  for (int j = 0; j < n; j++) u[j] = fmin(h->hi[j], fmax(h->lo[j], h->x[j]));
  if (info) {
    gradient(h, p, u, h->g);
    info->iterations = iter;
    info->factorisations = nfact;
    info->polishes = npolish;
    info->converged = polished;
    info->cost = 2 * objective(h, u) / h->fs;
    info->kkt = kkt / h->fs;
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
  if (!polished)
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0,
                       "horizon allocation: no polished optimum in %d ADMM iterations (%d polishes; the ADMM point returned)", iter,
                       npolish);
  return HQ_OK;
}
