/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Validation against AVL 3.32 (the reference program, not an independent publication):
 * ../shared/data/avl-cases/{wing,plane,supra0}_avl332_forces_and_derivatives.csv, run
 * conditions from the same files (alpha, trim deflections, moment reference = the run case's
 * c.g.). AVL prints control derivatives per degree and its ST command gives Cl, Cn control
 * derivatives in body axes; rate and angle derivatives in stability axes. Tolerance: 1 %
 * relative as issue 5 asks, with an absolute floor of 1e-6 (AVL prints 6 decimals).
 *
 * Profile drag. AVL adds the run case's CDo ("CDp ... applied at XYZref", avl_doc.txt, header
 * data; the CSVs print it as CDvis) as a force along the wind. Its force and moment axes are
 * the stability axes, turned by alpha only, not by beta ("if sideslip (beta) is nonzero, then
 * CD and CY are not the true drag and side-force aligned with the relative wind", avl_doc.txt,
 * Output). With the wind along (cos a cos b, -sin b, sin a cos b) in AVL's geometry axes that
 * force has the side component -CDo sin b, so AVL's CYb holds -CDo; at XYZref it has no moment
 * and no other derivative sees it. hqkit's VLM is inviscid (vlm.h: no profile drag anywhere),
 * so the comparison adds that term to hqkit's CYb: CYb_AVL = CYb_inviscid - CDvis. */
#include "check.h"
#include "hqkit/vlm/lattice.h"

#include <stdlib.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define DEG (M_PI / 180.0)

/* known = 1: not within 1 % of AVL yet; printed with -v, not checked. None is left: every
 * comparison is checked at 1 %. The closest is the wing's stability-axis Cnb (-0.000687 against
 * -0.000680, -0.98 %): a near-zero number, 1/18 of the sin(alpha) Clb it contains, so its margin
 * is thin; its body-axis value (body_cnb) agrees to 0.05 %. The flag stays for the next one.
 * The control and design derivatives (all within 0.4 %) are computed in AVL's convention
 * (hq_vlm_options.avl_control_derivatives: the change of the induced velocity on the loaded
 * filaments left out, as AVL's numbers show, src/vlm/solve.c deriv_forces); hqkit's default, the
 * full derivative, is printed beside them (full_convention): the wing's aileron yaw -0.000049
 * against -0.000153, supra0's flap Cm 0.000095 against 0.000213. What the lattice layout takes from
 * avl_doc.txt and what was chosen by comparison with these very numbers is said in
 * src/vlm/lattice.c and influence.c (chordwise points for cosine spacing, camber-slope interval,
 * chord-weighted interpolation, core size): those comparisons are partly circular. */
typedef struct { int var, coef; double avl; const char *what; int known; } ref;

static int verbose;

static void compare(const hq_vlm *v, const hq_vlm_result *r, const ref *t, int n, const char *cs,
                    double cdvis)
{
  for (int i = 0; i < n; i++) {
    double got;
    if (t[i].var < 0) got = r->c[t[i].coef];
    else {
      got = r->dc[t[i].var * HQ_VLM_NCOEF + t[i].coef];
      if (t[i].var >= HQ_VLM_D_NBASE) got *= DEG; /* AVL: per degree */
      if (t[i].var == HQ_VLM_D_BETA && t[i].coef == HQ_VLM_CY) got -= cdvis; /* see top */
    }
    if (verbose)
      printf("%-7s %-6s %-10s got %12.6f avl %12.6f  %+.2f %%%s\n", cs, t[i].what,
             t[i].var < 0 ? "" : hq_vlm_var_name(v, t[i].var), got, t[i].avl,
             100 * (got - t[i].avl) / fabs(t[i].avl), t[i].known ? "  (known, unchecked)" : "");
    if (!t[i].known) CHECK_REL(got, t[i].avl, 0.01, 1e-6);
  }
}

/* Body-axis yaw due to sideslip against the value AVL's stability-axis Cnb and Clb give through
 * the stability-axis rotation (avl_doc.txt, Output): Cn_body = Cn' cos a + Cl' sin a. At the
 * wing's 5 deg the stability-axis Cnb (-0.00068) is mostly -Cl sin a, so it carries the 0.3 %
 * difference in Clb (sin a Clb = 0.0122, eighteen times Cnb); the body-axis value isolates the
 * yaw. */
static void body_cnb(const hq_vlm_result *r, double alpha, double cnb_avl, double clb_avl,
                     const char *cs)
{
  double got = r->dc[HQ_VLM_D_BETA * HQ_VLM_NCOEF + HQ_VLM_CYAW_B];
  double avl = cnb_avl * cos(alpha) + clb_avl * sin(alpha);
  if (verbose)
    printf("%-7s %-6s %-10s got %12.6f avl %12.6f  %+.2f %%\n", cs, "Cnb_b", "beta", got, avl,
           100 * (got - avl) / fabs(avl));
  CHECK_REL(got, avl, 0.01, 1e-6);
}

