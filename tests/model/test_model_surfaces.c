/* SPDX-License-Identifier: GPL-3.0-or-later */
/* hq_model_with_surfaces on the shipped Flying-V: replacing the elevons by surfaces whose tables
 * are the elevons' own (the rans-calibrated dataset scaling them by k_surface, as it scales the
 * originals) gives the same coefficients at random states, deflections and flap settings in both
 * datasets; removing them without replacement gives the base with the elevons at 0; bad
 * requests are usage errors naming the entry. */
#include <stdlib.h>

#include "check.h"
#include "load_model.h"
#include "hqkit/dynamics.h"

#define DEG (M_PI / 180.0)
#define MODEL "models/flying-v/flying-v.yaml"

static const char *const elevons[2] = {"elevon_left", "elevon_right"};
static const char *const cnames[HQ_NCOEFF] = {"CX", "CY", "CZ", "Cl", "Cm", "Cn"};

static double uniform(unsigned *seed, double lo, double hi)
{
  *seed = *seed * 1103515245u + 12345u;
  return lo + (hi - lo) * (double)((*seed >> 8) & 0xffffff) / (double)0xffffff;
}

/* Coefficients of model m (dataset ds, flap) with the deflections given by effector name. */
static void coeffs(const hq_model *m, const char *ds, double flap, const hq_air *air, const char *const *names,
                   const double *defl, int n, double c[HQ_NCOEFF])
{
  hq_aircraft ac;
  hq_diag d;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  CHECK(hq_aircraft_set_dataset(&ac, ds, &d) == HQ_OK);
  CHECK(hq_aircraft_set_config(&ac, "flap", flap, &d) == HQ_OK);
  double u[HQ_AC_MAX_EFFECTORS] = {0};
  for (int i = 0; i < n; i++) {
    int k = hq_model_effector(m, names[i]);
    if (k >= 0) u[k] = defl[i];
  }
  hq_aero_result r;
  CHECK(hq_aircraft_aero_eval(&ac, air, u, &r) == HQ_OK);
  for (int k = 0; k < HQ_NCOEFF; k++) c[k] = r.coeff[k];
}

