/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Mode identification: published F-16 and AVL models, constructed cases with known content,
 * mode parameters, determinism, bad inputs. */
#include <complex.h>

#include "check.h"
#include "hqkit/linear/modes.h"
#include "lin_data.h"

#define DATA "tests/linear/data/"
#define MAXN 16

static hq_mode modes[MAXN];
static size_t nmodes;

static hq_status identify(size_t n, const double *A, const char *const *names,
                          const hq_modes_options *opt) {
  hq_diag d;
  hq_modes_workspace *w = hq_modes_alloc(n);
  hq_status st = hq_modes_identify(w, n, A, names, opt, modes, &nmodes, &d);
  if (st) fprintf(stderr, "identify: %s\n", d.message);
  hq_modes_free(w);
  return st;
}

static const hq_mode *find_mode(const char *name, int nth) {
  for (size_t i = 0; i < nmodes; i++)
    if (strcmp(modes[i].name, name) == 0 && nth-- == 0) return &modes[i];
  return NULL;
}

static int count_mode(const char *name) {
  int c = 0;
  for (size_t i = 0; i < nmodes; i++) c += strcmp(modes[i].name, name) == 0;
  return c;
}

static void test_f16_longitudinal(void) {
  double A[16], wre[4], wim[4];
  CHECK(lin_read_rows(DATA "f16_linear_longitudinal_nominal.csv", "A", 2, 4, A, 4) == 4);
  CHECK(lin_read_f16_eigs(DATA "f16_eigenvalues.csv", "long_published", wre, wim, 4) == 3);
  const char *names[] = {"VT", "alpha", "theta", "q"};
  double scale[] = {1.0 / 502.0, 1.0, 1.0, 1.0}; /* VT in ft/s, trim 502 ft/s */
  hq_modes_options opt = {scale, NULL, 0, 0.0};
  CHECK(identify(4, A, names, &opt) == HQ_OK);
  CHECK(nmodes == 3);
  /* Stevens & Lewis (README of data/f16-stevens-lewis): at xcg = 0.35 the short period splits
   * into two real roots, -1.9118 and +0.09755; the phugoid stays -0.1507 +- 0.1153j.
   * Values from f16_eigenvalues.csv, 1e-4 relative. */
  CHECK(count_mode("short period (split, real)") == 2);
  const hq_mode *s1 = find_mode("short period (split, real)", 0);
  const hq_mode *s2 = find_mode("short period (split, real)", 1);
  const hq_mode *ph = find_mode("phugoid", 0);
  CHECK(s1 && s2 && ph);
  if (!s1 || !s2 || !ph) return;
  CHECK(s1->kind == HQ_MODE_SHORT_PERIOD_SPLIT && ph->kind == HQ_MODE_PHUGOID);
  CHECK_REL(s1->re, wre[0], 1e-4, 0.0);
  CHECK_REL(s2->re, wre[1], 1e-4, 0.0);
  CHECK_REL(ph->re, wre[2], 1e-4, 0.0);
  CHECK_REL(ph->im, wim[2], 1e-4, 0.0);
  CHECK_REL(ph->wn, 0.18976, 1e-4, 0.0); /* f16_eigenvalues.csv omega_n */
  CHECK_ABS(ph->zeta, 0.7941, 5e-5);     /* printed with 4 decimals */
  CHECK_REL(ph->period, 2.0 * 3.14159265358979 / ph->im, 1e-12, 0.0);
  CHECK_REL(ph->t_half, log(2.0) / 0.15070, 1e-4, 0.0);
  CHECK(isnan(ph->tau) && isnan(ph->t_double));
  /* README: "unstable real root (time to double = 7.1 s)" */
  CHECK_ABS(s2->t_double, 7.1, 0.05);
  CHECK_REL(s2->tau, 1.0 / 0.09755, 1e-4, 0.0);
  CHECK_ABS(s2->zeta, -1.0, 0.0);
  CHECK(isnan(s2->t_half) && isnan(s2->period));
  CHECK_REL(s1->tau, 1.0 / 1.91177, 1e-4, 0.0);
  CHECK_ABS(s1->zeta, 1.0, 0.0);
  CHECK_ABS(s1->group[HQ_MG_LONGITUDINAL], 1.0, 1e-15);
  CHECK(s1->dominant == 1 || s1->dominant == 3); /* alpha or q */
}

