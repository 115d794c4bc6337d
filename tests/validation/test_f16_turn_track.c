/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The F-16 coordinated turn of Stevens, Lewis & Johnson, "Aircraft Control and Simulation",
 * 3rd ed. (Wiley 2015): the trimmed state of Example 3.6-2 (VT 502 ft/s, h 0, psi_dot 0.3 rad/s,
 * xcg 0.35; copy in data/coordinated_turn_example_3_6_2.csv) integrated for 180 s with RK4 as in
 * Example 3.6-6, whose ground track (data/coordinated_turn_track_example_3_6_6.csv, X north,
 * Y east, ft) the simulation must follow within 20 ft at every tabulated time (the tolerance
 * of that example's check in AlexS12/FlightMechanicsSimulator.jl, test/f16/simulation.jl).
 *
 * This trim is UNSTABLE: at alpha 13.7 deg and xcg = xcgr the bare airframe is statically
 * unstable (CM0 rises from alpha 10 to 15 deg) and the short period splits into real roots, one
 * of them +0.576 1/s. The book's and Julia's steady circles hold only because an exactly
 * converged trim is a floating-point fixed point: every increment dt*xdot of VT, alpha, beta,
 * phi, theta, p, q, r, power is below half an ulp of the state, so RK4 never moves them and
 * only psi, north and east advance (they do not feed back). A 1e-12 rad perturbation grows by
 * e^(0.576 t) and leaves the circle after ~25 s. So this test (1) re-trims the published state
 * fully, with the book's coordinated-turn and rate-of-climb constraints (phi, theta, p, q, r
 * follow from alpha, beta, psi_dot), as the Julia test re-trims before its run; the printed
 * digits alone leave theta_dot = -5.5e-8 rad/s, enough to diverge within 20 s; (2) checks the
 * track and that the state is unchanged after 180 s; (3) checks that a perturbed run does
 * diverge, at the rate of the linearization's unstable root: the track check is a check of the
 * trim and the navigation equations, not of stability. The published power is the steady value
 * of the published throttle (64.12 percent). */
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <stdlib.h>

#include "check.h"
#include "hqkit/core/csv.h"
#include "hqkit/sim.h"

#define DEG (M_PI / 180.0)
#define FT 0.3048
#define PSI_DOT 0.3   /* rad/s, Example 3.6-2 */

/* "name,value,unit" rows of the published trim (not numeric, so read here) */
static int read_trim(const char *path, const char *names[], double *vals, int n)
{
  FILE *f = fopen(path, "r");
  if (!f) return -1;
  char line[256];
  int found = 0;
  while (fgets(line, sizeof line, f)) {
    char name[64], unit[32];
    double v;
    if (line[0] == '#' || sscanf(line, "%63[^,],%lf,%31s", name, &v, unit) != 3) continue;
    for (int i = 0; i < n; i++)
      if (strcmp(name, names[i]) == 0) {
        double k = strcmp(unit, "ft/s") == 0 || strcmp(unit, "ft") == 0 ? FT : strcmp(unit, "deg") == 0 ? DEG : 1.0;
        vals[i] = v * k;
        found++;
      }
  }
  fclose(f);
  return found;
}

/* State at unknowns z = [alpha beta throttle elevator aileron rudder]: phi from the turn-
 * coordination constraint and theta from the rate-of-climb constraint (gamma = 0) of Stevens &
 * Lewis section 3.6, the body rates of a steady turn at psi_dot, engine and actuators settled. */
static void turn_state(const hq_aircraft *ac, const double *z, double *x, double *u, const int *iu)
{
  double a = z[0], b = z[1];
  double G = PSI_DOT * x[HQ_X_VT] / (32.17 * FT);   /* the model's gravity, f16.yaml */
  /* with gamma = 0 the turn-coordination constraint reduces to tan(phi) = G cos(beta) / (cos(alpha) A) */
  double A = 1 - G * tan(a) * sin(b);
  double phi = atan(G * cos(b) / (cos(a) * A));
  double th = atan((sin(phi) * sin(b) + cos(phi) * sin(a) * cos(b)) / (cos(a) * cos(b)));
  x[HQ_X_ALPHA] = a;
  x[HQ_X_BETA] = b;
  x[HQ_X_PHI] = phi;
  x[HQ_X_THETA] = th;
  x[HQ_X_P] = -PSI_DOT * sin(th);
  x[HQ_X_Q] = PSI_DOT * sin(phi) * cos(th);
  x[HQ_X_R] = PSI_DOT * cos(phi) * cos(th);
  for (int k = 0; k < 4; k++) u[iu[k]] = z[2 + k];
  hq_control_settle(ac, u, x);
}

