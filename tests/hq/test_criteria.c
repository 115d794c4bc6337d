/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Level evaluation against constructed cases whose answers follow from the MIL-F-8785C tables
 * (values as in spec/hq-criteria.md): every limit is probed on the boundary and one step either
 * side. Inclusive criteria pass on the boundary, strict ones (Dutch roll, spiral, roll-spiral)
 * fail on it; "up"/"dn" are the adjacent doubles. */
#include "check.h"
#include "hqkit/hq.h"

#include <math.h>

static hq_level_result R;  /* last result, for checks on limits and rule text */

static double up(double x) { return nextafter(x, INFINITY); }
static double dn(double x) { return nextafter(x, -INFINITY); }

/* Each returns the Level, or -status on error. */
static int sp(double z, hq_category k)
{
  hq_status s = hq_criteria_short_period_damping(z, k, &R, NULL);
  return s ? -(int)s : R.level;
}
static int cap(double wn, double na, hq_aircraft_class c, hq_category k)
{
  hq_status s = hq_criteria_cap(wn, na, c, k, &R, NULL);
  return s ? -(int)s : R.level;
}
static int ph(double z, double wn)
{
  hq_status s = hq_criteria_phugoid(z, wn, &R, NULL);
  return s ? -(int)s : R.level;
}
static int rm(double tau, hq_aircraft_class c, hq_category k)
{
  hq_status s = hq_criteria_roll_mode(tau, c, k, &R, NULL);
  return s ? -(int)s : R.level;
}
static int spi(double t2, int stable, hq_category k)
{
  hq_status s = hq_criteria_spiral(t2, stable, k, &R, NULL);
  return s ? -(int)s : R.level;
}
static int rs(double zw, hq_category k)
{
  hq_status s = hq_criteria_roll_spiral(zw, k, &R, NULL);
  return s ? -(int)s : R.level;
}
static int drx(double wn, double z, double pb, hq_aircraft_class c, hq_category k, int co_ga, int waive)
{
  hq_dutch_roll_options o = {co_ga, waive};
  hq_status s = hq_criteria_dutch_roll(wn, z, pb, c, k, &o, &R, NULL);
  return s ? -(int)s : R.level;
}
static int dr(double wn, double z, hq_aircraft_class c, hq_category k)
{
  return drx(wn, z, NAN, c, k, 0, 0);
}
static int rp(double t, hq_speed_range v, hq_aircraft_class c, hq_category k)
{
  hq_status s = hq_criteria_roll_performance(t, v, c, k, &R, NULL);
  return s ? -(int)s : R.level;
}

#define BAD (-(int)HQ_EINPUT)

static void test_short_period(void)
{
  /* Table IV, Cat A and C: L1 0.35-1.30, L2 0.25-2.00, L3 >= 0.15 (inclusive). */
  for (int k = HQ_CAT_A; k <= HQ_CAT_C; k += 2) {
    hq_category c = (hq_category)k;
    CHECK(sp(0.35, c) == 1);
    CHECK(sp(dn(0.35), c) == 2);
    CHECK(sp(1.30, c) == 1);
    CHECK(sp(up(1.30), c) == 2);
    CHECK(sp(0.25, c) == 2);
    CHECK(sp(dn(0.25), c) == 3);
    CHECK(sp(2.00, c) == 2);
    CHECK(sp(up(2.00), c) == 3);
    CHECK(sp(0.15, c) == 3);
    CHECK(sp(dn(0.15), c) == 4);
    CHECK(sp(5.0, c) == 3);  /* no Level 3 maximum */
  }
  /* Cat B: L1 0.30-2.00, L2 0.20-2.00. */
  CHECK(sp(0.30, HQ_CAT_B) == 1);
  CHECK(sp(dn(0.30), HQ_CAT_B) == 2);
  CHECK(sp(2.00, HQ_CAT_B) == 1);
  CHECK(sp(up(2.00), HQ_CAT_B) == 3);
  CHECK(sp(0.20, HQ_CAT_B) == 2);
  CHECK(sp(dn(0.20), HQ_CAT_B) == 3);
  CHECK(sp(0.15, HQ_CAT_B) == 3);
  CHECK(sp(dn(0.15), HQ_CAT_B) == 4);
  CHECK(sp(-0.1, HQ_CAT_B) == 4);
  CHECK(sp(0.32, HQ_CAT_A) == 2 && sp(0.32, HQ_CAT_B) == 1);
  /* limits and rule */
  CHECK(sp(0.3, HQ_CAT_A) == 2);
  CHECK_ABS(R.min[0], 0.35, 0);
  CHECK_ABS(R.max[0], 1.30, 0);
  CHECK_ABS(R.min[2], 0.15, 0);
  CHECK(isnan(R.max[2]));
  CHECK_STR(R.rule, "Level 1 needs zeta_sp >= 0.35; zeta_sp = 0.3");
  CHECK(strstr(R.source, "Table IV") != NULL);
  CHECK(sp(0.1, HQ_CAT_A) == 4 && strstr(R.note, "20,000 ft") != NULL);
  /* bad inputs */
  CHECK(sp(NAN, HQ_CAT_A) == BAD);
  CHECK(sp(INFINITY, HQ_CAT_A) == BAD);
  CHECK(sp(0.5, (hq_category)3) == BAD);
  CHECK(sp(0.5, (hq_category)-1) == BAD);
}