/* phi-component over beta-component of the Dutch-roll eigenvector, solved directly:
 * v_beta = 1, rows 2..4 of (A - lambda I) v = 0 by Cramer's rule. */
static double phi_beta_direct(const double *A, double complex lam) {
  double complex M[3][3], rhs[3];
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) M[i][j] = A[(i + 1) * 4 + j + 1] - (i == j ? lam : 0.0);
    rhs[i] = -A[(i + 1) * 4 + 0];
  }
  double complex det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                       M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                       M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  double complex d0 = rhs[0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                      M[0][1] * (rhs[1] * M[2][2] - M[1][2] * rhs[2]) +
                      M[0][2] * (rhs[1] * M[2][1] - M[1][1] * rhs[2]);
  return cabs(d0 / det);
}

static void test_f16_lateral(void) {
  double A[16], wre[4], wim[4];
  CHECK(lin_read_rows(DATA "f16_linear_lateral_nominal.csv", "A", 2, 4, A, 4) == 4);
  CHECK(lin_read_f16_eigs(DATA "f16_eigenvalues.csv", "lat_published", wre, wim, 4) == 3);
  const char *names[] = {"beta", "phi", "p", "r"};
  CHECK(identify(4, A, names, NULL) == HQ_OK); /* all states in rad and rad/s: scale 1 */
  CHECK(nmodes == 3);
  const hq_mode *roll = find_mode("roll subsidence", 0), *dr = find_mode("dutch roll", 0),
                *sp = find_mode("spiral", 0);
  CHECK(roll && dr && sp);
  if (!roll || !dr || !sp) return;
  /* Stevens & Lewis via f16_eigenvalues.csv: roll -3.61521, Dutch roll -0.42264 +- 3.06337j
   * (wn 3.09239, zeta 0.1367), spiral -0.01630; 1e-4 relative (printed-digit floors). */
  CHECK_REL(roll->re, wre[0], 1e-4, 0.0);
  CHECK_REL(dr->re, wre[1], 1e-4, 0.0);
  CHECK_REL(dr->im, wim[1], 1e-4, 0.0);
  CHECK_REL(dr->wn, 3.09239, 1e-4, 0.0);
  CHECK_ABS(dr->zeta, 0.1367, 5e-5);
  CHECK_REL(sp->re, wre[2], 1e-4, 5e-6);
  /* README hq section: tau_R = 1/3.615 = 0.28 s; Dutch roll zeta*wn 0.42 */
  CHECK_REL(roll->tau, 1.0 / 3.615, 1e-3, 0.0);
  CHECK_ABS(dr->zeta * dr->wn, 0.42, 0.005);
  CHECK_REL(dr->phi_beta, phi_beta_direct(A, dr->re + I * dr->im), 1e-9, 0.0);
  CHECK(dr->phi_beta > 2.0 && dr->phi_beta < 2.5);
  CHECK(isnan(roll->phi_beta) && isnan(sp->phi_beta));
  CHECK_ABS(dr->group[HQ_MG_LATERAL], 1.0, 1e-15);
  CHECK(sp->t_half > 42.0 && sp->t_half < 43.0); /* ln2/0.0163 */
}

static void read_avl(double *A) {
  double M[12 * 15];
  CHECK(lin_read_rows(DATA "avl_plane_system_matrix_shipped.csv", NULL, 1, 15, M, 12) == 12);
  for (int i = 0; i < 12; i++)
    for (int j = 0; j < 12; j++) A[i * 12 + j] = M[i * 15 + j];
}

