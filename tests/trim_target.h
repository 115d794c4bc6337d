/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A trim for a test: solve target t on aircraft ac into r, printing why when it fails (and a
 * failed check when the problem cannot be set up). Include after check.h. */
#ifndef HQKIT_TESTS_TRIM_TARGET_H
#define HQKIT_TESTS_TRIM_TARGET_H

#include <stdio.h>

#include "hqkit/trim.h"

static hq_status trim_solve_target(const hq_aircraft *ac, const hq_trim_target *t, hq_trim_result *r)
{
  hq_diag d;
  hq_trim_problem *p = hq_trim_alloc(ac, t, &d);
  CHECK(p != NULL);
  if (!p) { fprintf(stderr, "trim: %s\n", d.message); return d.status; }
  hq_status s = hq_trim_solve(p, NULL, r, &d);
  if (s) fprintf(stderr, "trim: %s\n", d.message);
  hq_trim_free(p);
  return s;
}

/* Straight level flight at vt and sea level, trimmed to 1e-12. */
static inline hq_status trim_level(const hq_aircraft *ac, double vt, hq_trim_result *r)
{
  hq_trim_target t;
  hq_trim_target_init(&t);
  t.vt = vt;
  t.tol = 1e-12;
  return trim_solve_target(ac, &t, r);
}

#endif
