/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Classical checks of the vortex lattice: elliptic wing against lifting-line theory, circular
 * wing against Kinner, symmetry of deflections, superposition of candidate strips, Y-image
 * symmetry against the duplicated full wing, Prandtl-Glauert scaling. */
#include "check.h"
#include "hqkit/vlm/lattice.h"

#include <stdio.h>
#include <stdlib.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define DEG (M_PI / 180.0)

static hq_vlm *from_text(const char *text, hq_avl **g, const hq_vlm_options *o)
{
  hq_diag d;
  if (hq_avl_parse(text, "generated.avl", NULL, g, &d)) {
    fprintf(stderr, "%d:%d %s\n", d.line, d.column, d.message);
    exit(2);
  }
  hq_vlm *v;
  if (hq_vlm_alloc(*g, o, &v, &d)) {
    fprintf(stderr, "%s\n", d.message);
    exit(2);
  }
  return v;
}

/* Planform with chord c(y) given at nsec sections placed as sin(pi k / 2(nsec-1)), one strip
 * per interval (surface Nspan with -sine spacing), quarter-chord line straight at x = 0. kind 0: ellipse, semi-span s, root
 * chord c0; kind 1: circle of radius s (c0 ignored). */
static char *planform(int kind, double s, double c0, int nsec, int nchord, double *sref)
{
  size_t cap = 200 + (size_t)nsec * 120;
  char *t = malloc(cap), *p = t;
  double area = kind == 0 ? M_PI * c0 * s / 2 : M_PI * s * s;
  double cref = kind == 0 ? c0 : 2 * s;
  *sref = area;
  /* sections on the nodes of the -sine spacing, so no node is moved onto a section */
  p += sprintf(p, "gen\n0.0\n0 0 0.0\n%.17g %.17g %.17g\n0 0 0\nSURFACE\nW\n%d 1.0 %d -2.0\n"
               "YDUPLICATE\n0.0\n", area, cref, 2 * s, nchord, nsec - 1);
  for (int k = 0; k < nsec; k++) {
    double y = s * sin(0.5 * M_PI * k / (nsec - 1));
    double c = kind == 0 ? c0 * sqrt(fmax(0, 1 - (y / s) * (y / s))) : 2 * sqrt(fmax(0, s * s - y * y));
    if (c < 1e-4 * (kind == 0 ? c0 : s)) c = 1e-4 * (kind == 0 ? c0 : s);
    p += sprintf(p, "SECTION\n%.17g %.17g 0 %.17g 0\n", kind == 0 ? -c / 4 : -c / 2, y, c);
  }
  return t;
}

static double lift_slope_k(const char *text, double *e, int k)
{
  hq_avl *g;
  hq_vlm *v = from_text(text, &g, NULL);
  hq_vlm_result *r;
  hq_vlm_result_alloc(v, &r, NULL);
  hq_vlm_cond c;
  hq_vlm_cond_init(v, &c, 2.0 * DEG);
  hq_vlm_solve(v, &c, r, NULL);
  double cla = r->dc[HQ_VLM_D_ALPHA * HQ_VLM_NCOEF + k];
  if (e) *e = r->e;
  hq_vlm_result_free(r);
  hq_vlm_free(v);
  hq_avl_free(g);
  return cla;
}

static double lift_slope(const char *text, double *e)
{
  return lift_slope_k(text, e, HQ_VLM_CL);
}

/* CLa at three refinements; the lattice converges when the changes shrink. */
static void refine(int kind, double s, double c0, const int *nsec, const int *nch, double *cla,
                   double *e)
{
  double sref;
  for (int i = 0; i < 3; i++) {
    char *t = planform(kind, s, c0, nsec[i], nch[i], &sref);
    cla[i] = lift_slope(t, &e[i]);
    free(t);
  }
  CHECK(fabs(cla[2] - cla[1]) < fabs(cla[1] - cla[0]));
}

