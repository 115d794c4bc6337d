/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The figures of the manoeuvre report, as SVG: the required deflection of a surface against Mach
 * (every flown cell's largest deflection with the nominal data; one series per manoeuvre and
 * dataset, a marker shape per manoeuvre and a colour per dataset; the surface's stop drawn), and
 * the time history of a need's sizing run (the control's surfaces with their stop, bank,
 * sideslip, flight path), and a sized region's Pareto front of area against worst-case margin (per
 * dataset and for both: the least area for a margin as steps, the optimal and the method's
 * sequential layouts marked). Every series is labelled in the legend. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hqkit/plot.h"
#include "report_internal.h"

#define DEG HQ_REPORT_DEG

static hq_status finish(hq_plot *p, hq_status st, FILE *f, hq_diag *d)
{
  if (!st) st = hq_plot_write(p, f, d);
  else hq_diag_set(d, st, NULL, 0, 0, "plot: %s", st == HQ_ENOMEM ? "out of memory" : "invalid item");
  hq_plot_free(p);
  return st;
}

hq_status hq_report_deflection_chart(FILE *f, const hq_analysis *a, const hq_study *s, int effector, hq_diag *d)
{
  const hq_model *m = a->model;
  const hq_effector *e = &m->effectors[effector];
  size_t longest = 0;
  for (int mi = 0; mi < a->nmanoeuvres; mi++)
    for (int k = 0; k < a->ndatasets; k++) {
      size_t l = strlen(a->manoeuvres[mi].type->name) + strlen(m->datasets[a->datasets[k]].name) + 2;
      if (l > longest) longest = l;
    }
  double legw = 44 + 7.0 * (double)longest;
  hq_plot *p = hq_plot_alloc(legw > 320 ? 760 + (int)(legw - 320) : 760, 480);
  if (!p) return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "out of memory");
  char title[200], id[48];
  snprintf(title, sizeof title, "Required deflection of %s with the nominal data", e->name);
  hq_status st = hq_plot_set_title(p, title);
  if (!st) st = hq_plot_set_labels(p, "Mach", "largest |deflection| [deg]");
  snprintf(id, sizeof id, "defl%d", effector + 1);
  if (!st) st = hq_plot_set_id(p, id);
  double limit = fmax(fabs(e->min), fabs(e->max)) * DEG, xlo = INFINITY, xhi = -INFINITY;
  for (int i = 0; i < s->ncells; i++)
    if (s->cells[i].flown) xlo = fmin(xlo, s->cells[i].mach), xhi = fmax(xhi, s->cells[i].mach);
  if (!(xhi >= xlo)) xlo = 0, xhi = 1;
  double pad = fmax(0.05, 0.05 * (xhi - xlo));
  xlo = fmax(0, xlo - pad), xhi += pad;
  hq_plot_set_xrange(p, xlo, xhi);
  hq_plot_set_yrange(p, 0, 1.1 * limit);
  double lx[2] = {xlo, xhi}, ly[2] = {limit, limit};
  char label[200];
  snprintf(label, sizeof label, "stop %.4g deg", limit);
  if (!st) st = hq_plot_line(p, label, lx, ly, 2);
  double *x = calloc((size_t)s->ncells + 1, sizeof *x), *y = calloc((size_t)s->ncells + 1, sizeof *y);
  if (!x || !y) st = st ? st : HQ_ENOMEM;
  for (int mi = 0; !st && mi < a->nmanoeuvres; mi++)
    for (int k = 0; !st && k < a->ndatasets; k++) {
      int n = 0;
      for (int i = 0; i < s->ncells; i++) {
        const hq_study_cell *c = &s->cells[i];
        if (c->manoeuvre != mi || !c->flown || s->points[c->point].dataset != a->datasets[k]) continue;
        x[n] = c->mach;
        y[n++] = fabs(c->result.max_deflection[effector]) * DEG;
      }
      if (!n) continue;
      snprintf(label, sizeof label, "%s, %s", a->manoeuvres[mi].type->name, m->datasets[a->datasets[k]].name);
      st = hq_plot_scatter_color(p, label, x, y, n, (hq_marker)(mi % HQ_MARK_NMARKERS), 1 + k % (HQ_PLOT_NCOLORS - 1));
    }
  free(x);
  free(y);
  return finish(p, st, f, d);
}

