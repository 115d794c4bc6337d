/* SPDX-License-Identifier: GPL-3.0-or-later */
/* manoeuvres.json (stable keys, README): the settings, every cell (a manoeuvre flown at a point
 * with the nominal data), every minimum-authority search, and the needs with their sizing cases. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"

static void point_keys(hq_json *j, const hq_analysis *a, const hq_analysis_point *p)
{
  const hq_model *m = a->model;
  hq_json_key(j, "id"); hq_json_string(j, p->id);
  hq_json_key(j, "condition"); hq_json_string(j, a->conditions[p->condition].label);
  hq_json_key(j, "mass_case"); hq_json_string(j, m->mass_cases[p->mass_case].name);
  hq_json_key(j, "cg_mac"); hq_json_number(j, p->cg_mac);
  hq_json_key(j, "dataset"); hq_json_string(j, m->datasets[p->dataset].name);
}

/* The pilot's gains: the bank and sideslip loops' in their form (the method's deg per rad of error, or
 * per the input's effect, 1/s^2 and 1/s). */
static void gains_json(hq_json *j, const hq_manoeuvre_settings *s)
{
  const hq_pilot_gains *g = &s->gains;
  double kb = g->bank_per_effect ? 1 : HQ_REPORT_DEG, ks = g->sideslip_per_effect ? 1 : HQ_REPORT_DEG;
  hq_json_key(j, "gains");
  hq_json_begin_object(j);
  hq_json_key(j, "kp_bank"); hq_json_quantity(j, g->kp_bank * kb, g->bank_per_effect ? "1/s^2" : "deg/rad");
  hq_json_key(j, "kd_bank"); hq_json_quantity(j, g->kd_bank * kb, g->bank_per_effect ? "1/s" : "deg*s/rad");
  hq_json_key(j, "kp_sideslip"); hq_json_quantity(j, g->kp_sideslip * ks, g->sideslip_per_effect ? "1/s^2" : "deg/rad");
  hq_json_key(j, "kd_sideslip"); hq_json_quantity(j, g->kd_sideslip * ks, g->sideslip_per_effect ? "1/s" : "deg*s/rad");
  hq_json_key(j, "kp_path"); hq_json_quantity(j, s->kp_path, "1/s");
  hq_json_key(j, "kd_path"); hq_json_quantity(j, s->kd_path, "rad/rad");
  hq_json_key(j, "kp_speed"); hq_json_quantity(j, s->kp_speed, "s/m");
  hq_json_key(j, "kd_speed"); hq_json_quantity(j, s->kd_speed, "s^2/m");
  hq_json_key(j, "ki_speed"); hq_json_quantity(j, s->ki_speed, "1/m");
  hq_json_key(j, "kp_pitch"); hq_json_quantity(j, s->kp_pitch, "1/s");
  hq_json_key(j, "ki_pitch"); hq_json_quantity(j, s->ki_pitch, "1/s^2");
  hq_json_key(j, "heading"); hq_json_quantity(j, s->heading_gain, "rad/rad");
  hq_json_end_object(j);
}

static void settings_json(hq_json *j, const hq_analysis *a)
{
  const hq_manoeuvre_settings *s = &a->manoeuvre_settings;
  hq_json_key(j, "settings");
  hq_json_begin_object(j);
  hq_json_key(j, "inputs");
  hq_json_begin_object_inline(j);
  hq_json_key(j, "roll"); hq_json_string(j, s->roll);
  hq_json_key(j, "yaw"); hq_json_string(j, s->yaw);
  hq_json_key(j, "pitch"); hq_json_string(j, s->pitch);
  hq_json_key(j, "thrust"); hq_json_string(j, s->thrust);
  hq_json_end_object(j);
  gains_json(j, s);
  hq_json_key(j, "dt"); hq_json_quantity(j, s->dt, "s");
  hq_json_key(j, "settle"); hq_json_quantity(j, s->settle, "s");
  hq_json_key(j, "failed_engine"); hq_json_int(j, s->failed_engine + 1);
  hq_json_key(j, "drag_rudder");
  if (s->drag_rudder_deflection > 0) {
    hq_json_begin_object_inline(j);
    hq_json_key(j, "input"); hq_json_string(j, s->drag_rudder);
    hq_json_key(j, "deflection"); hq_json_quantity(j, s->drag_rudder_deflection * 180.0 / M_PI, "deg");
    hq_json_end_object(j);
  } else
    hq_json_null(j);
  hq_json_key(j, "authority");
  hq_json_begin_object_inline(j);
  hq_json_key(j, "k_max"); hq_json_number(j, a->authority.k_max);
  hq_json_key(j, "tolerance"); hq_json_number(j, a->authority.tol);
  hq_json_end_object(j);
  hq_json_end_object(j);
}

