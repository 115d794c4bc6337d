/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sized layouts re-flown (tests/study/data/verify_small.yaml: sizing_small.yaml with the
 * steady-heading sideslip, `replaces:` and `verify: true`). Every cell is re-flown with each layout
 * and each run is a verdict or a reason; a failing run names its first failed check; no surface
 * passes the sizing limit; the steady manoeuvres the model's own surfaces meet are met with each
 * layout. Each layout's model has its surfaces in place of the replaced effectors, and their
 * effect on Cm, Cl and Cn matches, by a route written here, the lattice over each surface's own
 * span and hinge (one region, not the study's parts) with the pair deflected alike or opposite,
 * times the dataset's calibration, at a grid point of the tables (alpha 4 deg, M 0.6). */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <string.h>

#include "check.h"
#include "hqkit/study/run.h"

#define DEG (M_PI / 180.0)

/* d(Cl, Cm, Cn)/d(deflection) of the model's effectors kr (the right side) and kl (the left, with
 * sign_l: the lattice's sgndup) moved together at alpha and Mach, dataset ds, by central differences. */
static void model_power(const hq_model *m, const char *ds, int kl, int kr, double sign_l, double alpha, double mach,
                        double out[3])
{
  hq_aircraft ac;
  hq_diag d;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK && hq_aircraft_set_dataset(&ac, ds, &d) == HQ_OK);
  hq_air air;
  double alt = 7650, a0;
  {
    hq_air probe;
    CHECK(hq_air_data(m, 100, alpha, 0, alt, 0, 0, 0, &probe, NULL) == HQ_OK);
    a0 = probe.a;
  }
  CHECK(hq_air_data(m, mach * a0, alpha, 0, alt, 0, 0, 0, &air, NULL) == HQ_OK);
  double h = 1e-4, c[2][3];
  for (int s = 0; s < 2; s++) {
    double u[HQ_AC_MAX_EFFECTORS] = {0};
    u[kr] = s ? -h : h;
    u[kl] = sign_l * (s ? -h : h);
    hq_aero_result r;
    CHECK(hq_aircraft_aero_eval(&ac, &air, u, &r) == HQ_OK);
    for (int k = 0; k < 3; k++) c[s][k] = r.coeff_ref[HQ_CL_ROLL + k];
  }
  for (int k = 0; k < 3; k++) out[k] = (c[0][k] - c[1][k]) / (2 * h);
}

/* The same from the lattice: surface `surface`, y0..y1 m along it, hinge xh, the image with sgndup. */
static void lattice_power(const hq_avl *g, int surface, double y0, double y1, double xh, double sgndup, double alpha,
                          double mach, double out[3])
{
  double span = hq_avl_surface_span(&g->surfaces[surface]);
  hq_vlm_options vo;
  hq_vlm_options_default(&vo);
  vo.mach = mach;
  hq_vlm *v = NULL;
  hq_diag d;
  CHECK(hq_vlm_alloc(g, &vo, &v, &d) == HQ_OK);
  if (!v) return;
  hq_vlm_cond c;
  hq_vlm_cond_init(v, &c, alpha);
  double col[HQ_VLM_NCOEF];
  hq_vlm_region r = {surface, y0 / span, y1 / span, 1, 1, &xh, sgndup, 0};
  CHECK(hq_vlm_region_derivs(v, &c, &r, col, NULL, &d) == HQ_OK);
  out[0] = col[HQ_VLM_CROLL_B], out[1] = col[HQ_VLM_CM], out[2] = col[HQ_VLM_CYAW_B];
  hq_vlm_free(v);
}

static double table_at(const hq_model *m, const char *name, double alpha, double mach)
{
  int t = hq_model_table_index(m, name);
  CHECK(t >= 0);
  if (t < 0) return NAN;
  double x[2] = {alpha, mach}, y = NAN;
  CHECK(hq_table_eval(m->tables[t].table, x, &y, NULL) == HQ_OK);
  return y;
}

