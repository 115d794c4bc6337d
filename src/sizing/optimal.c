/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The layout of least area (hqkit/sizing.h): branch and bound over the surfaces from the tip
 * inboard. The bound on what is left: the parts inboard of the last surface, each at its most
 * powerful hinge, serving every axis with its whole travel (more than any layout of them could,
 * since a run's power is at most the sum of its parts' magnitudes and travel is counted twice). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hqkit/sizing.h"
#include "sizing_internal.h"

void hq_sizing_options_default(hq_sizing_options *o)
{
  o->max_surfaces = 3;
  o->min_margin = 0;
  o->allowed_axes = (1u << 1) | (1u << 2) | (1u << 3);
}

typedef struct {
  const hq_sizing_problem *p;
  const hq_sizing_options *o;
  double t;                  /* the limits' scale every case must be met with */
  double *rest;              /* [(c * (nstrip + 1) + s) * naxes + a]: the bound of parts 0..s-1 */
  hq_sizing_layout cur, best;
  int found;
  long nodes;
} search;

static int all_met(search *S, const hq_sizing_layout *l, int top)
{
  const hq_sizing_problem *p = S->p;
  for (int c = 0; c < p->ncase; c++) {
    const double *extra = top >= 0 ? &S->rest[((size_t)c * (p->nstrip + 1) + top + 1) * p->naxes] : NULL;
    if (!hq_sizing_met_with(p, l, c, S->t, extra)) return 0;
  }
  return 1;
}

/* Extend the current layout with a surface ending at or inboard of part top. */
static void branch(search *S, int top)
{
  const hq_sizing_problem *p = S->p;
  S->nodes++;
  if (all_met(S, &S->cur, -1)) { /* a leaf: more surfaces only add area */
    if (!S->found || S->cur.area < S->best.area) S->best = S->cur, S->found = 1;
    return;
  }
  if (S->cur.nsurf >= S->o->max_surfaces || top < 0 || !all_met(S, &S->cur, top)) return;
  unsigned sets = p->naxes == 1 ? 1u << 1 : S->o->allowed_axes;
  hq_sizing_surface *s = &S->cur.surf[S->cur.nsurf];
  double area0 = S->cur.area;
  for (int s1 = top; s1 >= 0; s1--)
    for (int h = 0; h < p->nhinge; h++) {
      double area = area0;
      for (int s0 = s1; s0 >= 0; s0--) {
        area += p->area[h * p->nstrip + s0];
        if (S->found && area >= S->best.area) break; /* longer runs are larger still */
        for (unsigned ax = 1; ax <= 3; ax++) {
          if (!(sets >> ax & 1u)) continue;
          *s = (hq_sizing_surface){s0, s1, h, ax};
          S->cur.nsurf++;
          S->cur.area = area;
          branch(S, s0 - 1);
          S->cur.nsurf--;
          S->cur.area = area0;
        }
      }
    }
}

hq_status hq_sizing_optimal(const hq_sizing_problem *p, const hq_sizing_options *o, hq_sizing_layout *best,
                            hq_sizing_stats *st, hq_diag *d)
{
  hq_sizing_options def;
  if (!o) hq_sizing_options_default(&def), o = &def;
  hq_status s = hq_sizing_problem_check(p, d);
  if (s) return s;
  if (o->max_surfaces < 1 || o->max_surfaces > HQ_SIZING_MAX_SURFACES || !(o->min_margin >= 0 && o->min_margin < 1) ||
      !(o->allowed_axes & 0xEu))
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing: 1 to %d surfaces, a margin in [0, 1) and at least one axis "
                       "set, got %d, %g, %#x", HQ_SIZING_MAX_SURFACES, o->max_surfaces, o->min_margin, o->allowed_axes);
  search S;
  memset(&S, 0, sizeof S);
  S.p = p, S.o = o, S.t = 1 - o->min_margin;
  size_t n = (size_t)p->ncase * (p->nstrip + 1) * p->naxes;
  S.rest = calloc(n, sizeof *S.rest);
  if (!S.rest) return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "sizing: out of memory");
  for (int c = 0; c < p->ncase; c++)
    for (int a = 0; a < p->naxes; a++)
      for (int k = 0; k < p->nstrip; k++) {
        double most = 0;
        for (int h = 0; h < p->nhinge; h++)
          most = fmax(most, fabs(p->power[(((size_t)c * p->nhinge + h) * p->nstrip + k) * p->naxes + a]));
        S.rest[((size_t)c * (p->nstrip + 1) + k + 1) * p->naxes + a] =
          S.rest[((size_t)c * (p->nstrip + 1) + k) * p->naxes + a] + most;
      }
  branch(&S, p->nstrip - 1);
  free(S.rest);
  if (st) st->nodes = S.nodes, st->found = S.found;
  memset(best, 0, sizeof *best);
  best->critical_case = -1;
  if (S.found) {
    *best = S.best;
    hq_sizing_evaluate(p, best);
  }
  return HQ_OK;
}

int hq_sizing_unmet(const hq_sizing_problem *p, int *axis)
{
  for (int c = 0; c < p->ncase; c++)
    for (int a = 0; a < p->naxes; a++) {
      double most = 0;
      for (int k = 0; k < p->nstrip; k++) {
        double m = 0;
        for (int h = 0; h < p->nhinge; h++)
          m = fmax(m, fabs(p->power[(((size_t)c * p->nhinge + h) * p->nstrip + k) * p->naxes + a]));
        most += m;
      }
      if (most * p->limit[c] < p->need[c * p->naxes + a] * (1 - 1e-12)) {
        if (axis) *axis = a;
        return c;
      }
    }
  return -1;
}
