/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The F-16's bank-to-bank time (models/f16, 502 ft/s at sea level, the nominal trim) against its
 * roll-mode time constant, from hqkit's own linear model at the same trim (issue 10).
 *
 * The linear model: beta, phi, p, r with the aileron and rudder (actuators bypassed); its roll
 * subsidence root gives tau_R, its B(p, aileron) the roll acceleration per aileron L_da, so the
 * first-order roll mode p' = -p / tau_R + L_da da has the steady roll rate p_ss = -L_da tau_R da.
 * The manoeuvre counts from the reversal (phi = -30 deg) to phi within 1 deg of +30 deg: a roll of
 * dphi = 59 deg. The pilot's loop (5000 deg/rad on 60 deg of error) puts the aileron on its stop.
 *
 *   A  the aileron a step to its stop at the reversal, from p = 0: the smallest time the roll
 *      mode allows, t_A solving p_ss (t - tau_R (1 - exp(-t / tau_R))) = dphi
 *      (about dphi / p_ss + tau_R once the roll rate has settled, which at 0.5 s it has not).
 *   C  the same command through the aileron's actuator as the model file gives it (first order,
 *      rate limited): slower than A by about the actuator's travel to its stop.
 *   B  the roll mode driven by the aileron deflection the run used (its history from the
 *      reversal): the pilot's early reversal (its derivative term takes the aileron off before the
 *      target) and the actuator are then in the input; what is left is the aircraft.
 *
 * Checks: t_A < t_C <= t_sim (a roll faster than the linear roll mode at full aileron would be a
 * wrong model or pilot); |t_B - t_sim| <= 5 % of t_sim. The 5 % is the budget of what the
 * first-order roll mode leaves out, stated before the run: the roll mode's root against the
 * one-degree-of-freedom L_p (1.7 % at this trim), the rudder's rolling moment of the coordinating
 * loop (L_dr / L_da = 0.18 per unit deflection), the sideslip and yaw-rate terms, and the data's
 * nonlinearity over the roll. The comparison can fail: the same prediction with tau_R 20 % longer
 * at the same steady roll rate p_ss (the "dphi / p_ss + tau_R" reading), or with L_da 20 % smaller,
 * is checked to fall outside that tolerance. (tau_R 20 % longer at the same L_da moves it only
 * about 4 %: a longer time constant also raises p_ss, and a roll of 0.6 s, two tau_R, is set
 * mostly by the roll acceleration; printed, not checked.) */
#include <gsl/gsl_errno.h>
#include <stdlib.h>

#include "check.h"
#include "hqkit/linear.h"
#include "hqkit/manoeuvre.h"
#include "hqkit/trim.h"
#include "load_model.h"
#include "trim_target.h"

#define FT 0.3048
#define DEG (M_PI / 180.0)

static const double t_reverse = 10.0;        /* bank_to_bank.c: the +30 deg command's time */
static const double target = 29 * DEG;       /* within 1 deg of +30 deg */

/* The first time at or after t0 where phi reaches `target` by linear interpolation between samples,
 * or NAN. */
static double crossing(const double *t, const double *phi, size_t n, double t0)
{
  for (size_t i = 1; i < n; i++)
    if (t[i] > t0 && phi[i - 1] < target && phi[i] >= target)
      return t[i - 1] + (target - phi[i - 1]) / (phi[i] - phi[i - 1]) * (t[i] - t[i - 1]);
  return NAN;
}

/* The first-order roll mode from (phi0, p0) at t[i0] driven by the deflection da (relative to
 * da0) sampled at t (linear between samples, 20 sub-steps of RK4 per sample): the time phi
 * reaches `target`, or NAN. */
static double roll_mode_time(const double *t, const double *da, size_t n, size_t i0, double tau, double L_da,
                             double da0, double phi0, double p0)
{
  double phi = phi0, p = p0;
  for (size_t i = i0; i + 1 < n; i++) {
    const int sub = 20;
    double h = (t[i + 1] - t[i]) / sub;
    for (int k = 0; k < sub; k++) {
      double s0 = (double)k / sub, s1 = (k + 0.5) / sub, s2 = (k + 1.0) / sub;
      double u0 = da[i] + s0 * (da[i + 1] - da[i]) - da0, u1 = da[i] + s1 * (da[i + 1] - da[i]) - da0;
      double u2 = da[i] + s2 * (da[i + 1] - da[i]) - da0;
      double k1p = -p / tau + L_da * u0, k1f = p;
      double k2p = -(p + 0.5 * h * k1p) / tau + L_da * u1, k2f = p + 0.5 * h * k1p;
      double k3p = -(p + 0.5 * h * k2p) / tau + L_da * u1, k3f = p + 0.5 * h * k2p;
      double k4p = -(p + h * k3p) / tau + L_da * u2, k4f = p + h * k3p;
      double phin = phi + h / 6 * (k1f + 2 * k2f + 2 * k3f + k4f);
      double pn = p + h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
      if (phi < target && phin >= target) return t[i] + (k + (target - phi) / (phin - phi)) * h;
      phi = phin, p = pn;
    }
  }
  return NAN;
}

