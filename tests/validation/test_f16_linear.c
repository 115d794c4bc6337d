/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The F-16 (models/f16/f16.yaml, dataset textbook) linearized at the published nominal trim
 * against the published linear models of Stevens, Lewis & Johnson (copies with their sources in
 * tests/validation/data/: linear_longitudinal_nominal.csv, linear_lateral_nominal.csv,
 * eigenvalues.csv; trim from trim_table_3_6_3.csv; caveats in
 * ../shared/data/f16-stevens-lewis/README.md).
 *
 * Operating point: VT 502 ft/s, h 0, xcg 0.35, level, alpha = theta = 0.03691 rad, throttle
 * 0.1385, elevator -0.7588 deg (Table 3.6-3), power state settled at the throttle; then three
 * Newton steps on (VT', alpha', q') over (alpha = theta, throttle, elevator) remove the residual
 * of the printed 4-digit trim (the linear model moves by far less than the tolerance either way;
 * both are reported). The published models are the bare airframe with the surfaces as direct
 * inputs, per degree, so the actuators are bypassed (deflection = command) and the power state
 * is truncated (held), as in the book. Tolerance (issue 3): every entry within 1 %, or 1e-4
 * absolute for entries printed as zero or with one significant digit; eigenvalues within 1 %. */
#include "check.h"
#include "hqkit/dynamics.h"
#include "hqkit/linear/linearize.h"

#define DEG (M_PI / 180.0)
#define FT 0.3048

/* Published longitudinal model, x = [VT ft/s, alpha rad, theta rad, q rad/s], u = elevator deg
 * (linear_longitudinal_nominal.csv). */
static const double A_LON[4][4] = {{-1.9311e-02, 8.8157e+00, -3.2170e+01, -5.7499e-01},
                                   {-2.5389e-04, -1.0189e+00, 0.0, 9.0506e-01},
                                   {0.0, 0.0, 0.0, 1.0},
                                   {2.9465e-12, 8.2225e-01, 0.0, -1.0774e+00}};
static const double B_LON[4] = {1.7370e-01, -2.1499e-03, 0.0, -1.7555e-01};
/* Published lateral model, x = [beta, phi, p, r] (rad, rad/s), u = [aileron, rudder] deg
 * (linear_lateral_nominal.csv). A(phi, r) is printed 0.0037: see check_lateral. */
static const double A_LAT[4][4] = {{-0.3220, 0.0640, 0.0364, -0.9917},
                                   {0.0, 0.0, 1.0, 0.0037},
                                   {-30.6492, 0.0, -3.6784, 0.6646},
                                   {8.5396, 0.0, -0.0254, -0.4764}};
static const double B_LAT[4][2] = {{0.0003, 0.0008}, {0.0, 0.0}, {-0.7333, 0.1315}, {-0.0319, -0.0620}};
/* Eigenvalues (eigenvalues.csv, of the published matrices), re, im (im >= 0 of a pair). */
static const double EIG_LON[][2] = {{-1.91177, 0}, {0.09755, 0}, {-0.15070, 0.11533}};
static const double EIG_LAT_ROLL[2] = {-3.61521, 0}, EIG_LAT_DR[2] = {-0.42264, 3.06337};
static const double EIG_SPIRAL_PRINTED = -0.01630;   /* with A(phi, r) = 0.0037 as printed */
static const double EIG_SPIRAL_KINEMATIC = -0.01432; /* with A(phi, r) = tan(theta) (data README caveat 2) */

/* an entry printed as zero or with a single significant digit is "near zero": 1e-4 absolute */
static int near_zero(double published) { return fabs(published) < 1e-3 && fabs(published) != 2.5389e-04; }

static double max_rel[4]; /* A_lon, B_lon, A_lat, B_lat: max relative error over the 1 % entries */

static void compare(int which, const char *what, double got, double want)
{
  if (near_zero(want)) {
    CHECK_ABS(got, want, 1e-4);
  } else {
    CHECK_REL(got, want, 0.01, 0);
    double e = fabs(got - want) / fabs(want);
    if (e > max_rel[which]) max_rel[which] = e;
  }
  if (fabs(got - want) > fmax(0.01 * fabs(want), near_zero(want) ? 1e-4 : 0))
    fprintf(stderr, "  %s: %.6g, published %.6g\n", what, got, want);
}

static void set_point(const hq_aircraft *ac, double alpha, double thtl, double de, double *x, double *u)
{
  const hq_model *m = ac->model;
  for (int i = 0; i < ac->nx; i++) x[i] = 0;
  for (int i = 0; i < ac->nu; i++) u[i] = 0;
  x[HQ_X_VT] = 502 * FT;
  x[HQ_X_ALPHA] = x[HQ_X_THETA] = alpha;
  x[ac->engine_state[0]] = hq_engine_steady_state(ac->model, 0, thtl);
  x[ac->effector_state[hq_model_effector(m, "elevator")]] = de;
  u[hq_model_input(m, "throttle")] = thtl;
  u[hq_model_input(m, "elevator")] = de;
}

typedef struct {
  const hq_aircraft *ac;
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS];
} trim_ctx;

