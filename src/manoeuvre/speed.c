/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The speed a manoeuvre is flown at: the condition's, or a multiple of the stall speed (the
 * approach and rotation speeds of spec/method.md section 6). */
#include <math.h>
#include <stdlib.h>

#include "hqkit/manoeuvre.h"

static const double stall_tolerance = 0.05; /* m/s: below the speeds' printed resolution */

hq_status hq_manoeuvre_target(const hq_manoeuvre_type *T, const hq_aircraft *ac, const hq_trim_target *t,
                              hq_trim_target *out, double *v_stall, hq_diag *d)
{
  if (v_stall) *v_stall = NAN;
  if (!T || !ac || !t || !out) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "manoeuvre target: NULL argument");
  *out = *t;
  if (!(T->stall_speed_factor > 0)) return HQ_OK;
  hq_trim_problem *p = hq_trim_alloc(ac, t, d);
  if (!p) return d && d->status ? d->status : HQ_ENOMEM;
  hq_trim_stall *st = malloc(sizeof *st); /* three trim results */
  if (!st) {
    hq_trim_free(p);
    return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "manoeuvre target: out of memory");
  }
  hq_status s = hq_trim_stall_speed(p, t->vt, stall_tolerance, st, d);
  if (!s) {
    out->vt = T->stall_speed_factor * st->speed;
    if (v_stall) *v_stall = st->speed;
  }
  free(st);
  hq_trim_free(p);
  return s;
}