/* Prediction A: a step of da_stop from p = 0, closed form, by bisection on [0, 10 tau + dphi/p_ss]. */
static double step_time(double dphi, double p_ss, double tau)
{
  double lo = 0, hi = 10 * tau + dphi / p_ss;
  for (int it = 0; it < 200; it++) {
    double mid = 0.5 * (lo + hi);
    if (p_ss * (mid - tau * (1 - exp(-mid / tau))) < dphi) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

int main(void)
{
  gsl_set_error_handler_off();
  hq_model *m = load("models/f16/f16.yaml");
  if (!m) CHECK_DONE();
  hq_diag d;
  hq_aircraft ac;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  hq_trim_result r0;
  if (trim_level(&ac, 502 * FT, &r0) != HQ_OK) { CHECK(0); hq_model_free(m); CHECK_DONE(); }
  int ea = hq_model_effector(m, "aileron");
  const hq_effector *ail = &m->effectors[ea];

  /* ---- the linear model and its roll mode at the trim ---- */
  static const char *const st[] = {"beta", "phi", "p", "r"}, *const in[] = {"aileron", "rudder"};
  hq_linearize_options o = {0};
  o.states = st;
  o.n_states = 4;
  o.inputs = in;
  o.n_inputs = 2;
  o.bypass_actuators = 1;
  hq_statespace *ss = NULL;
  CHECK(hq_linearize(&ac, r0.x, r0.u, &o, &ss, &d) == HQ_OK);
  if (!ss) { hq_model_free(m); CHECK_DONE(); }
  hq_modes_workspace *mw = hq_modes_alloc(4);
  hq_mode modes[4];
  size_t nm = 0;
  CHECK(mw && hq_modes_identify_ss(mw, ss, NULL, modes, &nm, &d) == HQ_OK);
  double tau = NAN;
  for (size_t k = 0; k < nm; k++)
    if (modes[k].kind == HQ_MODE_ROLL_SUBSIDENCE) tau = modes[k].tau;
  long ip = hq_statespace_find(ss, HQ_SS_STATE, "p"), ia = hq_statespace_find(ss, HQ_SS_INPUT, "aileron");
  long ir = hq_statespace_find(ss, HQ_SS_INPUT, "rudder");
  CHECK(ip >= 0 && ia >= 0 && ir >= 0 && isfinite(tau));
  if (ip < 0 || ia < 0 || ir < 0 || !isfinite(tau)) { hq_statespace_free(ss); hq_modes_free(mw); hq_model_free(m); CHECK_DONE(); }
  double L_da = ss->B[ip * ss->m + ia], L_dr = ss->B[ip * ss->m + ir], L_p = ss->A[ip * ss->n + ip];
  printf("linear model at the trim: roll mode tau_R %.4f s (-1/L_p %.4f s), L_da %.3f 1/s^2 per rad, L_dr / L_da %.3f\n",
         tau, -1 / L_p, L_da, L_dr / L_da);
  CHECK(tau > 0.1 && tau < 1.0);            /* MIL-F-8785C Level 1 for Class IV: tau_R <= 1 s */
  CHECK(L_da < 0);                          /* positive aileron rolls left (trailing edge of the right one down) */
  /* the 5 % budget's first item */
  CHECK_REL(tau, -1 / L_p, 0.02, 0);

  /* ---- the manoeuvre ---- */
  hq_manoeuvre_settings s;
  hq_manoeuvre_settings_default(&s);
  s.gains.kp_sideslip = 40;   /* the method's rudder gains limit-cycle on the F-16 (test_pilot.c) */
  s.gains.kd_sideslip = 10;
  hq_manoeuvre_setup c = {&ac, r0.x, r0.u, &s};
  hq_manoeuvre_result r;
  hq_sim_history *h = NULL;
  CHECK(hq_manoeuvre_fly(hq_manoeuvre_find("bank-to-bank"), &c, &r, &h, &d) == HQ_OK);
  if (!h) { CHECK(0); hq_statespace_free(ss); hq_modes_free(mw); hq_model_free(m); CHECK_DONE(); }
  const hq_manoeuvre_check *tk = NULL;
  for (int i = 0; i < r.nchecks; i++)
    if (strcmp(r.check[i].name, "time -30 to +30 deg") == 0) tk = &r.check[i];
  CHECK(tk != NULL);
  const double *t = hq_sim_history_col(h, hq_sim_history_column(h, "time"));
  const double *phi = hq_sim_history_col(h, hq_sim_history_column(h, "phi"));
  const double *p = hq_sim_history_col(h, hq_sim_history_column(h, "p"));
  const double *da = hq_sim_history_col(h, hq_sim_history_column(h, "aileron"));
  const double *dai = hq_sim_history_col(h, hq_sim_history_column(h, "aileron_input"));
  size_t n = h->n, i0 = 0;
  while (i0 + 1 < n && t[i0] < t_reverse - 1e-9) i0++;
  double t_sim = crossing(t, phi, n, t_reverse) - t[i0];
  double dphi = target - phi[i0];
  /* the pilot's command sits at the aileron's stop from the reversal on (the loop saturates) */
  CHECK_ABS(fabs(dai[i0 + 1]), ail->max, 1e-9);
  double da_stop = copysign(ail->max, dai[i0 + 1]);
  double p_ss = L_da * tau * da_stop;
  printf("run: reversal at t = %.2f s from phi %.4f deg, p %.4f deg/s; the aileron's command %.2f deg\n", t[i0],
         phi[i0] / DEG, p[i0] / DEG, da_stop / DEG);
  CHECK(p_ss > 0);                          /* the stop the pilot chose rolls right */

  /* A: a step to the stop */
  double t_A = step_time(dphi, p_ss, tau);
  /* C: the step through the actuator of the model file (first order, rate limited), integrated
   * on the history's time base */
  double *dac = malloc(n * sizeof *dac);
  if (!dac) { CHECK(0); CHECK_DONE(); }
  dac[i0] = da[i0];
  for (size_t i = i0; i + 1 < n; i++) {
    double x = dac[i], hh = (t[i + 1] - t[i]) / 100;
    for (int k = 0; k < 100; k++) {
      double rate = (da_stop - x) / ail->tau;
      if (ail->rate_max > 0) rate = fmax(-ail->rate_max, fmin(ail->rate_max, rate));
      x += hh * rate;
    }
    dac[i + 1] = x;
  }
  double t_C = roll_mode_time(t, dac, n, i0, tau, L_da, r0.out.deflection[ea], phi[i0], p[i0]) - t[i0];
  /* B: the aileron the run used */
  double t_B = roll_mode_time(t, da, n, i0, tau, L_da, r0.out.deflection[ea], phi[i0], p[i0]) - t[i0];
  double t_B_slow = roll_mode_time(t, da, n, i0, 1.2 * tau, L_da / 1.2, r0.out.deflection[ea], phi[i0], p[i0]) - t[i0];
  double t_B_tau = roll_mode_time(t, da, n, i0, 1.2 * tau, L_da, r0.out.deflection[ea], phi[i0], p[i0]) - t[i0];
  double t_B_weak = roll_mode_time(t, da, n, i0, tau, 0.8 * L_da, r0.out.deflection[ea], phi[i0], p[i0]) - t[i0];
  double tol = 0.05 * t_sim;
  printf("p_ss at the stop %.1f deg/s; roll of %.2f deg:\n", p_ss / DEG, dphi / DEG);
  printf("  A  step to the stop           %.4f s   (dphi / p_ss + tau_R = %.4f s)\n", t_A, dphi / p_ss + tau);
  printf("  C  through the actuator       %.4f s\n", t_C);
  printf("  B  the run's aileron          %.4f s   (tau_R x 1.2 at the same p_ss: %.4f s, at the same L_da: %.4f s; "
         "L_da x 0.8: %.4f s)\n", t_B, t_B_slow, t_B_tau, t_B_weak);
  printf("  simulated                     %.4f s   (the manoeuvre's check, first sample at or after: %.2f s)\n",
         t_sim, tk ? tk->value : NAN);
  printf("  B - simulated %+.4f s (%+.2f %%), tolerance %.4f s (5 %%)\n", t_B - t_sim, 100 * (t_B - t_sim) / t_sim, tol);
  if (tk) CHECK(tk->met && tk->value >= t_sim - 1e-9 && tk->value <= t_sim + s.dt + 1e-9);
  CHECK(t_A < t_C && t_C <= t_sim);
  CHECK_ABS(t_B, t_sim, tol);
  /* the comparison can fail: a roll mode 20 % slower at the same p_ss, or an aileron 20 % weaker */
  CHECK(fabs(t_B_slow - t_sim) > tol);
  CHECK(fabs(t_B_weak - t_sim) > tol);
  free(dac);
  hq_sim_history_free(h);
  hq_statespace_free(ss);
  hq_modes_free(mw);
  hq_model_free(m);
  CHECK_DONE();
}
