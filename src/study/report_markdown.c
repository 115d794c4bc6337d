/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The Markdown report (hq-levels.md): its markup, and the document (title, the body of
 * report_tables.c, the figures as links to their files). */
#include <stdio.h>

#include "report_internal.h"

void hq_report_markdown_row(FILE *f, const hq_report_row *r, int header)
{
  fputs("|", f);
  for (int k = 0; k < r->n; k++) fprintf(f, " %s |", r->cell[k]);
  fputs("\n", f);
  if (header) {
    fputs("|", f);
    for (int k = 0; k < r->n; k++) fputs("---|", f);
    fputs("\n", f);
  }
}

void hq_report_markdown_heading(FILE *f, const char *text) { fprintf(f, "\n## %s\n\n", text); }

void hq_report_markdown_paragraph(FILE *f, const char *text) { fprintf(f, "%s\n\n", text); }

hq_status hq_report_write_markdown(FILE *f, const hq_report *rep)
{
  const hq_report_figures *figs = rep->figures;
  fprintf(f, "# HQ-Level table: %s\n\n", rep->a->name);
  hq_report_write_sections(f, rep->a, rep->s, 0);
  for (int k = 0; figs && k < figs->n; k++)
    fprintf(f, "\n![%s](%s)\n", figs->fig[k].caption, figs->fig[k].file);
  return HQ_OK;
}
