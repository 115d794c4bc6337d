/* SPDX-License-Identifier: GPL-3.0-or-later */
/* WLS allocation against an independent reference (alloc_reference.h: interior point and QR
 * polish in long double) on random cases: 3 axes, 4 to 32 surfaces, random B, boxes, preferred
 * deflections, weights and demands (attainable, on the edge, beyond); cold and warm starts.
 * Then demands inside the attainable set (met to O(1/gamma), exactly at a large gamma) and the
 * axis priority of W_v outside it. */
#include <stdio.h>

#include "alloc_reference.h"
#include "check.h"
#include "hqkit/allocation.h"

/* a random case: B with rows of different sizes, boxes off centre (some one-sided, a few locked),
 * u_d inside or outside the box, weights over two decades */
static void random_case(ref_case *c, int m, int kind)
{
  c->m = m;
  for (int a = 0; a < 3; a++) {
    double row = pow(10, uniform(-1, 0.5));
    for (int i = 0; i < m; i++) c->B[a * m + i] = row * uniform(-1, 1);
    c->wv[a] = pow(10, uniform(0, 2));
  }
  for (int i = 0; i < m; i++) {
    double centre = uniform(-0.3, 0.3), half = uniform(0.02, 0.5);
    c->lo[i] = centre - half, c->hi[i] = centre + half;
    if (urand() < 0.05) c->lo[i] = c->hi[i] = centre; /* a locked surface */
    c->ud[i] = urand() < 0.5 ? 0 : uniform(-0.6, 0.6);
    c->wu[i] = pow(10, uniform(-0.5, 0.5));
  }
  c->gamma = 1e6;
  double uf[REF_MAXM];
  for (int i = 0; i < m; i++) uf[i] = uniform(c->lo[i], c->hi[i]);
  double scale = kind == 0 || kind == 3 ? 1 : kind == 1 ? uniform(1, 1.5) : uniform(2, 10);
  if (kind == 3) memcpy(c->uf, uf, sizeof uf);
  for (int a = 0; a < 3; a++) {
    double t = 0;
    for (int i = 0; i < m; i++) t += c->B[a * m + i] * uf[i];
    c->v[a] = scale * t;
  }
}

static hq_alloc_problem problem_of(const ref_case *c)
{
  hq_alloc_problem p = {.m = c->m, .B = c->B, .v = c->v, .umin = c->lo, .umax = c->hi, .ud = c->ud,
                        .wv = c->wv, .wu = c->wu, .gamma = c->gamma};
  return p;
}

/* Demands v = B u' with u' in the box. At gamma 1e6 the optimum's moment error obeys the
 * documented bound gamma |W_v (B u - v)|^2 <= |W_u (u' - u_d)|^2 (J(u) <= J(u')); at gamma 1e14
 * the single-stage solution is the two-stage one: B u = v to 1e-9. */
static void test_attainable(void)
{
  enum { NCASES = 1000 };
  double worst6 = 0, worst14 = 0, worst_bound = 0;
  for (int n = 0; n < NCASES; n++) {
    ref_case c;
    int m = 4 + n % 29;
    random_case(&c, m, 3); /* kind 3: attainable, u' kept */
    hq_alloc_problem p = problem_of(&c);
    hq_allocator al;
    hq_diag d;
    hq_alloc_info info;
    double u[REF_MAXM];
    CHECK(hq_allocator_init(&al, m, &d) == HQ_OK);
    CHECK(hq_alloc_wls(&al, &p, u, &info, &d) == HQ_OK);
    double err = 0, lhs = 0, rhs = 0;
    for (int a = 0; a < 3; a++) {
      err = fmax(err, fabs(info.residual[a]));
      lhs += c.gamma * pow(c.wv[a] * info.residual[a], 2);
    }
    for (int i = 0; i < m; i++) rhs += pow(c.wu[i] * (c.uf[i] - c.ud[i]), 2);
    CHECK(lhs <= rhs * (1 + 1e-9));
    worst_bound = fmax(worst_bound, lhs / rhs);
    worst6 = fmax(worst6, err);
    p.gamma = 1e14;
    hq_allocator_reset(&al);
    CHECK(hq_alloc_wls(&al, &p, u, &info, &d) == HQ_OK);
    for (int a = 0; a < 3; a++) worst14 = fmax(worst14, fabs(info.residual[a]));
  }
  CHECK(worst14 <= 1e-9);
  printf("%d attainable demands: largest |B u - v| %.3g at gamma 1e6 (gamma |W_v e|^2 at most %.3g of |W_u (u' - u_d)|^2),"
         " %.3g at gamma 1e14\n", NCASES, worst6, worst_bound, worst14);
}