/* the six rigid-body accelerations VT' alpha' beta' p' q' r' */
static int accelerations(const hq_aircraft *ac, const double *z, double *x, double *u, const int *iu, double *r)
{
  static const int row[6] = {HQ_X_VT, HQ_X_ALPHA, HQ_X_BETA, HQ_X_P, HQ_X_Q, HQ_X_R};
  turn_state(ac, z, x, u, iu);
  double xd[HQ_AC_MAX_STATES];
  if (hq_dynamics_eval(ac, x, u, xd, NULL)) return -1;
  for (int i = 0; i < 6; i++) r[i] = xd[row[i]];
  return 0;
}

/* Newton with a central-difference Jacobian from the published values; keeps the iterate with
 * the smallest residual and returns that residual (largest |acceleration|). */
static double retrim(const hq_aircraft *ac, double *x, double *u, const int *iu, int iterations)
{
  double z[6] = {x[HQ_X_ALPHA], x[HQ_X_BETA], u[iu[0]], u[iu[1]], u[iu[2]], u[iu[3]]}, r[6], rp[6], rm[6];
  double zbest[6], best = HUGE_VAL;
  memcpy(zbest, z, sizeof z);
  gsl_matrix *J = gsl_matrix_alloc(6, 6);
  gsl_vector *b = gsl_vector_alloc(6), *dz = gsl_vector_alloc(6);
  gsl_permutation *perm = gsl_permutation_alloc(6);
  for (int it = 0; it < iterations; it++) {
    if (accelerations(ac, z, x, u, iu, r)) break;
    double worst = 0;
    for (int i = 0; i < 6; i++) worst = fmax(worst, fabs(r[i]));
    if (worst < best) {
      best = worst;
      memcpy(zbest, z, sizeof z);
    }
    for (int j = 0; j < 6; j++) {
      double zp[6], zm[6], h = 1e-7;
      memcpy(zp, z, sizeof z);
      memcpy(zm, z, sizeof z);
      zp[j] += h;
      zm[j] -= h;
      accelerations(ac, zp, x, u, iu, rp);
      accelerations(ac, zm, x, u, iu, rm);
      for (int i = 0; i < 6; i++) gsl_matrix_set(J, i, j, (rp[i] - rm[i]) / (2 * h));
    }
    for (int i = 0; i < 6; i++) gsl_vector_set(b, i, -r[i]);
    int sg;
    gsl_linalg_LU_decomp(J, perm, &sg);
    if (gsl_linalg_LU_solve(J, perm, b, dz)) break;
    for (int j = 0; j < 6; j++) z[j] += gsl_vector_get(dz, j);
  }
  accelerations(ac, zbest, x, u, iu, r);
  gsl_matrix_free(J);
  gsl_vector_free(b);
  gsl_vector_free(dz);
  gsl_permutation_free(perm);
  return best;
}

/* Largest real part of the eigenvalues of the central-difference Jacobian in VT alpha beta phi
 * theta p q r and the engine state (psi, position and the settled actuators left out). */
static double largest_root(const hq_aircraft *ac, const double *x, const double *u, int ipow)
{
  enum { N = 9 };
  const int idx[N] = {HQ_X_VT, HQ_X_ALPHA, HQ_X_BETA, HQ_X_PHI, HQ_X_THETA, HQ_X_P, HQ_X_Q, HQ_X_R, ipow};
  gsl_matrix *A = gsl_matrix_alloc(N, N);
  for (int j = 0; j < N; j++) {
    double xp[HQ_AC_MAX_STATES], xm[HQ_AC_MAX_STATES], fp[HQ_AC_MAX_STATES], fm[HQ_AC_MAX_STATES];
    double h = 1e-6 * fmax(1.0, fabs(x[idx[j]]));
    memcpy(xp, x, sizeof xp);
    memcpy(xm, x, sizeof xm);
    xp[idx[j]] += h;
    xm[idx[j]] -= h;
    hq_dynamics_eval(ac, xp, u, fp, NULL);
    hq_dynamics_eval(ac, xm, u, fm, NULL);
    for (int i = 0; i < N; i++) gsl_matrix_set(A, i, j, (fp[idx[i]] - fm[idx[i]]) / (2 * h));
  }
  gsl_vector_complex *ev = gsl_vector_complex_alloc(N);
  gsl_eigen_nonsymm_workspace *w = gsl_eigen_nonsymm_alloc(N);
  double top = -HUGE_VAL;
  if (gsl_eigen_nonsymm(A, ev, w) == GSL_SUCCESS)
    for (int i = 0; i < N; i++) top = fmax(top, GSL_REAL(gsl_vector_complex_get(ev, i)));
  gsl_eigen_nonsymm_free(w);
  gsl_vector_complex_free(ev);
  gsl_matrix_free(A);
  return top;
}

