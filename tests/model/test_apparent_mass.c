/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The apparent-mass block of the model format and its place in the equations of motion,
 * against hand derivations (models/README.md, "Apparent mass"):
 *  - data/box_am.yaml: box.yaml (mass 5000 kg, Iyy 20000 kg m^2, CG at x = -0.5 m, S 20 m^2,
 *    c 2 m) plus ww = 40 m^3 per unit density for the normal velocity of a point 2 m ahead of
 *    the CG. At the CG that is ww = 40, wq = -80, qq = 160 (v_z of the point = w - 2 q);
 *  - data/structural.yaml: a model in structural axes, for the sign changes to body axes;
 *  - data/box.yaml: the same model without the block, which must give the same steady states. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "load_model.h"
#include "hqkit/dynamics.h"

#include "alloc_count.h"


static void level_state(double *x, double vt, double alt)
{
  for (int i = 0; i < HQ_AC_MAX_STATES; i++) x[i] = 0;
  x[HQ_X_VT] = vt;
  x[HQ_X_ALT] = alt;
}

/* The matrix moved to the CG: ww 40, wq -80, qq 160 and nothing else. */
static void test_transfer(const hq_model *m)
{
  hq_aircraft ac;
  hq_diag d;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  CHECK(m->has_apparent_mass == 1);
  CHECK_ABS(m->apparent_mass[2][2], 40, 0);
  CHECK_ABS(ac.apparent_mass[2][2], 40, 1e-12);
  CHECK_ABS(ac.apparent_mass[2][4], -80, 1e-12);
  CHECK_ABS(ac.apparent_mass[4][2], -80, 1e-12);
  CHECK_ABS(ac.apparent_mass[4][4], 160, 1e-12);
  double other = 0;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      if (!((i == 2 || i == 4) && (j == 2 || j == 4))) other += fabs(ac.apparent_mass[i][j]);
  CHECK_ABS(other, 0, 0);
  /* a CG moved 0.2 MAC (0.4 m) aft puts the point 2.4 m ahead: wq -96, qq 230.4 */
  CHECK(hq_aircraft_set_cg_mac(&ac, 0.45, &d) == HQ_OK);
  CHECK_ABS(ac.apparent_mass[2][4], -40 * 2.4, 1e-12);
  CHECK_ABS(ac.apparent_mass[4][4], 40 * 2.4 * 2.4, 1e-11);
}

/* Level, alpha = 0, VT 100 m/s, sea level (rho 1.225): with CZ = -0.04, Cm = 0.01,
 *   Fz = -qbar S 0.04 = -4900 N, M = qbar S c 0.01 = 2450 N m (qbar 6125 Pa),
 * and the (w, q) block of the generalized mass [m + rho 40, -rho 80; -rho 80, Iyy + rho 160]
 *   [5049, -98; -98, 20196] [w'; q'] = [m g + Fz; M] = [44133.25; 2450],
 * det = 5049 * 20196 - 98^2 = 101960000, so w' = (44133.25 * 20196 + 98 * 2450) / det and
 * q' = (5049 * 2450 + 98 * 44133.25) / det. alpha' = w' / VT at alpha = beta = 0. */
