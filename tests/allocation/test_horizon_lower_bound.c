/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The horizon allocation as a lower bound (hqkit/allocation/horizon.h): a causal allocator under
 * the same limits, here hq_alloc_wls at every step within the box its previous deflections and the
 * rate limits leave (hq_alloc_box), is a feasible history of the same problem, so its cost,
 * computed here from the objective's definition, is never below the horizon's optimum; with the
 * rate limits binding it is above it. Random manoeuvres (horizon_cases.h) from the previous
 * deflections, rate limits 0.5 to 2 rad/s, demands within and beyond the attainable set, both routes. */
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "horizon_cases.h"

/* sum_k ||W_u (u_k - u_d)||^2 + gamma ||W_v (B u_k - v_k)||^2 (no smoothness term here) */
static double cost(const horizon_case *c, const double *u)
{
  double J = 0;
  for (int k = 0; k < c->N; k++) {
    for (int i = 0; i < c->m; i++) {
      double e = c->wu[i] * (u[k * c->m + i] - c->ud[i]);
      J += e * e;
    }
    for (int a = 0; a < 3; a++) {
      double r = -c->v[3 * k + a];
      for (int i = 0; i < c->m; i++) r += c->B[a * c->m + i] * u[k * c->m + i];
      J += c->gamma * (c->wv[a] * r) * (c->wv[a] * r);
    }
  }
  return J;
}

int main(void)
{
  static const double gammas[] = {1e2, 1e3, 1e4};
  int above = 0, cases = 0;
  double worst_gap = INFINITY;
  for (int n = 0; n < 30; n++) {
    const int N = 5 + (n * 7) % 21, m = 4 + n % 9;
    horizon_case c;
    horizon_case_make(&c, N, m, n % 2 ? 0.5 : 2.0, n % 3 == 0 ? 1.4 : 0.9);
    c.gamma = gammas[n % 3];
    c.smooth = 0;
    hq_horizon_problem p = horizon_problem_of(&c, 1);
    double *uh = malloc((size_t)N * m * sizeof *uh), *uc = malloc((size_t)N * m * sizeof *uc);
    hq_diag d;
    hq_allocator al;
    CHECK(uh && uc && hq_allocator_init(&al, m, &d) == HQ_OK);
    if (!uh || !uc) { free(uh), free(uc); horizon_case_free(&c); continue; }
    /* the causal allocator, step by step from the previous deflections */
    const double *prev = c.uprev;
    for (int k = 0; k < N; k++) {
      double lo[HC_MAXM], hi[HC_MAXM];
      CHECK(hq_alloc_box(m, c.lo, c.hi, c.rate, prev, c.dt, lo, hi, &d) == HQ_OK);
      hq_alloc_problem w = {.m = m, .B = c.B, .v = c.v + 3 * k, .umin = lo, .umax = hi, .ud = c.ud, .wv = c.wv, .wu = c.wu,
                            .gamma = c.gamma};
      CHECK(hq_alloc_wls(&al, &w, uc + (size_t)k * m, NULL, &d) == HQ_OK);
      prev = uc + (size_t)k * m;
    }
    double Jc = cost(&c, uc);
    for (int route = 0; route < 2; route++) {
      hq_horizon *h = hq_horizon_alloc(N, m, route, &d);
      CHECK(h != NULL);
      if (!h) continue;
      hq_horizon_info info;
      CHECK(hq_horizon_solve(h, &p, uh, &info, &d) == HQ_OK);
      double Jh = cost(&c, uh);
      CHECK_REL(info.cost, Jh, 1e-9, 1e-12);       /* the solver's cost is the objective's */
      CHECK(Jh <= Jc * (1 + 1e-12) + 1e-15);       /* a lower bound */
      cases++;
      if (Jc > Jh * (1 + 1e-6)) above++;
      worst_gap = fmin(worst_gap, (Jc - Jh) / fmax(Jc, 1e-300));
      hq_horizon_free(h);
    }
    free(uh), free(uc);
    horizon_case_free(&c);
  }
  printf("horizon vs the causal per-step allocator, %d solves: never above it (smallest relative gap %.3g); strictly below "
         "in %d\n", cases, worst_gap, above);
  CHECK(above > cases / 2); /* the rate limits bind: seeing the whole history pays */
  CHECK_DONE();
}