/* level trim residual: z = [alpha (= theta), throttle, elevator] -> [VT', alpha', q'] */
static hq_status trim_residual(void *ctx, const double *z, double *f, unsigned *flags)
{
  trim_ctx *t = ctx;
  double xdot[HQ_AC_MAX_STATES];
  (void)flags;
  set_point(t->ac, z[0], z[1], z[2], t->x, t->u);
  hq_status s = hq_dynamics_eval(t->ac, t->x, t->u, xdot, NULL);
  f[0] = xdot[HQ_X_VT];
  f[1] = xdot[HQ_X_ALPHA];
  f[2] = xdot[HQ_X_Q];
  return s;
}

static double norm3(const double *v) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/* solve the 3x3 system J dz = -f by Cramer's rule */
static int solve3(const double *J, const double *f, double *dz)
{
  double det = J[0] * (J[4] * J[8] - J[5] * J[7]) - J[1] * (J[3] * J[8] - J[5] * J[6]) + J[2] * (J[3] * J[7] - J[4] * J[6]);
  if (!(fabs(det) > 0)) return -1;
  for (int c = 0; c < 3; c++) {
    double M[9];
    for (int i = 0; i < 9; i++) M[i] = J[i];
    for (int r = 0; r < 3; r++) M[r * 3 + c] = -f[r];
    dz[c] = (M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) +
             M[2] * (M[3] * M[7] - M[4] * M[6])) / det;
  }
  return 0;
}

static void refine_trim(const hq_aircraft *ac, double *z)
{
  hq_diag d;
  trim_ctx t = {ac, {0}, {0}};
  hq_jacobian_workspace *w = hq_jacobian_alloc(3, 3);
  CHECK(w != NULL);
  if (!w) return;
  double f[3], J[9], steps[3] = {1e-4, 1e-4, 1e-4};
  trim_residual(&t, z, f, NULL);
  printf("residual at the published trim: VT' %.3g m/s^2, alpha' %.3g rad/s, q' %.3g rad/s^2\n", f[0], f[1], f[2]);
  for (int it = 0; it < 3; it++) {
    CHECK(hq_jacobian_eval(w, trim_residual, &t, 3, z, NULL, 3, steps, NULL, 3, J, NULL, NULL, f, &d) == HQ_OK);
    double dz[3] = {0, 0, 0};
    CHECK(solve3(J, f, dz) == 0);
    for (int i = 0; i < 3; i++) z[i] += dz[i];
  }
  trim_residual(&t, z, f, NULL);
  printf("refined trim: alpha %.6f rad, throttle %.6f, elevator %.5f deg; residual %.3g\n", z[0], z[1], z[2] / DEG,
         norm3(f));
  CHECK(norm3(f) < 1e-9);
  /* the refined point stays at the published trim (Table 3.6-3) within its printed precision and
   * the data README's stated agreement: alpha 0.01 deg, throttle 1e-3, elevator 0.01 deg */
  CHECK_ABS(z[0], 0.03691, 0.01 * DEG);
  CHECK_ABS(z[1], 0.1385, 1e-3);
  CHECK_ABS(z[2], -0.7588 * DEG, 0.01 * DEG);
  hq_jacobian_free(w);
}

/* |lambda - want| <= 1 % |want| for the nearest computed root */
static void check_eig(const char *what, const double *re, const double *im, size_t n, double wr, double wi)
{
  size_t best = 0;
  for (size_t k = 1; k < n; k++)
    if (hypot(re[k] - wr, im[k] - wi) < hypot(re[best] - wr, im[best] - wi)) best = k;
  double err = hypot(re[best] - wr, im[best] - wi), tol = 0.01 * hypot(wr, wi);
  printf("  %-26s %10.5f %+9.5fj  published %10.5f %+9.5fj  rel err %.2e\n", what, re[best], im[best], wr, wi,
         err / hypot(wr, wi));
  CHECK(err <= tol);
}

