/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Plan view of an AVL geometry (analysis key geometry): the sections' leading and trailing edges
 * projected on the x-y plane, and each control surface from its hinge line to the trailing edge
 * (or leading edge for xhinge < 0) over the strips whose two bounding sections both carry it, as
 * the lattice deflects it (src/vlm/lattice.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hqkit/study/run.h"
#include "hqkit/plot.h"

static const hq_avl_control *control_at(const hq_avl_section *sec, int index)
{
  for (int i = 0; i < sec->ncontrol; i++)
    if (sec->controls[i].index == index) return &sec->controls[i];
  return NULL;
}

/* Colours: controls from the start of the palette (no black), surfaces from black backwards. */
static int control_color(int k)
{
  static const int order[] = {0, 1, 2, 3, 4, 5, 7};
  return order[k % 7];
}
static int surface_color(int k)
{
  static const int order[] = {6, 5, 4, 3, 2, 1, 0};
  return order[k % 7];
}

/* Add one polygon, and its YDUPLICATE image; the legend names the first of each kind only. */
static hq_status add_sides(hq_plot *p, const hq_avl_surface *S, const char *label, int *labelled, double *x, double *y,
                           int n, int color, double opacity)
{
  hq_status s = hq_plot_polygon(p, *labelled ? NULL : label, x, y, n, color, opacity);
  *labelled = 1;
  if (s || !S->ydup) return s;
  for (int k = 0; k < n; k++) x[k] = 2 * S->ydupl - x[k];
  return hq_plot_polygon(p, NULL, x, y, n, color, opacity);
}

hq_status hq_study_plan_outline(const hq_avl *g, const char *title, const char *id, int width, int height, hq_plot **out,
                                hq_diag *d)
{
  *out = NULL;
  int maxsec = 0;
  for (int i = 0; i < g->nsurface; i++)
    if (g->surfaces[i].nsection > maxsec) maxsec = g->surfaces[i].nsection;
  if (g->nsurface == 0 || maxsec < 2) return hq_diag_set(d, HQ_EINPUT, NULL, 0, 0, "plan view: the geometry has no surface with two sections");
  hq_plot *p = hq_plot_alloc(width, height);
  double *x = malloc((size_t)(2 * maxsec) * sizeof *x), *y = malloc((size_t)(2 * maxsec) * sizeof *y);
  hq_status s = HQ_OK;
  if (!p || !x || !y) s = HQ_ENOMEM;
  if (!s) {
    s = hq_plot_set_title(p, title); /* the setters copy their text: out of memory is possible */
    if (!s) s = hq_plot_set_labels(p, "y, right [length unit of the .avl]", "x, aft [length unit of the .avl]");
    if (!s) s = hq_plot_set_id(p, id);
    hq_plot_set_equal_scale(p, 1);
    hq_plot_set_yflip(p, 1);
  }
  /* plot x = spanwise y, plot y = chordwise x (flipped: nose up) */
  for (int i = 0; !s && i < g->nsurface; i++) {
    const hq_avl_surface *S = &g->surfaces[i];
    if (S->nsection < 2) continue;
    int n = S->nsection, one = 0;
    for (int k = 0; k < n; k++) {
      const hq_avl_section *c = &S->sections[k];
      x[k] = c->xle[1];
      y[k] = c->xle[0];
      x[2 * n - 1 - k] = c->xle[1];
      y[2 * n - 1 - k] = c->xle[0] + c->chord;
    }
    s = add_sides(p, S, S->name, &one, x, y, 2 * n, surface_color(i), 0.08);
  }
  free(x);
  free(y);
  if (s) {
    hq_plot_free(p);
    return s == HQ_ENOMEM ? hq_diag_set(d, s, NULL, 0, 0, "out of memory") : s;
  }
  *out = p;
  return HQ_OK;
}

hq_status hq_study_plan_view(FILE *f, const hq_avl *g, const char *title, hq_diag *d)
{
  hq_plot *p = NULL;
  hq_status s = hq_study_plan_outline(g, title, "planview", 760, 560, &p, d);
  if (s) return s;
  int maxsec = 0;
  for (int i = 0; i < g->nsurface; i++)
    if (g->surfaces[i].nsection > maxsec) maxsec = g->surfaces[i].nsection;
  double *x = malloc((size_t)(2 * maxsec) * sizeof *x), *y = malloc((size_t)(2 * maxsec) * sizeof *y);
  int *labelled = calloc((size_t)g->ncontrol + 1, sizeof *labelled);
  if (!x || !y || !labelled) s = HQ_ENOMEM;
  for (int q = 0; !s && q < g->ncontrol; q++)
    for (int i = 0; !s && i < g->nsurface; i++) {
      const hq_avl_surface *S = &g->surfaces[i];
      int k = 0;
      while (!s && k < S->nsection - 1) {
        /* a run of strips whose bounding sections both carry the control */
        if (!control_at(&S->sections[k], q) || !control_at(&S->sections[k + 1], q)) { k++; continue; }
        int a = k, b = k + 1;
        while (b + 1 < S->nsection && control_at(&S->sections[b + 1], q)) b++;
        int n = b - a + 1;
        for (int j = 0; j < n; j++) {
          const hq_avl_section *c = &S->sections[a + j];
          double xh = control_at(c, q)->xhinge;
          x[j] = x[2 * n - 1 - j] = c->xle[1];
          y[j] = c->xle[0] + fabs(xh) * c->chord;                   /* hinge line */
          y[2 * n - 1 - j] = c->xle[0] + (xh >= 0 ? c->chord : 0);  /* trailing (leading) edge */
        }
        char label[HQ_AVL_NAME + 16];
        snprintf(label, sizeof label, "control: %s", g->control_names[q]);
        s = add_sides(p, S, label, &labelled[q], x, y, 2 * n, control_color(q), 0.6);
        k = b;
      }
    }
  if (!s) s = hq_plot_write(p, f, d);
  else if (s == HQ_ENOMEM) hq_diag_set(d, s, NULL, 0, 0, "out of memory"); /* the plot's own statuses carry no message */
  hq_plot_free(p);
  free(x);
  free(y);
  free(labelled);
  return s;
}