static void test_avl(void) {
  double A[144];
  read_avl(A);
  /* AVL state order and units (CSV header): u, w, v ft/s; q, p, r rad/s; the, phi, psi rad;
   * x, y, z ft. Velocities and positions scaled by 1/V, V = 64.5394 ft/s. */
  const double V = 64.5394;
  const char *names[] = {"u", "w", "q", "the", "v", "p", "r", "phi", "x", "y", "z", "psi"};
  double scale[12] = {1 / V, 1 / V, 1, 1, 1 / V, 1, 1, 1, 1 / V, 1 / V, 1 / V, 1};
  hq_modes_options opt = {scale, NULL, 0, 0.0};
  CHECK(identify(12, A, names, &opt) == HQ_OK);
  CHECK(nmodes == 9); /* roll, spiral, three pairs and four zero roots */
  const hq_mode *roll = find_mode("roll subsidence", 0), *dr = find_mode("dutch roll", 0),
                *spi = find_mode("spiral", 0), *sp = find_mode("short period", 0),
                *ph = find_mode("phugoid", 0);
  CHECK(roll && dr && spi && sp && ph);
  if (!roll || !dr || !spi || !sp || !ph) return;
  /* plane.eig shipped with AVL; tolerances as in test_eigen (4-decimal matrix print) */
  CHECK_REL(roll->re, -12.907391, 5e-4, 0.0);
  CHECK_REL(dr->re, -0.24627495, 5e-4, 0.0);
  CHECK_REL(dr->im, 2.0653901, 5e-4, 0.0);
  CHECK_REL(spi->re, 0.92339096e-2, 3e-3, 0.0);
  CHECK_REL(sp->re, -7.0458219, 5e-4, 0.0);
  CHECK_REL(sp->im, 6.6507334, 5e-4, 0.0);
  CHECK_REL(ph->re, -0.40459605e-2, 3e-3, 0.0);
  CHECK_REL(ph->im, 0.56021121, 5e-4, 0.0);
  CHECK(spi->t_double > 74.0 && spi->t_double < 76.0); /* ln2/0.009234 = 75.1 s */
  /* x, y, z and the psi -> y chain: four zero roots */
  CHECK(count_mode("position") == 3);
  CHECK(count_mode("altitude") == 1);
  const hq_mode *pos = find_mode("position", 0);
  CHECK(pos && isnan(pos->zeta) && isnan(pos->tau) && pos->wn == 0.0);
  /* slow spiral: most of its energy is heading/position, yet it is named from the rest */
  CHECK(spi->group[HQ_MG_HEADING_POSITION] > 0.9);

  /* without the integrator states (8 x 8 dynamic block) the same five modes remain */
  double A8[64];
  for (int i = 0; i < 8; i++)
    for (int j = 0; j < 8; j++) A8[i * 8 + j] = A[i * 12 + j];
  CHECK(identify(8, A8, names, &opt) == HQ_OK);
  CHECK(nmodes == 5);
  CHECK(count_mode("roll subsidence") == 1 && count_mode("dutch roll") == 1 &&
        count_mode("spiral") == 1 && count_mode("short period") == 1 &&
        count_mode("phugoid") == 1);
}

/* Constructed: speed/theta block with two real roots, alpha/q block with a pair. */
static void test_phugoid_split(void) {
  const double A[16] = {-0.05, 0.0, -9.81, 0.0, /* VT (m/s) */
                        0.0, -1.0, 0.0, 1.0,    /* alpha */
                        -0.002, 0.0, 0.0, 0.0,  /* theta */
                        0.0, -4.0, 0.0, -1.5};  /* q */
  const char *names[] = {"VT", "alpha", "theta", "q"};
  double scale[] = {1.0 / 100.0, 1, 1, 1};
  hq_modes_options opt = {scale, NULL, 0, 0.0};
  CHECK(identify(4, A, names, &opt) == HQ_OK);
  CHECK(nmodes == 3);
  /* exact roots: speed/theta block s^2 + 0.05 s - 0.01962, alpha/q s^2 + 2.5 s + 5.5 */
  double disc = sqrt(0.05 * 0.05 + 4 * 0.01962);
  const hq_mode *p1 = find_mode("phugoid (split, real)", 0),
                *p2 = find_mode("phugoid (split, real)", 1), *sp = find_mode("short period", 0);
  CHECK(p1 && p2 && sp);
  if (!p1 || !p2 || !sp) return;
  CHECK_REL(p1->re, (-0.05 - disc) / 2, 1e-12, 0.0);
  CHECK_REL(p2->re, (-0.05 + disc) / 2, 1e-12, 0.0);
  CHECK_REL(sp->re, -1.25, 1e-12, 0.0);
  CHECK_REL(sp->im, sqrt(5.5 - 1.25 * 1.25), 1e-12, 0.0);
  CHECK_REL(sp->wn, sqrt(5.5), 1e-12, 0.0);
  CHECK_REL(sp->zeta, 1.25 / sqrt(5.5), 1e-12, 0.0);
  CHECK_REL(sp->t_half, log(2.0) / 1.25, 1e-12, 0.0);
  CHECK_ABS(sp->class_share[HQ_SC_SPEED], 0.0, 1e-15);
  CHECK_ABS(p1->class_share[HQ_SC_ALPHA], 0.0, 1e-15);
}

