/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The control path's slot: a second control-law type (the model's mixing scaled by k, written
 * here, outside the library) plugged into the aircraft is what trim, linearization and
 * simulation all use, with no change to their code. Independent route: with every command
 * scaled by k, the same flight needs the pilot inputs divided by k, so
 *  - the trim gives the same state and deflections, with the inputs of the default trim / k;
 *  - the linear model's B columns are k times those of the default law at that trim;
 *  - a simulation with inputs u/k under the scaled law repeats the default law's run with u. */
#include <gsl/gsl_errno.h>
#include <stdlib.h>

#include "check.h"
#include "hqkit/linear/linearize.h"
#include "hqkit/sim.h"
#include "hqkit/trim.h"
#include "load_model.h"
#include "trim_target.h"

#define FT 0.3048
#define DEG (M_PI / 180.0)

typedef struct { double k; } scaled_params;

static void *scaled_alloc(const hq_aircraft *ac, const void *params, hq_diag *d)
{
  (void)ac;
  const scaled_params *p = params;
  if (!p || !(p->k != 0)) { hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "scaled mixing: k must be non-zero"); return NULL; }
  double *k = malloc(sizeof *k);
  if (k) *k = p->k;
  else hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "out of memory");
  return k;
}

static void scaled_free(void *state) { free(state); }

/* written out here rather than calling the library's mixing: an independent route */
static void scaled_commands(const void *state, const hq_aircraft *ac, const double *u, const double *x, double *cmd)
{
  (void)x;
  double k = *(const double *)state;
  const hq_model *m = ac->model;
  for (int e = 0; e < m->neffectors; e++) {
    double c = 0;
    for (int i = 0; i < m->effectors[e].ninputs; i++) c += m->effectors[e].gain[i] * u[m->effectors[e].input[i]];
    cmd[e] = k * c;
  }
}

static const hq_control_law_type scaled_type = {"scaled-mixing", scaled_alloc, scaled_free, scaled_commands};

static hq_status trim(const hq_aircraft *ac, hq_trim_result *r) { return trim_level(ac, 502 * FT, r); }

static hq_statespace *linearize(const hq_aircraft *ac, const hq_trim_result *r)
{
  hq_statespace *ss = NULL;
  hq_diag d;
  CHECK(hq_linearize(ac, r->x, r->u, NULL, &ss, &d) == HQ_OK);
  return ss;
}

/* beta after a rudder doublet of amplitude a (and an elevator pulse a/2) from the trim */
static int simulate(const hq_aircraft *ac, const hq_trim_result *r, double a, int ie, int ir, double *beta, double *q,
                    size_t nmax)
{
  hq_sim_options o;
  hq_sim_options_default(&o);
  o.t_end = 5;
  o.dt = 0.01;
  hq_diag d;
  hq_sim *s = hq_sim_alloc(ac, &o, &d);
  CHECK(s != NULL);
  if (!s) return 0;
  hq_sim_input rud = {.input = ir, .shape = HQ_SIM_DOUBLET, .start = 0.5, .amplitude = a, .width = 1};
  hq_sim_input el = {.input = ie, .shape = HQ_SIM_PULSE, .start = 1, .amplitude = a / 2, .width = 0.5};
  CHECK(hq_sim_add_input(s, &rud, &d) == HQ_OK);
  CHECK(hq_sim_add_input(s, &el, &d) == HQ_OK);
  hq_sim_history *h = hq_sim_history_alloc(s);
  hq_sim_result res;
  CHECK(hq_sim_run(s, r->x, r->u, h, NULL, &res, &d) == HQ_OK);
  size_t n = h->n < nmax ? h->n : nmax;
  const double *cb = hq_sim_history_col(h, hq_sim_history_column(h, "beta"));
  const double *cq = hq_sim_history_col(h, hq_sim_history_column(h, "q"));
  for (size_t i = 0; i < n; i++) beta[i] = cb[i], q[i] = cq[i];
  hq_sim_history_free(h);
  hq_sim_free(s);
  return (int)n;
}

