/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The one table of derived outputs: names, units, lookup, values from an evaluation, and that
 * linearization and simulation histories read it (a linear output's C row against the
 * finite difference of hq_output_value; a history column equal to the value at its sample). */
#include <gsl/gsl_errno.h>

#include "check.h"
#include "hqkit/linear/linearize.h"
#include "hqkit/sim.h"
#include "load_model.h"

#define FT 0.3048

static void test_table(void)
{
  for (int k = 0; k < HQ_NOUTPUTS; k++) {
    CHECK(hq_output_find(hq_output_name((hq_output)k)) == k);
    CHECK(strcmp(hq_output_name((hq_output)k), "?") != 0);
  }
  CHECK(hq_output_find("nz") == HQ_OUT_NZ);
  CHECK(hq_output_find("alpha") == -1);   /* a state, not a derived output */
  CHECK(hq_output_find("") == -1);
  CHECK_STR(hq_output_name(HQ_NOUTPUTS), "?");
  CHECK_STR(hq_output_unit(HQ_OUT_GAMMA), "rad");
  CHECK_STR(hq_output_unit(HQ_OUT_NZ), "g");
  CHECK_STR(hq_output_unit(HQ_OUT_QBAR), "Pa");
  char list[256];
  hq_output_list(list, sizeof list);
  CHECK_STR(list, "gamma nz ny nx mach qbar climb_rate thrust track");
  char small[10];
  hq_output_list(small, sizeof small);
  CHECK_STR(small, "gamma nz");
}

static void test_values(const hq_model *m)
{
  hq_diag d;
  hq_aircraft ac;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  double x[HQ_AC_MAX_STATES] = {0}, u[HQ_AC_MAX_INPUTS] = {0}, xd[HQ_AC_MAX_STATES];
  x[HQ_X_VT] = 502 * FT, x[HQ_X_ALPHA] = 0.1, x[HQ_X_THETA] = 0.05, x[HQ_X_PHI] = 0.2, x[HQ_X_ALT] = 1000;
  u[hq_model_input(m, "throttle")] = 0.5;
  hq_control_settle(&ac, u, x);
  hq_outputs y;
  CHECK(hq_dynamics_eval(&ac, x, u, xd, &y) == HQ_OK);
  CHECK(hq_output_value(&ac, HQ_OUT_NZ, &y) == y.nz);
  CHECK(hq_output_value(&ac, HQ_OUT_MACH, &y) == y.air.mach);
  CHECK(hq_output_value(&ac, HQ_OUT_QBAR, &y) == y.air.qbar);
  CHECK_REL(hq_output_value(&ac, HQ_OUT_QBAR, &y), 0.5 * y.air.rho * x[HQ_X_VT] * x[HQ_X_VT], 1e-12, 0);
  CHECK_REL(hq_output_value(&ac, HQ_OUT_CLIMB_RATE, &y), xd[HQ_X_ALT], 1e-15, 0);
  CHECK_REL(sin(hq_output_value(&ac, HQ_OUT_GAMMA, &y)), xd[HQ_X_ALT] / x[HQ_X_VT], 1e-12, 0);
  CHECK(hq_output_value(&ac, HQ_OUT_THRUST, &y) == y.thrust[0]);
  CHECK(y.thrust[0] > 0);

  /* linearization: the C row of each output is the central difference of hq_output_value */
  const char *outs[] = {"nz", "qbar", "mach", "climb_rate", "gamma", "alpha"};
  hq_linearize_options o = {0};
  o.outputs = outs;
  o.n_outputs = sizeof outs / sizeof outs[0];
  hq_statespace *ss = NULL;
  CHECK(hq_linearize(&ac, x, u, &o, &ss, &d) == HQ_OK);
  if (ss) {
    long ja = hq_statespace_find(ss, HQ_SS_STATE, "alpha");
    double h = 1e-5, xp[HQ_AC_MAX_STATES], xm[HQ_AC_MAX_STATES];
    for (size_t k = 0; k + 1 < o.n_outputs; k++) {
      CHECK_STR(ss->y[k].unit, hq_output_unit((hq_output)hq_output_find(outs[k])));
      memcpy(xp, x, sizeof xp);
      memcpy(xm, x, sizeof xm);
      xp[HQ_X_ALPHA] += h, xm[HQ_X_ALPHA] -= h;
      hq_outputs yp, ym;
      CHECK(hq_dynamics_eval(&ac, xp, u, xd, &yp) == HQ_OK);
      CHECK(hq_dynamics_eval(&ac, xm, u, xd, &ym) == HQ_OK);
      hq_output q = (hq_output)hq_output_find(outs[k]);
      double fd = (hq_output_value(&ac, q, &yp) - hq_output_value(&ac, q, &ym)) / (2 * h);
      CHECK_REL(ss->C[k * ss->n + (size_t)ja], fd, 1e-5, 1e-8);
    }
    CHECK_ABS(ss->C[(o.n_outputs - 1) * ss->n + (size_t)ja], 1, 1e-12);  /* a state as output */
    hq_statespace_free(ss);
  }
  const char *bad[] = {"nzz"};
  o.outputs = bad;
  o.n_outputs = 1;
  CHECK(hq_linearize(&ac, x, u, &o, &ss, &d) == HQ_EUSAGE);
  CHECK(strstr(d.message, "gamma nz ny nx mach qbar climb_rate thrust track") != NULL);

  /* simulation history: the table's history outputs are columns, in the table's order */
  hq_sim_options so;
  hq_sim_options_default(&so);
  so.t_end = 0.1;
  so.dt = 0.01;
  hq_sim *s = hq_sim_alloc(&ac, &so, &d);
  CHECK(s != NULL);
  if (!s) return;
  const hq_sim_channel *ch;
  int nch = hq_sim_channels(s, &ch), last = -1;
  for (int k = 0; k < HQ_NOUTPUTS; k++) {
    int found = -1;
    for (int c = 0; c < nch; c++)
      if (strcmp(ch[c].name, hq_output_name((hq_output)k)) == 0) found = c;
    CHECK((found >= 0) == (hq_output_in_history((hq_output)k) != 0));
    if (found >= 0) {
      CHECK(found > last);
      last = found;
    }
  }
  hq_sim_history *hist = hq_sim_history_alloc(s);
  hq_sim_result res;
  CHECK(hq_sim_run(s, x, u, hist, NULL, &res, &d) == HQ_OK);
  CHECK(hist->n > 0);
  CHECK_REL(hq_sim_history_col(hist, hq_sim_history_column(hist, "nz"))[0], y.nz, 1e-15, 0);
  CHECK_REL(hq_sim_history_col(hist, hq_sim_history_column(hist, "thrust"))[0], y.thrust[0], 1e-15, 0);
  hq_sim_history_free(hist);
  hq_sim_free(s);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_table();
  hq_model *m = load("models/f16/f16.yaml");
  if (!m) CHECK_DONE();
  test_values(m);
  hq_model_free(m);
  CHECK_DONE();
}
