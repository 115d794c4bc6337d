/* SPDX-License-Identifier: GPL-3.0-or-later */
/* hq_point_grade on constructed modes with known Levels (MIL-F-8785C thresholds as in
 * ../shared/spec/hq-criteria.md): each mode kind, split real roots, the worst Level. */
#include "check.h"
#include "hqkit/study/run.h"

static hq_mode mode(hq_mode_kind kind, double re, double im)
{
  hq_mode m;
  memset(&m, 0, sizeof m);
  m.kind = kind;
  m.re = re;
  m.im = im;
  m.wn = sqrt(re * re + im * im);
  m.zeta = im != 0 ? -re / m.wn : (re < 0 ? 1 : -1);
  m.phi_beta = NAN;
  m.oscillatory = im != 0;
  return m;
}

static void add(hq_point_result *r, hq_mode m) { r->modes[r->nmodes++] = m; }

int main(void)
{
  hq_point_result r;
  /* short period wn 3, zeta 0.5; n/alpha 20 g/rad -> CAP 0.45 (Cat A Level 1: 0.28..3.6, wn >= 1) */
  memset(&r, 0, sizeof r);
  r.n_alpha = 20;
  add(&r, mode(HQ_MODE_SHORT_PERIOD, -1.5, 3 * sqrt(0.75)));
  add(&r, mode(HQ_MODE_PHUGOID, -0.002, 0.1));      /* zeta 0.02: Level 2 (0 <= zeta < 0.04) */
  add(&r, mode(HQ_MODE_ROLL_SUBSIDENCE, -2, 0));    /* tau_R 0.5 s: Level 1 (Class IV Cat A: 1.0 s) */
  add(&r, mode(HQ_MODE_SPIRAL, 0.05, 0));           /* T2 = ln2/0.05 = 13.9 s: Cat A Level 1 needs 12 s */
  add(&r, mode(HQ_MODE_DUTCH_ROLL, -0.42264, 3.06337)); /* F-16 lateral: Class IV Cat A Level 2 (data README) */
  hq_point_grade(&r, HQ_CLASS_IV, HQ_CAT_A);
  CHECK(r.has[HQ_CRIT_SHORT_PERIOD] && r.crit[HQ_CRIT_SHORT_PERIOD].level == 1);
  CHECK(r.has[HQ_CRIT_CAP] && r.crit[HQ_CRIT_CAP].level == 1);
  CHECK_REL(r.crit[HQ_CRIT_CAP].value, 9.0 / 20.0, 1e-12, 0);
  CHECK(r.has[HQ_CRIT_PHUGOID] && r.crit[HQ_CRIT_PHUGOID].level == 2);
  CHECK(r.has[HQ_CRIT_ROLL_MODE] && r.crit[HQ_CRIT_ROLL_MODE].level == 1);
  CHECK_REL(r.crit[HQ_CRIT_ROLL_MODE].value, 0.5, 1e-12, 0);
  CHECK(r.has[HQ_CRIT_SPIRAL] && r.crit[HQ_CRIT_SPIRAL].level == 1);
  CHECK(r.has[HQ_CRIT_DUTCH_ROLL] && r.crit[HQ_CRIT_DUTCH_ROLL].level == 2);
  CHECK(!r.has[HQ_CRIT_ROLL_SPIRAL] && !r.has[HQ_CRIT_DUTCH_ROLL_SIM]);
  CHECK(r.worst_level == 2);
  /* the same spiral in Category B needs 20 s: Level 2; the Dutch roll is Level 1 there */
  hq_point_grade(&r, HQ_CLASS_IV, HQ_CAT_B);
  CHECK(r.crit[HQ_CRIT_SPIRAL].level == 2 && r.crit[HQ_CRIT_DUTCH_ROLL].level == 1);

  /* split short period with an unstable root (F-16 at xcg 0.35: -1.9118, +0.09755): no Level */
  memset(&r, 0, sizeof r);
  r.n_alpha = 20;
  add(&r, mode(HQ_MODE_SHORT_PERIOD_SPLIT, -1.9118, 0));
  add(&r, mode(HQ_MODE_SHORT_PERIOD_SPLIT, 0.09755, 0));
  add(&r, mode(HQ_MODE_PHUGOID, -0.1507, 0.11533));
  hq_point_grade(&r, HQ_CLASS_IV, HQ_CAT_B);
  CHECK(r.has[HQ_CRIT_SHORT_PERIOD] && r.crit[HQ_CRIT_SHORT_PERIOD].level == HQ_LEVEL_WORSE);
  CHECK(!r.has[HQ_CRIT_CAP]);
  CHECK(r.worst_level == HQ_LEVEL_WORSE);

  /* split but stable (-2, -0.5): equivalent wn = 1, zeta = 1.25 -> Cat B Level 1 (0.30..2.00) */
  memset(&r, 0, sizeof r);
  r.n_alpha = 10;
  add(&r, mode(HQ_MODE_SHORT_PERIOD_SPLIT, -2, 0));
  add(&r, mode(HQ_MODE_SHORT_PERIOD_SPLIT, -0.5, 0));
  hq_point_grade(&r, HQ_CLASS_III, HQ_CAT_B);
  CHECK_REL(r.crit[HQ_CRIT_SHORT_PERIOD].value, 1.25, 1e-12, 0);
  CHECK(r.crit[HQ_CRIT_SHORT_PERIOD].level == 1);
  CHECK(r.has[HQ_CRIT_CAP] && r.crit[HQ_CRIT_CAP].level == 1); /* CAP 0.1 >= 0.085 */

  /* split phugoid with an unstable root: T2 = ln2/0.01 = 69 s >= 55 s -> Level 3; 0.02 -> 35 s, worse */
  memset(&r, 0, sizeof r);
  add(&r, mode(HQ_MODE_PHUGOID_SPLIT, -0.3, 0));
  add(&r, mode(HQ_MODE_PHUGOID_SPLIT, 0.01, 0));
  hq_point_grade(&r, HQ_CLASS_III, HQ_CAT_B);
  CHECK(r.crit[HQ_CRIT_PHUGOID].level == 3);
  r.modes[1].re = 0.02;
  hq_point_grade(&r, HQ_CLASS_III, HQ_CAT_B);
  CHECK(r.crit[HQ_CRIT_PHUGOID].level == HQ_LEVEL_WORSE);

  /* coupled roll-spiral oscillation zeta*wn 0.4 rad/s, Cat B: Level 2 (> 0.3, not > 0.5) */
  memset(&r, 0, sizeof r);
  add(&r, mode(HQ_MODE_ROLL_SPIRAL, -0.4, 0.8));
  hq_point_grade(&r, HQ_CLASS_III, HQ_CAT_B);
  CHECK(r.has[HQ_CRIT_ROLL_SPIRAL] && r.crit[HQ_CRIT_ROLL_SPIRAL].level == 2);
  CHECK(!r.has[HQ_CRIT_ROLL_MODE] && !r.has[HQ_CRIT_SPIRAL]);

  /* stable spiral: Level 1 whatever the category */
  memset(&r, 0, sizeof r);
  add(&r, mode(HQ_MODE_SPIRAL, -0.01, 0));
  hq_point_grade(&r, HQ_CLASS_III, HQ_CAT_C);
  CHECK(r.crit[HQ_CRIT_SPIRAL].level == 1);
  /* the summary of a study: trimmed points by worst Level (what hqkit run prints) */
  {
    static hq_point_result res[4];
    hq_study st = {.npoints = 4, .results = res};
    res[0].trimmed = 1, res[0].worst_level = 2;
    res[1].trimmed = 1, res[1].worst_level = HQ_LEVEL_WORSE;
    res[2].trimmed = 0, res[2].worst_level = 0;
    res[3].trimmed = 1, res[3].worst_level = 2;
    hq_study_summary sum;
    hq_study_summarize(&st, &sum);
    CHECK(sum.points == 4 && sum.trimmed == 3);
    CHECK(sum.by_worst_level[0] == 0 && sum.by_worst_level[2] == 2 && sum.by_worst_level[4] == 1);
  }
  CHECK_DONE();
}
