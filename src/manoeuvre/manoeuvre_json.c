/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A manoeuvre's result as JSON (hqkit manoeuvre --json; reports). */
#include <math.h>
#include <string.h>

#include "hqkit/core/json.h"
#include "hqkit/manoeuvre.h"

#define DEG (180.0 / M_PI)

/* a check's value in its printed unit */
static void check_quantity(hq_json *j, const hq_manoeuvre_check *c, double v)
{
  hq_json_quantity(j, v * hq_manoeuvre_check_scale(c), c->unit);
}

void hq_manoeuvre_result_write_json(const hq_manoeuvre_result *r, const hq_aircraft *ac, hq_json *j)
{
  const hq_model *m = ac->model;
  hq_json_begin_object(j);
  hq_json_key(j, "manoeuvre"); hq_json_string(j, r->type ? r->type->name : "?");
  if (r->type) {
    hq_json_key(j, "requirement"); hq_json_string(j, r->type->requirement);
    hq_json_key(j, "source"); hq_json_string(j, r->type->source);
    hq_json_key(j, "sizes"); hq_json_string(j, r->type->sizes);
  }
  hq_json_key(j, "met"); hq_json_bool(j, r->met);
  hq_json_key(j, "first_failed");
  if (r->first_failed >= 0) {
    hq_json_begin_object_inline(j);
    hq_json_key(j, "check"); hq_json_string(j, r->check[r->first_failed].name);
    hq_json_key(j, "time"); hq_json_quantity(j, r->check[r->first_failed].time, "s");
    char sat[400];
    hq_manoeuvre_saturated_before(r, r->check[r->first_failed].time, sat, sizeof sat);
    hq_json_key(j, "saturated_before");
    if (sat[0]) hq_json_string(j, sat);
    else hq_json_null(j);
    hq_json_end_object(j);
  } else {
    hq_json_null(j);
  }
  hq_json_key(j, "saturation");
  if (r->saturation[0]) hq_json_string(j, r->saturation);
  else hq_json_null(j);
  hq_json_key(j, "checks");
  hq_json_begin_array(j);
  for (int i = 0; i < r->nchecks; i++) {
    const hq_manoeuvre_check *c = &r->check[i];
    hq_json_begin_object(j);
    hq_json_key(j, "name"); hq_json_string(j, c->name);
    hq_json_key(j, "met"); hq_json_bool(j, c->met);
    hq_json_key(j, "value"); check_quantity(j, c, c->value);
    hq_json_key(j, "limit"); check_quantity(j, c, c->limit);
    hq_json_key(j, "margin"); check_quantity(j, c, c->margin);
    hq_json_key(j, "time"); hq_json_quantity(j, c->time, "s");
    hq_json_end_object(j);
  }
  hq_json_end_array(j);
  hq_json_key(j, "surfaces");
  hq_json_begin_array(j);
  for (int k = 0; k < m->neffectors; k++) {
    hq_json_begin_object(j);
    hq_json_key(j, "name"); hq_json_string(j, m->effectors[k].name);
    hq_json_key(j, "max_deflection"); hq_json_quantity(j, r->max_deflection[k] * DEG, "deg");
    hq_json_key(j, "max_rate"); hq_json_quantity(j, r->max_rate[k] * DEG, "deg/s");
    hq_json_key(j, "stop_margin"); hq_json_quantity(j, r->stop_margin[k] * DEG, "deg");
    hq_json_key(j, "limits");
    hq_json_begin_array_inline(j);
    hq_json_quantity(j, m->effectors[k].min * DEG, "deg");
    hq_json_quantity(j, m->effectors[k].max * DEG, "deg");
    hq_json_end_array(j);
    hq_json_key(j, "on_stop"); hq_json_quantity(j, r->on_stop[k], "s");
    hq_json_key(j, "on_stop_from"); hq_json_quantity(j, r->on_stop_from[k], "s");
    hq_json_end_object(j);
  }
  hq_json_end_array(j);
  hq_json_key(j, "loops");
  hq_json_begin_array(j);
  for (int k = 0; k < r->nloops; k++) {
    hq_json_begin_object_inline(j);
    hq_json_key(j, "input"); hq_json_string(j, r->loop_input[k]);
    hq_json_key(j, "axis"); hq_json_string(j, hq_manoeuvre_axis_name(r->loop_holds[k]));
    hq_json_key(j, "saturated"); hq_json_quantity(j, r->saturated[k], "s");
    hq_json_key(j, "saturated_from"); hq_json_quantity(j, r->saturated_from[k], "s");
    hq_json_end_object(j);
  }
  hq_json_end_array(j);
  hq_json_key(j, "run");
  hq_json_begin_object(j);
  hq_json_key(j, "stop"); hq_json_string(j, hq_sim_stop_name(r->run.stop));
  hq_json_key(j, "reason"); hq_json_string(j, r->run.reason);
  hq_json_key(j, "time"); hq_json_quantity(j, r->run.t, "s");
  hq_json_key(j, "evaluations"); hq_json_int(j, r->run.evaluations);
  hq_json_end_object(j);
  hq_json_end_object(j);
}