static void test_cap(void)
{
  /* CAP = wn^2/(n/alpha). Boundary cases use integers whose quotient rounds exactly to the
   * table value: 36/10 = 3.6, 100/10 = 10, 196/700 = 0.28, 16/100 = 0.16, 289/3400 = 0.085,
   * 361/9500 = 0.038, 144/1500 = 0.096. */
  CHECK(cap(6, 10, HQ_CLASS_IV, HQ_CAT_A) == 1);
  CHECK_ABS(R.value, 3.6, 0);
  CHECK(cap(6, dn(10), HQ_CLASS_IV, HQ_CAT_A) == 2);
  CHECK(cap(10, 10, HQ_CLASS_IV, HQ_CAT_A) == 2);
  CHECK(cap(10, dn(10), HQ_CLASS_IV, HQ_CAT_A) == 3);  /* no Level 3 maximum */
  CHECK(cap(14, 700, HQ_CLASS_IV, HQ_CAT_A) == 1);
  CHECK(cap(14, up(700), HQ_CLASS_IV, HQ_CAT_A) == 2);
  CHECK(cap(4, 100, HQ_CLASS_IV, HQ_CAT_A) == 2);
  CHECK(cap(4, up(100), HQ_CLASS_IV, HQ_CAT_A) == 4);  /* Level 3 needs CAP >= 0.16 */
  /* Cat A floors: wn_sp >= 1.0 (L1), 0.6 (L2), at any n/alpha (lines extended leftwards). */
  CHECK(cap(1.0, 2, HQ_CLASS_I, HQ_CAT_A) == 1);       /* CAP 0.5 */
  CHECK(cap(dn(1.0), 2, HQ_CLASS_I, HQ_CAT_A) == 2);
  CHECK(cap(0.6, 2, HQ_CLASS_I, HQ_CAT_A) == 2);       /* CAP 0.18 */
  CHECK(cap(dn(0.6), 2, HQ_CLASS_I, HQ_CAT_A) == 3);
  CHECK(cap(0.9, 0.5, HQ_CLASS_III, HQ_CAT_A) == 2);   /* CAP 1.62 fine, floor 1.0 decides */
  CHECK_STR(R.rule, "Level 1 needs wn_sp >= 1 rad/s; wn_sp = 0.9");
  CHECK(cap(1.2, 0.5, HQ_CLASS_III, HQ_CAT_A) == 1);   /* no n/alpha minimum in Cat A */
  CHECK(R.nterms == 3 && strcmp(R.term[2].name, "n/alpha") == 0 && isnan(R.term[2].min[0]));

  /* Cat B: 0.085-3.6 / 0.038-10 / >= 0.038; no floors. */
  CHECK(cap(17, 3400, HQ_CLASS_III, HQ_CAT_B) == 1);
  CHECK(cap(17, up(3400), HQ_CLASS_III, HQ_CAT_B) == 2);
  CHECK(cap(19, 9500, HQ_CLASS_III, HQ_CAT_B) == 2);
  CHECK(cap(19, up(9500), HQ_CLASS_III, HQ_CAT_B) == 4);
  CHECK(cap(6, 10, HQ_CLASS_III, HQ_CAT_B) == 1);
  CHECK(cap(6, dn(10), HQ_CLASS_III, HQ_CAT_B) == 2);
  CHECK(cap(10, 10, HQ_CLASS_III, HQ_CAT_B) == 2);
  CHECK(cap(10, dn(10), HQ_CLASS_III, HQ_CAT_B) == 3);
  CHECK(cap(0.3, 1, HQ_CLASS_III, HQ_CAT_B) == 1);     /* CAP 0.09, low wn allowed */

  /* Cat C, Class I (also II-C, IV): CAP 0.16 / 0.096; boxes L1 wn >= 0.87, n/a >= 2.7;
   * L2 wn >= 0.6, n/a >= 1.7; L3 wn >= 0.6. */
  CHECK(cap(4, 100, HQ_CLASS_I, HQ_CAT_C) == 1);
  CHECK(cap(4, up(100), HQ_CLASS_I, HQ_CAT_C) == 2);
  CHECK(cap(12, 1500, HQ_CLASS_I, HQ_CAT_C) == 2);     /* 0.096, not 0.036 (spec 13) */
  CHECK(cap(12, up(1500), HQ_CLASS_I, HQ_CAT_C) == 4);
  CHECK(cap(1.0, 20, HQ_CLASS_I, HQ_CAT_C) == 4);     /* CAP 0.05: Level 2 if 0.036 were right */
  CHECK(cap(6, 10, HQ_CLASS_I, HQ_CAT_C) == 1);
  CHECK(cap(6, dn(10), HQ_CLASS_I, HQ_CAT_C) == 2);
  CHECK(cap(1.2, 2.7, HQ_CLASS_I, HQ_CAT_C) == 1);     /* CAP 0.533 */
  CHECK(cap(1.2, dn(2.7), HQ_CLASS_I, HQ_CAT_C) == 2);
  CHECK_STR(R.rule, "Level 1 needs n/alpha >= 2.7 g/rad; n/alpha = 2.7");
  CHECK(cap(1.2, 1.7, HQ_CLASS_I, HQ_CAT_C) == 2);
  CHECK(cap(1.2, dn(1.7), HQ_CLASS_I, HQ_CAT_C) == 3);
  CHECK(cap(0.87, 3.0, HQ_CLASS_I, HQ_CAT_C) == 1);    /* CAP 0.252 */
  CHECK(cap(dn(0.87), 3.0, HQ_CLASS_I, HQ_CAT_C) == 2);
  CHECK(cap(0.6, 2.0, HQ_CLASS_I, HQ_CAT_C) == 2);     /* CAP 0.18 */
  CHECK(cap(dn(0.6), 2.0, HQ_CLASS_I, HQ_CAT_C) == 4); /* Fig. 3 note: wn > 0.6 for Level 3 */
  CHECK(cap(0.8, 3.0, HQ_CLASS_II_C, HQ_CAT_C) == 2);  /* II-C uses the Class I box */
  CHECK(cap(0.8, 3.0, HQ_CLASS_IV, HQ_CAT_C) == 2);
  CHECK(cap(0.8, 3.0, HQ_CLASS_III, HQ_CAT_C) == 1);   /* III box floor is 0.7 */
  CHECK(strstr(R.source, "Figure 3") != NULL);
  /* Cat C, Class II-L and III: L1 wn >= 0.7, n/a >= 2.0; L2 wn >= 0.4, n/a >= 1.0; L3 CAP only. */
  CHECK(cap(1.2, 2.0, HQ_CLASS_III, HQ_CAT_C) == 1);
  CHECK(cap(1.2, dn(2.0), HQ_CLASS_III, HQ_CAT_C) == 2);
  CHECK(cap(1.0, 1.0, HQ_CLASS_II_L, HQ_CAT_C) == 2);  /* n/a 1 < 2: L2 */
  CHECK(cap(1.0, dn(1.0), HQ_CLASS_II_L, HQ_CAT_C) == 3);
  CHECK(cap(0.7, 2.5, HQ_CLASS_III, HQ_CAT_C) == 1);   /* CAP 0.196 */
  CHECK(cap(dn(0.7), 2.5, HQ_CLASS_III, HQ_CAT_C) == 2);
  CHECK(cap(0.4, 1.2, HQ_CLASS_III, HQ_CAT_C) == 2);   /* CAP 0.133 */
  CHECK(cap(dn(0.4), 1.2, HQ_CLASS_III, HQ_CAT_C) == 3);
  CHECK(cap(0.3, 0.5, HQ_CLASS_III, HQ_CAT_C) == 3);   /* CAP 0.18: only the CAP line at L3 */
  CHECK(cap(0.3, 0.5, HQ_CLASS_I, HQ_CAT_C) == 4);     /* Class I: wn < 0.6 */
  CHECK(cap(12, 1500, HQ_CLASS_III, HQ_CAT_C) == 2);
  CHECK(cap(12, up(1500), HQ_CLASS_III, HQ_CAT_C) == 4);
  CHECK(cap(0.5, 1.0, HQ_CLASS_III, HQ_CAT_C) == 2 && strstr(R.note, "direct normal-force") != NULL);
  CHECK_ABS(R.value, 0.25, 1e-15);
  /* bad inputs */
  CHECK(cap(0, 2, HQ_CLASS_I, HQ_CAT_A) == BAD);
  CHECK(cap(-1, 2, HQ_CLASS_I, HQ_CAT_A) == BAD);
  CHECK(cap(1, 0, HQ_CLASS_I, HQ_CAT_A) == BAD);
  CHECK(cap(1, -3, HQ_CLASS_I, HQ_CAT_A) == BAD);
  CHECK(cap(1, NAN, HQ_CLASS_I, HQ_CAT_A) == BAD);
  CHECK(cap(INFINITY, 2, HQ_CLASS_I, HQ_CAT_A) == BAD);
  CHECK(cap(1, 2, (hq_aircraft_class)5, HQ_CAT_A) == BAD);
  CHECK(cap(1, 2, HQ_CLASS_I, (hq_category)7) == BAD);
}

