/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Weighted least-squares control allocation by the active set (Härkegård, IEEE CDC 2002,
 * section 4; the algorithm of allocation.h):
 *
 *   u feasible, W its working set (surfaces held on a bound)
 *   repeat
 *     u_opt = the optimum over the free surfaces with the held ones where they are
 *     if u_opt is within the box: u = u_opt; the multipliers of the held surfaces
 *        lambda_i = -W_i g_i, g = W_u^2 (u - u_d) + gamma B' W_v^2 (B u - v) (half the gradient);
 *        all >= 0: optimal; else release the most negative one (per unit of W_u u_i)
 *     else: step from u towards u_opt as far as the box allows; the surface that stops the
 *        step joins W on the bound it met.
 *
 * A surface whose box is a point (umin = umax) is held from the start and never released. A
 * surface released and at once stopped by the same bound with no step taken (its multiplier
 * negative by rounding only, in a degenerate case) is kept held until a step is taken: no
 * cycling. */
#include <math.h>
#include <string.h>

#include "allocation_internal.h"

/* The multipliers per unit of W_u u_i of the held surfaces, lambda_i = -W_i g_i / wu_i with
 * g_i / wu_i = wu_i (u_i - u_d,i) + c_i' rho, c_i = s W_v B_i / wu_i and rho = s W_v (B u - v) as
 * the free problem gave it (accurate at any gamma). The most negative one beyond its rounding
 * tolerance, or -1 when there is none (optimal). */
static int most_negative(const hq_alloc_problem *p, const hq_alloc_prepared *pp, const signed char *ws,
                         const signed char *keep, const double *u, const double rho[HQ_ALLOC_NAXES])
{
  const int m = p->m;
  int worst = -1;
  double wl = 0;
  for (int i = 0; i < m; i++) {
    if (!ws[i] || keep[i] || p->umin[i] == p->umax[i]) continue;
    double g = pp->wu[i] * (u[i] - pp->ud[i]), size = fabs(g);
    for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
      double t = pp->col[i][a] * rho[a];
      g += t;
      size += fabs(t);
    }
    double lambda = -ws[i] * g;
    if (lambda < -1e-11 * size && (worst < 0 || lambda < wl)) { worst = i; wl = lambda; }
  }
  return worst;
}

hq_status hq_alloc_wls(hq_allocator *al, const hq_alloc_problem *p, double *u_out, hq_alloc_info *info, hq_diag *d)
{
  hq_status st = hq_alloc_check(p, d);
  if (st) return st;
  if (!al || al->m != p->m)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: the allocator is for %d surfaces, the problem has %d",
                       al ? al->m : 0, p->m);
  const int m = p->m;
  hq_alloc_prepared pp;
  hq_alloc_prepare(p, &pp);
  const int max_iter = p->max_iter > 0 ? p->max_iter : HQ_ALLOC_ITER_DEFAULT;
  const double *lo = p->umin, *hi = p->umax;
  signed char ws[HQ_ALLOC_MAX], keep[HQ_ALLOC_MAX] = {0};
  int released = -1;
  double u[HQ_ALLOC_MAX], uopt[HQ_ALLOC_MAX];

  /* start: the held surfaces on their bounds, the others where they were (or u_d), in the box */
  for (int i = 0; i < m; i++) {
    ws[i] = al->warm ? al->ws[i] : 0;
    double u0 = al->warm && isfinite(al->u[i]) ? al->u[i] : pp.ud[i];
    if (lo[i] == hi[i]) ws[i] = 1;
    u[i] = ws[i] > 0 ? hi[i] : ws[i] < 0 ? lo[i] : u0 < lo[i] ? lo[i] : u0 > hi[i] ? hi[i] : u0;
  }

  int iter = 0, converged = 0;
  while (iter < max_iter) {
    int free[HQ_ALLOC_MAX], nf = 0;
    for (int i = 0; i < m; i++)
      if (!ws[i]) free[nf++] = i;
    iter++;
    hq_alloc_free_factors ff;
    hq_alloc_free_optimum(p, &pp, free, nf, u, uopt, &ff, 0);
    /* the step towards the free optimum, as far as the box allows */
    double alpha = 1;
    int block = -1;
    for (int j = 0; j < nf; j++) {
      int i = free[j];
      double step = uopt[i] - u[i];
      if (uopt[i] > hi[i] && step > 0) {
        double t = (hi[i] - u[i]) / step;
        if (t < alpha) { alpha = t; block = i; }
      } else if (uopt[i] < lo[i] && step < 0) {
        double t = (lo[i] - u[i]) / step;
        if (t < alpha) { alpha = t; block = i; }
      }
    }
    if (block < 0) {
      for (int j = 0; j < nf; j++) u[free[j]] = uopt[free[j]];
      double rho[HQ_ALLOC_NAXES];
      hq_alloc_free_residual(&ff, rho);
      int i = most_negative(p, &pp, ws, keep, u, rho);
      if (i < 0) { converged = 1; break; }
      ws[i] = 0;
      released = i;
    } else {
      if (alpha < 0) alpha = 0;
      for (int j = 0; j < nf; j++) {
        int i = free[j];
        double t = u[i] + alpha * (uopt[i] - u[i]);
        u[i] = t < lo[i] ? lo[i] : t > hi[i] ? hi[i] : t;
      }
      int side = uopt[block] > hi[block] ? 1 : -1;
      /* the surface just released wants back past the bound it left, with no step taken: its
       * multiplier was not negative but for rounding; it stays held until the set moves on */
      if (block == released && alpha == 0 && side == (u[block] >= hi[block] ? 1 : -1)) keep[block] = 1;
      else if (alpha > 0) memset(keep, 0, sizeof keep);
      released = -1;
      ws[block] = (signed char)side;
      u[block] = side > 0 ? hi[block] : lo[block];
    }
  }

  memcpy(u_out, u, (size_t)m * sizeof *u);
  memcpy(al->ws, ws, (size_t)m);
  memcpy(al->u, u, (size_t)m * sizeof *u);
  al->warm = 1;
  if (info) {
    info->iterations = iter;
    info->converged = converged;
    info->nsaturated = 0;
    for (int i = 0; i < m; i++) info->nsaturated += u[i] <= lo[i] || u[i] >= hi[i];
    hq_alloc_residual(p, u, info->residual);
  }
  if (!converged)
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "allocation (WLS): no optimum in %d active-set iterations", max_iter);
  return HQ_OK;
}