int main(void)
{
  gsl_set_error_handler_off();
  hq_diag d;
  hq_analysis *a = hq_analysis_load("tests/study/data/verify_small.yaml", &d);
  if (!a) fprintf(stderr, "%s:%d:%d: %s\n", d.file, d.line, d.column, d.message);
  CHECK(a != NULL);
  if (!a) CHECK_DONE();
  hq_study s;
  hq_status st = hq_study_run(a, 2, &s, &d);
  if (st) fprintf(stderr, "%s\n", d.message);
  CHECK(st == HQ_OK);
  const hq_study_verify *v = s.verify;
  CHECK(v != NULL);
  if (st || !v) CHECK_DONE();
  CHECK(v->nlayouts == 2 && v->nruns == 2 * s.ncells);
  hq_avl *g = NULL;
  CHECK(hq_avl_read(a->geometry_path, &g, &d) == HQ_OK);
  int wing = hq_avl_surface_index(g, "Wing"), winglet = hq_avl_surface_index(g, "Winglet");
  const hq_study_sizing *zw = s.sizing, *zr = s.sizing->rudder;
  int ready = 0;
  for (int l = 0; l < v->nlayouts; l++) {
    const hq_study_layout *L = &v->layout[l];
    if (!L->ready) { CHECK(L->message[0] != 0); continue; }
    ready++;
    const hq_model *m = L->model;
    CHECK(L->neffectors == 2 * (L->wing->nsurf + L->rudder->nsurf));
    CHECK(hq_model_effector(m, "elevon_left") < 0 && hq_model_effector(m, "elevator_right") < 0 &&
          hq_model_effector(m, "rudder_left") < 0 && hq_model_effector(m, "drag_rudder") >= 0);
    /* each surface pair: alike (pitch) and opposite (roll) on the wing, the rudders' pair both the same way */
    for (int j = 0, k = 0; j < L->wing->nsurf + L->rudder->nsurf; j++, k += 2) {
      int is_wing = j < L->wing->nsurf;
      const hq_sizing_surface *u = is_wing ? &L->wing->surf[j] : &L->rudder->surf[j - L->wing->nsurf];
      const hq_study_sizing *z = is_wing ? zw : zr;
      double xh = z->region->xhinge[u->hinge], alpha = 4 * DEG, mach = 0.6;
      for (int ds = 0; ds < 2; ds++) {
        const char *dn = a->model->datasets[ds].name;
        double kcal = ds == 0 ? 1.0 : table_at(a->model, is_wing ? "k_surface" : "k_rudder", alpha, mach);
        for (int pair = 0; pair < (is_wing ? 2 : 1); pair++) {
          double sg = is_wing ? (pair ? -1.0 : 1.0) : -1.0, pm[3] = {0}, pl[3] = {0};
          model_power(m, dn, L->effector[k], L->effector[k + 1], sg, alpha, mach, pm);
          lattice_power(g, is_wing ? wing : winglet, z->y[u->s0], z->y[u->s1 + 1], xh, sg, alpha, mach, pl);
          for (int x = 0; x < 3; x++) CHECK_REL(pm[x], kcal * pl[x], 1e-6, 1e-9);
        }
      }
    }
  }
  CHECK(ready >= 1);
  int failing = 0;
  for (int i = 0; i < v->nruns; i++) {
    const hq_study_verify_run *r = &v->runs[i];
    if (!r->flown) { CHECK(r->message[0] != 0); continue; }
    CHECK(r->largest <= a->sizing.limit + 1e-9);
    CHECK(r->result.met ? r->result.first_failed < 0 : r->result.first_failed >= 0);
    failing += !r->result.met;
    /* the trim margin holds with every layout here (it is one of the sizing's cases) */
    if (strcmp(a->manoeuvres[s.cells[r->cell].manoeuvre].type->name, "trim-margin") == 0) CHECK(r->result.met);
  }
  /* the pull-up at M 0.6 is not met with the model's own surfaces either: reported, not hidden */
  CHECK(failing > 0);
  /* closed loop through the allocation: the steady manoeuvres the model's own surfaces meet are met
   * with every layout too (the layouts are sized for them; a rate box about the second-order
   * actuators' positions once made the method's loops diverge here) */
  for (int i = 0; i < v->nruns; i++) {
    const hq_study_verify_run *r = &v->runs[i];
    const hq_study_cell *c = &s.cells[r->cell];
    const char *name = a->manoeuvres[c->manoeuvre].type->name;
    if (!v->layout[r->layout].ready || !c->flown || !c->result.met) continue;
    if (strcmp(name, "steady-heading-sideslip") && strcmp(name, "one-engine-inoperative")) continue;
    CHECK(r->flown && r->result.met);
    if (!(r->flown && r->result.met)) fprintf(stderr, "  %s with layout %d: not met\n", name, r->layout);
  }
  hq_avl_free(g);
  hq_study_free(&s);
  hq_analysis_free(a);
  CHECK_DONE();
}