/* Constructed lateral model: a slow roll-bank oscillation (phi, p; roll and spiral roots
 * merged) coupled to a Dutch roll (beta, r) through gravity (0.05 phi in beta') and the
 * sideslip/yaw terms of p'. Its sideslip stays small: rho ~ (0.5 / 1.75)^2. */
static void test_roll_spiral(void) {
  const double A[16] = {-0.2, 0.05, 0.0, -1.0, /* beta */
                        0.0, 0.0, 1.0, 0.0,    /* phi */
                        -1.0, -0.25, -0.6, 0.2, /* p */
                        3.0, 0.0, -0.05, -0.3}; /* r */
  const char *names[] = {"beta", "phi", "p", "r"};
  CHECK(identify(4, A, names, NULL) == HQ_OK);
  CHECK(nmodes == 2);
  const hq_mode *rs = find_mode("roll-spiral (coupled)", 0), *dr = find_mode("dutch roll", 0);
  CHECK(rs && dr);
  if (!rs || !dr) return;
  CHECK(rs->oscillatory && dr->oscillatory);
  /* uncoupled blocks give s^2 + 0.6 s + 0.25 and s^2 + 0.5 s + 3.06; coupling moves them a bit */
  CHECK_ABS(rs->wn, 0.5, 0.1);
  CHECK_ABS(dr->wn, sqrt(3.06), 0.1);
  CHECK(rs->class_share[HQ_SC_P] + rs->class_share[HQ_SC_PHI] > 0.9);
  CHECK(dr->phi_beta > 0.0 && isnan(rs->phi_beta));
  CHECK_REL(rs->wn * rs->wn, rs->re * rs->re + rs->im * rs->im, 1e-12, 0.0);
}

/* F-16 longitudinal with an engine lag (power_1, percent) and a first-order elevator
 * actuator (deg), both upstream of the airframe. */
static void test_actuator_engine(void) {
  double L[16], B[4], A[36] = {0};
  CHECK(lin_read_rows(DATA "f16_linear_longitudinal_nominal.csv", "A", 2, 4, L, 4) == 4);
  CHECK(lin_read_rows(DATA "f16_linear_longitudinal_nominal.csv", "B_elevator_deg", 2, 1, B, 4) == 4);
  for (int i = 0; i < 4; i++) {
    for (int j = 0; j < 4; j++) A[i * 6 + j] = L[i * 4 + j];
    A[i * 6 + 5] = B[i]; /* elevator state in deg drives the airframe through B */
  }
  A[0 * 6 + 4] = 0.25;   /* constructed: VT' per percent power, ft/s^2 */
  A[4 * 6 + 4] = -1.0;   /* engine lag 1/tau = 1 (rtau at small power changes) */
  A[5 * 6 + 5] = -20.2;  /* actuator 20.2/(s + 20.2), as in the book's lateral example */
  const char *names[] = {"VT", "alpha", "theta", "q", "power_1", "elevator"};
  double scale[] = {1.0 / 502.0, 1, 1, 1, 1.0 / 100.0, 3.14159265358979 / 180.0};
  const char *act[] = {"elevator"};
  hq_modes_options opt = {scale, act, 1, 0.0};
  CHECK(identify(6, A, names, &opt) == HQ_OK);
  CHECK(nmodes == 5);
  const hq_mode *ac = find_mode("actuator elevator", 0), *en = find_mode("engine", 0);
  CHECK(ac && en);
  if (!ac || !en) return;
  CHECK(ac->kind == HQ_MODE_ACTUATOR && en->kind == HQ_MODE_ENGINE);
  CHECK_REL(ac->re, -20.2, 1e-12, 0.0);
  CHECK_REL(ac->tau, 1.0 / 20.2, 1e-12, 0.0);
  CHECK_REL(en->re, -1.0, 1e-12, 0.0);
  CHECK(ac->group[HQ_MG_ACTUATOR] > 0.3 && en->group[HQ_MG_ENGINE] > 0.3);
  /* the airframe modes are unchanged by the upstream states */
  CHECK(count_mode("short period (split, real)") == 2 && count_mode("phugoid") == 1);
  const hq_mode *ph = find_mode("phugoid", 0);
  CHECK(ph != NULL);
  if (ph) CHECK_REL(ph->re, -0.15070, 1e-4, 0.0);
  /* not listed as an actuator: "elevator" is an unclassified state */
  opt.n_actuators = 0;
  CHECK(identify(6, A, names, &opt) == HQ_OK);
  CHECK(find_mode("actuator elevator", 0) == NULL && count_mode("unknown") == 1);
}

