/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Equations of motion against hand-derived cases on a constructed model (data/box.yaml):
 * every aerodynamic coefficient is a configuration variable, so each case sets exactly the
 * force and moment it needs. Inertia: Ixx 10000, Iyy 20000, Izz 25000, Ixz 1500 kg m^2
 * (J = [Ixx 0 -Ixz; 0 Iyy 0; -Ixz 0 Izz], D = Ixx Izz - Ixz^2 = 2.4775e8), mass 5000 kg,
 * S 20 m^2, b 10 m, c 2 m, g 9.80665 m/s^2, CG at the aerodynamic reference (0.25 MAC).
 * Two engines carry 500 kg m^2/s each along body x (h = 1000 kg m^2/s in total). */
#include <stdlib.h>

#include "check.h"
#include "hqkit/dynamics.h"

#include "alloc_count.h"

#define DEG (M_PI / 180.0)
static const double G = 9.80665, MASS = 5000, S = 20, B = 10, CBAR = 2;
static const double IXX = 10000, IYY = 20000, IZZ = 25000, IXZ = 1500, H_ENG = 1000;

static const hq_model *M;
static hq_aircraft AC;

/* A fresh aircraft with all coefficient commands zero. */
static void reset(void)
{
  hq_diag d;
  CHECK(hq_aircraft_init(&AC, M, &d) == HQ_OK);
}

static void set_cfg(const char *name, double v)
{
  hq_diag d;
  CHECK(hq_aircraft_set_config(&AC, name, v, &d) == HQ_OK);
}

static int input(const char *name)
{
  int k = hq_model_input(M, name);
  CHECK(k >= 0);
  return k < 0 ? 0 : k;
}

static int effector_state(const char *name)
{
  int k = hq_model_effector(M, name);
  CHECK(k >= 0);
  return k < 0 ? 0 : AC.effector_state[k];
}

/* x with the rigid-body part given, engine/actuator states zero. */
static void state(double *x, double vt, double alpha, double beta, double phi, double theta, double psi, double p,
                  double q, double r, double alt)
{
  for (int i = 0; i < HQ_AC_MAX_STATES; i++) x[i] = 0;
  x[HQ_X_VT] = vt;
  x[HQ_X_ALPHA] = alpha;
  x[HQ_X_BETA] = beta;
  x[HQ_X_PHI] = phi;
  x[HQ_X_THETA] = theta;
  x[HQ_X_PSI] = psi;
  x[HQ_X_P] = p;
  x[HQ_X_Q] = q;
  x[HQ_X_R] = r;
  x[HQ_X_ALT] = alt;
}

static double qbar_at(double vt, double alt)
{
  hq_air air;
  CHECK(hq_air_data(M, vt, 0, 0, alt, 0, 0, 0, &air, NULL) == HQ_OK);
  return air.qbar;
}

static void test_layout(void)
{
  reset();
  /* 12 rigid-body states + elev_act (1st order) + ail_act (2nd order: position, rate) */
  CHECK(AC.nx == 15);
  CHECK(AC.nu == 6);
  CHECK(M->nengines == 2 && M->neffectors == 4 && M->nconfig == 7);
  CHECK(AC.engine_state[0] == -1 && AC.engine_state[1] == -1);  /* no engine dynamics */
  /* sea-level ISA: rho = 1.225 kg/m^3, so qbar at 100 m/s is 6125 Pa */
  CHECK_REL(qbar_at(100, 0), 6125.0, 1e-5, 0);
}

/* Pure roll, p = q = r = 0: J w' = M, so with only a rolling moment L
 *   p_dot = Izz L / D,  r_dot = Ixz L / D,  q_dot = 0   (the Ixz coupling yaws the aircraft).
 * VT 100 m/s at sea level: qbar S b = 6125 * 20 * 10 = 1.225e6 N m; Cl = 0.01 -> L = 12250 N m:
 *   p_dot = 25000 * 12250 / 2.4775e8 = 1.23612512613 rad/s^2, r_dot = 1500 * 12250 / 2.4775e8 = 0.0741675075681. */
