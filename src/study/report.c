/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The HQ-Level table of a study as Markdown, CSV and JSON. Fixed number formats, points in
 * study order: the same results always give the same bytes. */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "hqkit/core/atomic_file.h"
#include "hqkit/study/run.h"
#include "report_internal.h"

#define DEG (180.0 / M_PI)

static const char *crit_unit[HQ_NCRIT] = {"", "1/(g*s^2)", "", "s", "s", "rad/s", "", ""};
static const char *crit_label[HQ_NCRIT] = {"SP zeta", "CAP", "phugoid zeta", "roll tau_R", "spiral T2",
                                           "roll-spiral zeta*wn", "DR (linear)", "DR (nonlinear)"};

static const char *level_text(int level)
{
  static const char *t[] = {"-", "1", "2", "3", "4"};
  return level >= 0 && level <= 4 ? t[level] : "?";
}

/* index of the pitch input used by the trim (for the table's column) */
static int pitch_input(const hq_model *m, const hq_point_result *r)
{
  for (int k = 0; k < r->trim.nunknowns; k++) {
    int i = hq_model_input(m, r->trim.unknown[k].name);
    if (i >= 0 && !m->inputs[i].is_throttle && strcmp(r->trim.unknown[k].name, "aileron") != 0 &&
        strcmp(r->trim.unknown[k].name, "rudder") != 0)
      return i;
  }
  return -1;
}

static double throttle_of(const hq_model *m, const hq_point_result *r)
{
  for (int i = 0; i < m->ninputs; i++)
    if (m->inputs[i].is_throttle) return r->trim.u[i];
  return NAN;
}

/* Trimmed thrust of all engines, N (the model's thrust at the trimmed throttle and air data). */
static double thrust_of(const hq_model *m, const hq_point_result *r)
{
  double t = 0;
  for (int e = 0; e < m->nengines; e++) t += r->trim.out.thrust[e];
  return t;
}

/* The value shown for a criterion in the table cell. */
static void crit_cell(const hq_point_result *r, int c, char *buf, size_t n)
{
  if (!r->has[c]) { snprintf(buf, n, "-"); return; }
  const hq_level_result *l = &r->crit[c];
  if (c == HQ_CRIT_DUTCH_ROLL || c == HQ_CRIT_DUTCH_ROLL_SIM) {
    double wn = NAN, zeta = NAN;
    for (int k = 0; k < l->nterms; k++) {
      if (strncmp(l->term[k].name, "wn", 2) == 0) wn = l->term[k].value;
      if (strncmp(l->term[k].name, "zeta_d", 6) == 0 && strchr(l->term[k].name, '*') == NULL) zeta = l->term[k].value;
    }
    int k = snprintf(buf, n, "%.3f / %.3f (L%s)", wn, zeta, level_text(l->level));
    /* a nonlinear run that departed or did not decay cleanly says so next to its numbers */
    if (c == HQ_CRIT_DUTCH_ROLL_SIM && strcmp(r->dutch_sim.verdict, "ok") != 0 && k > 0 && (size_t)k < n)
      snprintf(buf + k, n - (size_t)k, "; %.500s", r->dutch_sim.verdict);
  } else if (c == HQ_CRIT_SPIRAL && !isfinite(l->value))
    snprintf(buf, n, "stable (L%s)", level_text(l->level));
  else
    snprintf(buf, n, "%.4g (L%s)", l->value, level_text(l->level));
}

/* One table, written as Markdown or HTML: the header, then a row of cells per point. */
#define NCELL 20
#define CELLW 640
typedef struct { int n; char cell[NCELL][CELLW]; } row;

static void emit(FILE *f, int html, const row *r, int header)
{
  if (html) {
    fputs("<tr>", f);
    for (int k = 0; k < r->n; k++) {
      fputs(header ? "<th>" : "<td>", f);
      for (const char *c = r->cell[k]; *c; c++) {
        if (*c == '<') fputs("&lt;", f);
        else if (*c == '>') fputs("&gt;", f);
        else if (*c == '&') fputs("&amp;", f);
        else fputc(*c, f);
      }
      fputs(header ? "</th>" : "</td>", f);
    }
    fputs("</tr>\n", f);
    return;
  }
  fputs("|", f);
  for (int k = 0; k < r->n; k++) fprintf(f, " %s |", r->cell[k]);
  fputs("\n", f);
  if (header) {
    fputs("|", f);
    for (int k = 0; k < r->n; k++) fputs("---|", f);
    fputs("\n", f);
  }
}

