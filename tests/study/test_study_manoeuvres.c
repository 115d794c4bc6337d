/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Manoeuvres and authority searches as steps of a study (tests/study/data/manoeuvres_small.yaml):
 * the settings read with their units, the cells and searches in their fixed order, a point that
 * cannot trim a row saying so, the needs with the sizing case named and its run reproduced from
 * the search's, and the same results on one thread and two. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <string.h>

#include "check.h"
#include "hqkit/study/run.h"

#define DEG (M_PI / 180.0)

static int same_results(const hq_study *x, const hq_study *y)
{
  if (x->ncells != y->ncells || x->nsearches != y->nsearches || x->nneeds != y->nneeds) return 0;
  for (int i = 0; i < x->ncells; i++)
    if (memcmp(&x->cells[i].result, &y->cells[i].result, sizeof x->cells[i].result) != 0 ||
        strcmp(x->cells[i].message, y->cells[i].message) != 0)
      return 0;
  for (int i = 0; i < x->nsearches; i++)
    if (x->searches[i].result.k != y->searches[i].result.k && !(isnan(x->searches[i].result.k) && isnan(y->searches[i].result.k)))
      return 0;
  for (int i = 0; i < x->nneeds; i++)
    if (memcmp(x->needs[i].run.v, y->needs[i].run.v, sizeof x->needs[i].run.v) != 0) return 0;
  return 1;
}

int main(void)
{
  gsl_set_error_handler_off();
  hq_diag d;
  hq_analysis *a = hq_analysis_load("tests/study/data/manoeuvres_small.yaml", &d);
  CHECK(a != NULL);
  if (!a) { fprintf(stderr, "%s:%d:%d %s\n", d.file, d.line, d.column, d.message); CHECK_DONE(); }
  /* the settings, in SI: 5000 deg/rad is 87.27 rad/rad; engine 2 is index 1 */
  const hq_manoeuvre_settings *st = &a->manoeuvre_settings;
  CHECK_REL(st->gains.kp_bank, 5000 * DEG, 1e-12, 0);
  CHECK_REL(st->gains.kd_sideslip, 5000 * DEG, 1e-12, 0);
  CHECK_REL(st->kd_speed, 0.2, 1e-12, 0);
  CHECK(st->settle == 15 && st->failed_engine == 1 && a->authority.k_max == 4 && a->authority.tol == 0.02);
  CHECK(a->nmanoeuvres == 3 && a->manoeuvres[1].ncontrols == 1 && strcmp(a->manoeuvres[1].control[0], "rudder") == 0);
  CHECK(a->manoeuvres[2].nconditions == 1 && a->manoeuvres[2].conditions[0] == 0);

  hq_study s1, s2;
  CHECK(hq_study_run(a, 1, &s1, &d) == HQ_OK);
  /* 2 conditions x 2 datasets; bank-to-bank only at the first condition */
  CHECK(s1.npoints == 4 && s1.ncells == 4 * 2 + 2 && s1.nsearches == 4 * 2);
  CHECK(s1.cells[0].point == 0 && s1.cells[0].manoeuvre == 0 && s1.cells[2].manoeuvre == 2);
  /* M 0.30 MTOW trims and flies; M 0.10 cannot trim: rows saying so, and searches not met with the reason */
  for (int i = 0; i < s1.ncells; i++) {
    const hq_study_cell *c = &s1.cells[i];
    int slow = s1.points[c->point].condition == 1;
    CHECK(c->flown == !slow);
    if (slow) CHECK(strstr(c->message, "not trimmable") != NULL);
  }
  const hq_study_cell *tm = &s1.cells[0];
  CHECK(tm->result.met && tm->result.nchecks == 1);   /* the trim margin at M 0.3 */
  const hq_study_search *q = &s1.searches[0];
  CHECK(q->done && q->result.verdict == HQ_AUTHORITY_FOUND && q->result.k > 0.1 && q->result.k < 1);
  /* at k the pitch surfaces trim just inside the 20 deg margin */
  CHECK(fabs(q->result.deflection) <= 20 * DEG && fabs(q->result.deflection) > 19 * DEG);
  for (int i = 0; i < s1.nsearches; i++)
    if (s1.points[s1.cells[s1.searches[i].cell].point].condition == 1)
      CHECK(s1.searches[i].done && s1.searches[i].result.verdict == HQ_AUTHORITY_NOT_MET &&
            strstr(s1.searches[i].result.reason, "not trimmable") != NULL);
  /* needs: elevator and rudder x 2 datasets, each with its sizing case on its own axis and a run */
  CHECK(s1.nneeds == 4 && strcmp(s1.needs[0].control, "elevator") == 0 && s1.needs[0].axis == 1);
  CHECK(strcmp(s1.needs[2].control, "rudder") == 0 && s1.needs[2].axis == 2);
  for (int i = 0; i < s1.nneeds; i++) {
    const hq_study_need *n = &s1.needs[i];
    CHECK(n->searches == 2 && n->found == 1 && n->not_met == 1 && n->derivative_case >= 0 && n->first_not_met >= 0);
    CHECK(n->run.done && strstr(n->run.message, "another verdict") == NULL);
  }
  const hq_study_need *rud = &s1.needs[2];
  CHECK(rud->run.nsamples > 100 && rud->run.nchannels == 2 + 3);   /* two rudders, bank, sideslip, path */
  CHECK(strcmp(rud->run.name[0], "rudder_left") == 0 && rud->run.limit[0] == 25 * DEG);
  /* the sizing run is the search's run at k: its rudder reaches the search's deflection */
  double big = 0;
  for (int k = 0; k < rud->run.nsamples; k++) big = fmax(big, fabs(rud->run.v[0][k]));
  CHECK_ABS(big, fabs(s1.searches[rud->derivative_case].result.deflection), 0.5 * DEG);
  /* the calibrated dataset needs more elevator (its effectiveness is lower at these alphas) */
  CHECK(s1.searches[s1.needs[1].k_case].result.k > s1.searches[s1.needs[0].k_case].result.k);

  CHECK(hq_study_run(a, 2, &s2, &d) == HQ_OK);
  CHECK(same_results(&s1, &s2));
  hq_study_free(&s1);
  hq_study_free(&s2);
  hq_analysis_free(a);
  CHECK_DONE();
}
