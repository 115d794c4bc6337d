/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the files of the manoeuvre report share: case labels, the deciding check of a cell, the
 * cells of the other datasets, the datasets' difference in required deflection. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"

int hq_report_surface_deflected(const hq_study *s, int effector)
{
  for (int i = 0; i < s->ncells; i++)
    if (s->cells[i].flown && s->cells[i].result.max_deflection[effector] != 0) return 1;
  return 0;
}

int hq_report_cell_with_dataset(const hq_study *s, int cell, int ds)
{
  const hq_study_cell *c = &s->cells[cell];
  const hq_analysis_point *p = &s->points[c->point];
  for (int i = 0; i < s->ncells; i++) {
    const hq_study_cell *o = &s->cells[i];
    const hq_analysis_point *q = &s->points[o->point];
    if (o->manoeuvre == c->manoeuvre && q->condition == p->condition && q->mass_case == p->mass_case &&
        q->dataset == ds && (q->cg_mac == p->cg_mac || (isnan(q->cg_mac) && isnan(p->cg_mac))))
      return i;
  }
  return -1;
}

const char *hq_report_axis_name(int axis)
{
  static const char *const names[3] = {"Cl", "Cm", "Cn"};
  return axis >= 0 && axis < 3 ? names[axis] : "-";
}

void hq_report_case_label(const hq_analysis *a, const hq_analysis_point *p, char *buf, size_t n)
{
  int k = snprintf(buf, n, "%s, %s", a->conditions[p->condition].label, a->model->mass_cases[p->mass_case].name);
  if (!isnan(p->cg_mac) && k > 0 && (size_t)k < n) snprintf(buf + k, n - (size_t)k, " cg=%.4g", p->cg_mac);
}

int hq_report_deciding_check(const hq_manoeuvre_result *r)
{
  if (r->first_failed >= 0) return r->first_failed;
  int best = -1;
  double worst = INFINITY;
  for (int i = 0; i < r->nchecks; i++) {
    const hq_manoeuvre_check *c = &r->check[i];
    double rel = c->margin / (fabs(c->limit) > 0 ? fabs(c->limit) : 1);
    if (best < 0 || rel < worst) best = i, worst = rel;
  }
  return best;
}

double hq_report_check_value(const hq_manoeuvre_check *c, double v)
{
  return v * hq_manoeuvre_check_scale(c);
}

double hq_report_deflection_difference(double d, double d_ref)
{
  if (!(fabs(d_ref) >= 0.1 / HQ_REPORT_DEG)) return NAN;
  return 100 * (fabs(d) - fabs(d_ref)) / fabs(d_ref);
}
