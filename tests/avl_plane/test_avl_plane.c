/* SPDX-License-Identifier: GPL-3.0-or-later */
/* AVL's "Plane Vanilla" through hqkit's own chain: the model tests/avl_plane/plane.yaml (hqkit
 * VLM tables of tests/vlm/data/plane.avl, mass data of plane.mass) trimmed at the plane.run
 * case (tables of plane_cg.avl: plane.avl with the run's CG as moment reference and centre of
 * rotation, as AVL runs it; README.md), linearized with hqkit's linearizer (all 12 rigid-body states), modes named by hqkit's
 * mode identification, compared with the eigenvalues AVL ships for this case.
 *
 * References (../shared/data/avl-cases/README.md; outputs of the reference program, not
 * independent publications):
 *  - runs/plane.eig, SHIPPED with the AVL distribution (printed with 8 digits);
 *  - runs/s (plane_system_matrix_shipped.csv), SHIPPED: the 12-state A that gives plane.eig,
 *    printed with 4 decimals, compared entry by entry below (printed with -v);
 *  - AVL 3.32 trim: alpha -0.1450 deg, elevator 1.0217 deg (plane_avl332_forces_and_derivatives.csv:
 *    -0.14505, 1.02168).
 * Condition (runs/plane.run): V 64.5396 ft/s, rho 0.5846e-3 slug/ft^3, g 32.18 ft/s^2, CDo
 * 0.00835, level flight (CL 0.390510), CG (0.02463, 0, 0.2239) ft; the density is met by the
 * ISA altitude that has it (found here with hqkit's own ISA, tests/avl_plane/README.md).
 *
 * Result. hqkit's own chain, with what AVL's run case has that a plain level-flight trim of a
 * rigid body with first-order tables does not: the pitch attitude of the run case ("elevation"
 * 0, so the path climbs at -alpha = 0.145 deg; runs/s's kinematic rows are those of theta = 0)
 * given to the trim; the surfaces' apparent mass (the lattice's flat-plate value, diagonal, in
 * plane.yaml; runs/s's w, q and p rows are hqkit's divided by 1 + m_a/m, 1 + I_a/I, with no
 * couplings); and the lattice's second-order terms (hqkit vlm --second-order: the trim elevator
 * moves CX_q from -0.264 to -0.177). It gives the trim to 3e-4 deg and roll -0.03 %, Dutch roll
 * -0.08 %/0.00 %, spiral +0.65 %, short period +0.07 %/+0.01 %, all checked at 2 %. The phugoid
 * misses 2 % (-63 % real part, -7.4 % frequency): printed, not checked (the tolerance is not
 * widened for it). Its cause, found in runs/s entry by entry and checked here by applying it to
 * hqkit's own 8 x 8 block:
 *  (2) AVL's speed derivatives scale the loads of the trim elevator with V, not V^2 (M_u
 *      -0.0166 against hqkit's 0.0020: the difference is (qbar S c / Iyy V) Cm_de de to 4
 *      digits; Z_u likewise). With fixed controls every load scales with V^2 at Mach 0, so
 *      hqkit keeps its value. Applied, every root is within 0.65 % (checked at 2 %); with
 *      runs/s's u row as well (5), the phugoid is within 0.05 %.
 * (2) and (5) are read from runs/s itself, so these stages explain the difference; they do not
 * validate independently. The full flat-plate apparent mass (with its couplings: the stab 2 ft
 * behind the CG couples w and q) is printed too: Dutch roll -2.9 %, short period -1.1 %/-1.3 %. */
#include "check.h"

#include <stdlib.h>

#include "hqkit/atmos.h"
#include "hqkit/vlm/avl.h"
#include "hqkit/linear/linearize.h"
#include "hqkit/linear/modes.h"
#include "hqkit/linear/statespace.h"
#include "hqkit/trim.h"
#include "hqkit/vlm/lattice.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define DEG (M_PI / 180.0)
#define FT 0.3048                 /* m, exact */
#define SLUG 14.59390293720636    /* kg (lbf s^2/ft with g0 = 9.80665 m/s^2) */
#define MODEL "tests/avl_plane/plane.yaml"
#define GEOMETRY "tests/avl_plane/plane_cg.avl"

