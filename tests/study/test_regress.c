/* SPDX-License-Identifier: GPL-3.0-or-later */
/* hq_regress_compare on small constructed results: unchanged within tolerance, a moved
 * eigenvalue, a changed Level, lost modes and points, a malformed file. */
#include "check.h"
#include "hqkit/study/regress.h"

static int compare(const char *cur, hq_regress_summary *s, hq_status *st)
{
  hq_diag d;
  hq_regress_tol tol = {1e-3, 1e-6};
  FILE *junit = tmpfile();
  *st = hq_regress_compare("tests/study/data/regress_base.json", cur, &tol, NULL, junit, s, &d);
  long size = junit ? ftell(junit) : 0;
  if (junit) fclose(junit);
  return size > 0;
}

int main(void)
{
  hq_regress_summary s;
  hq_status st;
  CHECK(compare("tests/study/data/regress_base.json", &s, &st));
  CHECK(st == HQ_OK && s.regressions == 0 && s.points == 2 && s.modes == 4 && s.levels == 2);
  compare("tests/study/data/regress_same.json", &s, &st);  /* 1e-8 change, tolerance 1e-3 relative */
  CHECK(st == HQ_OK && s.regressions == 0);
  compare("tests/study/data/regress_moved.json", &s, &st); /* dutch roll real part -0.4226 -> -0.40 */
  CHECK(st == HQ_OK && s.regressions == 1);
  compare("tests/study/data/regress_level.json", &s, &st); /* dutch-roll Level 1 -> 2 */
  CHECK(st == HQ_OK && s.regressions == 1);
  compare("tests/study/data/regress_lost.json", &s, &st);  /* one split root and point p2 gone */
  CHECK(st == HQ_OK && s.regressions == 2);
  hq_diag d;
  hq_regress_tol tol = {1e-3, 1e-6};
  st = hq_regress_compare("tests/study/data/regress_base.json", "tests/study/data/regress_bad.json", &tol, NULL, NULL, &s, &d);
  CHECK(st == HQ_EINPUT && d.line == 1);
  st = hq_regress_compare("tests/study/data/regress_base.json", "tests/study/data/none.json", &tol, NULL, NULL, &s, &d);
  CHECK(st == HQ_EIO);
  CHECK_DONE();
}
