/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Typed access to model-file nodes, each failure naming file:line:column. */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "load.h"

hq_status hq_load_position(hq_load *L, hq_ynode *n, double pos[3])
{
  hq_status s = hq_yread_expect(&L->r, n, HQ_YNODE_SEQUENCE, "position");
  if (s) return s;
  if (n->n != 3) return hq_ynode_error(L->r.doc, n, L->r.d, "position: expected [x, y, z], got %d values", n->n);
  for (int i = 0; i < 3; i++)
    if ((s = hq_yread_quantity(&L->r, n->items[i], HQ_DIM_LENGTH, &pos[i]))) return s;
  if (L->positions_structural) { /* x aft, y right, z up -> body x forward, z down */
    pos[0] = -pos[0];
    pos[2] = -pos[2];
  }
  return HQ_OK;
}

hq_status hq_load_expr(hq_load *L, hq_ynode *n, const char *text, hq_expr *e)
{
  char err[300];
  int off = 0;
  if (hq_expr_compile(e, text, hq_model_var_lookup, L->m, &off, err, sizeof err))
    return hq_diag_set(L->r.d, HQ_EINPUT, L->r.doc->path, n->line, n->column + (off > 0 ? off : 0),
                       "in expression '%s': %s", text, err);
  return HQ_OK;
}
