/* SPDX-License-Identifier: GPL-3.0-or-later */
/* With no rate limit that binds (and no smoothness), the horizon allocation's steps are
 * uncoupled and its objective is the sum of hq_alloc_wls's, step by step: the history must be
 * hq_alloc_wls at every step (1e-7 rad), on random manoeuvres (horizon_cases.h, rate limits
 * 1e3 rad/s: far beyond any stop-to-stop travel in a step), both routes, gamma 1e2 to 1e6. */
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "horizon_cases.h"

int main(void)
{
  static const double gammas[] = {1e2, 1e3, 1e4, 1e5, 1e6};
  double worst = 0;
  for (int n = 0; n < 40; n++) {
    const int N = 5 + (n * 5) % 26, m = 4 + n % 9;
    horizon_case c;
    horizon_case_make(&c, N, m, 1e3, n % 2 ? 1.4 : 0.8);
    c.gamma = gammas[n % 5];
    hq_horizon_problem p = horizon_problem_of(&c, 0);
    double *uh = malloc((size_t)N * m * sizeof *uh), uw[HC_MAXM];
    hq_diag d;
    hq_allocator al;
    CHECK(uh != NULL && hq_allocator_init(&al, m, &d) == HQ_OK);
    for (int route = 0; route < 2 && uh; route++) {
      hq_horizon *h = hq_horizon_alloc(N, m, route, &d);
      CHECK(h != NULL);
      if (!h) continue;
      hq_horizon_info info;
      hq_status st = hq_horizon_solve(h, &p, uh, &info, &d);
      if (st) fprintf(stderr, "case %d route %d: %s\n", n, route, d.message);
      CHECK(st == HQ_OK);
      CHECK(info.max_rate_use < 1);
      for (int k = 0; k < N; k++) {
        hq_alloc_problem w = {.m = m, .B = c.B, .v = c.v + 3 * k, .umin = c.lo, .umax = c.hi, .ud = c.ud, .wv = c.wv, .wu = c.wu,
                              .gamma = c.gamma};
        hq_allocator_reset(&al);
        CHECK(hq_alloc_wls(&al, &w, uw, NULL, &d) == HQ_OK);
        double e = 0;
        for (int i = 0; i < m; i++) e = fmax(e, fabs(uh[k * m + i] - uw[i]));
        if (e > 1e-7) fprintf(stderr, "case %d route %d step %d: %.3g rad from hq_alloc_wls\n", n, route, k, e);
        CHECK(e <= 1e-7);
        worst = fmax(worst, e);
      }
      hq_horizon_free(h);
    }
    free(uh);
    horizon_case_free(&c);
  }
  printf("horizon vs per-step WLS, 40 cases x 2 routes: largest difference %.3g rad\n", worst);
  CHECK_DONE();
}
