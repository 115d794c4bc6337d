/* SPDX-License-Identifier: GPL-3.0-or-later */
/* An effector's effectiveness factor (hq_aircraft_set_effectiveness) on the F-16: the
 * coefficients the equations of motion use are, by hand, c(without) + k (c - c(without)) with
 * c(without) the build-up at that effector's deflection 0; factor 1 is the data to the bit; two
 * factors at once take each increment from the same full evaluation; bad factors are refused. */
#include "check.h"
#include "hqkit/dynamics.h"
#include "load_model.h"

#define DEG (M_PI / 180.0)

static void eval(const hq_aircraft *ac, const double *u, hq_outputs *y)
{
  double x[HQ_AC_MAX_STATES] = {0}, xd[HQ_AC_MAX_STATES];
  x[HQ_X_VT] = 150, x[HQ_X_ALPHA] = 8 * DEG, x[HQ_X_BETA] = 3 * DEG, x[HQ_X_P] = 0.1, x[HQ_X_R] = -0.05;
  hq_control_settle(ac, u, x);
  CHECK(hq_dynamics_eval(ac, x, u, xd, y) == HQ_OK);
}

int main(void)
{
  hq_model *m = load("models/f16/f16.yaml");
  if (!m) CHECK_DONE();
  hq_diag d;
  hq_aircraft ac;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  int ee = hq_model_effector(m, "elevator"), er = hq_model_effector(m, "rudder");
  double u[HQ_AC_MAX_INPUTS] = {0};
  u[hq_model_input(m, "elevator")] = -7 * DEG;
  u[hq_model_input(m, "aileron")] = 4 * DEG;
  u[hq_model_input(m, "rudder")] = 10 * DEG;
  u[hq_model_input(m, "throttle")] = 0.4;
  hq_outputs y1, yk, ykk, yref;
  eval(&ac, u, &y1);

  hq_aircraft ak = ac;
  CHECK(hq_aircraft_set_effectiveness(&ak, ee, 1.0, &d) == HQ_OK && ak.nscaled == 0);
  eval(&ak, u, &yk);
  for (int i = 0; i < 6; i++) CHECK(yk.aero.coeff[i] == y1.aero.coeff[i]);

  const double k = 0.37;
  CHECK(hq_aircraft_set_effectiveness(&ak, ee, k, &d) == HQ_OK && ak.nscaled == 1);
  eval(&ak, u, &yk);
  /* by hand: the build-up at the elevator's deflection 0 */
  double defl[HQ_AC_MAX_EFFECTORS];
  for (int e = 0; e < m->neffectors; e++) defl[e] = y1.deflection[e];
  defl[ee] = 0;
  CHECK(hq_aircraft_aero_eval(&ac, &y1.air, defl, &yref.aero) == HQ_OK);
  for (int i = 0; i < 6; i++) {
    double want = yref.aero.coeff[i] + k * (y1.aero.coeff[i] - yref.aero.coeff[i]);
    CHECK_ABS(yk.aero.coeff[i], want, 1e-14);
  }
  CHECK(fabs(y1.aero.coeff[HQ_CM] - yref.aero.coeff[HQ_CM]) > 1e-3);   /* the elevator moves Cm here */
  CHECK_REL(yk.aero.moment[1], yk.air.qbar * m->S * m->c * yk.aero.coeff[HQ_CM], 1e-12, 1e-9);
  printf("Cm: data %.6f, without the elevator %.6f, with effectiveness %.2f %.6f\n", y1.aero.coeff[HQ_CM],
         yref.aero.coeff[HQ_CM], k, yk.aero.coeff[HQ_CM]);

  /* two at once: each increment from the same full evaluation */
  CHECK(hq_aircraft_set_effectiveness(&ak, er, 2.0, &d) == HQ_OK && ak.nscaled == 2);
  eval(&ak, u, &ykk);
  for (int e = 0; e < m->neffectors; e++) defl[e] = y1.deflection[e];
  defl[er] = 0;
  hq_outputs yr;
  CHECK(hq_aircraft_aero_eval(&ac, &y1.air, defl, &yr.aero) == HQ_OK);
  for (int i = 0; i < 6; i++) {
    double want = y1.aero.coeff[i] + (k - 1) * (y1.aero.coeff[i] - yref.aero.coeff[i]) +
                  (2.0 - 1) * (y1.aero.coeff[i] - yr.aero.coeff[i]);
    CHECK_ABS(ykk.aero.coeff[i], want, 1e-14);
  }

  CHECK(hq_aircraft_set_effectiveness(&ak, ee, -0.1, &d) == HQ_EUSAGE);
  CHECK(hq_aircraft_set_effectiveness(&ak, ee, NAN, &d) == HQ_EUSAGE);
  CHECK(hq_aircraft_set_effectiveness(&ak, 99, 1, &d) == HQ_EUSAGE);
  hq_model_free(m);
  CHECK_DONE();
}
