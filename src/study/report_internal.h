/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the files of a study report share. report.c makes the figures and writes every file
 * (hq_study_write_reports); each format has its own file: report_markdown.c, report_html.c
 * (both built from the tables of report_tables.c), report_csv.c, report_json.c; the figures
 * are drawn by report_plots.c. */
#ifndef HQKIT_REPORT_INTERNAL_H
#define HQKIT_REPORT_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include "hqkit/study/run.h"

/* degrees per radian: the report shows angles in deg */
#define HQ_REPORT_DEG (180.0 / M_PI)

/* A figure of the report: file name, caption, and the SVG made in memory. */
typedef struct {
  char file[64];
  char caption[200];
  char *svg;
  size_t len;
} hq_report_figure;

#define HQ_REPORT_MAX_FIGURES (6 + HQ_ANALYSIS_MAX_LIST + 64)
typedef struct {
  int n;
  hq_report_figure fig[HQ_REPORT_MAX_FIGURES];
} hq_report_figures;

/* What a report file is written from: the study, and the figures already made (each also a
 * file of its own; the Markdown links them, the HTML shows them inline). */
typedef struct {
  const hq_analysis *a;
  const hq_study *s;
  const hq_report_figures *figures;
} hq_report;

/* One row of a table: its cells as text, written by the Markdown or the HTML markup. */
#define HQ_REPORT_NCELL 20
#define HQ_REPORT_CELLW 640
typedef struct {
  int n;
  char cell[HQ_REPORT_NCELL][HQ_REPORT_CELLW];
} hq_report_row;

/* The files (report_markdown.c, report_html.c, report_csv.c, report_json.c). */
hq_status hq_report_write_markdown(FILE *f, const hq_report *rep);
hq_status hq_report_write_html(FILE *f, const hq_report *rep);
hq_status hq_report_write_csv(FILE *f, const hq_report *rep);
hq_status hq_report_write_stall_csv(FILE *f, const hq_report *rep);
hq_status hq_report_write_json(FILE *f, const hq_report *rep);

/* The markup of a table row, heading and paragraph (report_markdown.c, report_html.c). */
void hq_report_markdown_row(FILE *f, const hq_report_row *r, int header);
void hq_report_markdown_heading(FILE *f, const char *text);
void hq_report_markdown_paragraph(FILE *f, const char *text);
void hq_report_html_row(FILE *f, const hq_report_row *r, int header);
/* An HTML report's head (its style) and its h1, "title: name". */
void hq_report_html_begin(FILE *f, const char *title, const char *name);
void hq_report_html_heading(FILE *f, const char *text);
void hq_report_html_paragraph(FILE *f, const char *text);

/* A table row, heading or paragraph in the markup chosen by html (report_tables.c); a row's next
 * cell, printf-style (cut at HQ_REPORT_CELLW). */
