/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Time-history CSV files: both header styles, conversion to SI, and the bad inputs. Conversion
 * factors are exact by definition (ft = 0.3048 m, deg = pi/180 rad). */
#include <math.h>

#include "check.h"
#include "hqkit/signal.h"

#define DEG (3.14159265358979323846 / 180)

static void test_header_cells(void) {
  char name[64], unit[32], err[128];
  hq_unit u;
  int has, off;
  CHECK(hq_timehist_parse_header("beta [deg]", name, sizeof name, unit, sizeof unit, &u, &has, &off, err,
                                 sizeof err) == HQ_OK);
  CHECK_STR(name, "beta");
  CHECK_STR(unit, "deg");
  CHECK(has == 1 && hq_dim_equal(u.dim, HQ_DIM_ANGLE));
  CHECK_REL(u.scale, DEG, 1e-15, 0);
  CHECK(hq_timehist_parse_header(" VT (ft/s) ", name, sizeof name, unit, sizeof unit, &u, &has, &off, err,
                                 sizeof err) == HQ_OK);
  CHECK_STR(name, "VT");
  CHECK_REL(u.scale, 0.3048, 1e-15, 0);
  CHECK(hq_timehist_parse_header("p_deg_s", name, sizeof name, unit, sizeof unit, &u, &has, &off, err,
                                 sizeof err) == HQ_OK);
  CHECK_STR(name, "p");
  CHECK_STR(unit, "deg/s");
  CHECK(hq_dim_equal(u.dim, HQ_DIM_RATE));
  CHECK(hq_timehist_parse_header("vt_kt", name, sizeof name, unit, sizeof unit, &u, &has, &off, err,
                                 sizeof err) == HQ_OK);
  CHECK_REL(u.scale, 1852.0 / 3600, 1e-15, 0);
  CHECK(hq_timehist_parse_header("roll_rate", name, sizeof name, unit, sizeof unit, &u, &has, &off, err,
                                 sizeof err) == HQ_OK);
  CHECK_STR(name, "roll_rate");
  CHECK(has == 0);
  CHECK(hq_timehist_parse_header("nz [g]", name, sizeof name, unit, sizeof unit, &u, &has, &off, err,
                                 sizeof err) == HQ_OK);
  CHECK(has == 1 && u.scale == 1.0 && hq_dim_equal(u.dim, HQ_DIM_NONE));
  CHECK(hq_timehist_parse_header("x [-]", name, sizeof name, unit, sizeof unit, &u, &has, &off, err,
                                 sizeof err) == HQ_OK);
  CHECK(has == 1 && u.scale == 1.0);
  /* bad cells */
  CHECK(hq_timehist_parse_header("beta [furlong]", name, sizeof name, unit, sizeof unit, &u, &has, &off, err,
                                 sizeof err) == HQ_EINPUT);
  CHECK(off == 6);
  CHECK(hq_timehist_parse_header("beta deg]", name, sizeof name, unit, sizeof unit, &u, &has, &off, err,
                                 sizeof err) == HQ_EINPUT);
  CHECK(hq_timehist_parse_header("[deg]", name, sizeof name, unit, sizeof unit, &u, &has, &off, err,
                                 sizeof err) == HQ_EINPUT);
  CHECK(hq_timehist_parse_header("  ", name, sizeof name, unit, sizeof unit, &u, &has, &off, err,
                                 sizeof err) == HQ_EINPUT);
  /* truncation is safe */
  char small[4];
  CHECK(hq_timehist_parse_header("sideslip [deg]", small, sizeof small, unit, sizeof unit, &u, &has, &off, err,
                                 sizeof err) == HQ_OK);
  CHECK_STR(small, "sid");
}

