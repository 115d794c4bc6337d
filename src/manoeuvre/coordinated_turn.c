/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Coordinated turn (the layout's verification with every surface at once): the bank held within
 * 40 to 45 deg for 10 s at constant speed, the sideslip near zero, the flight path within 0 to
 * 5 deg (spec/method.md section 6). The pilot rolls to 42.5 deg (the middle of the band) at
 * 5 deg/s from t = 1 s, keeps the sideslip at zero with the rudder, the flight path at 1 deg with
 * the elevator and the speed with the throttle (with the settings' integral, ki_speed: the turn's
 * extra drag would leave a proportional loop below the speed); the checks cover the 10 s from
 * 5 s after the bank is reached. "Near zero" for the sideslip is taken as within 1 deg and
 * "constant speed" as within 2 % of the trim's (the requirement gives no numbers).
 *
 * Why this entry and this path (measured on the Flying-V, analyses/flying-v-authority.yaml):
 * the requirement states the held turn, not how it is entered; rolled in over 3 s, the roll at
 * full aileron built a sideslip of 6-8 deg that the rudder on its stop could not stop and that
 * was still there at the checks' start 2 s later. At the band's middle, 2.5 deg, the climb in
 * the turn at M 0.6-0.85 needs more than full thrust and the speed falls out of its band; at
 * 1 deg (1 deg inside the band) it holds. */
#include <math.h>

#include "manoeuvre_types.h"

#define DEG (M_PI / 180.0)

static const double bank_lo = 40 * DEG, bank_hi = 45 * DEG, beta_max = 1 * DEG, path_lo = 0, path_hi = 5 * DEG;
static const double path_held = 1 * DEG, hold = 10.0, speed_band = 0.02;
static const double t_entry = 1.0, entry_rate = 5 * DEG, settle = 5.0;

static hq_status plan(const hq_manoeuvre_setup *c, hq_manoeuvre_plan *p, hq_diag *d)
{
  hq_status s;
  double phi0 = c->x0[HQ_X_PHI], g0 = hq_manoeuvre_gamma(c->x0);
  if ((s = hq_manoeuvre_add_loop(c, HQ_PILOT_BANK, phi0, &p->pilot, d)) ||
      (s = hq_manoeuvre_add_loop(c, HQ_PILOT_SIDESLIP, 0, &p->pilot, d)) ||
      (s = hq_manoeuvre_hold_path_and_speed(c, g0, &p->pilot, d)))
    return s;
  double amp = 0.5 * (bank_lo + bank_hi) - phi0, width = fmax(fabs(amp) / entry_rate, 1.0);
  p->pilot.loop[0].change = (hq_sim_input){.shape = HQ_SIM_RAMP, .start = t_entry, .amplitude = amp, .width = width};
  p->pilot.loop[2].change = (hq_sim_input){.shape = HQ_SIM_RAMP, .start = 0, .amplitude = path_held - g0, .width = 3};
  p->pilot.loop[3].ki = c->set->ki_speed;
  p->param[0] = t_entry + width + settle; /* the hold's start */
  p->t_end = p->param[0] + hold;
  return HQ_OK;
}

/* The worst margin of a signal to a band over the hold from t_hold, dated by its first violation. */
static void band_check(hq_manoeuvre_result *r, double t_hold, const char *name, const char *unit, const double *t,
                       const double *v, size_t n, double lo, double hi)
{
  double worst = INFINITY, value = 0, when = t_hold, first = NAN;
  for (size_t i = 0; i < n; i++) {
    if (t[i] < t_hold - 1e-9) continue;
    double m = fmin(v[i] - lo, hi - v[i]);
    if (m < 0 && isnan(first)) first = t[i];
    if (m < worst) worst = m, value = v[i], when = t[i];
  }
  hq_manoeuvre_add_check(r, name, unit, value, value < 0.5 * (lo + hi) ? lo : hi, worst, isnan(first) ? when : first);
}

static void check(const hq_manoeuvre_setup *c, const hq_manoeuvre_plan *p, const hq_sim_history *h,
                  hq_manoeuvre_result *r)
{
  const double *t = hq_manoeuvre_column(h, "time"), t0 = p->param[0];
  double v0 = c->x0[HQ_X_VT];
  band_check(r, t0, "bank in 40-45 deg", "deg", t, hq_manoeuvre_column(h, "phi"), h->n, bank_lo, bank_hi);
  band_check(r, t0, "sideslip near zero", "deg", t, hq_manoeuvre_column(h, "beta"), h->n, -beta_max, beta_max);
  band_check(r, t0, "flight path in 0-5 deg", "deg", t, hq_manoeuvre_column(h, "gamma"), h->n, path_lo, path_hi);
  band_check(r, t0, "speed constant", "m/s", t, hq_manoeuvre_column(h, "VT"), h->n, (1 - speed_band) * v0,
             (1 + speed_band) * v0);
}

const hq_manoeuvre_type hq_manoeuvre_coordinated_turn = {
  "coordinated-turn",
  "bank held within 40-45 deg for 10 s at constant speed (2 %), sideslip near zero (1 deg), flight path within 0-5 deg",
  "spec/method.md section 6 (Asaro et al. 2025): the layout's verification",
  "all",
  plan,
  check,
  0,
};
