/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark: one control-allocation call for 12 surfaces (target under 2 microseconds): WLS
 * by the active set cold (no working set) and warm (from the previous call's working set, the
 * demand moving a little between calls, as from one control frame to the next), and the
 * redistributed pseudo-inverse, on the same reproducible random problems (random B, boxes of
 * +-0.1 to +-0.45 rad, demands from inside the attainable set to twice beyond it). Prints the
 * times, the iterations and how often RPI misses an attainable demand that WLS meets.
 * usage: bench_allocation [CALLS_PER_RUN]   (default 200000) */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "hqkit/allocation.h"

#define M 12
#define NPROB 256

static uint64_t rng = 88172645463325252ull;
static double urand(void)
{
  rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
  return (double)(rng >> 11) * (1.0 / 9007199254740992.0);
}

static double now_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

typedef struct {
  double B[3 * M], lo[M], hi[M], v[3], attainable;
} problem;

int main(int argc, char **argv)
{
  long n = argc > 1 ? atol(argv[1]) : 200000L;
  if (n < 1) n = 200000L;
  static problem P[NPROB];
  for (int k = 0; k < NPROB; k++) {
    problem *p = &P[k];
    double uf[M], scale = 2 * urand(); /* 0..1 attainable, 1..2 mostly beyond */
    for (int i = 0; i < M; i++) {
      for (int a = 0; a < 3; a++) p->B[a * M + i] = 2 * urand() - 1;
      double h = 0.1 + 0.35 * urand();
      p->lo[i] = -h, p->hi[i] = h;
      uf[i] = h * (urand() < 0.5 ? -1 : 1);
    }
    for (int a = 0; a < 3; a++) {
      p->v[a] = 0;
      for (int i = 0; i < M; i++) p->v[a] += scale * p->B[a * M + i] * uf[i];
    }
    p->attainable = scale <= 1;
  }
  hq_diag d;
  hq_allocator al;
  hq_allocator_init(&al, M, &d);
  double u[M], sink = 0, wv[3] = {1, 1, 1};
  enum { RUNS = 5 };
  double t_cold[RUNS], t_warm[RUNS], t_rpi[RUNS];
  long it_cold = 0, it_warm = 0, fails = 0;
  for (int run = -1; run < RUNS; run++) { /* run -1 warms the caches up */
    /* cold: every call from no working set */
    double t0 = now_s();
    for (long i = 0; i < n; i++) {
      const problem *p = &P[i & (NPROB - 1)];
      hq_alloc_problem pr = {.m = M, .B = p->B, .v = p->v, .umin = p->lo, .umax = p->hi, .wv = wv};
      hq_alloc_info info;
      hq_allocator_reset(&al);
      fails += hq_alloc_wls(&al, &pr, u, &info, NULL) != HQ_OK;
      if (run == 0) it_cold += info.iterations;
      sink += u[0];
    }
    double t1 = now_s();
    /* warm: the same problem with the demand moving by 1 % between calls */
    for (long i = 0; i < n; i++) {
      const problem *p = &P[(i >> 6) & (NPROB - 1)];
      double f = 1 + 0.01 * (double)(i & 63) / 64, v[3] = {f * p->v[0], f * p->v[1], f * p->v[2]};
      hq_alloc_problem pr = {.m = M, .B = p->B, .v = v, .umin = p->lo, .umax = p->hi, .wv = wv};
      hq_alloc_info info;
      if ((i & 63) == 0) hq_allocator_reset(&al);
      fails += hq_alloc_wls(&al, &pr, u, &info, NULL) != HQ_OK;
      if (run == 0 && (i & 63)) it_warm += info.iterations;
      sink += u[1];
    }
    double t2 = now_s();
    for (long i = 0; i < n; i++) {
      const problem *p = &P[i & (NPROB - 1)];
      hq_alloc_problem pr = {.m = M, .B = p->B, .v = p->v, .umin = p->lo, .umax = p->hi};
      fails += hq_alloc_rpi(&pr, u, NULL, NULL) != HQ_OK;
      sink += u[2];
    }
    double t3 = now_s();
    if (run >= 0) {
      t_cold[run] = (t1 - t0) * 1e9 / (double)n;
      t_warm[run] = (t2 - t1) * 1e9 / (double)n;
      t_rpi[run] = (t3 - t2) * 1e9 / (double)n;
    }
  }
  /* RPI against WLS (gamma 1e14) on the attainable problems */
  int natt = 0, rpi_miss = 0, wls_miss = 0;
  for (int k = 0; k < NPROB; k++) {
    const problem *p = &P[k];
    if (!p->attainable) continue;
    natt++;
    hq_alloc_problem pr = {.m = M, .B = p->B, .v = p->v, .umin = p->lo, .umax = p->hi, .gamma = 1e14};
    hq_alloc_info ir, iw;
    hq_alloc_rpi(&pr, u, &ir, NULL);
    hq_allocator_reset(&al);
    hq_alloc_wls(&al, &pr, u, &iw, NULL);
    double er = 0, ew = 0;
    for (int a = 0; a < 3; a++) er = fmax(er, fabs(ir.residual[a])), ew = fmax(ew, fabs(iw.residual[a]));
    rpi_miss += er > 1e-9;
    wls_miss += ew > 1e-9;
  }
  qsort(t_cold, RUNS, sizeof(double), cmp_double);
  qsort(t_warm, RUNS, sizeof(double), cmp_double);
  qsort(t_rpi, RUNS, sizeof(double), cmp_double);
  printf("bench_allocation: %d surfaces, 3 axes, %d problems (demands 0 to 2 times the attainable), %d runs x %ld calls\n", M,
         NPROB, RUNS, n);
  printf("  WLS cold start: %.0f ns per call (best run), %.0f ns (median); %.2f active-set iterations per call\n", t_cold[0],
         t_cold[RUNS / 2], (double)it_cold / (double)n);
  printf("  WLS warm start (demand moving 1 %% per call): %.0f ns (best), %.0f ns (median); %.2f iterations per call\n",
         t_warm[0], t_warm[RUNS / 2], (double)it_warm / (double)(n - (n + 63) / 64));
  printf("  RPI: %.0f ns (best), %.0f ns (median)     target for one call: < 2000 ns\n", t_rpi[0], t_rpi[RUNS / 2]);
  printf("  attainable demands: RPI misses %d of %d (%.1f %%) by more than 1e-9, WLS (gamma 1e14) %d\n", rpi_miss, natt,
         100.0 * rpi_miss / (natt ? natt : 1), wls_miss);
  printf("  iteration-limit failures %ld (checksum %.6g)\n", fails, sink);
  return fails ? 3 : 0;
}
