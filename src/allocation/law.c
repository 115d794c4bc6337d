/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The allocation law in the control-law slot (allocation.h): virtual commands v = B_in G_in u
 * from the pilot inputs, allocated onto the law's effectors by WLS (or RPI) within each one's
 * stops and rate limit; the other effectors keep the model's mixing. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hqkit/allocation.h"
#include "hqkit/core/util.h"

typedef struct {
  hq_allocation_law_params p;
  int n;                                         /* the law's effectors */
  int in_law[HQ_AC_MAX_EFFECTORS];               /* model effector -> position in the law, or -1 */
  double D[HQ_ALLOC_NAXES][HQ_AC_MAX_INPUTS];    /* v = D u */
  double B[HQ_ALLOC_NAXES * HQ_ALLOC_MAX];       /* 3 x n, row-major */
  double ud[HQ_ALLOC_MAX], wu[HQ_ALLOC_MAX], wv[HQ_ALLOC_NAXES], rate[HQ_ALLOC_MAX];
  double pmin[HQ_ALLOC_MAX], pmax[HQ_ALLOC_MAX];
} law_state;

static void *law_alloc(const hq_aircraft *ac, const void *params, hq_diag *d)
{
  const hq_allocation_law_params *p = params;
  const hq_model *m = ac->model;
  if (!p) { hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation law: no parameters"); return NULL; }
  law_state *s = calloc(1, sizeof *s);
  if (!s) { hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "allocation law: out of memory"); return NULL; }
  s->p = *p;
  int eff[HQ_AC_MAX_EFFECTORS];
  s->n = p->neffectors ? p->neffectors : m->neffectors;
  for (int k = 0; k < m->neffectors; k++) s->in_law[k] = -1;
  if (s->n < 1 || s->n > m->neffectors) {
    hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation law: %d effectors (the model has %d)", s->n, m->neffectors);
    free(s);
    return NULL;
  }
  for (int j = 0; j < s->n; j++) {
    int k = p->neffectors ? p->effector[j] : j;
    if (k < 0 || k >= m->neffectors || s->in_law[k] >= 0) {
      hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation law: effector index %d is %s", k,
                  k < 0 || k >= m->neffectors ? "not one of the model's" : "given twice");
      free(s);
      return NULL;
    }
    s->in_law[k] = j;
    eff[j] = k;
  }
  for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
    double big = 0;
    for (int j = 0; j < s->n; j++) {
      double b = p->B[a][eff[j]];
      if (!isfinite(b)) {
        hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation law: B of '%s' is not finite", m->effectors[eff[j]].name);
        free(s);
        return NULL;
      }
      s->B[a * s->n + j] = b;
      big = fmax(big, fabs(b));
    }
    s->wv[a] = p->wv[a] > 0 ? p->wv[a] : big > 0 ? 1 / big : 1;
    if (!isfinite(s->wv[a]) || p->wv[a] < 0) {
      hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation law: axis weight %d is %g", a, p->wv[a]);
      free(s);
      return NULL;
    }
    /* v = sum over the law's effectors of B_k times the mixing's command of k */
    for (int i = 0; i < m->ninputs; i++) s->D[a][i] = 0;
    for (int j = 0; j < s->n; j++) {
      const hq_effector *e = &m->effectors[eff[j]];
      for (int g = 0; g < e->ninputs; g++) s->D[a][e->input[g]] += p->B[a][eff[j]] * e->gain[g];
    }
  }
  for (int j = 0; j < s->n; j++) {
    const hq_effector *e = &m->effectors[eff[j]];
    s->ud[j] = p->ud[eff[j]];
    s->wu[j] = p->wu[eff[j]] > 0 ? p->wu[eff[j]] : 1;
    s->pmin[j] = e->min, s->pmax[j] = e->max;
    s->rate[j] = e->rate_max;
  }
  /* the problem once with zero inputs: every check of the allocator at alloc time */
  hq_alloc_problem pr = {.m = s->n, .B = s->B, .v = (double[3]){0, 0, 0}, .umin = s->pmin, .umax = s->pmax, .ud = s->ud,
                         .wv = s->wv, .wu = s->wu, .gamma = p->gamma > 0 ? p->gamma : HQ_ALLOCATION_LAW_GAMMA};
  if (p->gamma < 0 || !(p->dt >= 0) || !isfinite(p->dt) || hq_alloc_check(&pr, d)) {
    if (p->gamma < 0 || !(p->dt >= 0) || !isfinite(p->dt))
      hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "allocation law: gamma %g and dt %g s must not be negative", p->gamma, p->dt);
    free(s);
    return NULL;
  }
  return s;
}