/* runs/plane.run (AVL distribution) */
static const double run_v_fts = 64.5396, run_rho_slugft3 = 0.584600e-3, run_cl = 0.390510;
static const double run_cg_ft[3] = {0.02463, 0.0, 0.2239};   /* AVL geometry axes: x aft, z up */
static const double run_mass_slug = 0.1773, run_inertia[3] = {1.35, 0.7509, 2.095}; /* slug ft^2 */

/* AVL 3.32 trim (plane_avl332_forces_and_derivatives.csv, Alpha and trim_elevator_deg) */
static const double avl_alpha_deg = -0.14505, avl_elevator_deg = 1.02168;

/* runs/plane.eig, shipped (one root per real mode, the +imag root per pair) */
typedef struct { const char *mode; double re, im; } avl_root;
static const avl_root eig[5] = {
  {"roll subsidence", -12.907391, 0.0},
  {"dutch roll", -0.24627495, 2.0653901},
  {"spiral", 0.92339096e-2, 0.0},
  {"short period", -7.0458219, 6.6507334},
  {"phugoid", -0.40459605e-2, 0.56021121},
};

/* runs/s, shipped: the 8 x 8 dynamic block, AVL's state order u w q the v p r phi (ft, slug, s) */
static const double s_avl[8][8] = {
  {-0.0296, 0.3697, -0.0554, 32.1800, 0, 0, 0, 0},
  {-0.9748, -7.7666, -55.2173, 0, 0, 0, 0, 0},
  {-0.0166, 0.8072, -6.3036, 0, 0, 0, 0, 0},
  {0, 0, 1.0000, 0, 0, 0, 0, 0},
  {0, 0, 0, 0, -0.1500, 1.3607, 63.5801, 32.1800},
  {0, 0, 0, 0, 0.2248, -12.8680, 1.9757, 0},
  {0, 0, 0, 0, -0.0505, -0.4419, -0.3727, 0},
  {0, 0, 0, 0, 0, -1.0000, 0, 0},
};
/* AVL's signs against standard body axes (x forward, z down), found from its kinematic rows
 * (the = q, phi' = -p, u' = +g the, v' = +g phi): q, the, p, r are about its geometry axes. */
static const double s_sign[8] = {1, 1, -1, -1, 1, -1, -1, 1};
static const char *const s_names[8] = {"u", "w", "q", "theta", "v", "p", "r", "phi"};

static int verbose;

static void die(const char *what, const hq_diag *d)
{
  char b[1600];
  hq_diag_format(d, b, sizeof b);
  fprintf(stderr, "%s: %s\n", what, b);
  exit(2);
}

/* ISA altitude (geometric, m) with density rho, by bisection on hqkit's own ISA. */
static double isa_altitude_of_density(double rho)
{
  double lo = 0, hi = 20000;
  hq_diag d;
  for (int i = 0; i < 200 && hi - lo > 1e-7; i++) {
    double mid = 0.5 * (lo + hi);
    hq_atmos_state a;
    if (hq_atmos_isa(mid, 0, &a, &d)) die("isa", &d);
    if (a.rho > rho) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

/* Small dense helpers (row-major n x n). */
static void matmul(int n, const double *a, const double *b, double *c)
{
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      double s = 0;
      for (int k = 0; k < n; k++) s += a[i * n + k] * b[k * n + j];
      c[i * n + j] = s;
    }
}

/* Gauss-Jordan inverse with partial pivoting; 0 on success. */
static int invert(int n, const double *a, double *inv)
{
  double m[12 * 24];
  for (int i = 0; i < n; i++)
    for (int j = 0; j < 2 * n; j++) m[i * 2 * n + j] = j < n ? a[i * n + j] : (j - n == i);
  for (int c = 0; c < n; c++) {
    int p = c;
    for (int r = c + 1; r < n; r++)
      if (fabs(m[r * 2 * n + c]) > fabs(m[p * 2 * n + c])) p = r;
    if (fabs(m[p * 2 * n + c]) < 1e-300) return 1;
    for (int j = 0; j < 2 * n; j++) { double t = m[c * 2 * n + j]; m[c * 2 * n + j] = m[p * 2 * n + j]; m[p * 2 * n + j] = t; }
    double piv = m[c * 2 * n + c];
    for (int j = 0; j < 2 * n; j++) m[c * 2 * n + j] /= piv;
    for (int r = 0; r < n; r++) {
      if (r == c) continue;
      double f = m[r * 2 * n + c];
      for (int j = 0; j < 2 * n; j++) m[r * 2 * n + j] -= f * m[c * 2 * n + j];
    }
  }
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) inv[i * n + j] = m[i * 2 * n + n + j];
  return 0;
}

