/* SPDX-License-Identifier: GPL-3.0-or-later */
/* SVG plots: nice ticks, well-formed output (balanced tags), expected elements, the same bytes on
 * every run, and the bad inputs. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "hqkit/plot.h"

/* Whole output of one write, NUL-terminated (caller frees). */
static char *render(const hq_plot *p, hq_status *st) {
  FILE *f = tmpfile();
  if (!f) return NULL;
  *st = hq_plot_write(p, f, NULL);
  long n = ftell(f);
  rewind(f);
  char *buf = malloc((size_t)n + 1);
  if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) n = 0;
  if (buf) buf[n] = '\0';
  fclose(f);
  return buf;
}

/* Balanced elements: every <name ...> is closed by </name> in order, or is self-closing.
 * Returns the number of elements, -1 if unbalanced. */
static int check_balanced(const char *s) {
  char stack[64][32];
  int depth = 0, count = 0;
  for (const char *p = s; (p = strchr(p, '<')) != NULL;) {
    if (p[1] == '?') {
      p = strstr(p, "?>");
      if (!p) return -1;
      continue;
    }
    const char *end = strchr(p, '>');
    if (!end) return -1;
    if (p[1] == '/') {
      size_t n = strcspn(p + 2, " >");
      if (depth == 0 || strlen(stack[depth - 1]) != n || strncmp(stack[depth - 1], p + 2, n)) return -1;
      depth--;
    } else {
      size_t n = strcspn(p + 1, " />");
      if (n == 0 || n >= 32) return -1;
      count++;
      if (end[-1] != '/') {
        if (depth == 64) return -1;
        memcpy(stack[depth], p + 1, n);
        stack[depth][n] = '\0';
        depth++;
      }
    }
    p = end + 1;
  }
  return depth == 0 ? count : -1;
}

static int count_str(const char *s, const char *w) {
  int n = 0;
  for (const char *p = s; (p = strstr(p, w)) != NULL; p += strlen(w)) n++;
  return n;
}

static void test_ticks(void) {
  double first, step;
  CHECK(hq_plot_nice_ticks(0, 10, 6, &first, &step) == 6);
  CHECK_ABS(first, 0, 0);
  CHECK_ABS(step, 2, 1e-15);
  CHECK(hq_plot_nice_ticks(0.13, 0.87, 5, &first, &step) == 4);
  CHECK_ABS(step, 0.2, 1e-15);
  CHECK_ABS(first, 0.2, 1e-15);
  CHECK(hq_plot_nice_ticks(-3.2, 7.9, 6, &first, &step) == 5);
  CHECK_ABS(first, -2, 1e-15);
  CHECK(hq_plot_nice_ticks(0, 300, 6, &first, &step) == 7);
  CHECK_ABS(step, 50, 1e-12);
  CHECK(hq_plot_nice_ticks(1, 0, 6, &first, &step) == 0);
  CHECK(hq_plot_nice_ticks(NAN, 1, 6, &first, &step) == 0);
}

static hq_plot *time_history(void) {
  enum { N = 301 };
  static double t[N], b[N], p[N];
  for (int i = 0; i < N; i++) {
    t[i] = 0.1 * i;
    b[i] = 5 * exp(-0.1 * t[i]) * sin(1.5 * t[i]);
    p[i] = i == 150 ? NAN : 3 * cos(1.5 * t[i]);
  }
  hq_plot *pl = hq_plot_alloc(0, 0);
  CHECK(hq_plot_set_title(pl, "Dutch roll <free response>") == HQ_OK);
  CHECK(hq_plot_set_labels(pl, "time [s]", "angle [deg], rate [deg/s]") == HQ_OK);
  CHECK(hq_plot_set_id(pl, "fig-1") == HQ_OK);
  CHECK(hq_plot_line(pl, "beta [deg]", t, b, N) == HQ_OK);
  CHECK(hq_plot_line(pl, "p [deg/s]", t, p, N) == HQ_OK);
  return pl;
}

static void test_time_history(void) {
  hq_plot *pl = time_history();
  hq_status st1, st2;
  char *a = render(pl, &st1), *b = render(pl, &st2);
  CHECK(st1 == HQ_OK && st2 == HQ_OK);
  CHECK(a && b && strcmp(a, b) == 0);
  /* a second, separately built plot gives the same bytes too */
  hq_plot *pl2 = time_history();
  hq_status st3;
  char *c = render(pl2, &st3);
  CHECK(c && a && strcmp(a, c) == 0);
  if (a) {
    const char *head = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"";
    CHECK(strncmp(a, head, strlen(head)) == 0);
    CHECK(strcmp(a + strlen(a) - 7, "</svg>\n") == 0);
    CHECK(check_balanced(a) > 20);
    CHECK(strstr(a, "<title>Dutch roll &lt;free response&gt;</title>") != NULL);
    CHECK(strstr(a, "clipPath id=\"fig-1-clip\"") != NULL);
    CHECK(strstr(a, ">time [s]</text>") != NULL);
    CHECK(strstr(a, ">beta [deg]</text>") != NULL);
    CHECK(strstr(a, ">p [deg/s]</text>") != NULL);
    CHECK(strstr(a, "stroke=\"#0072B2\"") != NULL);   /* Okabe-Ito blue, first series */
    CHECK(strstr(a, "stroke=\"#D55E00\"") != NULL);   /* vermillion, second */
    CHECK(strstr(a, "stroke-dasharray=\"7 3\"") != NULL);
    /* 2 series + the NaN splits the second: 3 data paths; legend: 2 lines */
    CHECK(count_str(a, "<path fill=\"none\"") == 3);
    /* x ticks at 0, 5, ..., 30 s */
    CHECK(strstr(a, ">0</text>") != NULL && strstr(a, ">30</text>") != NULL);
    CHECK(strstr(a, "-0<") == NULL);
  }
  free(a);
  free(b);
  free(c);
  hq_plot_free(pl);
  hq_plot_free(pl2);
}

