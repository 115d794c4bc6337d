/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Bad horizon-allocation inputs give HQ_EUSAGE with a message naming what is wrong and leave u
 * as it was; bad sizes give no workspace. */
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "hqkit/allocation.h"

enum { N = 4, M = 4 };

static double B[3 * M] = {1, -1, 0.5, -0.5, 0.3, 0.3, 0.2, 0.2, 0, 0.1, 0, -0.1};
static double lo[M] = {-0.4, -0.4, -0.4, -0.4}, hi[M] = {0.4, 0.4, 0.4, 0.4}, rate[M] = {1, 1, 1, 1};
static double v[3 * N] = {0.1, -0.05, 0.01, 0.2, 0, 0, 0.3, 0.1, 0, 0, 0, 0.02};

static void expect_bad(hq_horizon *h, const hq_horizon_problem *p, const char *what)
{
  hq_diag d;
  double u[N * M];
  for (int j = 0; j < N * M; j++) u[j] = 7;
  hq_diag_clear(&d);
  CHECK(hq_horizon_solve(h, p, u, NULL, &d) == HQ_EUSAGE);
  if (!strstr(d.message, what)) fprintf(stderr, "  message \"%s\" does not name \"%s\"\n", d.message, what);
  CHECK(strstr(d.message, what) != NULL);
  for (int j = 0; j < N * M; j++) CHECK(u[j] == 7);
}

static void expect_no_workspace(int n, int m, int solver, const char *what)
{
  hq_diag d;
  hq_diag_clear(&d);
  CHECK(hq_horizon_alloc(n, m, solver, &d) == NULL);
  CHECK(d.status == HQ_EUSAGE);
  CHECK(strstr(d.message, what) != NULL);
}

int main(void)
{
  expect_no_workspace(0, M, HQ_HORIZON_SPARSE, "time steps");
  expect_no_workspace(N, 0, HQ_HORIZON_SPARSE, "surfaces");
  expect_no_workspace(N, HQ_ALLOC_MAX + 1, HQ_HORIZON_DENSE, "surfaces");
  expect_no_workspace(N, M, 7, "solver");
  hq_diag d;
  hq_horizon *h = hq_horizon_alloc(N, M, HQ_HORIZON_SPARSE, &d);
  CHECK(h != NULL);
  if (!h) CHECK_DONE();
  const hq_horizon_problem good = {.N = N, .m = M, .B = B, .v = v, .umin = lo, .umax = hi, .rate = rate, .dt = 0.02};
  double u[N * M];
  CHECK(hq_horizon_solve(h, &good, u, NULL, &d) == HQ_OK);
  hq_horizon_problem p = good;
  p.m = M - 1, expect_bad(h, &p, "workspace");
  p = good, p.v = NULL, expect_bad(h, &p, "required");
  p = good, p.dt = 0, expect_bad(h, &p, "time step");
  p = good, p.gamma = -1, expect_bad(h, &p, "gamma");
  p = good, p.smooth = -1, expect_bad(h, &p, "smoothness");
  p = good, p.tol = 2, expect_bad(h, &p, "tol");
  p = good, p.max_iter = -1, expect_bad(h, &p, "max_iter");
  double vb[3 * N];
  memcpy(vb, v, sizeof vb), vb[7] = NAN;
  p = good, p.v = vb, expect_bad(h, &p, "pitch command at step 2");
  double r2[M] = {1, 0, 1, 1}, l2[M] = {-0.4, 0.5, -0.4, -0.4}, up[M] = {0, 0, 0.5, 0}, w2[3] = {1, -1, 1}, wu2[M] = {1, 1, INFINITY, 1};
  p = good, p.rate = r2, expect_bad(h, &p, "rate limit");
  p = good, p.umin = l2, expect_bad(h, &p, "umin");
  p = good, p.uprev = up, expect_bad(h, &p, "outside its stops");
  p = good, p.wv = w2, expect_bad(h, &p, "weight");
  p = good, p.wu = wu2, expect_bad(h, &p, "weight of surface 2");
  double Bb[3 * M];
  memcpy(Bb, B, sizeof Bb), Bb[5] = INFINITY;
  p = good, p.B = Bb, expect_bad(h, &p, "B (pitch, surface 1)");
  hq_horizon_free(h);
  CHECK_DONE();
}