static void test_heave_pitch(const hq_model *m, const hq_model *plain)
{
  hq_aircraft ac, ac0;
  hq_diag d;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  CHECK(hq_aircraft_init(&ac0, plain, &d) == HQ_OK);
  CHECK(hq_aircraft_set_config(&ac, "cz_cmd", -0.04, &d) == HQ_OK);
  CHECK(hq_aircraft_set_config(&ac, "cm_cmd", 0.01, &d) == HQ_OK);
  CHECK(hq_aircraft_set_config(&ac0, "cz_cmd", -0.04, &d) == HQ_OK);
  CHECK(hq_aircraft_set_config(&ac0, "cm_cmd", 0.01, &d) == HQ_OK);
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES], xd0[HQ_AC_MAX_STATES];
  hq_outputs y, y0;
  level_state(x, 100, 0);
  CHECK(hq_dynamics_eval(&ac, x, u, xd, &y) == HQ_OK);
  CHECK(hq_dynamics_eval(&ac0, x, u, xd0, &y0) == HQ_OK);
  double rho = y.air.rho, g = 9.80665, mass = 5000, Iyy = 20000;
  CHECK_REL(rho, 1.225, 1e-5, 0);
  double Fz = y.aero.force[2], M = y.aero.moment[1];
  CHECK_REL(Fz, -4900, 1e-5, 0);
  CHECK_REL(M, 2450, 1e-5, 0);
  double a11 = mass + 40 * rho, a12 = -80 * rho, a22 = Iyy + 160 * rho, b1 = mass * g + Fz, b2 = M;
  double det = a11 * a22 - a12 * a12;
  double wdot = (b1 * a22 - a12 * b2) / det, qdot = (a11 * b2 - a12 * b1) / det;
  CHECK_REL(xd[HQ_X_ALPHA], wdot / 100, 1e-12, 0);
  CHECK_REL(xd[HQ_X_Q], qdot, 1e-12, 0);
  /* the printed numbers (rho 1.225 exactly would give these; ISA's rho0 agrees to 1e-5) */
  CHECK_REL(wdot, (44133.25 * 20196 + 98 * 2450) / 101960000.0, 2e-5, 0);
  CHECK_REL(qdot, (5049 * 2450 + 98 * 44133.25) / 101960000.0, 2e-5, 0);
  /* without the block: w' = g + Fz/m, q' = M/Iyy */
  CHECK_REL(xd0[HQ_X_ALPHA], (g + Fz / mass) / 100, 1e-12, 0);
  CHECK_REL(xd0[HQ_X_Q], M / Iyy, 1e-12, 0);
  /* nothing else moves: u, v, p, r rows have no apparent mass and no force */
  CHECK_ABS(xd[HQ_X_VT], 0, 1e-12);
  CHECK_ABS(xd[HQ_X_BETA], 0, 1e-15);
  CHECK_ABS(xd[HQ_X_P], 0, 1e-15);
  CHECK_ABS(xd[HQ_X_R], 0, 1e-15);
  /* an accelerometer feels the air's reaction -rho (40 w' - 80 q') besides Fz */
  CHECK_REL(y.nz, -(Fz - rho * (40 * wdot - 80 * qdot)) / (mass * g), 1e-12, 0);
  CHECK_REL(y0.nz, -Fz / (mass * g), 1e-12, 0);

  /* at 5000 m the air is thinner (US 1976 at 5000 m geometric = 4996.1 m geopotential:
   * 0.73643 kg/m^3): the apparent mass scales with it */
  level_state(x, 100, 5000);
  CHECK(hq_dynamics_eval(&ac, x, u, xd, &y) == HQ_OK);
  CHECK_REL(y.air.rho, 0.73643, 1e-5, 0);
  rho = y.air.rho;
  Fz = y.aero.force[2], M = y.aero.moment[1];
  double gl = g; /* the model's gravity is constant */
  a11 = mass + 40 * rho, a12 = -80 * rho, a22 = Iyy + 160 * rho, b1 = mass * gl + Fz, b2 = M;
  det = a11 * a22 - a12 * a12;
  CHECK_REL(xd[HQ_X_ALPHA], (b1 * a22 - a12 * b2) / det / 100, 1e-12, 0);
  CHECK_REL(xd[HQ_X_Q], (a11 * b2 - a12 * b1) / det, 1e-12, 0);

  /* a state in equilibrium is one with the block too: the air has no weight and no steady force.
   * CZ = -m g / (qbar S) = -0.40033..., Cm = 0: all six accelerations vanish in both models. */
  double cz = -mass * g / (6125.0 * 20);
  hq_air air;
  CHECK(hq_air_data(m, 100, 0, 0, 0, 0, 0, 0, &air, &d) == HQ_OK);
  cz = -mass * g / (air.qbar * 20);
  CHECK(hq_aircraft_set_config(&ac, "cz_cmd", cz, &d) == HQ_OK);
  CHECK(hq_aircraft_set_config(&ac, "cm_cmd", 0, &d) == HQ_OK);
  level_state(x, 100, 0);
  CHECK(hq_dynamics_eval(&ac, x, u, xd, NULL) == HQ_OK);
  CHECK_ABS(xd[HQ_X_ALPHA], 0, 1e-14);
  CHECK_ABS(xd[HQ_X_Q], 0, 1e-14);
}

