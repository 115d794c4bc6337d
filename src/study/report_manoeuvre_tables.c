/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The body of manoeuvres.md and manoeuvres.html, in either markup: the manoeuvres flown, every
 * cell's verdict, the required deflections with the nominal data (the datasets side by side with
 * their difference), the searches and the needs with their sizing cases. Cells in study order
 * within each manoeuvre, fixed number formats: the same results give the same bytes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_internal.h"

#define DEG HQ_REPORT_DEG
/* a surface within this of its stop is "on its stop" (the actuators never pass it) */
#define ON_STOP (0.01 / DEG)

static void table_open(FILE *f, int html) { if (html) fputs("<table>\n", f); }
/* a table ends with a blank line in Markdown: a paragraph right after it would be read as a row */
static void table_close(FILE *f, int html) { fputs(html ? "</table>\n" : "\n", f); }

static const char *dataset_name(const hq_analysis *a, int k) { return a->model->datasets[a->datasets[k]].name; }

static void write_intro(FILE *f, const hq_analysis *a, const hq_study *s, int html)
{
  const hq_manoeuvre_settings *st = &a->manoeuvre_settings;
  char text[1400];
  if (a->description[0]) hq_report_paragraph(f, html, a->description);
  snprintf(text, sizeof text,
           "Model %s. %d manoeuvres flown at %d points (%d cells: condition x mass case x CG x dataset x manoeuvre), "
           "%d minimum-authority searches. Regenerate with hqkit run %s.", a->model->name, a->nmanoeuvres, s->npoints,
           s->ncells, s->nsearches, a->path);
  hq_report_paragraph(f, html, text);
  snprintf(text, sizeof text,
           "Offline pilot: %s (roll), %s (yaw), %s (pitch), %s (thrust); bank loop %.0f deg/rad and %.0f deg*s/rad, "
           "sideslip loop %.0f deg/rad and %.0f deg*s/rad (spec/method.md section 5), flight path %.3g 1/s and "
           "%.3g rad/rad (through the load-factor loop), speed %.3g s/m and %.3g s^2/m, heading %.3g rad/rad; RK4 at %.3g s; steady manoeuvres "
           "%.3g s; failed engine %d. Searches: the smallest factor k on the control's effectiveness with which the "
           "manoeuvre is met, each try trimmed anew, bisected to %.3g of k, up to k = %.3g.",
           st->roll, st->yaw, st->pitch, st->thrust, st->gains.kp_bank * DEG, st->gains.kd_bank * DEG,
           st->gains.kp_sideslip * DEG, st->gains.kd_sideslip * DEG, st->kp_path, st->kd_path, st->kp_speed, st->kd_speed,
           st->heading_gain, st->dt, st->settle, st->failed_engine + 1, a->authority.tol, a->authority.k_max);
  hq_report_paragraph(f, html, text);
  if (st->drag_rudder_deflection > 0) {
    snprintf(text, sizeof text, "Drag rudder: %s opened to %.3g deg over 1 s when the engine fails, on the side whose "
             "yaw opposes the failure's (spec/method.md section 8); the rudder's needs there are what is left.",
             st->drag_rudder, st->drag_rudder_deflection * DEG);
    hq_report_paragraph(f, html, text);
  }
  for (int m = 0; m < a->nmanoeuvres; m++) { /* the manoeuvres with their own bank and sideslip gains */
    const hq_analysis_manoeuvre *e = &a->manoeuvres[m];
    if (!e->own_gains) continue;
    const hq_pilot_gains *g = &e->settings.gains;
    double kb = g->bank_per_effect ? 1 : DEG, ks = g->sideslip_per_effect ? 1 : DEG;
    snprintf(text, sizeof text, "%s flies its own gains: bank loop %.4g %s and %.4g %s, sideslip loop %.4g %s and %.4g %s%s.",
             e->type->name, g->kp_bank * kb, g->bank_per_effect ? "1/s^2" : "deg/rad", g->kd_bank * kb,
             g->bank_per_effect ? "1/s" : "deg*s/rad", g->kp_sideslip * ks, g->sideslip_per_effect ? "1/s^2" : "deg/rad",
             g->kd_sideslip * ks, g->sideslip_per_effect ? "1/s" : "deg*s/rad",
             g->bank_per_effect || g->sideslip_per_effect ? " (per the input's effect: the roll or yaw acceleration per "
             "error and per rate, the input moved being that over the input's effect at the trim)" : "");
    hq_report_paragraph(f, html, text);
  }
}

