/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Pull-up at the approach speed (1.23 V_stall, the lowest trimmable speed): 1.3 g reached. */
#include "manoeuvre_types.h"

static hq_status plan(const hq_manoeuvre_setup *c, hq_manoeuvre_plan *p, hq_diag *d)
{
  return hq_manoeuvre_symmetric_plan(c, HQ_PILOT_LOAD_FACTOR, 1.3, 1.0, 8.0, p, d);
}

const hq_manoeuvre_type hq_manoeuvre_approach_pull_up = {
  "approach-pull-up",
  "pull up to 1.3 g (body nz) at the approach speed 1.23 V_stall",
  "spec/method.md section 6 (Asaro et al. 2025)",
  "elevator",
  plan,
  hq_manoeuvre_symmetric_check,
  1.23,
};