static void test_phugoid(void)
{
  /* 3.2.1.2: L1 zeta >= 0.04, L2 zeta >= 0, L3 T2 = ln2/(-zeta wn) >= 55 s. */
  CHECK(ph(0.04, 0.1) == 1);
  CHECK(ph(dn(0.04), 0.1) == 2);
  CHECK(ph(0.0, 0.1) == 2);
  CHECK(ph(-1e-6, 0.1) == 3);
  double zb = -log(2.0) / (55.0 * 0.1);  /* -0.126: T2 = 55 s exactly */
  CHECK(ph(zb * (1 - 1e-9), 0.1) == 3);
  CHECK(ph(zb * (1 + 1e-9), 0.1) == 4);
  CHECK_ABS(R.min[2], zb, 1e-15);
  /* zeta -0.1, wn 0.1: T2 = 0.693/0.01 = 69.3 s (6.2.1) -> Level 3; zeta -0.2: 34.7 s -> 4 */
  CHECK(ph(-0.1, 0.1) == 3);
  CHECK_ABS(R.term[1].value, 69.3147, 1e-4);
  CHECK(ph(-0.2, 0.1) == 4);
  CHECK(strstr(R.rule, "Level 3 needs T2 >= 55 s") != NULL);
  CHECK(ph(0.7941, 0.18976) == 1);  /* F-16 published longitudinal model phugoid (data README) */
  CHECK(isinf(R.term[1].value));
  /* bad inputs */
  CHECK(ph(NAN, 0.1) == BAD);
  CHECK(ph(0.1, 0) == BAD);
  CHECK(ph(0.1, -0.2) == BAD);
  CHECK(ph(0.1, NAN) == BAD);
}

