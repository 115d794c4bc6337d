/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Steady-heading sideslip: hold the heading at beta = asin(30 kt / V_CAS) (a 30 kt crosswind)
 * with the bank held within +-2 deg by the ailerons (spec/method.md section 6; EASA CS-25.177).
 * The pilot ramps the sideslip in with the rudder over 2 s from t = 1 s, holds the start's
 * heading with the ailerons, and, so that the run settles at the steady condition the static
 * sideslip trim gives (what a pilot flying it does; the method itself keeps pitch on direct law),
 * the flight path and the speed of the trim with the elevator and the throttle. Checks at the
 * end of the settling time: the bank within 2 deg, the sideslip reached within 10 % (the
 * proportional loop's offset), and the heading steady (its mean rate over the last 10 s below
 * 0.05 deg/s: a rudder that cannot hold the sideslip lets the aircraft turn, where yaw damping
 * would make up the moment). */
#include <math.h>

#include "manoeuvre_types.h"

#define DEG (M_PI / 180.0)
#define KT (1852.0 / 3600.0)

static const double crosswind = 30 * KT, bank_limit = 2 * DEG, sideslip_tolerance = 0.10;
/* a steady heading: the heading's mean rate over the last 10 s below 0.05 deg/s */
static const double heading_window = 10.0, heading_rate_limit = 0.05 * DEG;

static hq_status plan(const hq_manoeuvre_setup *c, hq_manoeuvre_plan *p, hq_diag *d)
{
  double cas = hq_manoeuvre_cas(c->x0);
  if (!(cas > crosswind))
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "steady-heading sideslip: the calibrated airspeed %.4g m/s is not above "
                       "the 30 kt crosswind", cas);
  double beta = asin(crosswind / cas);
  hq_status s;
  if ((s = hq_manoeuvre_add_loop(c, HQ_PILOT_SIDESLIP, c->x0[HQ_X_BETA], &p->pilot, d)) ||
      (s = hq_manoeuvre_add_loop(c, HQ_PILOT_BANK, c->x0[HQ_X_PHI], &p->pilot, d)) ||
      (s = hq_manoeuvre_hold_path_and_speed(c, hq_manoeuvre_gamma(c->x0), &p->pilot, d)))
    return s;
  p->pilot.loop[0].change = (hq_sim_input){.shape = HQ_SIM_RAMP, .start = 1, .amplitude = beta - c->x0[HQ_X_BETA], .width = 2};
  p->pilot.loop[1].heading_gain = c->set->heading_gain;
  p->t_end = c->set->settle;
  p->param[0] = beta;
  return HQ_OK;
}

static void check(const hq_manoeuvre_setup *c, const hq_manoeuvre_plan *p, const hq_sim_history *h,
                  hq_manoeuvre_result *r)
{
  (void)c;
  const double *t = hq_manoeuvre_column(h, "time"), *phi = hq_manoeuvre_column(h, "phi");
  const double *beta = hq_manoeuvre_column(h, "beta");
  size_t n = h->n;
  if (!n) return;
  double te = t[n - 1], ph = phi[n - 1], b = beta[n - 1], want = p->param[0];
  hq_manoeuvre_add_check(r, "bank held", "deg", ph, bank_limit, bank_limit - fabs(ph), te);
  double tol = sideslip_tolerance * fabs(want);
  hq_manoeuvre_add_check(r, "sideslip reached", "deg", b, want, tol - fabs(b - want), te);
  const double *psi = hq_manoeuvre_column(h, "psi");
  size_t i0 = n - 1;
  while (i0 > 0 && t[i0] > te - heading_window) i0--;
  double rate = t[n - 1] > t[i0] ? (psi[n - 1] - psi[i0]) / (t[n - 1] - t[i0]) : 0;
  hq_manoeuvre_add_check(r, "heading steady", "deg", rate, heading_rate_limit, heading_rate_limit - fabs(rate), te);
}

const hq_manoeuvre_type hq_manoeuvre_steady_heading_sideslip = {
  "steady-heading-sideslip",
  "hold the heading (steady: 0.05 deg/s) at beta = asin(30 kt / V_CAS) (within 10 %) with the bank within +-2 deg by the ailerons",
  "EASA CS-25.177; spec/method.md section 6 (Asaro et al. 2025)",
  "rudder, aileron",
  plan,
  check,
};
