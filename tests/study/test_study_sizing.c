/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Sizing as a step of a study (tests/study/data/sizing_small.yaml: the Flying-V at M 0.6, both
 * datasets, the trim margin and the pull-up with their elevator searches, bank-to-bank with its
 * aileron search, the method's region). The cases are the searches met, each need the moment its
 * control made at the factor found (|derivative x deflection|, recomputed here from the search),
 * a roll case with the trim's pitch; a search not met at any factor is counted out, not hidden.
 * Every layout found meets every case by a route written here: each surface as one region of the
 * lattice over its own span (not the sum of the study's parts) at the case's alpha and Mach, times
 * the dataset's calibration, the shared travel split over the linear programme's vertices; and
 * the optimal layout is never larger than the sequential one; the Pareto front of area against
 * margin rises from the optimal area, neither layout beyond it, its last layout meeting every case
 * with its margin by that route. The winglet's rudder region, from
 * the one-engine-out case's rudder searches, likewise, its whole-span power at x/c 0.5 the
 * lattice's own rudder derivative. A region too small for some cases names them and sets them
 * aside. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <string.h>

#include "check.h"
#include "hqkit/study/run.h"

#define DEG (M_PI / 180.0)

/* pitch and roll power of one surface (y0..y1, hinge xh) at a case, from one lattice region */
static void surface_power(const hq_avl *g, double y0, double y1, double xh, double alpha, double mach, double pw[2])
{
  double span = hq_avl_surface_span(&g->surfaces[0]);
  hq_vlm_options vo;
  hq_vlm_options_default(&vo);
  vo.mach = mach;
  hq_vlm *v = NULL;
  hq_diag d;
  pw[0] = pw[1] = NAN;
  if (hq_vlm_alloc(g, &vo, &v, &d)) { CHECK(0); return; }
  hq_vlm_cond c;
  hq_vlm_cond_init(v, &c, alpha);
  double col[HQ_VLM_NCOEF];
  for (int a = 0; a < 2; a++) {
    hq_vlm_region r = {0, y0 / span, y1 / span, 1, 1, &xh, a == 0 ? 1.0 : -1.0, 0};
    CHECK(hq_vlm_region_derivs(v, &c, &r, col, NULL, &d) == HQ_OK);
    pw[a] = fabs(col[a == 0 ? HQ_VLM_CM : HQ_VLM_CROLL_B]);
  }
  hq_vlm_free(v);
}

/* the layout meets the case: the shared surfaces' travel over the vertices (each all pitch or
 * all roll, or one fractional) */
static int meets(int n, const double (*pw)[2], const unsigned *axes, const double need[2], double L)
{
  double P = 0, R = 0, sp[4], sr[4];
  int ns = 0;
  for (int k = 0; k < n; k++) {
    if (axes[k] == 1) P += pw[k][0] * L;
    else if (axes[k] == 2) R += pw[k][1] * L;
    else sp[ns] = pw[k][0], sr[ns] = pw[k][1], ns++;
  }
  for (int m = 0; m < (1 << ns); m++)
    for (int f = -1; f < ns; f++) {
      double p = P, r = R;
      for (int k = 0; k < ns; k++)
        if (k != f) { if (m >> k & 1) p += sp[k] * L; else r += sr[k] * L; }
      if (f >= 0) {
        double a = sp[f] > 0 ? fmin(L, fmax(0, (need[0] - p) / sp[f])) : 0;
        p += sp[f] * a, r += sr[f] * (L - a);
      }
      if (p >= need[0] * (1 - 1e-9) && r >= need[1] * (1 - 1e-9)) return 1;
    }
  return 0;
}

int main(void)
{
  gsl_set_error_handler_off();
  hq_diag d;
  hq_analysis *a = hq_analysis_load("tests/study/data/sizing_small.yaml", &d);
  CHECK(a != NULL);
  if (!a) { fprintf(stderr, "%s:%d:%d %s\n", d.file, d.line, d.column, d.message); CHECK_DONE(); }
  CHECK(a->sizing.enabled && a->sizing.wing.nparts == 8 && a->sizing.wing.nhinges == 4 && a->sizing.wing.calibration[1] >= 0 &&
        a->sizing.rudder.enabled && a->sizing.rudder.calibration[1] >= 0);
  hq_study s;
  CHECK(hq_study_run(a, 1, &s, &d) == HQ_OK);
  const hq_study_sizing *z = s.sizing;
  CHECK(z && z->done && z->nproblems == 3);
  if (!z || !z->done) { hq_study_free(&s); hq_analysis_free(a); CHECK_DONE(); }
  /* the cases: every search of the two controls either a case or counted out */
  int counted = 0, yaw = 0;
  for (int i = 0; i < s.nsearches; i++) {
    const char *ctl = a->manoeuvres[s.cells[s.searches[i].cell].manoeuvre].control[s.searches[i].control];
    int rudder = strcmp(ctl, "rudder") == 0;
    counted += !rudder && s.searches[i].result.verdict != HQ_AUTHORITY_NOT_MET;
    yaw += rudder;
  }
  CHECK(z->ncases == counted && z->problem[2].ncases == z->ncases);
  CHECK(z->problem[2].nunsized == s.nsearches - yaw - counted);
  for (int i = 0; i < z->ncases; i++) {
    const hq_study_sizing_case *k = &z->cases[i];
    const hq_authority_result *r = &s.searches[k->search].result;
    double want = r->verdict == HQ_AUTHORITY_NOT_NEEDED ? 0 : fabs(r->derivative[k->axis == 0 ? 1 : 0] * r->deflection);
    CHECK_REL(k->need[k->axis], want, 1e-15, 0);
    CHECK(k->limit > 0 && k->limit <= a->sizing.limit);
    if (k->axis == 1) CHECK(k->trim_search >= 0 && k->need[0] > 0);
  }
  hq_avl *g = NULL;
  CHECK(hq_avl_read(a->geometry_path, &g, &d) == HQ_OK);
  for (int p = 0; g && p < z->nproblems; p++) {
    const hq_study_sizing_problem *P = &z->problem[p];
    CHECK(P->optimal_found && P->sequential_found && P->optimal_complete);
    if (!P->optimal_found) continue;
    CHECK(P->optimal.area <= P->sequential.area * (1 + 1e-12));
    printf("%s: optimal %.4f m^2, sequential %.4f m^2, margin %.4f\n", P->label, P->optimal.area, P->sequential.area,
           P->optimal.margin);
    for (int j = 0; j < P->ncases; j++) {
      const hq_study_sizing_case *k = &z->cases[P->cases[j]];
      for (int which = 0; which < 2; which++) {
        const hq_sizing_layout *l = which ? &P->sequential : &P->optimal;
        double pw[HQ_SIZING_MAX_SURFACES][2];
        unsigned axes[HQ_SIZING_MAX_SURFACES];
        for (int u = 0; u < l->nsurf; u++) {
          surface_power(g, z->y[l->surf[u].s0], z->y[l->surf[u].s1 + 1], a->sizing.wing.xhinge[l->surf[u].hinge], k->alpha,
                        k->mach, pw[u]);
          pw[u][0] *= k->factor, pw[u][1] *= k->factor;
          axes[u] = l->surf[u].axes;
        }
        CHECK(meets(l->nsurf, (const double(*)[2])pw, axes, k->need, k->limit));
      }
    }
    /* the Pareto front: complete, least area first with the margin rising, starting at the optimal
     * area; neither the optimal nor the sequential layout beyond it (the front's least area for
     * their margin no larger than theirs); its last layout meets every case within its limit less
     * its margin by the test's route */
    CHECK(P->npareto >= 2 && P->pareto_complete);
    if (P->npareto < 1) continue;
    CHECK_REL(P->pareto[0].area, P->optimal.area, 1e-12, 0);
    CHECK(P->pareto[0].margin >= P->optimal.margin - 1e-9);
    for (int i = 1; i < P->npareto; i++)
      CHECK(P->pareto[i].area > P->pareto[i - 1].area && P->pareto[i].margin > P->pareto[i - 1].margin);
    for (int which = 0; which < 2; which++) {
      const hq_sizing_layout *l = which ? &P->sequential : &P->optimal;
      int i = 0;
      while (i < P->npareto && P->pareto[i].margin < l->margin - 1e-9) i++;
      CHECK(i < P->npareto && P->pareto[i].area <= l->area * (1 + 1e-12));
    }
    const hq_sizing_layout *last = &P->pareto[P->npareto - 1];
    printf("%s: Pareto front of %d points, %.4f m^2 at margin %.4f to %.4f m^2 at %.4f\n", P->label, P->npareto,
           P->pareto[0].area, P->pareto[0].margin, last->area, last->margin);
    for (int j = 0; j < P->ncases; j++) {
      const hq_study_sizing_case *k = &z->cases[P->cases[j]];
      double pw[HQ_SIZING_MAX_SURFACES][2];
      unsigned axes[HQ_SIZING_MAX_SURFACES];
      for (int u = 0; u < last->nsurf; u++) {
        surface_power(g, z->y[last->surf[u].s0], z->y[last->surf[u].s1 + 1], a->sizing.wing.xhinge[last->surf[u].hinge],
                      k->alpha, k->mach, pw[u]);
        pw[u][0] *= k->factor, pw[u][1] *= k->factor;
        axes[u] = last->surf[u].axes;
      }
      CHECK(meets(last->nsurf, (const double(*)[2])pw, axes, k->need, k->limit * (1 - last->margin + 1e-9)));
    }
  }
  /* the rudder: yaw cases from the rudder's searches; each layout meets them by the test's route
   * (the surface as one lattice region over its span, both rudders the same way: the image moved
   * opposite in the mirror sense); that pair's yawing moment is twice the right rudder's alone
   * (superposition and the lattice's symmetry, two routes, 1e-12) */
  const hq_study_sizing *zr = z->rudder;
  CHECK(zr && zr->done && zr->naxes == 1 && zr->ncases > 0);
  for (int p = 0; g && zr && zr->done && p < zr->nproblems; p++) {
    const hq_study_sizing_problem *P = &zr->problem[p];
    CHECK(P->optimal_found && P->sequential_found && P->optimal.area <= P->sequential.area * (1 + 1e-12));
    printf("rudder, %s: optimal %.4f m^2 (x/c %.2f), sequential %.4f m^2\n", P->label, P->optimal.area,
           a->sizing.rudder.xhinge[P->optimal.surf[0].hinge], P->sequential.area);
    for (int j = 0; j < P->ncases; j++) {
      const hq_study_sizing_case *k = &zr->cases[P->cases[j]];
      const hq_sizing_surface *u = &P->optimal.surf[0];
      double xh = a->sizing.rudder.xhinge[u->hinge], col[HQ_VLM_NCOEF];
      hq_vlm_options vo;
      hq_vlm_options_default(&vo);
      vo.mach = k->mach;
      hq_vlm *v = NULL;
      if (hq_vlm_alloc(g, &vo, &v, &d)) { CHECK(0); continue; }
      hq_vlm_cond c;
      hq_vlm_cond_init(v, &c, k->alpha);
      double along = hq_avl_surface_span(&g->surfaces[1]);
      hq_vlm_region r = {1, zr->y[u->s0] / along, zr->y[u->s1 + 1] / along, 1, 1, &xh, -1.0, 0};
      CHECK(hq_vlm_region_derivs(v, &c, &r, col, NULL, &d) == HQ_OK);
      CHECK(fabs(col[HQ_VLM_CYAW_B]) * k->factor * k->limit >= k->need[0] * (1 - 1e-9));
      if (p == 0 && j == 0) {
        double pair = col[HQ_VLM_CYAW_B], one[HQ_VLM_NCOEF];
        hq_vlm_region right = r;
        right.sgndup = 0;
        CHECK(hq_vlm_region_derivs(v, &c, &right, one, NULL, &d) == HQ_OK);
        printf("rudder pair Cn %.8f per rad, the right one alone %.8f\n", pair, one[HQ_VLM_CYAW_B]);
        CHECK_REL(pair, 2 * one[HQ_VLM_CYAW_B], 1e-12, 0);
      }
      hq_vlm_free(v);
    }
  }
  hq_avl_free(g);
  hq_study_free(&s);
  /* a region too small for some case (the tip's last 1.5 m at x/c 0.95): those cases are named and
   * set aside, never hidden, and the count adds up */
  a->sizing.wing.y0 = 30.5, a->sizing.wing.nparts = 1, a->sizing.wing.nhinges = 1;
  CHECK(hq_study_run(a, 1, &s, &d) == HQ_OK);
  z = s.sizing;
  CHECK(z && z->done);
  for (int p = 0; z && p < z->nproblems; p++) {
    const hq_study_sizing_problem *P = &z->problem[p];
    printf("%s, tip region: %d cases beyond it, %d sized\n", P->label, P->nunmet, P->ncases);
    CHECK(P->nunmet > 0 && P->unmet_case >= 0 && (P->unmet_axis == 0 || P->unmet_axis == 1));
    CHECK(P->nunmet + P->ncases == (p < 2 ? z->ncases / 2 : z->ncases));
  }
  hq_study_free(&s);
  hq_analysis_free(a);
  CHECK_DONE();
}