/* Conventional short period and phugoid: Navion derivatives (u0 = 176 ft/s) as tabulated in
 * R. C. Nelson, Flight Stability and Automatic Control, 2nd ed. (Example 4.2 there). The book
 * gives roots -2.51 +- 2.59i and -0.017 +- 0.213i; quoted from memory, not checked against
 * the book, so only 1 % (the book's roots come from its own rounded arithmetic). */
static void test_conventional(void) {
  const double g = 32.2, u0 = 176.0, Xu = -0.045, Xw = 0.036, Zu = -0.369, Zw = -2.02,
               Mu = 0.0, Mw = -0.05, Mwd = -0.0051, Mq = -2.05;
  const double A[16] = {Xu, Xw, 0.0, -g,
                        Zu, Zw, u0, 0.0,
                        Mu + Mwd * Zu, Mw + Mwd * Zw, Mq + Mwd * u0, 0.0,
                        0.0, 0.0, 1.0, 0.0};
  const char *names[] = {"u", "w", "q", "theta"};
  double scale[] = {1 / u0, 1 / u0, 1, 1};
  hq_modes_options opt = {scale, NULL, 0, 0.0};
  CHECK(identify(4, A, names, &opt) == HQ_OK);
  CHECK(nmodes == 2);
  const hq_mode *sp = find_mode("short period", 0), *ph = find_mode("phugoid", 0);
  CHECK(sp && ph);
  if (!sp || !ph) return;
  CHECK_REL(sp->re, -2.51, 0.01, 0.0);
  CHECK_REL(sp->im, 2.59, 0.01, 0.0);
  CHECK_REL(ph->re, -0.017, 0.01, 0.0);
  CHECK_REL(ph->im, 0.213, 0.01, 0.0);
  CHECK_REL(sp->zeta, -sp->re / sp->wn, 1e-15, 0.0);
  CHECK_REL(ph->period, 2 * 3.14159265358979 / ph->im, 1e-12, 0.0);
  /* Lanchester: phugoid wn ~ sqrt(2) g / u0 = 0.259 rad/s, a rough approximation (20 %) */
  CHECK_REL(ph->wn, sqrt(2.0) * g / u0, 0.2, 0.0);
  CHECK(sp->class_share[HQ_SC_ALPHA] > sp->class_share[HQ_SC_SPEED]);
  CHECK(ph->class_share[HQ_SC_SPEED] > ph->class_share[HQ_SC_ALPHA]);
}

/* Constructed statically unstable airframe (M_alpha > 0), coefficients rounded from the F-16 at
 * 250 ft/s, xcg 0.30 (VT m/s, VT = 76.2): short-period approximation s^2 + 1.342 s + 0.204 gives
 * -1.17 and -0.175; the slow root and the phugoid merge into a pair and a divergence. Group alpha
 * indices 0.64 against 0.52 (contrast below MIN_CONTRAST): the fastest root, alpha at constant
 * speed on its own, anchors the cut (rule 5). */