static void add(row *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void add(row *r, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(r->cell[r->n++], CELLW, fmt, ap);
  va_end(ap);
}

static void write_table(FILE *f, const hq_analysis *a, const hq_study *s, int html)
{
  const hq_model *m = a->model;
  row h = {0};
  add(&h, "point");
  add(&h, "cat");
  add(&h, "trim");
  add(&h, "alpha (deg)");
  add(&h, "throttle");
  add(&h, "thrust (kN)");
  add(&h, "pitch input (deg)");
  for (int c = 0; c < HQ_NCRIT; c++)
    if (c != HQ_CRIT_DUTCH_ROLL_SIM || a->dutch_roll.enabled) add(&h, "%s", crit_label[c]);
  if (a->dutch_roll.enabled) add(&h, "DR nonlinear - linear (d wn / d zeta)");
  add(&h, "worst");
  if (html) fputs("<table>\n", f);
  emit(f, html, &h, 1);
  for (int i = 0; i < s->npoints; i++) {
    const hq_point_result *r = &s->results[i];
    row w = {0};
    add(&w, "%s", s->points[i].id);
    add(&w, "%s", hq_criteria_category_name(r->category));
    if (!r->trimmed) {
      add(&w, html ? "not trimmable: %.600s" : "**not trimmable**: %.600s", r->message);
      while (w.n < h.n) add(&w, " ");
      emit(f, html, &w, 0);
      continue;
    }
    int pi = pitch_input(m, r);
    add(&w, "%s", r->trim.verdict == HQ_TRIM_ON_LIMIT ? "on limit" : "trimmed");
    add(&w, "%.3f", r->trim.x[1] * DEG);
    add(&w, "%.4f", throttle_of(m, r));
    add(&w, "%.2f", thrust_of(m, r) / 1000);
    if (pi >= 0) add(&w, "%.3f", r->trim.u[pi] * DEG);
    else add(&w, "-");
    for (int c = 0; c < HQ_NCRIT; c++) {
      if (c == HQ_CRIT_DUTCH_ROLL_SIM && !a->dutch_roll.enabled) continue;
      crit_cell(r, c, w.cell[w.n], CELLW);
      if (c == HQ_CRIT_DUTCH_ROLL_SIM && !r->has[c] && r->dutch_sim.done)
        snprintf(w.cell[w.n], CELLW, "%.600s", r->dutch_sim.verdict);
      w.n++;
    }
    if (a->dutch_roll.enabled) {
      const hq_mode *dr = NULL;
      for (int k = 0; k < r->nmodes; k++)
        if (r->modes[k].kind == HQ_MODE_DUTCH_ROLL) { dr = &r->modes[k]; break; }
      if (dr && r->dutch_sim.ok)
        add(&w, "%+.3f / %+.4f (%+.1f %% / %+.1f %%)", r->dutch_sim.wn - dr->wn, r->dutch_sim.zeta - dr->zeta,
            100 * (r->dutch_sim.wn / dr->wn - 1), 100 * (r->dutch_sim.zeta / dr->zeta - 1));
      else add(&w, "-");
    }
    add(&w, "%s", r->worst_level ? level_text(r->worst_level) : "-");
    emit(f, html, &w, 0);
  }
  if (html) fputs("</table>\n", f);
}

static void write_intro(FILE *f, const hq_analysis *a, const hq_study *s, int html)
{
  const hq_model *m = a->model;
  const char *p0 = html ? "<p>" : "", *p1 = html ? "</p>\n" : "\n\n";
  if (a->description[0]) fprintf(f, "%s%s%s", p0, a->description, p1);
  fprintf(f, "%sModel %s (%s), Class %s; MIL-F-8785C criteria (bare airframe, controls fixed, linear model with "
             "actuators bypassed and engines steady). %d points. Regenerate with hqkit run %s.%s",
          p0, m->name, m->description, hq_criteria_class_name(a->cls), s->npoints, a->path, p1);
  fprintf(f, "%sDutch roll cells: wn (rad/s) / zeta (Level). L4 = worse than Level 3. - = not applicable (mode not "
             "present or not evaluated). Throttle: the trimmed setting of the throttle input; thrust: all engines at "
             "that setting, kN.%s", p0, p1);
}

static void heading(FILE *f, int html, const char *text)
{
  if (html) fprintf(f, "<h2>%s</h2>\n", text);
  else fprintf(f, "\n## %s\n\n", text);
}

static void paragraph(FILE *f, int html, const char *text)
{
  if (html) fprintf(f, "<p>%s</p>\n", text);
  else fprintf(f, "%s\n\n", text);
}

/* decimals of a published number from its rounding (half a unit of the last digit) */
static int printed_decimals(double tol)
{
  long dec = tol > 0 ? lround(-log10(2 * tol)) : 0;
  return dec < 0 ? 0 : dec > 9 ? 9 : (int)dec;
}

static int any_published(const hq_analysis *a)
{
  for (int c = 0; c < a->nconditions; c++)
    if (!isnan(a->conditions[c].published.tas) || !isnan(a->conditions[c].published.density)) return 1;
  return 0;
}

/* The flight conditions as flown (speed from Mach with the model's atmosphere, density and
 * Reynolds number from ISA) beside the published values, flagged where they differ by more than
 * the rounding of the printed number. */
static void write_conditions(FILE *f, const hq_analysis *a, int html)
{
  if (!any_published(a)) return;
  const hq_model *m = a->model;
  heading(f, html, "Flight conditions: as flown and as published");
  row h = {0};
  add(&h, "condition");
  add(&h, "altitude (m)");
  add(&h, "Mach");
  add(&h, "TAS flown (m/s)");
  add(&h, "TAS published (m/s)");
  add(&h, "rho ISA (kg/m^3)");
  add(&h, "rho published (kg/m^3)");
  add(&h, "Re_c ISA (1e7)");
  add(&h, "agreement");
  if (html) fputs("<table>\n", f);
  emit(f, html, &h, 1);
  int flagged = 0;
  for (int c = 0; c < a->nconditions; c++) {
    const hq_analysis_condition *cd = &a->conditions[c];
    hq_condition fc;
    hq_trim_target t;
    hq_atmos_state isa;
    hq_air air;
    hq_analysis_condition_flight(m, cd, &fc);
    if (hq_condition_target(m, &fc, &t, NULL) || hq_atmos_isa(cd->altitude, 0, &isa, NULL) ||
        hq_air_data(m, t.vt, 0, 0, cd->altitude, 0, 0, 0, &air, NULL))
      continue;
    const hq_analysis_published *pb = &cd->published;
    row w = {0};
    add(&w, "%s", cd->label);
    add(&w, "%.0f", cd->altitude);
    add(&w, "%.3f", air.mach);
    add(&w, "%.2f", t.vt);
    if (!isnan(pb->tas)) add(&w, "%.*f", printed_decimals(pb->tol_tas), pb->tas);
    else add(&w, "-");
    add(&w, "%.4f", isa.rho);
    if (!isnan(pb->density)) add(&w, "%.*f", printed_decimals(pb->tol_density), pb->density);
    else add(&w, "-");
    add(&w, "%.2f", isa.rho * t.vt * m->c / isa.mu / 1e7);
    char note[CELLW] = "";
    int n = 0;
    if (!isnan(pb->tas) && fabs(t.vt - pb->tas) > pb->tol_tas * (1 + 1e-9))
      n += snprintf(note + n, sizeof note - (size_t)n, "TAS differs by %+.2f m/s (%+.2f %%); ", t.vt - pb->tas,
                    100 * (t.vt / pb->tas - 1));
    if (!isnan(pb->density) && fabs(isa.rho - pb->density) > pb->tol_density * (1 + 1e-9))
      n += snprintf(note + n, sizeof note - (size_t)n, "rho differs by %+.4f kg/m^3 (%+.2f %%); ", isa.rho - pb->density,
                    100 * (isa.rho / pb->density - 1));
    if (n) { note[n - 2] = 0; flagged++; }
    if (isnan(pb->tas) && isnan(pb->density)) add(&w, "nothing published");
    else add(&w, "%s", n ? note : "within the printed rounding");
    emit(f, html, &w, 0);
  }
  if (html) fputs("</table>\n", f);
  char text[300];
  snprintf(text, sizeof text, "%d of %d conditions differ from the published values by more than the rounding of the "
           "printed number (half a unit of its last digit).", flagged, a->nconditions);
  paragraph(f, html, text);
}

static int dr_level(const hq_point_result *r, int c) { return r->has[c] ? r->crit[c].level : 0; }

/* The Dutch-roll Levels of every point beside the Level a source publishes for its condition. */
static void write_published_levels(FILE *f, const hq_analysis *a, const hq_study *s, int html)
{
  int any = 0;
  for (int c = 0; c < a->nconditions; c++) any |= a->conditions[c].published.dutch_roll_level != 0;
  if (!any) return;
  heading(f, html, "Dutch roll: this study against the published Levels");
  row h = {0};
  add(&h, "point");
  add(&h, "cat");
  add(&h, "published Level");
  add(&h, "DR linear: wn / zeta (Level)");
  if (a->dutch_roll.enabled) add(&h, "DR nonlinear: wn / zeta (Level)");
  add(&h, "agreement");
  if (html) fputs("<table>\n", f);
  emit(f, html, &h, 1);
  int same[2] = {0, 0}, total = 0;
  for (int i = 0; i < s->npoints; i++) {
    const hq_analysis_condition *cd = &a->conditions[s->points[i].condition];
    const hq_point_result *r = &s->results[i];
    if (!cd->published.dutch_roll_level) continue;
    row w = {0};
    add(&w, "%s", s->points[i].id);
    add(&w, "%s", hq_criteria_category_name(r->category));
    add(&w, "%d", cd->published.dutch_roll_level);
    crit_cell(r, HQ_CRIT_DUTCH_ROLL, w.cell[w.n++], CELLW);
    if (a->dutch_roll.enabled) {
      crit_cell(r, HQ_CRIT_DUTCH_ROLL_SIM, w.cell[w.n], CELLW);
      if (!r->has[HQ_CRIT_DUTCH_ROLL_SIM] && r->dutch_sim.done) snprintf(w.cell[w.n], CELLW, "%.600s", r->dutch_sim.verdict);
      w.n++;
    }
    int pl = cd->published.dutch_roll_level, n = 0;
    char note[CELLW];
    for (int pass = 0; pass < 1 + a->dutch_roll.enabled; pass++) {
      int l = dr_level(r, pass ? HQ_CRIT_DUTCH_ROLL_SIM : HQ_CRIT_DUTCH_ROLL);
      const char *what = pass ? "nonlinear" : "linear";
      if (pass == 0) { total++; same[0] += l == pl; }
      else same[1] += l == pl;
      if (!l) n += snprintf(note + n, sizeof note - (size_t)n, "%s: no Level; ", what);
      else if (l == pl) n += snprintf(note + n, sizeof note - (size_t)n, "%s: same; ", what);
      else n += snprintf(note + n, sizeof note - (size_t)n, "%s: %d %s; ", what, abs(l - pl), l > pl ? "worse" : "better");
    }
    note[n - 2] = 0;
    add(&w, "%s", note);
    emit(f, html, &w, 0);
  }
  if (html) fputs("</table>\n", f);
  char text[600];
  const char *src = "";
  for (int c = 0; c < a->nconditions && !src[0]; c++) src = a->conditions[c].published.source;
  int k = snprintf(text, sizeof text, "Same Level as published: linear model %d of %d points", same[0], total);
  if (a->dutch_roll.enabled) k += snprintf(text + k, sizeof text - (size_t)k, ", nonlinear run %d of %d", same[1], total);
  snprintf(text + k, sizeof text - (size_t)k, ". Published: %s.", src[0] ? src : "see the analysis file");
  paragraph(f, html, text);
}

/* The lowest trimmable speed per configuration (analysis key stall_speed). */
static void write_stall(FILE *f, const hq_analysis *a, const hq_study *s, int html)
{
  if (!a->stall.enabled) return;
  heading(f, html, "Lowest trimmable speed");
  char text[400];
  snprintf(text, sizeof text, "Level flight at %.0f m, all engines; searched down from the slowest speed the study flies "
           "in each configuration to a bracket of %.3g m/s. The limit is the trim that fails just below (method.md: "
           "the stall speed of a pitch-break-limited wing is the lowest trimmable speed).", a->stall.altitude, a->stall.tolerance);
  paragraph(f, html, text);
  row h = {0};
  add(&h, "configuration");
  add(&h, "TAS (m/s)");
  add(&h, "EAS (m/s)");
  add(&h, "alpha (deg)");
  add(&h, "pitch input (deg)");
  add(&h, "throttle");
  add(&h, "thrust (kN)");
  add(&h, "on a limit");
  add(&h, "limited by (the trim just below)");
  if (html) fputs("<table>\n", f);
  emit(f, html, &h, 1);
  for (int k = 0; k < s->nstall; k++) {
    const hq_study_stall *c = &s->stall[k];
    row w = {0};
    add(&w, "%s", c->label);
    if (!c->found) {
      add(&w, html ? "not found: %.600s" : "**not found**: %.600s", c->reason);
      while (w.n < h.n) add(&w, " ");
      emit(f, html, &w, 0);
      continue;
    }
    add(&w, "%.2f", c->speed);
    add(&w, "%.2f", c->eas);
    add(&w, "%.2f", c->alpha * DEG);
    if (c->pitch_name[0]) add(&w, "%s %.2f", c->pitch_name, c->pitch_input * DEG);
    else add(&w, "-");
    add(&w, "%.4f", c->throttle);
    add(&w, "%.1f", c->thrust / 1000);
    add(&w, "%s", c->on_limit[0] ? c->on_limit : "none");
    add(&w, "%s", c->reason);
    emit(f, html, &w, 0);
  }
  if (html) fputs("</table>\n", f);
}

static void csv_quoted(FILE *f, const char *t)
{
  fputc('"', f);
  for (; *t; t++) {
    if (*t == '"') fputc('"', f);
    fputc(*t, f);
  }
  fputc('"', f);
}

static hq_status write_stall_csv(FILE *f, const hq_analysis *a, const hq_study *s)
{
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
    for (int k = 0; k < m->nconfig; k++) fprintf(f, "%.6g,", c->config[k] * (strcmp(m->config[k].unit, "deg") == 0 ? DEG : 1));
    fprintf(f, "%.6g,%d,", c->altitude, c->found);
    if (c->found)
      fprintf(f, "%.6g,%.6g,%.6g,%.6g,%.6g,%s,%.6g,%.6g,%.6g,", c->speed, c->speed_fail, c->cas, c->eas, c->alpha * DEG,
              c->pitch_name, c->pitch_input * DEG, c->throttle, c->thrust);
    else
      fprintf(f, ",,,,,,,,,");
    csv_quoted(f, c->on_limit);
    fputc(',', f);
    csv_quoted(f, c->reason);
    fputc('\n', f);
  }
  return HQ_OK;
}


