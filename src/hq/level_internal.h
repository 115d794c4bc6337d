/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared by the criterion files: building an hq_level_result from terms and limits. */
#ifndef HQ_LEVEL_INTERNAL_H
#define HQ_LEVEL_INTERNAL_H

#include "hqkit/hq.h"

/* Start a result: no terms, level 0 (unset), empty rule and note. */
void hq_criteria_result_init(hq_level_result *r, const char *criterion, const char *source);

/* Add a term with all limits NAN; returns it (NULL if HQ_LEVEL_TERMS are in use: a bug). */
hq_level_term *hq_criteria_term_add(hq_level_result *r, const char *name, const char *unit,
                                    double value, int strict);

/* 1 if value meets term t's limits at Level lv (1..3). */
int hq_criteria_term_pass(const hq_level_term *t, int lv);

/* Give each term its own Level, the result the worst Level at which every term passes
 * (first Level 1..3 where all pass, else 4), and copy term[0] to value/min/max. */
void hq_criteria_result_finish(hq_level_result *r);

/* The term (and whether its min, 1, or max, 0, failed) that keeps the result from the next better
 * Level: the first term failing at Level (level - 1), or at Level 3 for Level 4.
 * Returns NULL for a Level 1 result. */
const hq_level_term *hq_criteria_deciding(const hq_level_result *r, int *failed_min);

/* Default rule text: for Level 1 "Level 1: name = v within [min, max]"; otherwise
 * "Level k needs name >= lim; name = v". */
void hq_criteria_rule_default(hq_level_result *r);

/* Set r->rule / append a sentence to r->note (space-separated), printf-style (truncated to the field: the texts are
 * written to fit). */
void hq_criteria_rule_printf(hq_level_result *r, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
void hq_criteria_note_append(hq_level_result *r, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Checks shared by the criteria; each returns HQ_EINPUT with a message naming what. */
hq_status hq_criteria_check_finite(double v, const char *what, hq_diag *d);
hq_status hq_criteria_check_positive(double v, const char *what, hq_diag *d);
hq_status hq_criteria_check_class(hq_aircraft_class cls, hq_diag *d);
hq_status hq_criteria_check_category(hq_category cat, hq_diag *d);

#endif