/* Structural axes (x aft, y right, z up) to body axes is half a turn about y: x, z, p, r change
 * sign. Products of inertia: Ixy and Iyz change sign, Ixz does not (J holds -Ixy, -Ixz, -Iyz
 * off the diagonal). Apparent mass: entry ij takes s_i s_j with s = (-1, 1, -1, -1, 1, -1): wq
 * (w: -1, q: +1) changes sign, ur (u: -1, r: -1) does not; the about point maps like the CG. */
static void test_structural(void)
{
  hq_model *m = load("tests/model/data/structural.yaml");
  if (!m) return;
  const hq_mass_case *c = &m->mass_cases[0];
  CHECK_ABS(c->cg[0], -3, 0);
  CHECK_ABS(c->cg[2], -1, 0);
  CHECK_ABS(c->inertia[0][2], -100, 0);   /* -Ixz with Ixz = +100 in both frames */
  CHECK_ABS(c->inertia[0][1], 10, 0);     /* -Ixy_body = Ixy_structural = 10 */
  CHECK_ABS(c->inertia[1][2], 20, 0);     /* -Iyz_body = Iyz_structural = 20 */
  CHECK_ABS(m->apparent_mass[2][4], -2, 0);
  CHECK_ABS(m->apparent_mass[4][2], -2, 0);
  CHECK_ABS(m->apparent_mass[0][5], 1, 0);
  CHECK_ABS(m->apparent_mass[2][2], 10, 0);
  CHECK_ABS(m->apparent_mass[3][3], 40, 0);
  CHECK_ABS(m->apparent_mass_about[0], -3, 0);
  CHECK_ABS(m->apparent_mass_about[2], -1, 0);
  hq_aircraft ac;
  hq_diag d;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  CHECK_ABS(ac.apparent_mass[2][4], -2, 1e-15);  /* about = CG: nothing moves */
  /* the same aircraft in body positions with the block in its own structural axes */
  hq_model *b = load("tests/model/data/body_axes_am.yaml");
  if (b) {
    CHECK(memcmp(b->apparent_mass, m->apparent_mass, sizeof m->apparent_mass) == 0);
    CHECK(memcmp(b->apparent_mass_about, m->apparent_mass_about, sizeof m->apparent_mass_about) == 0);
    CHECK(memcmp(b->mass_cases[0].inertia, m->mass_cases[0].inertia, sizeof m->mass_cases[0].inertia) == 0);
    CHECK(memcmp(b->mass_cases[0].cg, m->mass_cases[0].cg, sizeof m->mass_cases[0].cg) == 0);
    hq_model_free(b);
  }
  hq_model_free(m);
}

static void test_no_allocation(const hq_model *m)
{
  hq_aircraft ac;
  hq_diag d;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES];
  hq_outputs y;
  level_state(x, 100, 1000);
  long before = alloc_calls;
  for (int i = 0; i < 1000; i++) {
    x[HQ_X_ALPHA] = 0.05 + 1e-5 * i;
    CHECK(hq_dynamics_eval(&ac, x, u, xd, i % 2 ? &y : NULL) == HQ_OK);
  }
  CHECK(alloc_calls == before);
}

int main(void)
{
  hq_model *m = load("tests/model/data/box_am.yaml"), *plain = load("tests/model/data/box.yaml");
  if (!m || !plain) return 1;
  test_transfer(m);
  test_heave_pitch(m, plain);
  test_structural();
  test_no_allocation(m);
  hq_model_free(m);
  hq_model_free(plain);
  CHECK_DONE();
}
