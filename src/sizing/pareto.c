/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Pareto front of area against worst-case margin (hqkit/sizing.h): the least area at the
 * margin asked, then the least area with a margin just above the one that layout achieved, and so
 * on until no layout reaches the margin. Each step is the exact search, so each point is the least
 * area for every margin up to its own; a step that finds the same area (a layout of equal area
 * with more margin) replaces the point before it, which it dominates. */
#include <math.h>
#include <string.h>

#include "hqkit/sizing.h"

hq_status hq_sizing_pareto(const hq_sizing_problem *p, const hq_sizing_options *o, int max_points,
                           hq_sizing_layout *front, int *npoints, hq_sizing_stats *st, hq_diag *d)
{
  hq_sizing_options oo;
  if (o) oo = *o;
  else hq_sizing_options_default(&oo);
  *npoints = 0;
  if (st) st->nodes = 0, st->found = 0, st->complete = 1;
  if (max_points < 1 || !front)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing (Pareto front): room for at least one point, got %d", max_points);
  int n = 0, complete = 1;
  for (;;) {
    hq_sizing_layout l;
    hq_sizing_stats s1;
    hq_status s = hq_sizing_optimal(p, &oo, &l, &s1, d);
    if (s) return s;
    if (st) st->nodes += s1.nodes;
    if (!s1.complete) complete = 0;
    if (!s1.found) break;   /* no layout reaches this margin (or none found within max_nodes) */
    if (n > 0 && l.area <= front[n - 1].area * (1 + 1e-12)) front[n - 1] = l;   /* the same area, more margin */
    else if (n < max_points) front[n++] = l;
    else { complete = 0; break; }
    /* the next level: strictly above what this layout achieved */
    double next = fmax(l.margin, oo.min_margin) + HQ_SIZING_PARETO_STEP;
    if (!(next < 1)) break;
    oo.min_margin = next;
  }
  *npoints = n;
  if (st) st->found = n > 0, st->complete = complete;
  return HQ_OK;
}
