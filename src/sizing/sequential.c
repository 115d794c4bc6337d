/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The method's sequential sizing: aileron from the tip inboard, elevon, then an elevator inboard
 * at the same hinge (hqkit/sizing.h). */
#include <math.h>
#include <string.h>

#include "hqkit/sizing.h"

/* Roll alone at travel roll_limit at every case (the aileron's sizing rule). */
static int roll_met(const hq_sizing_problem *p, const hq_sizing_surface *s, double roll_limit)
{
  for (int c = 0; c < p->ncase; c++)
    if (fabs(hq_sizing_surface_power(p, s, c, 1)) * roll_limit < p->need[c * 2 + 1] * (1 - 1e-12)) return 0;
  return 1;
}

static int all_met(const hq_sizing_problem *p, const hq_sizing_layout *l)
{
  for (int c = 0; c < p->ncase; c++)
    if (!hq_sizing_case_met(p, l, c, 1.0)) return 0;
  return 1;
}

hq_status hq_sizing_sequential(const hq_sizing_problem *p, double roll_limit, hq_sizing_layout *l, int *found,
                               hq_diag *d)
{
  memset(l, 0, sizeof *l);
  l->critical_case = -1;
  *found = 0;
  hq_status st = hq_sizing_problem_check(p, d);
  if (st) return st;
  if (p->naxes != 2) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing (sequential): the region must serve pitch and roll");
  for (int c = 0; c < p->ncase; c++)
    if (!(roll_limit > 0 && roll_limit <= p->limit[c]))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing (sequential): the aileron's design travel %g rad must be "
                         "positive and within case %d's limit %g rad", roll_limit, c + 1, p->limit[c]);
  /* the aileron: for every hinge the shortest run from the tip; the least area of those */
  int tip = p->nstrip - 1;
  hq_sizing_surface ail = {-1, tip, -1, 3};
  double best = INFINITY;
  for (int h = 0; h < p->nhinge; h++)
    for (int s0 = tip; s0 >= 0; s0--) {
      hq_sizing_surface s = {s0, tip, h, 3};
      if (!roll_met(p, &s, roll_limit)) continue;
      double a = hq_sizing_surface_area(p, &s);
      if (a < best) best = a, ail = s;
      break;
    }
  if (ail.hinge < 0) return HQ_OK;
  l->nsurf = 1;
  l->surf[0] = ail;
  /* the elevator inboard, at the elevon's hinge, as short as completes pitch */
  for (int s1 = ail.s0 - 1, s0 = s1; !all_met(p, l); s0--) {
    if (s0 < 0) { memset(l, 0, sizeof *l); l->critical_case = -1; return HQ_OK; }
    l->nsurf = 2;
    l->surf[1] = (hq_sizing_surface){s0, s1, ail.hinge, 1};
  }
  *found = 1;
  hq_sizing_evaluate(p, l);
  return HQ_OK;
}
