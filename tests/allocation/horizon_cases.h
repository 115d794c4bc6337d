/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The horizon-allocation tests' random cases (reproducible, alloc_random.h): m surfaces with a
 * random B (rows of different sizes), stops off centre, rate limits, weights, and a demand
 * history like a manoeuvre's: each axis a sum of a step, a doublet and a sinusoid of random
 * sizes, up to about `reach` times what the surfaces can give, sampled at dt. */
#ifndef HQKIT_TESTS_HORIZON_CASES_H
#define HQKIT_TESTS_HORIZON_CASES_H

#include <math.h>
#include <stdlib.h>

#include "alloc_random.h"
#include "hqkit/allocation.h"

#define HC_MAXM 16

typedef struct {
  int N, m;
  double B[3 * HC_MAXM], lo[HC_MAXM], hi[HC_MAXM], rate[HC_MAXM], ud[HC_MAXM], wv[3], wu[HC_MAXM], uprev[HC_MAXM];
  double dt, gamma, smooth;
  double *v; /* N x 3 */
} horizon_case;

/* rate: the rate limits' scale in rad/s; reach: the demand's size against the attainable one */
static void horizon_case_make(horizon_case *c, int N, int m, double rate, double reach)
{
  c->N = N, c->m = m, c->dt = 0.02, c->gamma = 1e2, c->smooth = 0;
  double reachable[3] = {0, 0, 0};
  for (int a = 0; a < 3; a++) {
    double row = pow(10, uniform(-0.5, 0.3));
    for (int i = 0; i < m; i++) c->B[a * m + i] = row * uniform(-1, 1);
    c->wv[a] = pow(10, uniform(0, 1));
  }
  for (int i = 0; i < m; i++) {
    double centre = uniform(-0.1, 0.1), half = uniform(0.1, 0.45);
    c->lo[i] = centre - half, c->hi[i] = centre + half;
    c->rate[i] = rate * uniform(0.5, 1.5);
    c->ud[i] = urand() < 0.5 ? 0 : uniform(-0.05, 0.05);
    c->wu[i] = pow(10, uniform(-0.3, 0.3));
    c->uprev[i] = uniform(c->lo[i], c->hi[i]) * 0.2;
    for (int a = 0; a < 3; a++) reachable[a] += fabs(c->B[a * m + i]) * half;
  }
  c->v = malloc((size_t)N * 3 * sizeof *c->v);
  double T = N * c->dt;
  for (int a = 0; a < 3; a++) {
    double step = reach * reachable[a] * uniform(-0.5, 0.5), dbl = reach * reachable[a] * uniform(-0.6, 0.6);
    double sine = reach * reachable[a] * uniform(-0.3, 0.3), w = uniform(0.5, 3) * 2 * M_PI / fmax(T, 0.1);
    double t0 = uniform(0, 0.3) * T, t1 = t0 + uniform(0.1, 0.3) * T;
    for (int k = 0; k < N; k++) {
      double t = k * c->dt;
      c->v[3 * k + a] = (t >= t0 ? step : 0) + (t >= t0 && t < t1 ? dbl : t >= t1 && t < 2 * t1 - t0 ? -dbl : 0) +
                        sine * sin(w * t);
    }
  }
}

static void horizon_case_free(horizon_case *c) { free(c->v), c->v = NULL; }

static hq_horizon_problem horizon_problem_of(const horizon_case *c, int with_uprev)
{
  hq_horizon_problem p = {.N = c->N, .m = c->m, .B = c->B, .v = c->v, .umin = c->lo, .umax = c->hi, .rate = c->rate,
                          .dt = c->dt, .uprev = with_uprev ? c->uprev : NULL, .ud = c->ud, .wv = c->wv, .wu = c->wu,
                          .gamma = c->gamma, .smooth = c->smooth};
  return p;
}

#endif
