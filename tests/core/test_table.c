/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Table lookup: hand-computed 1-D/2-D values, multilinear exactness in 3-D and 6-D, every
 * range policy, the out-of-range mask, nearest, the natural spline (hand values and GSL's
 * cspline as an independent reference), bad tables, and no allocation inside eval. */
#include "hqkit/core/table.h"

#include <gsl/gsl_interp.h>
#include <stdlib.h>

#include "check.h"

#include "alloc_count.h"

static char err[256];

static double ev(const hq_table *t, const double *x, unsigned *mask)
{
  double y = NAN;
  hq_status st = hq_table_eval(t, x, &y, mask);
  if (st != HQ_OK) fprintf(stderr, "unexpected status %d\n", (int)st);
  return y;
}

static double ev1(const hq_table *t, double x, unsigned *mask) { return ev(t, &x, mask); }

static hq_table *make1(int n, const double *bp, const double *v, hq_interp interp, hq_range_policy r)
{
  hq_table *t = hq_table_alloc(1, &n);
  for (int i = 0; i < n; i++) {
    t->bp[0][i] = bp[i];
    t->values[i] = v[i];
  }
  t->interp = interp;
  t->range[0] = r;
  return t;
}

/* Expect prepare to fail with a message containing want. */
static void bad_prepare(hq_table *t, const char *want, int line)
{
  err[0] = '\0';
  hq_status st = hq_table_prepare(t, err, sizeof err);
  int ok = st == HQ_EINPUT && strstr(err, want) != NULL;
  if (!ok) fprintf(stderr, "line %d: status %d message \"%s\", want \"%s\"\n", line, (int)st, err, want);
  CHECK(ok);
  hq_table_free(t);
}
#define BAD_PREPARE(t, want) bad_prepare(t, want, __LINE__)

/* multilinear test function: exactly reproduced by multilinear interpolation and extrapolation */
static double f3(const double *x) { return 1 + 2 * x[0] + 3 * x[1] - x[2] + 0.5 * x[0] * x[1] * x[2]; }
static double f6(const double *x)
{
  return 1 + x[0] - 2 * x[1] + 3 * x[2] - 4 * x[3] + 5 * x[4] - 6 * x[5] + x[0] * x[1] * x[2] * x[3] * x[4] * x[5] +
         x[1] * x[4];
}