static void test_pure_roll(void)
{
  reset();
  set_cfg("cl_cmd", 0.01);
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES];
  hq_outputs y;
  state(x, 100, 0, 0, 0, 0, 0, 0, 0, 0, 0);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  double L = y.air.qbar * S * B * 0.01, D = IXX * IZZ - IXZ * IXZ;
  CHECK_REL(y.aero.moment[0], L, 1e-12, 0);
  CHECK_REL(xd[HQ_X_P], IZZ * L / D, 1e-12, 0);
  CHECK_REL(xd[HQ_X_R], IXZ * L / D, 1e-12, 0);
  CHECK_ABS(xd[HQ_X_Q], 0, 1e-15);
  CHECK_REL(xd[HQ_X_P], 1.23612512613, 2e-5, 0);   /* with qbar = 6125 Pa (ISA rho0 = 1.225 to 1e-5) */
  CHECK_REL(xd[HQ_X_R], 0.0741675075681, 2e-5, 0);

  /* Rolling at p = 0.5 rad/s without moments: w x (J w) = (0, Ixz p^2, 0), so
   * q_dot = -Ixz p^2 / Iyy = -1500 * 0.25 / 20000 = -0.01875 rad/s^2, p_dot = r_dot = 0 (h is along p). */
  set_cfg("cl_cmd", 0);
  state(x, 100, 0, 0, 0, 0, 0, 0.5, 0, 0, 0);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[HQ_X_Q], -IXZ * 0.5 * 0.5 / IYY, 1e-15);
  CHECK_ABS(xd[HQ_X_Q], -0.01875, 1e-14);
  CHECK_ABS(xd[HQ_X_P], 0, 1e-14);
  CHECK_ABS(xd[HQ_X_R], 0, 1e-14);
  CHECK_ABS(xd[HQ_X_PHI], 0.5, 1e-15);  /* theta = 0: phi_dot = p */
}

/* Engine angular momentum h along x: the moment equation gets -w x h = (0, -r h, q h).
 * q = 0.2 rad/s alone (w x Jw = 0 then): rhs = (0, 0, q h) = (0, 0, 200) N m, so
 *   p_dot = Ixz q h / D = 3e5 / 2.4775e8 = 1.21089808274e-3, r_dot = Ixx q h / D = 8.07265388496e-3, q_dot = 0
 * (Stevens & Lewis: p_dot += c4 heng q, r_dot += c9 heng q with c4 = Ixz/D, c9 = Ixx/D).
 * r = 0.2 rad/s alone: rhs = (0, Ixz r^2 - r h, 0), q_dot = (60 - 200) / 20000 = -0.007 (c7 = 1/Iyy). */
static void test_gyroscopic(void)
{
  reset();
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES];
  double D = IXX * IZZ - IXZ * IXZ;
  state(x, 100, 0, 0, 0, 0, 0, 0, 0.2, 0, 0);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, NULL) == HQ_OK);
  CHECK_REL(xd[HQ_X_P], IXZ * 0.2 * H_ENG / D, 1e-12, 0);
  CHECK_REL(xd[HQ_X_R], IXX * 0.2 * H_ENG / D, 1e-12, 0);
  CHECK_REL(xd[HQ_X_P], 1.21089808274e-3, 1e-10, 0);
  CHECK_REL(xd[HQ_X_R], 8.07265388496e-3, 1e-10, 0);
  CHECK_ABS(xd[HQ_X_Q], 0, 1e-15);
  state(x, 100, 0, 0, 0, 0, 0, 0, 0, 0.2, 0);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, NULL) == HQ_OK);
  CHECK_ABS(xd[HQ_X_Q], (IXZ * 0.2 * 0.2 - 0.2 * H_ENG) / IYY, 1e-15);
  CHECK_ABS(xd[HQ_X_Q], -0.007, 1e-15);
  CHECK_ABS(xd[HQ_X_P], 0, 1e-15);
  CHECK_ABS(xd[HQ_X_R], 0, 1e-15);
}

/* Steady climb: VT 100 m/s, alpha 4 deg, gamma 5 deg, theta 9 deg, wings level. Forces that
 * balance gravity (no thrust): X = m g sin(theta), Z = -m g cos(theta), so VT_dot = alpha_dot =
 * beta_dot = 0, the altitude rate is VT sin(gamma) = 8.71557427477 m/s, the ground speed north
 * VT cos(gamma) = 99.6194698092 m/s, nz = cos(theta) = 0.987688340595. */
