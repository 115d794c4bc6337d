/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Engine thrust laws and engine dynamics. */
#include <math.h>

#include "hqkit/model.h"

/* Stevens & Lewis F-16 engine (their TGEAR, PDOT, RTAU and THRUST routines; README of the
 * reference data): throttle gearing, power lag, and thrust from idle/mil/max tables. */
static const struct {
  double gear_knee, gear_low, gear_high_a, gear_high_b;  /* cpow = 64.94 t (t <= 0.77), 217.38 t - 117.38 */
  double mil_power, fast_rate, afterburner_target, mil_target;
  double rtau_dp_low, rtau_dp_high, rtau_slow, rtau_a, rtau_b;
} f16 = {0.77, 64.94, 217.38, 117.38, 50.0, 5.0, 60.0, 40.0, 25.0, 50.0, 0.1, 1.9, 0.036};

static double f16_commanded_power(double throttle)
{
  return throttle <= f16.gear_knee ? f16.gear_low * throttle : f16.gear_high_a * throttle - f16.gear_high_b;
}

static double rtau(double dp)
{
  if (dp <= f16.rtau_dp_low) return 1.0;
  if (dp >= f16.rtau_dp_high) return f16.rtau_slow;
  return f16.rtau_a - f16.rtau_b * dp;
}

static double f16_power_rate(double power, double cpow)
{
  double p2, inv_tau;
  if (cpow >= f16.mil_power) {
    if (power >= f16.mil_power) { p2 = cpow; inv_tau = f16.fast_rate; }
    else { p2 = f16.afterburner_target; inv_tau = rtau(p2 - power); }
  } else {
    if (power >= f16.mil_power) { p2 = f16.mil_target; inv_tau = f16.fast_rate; }
    else { p2 = cpow; inv_tau = rtau(p2 - power); }
  }
  return inv_tau * (p2 - power);
}

static double table2(const hq_model *m, int t, double mach, double alt, unsigned *range)
{
  double x[2] = {mach, alt}, y = 0;
  unsigned flags = 0;
  /* thrust tables are declared with inputs [mach, altitude]; an "error" range policy is
   * reported through the flags and the value then held at 0 */
  if (hq_table_eval(m->tables[t].table, x, &y, &flags)) y = 0;
  if (range) *range |= flags;
  return y;
}

/* The idle, mil and max tables on one grid (en->thrust_shared_bp, set at load): (mach, altitude)
 * located once; the values are those hq_table_eval gives. 0 when either lies outside the
 * breakpoints: the caller then looks each table up on its own (range flags, policies). */
static int thrust_tables_shared(const hq_model *m, const hq_engine *en, const hq_air *air, double *idle,
                                double *mil, double *top)
{
  const hq_table *ti = m->tables[en->t_idle].table;
  const double *b0 = ti->bp[0], *b1 = ti->bp[1];
  int n0 = ti->n[0], n1 = ti->n[1];
  double x0 = air->mach, x1 = air->altitude;
  if (!(x0 >= b0[0] && x0 <= b0[n0 - 1]) || !(x1 >= b1[0] && x1 <= b1[n1 - 1])) return 0;
  int i0 = hq_table_find_cell(b0, n0, ti->uniform[0], ti->inv_h[0], x0);
  int i1 = hq_table_find_cell(b1, n1, ti->uniform[1], ti->inv_h[1], x1);
  double f0 = hq_table_frac(b0, i0, x0), f1 = hq_table_frac(b1, i1, x1);
  long s0 = n1, k = i0 * s0 + i1;
  *idle = hq_table_lerp2(ti->values + k, s0, f0, f1);
  *mil = hq_table_lerp2(m->tables[en->t_mil].table->values + k, s0, f0, f1);
  *top = en->t_max >= 0 ? hq_table_lerp2(m->tables[en->t_max].table->values + k, s0, f0, f1) : *mil;
  return 1;
}

double hq_engine_thrust(const hq_model *m, int e, double state, const hq_air *air, unsigned *range)
{
  const hq_engine *en = &m->engines[e];
  if (en->thrust_model == HQ_THRUST_LAPSE) {
    /* state: throttle fraction 0..1 of maximum thrust; p_t isentropic total pressure */
    double M = air->mach;
    double pt = air->pressure * pow(1.0 + 0.2 * M * M, 3.5);
    double tmax = en->t_sls * (pt / 101325.0) * (1.0 - (en->lapse_a + en->lapse_b * en->bpr) * M);
    return state * tmax;
  }
  double idle, mil, top;
  if (!en->thrust_shared_bp || !thrust_tables_shared(m, en, air, &idle, &mil, &top)) {
    idle = table2(m, en->t_idle, air->mach, air->altitude, range);
    mil = table2(m, en->t_mil, air->mach, air->altitude, range);
    top = en->t_max >= 0 ? table2(m, en->t_max, air->mach, air->altitude, range) : mil;
  }
  if (en->f16_throttle_law) {
    if (state < f16.mil_power) return idle + (mil - idle) * state / f16.mil_power;
    return mil + (top - mil) * (state - f16.mil_power) / f16.mil_power;
  }
  return idle + (top - idle) * state;
}

double hq_engine_steady_state(const hq_model *m, int e, double throttle)
{
  const hq_engine *en = &m->engines[e];
  return en->f16_throttle_law ? f16_commanded_power(throttle) : throttle;
}

double hq_engine_state_rate(const hq_model *m, int e, double state, double throttle)
{
  const hq_engine *en = &m->engines[e];
  switch (en->dynamics) {
  case HQ_ENGINE_F16_POWER: return f16_power_rate(state, f16_commanded_power(throttle));
  case HQ_ENGINE_FIRST_ORDER: return (throttle - state) / en->tau;
  default: return 0.0;
  }
}