int main(void)
{
  hq_model *b = load(MODEL);
  if (!b) CHECK_DONE();
  int ie[2] = {hq_model_effector(b, "elevon_left"), hq_model_effector(b, "elevon_right")};
  CHECK(ie[0] >= 0 && ie[1] >= 0);
  int t0 = hq_model_table_index(b, "vlm_CX_elevon_left");
  CHECK(t0 >= 0);
  const hq_table *g = b->tables[t0].table;
  hq_model_surface surf[2];
  const char *scale[2] = {NULL, "k_surface"};
  for (int i = 0; i < 2; i++) {
    surf[i].effector = b->effectors[ie[i]];
    surf[i].scale = scale;
    for (int k = 0; k < HQ_NCOEFF; k++) {
      char name[64];
      snprintf(name, sizeof name, "vlm_%s_%s", cnames[k], elevons[i]);
      int t = hq_model_table_index(b, name);
      surf[i].deriv[k] = t >= 0 ? b->tables[t].table->values : NULL;
      if (t >= 0) CHECK(b->tables[t].table->n[0] == g->n[0] && b->tables[t].table->n[1] == g->n[1]);
    }
  }
  CHECK(b->ndatasets == 2 && strcmp(b->datasets[1].name, "rans-calibrated") == 0);
  hq_model_surfaces spec = {.nremove = 2, .remove = elevons, .nsurface = 2, .surface = surf, .nalpha = g->n[0],
                            .nmach = g->n[1], .alpha = g->bp[0], .mach = g->bp[1]};
  hq_diag d;
  hq_model *m = hq_model_with_surfaces(b, &spec, &d);
  if (!m) fprintf(stderr, "%s\n", d.message);
  CHECK(m != NULL);
  hq_model_surfaces none = spec;
  none.nsurface = 0;
  hq_model *bare = hq_model_with_surfaces(b, &none, &d);
  CHECK(bare != NULL);
  if (!m || !bare) CHECK_DONE();
  CHECK(m->neffectors == b->neffectors && bare->neffectors == b->neffectors - 2);
  CHECK(hq_model_effector(m, "elevon_left") == b->neffectors - 2); /* the new ones come last */
  CHECK(hq_model_effector(bare, "elevon_left") < 0 && hq_model_effector(bare, "drag_rudder") >= 0);

  /* every effector deflected, at random states across the tables' range and beyond */
  const char *names[HQ_AC_MAX_EFFECTORS];
  int ne = b->neffectors;
  for (int k = 0; k < ne; k++) names[k] = b->effectors[k].name;
  unsigned seed = 7;
  double worst = 0, worst_bare = 0;
  for (int trial = 0; trial < 400; trial++) {
    hq_air air;
    double alpha = uniform(&seed, -8, 28) * DEG, beta = uniform(&seed, -10, 10) * DEG;
    double vt = uniform(&seed, 60, 260), alt = uniform(&seed, 0, 11000);
    CHECK(hq_air_data(b, vt, alpha, beta, alt, uniform(&seed, -0.3, 0.3), uniform(&seed, -0.2, 0.2),
                      uniform(&seed, -0.2, 0.2), &air, NULL) == HQ_OK);
    double defl[HQ_AC_MAX_EFFECTORS];
    for (int k = 0; k < ne; k++) defl[k] = uniform(&seed, -25, 25) * DEG;
    double flap = trial % 3 == 0 ? 0 : uniform(&seed, 0, 40) * DEG;
    for (int ds = 0; ds < 2; ds++) {
      const char *dn = b->datasets[ds].name;
      double cb[HQ_NCOEFF], cm[HQ_NCOEFF], c0[HQ_NCOEFF], cn[HQ_NCOEFF];
      coeffs(b, dn, flap, &air, names, defl, ne, cb);
      coeffs(m, dn, flap, &air, names, defl, ne, cm);
      coeffs(bare, dn, flap, &air, names, defl, ne, cn);
      double d0[HQ_AC_MAX_EFFECTORS];
      memcpy(d0, defl, sizeof d0);
      d0[ie[0]] = d0[ie[1]] = 0;
      coeffs(b, dn, flap, &air, names, d0, ne, c0);
      for (int k = 0; k < HQ_NCOEFF; k++) {
        worst = fmax(worst, fabs(cm[k] - cb[k]));
        worst_bare = fmax(worst_bare, fabs(cn[k] - c0[k]));
      }
    }
  }
  /* the same terms summed in another order: rounding only */
  CHECK(worst < 1e-14);
  CHECK(worst_bare < 1e-14);
  printf("largest difference: replaced %.3g, removed %.3g\n", worst, worst_bare);

  /* bad requests */
  const char *bad_remove[1] = {"elevon_middle"};
  hq_model_surfaces bad = spec;
  bad.remove = bad_remove, bad.nremove = 1;
  CHECK(hq_model_with_surfaces(b, &bad, &d) == NULL && d.status == HQ_EUSAGE && strstr(d.message, "elevon_middle"));
  bad = spec;
  bad.nremove = 0; /* the new names are taken by the kept elevons */
  CHECK(hq_model_with_surfaces(b, &bad, &d) == NULL && d.status == HQ_EUSAGE && strstr(d.message, "elevon_left"));
  hq_model_surface s2[2] = {surf[0], surf[0]};
  bad = spec;
  bad.surface = s2;
  CHECK(hq_model_with_surfaces(b, &bad, &d) == NULL && d.status == HQ_EUSAGE && strstr(d.message, "twice"));
  s2[1] = surf[1];
  s2[1].effector.max = s2[1].effector.min;
  CHECK(hq_model_with_surfaces(b, &bad, &d) == NULL && d.status == HQ_EUSAGE && strstr(d.message, "stops"));
  s2[1] = surf[1];
  s2[1].effector.max = INFINITY;
  CHECK(hq_model_with_surfaces(b, &bad, &d) == NULL && d.status == HQ_EUSAGE && strstr(d.message, "stops"));
  const char *bad_scale[2] = {NULL, "k_nothing"};
  s2[1] = surf[1];
  s2[1].scale = bad_scale;
  bad = spec;
  bad.surface = s2;
  CHECK(hq_model_with_surfaces(b, &bad, &d) == NULL && d.status == HQ_EUSAGE && strstr(d.message, "k_nothing"));
  double nan_table[64 * 8];
  for (int i = 0; i < g->n[0] * g->n[1]; i++) nan_table[i] = i == 3 ? NAN : 0.0;
  s2[1] = surf[1];
  s2[1].deriv[HQ_CM] = nan_table;
  bad = spec;
  bad.surface = s2;
  CHECK(g->n[0] * g->n[1] <= 64 * 8);
  CHECK(hq_model_with_surfaces(b, &bad, &d) == NULL && d.status == HQ_EUSAGE);

  hq_model_free(m);
  hq_model_free(bare);
  hq_model_free(b);
  CHECK_DONE();
}