static void write_manoeuvre_list(FILE *f, const hq_analysis *a, int html)
{
  hq_report_heading(f, html, "Manoeuvres");
  hq_report_row h = {0};
  hq_report_add(&h, "manoeuvre");
  hq_report_add(&h, "requirement");
  hq_report_add(&h, "source");
  hq_report_add(&h, "sizes");
  hq_report_add(&h, "authority searched");
  hq_report_add(&h, "flown at");
  table_open(f, html);
  hq_report_emit(f, html, &h, 1);
  for (int m = 0; m < a->nmanoeuvres; m++) {
    const hq_analysis_manoeuvre *e = &a->manoeuvres[m];
    hq_report_row w = {0};
    hq_report_add(&w, "%s", e->type->name);
    hq_report_add(&w, "%s", e->type->requirement);
    hq_report_add(&w, "%s", e->type->source);
    hq_report_add(&w, "%s", e->type->sizes);
    char list[HQ_REPORT_CELLW] = "";
    int n = 0;
    for (int k = 0; k < e->ncontrols && n < (int)sizeof list; k++)
      n += snprintf(list + n, sizeof list - (size_t)n, "%s%s", k ? ", " : "", e->control[k]);
    hq_report_add(&w, "%s", e->ncontrols ? list : "none (flown only)");
    n = 0;
    list[0] = 0;
    for (int k = 0; k < e->nconditions && n < (int)sizeof list; k++)
      n += snprintf(list + n, sizeof list - (size_t)n, "%s%s", k ? "; " : "", a->conditions[e->conditions[k]].label);
    hq_report_add(&w, "%s", e->nconditions ? list : "every condition");
    hq_report_emit(f, html, &w, 0);
  }
  table_close(f, html);
}

/* Every cell: its verdict, the check that failed first and when, the deciding margin. */
static void write_verdicts(FILE *f, const hq_analysis *a, const hq_study *s, int html)
{
  hq_report_heading(f, html, "Verdicts with the nominal data");
  hq_report_paragraph(f, html, "Every manoeuvre at every point. Margin: of the check that failed first, or when met of "
                               "the check closest to its limit (relative to the limit). A point that cannot be trimmed or "
                               "flown is a row saying why.");
  hq_report_row h = {0};
  hq_report_add(&h, "manoeuvre");
  hq_report_add(&h, "case");
  hq_report_add(&h, "dataset");
  hq_report_add(&h, "Mach");
  hq_report_add(&h, "alpha (deg)");
  hq_report_add(&h, "verdict");
  hq_report_add(&h, "first failed (t)");
  hq_report_add(&h, "deciding check: value / limit (margin)");
  table_open(f, html);
  hq_report_emit(f, html, &h, 1);
  int met = 0, failed = 0, unflown = 0;
  for (int m = 0; m < a->nmanoeuvres; m++)
    for (int i = 0; i < s->ncells; i++) {
      const hq_study_cell *c = &s->cells[i];
      if (c->manoeuvre != m) continue;
      const hq_analysis_point *p = &s->points[c->point];
      const hq_manoeuvre_result *r = &c->result;
      hq_report_row w = {0};
      char label[300];
      hq_report_case_label(a, p, label, sizeof label);
      hq_report_add(&w, "%s", a->manoeuvres[m].type->name);
      hq_report_add(&w, "%s", label);
      hq_report_add(&w, "%s", a->model->datasets[p->dataset].name);
      if (!c->flown) {
        unflown++;
        hq_report_add(&w, "-");
        hq_report_add(&w, "-");
        hq_report_add(&w, html ? "not flown: %.600s" : "**not flown**: %.600s", c->message);
        while (w.n < h.n) hq_report_add(&w, " ");
        hq_report_emit(f, html, &w, 0);
        continue;
      }
      r->met ? met++ : failed++;
      hq_report_add(&w, "%.3f", c->mach);
      hq_report_add(&w, "%.2f", c->alpha * DEG);
      hq_report_add(&w, "%s", r->met ? "met" : html ? "not met" : "**not met**");
      if (r->first_failed >= 0) {
        const hq_manoeuvre_check *k = &r->check[r->first_failed];
        char sat[400];
        hq_manoeuvre_saturated_before(r, k->time, sat, sizeof sat);
        if (r->run.stop != HQ_SIM_COMPLETED)
          hq_report_add(&w, "%s (%.2f s): %.300s%s%.300s", k->name, k->time, r->run.reason,
                        sat[0] ? "; saturated before it: " : "", sat);
        else
          hq_report_add(&w, "%s (%.2f s)%s%.400s", k->name, k->time, sat[0] ? "; saturated before it: " : "", sat);
      } else hq_report_add(&w, "-");
      int k = hq_report_deciding_check(r);
      if (k >= 0) {
        const hq_manoeuvre_check *ck = &r->check[k];
        hq_report_add(&w, "%s: %.3f / %.3f %s (%+.3f)", ck->name, hq_report_check_value(ck, ck->value),
                      hq_report_check_value(ck, ck->limit), ck->unit, hq_report_check_value(ck, ck->margin));
      } else hq_report_add(&w, "-");
      hq_report_emit(f, html, &w, 0);
    }
  table_close(f, html);
  char text[200];
  snprintf(text, sizeof text, "%d cells: %d met, %d not met, %d not flown.", s->ncells, met, failed, unflown);
  hq_report_paragraph(f, html, text);
}