static void test_chart_and_rootmap(void) {
  /* a Dutch-roll style chart: Level regions, conditions as markers, labelled points */
  hq_plot *pl = hq_plot_alloc(640, 480);
  hq_plot_set_labels(pl, "wn [rad/s]", "zeta [-]");
  hq_plot_set_xrange(pl, 0, 3);
  hq_plot_set_yrange(pl, 0, 0.5);
  double rx[] = {0.4, 3, 3, 0.4}, ry[] = {0.08, 0.08, 0.5, 0.5};
  CHECK(hq_plot_region(pl, "Level 1", rx, ry, 4, 2, 1) == HQ_OK);
  double r2x[] = {0.4, 3, 3, 0.4}, r2y[] = {0.02, 0.02, 0.08, 0.08};
  CHECK(hq_plot_region(pl, "Level 2", r2x, r2y, 4, 3, 0) == HQ_OK);
  double cx[] = {1.1, 1.3}, cy[] = {0.12, 0.07};
  CHECK(hq_plot_scatter(pl, "MLW, xcg 0.25", cx, cy, 2, HQ_MARK_CIRCLE) == HQ_OK);
  CHECK(hq_plot_scatter(pl, "MTOW & aft", cx, cy, 2, HQ_MARK_TRIANGLE) == HQ_OK);
  CHECK(hq_plot_text(pl, 1.1, 0.12, "M 0.25") == HQ_OK);
  hq_status st;
  char *a = render(pl, &st);
  CHECK(st == HQ_OK);
  if (a) {
    CHECK(check_balanced(a) > 10);
    CHECK(strstr(a, "fill-opacity=\"0.15\"") != NULL);
    CHECK(strstr(a, ">MTOW &amp; aft</text>") != NULL);
    CHECK(strstr(a, ">M 0.25</text>") != NULL);
    CHECK(count_str(a, "<circle") == 3);   /* 2 points + legend */
    CHECK(strstr(a, ">0.50</text>") != NULL || strstr(a, ">0.5</text>") != NULL);
  }
  free(a);
  hq_plot_free(pl);

  hq_plot *rm = hq_plot_alloc(0, 0);
  CHECK(hq_plot_rootmap_init(rm, "Eigenvalues") == HQ_OK);
  double re[] = {-0.2, -0.2, -1.5, -0.01}, im[] = {1.1, -1.1, 0, 0};
  CHECK(hq_plot_rootmap_add(rm, "cond 1", re, im, 4, HQ_MARK_CROSS) == HQ_OK);
  double re2[] = {0.05, 0.05}, im2[] = {2, -2};
  CHECK(hq_plot_rootmap_add(rm, "cond 2", re2, im2, 2, HQ_MARK_DIAMOND) == HQ_OK);
  char *b = render(rm, &st);
  CHECK(st == HQ_OK);
  if (b) {
    CHECK(check_balanced(b) > 10);
    CHECK(strstr(b, ">real [1/s]</text>") != NULL);
    CHECK(strstr(b, ">imaginary [rad/s]</text>") != NULL);
    CHECK(count_str(b, "stroke=\"#555555\"") == 2);   /* both zero axes */
  }
  free(b);
  hq_plot_free(rm);
}

static void test_bad_input(void) {
  hq_plot *pl = hq_plot_alloc(0, 0);
  hq_diag d;
  FILE *f = tmpfile();
  CHECK(hq_plot_write(pl, f, &d) == HQ_EINPUT);   /* nothing to draw */
  double x[] = {0, 1}, y[] = {0, 1};
  CHECK(hq_plot_region(pl, "r", x, y, 2, 0, 1) == HQ_EINPUT);
  CHECK(hq_plot_scatter(pl, "s", x, y, 2, HQ_MARK_NMARKERS) == HQ_EINPUT);
  CHECK(hq_plot_line(pl, "l", NULL, y, 2) == HQ_EINPUT);
  CHECK(hq_plot_set_id(pl, "bad id") == HQ_EINPUT);
  CHECK(hq_plot_set_id(pl, "") == HQ_EINPUT);
  CHECK(hq_plot_text(pl, NAN, 0, "x") == HQ_EINPUT);
  CHECK(hq_plot_line(pl, "l", x, y, 2) == HQ_OK);
  hq_plot_set_yrange(pl, 1, 0);
  CHECK(hq_plot_write(pl, f, &d) == HQ_EINPUT);
  hq_plot_set_yrange(pl, NAN, NAN);
  double nx[] = {NAN, NAN};
  hq_plot *p2 = hq_plot_alloc(0, 0);
  CHECK(hq_plot_line(p2, "l", nx, nx, 2) == HQ_OK);
  CHECK(hq_plot_write(p2, f, &d) == HQ_EINPUT);   /* no finite point: no range */
  hq_plot *p3 = hq_plot_alloc(60, 60);
  CHECK(hq_plot_line(p3, "a long legend label", x, y, 2) == HQ_OK);
  CHECK(hq_plot_write(p3, f, &d) == HQ_EINPUT);   /* too small */
  fclose(f);
  hq_plot_free(pl);
  hq_plot_free(p2);
  hq_plot_free(p3);
}

int main(void) {
  test_ticks();
  test_time_history();
  test_chart_and_rootmap();
  test_bad_input();
  CHECK_DONE();
}
