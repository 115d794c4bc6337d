/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Numerical Jacobians on functions with known derivatives (linear, quadratic, smooth with a
 * known truncation error, kinks), and aircraft linear models: layout, names, units,
 * partitions, bypassed actuators, effector inputs, outputs, bad input. */
#include <float.h>
#include <stdlib.h>

#include "check.h"
#include "hqkit/dynamics.h"
#include "hqkit/linear/linearize.h"

#define DEG (M_PI / 180.0)
#define FT 0.3048

/* ---- analytic functions ---- */

static hq_status f_linear(void *ctx, const double *z, double *f, unsigned *flags)
{
  (void)ctx;
  (void)flags;
  f[0] = 2.0 * z[0] - 3.0 * z[1] + 0.5 * z[2] + 7.0;
  f[1] = -1.25 * z[0] + 4.0 * z[2] - 1.0;
  return HQ_OK;
}

static hq_status f_quadratic(void *ctx, const double *z, double *f, unsigned *flags)
{
  (void)ctx;
  (void)flags;
  f[0] = z[0] * z[0] + z[0] * z[1];
  f[1] = 3.0 * z[1] * z[1] - z[2];
  return HQ_OK;
}

static hq_status f_exp(void *ctx, const double *z, double *f, unsigned *flags)
{
  (void)ctx;
  (void)flags;
  f[0] = exp(z[0]);
  return HQ_OK;
}

/* slope 1 left of the kink at *ctx, slope 3 right of it; second value 2 z (smooth) */
static hq_status f_kink(void *ctx, const double *z, double *f, unsigned *flags)
{
  double a = *(const double *)ctx;
  (void)flags;
  f[0] = z[0] < a ? z[0] : 3.0 * z[0] - 2.0 * a;
  f[1] = 2.0 * z[0];
  return HQ_OK;
}

static hq_status f_abs(void *ctx, const double *z, double *f, unsigned *flags)
{
  (void)ctx;
  (void)flags;
  f[0] = fabs(z[0]);
  return HQ_OK;
}

static hq_status f_fails(void *ctx, const double *z, double *f, unsigned *flags)
{
  (void)ctx;
  (void)flags;
  f[0] = z[0];
  return z[0] > 1.0 ? HQ_ENUMERIC : HQ_OK;
}

static hq_status f_nan(void *ctx, const double *z, double *f, unsigned *flags)
{
  (void)ctx;
  (void)flags;
  f[0] = z[0] > 1.0 ? NAN : z[0];
  return HQ_OK;
}

static hq_status f_flagging(void *ctx, const double *z, double *f, unsigned *flags)
{
  (void)ctx;
  f[0] = z[0];
  if (z[0] > 0) *flags |= HQ_JAC_OUT_OF_RANGE;
  return HQ_OK;
}