static void test_slot(const hq_model *m)
{
  hq_diag d;
  hq_aircraft a0, ak;
  CHECK(hq_aircraft_init(&a0, m, &d) == HQ_OK);
  CHECK_STR(hq_control_law_name(&a0), "mixing");
  const double k = 0.5;
  scaled_params prm = {k};
  hq_control_law *law = hq_control_law_alloc(&scaled_type, &a0, &prm, &d);
  CHECK(law != NULL);
  if (!law) return;
  ak = a0;
  hq_aircraft_set_control_law(&ak, law);
  CHECK_STR(hq_control_law_name(&ak), "scaled-mixing");
  int ie = hq_model_input(m, "elevator"), ia = hq_model_input(m, "aileron"), ir = hq_model_input(m, "rudder");
  int it = hq_model_input(m, "throttle");

  /* the path itself: commands, gains and the settled actuators follow the law */
  double u[HQ_AC_MAX_INPUTS] = {0}, c0[HQ_AC_MAX_EFFECTORS], ck[HQ_AC_MAX_EFFECTORS];
  u[ie] = -2 * DEG, u[ia] = 1 * DEG, u[ir] = 3 * DEG, u[it] = 0.3;
  hq_control_effector_commands(&a0, u, NULL, c0);
  hq_control_effector_commands(&ak, u, NULL, ck);
  for (int e = 0; e < m->neffectors; e++) CHECK_REL(ck[e], k * c0[e], 1e-15, 0);
  double G0[HQ_AC_MAX_EFFECTORS][HQ_AC_MAX_INPUTS], Gk[HQ_AC_MAX_EFFECTORS][HQ_AC_MAX_INPUTS];
  hq_control_gains(&a0, G0);
  hq_control_gains(&ak, Gk);
  int ee = hq_model_effector(m, "elevator");
  CHECK_ABS(G0[ee][ie], 1, 0);
  CHECK_ABS(Gk[ee][ie], k, 0);
  double x[HQ_AC_MAX_STATES] = {0};
  hq_control_settle(&ak, u, x);
  CHECK(ak.effector_state[ee] >= 0);
  CHECK_REL(x[ak.effector_state[ee]], k * -2 * DEG, 1e-15, 0);
  u[ie] = -200 * DEG; /* the stops apply after any law */
  hq_control_effector_commands(&ak, u, NULL, ck);
  CHECK_ABS(ck[ee], m->effectors[ee].min, 0);

  /* trim */
  hq_trim_result r0, rk;
  CHECK(trim(&a0, &r0) == HQ_OK);
  CHECK(trim(&ak, &rk) == HQ_OK);
  CHECK_ABS(rk.x[HQ_X_ALPHA], r0.x[HQ_X_ALPHA], 1e-9);
  CHECK_REL(rk.u[ie], r0.u[ie] / k, 1e-7, 1e-10);
  CHECK_REL(rk.u[it], r0.u[it], 1e-7, 0);     /* the throttle is not the law's */
  CHECK_REL(rk.out.deflection[ee], r0.out.deflection[ee], 1e-7, 1e-10);
  printf("trim: elevator input %.6f deg (mixing) and %.6f deg (x%.1f law); deflection %.6f / %.6f deg\n",
         r0.u[ie] / DEG, rk.u[ie] / DEG, k, r0.out.deflection[ee] / DEG, rk.out.deflection[ee] / DEG);

  /* linearization at the scaled law's own trim: B(k) = k B(mixing) column by column for the
   * surfaces; A unchanged */
  hq_statespace *s0 = linearize(&a0, &rk), *sk = linearize(&ak, &rk);
  if (s0 && sk) {
    long jq = hq_statespace_find(s0, HQ_SS_STATE, "q"), je = hq_statespace_find(s0, HQ_SS_INPUT, "elevator");
    long jr = hq_statespace_find(s0, HQ_SS_INPUT, "rudder"), jb = hq_statespace_find(s0, HQ_SS_STATE, "beta");
    CHECK(jq >= 0 && je >= 0 && jr >= 0 && jb >= 0);
    /* actuator states take the command: the rows of the actuator states carry the law */
    double worst = 0;
    for (size_t i = 0; i < s0->n; i++)
      for (size_t j = 0; j < s0->m; j++) {
        double b0 = s0->B[i * s0->m + j], bk = sk->B[i * sk->m + j];
        int surface = (long)j != it;
        double want = surface ? k * b0 : b0;
        double e = fabs(bk - want) / fmax(fabs(want), 1e-6);
        if (e > worst) worst = e;
      }
    CHECK(worst < 1e-6);
    for (size_t i = 0; i < s0->n * s0->n; i++) CHECK_ABS(sk->A[i], s0->A[i], 1e-9 * fmax(1, fabs(s0->A[i])));
    printf("linearization: B(law) = %.1f B(mixing) for the surfaces, worst relative difference %.2e\n", k, worst);
  }
  hq_statespace_free(s0);
  hq_statespace_free(sk);

  /* simulation: inputs u/k under the law repeat the mixing's run with u */
  enum { NMAX = 1024 };
  static double b0[NMAX], q0[NMAX], bk[NMAX], qk[NMAX];
  int n0 = simulate(&a0, &r0, 2 * DEG, ie, ir, b0, q0, NMAX);
  int nk = simulate(&ak, &rk, 2 * DEG / k, ie, ir, bk, qk, NMAX);
  CHECK(n0 == nk && n0 > 400);
  double worst = 0, peak = 0;
  for (int i = 0; i < n0 && i < nk; i++) {
    worst = fmax(worst, fmax(fabs(bk[i] - b0[i]), fabs(qk[i] - q0[i])));
    peak = fmax(peak, fabs(b0[i]));
  }
  CHECK(peak > 0.1 * DEG);   /* the doublet moved the aircraft */
  CHECK(worst < 1e-7);       /* the trims agree to ~1e-9; the runs follow them */
  printf("simulation: largest beta or q difference %.2e (beta peak %.3f deg)\n", worst, peak / DEG);
  hq_control_law_free(law);
}