static void check_longitudinal(const hq_aircraft *ac, const double *x, const double *u, int report_only)
{
  hq_diag d;
  static const char *const st[] = {"VT", "alpha", "theta", "q"}, *const in[] = {"elevator"};
  hq_linearize_options o = {0};
  o.states = st;
  o.n_states = 4;
  o.inputs = in;
  o.n_inputs = 1;
  o.bypass_actuators = 1;
  o.per_degree = 1;
  hq_linearizer *L = hq_linearizer_alloc(ac, &o, &d);
  CHECK(L != NULL);
  if (!L) return;
  CHECK(hq_linearizer_eval(L, ac, x, u, &d) == HQ_OK);
  const hq_linearization *r = hq_linearizer_result(L);
  const hq_statespace *ss = r->ss;
  CHECK(r->n_unreliable == 0);
  CHECK_STR(ss->u[0].unit, "deg");
  /* SI -> the book's ft/s: the VT row is ft/s^2 per unit, the VT column per ft/s */
  const double row[4] = {1.0 / FT, 1, 1, 1}, col[4] = {FT, 1, 1, 1};
  double maxA = 0, maxB = 0;
  for (int i = 0; i < 4; i++) {
    for (int j = 0; j < 4; j++) {
      double got = ss->A[i * 4 + j] * row[i] * col[j];
      char what[64];
      snprintf(what, sizeof what, "A_lon(%s,%s)", st[i], st[j]);
      if (report_only) {
        if (!near_zero(A_LON[i][j])) maxA = fmax(maxA, fabs(got - A_LON[i][j]) / fabs(A_LON[i][j]));
      } else {
        compare(0, what, got, A_LON[i][j]);
      }
    }
    double got = ss->B[i] * row[i];
    if (report_only) {
      if (!near_zero(B_LON[i])) maxB = fmax(maxB, fabs(got - B_LON[i]) / fabs(B_LON[i]));
    } else {
      char what[64];
      snprintf(what, sizeof what, "B_lon(%s,elevator)", st[i]);
      compare(1, what, got, B_LON[i]);
    }
  }
  /* the Richardson estimates: far below the 1 % of the comparison */
  double worst = 0;
  for (int k = 0; k < 4; k++) worst = fmax(worst, r->x_col[k].rel_err);
  worst = fmax(worst, r->u_col[0].rel_err);
  if (report_only) {
    printf("published (unrefined) point: max rel error A_lon %.2e, B_lon %.2e\n", maxA, maxB);
  } else {
    printf("longitudinal: Richardson max rel error estimate per column %.1e\n", worst);
    CHECK(worst < 1e-6);
    hq_eigen_workspace *ew = hq_eigen_alloc(4);
    double re[4], im[4];
    CHECK(ew && hq_eigen_solve(ew, 4, ss->A, re, im, NULL, NULL, &d) == HQ_OK);
    /* eigenvalues.csv, 1 %: the split short period (two real roots) and the phugoid */
    check_eig("short period (split) 1", re, im, 4, EIG_LON[0][0], EIG_LON[0][1]);
    check_eig("short period (split) 2", re, im, 4, EIG_LON[1][0], EIG_LON[1][1]);
    check_eig("phugoid", re, im, 4, EIG_LON[2][0], EIG_LON[2][1]);
    check_eig("phugoid (conjugate)", re, im, 4, EIG_LON[2][0], -EIG_LON[2][1]);
    hq_eigen_free(ew);
  }
  hq_linearizer_free(L);
}

