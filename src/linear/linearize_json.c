/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A linear model as JSON with its accuracy: the state-space object of hq_statespace_write_json
 * plus, per state and input column, the step, the Richardson error estimate and the flags, and
 * the operating point (the trim residual xdot0 tells how steady the point was). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hqkit/linear/linearize.h"

static void column(FILE *f, const char *name, const char *unit, const hq_jac_column *c, int last)
{
  fprintf(f, "    {\"name\": \"%s\", \"unit\": \"%s\", \"step\": %.6g, \"rel_error\": %.6g, \"kink\": %.6g, "
             "\"inaccurate\": %s, \"kink_inside_step\": %s, \"out_of_table_range\": %s}%s\n",
          name, unit, c->step, c->rel_err, c->kink, (c->flags & HQ_JAC_INACCURATE) ? "true" : "false",
          (c->flags & HQ_JAC_KINK) ? "true" : "false", (c->flags & HQ_JAC_OUT_OF_RANGE) ? "true" : "false",
          last ? "" : ",");
}

hq_status hq_linearization_write_json(const hq_linearization *lin, FILE *f, hq_diag *d)
{
  const hq_statespace *ss = lin->ss;
  char *buf = NULL;
  size_t len = 0;
  FILE *mem = open_memstream(&buf, &len);
  if (!mem) return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "out of memory");
  hq_status st = hq_statespace_write_json(ss, mem, d);
  fclose(mem);
  if (st) { free(buf); return st; }
  char *end = strrchr(buf, '}'); /* reopen the object to add the accuracy */
  if (!end) { free(buf); return hq_diag_set(d, HQ_EINTERNAL, NULL, 0, 0, "unexpected state-space JSON"); }
  while (end > buf && (end[-1] == '\n' || end[-1] == ' ')) end--;
  fwrite(buf, 1, (size_t)(end - buf), f);
  free(buf);
  fprintf(f, ",\n  \"state_columns\": [\n");
  for (size_t i = 0; i < ss->n; i++) column(f, ss->x[i].name, ss->x[i].unit, &lin->x_col[i], i + 1 == ss->n);
  fprintf(f, "  ],\n  \"input_columns\": [\n");
  for (size_t i = 0; i < ss->m; i++) column(f, ss->u[i].name, ss->u[i].unit, &lin->u_col[i], i + 1 == ss->m);
  fprintf(f, "  ],\n  \"x0\": [");
  for (size_t i = 0; i < ss->n; i++) fprintf(f, "%s%.17g", i ? ", " : "", lin->x0[i]);
  fprintf(f, "],\n  \"xdot0\": [");
  for (size_t i = 0; i < ss->n; i++) fprintf(f, "%s%.17g", i ? ", " : "", lin->xdot0[i]);
  fprintf(f, "],\n  \"unreliable_columns\": %zu,\n  \"evaluations\": %ld\n}\n", lin->n_unreliable, lin->evaluations);
  return ferror(f) ? hq_diag_set(d, HQ_EIO, NULL, 0, 0, "write error") : HQ_OK;
}
