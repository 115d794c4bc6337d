/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A study over every point of an analysis, on one or several threads. Each point is
 * independent and writes only its own result slot, so the results (and the reports made
 * from them) are the same bytes whatever the thread count. */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "hqkit/study/run.h"

typedef struct {
  const hq_analysis *a;
  hq_study *s;
  hq_point_options opt;
  int first, stride;
  hq_status status;
  hq_diag d;
} worker;

static void *run_worker(void *arg)
{
  worker *w = arg;
  int nwork = w->s->npoints + w->s->nstall; /* the points, then the stall searches */
  for (int i = w->first; i < nwork && !w->status; i += w->stride) {
    if (i >= w->s->npoints) {
      w->status = hq_study_stall_run(w->a, &w->s->stall[i - w->s->npoints], &w->d);
      continue;
    }
    const hq_analysis_point *p = &w->s->points[i];
    hq_aircraft ac;
    hq_trim_target t;
    hq_point_options opt = w->opt;
    opt.category = p->category;
    hq_condition c;
    hq_point_condition(w->a, p, &c);
    if ((w->status = hq_condition_apply(w->a->model, &c, &ac, &t, &w->d))) break;
    w->status = hq_point_evaluate(&ac, &t, &opt, &w->s->results[i], &w->d);
  }
  return NULL;
}

hq_status hq_study_run(const hq_analysis *a, int nthreads, hq_study *s, hq_diag *d)
{
  memset(s, 0, sizeof *s);
  hq_status st = hq_analysis_points(a, &s->points, &s->npoints, d);
  if (st) return st;
  s->results = calloc((size_t)s->npoints + 1, sizeof *s->results);
  if (!s->results) return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "out of memory");
  if ((st = hq_study_stall_cases(a, s, d))) return st;
  if (nthreads < 1) nthreads = 1;
  if (nthreads > 64) nthreads = 64;
  worker w[64];
  pthread_t th[64];
  hq_point_options opt;
  memset(&opt, 0, sizeof opt);
  opt.cls = a->cls;
  opt.dutch_roll = a->dutch_roll;
  if (a->trim_inputs_given) {
    snprintf(opt.axis_input[HQ_TRIM_PITCH], sizeof opt.axis_input[0], "%s", a->trim_pitch);
    snprintf(opt.axis_input[HQ_TRIM_ROLL], sizeof opt.axis_input[0], "%s", a->trim_roll);
    snprintf(opt.axis_input[HQ_TRIM_YAW], sizeof opt.axis_input[0], "%s", a->trim_yaw);
  }
  struct timespec t0, t1;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  int started = 0;
  for (int k = 0; k < nthreads; k++) {
    w[k] = (worker){.a = a, .s = s, .opt = opt, .first = k, .stride = nthreads};
    hq_diag_clear(&w[k].d);
    if (nthreads == 1) run_worker(&w[k]);
    else if (pthread_create(&th[k], NULL, run_worker, &w[k]) == 0) started++;
    else { w[k].status = hq_diag_set(&w[k].d, HQ_EINTERNAL, NULL, 0, 0, "cannot start a thread"); break; }
  }
  for (int k = 0; k < started; k++) pthread_join(th[k], NULL);
  clock_gettime(CLOCK_MONOTONIC, &t1);
  s->seconds = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
  for (int k = 0; k < nthreads; k++) /* the first failure in thread order */
    if (w[k].status) { *d = w[k].d; return w[k].status; }
  return HQ_OK;
}

void hq_study_free(hq_study *s)
{
  free(s->points);
  free(s->results);
  free(s->stall);
  memset(s, 0, sizeof *s);
}

void hq_study_summarize(const hq_study *s, hq_study_summary *sum)
{
  memset(sum, 0, sizeof *sum);
  sum->points = s->npoints;
  for (int i = 0; i < s->npoints; i++) {
    const hq_point_result *r = &s->results[i];
    if (!r->trimmed) continue;
    sum->trimmed++;
    if (r->worst_level >= 0 && r->worst_level <= 4) sum->by_worst_level[r->worst_level]++;
  }
}