static void test_bad_law(const hq_model *m)
{
  hq_diag d;
  hq_aircraft ac;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  scaled_params zero = {0};
  CHECK(hq_control_law_alloc(&scaled_type, &ac, &zero, &d) == NULL);
  CHECK(d.status == HQ_EUSAGE && strstr(d.message, "k must be non-zero"));
  CHECK(hq_control_law_alloc(NULL, &ac, NULL, &d) == NULL);
  CHECK(d.status == HQ_EUSAGE);
  hq_control_law_type no_commands = {"broken", NULL, NULL, NULL};
  CHECK(hq_control_law_alloc(&no_commands, &ac, NULL, &d) == NULL);
  /* the mixing is a type like any other */
  hq_control_law *mix = hq_control_law_alloc(hq_control_mixing, &ac, NULL, &d);
  CHECK(mix != NULL);
  hq_aircraft am = ac;
  hq_aircraft_set_control_law(&am, mix);
  double u[HQ_AC_MAX_INPUTS] = {0}, x[HQ_AC_MAX_STATES] = {0}, xd0[HQ_AC_MAX_STATES], xd1[HQ_AC_MAX_STATES];
  x[HQ_X_VT] = 150, x[HQ_X_ALPHA] = 0.05;
  u[hq_model_input(m, "elevator")] = -3 * DEG, u[hq_model_input(m, "aileron")] = 2 * DEG;
  CHECK(hq_dynamics_eval(&ac, x, u, xd0, NULL) == HQ_OK);
  CHECK(hq_dynamics_eval(&am, x, u, xd1, NULL) == HQ_OK);
  for (int i = 0; i < ac.nx; i++) CHECK(xd0[i] == xd1[i]);
  hq_control_law_free(mix);
  hq_control_law_free(NULL);
}

int main(void)
{
  gsl_set_error_handler_off();
  hq_model *m = load("models/f16/f16.yaml");
  if (!m) CHECK_DONE();
  test_slot(m);
  test_bad_law(m);
  hq_model_free(m);
  CHECK_DONE();
}
