/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Trim beyond the published F-16 points: the kinematic constraints, climbs, turns by bank
 * and load factor, pull-up, steady-heading sideslip, one engine inoperative (constructed
 * twin, tests/trim/data/twin.yaml), verdicts on limits, the stall-speed search and every
 * bad target. Targets are checked to 1e-9 (they are met by construction or by the solver to
 * its 1e-9 g tolerance); physical plausibility checks state their margin. */
#include "check.h"

#include <stdlib.h>

#include "hqkit/trim.h"
#include "trim/trim_internal.h"

#define DEG (M_PI / 180.0)
#define FT 0.3048

static hq_model *f16, *twin;

static hq_trim_problem *problem(const hq_model *m, const hq_trim_target *t, double cg, int engine_out, hq_diag *d)
{
  hq_aircraft ac;
  hq_aircraft_init(&ac, m, d);
  if (!isnan(cg)) hq_aircraft_set_cg_mac(&ac, cg, d);
  if (engine_out) hq_aircraft_set_engine_failed(&ac, engine_out - 1, 1, d);
  return hq_trim_alloc(&ac, t, d);
}

static hq_status solve(const hq_model *m, const hq_trim_target *t, int engine_out, hq_trim_result *r, hq_diag *d)
{
  hq_trim_problem *p = problem(m, t, NAN, engine_out, d);
  if (!p) return d->status;
  hq_status s = hq_trim_solve(p, NULL, r, d);
  hq_trim_free(p);
  return s;
}

static int input(const hq_model *m, const char *name) { return hq_model_input(m, name); }

static void test_kinematics(void)
{
  double th, ph;
  /* wings level, no sideslip: theta = alpha + gamma */
  CHECK(hq_trim_climb_theta(0.1, 0.0, 0.0, 0.05, &th) == 0);
  CHECK_ABS(th, 0.15, 1e-15);
  /* the climb constraint holds for a general attitude */
  double a = 0.2, b = 0.05, phi = 0.4, g = 0.1;
  CHECK(hq_trim_climb_theta(a, b, phi, g, &th) == 0);
  double sg = cos(a) * cos(b) * sin(th) - (sin(b) * sin(phi) + sin(a) * cos(b) * cos(phi)) * cos(th);
  CHECK_ABS(sg, sin(g), 1e-15);
  CHECK(hq_trim_climb_theta(1.4, 0.0, M_PI / 2, 1.4, &th) == -1);  /* knife edge: |sin gamma| > R = cos(alpha) */
  /* level turn: Stevens & Lewis tan(phi) = G cb / (ca (1 - G ta sb)) */
  double G = 4.6814;
  CHECK(hq_trim_turn_attitude(a, b, 0.0, G, &ph, &th) == 0);
  CHECK_ABS(tan(ph), G * cos(b) / (cos(a) * (1 - G * tan(a) * sin(b))), 1e-12);
  /* climbing turn: both constraints (zero lateral specific force, climb angle) hold */
  CHECK(hq_trim_turn_attitude(a, b, g, G, &ph, &th) == 0);
  double k[3] = {-sin(th), sin(ph) * cos(th), cos(ph) * cos(th)}, v[3] = {cos(a) * cos(b), sin(b), sin(a) * cos(b)};
  CHECK_ABS(k[0] * v[0] + k[1] * v[1] + k[2] * v[2], -sin(g), 1e-14);
  CHECK_ABS(G * (k[2] * v[0] - k[0] * v[2]) - k[1], 0.0, 1e-14);
  CHECK(k[2] > 0);  /* upright */
  /* no turn: wings level */
  CHECK(hq_trim_turn_attitude(a, 0.0, g, 0.0, &ph, &th) == 0);
  CHECK_ABS(ph, 0.0, 1e-15);
  CHECK_ABS(th, a + g, 1e-14);
  /* a climb the geometry cannot reach */
  CHECK(hq_trim_turn_attitude(a, 30 * DEG, 85 * DEG, 3.0, &ph, &th) == -1);  /* needs sin(gamma) below about cos(beta) */
}

