/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The allocation law in the control-law slot, end to end through trim and simulation.
 *
 * F-16 (elevator, aileron, rudder: B 3 x 3 and invertible): the law's v = B G u allocated back
 * onto the same three surfaces is G u again (to O(1/gamma)), whatever B is, so the trim with
 * the law must give the mixing's trim (state, deflections, inputs) and a simulation with the
 * same inputs the mixing's history: an independent route through B, the active set and back.
 *
 * Flying-V (7 effectors, 3 axes): the law spreads the moments over every surface instead of the
 * mixing's elevator / elevon / rudder pattern. The model's moments are linear in the
 * deflections (first-order control tables), so at the mixing trim's state and inputs the law's
 * different deflections give the same Cl, Cm, Cn, evaluated by the nonlinear model (not by B):
 * p_dot, q_dot, r_dot stay at the trim's zero. The trim with the law, and an aileron doublet
 * flown with it, are compared with the mixing's. */
#include <gsl/gsl_errno.h>
#include <stdlib.h>

#include "check.h"
#include "hqkit/allocation.h"
#include "hqkit/sim.h"
#include "hqkit/trim.h"
#include "load_model.h"
#include "trim_target.h"

#define FT 0.3048
#define DEG (M_PI / 180.0)

/* the history of column name after an input of shape on input `input` (amplitude a) */
static int simulate(const hq_aircraft *ac, const hq_trim_result *r, int input, hq_sim_shape shape, double a,
                    const char *name, double *out, size_t nmax)
{
  hq_sim_options o;
  hq_sim_options_default(&o);
  o.t_end = 5;
  o.dt = 0.01;
  hq_diag d;
  hq_sim *s = hq_sim_alloc(ac, &o, &d);
  CHECK(s != NULL);
  if (!s) return 0;
  hq_sim_input in = {.input = input, .shape = shape, .start = 0.5, .amplitude = a, .width = 1};
  CHECK(hq_sim_add_input(s, &in, &d) == HQ_OK);
  hq_sim_history *h = hq_sim_history_alloc(s);
  hq_sim_result res;
  hq_status st = hq_sim_run(s, r->x, r->u, h, NULL, &res, &d);
  CHECK(st == HQ_OK);
  if (st) fprintf(stderr, "sim: %s\n", d.message);
  size_t n = h->n < nmax ? h->n : nmax;
  const double *c = hq_sim_history_col(h, hq_sim_history_column(h, name));
  for (size_t i = 0; i < n; i++) out[i] = c[i];
  hq_sim_history_free(h);
  hq_sim_free(s);
  return (int)n;
}

static hq_control_law *law_at_trim(const hq_aircraft *ac, const hq_trim_result *r)
{
  hq_diag d;
  hq_allocation_law_params prm;
  CHECK(hq_allocation_law_params_init(&prm, ac, r->x, r->u, &d) == HQ_OK);
  hq_control_law *law = hq_control_law_alloc(hq_control_allocation, ac, &prm, &d);
  CHECK(law != NULL);
  if (!law) fprintf(stderr, "law: %s\n", d.message);
  return law;
}

