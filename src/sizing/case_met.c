/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Whether a layout meets a sizing case: a linear programme in the surfaces' deflections,
 * solved exactly. Surfaces serving one axis give it their whole travel; the shared ones give
 * pitch first in the order of least roll lost per pitch gained (a fractional knapsack: an
 * exchange of travel between two shared surfaces in any other order loses roll for the same
 * pitch) and the rest of their travel to roll. */
#include <math.h>

#include "hqkit/sizing.h"
#include "sizing_internal.h"

/* met within a relative 1e-12 of the need (sums of a few products) */
static int enough(double got, double need) { return got >= need * (1 - 1e-12) - 1e-300; }

int hq_sizing_met_powers(const hq_sizing_problem *p, int n, const unsigned *axes, const double *pw, int c, double t,
                         const double *extra)
{
  double L = t * p->limit[c];
  const double *need = &p->need[c * p->naxes];
  double got[HQ_SIZING_NAXES] = {extra ? extra[0] * L : 0, extra && p->naxes > 1 ? extra[1] * L : 0};
  double sp[HQ_SIZING_MAX_SURFACES], sr[HQ_SIZING_MAX_SURFACES];
  int ns = 0;
  for (int j = 0; j < n; j++) {
    double a0 = pw[j * p->naxes];
    double a1 = p->naxes > 1 ? pw[j * p->naxes + 1] : 0;
    if (axes[j] == 1) got[0] += a0 * L;
    else if (axes[j] == 2) got[1] += a1 * L;
    else if (axes[j] == 3) { /* shared: in the order of least roll lost per pitch, the pitchless last */
      int k = ns++;
      while (k > 0 && (sp[k - 1] == 0 || (a0 > 0 && sr[k - 1] * a0 > a1 * sp[k - 1]))) {
        sp[k] = sp[k - 1], sr[k] = sr[k - 1];
        k--;
      }
      sp[k] = a0, sr[k] = a1;
    }
  }
  if (p->naxes == 1) return enough(got[0], need[0]);
  double want = need[0] - got[0];
  for (int k = 0; k < ns; k++) {
    double a = 0;
    if (want > 0 && sp[k] > 0) a = fmin(L, want / sp[k]);
    want -= sp[k] * a;
    got[1] += sr[k] * (L - a);
    got[0] += sp[k] * a;
  }
  return enough(got[0], need[0]) && enough(got[1], need[1]);
}

int hq_sizing_met_with(const hq_sizing_problem *p, const hq_sizing_layout *l, int c, double t, const double *extra)
{
  double pw[HQ_SIZING_MAX_SURFACES * HQ_SIZING_NAXES];
  unsigned axes[HQ_SIZING_MAX_SURFACES];
  for (int j = 0; j < l->nsurf; j++) {
    axes[j] = l->surf[j].axes;
    for (int a = 0; a < p->naxes; a++) pw[j * p->naxes + a] = fabs(hq_sizing_surface_power(p, &l->surf[j], c, a));
  }
  return hq_sizing_met_powers(p, l->nsurf, axes, pw, c, t, extra);
}

int hq_sizing_case_met(const hq_sizing_problem *p, const hq_sizing_layout *l, int c, double t)
{
  return hq_sizing_met_with(p, l, c, t, NULL);
}

double hq_sizing_case_scale(const hq_sizing_problem *p, const hq_sizing_layout *l, int c)
{
  if (!hq_sizing_case_met(p, l, c, 1.0)) return INFINITY;
  double lo = 0, hi = 1;
  if (hq_sizing_case_met(p, l, c, 0.0)) return 0;
  while (hi - lo > 1e-12) {
    double mid = 0.5 * (lo + hi);
    if (hq_sizing_case_met(p, l, c, mid)) hi = mid;
    else lo = mid;
  }
  return hi;
}

int hq_sizing_evaluate(const hq_sizing_problem *p, hq_sizing_layout *l)
{
  l->area = 0;
  for (int j = 0; j < l->nsurf; j++) l->area += hq_sizing_surface_area(p, &l->surf[j]);
  l->margin = 1;
  l->critical_case = -1;
  for (int c = 0; c < p->ncase; c++) {
    double t = hq_sizing_case_scale(p, l, c);
    if (1 - t < l->margin || l->critical_case < 0) l->margin = 1 - t, l->critical_case = c;
  }
  return l->margin >= 0;
}
