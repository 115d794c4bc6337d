/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Push-over: 0.5 g reached at the condition's speed (as the pull-up). */
#include "manoeuvre_types.h"

static hq_status plan(const hq_manoeuvre_setup *c, hq_manoeuvre_plan *p, hq_diag *d)
{
  return hq_manoeuvre_symmetric_plan(c, HQ_PILOT_LOAD_FACTOR, 0.5, 1.0, 8.0, p, d);
}

const hq_manoeuvre_type hq_manoeuvre_push_over = {
  "push-over",
  "push over to 0.5 g (body nz) at the condition's speed",
  "spec/method.md section 6 (Asaro et al. 2025)",
  "elevator",
  plan,
  hq_manoeuvre_symmetric_check,
  0,
};
