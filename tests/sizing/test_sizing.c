/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sizing optimiser against exhaustive enumeration: on 400 random problems (1 to 8 parts, 1 to
 * 4 hinges, 1 to 4 cases, one or two axes, powers of mixed sign near the region's ends, needs a
 * random fraction of what the region can give), the branch and bound's area equals the least
 * area over every layout of up to three surfaces, each layout judged by a feasibility test
 * written here by another route (the linear programme's vertices: every shared surface at no
 * pitch, all pitch, or the one fractional surface that closes the pitch need), to 1e-12. Also:
 * the margin asked is kept; a need no layout can meet is named; bad problems are refused. The
 * Pareto front of area against margin equals the non-dominated set of every layout enumerated (150
 * small problems), and on medium problems (9 to 12 parts) the search's least area equals an
 * enumeration cut only by the area found so far.
 * On the Flying-V's lattice (models/flying-v/flying-v.avl): a one-part region over the model's
 * elevon (y 21.5 .. 30.5 m, x/c 0.75, section edges) has the planform area aft of the hinge from
 * the file's sections (trapezoids) and the lattice's own elevon Cm derivative (two routes, to
 * 1e-12) (the file's elevon moves alike on both sides: no rolling moment; the region moved
 * opposite has one); the
 * method's discretisation (8 parts of 2.8 % b from the tip, hinges x/c 0.95, 0.85, 0.75, 0.65)
 * at four cases, needs a fraction of what the region gives, sized by branch and bound equals
 * the exhaustive enumeration. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hqkit/sizing.h"
#include "hqkit/vlm.h"

#define MAXS 8       /* the random problems' */
#define MAXH 4
#define MAXC 4
#define ROOMS 12     /* the medium ones' parts */

static uint64_t rng = 0x9E3779B97F4A7C15ull;
static double uniform(void)
{
  rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
  return (double)(rng >> 11) / 9007199254740992.0;
}

typedef struct {
  hq_sizing_problem p;
  double area[MAXH * ROOMS], power[MAXC * MAXH * ROOMS * 2], need[MAXC * 2], limit[MAXC];
} problem;

/* a random problem of up to maxs parts, maxh hinges and maxc cases */
static void make_sized(problem *q, int maxs, int maxh, int maxc)
{
  hq_sizing_problem *p = &q->p;
  p->nstrip = 1 + (int)(uniform() * maxs);
  p->nhinge = 1 + (int)(uniform() * maxh);
  p->ncase = 1 + (int)(uniform() * maxc);
  p->naxes = uniform() < 0.3 ? 1 : 2;
  for (int h = 0; h < p->nhinge; h++)
    for (int s = 0; s < p->nstrip; s++) q->area[h * p->nstrip + s] = (0.5 + uniform()) * (1 + h);
  for (int c = 0; c < p->ncase; c++) {
    q->limit[c] = (10 + 20 * uniform()) * M_PI / 180;
    double total[2] = {0, 0};
    for (int h = 0; h < p->nhinge; h++)
      for (int s = 0; s < p->nstrip; s++)
        for (int a = 0; a < p->naxes; a++) {
          /* pitch weak near the root; an opposite sign now and then */
          double w = a == 0 ? (double)(s + 1) / p->nstrip : 1.0;
          double v = (1 + h) * w * (0.2 + uniform()) * (uniform() < 0.1 ? -0.3 : 1);
          q->power[((c * p->nhinge + h) * p->nstrip + s) * p->naxes + a] = v;
          if (h == p->nhinge - 1) total[a] += fabs(v);
        }
    for (int a = 0; a < p->naxes; a++) q->need[c * p->naxes + a] = uniform() * 0.6 * total[a] * q->limit[c];
  }
  p->area = q->area, p->power = q->power, p->need = q->need, p->limit = q->limit;
}

static void make(problem *q) { make_sized(q, MAXS, MAXH, MAXC); }

