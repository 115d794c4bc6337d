/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The manoeuvres of the library, one per file (private to src/manoeuvre). */
#ifndef HQKIT_MANOEUVRE_TYPES_H
#define HQKIT_MANOEUVRE_TYPES_H

#include "hqkit/manoeuvre.h"

extern const hq_manoeuvre_type hq_manoeuvre_trim_margin;
extern const hq_manoeuvre_type hq_manoeuvre_steady_heading_sideslip;
extern const hq_manoeuvre_type hq_manoeuvre_bank_to_bank;
extern const hq_manoeuvre_type hq_manoeuvre_coordinated_turn;
extern const hq_manoeuvre_type hq_manoeuvre_one_engine_inoperative;
extern const hq_manoeuvre_type hq_manoeuvre_one_engine_inoperative_crosswind;
extern const hq_manoeuvre_type hq_manoeuvre_pull_up;
extern const hq_manoeuvre_type hq_manoeuvre_push_over;
extern const hq_manoeuvre_type hq_manoeuvre_approach_pull_up;
extern const hq_manoeuvre_type hq_manoeuvre_approach_push_over;
extern const hq_manoeuvre_type hq_manoeuvre_take_off_rotation;

/* The symmetric family (symmetric.c): the pitch input's loop on v (HQ_PILOT_LOAD_FACTOR, g, or
 * HQ_PILOT_PITCH_RATE, rad/s) from the trim's value to target over ramp s from t = 1 s, held for
 * hold s, the speed held with the throttle; the check: the value reaches target. */
hq_status hq_manoeuvre_symmetric_plan(const hq_manoeuvre_setup *c, hq_pilot_variable v, double target, double ramp,
                                      double hold, hq_manoeuvre_plan *p, hq_diag *d);
void hq_manoeuvre_symmetric_check(const hq_manoeuvre_setup *c, const hq_manoeuvre_plan *p, const hq_sim_history *h,
                                  hq_manoeuvre_result *r);

/* The steady-heading family (steady_heading.c): the crosswind's sideslip asin(30 kt / V_CAS);
 * the plan (sideslip beta held within tol_rel |beta| + tol_abs, the start's heading, path and
 * speed; the settings' engine failing at 1 s when engine_fails); the checks. */
hq_status hq_manoeuvre_crosswind_sideslip(const hq_manoeuvre_setup *c, double *beta, hq_diag *d);
hq_status hq_manoeuvre_steady_heading_plan(const hq_manoeuvre_setup *c, double beta, double tol_rel, double tol_abs,
                                           int engine_fails, hq_manoeuvre_plan *p, hq_diag *d);
void hq_manoeuvre_steady_heading_check(const hq_manoeuvre_plan *p, const hq_sim_history *h, hq_manoeuvre_result *r);

/* The loops of a steady run: the flight path and the airspeed held at the trim's, with the
 * settings' pitch and thrust inputs and gains (what makes a run settle at a static trim). */
hq_status hq_manoeuvre_hold_path_and_speed(const hq_manoeuvre_setup *c, double gamma, hq_pilot_settings *p,
                                           hq_diag *d);
/* Add a loop with the settings' input and gains for its variable. */
hq_status hq_manoeuvre_add_loop(const hq_manoeuvre_setup *c, hq_pilot_variable v, double reference,
                                hq_pilot_settings *p, hq_diag *d);

/* The samples of a history column, or NULL (the runner's histories always have the state and
 * effector ones). */
const double *hq_manoeuvre_column(const hq_sim_history *h, const char *name);

#endif
