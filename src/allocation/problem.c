/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The allocation problem: its checks, the box of one step from stops and rate limits, the
 * moment residual, and the allocator's warm start. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "allocation_internal.h"

static const char *const axis_name[HQ_ALLOC_NAXES] = {"roll", "pitch", "yaw"};

hq_status hq_allocator_init(hq_allocator *a, int m, hq_diag *d)
{
  if (m < 1 || m > HQ_ALLOC_MAX)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: %d surfaces (need 1 to %d)", m, HQ_ALLOC_MAX);
  memset(a, 0, sizeof *a);
  a->m = m;
  return HQ_OK;
}

hq_allocator *hq_allocator_alloc(int m, hq_diag *d)
{
  hq_allocator tmp;
  if (hq_allocator_init(&tmp, m, d)) return NULL;
  hq_allocator *a = malloc(sizeof *a);
  if (!a) { hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "allocation: out of memory"); return NULL; }
  *a = tmp;
  return a;
}

void hq_allocator_free(hq_allocator *a) { free(a); }

void hq_allocator_reset(hq_allocator *a) { a->warm = 0; }

void hq_allocator_set_start(hq_allocator *a, const signed char *ws, const double *u)
{
  for (int i = 0; i < a->m; i++) {
    a->ws[i] = ws ? (signed char)(ws[i] > 0 ? 1 : ws[i] < 0 ? -1 : 0) : 0;
    a->u[i] = u ? u[i] : NAN; /* NAN: u_d */
  }
  a->warm = 1;
}

hq_status hq_alloc_check(const hq_alloc_problem *p, hq_diag *d)
{
  if (!p) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: no problem");
  if (p->m < 1 || p->m > HQ_ALLOC_MAX)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: %d surfaces (need 1 to %d)", p->m, HQ_ALLOC_MAX);
  if (!p->B || !p->v || !p->umin || !p->umax)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: B, v, umin and umax are required");
  const int m = p->m;
  for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
    if (!isfinite(p->v[a]))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: the %s command is not finite (%g)", axis_name[a], p->v[a]);
    if (!(hq_alloc_wv(p, a) > 0) || !isfinite(hq_alloc_wv(p, a)))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: the %s weight must be positive and finite (%g)",
                         axis_name[a], hq_alloc_wv(p, a));
    for (int i = 0; i < m; i++)
      if (!isfinite(p->B[a * m + i]))
        return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: B (%s, surface %d) is not finite (%g)", axis_name[a], i,
                           p->B[a * m + i]);
  }
  for (int i = 0; i < m; i++) {
    double lo = p->umin[i], hi = p->umax[i];
    if (!isfinite(lo) || !isfinite(hi))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: surface %d has no limit (umin %g, umax %g): every surface needs finite bounds",
                         i, lo, hi);
    if (lo > hi) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: surface %d has umin %g > umax %g", i, lo, hi);
    if (!isfinite(hq_alloc_ud(p, i)))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: preferred deflection of surface %d is not finite (%g)", i,
                         hq_alloc_ud(p, i));
    double w = hq_alloc_wu(p, i);
    if (!(w > 0) || !isfinite(w))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: weight of surface %d must be positive and finite (%g)", i, w);
  }
  if (p->gamma < 0 || !isfinite(p->gamma))
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: gamma must be positive and finite (%g; 0 for the default)",
                       p->gamma);
  if (p->max_iter < 0) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation: max_iter %d is negative", p->max_iter);
  return HQ_OK;
}

hq_status hq_alloc_box(int m, const double *pmin, const double *pmax, const double *rate, const double *uprev,
                       double dt, double *umin, double *umax, hq_diag *d)
{
  if (m < 1 || m > HQ_ALLOC_MAX)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation box: %d surfaces (need 1 to %d)", m, HQ_ALLOC_MAX);
  if (!(dt >= 0) || !isfinite(dt)) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation box: dt %g s is not >= 0", dt);
  for (int i = 0; i < m; i++) {
    if (!isfinite(pmin[i]) || !isfinite(pmax[i]))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation box: surface %d has no limit (stops %g, %g)", i, pmin[i], pmax[i]);
    if (pmin[i] > pmax[i])
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation box: surface %d has stops %g > %g", i, pmin[i], pmax[i]);
    double r = rate ? rate[i] : 0;
    if (!(r >= 0) || !isfinite(r))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation box: surface %d has rate limit %g (>= 0, 0 for none)", i, r);
  }
  if (dt > 0 && rate && !uprev) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation box: rate limits need uprev");
  for (int i = 0; i < m; i++) {
    double lo = pmin[i], hi = pmax[i];
    double r = rate ? rate[i] : 0;
    if (dt > 0 && r > 0) {
      double up = uprev[i];
      if (!isfinite(up))
        return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation box: previous deflection of surface %d is not finite", i);
      double a = up - r * dt, b = up + r * dt;
      if (a > lo) lo = a;
      if (b < hi) hi = b;
      if (lo > hi) lo = hi = up < pmin[i] ? pmin[i] : pmax[i]; /* outside the stops: the nearest one */
    }
    umin[i] = lo;
    umax[i] = hi;
  }
  return HQ_OK;
}

void hq_alloc_residual(const hq_alloc_problem *p, const double *u, double res[HQ_ALLOC_NAXES])
{
  const int m = p->m;
  for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
    double s = -p->v[a];
    for (int i = 0; i < m; i++) s += p->B[a * m + i] * u[i];
    res[a] = s;
  }
}