static void elliptic(void)
{
  /* Prandtl lifting-line theory for an elliptic wing: CLa = a0 / (1 + a0 / (pi A)), a0 = 2 pi
   * (J. D. Anderson, Fundamentals of Aerodynamics, eq. 5.69), and e = 1. Lifting-line theory
   * holds as A grows; at A = 40 lifting-surface theory lies 0.1 % below it (Helmbold's formula
   * 2 pi A / (2 + sqrt(A^2 + 4))). Tolerance 1 % on CLa, 0.5 % on e. */
  double A = 40.0, s = 10.0, c0 = 4 * 2 * s / (M_PI * A);
  double llt = 2 * M_PI / (1 + 2 * M_PI / (M_PI * A));
  int nsec[3] = {9, 17, 33}, nch[3] = {2, 4, 8};
  double cla[3], e[3];
  refine(0, s, c0, nsec, nch, cla, e);
  for (int i = 0; i < 3; i++)
    printf("elliptic A=40 %2d strips x %d chordwise: CLa %.5f (LLT %.5f, %+.2f %%), e %.4f\n",
           nsec[i] - 1, nch[i], cla[i], llt, 100 * (cla[i] - llt) / llt, e[i]);
  CHECK_REL(cla[2], llt, 0.01, 0);
  CHECK_ABS(e[2], 1.0, 0.005);
}

static void circular(void)
{
  /* Kinner (1937), circular wing by exact lifting-surface theory: CLa = 1.790 per rad.
   * Tolerance 1 %. */
  int nsec[3] = {9, 17, 33}, nch[3] = {4, 8, 16};
  double cla[3], e[3];
  refine(1, 1.0, 0, nsec, nch, cla, e);
  for (int i = 0; i < 3; i++)
    printf("circular %2d strips x %2d chordwise: CLa %.5f (Kinner 1.790, %+.2f %%)\n", nsec[i] - 1,
           nch[i], cla[i], 100 * (cla[i] - 1.790) / 1.790);
  CHECK_REL(cla[2], 1.790, 0.01, 0);
}

static hq_vlm *load(const char *path, hq_avl **g)
{
  hq_diag d;
  if (hq_avl_read(path, g, &d)) {
    fprintf(stderr, "%s\n", d.message);
    exit(2);
  }
  hq_vlm *v;
  if (hq_vlm_alloc(*g, NULL, &v, &d)) exit(2);
  return v;
}