static void test_steady_climb(void)
{
  reset();
  double vt = 100, alpha = 4 * DEG, gamma = 5 * DEG, theta = alpha + gamma;
  double qS = qbar_at(vt, 0) * S;
  set_cfg("cx_cmd", MASS * G * sin(theta) / qS);
  set_cfg("cz_cmd", -MASS * G * cos(theta) / qS);
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES];
  hq_outputs y;
  state(x, vt, alpha, 0, 0, theta, 0, 0, 0, 0, 0);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[HQ_X_VT], 0, 1e-12);
  CHECK_ABS(xd[HQ_X_ALPHA], 0, 1e-14);
  CHECK_ABS(xd[HQ_X_BETA], 0, 1e-14);
  CHECK_ABS(xd[HQ_X_ALT], 8.71557427477, 1e-10);
  CHECK_ABS(xd[HQ_X_NORTH], 99.6194698092, 1e-9);
  CHECK_ABS(xd[HQ_X_EAST], 0, 1e-12);
  CHECK_ABS(y.climb_rate, 8.71557427477, 1e-10);
  CHECK_ABS(y.gamma, gamma, 1e-12);
  CHECK_ABS(y.nz, 0.987688340595, 1e-11);
  CHECK_ABS(y.nx, sin(theta), 1e-12);

  /* The same attitude with X and Z off balance: a_x = X/m - g sin(theta), a_z = Z/m + g cos(theta),
   * (q = 0, beta = 0): VT_dot = cos(alpha) a_x + sin(alpha) a_z, alpha_dot = (cos(alpha) a_z - sin(alpha) a_x) / VT. */
  set_cfg("cx_cmd", 0.02);
  set_cfg("cz_cmd", -0.9);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  double ax = 0.02 * qS / MASS - G * sin(theta), az = -0.9 * qS / MASS + G * cos(theta);
  CHECK_REL(xd[HQ_X_VT], cos(alpha) * ax + sin(alpha) * az, 1e-12, 1e-12);
  CHECK_REL(xd[HQ_X_ALPHA], (cos(alpha) * az - sin(alpha) * ax) / vt, 1e-12, 1e-14);
  CHECK_ABS(xd[HQ_X_BETA], 0, 1e-14);
}

/* Gravity alone (all coefficients zero, alpha = beta = 0, no rates) at phi 30 deg, theta 20 deg:
 * body accelerations (-g sin(theta), g cos(theta) sin(phi), g cos(theta) cos(phi)), so
 * VT_dot = -g sin(theta) = -3.35407184 m/s^2, beta_dot = g cos(theta) sin(phi) / VT = 0.0460761832,
 * alpha_dot = g cos(theta) cos(phi) / VT = 0.0798062903 rad/s (VT 100 m/s); load factors are zero. */
static void test_gravity(void)
{
  reset();
  double phi = 30 * DEG, theta = 20 * DEG, vt = 100;
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES];
  hq_outputs y;
  state(x, vt, 0, 0, phi, theta, 0, 0, 0, 0, 0);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[HQ_X_VT], -G * sin(theta), 1e-13);
  CHECK_ABS(xd[HQ_X_VT], -3.35407184, 1e-8);
  CHECK_ABS(xd[HQ_X_BETA], G * cos(theta) * sin(phi) / vt, 1e-15);
  CHECK_ABS(xd[HQ_X_BETA], 0.0460761832, 1e-10);
  CHECK_ABS(xd[HQ_X_ALPHA], G * cos(theta) * cos(phi) / vt, 1e-15);
  CHECK_ABS(xd[HQ_X_ALPHA], 0.0798062903, 1e-10);
  CHECK_ABS(y.nx, 0, 1e-15);
  CHECK_ABS(y.ny, 0, 1e-15);
  CHECK_ABS(y.nz, 0, 1e-15);
}

/* Flat-Earth navigation: the body velocity (VT cos(a) cos(b), VT sin(b), VT sin(a) cos(b))
 * rotated to north-east-down; altitude rate = -down. */