/* the feasibility of case c by the programme's vertices */
static int met_by_vertices(const hq_sizing_problem *p, const hq_sizing_layout *l, int c, double t)
{
  double L = t * p->limit[c], pit = 0, rol = 0, sp[4], sr[4];
  int ns = 0;
  for (int j = 0; j < l->nsurf; j++) {
    double a0 = fabs(hq_sizing_surface_power(p, &l->surf[j], c, 0));
    double a1 = p->naxes > 1 ? fabs(hq_sizing_surface_power(p, &l->surf[j], c, 1)) : 0;
    if (l->surf[j].axes == 1) pit += a0 * L;
    else if (l->surf[j].axes == 2) rol += a1 * L;
    else sp[ns] = a0, sr[ns] = a1, ns++;
  }
  const double *need = &p->need[c * p->naxes];
  const double eps = 1e-12;
  if (p->naxes == 1) return pit >= need[0] * (1 - eps);
  int combos = 1;
  for (int k = 0; k < ns; k++) combos *= 2;
  for (int m = 0; m < combos; m++)      /* each shared surface all pitch (bit set) or all roll */
    for (int f = -1; f < ns; f++) {     /* and at most one fractional */
      double P = pit, R = rol;
      for (int k = 0; k < ns; k++)
        if (k != f) { if (m >> k & 1) P += sp[k] * L; else R += sr[k] * L; }
      if (f >= 0) {
        double rest = need[0] - P;
        double a = sp[f] > 0 ? fmin(L, fmax(0, rest / sp[f])) : 0;
        P += sp[f] * a, R += sr[f] * (L - a);
      }
      if (P >= need[0] * (1 - eps) && R >= need[1] * (1 - eps)) return 1;
    }
  return 0;
}

static int layout_met(const hq_sizing_problem *p, const hq_sizing_layout *l, double t)
{
  for (int c = 0; c < p->ncase; c++)
    if (!met_by_vertices(p, l, c, t)) return 0;
  return 1;
}

/* every layout of up to three surfaces (disjoint runs from the tip inboard, each with every
 * hinge and axis set), each shown to visit with its area; visit returns 0 when no layout that adds
 * surfaces to this one is wanted */
typedef int (*visitor)(const hq_sizing_problem *p, const hq_sizing_layout *l, double area, void *ctx);

static void enumerate(const hq_sizing_problem *p, hq_sizing_layout *l, int top, visitor visit, void *ctx, long *count)
{
  (*count)++;
  double area = 0;
  for (int k = 0; k < l->nsurf; k++) area += hq_sizing_surface_area(p, &l->surf[k]);
  if (!visit(p, l, area, ctx) || l->nsurf == 3) return;
  int sets = p->naxes == 1 ? 1 : 3;
  for (int s1 = top; s1 >= 0; s1--)
    for (int s0 = s1; s0 >= 0; s0--)
      for (int h = 0; h < p->nhinge; h++)
        for (int ax = 1; ax <= sets; ax++) {
          l->surf[l->nsurf++] = (hq_sizing_surface){s0, s1, h, (unsigned)ax};
          enumerate(p, l, s0 - 1, visit, ctx, count);
          l->nsurf--;
        }
}

struct least { double t, best; int prune; };

/* the least area that meets every case; with prune, no surfaces added to a layout at or above the
 * least area so far (they only add area): the same least, sooner */
static int least_area(const hq_sizing_problem *p, const hq_sizing_layout *l, double area, void *ctx)
{
  struct least *x = ctx;
  if (area < x->best && layout_met(p, l, x->t)) {
    x->best = area;
    return !x->prune;
  }
  return !x->prune || area < x->best;
}

static double exhaustive_by(const hq_sizing_problem *p, double t, int prune, long *count)
{
  struct least x = {t, INFINITY, prune};
  hq_sizing_layout l;
  memset(&l, 0, sizeof l);
  enumerate(p, &l, p->nstrip - 1, least_area, &x, count);
  return x.best;
}

static double exhaustive(const hq_sizing_problem *p, double t, long *count) { return exhaustive_by(p, t, 0, count); }