/* The same case with hqkit's default, full control derivatives: every alpha, beta and rate
 * derivative and every coefficient identical to the bit; the control derivatives printed beside
 * AVL's convention, and (the point of the default) equal to the slope of the solver's own
 * coefficients against the deflection: central differences at +-1 and +-0.5 deg, Richardson-
 * extrapolated (the normals' rotation makes the coefficients cubic in the deflection): 1e-7. */
static void full_convention(const hq_avl *g, const hq_vlm_cond *c0, const hq_vlm_result *ravl, const char *cs)
{
  hq_diag d;
  hq_vlm *v;
  hq_vlm_result *r, *rp;
  CHECK(hq_vlm_alloc(g, NULL, &v, &d) == HQ_OK);
  CHECK(hq_vlm_result_alloc(v, &r, &d) == HQ_OK && hq_vlm_result_alloc(v, &rp, &d) == HQ_OK);
  hq_vlm_cond c = *c0;
  CHECK(hq_vlm_solve(v, &c, r, &d) == HQ_OK);
  int same = 1;
  for (int k = 0; k < HQ_VLM_NCOEF; k++) {
    same &= r->c[k] == ravl->c[k];
    for (int j = 0; j < HQ_VLM_D_NBASE; j++) same &= r->dc[j * HQ_VLM_NCOEF + k] == ravl->dc[j * HQ_VLM_NCOEF + k];
  }
  CHECK(same);
  int nd = hq_vlm_n_control(v) + hq_vlm_n_design(v);
  double delta[16] = {0}, cm[HQ_VLM_NCOEF];
  for (int q = 0; q < nd && q < 16; q++) delta[q] = c0->delta ? c0->delta[q] : 0;
  c.delta = delta;
  for (int q = 0; q < nd && q < 16; q++) {
    double keep = delta[q], sl[2][HQ_VLM_NCOEF];
    for (int hh = 0; hh < 2; hh++) {
      double h = (hh ? 0.5 : 1.0) * DEG;
      delta[q] = keep - h;
      CHECK(hq_vlm_solve(v, &c, rp, &d) == HQ_OK);
      memcpy(cm, rp->c, sizeof cm);
      delta[q] = keep + h;
      CHECK(hq_vlm_solve(v, &c, rp, &d) == HQ_OK);
      for (int k = 0; k < HQ_VLM_NCOEF; k++) sl[hh][k] = (rp->c[k] - cm[k]) / (2 * h);
    }
    delta[q] = keep;
    static const int ks[4] = {HQ_VLM_CY, HQ_VLM_CM, HQ_VLM_CROLL_B, HQ_VLM_CYAW_B};
    for (int i = 0; i < 4; i++) {
      int k = ks[i];
      double full = r->dc[(HQ_VLM_D_NBASE + q) * HQ_VLM_NCOEF + k];
      double slope = (4 * sl[1][k] - sl[0][k]) / 3;
      CHECK_ABS(slope, full, 1e-10 + 1e-7 * fabs(full));
      if (verbose)
        printf("%-7s %-5s %-10s full %12.6f  AVL's convention %12.6f  (per deg)\n", cs, hq_vlm_coef_name(k),
               hq_vlm_var_name(v, HQ_VLM_D_NBASE + q), full * DEG,
               ravl->dc[(HQ_VLM_D_NBASE + q) * HQ_VLM_NCOEF + k] * DEG);
    }
  }
  hq_vlm_result_free(r);
  hq_vlm_result_free(rp);
  hq_vlm_free(v);
}

static hq_vlm *load(const char *path, hq_avl **g)
{
  hq_diag d;
  if (hq_avl_read(path, g, &d)) {
    char b[1600];
    hq_diag_format(&d, b, sizeof b);
    fprintf(stderr, "%s\n", b);
    exit(2);
  }
  /* AVL's convention for control and design derivatives (hq_vlm_options); full_convention()
   * shows what hqkit's default gives */
  hq_vlm_options o;
  hq_vlm_options_default(&o);
  o.avl_control_derivatives = 1;
  hq_vlm *v;
  if (hq_vlm_alloc(*g, &o, &v, &d)) {
    fprintf(stderr, "alloc: %s\n", d.message);
    exit(2);
  }
  return v;
}

enum { A = HQ_VLM_D_ALPHA, B = HQ_VLM_D_BETA, P = HQ_VLM_D_P, Q = HQ_VLM_D_Q, R = HQ_VLM_D_R };
enum { D1 = HQ_VLM_D_NBASE, D2, D3, D4 };

