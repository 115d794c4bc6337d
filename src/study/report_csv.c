/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The CSV files of a study report: the HQ-Level table (hq-levels.csv), one row per point with
 * every criterion's value and Level, and the stall speeds (stall-speeds.csv). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hqkit/study/run.h"
#include "report_internal.h"

static const char *crit_unit[HQ_NCRIT] = {"", "1/(g*s^2)", "", "s", "s", "rad/s", "", ""};

void hq_report_csv_quoted(FILE *f, const char *t)
{
  fputc('"', f);
  for (; *t; t++) {
    if (*t == '"') fputc('"', f);
    fputc(*t == '\n' ? ' ' : *t, f);
  }
  fputc('"', f);
}

hq_status hq_report_write_csv(FILE *f, const hq_report *rep)
{
  const hq_analysis *a = rep->a;
  const hq_study *s = rep->s;
  const hq_model *m = a->model;
  fprintf(f, "id,category,verdict,altitude [m],TAS [m/s],Mach,CAS [m/s],cg [MAC],mass [kg],alpha [deg],theta [deg],"
             "phi [deg],beta [deg]");
  for (int i = 0; i < m->ninputs; i++) fprintf(f, ",%s [%s]", m->inputs[i].name, m->inputs[i].is_throttle ? "" : "deg");
  fprintf(f, ",thrust [N],n_alpha [g/rad]");
  for (int c = 0; c < HQ_NCRIT; c++) {
    if (c == HQ_CRIT_DUTCH_ROLL || c == HQ_CRIT_DUTCH_ROLL_SIM)
      fprintf(f, ",%s wn [rad/s],%s zeta,%s level", hq_crit_names[c], hq_crit_names[c], hq_crit_names[c]);
    else
      fprintf(f, ",%s [%s],%s level", hq_crit_names[c], crit_unit[c], hq_crit_names[c]);
  }
  fprintf(f, ",worst level\n");
  for (int i = 0; i < s->npoints; i++) {
    const hq_point_result *r = &s->results[i];
    fprintf(f, "\"%s\",%s,%s,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g", s->points[i].id, hq_criteria_category_name(r->category),
            r->trimmed ? (r->trim.verdict == HQ_TRIM_ON_LIMIT ? "on limit" : "trimmed") : "not trimmable", r->altitude, r->vt,
            r->mach, r->cas, r->cg_mac, r->mass);
    if (r->trimmed) {
      fprintf(f, ",%.6g,%.6g,%.6g,%.6g", r->trim.x[1] * HQ_REPORT_DEG, r->trim.x[4] * HQ_REPORT_DEG,
              r->trim.x[3] * HQ_REPORT_DEG, r->trim.x[2] * HQ_REPORT_DEG);
      for (int k = 0; k < m->ninputs; k++)
        fprintf(f, ",%.6g", r->trim.u[k] * (m->inputs[k].is_throttle ? 1 : HQ_REPORT_DEG));
      fprintf(f, ",%.6g", hq_report_thrust(m, r));
    } else {
      fprintf(f, ",,,,,");
      for (int k = 0; k < m->ninputs; k++) fprintf(f, ",");
    }
    if (r->linearized) fprintf(f, ",%.6g", r->n_alpha);
    else fprintf(f, ",");
    for (int c = 0; c < HQ_NCRIT; c++) {
      const hq_level_result *l = &r->crit[c];
      if (c == HQ_CRIT_DUTCH_ROLL || c == HQ_CRIT_DUTCH_ROLL_SIM) {
        if (r->has[c]) fprintf(f, ",%.6g,%.6g,%d", l->term[1].value, l->term[0].value, l->level);
        else fprintf(f, ",,,");
      } else if (r->has[c]) {
        if (!isfinite(l->value)) fprintf(f, ",,%d", l->level);
        else fprintf(f, ",%.6g,%d", l->value, l->level);
      } else fprintf(f, ",,");
    }
    if (r->worst_level) fprintf(f, ",%d\n", r->worst_level);
    else fprintf(f, ",\n");
  }
  return HQ_OK;
}

hq_status hq_report_write_stall_csv(FILE *f, const hq_report *rep)
{
  const hq_analysis *a = rep->a;
  const hq_study *s = rep->s;
  const hq_model *m = a->model;
  fprintf(f, "configuration,mass case,dataset,cg [MAC],");
  for (int k = 0; k < m->nconfig; k++) fprintf(f, "%s [%s],", m->config[k].name, m->config[k].unit);
  fprintf(f, "altitude [m],found,TAS [m/s],TAS not trimmable [m/s],CAS [m/s],EAS [m/s],alpha [deg],pitch input,"
             "pitch input [deg],throttle,thrust [N],on limit,limit\n");
  for (int i = 0; i < s->nstall; i++) {
    const hq_study_stall *c = &s->stall[i];
    fprintf(f, "\"%s\",%s,%s,", c->label, m->mass_cases[c->mass_case].name, m->datasets[c->dataset].name);
    if (!isnan(c->cg_mac)) fprintf(f, "%.6g", c->cg_mac);
    fprintf(f, ",");
    for (int k = 0; k < m->nconfig; k++)
      fprintf(f, "%.6g,", c->config[k] * (strcmp(m->config[k].unit, "deg") == 0 ? HQ_REPORT_DEG : 1));
    fprintf(f, "%.6g,%d,", c->altitude, c->found);
    if (c->found)
      fprintf(f, "%.6g,%.6g,%.6g,%.6g,%.6g,%s,%.6g,%.6g,%.6g,", c->speed, c->speed_fail, c->cas, c->eas,
              c->alpha * HQ_REPORT_DEG, c->pitch_name, c->pitch_input * HQ_REPORT_DEG, c->throttle, c->thrust);
    else
      fprintf(f, ",,,,,,,,,");
    hq_report_csv_quoted(f, c->on_limit);
    fputc(',', f);
    hq_report_csv_quoted(f, c->reason);
    fputc('\n', f);
  }
  return HQ_OK;
}