static void test_split_anchor(void) {
  const double A[16] = {-0.042, -1.3, -9.81, -1.07, /* VT */
                        -0.00325, -0.526, 0.0, 0.903, /* alpha */
                        0.0, 0.0, 0.0, 1.0,          /* theta */
                        0.0, 0.25, 0.0, -0.816};     /* q */
  const char *names[] = {"VT", "alpha", "theta", "q"};
  double scale[] = {1.0 / 76.2, 1, 1, 1};
  hq_modes_options opt = {scale, NULL, 0, 0.0};
  CHECK(identify(4, A, names, &opt) == HQ_OK);
  CHECK(nmodes == 3);
  CHECK(count_mode("short period (split, real)") == 2 && count_mode("phugoid") == 1);
  const hq_mode *s1 = find_mode("short period (split, real)", 0),
                *s2 = find_mode("short period (split, real)", 1), *ph = find_mode("phugoid", 0);
  CHECK(s1 && s2 && ph);
  if (!s1 || !s2 || !ph) return;
  const hq_mode *fast = s1->wn > s2->wn ? s1 : s2, *slow = s1->wn > s2->wn ? s2 : s1;
  CHECK(fast->re < -1.0 && slow->re > 0.0 && ph->oscillatory);
  /* product of the four roots = det A = -9.81 * (-0.00325) * (-0.25) (theta column: VT row only) */
  CHECK_REL(fast->re * slow->re * ph->wn * ph->wn, -9.81 * (-0.00325 * -0.25), 1e-9, 0.0);
  /* the divergent root alone is speed/theta-like: only the group decides */
  CHECK(slow->class_share[HQ_SC_SPEED] > slow->class_share[HQ_SC_ALPHA]);
  CHECK(fast->class_share[HQ_SC_ALPHA] >
        0.9 * (fast->class_share[HQ_SC_ALPHA] + fast->class_share[HQ_SC_SPEED]));
  /* speed weighted 20 times: the fastest root is no longer alpha-dominant on its own, no anchor,
   * and the contrast alone does not separate the modes */
  double heavy[] = {20.0 / 76.2, 1, 1, 1};
  opt.scale = heavy;
  CHECK(identify(4, A, names, &opt) == HQ_OK);
  CHECK(nmodes == 3 && count_mode("coupled") == 3);
}

/* F-16 (models/f16/f16.yaml, textbook data) at 250 ft/s, sea level, xcg 0.30, trimmed and
 * linearized by hqkit (`hqkit linearize ... --format csv`, VT in m/s): regression case, the
 * numbers are hqkit's own. The engine's angular momentum couples the roll subsidence -1.187 and
 * the pitch subsidence -1.175 (10 % lateral content in the latter). */
static void test_f16_low_speed(void) {
  const double A[64] = {
      -0.04192433317482957, -1.2948060393355345, -2.4721009496011443e-15, 1.2697498129559825e-15, -9.805415999997484, 2.304031374287325e-15, -1.0738690604235204, -9.785090840904232e-15,
      -0.003250091256413436, -0.5258489114745659, 0, 0, -5.3781514295668694e-14, 0, 0.9028279641401774, 0,
      -7.303118162984851e-20, 2.2585616937839094e-18, -0.16029142028362095, 0.1253661574071047, 1.7103825821343703e-17, 0.2274841821986959, 1.87317594319736e-18, -0.9661124471500219,
      0, 0, 0, 0, 0, 1, 0, 0.23144187469396585,
      0, 0, 0, 0, 0, 0, 1, 0,
      -3.3531834387200272e-18, -3.729502717943225e-15, -14.143218117992745, 0, 0, -1.6015029115356085, 0.0002626400207132577, 0.9075744263508018,
      4.908577658525838e-14, 0.2501385697982332, 0, 0, 0, 0, -0.8161567006054525, -0.002866664277779768,
      -2.6310580260330326e-18, -4.178505569472252e-16, 2.2420875761224006, 0, 0, -0.04028826328139267, 0.0025397450475489764, -0.2646914212586894,
  };
  const char *names[] = {"VT", "alpha", "beta", "phi", "theta", "p", "q", "r"};
  double scale[] = {1.0 / 76.2, 1, 1, 1, 1, 1, 1, 1};
  hq_modes_options opt = {scale, NULL, 0, 0.0};
  CHECK(identify(8, A, names, &opt) == HQ_OK);
  CHECK(nmodes == 6);
  CHECK(count_mode("coupled") == 0);
  CHECK(count_mode("short period (split, real)") == 2 && count_mode("phugoid") == 1 &&
        count_mode("roll subsidence") == 1 && count_mode("dutch roll") == 1 &&
        count_mode("spiral") == 1);
  const hq_mode *s1 = find_mode("short period (split, real)", 0),
                *s2 = find_mode("short period (split, real)", 1), *ph = find_mode("phugoid", 0),
                *roll = find_mode("roll subsidence", 0);
  CHECK(s1 && s2 && ph && roll);
  if (!s1 || !s2 || !ph || !roll) return;
  /* `hqkit modes models/f16/f16.yaml --tas 250ft/s --cg 0.30`, printed with 6 digits */
  CHECK_REL(fmin(s1->re, s2->re), -1.17453, 5e-6, 0.0);
  CHECK_REL(fmax(s1->re, s2->re), 0.128521, 5e-6, 0.0);
  CHECK_REL(ph->re, -0.169003, 5e-6, 0.0);
  CHECK_REL(ph->im, 0.155724, 5e-6, 0.0);
  CHECK_REL(roll->re, -1.18733, 5e-6, 0.0);
  const hq_mode *fast = s1->re < s2->re ? s1 : s2;
  CHECK(fast->group[HQ_MG_LATERAL] > 0.05 && fast->group[HQ_MG_LONGITUDINAL] >= 0.8);
}

