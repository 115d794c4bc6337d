/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmark: the horizon allocation (hqkit/allocation/horizon.h) of one manoeuvre of N steps at
 * 12 surfaces, the sparse route (CHOLMOD) against the dense one (LAPACK), N = 10 .. 3000: the
 * solve's time (the workspace's allocation apart), ADMM iterations, factorisations and KKT
 * solves, and how far the two routes' answers are apart. A reproducible random case: B with
 * rows of different sizes, stops of +-0.1 to +-0.45 rad, rate limits 1 to 3 rad/s at dt 0.02 s
 * (binding in the demand's steps), a demand of a step, a doublet and a sinusoid per axis up to
 * 1.1 times what the surfaces can give, gamma 1e4. The dense route is skipped above N_DENSE
 * steps (its KKT matrix is (27 N)^2 doubles and its factorisations O((27 N)^3)).
 * usage: bench_horizon [N_DENSE]   (default 100) */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "hqkit/allocation.h"

#define M 12

static uint64_t rng = 88172645463325252ull;
static double uniform(double a, double b)
{
  rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
  return a + (b - a) * ((double)(rng >> 11) * (1.0 / 9007199254740992.0));
}

static double now_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* one solve's time (s), or a negative one when it failed */
static double timed(int N, int solver, const hq_horizon_problem *p, double *u, hq_horizon_info *info)
{
  hq_diag d;
  hq_horizon *h = hq_horizon_alloc(N, M, solver, &d);
  if (!h) { fprintf(stderr, "N %d: %s\n", N, d.message); return -1; }
  double t0 = now_s();
  hq_status st = hq_horizon_solve(h, p, u, info, &d);
  double t = now_s() - t0;
  if (st) fprintf(stderr, "N %d (%s): %s\n", N, solver ? "dense" : "sparse", d.message);
  hq_horizon_free(h);
  return st ? -t : t;
}

int main(int argc, char **argv)
{
  const int n_dense = argc > 1 ? atoi(argv[1]) : 100;
  static const int Ns[] = {10, 30, 100, 300, 1000, 3000};
  double B[3 * M], lo[M], hi[M], rate[M], wv[3], reachable[3] = {0, 0, 0};
  for (int a = 0; a < 3; a++) {
    double row = pow(10, uniform(-0.5, 0.3));
    for (int i = 0; i < M; i++) B[a * M + i] = row * uniform(-1, 1);
    wv[a] = pow(10, uniform(0, 1));
  }
  for (int i = 0; i < M; i++) {
    double c = uniform(-0.1, 0.1), half = uniform(0.1, 0.45);
    lo[i] = c - half, hi[i] = c + half, rate[i] = uniform(1, 3);
    for (int a = 0; a < 3; a++) reachable[a] += fabs(B[a * M + i]) * half;
  }
  double sz[3][4];
  for (int a = 0; a < 3; a++)
    sz[a][0] = 1.1 * reachable[a] * uniform(-0.5, 0.5), sz[a][1] = 1.1 * reachable[a] * uniform(-0.6, 0.6),
    sz[a][2] = 1.1 * reachable[a] * uniform(-0.3, 0.3), sz[a][3] = uniform(0.5, 3);
  printf("horizon allocation, %d surfaces, gamma 1e4, dt 0.02 s (time of the solve; the workspace apart)\n", M);
  printf("%6s %12s %8s %6s %6s %12s %8s %12s\n", "N", "sparse s", "ADMM it", "fact", "KKT", "dense s", "ADMM it", "difference");
  for (size_t c = 0; c < sizeof Ns / sizeof *Ns; c++) {
    const int N = Ns[c];
    double *v = malloc((size_t)N * 3 * sizeof *v), *us = malloc((size_t)N * M * sizeof *us), *ud = malloc((size_t)N * M * sizeof *ud);
    if (!v || !us || !ud) return 1;
    /* N steps of 0.02 s (the manoeuvre N / 50 s long: the same rate limits per step), its events
     * at the same fractions of it */
    const double T = N * 0.02;
    for (int k = 0; k < N; k++)
      for (int a = 0; a < 3; a++) {
        double t = k * 0.02, t0 = 0.2 * T, t1 = 0.4 * T;
        v[3 * k + a] = (t >= t0 ? sz[a][0] : 0) + (t >= t0 && t < t1 ? sz[a][1] : t >= t1 && t < 2 * t1 - t0 ? -sz[a][1] : 0) +
                       sz[a][2] * sin(sz[a][3] * 2 * M_PI * t / fmax(T, 0.1));
      }
    hq_horizon_problem p = {.N = N, .m = M, .B = B, .v = v, .umin = lo, .umax = hi, .rate = rate, .dt = 0.02, .wv = wv, .gamma = 1e4};
    hq_horizon_info is = {0}, id = {0};
    double ts = timed(N, HQ_HORIZON_SPARSE, &p, us, &is);
    printf("%6d %12.4f %8d %6d %6d", N, ts, is.iterations, is.factorisations, is.polishes);
    if (N <= n_dense) {
      double td = timed(N, HQ_HORIZON_DENSE, &p, ud, &id), e = 0;
      for (int j = 0; j < N * M; j++) e = fmax(e, fabs(us[j] - ud[j]));
      printf(" %12.4f %8d %12.3g\n", td, id.iterations, e);
    } else
      printf(" %12s\n", "(skipped)");
    fflush(stdout);
    free(v), free(us), free(ud);
  }
  return 0;
}
