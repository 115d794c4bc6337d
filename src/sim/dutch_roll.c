/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Dutch-roll check of spec/method.md section 7: from the trim, fly straight for a settling
 * time, rudder doublet, free response (direct law: nothing but the doublet moves a control). */
#include <math.h>
#include <string.h>

#include "hqkit/sim.h"

/* Defaults of spec/method.md section 7: 10 s of level flight, +-30 deg rudder doublet, free
 * response to 300 s. The doublet's half width is not given there: 1 s per half, near half the
 * Dutch-roll period of fighters and transports (1.5-6 s), so the doublet excites the mode. */
static const struct { double settle, amplitude_deg, width, t_end, dt; } dr_default = {10.0, 30.0, 1.0, 300.0, 0.01};

void hq_sim_dutch_roll_options_default(hq_sim_dutch_roll_options *o)
{
  memset(o, 0, sizeof *o);
  snprintf(o->rudder, sizeof o->rudder, "rudder");
  o->settle = dr_default.settle;
  o->amplitude = dr_default.amplitude_deg * M_PI / 180.0;
  o->width = dr_default.width;
  o->t_end = dr_default.t_end;
  o->dt = dr_default.dt;
  o->decimation = 1;
}

hq_status hq_sim_dutch_roll_add(hq_sim *s, const hq_sim_dutch_roll_options *o, hq_diag *d)
{
  hq_sim_dutch_roll_options def;
  if (!o) {
    hq_sim_dutch_roll_options_default(&def);
    o = &def;
  }
  int rudder = hq_model_input(hq_sim_get_aircraft(s)->model, o->rudder);
  if (rudder < 0) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "Dutch-roll test: the model has no pilot input '%s'", o->rudder);
  hq_sim_input in = {.input = rudder, .shape = HQ_SIM_DOUBLET, .start = o->settle, .amplitude = o->amplitude,
                     .width = o->width};
  return hq_sim_add_input(s, &in, d);
}

hq_status hq_sim_dutch_roll(const hq_aircraft *ac, const double *x0, const double *u0,
                            const hq_sim_dutch_roll_options *o, hq_sim_history **hist, hq_sim_result *res,
                            hq_diag *d)
{
  hq_sim_dutch_roll_options def;
  if (!o) {
    hq_sim_dutch_roll_options_default(&def);
    o = &def;
  }
  *hist = NULL;
  memset(res, 0, sizeof *res);
  if (hq_model_input(ac->model, o->rudder) < 0)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "Dutch-roll test: the model has no pilot input '%s'", o->rudder);
  if (!(o->settle >= 0) || !(o->t_end > o->settle + 2 * o->width))
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0,
                       "Dutch-roll test: the end time (%g s) must come after the settling time and the doublet "
                       "(%g s + 2 x %g s)", o->t_end, o->settle, o->width);
  hq_sim_options so;
  hq_sim_options_default(&so);
  so.method = HQ_SIM_RK4;
  so.dt = o->dt;
  so.t_end = o->t_end;
  so.decimation = o->decimation;
  hq_sim *s = hq_sim_alloc(ac, &so, d);
  if (!s) return d ? d->status : HQ_EUSAGE;
  hq_status st = hq_sim_dutch_roll_add(s, o, d);
  if (!st) {
    *hist = hq_sim_history_alloc(s);
    if (!*hist) st = hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "out of memory for the Dutch-roll time history");
  }
  if (!st) st = hq_sim_run(s, x0, u0, *hist, NULL, res, d);
  hq_sim_free(s);
  return st;
}