static void test_f16_manoeuvres(hq_trim_result *r)
{
  hq_diag d;
  hq_trim_target t;
  int ie = input(f16, "elevator"), ia = input(f16, "aileron"), ir = input(f16, "rudder");
  double vt = 502 * FT, g = f16->gravity;

  /* climb at gamma 5 deg reproduces gamma and the climb rate */
  hq_trim_target_init(&t);
  t.vt = vt;
  t.gamma = 5 * DEG;
  CHECK(solve(f16, &t, 0, r, &d) == HQ_OK);
  CHECK(r->verdict == HQ_TRIM_TRIMMED);
  CHECK_ABS(r->out.gamma, 5 * DEG, 1e-9);
  CHECK_ABS(r->out.climb_rate, vt * sin(5 * DEG), 1e-9);
  CHECK_ABS(r->x[HQ_X_THETA], r->x[HQ_X_ALPHA] + 5 * DEG, 1e-9);
  double thr_climb = r->u[input(f16, "throttle")];
  /* descent at -3 deg needs less thrust than the climb */
  t.gamma = -3 * DEG;
  CHECK(solve(f16, &t, 0, r, &d) == HQ_OK);
  CHECK_ABS(r->out.gamma, -3 * DEG, 1e-9);
  CHECK(r->u[input(f16, "throttle")] < thr_climb);
  /* a given pitch attitude (an AVL run case's "elevation"): theta 5 deg held, the flight path
   * follows from the trim alpha, gamma = theta - alpha (wings level, beta 0) */
  hq_trim_target_init(&t);
  t.vt = vt;
  t.theta_given = 1;
  t.theta = 5 * DEG;
  CHECK(solve(f16, &t, 0, r, &d) == HQ_OK);
  CHECK(r->verdict == HQ_TRIM_TRIMMED);
  CHECK_ABS(r->x[HQ_X_THETA], 5 * DEG, 0);
  CHECK_ABS(r->out.gamma, 5 * DEG - r->x[HQ_X_ALPHA], 1e-9);
  CHECK(r->out.gamma > 0 && r->out.gamma < 5 * DEG);   /* alpha about 2 deg at 502 ft/s: a climb */
  /* the same flight path given as gamma gives the same trim */
  double th_alpha = r->x[HQ_X_ALPHA], th_gamma = r->out.gamma, th_thr = r->u[input(f16, "throttle")];
  hq_trim_target_init(&t);
  t.vt = vt;
  t.gamma = th_gamma;
  CHECK(solve(f16, &t, 0, r, &d) == HQ_OK);
  CHECK_ABS(r->x[HQ_X_ALPHA], th_alpha, 1e-9);
  CHECK_ABS(r->x[HQ_X_THETA], 5 * DEG, 1e-9);
  CHECK_ABS(r->u[input(f16, "throttle")], th_thr, 1e-8);

  /* steady-heading sideslip at beta 5 deg: beta held, heading constant, bank, aileron and rudder free */
  hq_trim_target_init(&t);
  t.vt = vt;
  t.kind = HQ_TRIM_SIDESLIP;
  t.beta = 5 * DEG;
  CHECK(solve(f16, &t, 0, r, &d) == HQ_OK);
  CHECK(r->verdict == HQ_TRIM_TRIMMED);
  CHECK_ABS(r->x[HQ_X_BETA], 5 * DEG, 1e-15);
  CHECK_ABS(r->xdot[HQ_X_PSI], 0.0, 1e-12);
  CHECK_ABS(r->x[HQ_X_P] + r->x[HQ_X_Q] + r->x[HQ_X_R], 0.0, 1e-15);
  CHECK_ABS(r->out.gamma, 0.0, 1e-9);
  CHECK(fabs(r->x[HQ_X_PHI]) > 0.1 * DEG);  /* the side force is balanced by bank */
  CHECK(fabs(r->u[ir]) > 0.5 * DEG);        /* and the yawing moment by rudder */
  CHECK(fabs(r->u[ia]) > 0.05 * DEG);
  CHECK(!strcmp(r->unknown[1].name, "phi"));

  /* coordinated turn at a bank of 60 deg: phi met, no lateral specific force, nz near 1/cos(60) */
  hq_trim_target_init(&t);
  t.vt = vt;
  t.kind = HQ_TRIM_TURN;
  t.bank = 60 * DEG;
  CHECK(solve(f16, &t, 0, r, &d) == HQ_OK);
  CHECK(r->verdict == HQ_TRIM_TRIMMED);
  CHECK_ABS(r->x[HQ_X_PHI], 60 * DEG, 1e-9);
  CHECK_ABS(r->out.ny, 0.0, 1e-9);
  CHECK_ABS(r->out.nz, 2.0, 0.05);              /* thrust and alpha make body nz differ from 1/cos(phi) by ~2 % */
  CHECK_ABS(r->turn_rate, g * tan(60 * DEG) / vt, 0.02 * g * tan(60 * DEG) / vt);
  CHECK(!strcmp(r->residual[6].name, "bank_error"));
  CHECK(r->u[ie] < -0.9 * DEG);  /* nose-up beyond the level trim (-0.76 deg); little, as xcg 0.35 is near neutral */
  /* a left turn of the (left-right symmetric, no engine angular momentum) twin mirrors its right turn */
  hq_trim_target tw = t;
  tw.vt = 100;
  tw.bank = 30 * DEG;
  CHECK(solve(twin, &tw, 0, r, &d) == HQ_OK);
  int twa = input(twin, "aileron"), twr = input(twin, "rudder");
  double rate_right = r->turn_rate, da_right = r->u[twa], dr_right = r->u[twr], beta_right = r->x[HQ_X_BETA];
  CHECK(fabs(da_right) > 1e-4 && fabs(beta_right) > 1e-5);  /* the turn needs some aileron and sideslip */
  tw.bank = -30 * DEG;
  CHECK(solve(twin, &tw, 0, r, &d) == HQ_OK);
  CHECK_ABS(r->turn_rate, -rate_right, 1e-12);
  CHECK_ABS(r->u[twa], -da_right, 1e-10);
  CHECK_ABS(r->u[twr], -dr_right, 1e-10);
  CHECK_ABS(r->x[HQ_X_BETA], -beta_right, 1e-10);
  t.bank = 60 * DEG;

  /* coordinated turn at load factor 2 */
  t.bank = NAN;
  t.load_factor = 2.0;
  CHECK(solve(f16, &t, 0, r, &d) == HQ_OK);
  CHECK_ABS(r->out.nz, 2.0, 1e-9);
  CHECK_ABS(r->x[HQ_X_PHI], 60 * DEG, 1.5 * DEG);
  CHECK(!strcmp(r->residual[6].name, "nz_error"));

  /* steady pull-up at 1.5 g through level flight: q ~ (n - 1) g / VT (body nz vs wind-axis load factor: ~1 %) */
  hq_trim_target_init(&t);
  t.vt = vt;
  t.kind = HQ_TRIM_PULLUP;
  t.load_factor = 1.5;
  CHECK(solve(f16, &t, 0, r, &d) == HQ_OK);
  CHECK(r->verdict == HQ_TRIM_TRIMMED);
  CHECK_ABS(r->out.nz, 1.5, 1e-9);
  CHECK_ABS(r->x[HQ_X_Q], 0.5 * g / vt, 0.02 * 0.5 * g / vt);
  CHECK_ABS(r->x[HQ_X_P], 0.0, 1e-15);
  CHECK_ABS(r->x[HQ_X_PHI], 0.0, 1e-15);
  CHECK_ABS(r->out.gamma, 0.0, 1e-9);
  CHECK(!strcmp(r->unknown[2].name, "q"));

  /* not trimmable: 100 ft/s at sea level; the limited control is named, the residual given */
  hq_trim_target_init(&t);
  t.vt = 100 * FT;
  CHECK(solve(f16, &t, 0, r, &d) == HQ_ENUMERIC);
  CHECK(r->verdict == HQ_TRIM_NOT_TRIMMABLE);
  CHECK(strstr(r->reason, "elevator at 25 deg limit") != NULL);
  CHECK(strstr(r->reason, "alpha at 45 deg limit") != NULL);
  CHECK(strstr(r->reason, "residual VT_dot = ") != NULL);
  CHECK(strncmp(d.message, "not trimmable (straight at VT 30.48 m/s", 39) == 0);
  CHECK(r->max_residual > 0.01);
  CHECK(r->nlimited == 2);

  /* not trimmable: a 30 deg dive at 502 ft/s; idle thrust cannot hold the speed */
  hq_trim_target_init(&t);
  t.vt = vt;
  t.gamma = -30 * DEG;
  CHECK(solve(f16, &t, 0, r, &d) == HQ_ENUMERIC);
  CHECK(strstr(r->reason, "throttle at 0 limit") != NULL);
  CHECK(r->residual[0].value > 0.1);  /* VT_dot: the aircraft speeds up */

  /* a control on its limit with vanishing residuals: bound alpha at the trimmed value */
  hq_trim_target_init(&t);
  t.vt = vt;
  CHECK(solve(f16, &t, 0, r, &d) == HQ_OK);
  t.alpha_max = r->x[HQ_X_ALPHA];
  CHECK(solve(f16, &t, 0, r, &d) == HQ_OK);
  CHECK(r->verdict == HQ_TRIM_ON_LIMIT);
  CHECK(strncmp(r->reason, "trimmed with alpha at 2.11", 26) == 0);
  CHECK(r->max_residual <= 1e-9);

  /* warm start from a neighbouring trim takes fewer evaluations than the automatic guess */
  hq_trim_target_init(&t);
  t.vt = vt;
  hq_trim_problem *p = problem(f16, &t, NAN, 0, &d);
  CHECK(hq_trim_solve(p, NULL, r, &d) == HQ_OK);
  int cold = r->evaluations;
  CHECK(cold > 10 && r->iterations >= 1);
  CHECK(hq_trim_set_speed(p, 0.98 * vt, &d) == HQ_OK);
  hq_trim_result *r2 = calloc(1, sizeof *r2);
  CHECK(hq_trim_solve(p, r, r2, &d) == HQ_OK);
  CHECK(r2->evaluations < cold);
  CHECK_ABS(r2->x[HQ_X_VT], 0.98 * vt, 1e-12);
  free(r2);
  CHECK(!strcmp(r->residual[0].name, "VT_dot") && !strcmp(r->residual[0].unit, "m/s^2"));
  CHECK(!strcmp(r->residual[4].name, "q_dot") && !strcmp(r->residual[4].unit, "rad/s^2"));
  CHECK(!strcmp(r->residual[6].name, "power_F100_dot"));
  CHECK(r->nresiduals == 10);  /* 6 rigid-body rows, the engine and three actuators */
  hq_trim_free(p);
}

