/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Time to build, factor and solve a 1500-vortex lattice with 40 right-hand sides: a swept,
 * tapered wing (2 x 75 strips x 10 chordwise) with a trailing-edge region cut into 8 parts and
 * 4 hinge lines (32 right-hand sides) plus the 6 + 2 of a full solution. Prints seconds. */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include "hqkit/vlm/lattice.h"

#include <stdio.h>
#include <time.h>

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(void)
{
  const char *text =
    "bench wing\n0.0\n0 0 0.0\n60.0 3.0 24.0\n1.0 0 0\n"
    "SURFACE\nWing\n10 1.0 75 -2.0\nYDUPLICATE\n0.0\n"
    "SECTION\n0 0 0 4.0 2.0\nCONTROL\nflap 1.0 0.7 0 0 0 1\nCONTROL\naileron 1.0 0.75 0 0 0 -1\n"
    "SECTION\n4 12 0.6 1.5 -1.0\nCONTROL\nflap 1.0 0.7 0 0 0 1\nCONTROL\naileron 1.0 0.75 0 0 0 -1\n";
  hq_avl *g;
  hq_diag d;
  if (hq_avl_parse(text, "bench.avl", NULL, &g, &d)) {
    fprintf(stderr, "%s\n", d.message);
    return 1;
  }
  double t0 = now();
  hq_vlm *v;
  if (hq_vlm_alloc(g, NULL, &v, &d)) {
    fprintf(stderr, "%s\n", d.message);
    return 1;
  }
  double t1 = now();
  hq_vlm_result *r;
  hq_vlm_result_alloc(v, &r, NULL);
  hq_vlm_cond c;
  hq_vlm_cond_init(v, &c, 0.05);
  hq_vlm_solve(v, &c, r, NULL);
  double t2 = now();
  double xh[4] = {0.65, 0.7, 0.75, 0.8}, parts[8 * 4 * HQ_VLM_NCOEF];
  hq_vlm_region rg = {0, 0.4, 1.0, 8, 4, xh, -1.0, 0};
  int st = hq_vlm_region_derivs(v, &c, &rg, parts, NULL, &d);
  double t3 = now();
  printf("bench_vlm: %d vortices, %d strips\n", hq_vlm_n_vortex(v), hq_vlm_n_strip(v));
  printf("  influence matrix + LU factorisation (dgetrf): %.3f s\n", t1 - t0);
  printf("  solve, 8 right-hand sides + forces + all derivatives: %.3f s\n", t2 - t1);
  printf("  candidate region, 32 right-hand sides + their force columns: %.3f s%s\n", t3 - t2,
         st ? " (failed)" : "");
  printf("  factor + 40 right-hand sides, total: %.3f s (target < 0.5 s on one core)\n", t3 - t0);
  printf("  CL %.5f, CLa %.4f /rad\n", r->c[HQ_VLM_CL], r->dc[HQ_VLM_CL]);
  hq_vlm_result_free(r);
  hq_vlm_free(v);
  hq_avl_free(g);
  return st;
}
