/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The horizon allocation against references, on random manoeuvres (horizon_cases.h: 3 axes, 4 to
 * 12 surfaces, demands within and beyond the attainable set, rate limits from slack to binding,
 * with and without the previous deflections, some with the smoothness term, gamma 1e2 to 1e6):
 *  1. the sparse route (CHOLMOD) against the dense one (LAPACK's Cholesky and pivoted LDL' of the
 *     same systems), 5 to 30 steps (120 cases): both converge and agree within 1e-7 rad at every step;
 *  2. both against an independent active-set solve in long double (horizon_reference.h), 3 to 8
 *     steps of 4 to 7 surfaces: within 1e-7 rad, where the reference finds its optimum (it stops
 *     on dependent active constraints, and has been seen to end outside the bounds: those cases
 *     are counted and skipped, most must compare);
 *  3. every answer within its stops and rate limits (1e-12 rad) and the costs equal (1e-9). */
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "horizon_reference.h"

static const double gammas[] = {1e2, 1e3, 1e4, 1e5, 1e6};

/* case n's shape: rate scale (rad/s; 20 is slack, 0.5 binds often), demand reach, uprev, smooth */
static void make(horizon_case *c, int n, int N, int m)
{
  double rate = n % 3 == 0 ? 20 : n % 3 == 1 ? 2 : 0.5, reach = n % 4 == 3 ? 1.5 : n % 4 == 1 ? 1.1 : 0.7;
  horizon_case_make(c, N, m, rate, reach);
  c->gamma = gammas[(n / 3) % 5];
  c->smooth = n % 7 == 6 ? 10 : 0;
}

static double feasibility(const horizon_case *c, int with_uprev, const double *u)
{
  double worst = 0;
  for (int k = 0; k < c->N; k++)
    for (int i = 0; i < c->m; i++) {
      double x = u[k * c->m + i], prev = k > 0 ? u[(k - 1) * c->m + i] : with_uprev ? c->uprev[i] : x;
      worst = fmax(worst, fmax(x - c->hi[i], c->lo[i] - x));
      worst = fmax(worst, fabs(x - prev) - c->rate[i] * c->dt);
    }
  return worst;
}

int main(void)
{
  enum { NROUTES = 120, NREF = 120 };
  double worst_routes = 0, worst_ref = 0, worst_feas = 0, worst_cost = 0;
  int it_sum = 0, it_max = 0, nsolves = 0, ref_done = 0, ref_failed = 0, binding = 0, pol_sum = 0;
  for (int n = 0; n < NROUTES + NREF; n++) {
    const int isref = n >= NROUTES;
    const int N = isref ? 3 + n % 6 : 5 + (n * 7) % 26, m = isref ? 4 + (n / 6) % 4 : 4 + n % 9;
    horizon_case c;
    make(&c, n, N, m);
    const int with_uprev = n % 2;
    hq_horizon_problem p = horizon_problem_of(&c, with_uprev);
    hq_diag d;
    hq_horizon *hs = hq_horizon_alloc(N, m, HQ_HORIZON_SPARSE, &d), *hd = hq_horizon_alloc(N, m, HQ_HORIZON_DENSE, &d);
    double *us = malloc((size_t)N * m * sizeof *us), *ud = malloc((size_t)N * m * sizeof *ud), *ur = malloc((size_t)N * m * sizeof *ur);
    CHECK(hs && hd && us && ud && ur);
    if (!hs || !hd || !us || !ud || !ur) goto next;
    hq_horizon_info is, id;
    hq_status s1 = hq_horizon_solve(hs, &p, us, &is, &d);
    if (s1) fprintf(stderr, "case %d (N %d, m %d, gamma %g): sparse: %s\n", n, N, m, c.gamma, d.message);
    hq_status s2 = hq_horizon_solve(hd, &p, ud, &id, &d);
    if (s2) fprintf(stderr, "case %d (N %d, m %d, gamma %g): dense: %s\n", n, N, m, c.gamma, d.message);
    CHECK(s1 == HQ_OK && s2 == HQ_OK);
    double e = 0;
    for (int j = 0; j < N * m; j++) e = fmax(e, fabs(us[j] - ud[j]));
    if (e > 1e-7) fprintf(stderr, "case %d (N %d, m %d, gamma %g): sparse and dense differ by %.3g rad\n", n, N, m, c.gamma, e);
    CHECK(e <= 1e-7);
    worst_routes = fmax(worst_routes, e);
    double fe = fmax(feasibility(&c, with_uprev, us), feasibility(&c, with_uprev, ud));
    CHECK(fe <= 1e-12);
    worst_feas = fmax(worst_feas, fe);
    double dc = fabs(is.cost - id.cost) / fmax(1, id.cost);
    CHECK(dc <= 1e-9);
    worst_cost = fmax(worst_cost, dc);
    binding += is.max_rate_use > 1 - 1e-6;
    it_sum += is.iterations + id.iterations, nsolves += 2, pol_sum += is.polishes + id.polishes;
    it_max = is.iterations > it_max ? is.iterations : it_max;
    it_max = id.iterations > it_max ? id.iterations : it_max;
    if (isref) {
      int it = horizon_reference(&c, with_uprev, ur);
      if (it < 0) { /* the reference stopped (dependent active constraints): nothing to compare */
        ref_failed++;
        goto next;
      }
      const double rfe = feasibility(&c, with_uprev, ur);
      if (rfe > 1e-9) { /* the reference's answer is not even feasible: its own failure, counted */
        fprintf(stderr, "case %d (N %d, m %d, gamma %g): the reference's answer leaves the bounds by %.3g rad; skipped\n", n, N, m,
                c.gamma, rfe);
        ref_failed++;
        goto next;
      }
      ref_done++;
      double er = 0;
      for (int j = 0; j < N * m; j++) er = fmax(er, fmax(fabs(us[j] - ur[j]), fabs(ud[j] - ur[j])));
      if (er > 1e-7) fprintf(stderr, "case %d (N %d, m %d, gamma %g): %.3g rad from the active-set reference\n", n, N, m, c.gamma, er);
      CHECK(er <= 1e-7);
      worst_ref = fmax(worst_ref, er);
    }
  next:
    free(us), free(ud), free(ur);
    hq_horizon_free(hs), hq_horizon_free(hd);
    horizon_case_free(&c);
  }
  printf("sparse vs dense, %d cases: largest difference %.3g rad, cost %.3g (relative); vs the active set, %d cases: %.3g rad"
         " (%d where the reference stopped, skipped)\n",
         NROUTES + NREF, worst_routes, worst_cost, ref_done, worst_ref, ref_failed);
  printf("feasibility %.3g rad; a rate limit met in %d cases; %.1f ADMM iterations (max %d), %.2f polishes per solve\n", worst_feas,
         binding, (double)it_sum / nsolves, it_max, (double)pol_sum / nsolves);
  CHECK(ref_done >= NREF * 9 / 10); /* the reference compares most cases */
  CHECK(binding > (NROUTES + NREF) / 4);
  CHECK_DONE();
}
