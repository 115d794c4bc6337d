/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Units: every dimensional number in an input file carries its unit; it is converted
 * once, at load, to SI with angles in radians. Angle is tracked as its own dimension so
 * that "5" where "5 deg" was meant is caught. */
#ifndef HQKIT_UNITS_H
#define HQKIT_UNITS_H

#include "hqkit/core/diag.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Exponents of the base dimensions: length (m), mass (kg), time (s), temperature (K), angle (rad). */
typedef struct { signed char L, M, T, K, A; } hq_dim;

#define HQ_DIM_NONE         ((hq_dim){0, 0, 0, 0, 0})
#define HQ_DIM_LENGTH       ((hq_dim){1, 0, 0, 0, 0})
#define HQ_DIM_AREA         ((hq_dim){2, 0, 0, 0, 0})
#define HQ_DIM_MASS         ((hq_dim){0, 1, 0, 0, 0})
#define HQ_DIM_TIME         ((hq_dim){0, 0, 1, 0, 0})
#define HQ_DIM_ANGLE        ((hq_dim){0, 0, 0, 0, 1})
#define HQ_DIM_RATE         ((hq_dim){0, 0, -1, 0, 1})   /* rad/s */
#define HQ_DIM_FREQUENCY    ((hq_dim){0, 0, -1, 0, 0})   /* 1/s */
#define HQ_DIM_SPEED        ((hq_dim){1, 0, -1, 0, 0})
#define HQ_DIM_ACCEL        ((hq_dim){1, 0, -2, 0, 0})
#define HQ_DIM_FORCE        ((hq_dim){1, 1, -2, 0, 0})
#define HQ_DIM_PRESSURE     ((hq_dim){-1, 1, -2, 0, 0})
#define HQ_DIM_DENSITY      ((hq_dim){-3, 1, 0, 0, 0})
#define HQ_DIM_INERTIA      ((hq_dim){2, 1, 0, 0, 0})    /* kg*m^2 */
#define HQ_DIM_ANG_MOMENTUM ((hq_dim){2, 1, -1, 0, 0})   /* kg*m^2/s (the rad of rad/s is dropped) */
#define HQ_DIM_TEMPERATURE  ((hq_dim){0, 0, 0, 1, 0})

int hq_dim_equal(hq_dim a, hq_dim b);

/* Human-readable dimension ("length", "force", "angle", or "m^2*kg/s" for others). */
const char *hq_dim_describe(hq_dim d, char *buf, size_t n);

/* A parsed unit: si = value * scale + offset (offset is nonzero only for degC, degF). */
typedef struct { double scale, offset; hq_dim dim; } hq_unit;

/* Parse a unit expression: names joined by '*' or '/', each with an optional integer
 * power '^n' (e.g. "slug*ft^2", "kg/m^3", "deg/s", "lbf", "kt", "1/s").
 * Known names: m cm mm km ft in nmi mi; kg g slug lbm t; s ms min h; K degR degC degF;
 * rad deg; Hz (cycles/s: 2 pi rad/s, as angle is a dimension); N kN lbf kgf; Pa hPa kPa psf psi
 * atm; kt (knot), mph, fpm; percent (%, 0.01).
 * On error returns HQ_EINPUT and sets *err_offset to the 0-based offset of the bad token. */
hq_status hq_unit_parse(const char *text, hq_unit *unit, int *err_offset, char *err, size_t errlen);

/* Parse "<number> <unit>" (the unit may be empty for a pure number; a space between is
 * optional: "300ft^2" and "300 ft^2" both work; "%" right after the number works).
 * Converts to SI and checks the dimension against want (pass want_check = 0 to skip).
 * Errors (HQ_EINPUT) say what was expected: "expected a length (e.g. 12 ft or 3.6 m), got ...";
 * *err_offset is the 0-based offset in text where the problem starts. NaN and Inf are errors. */
hq_status hq_quantity_parse(const char *text, hq_dim want, int want_check, double *si,
                            int *err_offset, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
