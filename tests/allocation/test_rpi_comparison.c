/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The redistributed pseudo-inverse against WLS on demands inside the attainable set, 4 to 32
 * surfaces: v = B (c + f (u* - c)), c the box's centre and u* the box's vertex whose moment is
 * the attainable set's extreme point in a random direction d (u*_i on the bound (B'd)_i points
 * to), f in [0, 1): a fraction f of the way from the centre's moment to the boundary. How often
 * RPI fails to meet a demand that the surfaces can meet, where WLS (gamma 1e14, the two-stage
 * limit) meets every one. RPI's own
 * contract is checked too: within the box, and exact (B u = v to 1e-9) whenever no surface
 * saturates, and the unweighted pseudo-inverse there. */
#include <stdio.h>

#include "alloc_random.h"
#include "check.h"
#include "hqkit/allocation.h"

int main(void)
{
  enum { NCASES = 2000 };
  int rpi_fail = 0, wls_fail = 0, unsaturated = 0, by_m_fail[33] = {0}, by_m[33] = {0}, by_f_fail[5] = {0}, by_f[5] = {0};
  double worst_unsat = 0;
  for (int n = 0; n < NCASES; n++) {
    int m = 4 + n % 29;
    ref_case c = {.m = m};
    double uf[REF_MAXM];
    for (int a = 0; a < 3; a++)
      for (int i = 0; i < m; i++) c.B[a * m + i] = uniform(-1, 1);
    double dir[3] = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)}, f = urand();
    for (int i = 0; i < m; i++) {
      double centre = uniform(-0.2, 0.2), half = uniform(0.05, 0.5);
      c.lo[i] = centre - half, c.hi[i] = centre + half;
      c.ud[i] = 0, c.wu[i] = 1;
      double bd = 0;
      for (int a = 0; a < 3; a++) bd += c.B[a * m + i] * dir[a];
      uf[i] = centre + f * ((bd > 0 ? c.hi[i] : c.lo[i]) - centre);
    }
    for (int a = 0; a < 3; a++) {
      c.wv[a] = 1;
      c.v[a] = 0;
      for (int i = 0; i < m; i++) c.v[a] += c.B[a * m + i] * uf[i];
    }
    hq_alloc_problem p = {.m = m, .B = c.B, .v = c.v, .umin = c.lo, .umax = c.hi, .gamma = 1e14};
    hq_diag d;
    hq_alloc_info ir, iw;
    double ur[REF_MAXM], uw[REF_MAXM];
    CHECK(hq_alloc_rpi(&p, ur, &ir, &d) == HQ_OK);
    hq_allocator al;
    CHECK(hq_allocator_init(&al, m, &d) == HQ_OK);
    CHECK(hq_alloc_wls(&al, &p, uw, &iw, &d) == HQ_OK);
    double er = 0, ew = 0;
    for (int a = 0; a < 3; a++) er = fmax(er, fabs(ir.residual[a])), ew = fmax(ew, fabs(iw.residual[a]));
    for (int i = 0; i < m; i++) CHECK(ur[i] >= c.lo[i] && ur[i] <= c.hi[i]);
    by_m[m]++;
    int fb = (int)(f * 5);
    by_f[fb]++;
    if (er > 1e-9) rpi_fail++, by_m_fail[m]++, by_f_fail[fb]++;
    if (ew > 1e-9) wls_fail++;
    if (ir.nsaturated == 0) {
      unsaturated++;
      worst_unsat = fmax(worst_unsat, er);
      /* no surface saturated: RPI is the minimum-norm solution, which WLS also finds */
      for (int i = 0; i < m; i++) CHECK_ABS(ur[i], uw[i], 1e-9);
    }
  }
  CHECK(wls_fail == 0);
  CHECK(worst_unsat <= 1e-9);
  CHECK(rpi_fail > 0); /* the comparison measures something: RPI does miss attainable demands */
  printf("%d attainable demands (4..32 surfaces): RPI misses %d (%.1f %%) by more than 1e-9, WLS (gamma 1e14) %d\n", NCASES,
         rpi_fail, 100.0 * rpi_fail / NCASES, wls_fail);
  printf("  RPI with no surface saturated: %d cases, largest |B u - v| %.3g\n", unsaturated, worst_unsat);
  printf("  RPI misses by surfaces:");
  for (int m = 4; m <= 32; m += 4) {
    int f = 0, t = 0;
    for (int k = m; k < m + 4 && k <= 32; k++) f += by_m_fail[k], t += by_m[k];
    printf(" %d-%d %.0f%%", m, m + 3 > 32 ? 32 : m + 3, 100.0 * f / t);
  }
  printf("\n  RPI misses by the demand's fraction f of the way to the boundary:");
  for (int k = 0; k < 5; k++) printf(" %.1f-%.1f %.0f%%", 0.2 * k, 0.2 * (k + 1), 100.0 * by_f_fail[k] / by_f[k]);
  printf("\n");
  CHECK_DONE();
}