static void test_statespace_and_determinism(void) {
  double A[144];
  read_avl(A);
  hq_statespace *ss = hq_statespace_alloc(12, 0, 0);
  const char *names[] = {"u", "w", "q", "the", "v", "p", "r", "phi", "x", "y", "z", "psi"};
  hq_diag d;
  for (int i = 0; i < 12; i++) CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, (size_t)i, names[i], "", &d) == HQ_OK);
  memcpy(ss->A, A, sizeof A);
  const double V = 64.5394;
  double scale[12] = {1 / V, 1 / V, 1, 1, 1 / V, 1, 1, 1, 1 / V, 1 / V, 1 / V, 1};
  hq_modes_options opt = {scale, NULL, 0, 0.0};
  hq_modes_workspace *w = hq_modes_alloc(12);
  hq_mode m1[12], m2[12];
  size_t n1 = 0, n2 = 0;
  memset(m1, 0, sizeof m1);
  memset(m2, 0, sizeof m2);
  CHECK(hq_modes_identify_ss(w, ss, &opt, m1, &n1, &d) == HQ_OK);
  CHECK(hq_modes_identify(w, 12, A, names, &opt, m2, &n2, &d) == HQ_OK);
  CHECK(n1 == 9 && n1 == n2);
  CHECK(memcmp(m1, m2, sizeof m1) == 0);
  CHECK(hq_modes_eigenvalues_re(w) != NULL && hq_modes_vectors_im(w) != NULL);
  CHECK_ABS(hq_modes_eigenvalues_re(w)[m1[0].index], m1[0].re, 0.0);

  /* bad inputs */
  double bad[12];
  memcpy(bad, scale, sizeof bad);
  bad[3] = -1.0;
  opt.scale = bad;
  CHECK(hq_modes_identify(w, 12, A, names, &opt, m2, &n2, &d) == HQ_EINPUT);
  CHECK(strstr(d.message, "the") != NULL);
  bad[3] = NAN;
  CHECK(hq_modes_identify(w, 12, A, names, &opt, m2, &n2, &d) == HQ_EINPUT);
  for (int i = 0; i < 12; i++) bad[i] = 0.0;
  CHECK(hq_modes_identify(w, 12, A, names, &opt, m2, &n2, &d) == HQ_EINPUT);
  opt.scale = scale;
  const char *act[] = {"elevatr"};
  opt.actuators = act;
  opt.n_actuators = 1;
  CHECK(hq_modes_identify(w, 12, A, names, &opt, m2, &n2, &d) == HQ_EINPUT);
  CHECK(strstr(d.message, "elevatr") != NULL);
  opt.actuators = NULL;
  CHECK(hq_modes_identify(w, 12, A, names, &opt, m2, &n2, &d) == HQ_EINPUT);
  opt.n_actuators = 0;
  opt.zero_tol = NAN;
  CHECK(hq_modes_identify(w, 12, A, names, &opt, m2, &n2, &d) == HQ_EINPUT);
  opt.zero_tol = 0.0;
  CHECK(hq_modes_identify(w, 8, A, names, &opt, m2, &n2, &d) == HQ_EINPUT);
  const char *noname[12];
  memcpy(noname, names, sizeof noname);
  noname[5] = "";
  CHECK(hq_modes_identify(w, 12, A, noname, &opt, m2, &n2, &d) == HQ_EINPUT);
  A[13] = NAN;
  CHECK(hq_modes_identify(w, 12, A, names, &opt, m2, &n2, &d) == HQ_EINPUT);
  CHECK(n2 == 0);
  CHECK(hq_modes_identify(w, 12, NULL, names, &opt, m2, &n2, &d) == HQ_EINTERNAL);
  hq_statespace *small = hq_statespace_alloc(4, 0, 0);
  CHECK(hq_modes_identify_ss(w, small, &opt, m2, &n2, &d) == HQ_EINPUT);
  CHECK(hq_modes_identify_ss(w, NULL, &opt, m2, &n2, &d) == HQ_EINTERNAL);
  CHECK(hq_modes_alloc(0) == NULL);
  hq_statespace_free(small);
  hq_modes_free(w);
  hq_modes_free(NULL);
  hq_statespace_free(ss);
  CHECK_STR(hq_mode_kind_name(HQ_MODE_ROLL_SPIRAL), "roll-spiral (coupled)");
  CHECK_STR(hq_mode_kind_name(HQ_MODE_SHORT_PERIOD_SPLIT), "short period (split, real)");
}

