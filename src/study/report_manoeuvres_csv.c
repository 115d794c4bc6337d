/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The CSV files of the manoeuvre report: manoeuvres.csv (one row per cell: a manoeuvre at a point
 * with the nominal data, its verdict and every surface's largest deflection), authority.csv (one
 * row per search) and needs.csv (one row per control and dataset, with the sizing cases). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"

static void number(FILE *f, double v)
{
  if (isfinite(v)) fprintf(f, ",%.6g", v);
  else fputc(',', f);
}

static void point_columns(FILE *f, const hq_analysis *a, const hq_analysis_point *p)
{
  const hq_model *m = a->model;
  hq_report_csv_quoted(f, p->id);
  fputc(',', f);
  hq_report_csv_quoted(f, a->conditions[p->condition].label);
  fprintf(f, ",%s", m->mass_cases[p->mass_case].name);
  number(f, p->cg_mac);
  fprintf(f, ",%s", m->datasets[p->dataset].name);
}

hq_status hq_report_write_manoeuvres_csv(FILE *f, const hq_report *rep)
{
  const hq_analysis *a = rep->a;
  const hq_study *s = rep->s;
  const hq_model *m = a->model;
  fprintf(f, "id,condition,mass case,cg [MAC],dataset,manoeuvre,verdict,first failed,first failed at [s],deciding check,"
             "margin,margin unit,TAS [m/s],CAS [m/s],Mach,alpha [deg],V_stall [m/s]");
  for (int e = 0; e < m->neffectors; e++) fprintf(f, ",%s max [deg],%s to stop [deg]", m->effectors[e].name, m->effectors[e].name);
  fprintf(f, ",evaluations,reason,saturation\n");
  for (int i = 0; i < s->ncells; i++) {
    const hq_study_cell *c = &s->cells[i];
    const hq_manoeuvre_result *r = &c->result;
    point_columns(f, a, &s->points[c->point]);
    fprintf(f, ",%s,%s", a->manoeuvres[c->manoeuvre].type->name, !c->flown ? "not flown" : r->met ? "met" : "not met");
    if (c->flown && r->first_failed >= 0) {
      fputc(',', f);
      hq_report_csv_quoted(f, r->check[r->first_failed].name);
      number(f, r->check[r->first_failed].time);
    } else fprintf(f, ",,");
    int k = c->flown ? hq_report_deciding_check(r) : -1;
    if (k >= 0) {
      fputc(',', f);
      hq_report_csv_quoted(f, r->check[k].name);
      number(f, hq_report_check_value(&r->check[k], r->check[k].margin));
      fprintf(f, ",%s", r->check[k].unit);
    } else fprintf(f, ",,,");
    number(f, c->vt);
    number(f, c->cas);
    number(f, c->mach);
    number(f, c->alpha * HQ_REPORT_DEG);
    number(f, c->v_stall);
    for (int e = 0; e < m->neffectors; e++) {
      if (c->flown) {
        number(f, r->max_deflection[e] * HQ_REPORT_DEG);
        number(f, r->run.evaluations || r->nloops ? r->stop_margin[e] * HQ_REPORT_DEG : NAN);
      } else fprintf(f, ",,");
    }
    fprintf(f, ",%d,", c->evaluations);
    hq_report_csv_quoted(f, c->flown ? r->run.reason : c->message);
    fputc(',', f);
    hq_report_csv_quoted(f, c->flown ? r->saturation : "");
    fputc('\n', f);
  }
  return HQ_OK;
}

static const char *search_verdict(const hq_study_search *q)
{
  return q->done ? hq_authority_verdict_name(q->result.verdict) : "could not run";
}

hq_status hq_report_write_authority_csv(FILE *f, const hq_report *rep)
{
  const hq_analysis *a = rep->a;
  const hq_study *s = rep->s;
  fprintf(f, "id,condition,mass case,cg [MAC],dataset,manoeuvre,control,verdict,factor,factor not met,Cl [1/deg],"
             "Cm [1/deg],Cn [1/deg],deflection [deg],tries,reason\n");
  for (int i = 0; i < s->nsearches; i++) {
    const hq_study_search *q = &s->searches[i];
    const hq_study_cell *c = &s->cells[q->cell];
    const hq_authority_result *r = &q->result;
    point_columns(f, a, &s->points[c->point]);
    fprintf(f, ",%s,%s,%s", a->manoeuvres[c->manoeuvre].type->name, a->manoeuvres[c->manoeuvre].control[q->control],
            search_verdict(q));
    if (q->done) {
      number(f, r->k);
      number(f, r->k_fail);
      for (int k = 0; k < 3; k++) number(f, r->derivative[k] / HQ_REPORT_DEG);
      number(f, r->deflection * HQ_REPORT_DEG);
      fprintf(f, ",%d,", r->tries);
      hq_report_csv_quoted(f, r->reason);
    } else {
      fprintf(f, ",,,,,,,,");
      hq_report_csv_quoted(f, q->message);
    }
    fputc('\n', f);
  }
  return HQ_OK;
}

static void case_columns(FILE *f, const hq_analysis *a, const hq_study *s, int qi, double v)
{
  if (qi < 0) { fprintf(f, ",,,"); return; }
  const hq_study_cell *c = &s->cells[s->searches[qi].cell];
  number(f, v);
  fputc(',', f);
  hq_report_csv_quoted(f, s->points[c->point].id);
  fprintf(f, ",%s", a->manoeuvres[c->manoeuvre].type->name);
}

hq_status hq_report_write_needs_csv(FILE *f, const hq_report *rep)
{
  const hq_analysis *a = rep->a;
  const hq_study *s = rep->s;
  fprintf(f, "control,dataset,axis,searches,found,not needed,not met,could not run,largest factor,its case,its manoeuvre,"
             "largest |derivative| [1/deg],its case,its manoeuvre,largest |deflection| [deg],its case,its manoeuvre,"
             "first not met,its manoeuvre,its reason\n");
  for (int i = 0; i < s->nneeds; i++) {
    const hq_study_need *n = &s->needs[i];
    fprintf(f, "%s,%s,%s,%d,%d,%d,%d,%d", n->control, a->model->datasets[n->dataset].name, hq_report_axis_name(n->axis),
            n->searches, n->found, n->not_needed, n->not_met, n->failed);
    const hq_study_search *q = s->searches;
    case_columns(f, a, s, n->k_case, n->k_case >= 0 ? q[n->k_case].result.k : NAN);
    case_columns(f, a, s, n->derivative_case,
                 n->derivative_case >= 0 ? fabs(q[n->derivative_case].result.derivative[n->axis]) / HQ_REPORT_DEG : NAN);
    case_columns(f, a, s, n->deflection_case,
                 n->deflection_case >= 0 ? fabs(q[n->deflection_case].result.deflection) * HQ_REPORT_DEG : NAN);
    if (n->first_not_met >= 0) {
      const hq_study_cell *c = &s->cells[q[n->first_not_met].cell];
      fputc(',', f);
      hq_report_csv_quoted(f, s->points[c->point].id);
      fprintf(f, ",%s,", a->manoeuvres[c->manoeuvre].type->name);
      hq_report_csv_quoted(f, q[n->first_not_met].result.reason);
    } else fprintf(f, ",,,");
    fputc('\n', f);
  }
  return HQ_OK;
}