static void write_sources(FILE *f, const hq_study *s, int html)
{
  fprintf(f, html ? "<p>Sources: " : "\nSources: ");
  for (int c = 0; c < HQ_NCRIT; c++)
    for (int i = 0; i < s->npoints; i++)
      if (s->results[i].has[c]) { fprintf(f, "%s: %s. ", crit_label[c], s->results[i].crit[c].source); break; }
  fprintf(f, html ? "</p>\n" : "\n");
}

/* The figures of the report: file name, caption, and the SVG made in memory. */
typedef struct { char file[64]; char caption[200]; char *svg; size_t len; } figure;
#define MAXFIG (6 + HQ_ANALYSIS_MAX_LIST)
typedef struct { int n; figure fig[MAXFIG]; } figures;

/* kind: 0 plan view, 1 Dutch-roll chart (arg = category), 2 root map, 3 runs of condition arg */
static hq_status one_figure(const hq_analysis *a, const hq_study *s, figures *fs, int kind, int arg, hq_diag *d)
{
  if (fs->n >= MAXFIG) return HQ_OK;
  figure *g = &fs->fig[fs->n];
  FILE *mem = open_memstream(&g->svg, &g->len);
  if (!mem) return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "out of memory");
  fs->n++;
  hq_status st = HQ_OK;
  if (kind == 0) {
    hq_avl *geo = NULL;
    st = hq_avl_read(a->geometry_path, &geo, d);
    if (!st) {
      char title[200];
      snprintf(title, sizeof title, "Plan view: %s", geo->title);
      st = hq_study_plan_view(mem, geo, title, d);
    }
    hq_avl_free(geo);
    snprintf(g->file, sizeof g->file, "plan-view.svg");
    const char *base = strrchr(a->geometry_path, '/');
    snprintf(g->caption, sizeof g->caption, "Plan view of %s: surfaces and control surfaces (hinge line to trailing edge)",
             base ? base + 1 : a->geometry_path);
  } else if (kind == 1) {
    st = hq_report_dutch_roll_chart(mem, a, s, (hq_category)arg, d);
    snprintf(g->file, sizeof g->file, "dutch-roll-chart-%c.svg", "ABC"[arg]);
    snprintf(g->caption, sizeof g->caption, "Dutch roll against the Level boundaries, Category %c", "ABC"[arg]);
  } else if (kind == 2) {
    st = hq_report_root_map(mem, a, s, d);
    snprintf(g->file, sizeof g->file, "root-map.svg");
    snprintf(g->caption, sizeof g->caption, "Root map of the trimmed points");
  } else {
    st = hq_report_dutch_roll_histories(mem, a, s, arg, d);
    snprintf(g->file, sizeof g->file, "dutch-roll-runs-%02d.svg", arg + 1);
    snprintf(g->caption, sizeof g->caption, "Nonlinear Dutch-roll runs (sideslip): %.150s", a->conditions[arg].label);
  }
  fclose(mem);
  return st;
}

