/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Private to src/sizing. */
#ifndef HQKIT_SIZING_INTERNAL_H
#define HQKIT_SIZING_INTERNAL_H

#include "hqkit/sizing.h"

/* hq_sizing_case_met with extra[a] (moment per rad of travel) added on each axis as if a
 * surface serving that axis alone (the branch and bound's optimistic rest); extra may be NULL. */
int hq_sizing_met_with(const hq_sizing_problem *p, const hq_sizing_layout *l, int c, double t, const double *extra);
/* The same test from n surfaces' axis sets and power magnitudes at case c (pw[j * naxes + a]), as
 * the branch and bound keeps them. */
int hq_sizing_met_powers(const hq_sizing_problem *p, int n, const unsigned *axes, const double *pw, int c, double t,
                         const double *extra);

#endif
