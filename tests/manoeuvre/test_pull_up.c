/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The pull-up family. Two routes: the pitch input of the simulated 1.5 g pull-up, less the level
 * trim's, equals the static pull-up trim's increment within 0.2 deg (the tolerance), the
 * static trim being the pull-up through the run's path angle at its speed, altitude and nz 5 s
 * after the ramp; what is left between the two is the unsteadiness of that instant (alpha's
 * rate, checked small). On the F-16 (models/f16, 502 and 300 ft/s at sea level) and the Flying-V
 * (models/flying-v, M 0.3 at sea level, MLW at the forward CG, both datasets; MTOW's thrust cannot
 * hold the speed in the climb the pull-up turns into, which a static trim needs, and the speed
 * loop has ten times its default gain, which is the F-16's). The push-over reaches 0.5 g; the
 * approach pull-up is flown at 1.23 times the stall speed the trim finds; the take-off rotation
 * reaches 3 deg/s; the smallest elevator authority of a pull-up uses the whole travel. */
#include "check.h"
#include "hqkit/authority.h"
#include "hqkit/manoeuvre.h"
#include "hqkit/trim.h"
#include "load_model.h"
#include "trim_target.h"

#define FT 0.3048
#define DEG (M_PI / 180.0)

static double at_time(const hq_sim_history *h, const char *name, double t)
{
  int c = hq_sim_history_column(h, name), ct = hq_sim_history_column(h, "time");
  if (c < 0 || ct < 0) return NAN;
  const double *tt = hq_sim_history_col(h, ct), *v = hq_sim_history_col(h, c);
  for (size_t i = 0; i < h->n; i++)
    if (tt[i] >= t - 1e-9) return v[i];
  return NAN;
}

/* Fly the pull-up from the trim of target t0; compare with the static pull-up trim. */
static void pull_up_two_routes(const char *label, const hq_aircraft *ac, const hq_trim_target *t0, const char *pitch,
                               double speed_gain)
{
  hq_trim_result r0, rp;
  if (trim_solve_target(ac, t0, &r0) != HQ_OK) { CHECK(0); return; }
  hq_manoeuvre_settings s;
  hq_manoeuvre_settings_default(&s);
  s.kp_speed *= speed_gain;
  s.kd_speed *= speed_gain;
  hq_manoeuvre_setup c = {ac, r0.x, r0.u, &s};
  hq_manoeuvre_result r;
  hq_sim_history *h = NULL;
  hq_diag d;
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("pull-up"), &c, &r, &h, &d) == HQ_OK);
  if (!h) { CHECK(0); return; }
  CHECK(r.met);
  double tr = hq_manoeuvre_symmetric_reached(&r);
  CHECK(tr > 1 && tr < r.run.t);
  int in = hq_model_input(ac->model, pitch);
  /* the comparison 5 s after the ramp: the short period has settled (alpha's rate is checked
   * below 0.2 deg/s), and the climb the pull-up turns into (10 to 16 deg) is still within the
   * thrust that holds the speed, which the static trim needs */
  double tc = 7.0;
  double alpha_rate = 2 * (at_time(h, "alpha", tc) - at_time(h, "alpha", tc - 0.5));
  CHECK(fabs(alpha_rate) < 0.2 * DEG);
  double x[HQ_AC_MAX_STATES];
  x[HQ_X_VT] = at_time(h, "VT", tc), x[HQ_X_ALT] = at_time(h, "altitude", tc), x[HQ_X_ALPHA] = at_time(h, "alpha", tc);
  x[HQ_X_BETA] = 0, x[HQ_X_PHI] = 0, x[HQ_X_THETA] = at_time(h, "theta", tc);
  double nz = at_time(h, "nz", tc);
  char col[64];
  snprintf(col, sizeof col, "%s_input", pitch);
  double u_sim = at_time(h, col, tc);
  hq_trim_target tp = *t0;
  tp.kind = HQ_TRIM_PULLUP;
  tp.load_factor = nz;
  tp.vt = x[HQ_X_VT];
  tp.altitude = x[HQ_X_ALT];
  tp.gamma = hq_manoeuvre_gamma(x);
  if (trim_solve_target(ac, &tp, &rp) != HQ_OK) { CHECK(0); hq_sim_history_free(h); return; }
  double inc_sim = u_sim - r0.u[in], inc_trim = rp.u[in] - r0.u[in];
  printf("%-28s 1.5 g at t = %.2f s; at %.1f s nz %.4f g, gamma %.2f deg, alpha rate %.3f deg/s: %s increment "
         "simulated %+.4f deg, static pull-up trim %+.4f deg (diff %.4f)\n", label, tr, tc, nz, tp.gamma / DEG,
         alpha_rate / DEG, pitch, inc_sim / DEG, inc_trim / DEG,
         (inc_sim - inc_trim) / DEG);
  CHECK_ABS(inc_sim, inc_trim, 0.2 * DEG);
  hq_sim_history_free(h);
}

