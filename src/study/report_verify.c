/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The verification report (hqkit/study/verify.h): verification.md (per requirement, for each
 * layout side by side, the most critical cell, the deflection its surfaces used and whether every
 * cell met it, as the method's outcome table; then every cell) and verification.csv (one row per
 * layout and cell). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"

#define DEG (180.0 / M_PI)

/* "condition, mass case (dataset)" of a cell */
static void where(const hq_analysis *a, const hq_study *s, const hq_study_cell *c, char *out, size_t n)
{
  const hq_analysis_point *p = &s->points[c->point];
  snprintf(out, n, "%s, %s (%s)", a->conditions[p->condition].label, a->model->mass_cases[p->mass_case].name,
           a->model->datasets[p->dataset].name);
}

/* A run's verdict: "met", "not met: CHECK at T s", or why it was not flown. */
static void verdict(const hq_study_verify_run *r, char *out, size_t n)
{
  if (!r->flown) { snprintf(out, n, "not flown: %.300s", r->message); return; }
  if (r->result.met) { snprintf(out, n, "met"); return; }
  const hq_manoeuvre_check *k = r->result.first_failed >= 0 ? &r->result.check[r->result.first_failed] : NULL;
  if (k) snprintf(out, n, "not met: %s at %.2f s (by %.3g %s)", k->name, k->time, -k->margin * hq_manoeuvre_check_scale(k),
                  k->unit);
  else snprintf(out, n, "not met");
}

/* The least margin of a met run's checks, normalised by its limit (a cell is the more critical the
 * smaller it is); failed or unflown runs come first. */
static double criticality(const hq_study_verify_run *r)
{
  if (!r->flown) return -2;
  if (!r->result.met) return -1;
  double w = INFINITY;
  for (int k = 0; k < r->result.nchecks; k++) {
    const hq_manoeuvre_check *c = &r->result.check[k];
    double ref = fabs(c->limit) > 0 ? fabs(c->limit) : 1;
    w = fmin(w, c->margin / ref);
  }
  return w;
}

static void summary_table(FILE *f, const hq_analysis *a, const hq_study *s, const hq_study_verify *v)
{
  fprintf(f, "| requirement | the model's own surfaces: cells met |");
  for (int l = 0; l < v->nlayouts; l++) fprintf(f, " %s: cells met | most critical | largest deflection |", v->layout[l].label);
  fprintf(f, "\n|---|---|");
  for (int l = 0; l < v->nlayouts; l++) fprintf(f, "---|---|---|");
  fprintf(f, "\n");
  for (int m = 0; m < a->nmanoeuvres; m++) {
    int own = 0, nown = 0;
    for (int i = 0; i < s->ncells; i++)
      if (s->cells[i].manoeuvre == m) nown++, own += s->cells[i].flown && s->cells[i].result.met;
    fprintf(f, "| %s | %d of %d |", a->manoeuvres[m].type->name, own, nown);
    for (int l = 0; l < v->nlayouts; l++) {
      int n = 0, met = 0, worst = -1;
      double wc = INFINITY, big = 0;
      for (int i = 0; i < v->nruns; i++) {
        const hq_study_verify_run *r = &v->runs[i];
        if (r->layout != l || s->cells[r->cell].manoeuvre != m) continue;
        n++;
        met += r->flown && r->result.met;
        double c = criticality(r);
        if (c < wc) wc = c, worst = i;
        if (r->flown && r->largest > big) big = r->largest;
      }
      if (!v->layout[l].ready) { fprintf(f, " - | %s | - |", v->layout[l].message); continue; }
      char w[300] = "-", vd[400] = "";
      if (worst >= 0) {
        where(a, s, &s->cells[v->runs[worst].cell], w, sizeof w);
        verdict(&v->runs[worst], vd, sizeof vd);
      }
      fprintf(f, " %d of %d | %s: %s | %.1f deg |", met, n, w, vd, big * DEG);
    }
    fprintf(f, "\n");
  }
}

hq_status hq_report_write_verify_markdown(FILE *f, const hq_report *rep)
{
  const hq_analysis *a = rep->a;
  const hq_study *s = rep->s;
  const hq_study_verify *v = s->verify;
  fprintf(f, "# %s: the sized layouts re-flown\n\n", a->name);
  fprintf(f, "Every manoeuvre of the study re-flown, nonlinear, at every condition with every dataset, on the model "
             "with each layout's surfaces (both sides, their derivative tables from the lattice, the dataset's "
             "calibration, stops at %.0f deg) in place of the effectors the regions replace, through the run-time "
             "allocation (%s over the layout's surfaces within their stops, B at each run's trim, the rates held by the "
             "actuators; axis weights "
             "roll %g, pitch %g, yaw %g on each axis scaled by its largest |B|). The layouts are those sized against "
             "both datasets' cases at once (sizing.md).\n\n", a->sizing.limit * DEG,
          a->sizing.allocation_rpi ? "the redistributed pseudo-inverse" : "weighted least squares with an active set",
          a->sizing.axis_weight[0], a->sizing.axis_weight[1], a->sizing.axis_weight[2]);
  for (int l = 0; l < v->nlayouts; l++) {
    const hq_study_layout *L = &v->layout[l];
    if (!L->ready) { fprintf(f, "- %s: not flown: %s.\n", L->label, L->message); continue; }
    fprintf(f, "- %s: %.3f m^2 (wing %.3f", L->label, L->area, L->wing->area);
    if (L->rudder) fprintf(f, ", rudder %.3f", L->rudder->area);
    fprintf(f, "); surfaces:");
    for (int k = 0; k < L->neffectors; k++) fprintf(f, "%s %s", k ? "," : "", L->model->effectors[L->effector[k]].name);
    fprintf(f, ".\n");
  }
  fprintf(f, "\nPlan views (surfaces coloured by function, each with its region's critical sizing case): "
             "[optimal](layout-optimal.svg), [sequential](layout-sequential.svg).\n");
  fprintf(f, "\n## Outcome per requirement\n\nThe most critical cell is the first that failed, or else the one with the "
             "least margin on a check (as a fraction of its limit); the largest deflection is that of any of the "
             "layout's surfaces over all cells. The first column counts the cells the study flew with the model's own "
             "surfaces and mixing (manoeuvres.md), for comparison.\n\n");
  summary_table(f, a, s, v);
  fprintf(f, "\n## Every cell\n\n| layout | manoeuvre | condition | verdict | largest deflection | on |\n"
             "|---|---|---|---|---|---|\n");
  for (int i = 0; i < v->nruns; i++) {
    const hq_study_verify_run *r = &v->runs[i];
    const hq_study_cell *c = &s->cells[r->cell];
    char w[300], vd[400];
    where(a, s, c, w, sizeof w);
    verdict(r, vd, sizeof vd);
    const hq_study_layout *L = &v->layout[r->layout];
    if (r->flown)
      fprintf(f, "| %s | %s | %s | %s | %.2f deg | %s |\n", L->label, a->manoeuvres[c->manoeuvre].type->name, w, vd,
              r->largest * DEG, r->largest_effector >= 0 ? L->model->effectors[r->largest_effector].name : "-");
    else
      fprintf(f, "| %s | %s | %s | %s | - | - |\n", L->label, a->manoeuvres[c->manoeuvre].type->name, w, vd);
  }
  return HQ_OK;
}

