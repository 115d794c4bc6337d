/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Coordinated turn (the layout's verification with every surface at once): the bank held within
 * 40 to 45 deg for 10 s at constant speed, the sideslip near zero, the flight path within 0 to
 * 5 deg (spec/method.md section 6). The pilot rolls to 42.5 deg (the middle of the band) over 3 s
 * from t = 1 s, keeps the sideslip at zero with the rudder, the flight path at 2.5 deg with the
 * elevator and the speed with the throttle; the checks cover the 10 s from t = 6 s. "Near zero"
 * for the sideslip is taken as within 1 deg and "constant speed" as within 2 % of the trim's
 * (the requirement gives no numbers). */
#include <math.h>

#include "manoeuvre_types.h"

#define DEG (M_PI / 180.0)

static const double bank_lo = 40 * DEG, bank_hi = 45 * DEG, beta_max = 1 * DEG, path_lo = 0, path_hi = 5 * DEG;
static const double t_hold = 6.0, hold = 10.0, speed_band = 0.02;

static hq_status plan(const hq_manoeuvre_setup *c, hq_manoeuvre_plan *p, hq_diag *d)
{
  hq_status s;
  double phi0 = c->x0[HQ_X_PHI], g0 = hq_manoeuvre_gamma(c->x0);
  if ((s = hq_manoeuvre_add_loop(c, HQ_PILOT_BANK, phi0, &p->pilot, d)) ||
      (s = hq_manoeuvre_add_loop(c, HQ_PILOT_SIDESLIP, 0, &p->pilot, d)) ||
      (s = hq_manoeuvre_hold_path_and_speed(c, g0, &p->pilot, d)))
    return s;
  p->pilot.loop[0].change = (hq_sim_input){.shape = HQ_SIM_RAMP, .start = 1, .amplitude = 0.5 * (bank_lo + bank_hi) - phi0, .width = 3};
  p->pilot.loop[2].change = (hq_sim_input){.shape = HQ_SIM_RAMP, .start = 0, .amplitude = 0.5 * (path_lo + path_hi) - g0, .width = 3};
  p->t_end = t_hold + hold;
  return HQ_OK;
}

/* The worst margin of a signal to a band over the hold, dated by its first violation. */
static void band_check(hq_manoeuvre_result *r, const char *name, const char *unit, const double *t, const double *v,
                       size_t n, double lo, double hi)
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
  (void)p;
  const double *t = hq_manoeuvre_column(h, "time");
  double v0 = c->x0[HQ_X_VT];
  band_check(r, "bank in 40-45 deg", "deg", t, hq_manoeuvre_column(h, "phi"), h->n, bank_lo, bank_hi);
  band_check(r, "sideslip near zero", "deg", t, hq_manoeuvre_column(h, "beta"), h->n, -beta_max, beta_max);
  band_check(r, "flight path in 0-5 deg", "deg", t, hq_manoeuvre_column(h, "gamma"), h->n, path_lo, path_hi);
  band_check(r, "speed constant", "m/s", t, hq_manoeuvre_column(h, "VT"), h->n, (1 - speed_band) * v0, (1 + speed_band) * v0);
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