static void symmetry_and_candidates(void)
{
  hq_avl *g;
  hq_vlm *v = load("tests/vlm/data/wing.avl", &g);
  hq_vlm_result *r;
  hq_vlm_result_alloc(v, &r, NULL);
  hq_vlm_cond c;
  hq_vlm_cond_init(v, &c, 5.0 * DEG);
  hq_vlm_solve(v, &c, r, NULL);
  const double *flap = &r->dc[(HQ_VLM_D_NBASE + 0) * HQ_VLM_NCOEF];
  const double *ail = &r->dc[(HQ_VLM_D_NBASE + 1) * HQ_VLM_NCOEF];
  /* symmetric deflection (flap, SgnDup +1): no side force, roll or yaw */
  CHECK(fabs(flap[HQ_VLM_CL]) > 0.01);
  CHECK_ABS(flap[HQ_VLM_CY], 0, 1e-12);
  CHECK_ABS(flap[HQ_VLM_CROLL], 0, 1e-12);
  CHECK_ABS(flap[HQ_VLM_CYAW], 0, 1e-12);
  CHECK_ABS(flap[HQ_VLM_CROLL_B], 0, 1e-12);
  CHECK_ABS(flap[HQ_VLM_CYAW_B], 0, 1e-12);
  /* antisymmetric (aileron, SgnDup -1): no lift, pitch or induced-drag change */
  CHECK(fabs(ail[HQ_VLM_CROLL_B]) > 0.1);
  CHECK_ABS(ail[HQ_VLM_CL], 0, 1e-12);
  CHECK_ABS(ail[HQ_VLM_CM], 0, 1e-12);
  CHECK_ABS(ail[HQ_VLM_CDFF], 0, 1e-12);

  /* candidate region over the whole trailing edge at the flap's hinge: the sum of the strips
   * equals the one-part region and equals the file's flap (same hinge line and rule) */
  double xh[3] = {0.6, 0.75, 0.85};
  hq_vlm_region rg = {0, 0.0, 1.0, 4, 3, xh, 1.0, 0};
  double parts[4 * 3 * HQ_VLM_NCOEF], whole[3 * HQ_VLM_NCOEF], col[HQ_VLM_NCOEF];
  int counts[4];
  CHECK(hq_vlm_region_derivs(v, &c, &rg, parts, counts, NULL) == HQ_OK);
  CHECK(counts[0] + counts[1] + counts[2] + counts[3] == 12);
  hq_vlm_region one = rg;
  one.nstrip = 1;
  CHECK(hq_vlm_region_derivs(v, &c, &one, whole, NULL, NULL) == HQ_OK);
  for (int h = 0; h < 3; h++) {
    hq_vlm_candidate(&rg, parts, 0, 3, h, col);
    for (int k = 0; k < HQ_VLM_NCOEF; k++)
      CHECK_ABS(col[k], whole[h * HQ_VLM_NCOEF + k], 1e-12);
  }
  for (int k = 0; k < HQ_VLM_NCOEF; k++) CHECK_ABS(whole[1 * HQ_VLM_NCOEF + k], flap[k], 1e-10);
  /* aileron-like mirror: the region with sgndup -1 and the file's aileron (gain -1) */
  rg.sgndup = -1;
  one.sgndup = -1;
  CHECK(hq_vlm_region_derivs(v, &c, &one, whole, NULL, NULL) == HQ_OK);
  CHECK_ABS(whole[1 * HQ_VLM_NCOEF + HQ_VLM_CROLL_B], -ail[HQ_VLM_CROLL_B], 1e-10);
  CHECK_ABS(whole[1 * HQ_VLM_NCOEF + HQ_VLM_CL], 0, 1e-12);
  /* a smaller hinge chord is less effective; outer parts roll more than inner ones */
  CHECK(fabs(parts[(2 * 4 + 0) * HQ_VLM_NCOEF + HQ_VLM_CL]) < fabs(parts[(0 * 4 + 0) * HQ_VLM_NCOEF + HQ_VLM_CL]));
  /* bad regions */
  hq_diag d;
  hq_vlm_region bad = rg;
  bad.nstrip = 40; /* more parts than lattice strips */
  double big[40 * 3 * HQ_VLM_NCOEF];
  CHECK(hq_vlm_region_derivs(v, &c, &bad, big, NULL, &d) == HQ_EINPUT);
  bad = rg;
  double xbad[1] = {1.2};
  bad.nhinge = 1;
  bad.xhinge = xbad;
  CHECK(hq_vlm_region_derivs(v, &c, &bad, big, NULL, &d) == HQ_EINPUT);
  bad = rg;
  bad.surface = 7;
  CHECK(hq_vlm_region_derivs(v, &c, &bad, big, NULL, &d) == HQ_EINPUT);
  bad = rg;
  bad.eta0 = 0.8, bad.eta1 = 0.2;
  CHECK(hq_vlm_region_derivs(v, &c, &bad, big, NULL, &d) == HQ_EINPUT);
  double nan_delta[2] = {NAN, 0};
  c.delta = nan_delta;
  CHECK(hq_vlm_solve(v, &c, r, &d) == HQ_EINPUT);

  /* spanwise loading */
  c.delta = NULL;
  hq_vlm_solve(v, &c, r, NULL);
  CHECK(r->nstrip == 24);
  CHECK(r->strip[0].gamma > r->strip[11].gamma); /* root loaded more than tip */
  CHECK_REL(r->strip[0].gamma, r->strip[23].gamma, 1e-12, 0); /* mirror */
  hq_vlm_result_free(r);
  hq_vlm_free(v);
  hq_avl_free(g);
}