static void test_navigation(void)
{
  reset();
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES];
  hq_outputs y;
  /* heading 30 deg, level, alpha = beta = 0: north VT cos(30) = 86.6025404, east VT sin(30) = 50 */
  state(x, 100, 0, 0, 0, 0, 30 * DEG, 0, 0, 0, 0);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[HQ_X_NORTH], 86.6025403784, 1e-9);
  CHECK_ABS(xd[HQ_X_EAST], 50.0, 1e-12);
  CHECK_ABS(xd[HQ_X_ALT], 0, 1e-12);
  CHECK_ABS(y.track, 30 * DEG, 1e-14);
  /* heading 120 deg, climbing at theta = 10 deg with alpha = 0 */
  state(x, 100, 0, 0, 0, 10 * DEG, 120 * DEG, 0, 0, 0, 0);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[HQ_X_NORTH], 100 * cos(10 * DEG) * cos(120 * DEG), 1e-12);
  CHECK_ABS(xd[HQ_X_EAST], 100 * cos(10 * DEG) * sin(120 * DEG), 1e-12);
  CHECK_ABS(xd[HQ_X_ALT], 100 * sin(10 * DEG), 1e-12);
  /* sideslip 5 deg, heading north, level: the ground track is 5 deg right of the heading */
  state(x, 100, 0, 5 * DEG, 0, 0, 0, 0, 0, 0, 0);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[HQ_X_NORTH], 100 * cos(5 * DEG), 1e-12);
  CHECK_ABS(xd[HQ_X_EAST], 100 * sin(5 * DEG), 1e-12);
  CHECK_ABS(y.track, 5 * DEG, 1e-14);
  /* bank 90 deg (right wing down), alpha 10 deg: the body z axis points west, so w = VT sin(alpha)
   * moves the aircraft west (east = -w) and the altitude does not change */
  state(x, 100, 10 * DEG, 0, 90 * DEG, 0, 0, 0, 0, 0, 0);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[HQ_X_NORTH], 100 * cos(10 * DEG), 1e-12);
  CHECK_ABS(xd[HQ_X_EAST], -100 * sin(10 * DEG), 1e-12);
  CHECK_ABS(xd[HQ_X_ALT], 0, 1e-12);
  /* Euler kinematics at phi 20, theta 10 deg, p 0.1, q 0.2, r 0.3 rad/s */
  double ph = 20 * DEG, th = 10 * DEG, p = 0.1, q = 0.2, r = 0.3;
  state(x, 100, 0, 0, ph, th, 0, p, q, r, 0);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[HQ_X_PHI], p + tan(th) * (q * sin(ph) + r * cos(ph)), 1e-14);
  CHECK_ABS(xd[HQ_X_THETA], q * cos(ph) - r * sin(ph), 1e-14);
  CHECK_ABS(xd[HQ_X_PSI], (q * sin(ph) + r * cos(ph)) / cos(th), 1e-14);
}

/* Actuators: elev_act first order (tau 0.1 s, rate limit 30 deg/s, +-20 deg), ail_act second
 * order (wn 20 rad/s, zeta 0.7, rate limit 100 deg/s, +-25 deg). */
static void test_actuators(void)
{
  reset();
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES];
  hq_outputs y;
  int se = effector_state("elev_act"), sa = effector_state("ail_act");
  int ke = hq_model_effector(M, "elev_act");
  CHECK(se == 12 && sa == 13);
  state(x, 100, 0, 0, 0, 0, 0, 0, 0, 0, 0);
  /* command 1 deg from 0: (1 deg - 0) / 0.1 s = 10 deg/s, inside the rate limit */
  u[input("elev")] = 1 * DEG;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[se], 10 * DEG, 1e-14);
  /* command 5 deg: 50 deg/s asked, 30 deg/s given (either sign) */
  u[input("elev")] = 5 * DEG;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[se], 30 * DEG, 1e-14);
  u[input("elev")] = -5 * DEG;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[se], -30 * DEG, 1e-14);
  /* at the state 0.5 deg, command 1 deg: 5 deg/s; the deflection used is the state */
  x[se] = 0.5 * DEG;
  u[input("elev")] = 1 * DEG;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[se], 5 * DEG, 1e-14);
  CHECK_ABS(y.deflection[ke], 0.5 * DEG, 1e-15);
  /* beyond the stop (21 deg) with a command beyond it: held at 20 deg, no rate */
  x[se] = 21 * DEG;
  u[input("elev")] = 30 * DEG;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[se], 0, 1e-15);
  CHECK_ABS(y.deflection[ke], 20 * DEG, 1e-15);
  x[se] = 0;
  u[input("elev")] = 0;

  /* second order from rest, command 2 deg: position rate 0, acceleration wn^2 * 2 deg = 13.962634 rad/s^2 */
  u[input("ail")] = 2 * DEG;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[sa], 0, 1e-15);
  CHECK_ABS(xd[sa + 1], 400 * 2 * DEG, 1e-12);
  CHECK_ABS(xd[sa + 1], 13.962634016, 1e-8);
  /* at 1 deg moving at 0.5 rad/s: rate 0.5, acceleration 400 * 1 deg - 2 * 0.7 * 20 * 0.5 = -7.01868299 */
  x[sa] = 1 * DEG;
  x[sa + 1] = 0.5;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[sa], 0.5, 1e-15);
  CHECK_ABS(xd[sa + 1], 400 * DEG - 14, 1e-12);
  CHECK_ABS(xd[sa + 1], -7.01868299, 1e-8);
  /* rate state 2 rad/s above the 100 deg/s limit, pushed further (acceleration 400*10 deg - 56 > 0):
   * the position moves at the limit, 1.74532925 rad/s, and the rate state stops growing */
  x[sa] = 0;
  x[sa + 1] = 2;
  u[input("ail")] = 10 * DEG;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[sa], 100 * DEG, 1e-14);
  CHECK_ABS(xd[sa + 1], 0, 1e-15);
  /* the same rate state, but the command now pulls back: deceleration allowed, 400*(-10 deg) - 56 */
  u[input("ail")] = -10 * DEG;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(xd[sa + 1], -400 * 10 * DEG - 56, 1e-12);
}

