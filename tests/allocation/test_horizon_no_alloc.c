/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Allocation in hq_horizon_solve once the workspace is made (hqkit/allocation/horizon.h): hqkit's
 * own code allocates nothing on either route, and the dense route nothing at all; CHOLMOD's
 * factorisations on the sparse route do allocate their own temporaries (counted here through
 * SuiteSparse's allocator hooks, and printed: the header says so). The program's and the static
 * libraries' malloc family is counted by the linker's --wrap (alloc_count.h). Solves of random
 * manoeuvres with binding rate limits, gamma 1e2 to 1e6 (the active-set finish included), each
 * after a first solve on the same workspace. */
#include <stdio.h>
#include <stdlib.h>

#include <suitesparse/SuiteSparse_config.h>

#include "alloc_count.h"
#include "check.h"
#include "horizon_cases.h"

static long ss_calls;
static void *count_malloc(size_t n) { ss_calls++; return __real_malloc(n); }
static void *count_calloc(size_t n, size_t m) { ss_calls++; return __real_calloc(n, m); }
static void *count_realloc(void *p, size_t n) { ss_calls++; return __real_realloc(p, n); }

int main(void)
{
  SuiteSparse_config.malloc_func = count_malloc;
  SuiteSparse_config.calloc_func = count_calloc;
  SuiteSparse_config.realloc_func = count_realloc;
  static const double gammas[] = {1e2, 1e4, 1e6};
  int solves = 0;
  long cholmod_calls = 0;
  for (int n = 0; n < 12; n++) {
    const int N = 5 + (n * 7) % 16, m = 4 + n % 6;
    horizon_case c, c2;
    horizon_case_make(&c, N, m, 0.5, n % 2 ? 1.4 : 0.9);
    horizon_case_make(&c2, N, m, 0.5, n % 2 ? 0.9 : 1.4);
    c.gamma = c2.gamma = gammas[n % 3];
    hq_horizon_problem p = horizon_problem_of(&c, 1), p2 = horizon_problem_of(&c2, 1);
    double *u = malloc((size_t)N * m * sizeof *u);
    hq_diag d;
    for (int route = 0; route < 2 && u; route++) {
      hq_horizon *h = hq_horizon_alloc(N, m, route, &d);
      CHECK(h != NULL);
      if (!h) continue;
      hq_horizon_info info;
      CHECK(hq_horizon_solve(h, &p, u, &info, &d) == HQ_OK); /* the first solve on the workspace */
      long before = alloc_calls, ss_before = ss_calls;
      CHECK(hq_horizon_solve(h, &p2, u, &info, &d) == HQ_OK);
      CHECK(hq_horizon_solve(h, &p, u, &info, &d) == HQ_OK);
      long own = alloc_calls - before, ss = ss_calls - ss_before;
      if (own || (route == HQ_HORIZON_DENSE && ss))
        fprintf(stderr, "case %d route %d: %ld allocations of hqkit's, %ld of CHOLMOD's\n", n, route, own, ss);
      CHECK(own == 0);
      if (route == HQ_HORIZON_DENSE) CHECK(ss == 0);
      else cholmod_calls += ss;
      solves += 2;
      hq_horizon_free(h);
    }
    free(u);
    horizon_case_free(&c);
    horizon_case_free(&c2);
  }
  printf("%d solves on made workspaces: none of hqkit's; CHOLMOD's on the sparse route: %.0f per solve\n", solves,
         (double)cholmod_calls / (solves / 2));
  CHECK_DONE();
}
