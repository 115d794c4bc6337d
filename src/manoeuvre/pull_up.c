/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Pull-up: 1.5 g reached at the condition's speed (the load-factor loop's reference over 1 s, 8 s more). */
#include "manoeuvre_types.h"

static hq_status plan(const hq_manoeuvre_setup *c, hq_manoeuvre_plan *p, hq_diag *d)
{
  return hq_manoeuvre_symmetric_plan(c, HQ_PILOT_LOAD_FACTOR, 1.5, 1.0, 8.0, p, d);
}

const hq_manoeuvre_type hq_manoeuvre_pull_up = {
  "pull-up",
  "pull up to 1.5 g (body nz) at the condition's speed",
  "spec/method.md section 6 (Asaro et al. 2025)",
  "elevator",
  plan,
  hq_manoeuvre_symmetric_check,
  0,
};