static int on_stop(const hq_study_cell *c, int e) { return c->result.nloops && c->result.stop_margin[e] < ON_STOP; }

/* The required deflection of every deflected surface with the nominal data, the datasets side by
 * side with the difference of each against the last listed (the reference). */
static void write_deflections(FILE *f, const hq_analysis *a, const hq_study *s, int html)
{
  const hq_model *m = a->model;
  int ref = a->ndatasets - 1, nd = a->ndatasets;
  hq_report_heading(f, html, "Required deflection with the nominal data");
  char text[900];
  int n = snprintf(text, sizeof text, "The largest deflection of each surface (deg, signed) in the manoeuvre flown with "
                   "the nominal data (trim-margin: at the trim), ");
  for (int k = 0; k < nd; k++) n += snprintf(text + n, sizeof text - (size_t)n, "%s%s", k ? " / " : "", dataset_name(a, k));
  n += snprintf(text + n, sizeof text - (size_t)n, ", then in parentheses the difference against %s, 100 (|d| - |d_%s|) / "
                "|d_%s| (negative: less deflection needed). ! = on its stop (within 0.01 deg). Surfaces no run deflected: ",
                dataset_name(a, ref), dataset_name(a, ref), dataset_name(a, ref));
  int none = 1;
  for (int e = 0; e < m->neffectors; e++)
    if (!hq_report_surface_deflected(s, e)) n += snprintf(text + n, sizeof text - (size_t)n, "%s%s", none ? "" : ", ", m->effectors[e].name), none = 0;
  snprintf(text + n, sizeof text - (size_t)n, "%s.", none ? "none" : "");
  hq_report_paragraph(f, html, text);
  hq_report_row h = {0};
  hq_report_add(&h, "manoeuvre");
  hq_report_add(&h, "case");
  for (int e = 0; e < m->neffectors; e++)
    if (hq_report_surface_deflected(s, e)) hq_report_add(&h, "%s", m->effectors[e].name);
  table_open(f, html);
  hq_report_emit(f, html, &h, 1);
  for (int mi = 0; mi < a->nmanoeuvres; mi++)
    for (int i = 0; i < s->ncells; i++) {
      const hq_study_cell *c = &s->cells[i];
      if (c->manoeuvre != mi || s->points[c->point].dataset != a->datasets[0]) continue; /* one row per case */
      hq_report_row w = {0};
      char label[300];
      hq_report_case_label(a, &s->points[c->point], label, sizeof label);
      hq_report_add(&w, "%s", a->manoeuvres[mi].type->name);
      hq_report_add(&w, "%s", label);
      int cell[HQ_ANALYSIS_MAX_LIST];
      for (int k = 0; k < nd; k++) cell[k] = hq_report_cell_with_dataset(s, i, a->datasets[k]);
      for (int e = 0; e < m->neffectors; e++) {
        if (!hq_report_surface_deflected(s, e)) continue;
        char v[HQ_REPORT_CELLW];
        int l = 0;
        for (int k = 0; k < nd; k++) {
          const hq_study_cell *o = cell[k] >= 0 ? &s->cells[cell[k]] : NULL;
          if (o && o->flown)
            l += snprintf(v + l, sizeof v - (size_t)l, "%s%.2f%s", k ? " / " : "", o->result.max_deflection[e] * DEG,
                          on_stop(o, e) ? "!" : "");
          else l += snprintf(v + l, sizeof v - (size_t)l, "%s-", k ? " / " : "");
        }
        const hq_study_cell *r = cell[ref] >= 0 ? &s->cells[cell[ref]] : NULL;
        for (int k = 0; k < nd - 1 && r && r->flown; k++) {
          const hq_study_cell *o = cell[k] >= 0 ? &s->cells[cell[k]] : NULL;
          double pct = o && o->flown ? hq_report_deflection_difference(o->result.max_deflection[e], r->result.max_deflection[e]) : NAN;
          if (isfinite(pct)) l += snprintf(v + l, sizeof v - (size_t)l, " (%+.1f %%)", pct);
        }
        hq_report_add(&w, "%s", v);
      }
      hq_report_emit(f, html, &w, 0);
    }
  table_close(f, html);
}