static void manoeuvres_json(hq_json *j, const hq_analysis *a)
{
  hq_json_key(j, "manoeuvres");
  hq_json_begin_array(j);
  for (int m = 0; m < a->nmanoeuvres; m++) {
    const hq_analysis_manoeuvre *e = &a->manoeuvres[m];
    hq_json_begin_object(j);
    hq_json_key(j, "name"); hq_json_string(j, e->type->name);
    hq_json_key(j, "requirement"); hq_json_string(j, e->type->requirement);
    hq_json_key(j, "source"); hq_json_string(j, e->type->source);
    hq_json_key(j, "sizes"); hq_json_string(j, e->type->sizes);
    hq_json_key(j, "authority");
    hq_json_begin_array_inline(j);
    for (int k = 0; k < e->ncontrols; k++) hq_json_string(j, e->control[k]);
    hq_json_end_array(j);
    hq_json_key(j, "conditions");
    hq_json_begin_array_inline(j);
    for (int c = 0; c < a->nconditions; c++) {
      int on = !e->nconditions;
      for (int k = 0; k < e->nconditions; k++) on |= e->conditions[k] == c;
      if (on) hq_json_string(j, a->conditions[c].label);
    }
    hq_json_end_array(j);
    if (e->own_gains) gains_json(j, &e->settings); /* its own pilot gains, over the settings' */
    hq_json_end_object(j);
  }
  hq_json_end_array(j);
}

static void cell_json(hq_json *j, const hq_analysis *a, const hq_study *s, const hq_aircraft *ac, int i)
{
  const hq_study_cell *c = &s->cells[i];
  hq_json_begin_object(j);
  point_keys(j, a, &s->points[c->point]);
  hq_json_key(j, "manoeuvre"); hq_json_string(j, a->manoeuvres[c->manoeuvre].type->name);
  hq_json_key(j, "flown"); hq_json_bool(j, c->flown);
  hq_json_key(j, "reason"); hq_json_string(j, c->message);
  hq_json_key(j, "v_stall"); hq_json_quantity(j, c->v_stall, "m/s");
  hq_json_key(j, "trim");
  hq_json_begin_object_inline(j);
  hq_json_key(j, "tas"); hq_json_quantity(j, c->vt, "m/s");
  hq_json_key(j, "cas"); hq_json_quantity(j, c->cas, "m/s");
  hq_json_key(j, "mach"); hq_json_number(j, c->mach);
  hq_json_key(j, "alpha"); hq_json_quantity(j, c->alpha * HQ_REPORT_DEG, "deg");
  hq_json_end_object(j);
  hq_json_key(j, "evaluations"); hq_json_int(j, c->evaluations);
  hq_json_key(j, "result");
  if (c->flown) hq_manoeuvre_result_write_json(&c->result, ac, j);
  else hq_json_null(j);
  hq_json_end_object(j);
}

static void search_json(hq_json *j, const hq_analysis *a, const hq_study *s, const hq_aircraft *ac, int i)
{
  const hq_study_search *q = &s->searches[i];
  const hq_study_cell *c = &s->cells[q->cell];
  const hq_authority_result *r = &q->result;
  const hq_model *m = a->model;
  hq_json_begin_object(j);
  point_keys(j, a, &s->points[c->point]);
  hq_json_key(j, "manoeuvre"); hq_json_string(j, a->manoeuvres[c->manoeuvre].type->name);
  hq_json_key(j, "control"); hq_json_string(j, a->manoeuvres[c->manoeuvre].control[q->control]);
  hq_json_key(j, "done"); hq_json_bool(j, q->done);
  hq_json_key(j, "reason"); hq_json_string(j, q->done ? r->reason : q->message);
  if (q->done) {
    hq_json_key(j, "verdict"); hq_json_string(j, hq_authority_verdict_name(r->verdict));
    hq_json_key(j, "factor"); hq_json_number(j, r->k);
    hq_json_key(j, "factor_not_met"); hq_json_number(j, r->k_fail);
    hq_json_key(j, "derivatives");
    hq_json_begin_object_inline(j);
    for (int k = 0; k < 3; k++) { hq_json_key(j, hq_report_axis_name(k)); hq_json_quantity(j, r->derivative[k] / HQ_REPORT_DEG, "1/deg"); }
    hq_json_end_object(j);
    hq_json_key(j, "deflection"); hq_json_quantity(j, r->deflection * HQ_REPORT_DEG, "deg");
    hq_json_key(j, "tries"); hq_json_int(j, r->tries);
    hq_json_key(j, "effectors");
    hq_json_begin_array_inline(j);
    for (int k = 0; k < r->neffectors; k++) hq_json_string(j, m->effectors[r->effector[k]].name);
    hq_json_end_array(j);
    hq_json_key(j, "run"); hq_manoeuvre_result_write_json(&r->at_k, ac, j);
  }
  hq_json_end_object(j);
}