static void wing(void)
{
  hq_avl *g;
  hq_vlm *v = load("tests/vlm/data/wing.avl", &g);
  hq_vlm_result *r;
  hq_vlm_result_alloc(v, &r, NULL);
  hq_vlm_cond c;
  hq_vlm_cond_init(v, &c, 5.0 * DEG); /* Xref 0.5 from the file */
  CHECK(hq_vlm_solve(v, &c, r, NULL) == HQ_OK);
  static const ref t[] = {
    {-1, HQ_VLM_CL, 0.55609, "CL", 0},       {-1, HQ_VLM_CDFF, 0.01331, "CDi", 0},
    {-1, HQ_VLM_CD, 0.01356, "CDnear", 0},   {-1, HQ_VLM_CM, -0.05187, "Cm", 0},
    {A, HQ_VLM_CL, 4.511857, "CLa", 0},      {A, HQ_VLM_CM, -0.489677, "Cma", 0},
    {B, HQ_VLM_CY, -0.032157, "CYb", 0},     {B, HQ_VLM_CROLL, -0.139514, "Clb", 0},
    {P, HQ_VLM_CROLL, -0.492168, "Clp", 0},  {P, HQ_VLM_CY, -0.048415, "CYp", 0},
    {P, HQ_VLM_CYAW, -0.040111, "Cnp", 0},   {Q, HQ_VLM_CL, 5.280967, "CLq", 0},
    {Q, HQ_VLM_CM, -1.258924, "Cmq", 0},     {R, HQ_VLM_CY, 0.039961, "CYr", 0},
    {R, HQ_VLM_CROLL, 0.155756, "Clr", 0},   {R, HQ_VLM_CYAW, -0.006310, "Cnr", 0},
    {D1, HQ_VLM_CL, 0.044961, "CLd", 0},     {D1, HQ_VLM_CM, -0.014501, "Cmd", 0},
    {D1, HQ_VLM_CDFF, 0.002176, "CDffd", 0}, {D2, HQ_VLM_CY, 0.003318, "CYd", 0},
    {D2, HQ_VLM_CROLL_B, 0.008429, "Cld", 0}, {D2, HQ_VLM_CYAW_B, -0.000153, "Cnd", 0},
    {B, HQ_VLM_CYAW, -0.000680, "Cnb", 0},   /* near zero (1/18 of sin(alpha) Clb): -0.98 %, see top */
  };
  compare(v, r, t, (int)(sizeof t / sizeof *t), "wing", 0.0); /* CDvis 0.00000 */
  body_cnb(r, c.alpha, -0.000680, -0.139514, "wing");
  CHECK_REL(r->xnp, 0.717062, 0.01, 1e-6);
  CHECK_REL(r->e, 0.9848, 0.01, 1e-6);
  full_convention(g, &c, r, "wing");
  hq_vlm_result_free(r);
  hq_vlm_free(v);
  hq_avl_free(g);
}

static void plane(void)
{
  hq_avl *g;
  hq_vlm *v = load("tests/vlm/data/plane.avl", &g);
  hq_vlm_result *r;
  hq_vlm_result_alloc(v, &r, NULL);
  hq_vlm_cond c;
  hq_vlm_cond_init(v, &c, -0.14505 * DEG);
  double delta[3] = {0, 1.02168 * DEG, 0}; /* aileron, elevator, rudder at trim */
  c.delta = delta;
  c.xyzref[0] = 0.02463; /* c.g. of plane.run */
  c.xyzref[2] = 0.2239;
  CHECK(hq_vlm_solve(v, &c, r, NULL) == HQ_OK);
  static const ref t[] = {
    {-1, HQ_VLM_CL, 0.39051, "CL", 0},       {-1, HQ_VLM_CDFF, 0.00269, "CDi", 0},
    {B, HQ_VLM_CY, -0.117533, "CYb", 0},
    {A, HQ_VLM_CL, 6.251418, "CLa", 0},      {A, HQ_VLM_CM, -2.708278, "Cma", 0},
    {B, HQ_VLM_CROLL, -0.094661, "Clb", 0},  {B, HQ_VLM_CYAW, 0.030989, "Cnb", 0},
    {P, HQ_VLM_CROLL, -0.722054, "Clp", 0},  {P, HQ_VLM_CY, -0.124732, "CYp", 0},
    {P, HQ_VLM_CYAW, -0.037870, "Cnp", 0},   {Q, HQ_VLM_CL, 12.045189, "CLq", 0},
    {Q, HQ_VLM_CM, -42.301174, "Cmq", 0},    {R, HQ_VLM_CY, 0.096902, "CYr", 0},
    {R, HQ_VLM_CROLL, 0.109103, "Clr", 0},   {R, HQ_VLM_CYAW, -0.030545, "Cnr", 0},
    {D1, HQ_VLM_CY, -0.004829, "CYd", 0},    {D1, HQ_VLM_CROLL_B, -0.020210, "Cld", 0},
    {D2, HQ_VLM_CL, 0.010587, "CLd", 0},     {D2, HQ_VLM_CM, -0.061135, "Cmd", 0},
    {D2, HQ_VLM_CDFF, 0.000136, "CDffd", 0}, {D3, HQ_VLM_CY, -0.001584, "CYd", 0},
    {D3, HQ_VLM_CYAW_B, 0.000631, "Cnd", 0},
    /* cross terms (body axes): aileron yaw, rudder roll */
    {D1, HQ_VLM_CYAW_B, -0.000060, "Cnd", 0}, {D3, HQ_VLM_CROLL_B, -0.000059, "Cld", 0},
  };
  compare(v, r, t, (int)(sizeof t / sizeof *t), "plane", 0.00835); /* CDvis = plane.run CDo */
  CHECK_REL(r->xnp, 0.457856, 0.01, 1e-6);
  full_convention(g, &c, r, "plane");
  hq_vlm_result_free(r);
  hq_vlm_free(v);
  hq_avl_free(g);
}

