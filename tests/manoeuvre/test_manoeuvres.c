/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The manoeuvre library on the F-16 (models/f16) at its nominal trim (502 ft/s, sea level):
 * the index; the trim margin against the trim's own deflection; the steady-heading sideslip's
 * settled deflections against the static sideslip trim at the state it settled at (two routes)
 * and its verdict (the F-16 needs far more than 2 deg of bank to hold a 30 kt crosswind's
 * sideslip); bank-to-bank met with the time it took; a run that diverges ends with its reason
 * as the first failed check; settings the aircraft cannot fly. */
#include <gsl/gsl_errno.h>

#include "check.h"
#include "hqkit/manoeuvre.h"
#include "hqkit/trim.h"
#include "load_model.h"
#include "trim_target.h"

#define FT 0.3048
#define DEG (M_PI / 180.0)
#define KT (1852.0 / 3600.0)

static hq_manoeuvre_settings f16_settings(void)
{
  hq_manoeuvre_settings s;
  hq_manoeuvre_settings_default(&s);
  /* the method's rudder gains limit-cycle on the F-16 (test_pilot.c); 60 and 15 still do, 40 and
   * 10 leave a proportional offset of 6 % of the crosswind's sideslip */
  s.gains.kp_sideslip = 40;
  s.gains.kd_sideslip = 10;
  return s;
}

static double last(const hq_sim_history *h, const char *name)
{
  int c = hq_sim_history_column(h, name);
  return c >= 0 && h->n ? hq_sim_history_col(h, c)[h->n - 1] : NAN;
}

static const hq_manoeuvre_check *find_check(const hq_manoeuvre_result *r, const char *name)
{
  for (int i = 0; i < r->nchecks; i++)
    if (strcmp(r->check[i].name, name) == 0) return &r->check[i];
  return NULL;
}

static void print_result(const hq_manoeuvre_result *r)
{
  printf("%s: %s", r->type->name, r->met ? "met" : "not met");
  if (r->first_failed >= 0) printf(" (first failed: %s at %.2f s)", r->check[r->first_failed].name, r->check[r->first_failed].time);
  printf("\n");
  for (int i = 0; i < r->nchecks; i++) {
    const hq_manoeuvre_check *c = &r->check[i];
    double k = hq_manoeuvre_check_scale(c);
    printf("  %-22s value %9.4f %s, limit %9.4f, margin %9.4f %s\n", c->name, c->value * k, c->unit, c->limit * k,
           c->margin * k, c->met ? "" : "(not met)");
  }
}

static void test_index(void)
{
  CHECK(hq_manoeuvre_count() >= 4);
  for (int i = 0; i < hq_manoeuvre_count(); i++) {
    const hq_manoeuvre_type *T = hq_manoeuvre_at(i);
    CHECK(T && T->name && T->requirement && T->source && T->sizes && T->plan && T->check);
    CHECK(hq_manoeuvre_find(T->name) == T);
  }
  CHECK(hq_manoeuvre_at(hq_manoeuvre_count()) == NULL);
  CHECK(hq_manoeuvre_find("loop-the-loop") == NULL);
}

static void test_trim_margin(const hq_manoeuvre_setup *c, const hq_trim_result *r0)
{
  hq_manoeuvre_result r;
  hq_diag d;
  hq_sim_history *h = (hq_sim_history *)1;
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("trim-margin"), c, &r, &h, &d) == HQ_OK);
  CHECK(h == NULL);   /* no run */
  print_result(&r);
  int ee = hq_model_effector(c->ac->model, "elevator");
  const hq_manoeuvre_check *k = find_check(&r, "pitch surfaces at trim");
  CHECK(k && r.met);
  if (k) {
    CHECK_ABS(k->value, r0->out.deflection[ee], 1e-12);   /* the trim's own elevator */
    CHECK_ABS(k->margin, 20 * DEG - fabs(r0->out.deflection[ee]), 1e-12);
  }
}

