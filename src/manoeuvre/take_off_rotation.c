/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Take-off rotation: a pitch rate of 3 deg/s at the rotation speed (1.2 V_stall; the condition gives the mass case, MTOW in the method) in free air, as the method flies it: no ground, no gear, rotation about the CG rather than the main wheels, so it needs less pitching moment than a rotation on the runway. The pitch-rate loop's reference over 0.5 s, 3 s more; the check: q reaches 3 deg/s. */
#include <math.h>

#include "manoeuvre_types.h"

#define DEG (M_PI / 180.0)

static hq_status plan(const hq_manoeuvre_setup *c, hq_manoeuvre_plan *p, hq_diag *d)
{
  return hq_manoeuvre_symmetric_plan(c, HQ_PILOT_PITCH_RATE, 3 * DEG, 0.5, 3.0, p, d);
}

const hq_manoeuvre_type hq_manoeuvre_take_off_rotation = {
  "take-off-rotation",
  "pitch rate of 3 deg/s at the rotation speed 1.2 V_stall (fly it at MTOW), in free air",
  "spec/method.md section 6 (Asaro et al. 2025), flown in free air as the method does",
  "elevator",
  plan,
  hq_manoeuvre_symmetric_check,
  1.2,
};
