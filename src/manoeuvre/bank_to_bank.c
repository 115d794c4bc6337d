/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Bank-to-bank: roll from -30 deg to +30 deg of bank in 7 s or less, the flight path within
 * 0 to 5 deg (spec/method.md section 6; MIL-STD-1797A roll performance). The pilot banks to
 * -30 deg over 2 s from t = 1 s, holds it to t = 10 s, then commands +30 deg; the sideslip is
 * held at zero with the rudder, the flight path at 2.5 deg (the middle of its band) with the
 * elevator and the speed with the throttle. The time counts from the reversal to the first
 * sample within 1 deg of +30 deg (a proportional-derivative loop approaches its reference). */
#include <math.h>

#include "manoeuvre_types.h"

#define DEG (M_PI / 180.0)

static const double bank = 30 * DEG, reach = 1 * DEG, time_limit = 7.0, path_lo = 0, path_hi = 5 * DEG;
static const double t_reverse = 10.0, t_after = 10.0;

static hq_status plan(const hq_manoeuvre_setup *c, hq_manoeuvre_plan *p, hq_diag *d)
{
  hq_status s;
  double phi0 = c->x0[HQ_X_PHI];
  if ((s = hq_manoeuvre_add_loop(c, HQ_PILOT_BANK, 0, &p->pilot, d)) ||
      (s = hq_manoeuvre_add_loop(c, HQ_PILOT_SIDESLIP, 0, &p->pilot, d)) ||
      (s = hq_manoeuvre_hold_path_and_speed(c, 0, &p->pilot, d)))
    return s;
  /* the bank reference: from the trim's to -30 deg, held, then +30 deg at the reversal */
  static const double tt[] = {0, 1, 3, t_reverse, t_reverse + 1e-6};
  const double vv[] = {phi0, phi0, -bank, -bank, bank};
  for (int i = 0; i < 5; i++) p->table_t[i] = tt[i], p->table_v[i] = vv[i];
  p->pilot.loop[0].change = (hq_sim_input){.shape = HQ_SIM_TABLE, .npoints = 5, .t = p->table_t, .v = p->table_v};
  /* the flight path to the middle of its band over 3 s */
  double g0 = hq_manoeuvre_gamma(c->x0);
  p->pilot.loop[2].reference = g0;
  p->pilot.loop[2].change = (hq_sim_input){.shape = HQ_SIM_RAMP, .start = 0, .amplitude = 0.5 * (path_lo + path_hi) - g0, .width = 3};
  p->t_end = t_reverse + t_after;
  return HQ_OK;
}

static void check(const hq_manoeuvre_setup *c, const hq_manoeuvre_plan *p, const hq_sim_history *h,
                  hq_manoeuvre_result *r)
{
  (void)c;
  (void)p;
  const double *t = hq_manoeuvre_column(h, "time"), *phi = hq_manoeuvre_column(h, "phi");
  const double *gamma = hq_manoeuvre_column(h, "gamma");
  double reached = NAN, g_worst = 0, g_t = 0, g_margin = INFINITY, g_first = NAN;
  for (size_t i = 0; i < h->n; i++) {
    if (isnan(reached) && t[i] >= t_reverse && phi[i] >= bank - reach) reached = t[i];
    if (t[i] < 3.0) continue; /* the path is being set */
    double m = fmin(gamma[i] - path_lo, path_hi - gamma[i]);
    if (m < 0 && isnan(g_first)) g_first = t[i];
    if (m < g_margin) g_margin = m, g_worst = gamma[i], g_t = t[i];
  }
  if (!isnan(g_first)) g_t = g_first; /* a violation is dated by its start */
  double dt = isnan(reached) ? INFINITY : reached - t_reverse;
  hq_manoeuvre_add_check(r, "time -30 to +30 deg", "s", dt, time_limit, time_limit - dt,
                         isnan(reached) ? t[h->n - 1] : reached);
  hq_manoeuvre_add_check(r, "flight path in 0-5 deg", "deg", g_worst, g_worst < 0.5 * (path_lo + path_hi) ? path_lo : path_hi,
                         g_margin, g_t);
}

const hq_manoeuvre_type hq_manoeuvre_bank_to_bank = {
  "bank-to-bank",
  "roll from -30 deg to +30 deg bank in 7 s or less, the flight path within 0 to 5 deg",
  "MIL-STD-1797A 4.5.8.1; spec/method.md section 6 (Asaro et al. 2025)",
  "aileron",
  plan,
  check,
  0,
};
