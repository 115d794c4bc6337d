/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One engine inoperative: the engine of the settings (the first by
 * default) fails at t = 1 s; the pilot compensates its yawing moment holding the sideslip at zero
 * within +-2 deg with the rudder and the wings level (within 2 deg) with the ailerons, at a steady
 * heading (spec/method.md section 6; EASA CS-25.147, 25.149). Flown and checked as the
 * steady-heading family does (steady_heading.c). */
#include <math.h>

#include "manoeuvre_types.h"

#define DEG (M_PI / 180.0)

static hq_status plan(const hq_manoeuvre_setup *c, hq_manoeuvre_plan *p, hq_diag *d)
{
  double beta = 0;
  
  return hq_manoeuvre_steady_heading_plan(c, beta, 0, 2 * DEG, 1, p, d);
}

static void check(const hq_manoeuvre_setup *c, const hq_manoeuvre_plan *p, const hq_sim_history *h,
                  hq_manoeuvre_result *r)
{
  (void)c;
  hq_manoeuvre_steady_heading_check(p, h, r);
}

const hq_manoeuvre_type hq_manoeuvre_one_engine_inoperative = {
  "one-engine-inoperative",
  "an engine fails: its yawing moment compensated, the sideslip held within +-2 deg "
  "by the rudder, the wings level (2 deg) by the ailerons, a steady heading",
  "EASA CS-25.147, 25.149; spec/method.md section 6 (Asaro et al. 2025)",
  "rudder, aileron",
  plan,
  check,
  0,
};