static void test_roll_mode(void)
{
  /* Table VII maxima (inclusive). Cat A, Class I and IV: 1.0 / 1.4 / 10 s. */
  CHECK(rm(1.0, HQ_CLASS_IV, HQ_CAT_A) == 1);
  CHECK(rm(up(1.0), HQ_CLASS_IV, HQ_CAT_A) == 2);
  CHECK(rm(1.4, HQ_CLASS_IV, HQ_CAT_A) == 2);
  CHECK(rm(up(1.4), HQ_CLASS_IV, HQ_CAT_A) == 3);
  CHECK(rm(10.0, HQ_CLASS_I, HQ_CAT_A) == 3);
  CHECK(rm(up(10.0), HQ_CLASS_I, HQ_CAT_A) == 4);
  CHECK(rm(1.2, HQ_CLASS_I, HQ_CAT_A) == 2);
  /* Cat A, Class II and III: 1.4 / 3.0 / 10 s (VITAL's 1.0 / 1.4 is wrong, spec 13). */
  CHECK(rm(1.2, HQ_CLASS_III, HQ_CAT_A) == 1);
  CHECK(rm(1.4, HQ_CLASS_III, HQ_CAT_A) == 1);
  CHECK(rm(up(1.4), HQ_CLASS_III, HQ_CAT_A) == 2);
  CHECK(rm(3.0, HQ_CLASS_II_L, HQ_CAT_A) == 2);
  CHECK(rm(up(3.0), HQ_CLASS_II_C, HQ_CAT_A) == 3);
  /* Cat B, all: 1.4 / 3.0 / 10 s. */
  CHECK(rm(1.2, HQ_CLASS_IV, HQ_CAT_B) == 1);
  CHECK(rm(1.4, HQ_CLASS_I, HQ_CAT_B) == 1);
  CHECK(rm(up(1.4), HQ_CLASS_I, HQ_CAT_B) == 2);
  CHECK(rm(3.0, HQ_CLASS_IV, HQ_CAT_B) == 2);
  CHECK(rm(up(3.0), HQ_CLASS_IV, HQ_CAT_B) == 3);
  CHECK(rm(10.0, HQ_CLASS_III, HQ_CAT_B) == 3);
  CHECK(rm(up(10.0), HQ_CLASS_III, HQ_CAT_B) == 4);
  /* Cat C: Class I, II-C, IV 1.0 / 1.4; Class II-L, III 1.4 / 3.0. */
  CHECK(rm(1.0, HQ_CLASS_II_C, HQ_CAT_C) == 1);
  CHECK(rm(up(1.0), HQ_CLASS_II_C, HQ_CAT_C) == 2);
  CHECK(rm(1.4, HQ_CLASS_IV, HQ_CAT_C) == 2);
  CHECK(rm(up(1.4), HQ_CLASS_IV, HQ_CAT_C) == 3);
  CHECK(rm(1.2, HQ_CLASS_II_L, HQ_CAT_C) == 1);
  CHECK(rm(3.0, HQ_CLASS_III, HQ_CAT_C) == 2);
  CHECK(rm(up(3.0), HQ_CLASS_III, HQ_CAT_C) == 3);
  CHECK(rm(up(10.0), HQ_CLASS_III, HQ_CAT_C) == 4);
  /* F-16 lateral model: tau_R = 1/3.615 = 0.28 s, Level 1 in every category (data README). */
  for (int k = HQ_CAT_A; k <= HQ_CAT_C; k++) CHECK(rm(1 / 3.61521, HQ_CLASS_IV, (hq_category)k) == 1);
  CHECK_STR(R.rule, "Level 1: tau_R 0.276609 <= 1");
  /* divergent roll mode, bad inputs */
  CHECK(rm(-0.5, HQ_CLASS_IV, HQ_CAT_A) == 4 && strstr(R.rule, "divergent") != NULL);
  CHECK(rm(0.0, HQ_CLASS_IV, HQ_CAT_A) == BAD);
  CHECK(rm(NAN, HQ_CLASS_IV, HQ_CAT_A) == BAD);
  CHECK(rm(1.0, (hq_aircraft_class)-1, HQ_CAT_A) == BAD);
}

static void test_spiral(void)
{
  /* Table VIII, T2 must exceed 12 / 8 / 4 s (Cat A, C) and 20 / 8 / 4 s (Cat B). */
  for (int k = HQ_CAT_A; k <= HQ_CAT_C; k += 2) {
    hq_category c = (hq_category)k;
    CHECK(spi(12.0, 0, c) == 2);
    CHECK(spi(up(12.0), 0, c) == 1);
    CHECK(spi(8.0, 0, c) == 3);
    CHECK(spi(up(8.0), 0, c) == 2);
    CHECK(spi(4.0, 0, c) == 4);
    CHECK(spi(up(4.0), 0, c) == 3);
  }
  CHECK(spi(10.0, 0, HQ_CAT_A) == 2);  /* Nelson's 8785B-like table would say Level 3 (spec 13) */
  CHECK(spi(20.0, 0, HQ_CAT_B) == 2);
  CHECK(spi(up(20.0), 0, HQ_CAT_B) == 1);
  CHECK(spi(15.0, 0, HQ_CAT_B) == 2 && spi(15.0, 0, HQ_CAT_C) == 1);
  CHECK(spi(8.0, 0, HQ_CAT_B) == 3);
  CHECK(spi(4.0, 0, HQ_CAT_B) == 4);
  CHECK_STR(R.rule, "Level 3 needs T2 > 4 s; T2 = 4");
  CHECK(spi(NAN, 1, HQ_CAT_A) == 1);   /* stable: passes, t2 ignored */
  CHECK(spi(0.5, 1, HQ_CAT_B) == 1);
  CHECK(spi(0.0, 0, HQ_CAT_A) == BAD);
  CHECK(spi(-3.0, 0, HQ_CAT_A) == BAD);
  CHECK(spi(NAN, 0, HQ_CAT_A) == BAD);
  CHECK(spi(10.0, 0, (hq_category)4) == BAD);
}

