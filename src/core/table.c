/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Gridded tables: multilinear, nearest and (1-D) natural cubic spline lookup with a range
 * policy per dimension. Evaluation touches only the table and the caller's stack. */
#include "hqkit/core/table.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The block is aligned to a cache line and the doubles start on the line after the struct:
 * a lookup then touches the fewest lines (the header's first two, then breakpoints, values). */
#define LINE 64
static size_t head_size(void) { return (sizeof(hq_table) + LINE - 1) / LINE * LINE; }

/* Breakpoint count above which a table is refused outright (values must fit an int index). */
#define MAX_VALUES (1L << 28)

hq_table *hq_table_alloc(int ndim, const int *n)
{
  if (ndim < 0 || ndim > HQ_TABLE_MAXDIM || (ndim > 0 && !n)) return NULL;
  long nval = 1, nbp = 0;
  for (int d = 0; d < ndim; d++) {
    if (n[d] < 1 || n[d] > MAX_VALUES) return NULL;
    nbp += n[d];
    nval *= n[d];
    if (nval > MAX_VALUES) return NULL;
  }
  /* 1-D tables carry room for spline second derivatives and the solver's scratch row. */
  long nspl = ndim == 1 ? 2L * n[0] : 0;
  size_t bytes = head_size() + (size_t)(nbp + nval + nspl) * sizeof(double);
  /* calloc (not aligned_alloc: tests count allocations through the malloc family) with room
   * to start the table on a line boundary */
  unsigned char *raw = calloc(1, bytes + LINE - 1);
  if (!raw) return NULL;
  unsigned char *blk = raw + (LINE - (uintptr_t)raw % LINE) % LINE;
  hq_table *t = (hq_table *)blk;
  t->block = raw;
  double *p = (double *)(blk + head_size());
  t->ndim = ndim;
  for (int d = 0; d < ndim; d++) {
    t->n[d] = n[d];
    t->bp[d] = p;
    p += n[d];
    t->range[d] = HQ_RANGE_CLAMP;
  }
  t->values = p;
  t->interp = HQ_INTERP_LINEAR;
  t->spline_m = NULL;
  return t;
}

void hq_table_free(hq_table *t)
{
  if (t) free(t->block);
}

static long nvalues(const hq_table *t)
{
  long nv = 1;
  for (int d = 0; d < t->ndim; d++) nv *= t->n[d];
  return nv;
}

static hq_status bad(char *err, size_t errlen, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

static hq_status bad(char *err, size_t errlen, const char *fmt, ...)
{
  if (err && errlen) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
  }
  return HQ_EINPUT;
}

/* Natural cubic spline: solve the tridiagonal system for the second derivatives m[i]
 * (m[0] = m[n-1] = 0) by the Thomas algorithm, scratch c[] of length n. */
static void spline_prepare(int n, const double *x, const double *y, double *m, double *c)
{
  m[0] = m[n - 1] = 0.0;
  if (n < 3) return;
  /* rows i = 1..n-2: h[i-1] m[i-1] + 2(h[i-1]+h[i]) m[i] + h[i] m[i+1] = 6 (s[i] - s[i-1]) */
  c[0] = 0.0;
  double prev_rhs = 0.0; /* eliminated right-hand side, stored in m[] as we go */
  for (int i = 1; i <= n - 2; i++) {
    double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    double rhs = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    double diag = 2.0 * (h0 + h1) - (i > 1 ? h0 * c[i - 1] : 0.0);
    c[i] = h1 / diag;
    m[i] = (rhs - (i > 1 ? h0 * prev_rhs : 0.0)) / diag;
    prev_rhs = m[i];
  }
  c[n - 2] = 0.0; /* m[n-1] = 0 closes the system */
  for (int i = n - 3; i >= 1; i--) m[i] -= c[i] * m[i + 1];
}

hq_status hq_table_prepare(hq_table *t, char *err, size_t errlen)
{
  if (!t) return bad(err, errlen, "no table");
  if (t->ndim < 0 || t->ndim > HQ_TABLE_MAXDIM)
    return bad(err, errlen, "table has %d dimensions (at most %d allowed)", t->ndim, HQ_TABLE_MAXDIM);
  if (t->interp != HQ_INTERP_LINEAR && t->interp != HQ_INTERP_NEAREST && t->interp != HQ_INTERP_SPLINE)
    return bad(err, errlen, "unknown interpolation method %d", (int)t->interp);
  if (t->interp == HQ_INTERP_SPLINE && t->ndim != 1)
    return bad(err, errlen, "spline interpolation needs a 1-D table, this one has %d dimensions", t->ndim);
  for (int d = 0; d < t->ndim; d++) {
    int n = t->n[d];
    const double *b = t->bp[d];
    if (n < 2)
      return bad(err, errlen, "dimension %d has %d breakpoint%s, at least 2 are needed", d, n, n == 1 ? "" : "s");
    if (t->range[d] != HQ_RANGE_CLAMP && t->range[d] != HQ_RANGE_LINEAR && t->range[d] != HQ_RANGE_ERROR)
      return bad(err, errlen, "unknown range policy %d for dimension %d", (int)t->range[d], d);
    for (int i = 0; i < n; i++) {
      if (!isfinite(b[i]))
        return bad(err, errlen, "breakpoint %d of dimension %d is not finite (%g)", i, d, b[i]);
      if (i > 0 && b[i] == b[i - 1])
        return bad(err, errlen, "duplicate breakpoint in dimension %d at index %d: %g", d, i, b[i]);
      if (i > 0 && b[i] < b[i - 1])
        return bad(err, errlen, "breakpoints of dimension %d not increasing at index %d: %g after %g", d, i,
                   b[i], b[i - 1]);
    }
    /* Uniform if every breakpoint is within 1e-9 of a cell of the mean spacing; the index
     * found from the spacing is corrected against the true breakpoints anyway. */
    double h = (b[n - 1] - b[0]) / (n - 1);
    int uni = 1;
    for (int i = 1; i < n - 1 && uni; i++)
      if (fabs(b[i] - (b[0] + i * h)) > 1e-9 * h) uni = 0;
    t->uniform[d] = uni;
    t->inv_h[d] = uni ? (n - 1) / (b[n - 1] - b[0]) : 0.0; /* a multiply, not a divide, per lookup */
  }
  long nv = nvalues(t);
  for (long k = 0; k < nv; k++) {
    if (isfinite(t->values[k])) continue;
    char idx[128] = "";
    size_t len = 0;
    long rem = k;
    int sub[HQ_TABLE_MAXDIM];
    for (int d = t->ndim - 1; d >= 0; d--) {
      sub[d] = (int)(rem % t->n[d]);
      rem /= t->n[d];
    }
    for (int d = 0; d < t->ndim; d++) {
      int w = snprintf(idx + len, sizeof idx - len, "%s%d", d ? "," : "", sub[d]);
      if (w > 0) len += (size_t)w;
      if (len >= sizeof idx) break;
    }
    return bad(err, errlen, "value %ld (index [%s]) is not finite (%g)", k, idx, t->values[k]);
  }
  for (int d = t->ndim; d < HQ_TABLE_MAXDIM; d++) {
    t->uniform[d] = 0;
    t->inv_h[d] = 0.0;
  }
  if (t->interp == HQ_INTERP_SPLINE) {
    int n = t->n[0];
    double *m = t->values + n; /* the room hq_table_alloc reserved after the values */
    spline_prepare(n, t->bp[0], t->values, m, m + n);
    t->spline_m = m;
  } else {
    t->spline_m = NULL;
  }
  return HQ_OK;
}

/* The cell search (hq_table_find_cell) and the 1-D / 2-D sums live in table.h, shared with
 * callers that search once for several tables. */

/* Every case: any dimension count, interpolation and range policy. Kept out of line so the
 * fast path below does not pay for its stack frame. */
static hq_status eval_general(const hq_table *t, const double *x, double *y, unsigned *out_of_range)
    __attribute__((noinline));
static hq_status eval_general(const hq_table *t, const double *x, double *y, unsigned *out_of_range)
{
  int cell[HQ_TABLE_MAXDIM];
  double frac[HQ_TABLE_MAXDIM];
  unsigned oor = 0;
  int fail = 0, nan_in = 0;
  const int ndim = t->ndim;
  if (ndim == 0) {
    if (out_of_range) *out_of_range = 0;
    *y = t->values[0];
    return HQ_OK;
  }
  /* Locate every coordinate: a cell and the fraction across it (outside [0,1] only when
   * extrapolating). NaN counts as out of range and yields NaN unless the policy fails. */
  for (int d = 0; d < ndim; d++) {
    const double *b = t->bp[d];
    int n = t->n[d];
    double xd = x[d];
    if (xd >= b[0] && xd <= b[n - 1]) { /* the usual case first; false for NaN */
      int i = hq_table_find_cell(b, n, t->uniform[d], t->inv_h[d], xd);
      cell[d] = i;
      frac[d] = (xd - b[i]) / (b[i + 1] - b[i]);
      continue;
    }
    oor |= 1u << d;
    if (isnan(xd)) {
      if (t->range[d] == HQ_RANGE_ERROR) fail = 1;
      nan_in = 1;
      cell[d] = 0;
      frac[d] = 0;
      continue;
    }
    int below = xd < b[0];
    int i = below ? 0 : n - 2;
    double f;
    switch (t->range[d]) {
    case HQ_RANGE_LINEAR: f = (xd - b[i]) / (b[i + 1] - b[i]); break;
    case HQ_RANGE_ERROR: fail = 1; f = 0; break;
    default: f = below ? 0.0 : 1.0; break;
    }
    cell[d] = i;
    frac[d] = f;
  }
  if (out_of_range) *out_of_range = oor;
  if (fail) return HQ_ERANGE;
  if (nan_in) {
    *y = NAN;
    return HQ_OK;
  }

  if (t->interp == HQ_INTERP_NEAREST) {
    /* nearest breakpoint per dimension; never extrapolates (LINEAR behaves as CLAMP) */
    long k = 0;
    for (int d = 0; d < t->ndim; d++) {
      int i = cell[d] + (frac[d] >= 0.5 ? 1 : 0);
      k = k * t->n[d] + i;
    }
    *y = t->values[k];
    return HQ_OK;
  }

  if (t->interp == HQ_INTERP_SPLINE && t->spline_m) {
    const double *b = t->bp[0], *v = t->values, *m = t->spline_m;
    int n = t->n[0], i = cell[0];
    double f = frac[0];
    if (f < 0.0 || f > 1.0) {
      /* linear extrapolation along the spline's end slope (m = 0 at the ends keeps C2) */
      double h = b[i + 1] - b[i];
      if (f < 0.0) {
        double slope = (v[1] - v[0]) / h - h * (2.0 * m[0] + m[1]) / 6.0;
        *y = v[0] + slope * (x[0] - b[0]);
      } else {
        double slope = (v[n - 1] - v[n - 2]) / h + h * (m[n - 2] + 2.0 * m[n - 1]) / 6.0;
        *y = v[n - 1] + slope * (x[0] - b[n - 1]);
      }
      return HQ_OK;
    }
    double h = b[i + 1] - b[i];
    double A = 1.0 - f, B = f;
    *y = A * v[i] + B * v[i + 1] + ((A * A * A - A) * m[i] + (B * B * B - B) * m[i + 1]) * h * h / 6.0;
    return HQ_OK;
  }

  /* multilinear: weighted sum over the 2^ndim corners of the cell */
  long stride[HQ_TABLE_MAXDIM];
  long base = 0, s = 1;
  for (int d = t->ndim - 1; d >= 0; d--) {
    stride[d] = s;
    base += cell[d] * s;
    s *= t->n[d];
  }
  double sum = 0.0;
  unsigned ncorner = 1u << t->ndim;
  for (unsigned c = 0; c < ncorner; c++) {
    double w = 1.0;
    long k = base;
    for (int d = 0; d < t->ndim; d++) {
      if (c & (1u << d)) {
        w *= frac[d];
        k += stride[d];
      } else {
        w *= 1.0 - frac[d];
      }
    }
    sum += w * t->values[k];
  }
  *y = sum;
  return HQ_OK;
}

/* Locate x inside dimension d: cell and fraction; 0 when x is outside (or NaN). */
static inline int locate_inside(const hq_table *t, int d, double x, int *cell, double *frac)
{
  const double *b = t->bp[d];
  int n = t->n[d];
  if (!(x >= b[0] && x <= b[n - 1])) return 0;
  int i = hq_table_find_cell(b, n, t->uniform[d], t->inv_h[d], x);
  *cell = i;
  *frac = hq_table_frac(b, i, x);
  return 1;
}

/* Multilinear 1-D and 2-D lookups inside the breakpoints (every lookup of the F-16 near its
 * trims) take a straight path; the rest goes through eval_general. The sums are written with
 * the same operations in the same order as the general corner loop, so both give the same bits. */
hq_status hq_table_eval(const hq_table *t, const double *x, double *y, unsigned *out_of_range)
{
  if (t->interp == HQ_INTERP_LINEAR) {
    int i0, i1;
    double f0, f1;
    if (t->ndim == 1 && locate_inside(t, 0, x[0], &i0, &f0)) {
      *y = hq_table_lerp1(t->values + i0, f0);
      if (out_of_range) *out_of_range = 0;
      return HQ_OK;
    }
    if (t->ndim == 2 && locate_inside(t, 0, x[0], &i0, &f0) && locate_inside(t, 1, x[1], &i1, &f1)) {
      long s0 = t->n[1];
      *y = hq_table_lerp2(t->values + i0 * s0 + i1, s0, f0, f1);
      if (out_of_range) *out_of_range = 0;
      return HQ_OK;
    }
  }
  return eval_general(t, x, y, out_of_range);
}
