/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Out of memory at every allocation site in turn (tests/alloc_fail.h): for k = 1, 2, 3, ...
 * the k-th allocation of the operation fails, until the operation runs without reaching the
 * k-th allocation. Each run must return HQ_ENOMEM (the diagnostic saying so too) or, where the
 * failure is recovered from, succeed; never crash, never another error (a lost allocation
 * reported as a syntax error or as not trimmable is a bug), and leave no block allocated
 * (checked here by count, and by ASan's leak check in the sanitizer build). Operations: the
 * model loader (F-16, Flying-V), trim, linearizer, a study (analysis loader, study run,
 * reports), and `hqkit modes` / `hqkit run` in-process, which must exit 7.
 * usage: test_oom TMPDIR [STRIDE] (run from the repository root) */
#define _POSIX_C_SOURCE 200809L /* dup, dup2 */
#include <gsl/gsl_errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "alloc_fail.h"
#include "check.h"
#include "cmd_capture.h"
#include "commands.h"
#include "hqkit/study/analysis.h"
#include "hqkit/linear/linearize.h"
#include "hqkit/model.h"
#include "hqkit/study/run.h"
#include "hqkit/trim.h"

#define FT 0.3048
static const char *tmpdir;

typedef hq_status (*op_fn)(void *ctx, hq_diag *d);

/* The operations that allocate thousands of times (the Flying-V loader, the studies, the
 * commands, each loading a model) take minutes under ASan when every allocation fails in turn:
 * for them the k-th allocation fails for every k up to 200, for every k at which a call site
 * (return address) allocates for the first time, and for every stride-th k (argument 2; 1 =
 * every k). The F-16 loader, trim and linearizer fail at every k. */
static long stride = 10;
#define DENSE 1
#define SPARSE 0

/* Each operation once without injection (its allocation count and distinct call sites), then
 * with the k-th allocation failing, k = 1, 2, ... (all, or as above), until the operation
 * runs without reaching its k-th allocation. Returns the allocation count. */
static long inject_each(const char *name, op_fn op, void *ctx, int dense)
{
  hq_diag d;
  struct timespec t0, t1;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  long live0 = alloc_live, calls0 = alloc_calls;
  alloc_sites_record(1);
  hq_status s = op(ctx, &d);
  alloc_sites_record(0);
  long n = alloc_calls - calls0;
  /* first[k - 1]: allocation k is its call site's first */
  char *first = calloc((size_t)n + 1, 1);
  CHECK(first != NULL && n <= ALLOC_SEQ_MAX);
  if (!first || n > ALLOC_SEQ_MAX) return n;
  {
    char seen[ALLOC_SITES_MAX] = {0};
    for (long k = 0; k < n; k++)
      if (!seen[alloc_seq[k]]) seen[alloc_seq[k]] = first[k] = 1;
  }
  live0 = alloc_live; /* with first */
  if (s) fprintf(stderr, "%s without injection: %s: %s\n", name, hq_status_name(s), d.message);
  CHECK(s == HQ_OK);
  CHECK(alloc_live == live0);
  long nomem = 0, recovered = 0;
  for (long k = 1;; k++) {
    if (!dense && k > 200 && k <= n && !first[k - 1] && k % stride) continue;
    hq_diag_clear(&d);
    alloc_fail_arm(k);
    s = op(ctx, &d);
    long injected = alloc_fail_disarm();
    if (!injected) {  /* the k-th allocation was never reached: the operation is complete */
      if (s) fprintf(stderr, "%s, no allocation %ld: %s: %s\n", name, k, hq_status_name(s), d.message);
      CHECK(s == HQ_OK);
      break;
    }
    if (s == HQ_ENOMEM) nomem++;
    else if (s == HQ_OK) recovered++;
    else {
      fprintf(stderr, "%s, allocation %ld failed: %s (want out of memory): %s:%d:%d: %s\n", name, k,
              hq_status_name(s), d.file, d.line, d.column, d.message);
      CHECK(s == HQ_ENOMEM || s == HQ_OK);
    }
    if (s == HQ_ENOMEM) CHECK(d.status == HQ_ENOMEM);
    if (alloc_live != live0) {
      fprintf(stderr, "%s, allocation %ld failed: %ld block(s) left allocated\n", name, k, alloc_live - live0);
      CHECK(alloc_live == live0);
      live0 = alloc_live;  /* report each leak once */
    }
  }
  free(first);
  clock_gettime(CLOCK_MONOTONIC, &t1);
  printf("%-28s %6ld allocations, %4d call sites; injected %ld: %ld out of memory, %ld recovered (%.2f s)\n", name, n,
         alloc_nsites, nomem + recovered, nomem, recovered,
         (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
  CHECK(nomem + recovered > 0);  /* the operation allocates: something was injected */
  return n;
}

/* ---- the operations ---- */

static hq_status op_load(void *ctx, hq_diag *d)
{
  hq_model *m = hq_model_load(ctx, d);
  if (!m) return d->status;
  hq_model_free(m);
  return HQ_OK;
}

typedef struct {
  const hq_model *m;
  double vt;
  hq_trim_result res;
} trim_ctx;

static hq_status op_trim(void *ctx, hq_diag *d)
{
  trim_ctx *c = ctx;
  hq_aircraft ac;
  hq_status s = hq_aircraft_init(&ac, c->m, d);
  if (s) return s;
  hq_trim_target t;
  hq_trim_target_init(&t);
  t.vt = c->vt;
  hq_trim_problem *p = hq_trim_alloc(&ac, &t, d);
  if (!p) return d->status;
  s = hq_trim_solve(p, NULL, &c->res, d);
  hq_trim_free(p);
  if (!s && c->res.verdict == HQ_TRIM_NOT_TRIMMABLE) /* the trim does not allocate: it must trim */
    return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "not trimmable: %s", c->res.reason);
  return s;
}

typedef struct {
  const hq_model *m;
  const hq_trim_result *trim;
  FILE *json;
} lin_ctx;

static hq_status op_linearize(void *ctx, hq_diag *d)
{
  lin_ctx *c = ctx;
  hq_aircraft ac;
  hq_status s = hq_aircraft_init(&ac, c->m, d);
  if (s) return s;
  static const char *const outputs[] = {"nz", "alpha", "beta", "climb_rate"};
  hq_linearize_options o = {0};
  o.outputs = outputs;
  o.n_outputs = 4;
  o.per_degree = 1;
  hq_linearizer *L = hq_linearizer_alloc(&ac, &o, d);
  if (!L) return d->status;
  s = hq_linearizer_eval(L, &ac, c->trim->x, c->trim->u, d);
  if (!s) {
    rewind(c->json);
    s = hq_linearization_write_json(hq_linearizer_result(L), c->json, d);
  }
  hq_linearizer_free(L);
  if (s) return s;
  /* the one-call form, which copies the model out, and a partition */
  hq_linearize_options p = {0};
  p.partition = HQ_LIN_LATERAL;
  p.bypass_actuators = 1;
  hq_statespace *ss = NULL;
  s = hq_linearize(&ac, c->trim->x, c->trim->u, &p, &ss, d);
  hq_statespace_free(ss);
  return s;
}

static hq_status op_study(void *ctx, hq_diag *d)
{
  hq_analysis *a = hq_analysis_load(ctx, d);
  if (!a) return d->status;
  hq_study s;
  char dir[1024];
  snprintf(dir, sizeof dir, "%s/study", tmpdir);
  hq_status st = hq_study_run(a, 1, &s, d);  /* one thread: the k-th allocation is always the same */
  if (!st) st = hq_study_write_reports(a, &s, dir, d);
  hq_study_free(&s);
  hq_analysis_free(a);
  return st;
}

static int cmd(int (*fn)(int, char **), const char *name, const char *first, ...)
{
  va_list ap;
  va_start(ap, first);
  int rc = capture_run(fn, name, first, ap);
  va_end(ap);
  return rc;
}

/* An hqkit command's exit code as a status (the codes are the same numbers). */
static hq_status op_cmd_modes(void *ctx, hq_diag *d)
{
  (void)ctx;
  int rc = cmd(hq_cmd_modes, "modes", "models/f16/f16.yaml", "--tas", "502ft/s", "--class", "IV", "--category", "B",
               "--json", NULL);
  return hq_diag_set(d, (hq_status)rc, NULL, 0, 0, "exit %d: %.900s", rc, err);
}

static hq_status op_cmd_run(void *ctx, hq_diag *d)
{
  (void)ctx;
  char dir[1024];
  snprintf(dir, sizeof dir, "%s/run", tmpdir);
  int rc = cmd(hq_cmd_run, "run", "tests/oom/data/f16-small.yaml", "--threads", "1", "--output", dir, NULL);
  return hq_diag_set(d, (hq_status)rc, NULL, 0, 0, "exit %d: %.900s", rc, err);
}

int main(int argc, char **argv)
{
  gsl_set_error_handler_off(); /* as the hqkit command does: GSL failures are status codes */
  if (argc < 2) { fprintf(stderr, "usage: test_oom TMPDIR\n"); return 2; }
  tmpdir = argv[1];
  char mk[1100];
  snprintf(mk, sizeof mk, "mkdir -p '%s'", tmpdir);
  CHECK(system(mk) == 0);
  if (argc > 2 && atol(argv[2]) >= 1) stride = atol(argv[2]);

  inject_each("load f16", op_load, "models/f16/f16.yaml", DENSE);
  inject_each("load flying-v", op_load, "models/flying-v/flying-v.yaml", SPARSE);

  hq_diag d;
  hq_model *f16 = hq_model_load("models/f16/f16.yaml", &d);
  CHECK(f16 != NULL);
  if (!f16) CHECK_DONE();
  trim_ctx tc = {.m = f16, .vt = 502 * FT};
  inject_each("trim f16", op_trim, &tc, DENSE);
  CHECK(tc.res.verdict == HQ_TRIM_TRIMMED);
  lin_ctx lc = {.m = f16, .trim = &tc.res, .json = tmpfile()};
  CHECK(lc.json != NULL);
  if (lc.json) {
    inject_each("linearize f16", op_linearize, &lc, DENSE);
    fclose(lc.json);
  }
  hq_model_free(f16);

  inject_each("study f16-small", op_study, "tests/oom/data/f16-small.yaml", SPARSE);
  inject_each("study flying-v-small", op_study, "tests/oom/data/flying-v-small.yaml", SPARSE);
  inject_each("hqkit modes", op_cmd_modes, NULL, SPARSE);
  inject_each("hqkit run", op_cmd_run, NULL, SPARSE);
  CHECK_DONE();
}