static void supra0(void)
{
  hq_avl *g;
  hq_vlm *v = load("tests/vlm/data/supra0.avl", &g);
  hq_vlm_result *r;
  hq_vlm_result_alloc(v, &r, NULL);
  hq_vlm_cond c;
  hq_vlm_cond_init(v, &c, 3.69471 * DEG);
  double delta[5] = {0, 0.00002 * DEG, -0.84700 * DEG, 0, 0}; /* flap aileron elevator rudder twist */
  c.delta = delta;
  c.xyzref[2] = 0.0; /* c.g. of supra0.run: (3.75, 0, 0) */
  CHECK(hq_vlm_solve(v, &c, r, NULL) == HQ_OK);
  static const ref t[] = {
    {-1, HQ_VLM_CL, 0.70000, "CL", 0},       {-1, HQ_VLM_CDFF, 0.00896, "CDi", 0},
    {A, HQ_VLM_CL, 5.871317, "CLa", 0},      {A, HQ_VLM_CM, -0.683029, "Cma", 0},
    {B, HQ_VLM_CY, -0.248985, "CYb", 0},     {B, HQ_VLM_CROLL, -0.136437, "Clb", 0},
    {B, HQ_VLM_CYAW, 0.049744, "Cnb", 0},    {P, HQ_VLM_CROLL, -0.653225, "Clp", 0},
    {P, HQ_VLM_CY, -0.169071, "CYp", 0},     {P, HQ_VLM_CYAW, -0.069600, "Cnp", 0},
    {Q, HQ_VLM_CL, 7.770434, "CLq", 0},      {Q, HQ_VLM_CM, -16.892118, "Cmq", 0},
    {R, HQ_VLM_CY, 0.186067, "CYr", 0},      {R, HQ_VLM_CROLL, 0.174600, "Clr", 0},
    {R, HQ_VLM_CYAW, -0.043018, "Cnr", 0},   {D1, HQ_VLM_CL, 0.052894, "CLd", 0},
    {D1, HQ_VLM_CM, 0.000213, "Cmd", 0},     {D1, HQ_VLM_CDFF, 0.001350, "CDffd", 0},
    {D2, HQ_VLM_CY, 0.002834, "CYd", 0},     {D2, HQ_VLM_CROLL_B, 0.010486, "Cld", 0},
    {D2, HQ_VLM_CYAW_B, 0.000536, "Cnd", 0}, {D3, HQ_VLM_CL, 0.007091, "CLd", 0},
    {D3, HQ_VLM_CM, -0.030418, "Cmd", 0},    {D4, HQ_VLM_CY, -0.002942, "CYd", 0},
    {D4, HQ_VLM_CYAW_B, 0.000924, "Cnd", 0}, {D4, HQ_VLM_CROLL_B, -0.000129, "Cld", 0},
    {D4 + 1, HQ_VLM_CL, 0.023558, "CLg", 0}, {D4 + 1, HQ_VLM_CM, 0.000747, "Cmg", 0},
    {D4 + 1, HQ_VLM_CDFF, 0.000616, "CDffg", 0}, {D3, HQ_VLM_CDFF, 0.000222, "CDffd", 0},
  };
  compare(v, r, t, (int)(sizeof t / sizeof *t), "supra0", 0.01500); /* CDvis = supra0.run CDo */
  body_cnb(r, c.alpha, 0.049744, -0.136437, "supra0");
  CHECK_REL(r->xnp, 4.634132, 0.01, 1e-6);
  full_convention(g, &c, r, "supra0");
  hq_vlm_result_free(r);
  hq_vlm_free(v);
  hq_avl_free(g);
}

int main(int argc, char **argv)
{
  (void)argv;
  verbose = argc > 1;
  wing();
  plane();
  supra0();
  CHECK_DONE();
}
