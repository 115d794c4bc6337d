/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Apparent (added) mass of the lattice's surfaces, strip theory on the flat chord surface.
 *
 * Why: a flat plate accelerating normal to itself carries a non-circulatory pressure field
 * whose reaction is that of a mass rho pi c^2/4 per unit span at mid-chord, plus a rotary
 * inertia rho pi c^4/128 per unit span about the mid-chord (the non-circulatory terms of
 * Theodorsen's unsteady thin-airfoil theory). The quasi-steady lattice has no such term; AVL's
 * eigen-analysis includes it, and the flat-plate strip value reproduces AVL's shipped system
 * matrix (tests/avl_plane). Interference between strips and surfaces is neglected, as there.
 *
 * A strip of chord c and width w with unit normal n at mid-chord P adds m g g^T, m = pi c^2 w/4,
 * g = [n ; (P - about) x n]: the normal velocity of P is g . nu for nu = (u v w p q r) of the
 * point `about`. Its rotary term adds I e e^T to the rotation block, I = pi c^4 w/128, e the
 * spanwise axis. */
#include "vlm_internal.h"

#include <math.h>
#include <string.h>

static void add_strip(double M[6][6], const double about[3], const double P[3], const double n[3],
                      const double e[3], double c, double w)
{
  double r[3] = {P[0] - about[0], P[1] - about[1], P[2] - about[2]};
  double g[6] = {n[0], n[1], n[2], r[1] * n[2] - r[2] * n[1], r[2] * n[0] - r[0] * n[2],
                 r[0] * n[1] - r[1] * n[0]};
  double m = M_PI * c * c * w / 4.0, I = M_PI * c * c * c * c * w / 128.0;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) M[i][j] += m * g[i] * g[j];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) M[3 + i][3 + j] += I * e[i] * e[j];
}

hq_status hq_vlm_apparent_mass(const hq_vlm *v, const double about[3], double M[6][6], hq_diag *d)
{
  memset(M, 0, 36 * sizeof M[0][0]);
  if (!v || !about) return hq_diag_set(d, HQ_EINPUT, NULL, 0, 0, "apparent mass: no lattice or point");
  if (!isfinite(about[0]) || !isfinite(about[1]) || !isfinite(about[2]))
    return hq_diag_set(d, HQ_EINPUT, NULL, 0, 0, "apparent mass: the point (%g, %g, %g) is not finite",
                       about[0], about[1], about[2]);
  for (int k = 0; k < v->ns; k++) {
    const hq_vlm_strip_geom *S = &v->s[k];
    if (S->noload) continue; /* NOLOAD surfaces carry no load in the lattice either */
    double c = S->c_c, w = S->width;
    double n[3] = {0, -S->axis[2], S->axis[1]}, e[3] = {0, S->axis[1], S->axis[2]};
    double P[3] = {S->le_c[0] + 0.5 * c, S->le_c[1], S->le_c[2]};
    add_strip(M, about, P, n, e, c, w);
    if (v->iysym) {
      /* iYsym: the lattice is half the configuration; its mirror about y = 0 is the other half
       * (the sign of the flow symmetry does not matter to the air's inertia) */
      double Pm[3] = {P[0], -P[1], P[2]}, nm[3] = {0, -n[1], n[2]}, em[3] = {0, -e[1], e[2]};
      add_strip(M, about, Pm, nm, em, c, w);
    }
  }
  /* exactly symmetric whatever the summation order */
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < i; j++) M[i][j] = M[j][i];
  return HQ_OK;
}

double hq_vlm_apparent_mass_entry(const double M[6][6], int i, int j)
{
  double x = M[i][j], bound = sqrt(fabs(M[i][i]) * fabs(M[j][j]));
  /* sums of mirrored strips cancel to round-off, not to 0; |M_ij| <= bound for a PSD matrix */
  if (fabs(x) <= 1e-12 * bound || x == 0) return 0.0; /* also turns -0 into 0 */
  return x;
}

hq_status hq_vlm_apparent_mass_of(const hq_avl *g, const hq_vlm_options *o, const double about[3], double M[6][6],
                                  hq_diag *d)
{
  hq_vlm_options def;
  if (!o) {
    hq_vlm_options_default(&def);
    o = &def;
  }
  hq_vlm *v = NULL;
  hq_status s = hq_vlm_alloc(g, o, &v, d);
  if (!s) s = hq_vlm_apparent_mass(v, about, M, d);
  hq_vlm_free(v);
  return s;
}