static void test_twin_engine_out(hq_trim_result *r)
{
  hq_diag d;
  hq_trim_target t;
  hq_trim_target_init(&t);
  t.vt = 100;
  int ia = input(twin, "aileron"), ir = input(twin, "rudder"), tl = input(twin, "throttle_left"),
      tr = input(twin, "throttle_right");
  CHECK(ia >= 0 && ir >= 0 && tl >= 0 && tr >= 0);

  CHECK(solve(twin, &t, 0, r, &d) == HQ_OK);
  CHECK(r->verdict == HQ_TRIM_TRIMMED);
  CHECK(!strcmp(r->unknown[2].name, "throttle_left+throttle_right"));  /* both throttles by default */
  double thr_both = r->u[tl];
  CHECK_ABS(r->u[ir], 0.0, 1e-12);
  CHECK_ABS(r->u[ia], 0.0, 1e-12);

  /* left engine out, wings level: rudder and aileron hold the asymmetric thrust */
  CHECK(solve(twin, &t, 1, r, &d) == HQ_OK);
  CHECK(r->verdict == HQ_TRIM_TRIMMED);
  CHECK_ABS(r->out.thrust[0], 0.0, 0.0);
  CHECK(r->out.thrust[1] > 0);
  CHECK(fabs(r->out.thrust_moment[2]) > 1e5);                     /* N m, 5.5 m arm */
  CHECK_REL(r->out.aero.moment[2], -r->out.thrust_moment[2], 1e-8, 1e-6);
  CHECK(fabs(r->u[ir]) > 1 * DEG);
  CHECK(r->u[ir] * -0.09 > 0);   /* Cndr = -0.09: the rudder's yawing moment is positive (nose right) */
  CHECK(fabs(r->u[ia]) > 0.01 * DEG);
  CHECK_ABS(r->x[HQ_X_PHI], 0.0, 0.0);
  CHECK_ABS(r->u[tl], r->u[tr], 0.0);
  CHECK(r->u[tl] > 1.8 * thr_both);  /* one engine does the work of two (a little more: trim drag) */
  /* actuator states: first order at the command, second order at the command with zero rate */
  hq_aircraft ac;
  hq_aircraft_init(&ac, twin, &d);
  int sa = hq_aircraft_state_index(&ac, "aileron"), sr = hq_aircraft_state_index(&ac, "rudder"),
      srr = hq_aircraft_state_index(&ac, "rudder_rate"), se = hq_aircraft_state_index(&ac, "thrust_right");
  CHECK(sa > 0 && sr > 0 && srr == sr + 1 && se > 0);
  CHECK_ABS(r->x[sa], r->u[ia], 0.0);
  CHECK_ABS(r->x[sr], r->u[ir], 0.0);
  CHECK_ABS(r->x[srr], 0.0, 0.0);
  CHECK_ABS(r->x[se], r->u[tr], 0.0);
  double rud = r->u[ir], ail = r->u[ia], beta = r->x[HQ_X_BETA];

  /* right engine out: the mirror image */
  CHECK(solve(twin, &t, 2, r, &d) == HQ_OK);
  CHECK_ABS(r->u[ir], -rud, 1e-9 * DEG);
  CHECK_ABS(r->u[ia], -ail, 1e-9 * DEG);
  CHECK_ABS(r->x[HQ_X_BETA], -beta, 1e-9 * DEG);

  /* left engine out, banked 1 deg into the live (right) engine: straight flight, the bank's
   * weight component takes over part of the rudder's side force, so beta moves towards 0 */
  t.bank = 1 * DEG;
  CHECK(solve(twin, &t, 1, r, &d) == HQ_OK);
  CHECK(r->verdict == HQ_TRIM_TRIMMED);
  CHECK_ABS(r->x[HQ_X_PHI], 1 * DEG, 0.0);
  CHECK_ABS(r->xdot[HQ_X_PSI], 0.0, 1e-12);
  CHECK(beta < 0 && r->x[HQ_X_BETA] > beta && fabs(r->x[HQ_X_BETA]) < fabs(beta));

  /* left engine out at zero sideslip (the steady-heading sideslip target at beta 0): the bank
   * that does it is towards the live engine, a degree or two */
  hq_trim_target_init(&t);
  t.vt = 100;
  t.kind = HQ_TRIM_SIDESLIP;
  t.beta = 0;
  CHECK(solve(twin, &t, 1, r, &d) == HQ_OK);
  CHECK_ABS(r->x[HQ_X_BETA], 0.0, 0.0);
  CHECK(r->x[HQ_X_PHI] > 0.5 * DEG && r->x[HQ_X_PHI] < 3 * DEG);
  CHECK(fabs(r->u[ir]) > 1 * DEG);

  /* with both engines out the thrust axis has nothing to move: not trimmable at gamma 0 */
  hq_trim_target_init(&t);
  t.vt = 100;
  hq_aircraft_set_engine_failed(&ac, 0, 1, &d);
  hq_aircraft_set_engine_failed(&ac, 1, 1, &d);
  hq_trim_problem *p = hq_trim_alloc(&ac, &t, &d);
  CHECK(p != NULL);
  CHECK(hq_trim_solve(p, NULL, r, &d) == HQ_ENUMERIC);
  CHECK(r->verdict == HQ_TRIM_NOT_TRIMMABLE);
  CHECK(strstr(r->reason, "VT_dot") != NULL);
  hq_trim_free(p);

  /* named trim inputs: a single throttle on the thrust axis */
  hq_trim_target_init(&t);
  t.vt = 100;
  CHECK(hq_trim_target_set_inputs(&t, "thrust=throttle_right,pitch=elevator", &d) == HQ_OK);
  CHECK(solve(twin, &t, 0, r, &d) == HQ_OK);
  CHECK_ABS(r->u[tl], 0.0, 0.0);
  CHECK(r->u[tr] > 1.8 * thr_both);
  CHECK(fabs(r->u[ir]) > 1 * DEG);
}

