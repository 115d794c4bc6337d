/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The redistributed pseudo-inverse (Virnig & Bodden, AIAA 94-3609, 1994; Bordignon, PhD thesis,
 * Virginia Tech, 1996), the comparison allocator of allocation.h:
 *
 *   F = every surface whose box is not a point (the others sit at it)
 *   repeat
 *     u_F = u_d,F + W_u^-2 B_F' (B_F W_u^-2 B_F')^-1 (v - B_A u_A - B_F u_d,F)
 *     no surface of F past a bound: done
 *     clip every surface of F past a bound to it and take it out of F
 *   until F is empty
 *
 * The pseudo-inverse is the minimum-norm solution of the free problem (hq_alloc_free_solve,
 * exact); where the free columns have rank below 3 it is the least-squares solution with the
 * problem's gamma. */
#include <math.h>
#include <string.h>

#include "allocation_internal.h"

hq_status hq_alloc_rpi(const hq_alloc_problem *p, double *u_out, hq_alloc_info *info, hq_diag *d)
{
  hq_status st = hq_alloc_check(p, d);
  if (st) return st;
  const int m = p->m;
  hq_alloc_prepared pp;
  hq_alloc_prepare(p, &pp);
  const double *lo = p->umin, *hi = p->umax;
  double u[HQ_ALLOC_MAX], uopt[HQ_ALLOC_MAX];
  int free[HQ_ALLOC_MAX], nf = 0;
  for (int i = 0; i < m; i++) {
    if (lo[i] < hi[i]) free[nf++] = i;
    u[i] = lo[i];
  }
  int iter = 0;
  while (nf > 0) {
    iter++;
    hq_alloc_free_optimum(p, &pp, free, nf, u, uopt, NULL, 1);
    int keep = 0;
    for (int j = 0; j < nf; j++) {
      int i = free[j];
      double t = uopt[i];
      if (t > hi[i]) u[i] = hi[i];
      else if (t < lo[i]) u[i] = lo[i];
      else { u[i] = t; free[keep++] = i; }
    }
    if (keep == nf) break;
    nf = keep; /* none left: every surface on a bound, nothing to redistribute */
  }
  memcpy(u_out, u, (size_t)m * sizeof *u);
  if (info) {
    info->iterations = iter;
    info->converged = 1; /* it always ends, in at most m solves */
    info->nsaturated = 0;
    for (int i = 0; i < m; i++) info->nsaturated += u[i] <= lo[i] || u[i] >= hi[i];
    hq_alloc_residual(p, u, info->residual);
  }
  return HQ_OK;
}
