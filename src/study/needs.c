/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The authority needs of a study: per control and dataset, the largest of the searches' minima
 * over every manoeuvre x condition x mass/CG case, with the case named (spec/method.md section 1:
 * the largest minimum control derivative is the surface's sizing case), and the sizing run, the
 * run at k of that case, flown once more for its time history. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hqkit/study/run.h"

static const char *control_of(const hq_analysis *a, const hq_study_cell *cells, const hq_study_search *q)
{
  return a->manoeuvres[cells[q->cell].manoeuvre].control[q->control];
}

/* The moment a control is for: the pilot's roll, pitch and yaw inputs their axes (Cl, Cm, Cn, as
 * the method sizes Cl_da, Cm_de, Cn_dr); any other control (an effector named) the moment it mostly
 * makes, the largest derivative per unit factor summed over the searches that found one. -1 when
 * none did. */
static int control_axis(const hq_analysis *a, const hq_study_need *n, const hq_study_search *searches, int nsearches,
                        const int *mine)
{
  const hq_manoeuvre_settings *set = &a->manoeuvre_settings;
  if (strcmp(n->control, set->roll) == 0) return 0;
  if (strcmp(n->control, set->pitch) == 0) return 1;
  if (strcmp(n->control, set->yaw) == 0) return 2;
  double sum[3] = {0, 0, 0};
  for (int i = 0; i < nsearches; i++) {
    const hq_authority_result *r = &searches[i].result;
    if (!mine[i] || !searches[i].done || r->verdict != HQ_AUTHORITY_FOUND || !(r->k > 0)) continue;
    for (int k = 0; k < 3; k++)
      if (isfinite(r->derivative[k])) sum[k] += fabs(r->derivative[k]) / r->k;
  }
  int best = -1;
  for (int k = 0; k < 3; k++)
    if (sum[k] > 0 && (best < 0 || sum[k] > sum[best])) best = k;
  return best;
}

static void fill_need(const hq_analysis *a, hq_study_need *n, const hq_study_search *searches, int nsearches,
                      const int *mine)
{
  n->k_case = n->derivative_case = n->deflection_case = n->first_not_met = -1;
  n->axis = control_axis(a, n, searches, nsearches, mine);
  for (int i = 0; i < nsearches; i++) {
    if (!mine[i]) continue;
    const hq_study_search *q = &searches[i];
    n->searches++;
    if (!q->done) { n->failed++; continue; }
    const hq_authority_result *r = &q->result;
    if (r->verdict == HQ_AUTHORITY_NOT_NEEDED) { n->not_needed++; continue; }
    if (r->verdict == HQ_AUTHORITY_NOT_MET) {
      if (n->not_met++ == 0) n->first_not_met = i;
      continue;
    }
    n->found++;
    /* strictly larger: the first of equal needs (in study order) is the case named */
    if (n->k_case < 0 || r->k > searches[n->k_case].result.k) n->k_case = i;
    if (n->axis >= 0 && (n->derivative_case < 0 || fabs(r->derivative[n->axis]) >
                                                      fabs(searches[n->derivative_case].result.derivative[n->axis])))
      n->derivative_case = i;
    if (n->deflection_case < 0 || fabs(r->deflection) > fabs(searches[n->deflection_case].result.deflection))
      n->deflection_case = i;
  }
}

hq_status hq_study_needs(const hq_analysis *a, const hq_analysis_point *points, const hq_study_cell *cells,
                         const hq_study_search *searches, int nsearches, hq_study_need **needs, int *nneeds,
                         hq_diag *d)
{
  *needs = NULL, *nneeds = 0;
  if (!nsearches) return HQ_OK;
  /* control names in order of first appearance among the manoeuvres */
  char names[HQ_ANALYSIS_MAX_MANOEUVRES * HQ_ANALYSIS_MAX_CONTROLS][HQ_NAME_MAX];
  int nnames = 0;
  for (int m = 0; m < a->nmanoeuvres; m++)
    for (int k = 0; k < a->manoeuvres[m].ncontrols; k++) {
      int j = 0;
      while (j < nnames && strcmp(names[j], a->manoeuvres[m].control[k]) != 0) j++;
      if (j == nnames) snprintf(names[nnames++], HQ_NAME_MAX, "%s", a->manoeuvres[m].control[k]);
    }
  *needs = calloc((size_t)(nnames * a->ndatasets) + 1, sizeof **needs);
  int *mine = calloc((size_t)nsearches + 1, sizeof *mine);
  if (!*needs || !mine) {
    free(*needs), free(mine);
    *needs = NULL;
    return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "out of memory");
  }
  for (int c = 0; c < nnames; c++)
    for (int ds = 0; ds < a->ndatasets; ds++) {
      hq_study_need *n = &(*needs)[(*nneeds)++];
      snprintf(n->control, sizeof n->control, "%s", names[c]);
      n->dataset = a->datasets[ds];
      for (int i = 0; i < nsearches; i++)
        mine[i] = points[cells[searches[i].cell].point].dataset == n->dataset &&
                  strcmp(control_of(a, cells, &searches[i]), names[c]) == 0;
      fill_need(a, n, searches, nsearches, mine);
    }
  free(mine);
  return HQ_OK;
}