static hq_status make_figures(const hq_analysis *a, const hq_study *s, figures *fs, hq_diag *d)
{
  memset(fs, 0, sizeof *fs);
  int has_cat[3] = {0, 0, 0};
  for (int i = 0; i < s->npoints; i++) has_cat[s->results[i].category] = 1;
  hq_status st = HQ_OK;
  if (a->geometry_path[0]) st = one_figure(a, s, fs, 0, 0, d);
  for (int k = 0; k < 3 && !st; k++)
    if (has_cat[k]) st = one_figure(a, s, fs, 1, k, d);
  if (!st) st = one_figure(a, s, fs, 2, 0, d);
  /* the runs, one figure per condition (its mass cases, CGs and datasets) */
  for (int c = 0; c < a->nconditions && !st; c++) {
    int runs = 0;
    for (int i = 0; i < s->npoints; i++) runs += s->points[i].condition == c && s->results[i].dutch_sim.nhist >= 2;
    if (runs) st = one_figure(a, s, fs, 3, c, d);
  }
  return st;
}

static void free_figures(figures *fs)
{
  for (int k = 0; k < fs->n; k++) free(fs->fig[k].svg);
}

static const figures *report_figures; /* set while the report files are written (one writer at a time) */

static hq_status write_markdown(FILE *f, const hq_analysis *a, const hq_study *s)
{
  fprintf(f, "# HQ-Level table: %s\n\n", a->name);
  write_intro(f, a, s, 0);
  write_table(f, a, s, 0);
  write_sources(f, s, 0);
  write_conditions(f, a, 0);
  write_published_levels(f, a, s, 0);
  write_stall(f, a, s, 0);
  for (int k = 0; report_figures && k < report_figures->n; k++)
    fprintf(f, "\n![%s](%s)\n", report_figures->fig[k].caption, report_figures->fig[k].file);
  return HQ_OK;
}

