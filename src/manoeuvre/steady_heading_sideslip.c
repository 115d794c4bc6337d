/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Steady-heading sideslip: hold the heading at beta = asin(30 kt / V_CAS) (a 30 kt crosswind)
 * with the bank held within +-2 deg by the ailerons (spec/method.md section 6; EASA CS-25.177);
 * flown and checked as the steady-heading family does (steady_heading.c), the sideslip reached
 * within 10 % (the pilot's proportional offset). */
#include "manoeuvre_types.h"

static hq_status plan(const hq_manoeuvre_setup *c, hq_manoeuvre_plan *p, hq_diag *d)
{
  double beta;
  hq_status s = hq_manoeuvre_crosswind_sideslip(c, &beta, d);
  return s ? s : hq_manoeuvre_steady_heading_plan(c, beta, 0.10, 0, 0, p, d);
}

static void check(const hq_manoeuvre_setup *c, const hq_manoeuvre_plan *p, const hq_sim_history *h,
                  hq_manoeuvre_result *r)
{
  (void)c;
  hq_manoeuvre_steady_heading_check(p, h, r);
}

const hq_manoeuvre_type hq_manoeuvre_steady_heading_sideslip = {
  "steady-heading-sideslip",
  "hold a steady heading (0.05 deg/s) at beta = asin(30 kt / V_CAS) (within 10 %) with the bank within +-2 deg by the "
  "ailerons",
  "EASA CS-25.177; spec/method.md section 6 (Asaro et al. 2025)",
  "rudder, aileron",
  plan,
  check,
  0,
};