static void test_roll_spiral(void)
{
  /* 3.3.1.4: zeta*wn must exceed 0.5 / 0.3 / 0.15 rad/s in Cat B and C; not permitted in A. */
  for (int k = HQ_CAT_B; k <= HQ_CAT_C; k++) {
    hq_category c = (hq_category)k;
    CHECK(rs(0.5, c) == 2);
    CHECK(rs(up(0.5), c) == 1);
    CHECK(rs(0.3, c) == 3);
    CHECK(rs(up(0.3), c) == 2);
    CHECK(rs(0.15, c) == 4);
    CHECK(rs(up(0.15), c) == 3);
    CHECK(rs(-0.1, c) == 4);
  }
  CHECK(rs(2.0, HQ_CAT_A) == 4 && strstr(R.rule, "not permitted in Category A") != NULL);
  CHECK(rs(NAN, HQ_CAT_B) == BAD);
  CHECK(rs(0.5, (hq_category)3) == BAD);
}

static void test_dutch_roll(void)
{
  /* F-16 published lateral model: wn 3.09239, zeta 0.1367 (data/f16-stevens-lewis/README.md:
   * Level 1 for Cat B, Level 2 for Cat A because zeta_min 0.19 governs). */
  CHECK(dr(3.09239, 0.1367, HQ_CLASS_IV, HQ_CAT_A) == 2);
  CHECK_ABS(R.min[0], 0.19, 0);                          /* 0.35/3.09 = 0.113 < 0.19 */
  CHECK(strstr(R.rule, "zeta_req = zeta_min 0.19 >= (zeta*wn)_min/wn = 0.113") != NULL);
  CHECK(dr(3.09239, 0.1367, HQ_CLASS_IV, HQ_CAT_B) == 1);
  CHECK(dr(3.09239, 0.1367, HQ_CLASS_III, HQ_CAT_B) == 1);
  CHECK(dr(3.09239, 0.1367, HQ_CLASS_IV, HQ_CAT_C) == 1);

  /* (zeta*wn)_min governs: Class III Cat C wn 0.43: zeta_req = 0.10/0.43 = 0.233 > 0.08. */
  CHECK(dr(0.43, 0.2, HQ_CLASS_III, HQ_CAT_C) == 2);
  CHECK_ABS(R.min[0], 0.10 / 0.43, 1e-15);
  CHECK_ABS(R.min[1], 0.05 / 0.43, 1e-15);
  CHECK_ABS(R.min[2], 0.0, 0);
  CHECK_STR(R.rule, "Level 1 needs zeta > zeta_req = (zeta*wn)_min/wn = 0.1/0.43 = 0.233 > zeta_min 0.08; zeta = 0.2");
  CHECK(dr(0.43, 0.2, HQ_CLASS_III, HQ_CAT_B) == 2);    /* Cat B: 0.15/0.43 = 0.349 */
  CHECK(strstr(R.rule, "0.15/0.43 = 0.349 > zeta_min 0.08") != NULL);
  /* each side of a governing (zeta*wn)_min/wn: Class IV Cat A wn 1.5, 0.35/1.5 = 0.2333 > 0.19 */
  double zr = 0.35 / 1.5;
  CHECK(dr(1.5, zr * (1 + 1e-12), HQ_CLASS_IV, HQ_CAT_A) == 1);
  CHECK(dr(1.5, zr, HQ_CLASS_IV, HQ_CAT_A) == 2);       /* "shall exceed": equality fails */
  CHECK(dr(1.5, 0.21, HQ_CLASS_IV, HQ_CAT_A) == 2);     /* above zeta_min 0.19, below 0.233 */

  /* zeta_min governs, strict at each Level: Class IV Cat B wn 3.0 (0.15/3 = 0.05 < 0.08). */
  CHECK(dr(3.0, 0.08, HQ_CLASS_IV, HQ_CAT_B) == 2);
  CHECK(dr(3.0, up(0.08), HQ_CLASS_IV, HQ_CAT_B) == 1);
  CHECK(dr(3.0, 0.02, HQ_CLASS_IV, HQ_CAT_B) == 3);     /* L2: 0.02 vs 0.05/3 = 0.0167 */
  CHECK(dr(3.0, up(0.02), HQ_CLASS_IV, HQ_CAT_B) == 2);
  CHECK(dr(3.0, 0.0, HQ_CLASS_IV, HQ_CAT_B) == 4);      /* L3 needs zeta > 0 */
  CHECK(dr(3.0, 1e-9, HQ_CLASS_IV, HQ_CAT_B) == 3);
  /* negative damping */
  CHECK(dr(2.0, -0.05, HQ_CLASS_III, HQ_CAT_C) == 4);
  CHECK_STR(R.rule, "Level 3 needs zeta > zeta_req = zeta_min 0; zeta = -0.05");

  /* Class III cap: wn 0.45 Cat A: 0.35/0.45 = 0.778, capped at 0.7 for Class III only. */
  CHECK(dr(0.45, 0.72, HQ_CLASS_III, HQ_CAT_A) == 1);
  CHECK_ABS(R.min[0], 0.7, 0);
  CHECK(strstr(R.rule, "capped at 0.7 (Class III)") != NULL);
  CHECK(dr(0.45, 0.7, HQ_CLASS_III, HQ_CAT_A) == 2);    /* strict at the cap */
  CHECK(dr(0.45, 0.72, HQ_CLASS_II_L, HQ_CAT_A) == 2);  /* no cap: needs 0.778 */
  CHECK_ABS(R.min[0], 0.35 / 0.45, 1e-15);

  /* Roll-sideslip coupling: Class IV Cat B wn 2, |phi/beta| 10: wn^2|phi/beta| = 40 > 20;
   * (zeta*wn)_min = 0.15 + 0.014*20 = 0.43 (L1), 0.05 + 0.009*20 = 0.23 (L2), 0.005*20 = 0.1 (L3,
   * base "-"), so zeta_req = 0.215 / 0.115 / 0.05. */
  CHECK(drx(2.0, 0.2, 10, HQ_CLASS_IV, HQ_CAT_B, 0, 0) == 2);
  CHECK_ABS(R.min[0], 0.215, 1e-15);
  CHECK_ABS(R.min[1], 0.115, 1e-15);
  CHECK_ABS(R.min[2], 0.05, 1e-15);
  CHECK(strstr(R.note, "wn^2|phi/beta| = 40 > 20") != NULL);
  CHECK(drx(2.0, 0.2, -10, HQ_CLASS_IV, HQ_CAT_B, 0, 0) == 2);  /* |phi/beta| */
  CHECK(dr(2.0, 0.2, HQ_CLASS_IV, HQ_CAT_B) == 1);              /* unknown ratio: no increment */
  CHECK(strstr(R.note, "unknown") != NULL);
  CHECK(drx(2.0, 0.04, 10, HQ_CLASS_IV, HQ_CAT_B, 0, 0) == 4);  /* L3 needs 0.05 */
  CHECK(dr(2.0, 0.04, HQ_CLASS_IV, HQ_CAT_B) == 2);              /* L2 needs 0.05/2 = 0.025 */
  CHECK(drx(2.0, 0.2, 5, HQ_CLASS_IV, HQ_CAT_B, 0, 0) == 1);    /* exactly 20: no increment */
  CHECK_ABS(R.min[0], 0.08, 0);
  CHECK(drx(2.0, 0.2, up(5), HQ_CLASS_IV, HQ_CAT_B, 0, 0) == 1); /* just above: tiny increment */
  CHECK(R.min[0] == 0.08);  /* zeta_min still governs */
  CHECK(drx(2.0, 0.09, up(5), HQ_CLASS_IV, HQ_CAT_B, 0, 0) == 1);

  /* CO/GA row (Class IV, Cat A): zeta_min 0.4, wn_min 1.0, (zeta*wn)_min "-". */
  CHECK(drx(2.0, 0.3, NAN, HQ_CLASS_IV, HQ_CAT_A, 1, 0) == 2);
  CHECK(drx(2.0, 0.3, NAN, HQ_CLASS_IV, HQ_CAT_A, 0, 0) == 1);   /* other Cat A phases: 0.19/0.175 */
  CHECK(drx(2.0, 0.4, NAN, HQ_CLASS_IV, HQ_CAT_A, 1, 0) == 2);
  CHECK(drx(2.0, up(0.4), NAN, HQ_CLASS_IV, HQ_CAT_A, 1, 0) == 1);
  CHECK(drx(2.0, 0.3, NAN, HQ_CLASS_III, HQ_CAT_A, 1, 0) == 1);  /* row is Class IV only */
  /* ... with coupling, (zeta*wn)_min = the increment: |phi/beta| 30, wn 2: 120 > 20,
   * L1 1.4/2 = 0.7 > 0.4; L2 (0.05 + 0.9)/2 = 0.475. */
  CHECK(drx(2.0, 0.5, 30, HQ_CLASS_IV, HQ_CAT_A, 1, 0) == 2);
  CHECK_ABS(R.min[0], 0.7, 1e-15);
  CHECK_ABS(R.min[1], 0.475, 1e-15);
  CHECK(drx(2.0, 0.5, NAN, HQ_CLASS_IV, HQ_CAT_A, 1, 0) == 1);

  /* wn minimum (strict): 1.0 for Class I, IV in Cat A and C; 0.4 elsewhere. */
  CHECK(dr(1.0, 0.5, HQ_CLASS_IV, HQ_CAT_A) == 2);
  CHECK_STR(R.rule, "Level 1 needs wn_d > 1 rad/s; wn_d = 1");
  CHECK(dr(up(1.0), 0.5, HQ_CLASS_IV, HQ_CAT_A) == 1);
  CHECK(dr(1.0, 0.5, HQ_CLASS_I, HQ_CAT_C) == 2);
  CHECK(dr(1.0, 0.5, HQ_CLASS_II_L, HQ_CAT_C) == 1);
  CHECK(dr(0.4, 0.5, HQ_CLASS_IV, HQ_CAT_B) == 4);
  CHECK(dr(up(0.4), 0.5, HQ_CLASS_IV, HQ_CAT_B) == 1);  /* zeta_req 0.15/0.4 = 0.375 */
  CHECK(dr(0.35, 0.5, HQ_CLASS_IV, HQ_CAT_B) == 4);
  CHECK(drx(0.35, 0.5, NAN, HQ_CLASS_IV, HQ_CAT_B, 0, 1) == 4);   /* waiver is Class III only */
  /* Class III below 0.4: applied by default (and reported waivable), waived on request. */
  CHECK(dr(0.35, 0.5, HQ_CLASS_III, HQ_CAT_C) == 4);
  CHECK(strstr(R.note, "waivable") != NULL);
  CHECK(drx(0.35, 0.5, NAN, HQ_CLASS_III, HQ_CAT_C, 0, 1) == 1);  /* 0.10/0.35 = 0.286 */
  CHECK(strstr(R.note, "waived") != NULL && isnan(R.term[1].min[0]));
  CHECK(dr(0.35, 0.5, HQ_CLASS_III, HQ_CAT_B) == 4);  /* the reference paper omits wn in Cat B */
  CHECK(drx(0.3, 0.75, NAN, HQ_CLASS_III, HQ_CAT_A, 0, 1) == 1);  /* 0.35/0.3 capped at 0.7 */
  CHECK(dr(0.35, -0.1, HQ_CLASS_III, HQ_CAT_C) == 4);
  CHECK(strstr(R.rule, "and wn_d > 0.4") != NULL);
  /* Nelson's table has 0.15 for Cat C Class III Level 1 (zeta*wn); Table VI has 0.10. */
  CHECK(dr(1.0, 0.12, HQ_CLASS_III, HQ_CAT_C) == 1);

  /* bad inputs */
  CHECK(dr(0.0, 0.2, HQ_CLASS_IV, HQ_CAT_B) == BAD);
  CHECK(dr(-1.0, 0.2, HQ_CLASS_IV, HQ_CAT_B) == BAD);
  CHECK(dr(NAN, 0.2, HQ_CLASS_IV, HQ_CAT_B) == BAD);
  CHECK(dr(2.0, NAN, HQ_CLASS_IV, HQ_CAT_B) == BAD);
  CHECK(drx(2.0, 0.2, INFINITY, HQ_CLASS_IV, HQ_CAT_B, 0, 0) == BAD);
  CHECK(drx(2.0, 0.2, NAN, HQ_CLASS_IV, HQ_CAT_B, 1, 0) == BAD);   /* CO/GA is Category A */
  CHECK(dr(2.0, 0.2, (hq_aircraft_class)5, HQ_CAT_B) == BAD);
  CHECK(dr(2.0, 0.2, HQ_CLASS_IV, (hq_category)3) == BAD);
  hq_diag d;
  hq_diag_clear(&d);
  CHECK(hq_criteria_dutch_roll(-1, 0.2, NAN, HQ_CLASS_IV, HQ_CAT_B, NULL, &R, &d) == HQ_EINPUT);
  CHECK(d.status == HQ_EINPUT && strstr(d.message, "wn_d") != NULL);
  CHECK(hq_criteria_dutch_roll(2, 0.2, NAN, HQ_CLASS_IV, HQ_CAT_B, NULL, &R, &d) == HQ_OK);  /* NULL options */
}