static void test_against_enumeration(void)
{
  int agree = 0, none = 0, nseq = 0, smaller = 0;
  long layouts = 0, nodes = 0;
  for (int trial = 0; trial < 400; trial++) {
    problem q;
    make(&q);
    hq_sizing_options o;
    hq_sizing_options_default(&o);
    o.min_margin = trial % 4 == 0 ? 0.1 : 0;
    hq_sizing_layout best;
    hq_sizing_stats st;
    hq_diag d;
    CHECK(hq_sizing_optimal(&q.p, &o, &best, &st, &d) == HQ_OK);
    double ex = exhaustive(&q.p, 1 - o.min_margin, &layouts);
    nodes += st.nodes;
    if (!st.found) {
      CHECK(isinf(ex));
      none++;
      continue;
    }
    CHECK_REL(best.area, ex, 1e-12, 0);
    CHECK(layout_met(&q.p, &best, 1 - o.min_margin));
    if (q.p.naxes == 2 && o.min_margin == 0) { /* never larger than the method's sequential layout */
      hq_sizing_layout seq;
      int found;
      double lim = q.limit[0];
      for (int c = 1; c < q.p.ncase; c++) lim = fmin(lim, q.limit[c]);
      CHECK(hq_sizing_sequential(&q.p, 0.6 * lim, &seq, &found, &d) == HQ_OK);
      if (found) {
        CHECK(layout_met(&q.p, &seq, 1.0) && best.area <= seq.area * (1 + 1e-12));
        nseq++;
        if (best.area < seq.area * (1 - 1e-9)) smaller++;
      }
    }
    CHECK(best.margin >= o.min_margin - 1e-9);
    agree += fabs(best.area - ex) <= 1e-12 * ex;
  }
  printf("optimal = exhaustive in %d of %d problems with a layout (%d with none); %ld layouts enumerated, %ld "
         "branch-and-bound nodes\n", agree, 400 - none, none, layouts, nodes);
  printf("the method's sequential layout found in %d two-axis problems; the optimal one smaller in %d\n", nseq, smaller);
  CHECK(agree == 400 - none && none < 100 && nseq > 50);
}

/* every layout that meets every case, with its area and its margin (1 - the least scale of the
 * limits with which it meets them, by bisection to 1e-12 on the vertex route) */
struct cloud { int n, cap; double (*pt)[2]; };

static int collect(const hq_sizing_problem *p, const hq_sizing_layout *l, double area, void *ctx)
{
  struct cloud *x = ctx;
  if (!layout_met(p, l, 1.0)) return 1;
  double lo = 0, hi = 1;
  if (layout_met(p, l, 0.0)) hi = 0;
  while (hi - lo > 1e-12) {
    double mid = 0.5 * (lo + hi);
    if (layout_met(p, l, mid)) hi = mid;
    else lo = mid;
  }
  if (x->n == x->cap) {
    x->cap = x->cap ? 2 * x->cap : 1024;
    x->pt = realloc(x->pt, (size_t)x->cap * sizeof *x->pt);
    if (!x->pt) abort();
  }
  x->pt[x->n][0] = area, x->pt[x->n][1] = 1 - hi;
  x->n++;
  return 1;
}

static int by_area_then_margin(const void *a, const void *b)
{
  const double *x = a, *y = b;
  if (x[0] != y[0]) return x[0] < y[0] ? -1 : 1;
  return x[1] > y[1] ? -1 : x[1] < y[1];
}

/* The Pareto front against the non-dominated set of every layout (least area first; of areas
 * equal to 1e-12 the most margin; margins closer than the front's step one level), on 150 small
 * random problems (1 to 5 parts, 1 to 3 hinges, 1 to 3 cases): the same number of points, each the
 * same area (1e-12) and margin (1e-9), each layout meeting every case with its margin. */