static void test_steady_heading_sideslip(const hq_manoeuvre_setup *c)
{
  hq_manoeuvre_result r;
  hq_diag d;
  hq_sim_history *h = NULL;
  hq_manoeuvre_settings s = *c->set;
  s.settle = 240;   /* the phugoid, held by the speed and path loops, settles slowly */
  hq_manoeuvre_setup c2 = *c;
  c2.set = &s;
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("steady-heading-sideslip"), &c2, &r, &h, &d) == HQ_OK);
  if (!h) { CHECK(0); return; }
  print_result(&r);
  /* the commanded sideslip: asin(30 kt / V_CAS), V_CAS = TAS at sea level */
  const hq_manoeuvre_check *b = find_check(&r, "sideslip held"), *ph = find_check(&r, "bank held");
  CHECK(b && ph);
  if (b) CHECK_REL(b->limit, asin(30 * KT / (502 * FT)), 1e-9, 0);
  if (b) CHECK(b->met);
  if (ph) CHECK(!ph->met && ph->value > 5 * DEG);  /* the F-16 banks about 16 deg for it */
  CHECK(!r.met && r.check[r.first_failed].met == 0);
  /* two routes: the static sideslip trim at the state the run settled at */
  hq_trim_target t;
  hq_trim_target_init(&t);
  t.kind = HQ_TRIM_SIDESLIP;
  t.vt = r.run.x[HQ_X_VT];
  t.beta = r.run.x[HQ_X_BETA];
  t.gamma = hq_manoeuvre_gamma(r.run.x);
  t.altitude = r.run.x[HQ_X_ALT];
  t.tol = 1e-12;
  hq_trim_result rs;
  if (trim_solve_target(c->ac, &t, &rs) == HQ_OK) {
    const char *eff[] = {"aileron", "rudder", "elevator"};
    for (int k = 0; k < 3; k++) {
      int e = hq_model_effector(c->ac->model, eff[k]);
      printf("  %-8s settled %.5f deg, static trim %.5f deg\n", eff[k], last(h, eff[k]) / DEG, rs.out.deflection[e] / DEG);
      CHECK_ABS(last(h, eff[k]), rs.out.deflection[e], 0.02 * DEG);   /* the issue asks 0.1 deg */
    }
    CHECK_ABS(r.run.x[HQ_X_PHI], rs.x[HQ_X_PHI], 0.05 * DEG);
  } else {
    CHECK(0);
  }
  hq_sim_history_free(h);
}

static void test_bank_to_bank(const hq_manoeuvre_setup *c)
{
  hq_manoeuvre_result r;
  hq_diag d;
  hq_sim_history *h = NULL;
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("bank-to-bank"), c, &r, &h, &d) == HQ_OK);
  if (!h) { CHECK(0); return; }
  print_result(&r);
  const hq_manoeuvre_check *tk = find_check(&r, "time -30 to +30 deg"), *g = find_check(&r, "flight path in 0-5 deg");
  CHECK(tk && g);
  if (tk) CHECK(tk->met && tk->value > 0.5 && tk->value < 7);
  if (g) CHECK(g->met);
  int ea = hq_model_effector(c->ac->model, "aileron");
  CHECK(fabs(r.max_deflection[ea]) > 1 * DEG && r.max_rate[ea] > 0);
  printf("  aileron: largest %.2f deg, fastest %.1f deg/s; bank at the end %.3f deg\n", r.max_deflection[ea] / DEG,
         r.max_rate[ea] / DEG, last(h, "phi") / DEG);
  /* the roll at full aileron input says so; the surface's time on a stop as the history has it (the
   * F-16's aileron input at its range leaves the surface short of its stop) */
  const double *t = hq_sim_history_col(h, hq_sim_history_column(h, "time"));
  const double *a = hq_sim_history_col(h, hq_sim_history_column(h, "aileron"));
  const hq_effector *e = &c->ac->model->effectors[ea];
  double on = 0, from = NAN;
  for (size_t i = 0; i < h->n; i++)
    if (fmin(e->max - a[i], a[i] - e->min) < 1e-6 * DEG) {
      if (isnan(from)) from = t[i];
      if (i > 0) on += t[i] - t[i - 1];
    }
  printf("  aileron on a stop %.2f s from t = %.2f s; saturation: %s\n", r.on_stop[ea], r.on_stop_from[ea], r.saturation);
  CHECK(r.on_stop[ea] == on && (r.on_stop_from[ea] == from || (isnan(from) && isnan(r.on_stop_from[ea]))));
  CHECK(r.saturated[0] > 0.5 && strstr(r.saturation, "roll (aileron) at its range from t = ") &&
        !strstr(r.saturation, "on a stop: ") == !(on > 0));
  char sat[400];
  hq_manoeuvre_saturated_before(&r, r.saturated_from[0], sat, sizeof sat);
  CHECK(strncmp(sat, "roll (aileron from t = ", 23) == 0);
  hq_manoeuvre_saturated_before(&r, r.saturated_from[0] - 0.01, sat, sizeof sat);
  CHECK(!strstr(sat, "roll"));
  hq_sim_history_free(h);
}

