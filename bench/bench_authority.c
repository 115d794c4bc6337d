/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Wall time of the whole Flying-V authority study (analyses/flying-v-authority.yaml, run from the
 * repository root) on one thread and on two, with the processor time it took, and the model
 * evaluations per manoeuvre run (the cells' runs, and the searches' tries). Prints figures; not a
 * test. Target (issue 10): under 10 s on the two cores of the project's machine. */
#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <time.h>

#include "hqkit/study/run.h"

static double cpu(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
  gsl_set_error_handler_off();
  const char *path = argc > 1 ? argv[1] : "analyses/flying-v-authority.yaml";
  hq_diag d;
  hq_analysis *a = hq_analysis_load(path, &d);
  if (!a) { fprintf(stderr, "%s:%d:%d: %s\n", d.file, d.line, d.column, d.message); return 1; }
  hq_study s;
  for (int threads = 1; threads <= 2; threads++) {
    double c0 = cpu();
    if (hq_study_run(a, threads, &s, &d)) { fprintf(stderr, "%s\n", d.message); return 1; }
    double c1 = cpu();
    printf("study %s on %d thread%s: %.2f s wall, %.2f s processor\n", a->name, threads, threads > 1 ? "s" : "", s.seconds,
           c1 - c0);
    if (threads < 2) hq_study_free(&s);
  }
  /* evaluations per run, from the cells' runs (RK4 at a fixed step: a search's try of the same
   * manoeuvre flies the same number of steps) */
  long cell_evals = 0, run_evals = 0, tries = 0, searches = 0, runs = 0;
  for (int i = 0; i < s.ncells; i++) {
    if (!s.cells[i].flown) continue;
    cell_evals += s.cells[i].evaluations;
    if (s.cells[i].result.run.evaluations) run_evals += s.cells[i].result.run.evaluations, runs++;
  }
  for (int i = 0; i < s.nsearches; i++)
    if (s.searches[i].done) tries += s.searches[i].result.tries, searches++;
  printf("%d cells (%ld with a run), %ld searches, %ld tries (%.1f per search)\n", s.ncells, runs, searches, tries,
         searches ? (double)tries / searches : 0.0);
  printf("model evaluations per manoeuvre run: %.0f (runs of the cells; with their trims %.0f per cell)\n",
         runs ? (double)run_evals / runs : 0.0, s.ncells ? (double)cell_evals / s.ncells : 0.0);
  hq_study_free(&s);
  hq_analysis_free(a);
  return 0;
}