static int cmp_double(const void *x, const void *y)
{
  double a = *(const double *)x, b = *(const double *)y;
  return a < b ? -1 : a > b;
}

/* The datasets' difference summed up per surface: over the cases where every dataset's run was
 * met, the reference deflection is at least 1 deg and no run has the surface on its stop (a stop
 * hides how much more a surface would need). */
static void write_difference_summary(FILE *f, const hq_analysis *a, const hq_study *s, int html)
{
  if (a->ndatasets < 2) return;
  const hq_model *m = a->model;
  int ref = a->ndatasets - 1;
  double *pct = malloc(((size_t)s->ncells + 1) * sizeof *pct);
  if (!pct) return;
  hq_report_heading(f, html, "Datasets compared");
  char text[600];
  snprintf(text, sizeof text, "Difference of the required deflection against %s, %% of it, per surface: over the cases "
           "where both runs were met, the %s deflection is at least 1 deg and neither run has the surface on its stop "
           "(spec/method.md section 1: the plain VLM underestimated the required deflections by 29-44 %%).",
           dataset_name(a, ref), dataset_name(a, ref));
  hq_report_paragraph(f, html, text);
  hq_report_row h = {0};
  hq_report_add(&h, "surface");
  hq_report_add(&h, "dataset");
  hq_report_add(&h, "cases compared");
  hq_report_add(&h, "smallest");
  hq_report_add(&h, "median");
  hq_report_add(&h, "largest");
  table_open(f, html);
  hq_report_emit(f, html, &h, 1);
  for (int e = 0; e < m->neffectors; e++) {
    if (!hq_report_surface_deflected(s, e)) continue;
    for (int k = 0; k < ref; k++) {
      int n = 0;
      for (int i = 0; i < s->ncells; i++) {
        const hq_study_cell *o = &s->cells[i];
        if (s->points[o->point].dataset != a->datasets[k]) continue;
        int ri = hq_report_cell_with_dataset(s, i, a->datasets[ref]);
        const hq_study_cell *r = ri >= 0 ? &s->cells[ri] : NULL;
        if (!r || !o->flown || !r->flown || !o->result.met || !r->result.met || on_stop(o, e) || on_stop(r, e)) continue;
        if (fabs(r->result.max_deflection[e]) < 1 / DEG) continue;
        pct[n++] = hq_report_deflection_difference(o->result.max_deflection[e], r->result.max_deflection[e]);
      }
      hq_report_row w = {0};
      hq_report_add(&w, "%s", m->effectors[e].name);
      hq_report_add(&w, "%s", dataset_name(a, k));
      hq_report_add(&w, "%d", n);
      if (n) {
        qsort(pct, (size_t)n, sizeof *pct, cmp_double);
        double med = n % 2 ? pct[n / 2] : 0.5 * (pct[n / 2 - 1] + pct[n / 2]);
        hq_report_add(&w, "%+.1f %%", pct[0]);
        hq_report_add(&w, "%+.1f %%", med);
        hq_report_add(&w, "%+.1f %%", pct[n - 1]);
      } else {
        while (w.n < h.n) hq_report_add(&w, "-");
      }
      hq_report_emit(f, html, &w, 0);
    }
  }
  table_close(f, html);
  free(pct);
}