static hq_status write_html(FILE *f, const hq_analysis *a, const hq_study *s)
{
  fprintf(f, "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>HQ-Level table: %s</title>\n"
             "<style>body{font-family:sans-serif;margin:2em;max-width:1600px}table{border-collapse:collapse;font-size:12px}"
             "td,th{border:1px solid #bbb;padding:2px 6px;text-align:left}th{background:#eee}figure{margin:1em 0}</style>\n"
             "</head><body>\n<h1>HQ-Level table: %s</h1>\n", a->name, a->name);
  write_intro(f, a, s, 1);
  write_table(f, a, s, 1);
  write_sources(f, s, 1);
  write_conditions(f, a, 1);
  write_published_levels(f, a, s, 1);
  write_stall(f, a, s, 1);
  for (int k = 0; report_figures && k < report_figures->n; k++) {
    const figure *g = &report_figures->fig[k];
    const char *svg = strstr(g->svg, "<svg"); /* inline without the XML declaration */
    fprintf(f, "<figure>\n%s<figcaption>%s</figcaption></figure>\n", svg ? svg : g->svg, g->caption);
  }
  fputs("</body></html>\n", f);
  return HQ_OK;
}

static hq_status write_csv(FILE *f, const hq_analysis *a, const hq_study *s)
{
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
      fprintf(f, ",%.6g,%.6g,%.6g,%.6g", r->trim.x[1] * DEG, r->trim.x[4] * DEG, r->trim.x[3] * DEG, r->trim.x[2] * DEG);
      for (int k = 0; k < m->ninputs; k++) fprintf(f, ",%.6g", r->trim.u[k] * (m->inputs[k].is_throttle ? 1 : DEG));
      fprintf(f, ",%.6g", thrust_of(m, r));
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

static void write_level_json(hq_json *j, const char *name, const hq_level_result *l)
{
  hq_json_begin_object(j);
  hq_json_key(j, "criterion"); hq_json_string(j, name);
  hq_json_key(j, "level"); hq_json_int(j, l->level);
  hq_json_key(j, "terms");
  hq_json_begin_array(j);
  for (int k = 0; k < l->nterms; k++) {
    const hq_level_term *t = &l->term[k];
    hq_json_begin_object(j);
    hq_json_key(j, "name"); hq_json_string(j, t->name);
    hq_json_key(j, "value"); hq_json_number(j, t->value);
    hq_json_key(j, "unit"); hq_json_string(j, t->unit);
    hq_json_key(j, "level"); hq_json_int(j, t->level);
    hq_json_key(j, "min");
    hq_json_begin_array(j);
    for (int v = 0; v < 3; v++) hq_json_number(j, t->min[v]);
    hq_json_end_array(j);
    hq_json_key(j, "max");
    hq_json_begin_array(j);
    for (int v = 0; v < 3; v++) hq_json_number(j, t->max[v]);
    hq_json_end_array(j);
    hq_json_end_object(j);
  }
  hq_json_end_array(j);
  hq_json_key(j, "rule"); hq_json_string(j, l->rule);
  hq_json_key(j, "note"); hq_json_string(j, l->note);
  hq_json_key(j, "source"); hq_json_string(j, l->source ? l->source : "");
  hq_json_end_object(j);
}

void hq_point_write_json(hq_json *j, const hq_model *m, const char *id, const hq_point_result *r)
{
  hq_json_begin_object(j);
  hq_json_key(j, "id"); hq_json_string(j, id);
  hq_json_key(j, "condition");
  hq_json_begin_object(j);
  hq_json_key(j, "altitude"); hq_json_quantity(j, r->altitude, "m");
  hq_json_key(j, "tas"); hq_json_quantity(j, r->vt, "m/s");
  hq_json_key(j, "mach"); hq_json_number(j, r->mach);
  hq_json_key(j, "cas"); hq_json_quantity(j, r->cas, "m/s");
  hq_json_key(j, "gamma"); hq_json_quantity(j, r->gamma * DEG, "deg");
  hq_json_key(j, "cg_mac"); hq_json_number(j, r->cg_mac);
  hq_json_key(j, "mass"); hq_json_quantity(j, r->mass, "kg");
  hq_json_key(j, "category"); hq_json_string(j, hq_criteria_category_name(r->category));
  hq_json_end_object(j);
  hq_json_key(j, "trim");
  hq_json_begin_object(j);
  hq_json_key(j, "verdict"); hq_json_string(j, hq_trim_verdict_name(r->trim.verdict));
  hq_json_key(j, "reason"); hq_json_string(j, r->message);
  if (r->trimmed) {
    static const char *const sn[] = {"alpha", "beta", "phi", "theta"};
    static const int si[] = {1, 2, 3, 4};
    for (int k = 0; k < 4; k++) { hq_json_key(j, sn[k]); hq_json_quantity(j, r->trim.x[si[k]] * DEG, "deg"); }
    hq_json_key(j, "turn_rate"); hq_json_quantity(j, r->trim.turn_rate * DEG, "deg/s");
    hq_json_key(j, "inputs");
    hq_json_begin_object(j);
    for (int k = 0; k < m->ninputs; k++) {
      hq_json_key(j, m->inputs[k].name);
      if (m->inputs[k].is_throttle) hq_json_quantity(j, r->trim.u[k], "");
      else hq_json_quantity(j, r->trim.u[k] * DEG, "deg");
    }
    hq_json_end_object(j);
    double thrust = 0;
    for (int e = 0; e < m->nengines; e++) thrust += r->trim.out.thrust[e];
    hq_json_key(j, "thrust"); hq_json_quantity(j, thrust / 1000, "kN");
    hq_json_key(j, "on_limit");
    hq_json_begin_array(j);
    for (int k = 0; k < r->trim.nlimited; k++) hq_json_string(j, r->trim.limited[k]);
    hq_json_end_array(j);
  }
  hq_json_key(j, "max_residual"); hq_json_quantity(j, r->trim.max_residual, "g");
  hq_json_key(j, "iterations"); hq_json_int(j, r->trim.iterations);
  hq_json_end_object(j);
  hq_json_key(j, "n_alpha"); hq_json_quantity(j, r->linearized ? r->n_alpha : NAN, "g/rad");
  hq_json_key(j, "modes");
  hq_json_begin_array(j);
  for (int k = 0; k < r->nmodes; k++) {
    const hq_mode *md = &r->modes[k];
    hq_json_begin_object(j);
    hq_json_key(j, "name"); hq_json_string(j, md->name);
    hq_json_key(j, "real"); hq_json_number(j, md->re);
    hq_json_key(j, "imag"); hq_json_number(j, md->im);
    hq_json_key(j, "wn"); hq_json_quantity(j, md->wn, "rad/s");
    hq_json_key(j, "zeta"); hq_json_number(j, md->zeta);
    hq_json_key(j, "period"); hq_json_quantity(j, md->period, "s");
    hq_json_key(j, "time_to_half"); hq_json_quantity(j, md->t_half, "s");
    hq_json_key(j, "time_to_double"); hq_json_quantity(j, md->t_double, "s");
    hq_json_key(j, "time_constant"); hq_json_quantity(j, md->tau, "s");
    if (!isnan(md->phi_beta)) { hq_json_key(j, "phi_beta"); hq_json_number(j, md->phi_beta); }
    hq_json_end_object(j);
  }
  hq_json_end_array(j);
  if (r->dutch_sim.done) {
    const hq_point_dutch_sim *ds = &r->dutch_sim;
    hq_json_key(j, "dutch_roll_sim");
    hq_json_begin_object(j);
    hq_json_key(j, "verdict"); hq_json_string(j, ds->verdict);
    hq_json_key(j, "time_reached"); hq_json_quantity(j, ds->t_end, "s");
    hq_json_key(j, "peaks"); hq_json_int(j, ds->npeaks);
    hq_json_key(j, "wd"); hq_json_quantity(j, ds->ok ? ds->wd : NAN, "rad/s");
    hq_json_key(j, "delta"); hq_json_number(j, ds->ok ? ds->delta : NAN);
    hq_json_key(j, "zeta"); hq_json_number(j, ds->ok ? ds->zeta : NAN);
    hq_json_key(j, "wn"); hq_json_quantity(j, ds->ok ? ds->wn : NAN, "rad/s");
    hq_json_key(j, "fit_zeta"); hq_json_number(j, ds->fit_ok ? ds->fit_zeta : NAN);
    hq_json_key(j, "fit_wn"); hq_json_quantity(j, ds->fit_ok ? ds->fit_wn : NAN, "rad/s");
    hq_json_end_object(j);
  }
  hq_json_key(j, "levels");
  hq_json_begin_array(j);
  for (int c = 0; c < HQ_NCRIT; c++)
    if (r->has[c]) write_level_json(j, hq_crit_names[c], &r->crit[c]);
  hq_json_end_array(j);
  hq_json_key(j, "worst_level"); hq_json_int(j, r->worst_level);
  hq_json_end_object(j);
}

static void write_stall_json(hq_json *j, const hq_model *m, const hq_study_stall *c)
{
  hq_json_begin_object(j);
  hq_json_key(j, "configuration"); hq_json_string(j, c->label);
  hq_json_key(j, "mass_case"); hq_json_string(j, m->mass_cases[c->mass_case].name);
  hq_json_key(j, "dataset"); hq_json_string(j, m->datasets[c->dataset].name);
  hq_json_key(j, "cg_mac"); hq_json_number(j, c->cg_mac);
  hq_json_key(j, "config");
  hq_json_begin_object(j);
  for (int k = 0; k < m->nconfig; k++) {
    int angle = strcmp(m->config[k].unit, "deg") == 0;
    hq_json_key(j, m->config[k].name);
    hq_json_quantity(j, c->config[k] * (angle ? DEG : 1), m->config[k].unit);
  }
  hq_json_end_object(j);
  hq_json_key(j, "altitude"); hq_json_quantity(j, c->altitude, "m");
  hq_json_key(j, "start"); hq_json_quantity(j, c->start, "m/s");
  hq_json_key(j, "found"); hq_json_bool(j, c->found);
  hq_json_key(j, "tas"); hq_json_quantity(j, c->speed, "m/s");
  hq_json_key(j, "tas_not_trimmable"); hq_json_quantity(j, c->speed_fail, "m/s");
  hq_json_key(j, "cas"); hq_json_quantity(j, c->cas, "m/s");
  hq_json_key(j, "eas"); hq_json_quantity(j, c->eas, "m/s");
  hq_json_key(j, "alpha"); hq_json_quantity(j, c->alpha * DEG, "deg");
  hq_json_key(j, "pitch_input"); hq_json_string(j, c->pitch_name);
  hq_json_key(j, "pitch_deflection"); hq_json_quantity(j, c->pitch_input * DEG, "deg");
  hq_json_key(j, "throttle"); hq_json_number(j, c->throttle);
  hq_json_key(j, "thrust"); hq_json_quantity(j, c->thrust / 1000, "kN");
  hq_json_key(j, "on_limit"); hq_json_string(j, c->on_limit);
  hq_json_key(j, "reason"); hq_json_string(j, c->reason);
  hq_json_key(j, "trims"); hq_json_int(j, c->trims);
  hq_json_end_object(j);
}

static hq_status write_json(FILE *f, const hq_analysis *a, const hq_study *s)
{
  hq_json j;
  hq_json_init(&j, f);
  hq_json_begin_object(&j);
  hq_json_key(&j, "study"); hq_json_string(&j, a->name);
  hq_json_key(&j, "model"); hq_json_string(&j, a->model->name);
  hq_json_key(&j, "aircraft_class"); hq_json_string(&j, hq_criteria_class_name(a->cls));
  hq_json_key(&j, "points");
  hq_json_begin_array(&j);
  for (int i = 0; i < s->npoints; i++) hq_point_write_json(&j, a->model, s->points[i].id, &s->results[i]);
  hq_json_end_array(&j);
  if (a->stall.enabled) {
    hq_json_key(&j, "stall_speeds");
    hq_json_begin_array(&j);
    for (int k = 0; k < s->nstall; k++) write_stall_json(&j, a->model, &s->stall[k]);
    hq_json_end_array(&j);
  }
  hq_json_end_object(&j);
  hq_json_finish(&j);
  return HQ_OK;
}

static hq_status write_one(const char *dir, const char *name, hq_status (*fn)(FILE *, const hq_analysis *, const hq_study *),
                           const hq_analysis *a, const hq_study *s, hq_diag *d)
{
  char path[1200];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  hq_atomic_file af;
  hq_status st = hq_atomic_open(&af, path, d);
  if (st) return st;
  if ((st = fn(af.f, a, s))) { hq_atomic_abort(&af); return st; }
  return hq_atomic_commit(&af, d);
}

static hq_status write_bytes(const char *dir, const figure *g, hq_diag *d)
{
  char path[1200];
  snprintf(path, sizeof path, "%s/%s", dir, g->file);
  hq_atomic_file af;
  hq_status st = hq_atomic_open(&af, path, d);
  if (st) return st;
  fwrite(g->svg, 1, g->len, af.f);
  return hq_atomic_commit(&af, d);
}

hq_status hq_study_write_reports(const hq_analysis *a, const hq_study *s, const char *dir, hq_diag *d)
{
  hq_status st = hq_mkdir_p(dir, d);
  if (st) return st;
  figures fs;
  if ((st = make_figures(a, s, &fs, d))) { free_figures(&fs); return st; }
  for (int k = 0; k < fs.n && !st; k++) st = write_bytes(dir, &fs.fig[k], d);
  report_figures = &fs;
  if (!st) st = write_one(dir, "hq-levels.md", write_markdown, a, s, d);
  if (!st) st = write_one(dir, "hq-levels.html", write_html, a, s, d);
  report_figures = NULL;
  if (!st) st = write_one(dir, "hq-levels.csv", write_csv, a, s, d);
  if (!st) st = write_one(dir, "hq-levels.json", write_json, a, s, d);
  if (!st && a->stall.enabled) st = write_one(dir, "stall-speeds.csv", write_stall_csv, a, s, d);
  free_figures(&fs);
  return st;
}
