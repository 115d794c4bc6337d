/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Handling-qualities criteria (MIL-F-8785C) and Level evaluation.
 *
 * Each hq_criteria_<name>() takes modal parameters in SI (rad/s, s, g/rad), the aircraft
 * Class and flight-phase Category where the criterion depends on them, and fills an
 * hq_level_result: the Level (1, 2, 3, or HQ_LEVEL_WORSE = 4 meaning "worse than Level 3"),
 * the limits that applied for Levels 1..3 and the rule that decided. A Level 4 answer is a
 * result, not an error; errors (HQ_EINPUT) are only for inputs that make no sense (NaN,
 * a non-positive frequency, an enum out of range, a criterion not defined for the Class).
 *
 * Which side of equality passes (each follows the wording of the standard):
 *   short-period damping (Table IV: min/max)        inclusive   min <= zeta <= max
 *   CAP and the Fig. 1-3 floors and boxes (figures)  inclusive   on the line passes
 *   phugoid (3.2.1.2: "at least")                    inclusive   zeta >= min, T2 >= 55 s
 *   roll-mode time constant (Table VII: maximum)     inclusive   tau_R <= max
 *   roll performance (3.3.4: "not greater than")     inclusive   t <= max
 *   spiral (3.3.1.3: "greater than")                 strict      T2 > min
 *   roll-spiral (3.3.1.4: "exceed")                  strict      zeta*wn > min
 *   Dutch roll (3.3.1.1: "shall exceed")             strict      zeta > zeta_req, wn > wn_min
 * Every limit of one criterion takes the same side. */
#ifndef HQKIT_CRITERIA_H
#define HQKIT_CRITERIA_H

#include "hqkit/core/diag.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Aircraft Class (8785C 1.3). Plain "II" is not a value: the tables split II-L and II-C. */
typedef enum {
  HQ_CLASS_I = 0,
  HQ_CLASS_II_L,  /* land-based */
  HQ_CLASS_II_C,  /* carrier-based */
  HQ_CLASS_III,
  HQ_CLASS_IV
} hq_aircraft_class;

/* Flight-phase Category (8785C 1.4). */
typedef enum { HQ_CAT_A = 0, HQ_CAT_B, HQ_CAT_C } hq_category;

/* Speed ranges of the roll-performance tables (8785C 3.3.4.1, 3.3.4.2). VL is Class IV only. */
typedef enum { HQ_SPEED_VL = 0, HQ_SPEED_L, HQ_SPEED_M, HQ_SPEED_H } hq_speed_range;

#define HQ_LEVEL_WORSE 4  /* worse than Level 3 */
#define HQ_LEVEL_TERMS 3  /* most quantities one criterion checks (CAP: CAP, wn_sp, n/alpha) */

/* One checked quantity. min/max are the limits applied at Levels 1..3, NAN where none. */
typedef struct {
  const char *name;   /* "zeta_d", "wn_d", "CAP", ... */
  const char *unit;   /* "" for dimensionless, "rad/s", "s", "g/rad", "1/(g*s^2)" */
  double value;
  double min[3];
  double max[3];
  int strict;         /* 1: the value must exceed min / stay below max; 0: equality passes */
  int level;          /* Level from this quantity alone (1..4) */
} hq_level_term;

typedef struct {
  const char *criterion;  /* "dutch-roll", "cap", ... (the CLI names) */
  int level;              /* 1, 2, 3 or HQ_LEVEL_WORSE: the worst over all terms */
  double value;           /* = term[0].value: the primary quantity */
  double min[3], max[3];  /* = term[0].min / max */
  int nterms;
  hq_level_term term[HQ_LEVEL_TERMS];
  char rule[160];         /* which rule decided, with numbers */
  char note[256];         /* caveats (waivable limit, approval-dependent relaxations), "" if none */
  const char *source;     /* document, table, page */
} hq_level_result;

/* Dutch-roll options; NULL means all zero. */
typedef struct {
  int co_ga;              /* Category A phase is air-to-air combat or ground attack (Table VI row 1, Class IV) */
  int waive_class3_wn;    /* Class III: the wn_d minimum is excepted (Table VI note **, needs approval) */
} hq_dutch_roll_options;