static void test_roll_performance(void)
{
  /* Table IXf, Class III, time to 30 deg (inclusive). Cat A L 1.8 / 2.4 / 3.0 s. */
  CHECK(rp(1.8, HQ_SPEED_L, HQ_CLASS_III, HQ_CAT_A) == 1);
  CHECK(rp(up(1.8), HQ_SPEED_L, HQ_CLASS_III, HQ_CAT_A) == 2);
  CHECK(rp(2.4, HQ_SPEED_L, HQ_CLASS_III, HQ_CAT_A) == 2);
  CHECK(rp(up(2.4), HQ_SPEED_L, HQ_CLASS_III, HQ_CAT_A) == 3);
  CHECK(rp(3.0, HQ_SPEED_L, HQ_CLASS_III, HQ_CAT_A) == 3);
  CHECK(rp(up(3.0), HQ_SPEED_L, HQ_CLASS_III, HQ_CAT_A) == 4);
  /* Cat A M 1.5 / 2.0, H 2.0 / 2.5 ("1.5 / 1.8 / 2.5 s for Cat A" misreads the table). */
  CHECK(rp(1.5, HQ_SPEED_M, HQ_CLASS_III, HQ_CAT_A) == 1);
  CHECK(rp(1.6, HQ_SPEED_M, HQ_CLASS_III, HQ_CAT_A) == 2);
  CHECK(rp(2.0, HQ_SPEED_M, HQ_CLASS_III, HQ_CAT_A) == 2);
  CHECK(rp(up(2.0), HQ_SPEED_M, HQ_CLASS_III, HQ_CAT_A) == 3);
  CHECK(rp(2.0, HQ_SPEED_H, HQ_CLASS_III, HQ_CAT_A) == 1);
  CHECK(rp(2.5, HQ_SPEED_H, HQ_CLASS_III, HQ_CAT_A) == 2);
  CHECK(rp(up(2.5), HQ_SPEED_H, HQ_CLASS_III, HQ_CAT_A) == 3);
  CHECK(strcmp(R.term[0].name, "t_30deg") == 0 && strstr(R.source, "IXf") != NULL);
  /* Cat B: L 2.3 / 3.9, M 2.0 / 3.3, H 2.3 / 3.9, L3 5.0. */
  CHECK(rp(2.3, HQ_SPEED_L, HQ_CLASS_III, HQ_CAT_B) == 1);
  CHECK(rp(up(2.3), HQ_SPEED_L, HQ_CLASS_III, HQ_CAT_B) == 2);
  CHECK(rp(3.9, HQ_SPEED_H, HQ_CLASS_III, HQ_CAT_B) == 2);
  CHECK(rp(up(3.9), HQ_SPEED_H, HQ_CLASS_III, HQ_CAT_B) == 3);
  CHECK(rp(2.0, HQ_SPEED_M, HQ_CLASS_III, HQ_CAT_B) == 1);
  CHECK(rp(up(2.0), HQ_SPEED_M, HQ_CLASS_III, HQ_CAT_B) == 2);
  CHECK(rp(3.3, HQ_SPEED_M, HQ_CLASS_III, HQ_CAT_B) == 2);
  CHECK(rp(up(3.3), HQ_SPEED_M, HQ_CLASS_III, HQ_CAT_B) == 3);
  CHECK(rp(5.0, HQ_SPEED_M, HQ_CLASS_III, HQ_CAT_B) == 3);
  CHECK(rp(up(5.0), HQ_SPEED_M, HQ_CLASS_III, HQ_CAT_B) == 4);
  /* Cat C: 2.5 / 4.0 / 6.0 s at all speeds. */
  for (int v = HQ_SPEED_L; v <= HQ_SPEED_H; v++) {
    hq_speed_range s = (hq_speed_range)v;
    CHECK(rp(2.5, s, HQ_CLASS_III, HQ_CAT_C) == 1);
    CHECK(rp(up(2.5), s, HQ_CLASS_III, HQ_CAT_C) == 2);
    CHECK(rp(4.0, s, HQ_CLASS_III, HQ_CAT_C) == 2);
    CHECK(rp(up(4.0), s, HQ_CLASS_III, HQ_CAT_C) == 3);
    CHECK(rp(6.0, s, HQ_CLASS_III, HQ_CAT_C) == 3);
    CHECK(rp(up(6.0), s, HQ_CLASS_III, HQ_CAT_C) == 4);
  }
  CHECK_STR(R.rule, "Level 3 needs t_30deg <= 6 s; t_30deg = 6");
  /* Table IXa, Class I, II: angle by Class and Category; speed range ignored. */
  CHECK(rp(1.3, HQ_SPEED_VL, HQ_CLASS_I, HQ_CAT_A) == 1);
  CHECK(strcmp(R.term[0].name, "t_60deg") == 0);
  CHECK(rp(up(1.3), HQ_SPEED_VL, HQ_CLASS_I, HQ_CAT_A) == 2);
  CHECK(rp(2.6, HQ_SPEED_VL, HQ_CLASS_I, HQ_CAT_C) == 3);
  CHECK(rp(up(2.6), HQ_SPEED_VL, HQ_CLASS_I, HQ_CAT_C) == 4);
  CHECK(rp(3.8, HQ_SPEED_VL, HQ_CLASS_II_L, HQ_CAT_B) == 3);
  CHECK(strcmp(R.term[0].name, "t_45deg") == 0);
  CHECK(rp(1.8, HQ_SPEED_VL, HQ_CLASS_II_L, HQ_CAT_C) == 1);
  CHECK(strcmp(R.term[0].name, "t_30deg") == 0);
  CHECK(rp(1.0, HQ_SPEED_VL, HQ_CLASS_II_C, HQ_CAT_C) == 1);
  CHECK(strcmp(R.term[0].name, "t_25deg") == 0);
  CHECK(rp(up(1.0), HQ_SPEED_VL, HQ_CLASS_II_C, HQ_CAT_C) == 2);
  /* bad inputs */
  CHECK(rp(2.0, HQ_SPEED_VL, HQ_CLASS_III, HQ_CAT_A) == BAD);  /* VL is Class IV only */
  CHECK(rp(2.0, (hq_speed_range)7, HQ_CLASS_III, HQ_CAT_A) == BAD);
  CHECK(rp(1.0, HQ_SPEED_L, HQ_CLASS_IV, HQ_CAT_A) == BAD);    /* not implemented */
  CHECK(rp(0.0, HQ_SPEED_L, HQ_CLASS_III, HQ_CAT_A) == BAD);
  CHECK(rp(NAN, HQ_SPEED_L, HQ_CLASS_III, HQ_CAT_A) == BAD);
  CHECK(rp(1.0, HQ_SPEED_L, HQ_CLASS_III, (hq_category)5) == BAD);
}

int main(void)
{
  test_short_period();
  test_cap();
  test_phugoid();
  test_roll_mode();
  test_spiral();
  test_roll_spiral();
  test_dutch_roll();
  test_roll_performance();
  CHECK_DONE();
}
