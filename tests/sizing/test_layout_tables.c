/* SPDX-License-Identifier: GPL-3.0-or-later */
/* hq_sizing_layout_tables against the Flying-V model's own lattice tables (models/flying-v/vlm,
 * written by hqkit vlm --tables with the controls per side, 7 significant digits): a layout of
 * one surface over the elevon's span (y 21.5 .. 30.5 m, x/c 0.75) and one over the whole winglet
 * at the rudder's hinge (x/c 0.5) must give the elevon_left/right and rudder_left/right tables
 * on the model's grid; a surface split in two parts sums to the one; bad surfaces are refused. */
#include <stdlib.h>

#include "check.h"
#include "load_model.h"
#include "hqkit/sizing.h"

#define DEG (M_PI / 180.0)

static const char *const cnames[6] = {"CX", "CY", "CZ", "Cl", "Cm", "Cn"};

/* Compare the layout's surface 0 with the model's tables NAME_left, NAME_right. */
static double compare(const hq_model *m, const char *name, const double *out, int na, int nm)
{
  double worst = 0;
  for (int side = 0; side < 2; side++)
    for (int k = 0; k < 6; k++) {
      char tn[64];
      snprintf(tn, sizeof tn, "vlm_%s_%s_%s", cnames[k], name, side ? "right" : "left");
      int t = hq_model_table_index(m, tn);
      for (int i = 0; i < na * nm; i++) {
        double want = t >= 0 ? m->tables[t].table->values[i] : 0.0;
        double got = out[((size_t)(side * 6 + k) * na) * nm + i];
        /* the files' 7 digits, and their zero below 1e-9 */
        double tol = fmax(1e-6 * fabs(want), 2e-9);
        worst = fmax(worst, fabs(got - want) / tol);
      }
    }
  return worst;
}

int main(void)
{
  hq_model *m = load("models/flying-v/flying-v.yaml");
  hq_avl *g = NULL;
  hq_diag d;
  CHECK(hq_avl_read("models/flying-v/flying-v.avl", &g, &d) == HQ_OK);
  if (!m || !g) CHECK_DONE();
  const hq_table *grid = m->tables[hq_model_table_index(m, "vlm_Cm_elevon_left")].table;
  int na = grid->n[0], nm = grid->n[1];
  double *out = malloc((size_t)2 * 2 * 6 * na * nm * sizeof *out);
  int wing = hq_avl_surface_index(g, "Wing"), winglet = hq_avl_surface_index(g, "Winglet");
  CHECK(wing >= 0 && winglet >= 0 && out);

  /* the elevon: y 21.5 .. 30.5 m of the wing's 32 m arc, one part, hinge 0.75 */
  double span = hq_avl_surface_span(&g->surfaces[wing]);
  double xh[2] = {0.85, 0.75};
  hq_vlm_region rg = {wing, 21.5 / span, 30.5 / span, 1, 2, xh, 1.0, 0};
  hq_sizing_surface s = {0, 0, 1, 3};
  CHECK(hq_sizing_layout_tables(g, NULL, &rg, 1, &s, na, grid->bp[0], nm, grid->bp[1], out, &d) == HQ_OK);
  double e = compare(m, "elevon", out, na, nm);
  printf("elevon: worst error %.3g of the tolerance\n", e);
  CHECK(e <= 1.0);

  /* the same span in two parts at two surfaces sums to the one */
  hq_vlm_region rg2 = rg;
  rg2.nstrip = 2;
  hq_sizing_surface two[2] = {{0, 0, 1, 1}, {1, 1, 1, 2}};
  double *out2 = malloc((size_t)2 * 2 * 6 * na * nm * sizeof *out2);
  CHECK(hq_sizing_layout_tables(g, NULL, &rg2, 2, two, na, grid->bp[0], nm, grid->bp[1], out2, &d) == HQ_OK);
  double sum_err = 0;
  size_t per = (size_t)2 * 6 * na * nm;
  for (size_t i = 0; i < per; i++) sum_err = fmax(sum_err, fabs(out2[i] + out2[per + i] - out[i]));
  CHECK(sum_err < 1e-12);

  /* the rudders: the whole winglet, hinge 0.5 */
  double xr[1] = {0.5};
  hq_vlm_region rr = {winglet, 0, 1, 1, 1, xr, -1.0, 0};
  hq_sizing_surface r = {0, 0, 0, 1};
  CHECK(hq_sizing_layout_tables(g, NULL, &rr, 1, &r, na, grid->bp[0], nm, grid->bp[1], out, &d) == HQ_OK);
  e = compare(m, "rudder", out, na, nm);
  printf("rudder: worst error %.3g of the tolerance\n", e);
  CHECK(e <= 1.0);

  /* bad requests */
  hq_sizing_surface bad = {0, 1, 0, 1}; /* parts 1..2 of a one-part region */
  CHECK(hq_sizing_layout_tables(g, NULL, &rr, 1, &bad, na, grid->bp[0], nm, grid->bp[1], out, &d) == HQ_EUSAGE);
  bad = (hq_sizing_surface){0, 0, 1, 1}; /* hinge 2 of one */
  CHECK(hq_sizing_layout_tables(g, NULL, &rr, 1, &bad, na, grid->bp[0], nm, grid->bp[1], out, &d) == HQ_EUSAGE);
  double mach_bad[1] = {1.2};
  CHECK(hq_sizing_layout_tables(g, NULL, &rr, 1, &r, na, grid->bp[0], 1, mach_bad, out, &d) == HQ_EUSAGE);
  free(out);
  free(out2);
  hq_avl_free(g);
  hq_model_free(m);
  CHECK_DONE();
}