static void test_analytic(void)
{
  hq_diag d;
  double J[6], E[6], f0[2];
  hq_jac_column info[3];

  /* linear: exact to round-off, no flags */
  hq_jacobian_workspace *w = hq_jacobian_alloc(3, 2);
  CHECK(w != NULL);
  double z0[3] = {0.3, -1.2, 2.5}, h[3] = {1e-4, 1e-4, 1e-4};
  CHECK(hq_jacobian_eval(w, f_linear, NULL, 3, z0, NULL, 3, h, NULL, 2, J, E, info, f0, &d) == HQ_OK);
  const double Jl[6] = {2.0, -3.0, 0.5, -1.25, 0.0, 4.0};
  for (int i = 0; i < 6; i++) {
    CHECK_ABS(J[i], Jl[i], 1e-10);
    CHECK(E[i] < 1e-10);
  }
  CHECK_ABS(f0[0], 2.0 * 0.3 + 3.6 + 1.25 + 7.0, 1e-14);
  for (int k = 0; k < 3; k++) {
    CHECK(info[k].flags == 0);
    CHECK_REL(info[k].step, 1e-4, 1e-10, 0);
  }

  /* quadratic: central differences are exact (f''' = 0); Jacobian [2 z0 + z1, z0, 0; 0, 6 z1, -1] */
  double hq2[3] = {1e-3, 1e-3, 1e-3};
  CHECK(hq_jacobian_eval(w, f_quadratic, NULL, 3, z0, NULL, 3, hq2, NULL, 2, J, E, info, NULL, &d) == HQ_OK);
  const double Jq[6] = {2 * 0.3 - 1.2, 0.3, 0.0, 0.0, 6 * -1.2, -1.0};
  for (int i = 0; i < 6; i++) CHECK_ABS(J[i], Jq[i], 1e-10);
  for (int k = 0; k < 3; k++) CHECK(info[k].flags == 0 && info[k].rel_err < 1e-8);

  /* a subset of columns, in the order asked */
  size_t cols[2] = {2, 0};
  double J2[4];
  CHECK(hq_jacobian_eval(w, f_linear, NULL, 3, z0, cols, 2, h, NULL, 2, J2, NULL, NULL, NULL, &d) == HQ_OK);
  CHECK_ABS(J2[0], 0.5, 1e-10);
  CHECK_ABS(J2[1], 2.0, 1e-10);
  CHECK_ABS(J2[2], 4.0, 1e-10);
  CHECK_ABS(J2[3], -1.25, 1e-10);
  hq_jacobian_free(w);

  /* Richardson on exp at 0.5: D(h) - D(h/2) = f''' h^2 / 8 (+ O(h^4)), the extrapolated value
   * is exact to f^(5) h^4 / 480; the estimate falls by 4 when h halves. */
  w = hq_jacobian_alloc(1, 1);
  double x = 0.5, e = exp(0.5), Jx, Ex, Jy, Ey;
  double hh = 0.02, hh2 = 0.01;
  CHECK(hq_jacobian_eval(w, f_exp, NULL, 1, &x, NULL, 1, &hh, NULL, 1, &Jx, &Ex, info, NULL, &d) == HQ_OK);
  CHECK_REL(Ex, e * 0.02 * 0.02 / 8.0, 2e-3, 0);
  CHECK_ABS(Jx, e, 2e-9);
  CHECK(fabs(Jx - e) < 1e-4 * Ex);
  CHECK_REL(info[0].rel_err, 0.02 * 0.02 / 8.0, 2e-3, 0);
  CHECK(info[0].flags == 0);
  CHECK(hq_jacobian_eval(w, f_exp, NULL, 1, &x, NULL, 1, &hh2, NULL, 1, &Jy, &Ey, info, NULL, &d) == HQ_OK);
  CHECK_REL(Ex / Ey, 4.0, 2e-3, 0);
  /* a step too large for the tolerance: INACCURATE (rel_err = h^2/8 = 0.0028 > 1e-3) but no
   * kink (smooth: the kink measure is h^3/8 = 4.2e-4 < 1e-3) */
  double big = 0.15;
  CHECK(hq_jacobian_eval(w, f_exp, NULL, 1, &x, NULL, 1, &big, NULL, 1, &Jy, &Ey, info, NULL, &d) == HQ_OK);
  CHECK(info[0].flags == HQ_JAC_INACCURATE);
  CHECK_REL(info[0].rel_err, big * big / 8.0, 0.02, 0);
  CHECK_REL(info[0].kink, big * big * big / 8.0, 0.02, 0);
  hq_jac_options loose = {0.1, 0.1};
  CHECK(hq_jacobian_eval(w, f_exp, NULL, 1, &x, NULL, 1, &big, &loose, 1, &Jy, &Ey, info, NULL, &d) == HQ_OK);
  CHECK(info[0].flags == 0);

  /* |x| at 0: both central differences are 0 and agree; only the kink test sees it */
  double x0 = 0.0, step = 1e-4;
  CHECK(hq_jacobian_eval(w, f_abs, NULL, 1, &x0, NULL, 1, &step, NULL, 1, &Jy, &Ey, info, NULL, &d) == HQ_OK);
  CHECK_ABS(Jy, 0.0, 0);
  CHECK_ABS(Ey, 0.0, 0);
  CHECK(info[0].flags & HQ_JAC_KINK);

  /* the function's own flags reach the column */
  CHECK(hq_jacobian_eval(w, f_flagging, NULL, 1, &x0, NULL, 1, &step, NULL, 1, &Jy, NULL, info, NULL, &d) == HQ_OK);
  CHECK(info[0].flags == HQ_JAC_OUT_OF_RANGE);
  hq_jacobian_free(w);

  /* slope jump 1 -> 3 at a, h = 1e-4 around 0 */
  w = hq_jacobian_alloc(1, 2);
  double a_in = 0.3e-4, a_out_half = 0.7e-4, a_far = 2e-4;
  CHECK(hq_jacobian_eval(w, f_kink, &a_in, 1, &x0, NULL, 1, &step, NULL, 2, J, E, info, NULL, &d) == HQ_OK);
  CHECK(info[0].flags & HQ_JAC_KINK);
  CHECK(info[0].kink > 0.2); /* 0.4 h / (h/2) against J = 1.3 */
  CHECK_ABS(J[1], 2.0, 1e-10); /* the smooth row is still right */
  CHECK(hq_jacobian_eval(w, f_kink, &a_out_half, 1, &x0, NULL, 1, &step, NULL, 2, J, E, info, NULL, &d) == HQ_OK);
  CHECK(info[0].flags & HQ_JAC_KINK);
  CHECK(info[0].flags & HQ_JAC_INACCURATE); /* D(h) = 1.3, D(h/2) = 1 */
  CHECK_ABS(E[0], 0.3, 1e-8);
  /* the one kink position in (0, h/2) that five points take for a cubic: seen as INACCURATE */
  double a_blind = 1e-4 / 3.0;
  CHECK(hq_jacobian_eval(w, f_kink, &a_blind, 1, &x0, NULL, 1, &step, NULL, 2, J, E, info, NULL, &d) == HQ_OK);
  CHECK(info[0].flags & HQ_JAC_INACCURATE);
  CHECK(hq_jacobian_eval(w, f_kink, &a_far, 1, &x0, NULL, 1, &step, NULL, 2, J, E, info, NULL, &d) == HQ_OK);
  CHECK(info[0].flags == 0);
  CHECK_ABS(J[0], 1.0, 1e-10);
  hq_jacobian_free(w);

  /* bad input */
  CHECK(hq_jacobian_alloc(0, 1) == NULL);
  CHECK(hq_jacobian_alloc(1, 0) == NULL);
  w = hq_jacobian_alloc(1, 1);
  CHECK(hq_jacobian_eval(w, NULL, NULL, 1, &x, NULL, 1, &step, NULL, 1, &Jy, NULL, NULL, NULL, &d) == HQ_EINTERNAL);
  CHECK(hq_jacobian_eval(w, f_exp, NULL, 2, &x, NULL, 2, &step, NULL, 1, &Jy, NULL, NULL, NULL, &d) == HQ_EINTERNAL);
  CHECK(hq_jacobian_eval(w, f_exp, NULL, 1, &x, NULL, 2, &step, NULL, 1, &Jy, NULL, NULL, NULL, &d) == HQ_EINTERNAL);
  size_t bad_col = 3;
  CHECK(hq_jacobian_eval(w, f_exp, NULL, 1, &x, &bad_col, 1, &step, NULL, 1, &Jy, NULL, NULL, NULL, &d) == HQ_EINTERNAL);
  double zero = 0.0, neg = -1e-4, inf = INFINITY, nan = NAN, huge = 1e20;
  CHECK(hq_jacobian_eval(w, f_exp, NULL, 1, &x, NULL, 1, &zero, NULL, 1, &Jy, NULL, NULL, NULL, &d) == HQ_EUSAGE);
  CHECK(hq_jacobian_eval(w, f_exp, NULL, 1, &x, NULL, 1, &neg, NULL, 1, &Jy, NULL, NULL, NULL, &d) == HQ_EUSAGE);
  CHECK(hq_jacobian_eval(w, f_exp, NULL, 1, &x, NULL, 1, &inf, NULL, 1, &Jy, NULL, NULL, NULL, &d) == HQ_EUSAGE);
  CHECK(hq_jacobian_eval(w, f_exp, NULL, 1, &nan, NULL, 1, &step, NULL, 1, &Jy, NULL, NULL, NULL, &d) == HQ_EUSAGE);
  CHECK(hq_jacobian_eval(w, f_abs, NULL, 1, &huge, NULL, 1, &step, NULL, 1, &Jy, NULL, NULL, NULL, &d) ==
        HQ_EUSAGE); /* the step vanishes against 1e20 */
  CHECK(strstr(d.message, "vanishes") != NULL);
  double near = 1.0 - 0.5e-4;
  CHECK(hq_jacobian_eval(w, f_fails, NULL, 1, &near, NULL, 1, &step, NULL, 1, &Jy, NULL, NULL, NULL, &d) ==
        HQ_ENUMERIC);
  CHECK(strstr(d.message, "+h") != NULL);
  CHECK(hq_jacobian_eval(w, f_nan, NULL, 1, &near, NULL, 1, &step, NULL, 1, &Jy, NULL, NULL, NULL, &d) == HQ_ENUMERIC);
  CHECK(strstr(d.message, "not finite") != NULL);
  hq_jacobian_free(w);
  hq_jacobian_free(NULL);
}