int main(void)
{
  gsl_set_error_handler_off();
  hq_diag d;
  hq_model *m = hq_model_load("models/f16/f16.yaml", &d);
  CHECK(m != NULL);
  if (!m) CHECK_DONE();
  hq_aircraft ac;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  CHECK_ABS(hq_aircraft_cg_mac(&ac), 0.35, 1e-12);

  enum { NV = 17 };
  static const char *names[NV] = {"VT", "alpha", "beta", "phi", "theta", "psi", "P", "Q", "R", "north",
                                  "east", "altitude", "power", "throttle", "elevator", "aileron", "rudder"};
  double v[NV];
  CHECK(read_trim("tests/validation/data/coordinated_turn_example_3_6_2.csv", names, v, NV) == NV);
  double x0[HQ_AC_MAX_STATES] = {0}, u0[HQ_AC_MAX_INPUTS] = {0};
  for (int i = 0; i < HQ_X_NRIGID; i++) x0[i] = v[i];
  u0[hq_model_input(m, "throttle")] = v[13];
  u0[hq_model_input(m, "elevator")] = v[14];
  u0[hq_model_input(m, "aileron")] = v[15];
  u0[hq_model_input(m, "rudder")] = v[16];
  hq_control_settle(&ac, u0, x0);
  int ipow = hq_aircraft_state_index(&ac, "power_F100");
  /* the published power is the steady value of the published throttle */
  CHECK_ABS(x0[ipow], v[12], 1e-4);
  int iu[4] = {hq_model_input(m, "throttle"), hq_model_input(m, "elevator"), hq_model_input(m, "aileron"),
               hq_model_input(m, "rudder")};
  double left = retrim(&ac, x0, u0, iu, 12);
  printf("re-trim: largest acceleration left %.3g; alpha %.12f rad (published %.7f), throttle %.10f (%.7f)\n", left,
         x0[HQ_X_ALPHA], v[1], u0[iu[0]], v[13]);
  CHECK(left < 1e-14);
  /* the printed trim to its printed digits (Example 3.6-2): a re-trim is a local correction */
  CHECK_ABS(x0[HQ_X_ALPHA], v[1], 2e-4);
  CHECK_ABS(x0[HQ_X_PHI], v[3], 2e-5);
  CHECK_ABS(x0[HQ_X_THETA], v[4], 1e-4);
  CHECK_ABS(x0[HQ_X_Q], v[7], 1e-6);
  /* The re-trim of the same state with the book's Fortran model (AlexS12/F16SimStevens,
   * wrappers/julia/F16SimStevens/test/rk4.jl, commit 82af9ada): alpha 0.23938453954823216,
   * beta 5.058915539990123e-4, phi 1.3662947046110303, theta 0.0500325181561006, throttle
   * 0.8352690123371433, elevator -1.4796502802087073 deg, power 64.19077790184821. Both models
   * agree to ~2e-9 (constants printed to fewer digits); tolerance 1e-7 (1e-6 deg, 1e-5 percent). */
  CHECK_ABS(x0[HQ_X_ALPHA], 0.23938453954823216, 1e-7);
  CHECK_ABS(x0[HQ_X_BETA], 5.058915539990123e-4, 1e-7);
  CHECK_ABS(x0[HQ_X_PHI], 1.3662947046110303, 1e-7);
  CHECK_ABS(x0[HQ_X_THETA], 0.0500325181561006, 1e-7);
  CHECK_ABS(u0[iu[0]], 0.8352690123371433, 1e-7);
  CHECK_ABS(u0[iu[1]] / DEG, -1.4796502802087073, 1e-6);
  CHECK_ABS(x0[ipow], 64.19077790184821, 1e-5);

  /* the unstable real root of this trim (hqkit modes: +0.5752 1/s) */
  double lambda = largest_root(&ac, x0, u0, ipow);
  printf("largest real part of the linearization: %+.4f 1/s\n", lambda);
  CHECK(lambda > 0.5 && lambda < 0.65);

  hq_sim_options o;
  hq_sim_options_default(&o);
  o.method = HQ_SIM_RK4;
  o.dt = 0.01;
  o.t_end = 180.0;
  hq_sim *s = hq_sim_alloc(&ac, &o, &d);
  CHECK(s != NULL);
  hq_sim_history *h = s ? hq_sim_history_alloc(s) : NULL;
  hq_sim_result res;
  CHECK(h && hq_sim_run(s, x0, u0, h, NULL, &res, &d) == HQ_OK);
  CHECK(res.stop == HQ_SIM_COMPLETED);

  hq_csv *trk = hq_csv_read("tests/validation/data/coordinated_turn_track_example_3_6_6.csv", 0, &d);
  CHECK(trk != NULL);
  if (trk && h && h->n == 18001) {
    CHECK(trk->nrow == 19);
    int ct = hq_sim_history_column(h, "time"), cn = hq_sim_history_column(h, "north"),
        ce = hq_sim_history_column(h, "east");
    double worst = 0;
    for (int r = 0; r < trk->nrow; r++) {
      double t = hq_csv_at(trk, r, 0), X = hq_csv_at(trk, r, 1), Y = hq_csv_at(trk, r, 2);
      size_t i = (size_t)lround(t / o.dt);
      CHECK(i < h->n);
      if (i >= h->n) break;
      CHECK_ABS(hq_sim_history_col(h, ct)[i], t, 1e-9);
      double north = hq_sim_history_col(h, cn)[i] / FT, east = hq_sim_history_col(h, ce)[i] / FT;
      printf("t %5.0f s  X %9.2f ft (book %6.0f, %+7.2f)  Y %9.2f ft (book %6.1f, %+7.2f)\n", t, north, X, north - X,
             east, Y, east - Y);
      if (fabs(north - X) > worst) worst = fabs(north - X);
      if (fabs(east - Y) > worst) worst = fabs(east - Y);
      CHECK_ABS(north, X, 20.0);   /* Example 3.6-6 track, +-20 ft */
      CHECK_ABS(east, Y, 20.0);
    }
    printf("largest ground-track difference: %.2f ft\n", worst);
    /* the state after 180 s, as the Julia test checks it (isapprox, rtol sqrt(eps) = 1.5e-8) */
    static const char *still[] = {"VT", "alpha", "beta", "phi", "theta", "p", "q", "r"};
    for (int k = 0; k < 8; k++) {
      const double *c = hq_sim_history_col(h, hq_sim_history_column(h, still[k]));
      CHECK_REL(c[h->n - 1], c[0], 1.5e-8, 0.0);
    }
  } else {
    CHECK(0);
  }

  /* the same run from alpha + 1e-12 rad: the perturbation grows as e^(lambda t) */
  hq_sim_free(s);
  hq_sim_history_free(h);
  o.t_end = 20.0;
  s = hq_sim_alloc(&ac, &o, &d);
  h = s ? hq_sim_history_alloc(s) : NULL;
  double xp[HQ_AC_MAX_STATES];
  memcpy(xp, x0, sizeof xp);
  xp[HQ_X_ALPHA] += 1e-12;
  CHECK(h && hq_sim_run(s, xp, u0, h, NULL, &res, &d) == HQ_OK);
  if (h && h->n == 2001) {
    const double *al = hq_sim_history_col(h, hq_sim_history_column(h, "alpha"));
    double d10 = fabs(al[1000] - x0[HQ_X_ALPHA]), d20 = fabs(al[2000] - x0[HQ_X_ALPHA]);
    double rate = log(d20 / d10) / 10.0;
    printf("perturbed run: dalpha %.3g rad at 10 s, %.3g rad at 20 s: growth %.4f 1/s\n", d10, d20, rate);
    CHECK_REL(rate, lambda, 0.01, 0.0);   /* nonlinear growth = linear root within 1 % */
  } else {
    CHECK(0);
  }
  hq_csv_free(trk);
  hq_sim_history_free(h);
  hq_sim_free(s);
  hq_model_free(m);
  CHECK_DONE();
}
