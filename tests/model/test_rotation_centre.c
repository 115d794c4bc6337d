/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rotation_centre (models/README.md, Aerodynamics) against hand derivations on data/rotation.yaml:
 * CZ = -5 alpha - 3 q_hat, CY = -beta, reference point 2 m ahead of the CG (d = (2, 0, 0) m), c 2 m,
 * b 10 m. With reference_point the data see the airflow at that point,
 *   v_ref = v_cg + w x d = (u, v + 2 r, w - 2 q),
 * alpha_ref = atan2(w - 2 q, u), beta_ref = asin((v + 2 r) / V_ref), q_hat = q c / (2 V_ref), and the
 * coefficients are scaled by (V_ref / V)^2 to multiply the CG's qbar; the moment transfer is the
 * usual M_cg = M_ref + d x F, here Cm = -2 CZ / c ... in coefficient form (Cm = d_z CX - d_x CZ over c).
 * With cg (data/rotation_cg.yaml) the tables see the CG's airflow. In steady straight flight both
 * give the same bits. */
#include <math.h>

#include "check.h"
#include "load_model.h"
#include "hqkit/dynamics.h"


static void eval(const hq_model *m, double vt, double alpha, double beta, double q, double r, hq_outputs *y)
{
  hq_aircraft ac;
  hq_diag d;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  double x[HQ_AC_MAX_STATES] = {0}, u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES];
  x[HQ_X_VT] = vt;
  x[HQ_X_ALPHA] = alpha;
  x[HQ_X_BETA] = beta;
  x[HQ_X_Q] = q;
  x[HQ_X_R] = r;
  CHECK(hq_dynamics_eval(&ac, x, u, xd, y) == HQ_OK);
}

int main(void)
{
  hq_model *m = load("tests/model/data/rotation.yaml"), *mc = load("tests/model/data/rotation_cg.yaml");
  if (!m || !mc) CHECK_DONE();
  CHECK(m->rotation_about_ref == 1 && mc->rotation_about_ref == 0);
  const double V = 100, a = 0.05, b = 0.02, q = 0.2, r = 0.1, c = 2.0;
  hq_outputs y, yc;
  eval(m, V, a, b, q, r, &y);
  eval(mc, V, a, b, q, r, &yc);
  double u = V * cos(a) * cos(b), v = V * sin(b), w = V * sin(a) * cos(b);
  double ur = u, vr = v + 2 * r, wr = w - 2 * q, Vr = sqrt(ur * ur + vr * vr + wr * wr);
  double ar = atan2(wr, ur), br = asin(vr / Vr), k = (Vr * Vr) / (V * V);
  double cz = k * (-5 * ar - 3 * q * c / (2 * Vr)), cy = k * (-br);
  CHECK_REL(y.aero.coeff[2], cz, 1e-12, 0);
  CHECK_REL(y.aero.coeff[1], cy, 1e-12, 0);
  CHECK_REL(y.aero.coeff[4], -2 * cz / c, 1e-12, 0);      /* Cm about the CG: -d_x CZ / c */
  CHECK_REL(y.aero.coeff[5], 2 * cy / 10.0, 1e-12, 0);    /* Cn about the CG: d_x CY / b */
  /* at the CG: the plain angles */
  CHECK_REL(yc.aero.coeff[2], -5 * a - 3 * q * c / (2 * V), 1e-12, 0);
  CHECK_REL(yc.aero.coeff[1], -b, 1e-12, 0);
  /* the rotation about the reference point adds the pitch-rate lift of the 2 m arm:
   * dCZ/dq_hat = -3 + (-5) (-2 d_x / c) = -3 + 10 (d_x / c = 1) to first order */
  hq_outputs y1, y2;
  double dqh = 1e-5, dq = dqh * 2 * V / c;
  eval(m, V, 0, 0, dq, 0, &y1);
  eval(m, V, 0, 0, -dq, 0, &y2);
  CHECK_REL((y1.aero.coeff[2] - y2.aero.coeff[2]) / (2 * dqh), -3 + 10, 1e-6, 0);
  eval(mc, V, 0, 0, dq, 0, &y1);
  eval(mc, V, 0, 0, -dq, 0, &y2);
  CHECK_REL((y1.aero.coeff[2] - y2.aero.coeff[2]) / (2 * dqh), -3, 1e-9, 0);
  /* steady straight flight: the same bits */
  eval(m, V, a, b, 0, 0, &y);
  eval(mc, V, a, b, 0, 0, &yc);
  for (int i = 0; i < 6; i++) CHECK(y.aero.coeff[i] == yc.aero.coeff[i]);
  hq_model_free(m);
  hq_model_free(mc);
  CHECK_DONE();
}
