/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The nonlinear Dutch-roll test against the linear model (hqkit issue 4): the F-16 at
 * VT 502 ft/s, h 0, xcg 0.30 (at 0.35 the bare airframe is statically unstable and departs over
 * a long run), trimmed, 10 s level, +-5 deg rudder doublet (1 s each half), free response to
 * 60 s, RK4 at 0.01 s; beta's logarithmic decrement gives wn and zeta within 2 % of the Dutch-roll
 * eigenvalue of the linear model at the same trim (the tolerance). The linear Dutch
 * roll itself is checked against the published lateral model (xcg 0.35) in test_f16_linear. */
#include "check.h"
#include "hqkit/study/run.h"

#define DEG (M_PI / 180.0)

int main(void)
{
  hq_diag d;
  hq_model *m = hq_model_load("models/f16/f16.yaml", &d);
  CHECK(m != NULL);
  if (!m) CHECK_DONE();
  hq_aircraft ac;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  CHECK(hq_aircraft_set_cg_mac(&ac, 0.30, &d) == HQ_OK);
  hq_trim_target t;
  hq_trim_target_init(&t);
  t.vt = 502 * 0.3048;
  hq_point_options opt;
  memset(&opt, 0, sizeof opt);
  opt.cls = HQ_CLASS_IV;
  opt.category = HQ_CAT_B;
  opt.dutch_roll = (hq_analysis_dutch_roll){1, "rudder", 10.0, 1.0, 5 * DEG, 60.0, 0.01};
  static hq_point_result r;
  CHECK(hq_point_evaluate(&ac, &t, &opt, &r, &d) == HQ_OK);
  CHECK(r.trimmed && r.linearized && r.dutch_sim.done && r.dutch_sim.ok);
  const hq_mode *dr = NULL;
  for (int k = 0; k < r.nmodes; k++)
    if (r.modes[k].kind == HQ_MODE_DUTCH_ROLL) dr = &r.modes[k];
  CHECK(dr != NULL);
  if (dr) {
    printf("linear: wn %.5f rad/s zeta %.5f; log decrement: wn %.5f zeta %.5f (%d peaks); fit: wn %.5f zeta %.5f\n", dr->wn,
           dr->zeta, r.dutch_sim.wn, r.dutch_sim.zeta, r.dutch_sim.npeaks, r.dutch_sim.fit_wn, r.dutch_sim.fit_zeta);
    CHECK_REL(r.dutch_sim.wn, dr->wn, 0.02, 0);     /* issue 4: within 2 % of the linear model */
    CHECK_REL(r.dutch_sim.zeta, dr->zeta, 0.02, 0);
    CHECK(r.has[HQ_CRIT_DUTCH_ROLL] && r.has[HQ_CRIT_DUTCH_ROLL_SIM]);
    CHECK(r.crit[HQ_CRIT_DUTCH_ROLL].level == r.crit[HQ_CRIT_DUTCH_ROLL_SIM].level);
  }
  CHECK(r.dutch_sim.nhist > 100 && r.dutch_sim.hist_t[r.dutch_sim.nhist - 1] > 59);
  /* a point trimmed at a given pitch attitude reports the flight path it flies: theta - alpha */
  static hq_point_result rt;
  t.theta_given = 1;
  t.theta = 5 * DEG;
  opt.dutch_roll.enabled = 0;
  CHECK(hq_point_evaluate(&ac, &t, &opt, &rt, &d) == HQ_OK);
  CHECK(rt.trimmed);
  CHECK_ABS(rt.gamma, 5 * DEG - rt.trim.x[HQ_X_ALPHA], 1e-9);
  CHECK(rt.gamma > 1 * DEG);
  hq_model_free(m);
  CHECK_DONE();
}