int main(void)
{
  const double tol = 1e-12;
  unsigned mask;

  /* --- 1-D linear, non-uniform breakpoints, hand-computed --- */
  const double bp1[] = {0, 1, 2, 4}, v1[] = {0, 10, 30, 20};
  hq_table *t = make1(4, bp1, v1, HQ_INTERP_LINEAR, HQ_RANGE_CLAMP);
  CHECK(hq_table_prepare(t, err, sizeof err) == HQ_OK);
  CHECK(t->uniform[0] == 0);
  CHECK(t->spline_m == NULL);
  CHECK_ABS(ev1(t, 0.5, &mask), 5.0, tol);
  CHECK(mask == 0);
  CHECK_ABS(ev1(t, 1.5, &mask), 20.0, tol);
  CHECK_ABS(ev1(t, 3.0, &mask), 25.0, tol);
  CHECK_ABS(ev1(t, 0.0, &mask), 0.0, tol);
  CHECK_ABS(ev1(t, 1.0, &mask), 10.0, tol);
  CHECK_ABS(ev1(t, 2.0, &mask), 30.0, tol);
  CHECK_ABS(ev1(t, 4.0, &mask), 20.0, tol);
  CHECK(mask == 0);
  /* clamp */
  CHECK_ABS(ev1(t, -1.0, &mask), 0.0, tol);
  CHECK(mask == 1);
  CHECK_ABS(ev1(t, 5.0, &mask), 20.0, tol);
  CHECK(mask == 1);
  CHECK_ABS(ev1(t, INFINITY, &mask), 20.0, tol);
  CHECK(mask == 1);
  CHECK_ABS(ev1(t, 3.0, NULL), 25.0, tol); /* mask pointer optional */
  /* NaN input: out of range, NaN out */
  CHECK(isnan(ev1(t, NAN, &mask)));
  CHECK(mask == 1);
  /* linear extrapolation of the end cells: (0,0)-(1,10) and (2,30)-(4,20) */
  t->range[0] = HQ_RANGE_LINEAR;
  CHECK_ABS(ev1(t, -1.0, &mask), -10.0, tol);
  CHECK(mask == 1);
  CHECK_ABS(ev1(t, 5.0, &mask), 15.0, tol);
  CHECK(mask == 1);
  CHECK_ABS(ev1(t, 3.0, &mask), 25.0, tol);
  CHECK(mask == 0);
  /* error policy: HQ_ERANGE, *y untouched, mask still set */
  t->range[0] = HQ_RANGE_ERROR;
  double y = 123.0, x = 5.0;
  mask = 0;
  CHECK(hq_table_eval(t, &x, &y, &mask) == HQ_ERANGE);
  CHECK(y == 123.0 && mask == 1);
  x = -1e-9;
  CHECK(hq_table_eval(t, &x, &y, &mask) == HQ_ERANGE);
  x = NAN;
  CHECK(hq_table_eval(t, &x, &y, &mask) == HQ_ERANGE);
  CHECK(y == 123.0 && mask == 1);
  x = 4.0; /* the ends are inside */
  CHECK(hq_table_eval(t, &x, &y, &mask) == HQ_OK);
  CHECK_ABS(y, 20.0, tol);
  CHECK(mask == 0);
  hq_table_free(t);

  /* --- nearest (ties go to the upper breakpoint; never extrapolates) --- */
  t = make1(4, bp1, v1, HQ_INTERP_NEAREST, HQ_RANGE_LINEAR);
  CHECK(hq_table_prepare(t, err, sizeof err) == HQ_OK);
  CHECK_ABS(ev1(t, 0.4, &mask), 0.0, 0);
  CHECK_ABS(ev1(t, 0.5, &mask), 10.0, 0);
  CHECK_ABS(ev1(t, 2.9, &mask), 30.0, 0);
  CHECK_ABS(ev1(t, 3.1, &mask), 20.0, 0);
  CHECK_ABS(ev1(t, -7.0, &mask), 0.0, 0);
  CHECK(mask == 1);
  CHECK_ABS(ev1(t, 9.0, &mask), 20.0, 0);
  CHECK(mask == 1);
  hq_table_free(t);

  /* --- uniform fast path: same answers as a plain scan, including on the breakpoints --- */
  {
    int n = 41;
    t = hq_table_alloc(1, &n);
    for (int i = 0; i < n; i++) {
      t->bp[0][i] = -2.0 + 0.1 * i; /* not exactly representable: uniform within rounding */
      t->values[i] = sin(3.0 * t->bp[0][i]);
    }
    CHECK(hq_table_prepare(t, err, sizeof err) == HQ_OK);
    CHECK(t->uniform[0] == 1);
    double maxerr = 0;
    for (int k = 0; k <= 4000; k++) {
      double xx = -2.0 + 4.0 * k / 4000.0;
      if (xx > t->bp[0][n - 1]) xx = t->bp[0][n - 1];
      int i = 0;
      while (i < n - 2 && xx >= t->bp[0][i + 1]) i++;
      double f = (xx - t->bp[0][i]) / (t->bp[0][i + 1] - t->bp[0][i]);
      double want = (1 - f) * t->values[i] + f * t->values[i + 1];
      maxerr = fmax(maxerr, fabs(ev1(t, xx, &mask) - want));
    }
    for (int i = 0; i < n; i++) maxerr = fmax(maxerr, fabs(ev1(t, t->bp[0][i], &mask) - t->values[i]));
    CHECK_ABS(maxerr, 0.0, 1e-15);
    hq_table_free(t);
  }

  /* --- 2-D, hand-computed: v(x0, x1) on {0,1} x {0,2}, row-major {v00, v01, v10, v11} --- */
  {
    int n[2] = {2, 2};
    t = hq_table_alloc(2, n);
    t->bp[0][0] = 0, t->bp[0][1] = 1;
    t->bp[1][0] = 0, t->bp[1][1] = 2;
    t->values[0] = 1, t->values[1] = 3, t->values[2] = 5, t->values[3] = 11;
    t->range[0] = HQ_RANGE_CLAMP;
    t->range[1] = HQ_RANGE_LINEAR;
    CHECK(hq_table_prepare(t, err, sizeof err) == HQ_OK);
    CHECK(t->uniform[0] == 1 && t->uniform[1] == 1);
    double p[2] = {0.5, 1.0};
    CHECK_ABS(ev(t, p, &mask), 5.0, tol); /* centre: mean of the corners */
    p[0] = 0.25, p[1] = 0.5;             /* .5625*1 + .1875*3 + .1875*5 + .0625*11 */
    CHECK_ABS(ev(t, p, &mask), 2.75, tol);
    p[0] = 1, p[1] = 2;
    CHECK_ABS(ev(t, p, &mask), 11.0, tol);
    CHECK(mask == 0);
    p[0] = 2, p[1] = 4; /* dim 0 clamps to x0 = 1; dim 1 extrapolates 5 + (11-5)*2 */
    CHECK_ABS(ev(t, p, &mask), 17.0, tol);
    CHECK(mask == 3);
    p[0] = 0.5, p[1] = -2; /* only dim 1 out: (1-0.5)*(2*1-3) + 0.5*(2*5-11) */
    CHECK_ABS(ev(t, p, &mask), -1.0, tol);
    CHECK(mask == 2);
    t->range[0] = HQ_RANGE_ERROR;
    p[0] = -0.1, p[1] = 1;
    y = 42;
    CHECK(hq_table_eval(t, p, &y, &mask) == HQ_ERANGE);
    CHECK(mask == 1 && y == 42);
    p[0] = -0.1, p[1] = 5; /* both out, only dim 0 fails; mask reports both */
    CHECK(hq_table_eval(t, p, &y, &mask) == HQ_ERANGE);
    CHECK(mask == 3);
    p[0] = 0.3, p[1] = 5; /* dim 1 out under LINEAR: fine */
    CHECK(hq_table_eval(t, p, &y, &mask) == HQ_OK);
    CHECK(mask == 2);
    /* nearest in 2-D */
    t->interp = HQ_INTERP_NEAREST;
    CHECK(hq_table_prepare(t, err, sizeof err) == HQ_OK);
    p[0] = 0.7, p[1] = 0.2;
    CHECK_ABS(ev(t, p, &mask), 5.0, 0);
    p[0] = 0.2, p[1] = 1.9;
    CHECK_ABS(ev(t, p, &mask), 3.0, 0);
    hq_table_free(t);
  }

  /* --- 3-D: a multilinear function is reproduced exactly, inside and (LINEAR) outside --- */
  {
    const double b0[] = {0, 1, 3}, b1[] = {-1, 0, 2, 5}, b2[] = {0, 10};
    int n[3] = {3, 4, 2};
    t = hq_table_alloc(3, n);
    for (int i = 0; i < 3; i++) t->bp[0][i] = b0[i];
    for (int i = 0; i < 4; i++) t->bp[1][i] = b1[i];
    for (int i = 0; i < 2; i++) t->bp[2][i] = b2[i];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 4; j++)
        for (int k = 0; k < 2; k++) {
          double p[3] = {b0[i], b1[j], b2[k]};
          t->values[(i * 4 + j) * 2 + k] = f3(p);
        }
    for (int d = 0; d < 3; d++) t->range[d] = HQ_RANGE_LINEAR;
    CHECK(hq_table_prepare(t, err, sizeof err) == HQ_OK);
    CHECK(t->uniform[0] == 0 && t->uniform[1] == 0 && t->uniform[2] == 1);
    const double pts[][3] = {{0.5, 0.5, 5}, {2.2, -0.3, 7.5}, {3, 5, 10}, {0, -1, 0}, {1.7, 3.3, 0.1}};
    for (int k = 0; k < 5; k++) {
      CHECK_ABS(ev(t, pts[k], &mask), f3(pts[k]), 1e-12);
      CHECK(mask == 0);
    }
    const double out[3] = {4, 6, -2};
    CHECK_ABS(ev(t, out, &mask), f3(out), 1e-12);
    CHECK(mask == 7);
    const double out1[3] = {1, 7, 5};
    CHECK_ABS(ev(t, out1, &mask), f3(out1), 1e-12);
    CHECK(mask == 2);
    /* hand value: f3(0.5,0.5,5) = 1 + 1 + 1.5 - 5 + 0.625 */
    CHECK_ABS(ev(t, pts[0], &mask), -0.875, 1e-12);
    hq_table_free(t);
  }

  /* --- 6-D (the maximum): multilinear exactness --- */
  {
    int n[6] = {2, 3, 2, 2, 3, 2};
    t = hq_table_alloc(6, n);
    CHECK(t != NULL);
    for (int d = 0; d < 6; d++)
      for (int i = 0; i < n[d]; i++) t->bp[d][i] = -1.0 + 1.5 * i + 0.1 * d * i * i;
    int idx[6];
    long nv = 2 * 3 * 2 * 2 * 3 * 2;
    for (long k = 0; k < nv; k++) {
      long r = k;
      for (int d = 5; d >= 0; d--) {
        idx[d] = (int)(r % n[d]);
        r /= n[d];
      }
      double p[6];
      for (int d = 0; d < 6; d++) p[d] = t->bp[d][idx[d]];
      t->values[k] = f6(p);
    }
    CHECK(hq_table_prepare(t, err, sizeof err) == HQ_OK);
    const double p6[6] = {-0.3, 1.2, 0.0, 0.4, 2.0, -0.9};
    CHECK_ABS(ev(t, p6, &mask), f6(p6), 1e-12);
    CHECK(mask == 0);
    hq_table_free(t);
  }

  /* --- 0-D: a constant --- */
  t = hq_table_alloc(0, NULL);
  CHECK(t != NULL);
  t->values[0] = 7.5;
  CHECK(hq_table_prepare(t, err, sizeof err) == HQ_OK);
  CHECK_ABS(ev(t, NULL, &mask), 7.5, 0);
  CHECK(mask == 0);
  hq_table_free(t);

  /* --- natural cubic spline --- */
  {
    /* hand: through (0,0) (1,1) (2,0): 4 m1 = 6*(-1 - 1) -> m1 = -3;
     * s(0.5) = 0.5 + (0.125 - 0.5)(-3)/6 = 0.6875; end slopes +-1.5 */
    const double bs[] = {0, 1, 2}, vs[] = {0, 1, 0};
    t = make1(3, bs, vs, HQ_INTERP_SPLINE, HQ_RANGE_CLAMP);
    CHECK(hq_table_prepare(t, err, sizeof err) == HQ_OK);
    CHECK(t->spline_m != NULL);
    CHECK_ABS(t->spline_m[0], 0.0, 0);
    CHECK_ABS(t->spline_m[1], -3.0, tol);
    CHECK_ABS(t->spline_m[2], 0.0, 0);
    CHECK_ABS(ev1(t, 0.5, &mask), 0.6875, tol);
    CHECK_ABS(ev1(t, 1.5, &mask), 0.6875, tol);
    CHECK_ABS(ev1(t, 1.0, &mask), 1.0, tol);
    CHECK_ABS(ev1(t, -1.0, &mask), 0.0, tol); /* clamp */
    CHECK(mask == 1);
    t->range[0] = HQ_RANGE_LINEAR; /* along the end slope */
    CHECK_ABS(ev1(t, -1.0, &mask), -1.5, tol);
    CHECK_ABS(ev1(t, 3.0, &mask), -1.5, tol);
    t->range[0] = HQ_RANGE_ERROR;
    x = 2.5;
    CHECK(hq_table_eval(t, &x, &y, &mask) == HQ_ERANGE);
    hq_table_free(t);

    /* two points: the natural spline is the straight line */
    const double b2[] = {1, 3}, v2[] = {2, 6};
    t = make1(2, b2, v2, HQ_INTERP_SPLINE, HQ_RANGE_LINEAR);
    CHECK(hq_table_prepare(t, err, sizeof err) == HQ_OK);
    CHECK_ABS(ev1(t, 2.0, &mask), 4.0, tol);
    CHECK_ABS(ev1(t, 5.0, &mask), 10.0, tol);
    hq_table_free(t);

    /* independent reference: GSL's natural cubic spline (gsl_interp_cspline) */
    const double bg[] = {-10, -4, 0, 1, 5, 12, 13.5}, vg[] = {0.3, -1.0, 0.2, 0.9, 0.4, -0.7, 2.0};
    int ng = 7;
    t = make1(ng, bg, vg, HQ_INTERP_SPLINE, HQ_RANGE_CLAMP);
    CHECK(hq_table_prepare(t, err, sizeof err) == HQ_OK);
    gsl_interp *gi = gsl_interp_alloc(gsl_interp_cspline, (size_t)ng);
    gsl_interp_accel *acc = gsl_interp_accel_alloc();
    gsl_interp_init(gi, bg, vg, (size_t)ng);
    double maxerr = 0;
    for (int k = 0; k <= 470; k++) {
      double xx = -10 + 23.5 * k / 470.0;
      if (xx > 13.5) xx = 13.5;
      maxerr = fmax(maxerr, fabs(ev1(t, xx, &mask) - gsl_interp_eval(gi, bg, vg, xx, acc)));
    }
    CHECK_ABS(maxerr, 0.0, 1e-13);
    /* end-slope extrapolation agrees with GSL's derivative at the ends */
    t->range[0] = HQ_RANGE_LINEAR;
    CHECK_ABS(ev1(t, 15.5, &mask), vg[6] + 2.0 * gsl_interp_eval_deriv(gi, bg, vg, 13.5, acc), 1e-12);
    CHECK_ABS(ev1(t, -11.0, &mask), vg[0] - 1.0 * gsl_interp_eval_deriv(gi, bg, vg, -10.0, acc), 1e-12);
    gsl_interp_accel_free(acc);
    gsl_interp_free(gi);
    hq_table_free(t);
  }

  /* --- eval allocates nothing (counted through the malloc wrappers) --- */
  {
    const double bs[] = {0, 1, 2, 4}, vs[] = {0, 1, 0, 3};
    hq_table *ts = make1(4, bs, vs, HQ_INTERP_SPLINE, HQ_RANGE_LINEAR);
    hq_table *tl = make1(4, bs, vs, HQ_INTERP_LINEAR, HQ_RANGE_LINEAR);
    hq_table *tn = make1(4, bs, vs, HQ_INTERP_NEAREST, HQ_RANGE_ERROR);
    CHECK(hq_table_prepare(ts, err, sizeof err) == HQ_OK);
    CHECK(hq_table_prepare(tl, err, sizeof err) == HQ_OK);
    CHECK(hq_table_prepare(tn, err, sizeof err) == HQ_OK);
    long before = alloc_calls;
    double sum = 0;
    for (int k = -100; k <= 600; k++) {
      double xx = k / 100.0, yy = 0;
      hq_table_eval(ts, &xx, &yy, &mask);
      sum += yy;
      hq_table_eval(tl, &xx, &yy, &mask);
      sum += yy;
      if (hq_table_eval(tn, &xx, &yy, &mask) == HQ_OK) sum += yy;
    }
    long during = alloc_calls - before;
    CHECK(during == 0);
    CHECK(isfinite(sum));
    /* the counter itself works: alloc does allocate */
    int n2 = 2;
    hq_table *tt = hq_table_alloc(1, &n2);
    CHECK(alloc_calls > before);
    hq_table_free(tt);
    hq_table_free(ts);
    hq_table_free(tl);
    hq_table_free(tn);
  }

  /* --- bad tables --- */
  {
    const double inc[] = {0, 2, 1}, dup[] = {0, 1, 1}, v3[] = {1, 2, 3};
    BAD_PREPARE(make1(3, inc, v3, HQ_INTERP_LINEAR, HQ_RANGE_CLAMP),
                "breakpoints of dimension 0 not increasing at index 2: 1 after 2");
    BAD_PREPARE(make1(3, dup, v3, HQ_INTERP_LINEAR, HQ_RANGE_CLAMP), "duplicate breakpoint in dimension 0 at index 2: 1");
    const double nanbp[] = {0, NAN, 2};
    BAD_PREPARE(make1(3, nanbp, v3, HQ_INTERP_LINEAR, HQ_RANGE_CLAMP), "breakpoint 1 of dimension 0 is not finite");
    const double infbp[] = {0, 1, INFINITY};
    BAD_PREPARE(make1(3, infbp, v3, HQ_INTERP_LINEAR, HQ_RANGE_CLAMP), "breakpoint 2 of dimension 0 is not finite");
    const double ok3[] = {0, 1, 2}, nanv[] = {1, NAN, 3};
    BAD_PREPARE(make1(3, ok3, nanv, HQ_INTERP_LINEAR, HQ_RANGE_CLAMP), "value 1 (index [1]) is not finite");
    const double one[] = {5};
    BAD_PREPARE(make1(1, one, one, HQ_INTERP_LINEAR, HQ_RANGE_CLAMP),
                "dimension 0 has 1 breakpoint, at least 2 are needed");
    BAD_PREPARE(make1(3, ok3, v3, (hq_interp)9, HQ_RANGE_CLAMP), "unknown interpolation method 9");
    BAD_PREPARE(make1(3, ok3, v3, HQ_INTERP_LINEAR, (hq_range_policy)5), "unknown range policy 5 for dimension 0");

    int n[2] = {2, 3};
    t = hq_table_alloc(2, n);
    t->bp[0][0] = 0, t->bp[0][1] = 1;
    t->bp[1][0] = 0, t->bp[1][1] = 1, t->bp[1][2] = 2;
    for (int k = 0; k < 6; k++) t->values[k] = k;
    t->interp = HQ_INTERP_SPLINE;
    BAD_PREPARE(t, "spline interpolation needs a 1-D table, this one has 2 dimensions");

    t = hq_table_alloc(2, n);
    t->bp[0][0] = 0, t->bp[0][1] = 1;
    t->bp[1][0] = 0, t->bp[1][1] = 3, t->bp[1][2] = 3;
    BAD_PREPARE(t, "duplicate breakpoint in dimension 1 at index 2: 3");

    t = hq_table_alloc(2, n);
    t->bp[0][0] = 0, t->bp[0][1] = 1;
    t->bp[1][0] = 0, t->bp[1][1] = 1, t->bp[1][2] = 2;
    t->values[4] = NAN;
    BAD_PREPARE(t, "value 4 (index [1,1]) is not finite");

    int n1[2] = {2, 1};
    t = hq_table_alloc(2, n1);
    t->bp[0][0] = 0, t->bp[0][1] = 1;
    BAD_PREPARE(t, "dimension 1 has 1 breakpoint");

    int bad_n[1] = {0};
    CHECK(hq_table_alloc(1, bad_n) == NULL);
    CHECK(hq_table_alloc(-1, n) == NULL);
    CHECK(hq_table_alloc(7, n) == NULL);
    CHECK(hq_table_alloc(2, NULL) == NULL);
    int huge[6] = {1000, 1000, 1000, 1000, 1000, 1000};
    CHECK(hq_table_alloc(6, huge) == NULL);
    CHECK(hq_table_prepare(NULL, err, sizeof err) == HQ_EINPUT);
    hq_table_free(NULL);
  }
  CHECK_DONE();
}