/* The coordinated turn: every band held over the 10 s, the pilot's rudder keeping beta near 0. */
static void test_coordinated_turn(const hq_manoeuvre_setup *c)
{
  hq_manoeuvre_result r;
  hq_diag d;
  hq_sim_history *h = NULL;
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("coordinated-turn"), c, &r, &h, &d) == HQ_OK);
  if (!h) { CHECK(0); return; }
  print_result(&r);
  CHECK(r.met && r.nchecks == 4);
  const hq_manoeuvre_check *b = find_check(&r, "bank in 40-45 deg");
  if (b) CHECK_ABS(b->value, 42.5 * DEG, 0.5 * DEG);   /* the pilot's bank reference */
  /* rolled in at 5 deg/s from t = 1 s (8.5 s from wings level), 5 s to settle, the 10 s held */
  CHECK(r.run.stop == HQ_SIM_COMPLETED && fabs(last(h, "time") - 24.5) < 1e-9);
  const hq_manoeuvre_check *g = find_check(&r, "flight path in 0-5 deg");
  if (g) CHECK_ABS(g->value, 1 * DEG, 0.1 * DEG);      /* held at 1 deg, the band's lower part */
  const hq_manoeuvre_check *v = find_check(&r, "speed constant");
  if (v) CHECK(fabs(v->value - c->x0[HQ_X_VT]) < 0.005 * c->x0[HQ_X_VT]); /* the speed's integral */
  hq_sim_history_free(h);
}

/* A flight-path loop with ten times the default gain makes the F-16's phugoid diverge: the run
 * stops, its end is a failed check (the flight path leaves its band before, and fails first), and
 * the history up to the stop is kept. */
static void test_diverging(const hq_manoeuvre_setup *c)
{
  hq_manoeuvre_settings s = *c->set;
  s.kp_path *= 10;
  s.kd_path *= 10;
  hq_manoeuvre_setup c2 = *c;
  c2.set = &s;
  hq_manoeuvre_result r;
  hq_diag d;
  hq_sim_history *h = NULL;
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("bank-to-bank"), &c2, &r, &h, &d) == HQ_OK);
  print_result(&r);
  CHECK(!r.met && r.run.stop != HQ_SIM_COMPLETED && strstr(r.run.reason, "stopped at t ="));
  const hq_manoeuvre_check *rc = find_check(&r, "run completed");
  CHECK(rc && !rc->met && fabs(rc->time - r.run.t) < 1e-9);
  CHECK(r.first_failed >= 0 && r.check[r.first_failed].time <= r.run.t);
  CHECK(h && h->n > 10 && fabs(last(h, "time") - r.run.t) < 1e-9);
  hq_sim_history_free(h);
}

static void test_bad_settings(const hq_manoeuvre_setup *c)
{
  hq_manoeuvre_settings s = *c->set;
  snprintf(s.yaw, sizeof s.yaw, "drag_rudder");
  hq_manoeuvre_setup c2 = *c;
  c2.set = &s;
  hq_manoeuvre_result r;
  hq_diag d;
  hq_sim_history *h = NULL;
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("bank-to-bank"), &c2, &r, &h, &d) == HQ_EUSAGE);
  CHECK(strstr(d.message, "no pilot input 'drag_rudder'") != NULL && h == NULL);
  CHECK(hq_manoeuvre_fly(NULL, c, &r, &h, &d) == HQ_EUSAGE);
  s = *c->set;
  snprintf(s.pitch, sizeof s.pitch, "stabilator");
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("trim-margin"), &c2, &r, &h, &d) == HQ_EUSAGE);
}

/* Two routes on the Flying-V (models/flying-v, M 0.3 at sea level, MTOW at the forward CG): one
 * engine fails and the pilot holds the sideslip at zero and the heading; the settled deflections
 * equal the static steady-heading trim's with that engine out at the state the run settled at.
 * The method's gains. */
