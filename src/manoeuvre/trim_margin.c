/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Longitudinal trim within a margin: the trim's pitch surfaces at most 20 deg from neutral,
 * leaving the rest of their travel for manoeuvring (spec/method.md section 6). No run: the
 * check reads the trim. The pitch surfaces are those the pitch input drives. */
#include <math.h>

#include "manoeuvre_types.h"

#define DEG (M_PI / 180.0)

static const double margin_deflection = 20 * DEG; /* method.md section 6 */

static hq_status plan(const hq_manoeuvre_setup *c, hq_manoeuvre_plan *p, hq_diag *d)
{
  int k = hq_model_input(c->ac->model, c->set->pitch);
  if (k < 0)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "trim margin: model '%s' has no pitch input '%s'", c->ac->model->name,
                       c->set->pitch);
  p->t_end = 0;
  p->param[0] = k;
  return HQ_OK;
}

static void check(const hq_manoeuvre_setup *c, const hq_manoeuvre_plan *p, const hq_sim_history *h,
                  hq_manoeuvre_result *r)
{
  (void)h;
  const hq_aircraft *ac = c->ac;
  double gain[HQ_AC_MAX_EFFECTORS][HQ_AC_MAX_INPUTS], cmd[HQ_AC_MAX_EFFECTORS];
  hq_control_gains(ac, gain);
  hq_control_effector_commands(ac, c->u0, c->x0, cmd);
  int k = (int)p->param[0];
  double worst = 0;
  for (int e = 0; e < ac->model->neffectors; e++) {
    r->max_deflection[e] = cmd[e];
    if (gain[e][k] != 0 && fabs(cmd[e]) > fabs(worst)) worst = cmd[e];
  }
  hq_manoeuvre_add_check(r, "pitch surfaces at trim", "deg", worst, margin_deflection, margin_deflection - fabs(worst), 0);
}

const hq_manoeuvre_type hq_manoeuvre_trim_margin = {
  "trim-margin",
  "trimmed with the elevator / elevons within 20 deg (the rest of the travel left for manoeuvring)",
  "spec/method.md section 6 (Asaro et al. 2025)",
  "elevator",
  plan,
  check,
  0,
};