/* Beyond the attainable set, with W_v weighting pitch over roll over yaw (100, 1e4, 1): a pitch
 * demand the surfaces can meet alone, with roll and yaw demands they cannot. The weighted form
 * is not a strict priority: its optimum satisfies g . (u' - u) >= 0 for every u' in the box
 * (g = W_u^2 (u - u_d) + gamma B' W_v^2 e), so at a u' meeting pitch alone (e'_pitch ~ 0),
 *   wv_p^2 e_p^2 <= wv_p^2 |e_p e'_p| + sum_other wv_o^2 |e_o| |e'_o - e_o| + |W_u^2 (u - u_d) . (u' - u)| / gamma,
 * the pitch error small as (wv_o / wv_p) times the others'. Checked, and compared with equal
 * weights. */
static void test_priority(void)
{
  enum { NCASES = 300 };
  double worst_ratio = 0, sum_p = 0, sum_p_equal = 0, sum_r = 0;
  int n_used = 0;
  for (int n = 0; n < NCASES; n++) {
    ref_case c;
    int m = 4 + n % 29;
    random_case(&c, m, 3);
    c.wv[0] = 100, c.wv[1] = 1e4, c.wv[2] = 1;
    for (int i = 0; i < m; i++) c.wu[i] = 1, c.ud[i] = 0;
    /* roll and yaw far beyond what the surfaces can give */
    double reach[3] = {0, 0, 0};
    for (int a = 0; a < 3; a++)
      for (int i = 0; i < m; i++) reach[a] += fabs(c.B[a * m + i]) * fmax(fabs(c.lo[i]), fabs(c.hi[i]));
    c.v[0] = 3 * reach[0] * (urand() < 0.5 ? -1 : 1);
    c.v[2] = 3 * reach[2] * (urand() < 0.5 ? -1 : 1);
    hq_diag d;
    hq_alloc_info info, info1;
    double u[REF_MAXM], u1[REF_MAXM];
    /* u': pitch alone (the other rows zero) at a large gamma: e'_pitch at rounding level */
    ref_case c1 = c;
    for (int i = 0; i < m; i++) c1.B[0 * m + i] = c1.B[2 * m + i] = 0;
    c1.v[0] = c1.v[2] = 0;
    hq_alloc_problem p1 = problem_of(&c1);
    p1.gamma = 1e14;
    hq_allocator al;
    CHECK(hq_allocator_init(&al, m, &d) == HQ_OK);
    CHECK(hq_alloc_wls(&al, &p1, u1, &info1, &d) == HQ_OK);
    hq_alloc_problem p = problem_of(&c);
    hq_allocator_reset(&al);
    CHECK(hq_alloc_wls(&al, &p, u, &info, &d) == HQ_OK);
    double e1[3];
    for (int a = 0; a < 3; a++) {
      e1[a] = -c.v[a];
      for (int i = 0; i < m; i++) e1[a] += c.B[a * m + i] * u1[i];
    }
    const double *e = info.residual;
    double rhs = c.wv[1] * c.wv[1] * fabs(e[1] * e1[1]), dot = 0;
    for (int a = 0; a < 3; a += 2) rhs += c.wv[a] * c.wv[a] * fabs(e[a]) * fabs(e1[a] - e[a]);
    for (int i = 0; i < m; i++) dot += (u[i] - c.ud[i]) * (u1[i] - u[i]);
    rhs += fabs(dot) / c.gamma;
    double lhs = c.wv[1] * c.wv[1] * e[1] * e[1];
    CHECK(lhs <= rhs * (1 + 1e-9) + 1e-30);
    worst_ratio = fmax(worst_ratio, lhs / rhs);
    /* the same with equal weights */
    double one[3] = {1, 1, 1}, ue[REF_MAXM];
    p.wv = one;
    hq_allocator_reset(&al);
    CHECK(hq_alloc_wls(&al, &p, ue, &info1, &d) == HQ_OK);
    sum_p += fabs(e[1]) / reach[1];
    sum_p_equal += fabs(info1.residual[1]) / reach[1];
    sum_r += fabs(e[0]) / fabs(c.v[0]);
    n_used++;
  }
  printf("priority (W_v pitch 1e4, roll 100, yaw 1), %d demands with pitch attainable alone, roll and yaw 3x beyond reach:\n"
         "  the bound holds (lhs/rhs at most %.3g); mean pitch error %.3g of the pitch reach (%.3g with equal weights),"
         " mean roll error %.3g of its demand\n",
         n_used, worst_ratio, sum_p / n_used, sum_p_equal / n_used, sum_r / n_used);
}