static void test_pareto_against_enumeration(void)
{
  int agree = 0, points = 0, longest = 0, trials = 150;
  for (int trial = 0; trial < trials; trial++) {
    problem q;
    make_sized(&q, 5, 3, 3);
    struct cloud x = {0, 0, NULL};
    hq_sizing_layout l;
    memset(&l, 0, sizeof l);
    long count = 0;
    enumerate(&q.p, &l, q.p.nstrip - 1, collect, &x, &count);
    if (x.n) qsort(x.pt, (size_t)x.n, sizeof *x.pt, by_area_then_margin);
    double want[256][2];
    int nw = 0;
    for (int i = 0; i < x.n; i++) {
      if (nw && x.pt[i][0] <= want[nw - 1][0] * (1 + 1e-12)) {
        if (x.pt[i][1] > want[nw - 1][1]) want[nw - 1][1] = x.pt[i][1];
        continue;
      }
      if (nw && x.pt[i][1] <= want[nw - 1][1] + HQ_SIZING_PARETO_STEP) continue;
      if (nw < 256) want[nw][0] = x.pt[i][0], want[nw][1] = x.pt[i][1], nw++;
    }
    free(x.pt);
    hq_sizing_layout front[256];
    int n = -1;
    hq_sizing_stats st;
    hq_diag d;
    CHECK(hq_sizing_pareto(&q.p, NULL, 256, front, &n, &st, &d) == HQ_OK && st.complete && st.found == (n > 0));
    CHECK(n == nw);
    int same = n == nw;
    for (int k = 0; k < n && k < nw; k++) {
      CHECK_REL(front[k].area, want[k][0], 1e-12, 0);
      CHECK(fabs(front[k].margin - want[k][1]) <= 1e-9);
      CHECK(layout_met(&q.p, &front[k], 1 - front[k].margin + 1e-9));
      if (k) CHECK(front[k].area > front[k - 1].area && front[k].margin > front[k - 1].margin);
      same = same && fabs(front[k].area - want[k][0]) <= 1e-12 * want[k][0] && fabs(front[k].margin - want[k][1]) <= 1e-9;
    }
    agree += same;
    points += n;
    if (n > longest) longest = n;
  }
  printf("Pareto front = the non-dominated layouts of the enumeration in %d of %d problems (%d points, at most %d)\n",
         agree, trials, points, longest);
  CHECK(agree == trials && longest >= 4);
}

/* Medium random problems (9 to 12 parts, up to 4 hinges and 4 cases, one or two axes): the search's
 * least area equals the enumeration's with its own only cut (a layout at or above the least area
 * so far is not extended), 1e-12; and within max_nodes the search says it stopped. */
static void test_medium(void)
{
  int agree = 0, trials = 40;
  long nodes = 0, layouts = 0;
  for (int trial = 0; trial < trials; trial++) {
    problem q;
    do make_sized(&q, ROOMS, MAXH, MAXC);
    while (q.p.nstrip < 9);
    hq_sizing_options o;
    hq_sizing_options_default(&o);
    o.min_margin = trial % 4 == 1 ? 0.1 : 0;
    hq_sizing_layout best;
    hq_sizing_stats st;
    hq_diag d;
    CHECK(hq_sizing_optimal(&q.p, &o, &best, &st, &d) == HQ_OK && st.complete);
    double ex = exhaustive_by(&q.p, 1 - o.min_margin, 1, &layouts);
    nodes += st.nodes;
    if (!st.found) { CHECK(isinf(ex)); agree++; continue; }
    CHECK_REL(best.area, ex, 1e-12, 0);
    CHECK(layout_met(&q.p, &best, 1 - o.min_margin));
    agree += fabs(best.area - ex) <= 1e-12 * ex;
  }
  printf("medium problems: optimal = pruned enumeration in %d of %d (%ld layouts enumerated, %ld nodes)\n", agree,
         trials, layouts, nodes);
  CHECK(agree == trials);
}

static void test_unmet_and_bad(void)
{
  problem q;
  make(&q);
  q.need[0] = 1e9;   /* no region gives that */
  int axis = -1;
  CHECK(hq_sizing_unmet(&q.p, &axis) == 0 && axis == 0);
  hq_sizing_layout best;
  hq_sizing_stats st;
  hq_diag d;
  CHECK(hq_sizing_optimal(&q.p, NULL, &best, &st, &d) == HQ_OK && !st.found && best.nsurf == 0);
  q.limit[0] = 0;
  CHECK(hq_sizing_optimal(&q.p, NULL, &best, &st, &d) == HQ_EUSAGE);
  CHECK(strstr(d.message, "deflection limit") != NULL);
  make(&q);
  q.need[0] = NAN;
  CHECK(hq_sizing_optimal(&q.p, NULL, &best, &st, &d) == HQ_EUSAGE);
  make(&q);
  q.area[0] = -1;
  CHECK(hq_sizing_optimal(&q.p, NULL, &best, &st, &d) == HQ_EUSAGE && strstr(d.message, "area") != NULL);
  make(&q);
  hq_sizing_options o;
  hq_sizing_options_default(&o);
  o.max_surfaces = 0;
  CHECK(hq_sizing_optimal(&q.p, &o, &best, &st, &d) == HQ_EUSAGE);
}