/* The Y-image (iYsym = 1) of a half wing reproduces the duplicated full wing. */
static void ysym_image(void)
{
  const char *half = "half\n0.0\n1 0 0.0\n30.0 2.0 15.0\n0.5 0 0\nSURFACE\nW\n8 1.0 12 1.0\nANGLE\n2.0\n"
                     "SECTION\n0 0 0 2.2 0\nSECTION\n0.4 7.5 0.75 1.8 0\n";
  const char *full = "full\n0.0\n0 0 0.0\n30.0 2.0 15.0\n0.5 0 0\nSURFACE\nW\n8 1.0 12 1.0\nYDUPLICATE\n0.0\n"
                     "ANGLE\n2.0\nSECTION\n0 0 0 2.2 0\nSECTION\n0.4 7.5 0.75 1.8 0\n";
  hq_avl *g1, *g2;
  hq_vlm *v1 = from_text(half, &g1, NULL), *v2 = from_text(full, &g2, NULL);
  hq_vlm_result *r1, *r2;
  hq_vlm_result_alloc(v1, &r1, NULL);
  hq_vlm_result_alloc(v2, &r2, NULL);
  hq_vlm_cond c1, c2;
  hq_vlm_cond_init(v1, &c1, 5 * DEG);
  hq_vlm_cond_init(v2, &c2, 5 * DEG);
  hq_vlm_solve(v1, &c1, r1, NULL);
  hq_vlm_solve(v2, &c2, r2, NULL);
  CHECK(hq_vlm_n_vortex(v1) * 2 == hq_vlm_n_vortex(v2));
  int ks[5] = {HQ_VLM_CL, HQ_VLM_CD, HQ_VLM_CM, HQ_VLM_CLFF, HQ_VLM_CDFF};
  for (int i = 0; i < 5; i++) CHECK_REL(r1->c[ks[i]], r2->c[ks[i]], 1e-9, 1e-14);
  CHECK_REL(r1->dc[HQ_VLM_CL], r2->dc[HQ_VLM_CL], 1e-9, 0);
  CHECK_REL(r1->dc[HQ_VLM_D_Q * HQ_VLM_NCOEF + HQ_VLM_CM], r2->dc[HQ_VLM_D_Q * HQ_VLM_NCOEF + HQ_VLM_CM], 1e-9, 0);
  CHECK_ABS(r1->c[HQ_VLM_CY], 0, 0);
  hq_vlm_result_free(r1);
  hq_vlm_result_free(r2);
  hq_vlm_free(v1);
  hq_vlm_free(v2);
  hq_avl_free(g1);
  hq_avl_free(g2);
}

/* Prandtl-Glauert (Goethert's rule): the circulation at Mach M equals the incompressible one
 * of the wing stretched by 1/beta in x, so the Trefftz lift slope is the stretched wing's
 * (referred to its area S/beta) divided by beta. */
static void prandtl_glauert(void)
{
  const char *w = "pg\n0.5\n0 0 0.0\n40.0 2.0 20.0\n0 0 0\nSURFACE\nW\n4 1.0 16 -2.0\nYDUPLICATE\n0.0\n"
                  "SECTION\n0 0 0 2.0 0\nSECTION\n0 10 0 2.0 0\n";
  double beta = sqrt(1 - 0.25);
  char stretched[400];
  snprintf(stretched, sizeof stretched,
           "pg\n0.0\n0 0 0.0\n%.17g 2.0 20.0\n0 0 0\nSURFACE\nW\n4 1.0 16 -2.0\nYDUPLICATE\n0.0\n"
           "SECTION\n0 0 0 %.17g 0\nSECTION\n0 10 0 %.17g 0\n",
           40.0 / beta, 2.0 / beta, 2.0 / beta);
  double cla_m = lift_slope_k(w, NULL, HQ_VLM_CLFF), cla_s = lift_slope_k(stretched, NULL, HQ_VLM_CLFF);
  CHECK_REL(cla_m, cla_s / beta, 1e-9, 0);
  hq_avl *g;
  hq_vlm_options o;
  hq_vlm_options_default(&o);
  o.mach = 0.0;
  hq_vlm *v = from_text(w, &g, &o);
  hq_vlm_result *r;
  hq_vlm_result_alloc(v, &r, NULL);
  hq_vlm_cond c;
  hq_vlm_cond_init(v, &c, 2 * DEG);
  hq_vlm_solve(v, &c, r, NULL);
  double cla0 = r->dc[HQ_VLM_CLFF];
  CHECK(cla_m > cla0 * 1.08 && cla_m < cla0 / beta); /* between 2-D-like 1/beta and 1 */
  hq_vlm_result_free(r);
  hq_vlm_free(v);
  hq_avl_free(g);
}

int main(void)
{
  elliptic();
  circular();
  symmetry_and_candidates();
  ysym_image();
  prandtl_glauert();
  CHECK_DONE();
}
