/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A layout's surfaces as model tables (hqkit/sizing.h, hq_sizing_layout_tables): every part and
 * hinge of the region, each side on its own, solved once per grid point from one factorisation
 * per Mach; a surface's side is the sum of its parts' (the lattice is linear in the deflection). */
#include <math.h>
#include <stdlib.h>

#include "hqkit/sizing.h"
#include "hqkit/vlm/tables.h"

/* the lattice's body-axis outputs in the model's coefficient order (CX CY CZ Cl Cm Cn) */
static const int coef_src[HQ_VLMT_NCOEF] = {HQ_VLM_CX, HQ_VLM_CY, HQ_VLM_CZ, HQ_VLM_CROLL_B, HQ_VLM_CM, HQ_VLM_CYAW_B};

hq_status hq_sizing_layout_tables(const hq_avl *g, const hq_vlm_options *o, const hq_vlm_region *rg, int nsurf,
                                  const hq_sizing_surface *surf, int nalpha, const double *alpha, int nmach,
                                  const double *mach, double *out, hq_diag *d)
{
  if (!g || !rg || nsurf < 1 || !surf || nalpha < 1 || nmach < 1 || !alpha || !mach || !out)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "layout tables: bad arguments");
  for (int j = 0; j < nsurf; j++)
    if (surf[j].s0 < 0 || surf[j].s1 < surf[j].s0 || surf[j].s1 >= rg->nstrip || surf[j].hinge < 0 ||
        surf[j].hinge >= rg->nhinge)
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "layout tables: surface %d (parts %d..%d, hinge %d) is not in the "
                         "region (%d parts, %d hinges)", j + 1, surf[j].s0 + 1, surf[j].s1 + 1, surf[j].hinge + 1,
                         rg->nstrip, rg->nhinge);
  for (int im = 0; im < nmach; im++)
    if (!(mach[im] >= 0 && mach[im] < 1))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "layout tables: Mach %g outside [0, 1)", mach[im]);
  size_t ncol = (size_t)rg->nstrip * rg->nhinge;
  double *cols = malloc(2 * ncol * HQ_VLM_NCOEF * sizeof *cols);
  if (!cols) {
    return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "layout tables: out of memory");
  }
  hq_vlm_options vo;
  if (o) vo = *o;
  else hq_vlm_options_default(&vo);
  hq_status s = HQ_OK;
  hq_vlm_region r = *rg;
  r.split_sides = 1; /* each side's parts on their own: the defined side's columns, then the image's */
  const double *right = cols, *left = cols + ncol * HQ_VLM_NCOEF;
  for (int im = 0; im < nmach && !s; im++) {
    vo.mach = mach[im];
    hq_vlm *v = NULL;
    if ((s = hq_vlm_alloc(g, &vo, &v, d))) break;
    for (int ia = 0; ia < nalpha && !s; ia++) {
      hq_vlm_cond c;
      hq_vlm_cond_init(v, &c, alpha[ia]);
      if ((s = hq_vlm_region_derivs(v, &c, &r, cols, NULL, d))) break;
      for (int j = 0; j < nsurf; j++) {
        double cr[HQ_VLM_NCOEF], cl[HQ_VLM_NCOEF];
        hq_vlm_candidate(rg, right, surf[j].s0, surf[j].s1, surf[j].hinge, cr);
        hq_vlm_candidate(rg, left, surf[j].s0, surf[j].s1, surf[j].hinge, cl);
        for (int k = 0; k < HQ_VLMT_NCOEF; k++) {
          double vr = cr[coef_src[k]], vl = cl[coef_src[k]];
          out[(((size_t)(j * 2 + 0) * HQ_VLMT_NCOEF + k) * nalpha + ia) * nmach + im] = vl;
          out[(((size_t)(j * 2 + 1) * HQ_VLMT_NCOEF + k) * nalpha + ia) * nmach + im] = vr;
        }
      }
    }
    hq_vlm_free(v);
  }
  free(cols);
  return s;
}
