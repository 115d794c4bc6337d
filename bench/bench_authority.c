/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Wall time of the whole Flying-V authority study (analyses/flying-v-authority.yaml, run from the
 * repository root) on two threads and on one, with the processor time it took, and the model
 * evaluations per manoeuvre run (the cells' runs, per manoeuvre: mean, min, max) and the tries of
 * the searches. Prints figures; not a test. Target (issue 10): under 10 s on the two cores of the
 * project's machine. The processor time is the fairer figure when other work shares the cores:
 * wall time then grows, processor time hardly.
 * usage: bench_authority [ANALYSIS] [REPEATS]   (defaults analyses/flying-v-authority.yaml, 1) */
#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "hqkit/study/run.h"

/* As the hqkit command does (src/cli/main.c): OpenBLAS's own threads off, the study's threads
 * being the parallelism. Without it a BLAS worker spins on the other core: this benchmark read
 * 82 s on one thread where hqkit run --threads 1 took 58 s. */
extern void openblas_set_num_threads(int) __attribute__((weak));

static double cpu(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
  gsl_set_error_handler_off();
  if (openblas_set_num_threads) openblas_set_num_threads(1);
  const char *path = argc > 1 ? argv[1] : "analyses/flying-v-authority.yaml";
  int repeats = argc > 2 ? atoi(argv[2]) : 1;
  if (repeats < 1) repeats = 1;
  hq_diag d;
  hq_analysis *a = hq_analysis_load(path, &d);
  if (!a) { fprintf(stderr, "%s:%d:%d: %s\n", d.file, d.line, d.column, d.message); return 1; }
  hq_study s;
  int have = 0;
  for (int threads = 2; threads >= 1; threads--)
    for (int rep = 0; rep < repeats; rep++) {
      if (have) hq_study_free(&s);
      double c0 = cpu();
      if (hq_study_run(a, threads, &s, &d)) { fprintf(stderr, "%s\n", d.message); return 1; }
      have = 1;
      double c1 = cpu();
      printf("study %s on %d thread%s: %.2f s wall, %.2f s processor (%.0f %% of the threads' time)\n", a->name,
             threads, threads > 1 ? "s" : "", s.seconds, c1 - c0, 100 * (c1 - c0) / (threads * s.seconds));
      fflush(stdout);
    }
  /* evaluations per run, from the cells' runs (RK4 at a fixed step: a search's try of the same
   * manoeuvre flies about as many steps, fewer when it stops early) */
  printf("%-34s %5s %9s %9s %9s %9s %9s\n", "manoeuvre", "runs", "evals", "min", "max", "tries", "per srch");
  long all_runs = 0, all_evals = 0, all_tries = 0, all_searches = 0;
  for (int m = 0; m < a->nmanoeuvres; m++) {
    long runs = 0, evals = 0, lo = 0, hi = 0, tries = 0, searches = 0;
    for (int i = 0; i < s.ncells; i++) {
      const hq_study_cell *c = &s.cells[i];
      long e = c->result.run.evaluations;
      if (c->manoeuvre != m || !c->flown || !e) continue;
      if (!runs || e < lo) lo = e;
      if (!runs || e > hi) hi = e;
      runs++, evals += e;
    }
    for (int i = 0; i < s.nsearches; i++)
      if (s.searches[i].done && s.cells[s.searches[i].cell].manoeuvre == m)
        tries += s.searches[i].result.tries, searches++;
    printf("%-34s %5ld %9.0f %9ld %9ld %9ld %9.1f\n", a->manoeuvres[m].type->name, runs,
           runs ? (double)evals / runs : 0.0, lo, hi, tries, searches ? (double)tries / searches : 0.0);
    all_runs += runs, all_evals += evals, all_tries += tries, all_searches += searches;
  }
  printf("model evaluations per manoeuvre run: %.0f (mean of %ld cells' runs); %ld searches, %ld tries (%.1f per "
         "search)\n",
         all_runs ? (double)all_evals / all_runs : 0.0, all_runs, all_searches, all_tries,
         all_searches ? (double)all_tries / all_searches : 0.0);
  hq_study_free(&s);
  hq_analysis_free(a);
  return 0;
}