/* Mixed content: a pair shared equally by pitch and roll states is "coupled"; a zero root
 * in phi (neutral spiral, no integrator content) is judged as a lateral root. */
static void test_coupled(void) {
  const double A[16] = {-1.0, 0.0, 0.0, 0.0,  /* alpha */
                        0.0, 0.0, 1.0, 0.0,   /* phi */
                        0.0, 0.0, -2.0, 0.0,  /* p */
                        0.0, 0.0, 0.0, -0.5}; /* other */
  const char *names[] = {"alpha", "phi", "p", "gust"};
  CHECK(identify(4, A, names, NULL) == HQ_OK);
  CHECK(nmodes == 4);
  CHECK(count_mode("unknown") == 1);   /* the "gust" state */
  CHECK(count_mode("spiral") == 1);    /* phi at 0, r = p = 0 */
  CHECK(count_mode("roll subsidence") == 1);
  /* alpha alone: no speed content, the alpha index still says short-period-like */
  CHECK(count_mode("short period (split, real)") == 1);
  /* a 2x2 rotation spread over q and r: neither axis reaches 80 % */
  const double R[4] = {-0.5, 2.0, -2.0, -0.5};
  const char *qr[] = {"q", "r"};
  CHECK(identify(2, R, qr, NULL) == HQ_OK);
  CHECK(nmodes == 1 && modes[0].kind == HQ_MODE_COUPLED);
  CHECK_STR(modes[0].name, "coupled");
}

/* F-16 lateral model with heading: psi' = r / cos(theta0), theta0 = 0.03691 rad (Table 3.6-3). */
static void test_heading(void) {
  double L[16], A[25] = {0};
  CHECK(lin_read_rows(DATA "f16_linear_lateral_nominal.csv", "A", 2, 4, L, 4) == 4);
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++) A[i * 5 + j] = L[i * 4 + j];
  A[4 * 5 + 3] = 1.0 / cos(0.03691);
  const char *names[] = {"beta", "phi", "p", "r", "psi"};
  CHECK(identify(5, A, names, NULL) == HQ_OK);
  CHECK(nmodes == 4);
  const hq_mode *h = find_mode("heading", 0), *sp = find_mode("spiral", 0);
  CHECK(h && sp);
  if (!h || !sp) return;
  CHECK(h->kind == HQ_MODE_HEADING && h->re == 0.0 && h->dominant == 4);
  CHECK_REL(sp->re, -0.01630, 1e-4, 5e-6); /* unchanged: psi does not feed back */
  CHECK(count_mode("roll subsidence") == 1 && count_mode("dutch roll") == 1);
}

int main(void) {
  test_heading();
  test_f16_longitudinal();
  test_f16_lateral();
  test_avl();
  test_phugoid_split();
  test_roll_spiral();
  test_actuator_engine();
  test_conventional();
  test_statespace_and_determinism();
  test_coupled();
  test_split_anchor();
  test_f16_low_speed();
  CHECK_DONE();
}
