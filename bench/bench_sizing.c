/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The optimal layout's wall time: the Flying-V's region on the method's discretisation (8 parts
 * of 2.8 % b from the tip, 4 hinges, at four cases from the lattice, needs a fixed fraction of
 * what the region gives), then finer ones: 8 hinges from the lattice, each part cut into 2, 3
 * and 5 equal sub-parts (16, 24, 40 parts; a sub-part gets its share of the part's area and power,
 * as the lattice's 2 to 3 strips per part cannot resolve finer parts of their own), with their
 * branch-and-bound nodes; up to 3 surfaces (the default), then up to HQ_SIZING_MAX_SURFACES on the
 * coarsest and the finest. Wall and CPU time per sizing. Run from the repository root:
 * bench_sizing [repeats] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "hqkit/hqkit.h"

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static const long node_limit = 100000000; /* about 10 s */

static int run(const hq_avl *g, int nstrip, int nhinge, int split, int nsurf, int repeats)
{
  static const hq_sizing_condition cases[4] = {
    {12 * M_PI / 180, 0.2, 1.0}, {8 * M_PI / 180, 0.3, 1.0}, {4 * M_PI / 180, 0.6, 1.0}, {2.5 * M_PI / 180, 0.85, 1.0}};
  double xh[8];
  for (int h = 0; h < nhinge; h++) xh[h] = 0.95 - 0.3 * h / (nhinge > 1 ? nhinge - 1 : 1);
  const double tip = hq_avl_surface_span(&g->surfaces[0]), b = g->bref; /* the wing from its root at y 0 */
  double y0 = tip - 8 * 0.028 * b;
  hq_vlm_region rg = {0, y0 / tip, 1.0, nstrip, nhinge, xh, 1.0, 0};
  size_t n = (size_t)nstrip * nhinge;
  double *a8 = malloc(n * sizeof *a8), *p8 = malloc(4 * n * 2 * sizeof *p8), need[8], limit[4];
  hq_diag d;
  hq_vlm_options vo;
  hq_vlm_options_default(&vo);
  if (!a8 || !p8 || hq_sizing_candidates_from_lattice(g, &vo, &rg, 2, 4, cases, a8, p8, &d)) {
    fprintf(stderr, "%d parts: %s\n", nstrip, d.message);
    free(a8), free(p8);
    return 1;
  }
  int np = nstrip * split;
  double *area = malloc(n * split * sizeof *area), *power = malloc(4 * n * split * 2 * sizeof *power);
  if (!area || !power) return 1;
  for (int h = 0; h < nhinge; h++)
    for (int s = 0; s < np; s++) {
      area[h * np + s] = a8[h * nstrip + s / split] / split;
      for (int c = 0; c < 4; c++)
        for (int a = 0; a < 2; a++)
          power[((c * nhinge + h) * np + s) * 2 + a] = p8[((c * nhinge + h) * nstrip + s / split) * 2 + a] / split;
    }
  free(a8), free(p8);
  nstrip = np;
  for (int c = 0; c < 4; c++) {
    limit[c] = 25 * M_PI / 180;
    double sum[2] = {0, 0};
    for (int s = 0; s < nstrip; s++)
      for (int a = 0; a < 2; a++) sum[a] += fabs(power[((c * nhinge + nhinge / 2) * nstrip + s) * 2 + a]);
    need[c * 2 + 0] = (0.15 + 0.1 * c) * sum[0] * limit[c];
    need[c * 2 + 1] = (0.45 - 0.1 * c) * sum[1] * limit[c];
  }
  hq_sizing_problem p = {nstrip, nhinge, 4, 2, area, power, need, limit};
  hq_sizing_layout best;
  hq_sizing_stats st = {0, 0, 0};
  hq_sizing_options o;
  hq_sizing_options_default(&o);
  o.max_nodes = node_limit;
  o.max_surfaces = nsurf;
  double t0 = now();
  clock_t c0 = clock();
  for (int r = 0; r < repeats; r++) hq_sizing_optimal(&p, &o, &best, &st, &d);
  double t = (now() - t0) / repeats, cpu = (double)(clock() - c0) / CLOCKS_PER_SEC / repeats;
  printf("%3d parts x %d hinges x 3 axis sets, up to %d surfaces, 4 cases: %9.4f s per sizing (CPU %.4f s), %10ld "
         "nodes, area %.4f m^2, %d surfaces, margin %.4f%s\n", nstrip, nhinge, nsurf, t, cpu, st.nodes, best.area,
         best.nsurf, best.margin,
         st.complete ? "" : " (stopped at the node limit: the best found, not proven least)");
  free(area), free(power);
  return 0;
}

int main(int argc, char **argv)
{
  int repeats = argc > 1 ? atoi(argv[1]) : 3;
  hq_avl *g = NULL;
  hq_diag d;
  if (hq_avl_read("models/flying-v/flying-v.avl", &g, &d)) {
    fprintf(stderr, "%s\n", d.message);
    return 1;
  }
  int rc = run(g, 8, 4, 1, 3, repeats);
  static const int split[] = {1, 2, 3, 5};
  for (int k = 0; k < 4 && !rc; k++) rc = run(g, 8, 8, split[k], 3, 1);
  if (!rc) rc = run(g, 8, 4, 1, HQ_SIZING_MAX_SURFACES, repeats);
  if (!rc) rc = run(g, 8, 8, 5, HQ_SIZING_MAX_SURFACES, 1);
  hq_avl_free(g);
  return rc;
}