static void write_searches(FILE *f, const hq_analysis *a, const hq_study *s, int html)
{
  if (!s->nsearches) return;
  hq_report_heading(f, html, "Minimum authority");
  hq_report_paragraph(f, html, "Each search: the smallest factor k on the control's effectiveness with which the manoeuvre "
                               "is met (k not met just below it), the control's derivatives at the trim at k (Cl, Cm, Cn per "
                               "deg of the control: k times the data's) and its largest deflection in the run at k; 'not "
                               "needed': met with the control's effectiveness at 0; 'not met': not at any factor up to "
                               "k_max, with the last try's reason.");
  hq_report_row h = {0};
  hq_report_add(&h, "manoeuvre");
  hq_report_add(&h, "control");
  hq_report_add(&h, "case");
  hq_report_add(&h, "dataset");
  hq_report_add(&h, "verdict");
  hq_report_add(&h, "k (not met at)");
  hq_report_add(&h, "Cl / Cm / Cn per deg at k");
  hq_report_add(&h, "deflection at k (deg)");
  hq_report_add(&h, "tries");
  table_open(f, html);
  hq_report_emit(f, html, &h, 1);
  for (int mi = 0; mi < a->nmanoeuvres; mi++)
    for (int i = 0; i < s->nsearches; i++) {
      const hq_study_search *q = &s->searches[i];
      const hq_study_cell *c = &s->cells[q->cell];
      if (c->manoeuvre != mi) continue;
      const hq_authority_result *r = &q->result;
      const hq_analysis_point *p = &s->points[c->point];
      hq_report_row w = {0};
      char label[300];
      hq_report_case_label(a, p, label, sizeof label);
      hq_report_add(&w, "%s", a->manoeuvres[mi].type->name);
      hq_report_add(&w, "%s", a->manoeuvres[mi].control[q->control]);
      hq_report_add(&w, "%s", label);
      hq_report_add(&w, "%s", a->model->datasets[p->dataset].name);
      if (!q->done) {
        hq_report_add(&w, html ? "could not run: %.600s" : "**could not run**: %.600s", q->message);
        while (w.n < h.n) hq_report_add(&w, " ");
      } else if (r->verdict == HQ_AUTHORITY_NOT_MET) {
        hq_report_add(&w, html ? "not met at any factor: %.560s" : "**not met at any factor**: %.560s", r->reason);
        hq_report_add(&w, "> %.4g", r->k_fail);
        while (w.n < h.n - 1) hq_report_add(&w, "-");
        hq_report_add(&w, "%d", r->tries);
      } else {
        hq_report_add(&w, "%s", hq_authority_verdict_name(r->verdict));
        if (r->verdict == HQ_AUTHORITY_FOUND) hq_report_add(&w, "%.4f (%.4f)", r->k, r->k_fail);
        else hq_report_add(&w, "0");
        hq_report_add(&w, "%.4g / %.4g / %.4g", r->derivative[0] / DEG, r->derivative[1] / DEG, r->derivative[2] / DEG);
        if (isfinite(r->deflection)) hq_report_add(&w, "%.2f", r->deflection * DEG);
        else hq_report_add(&w, "-");
        hq_report_add(&w, "%d", r->tries);
      }
      hq_report_emit(f, html, &w, 0);
    }
  table_close(f, html);
}

static void case_cell(hq_report_row *w, const hq_analysis *a, const hq_study *s, int qi, const char *fmt, double v)
{
  if (qi < 0) { hq_report_add(w, "-"); return; }
  const hq_study_cell *c = &s->cells[s->searches[qi].cell];
  char label[300], num[40];
  hq_report_case_label(a, &s->points[c->point], label, sizeof label);
  snprintf(num, sizeof num, fmt, v);
  hq_report_add(w, "%s: %s, %s", num, a->manoeuvres[c->manoeuvre].type->name, label);
}