/* hqkit states of the 8 x 8 block, in AVL's order u w q the v p r phi */
static const char *const hq8[8] = {"VT", "alpha", "q", "theta", "beta", "p", "r", "phi"};

/* T: d(AVL-order standard-axes states, SI) / d(hqkit states in hq8 order) at the trim:
 * u = V cos a cos b, w = V sin a cos b, v = V sin b; the angles and rates map to themselves. */
static void jacobian_T(double V, double a, double b, double *T)
{
  memset(T, 0, 64 * sizeof *T);
  T[0 * 8 + 0] = cos(a) * cos(b); T[0 * 8 + 1] = -V * sin(a) * cos(b); T[0 * 8 + 4] = -V * cos(a) * sin(b);
  T[1 * 8 + 0] = sin(a) * cos(b); T[1 * 8 + 1] = V * cos(a) * cos(b);  T[1 * 8 + 4] = -V * sin(a) * sin(b);
  T[4 * 8 + 0] = sin(b);          T[4 * 8 + 4] = V * cos(b);
  T[2 * 8 + 2] = T[3 * 8 + 3] = T[5 * 8 + 5] = T[6 * 8 + 6] = T[7 * 8 + 7] = 1;
}

/* Root of mode `name` among the identified modes (pairs: +imag), 0 if absent. */
static const hq_mode *find_mode(const hq_mode *m, size_t n, const char *name)
{
  for (size_t i = 0; i < n; i++)
    if (strcmp(m[i].name, name) == 0) return &m[i];
  return NULL;
}

static void print_modes(const char *title, const hq_mode *m, size_t n)
{
  printf("%s\n", title);
  for (size_t i = 0; i < n; i++)
    printf("  %-24s %14.7g %+14.7g i\n", m[i].name, m[i].re, m[i].oscillatory ? m[i].im : 0.0);
}

/* Compare the five modes with plane.eig: real and imaginary parts each within 2 % (issue 5).
 * No absolute floor is needed: plane.eig prints 8 significant digits, so even the smallest
 * real parts (spiral 9.2e-3, phugoid -4.0e-3) are known to 1e-10, far inside 2 %.
 * known[k] = 1: printed, not checked; 2: only the imaginary part checked (see the top comment). */
static void compare_eig(const char *what, const hq_mode *m, size_t n, const int known[5])
{
  printf("%s against plane.eig (shipped):\n", what);
  for (int k = 0; k < 5; k++) {
    const hq_mode *md = find_mode(m, n, eig[k].mode);
    CHECK(md != NULL);   /* every AVL mode is named by hqkit's mode identification */
    if (!md) { fprintf(stderr, "  mode '%s' not identified\n", eig[k].mode); continue; }
    double im = md->oscillatory ? md->im : 0.0;
    double dre = (md->re - eig[k].re) / fabs(eig[k].re);
    double dim = eig[k].im != 0 ? (im - eig[k].im) / fabs(eig[k].im) : 0.0;
    printf("  %-16s hqkit %12.6g %+12.6g i   AVL %12.6g %+12.6g i   re %+7.2f %%  im %+7.2f %%%s\n", eig[k].mode, md->re,
           im, eig[k].re, eig[k].im, 100 * dre, 100 * dim,
           known[k] == 1 ? "  (unchecked)" : known[k] == 2 ? "  (re unchecked)" : "");
    CHECK(md->oscillatory == (eig[k].im != 0));
    if (known[k] == 1) continue;
    if (known[k] == 0) CHECK_REL(md->re, eig[k].re, 0.02, 0.0);   /* plane.eig, 2 % (issue 5) */
    CHECK_REL(im, eig[k].im, 0.02, 0.0);       /* plane.eig, 2 % (issue 5) */
  }
}