hq_status hq_report_sizing_run_chart(FILE *f, const hq_analysis *a, const hq_study *s, int need, hq_diag *d)
{
  const hq_study_need *n = &s->needs[need];
  const hq_study_sizing_run *r = &n->run;
  const hq_study_search *q = &s->searches[n->derivative_case];
  const hq_study_cell *c = &s->cells[q->cell];
  hq_plot *p = hq_plot_alloc(900, 420);
  if (!p) return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "out of memory");
  char title[400], label[300], id[48];
  hq_report_case_label(a, &s->points[c->point], label, sizeof label);
  snprintf(title, sizeof title, "Sizing run of %s (%s): %s, %.150s, at k = %.4f", n->control,
           a->model->datasets[n->dataset].name, a->manoeuvres[c->manoeuvre].type->name, label, q->result.k);
  hq_status st = hq_plot_set_title(p, title);
  if (!st) st = hq_plot_set_labels(p, "time [s]", "angle [deg]");
  snprintf(id, sizeof id, "sizing%d", need + 1);
  if (!st) st = hq_plot_set_id(p, id);
  double y[HQ_STUDY_SIZING_SAMPLES], limit = NAN;
  for (int ch = 0; !st && ch < r->nchannels; ch++) {
    for (int i = 0; i < r->nsamples; i++) y[i] = r->v[ch][i] * DEG;
    if (isfinite(r->limit[ch])) limit = fmax(isfinite(limit) ? limit : 0, r->limit[ch] * DEG);
    st = hq_plot_line(p, r->name[ch], r->t, y, r->nsamples);
  }
  if (!st && isfinite(limit) && r->nsamples >= 2) {
    double lx[5] = {r->t[0], r->t[r->nsamples - 1], NAN, r->t[0], r->t[r->nsamples - 1]};
    double ly[5] = {limit, limit, NAN, -limit, -limit};
    snprintf(label, sizeof label, "surface stops +-%.4g deg", limit);
    st = hq_plot_line(p, label, lx, ly, 5);
  }
  return finish(p, st, f, d);
}

hq_status hq_report_sizing_pareto_chart(FILE *f, const hq_study *s, int region, hq_diag *d)
{
  const hq_study_sizing *z = s->sizing;
  for (int r = 0; r < region && z; r++) z = z->rudder;
  if (!z || !z->done) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing chart: region %d was not sized", region + 1);
  size_t longest = 0;
  for (int k = 0; k < z->nproblems; k++)
    if (strlen(z->problem[k].label) + 40 > longest) longest = strlen(z->problem[k].label) + 40;
  double legw = 44 + 7.0 * (double)longest;
  hq_plot *p = hq_plot_alloc(legw > 320 ? 760 + (int)(legw - 320) : 760, 480);
  if (!p) return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "out of memory");
  const char *what = z->naxes == 2 ? "outer wing (pitch and roll)" : "rudder (yaw)";
  char title[200], label[200];
  snprintf(title, sizeof title, "Pareto front of area against worst-case margin: %s", what);
  hq_status st = hq_plot_set_title(p, title);
  if (!st) st = hq_plot_set_labels(p, "worst-case margin [%]", "area, both sides [m^2]");
  if (!st) st = hq_plot_set_id(p, z->naxes == 2 ? "pareto-wing" : "pareto-rudder");
  hq_plot_set_xrange(p, 0, NAN);
  hq_plot_set_yrange(p, 0, NAN);
  /* the least area for a margin: a step up at each point's margin (lines first: colour k for problem k) */
  double x[2 * HQ_STUDY_SIZING_MAX_PARETO], y[2 * HQ_STUDY_SIZING_MAX_PARETO];
  for (int k = 0; !st && k < z->nproblems; k++) {
    const hq_study_sizing_problem *P = &z->problem[k];
    for (int i = 0; i < P->npareto; i++) {
      x[2 * i] = i ? 100 * P->pareto[i - 1].margin : 0, y[2 * i] = P->pareto[i].area;
      x[2 * i + 1] = 100 * P->pareto[i].margin, y[2 * i + 1] = P->pareto[i].area;
    }
    snprintf(label, sizeof label, "%s: least area for a margin (front)", P->label);
    /* a problem without a front still takes its line's colour, so the markers below match */
    if (P->npareto) st = hq_plot_line(p, label, x, y, 2 * P->npareto);
    else st = hq_plot_line(p, NULL, x, y, 0);
  }
  for (int k = 0; !st && k < z->nproblems; k++) {
    const hq_study_sizing_problem *P = &z->problem[k];
    double mx, my;
    if (P->optimal_found) {
      mx = 100 * P->optimal.margin, my = P->optimal.area;
      snprintf(label, sizeof label, "%s: optimal layout", P->label);
      st = hq_plot_scatter_color(p, label, &mx, &my, 1, HQ_MARK_CIRCLE, k);
    }
    if (!st && P->sequential_found) {
      mx = 100 * P->sequential.margin, my = P->sequential.area;
      snprintf(label, sizeof label, "%s: sequential layout (method)", P->label);
      st = hq_plot_scatter_color(p, label, &mx, &my, 1, HQ_MARK_SQUARE, k);
    }
  }
  return finish(p, st, f, d);
}