static void write_needs(FILE *f, const hq_analysis *a, const hq_study *s, int html)
{
  if (!s->nneeds) return;
  hq_report_heading(f, html, "Authority needs and sizing cases");
  hq_report_paragraph(f, html, "Per control and dataset, over every manoeuvre x condition x mass/CG case searched: the "
                               "largest factor k, the largest minimum derivative on the control's own axis (the sizing "
                               "case, spec/method.md section 1; its run at k is charted below) and the largest deflection "
                               "at k, each with its case. Searches not met at any factor are counted and the first is "
                               "named: their need lies beyond k_max or beyond what the other surfaces allow.");
  hq_report_row h = {0};
  hq_report_add(&h, "control");
  hq_report_add(&h, "dataset");
  hq_report_add(&h, "found / not needed / not met / could not run");
  hq_report_add(&h, "largest k");
  hq_report_add(&h, "sizing case: largest |derivative| per deg");
  hq_report_add(&h, "largest |deflection| at k (deg)");
  hq_report_add(&h, "not met at any factor (first)");
  table_open(f, html);
  hq_report_emit(f, html, &h, 1);
  for (int i = 0; i < s->nneeds; i++) {
    const hq_study_need *n = &s->needs[i];
    const hq_study_search *q = s->searches;
    hq_report_row w = {0};
    hq_report_add(&w, "%s", n->control);
    hq_report_add(&w, "%s", a->model->datasets[n->dataset].name);
    hq_report_add(&w, "%d / %d / %d / %d", n->found, n->not_needed, n->not_met, n->failed);
    case_cell(&w, a, s, n->k_case, "%.4f", n->k_case >= 0 ? q[n->k_case].result.k : NAN);
    char fmt[40];
    snprintf(fmt, sizeof fmt, "%s %%.4g", hq_report_axis_name(n->axis));
    case_cell(&w, a, s, n->derivative_case, fmt,
              n->derivative_case >= 0 ? fabs(q[n->derivative_case].result.derivative[n->axis]) / DEG : NAN);
    case_cell(&w, a, s, n->deflection_case, "%.2f",
              n->deflection_case >= 0 ? fabs(q[n->deflection_case].result.deflection) * DEG : NAN);
    if (n->first_not_met >= 0) {
      const hq_study_cell *c = &s->cells[q[n->first_not_met].cell];
      char label[300];
      hq_report_case_label(a, &s->points[c->point], label, sizeof label);
      hq_report_add(&w, "%d: %s, %s: %.400s", n->not_met, a->manoeuvres[c->manoeuvre].type->name, label,
                    q[n->first_not_met].result.reason);
    } else hq_report_add(&w, "none");
    hq_report_emit(f, html, &w, 0);
  }
  table_close(f, html);
  /* the sizing runs that have no chart, and why */
  char text[1600];
  int l = 0;
  for (int i = 0; i < s->nneeds && l < (int)sizeof text - 200; i++) {
    const hq_study_need *n = &s->needs[i];
    if (n->run.done && n->run.nsamples >= 2) continue;
    l += snprintf(text + l, sizeof text - (size_t)l, "%s%s (%s): %s", l ? "; " : "Sizing runs without a time history: ",
                  n->control, a->model->datasets[n->dataset].name, n->run.message);
  }
  if (l) {
    snprintf(text + l, sizeof text - (size_t)l, ".");
    hq_report_paragraph(f, html, text);
  }
  if (a->ndatasets < 2) return;
  /* the datasets' needs side by side: the sizing derivative of each against the reference's */
  int ref = a->ndatasets - 1;
  snprintf(text, sizeof text, "The sizing derivative of each dataset against %s's:", dataset_name(a, ref));
  hq_report_paragraph(f, html, text);
  hq_report_row h2 = {0};
  hq_report_add(&h2, "control");
  for (int k = 0; k < a->ndatasets; k++) hq_report_add(&h2, "%s", dataset_name(a, k));
  hq_report_add(&h2, "difference");
  table_open(f, html);
  hq_report_emit(f, html, &h2, 1);
  for (int i = 0; i + ref < s->nneeds; i += a->ndatasets) {
    hq_report_row w = {0};
    hq_report_add(&w, "%s", s->needs[i].control);
    double d[HQ_ANALYSIS_MAX_LIST];
    for (int k = 0; k < a->ndatasets; k++) {
      const hq_study_need *n = &s->needs[i + k];
      d[k] = n->derivative_case >= 0 ? fabs(s->searches[n->derivative_case].result.derivative[n->axis]) / DEG : NAN;
      if (isfinite(d[k])) hq_report_add(&w, "%s %.4g", hq_report_axis_name(n->axis), d[k]);
      else hq_report_add(&w, "-");
    }
    char v[HQ_REPORT_CELLW] = "";
    int vl = 0;
    for (int k = 0; k < ref; k++)
      if (isfinite(d[k]) && isfinite(d[ref]) && d[ref] > 0)
        vl += snprintf(v + vl, sizeof v - (size_t)vl, "%s%s %+.1f %%", vl ? "; " : "", dataset_name(a, k), 100 * (d[k] / d[ref] - 1));
    hq_report_add(&w, "%s", vl ? v : "-");
    hq_report_emit(f, html, &w, 0);
  }
  table_close(f, html);
}

void hq_report_write_manoeuvre_sections(FILE *f, const hq_analysis *a, const hq_study *s, int html)
{
  write_intro(f, a, s, html);
  write_manoeuvre_list(f, a, html);
  write_needs(f, a, s, html);
  write_verdicts(f, a, s, html);
  write_deflections(f, a, s, html);
  write_difference_summary(f, a, s, html);
  write_searches(f, a, s, html);
}