int main(int argc, char **argv)
{
  verbose = argc > 1 && strcmp(argv[1], "-v") == 0;
  hq_diag d;
  hq_model *model = hq_model_load(MODEL, &d);
  if (!model) die("load", &d);
  hq_aircraft ac;
  if (hq_aircraft_init(&ac, model, &d)) die("aircraft", &d);

  /* ---- the plane.run condition ---- */
  double rho = run_rho_slugft3 * SLUG / (FT * FT * FT);
  double h = isa_altitude_of_density(rho);
  hq_atmos_state atm;
  if (hq_atmos_isa(h, 0, &atm, &d)) die("isa", &d);
  CHECK_REL(atm.rho, rho, 1e-9, 0);   /* bisection to 1e-7 m: 2e-11 in rho */
  double V = run_v_fts * FT;
  printf("condition: V %.4f m/s, ISA altitude %.3f m (rho %.6g kg/m^3 = %.7g slug/ft^3), Mach %.4f\n", V, h, atm.rho,
         atm.rho / SLUG * FT * FT * FT, V / atm.a);
  /* the model's mass and gravity are plane.mass / plane.run's */
  CHECK_REL(ac.mass.mass, run_mass_slug * SLUG, 1e-12, 0);
  for (int i = 0; i < 3; i++) CHECK_REL(ac.mass.inertia[i][i], run_inertia[i] * SLUG * FT * FT, 1e-12, 0);
  CHECK_REL(model->gravity, 32.18 * FT, 1e-12, 0);

  /* ---- trim: straight flight at plane.run's "elevation" (pitch attitude) 0, elevator for
   * pitch, throttle (the constant thrust) for speed. AVL's run case fixes theta, not the flight
   * path: with alpha -0.145 deg the path climbs at 0.145 deg (AVL's own kinematic rows in
   * runs/s are those of theta = 0). ---- */
  hq_trim_target t;
  hq_trim_target_init(&t);
  t.vt = V;
  t.altitude = h;
  t.theta_given = 1;
  t.theta = 0.0;
  hq_trim_problem *tp = hq_trim_alloc(&ac, &t, &d);
  if (!tp) die("trim alloc", &d);
  hq_trim_result tr;
  hq_status ts = hq_trim_solve(tp, NULL, &tr, &d);
  hq_trim_free(tp);
  CHECK(ts == HQ_OK && tr.verdict == HQ_TRIM_TRIMMED);
  if (ts) die("trim", &d);
  int ie = -1;
  for (int i = 0; i < ac.nu; i++) {
    char nm[64];
    const char *unit;
    hq_aircraft_input_name(&ac, i, nm, sizeof nm, &unit);
    if (strcmp(nm, "elevator") == 0) ie = i;
  }
  CHECK(ie >= 0);
  double alpha = tr.x[HQ_X_ALPHA], elev = ie >= 0 ? tr.u[ie] : NAN;
  double qs = 0.5 * atm.rho * V * V * model->S;
  double cl_trim = ac.mass.mass * model->gravity / qs;
  printf("trim: alpha %.5f deg (AVL 3.32 %.5f), elevator %.5f deg (AVL 3.32 %.5f), CL for weight %.6f (plane.run %.6f),"
         " throttle %.4f, %d iterations\n",
         alpha / DEG, avl_alpha_deg, elev / DEG, avl_elevator_deg, cl_trim, run_cl, tr.u[ac.nu - 1], tr.iterations);
  /* CL the trim must produce = plane.run's CL (same weight, density, speed): its 6 digits */
  CHECK_REL(cl_trim, run_cl, 5e-6, 0);
  /* AVL 3.32 trim. hqkit's lattice gives CL, CLa, Cma, Cmd of plane within 1 % of AVL 3.32
   * (tests/vlm/test_vlm_avl.c); at the same CL that bounds the alpha difference by about 1 % of
   * the zero-lift angle span (CL/CLa = 3.6 deg): 0.036 deg, and the elevator by 1 % of the
   * trim deflection plus the pitching moment of that alpha error (Cma/Cmd 0.77 deg/deg):
   * 0.04 deg. Checked at those bounds; the actual differences are printed above. */
  CHECK_ABS(alpha / DEG, avl_alpha_deg, 0.036);
  CHECK_ABS(elev / DEG, avl_elevator_deg, 0.04);

  /* ---- linearize: every rigid-body state, bare airframe ---- */
  hq_linearize_options lo;
  memset(&lo, 0, sizeof lo);
  lo.partition = HQ_LIN_FULL;
  lo.bypass_actuators = 1;
  lo.steady_engines = 1;
  hq_linearizer *L = hq_linearizer_alloc(&ac, &lo, &d);
  if (!L) die("linearizer", &d);
  if (hq_linearizer_eval(L, &ac, tr.x, tr.u, &d)) die("linearize", &d);
  const hq_linearization *lin = hq_linearizer_result(L);
  const hq_statespace *ss = lin->ss;
  CHECK(ss->n == HQ_X_NRIGID);         /* no engine or actuator states: only the 12 rigid-body ones */
  CHECK(lin->n_unreliable == 0);       /* no column flagged inaccurate or kinked */
  size_t n = ss->n;

  /* ---- modes of hqkit's own model ---- */
  double scale[HQ_X_NRIGID];
  for (size_t i = 0; i < n; i++) scale[i] = strcmp(ss->x[i].name, "VT") == 0 ? 1.0 / V : 1.0;
  hq_modes_options mo = {.scale = scale};
  hq_modes_workspace *mw = hq_modes_alloc(n);
  hq_mode modes[HQ_X_NRIGID];
  size_t nm = 0;
  if (!mw || hq_modes_identify_ss(mw, ss, &mo, modes, &nm, &d)) die("modes", &d);
  if (verbose) print_modes("hqkit modes, 12 states:", modes, nm);
  static const int known_own[5] = {0, 0, 0, 0, 1};  /* phugoid: AVL's speed derivatives, (2) and (5) */
  compare_eig("hqkit (own model, 12 states)", modes, nm, known_own);
  /* the other roots are the heading and position integrators (zero) and the altitude root of
   * the density gradient, which AVL's constant-density model does not have: in the run case's
   * climb of 0.145 deg the altitude feeds back through the density, a root of about 4e-6 1/s
   * (a time constant of days), bounded here at 1e-4 */
  int nint = 0, nzero = 0;
  for (size_t i = 0; i < nm; i++)
    if (modes[i].kind == HQ_MODE_HEADING || modes[i].kind == HQ_MODE_POSITION) {
      nint++;
      nzero += fabs(modes[i].wn) < 1e-9;
      CHECK_ABS(modes[i].wn, 0.0, 1e-4);
    }
  CHECK(nint == 4 && nzero >= 3);

  /* ---- the 8 x 8 dynamic block in AVL's states, entry by entry with runs/s ---- */
  long idx[8];
  for (int i = 0; i < 8; i++) {
    idx[i] = hq_statespace_find(ss, HQ_SS_STATE, hq8[i]);
    CHECK(idx[i] >= 0);
    if (idx[i] < 0) return 1;
  }
  double A8[64], T[64], Ti[64], tmp[64], Astd[64];
  for (int i = 0; i < 8; i++)
    for (int j = 0; j < 8; j++) A8[i * 8 + j] = ss->A[(size_t)idx[i] * n + (size_t)idx[j]];
  jacobian_T(V, alpha, tr.x[HQ_X_BETA], T);
  CHECK(invert(8, T, Ti) == 0);
  matmul(8, T, A8, tmp);
  matmul(8, tmp, Ti, Astd);              /* standard body axes, SI, AVL's state order */
  /* units: velocities to ft/s (rows divide, columns multiply) */
  static const int is_vel[8] = {1, 1, 0, 0, 1, 0, 0, 0};
  double Aavl[64];
  for (int i = 0; i < 8; i++)
    for (int j = 0; j < 8; j++)
      Aavl[i * 8 + j] = s_sign[i] * s_sign[j] * Astd[i * 8 + j] * (is_vel[i] ? 1.0 / FT : 1.0) * (is_vel[j] ? FT : 1.0);
  if (verbose) {
    printf("8 x 8 block, AVL's states and signs (ft, s): hqkit / runs/s\n");
    for (int i = 0; i < 8; i++) {
      printf("  %-5s", s_names[i]);
      for (int j = 0; j < 8; j++) printf(" %9.4f/%-9.4f", Aavl[i * 8 + j], s_avl[i][j]);
      printf("\n");
    }
  }
  /* Structure that holds only the trim state: the kinematic rows (the, phi) and the gravity
   * terms (at theta = 0: -g in u', 0 in w', g in v'), checked to the 4 printed decimals of
   * runs/s. The v' row is divided by 1 + m_a,v/m (the fin's apparent mass, 4.5e-4 of the mass
   * here), which AVL's 32.1800 shows it does not have: compared with that factor taken out. */
  double fin_am = 1.0 + rho * ac.apparent_mass[1][1] / ac.mass.mass;
  CHECK_ABS(Aavl[3 * 8 + 2], s_avl[3][2], 5e-5);
  CHECK_ABS(Aavl[7 * 8 + 5], s_avl[7][5], 5e-5);
  CHECK_ABS(Aavl[0 * 8 + 3], s_avl[0][3], 5e-4);
  CHECK_ABS(Aavl[1 * 8 + 3], s_avl[1][3], 5e-5);
  CHECK_ABS(Aavl[4 * 8 + 7] * fin_am, s_avl[4][7], 5e-4);
  CHECK(fin_am > 1.0004 && fin_am < 1.0005);
  /* the side-force row: v' from beta, p and r, within the 4 decimals plus 0.5 % for the lattice
   * (1 %) */
  CHECK_ABS(Aavl[4 * 8 + 4], s_avl[4][4], 5e-5 + 0.005 * fabs(s_avl[4][4]));
  CHECK_ABS(Aavl[4 * 8 + 5], s_avl[4][5], 5e-5 + 0.01 * fabs(s_avl[4][5]));
  CHECK_ABS(Aavl[4 * 8 + 6], s_avl[4][6], 5e-5 + 0.01 * fabs(s_avl[4][6]));

  /* ---- what is left, (2), (3) and (5) of the top comment, applied one at a time to hqkit's
   * own 8 x 8 block in standard axes; and, printed, the full flat-plate apparent mass in place
   * of its diagonal. Lattice data: hqkit's VLM at the trim, about the CG. ---- */
  hq_avl *g;
  if (hq_avl_read(GEOMETRY, &g, &d)) die("avl", &d);
  hq_vlm *vl;
  if (hq_vlm_alloc(g, NULL, &vl, &d)) die("vlm", &d);
  hq_vlm_result *vr;
  if (hq_vlm_result_alloc(vl, &vr, &d)) die("vlm result", &d);
  hq_vlm_cond vc;
  hq_vlm_cond_init(vl, &vc, alpha);     /* about the CG: plane_cg.avl's reference */
  double delta[3] = {0, elev, 0};
  vc.delta = delta;
  int jel = hq_avl_control_index(g, "elevator");
  CHECK(jel >= 0);
  if (hq_vlm_solve(vl, &vc, vr, &d)) die("vlm solve", &d);
  const double *dce = &vr->dc[(HQ_VLM_D_NBASE + jel) * HQ_VLM_NCOEF];
  double fx = qs * dce[HQ_VLM_CX] * elev, fz = qs * dce[HQ_VLM_CZ] * elev, my = qs * model->c * dce[HQ_VLM_CM] * elev;
  /* derivatives at the trim elevator minus those at zero deflection (what the tables hold) */
  double ddc[HQ_VLM_D_NBASE * HQ_VLM_NCOEF];
  memcpy(ddc, vr->dc, sizeof ddc);
  vc.delta = NULL;
  if (hq_vlm_solve(vl, &vc, vr, &d)) die("vlm solve", &d);
  /* the model's second-order tables (hqkit vlm --second-order) hold that change: its CX_q and
   * Cm_q at the trim, by central differences in q on the model, against the lattice's at the trim
   * elevator (0.2 %: the tables' 0.1 deg alpha grid and the +-1 deg differences behind them) */
  {
    double xq[HQ_AC_MAX_STATES], xd[HQ_AC_MAX_STATES], cq[2][6];
    double dqhat = 1e-4, dq = dqhat * 2 * V / model->c;
    for (int sgn = 0; sgn < 2; sgn++) {
      hq_outputs yq;
      memcpy(xq, tr.x, sizeof xq);
      xq[HQ_X_Q] += sgn ? dq : -dq;
      if (hq_dynamics_eval(&ac, xq, tr.u, xd, &yq) != HQ_OK) die("eval", &d);
      memcpy(cq[sgn], yq.aero.coeff, sizeof cq[sgn]);
    }
    double cxq = (cq[1][0] - cq[0][0]) / (2 * dqhat), cmq = (cq[1][4] - cq[0][4]) / (2 * dqhat);
    printf("model at the trim: CX_q %.5f (lattice at the trim elevator %.5f), Cm_q %.4f (%.4f)\n", cxq,
           ddc[HQ_VLM_D_Q * HQ_VLM_NCOEF + HQ_VLM_CX], cmq, ddc[HQ_VLM_D_Q * HQ_VLM_NCOEF + HQ_VLM_CM]);
    CHECK_REL(cxq, ddc[HQ_VLM_D_Q * HQ_VLM_NCOEF + HQ_VLM_CX], 2e-3, 0);
    CHECK_REL(cmq, ddc[HQ_VLM_D_Q * HQ_VLM_NCOEF + HQ_VLM_CM], 2e-3, 0);
  }
  for (int i = 0; i < HQ_VLM_D_NBASE * HQ_VLM_NCOEF; i++) ddc[i] -= vr->dc[i];
  printf("lattice derivatives at the trim elevator minus at zero deflection: CX_q %+.4f (of %.4f), CX_a %+.4f,"
         " Cm_q %+.4f, Cn_p %+.5f, Cn_b %+.5f\n", ddc[HQ_VLM_D_Q * HQ_VLM_NCOEF + HQ_VLM_CX],
         vr->dc[HQ_VLM_D_Q * HQ_VLM_NCOEF + HQ_VLM_CX], ddc[HQ_VLM_D_ALPHA * HQ_VLM_NCOEF + HQ_VLM_CX],
         ddc[HQ_VLM_D_Q * HQ_VLM_NCOEF + HQ_VLM_CM], ddc[HQ_VLM_D_P * HQ_VLM_NCOEF + HQ_VLM_CYAW_B],
         ddc[HQ_VLM_D_BETA * HQ_VLM_NCOEF + HQ_VLM_CYAW_B]);
  /* the lattice's full flat-plate apparent mass about the CG, geometry axes -> body axes (SI) */
  double Mg[6][6], Mfull[36];
  if (hq_vlm_apparent_mass(vl, run_cg_ft, Mg, &d)) die("apparent mass", &d);
  static const double flip[6] = {-1, 1, -1, -1, 1, -1};
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++)
      Mfull[i * 6 + j] = rho * flip[i] * flip[j] * Mg[i][j] * pow(FT, 3 + (i >= 3) + (j >= 3));
  hq_vlm_result_free(vr);
  hq_vlm_free(vl);
  hq_avl_free(g);

  /* generalized mass of the model (rigid body + its diagonal apparent mass) and with the full one */
  double Mmod[36] = {0}, Mwith[36], Mwi[36], K[36];
  for (int i = 0; i < 3; i++) Mmod[i * 6 + i] = ac.mass.mass;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) Mmod[(3 + i) * 6 + 3 + j] = ac.mass.inertia[i][j];
  for (int i = 0; i < 36; i++) Mmod[i] += rho * ac.apparent_mass[i / 6][i % 6];
  for (int i = 0; i < 6; i++) {   /* the model's diagonal is the lattice's (tables.yaml) */
    CHECK_REL(rho * ac.apparent_mass[i][i], Mfull[i * 6 + i], 1e-6, 1e-12);
    for (int j = 0; j < 6; j++)
      if (i != j) CHECK_ABS(ac.apparent_mass[i][j], 0, 0);
  }
  for (int i = 0; i < 36; i++) Mwith[i] = Mmod[i] + (i / 6 != i % 6 ? Mfull[i] : 0);
  CHECK(invert(6, Mwith, Mwi) == 0);
  matmul(6, Mwi, Mmod, K);
  printf("flat-plate apparent mass of the lattice: normal to the wing and stab %.5f slug (%.2f %% of m), roll %.4f"
         " slug ft^2 (%.2f %% of Ixx), pitch %.4f (%.2f %% of Iyy), yaw %.5f (%.2f %% of Izz)\n",
         Mfull[2 * 6 + 2] / SLUG, 100 * Mfull[2 * 6 + 2] / ac.mass.mass, Mfull[3 * 6 + 3] / (SLUG * FT * FT),
         100 * Mfull[3 * 6 + 3] / ac.mass.inertia[0][0], Mfull[4 * 6 + 4] / (SLUG * FT * FT),
         100 * Mfull[4 * 6 + 4] / ac.mass.inertia[1][1], Mfull[5 * 6 + 5] / (SLUG * FT * FT),
         100 * Mfull[5 * 6 + 5] / ac.mass.inertia[2][2]);

  double A2[64], A5[64], Afull[64];
  /* (2) the trim elevator's loads F_de: AVL's u-derivative F_de/u0, hqkit's 2 F_de/u0 (divided by
   * the generalized masses of the u, w and q rows, which the apparent mass does not couple) */
  memcpy(A2, Astd, sizeof A2);
  double u0 = V * cos(alpha);
  A2[0 * 8 + 0] -= fx / u0 / Mmod[0 * 6 + 0];
  A2[1 * 8 + 0] -= fz / u0 / Mmod[2 * 6 + 2];
  A2[2 * 8 + 0] -= my / u0 / Mmod[4 * 6 + 4];
  /* (5) the u row (drag derivatives X_u, X_w, X_q) taken from runs/s */
  memcpy(A5, A2, sizeof A5);
  for (int j = 0; j < 3; j++) A5[0 * 8 + j] = s_sign[0] * s_sign[j] * s_avl[0][j] * FT / (is_vel[j] ? FT : 1.0);
  /* the full apparent mass instead of the diagonal: rows of u v w p q r (AVL-order positions)
   * premultiplied by (M_rigid + M_a,full)^-1 (M_rigid + M_a,diag) */
  static const int pos6[6] = {0, 4, 1, 5, 2, 6};
  memcpy(Afull, Astd, sizeof Afull);
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 8; j++) {
      double sum = 0;
      for (int k = 0; k < 6; k++) sum += K[i * 6 + k] * Astd[pos6[k] * 8 + j];
      Afull[pos6[i] * 8 + j] = sum;
    }
  if (verbose) {
    printf("8 x 8 block with (2), AVL's states and signs (ft, s): hqkit / runs/s\n");
    for (int i = 0; i < 8; i++) {
      printf("  %-5s", s_names[i]);
      for (int j = 0; j < 8; j++)
        printf(" %9.4f/%-9.4f", s_sign[i] * s_sign[j] * A2[i * 8 + j] * (is_vel[i] ? 1.0 / FT : 1.0) * (is_vel[j] ? FT : 1.0),
               s_avl[i][j]);
      printf("\n");
    }
  }
  hq_modes_workspace *mw8 = hq_modes_alloc(8);
  hq_mode m8[8];
  size_t nm8 = 0;
  double scale8[8] = {1.0 / V, 1.0 / V, 1, 1, 1.0 / V, 1, 1, 1};
  hq_modes_options mo8 = {.scale = scale8};
  const double *stage[4] = {Astd, A2, A5, Afull};
  static const char *const stage_name[4] = {
    "8 x 8 block of hqkit's own model (constant density)", "with (2) AVL's speed derivatives",
    "with (2), (5) u row of runs/s", "8 x 8 block with the full flat-plate apparent mass (couplings included)"};
  /* the phugoid needs (2): frequency -7.6 % -> 0.0 %, real part -63 % -> +0.6 % */
  static const int known_ph[5] = {0, 0, 0, 0, 1};
  static const int known_none[5] = {0, 0, 0, 0, 0};
  static const int print_only[5] = {1, 1, 1, 1, 1};
  for (int k = 0; k < 4; k++) {
    if (!mw8 || hq_modes_identify(mw8, 8, stage[k], s_names, &mo8, m8, &nm8, &d)) die("modes 8", &d);
    compare_eig(stage_name[k], m8, nm8, k == 0 ? known_ph : k < 3 ? known_none : print_only);
  }

  hq_modes_free(mw8);
  hq_modes_free(mw);
  hq_linearizer_free(L);
  hq_model_free(model);
  CHECK_DONE();
}