/* The critical case of a region's layout in problem P, as text. */
static void critical(const hq_analysis *a, const hq_study *s, const hq_study_sizing *z, const hq_sizing_layout *l,
                     char *out, size_t n)
{
  const hq_study_sizing_problem *P = &z->problem[z->nproblems - 1];
  out[0] = 0;
  if (l && l->critical_case >= 0) {
    char cn[300];
    hq_report_sizing_case_name(a, s, z->cases[P->cases[l->critical_case]].search, cn, sizeof cn);
    snprintf(out, n, "sized by %s", cn);
  }
}

static hq_status layout_svg(FILE *f, const hq_report *rep, int k)
{
  const hq_analysis *a = rep->a;
  const hq_study *s = rep->s;
  const hq_study_layout *L = &s->verify->layout[k];
  hq_avl *g = NULL;
  hq_diag d;
  hq_status st = hq_avl_read(a->geometry_path, &g, &d);
  if (st) return st;
  char cw[400], cr[400], title[160];
  critical(a, s, s->sizing, L->wing, cw, sizeof cw);
  if (s->sizing->rudder) critical(a, s, s->sizing->rudder, L->rudder, cr, sizeof cr);
  else cr[0] = 0;
  if (L->wing) snprintf(title, sizeof title, "%s layout, %.2f m^2", L->label, L->area);
  else snprintf(title, sizeof title, "%s layout: none", L->label);
  st = hq_study_layout_plan_view(f, g, s->sizing, L->wing, cw[0] ? cw : NULL, s->sizing->rudder, L->rudder,
                                 cr[0] ? cr : NULL, title, &d);
  hq_avl_free(g);
  return st;
}

hq_status hq_report_write_layout_optimal_svg(FILE *f, const hq_report *rep) { return layout_svg(f, rep, 0); }
hq_status hq_report_write_layout_sequential_svg(FILE *f, const hq_report *rep) { return layout_svg(f, rep, 1); }

hq_status hq_report_write_verify_csv(FILE *f, const hq_report *rep)
{
  const hq_analysis *a = rep->a;
  const hq_study *s = rep->s;
  const hq_study_verify *v = s->verify;
  fprintf(f, "layout,area_m2,manoeuvre,condition,mass_case,dataset,flown,met,first_failed,first_failed_time_s,"
             "first_failed_value,first_failed_margin,unit,largest_deflection_deg,largest_on,reason\n");
  for (int i = 0; i < v->nruns; i++) {
    const hq_study_verify_run *r = &v->runs[i];
    const hq_study_cell *c = &s->cells[r->cell];
    const hq_analysis_point *p = &s->points[c->point];
    const hq_study_layout *L = &v->layout[r->layout];
    hq_report_csv_quoted(f, L->label);
    fprintf(f, ",%.6g,", L->ready ? L->area : NAN);
    hq_report_csv_quoted(f, a->manoeuvres[c->manoeuvre].type->name);
    fprintf(f, ",");
    hq_report_csv_quoted(f, a->conditions[p->condition].label);
    fprintf(f, ",%s,%s,%d,%d,", a->model->mass_cases[p->mass_case].name, a->model->datasets[p->dataset].name, r->flown,
            r->flown && r->result.met);
    const hq_manoeuvre_check *k =
      r->flown && r->result.first_failed >= 0 ? &r->result.check[r->result.first_failed] : NULL;
    hq_report_csv_quoted(f, k ? k->name : "");
    if (k) {
      double sc = hq_manoeuvre_check_scale(k);
      fprintf(f, ",%.6g,%.6g,%.6g,%s,", k->time, k->value * sc, k->margin * sc, k->unit);
    } else
      fprintf(f, ",,,,,");
    if (r->flown) fprintf(f, "%.6g,%s,", r->largest * DEG, r->largest_effector >= 0 ? L->model->effectors[r->largest_effector].name : "");
    else fprintf(f, ",,");
    hq_report_csv_quoted(f, r->flown ? r->result.run.reason : r->message);
    fprintf(f, "\n");
  }
  return HQ_OK;
}
