/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Plan view of a sized layout (hqkit/study/verify.h): the geometry's surfaces in outline and each
 * of the layout's surfaces from its hinge to the trailing edge over its parts' span, both sides,
 * coloured by function (elevon, elevator, aileron, rudder), the legend naming each with its span
 * and hinge, its region's critical sizing case written at the region's outboard surface. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hqkit/plot.h"
#include "hqkit/study/run.h"

/* The leading edge and chord of surface S at arc length t along its sections' y-z line. */
static void along(const hq_avl_surface *S, double t, double le[3], double *chord)
{
  double acc = 0;
  for (int k = 0; k + 1 < S->nsection; k++) {
    const hq_avl_section *a = &S->sections[k], *b = &S->sections[k + 1];
    double seg = hypot(b->xle[1] - a->xle[1], b->xle[2] - a->xle[2]);
    if (t <= acc + seg || k + 2 == S->nsection) {
      double f = seg > 0 ? fmin(1.0, fmax(0.0, (t - acc) / seg)) : 0.0;
      for (int i = 0; i < 3; i++) le[i] = a->xle[i] + f * (b->xle[i] - a->xle[i]);
      *chord = a->chord + f * (b->chord - a->chord);
      return;
    }
    acc += seg;
  }
  for (int i = 0; i < 3; i++) le[i] = S->sections[0].xle[i];
  *chord = S->sections[0].chord;
}

static int function_color(int naxes, unsigned axes)
{
  return naxes == 1 ? 3 : axes == 3 ? 1 : axes == 1 ? 0 : 2;
}

static const char *function_name(int naxes, unsigned axes)
{
  return naxes == 1 ? "rudder" : axes == 3 ? "elevon" : axes == 1 ? "elevator" : "aileron";
}

/* One region's surfaces, labelled with their span and hinge. */
/* The region's critical case, written under the planform (row 0 the wing's, 1 the rudder's). */
static hq_status case_note(hq_plot *p, const hq_avl *g, int row, const char *region, const char *case_label)
{
  double ymin = INFINITY, xmax = -INFINITY;
  for (int i = 0; i < g->nsurface; i++)
    for (int k = 0; k < g->surfaces[i].nsection; k++) {
      const hq_avl_section *c = &g->surfaces[i].sections[k];
      ymin = fmin(ymin, g->surfaces[i].ydup ? 2 * g->surfaces[i].ydupl - c->xle[1] : c->xle[1]);
      ymin = fmin(ymin, c->xle[1]);
      xmax = fmax(xmax, c->xle[0] + c->chord);
    }
  char text[400];
  snprintf(text, sizeof text, "%s %s", region, case_label);
  double lift = 0.08 * (xmax > 0 ? xmax : 1);
  return hq_plot_text(p, ymin, xmax + lift * (1 + row), text);
}

static hq_status draw_region(hq_plot *p, const hq_avl *g, const hq_study_sizing *z, const hq_sizing_layout *l)
{
  int si = hq_avl_surface_index(g, z->region->surface);
  if (si < 0) return HQ_OK;
  const hq_avl_surface *S = &g->surfaces[si];
  enum { NP = 24 };
  double x[2 * NP], y[2 * NP];
  hq_status s = HQ_OK;
  for (int j = 0; j < l->nsurf && !s; j++) {
    const hq_sizing_surface *u = &l->surf[j];
    double t0 = z->y[u->s0], t1 = z->y[u->s1 + 1], xh = z->region->xhinge[u->hinge];
    for (int k = 0; k < NP; k++) {
      double le[3], c, t = t0 + (t1 - t0) * k / (NP - 1);
      along(S, t, le, &c);
      x[k] = x[2 * NP - 1 - k] = le[1];
      y[k] = le[0] + xh * c;
      y[2 * NP - 1 - k] = le[0] + c;
    }
    char label[120];
    snprintf(label, sizeof label, "%s %d: %.2f-%.2f m along %s, x/c %.2f", function_name(z->naxes, u->axes), j + 1, t0,
             t1, S->name, xh);
    int color = function_color(z->naxes, u->axes);
    if ((s = hq_plot_polygon(p, label, x, y, 2 * NP, color, 0.7))) break;

    if (S->ydup) {
      for (int k = 0; k < 2 * NP; k++) x[k] = 2 * S->ydupl - x[k];
      s = hq_plot_polygon(p, NULL, x, y, 2 * NP, color, 0.7);
    }
  }
  return s;
}

hq_status hq_study_layout_plan_view(FILE *f, const hq_avl *g, const hq_study_sizing *zw, const hq_sizing_layout *wing,
                                    const char *wing_case, const hq_study_sizing *zr, const hq_sizing_layout *rudder,
                                    const char *rudder_case, const char *title, hq_diag *d)
{
  hq_plot *p = NULL;
  hq_status s = hq_study_plan_outline(g, title, "layoutview", 960, 640, &p, d);
  if (s) return s;
  if (!s && wing) s = draw_region(p, g, zw, wing);
  if (!s && rudder && zr) s = draw_region(p, g, zr, rudder);
  if (!s && wing && wing_case) s = case_note(p, g, 0, "wing", wing_case);
  if (!s && rudder && zr && rudder_case) s = case_note(p, g, 1, "rudder", rudder_case);
  if (!s) s = hq_plot_write(p, f, d);
  else if (s == HQ_ENOMEM) hq_diag_set(d, s, NULL, 0, 0, "out of memory");
  hq_plot_free(p);
  return s;
}
