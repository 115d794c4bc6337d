/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The study's lowest-trimmable-speed table (analysis key stall_speed) on the constructed twin
 * (tests/trim/data/twin.yaml), against the speed worked out by hand from the twin's constant
 * derivatives, and its report files. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hqkit/study/run.h"

/* The twin at its own CG (0.25 MAC, the moment reference) with the elevator on its -25 deg stop,
 * level flight: Cm0 + Cma a + Cmde de + z_T T / (q S c) = 0 (engines 0.5 m below the CG),
 * L + T sin a = W, T cos a = D, with CL = CL0 + CLa a + CLde de, CD = CD0 + CDa2 a^2 (the
 * numbers of twin.yaml). Fixed-point iteration on (a, V). */
static double twin_stall_speed(double *alpha)
{
  const double W = 60000 * 9.80665, S = 120, c = 4, zt = 0.5, de = -25 * M_PI / 180, rho = 1.225;
  double a = 0.5, V = 60;
  for (int it = 0; it < 200; it++) {
    double q = 0.5 * rho * V * V, CD = 0.025 + 0.8 * a * a, T = q * S * CD / cos(a);
    a = (0.05 - 1.5 * de + zt * T / (q * S * c)) / 1.2;
    double CL = 0.2 + 5.0 * a + 0.4 * de;
    CD = 0.025 + 0.8 * a * a;
    V = sqrt(2 * W / (rho * S * (CL + CD * tan(a))));
  }
  *alpha = a;
  return V;
}

static char dir[] = "/tmp/hq_stall_XXXXXX";

/* occurrences of what in the report file name */
static long count(const char *name, const char *what)
{
  char path[256];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "rb");
  if (!f) return -1;
  static char buf[1 << 20];
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = 0;
  long k = 0;
  for (const char *p = buf; (p = strstr(p, what)); p += strlen(what)) k++;
  return k;
}

int main(void)
{
  hq_diag d;
  hq_analysis *a = hq_analysis_load("tests/study/data/stall_twin.yaml", &d);
  CHECK(a != NULL);
  if (!a) { fprintf(stderr, "%s:%d:%d %s\n", d.file, d.line, d.column, d.message); CHECK_DONE(); }
  CHECK(a->stall.enabled && a->stall.tolerance == 0.01);
  CHECK_ABS(a->conditions[3].published.tol_tas, 0.05, 1e-12);

  hq_study s1, s2;
  CHECK(hq_study_run(a, 1, &s1, &d) == HQ_OK);
  CHECK(hq_study_run(a, 2, &s2, &d) == HQ_OK);
  /* one search per configuration flown: own CG (two conditions share it), 0.30, 0.35 */
  CHECK(s1.nstall == 3 && s2.nstall == 3);
  CHECK_STR(s1.stall[0].label, "nominal default");
  CHECK_STR(s1.stall[1].label, "nominal cg=0.3 default");
  CHECK(s1.stall[0].start == 90.0);   /* the slowest condition of the configuration */
  double alpha;
  double v = twin_stall_speed(&alpha);
  printf("twin stall: hand %.4f m/s (alpha %.3f deg), study %.4f m/s (alpha %.3f deg), limit: %s\n", v, alpha * 180 / M_PI,
         s1.stall[0].speed, s1.stall[0].alpha * 180 / M_PI, s1.stall[0].reason);
  CHECK(s1.stall[0].found);
  /* within the search bracket (0.01 m/s) plus the trim tolerance: the lowest speed trims with
   * the elevator a hair inside its stop */
  CHECK_ABS(s1.stall[0].speed, v, 0.02);
  CHECK_ABS(s1.stall[0].alpha, alpha, 2e-4);
  CHECK(s1.stall[0].speed - s1.stall[0].speed_fail <= 0.01 + 1e-12);
  CHECK(strstr(s1.stall[0].reason, "elevator at -25 deg limit") != NULL);
  CHECK_ABS(s1.stall[0].pitch_input, -25 * M_PI / 180, 0.2 * M_PI / 180);
  CHECK(s1.stall[0].thrust > 0 && s1.stall[0].throttle > 0);
  CHECK_ABS(s1.stall[0].eas, s1.stall[0].speed, 1e-6);  /* sea level */
  /* the aft CG needs less nose-up elevator: it trims slower */
  CHECK(s1.stall[1].found && s1.stall[1].speed < s1.stall[0].speed - 0.5);
  /* a start speed that does not trim is a result, not an error */
  CHECK(!s1.stall[2].found && strstr(s1.stall[2].reason, "not trimmable at the start speed") != NULL);
  CHECK(isnan(s1.stall[2].speed));
  /* the same numbers on one thread or two */
  for (int k = 0; k < 3; k++) CHECK(s1.stall[k].speed == s2.stall[k].speed || (isnan(s1.stall[k].speed) && isnan(s2.stall[k].speed)));

  /* reports: the table in Markdown and HTML, stall-speeds.csv, the stall_speeds key */
  CHECK(mkdtemp(dir) != NULL);
  CHECK(hq_study_write_reports(a, &s1, dir, &d) == HQ_OK);
  CHECK(count("stall-speeds.csv", "\n") == 4);
  CHECK(count("hq-levels.json", "\"stall_speeds\"") == 1);
  CHECK(count("hq-levels.json", "\"configuration\"") == 3);
  CHECK(count("hq-levels.md", "## Lowest trimmable speed") == 1);
  CHECK(count("hq-levels.html", "<h2>Lowest trimmable speed</h2>") == 1);
  CHECK(count("hq-levels.md", "**not found**: stall speed: not trimmable at the start speed") == 1);
  /* the published TAS of the slow condition (20.0 m/s) is the one flown: within its rounding */
  CHECK(count("hq-levels.md", "within the printed rounding") == 1);
  CHECK(count("hq-levels.md", "differ from the published values") == 1);
  static const char *const files[] = {"hq-levels.md", "hq-levels.html", "hq-levels.csv", "hq-levels.json",
                                      "stall-speeds.csv", "dutch-roll-chart-B.svg", "root-map.svg"};
  for (size_t k = 0; k < sizeof files / sizeof files[0]; k++) {
    char path[256];
    snprintf(path, sizeof path, "%s/%s", dir, files[k]);
    remove(path);
  }
  remove(dir);
  hq_study_free(&s1);
  hq_study_free(&s2);
  hq_analysis_free(a);
  CHECK_DONE();
}