static void test_stall(void)
{
  hq_diag d;
  hq_trim_target t;
  hq_trim_stall *s = calloc(1, sizeof *s);
  hq_trim_result *r = calloc(1, sizeof *r);
  const double tol = 0.01;  /* m/s */
  const hq_model *models[2] = {twin, f16};
  double vstart[2] = {100, 502 * FT};
  const char *limit[2] = {"elevator at -25 deg limit", "alpha at 45 deg limit"};
  for (int k = 0; k < 2; k++) {
    hq_trim_target_init(&t);
    t.vt = vstart[k];
    hq_trim_problem *p = problem(models[k], &t, NAN, 0, &d);
    CHECK(hq_trim_stall_speed(p, vstart[k], tol, s, &d) == HQ_OK);
    CHECK(s->speed > s->speed_fail && s->speed - s->speed_fail <= tol);
    CHECK(s->at.verdict != HQ_TRIM_NOT_TRIMMABLE);
    CHECK(s->below.verdict == HQ_TRIM_NOT_TRIMMABLE);
    CHECK(strstr(s->below.reason, limit[k]) != NULL);
    CHECK(hq_trim_get_target(p)->vt == vstart[k]);  /* the problem's speed is restored */
    /* independent checks from the automatic guess: trims at the speed, not just below it */
    CHECK(hq_trim_set_speed(p, s->speed, &d) == HQ_OK);
    CHECK(hq_trim_solve(p, NULL, r, &d) == HQ_OK);
    CHECK(hq_trim_set_speed(p, s->speed - tol, &d) == HQ_OK);
    CHECK(hq_trim_solve(p, NULL, r, &d) == HQ_ENUMERIC);
    printf("stall speed %s: %.4f m/s (fails at %.4f m/s: %s), %d trims, %d evaluations\n", models[k]->name, s->speed,
           s->speed_fail, s->below.reason, s->trims, s->evaluations);
    /* bad searches */
    double too_slow = 0.5 * s->speed;
    CHECK(hq_trim_stall_speed(p, vstart[k], 0.0, s, &d) == HQ_EUSAGE);
    CHECK(hq_trim_stall_speed(p, -1.0, tol, s, &d) == HQ_EUSAGE);
    CHECK(hq_trim_stall_speed(p, too_slow, tol, s, &d) == HQ_ENUMERIC);  /* the start must trim */
    CHECK(strstr(d.message, "not trimmable at the start speed") != NULL);
    hq_trim_free(p);
  }
  free(r);
  free(s);
}

