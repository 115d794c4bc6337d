/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The candidates of a region from the vortex lattice (hqkit/sizing.h), the cases split over threads. */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>

#include "hqkit/sizing.h"

typedef struct {
  const hq_avl *g;
  const hq_vlm_options *o;
  const hq_vlm_region *rg;
  int naxes, c0, c1;          /* the cases [c0, c1) */
  const hq_sizing_condition *cases;
  double *area, *power;
  hq_status status;
  hq_diag d;
} chunk;

/* The cases of one chunk, in order: a lattice per run of one Mach. */
static void *run_chunk(void *arg)
{
  chunk *k = arg;
  const hq_vlm_region *rg = k->rg;
  const hq_sizing_condition *cases = k->cases;
  int naxes = k->naxes, np = rg->nstrip, nh = rg->nhinge, ncol = np * nh;
  double *power = k->power;
  hq_diag *d = &k->d;
  double *parts = malloc((size_t)naxes * ncol * HQ_VLM_NCOEF * sizeof *parts);
  if (!parts) {
    k->status = hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "sizing candidates: out of memory");
    return NULL;
  }
  hq_vlm_options vo;
  if (k->o) vo = *k->o;
  else hq_vlm_options_default(&vo);
  hq_vlm *v = NULL;
  hq_status s = HQ_OK;
  for (int c = k->c0; c < k->c1 && !s; c++) {
    if (!v || cases[c].mach != vo.mach) {
      hq_vlm_free(v);
      v = NULL;
      vo.mach = cases[c].mach;
      if ((s = hq_vlm_alloc(k->g, &vo, &v, d))) break;
      if (c == 0 && (s = hq_vlm_region_areas(v, rg, k->area, d))) break;
    }
    hq_vlm_cond cond;
    hq_vlm_cond_init(v, &cond, cases[c].alpha);
    /* pitch and roll from the pair moved alike and opposite; yaw with the region's own pairing;
     * the axes' regions at one base state */
    static const int coef2[2] = {HQ_VLM_CM, HQ_VLM_CROLL_B};
    hq_vlm_region r[2] = {*rg, *rg};
    double *out[2] = {parts, parts + (size_t)ncol * HQ_VLM_NCOEF};
    if (naxes == 2) r[0].sgndup = 1.0, r[1].sgndup = -1.0;
    if ((s = hq_vlm_regions_derivs(v, &cond, naxes, r, out, NULL, d))) break;
    for (int a = 0; a < naxes; a++) {
      int kk = naxes == 2 ? coef2[a] : HQ_VLM_CYAW_B;
      for (int j = 0; j < ncol; j++)
        power[((size_t)c * ncol + j) * naxes + a] = cases[c].factor * out[a][(size_t)j * HQ_VLM_NCOEF + kk];
    }
  }
  hq_vlm_free(v);
  free(parts);
  k->status = s;
  return NULL;
}

hq_status hq_sizing_candidates_threads(const hq_avl *g, const hq_vlm_options *o, const hq_vlm_region *rg, int naxes,
                                       int ncase, const hq_sizing_condition *cases, double *area, double *power,
                                       int nthreads, hq_diag *d)
{
  if (!g || !rg || !cases || !area || !power || ncase < 1 || (naxes != 1 && naxes != 2))
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing candidates: bad arguments (%d cases, %d axes)", ncase, naxes);
  for (int c = 0; c < ncase; c++)
    if (!isfinite(cases[c].alpha) || !(cases[c].mach >= 0 && cases[c].mach < 1) || !isfinite(cases[c].factor))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing case %d: alpha %g rad, Mach %g, factor %g (finite, Mach in "
                         "[0, 1))", c + 1, cases[c].alpha, cases[c].mach, cases[c].factor);
  if (nthreads < 1) nthreads = 1;
  if (nthreads > HQ_SIZING_MAX_THREADS) nthreads = HQ_SIZING_MAX_THREADS;
  if (nthreads > ncase) nthreads = ncase;
  /* contiguous runs of cases, cut where the Mach changes when one is near the even share (each
   * run builds its own lattice at its first case's Mach, the same as the one before would have) */
  chunk ch[HQ_SIZING_MAX_THREADS];
  int c0 = 0;
  for (int t = 0; t < nthreads; t++) {
    int c1 = t == nthreads - 1 ? ncase : (int)((long)ncase * (t + 1) / nthreads);
    for (int k = 0, lo = c1, hi = c1; k <= ncase / (4 * nthreads) && t < nthreads - 1; k++, lo--, hi++) {
      if (hi < ncase && hi > c0 + 1 && cases[hi].mach != cases[hi - 1].mach) { c1 = hi; break; }
      if (lo > c0 + 1 && lo < ncase && cases[lo].mach != cases[lo - 1].mach) { c1 = lo; break; }
    }
    if (c1 <= c0) c1 = c0 + 1;
    if (c1 > ncase) c1 = ncase;
    ch[t] = (chunk){.g = g, .o = o, .rg = rg, .naxes = naxes, .c0 = c0, .c1 = c1, .cases = cases, .area = area,
                    .power = power, .status = HQ_OK};
    hq_diag_clear(&ch[t].d);
    c0 = c1;
  }
  pthread_t th[HQ_SIZING_MAX_THREADS];
  int started[HQ_SIZING_MAX_THREADS] = {0};
  for (int t = 1; t < nthreads; t++)
    if (ch[t].c0 < ch[t].c1) started[t] = pthread_create(&th[t], NULL, run_chunk, &ch[t]) == 0;
  run_chunk(&ch[0]);
  for (int t = 1; t < nthreads; t++) {
    if (started[t]) pthread_join(th[t], NULL);
    else if (ch[t].c0 < ch[t].c1) run_chunk(&ch[t]); /* no thread: here */
  }
  for (int t = 0; t < nthreads; t++) /* the first failure in case order */
    if (ch[t].status) {
      if (d) *d = ch[t].d;
      return ch[t].status;
    }
  return HQ_OK;
}

hq_status hq_sizing_candidates_from_lattice(const hq_avl *g, const hq_vlm_options *o, const hq_vlm_region *rg, int naxes,
                                            int ncase, const hq_sizing_condition *cases, double *area, double *power,
                                            hq_diag *d)
{
  return hq_sizing_candidates_threads(g, o, rg, naxes, ncase, cases, area, power, 1, d);
}
