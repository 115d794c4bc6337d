/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The offline pilot of the sizing manoeuvres (spec/method.md section 5): proportional-
 * derivative loops that hold the bank angle and the sideslip by moving pilot inputs (the
 * ailerons, the rudder), pitch on direct law. Gains, the inputs moved and the values held are
 * data (hq_pilot_settings); the pilot is a controller in the simulator's loop
 * (hq_sim_controller_type), so its commands go through the aircraft's control path (mixing or
 * control law), actuator dynamics and position and rate limits like any pilot input.
 *
 * Each loop: u = u_s + sign (kp e - kd y'), e = reference(t) - y, with u_s the scheduled input
 * (the trim plus any input signal), the rate on the measurement (no kick when the reference
 * steps): the bank angle's rate from the Euler kinematics (exact), the others' from a first-
 * order filter of time constant tau_d, one state of the pilot's per such loop. sign (+1 or -1)
 * makes the loop stabilizing: the sign of the input's effect on the roll acceleration (bank), on
 * the sideslip (minus the yaw acceleration), on the pitch acceleration (flight path) or on the
 * speed's rate (airspeed), found at alloc from the model at the operating point. The input is kept within its range (hq_pilot_input min, max); a loop at that range is
 * saturated (hq_pilot_saturation reads it from a history). */
#ifndef HQKIT_MANOEUVRE_H
#define HQKIT_MANOEUVRE_H

#include "hqkit/sim.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HQ_PILOT_MAX_LOOPS 4

/* What a loop holds. Pitch stays on direct law in the method; the flight-path and airspeed
 * loops serve manoeuvres that must settle at a steady condition (to compare with a static
 * trim) or that the requirement states at constant speed. */
typedef enum { HQ_PILOT_BANK = 0, HQ_PILOT_SIDESLIP, HQ_PILOT_FLIGHT_PATH, HQ_PILOT_AIRSPEED, HQ_PILOT_NVARIABLES } hq_pilot_variable;

typedef struct {
  hq_pilot_variable holds;    /* the bank angle phi or the sideslip beta */
  char input[HQ_NAME_MAX];    /* the pilot input it moves ("aileron", "rudder") */
  double kp;                  /* input per unit error: rad per rad */
  double kd;                  /* input per unit rate of the measurement: rad per rad/s */
  double tau_d;               /* s, > 0: the rate's filter (not used for the bank) */
  double reference;           /* the value held from t = 0: rad, or m/s for the airspeed */
  double heading_gain;        /* bank loops: rad of bank per rad of heading error from the start's
                                 heading (a steady heading); 0: none */
  hq_sim_input change;        /* a change of the reference (step, ramp, ...; amplitude in rad);
                                 shape HQ_SIM_STEP with amplitude 0 for none (input is not used) */
} hq_pilot_loop;

typedef struct {
  int nloops;
  hq_pilot_loop loop[HQ_PILOT_MAX_LOOPS];
} hq_pilot_settings;

/* The method's gains, with errors in rad and commands in deg (Kp_phi = Kp_beta = Kd_beta =
 * 5000 deg/rad, Kd_phi = 1000 deg/(rad/s)), in SI. */
typedef struct {
  double kp_bank, kd_bank, kp_sideslip, kd_sideslip;
} hq_pilot_gains;
extern const hq_pilot_gains hq_pilot_method_gains;

/* No loop: direct law on every axis. */
void hq_pilot_settings_init(hq_pilot_settings *s);
/* Add a loop holding `holds` at `reference` with input `input`: the method's gains for bank
 * and sideslip, for flight path 1 rad/rad and 0.5 rad/(rad/s), for airspeed 0.02 per m/s and
 * 0.05 per m/s^2 (engineering defaults found on the F-16, not the method's), tau_d 0.05 s. HQ_EUSAGE when there are
 * HQ_PILOT_MAX_LOOPS already or the name is too long. */
hq_status hq_pilot_add_loop(hq_pilot_settings *s, hq_pilot_variable holds, const char *input, double reference,
                            hq_diag *d);

typedef struct hq_pilot hq_pilot;

/* Resolve the loops on aircraft ac (an input it does not have, a repeated input or variable,
 * gains or filter not finite or negative: HQ_EUSAGE) and find each loop's sign at the operating
 * point (x0, u0) (an input with no effect there: HQ_EUSAGE). */
hq_pilot *hq_pilot_alloc(const hq_aircraft *ac, const hq_pilot_settings *set, const double *x0, const double *u0,
                         hq_diag *d);
void hq_pilot_free(hq_pilot *p);
/* Put the pilot in the simulator's loop (the pilot must outlive its runs). */
hq_status hq_pilot_attach(const hq_pilot *p, hq_sim *s, hq_diag *d);
/* The sign found for loop k (+1 or -1). */
int hq_pilot_loop_sign(const hq_pilot *p, int k);
/* Seconds of the history during which loop k's input sat at its range (from the pilot input's
 * "<input>_input" column); 0 when it never did. */
double hq_pilot_saturation(const hq_pilot *p, int k, const hq_sim_history *h);

#ifdef __cplusplus
}
#endif
#endif