static void test_f16(void)
{
  hq_model *m = load("models/f16/f16.yaml");
  if (!m) return;
  hq_aircraft ac;
  hq_diag d;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  hq_trim_target t;
  hq_trim_target_init(&t);
  t.tol = 1e-12;
  t.vt = 502 * FT;
  pull_up_two_routes("F-16 502 ft/s", &ac, &t, "elevator", 1);
  t.vt = 300 * FT;
  pull_up_two_routes("F-16 300 ft/s", &ac, &t, "elevator", 1);
  hq_model_free(m);
}

static void test_flying_v(void)
{
  hq_model *m = load("models/flying-v/flying-v.yaml");
  if (!m) return;
  const char *datasets[] = {"vlm", "rans-calibrated"};
  for (int k = 0; k < 2; k++) {
    hq_aircraft ac;
    hq_diag d;
    CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK && hq_aircraft_set_mass_case(&ac, "MLW_forw0", &d) == HQ_OK &&
          hq_aircraft_set_dataset(&ac, datasets[k], &d) == HQ_OK);
    hq_condition cond;
    hq_condition_init(&cond);
    cond.speed_kind = HQ_AIRSPEED_MACH;
    cond.speed = 0.3;
    hq_trim_target t;
    CHECK(hq_condition_target(m, &cond, &t, &d) == HQ_OK);
    t.tol = 1e-12;
    char label[64];
    snprintf(label, sizeof label, "Flying-V M0.3 MLW %s", datasets[k]);
    pull_up_two_routes(label, &ac, &t, "elevator", 10);
  }
  hq_model_free(m);
}

/* The rest of the family on the F-16 at 502 ft/s: the push-over reaches 0.5 g; the approach
 * pull-up flies at 1.23 times the lowest trimmable speed, found here by the trim's own stall
 * search; the take-off rotation reaches 3 deg/s; the minimum elevator authority of the pull-up
 * at 300 ft/s uses the whole travel. */
static void test_family(void)
{
  hq_model *m = load("models/f16/f16.yaml");
  if (!m) return;
  hq_aircraft ac;
  hq_diag d;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  hq_trim_target t;
  hq_trim_target_init(&t);
  t.vt = 502 * FT;
  hq_trim_result r0;
  if (trim_solve_target(&ac, &t, &r0) != HQ_OK) { CHECK(0); hq_model_free(m); return; }
  hq_manoeuvre_settings s;
  hq_manoeuvre_settings_default(&s);
  hq_manoeuvre_setup c = {&ac, r0.x, r0.u, &s};
  hq_manoeuvre_result r;
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("push-over"), &c, &r, NULL, &d) == HQ_OK);
  CHECK(r.met && r.nchecks == 1 && r.check[0].value <= 0.5 && r.check[0].limit == 0.5);
  printf("push-over: nz %.4f g at its lowest, reached at %.2f s\n", r.check[0].value, r.check[0].time);
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("take-off-rotation"), &c, &r, NULL, &d) == HQ_OK);
  CHECK(r.met && r.check[0].value >= 3 * DEG);
  printf("take-off rotation (free air, at the condition's trim): q %.4f deg/s at its highest\n", r.check[0].value / DEG);

  /* the approach speed: 1.23 x the stall speed of the trim's own search, to its 0.05 m/s */
  const hq_manoeuvre_type *A = hq_manoeuvre_find("approach-pull-up");
  CHECK(A && A->stall_speed_factor == 1.23);
  hq_trim_target ta;
  double vs = NAN;
  CHECK(hq_manoeuvre_target(A, &ac, &t, &ta, &vs, &d) == HQ_OK);
  hq_trim_problem *p = hq_trim_alloc(&ac, &t, &d);
  static hq_trim_stall st;
  CHECK(p && hq_trim_stall_speed(p, t.vt, 0.05, &st, &d) == HQ_OK);
  hq_trim_free(p);
  CHECK_ABS(vs, st.speed, 1e-9);
  CHECK_ABS(ta.vt, 1.23 * st.speed, 1e-9);
  CHECK(ta.altitude == t.altitude && ta.kind == t.kind);
  printf("approach speed %.3f m/s = 1.23 x the stall speed %.3f m/s\n", ta.vt, vs);
  hq_trim_target same;
  CHECK(hq_manoeuvre_target(hq_manoeuvre_find("pull-up"), &ac, &t, &same, &vs, &d) == HQ_OK);
  CHECK(same.vt == t.vt && isnan(vs));

  /* the smallest elevator that still pulls 1.5 g at 300 ft/s: found below the data's, and the
   * answer's own run uses the whole travel (less would not do, by the bisection's bracket) */
  hq_authority_result ar;
  t.vt = 300 * FT;
  CHECK(hq_authority_search(hq_manoeuvre_find("pull-up"), &ac, &t, &s, "elevator", NULL, &ar, &d) == HQ_OK);
  CHECK(ar.verdict == HQ_AUTHORITY_FOUND && ar.k > 0 && ar.k < 1 && ar.k_fail < ar.k && ar.at_k.met);
  CHECK_ABS(fabs(ar.deflection), 25 * DEG, 0.01 * DEG);
  printf("pull-up at 300 ft/s: elevator authority factor %.4f (not met at %.4f), deflection %.3f deg\n", ar.k, ar.k_fail,
         ar.deflection / DEG);
  hq_model_free(m);
}

int main(void)
{
  test_f16();
  test_flying_v();
  test_family();
  CHECK_DONE();
}