static void test_f16(void)
{
  hq_model *m = load("models/f16/f16.yaml");
  if (!m) return;
  hq_diag d;
  hq_aircraft a0, ak;
  CHECK(hq_aircraft_init(&a0, m, &d) == HQ_OK);
  hq_trim_result r0, rk;
  CHECK(trim_level(&a0, 502 * FT, &r0) == HQ_OK);
  hq_control_law *law = law_at_trim(&a0, &r0);
  if (!law) { hq_model_free(m); return; }
  ak = a0;
  hq_aircraft_set_control_law(&ak, law);
  CHECK_STR(hq_control_law_name(&ak), "allocation");
  CHECK(trim_level(&ak, 502 * FT, &rk) == HQ_OK);
  CHECK_ABS(rk.x[HQ_X_ALPHA], r0.x[HQ_X_ALPHA], 1e-9);
  double worst_defl = 0, worst_u = 0;
  for (int k = 0; k < m->neffectors; k++) worst_defl = fmax(worst_defl, fabs(rk.out.deflection[k] - r0.out.deflection[k]));
  for (int i = 0; i < a0.nu; i++) worst_u = fmax(worst_u, fabs(rk.u[i] - r0.u[i]));
  CHECK(worst_defl <= 1e-9);
  CHECK(worst_u <= 1e-8);
  printf("F-16 trim 502 ft/s: alpha %.9f deg (mixing) / %.9f deg (allocation); deflections within %.2e rad, inputs %.2e\n",
         r0.x[HQ_X_ALPHA] / DEG, rk.x[HQ_X_ALPHA] / DEG, worst_defl, worst_u);

  /* a rudder doublet and an elevator pulse flown with the same inputs under either law */
  enum { NMAX = 1024 };
  static double b0[NMAX], bk[NMAX], q0[NMAX], qk[NMAX];
  int ir = hq_model_input(m, "rudder"), ie = hq_model_input(m, "elevator");
  int n0 = simulate(&a0, &r0, ir, HQ_SIM_DOUBLET, 2 * DEG, "beta", b0, NMAX);
  int nk = simulate(&ak, &rk, ir, HQ_SIM_DOUBLET, 2 * DEG, "beta", bk, NMAX);
  simulate(&a0, &r0, ie, HQ_SIM_PULSE, 1 * DEG, "q", q0, NMAX);
  simulate(&ak, &rk, ie, HQ_SIM_PULSE, 1 * DEG, "q", qk, NMAX);
  CHECK(n0 == nk && n0 > 400);
  double worst = 0, peak = 0;
  for (int i = 0; i < n0 && i < nk; i++) {
    worst = fmax(worst, fmax(fabs(bk[i] - b0[i]), fabs(qk[i] - q0[i])));
    peak = fmax(peak, fabs(b0[i]));
  }
  CHECK(peak > 0.1 * DEG);
  CHECK(worst < 1e-7); /* the trims agree to 1e-9 and the law to 1e-10 of the demand */
  printf("F-16 simulation, same inputs: largest beta or q difference %.2e (beta peak %.3f deg)\n", worst, peak / DEG);
  hq_control_law_free(law);
  hq_model_free(m);
}

