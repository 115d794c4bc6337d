/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The layout of least area (hqkit/sizing.h): branch and bound over the surfaces from the tip
 * inboard. Two bounds on what is left, both optimistic (a run's power is at most the sum of its
 * parts' magnitudes, and travel is counted for every axis at once): the parts inboard of the
 * last surface, each at its most powerful hinge, must be able to close every case's shortfall
 * (else the branch is cut); and closing the largest shortfall takes at least the area of the
 * linear relaxation of a knapsack over those parts (one hinge each), added to the area so far
 * (else the branch cannot beat the best layout found). The search runs with one surface, then two, ..., so that the
 * cheap passes give the later ones a layout to beat. */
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
  o->max_nodes = 0;
}

typedef struct {
  const hq_sizing_problem *p;
  const hq_sizing_options *o;
  int max_surfaces;          /* this pass's */
  double t;                  /* the limits' scale every case must be met with */
  double *rest;              /* [(c * (nstrip + 1) + s) * naxes + a]: the bound of parts 0..s-1 */
  /* the area bound's items, per case and axis: every part's steps up its hinges' upper convex
   * hull of (area, power), most power per area first */
  struct step { int part; double area, power; } *steps;
  int nsteps;                /* per case and axis: steps[(c * naxes + a) * nstrip * nhinge + k] */
  hq_sizing_layout cur, best;
  int found, stopped;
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

/* The least area parts 0..top must add to the layout: over every case and axis, the shortfall
 * (the layout's surfaces each giving that axis their whole travel) closed by the linear
 * relaxation of the multiple-choice knapsack of one hinge per part, a part's power its own
 * magnitude (at least a run's share): the hull's steps taken most power per area first. */
static double area_needed(search *S, const hq_sizing_layout *l, int top)
{
  const hq_sizing_problem *p = S->p;
  double most = 0;
  for (int c = 0; c < p->ncase; c++) {
    double L = S->t * p->limit[c];
    for (int a = 0; a < p->naxes; a++) {
      double got = 0;
      for (int j = 0; j < l->nsurf; j++)
        if (l->surf[j].axes >> a & 1u) got += fabs(hq_sizing_surface_power(p, &l->surf[j], c, a)) * L;
      double want = (p->need[c * p->naxes + a] - got) / L, area = 0;
      if (!(want > 0)) continue;
      const struct step *st = &S->steps[(size_t)(c * p->naxes + a) * p->nstrip * p->nhinge];
      for (int k = 0; k < S->nsteps && want > 0; k++) {
        if (st[k].part > top) continue;
        if (st[k].power >= want) area += st[k].area * want / st[k].power, want = 0;
        else area += st[k].area, want -= st[k].power;
      }
      most = fmax(most, want > 0 ? INFINITY : area);
      if (isinf(most)) return most;
    }
  }
  return most;
}

static int by_efficiency(const void *x, const void *y)
{
  const struct step *a = x, *b = y;
  double ea = a->power * b->area, eb = b->power * a->area;   /* a->power / a->area vs b's */
  if (ea != eb) return ea > eb ? -1 : 1;
  if (a->part != b->part) return a->part < b->part ? -1 : 1;
  return a->area < b->area ? -1 : a->area > b->area;
}

/* The hull steps of every part for case c, axis a: hinges by area, each step kept while its
 * power per area falls (a concave chain from zero), so taking them in efficiency order takes a
 * part's steps in order. Returns the number of steps. */
static int hull_steps(const hq_sizing_problem *p, int c, int a, struct step *out)
{
  int n = 0;
  for (int s = 0; s < p->nstrip; s++) {
    int order[64], nh = p->nhinge < 64 ? p->nhinge : 64;
    for (int h = 0; h < nh; h++) order[h] = h;
    for (int i = 1; i < nh; i++) /* by area */
      for (int j = i; j > 0 && p->area[order[j] * p->nstrip + s] < p->area[order[j - 1] * p->nstrip + s]; j--) {
        int t = order[j]; order[j] = order[j - 1]; order[j - 1] = t;
      }
    double hx[65], hy[65];
    int m = 1;
    hx[0] = 0, hy[0] = 0;
    for (int i = 0; i < nh; i++) {
      double x = p->area[order[i] * p->nstrip + s];
      double y = fabs(p->power[(((size_t)c * p->nhinge + order[i]) * p->nstrip + s) * p->naxes + a]);
      if (y <= hy[m - 1]) continue;               /* more area, no more power */
      while (m >= 2 && (hy[m - 1] - hy[m - 2]) * (x - hx[m - 1]) <= (y - hy[m - 1]) * (hx[m - 1] - hx[m - 2])) m--;
      hx[m] = x, hy[m] = y, m++;
    }
    for (int i = 1; i < m; i++) out[n++] = (struct step){s, hx[i] - hx[i - 1], hy[i] - hy[i - 1]};
  }
  qsort(out, (size_t)n, sizeof *out, by_efficiency);
  return n;
}

/* Extend the current layout with a surface ending at or inboard of part top. */
static void branch(search *S, int top)
{
  const hq_sizing_problem *p = S->p;
  if (S->o->max_nodes > 0 && S->nodes >= S->o->max_nodes) { S->stopped = 1; return; }
  S->nodes++;
  if (all_met(S, &S->cur, -1)) { /* a leaf: more surfaces only add area */
    if (!S->found || S->cur.area < S->best.area) S->best = S->cur, S->found = 1;
    return;
  }
  if (S->cur.nsurf >= S->max_surfaces || top < 0 || !all_met(S, &S->cur, top)) return;
  if (S->found && S->cur.area + area_needed(S, &S->cur, top) * (1 - 1e-12) >= S->best.area) return;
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
      !(o->allowed_axes & 0xEu) || o->max_nodes < 0)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing: 1 to %d surfaces, a margin in [0, 1) and at least one axis "
                       "set, got %d, %g, %#x", HQ_SIZING_MAX_SURFACES, o->max_surfaces, o->min_margin, o->allowed_axes);
  search S;
  memset(&S, 0, sizeof S);
  S.p = p, S.o = o, S.t = 1 - o->min_margin;
  size_t n = (size_t)p->ncase * (p->nstrip + 1) * p->naxes;
  S.rest = calloc(n, sizeof *S.rest);
  S.steps = calloc((size_t)p->ncase * p->naxes * p->nstrip * p->nhinge, sizeof *S.steps);
  if (!S.rest || !S.steps) {
    free(S.rest);
    free(S.steps);
    return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "sizing: out of memory");
  }
  for (int c = 0; c < p->ncase; c++)
    for (int a = 0; a < p->naxes; a++)
      for (int k = 0; k < p->nstrip; k++) {
        double most = 0;
        for (int h = 0; h < p->nhinge; h++)
          most = fmax(most, fabs(p->power[(((size_t)c * p->nhinge + h) * p->nstrip + k) * p->naxes + a]));
        size_t at = ((size_t)c * (p->nstrip + 1) + k) * p->naxes + a, next = at + (size_t)p->naxes;
        S.rest[next] = S.rest[at] + most;
      }
  int nsteps = 0;
  for (int c = 0; c < p->ncase; c++)
    for (int a = 0; a < p->naxes; a++) {
      int k = hull_steps(p, c, a, &S.steps[(size_t)(c * p->naxes + a) * p->nstrip * p->nhinge]);
      if (k > nsteps) nsteps = k;
      for (int i = k; i < p->nstrip * p->nhinge; i++) /* pad: parts beyond any top */
        S.steps[(size_t)(c * p->naxes + a) * p->nstrip * p->nhinge + i] = (struct step){p->nstrip, 1, 0};
    }
  S.nsteps = nsteps;
  /* passes with 1, 2, ... surfaces: the fewer-surface layouts found first bound the later ones */
  for (S.max_surfaces = 1; S.max_surfaces <= o->max_surfaces; S.max_surfaces++) branch(&S, p->nstrip - 1);
  free(S.rest);
  free(S.steps);
  if (st) st->nodes = S.nodes, st->found = S.found, st->complete = !S.stopped;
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
