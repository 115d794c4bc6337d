/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Bad allocation inputs give HQ_EUSAGE with a message naming what is wrong and leave u as it
 * was: never a NaN. */
#include <stdio.h>

#include "check.h"
#include "hqkit/allocation.h"

#define M 4

static double B[3 * M] = {1, -1, 0.5, -0.5, 0.3, 0.3, 0.2, 0.2, 0, 0.1, 0, -0.1};
static double v[3] = {0.1, -0.05, 0.01};
static double lo[M] = {-0.4, -0.4, -0.4, -0.4}, hi[M] = {0.4, 0.4, 0.4, 0.4};

static void expect_bad(const hq_alloc_problem *p, const char *what)
{
  hq_diag d;
  hq_allocator al;
  double u[M] = {7, 7, 7, 7};
  hq_allocator_init(&al, M, &d);
  hq_diag_clear(&d);
  CHECK(hq_alloc_wls(&al, p, u, NULL, &d) == HQ_EUSAGE);
  CHECK(strstr(d.message, what) != NULL);
  if (!strstr(d.message, what)) fprintf(stderr, "  message \"%s\" does not name \"%s\"\n", d.message, what);
  hq_diag_clear(&d);
  CHECK(hq_alloc_rpi(p, u, NULL, &d) == HQ_EUSAGE);
  CHECK(strstr(d.message, what) != NULL);
  for (int i = 0; i < M; i++) CHECK(u[i] == 7);
}

int main(void)
{
  hq_alloc_problem good = {.m = M, .B = B, .v = v, .umin = lo, .umax = hi};
  hq_diag d;
  hq_allocator al;
  double u[M];
  CHECK(hq_allocator_init(&al, M, &d) == HQ_OK);
  CHECK(hq_alloc_wls(&al, &good, u, NULL, &d) == HQ_OK);
  for (int i = 0; i < M; i++) CHECK(isfinite(u[i]));

  hq_alloc_problem p = good;
  p.m = 0;
  expect_bad(&p, "0 surfaces");
  p = good, p.m = HQ_ALLOC_MAX + 1;
  expect_bad(&p, "33 surfaces");
  double lo2[M] = {-0.4, 0.5, -0.4, -0.4};
  p = good, p.umin = lo2;
  expect_bad(&p, "surface 1 has umin 0.5 > umax 0.4");
  double Bn[3 * M];
  memcpy(Bn, B, sizeof B);
  Bn[5] = NAN;
  p = good, p.B = Bn;
  expect_bad(&p, "B (pitch, surface 1) is not finite");
  Bn[5] = INFINITY;
  expect_bad(&p, "B (pitch, surface 1) is not finite");
  double vn[3] = {0.1, NAN, 0};
  p = good, p.v = vn;
  expect_bad(&p, "the pitch command is not finite");
  double hi_inf[M] = {0.4, 0.4, INFINITY, 0.4};
  p = good, p.umax = hi_inf;
  expect_bad(&p, "surface 2 has no limit");
  double lo_nan[M] = {NAN, -0.4, -0.4, -0.4};
  p = good, p.umin = lo_nan;
  expect_bad(&p, "surface 0 has no limit");
  double wv0[3] = {1, 0, 1};
  p = good, p.wv = wv0;
  expect_bad(&p, "the pitch weight must be positive");
  double wu0[M] = {1, 1, -1, 1};
  p = good, p.wu = wu0;
  expect_bad(&p, "weight of surface 2 must be positive");
  double udn[M] = {0, 0, 0, NAN};
  p = good, p.ud = udn;
  expect_bad(&p, "preferred deflection of surface 3 is not finite");
  p = good, p.gamma = -1;
  expect_bad(&p, "gamma must be positive");
  p = good, p.gamma = NAN;
  expect_bad(&p, "gamma must be positive");
  p = good, p.B = NULL;
  expect_bad(&p, "are required");

  /* the allocator must match the problem */
  hq_allocator a3;
  CHECK(hq_allocator_init(&a3, 3, &d) == HQ_OK);
  CHECK(hq_alloc_wls(&a3, &good, u, NULL, &d) == HQ_EUSAGE && strstr(d.message, "for 3 surfaces"));
  CHECK(hq_allocator_init(&a3, 0, &d) == HQ_EUSAGE);
  CHECK(hq_allocator_alloc(40, &d) == NULL && d.status == HQ_EUSAGE);
  hq_allocator *heap = hq_allocator_alloc(M, &d);
  CHECK(heap != NULL);
  if (heap) CHECK(hq_alloc_wls(heap, &good, u, NULL, &d) == HQ_OK);
  hq_allocator_free(heap);

  /* the box of a step */
  double pmin[M] = {-0.4, -0.4, -0.4, 0}, pmax[M] = {0.4, 0.4, 0.4, 0.5}, rate[M] = {1, 0, 2, 1};
  double prev[M] = {0.39, 0.1, -0.5, 0.2}, bmin[M], bmax[M];
  CHECK(hq_alloc_box(M, pmin, pmax, rate, prev, 0.02, bmin, bmax, &d) == HQ_OK);
  CHECK_ABS(bmin[0], 0.37, 1e-15);
  CHECK_ABS(bmax[0], 0.4, 0);       /* the stop before the rate */
  CHECK(bmin[1] == -0.4 && bmax[1] == 0.4); /* rate 0: no rate limit */
  CHECK(bmin[2] == -0.4 && bmax[2] == -0.4); /* outside the stops, beyond one step: the nearest stop */
  CHECK_ABS(bmin[3], 0.18, 1e-15);
  CHECK_ABS(bmax[3], 0.22, 1e-15);
  CHECK(hq_alloc_box(M, pmin, pmax, rate, prev, 0, bmin, bmax, &d) == HQ_OK && bmin[0] == -0.4);
  double rbad[M] = {1, -1, 1, 1};
  CHECK(hq_alloc_box(M, pmin, pmax, rbad, prev, 0.02, bmin, bmax, &d) == HQ_EUSAGE && strstr(d.message, "rate limit -1"));
  CHECK(hq_alloc_box(M, pmin, pmax, rate, NULL, 0.02, bmin, bmax, &d) == HQ_EUSAGE);
  CHECK(hq_alloc_box(M, pmin, pmax, rate, prev, -1, bmin, bmax, &d) == HQ_EUSAGE);
  double pinf[M] = {-0.4, -INFINITY, -0.4, 0};
  CHECK(hq_alloc_box(M, pinf, pmax, rate, prev, 0.02, bmin, bmax, &d) == HQ_EUSAGE && strstr(d.message, "no limit"));
  CHECK_DONE();
}
