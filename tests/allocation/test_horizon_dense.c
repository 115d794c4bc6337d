/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The horizon allocation's sparse route (CHOLMOD) against its dense one (the same Newton
 * matrix assembled densely and factorised by LAPACK dpotrf / dpotrs inside the same interior-
 * point iteration) on small random manoeuvres: 2 to 40 steps, 3 to 12 surfaces, rate limits
 * from slack to binding, demands within and beyond the attainable set, with and without the
 * previous deflections and the smoothness term, gamma 1e2. Both must converge, their costs
 * agree to 1e-9 (relative), and their histories within the bound their stopping tests give
 * (below). Not 1e-9 rad: the normal equations of the interior point square the conditioning
 * gamma |B|^2 / w_u^2, and the stopping test is relative to the cost; measured 2e-5 rad at
 * worst (README). At gamma 1e6 with binding rate limits the iteration stalls (left open). */
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "horizon_cases.h"

int main(void)
{
  enum { NCASES = 120 };
  double worst = 0, worst_cost = 0, worst_ratio = 0;
  int it_sum = 0, it_max = 0;
  for (int n = 0; n < NCASES; n++) {
    int N = 2 + (n * 7) % 39, m = 3 + n % 10;
    double rate = n % 3 == 0 ? 20 : n % 3 == 1 ? 2 : 0.5, reach = n % 4 == 3 ? 1.5 : 0.7;
    horizon_case c;
    horizon_case_make(&c, N, m, rate, reach);
    c.smooth = n % 5 == 4 ? 10 : 0;
    hq_horizon_problem p = horizon_problem_of(&c, n % 2);
    hq_diag d;
    hq_horizon *hs = hq_horizon_alloc(N, m, HQ_HORIZON_SPARSE, &d), *hd = hq_horizon_alloc(N, m, HQ_HORIZON_DENSE, &d);
    CHECK(hs && hd);
    if (!hs || !hd) { hq_horizon_free(hs), hq_horizon_free(hd), horizon_case_free(&c); continue; }
    double *us = malloc((size_t)N * m * sizeof *us), *ud = malloc((size_t)N * m * sizeof *ud);
    hq_horizon_info is, id;
    hq_status s1 = hq_horizon_solve(hs, &p, us, &is, &d);
    CHECK(s1 == HQ_OK);
    CHECK(hq_horizon_solve(hd, &p, ud, &id, &d) == HQ_OK);
    double e = 0;
    for (int j = 0; j < N * m; j++) e = fmax(e, fabs(us[j] - ud[j]));
    /* the bound each route's stopping test gives: f(u) - f* <= 2 gap and f(u) - f* >= min w_u^2 |u - u*|^2
     * (f strictly convex through W_u), so |u_s - u_d| <= sqrt(2 gap_s) / w_min + sqrt(2 gap_d) / w_min */
    double wmin = 1e300;
    for (int i = 0; i < m; i++) wmin = fmin(wmin, c.wu[i]);
    double bound = (sqrt(2 * is.gap) + sqrt(2 * id.gap)) / wmin;
    CHECK(e <= bound);
    worst_ratio = fmax(worst_ratio, e / bound);
    if (e > bound) fprintf(stderr, "case %d (N %d, m %d): sparse and dense differ by %.3g rad\n", n, N, m, e);
    worst = fmax(worst, e);
    CHECK(fabs(is.cost - id.cost) <= 1e-9 * fmax(1, id.cost));
    worst_cost = fmax(worst_cost, fabs(is.cost - id.cost) / fmax(1, id.cost));
    it_sum += is.iterations, it_max = is.iterations > it_max ? is.iterations : it_max;
    free(us), free(ud);
    hq_horizon_free(hs), hq_horizon_free(hd);
    horizon_case_free(&c);
  }
  printf("sparse vs dense over %d cases: largest difference %.3g rad (%.3g of the bound), cost %.3g (relative); %.1f iterations (max %d)\n",
         NCASES, worst, worst_ratio, worst_cost, (double)it_sum / NCASES, it_max);
  CHECK_DONE();
}