/* Mixing: elevon_left = pitch + roll, elevon_right = pitch - roll (no dynamics: the deflection
 * is the command, within +-25 deg). */
static void test_mixing(void)
{
  reset();
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES];
  hq_outputs y;
  int kl = hq_model_effector(M, "elevon_left"), kr = hq_model_effector(M, "elevon_right");
  CHECK(AC.effector_state[kl] == -1 && AC.effector_state[kr] == -1);
  state(x, 100, 0, 0, 0, 0, 0, 0, 0, 0, 0);
  u[input("pitch")] = 2 * DEG;
  u[input("roll")] = 3 * DEG;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(y.deflection[kl], 5 * DEG, 1e-15);
  CHECK_ABS(y.deflection[kr], -1 * DEG, 1e-15);
  u[input("pitch")] = 20 * DEG;
  u[input("roll")] = 10 * DEG;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(y.deflection[kl], 25 * DEG, 1e-15);  /* 30 deg asked, held at the limit */
  CHECK_ABS(y.deflection[kr], 10 * DEG, 1e-15);
}

/* Lapse-law thrust (method.md section 2, Mattingly): T = throttle T_SLS (p_t / p_0) (1 - (0.43 + 0.014 BPR) M),
 * p_t = p (1 + 0.2 M^2)^3.5. Sea level, M = 0.5, BPR 10, throttle 0.6, T_SLS 100 kN:
 * T = 0.6 * 1e5 * 1.05^3.5 * (1 - 0.57 * 0.5) = 0.6e5 * 1.18621264 * 0.715 = 50888.5222 N per engine. */
static void test_thrust(void)
{
  reset();
  hq_air air;
  CHECK(hq_air_data(M, 100, 0, 0, 0, 0, 0, 0, &air, NULL) == HQ_OK);
  double vt = 0.5 * air.a;
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES];
  hq_outputs y;
  state(x, vt, 0, 0, 0, 0, 0, 0, 0, 0, 0);
  u[input("throttle_left")] = 0.6;
  u[input("throttle_right")] = 0.6;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(y.air.mach, 0.5, 1e-14);
  double T = 0.6 * 1e5 * pow(1.05, 3.5) * 0.715;
  CHECK_REL(T, 50888.5222, 2e-9, 0);  /* the hand value of the formula */
  CHECK_REL(y.thrust[0], T, 1e-9, 0);  /* p0 = 101325 Pa at ISA sea level */
  CHECK_REL(y.thrust[1], T, 1e-9, 0);
  CHECK_REL(y.thrust_force[0], 2 * T, 1e-9, 0);
  CHECK_ABS(y.thrust_moment[2], 0, 1e-9);   /* symmetric: no yawing moment */
  CHECK_ABS(y.thrust_moment[1], 0, 1e-9);   /* thrust line through the CG height */
  /* VT_dot = 2T/m at alpha = 0, level */
  CHECK_REL(xd[HQ_X_VT], 2 * T / MASS, 1e-9, 0);

  /* at 6000 m the lapse uses the local static pressure (its value from the model's atmosphere) */
  x[HQ_X_ALT] = 6000;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  double Mn = y.air.mach, pt = y.air.pressure * pow(1 + 0.2 * Mn * Mn, 3.5);
  CHECK_REL(y.thrust[0], 0.6 * 1e5 * (pt / 101325.0) * (1 - 0.57 * Mn), 1e-12, 0);
  CHECK(y.thrust[0] < T);
  x[HQ_X_ALT] = 0;

  /* per-engine throttle: the right engine at 0.3 gives half the thrust; yaw moment -y T about z:
   * N = 5.7 (T_left - T_right) (engines 0.5 m behind the CG, on the CG's height) */
  u[input("throttle_right")] = 0.3;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_REL(y.thrust[1], T / 2, 1e-9, 0);
  CHECK_REL(y.thrust_moment[2], 5.7 * (T - T / 2), 1e-9, 0);

  /* right engine failed: no thrust from it, the left one yaws the nose right (N = +5.7 T) */
  hq_diag d;
  u[input("throttle_right")] = 0.6;
  CHECK(hq_aircraft_set_engine_failed(&AC, 1, 1, &d) == HQ_OK);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_ABS(y.thrust[1], 0, 0);
  CHECK_REL(y.thrust[0], T, 1e-9, 0);
  CHECK_REL(y.thrust_moment[2], 5.7 * T, 1e-9, 0);
  CHECK(hq_aircraft_set_engine_failed(&AC, 2, 1, &d) == HQ_EUSAGE);  /* there is no third engine */
  CHECK(hq_aircraft_set_engine_failed(&AC, 1, 0, &d) == HQ_OK);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK_REL(y.thrust[1], T, 1e-9, 0);
}

