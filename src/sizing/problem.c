/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A sizing problem's checks and a surface's sums (hqkit/sizing.h). */
#include <math.h>

#include "hqkit/sizing.h"

hq_status hq_sizing_problem_check(const hq_sizing_problem *p, hq_diag *d)
{
  if (!p || !p->area || !p->power || !p->need || !p->limit)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing: NULL problem or table");
  if (p->nstrip < 1 || p->nhinge < 1 || p->ncase < 1 || (p->naxes != 1 && p->naxes != 2))
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing: %d parts, %d hinges, %d cases, %d axes (at least one of "
                       "each; one or two axes)", p->nstrip, p->nhinge, p->ncase, p->naxes);
  for (int i = 0; i < p->nstrip * p->nhinge; i++)
    if (!(p->area[i] > 0) || !isfinite(p->area[i]))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing: the area of part %d at hinge %d is %g (it must be positive)",
                         i % p->nstrip + 1, i / p->nstrip + 1, p->area[i]);
  for (int c = 0; c < p->ncase; c++) {
    if (!(p->limit[c] > 0) || !isfinite(p->limit[c]))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing case %d: the deflection limit %g rad must be positive and "
                         "finite", c + 1, p->limit[c]);
    for (int a = 0; a < p->naxes; a++)
      if (!(p->need[c * p->naxes + a] >= 0) || !isfinite(p->need[c * p->naxes + a]))
        return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing case %d: need %g on axis %d (finite, not negative)", c + 1,
                           p->need[c * p->naxes + a], a + 1);
    for (int i = 0; i < p->nhinge * p->nstrip * p->naxes; i++)
      if (!isfinite(p->power[(size_t)c * p->nhinge * p->nstrip * p->naxes + i]))
        return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "sizing case %d: a part's power is not finite", c + 1);
  }
  return HQ_OK;
}

double hq_sizing_surface_power(const hq_sizing_problem *p, const hq_sizing_surface *s, int c, int a)
{
  const double *pw = &p->power[((size_t)c * p->nhinge + s->hinge) * p->nstrip * p->naxes];
  double sum = 0;
  for (int k = s->s0; k <= s->s1; k++) sum += pw[k * p->naxes + a];
  return sum;
}

double hq_sizing_surface_area(const hq_sizing_problem *p, const hq_sizing_surface *s)
{
  double sum = 0;
  for (int k = s->s0; k <= s->s1; k++) sum += p->area[s->hinge * p->nstrip + k];
  return sum;
}