/* A case of the needs: the search it is and what it found. */
static void case_json(hq_json *j, const char *key, const hq_analysis *a, const hq_study *s, int qi, int axis)
{
  hq_json_key(j, key);
  if (qi < 0) { hq_json_null(j); return; }
  const hq_study_search *q = &s->searches[qi];
  const hq_study_cell *c = &s->cells[q->cell];
  hq_json_begin_object(j);
  hq_json_key(j, "search"); hq_json_int(j, qi);
  hq_json_key(j, "id"); hq_json_string(j, s->points[c->point].id);
  hq_json_key(j, "manoeuvre"); hq_json_string(j, a->manoeuvres[c->manoeuvre].type->name);
  hq_json_key(j, "factor"); hq_json_number(j, q->result.k);
  hq_json_key(j, "derivative"); hq_json_quantity(j, axis >= 0 ? q->result.derivative[axis] / HQ_REPORT_DEG : NAN, "1/deg");
  hq_json_key(j, "deflection"); hq_json_quantity(j, q->result.deflection * HQ_REPORT_DEG, "deg");
  hq_json_key(j, "reason"); hq_json_string(j, q->result.reason);
  hq_json_end_object(j);
}

static void need_json(hq_json *j, const hq_analysis *a, const hq_study *s, const hq_study_need *n)
{
  hq_json_begin_object(j);
  hq_json_key(j, "control"); hq_json_string(j, n->control);
  hq_json_key(j, "dataset"); hq_json_string(j, a->model->datasets[n->dataset].name);
  hq_json_key(j, "axis"); hq_json_string(j, hq_report_axis_name(n->axis));
  hq_json_key(j, "searches"); hq_json_int(j, n->searches);
  hq_json_key(j, "found"); hq_json_int(j, n->found);
  hq_json_key(j, "not_needed"); hq_json_int(j, n->not_needed);
  hq_json_key(j, "not_met"); hq_json_int(j, n->not_met);
  hq_json_key(j, "could_not_run"); hq_json_int(j, n->failed);
  case_json(j, "largest_factor", a, s, n->k_case, n->axis);
  case_json(j, "largest_derivative", a, s, n->derivative_case, n->axis);
  case_json(j, "largest_deflection", a, s, n->deflection_case, n->axis);
  case_json(j, "first_not_met", a, s, n->first_not_met, n->axis);
  hq_json_key(j, "sizing_run");
  hq_json_begin_object_inline(j);
  hq_json_key(j, "flown"); hq_json_bool(j, n->run.done);
  hq_json_key(j, "note"); hq_json_string(j, n->run.message);
  hq_json_key(j, "samples"); hq_json_int(j, n->run.nsamples);
  hq_json_end_object(j);
  hq_json_end_object(j);
}

hq_status hq_report_write_manoeuvres_json(FILE *f, const hq_report *rep)
{
  const hq_analysis *a = rep->a;
  const hq_study *s = rep->s;
  static const hq_aircraft blank; /* the results' writer reads only the model's names */
  hq_aircraft ac = blank;
  ac.model = a->model;
  hq_json j;
  hq_json_init(&j, f);
  hq_json_begin_object(&j);
  hq_json_key(&j, "study"); hq_json_string(&j, a->name);
  hq_json_key(&j, "model"); hq_json_string(&j, a->model->name);
  settings_json(&j, a);
  manoeuvres_json(&j, a);
  hq_json_key(&j, "cells");
  hq_json_begin_array(&j);
  for (int i = 0; i < s->ncells; i++) cell_json(&j, a, s, &ac, i);
  hq_json_end_array(&j);
  hq_json_key(&j, "searches");
  hq_json_begin_array(&j);
  for (int i = 0; i < s->nsearches; i++) search_json(&j, a, s, &ac, i);
  hq_json_end_array(&j);
  hq_json_key(&j, "needs");
  hq_json_begin_array(&j);
  for (int i = 0; i < s->nneeds; i++) need_json(&j, a, s, &s->needs[i]);
  hq_json_end_array(&j);
  hq_json_end_object(&j);
  hq_json_finish(&j);
  return HQ_OK;
}