static void test_files(void) {
  hq_diag d;
  hq_timehist *h = hq_timehist_read("tests/signal/data/th_hqkit.csv", &d);
  CHECK(h != NULL);
  if (h) {
    CHECK(h->ncol == 5 && h->n == 3);
    int b = hq_timehist_column(h, "beta"), v = hq_timehist_column(h, "VT");
    CHECK(b == 1 && v == 3);
    CHECK(hq_timehist_column(h, "gamma") == -1);
    CHECK_REL(hq_timehist_col(h, b)[2], 3 * DEG, 1e-15, 0);
    CHECK_REL(hq_timehist_col(h, v)[1], 502 * 0.3048, 1e-15, 0);
    CHECK_REL(hq_timehist_col(h, 2)[0], 10 * DEG, 1e-15, 0);
    CHECK_REL(hq_timehist_col(h, 4)[2], 1.2, 1e-15, 0);
    CHECK_STR(h->units[1], "deg");
    hq_timehist_free(h);
  }
  h = hq_timehist_read("tests/signal/data/th_suffix.csv", &d);
  CHECK(h != NULL);
  if (h) {
    CHECK(h->ncol == 6);
    CHECK_STR(h->names[0], "time");
    CHECK_REL(hq_timehist_col(h, 0)[1], 0.5, 1e-15, 0);
    CHECK_REL(hq_timehist_col(h, hq_timehist_column(h, "beta"))[2], 3 * DEG, 1e-15, 0);
    CHECK_REL(hq_timehist_col(h, hq_timehist_column(h, "p"))[1], 20 * DEG, 1e-15, 0);
    CHECK_REL(hq_timehist_col(h, hq_timehist_column(h, "vt"))[0], 500 * 0.3048, 1e-15, 0);
    CHECK_REL(hq_timehist_col(h, hq_timehist_column(h, "alt"))[0], 1000 * 0.3048, 1e-15, 0);
    int rr = hq_timehist_column(h, "roll_rate");
    CHECK(rr == 5 && !h->has_unit[rr]);
    CHECK_REL(hq_timehist_col(h, rr)[2], 7, 1e-15, 0);
    hq_timehist_free(h);
  }
  h = hq_timehist_read("tests/signal/data/th_plain.csv", &d);
  CHECK(h != NULL);
  if (h) {
    CHECK_STR(h->names[0], "t");
    CHECK_REL(hq_timehist_col(h, 1)[1], 0.2, 1e-15, 0);
    hq_timehist_free(h);
  }
  h = hq_timehist_read("tests/signal/data/th_ms.csv", &d);
  CHECK(h != NULL);
  if (h) {
    CHECK_REL(hq_timehist_col(h, 0)[1], 0.5, 1e-15, 0);
    CHECK_REL(hq_timehist_col(h, 1)[1], 2, 1e-15, 0);
    hq_timehist_free(h);
  }
}

static void test_bad_files(void) {
  hq_diag d;
  CHECK(hq_timehist_read("tests/signal/data/th_badunit.csv", &d) == NULL);
  CHECK(d.status == HQ_EINPUT && d.line == 1 && d.column == 16);   /* 'furlong' starts at column 16 */
  CHECK(strstr(d.message, "furlong") != NULL);
  CHECK(hq_timehist_read("tests/signal/data/th_notime.csv", &d) == NULL);
  CHECK(d.status == HQ_EINPUT && d.line == 1 && d.column == 1);
  CHECK(strstr(d.message, "first column must be time") != NULL);
  CHECK(hq_timehist_read("tests/signal/data/th_nonmono.csv", &d) == NULL);
  CHECK(d.status == HQ_EINPUT && d.line == 4 && d.column == 1);
  CHECK(hq_timehist_read("tests/signal/data/th_badcell.csv", &d) == NULL);
  CHECK(d.status == HQ_EINPUT && d.line == 3 && d.column == 3);
  CHECK(hq_timehist_read("tests/signal/data/does_not_exist.csv", &d) == NULL);
  CHECK(d.status == HQ_EIO);
}

int main(void) {
  test_header_cells();
  test_files();
  test_bad_files();
  CHECK_DONE();
}