static void expect_bad(const hq_model *m, const hq_trim_target *t, const char *text)
{
  hq_diag d;
  hq_diag_clear(&d);
  hq_trim_problem *p = problem(m, t, NAN, 0, &d);
  CHECK(p == NULL);
  CHECK(d.status == HQ_EUSAGE);
  if (!strstr(d.message, text)) fprintf(stderr, "message '%s' lacks '%s'\n", d.message, text);
  CHECK(strstr(d.message, text) != NULL);
  hq_trim_free(p);
}

static void test_bad_targets(void)
{
  hq_trim_target t;
  hq_diag d;
#define RESET() (hq_trim_target_init(&t), t.vt = 150)
  RESET(); t.vt = 0; expect_bad(f16, &t, "airspeed must be positive");
  RESET(); t.vt = NAN; expect_bad(f16, &t, "airspeed must be positive");
  RESET(); t.altitude = INFINITY; expect_bad(f16, &t, "altitude must be finite");
  RESET(); t.gamma = 90 * DEG; expect_bad(f16, &t, "flight-path angle");
  RESET(); t.psi = NAN; expect_bad(f16, &t, "heading");
  RESET(); t.theta_given = 1; t.theta = 0.1; t.gamma = 0.05; expect_bad(f16, &t, "not both");
  RESET(); t.theta_given = 1; t.theta = 95 * DEG; expect_bad(f16, &t, "pitch attitude 95 deg");
  RESET(); t.theta_given = 1; t.theta = NAN; expect_bad(f16, &t, "pitch attitude");
  RESET(); t.theta_given = 1; t.kind = HQ_TRIM_TURN; t.bank = 0.5; expect_bad(f16, &t, "straight flight only");
  RESET(); t.bank = 90 * DEG; expect_bad(f16, &t, "bank 90 deg");
  RESET(); t.bank = INFINITY; expect_bad(f16, &t, "must be finite");
  RESET(); t.beta = 0.1; expect_bad(f16, &t, "only a bank angle");
  RESET(); t.kind = HQ_TRIM_TURN; expect_bad(f16, &t, "exactly one of");
  RESET(); t.kind = HQ_TRIM_TURN; t.bank = 0.5; t.turn_rate = 0.1; expect_bad(f16, &t, "exactly one of");
  RESET(); t.kind = HQ_TRIM_TURN; t.load_factor = 0.8; expect_bad(f16, &t, "must exceed 1");
  RESET(); t.kind = HQ_TRIM_TURN; t.bank = 0; expect_bad(f16, &t, "straight flight");
  RESET(); t.kind = HQ_TRIM_PULLUP; expect_bad(f16, &t, "give the load factor");
  RESET(); t.kind = HQ_TRIM_PULLUP; t.load_factor = 50; expect_bad(f16, &t, "not plausible");
  RESET(); t.kind = HQ_TRIM_SIDESLIP; expect_bad(f16, &t, "give beta");
  RESET(); t.kind = HQ_TRIM_SIDESLIP; t.beta = 40 * DEG; expect_bad(f16, &t, "outside the model's range");
  RESET(); t.kind = (hq_trim_kind)9; expect_bad(f16, &t, "unknown target kind");
  RESET(); t.tol = -1; expect_bad(f16, &t, "must not be negative");
  RESET(); t.alpha_min = 0.3; t.alpha_max = 0.2; expect_bad(f16, &t, "empty alpha or beta range");
  RESET(); t.u_fixed[0] = NAN; expect_bad(f16, &t, "not finite");
  RESET(); snprintf(t.axis_input[HQ_TRIM_PITCH], sizeof t.axis_input[0], "canard"); expect_bad(f16, &t, "no pilot input 'canard'");
  RESET(); snprintf(t.axis_input[HQ_TRIM_PITCH], sizeof t.axis_input[0], "throttle"); expect_bad(f16, &t, "is a throttle");
  RESET(); snprintf(t.axis_input[HQ_TRIM_THRUST], sizeof t.axis_input[0], "rudder"); expect_bad(f16, &t, "is not a throttle");
  RESET(); snprintf(t.axis_input[HQ_TRIM_ROLL], sizeof t.axis_input[0], "rudder"); expect_bad(f16, &t, "used twice");
  RESET(); snprintf(t.axis_input[HQ_TRIM_ROLL], sizeof t.axis_input[0], "aileron+"); expect_bad(f16, &t, "trailing '+'");
  RESET(); snprintf(t.axis_input[HQ_TRIM_ROLL], sizeof t.axis_input[0], "+aileron"); expect_bad(f16, &t, "bad name");
  /* a model without the default input names needs them named */
  RESET(); snprintf(t.axis_input[HQ_TRIM_YAW], sizeof t.axis_input[0], "none");
  hq_trim_problem *p = problem(f16, &t, NAN, 0, &d);
  CHECK(p != NULL);  /* "none" is accepted: the yaw axis is then not trimmed */
  hq_trim_free(p);
  CHECK(hq_trim_alloc(NULL, &t, &d) == NULL && d.status == HQ_EINTERNAL);

  /* the AXIS=INPUT list */
  hq_trim_target_init(&t);
  CHECK(hq_trim_target_set_inputs(&t, "pitch=elevator,roll=aileron,yaw=rudder,thrust=throttle", &d) == HQ_OK);
  CHECK_STR(t.axis_input[HQ_TRIM_PITCH], "elevator");
  CHECK_STR(t.axis_input[HQ_TRIM_THRUST], "throttle");
  CHECK(hq_trim_target_set_inputs(&t, "pitch=elevon_l+elevon_r", &d) == HQ_OK);
  CHECK_STR(t.axis_input[HQ_TRIM_PITCH], "elevon_l+elevon_r");
  CHECK(hq_trim_target_set_inputs(&t, "", &d) == HQ_EUSAGE);
  CHECK(hq_trim_target_set_inputs(&t, NULL, &d) == HQ_EUSAGE);
  CHECK(hq_trim_target_set_inputs(&t, "pitch", &d) == HQ_EUSAGE);
  CHECK(hq_trim_target_set_inputs(&t, "pitch=", &d) == HQ_EUSAGE);
  CHECK(hq_trim_target_set_inputs(&t, "=elevator", &d) == HQ_EUSAGE);
  CHECK(hq_trim_target_set_inputs(&t, "heave=elevator", &d) == HQ_EUSAGE);
  CHECK(strstr(d.message, "unknown axis 'heave'") != NULL);
  CHECK(hq_trim_target_set_inputs(&t, "pitch=elevator,", &d) == HQ_EUSAGE);

  /* set_speed */
  RESET();
  p = problem(f16, &t, NAN, 0, &d);
  CHECK(hq_trim_set_speed(p, -3, &d) == HQ_EUSAGE);
  CHECK(hq_trim_set_speed(p, NAN, &d) == HQ_EUSAGE);
  CHECK(hq_trim_get_target(p)->vt == 150);
  hq_trim_free(p);
#undef RESET
  CHECK_STR(hq_trim_verdict_name(HQ_TRIM_ON_LIMIT), "trimmed, on a limit");
  CHECK_STR(hq_trim_kind_name(HQ_TRIM_PULLUP), "pull-up");
  CHECK_STR(hq_trim_axis_name(HQ_TRIM_YAW), "yaw");
  CHECK_STR(hq_trim_axis_name(7), "?");
}

int main(void)
{
  hq_diag d;
  f16 = hq_model_load("models/f16/f16.yaml", &d);
  CHECK(f16 != NULL);
  if (!f16) { fprintf(stderr, "%s\n", d.message); CHECK_DONE(); }
  twin = hq_model_load("tests/trim/data/twin.yaml", &d);
  CHECK(twin != NULL);
  if (!twin) { fprintf(stderr, "%s:%d:%d: %s\n", d.file, d.line, d.column, d.message); hq_model_free(f16); CHECK_DONE(); }
  hq_trim_result *r = calloc(1, sizeof *r);
  test_kinematics();
  test_f16_manoeuvres(r);
  test_twin_engine_out(r);
  test_stall();
  test_bad_targets();
  free(r);
  hq_model_free(twin);
  hq_model_free(f16);
  CHECK_DONE();
}