static void check_lateral(const hq_aircraft *ac, const double *x, const double *u, int report_only)
{
  hq_diag d;
  static const char *const st[] = {"beta", "phi", "p", "r"}, *const in[] = {"aileron", "rudder"};
  hq_linearize_options o = {0};
  o.states = st;
  o.n_states = 4;
  o.inputs = in;
  o.n_inputs = 2;
  o.bypass_actuators = 1;
  o.per_degree = 1;
  hq_linearizer *L = hq_linearizer_alloc(ac, &o, &d);
  CHECK(L != NULL);
  if (!L) return;
  CHECK(hq_linearizer_eval(L, ac, x, u, &d) == HQ_OK);
  const hq_linearization *r = hq_linearizer_result(L);
  const hq_statespace *ss = r->ss;
  CHECK(r->n_unreliable == 0);
  double theta = x[HQ_X_THETA], maxA = 0, maxB = 0;
  for (int i = 0; i < 4; i++) {
    for (int j = 0; j < 4; j++) {
      double got = ss->A[i * 4 + j], want = A_LAT[i][j];
      char what[64];
      snprintf(what, sizeof what, "A_lat(%s,%s)", st[i], st[j]);
      if (i == 1 && j == 3) {
        /* phi' = p + tan(theta) (q sin phi + r cos phi): A(phi, r) = tan(theta0) = 0.0369.
         * Printed 0.0037 in every transcription: a print typo (data README caveat 2). */
        if (!report_only) {
          CHECK_REL(got, tan(theta), 1e-6, 0);
          CHECK_REL(got, 0.0369, 0.01, 0);
          CHECK(fabs(got - 0.0037) > 0.03);
        }
        continue;
      }
      if (report_only) {
        if (!near_zero(want)) maxA = fmax(maxA, fabs(got - want) / fabs(want));
      } else {
        compare(2, what, got, want);
      }
    }
    for (int j = 0; j < 2; j++) {
      double got = ss->B[i * 2 + j], want = B_LAT[i][j];
      if (report_only) {
        if (!near_zero(want)) maxB = fmax(maxB, fabs(got - want) / fabs(want));
      } else {
        char what[64];
        snprintf(what, sizeof what, "B_lat(%s,%s)", st[i], in[j]);
        compare(3, what, got, want);
      }
    }
  }
  double worst = 0;
  for (int k = 0; k < 4; k++) worst = fmax(worst, r->x_col[k].rel_err);
  for (int k = 0; k < 2; k++) worst = fmax(worst, r->u_col[k].rel_err);
  if (report_only) {
    printf("published (unrefined) point: max rel error A_lat %.2e, B_lat %.2e\n", maxA, maxB);
  } else {
    printf("lateral: Richardson max rel error estimate per column %.1e\n", worst);
    CHECK(worst < 1e-6);
    hq_eigen_workspace *ew = hq_eigen_alloc(4);
    double re[4], im[4], A[16];
    CHECK(ew && hq_eigen_solve(ew, 4, ss->A, re, im, NULL, NULL, &d) == HQ_OK);
    /* eigenvalues.csv, 1 %; the spiral with the kinematic A(phi, r) per the data README */
    check_eig("roll subsidence", re, im, 4, EIG_LAT_ROLL[0], EIG_LAT_ROLL[1]);
    check_eig("dutch roll", re, im, 4, EIG_LAT_DR[0], EIG_LAT_DR[1]);
    check_eig("dutch roll (conjugate)", re, im, 4, EIG_LAT_DR[0], -EIG_LAT_DR[1]);
    check_eig("spiral (kinematic A(phi,r))", re, im, 4, EIG_SPIRAL_KINEMATIC, 0);
    /* and with the printed 0.0037 our matrix gives the book's spiral: the typo explains it all */
    memcpy(A, ss->A, sizeof A);
    A[1 * 4 + 3] = 0.0037;
    CHECK(hq_eigen_solve(ew, 4, A, re, im, NULL, NULL, &d) == HQ_OK);
    check_eig("spiral (printed A(phi,r))", re, im, 4, EIG_SPIRAL_PRINTED, 0);
    hq_eigen_free(ew);
  }
  hq_linearizer_free(L);
}

int main(void)
{
  hq_diag d;
  hq_model *m = hq_model_load("models/f16/f16.yaml", &d);
  CHECK(m != NULL);
  if (!m) CHECK_DONE();
  hq_aircraft ac;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  CHECK(hq_aircraft_set_dataset(&ac, "textbook", &d) == HQ_OK);
  CHECK(hq_aircraft_set_cg_mac(&ac, 0.35, &d) == HQ_OK);
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS];

  /* the published point as printed: reported, not tested */
  set_point(&ac, 0.03691, 0.1385, -0.7588 * DEG, x, u);
  check_longitudinal(&ac, x, u, 1);
  check_lateral(&ac, x, u, 1);

  double z[3] = {0.03691, 0.1385, -0.7588 * DEG};
  refine_trim(&ac, z);
  set_point(&ac, z[0], z[1], z[2], x, u);
  check_longitudinal(&ac, x, u, 0);
  check_lateral(&ac, x, u, 0);
  printf("refined point: max rel error (1 %% entries) A_lon %.2e, B_lon %.2e, A_lat %.2e, B_lat %.2e\n", max_rel[0],
         max_rel[1], max_rel[2], max_rel[3]);
  hq_model_free(m);
  CHECK_DONE();
}