int main(void)
{
  enum { NCASES = 1200 };
  double worst = 0, worst_warm = 0;
  long iters_cold = 0, iters_warm = 0, iters_cold2 = 0, ref_fail = 0;
  int nsat_total = 0;
  for (int n = 0; n < NCASES; n++) {
    ref_case c;
    int m = 4 + n % 29;
    random_case(&c, m, n % 3);
    double uref[REF_MAXM], u[REF_MAXM], uw[REF_MAXM];
    if (ref_solve(&c, uref) < 0) { ref_fail++; continue; }
    hq_alloc_problem p = problem_of(&c);
    hq_allocator al;
    hq_diag d;
    CHECK(hq_allocator_init(&al, m, &d) == HQ_OK);
    hq_alloc_info info;
    CHECK(hq_alloc_wls(&al, &p, u, &info, &d) == HQ_OK);
    iters_cold += info.iterations;
    nsat_total += info.nsaturated;
    double e = 0;
    for (int i = 0; i < m; i++) e = fmax(e, fabs(u[i] - uref[i]));
    if (e > worst) worst = e;
    if (e > 1e-9) fprintf(stderr, "case %d (m %d, kind %d): |u - u_ref| = %.3g\n", n, m, n % 3, e);
    /* warm: the next demand nearby, from this call's working set, against a cold start */
    for (int a = 0; a < 3; a++) c.v[a] *= 1 + 0.02 * uniform(-1, 1);
    CHECK(hq_alloc_wls(&al, &p, uw, &info, &d) == HQ_OK);
    iters_warm += info.iterations;
    hq_allocator cold;
    CHECK(hq_allocator_init(&cold, m, &d) == HQ_OK);
    CHECK(hq_alloc_wls(&cold, &p, u, &info, &d) == HQ_OK);
    iters_cold2 += info.iterations;
    e = 0;
    for (int i = 0; i < m; i++) e = fmax(e, fabs(uw[i] - u[i]));
    if (e > worst_warm) worst_warm = e;
  }
  CHECK(ref_fail == 0);
  CHECK(worst <= 1e-9);
  CHECK(worst_warm <= 1e-12);
  printf("WLS vs reference, %d random cases (4..32 surfaces, gamma 1e6): largest |u - u_ref| %.3g rad; reference failures %ld\n",
         NCASES, worst, ref_fail);
  printf("  a 2%% change of demand warm-started from the last working set: largest |u_warm - u_cold| %.3g rad,\n"
         "  mean iterations %.2f warm against %.2f cold (first demands %.2f cold); mean saturated surfaces %.2f\n",
         worst_warm, (double)iters_warm / NCASES, (double)iters_cold2 / NCASES, (double)iters_cold / NCASES,
         (double)nsat_total / NCASES);
  test_attainable();
  test_priority();
  CHECK_DONE();
}