void hq_report_emit(FILE *f, int html, const hq_report_row *r, int header);
void hq_report_heading(FILE *f, int html, const char *text);
void hq_report_paragraph(FILE *f, int html, const char *text);
void hq_report_add(hq_report_row *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* The body of the Markdown and HTML reports, in either markup (report_tables.c): the
 * introduction, the HQ-Level table and its sources, then the tables present only when the
 * analysis asks for them (conditions as published, published Levels, stall speeds). */
void hq_report_write_sections(FILE *f, const hq_analysis *a, const hq_study *s, int html);

/* Trimmed thrust of all engines, N (the model's thrust at the trimmed throttle and air data). */
double hq_report_thrust(const hq_model *m, const hq_point_result *r);

/* The figures (report_plots.c). */
hq_status hq_report_dutch_roll_chart(FILE *f, const hq_analysis *a, const hq_study *s, hq_category cat, hq_diag *d);
hq_status hq_report_root_map(FILE *f, const hq_analysis *a, const hq_study *s, hq_diag *d);
hq_status hq_report_dutch_roll_histories(FILE *f, const hq_analysis *a, const hq_study *s, int condition, hq_diag *d);

/* ---- the manoeuvre report (analysis key manoeuvres): manoeuvres.md, .html, .csv, .json,
 * authority.csv, needs.csv and its figures (report_manoeuvres*.c) ---------------------------- */

hq_status hq_report_write_manoeuvres_markdown(FILE *f, const hq_report *rep);
hq_status hq_report_write_manoeuvres_html(FILE *f, const hq_report *rep);
hq_status hq_report_write_manoeuvres_csv(FILE *f, const hq_report *rep);
hq_status hq_report_write_authority_csv(FILE *f, const hq_report *rep);
hq_status hq_report_write_needs_csv(FILE *f, const hq_report *rep);
/* A CSV field in double quotes (quotes doubled, line breaks as spaces). */
void hq_report_csv_quoted(FILE *f, const char *t);
/* The sizing report (report_sizing.c): sizing.md, sizing.csv, sizing.json. */
hq_status hq_report_write_sizing_markdown(FILE *f, const hq_report *rep);
hq_status hq_report_write_sizing_csv(FILE *f, const hq_report *rep);
hq_status hq_report_write_sizing_json(FILE *f, const hq_report *rep);
hq_status hq_report_write_manoeuvres_json(FILE *f, const hq_report *rep);
/* "manoeuvre at condition, mass case (dataset)" of a search (report_sizing.c). */
void hq_report_sizing_case_name(const hq_analysis *a, const hq_study *s, int search, char *out, size_t n);
/* The layouts re-flown (report_verify.c): verification.md, verification.csv, and the plan view of
 * each layout flown (layout-optimal.svg, layout-sequential.svg). */
hq_status hq_report_write_layout_optimal_svg(FILE *f, const hq_report *rep);
hq_status hq_report_write_layout_sequential_svg(FILE *f, const hq_report *rep);
hq_status hq_report_write_verify_markdown(FILE *f, const hq_report *rep);
hq_status hq_report_write_verify_csv(FILE *f, const hq_report *rep);
/* The body of manoeuvres.md / .html in either markup (report_manoeuvre_tables.c). */
void hq_report_write_manoeuvre_sections(FILE *f, const hq_analysis *a, const hq_study *s, int html);
/* The figures: required deflection against Mach of one surface (every cell's largest deflection,
 * one series per manoeuvre and dataset, the stop drawn), and a need's sizing run
 * (report_manoeuvre_plots.c). */
hq_status hq_report_deflection_chart(FILE *f, const hq_analysis *a, const hq_study *s, int effector, hq_diag *d);
hq_status hq_report_sizing_run_chart(FILE *f, const hq_analysis *a, const hq_study *s, int need, hq_diag *d);
/* The Pareto front of area against worst-case margin of sized region `region` (0 the wing, 1 the
 * rudder), every problem's, with its optimal and sequential layouts (report_manoeuvre_plots.c). */
hq_status hq_report_sizing_pareto_chart(FILE *f, const hq_study *s, int region, hq_diag *d);
/* Surfaces deflected by at least one flown cell (the others are named, not charted). */
int hq_report_surface_deflected(const hq_study *s, int effector);
/* The cell of the same manoeuvre at the same condition, mass case and CG with dataset ds, or -1. */
int hq_report_cell_with_dataset(const hq_study *s, int cell, int ds);
/* The moment name of an axis ("Cl", "Cm", "Cn"; "-" for -1). */
const char *hq_report_axis_name(int axis);
/* "M 0.20 MLW, MLW_forw0": a point without its dataset (the report's case label). */
void hq_report_case_label(const hq_analysis *a, const hq_analysis_point *p, char *buf, size_t n);
/* The check that decides a cell: the one that failed first, or when met the one with the smallest
 * margin against its limit (relative to the limit's size); -1 when there is no check. */
int hq_report_deciding_check(const hq_manoeuvre_result *r);
/* A check's value in its printed unit (hq_manoeuvre_check_scale: deg for "deg" and "deg/s", else SI). */
double hq_report_check_value(const hq_manoeuvre_check *c, double v);
/* The difference in % of a required deflection against the reference dataset's (the last listed:
 * 100 (|d| - |d_ref|) / |d_ref|); NAN when the reference is under 0.1 deg. */
double hq_report_deflection_difference(double d, double d_ref);

#endif