/* Table range recording: cz_alpha_clamp covers alpha -10..20 deg ("clamp"), cx_mach_error Mach 0..0.9 ("error"). */
static void test_ranges(void)
{
  reset();
  set_cfg("use_tables", 1);
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES];
  hq_outputs y;
  int tz = hq_model_table_index(M, "cz_alpha_clamp"), tx = hq_model_table_index(M, "cx_mach_error");
  CHECK(tz >= 0 && tx >= 0);
  state(x, 100, 5 * DEG, 0, 0, 0, 0, 0, 0, 0, 0);
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK(y.range_flags == 0 && y.range_table == -1);
  CHECK_ABS(y.aero.coeff[HQ_CZ], -0.25, 1e-15);   /* halfway between 0 and -0.5 */
  /* alpha 25 deg: held at the end value -1, and recorded */
  x[HQ_X_ALPHA] = 25 * DEG;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_OK);
  CHECK(y.range_flags != 0);
  CHECK(y.range_table == tz);
  CHECK_ABS(y.aero.coeff[HQ_CZ], -1, 1e-15);
  /* Mach 0.95 on the "error" table: the evaluation fails and names the table */
  x[HQ_X_ALPHA] = 0;
  hq_air air;
  CHECK(hq_air_data(M, 100, 0, 0, 0, 0, 0, 0, &air, NULL) == HQ_OK);
  x[HQ_X_VT] = 0.95 * air.a;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_ERANGE);
  CHECK(y.range_table == tx);
  /* a non-physical state is refused */
  x[HQ_X_VT] = 0;
  CHECK(hq_dynamics_eval(&AC, x, u, xd, &y) == HQ_ENUMERIC);
}

/* The derivative function does not allocate. */
static void test_no_allocation(void)
{
  reset();
  set_cfg("cl_cmd", 0.01);
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES];
  hq_outputs y;
  state(x, 100, 0.05, 0.01, 0.1, 0.05, 0, 0.1, 0.05, 0.02, 1000);
  u[input("throttle_left")] = 0.5;
  long before = alloc_calls;
  for (int i = 0; i < 1000; i++) {
    x[HQ_X_ALPHA] = 0.05 + 1e-5 * i;
    CHECK(hq_dynamics_eval(&AC, x, u, xd, i % 2 ? &y : NULL) == HQ_OK);
  }
  CHECK(alloc_calls == before);
}

int main(void)
{
  hq_diag d;
  hq_model *m = hq_model_load("tests/model/data/box.yaml", &d);
  if (!m) {
    fprintf(stderr, "%s:%d:%d: %s\n", d.file, d.line, d.column, d.message);
    return 1;
  }
  M = m;
  CHECK_ABS(m->mass_cases[0].inertia[0][2], -IXZ, 0);  /* J holds -Ixz off the diagonal */
  CHECK_ABS(m->S, S, 0);
  CHECK_ABS(m->c, CBAR, 0);
  test_layout();
  test_pure_roll();
  test_gyroscopic();
  test_steady_climb();
  test_gravity();
  test_navigation();
  test_actuators();
  test_mixing();
  test_thrust();
  test_ranges();
  test_no_allocation();
  hq_model_free(m);
  CHECK_DONE();
}