static void test_flying_v(void)
{
  hq_model *m = load("models/flying-v/flying-v.yaml");
  if (!m) return;
  hq_diag d;
  hq_aircraft a0, ak;
  CHECK(hq_aircraft_init(&a0, m, &d) == HQ_OK);
  const double vt = 102; /* M 0.3 at sea level */
  hq_trim_result r0, rk;
  CHECK(trim_level(&a0, vt, &r0) == HQ_OK);
  hq_control_law *law = law_at_trim(&a0, &r0);
  if (!law) { hq_model_free(m); return; }
  ak = a0;
  hq_aircraft_set_control_law(&ak, law);

  /* the law at the mixing trim's state and inputs: other deflections, the same moments */
  double x[HQ_AC_MAX_STATES], xd0[HQ_AC_MAX_STATES], xdk[HQ_AC_MAX_STATES], c0[HQ_AC_MAX_EFFECTORS], ck[HQ_AC_MAX_EFFECTORS];
  memcpy(x, r0.x, sizeof x);
  hq_control_settle(&ak, r0.u, x);
  CHECK(hq_dynamics_eval(&a0, r0.x, r0.u, xd0, NULL) == HQ_OK);
  CHECK(hq_dynamics_eval(&ak, x, r0.u, xdk, NULL) == HQ_OK);
  hq_control_effector_commands(&a0, r0.u, NULL, c0);
  hq_control_effector_commands(&ak, r0.u, NULL, ck);
  double moved = 0;
  for (int k = 0; k < m->neffectors; k++) moved = fmax(moved, fabs(ck[k] - c0[k]));
  CHECK(moved > 0.1 * DEG); /* the law did redistribute */
  for (int i = HQ_X_P; i <= HQ_X_R; i++) CHECK_ABS(xdk[i], xd0[i], 1e-9);
  printf("Flying-V M 0.3 trim, the law at the mixing's inputs: deflections moved by up to %.3f deg, p q r dot %.2e %.2e %.2e"
         " rad/s^2 (mixing %.2e %.2e %.2e)\n  surfaces (deg), mixing -> allocation:",
         moved / DEG, xdk[HQ_X_P], xdk[HQ_X_Q], xdk[HQ_X_R], xd0[HQ_X_P], xd0[HQ_X_Q], xd0[HQ_X_R]);
  for (int k = 0; k < m->neffectors; k++) printf(" %s %.3f -> %.3f", m->effectors[k].name, c0[k] / DEG, ck[k] / DEG);
  printf("\n");

  /* trimmed with the law in the slot */
  CHECK(trim_level(&ak, vt, &rk) == HQ_OK);
  int ie = hq_model_input(m, "elevator"), ia = hq_model_input(m, "aileron"), it = hq_model_input(m, "throttle");
  printf("  trim with the law: alpha %.4f deg (mixing %.4f), throttle %.5f (%.5f), elevator input %.4f deg (%.4f)\n",
         rk.x[HQ_X_ALPHA] / DEG, r0.x[HQ_X_ALPHA] / DEG, rk.u[it], r0.u[it], rk.u[ie] / DEG, r0.u[ie] / DEG);

  /* an aileron doublet of 0.5 deg from each law's trim */
  enum { NMAX = 1024 };
  static double p0[NMAX], pk[NMAX];
  int n0 = simulate(&a0, &r0, ia, HQ_SIM_DOUBLET, 0.5 * DEG, "p", p0, NMAX);
  int nk = simulate(&ak, &rk, ia, HQ_SIM_DOUBLET, 0.5 * DEG, "p", pk, NMAX);
  CHECK(n0 == nk && n0 > 400);
  double worst = 0, peak = 0;
  for (int i = 0; i < n0 && i < nk; i++) worst = fmax(worst, fabs(pk[i] - p0[i])), peak = fmax(peak, fabs(p0[i]));
  CHECK(peak > 0.05 * DEG);
  /* the moments of the two runs are the same function of the state (linear in the deflections,
   * every surface with the same actuator dynamics, no rate limit reached at 0.5 deg); the runs
   * part through the trims' 0.009 deg of alpha and the side force of the redistributed
   * surfaces only: within 1 % of the peak */
  CHECK(worst <= 0.01 * peak);
  printf("  aileron doublet 0.5 deg: roll-rate peak %.4f deg/s, largest difference allocation - mixing %.3g deg/s (%.2g %%)\n",
         peak / DEG, worst / DEG, 100 * worst / peak);
  hq_control_law_free(law);

  /* rate-aware: with dt the commands stay within rate * dt of the actuators' positions */
  hq_allocation_law_params prm;
  CHECK(hq_allocation_law_params_init(&prm, &a0, r0.x, r0.u, &d) == HQ_OK);
  prm.dt = 0.01;
  hq_control_law *rl = hq_control_law_alloc(hq_control_allocation, &a0, &prm, &d);
  CHECK(rl != NULL);
  if (rl) {
    hq_aircraft ar = a0;
    hq_aircraft_set_control_law(&ar, rl);
    double u[HQ_AC_MAX_INPUTS], c[HQ_AC_MAX_EFFECTORS];
    memcpy(u, r0.u, sizeof u);
    u[ia] = 10 * DEG;
    hq_control_commands(&ar, u, r0.x, c);
    for (int k = 0; k < m->neffectors; k++) {
      double pos = r0.x[ar.effector_state[k]], r = m->effectors[k].rate_max * prm.dt;
      CHECK(c[k] >= pos - r - 1e-15 && c[k] <= pos + r + 1e-15);
    }
    hq_control_law_free(rl);
  }
  /* bad parameters */
  prm.neffectors = 2, prm.effector[0] = 1, prm.effector[1] = 1;
  CHECK(hq_control_law_alloc(hq_control_allocation, &a0, &prm, &d) == NULL && strstr(d.message, "given twice"));
  prm.effector[1] = 99;
  CHECK(hq_control_law_alloc(hq_control_allocation, &a0, &prm, &d) == NULL && strstr(d.message, "not one of the model's"));
  prm.effector[1] = 2, prm.B[1][2] = NAN;
  CHECK(hq_control_law_alloc(hq_control_allocation, &a0, &prm, &d) == NULL && strstr(d.message, "not finite"));
  prm.B[1][2] = 0, prm.dt = -1;
  CHECK(hq_control_law_alloc(hq_control_allocation, &a0, &prm, &d) == NULL && d.status == HQ_EUSAGE);
  CHECK(hq_control_law_alloc(hq_control_allocation, &a0, NULL, &d) == NULL && d.status == HQ_EUSAGE);
  hq_model_free(m);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_f16();
  test_flying_v();
  CHECK_DONE();
}
