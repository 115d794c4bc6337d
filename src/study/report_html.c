/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The HTML report (hq-levels.html): its markup (cells escaped), and the document (head and
 * style, the body of report_tables.c, the figures inline). */
#include <stdio.h>
#include <string.h>

#include "report_internal.h"

void hq_report_html_row(FILE *f, const hq_report_row *r, int header)
{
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
}

void hq_report_html_begin(FILE *f, const char *title, const char *name)
{
  fprintf(f, "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>%s: %s</title>\n"
             "<style>body{font-family:sans-serif;margin:2em;max-width:1600px}table{border-collapse:collapse;font-size:12px}"
             "td,th{border:1px solid #bbb;padding:2px 6px;text-align:left}th{background:#eee}figure{margin:1em 0}</style>\n"
             "</head><body>\n<h1>%s: %s</h1>\n", title, name, title, name);
}

void hq_report_html_heading(FILE *f, const char *text) { fprintf(f, "<h2>%s</h2>\n", text); }

void hq_report_html_paragraph(FILE *f, const char *text) { fprintf(f, "<p>%s</p>\n", text); }

hq_status hq_report_write_html(FILE *f, const hq_report *rep)
{
  const hq_analysis *a = rep->a;
  const hq_report_figures *figs = rep->figures;
  hq_report_html_begin(f, "HQ-Level table", a->name);
  hq_report_write_sections(f, a, rep->s, 1);
  for (int k = 0; figs && k < figs->n; k++) {
    const hq_report_figure *g = &figs->fig[k];
    const char *svg = strstr(g->svg, "<svg"); /* inline without the XML declaration */
    fprintf(f, "<figure>\n%s<figcaption>%s</figcaption></figure>\n", svg ? svg : g->svg, g->caption);
  }
  fputs("</body></html>\n", f);
  return HQ_OK;
}

