/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The allocation tests' random cases: a problem's data and reproducible random numbers
 * (xorshift64*). */
#ifndef HQKIT_TESTS_ALLOC_RANDOM_H
#define HQKIT_TESTS_ALLOC_RANDOM_H

#include <stdint.h>

#define REF_MAXM 32
#define REF_ROWS (3 + REF_MAXM)

typedef struct {
  int m;
  double B[3 * REF_MAXM], v[3], lo[REF_MAXM], hi[REF_MAXM], ud[REF_MAXM], wv[3], wu[REF_MAXM], gamma;
  double uf[REF_MAXM]; /* the feasible point an attainable demand was made from */
} ref_case;

static uint64_t rng_state = 0x9e3779b97f4a7c15ull;
static double urand(void) /* [0, 1) */
{
  rng_state ^= rng_state >> 12;
  rng_state ^= rng_state << 25;
  rng_state ^= rng_state >> 27;
  return (double)((rng_state * 2685821657736338717ull) >> 11) * (1.0 / 9007199254740992.0);
}
static double uniform(double a, double b) { return a + (b - a) * urand(); }

#endif
