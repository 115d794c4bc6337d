/* SPDX-License-Identifier: GPL-3.0-or-later */
/* N-dimensional gridded tables with per-table interpolation and range policy.
 * A table is one allocation; lookups never allocate and are re-entrant. */
#ifndef HQKIT_TABLE_H
#define HQKIT_TABLE_H

#include "hqkit/core/diag.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HQ_TABLE_MAXDIM 6

typedef enum {
  HQ_INTERP_LINEAR = 0,  /* multilinear */
  HQ_INTERP_NEAREST,     /* value at the nearest breakpoint in each dimension */
  HQ_INTERP_SPLINE       /* natural cubic spline; 1-D tables only (rejected by validate otherwise) */
} hq_interp;

typedef enum {
  HQ_RANGE_CLAMP = 0,    /* hold the end value */
  HQ_RANGE_LINEAR,       /* extrapolate the end cell linearly */
  HQ_RANGE_ERROR         /* the lookup fails with HQ_ERANGE */
} hq_range_policy;

/* Field order: what a lookup reads first fills the first two cache lines of the block. */
typedef struct {
  int ndim;
  hq_interp interp;
  int n[HQ_TABLE_MAXDIM];            /* breakpoints per dimension (>= 2 each, >= 1 allowed only if ndim==0) */
  int uniform[HQ_TABLE_MAXDIM];      /* set by validate: breakpoints equally spaced (fast index) */
  double *values;                    /* row-major: the LAST dimension varies fastest */
  double *bp[HQ_TABLE_MAXDIM];       /* strictly increasing breakpoints, in SI */
  double inv_h[HQ_TABLE_MAXDIM];     /* set by validate: (n-1) / (last - first breakpoint) if uniform, else 0 */
  hq_range_policy range[HQ_TABLE_MAXDIM];
  double *spline_m;                  /* spline second derivatives (1-D spline only), else NULL */
  void *block;                       /* the allocation holding the table, for hq_table_free */
} hq_table;

/* One block holding the struct, breakpoints and values; fields are then filled by the caller
 * (bp[d][i], values[k]) and checked with hq_table_prepare. */
hq_table *hq_table_alloc(int ndim, const int *n);
void hq_table_free(hq_table *t);

/* Check breakpoints strictly increasing and finite, values finite, spline only in 1-D;
 * precompute uniform flags and spline coefficients. On failure HQ_EINPUT with a message
 * naming the dimension and index (e.g. "breakpoints of dimension 1 not increasing at index 3: 5 after 10").
 * Dimensions and indices in messages are 0-based. The message goes to err; the caller adds file/line. */
hq_status hq_table_prepare(hq_table *t, char *err, size_t errlen);

/* Look up at x[0..ndim-1]. Bit d of *out_of_range (if not NULL) is set when x[d] lies outside
 * the breakpoints (whatever the policy); returns HQ_ERANGE (and leaves *y unset) only when a
 * dimension with HQ_RANGE_ERROR is out of range. A NaN coordinate counts as out of range and
 * gives *y = NaN. NEAREST never extrapolates (LINEAR acts as CLAMP; a tie goes to the upper
 * breakpoint); SPLINE with LINEAR extrapolates along the spline's end slope. */
hq_status hq_table_eval(const hq_table *t, const double *x, double *y, unsigned *out_of_range);

/* The pieces of hq_table_eval's multilinear fast path, for a caller that searches one set of
 * breakpoints once for several tables (the aerodynamic build-up): the same operations, so the
 * same bits. Cell i (0..n-2) with b[i] <= x < b[i+1] (the last cell includes its right end),
 * for x within the breakpoints; on a uniform grid the guess from the spacing is corrected
 * against the true breakpoints, so the cell is the same as the bisection's. */
static inline int hq_table_find_cell(const double *b, int n, int uniform, double inv_h, double x)
{
  int i;
  if (uniform) {
    i = (int)((x - b[0]) * inv_h);
    if (i < 0) i = 0;
    if (i > n - 2) i = n - 2;
    while (i > 0 && x < b[i]) i--;
    while (i < n - 2 && x >= b[i + 1]) i++;
    return i;
  }
  int lo = 0, hi = n - 1; /* invariant b[lo] <= x, and x < b[hi] or hi == n-1 */
  while (hi - lo > 1) {
    int mid = lo + (hi - lo) / 2;
    if (x >= b[mid]) lo = mid;
    else hi = mid;
  }
  return lo;
}

/* Fraction across cell i of b. */
static inline double hq_table_frac(const double *b, int i, double x) { return (x - b[i]) / (b[i + 1] - b[i]); }

/* 1-D: v points at the cell's first value. */
static inline double hq_table_lerp1(const double *v, double f0)
{
  double sum = 0.0;
  sum += (1.0 - f0) * v[0];
  sum += f0 * v[1];
  return sum;
}

/* 2-D: v points at the cell's first corner, s0 = n[1] is the stride of dimension 0. */
static inline double hq_table_lerp2(const double *v, long s0, double f0, double f1)
{
  double g0 = 1.0 - f0, g1 = 1.0 - f1, sum = 0.0;
  sum += g0 * g1 * v[0];
  sum += f0 * g1 * v[s0];
  sum += g0 * f1 * v[1];
  sum += f0 * f1 * v[s0 + 1];
  return sum;
}

#ifdef __cplusplus
}
#endif
#endif
