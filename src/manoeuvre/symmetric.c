/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The symmetric family (pull-up, push-over and their approach-speed forms; the take-off
 * rotation): the method flies pitch on direct law, so the pilot is the one who pulls; here a
 * proportional-integral loop on the pitch input takes the load factor of the motion (or the
 * pitch rate) from the trim's to the required value over a ramp from t = 1 s and holds it, the
 * throttle holds the trim's speed (the static pull-up trim's speed is the condition's), wings
 * level on direct law. The check: the body load factor nz (or the pitch rate) reaches the
 * requirement within the run, with the pitch input inside its stops (a pitch input on its stop
 * that cannot pull further fails). The loop's integral is of nz itself, so a run that reaches
 * the requirement does so at the load factor an accelerometer reads. A sustained pull-up climbs
 * and slows, so the run is short: the requirement is a capability to reach, not a steady state
 * (the static pull-up trim is that steady state at the instant the path is level). */
#include <math.h>
#include <string.h>

#include "manoeuvre_types.h"

#define DEG (M_PI / 180.0)

static const double t_start = 1.0;

hq_status hq_manoeuvre_symmetric_plan(const hq_manoeuvre_setup *c, hq_pilot_variable v, double target, double ramp,
                                      double hold, hq_manoeuvre_plan *p, hq_diag *d)
{
  double g = c->ac->model->gravity;
  double y0 = v == HQ_PILOT_LOAD_FACTOR ? hq_manoeuvre_load_factor(c->x0, g) : c->x0[HQ_X_Q];
  hq_status s;
  if ((s = hq_manoeuvre_add_loop(c, v, y0, &p->pilot, d)) ||
      (s = hq_manoeuvre_add_loop(c, HQ_PILOT_AIRSPEED, c->x0[HQ_X_VT], &p->pilot, d)))
    return s;
  p->pilot.loop[0].change = (hq_sim_input){.shape = HQ_SIM_RAMP, .start = t_start, .amplitude = target - y0, .width = ramp};
  p->t_end = t_start + ramp + hold;
  p->param[0] = target;
  p->param[3] = v;
  p->param[4] = target >= y0 ? 1 : -1; /* the way it is pulled */
  return HQ_OK;
}

void hq_manoeuvre_symmetric_check(const hq_manoeuvre_setup *c, const hq_manoeuvre_plan *p, const hq_sim_history *h,
                                  hq_manoeuvre_result *r)
{
  (void)c;
  int load = (hq_pilot_variable)p->param[3] == HQ_PILOT_LOAD_FACTOR;
  const double *t = hq_manoeuvre_column(h, "time"), *y = hq_manoeuvre_column(h, load ? "nz" : "q");
  size_t n = h->n;
  if (!n || !y) return;
  double target = p->param[0], way = p->param[4], best = y[0], reached = NAN;
  for (size_t i = 0; i < n; i++) {
    if (way * y[i] > way * best) best = y[i];
    if (isnan(reached) && way * (y[i] - target) >= 0) reached = t[i];
  }
  hq_manoeuvre_add_check(r, load ? "load factor reached" : "pitch rate reached", load ? "g" : "deg/s", best, target,
                         way * (best - target), isnan(reached) ? t[n - 1] : reached);
}

double hq_manoeuvre_symmetric_reached(const hq_manoeuvre_result *r)
{
  for (int i = 0; i < r->nchecks; i++)
    if ((strcmp(r->check[i].name, "load factor reached") == 0 || strcmp(r->check[i].name, "pitch rate reached") == 0) &&
        r->check[i].met)
      return r->check[i].time;
  return NAN;
}
