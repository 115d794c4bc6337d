/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The documents of the manoeuvre report: manoeuvres.md (the tables of report_manoeuvre_tables.c,
 * the figures as links to their files) and manoeuvres.html (self-contained: the same tables, the
 * figures inline). */
#include <stdio.h>
#include <string.h>

#include "report_internal.h"

hq_status hq_report_write_manoeuvres_markdown(FILE *f, const hq_report *rep)
{
  const hq_report_figures *figs = rep->figures;
  fprintf(f, "# Manoeuvres and minimum control authority: %s\n\n", rep->a->name);
  hq_report_write_manoeuvre_sections(f, rep->a, rep->s, 0);
  if (figs && figs->n) hq_report_heading(f, 0, "Figures");
  for (int k = 0; figs && k < figs->n; k++) fprintf(f, "![%s](%s)\n\n", figs->fig[k].caption, figs->fig[k].file);
  return HQ_OK;
}

hq_status hq_report_write_manoeuvres_html(FILE *f, const hq_report *rep)
{
  const hq_analysis *a = rep->a;
  const hq_report_figures *figs = rep->figures;
  hq_report_html_begin(f, "Manoeuvres and minimum control authority", a->name);
  hq_report_write_manoeuvre_sections(f, a, rep->s, 1);
  if (figs && figs->n) hq_report_heading(f, 1, "Figures");
  for (int k = 0; figs && k < figs->n; k++) {
    const hq_report_figure *g = &figs->fig[k];
    const char *svg = strstr(g->svg, "<svg"); /* inline without the XML declaration */
    fprintf(f, "<figure>\n%s<figcaption>%s</figcaption></figure>\n", svg ? svg : g->svg, g->caption);
  }
  fputs("</body></html>\n", f);
  return HQ_OK;
}