static void test_one_engine_inoperative_flying_v(void)
{
  hq_model *m = load("models/flying-v/flying-v.yaml");
  if (!m) return;
  hq_diag d;
  hq_aircraft ac;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK && hq_aircraft_set_mass_case(&ac, "MTOW_forw0", &d) == HQ_OK);
  hq_condition cond;
  hq_condition_init(&cond);
  cond.speed_kind = HQ_AIRSPEED_MACH;
  cond.speed = 0.3;
  hq_trim_target t;
  CHECK(hq_condition_target(m, &cond, &t, &d) == HQ_OK);
  hq_trim_result r0;
  if (trim_solve_target(&ac, &t, &r0) != HQ_OK) { CHECK(0); hq_model_free(m); return; }
  hq_manoeuvre_settings s;
  hq_manoeuvre_settings_default(&s);
  s.settle = 120;
  hq_manoeuvre_setup c = {&ac, r0.x, r0.u, &s};
  hq_manoeuvre_result r;
  hq_sim_history *h = NULL;
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("one-engine-inoperative"), &c, &r, &h, &d) == HQ_OK);
  if (!h) { CHECK(0); hq_model_free(m); return; }
  print_result(&r);
  CHECK(r.met);
  hq_aircraft out = ac;
  CHECK(hq_aircraft_set_engine_failed(&out, 0, 1, &d) == HQ_OK);
  hq_trim_target ts;
  hq_trim_target_init(&ts);
  ts.kind = HQ_TRIM_SIDESLIP;
  ts.vt = r.run.x[HQ_X_VT];
  ts.beta = r.run.x[HQ_X_BETA];
  ts.gamma = hq_manoeuvre_gamma(r.run.x);
  ts.altitude = r.run.x[HQ_X_ALT];
  ts.tol = 1e-12;
  hq_trim_result rs;
  if (trim_solve_target(&out, &ts, &rs) == HQ_OK) {
    for (int e = 0; e < m->neffectors; e++) {
      printf("  %-14s settled %9.5f deg, static trim %9.5f deg\n", m->effectors[e].name, last(h, m->effectors[e].name) / DEG,
             rs.out.deflection[e] / DEG);
      CHECK_ABS(last(h, m->effectors[e].name), rs.out.deflection[e], 0.1 * DEG);   /* the tolerance */
    }
  } else {
    CHECK(0);
  }
  /* with the drag rudder opened to 30 deg at the failure (method.md section 8): it opens on the side
   * that opposes the failed left engine's yaw (drag_rudder > 0, the right one), the rudder needs
   * less, and the settled deflections again equal the static trim's, now with the drag rudder held
   * at 30 deg */
  hq_manoeuvre_settings sd = s;
  snprintf(sd.drag_rudder, sizeof sd.drag_rudder, "drag_rudder");
  sd.drag_rudder_deflection = 30 * DEG;
  hq_manoeuvre_setup cd = {&ac, r0.x, r0.u, &sd};
  hq_manoeuvre_result rd;
  hq_sim_history *hd = NULL;
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("one-engine-inoperative"), &cd, &rd, &hd, &d) == HQ_OK);
  if (hd) {
    CHECK(rd.met);
    int kd = hq_model_effector(m, "drag_rudder"), kr = hq_model_effector(m, "rudder_left");
    CHECK_ABS(last(hd, "drag_rudder"), 30 * DEG, 1e-9);
    CHECK(fabs(last(hd, "rudder_left")) < fabs(last(h, "rudder_left")) - 1 * DEG);
    ts.vt = rd.run.x[HQ_X_VT];
    ts.beta = rd.run.x[HQ_X_BETA];
    ts.gamma = hq_manoeuvre_gamma(rd.run.x);
    ts.altitude = rd.run.x[HQ_X_ALT];
    ts.u_fixed[hq_model_input(m, "drag_rudder")] = 30 * DEG;
    if (trim_solve_target(&out, &ts, &rs) == HQ_OK) {
      for (int e = 0; e < m->neffectors; e++)
        CHECK_ABS(last(hd, m->effectors[e].name), rs.out.deflection[e], 0.1 * DEG);
      printf("  with the drag rudder at %.1f deg: rudder %.3f deg (without: %.3f deg), static trim %.3f deg\n",
             last(hd, "drag_rudder") / DEG, last(hd, "rudder_left") / DEG, last(h, "rudder_left") / DEG,
             rs.out.deflection[kr] / DEG);
      CHECK(kd >= 0);
    } else {
      CHECK(0);
    }
    hq_sim_history_free(hd);
  } else {
    CHECK(0);
  }
  /* a drag rudder the model does not have is refused */
  snprintf(sd.drag_rudder, sizeof sd.drag_rudder, "spoiler");
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("one-engine-inoperative"), &cd, &rd, NULL, &d) == HQ_EUSAGE &&
        strstr(d.message, "spoiler"));
  /* an aircraft with one engine has no such manoeuvre */
  hq_sim_history_free(h);
  hq_model_free(m);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_index();
  hq_model *m = load("models/f16/f16.yaml");
  if (!m) CHECK_DONE();
  hq_diag d;
  hq_aircraft ac;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  hq_trim_result r0;
  if (trim_level(&ac, 502 * FT, &r0) == HQ_OK) {
    hq_manoeuvre_settings s = f16_settings();
    hq_manoeuvre_setup c = {&ac, r0.x, r0.u, &s};
    test_trim_margin(&c, &r0);
    test_steady_heading_sideslip(&c);
    test_bank_to_bank(&c);
    test_coordinated_turn(&c);
    test_diverging(&c);
    test_bad_settings(&c);
  }
  /* the F-16 has one engine: the one-engine-inoperative cases do not apply, and say so */
  if (m) {
    hq_manoeuvre_settings s = f16_settings();
    hq_manoeuvre_setup c = {&ac, r0.x, r0.u, &s};
    hq_manoeuvre_result r;
    CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("one-engine-inoperative"), &c, &r, NULL, &d) == HQ_EUSAGE);
    CHECK(strstr(d.message, "it needs two or more") != NULL);
  }
  hq_model_free(m);
  test_one_engine_inoperative_flying_v();
  CHECK_DONE();
}