static void law_free(void *state) { free(state); }

static void law_commands(const void *state, const hq_aircraft *ac, const double *u, const double *x, double *cmd)
{
  const law_state *s = state;
  const hq_model *m = ac->model;
  const int n = s->n;
  double v[HQ_ALLOC_NAXES], lo[HQ_ALLOC_MAX], hi[HQ_ALLOC_MAX], pos[HQ_ALLOC_MAX], ua[HQ_ALLOC_MAX];
  for (int a = 0; a < HQ_ALLOC_NAXES; a++) {
    double t = 0;
    for (int i = 0; i < m->ninputs; i++) t += s->D[a][i] * u[i];
    v[a] = t;
  }
  /* the box: stops, and the rate over dt from the actuator's position when the state is given */
  int have_pos = x != NULL;
  for (int k = 0; k < m->neffectors; k++) {
    int j = s->in_law[k];
    if (j < 0) { cmd[k] = hq_control_mixing_command(&m->effectors[k], u); continue; }
    int st = ac->effector_state[k];
    pos[j] = x && st >= 0 ? x[st] : NAN;
    lo[j] = s->pmin[j], hi[j] = s->pmax[j];
    if (s->p.dt > 0 && s->rate[j] > 0 && isfinite(pos[j])) {
      double p = hq_clamp(pos[j], s->pmin[j], s->pmax[j]);
      lo[j] = fmax(lo[j], p - s->rate[j] * s->p.dt);
      hi[j] = fmin(hi[j], p + s->rate[j] * s->p.dt);
    }
    have_pos = have_pos && isfinite(pos[j]);
  }
  hq_alloc_problem pr = {.m = n, .B = s->B, .v = v, .umin = lo, .umax = hi, .ud = s->ud, .wv = s->wv, .wu = s->wu,
                         .gamma = s->p.gamma > 0 ? s->p.gamma : HQ_ALLOCATION_LAW_GAMMA};
  hq_status st;
  if (s->p.rpi) st = hq_alloc_rpi(&pr, ua, NULL, NULL);
  else {
    hq_allocator al;
    hq_allocator_init(&al, n, NULL);
    if (have_pos) { /* warm start: the surfaces on a bound of their box start held there */
      signed char ws[HQ_ALLOC_MAX];
      for (int j = 0; j < n; j++) ws[j] = (signed char)(pos[j] >= hi[j] ? 1 : pos[j] <= lo[j] ? -1 : 0);
      hq_allocator_set_start(&al, ws, pos);
    }
    st = hq_alloc_wls(&al, &pr, ua, NULL, NULL);
    if (st == HQ_ENUMERIC) st = HQ_OK; /* the iteration limit: the last feasible iterate */
  }
  for (int k = 0; k < m->neffectors; k++) {
    int j = s->in_law[k];
    if (j >= 0) cmd[k] = st ? NAN : ua[j]; /* only non-finite inputs fail here */
  }
}

static const hq_control_law_type allocation_type = {"allocation", law_alloc, law_free, law_commands};
const hq_control_law_type *const hq_control_allocation = &allocation_type;

hq_status hq_allocation_law_params_init(hq_allocation_law_params *p, const hq_aircraft *ac, const double *x,
                                        const double *u, hq_diag *d)
{
  memset(p, 0, sizeof *p);
  return hq_allocation_effectiveness(ac, x, u, p->B, d);
}