/* A history column as channel of the sizing run, at HQ_STUDY_SIZING_SAMPLES samples evenly spread
 * over the run (its first and last included). */
static void keep(hq_study_sizing_run *r, const hq_sim_history *h, const char *column, const char *name, double limit)
{
  int col = hq_sim_history_column(h, column), tc = hq_sim_history_column(h, "time");
  if (col < 0 || tc < 0 || h->n < 1 || r->nchannels >= HQ_STUDY_SIZING_CHANNELS) return;
  const double *v = hq_sim_history_col(h, col), *t = hq_sim_history_col(h, tc);
  size_t m = h->n < HQ_STUDY_SIZING_SAMPLES ? h->n : HQ_STUDY_SIZING_SAMPLES;
  int ch = r->nchannels++;
  snprintf(r->name[ch], sizeof r->name[ch], "%s", name);
  r->limit[ch] = limit;
  for (size_t k = 0; k < m; k++) {
    size_t i = m > 1 ? (k * (h->n - 1) + (m - 1) / 2) / (m - 1) : 0;
    r->t[k] = t[i];
    r->v[ch][k] = v[i];
  }
  r->nsamples = (int)m;
}

hq_status hq_study_sizing_run_fly(const hq_analysis *a, const hq_study *s, hq_study_need *n, hq_diag *d)
{
  hq_study_sizing_run *run = &n->run;
  memset(run, 0, sizeof *run);
  if (n->derivative_case < 0) {
    snprintf(run->message, sizeof run->message, "no sizing case: no search found a factor");
    return HQ_OK;
  }
  const hq_study_search *q = &s->searches[n->derivative_case];
  const hq_study_cell *c = &s->cells[q->cell];
  const hq_authority_result *r = &q->result;
  const hq_manoeuvre_type *T = a->manoeuvres[c->manoeuvre].type;
  hq_aircraft ac;
  hq_trim_target tp, t;
  hq_status st = hq_study_point_setup(a, &s->points[c->point], &ac, &tp, d);
  /* the target on the nominal aircraft, as the search takes it */
  if (!st) st = hq_study_manoeuvre_target(a, c->manoeuvre, &ac, &tp, &t, NULL, d);
  for (int i = 0; !st && i < r->neffectors; i++) st = hq_aircraft_set_effectiveness(&ac, r->effector[i], r->k, d);
  if (st) return st;
  /* the search's own run: the same trim (anew from the automatic guess) and the loop signs it used */
  hq_manoeuvre_settings set = a->manoeuvres[c->manoeuvre].settings;
  for (int k = 0; k < r->at_k.nloops; k++)
    if (!set.sign[r->at_k.loop_holds[k]]) set.sign[r->at_k.loop_holds[k]] = r->at_k.loop_sign[k];
  hq_trim_problem *tr = hq_trim_alloc(&ac, &t, d);
  if (!tr) return d->status ? d->status : HQ_ENOMEM;
  hq_trim_result *trim = malloc(sizeof *trim);
  hq_manoeuvre_result *res = malloc(sizeof *res);
  hq_sim_history *h = NULL;
  hq_diag sub;
  hq_diag_clear(&sub);
  if (!trim || !res) { st = hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "out of memory"); goto done; }
  if ((st = hq_trim_solve(tr, NULL, trim, &sub))) {
    if (st == HQ_ENOMEM) { *d = sub; goto done; }
    snprintf(run->message, sizeof run->message, "the sizing trim did not converge again: %.250s", sub.message);
    st = HQ_OK;
    goto done;
  }
  hq_manoeuvre_setup ms = {&ac, trim->x, trim->u, &set};
  if ((st = hq_manoeuvre_fly(T, &ms, res, &h, &sub))) {
    if (st != HQ_EUSAGE) { *d = sub; goto done; }
    snprintf(run->message, sizeof run->message, "cannot be flown: %.280s", sub.message);
    st = HQ_OK;
    goto done;
  }
  run->done = 1;
  if (res->met != r->at_k.met) /* the search's run, reproduced: anything else is a defect */
    snprintf(run->message, sizeof run->message, "the run at k gave another verdict than the search's (please report)");
  else if (res->run.stop != HQ_SIM_COMPLETED)
    snprintf(run->message, sizeof run->message, "%.290s", res->run.reason);
  if (!h) {
    snprintf(run->message, sizeof run->message, "checked from the trim alone: no time history");
    goto done;
  }
  const hq_model *m = a->model;
  for (int i = 0; i < r->neffectors && run->nchannels < HQ_STUDY_SIZING_CHANNELS - 3; i++) {
    const hq_effector *e = &m->effectors[r->effector[i]];
    keep(run, h, e->name, e->name, fmax(fabs(e->min), fabs(e->max)));
  }
  keep(run, h, "phi", "bank phi", NAN);
  keep(run, h, "beta", "sideslip beta", NAN);
  keep(run, h, "gamma", "flight path gamma", NAN);
done:
  hq_sim_history_free(h);
  hq_trim_free(tr);
  free(trim);
  free(res);
  return st;
}