/* ---- names ---- */
/* "I", "II-L", "II-C", "III", "IV" (case-insensitive, surrounding blanks ignored). */
hq_status hq_criteria_parse_class(const char *text, hq_aircraft_class *cls, hq_diag *d);
/* "A", "B", "C" (case-insensitive). */
hq_status hq_criteria_parse_category(const char *text, hq_category *cat, hq_diag *d);
/* Flight-phase code of 8785C 1.4 ("CO", "PA", "CR", ...) -> Category; *co_ga = 1 for CO and GA
 * (co_ga may be NULL). */
hq_status hq_criteria_parse_phase(const char *text, hq_category *cat, int *co_ga, hq_diag *d);
/* "VL", "L", "M", "H" (case-insensitive). */
hq_status hq_criteria_parse_speed_range(const char *text, hq_speed_range *r, hq_diag *d);
const char *hq_criteria_class_name(hq_aircraft_class cls);       /* "?" if out of range */
const char *hq_criteria_category_name(hq_category cat);
const char *hq_criteria_speed_range_name(hq_speed_range r);

/* ---- longitudinal ---- */
/* Short-period damping ratio zeta_sp, Table IV. */
hq_status hq_criteria_short_period_damping(double zeta_sp, hq_category cat, hq_level_result *res,
                                           hq_diag *d);
/* Control anticipation parameter CAP = wn_sp^2 / (n/alpha), Figures 1-3 with the Cat A wn_sp
 * floors and the Cat C Class-dependent wn_sp and n/alpha boxes. wn_sp in rad/s, n_alpha in g/rad. */
hq_status hq_criteria_cap(double wn_sp, double n_alpha, hq_aircraft_class cls, hq_category cat,
                          hq_level_result *res, hq_diag *d);
/* Phugoid, 3.2.1.2: zeta_p, and for zeta_p < 0 the time to double T2 = ln2 / (-zeta_p*wn_p). */
hq_status hq_criteria_phugoid(double zeta_p, double wn_p, hq_level_result *res, hq_diag *d);

/* ---- lateral-directional ---- */
/* Roll-mode time constant tau_R in s, Table VII. tau_R < 0 (a divergent roll mode) is Level 4. */
hq_status hq_criteria_roll_mode(double tau_r, hq_aircraft_class cls, hq_category cat,
                                hq_level_result *res, hq_diag *d);
/* Spiral, Table VIII: stable != 0 passes (t2 ignored); otherwise t2 = time to double bank, s. */
hq_status hq_criteria_spiral(double t2, int stable, hq_category cat, hq_level_result *res,
                             hq_diag *d);
/* Coupled roll-spiral oscillation, 3.3.1.4: zeta_rs*wn_rs in rad/s. Not permitted in Category A
 * (Level 4). */
hq_status hq_criteria_roll_spiral(double zeta_wn_rs, hq_category cat, hq_level_result *res,
                                  hq_diag *d);
/* Dutch roll, Table VI: zeta_req = max(zeta_min, (zeta*wn)_min / wn_d), at most 0.7 for Class III;
 * (zeta*wn)_min raised when wn_d^2 |phi/beta| > 20. phi_beta = |phi/beta|_d, NAN if unknown. */
hq_status hq_criteria_dutch_roll(double wn_d, double zeta_d, double phi_beta, hq_aircraft_class cls,
                                 hq_category cat, const hq_dutch_roll_options *opt,
                                 hq_level_result *res, hq_diag *d);
/* Roll performance, time t in s to the bank-angle change of Table IXa (Class I, II: the angle
 * depends on Class and Category; speed ignored) or Table IXf (Class III: 30 deg, speed L, M, H).
 * Class IV is not implemented (HQ_EINPUT). The angle used is term[0].name ("t_30deg", ...). */
hq_status hq_criteria_roll_performance(double t, hq_speed_range speed, hq_aircraft_class cls,
                                       hq_category cat, hq_level_result *res, hq_diag *d);

#ifdef __cplusplus
}
#endif
#endif
