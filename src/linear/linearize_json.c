/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A linear model as JSON with its accuracy: the state-space object of hq_statespace_write_json
 * plus, per state and input column, the step, the Richardson error estimate and the flags, and
 * the operating point (the trim residual xdot0 tells how steady the point was). */
#include <stdio.h>

#include "hqkit/core/json.h"
#include "hqkit/linear/linearize.h"

/* One column's accuracy on one line; its numbers with 6 digits (estimates, not data). */
static void column(hq_json *j, const char *name, const char *unit, const hq_jac_column *c)
{
  hq_json_begin_object_inline(j);
  hq_json_key(j, "name"); hq_json_string(j, name);
  hq_json_key(j, "unit"); hq_json_string(j, unit);
  hq_json_key(j, "step"); hq_json_number_digits(j, c->step, 6);
  hq_json_key(j, "rel_error"); hq_json_number_digits(j, c->rel_err, 6);
  hq_json_key(j, "kink"); hq_json_number_digits(j, c->kink, 6);
  hq_json_key(j, "inaccurate"); hq_json_bool(j, (c->flags & HQ_JAC_INACCURATE) != 0);
  hq_json_key(j, "kink_inside_step"); hq_json_bool(j, (c->flags & HQ_JAC_KINK) != 0);
  hq_json_key(j, "out_of_table_range"); hq_json_bool(j, (c->flags & HQ_JAC_OUT_OF_RANGE) != 0);
  hq_json_end_object(j);
}

static void vector(hq_json *j, const char *key, const double *v, size_t n)
{
  hq_json_key(j, key);
  hq_json_begin_array_inline(j);
  for (size_t i = 0; i < n; i++) hq_json_number_digits(j, v[i], 17);
  hq_json_end_array(j);
}

hq_status hq_linearization_write_json(const hq_linearization *lin, FILE *f, hq_diag *d)
{
  const hq_statespace *ss = lin->ss;
  hq_status st = hq_statespace_validate(ss, d);
  if (st) return st;
  hq_json j;
  hq_json_init(&j, f);
  hq_json_begin_object(&j);
  hq_statespace_json_members(ss, &j, d);
  hq_json_key(&j, "state_columns");
  hq_json_begin_array(&j);
  for (size_t i = 0; i < ss->n; i++) column(&j, ss->x[i].name, ss->x[i].unit, &lin->x_col[i]);
  hq_json_end_array(&j);
  hq_json_key(&j, "input_columns");
  hq_json_begin_array(&j);
  for (size_t i = 0; i < ss->m; i++) column(&j, ss->u[i].name, ss->u[i].unit, &lin->u_col[i]);
  hq_json_end_array(&j);
  vector(&j, "x0", lin->x0, ss->n);
  vector(&j, "xdot0", lin->xdot0, ss->n);
  hq_json_key(&j, "unreliable_columns"); hq_json_int(&j, (long)lin->n_unreliable);
  hq_json_key(&j, "evaluations"); hq_json_int(&j, lin->evaluations);
  hq_json_end_object(&j);
  hq_json_finish(&j);
  return ferror(f) ? hq_diag_set(d, HQ_EIO, NULL, 0, 0, "write error") : HQ_OK;
}
