/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The candidates of a region from the vortex lattice (hqkit/sizing.h). */
#include <math.h>
#include <stdlib.h>

#include "hqkit/sizing.h"

hq_status hq_sizing_candidates_from_lattice(const hq_avl *g, const hq_vlm_options *o, const hq_vlm_region *rg, int naxes,
                                            int ncase, const hq_sizing_condition *cases, double *area, double *power,
                                            hq_diag *d)
{
  if (!g || !rg || !cases || !area || !power || ncase < 1 || (naxes != 1 && naxes != 2))
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing candidates: bad arguments (%d cases, %d axes)", ncase, naxes);
  for (int c = 0; c < ncase; c++)
    if (!isfinite(cases[c].alpha) || !(cases[c].mach >= 0 && cases[c].mach < 1) || !isfinite(cases[c].factor))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing case %d: alpha %g rad, Mach %g, factor %g (finite, Mach in "
                         "[0, 1))", c + 1, cases[c].alpha, cases[c].mach, cases[c].factor);
  int np = rg->nstrip, nh = rg->nhinge, ncol = np * nh;
  double *parts = malloc((size_t)ncol * HQ_VLM_NCOEF * sizeof *parts);
  if (!parts) return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "sizing candidates: out of memory");
  hq_vlm_options vo;
  if (o) vo = *o;
  else hq_vlm_options_default(&vo);
  hq_vlm *v = NULL;
  hq_status s = HQ_OK;
  for (int c = 0; c < ncase && !s; c++) {
    if (!v || cases[c].mach != vo.mach) {
      hq_vlm_free(v);
      v = NULL;
      vo.mach = cases[c].mach;
      if ((s = hq_vlm_alloc(g, &vo, &v, d))) break;
      if (c == 0 && (s = hq_vlm_region_areas(v, rg, area, d))) break;
    }
    hq_vlm_cond cond;
    hq_vlm_cond_init(v, &cond, cases[c].alpha);
    /* pitch and roll from the pair moved alike and opposite; yaw with the region's own pairing */
    static const int coef2[2] = {HQ_VLM_CM, HQ_VLM_CROLL_B};
    for (int a = 0; a < naxes && !s; a++) {
      hq_vlm_region r = *rg;
      if (naxes == 2) r.sgndup = a == 0 ? 1.0 : -1.0;
      if ((s = hq_vlm_region_derivs(v, &cond, &r, parts, NULL, d))) break;
      int k = naxes == 2 ? coef2[a] : HQ_VLM_CYAW_B;
      for (int j = 0; j < ncol; j++)
        power[((size_t)c * ncol + j) * naxes + a] = cases[c].factor * parts[(size_t)j * HQ_VLM_NCOEF + k];
    }
  }
  hq_vlm_free(v);
  free(parts);
  return s;
}