/* ---- aircraft ---- */

static void trim_point(const hq_aircraft *ac, double *x, double *u)
{
  /* Stevens & Lewis Table 3.6-3 nominal (tests/validation/data/trim_table_3_6_3.csv) */
  const hq_model *m = ac->model;
  for (int i = 0; i < ac->nx; i++) x[i] = 0;
  for (int i = 0; i < ac->nu; i++) u[i] = 0;
  x[HQ_X_VT] = 502 * FT;
  x[HQ_X_ALPHA] = x[HQ_X_THETA] = 0.03691;
  u[hq_model_input(m, "throttle")] = 0.1385;
  u[hq_model_input(m, "elevator")] = -0.7588 * DEG;
  x[ac->engine_state[0]] = hq_engine_steady_state(ac->model, 0, 0.1385);
  x[ac->effector_state[hq_model_effector(m, "elevator")]] = -0.7588 * DEG;
}

static int names_are(const hq_ss_signal *s, size_t n, const char *const *want, size_t nw)
{
  if (n != nw) return 0;
  for (size_t i = 0; i < n; i++)
    if (strcmp(s[i].name, want[i]) != 0) return 0;
  return 1;
}

static void test_aircraft(void)
{
  hq_diag d;
  hq_model *m = hq_model_load("models/f16/f16.yaml", &d);
  CHECK(m != NULL);
  if (!m) return;
  hq_aircraft ac;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  double x[HQ_AC_MAX_STATES], u[HQ_AC_MAX_INPUTS];
  trim_point(&ac, x, u);

  /* full model with engine and actuator states */
  hq_linearizer *L = hq_linearizer_alloc(&ac, NULL, &d);
  CHECK(L != NULL);
  CHECK(hq_linearizer_eval(L, &ac, x, u, &d) == HQ_OK);
  const hq_linearization *r = hq_linearizer_result(L);
  const hq_statespace *ss = r->ss;
  static const char *const full[] = {"VT", "alpha", "beta", "phi", "theta", "psi", "p", "q", "r",
                                     "north", "east", "altitude", "power_F100", "elevator", "aileron", "rudder"};
  static const char *const full_units[] = {"m/s", "rad", "rad", "rad", "rad", "rad", "rad/s", "rad/s",
                                           "rad/s", "m", "m", "m", "percent", "rad", "rad", "rad"};
  CHECK(names_are(ss->x, ss->n, full, 16));
  for (size_t i = 0; i < ss->n && i < 16; i++) CHECK_STR(ss->x[i].unit, full_units[i]);
  CHECK(ss->m == 4 && ss->p == 0);
  long je = hq_statespace_find(ss, HQ_SS_INPUT, "elevator"), jt = hq_statespace_find(ss, HQ_SS_INPUT, "throttle");
  CHECK(je >= 0 && jt >= 0);
  CHECK_STR(ss->u[je].unit, "rad");
  CHECK_STR(ss->u[jt].unit, "");
  /* first-order actuator 1/tau with tau = 0.049505 s (models/f16/f16.yaml) */
  CHECK_REL(ss->A[13 * 16 + 13], -1.0 / 0.049505, 1e-6, 0);
  CHECK_REL(ss->B[13 * 4 + je], 1.0 / 0.049505, 1e-6, 0);
  CHECK_ABS(ss->B[HQ_X_Q * 4 + je], 0.0, 1e-12); /* the surface acts through its state only */
  CHECK(r->n_unreliable == 0);
  for (size_t k = 0; k < ss->n; k++)
    if (r->x_col[k].flags & (HQ_JAC_INACCURATE | HQ_JAC_KINK))
      fprintf(stderr, "column %s: flags %u rel %g kink %g\n", ss->x[k].name, r->x_col[k].flags, r->x_col[k].rel_err,
              r->x_col[k].kink);
  /* altitude 0 is the first breakpoint of the thrust tables: below it they extrapolate */
  CHECK(r->x_col[HQ_X_ALT].flags == HQ_JAC_OUT_OF_RANGE);
  CHECK(r->x_col[HQ_X_VT].flags == 0);
  CHECK(r->evaluations == 4 * 20 + 1);
  CHECK(hq_statespace_validate(ss, &d) == HQ_OK);
  for (int i = 0; i < 16; i++) CHECK(r->x_col[i].rel_err < 1e-6);
  CHECK_ABS(r->x0[HQ_X_ALPHA], 0.03691, 0);
  CHECK_ABS(r->u0[jt], 0.1385, 0);
  CHECK(fabs(r->xdot0[HQ_X_VT]) < 0.05); /* near trim */
  /* a state held fixed: north and east do not enter the dynamics */
  for (int i = 0; i < 16; i++) CHECK_ABS(ss->A[i * 16 + HQ_X_NORTH], 0.0, 0);
  /* the linearizer is reusable: a second eval at another CG gives a different Cm row */
  double aq_alpha = ss->A[HQ_X_Q * 16 + HQ_X_ALPHA];
  hq_aircraft ac2 = ac;
  CHECK(hq_aircraft_set_cg_mac(&ac2, 0.30, &d) == HQ_OK);
  CHECK(hq_linearizer_eval(L, &ac2, x, u, &d) == HQ_OK);
  CHECK(ss->A[HQ_X_Q * 16 + HQ_X_ALPHA] < aq_alpha - 0.1);  /* more stable */
  hq_linearizer_free(L);

  /* bypassed actuators: 13 states, the surface acts on the rates directly */
  hq_linearize_options o = {0};
  o.bypass_actuators = 1;
  hq_statespace *s1 = NULL;
  CHECK(hq_linearize(&ac, x, u, &o, &s1, &d) == HQ_OK);
  CHECK(s1 && s1->n == 13);
  if (s1) {
    CHECK_STR(s1->x[12].name, "power_F100");
    CHECK(s1->B[HQ_X_Q * 4 + je] < -5.0); /* Cm_de < 0: about -10 rad/s^2 per rad */
  }
  /* steady engine too: 12 rigid-body states, throttle acts on VT directly */
  o.steady_engines = 1;
  hq_statespace *s2 = NULL;
  CHECK(hq_linearize(&ac, x, u, &o, &s2, &d) == HQ_OK);
  CHECK(s2 && s2->n == 12);
  if (s2) CHECK(s2->B[HQ_X_VT * 4 + jt] > 1.0);
  hq_statespace_free(s2);

  /* effector inputs (deflections directly) agree with bypassed pilot inputs (F-16 mixing gain 1);
   * per degree scales the columns by pi/180 */
  hq_linearize_options oe = {0};
  oe.input_kind = HQ_LIN_EFFECTOR_INPUTS;
  oe.per_degree = 1;
  hq_statespace *s3 = NULL;
  CHECK(hq_linearize(&ac, x, u, &oe, &s3, &d) == HQ_OK);
  static const char *const eff_in[] = {"elevator", "aileron", "rudder", "throttle"};
  CHECK(s3 && s3->n == 13 && names_are(s3->u, s3->m, eff_in, 4));
  if (s1 && s3) {
    CHECK_STR(s3->u[0].unit, "deg");
    CHECK_STR(s3->u[3].unit, "");
    for (size_t i = 0; i < 13; i++) {
      CHECK_REL(s3->B[i * 4 + 0], s1->B[i * 4 + je] * DEG, 1e-9, 1e-15);
      CHECK_REL(s3->B[i * 4 + 3], s1->B[i * 4 + jt], 1e-9, 1e-15);
      for (size_t j = 0; j < 13; j++) CHECK_REL(s3->A[i * 13 + j], s1->A[i * 13 + j], 1e-9, 1e-15);
    }
  }
  hq_statespace_free(s1);
  hq_statespace_free(s3);

  /* partitions */
  hq_linearize_options op = {0};
  op.partition = HQ_LIN_LONGITUDINAL;
  L = hq_linearizer_alloc(&ac, &op, &d);
  CHECK(L != NULL);
  if (L) {
    static const char *const lon[] = {"VT", "alpha", "theta", "q", "power_F100", "elevator"};
    static const char *const lon_in[] = {"elevator", "throttle"};
    ss = hq_linearizer_result(L)->ss;
    CHECK(names_are(ss->x, ss->n, lon, 6));
    CHECK(ss->m == 2);
    CHECK((strcmp(ss->u[0].name, lon_in[0]) == 0 && strcmp(ss->u[1].name, lon_in[1]) == 0) ||
          (strcmp(ss->u[0].name, lon_in[1]) == 0 && strcmp(ss->u[1].name, lon_in[0]) == 0));
    CHECK(hq_linearizer_eval(L, &ac, x, u, &d) == HQ_OK);
    CHECK(hq_linearizer_result(L)->evaluations == 4 * 8 + 1);
    hq_linearizer_free(L);
  }
  op.partition = HQ_LIN_LATERAL;
  op.add_position = 1;
  op.bypass_actuators = 1;
  L = hq_linearizer_alloc(&ac, &op, &d);
  CHECK(L != NULL);
  if (L) {
    static const char *const lat[] = {"beta", "phi", "p", "r", "psi"};
    static const char *const lat_in[] = {"aileron", "rudder"};
    ss = hq_linearizer_result(L)->ss;
    CHECK(names_are(ss->x, ss->n, lat, 5));
    CHECK(names_are(ss->u, ss->m, lat_in, 2));
    hq_linearizer_free(L);
  }
  op.partition = HQ_LIN_LONGITUDINAL;
  op.steady_engines = 1;
  L = hq_linearizer_alloc(&ac, &op, &d);
  CHECK(L != NULL);
  if (L) {
    static const char *const lon[] = {"VT", "alpha", "theta", "q", "altitude"};
    ss = hq_linearizer_result(L)->ss;
    CHECK(names_are(ss->x, ss->n, lon, 5));
    hq_linearizer_free(L);
  }

  /* named states, inputs, outputs, step override */
  static const char *const st[] = {"q", "alpha"};
  static const char *const in[] = {"elevator"};
  static const char *const out[] = {"nz", "alpha", "qbar", "mach", "power_F100", "gamma", "climb_rate"};
  static const char *const out_units[] = {"g", "rad", "Pa", "", "percent", "rad", "m/s"};
  static const char *const step_names[] = {"alpha", "elevator"};
  static const double step_values[] = {1e-3, 2e-4};
  hq_linearize_options on = {0};
  on.states = st;
  on.n_states = 2;
  on.inputs = in;
  on.n_inputs = 1;
  on.outputs = out;
  on.n_outputs = 7;
  on.step_names = step_names;
  on.step_values = step_values;
  on.n_steps = 2;
  L = hq_linearizer_alloc(&ac, &on, &d);
  CHECK(L != NULL);
  if (L) {
    CHECK(hq_linearizer_eval(L, &ac, x, u, &d) == HQ_OK);
    r = hq_linearizer_result(L);
    ss = r->ss;
    CHECK(names_are(ss->x, 2, st, 2) && names_are(ss->u, 1, in, 1) && names_are(ss->y, 7, out, 7));
    for (int i = 0; i < 7; i++) CHECK_STR(ss->y[i].unit, out_units[i]);
    CHECK_REL(r->x_col[1].step, 1e-3, 1e-12, 0);
    CHECK_REL(r->u_col[0].step, 2e-4, 1e-12, 0);
    CHECK_REL(r->x_col[0].step, 1e-4, 1e-12, 0); /* default for rad/s */
    /* C row of alpha is [0 1], D 0; power is a state held fixed: zero row */
    CHECK_ABS(ss->C[1 * 2 + 0], 0.0, 1e-12);
    CHECK_ABS(ss->C[1 * 2 + 1], 1.0, 1e-12);
    CHECK_ABS(ss->D[1], 0.0, 1e-12);
    CHECK_ABS(ss->C[4 * 2 + 1], 0.0, 0);
    CHECK_REL(r->y0[2], 0.5 * 1.2250 * pow(502 * FT, 2), 5e-3, 0); /* qbar at sea level, rho ~ 1.225 */
    CHECK_REL(r->y0[3], 502 * FT / 340.3, 5e-3, 0);                 /* mach */
    /* nz row against a plain two-point difference with a larger step */
    double xp[HQ_AC_MAX_STATES], xdot[HQ_AC_MAX_STATES];
    hq_outputs yp, ym;
    memcpy(xp, x, sizeof xp);
    xp[HQ_X_ALPHA] += 1e-3;
    hq_dynamics_eval(&ac, xp, u, xdot, &yp);
    xp[HQ_X_ALPHA] -= 2e-3;
    hq_dynamics_eval(&ac, xp, u, xdot, &ym);
    CHECK_REL(ss->C[0 * 2 + 1], (yp.nz - ym.nz) / 2e-3, 1e-4, 0);
    CHECK(ss->C[0 * 2 + 1] > 10.0); /* n/alpha of a fighter at 150 m/s: about 12-15 g/rad */
    /* with its actuator state, the elevator command reaches nz only through that state */
    CHECK_ABS(ss->D[0], 0.0, 0);
    /* gamma = theta - alpha level wings: d gamma / d alpha = -1 */
    CHECK_ABS(ss->C[5 * 2 + 1], -1.0, 1e-9);
    hq_linearizer_free(L);
  }

  /* bad input: each gets its message */
  static const char *const unknown[] = {"alpha", "zeta"};
  static const char *const twice[] = {"alpha", "alpha"};
  static const char *const unknown_out[] = {"nq"};
  static const char *const twice_out[] = {"nz", "nz"};
  static const char *const unknown_in[] = {"canard"};
  hq_linearize_options ob = {0};
  ob.states = unknown;
  ob.n_states = 2;
  CHECK(hq_linearizer_alloc(&ac, &ob, &d) == NULL && d.status == HQ_EUSAGE && strstr(d.message, "zeta"));
  ob.states = twice;
  CHECK(hq_linearizer_alloc(&ac, &ob, &d) == NULL && d.status == HQ_EUSAGE && strstr(d.message, "twice"));
  ob.n_states = 0;
  CHECK(hq_linearizer_alloc(&ac, &ob, &d) == NULL && d.status == HQ_EUSAGE);
  ob.states = NULL;
  ob.outputs = unknown_out;
  ob.n_outputs = 1;
  CHECK(hq_linearizer_alloc(&ac, &ob, &d) == NULL && d.status == HQ_EUSAGE && strstr(d.message, "nq"));
  ob.outputs = twice_out;
  ob.n_outputs = 2;
  CHECK(hq_linearizer_alloc(&ac, &ob, &d) == NULL && d.status == HQ_EUSAGE && strstr(d.message, "twice"));
  ob.outputs = NULL;
  ob.n_outputs = 0;
  ob.inputs = unknown_in;
  ob.n_inputs = 1;
  CHECK(hq_linearizer_alloc(&ac, &ob, &d) == NULL && d.status == HQ_EUSAGE && strstr(d.message, "canard"));
  ob.inputs = NULL;
  ob.n_inputs = 1;
  CHECK(hq_linearizer_alloc(&ac, &ob, &d) == NULL && d.status == HQ_EUSAGE);
  ob.n_inputs = 0;
  ob.input_kind = HQ_LIN_EFFECTOR_INPUTS;
  static const char *const pilot_elev_throttle[] = {"throttle", "elevator"};
  ob.inputs = pilot_elev_throttle;
  ob.n_inputs = 2;
  CHECK((L = hq_linearizer_alloc(&ac, &ob, &d)) != NULL); /* effector "elevator" exists */
  hq_linearizer_free(L);
  ob.inputs = NULL;
  ob.n_inputs = 0;
  ob.input_kind = (hq_lin_input_kind)7;
  CHECK(hq_linearizer_alloc(&ac, &ob, &d) == NULL && d.status == HQ_EUSAGE);
  ob.input_kind = HQ_LIN_PILOT_INPUTS;
  ob.partition = (hq_lin_partition)9;
  CHECK(hq_linearizer_alloc(&ac, &ob, &d) == NULL && d.status == HQ_EUSAGE);
  ob.partition = HQ_LIN_FULL;
  static const char *const sn[] = {"alpha"}, *const sn_bad[] = {"gear"};
  static const double sv_bad[] = {-1.0}, sv[] = {1e-4};
  ob.step_names = sn_bad;
  ob.step_values = sv;
  ob.n_steps = 1;
  CHECK(hq_linearizer_alloc(&ac, &ob, &d) == NULL && d.status == HQ_EUSAGE && strstr(d.message, "gear"));
  ob.step_names = sn;
  ob.step_values = sv_bad;
  CHECK(hq_linearizer_alloc(&ac, &ob, &d) == NULL && d.status == HQ_EUSAGE && strstr(d.message, "positive"));
  ob.step_values = NULL;
  CHECK(hq_linearizer_alloc(&ac, &ob, &d) == NULL && d.status == HQ_EUSAGE);
  CHECK(hq_linearizer_alloc(NULL, NULL, &d) == NULL && d.status == HQ_EUSAGE);

  L = hq_linearizer_alloc(&ac, NULL, &d);
  CHECK(L != NULL);
  double xb[HQ_AC_MAX_STATES];
  memcpy(xb, x, sizeof xb);
  xb[HQ_X_ALPHA] = NAN;
  CHECK(hq_linearizer_eval(L, &ac, xb, u, &d) == HQ_EUSAGE);
  xb[HQ_X_ALPHA] = 0.03691;
  xb[HQ_X_VT] = 1e-5; /* VT - h <= 0: the EoM refuse, the message says where */
  CHECK(hq_linearizer_eval(L, &ac, xb, u, &d) == HQ_ENUMERIC);
  CHECK(strstr(d.message, "variable 0") != NULL);
  CHECK(hq_linearizer_eval(L, &ac, NULL, u, &d) == HQ_EUSAGE);
  hq_model *m2 = hq_model_load("models/f16/f16.yaml", &d);
  if (m2) {
    hq_aircraft other;
    CHECK(hq_aircraft_init(&other, m2, &d) == HQ_OK);
    CHECK(hq_linearizer_eval(L, &other, x, u, &d) == HQ_EUSAGE && strstr(d.message, "model"));
    hq_model_free(m2);
  }
  hq_linearizer_free(L);
  hq_linearizer_free(NULL);
  CHECK(hq_linearizer_result(NULL) == NULL);
  CHECK(hq_linearize(&ac, x, u, NULL, NULL, &d) == HQ_EUSAGE);
  hq_statespace *sbad = NULL;
  CHECK(hq_linearize(&ac, x, u, &ob, &sbad, NULL) == HQ_EUSAGE && sbad == NULL);
  hq_model_free(m);
}

static void test_default_steps(void)
{
  CHECK_REL(hq_linearize_default_step("m/s", 153.0), 1.53e-3, 1e-12, 0);
  CHECK_REL(hq_linearize_default_step("m/s", 1.0), 1e-4, 1e-12, 0);
  CHECK_REL(hq_linearize_default_step("rad", 0.03), 1e-4, 1e-12, 0);
  CHECK_REL(hq_linearize_default_step("rad", -3.0), 3e-4, 1e-12, 0);
  CHECK_REL(hq_linearize_default_step("rad/s", 0.0), 1e-4, 1e-12, 0);
  CHECK_REL(hq_linearize_default_step("m", 0.0), 1e-2, 1e-12, 0);
  CHECK_REL(hq_linearize_default_step("percent", 9.0), 1e-3, 1e-12, 0);
  CHECK_REL(hq_linearize_default_step("", 0.1385), 1e-4, 1e-12, 0);
  CHECK_REL(hq_linearize_default_step(NULL, 0.5), 1e-4, 1e-12, 0);
  CHECK_REL(hq_linearize_default_step("kg", 2.0), 2e-5, 1e-12, 0);
}

int main(void)
{
  test_analytic();
  test_default_steps();
  test_aircraft();
  CHECK_DONE();
}