/* the planform area aft of x/c xh between y0 and y1 of the Flying-V's outer wing sections */
static double planform_aft(double y0, double y1, double xh)
{
  static const double y[] = {15.0, 21.5, 27.25, 30.5, 32.0}, c[] = {18.0, 13.0294, 8.6324, 6.1471, 5.0};
  double a = 0;
  for (int k = 0; k < 4; k++) {
    double lo = fmax(y0, y[k]), hi = fmin(y1, y[k + 1]);
    if (hi <= lo) continue;
    double cl = c[k] + (c[k + 1] - c[k]) * (lo - y[k]) / (y[k + 1] - y[k]);
    double ch = c[k] + (c[k + 1] - c[k]) * (hi - y[k]) / (y[k + 1] - y[k]);
    a += 0.5 * (cl + ch) * (hi - lo);
  }
  return 2 * (1 - xh) * a;   /* both sides */
}

static void test_flying_v(void)
{
  hq_avl *g = NULL;
  hq_diag d;
  if (hq_avl_read("models/flying-v/flying-v.avl", &g, &d)) { fprintf(stderr, "%s\n", d.message); CHECK(0); return; }
  const double tip = hq_avl_surface_span(&g->surfaces[0]), b = g->bref; /* the wing from its root at y 0 */
  /* two routes: the model's elevon as one part */
  double x75 = 0.75;
  hq_vlm_region el = {0, 21.5 / tip, 30.5 / tip, 1, 1, &x75, 1.0, 0};
  hq_sizing_condition c1 = {6 * M_PI / 180, 0.3, 1.0};
  double area1, pw[2];
  CHECK(hq_sizing_candidates_from_lattice(g, NULL, &el, 2, 1, &c1, &area1, pw, &d) == HQ_OK);
  hq_vlm_options vo;
  hq_vlm_options_default(&vo);
  vo.mach = 0.3;
  hq_vlm *v = NULL;
  hq_vlm_result *r = NULL;
  CHECK(hq_vlm_alloc(g, &vo, &v, &d) == HQ_OK && hq_vlm_result_alloc(v, &r, &d) == HQ_OK);
  if (v && r) {
    hq_vlm_cond cond;
    hq_vlm_cond_init(v, &cond, c1.alpha);
    CHECK(hq_vlm_solve(v, &cond, r, &d) == HQ_OK);
    int j = HQ_VLM_D_NBASE + hq_avl_control_index(g, "elevon");
    double cm = r->dc[j * HQ_VLM_NCOEF + HQ_VLM_CM], cl = r->dc[j * HQ_VLM_NCOEF + HQ_VLM_CROLL_B];
    printf("elevon as one part: Cm %.10f per rad (the lattice's elevon %.10f), Cl antisymmetric %.6f; area %.4f m^2\n",
           pw[0], cm, pw[1], area1);
    CHECK_REL(pw[0], cm, 1e-12, 1e-15);
    CHECK(fabs(cl) < 1e-12 && fabs(pw[1]) > 0.01 * fabs(pw[0]));
    CHECK_REL(area1, planform_aft(21.5, 30.5, 0.75), 1e-12, 0);
  }
  hq_vlm_result_free(r);
  hq_vlm_free(v);

  /* the method's discretisation */
  static const double xh[4] = {0.95, 0.85, 0.75, 0.65};
  double y0 = tip - 8 * 0.028 * b;
  hq_vlm_region rg = {0, y0 / tip, 1.0, 8, 4, xh, 1.0, 0};
  static const hq_sizing_condition cases[4] = {
    {12 * M_PI / 180, 0.2, 1.0}, {8 * M_PI / 180, 0.3, 1.0}, {4 * M_PI / 180, 0.6, 1.0}, {2.5 * M_PI / 180, 0.85, 1.0}};
  static double area[32], power[4 * 32 * 2], need[8], limit[4];
  CHECK(hq_sizing_candidates_from_lattice(g, NULL, &rg, 2, 4, cases, area, power, &d) == HQ_OK);
  /* the region is made of whole lattice strips (by their centres), so its edge at y0 is the
   * nearest strip edge: within a strip's width (under 1 m here) of the planform from y0 */
  double total = 0;
  for (int s = 0; s < 8; s++) total += area[2 * 8 + s];
  double planform = planform_aft(y0, tip, 0.75), strip = planform_aft(y0 - 0.5, y0 + 0.5, 0.75);
  printf("the method's region y %.2f .. %.2f m: area aft of x/c 0.75 %.4f m^2 (the planform from y %.2f %.4f, a "
         "metre of span %.4f)\n", y0, tip, total, y0, planform, strip);
  CHECK(fabs(total - planform) < strip);
  for (int c = 0; c < 4; c++) {
    limit[c] = 25 * M_PI / 180;
    double sum[2] = {0, 0};
    for (int s = 0; s < 8; s++)
      for (int a = 0; a < 2; a++) sum[a] += fabs(power[((c * 4 + 3) * 8 + s) * 2 + a]);
    need[c * 2 + 0] = (0.15 + 0.1 * c) * sum[0] * limit[c];   /* pitch: more at speed, say */
    need[c * 2 + 1] = (0.45 - 0.1 * c) * sum[1] * limit[c];   /* roll: more at low speed */
  }
  hq_sizing_problem p = {8, 4, 4, 2, area, power, need, limit};
  hq_sizing_layout best;
  hq_sizing_stats st;
  CHECK(hq_sizing_optimal(&p, NULL, &best, &st, &d) == HQ_OK && st.found);
  long count = 0;
  double ex = exhaustive(&p, 1.0, &count);
  printf("the method's discretisation: least area %.4f m^2 by branch and bound (%ld nodes), %.4f m^2 by enumerating %ld "
         "layouts; margin %.4f at case %d\n", best.area, st.nodes, ex, count, best.margin, best.critical_case + 1);
  for (int k = 0; k < best.nsurf; k++)
    printf("  surface %d: parts %d..%d, hinge x/c %.2f, axes %s\n", k + 1, best.surf[k].s0 + 1, best.surf[k].s1 + 1,
           xh[best.surf[k].hinge], best.surf[k].axes == 3 ? "pitch+roll" : best.surf[k].axes == 1 ? "pitch" : "roll");
  CHECK_REL(best.area, ex, 1e-12, 0);
  CHECK(st.complete);
  hq_sizing_layout seq;
  int found = 0;
  CHECK(hq_sizing_sequential(&p, 15 * M_PI / 180, &seq, &found, &d) == HQ_OK);
  if (found) {
    printf("the method's sequential procedure (aileron for 15 deg): area %.4f m^2, the optimal layout %.1f %% less\n",
           seq.area, 100 * (1 - best.area / seq.area));
    for (int k = 0; k < seq.nsurf; k++)
      printf("  surface %d: parts %d..%d, hinge x/c %.2f, axes %s\n", k + 1, seq.surf[k].s0 + 1, seq.surf[k].s1 + 1,
             xh[seq.surf[k].hinge], seq.surf[k].axes == 3 ? "pitch+roll" : "pitch");
    CHECK(layout_met(&p, &seq, 1.0) && best.area <= seq.area);
  }
  /* stopped early: a layout that meets every case, or none, and the search says it stopped */
  hq_sizing_options o;
  hq_sizing_options_default(&o);
  o.max_nodes = 1000;
  hq_sizing_layout early;
  CHECK(hq_sizing_optimal(&p, &o, &early, &st, &d) == HQ_OK && !st.complete && st.nodes == 1000);
  if (st.found) CHECK(early.area >= best.area && layout_met(&p, &early, 1.0));
  hq_avl_free(g);
}

int main(void)
{
  test_flying_v();
  test_against_enumeration();
  test_pareto_against_enumeration();
  test_medium();
  test_unmet_and_bad();
  CHECK_DONE();
}
