/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Apparent mass of the lattice (hq_vlm_apparent_mass) against closed forms of flat-plate strip
 * theory (m' = pi c^2/4 per unit span at mid-chord, I' = pi c^4/128 per unit span about it) on
 * a rectangular wing and fin, the YDUPLICATE, iYsym and NOLOAD rules, symmetry, positive
 * semi-definiteness, the change of reference point, AVL's Plane Vanilla against the numbers
 * tests/avl_plane's former apparent_mass() printed, bad input, no allocation; and the command:
 * the apparent mass in `hqkit vlm` (text, JSON), `--tables` with `--ref` and `--length-unit`
 * (the apparent_mass block read back), usage errors, and the output unchanged without them. */
#define _POSIX_C_SOURCE 200809L
#include "check.h"
#include "alloc_count.h"
#include "cmd_capture.h"
#include "hqkit/core/apparent_mass_key.h"
#include "hqkit/vlm/lattice.h"
#include "hqkit/vlm/tables.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

int hq_cmd_vlm(int argc, char **argv);

static int run(const char *first, ...)
{
  va_list ap;
  va_start(ap, first);
  int rc = capture_run(hq_cmd_vlm, "vlm", first, ap);
  va_end(ap);
  return rc;
}

static hq_vlm *lattice(const char *text, hq_avl **gout)
{
  hq_avl *g;
  hq_diag d;
  hq_vlm *v = NULL;
  if (hq_avl_parse(text, "am.avl", NULL, &g, &d) || hq_vlm_alloc(g, NULL, &v, &d)) {
    fprintf(stderr, "am.avl:%d:%d %s\n", d.line, d.column, d.message);
    exit(2);
  }
  if (gout) *gout = g;
  else hq_avl_free(g);
  return v;
}

static void apparent(hq_vlm *v, double ax, double ay, double az, double M[6][6])
{
  hq_diag d;
  const double about[3] = {ax, ay, az};
  CHECK(hq_vlm_apparent_mass(v, about, M, &d) == HQ_OK);
}

/* Eigenvalues of a symmetric 6 x 6 matrix (cyclic Jacobi), for the definiteness checks. */
static void eig6(const double M[6][6], double ev[6])
{
  double a[6][6];
  memcpy(a, M, sizeof a);
  for (int sweep = 0; sweep < 100; sweep++)
    for (int p = 0; p < 5; p++)
      for (int q = p + 1; q < 6; q++) {
        if (a[p][q] == 0) continue;
        double th = 0.5 * atan2(2 * a[p][q], a[q][q] - a[p][p]), c = cos(th), s = sin(th);
        for (int k = 0; k < 6; k++) {
          double x = a[k][p], y = a[k][q];
          a[k][p] = c * x - s * y, a[k][q] = s * x + c * y;
        }
        for (int k = 0; k < 6; k++) {
          double x = a[p][k], y = a[q][k];
          a[p][k] = c * x - s * y, a[q][k] = s * x + c * y;
        }
      }
  for (int i = 0; i < 6; i++) ev[i] = a[i][i];
}

static void check_symmetric_psd(const double M[6][6])
{
  int sym = 1;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) sym &= M[i][j] == M[j][i];
  CHECK(sym);
  double ev[6], lo = 0, big = 0;
  eig6(M, ev);
  for (int i = 0; i < 6; i++) lo = fmin(lo, ev[i]), big = fmax(big, fabs(ev[i]));
  CHECK(big > 0 && lo >= -1e-12 * big);
}

/* ---- a rectangular flat wing: chord C, span B, NS strips a side (2 NS across the span) ---- */
#define C 1.5
#define B 8.0
#define NS 20
static const char *wing =
  "rect\n0.0\n0 0 0\n12.0 1.5 8.0\n0.75 0 0\n"
  "SURFACE\nWing\n1 1.0 20 0.0\nYDUPLICATE\n0.0\n"
  "SECTION\n0 0 0 1.5 0\nSECTION\n0 4 0 1.5 0\n";

static void test_wing(void)
{
  hq_vlm *v = lattice(wing, NULL);
  CHECK(hq_vlm_n_strip(v) == 2 * NS);
  double M[6][6], m = M_PI * C * C * B / 4, Irot = M_PI * C * C * C * C * B / 128;
  /* about the mid-chord in the plane of symmetry */
  apparent(v, C / 2, 0, 0, M);
  CHECK_REL(M[2][2], m, 1e-12, 0);
  /* roll: sum of w y^2 over N = 2 NS equal strips = B^3/12 (1 - 1/N^2) exactly (midpoint rule,
   * each strip short by w^3/12); the continuous B^3/12 is 1/N^2 = 6.25e-4 above it */
  int N = 2 * NS;
  double pp_discrete = M_PI * C * C / 4 * B * B * B / 12 * (1 - 1.0 / (N * N));
  double pp_cont = M_PI * C * C / 4 * B * B * B / 12;
  CHECK_REL(M[3][3], pp_discrete, 1e-12, 0);
  CHECK_REL(M[3][3], pp_cont, 1.0 / (N * N) * 1.000001, 0);
  CHECK(M[3][3] < pp_cont);
  /* pitch about the mid-chord: the rotary term alone */
  CHECK_REL(M[4][4], Irot, 1e-12, 0);
  /* a flat wing has no u, v, r entries; w-p and p-q vanish by symmetry (to round-off) */
  double scale = sqrt(M[2][2] * M[3][3]);
  for (int i = 0; i < 6; i++) {
    CHECK(M[0][i] == 0 && M[1][i] == 0 && M[5][i] == 0);
  }
  CHECK_ABS(M[2][3], 0, 1e-13 * scale);
  CHECK_ABS(M[3][4], 0, 1e-13 * scale);
  CHECK_ABS(M[2][4], 0, 1e-13 * scale);
  check_symmetric_psd(M);
  CHECK(hq_vlm_apparent_mass_entry(M, 2, 3) == 0 && hq_vlm_apparent_mass_entry(M, 2, 2) == M[2][2]);

  /* about a point l ahead of the mid-chord: qq = m l^2 + I, wq = -m l (geometry axes, z up: a
   * positive q about y moves a point aft of the centre down, so the plate's normal velocity is
   * w - l q) */
  double l = 2.5;
  apparent(v, C / 2 - l, 0, 0, M);
  CHECK_REL(M[4][4], m * l * l + Irot, 1e-12, 0);
  CHECK_REL(M[2][4], -m * l, 1e-12, 0);
  CHECK(M[2][4] < 0);
  CHECK_REL(M[2][2], m, 1e-12, 0);
  check_symmetric_psd(M);
  /* about a point h above the wing: roll moves the plate sideways (in its plane): pp unchanged */
  apparent(v, C / 2, 0, 0.7, M);
  CHECK_REL(M[3][3], pp_discrete, 1e-12, 0);

  /* the change of reference point of the model loader (src/model/model_apparent_mass.c):
   * nu_O = T nu_G, T = [I, -[r]x; 0, I], r = O - G, so M_G = T^T M_O T */
  double O[3] = {-1.2, 0.4, 0.3}, G[3] = {0.9, -0.2, -0.5}, MO[6][6], MG[6][6];
  hq_vlm *vf = lattice("wing and fin\n0.0\n0 0 0\n12.0 1.5 8.0\n0 0 0\n"
                       "SURFACE\nWing\n3 1.0 12 1.0\nYDUPLICATE\n0.0\n"
                       "SECTION\n0 0 0 1.5 2\nSECTION\n1.0 4 0.4 0.8 0\n"
                       "SURFACE\nFin\n2 1.0 6 0.0\nSECTION\n3 0 0 1.0 0\nSECTION\n3.5 0 1.2 0.6 0\n",
                       NULL);
  apparent(vf, O[0], O[1], O[2], MO);
  apparent(vf, G[0], G[1], G[2], MG);
  double r[3] = {O[0] - G[0], O[1] - G[1], O[2] - G[2]}, T[6][6] = {{0}};
  for (int i = 0; i < 6; i++) T[i][i] = 1;
  double rx[3][3] = {{0, -r[2], r[1]}, {r[2], 0, -r[0]}, {-r[1], r[0], 0}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) T[i][3 + j] = -rx[i][j];
  double maxerr = 0, maxval = 0;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) {
      double s = 0;
      for (int k = 0; k < 6; k++)
        for (int q = 0; q < 6; q++) s += T[k][i] * MO[k][q] * T[q][j];
      maxerr = fmax(maxerr, fabs(s - MG[i][j]));
      maxval = fmax(maxval, fabs(MG[i][j]));
    }
  CHECK(maxerr <= 1e-12 * maxval);
  check_symmetric_psd(MO);
  check_symmetric_psd(MG);
  /* the swept, dihedral wing and the fin couple v with p and r */
  CHECK(hq_vlm_apparent_mass_entry(MO, 1, 3) != 0 && hq_vlm_apparent_mass_entry(MO, 1, 5) != 0);

  /* no allocation */
  long before = alloc_calls;
  for (int k = 0; k < 10; k++) apparent(vf, 0.1 * k, 0, 0, MO);
  CHECK(alloc_calls == before);

  /* bad input: a point that is not finite, no lattice */
  hq_diag d;
  double bad[3] = {0, NAN, 0};
  CHECK(hq_vlm_apparent_mass(v, bad, M, &d) == HQ_EINPUT && strstr(d.message, "not finite") != NULL);
  bad[1] = INFINITY;
  CHECK(hq_vlm_apparent_mass(v, bad, M, &d) == HQ_EINPUT);
  CHECK(hq_vlm_apparent_mass(NULL, O, M, &d) == HQ_EINPUT && M[2][2] == 0);
  hq_vlm_free(vf);
  hq_vlm_free(v);
}

/* ---- YDUPLICATE, iYsym, NOLOAD ---- */
static void test_rules(void)
{
  static const char *half = "half\n0.0\n0 0 0\n6.0 1.5 8.0\n0 0 0\n"
                            "SURFACE\nWing\n1 1.0 20 0.0\nSECTION\n0 0 0 1.5 0\nSECTION\n0 4 0 1.5 0\n";
  static const char *sym = "sym\n0.0\n1 0 0\n12.0 1.5 8.0\n0 0 0\n"
                           "SURFACE\nWing\n1 1.0 20 0.0\nSECTION\n0 0 0 1.5 0\nSECTION\n0 4 0 1.5 0\n";
  static const char *noload = "rect\n0.0\n0 0 0\n12.0 1.5 8.0\n0.75 0 0\n"
                              "SURFACE\nWing\n1 1.0 20 0.0\nYDUPLICATE\n0.0\n"
                              "SECTION\n0 0 0 1.5 0\nSECTION\n0 4 0 1.5 0\n"
                              "SURFACE\nPlate\n1 1.0 5 0.0\nNOLOAD\nYDUPLICATE\n0.0\n"
                              "SECTION\n5 0 1 2.0 0\nSECTION\n5 2 1 2.0 0\n";
  hq_vlm *vh = lattice(half, NULL), *vd = lattice(wing, NULL), *vs = lattice(sym, NULL), *vn = lattice(noload, NULL);
  double Mh[6][6], Md[6][6], Ms[6][6], Mn[6][6];
  apparent(vh, 0.75, 0, 0, Mh);
  apparent(vd, 0.75, 0, 0, Md);
  apparent(vs, 0.75, 0, 0, Ms);
  apparent(vn, 0.75, 0, 0, Mn);
  /* the image doubles the even entries and cancels the odd ones (w-p: the half wing rolls its
   * own air, sum m y = m B/4) */
  CHECK_REL(Md[2][2], 2 * Mh[2][2], 1e-12, 0);
  CHECK_REL(Md[3][3], 2 * Mh[3][3], 1e-12, 0);
  CHECK_REL(Md[4][4], 2 * Mh[4][4], 1e-12, 0);
  CHECK_REL(Mh[2][3], M_PI * C * C * (B / 2) / 4 * (B / 4), 1e-12, 0);
  CHECK_ABS(Md[2][3], 0, 1e-13 * Md[2][2] * B);
  /* iYsym = 1: the lattice is the half, the air of both halves counts */
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) CHECK_ABS(Ms[i][j], Md[i][j], 1e-12 * (Md[i][i] + Md[j][j] + 1));
  /* NOLOAD: the plate adds nothing */
  CHECK(memcmp(Mn, Md, sizeof Mn) == 0);
  hq_vlm_free(vh);
  hq_vlm_free(vd);
  hq_vlm_free(vs);
  hq_vlm_free(vn);
}

/* ---- a vertical fin: chord C, height H, NF strips, from z = 0 ---- */
static void test_fin(void)
{
  const double H = 2.0, l = 1.8;
  const int NF = 10;
  hq_vlm *v = lattice("fin\n0.0\n0 0 0\n3.0 1.5 2.0\n0 0 0\n"
                      "SURFACE\nFin\n1 1.0 10 0.0\nSECTION\n0 0 0 1.5 0\nSECTION\n0 0 2 1.5 0\n",
                      NULL);
  double M[6][6], m = M_PI * C * C * H / 4, Irot = M_PI * C * C * C * C * H / 128;
  apparent(v, C / 2 - l, 0, 0, M);
  CHECK_REL(M[1][1], m, 1e-12, 0);
  CHECK(M[2][2] == 0 && M[0][0] == 0 && M[4][4] == 0);
  /* yaw about a point l ahead: m l^2 + I; v-r: +r moves an aft point to +y, so vr = +m l */
  CHECK_REL(M[5][5], m * l * l + Irot, 1e-12, 0);
  CHECK_REL(M[1][5], m * l, 1e-12, 0);
  /* roll about z = 0: sum w z^2 over NF strips from 0 to H = H^3/3 (1 - 1/(4 NF^2)) exactly */
  CHECK_REL(M[3][3], M_PI * C * C / 4 * H * H * H / 3 * (1 - 1.0 / (4 * NF * NF)), 1e-12, 0);
  /* v-p: the fin's air sits above the roll axis, sum m z = m H/2; the normal is -y, so +p
   * (moving the fin's air to -y) and +v act opposite: vp = -m H/2 */
  CHECK_REL(M[1][3], -m * H / 2, 1e-12, 0);
  check_symmetric_psd(M);
  hq_vlm_free(v);
}

/* ---- AVL's Plane Vanilla ----
 * tests/avl_plane/test_avl_plane.c printed, from its own apparent_mass() (400 elements per
 * section interval, rho 0.5846e-3 slug/ft^3 of runs/plane.run, about the run's CG (0.02463, 0,
 * 0.2239) ft): "normal to the wing and stab 0.00522 slug, roll 0.0779 slug ft^2, pitch 0.0086,
 * yaw 0.00249". That function tilted the wing's normals by its 4 deg incidence (ANGLE 4); the
 * lattice's strips (and AVL's own APPGET) use the flat normal. With the tilt the wing's ww is
 * cos^2(4 deg) times the flat one, its pp too within 0.1 % (that function's mid-chord sits
 * 0.5 c sin 4 deg lower); so ww, pp and qq are checked to the printed digits on a fine uniform
 * lattice (100 strips a surface; 200 change them by 1e-5); yaw is not
 * comparable (the tilt adds sin^2(4 deg) of the wing's roll term, 0.0004 slug ft^2) and is
 * checked on the fin (0.9994 of it) against the closed-form strip integral instead. */
static void plane_parts(int nspan, double P[3][6][6])
{
  const double cg[3] = {0.02463, 0, 0.2239};
  for (int k = 0; k < 3; k++) {
    hq_avl *g;
    hq_diag d;
    hq_vlm *v = NULL;
    if (hq_avl_read("tests/vlm/data/plane.avl", &g, &d)) {
      fprintf(stderr, "%s\n", d.message);
      exit(2);
    }
    CHECK(g->nsurface == 3);
    for (int s = 0; s < 3; s++) {
      g->surfaces[s].noload = s != k;
      if (nspan) g->surfaces[s].nspan = nspan, g->surfaces[s].sspace = 0;
    }
    CHECK(hq_vlm_alloc(g, NULL, &v, &d) == HQ_OK);
    CHECK(hq_vlm_apparent_mass(v, cg, P[k], &d) == HQ_OK);
    hq_vlm_free(v);
    hq_avl_free(g);
  }
}

static void test_plane(void)
{
  const double rho = 0.5846e-3, c2 = cos(4 * M_PI / 180) * cos(4 * M_PI / 180);
  double P[3][6][6], F[3][6][6], M[6][6];
  plane_parts(0, P);
  plane_parts(100, F);
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) M[i][j] = P[0][i][j] + P[1][i][j] + P[2][i][j];
  check_symmetric_psd(M);
  printf("plane.avl lattice, about the CG, times rho: ww %.5f slug, pp %.4f, qq %.4f, rr %.5f slug ft^2\n",
         rho * M[2][2], rho * M[3][3], rho * M[4][4], rho * M[5][5]);
  /* the file's lattice (16, 7, 10 strips) is within its strip discretisation, ~(1/16)^2 = 0.4 %,
   * of the fine one (measured: ww 0.05 %, pp 0.06 %, qq 0.19 %, rr 0.006 %) */
  for (int i = 2; i < 6; i++) {
    double f = F[0][i][i] + F[1][i][i] + F[2][i][i];
    CHECK_REL(M[i][i], f, 0.004, 0);
  }
  double ww = rho * (c2 * F[0][2][2] + F[1][2][2] + F[2][2][2]);
  double pp = rho * (c2 * F[0][3][3] + F[1][3][3] + F[2][3][3]);
  double qq = rho * (F[0][4][4] + F[1][4][4] + F[2][4][4]);
  printf("fine lattice, wing tilted by 4 deg: ww %.5f slug, pp %.4f slug ft^2; qq %.4f\n", ww, pp, qq);
  CHECK_ABS(ww, 0.00522, 0.000005);
  CHECK_ABS(pp, 0.0779, 0.00005);
  CHECK_ABS(qq, 0.0086, 0.00005);
  /* the fin: x_mid(z) = 6.1 - 0.025 z, c(z) = 0.4 - 0.1 z for z in 0..1 (TRANSLATE 6 0 0.5);
   * rr = int pi c^2/4 (x_mid - 0.02463)^2 + pi c^4/128 dz (Simpson, 2000 intervals: 1e-15);
   * the 100 midpoint strips are within (1/100)^2/24 f''/f ~ 1e-6 of it */
  double rr = 0;
  for (int k = 0; k <= 2000; k++) {
    double z = k / 2000.0, c = 0.4 - 0.1 * z, x = 6.1 - 0.025 * z - 0.02463;
    double f = M_PI * c * c / 4 * x * x + M_PI * c * c * c * c / 128, wgt = (k == 0 || k == 2000) ? 1 : (k % 2 ? 4 : 2);
    rr += wgt * f / (3 * 2000.0);
  }
  CHECK_REL(F[2][5][5], rr, 1e-5, 0);
  CHECK(F[2][2][2] == 0 && F[0][5][5] < 0.001 * F[2][5][5] && F[1][5][5] == 0);
}

/* ---- the command ---- */
static const char *cli_geometry =
  "cli wing\n0.0\n0 0 0\n10.0 1.0 10.0\n0.3 0.0 0.1\n"
  "SURFACE\nWing\n4 1.0 8 1.0\nYDUPLICATE\n0.0\n"
  "SECTION\n0 0 0 1.2 2.0\nCONTROL\nflap 1.0 0.7 0 0 0 1\n"
  "SECTION\n0.8 5 0.3 0.6 0.0\nCONTROL\nflap 1.0 0.7 0 0 0 1\n"
  "SURFACE\nFin\n4 1.0 4 1.0\nSECTION\n2.0 0 0 0.8 0\nSECTION\n2.6 0 1.2 0.5 0\n";

static char *slurp(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  static char buf[2][1 << 16];
  static int which;
  char *b = buf[which ^= 1];
  size_t n = fread(b, 1, sizeof buf[0] - 1, f);
  b[n] = 0;
  fclose(f);
  return b;
}

/* value of "  key: V UNIT^p" in text (NAN if absent or the unit is wrong) */
static double block_value(const char *text, const char *key, const char *unit, int power)
{
  char pat[64], tail[64];
  snprintf(pat, sizeof pat, "\n  %s: ", key);
  const char *p = strstr(text, pat);
  if (!p) return NAN;
  char *end;
  double x = strtod(p + strlen(pat), &end);
  snprintf(tail, sizeof tail, " %s^%d\n", unit, power);
  return strncmp(end, tail, strlen(tail)) == 0 ? x : NAN;
}

static void test_cli(void)
{
  char dir[] = "/tmp/hq_vlm_am_XXXXXX", avl[256], sub[300], path[400];
  CHECK(mkdtemp(dir) != NULL);
  snprintf(avl, sizeof avl, "%s/cli.avl", dir);
  FILE *f = fopen(avl, "w");
  CHECK(f != NULL);
  if (!f) return;
  fputs(cli_geometry, f);
  fclose(f);
  hq_avl *g;
  hq_vlm *v = lattice(cli_geometry, &g);
  double Mf[6][6], Mr[6][6];
  apparent(v, 0.3, 0.0, 0.1, Mf);   /* the file's Xref Yref Zref */
  apparent(v, 0.5, 0.0, -0.2, Mr);  /* --ref */

  /* single condition: text and JSON */
  CHECK(run(avl, NULL) == 0);
  CHECK(strstr(out, "apparent mass per unit air density about ref (0.3, 0, 0.1), L^3, L^4, L^5 (file length unit)\n") != NULL);
  char want[200];
  snprintf(want, sizeof want, "  diagonal:  uu %.6g vv %.6g ww %.6g pp %.6g qq %.6g rr %.6g\n", Mf[0][0], Mf[1][1],
           Mf[2][2], Mf[3][3], Mf[4][4], Mf[5][5]);
  CHECK(strstr(out, want) != NULL);
  snprintf(want, sizeof want, " wq %.6g", Mf[2][4]);
  CHECK(strstr(out, "  couplings: ") != NULL && strstr(out, want) != NULL);
  CHECK(strstr(out, " uv ") == NULL && strstr(out, " uw ") == NULL);  /* zero by symmetry: left out */
  CHECK(run(avl, "--json", "--ref", "0.5,0,-0.2", NULL) == 0);
  const char *j = strstr(out, "\"apparent_mass\": {\"about\": [0.5, 0, -0.2], \"units\": \"L^3, L^4, L^5 (file length unit)\"");
  CHECK(j != NULL);
  if (j) {
    const char *k = strstr(j, "\"ww\": ");
    CHECK(k && fabs(strtod(k + 6, NULL) - Mr[2][2]) <= 1e-9 * Mr[2][2]);
    k = strstr(j, "\"wq\": ");
    CHECK(k && fabs(strtod(k + 6, NULL) - Mr[2][4]) <= 1e-9 * fabs(Mr[2][4]));
    CHECK(strstr(j, "\"uv\"") == NULL);
  }
  CHECK(run(avl, "--ref", "0,nan,0", NULL) == HQ_EUSAGE);

  /* --tables: plain, the library's own output (nothing added) */
  snprintf(sub, sizeof sub, "%s/plain", dir);
  CHECK(run(avl, "--tables", sub, "--alpha-range", "0deg:4deg:2deg", "--mach", "0", NULL) == 0);
  CHECK(strstr(out, "(with apparent_mass)") == NULL);
  char plain[1 << 16], lib[1 << 16];
  snprintf(path, sizeof path, "%s/tables.yaml", sub);
  const char *sp = slurp(path);
  snprintf(plain, sizeof plain, "%s", sp ? sp : "");
  {
    hq_vlm_tables *t = NULL;
    hq_diag d;
    const double alpha[3] = {0, 2 * M_PI / 180, 4 * M_PI / 180}, mach[1] = {0};
    char libdir[300];
    snprintf(libdir, sizeof libdir, "%s/lib/plain", dir);
    CHECK(hq_vlm_tables_compute(g, NULL, alpha, 3, mach, 1, NULL, 0, 0, &t, &d) == HQ_OK);
    hq_vlm_tables_write_opts w = {.command = "hqkit vlm cli.avl --tables plain --alpha-range 0deg:4deg:2deg --mach 0", .source = "cli.avl"};
    CHECK(t && hq_vlm_tables_write(t, libdir, &w, &d) == HQ_OK);
    snprintf(path, sizeof path, "%s/tables.yaml", libdir);
    sp = slurp(path);
    snprintf(lib, sizeof lib, "%s", sp ? sp : "");
    hq_vlm_tables_free(t);
  }
  CHECK(plain[0] && strcmp(plain, lib) == 0);
  CHECK(strstr(plain, "apparent_mass") == NULL && strstr(plain, "--ref") == NULL);
  CHECK(strstr(plain, "moments about the geometry's\n# Xref Yref Zref = 0.3 0 0.1 (its own axes") != NULL);

  /* --tables with --ref and --length-unit */
  snprintf(sub, sizeof sub, "%s/am", dir);
  CHECK(run(avl, "--tables", sub, "--alpha-range", "0deg:4deg:2deg", "--mach", "0", "--ref", "0.5,0,-0.2",
            "--length-unit", "ft", NULL) == 0);
  CHECK(strstr(out, "(with apparent_mass)") != NULL);
  snprintf(path, sizeof path, "%s/tables.yaml", sub);
  const char *y = slurp(path);
  CHECK(y != NULL);
  if (y) {
    CHECK(strstr(y, "# generated by: hqkit vlm cli.avl --tables am --alpha-range 0deg:4deg:2deg --mach 0 --ref "
                    "0.5,0,-0.2 --length-unit ft\n") != NULL);
    CHECK(strstr(y, "moments about the point\n# given by --ref = 0.5 0 -0.2 (its own axes") != NULL);
    CHECK(strstr(y, "# --ref: every table (moments, and the rates as rotations) is about that point, not the\n"
                    "# file's Xref Yref Zref = 0.3 0 0.1.\n") != NULL);
    CHECK(strstr(y, "# --length-unit ft: 'apparent_mass' after the tables") != NULL);
    const char *t0 = strstr(y, "\ntables:\n"), *a0 = strstr(y, "\napparent_mass:            # per unit air density, "
                                                              "geometry axes of the .avl (x aft, y right, z up)\n"
                                                              "  axes: structural\n  about: [0.5 ft, 0 ft, -0.2 ft]\n"),
               *c0 = strstr(y, "\ncoefficients:\n");
    CHECK(t0 && a0 && c0 && t0 < a0 && a0 < c0);
    int n = 0;
    for (int k = 0; k < 21; k++) {
      int i, jj, power;
      const char *key = hq_apparent_mass_key(k, &i, &jj, &power);
      double x = block_value(y, key, "ft", power), want_x = hq_vlm_apparent_mass_entry(Mr, i, jj);
      /* %.9g: 5e-9 relative of the entry, or of its PSD bound sqrt(Mii Mjj) when it is small */
      double tol = 5e-9 * fmax(fabs(want_x), 1e-3 * sqrt(Mr[i][i] * Mr[jj][jj]));
      n += x == x && fabs(x - want_x) <= tol;
    }
    CHECK(n == 21);
    CHECK(block_value(y, "uu", "ft", 3) == 0 && block_value(y, "ww", "ft", 3) > 0 && block_value(y, "wq", "ft", 4) < 0);
    /* the tables themselves are about --ref: Cm0 at 4 deg from a solve about that point */
    snprintf(path, sizeof path, "%s/Cm0.csv", sub);
    const char *csv = slurp(path), *row = csv ? strstr(csv, "\n4,") : NULL;
    CHECK(row != NULL);
    hq_vlm_result *r;
    hq_diag d;
    hq_vlm_cond c;
    CHECK(hq_vlm_result_alloc(v, &r, &d) == HQ_OK);
    hq_vlm_cond_init(v, &c, 4 * M_PI / 180);
    c.xyzref[0] = 0.5, c.xyzref[1] = 0, c.xyzref[2] = -0.2;
    CHECK(hq_vlm_solve(v, &c, r, &d) == HQ_OK);
    if (row) CHECK_REL(strtod(row + 3, NULL), r->c[HQ_VLM_CM], 1e-6, 1e-9);
    hq_vlm_cond_init(v, &c, 4 * M_PI / 180);
    CHECK(hq_vlm_solve(v, &c, r, &d) == HQ_OK);
    if (row) CHECK(fabs(strtod(row + 3, NULL) - r->c[HQ_VLM_CM]) > 1e-3);  /* not about Xref */
    hq_vlm_result_free(r);
  }
  /* --ref alone: the note, no block */
  snprintf(sub, sizeof sub, "%s/ref", dir);
  CHECK(run(avl, "--tables", sub, "--alpha-range", "0deg:4deg:2deg", "--mach", "0", "--ref", "0.5,0,-0.2", NULL) == 0);
  snprintf(path, sizeof path, "%s/tables.yaml", sub);
  y = slurp(path);
  CHECK(y && strstr(y, "given by --ref = 0.5 0 -0.2") && !strstr(y, "apparent_mass"));
  /* --length-unit alone: the block about the file's Xref Yref Zref, in metres */
  snprintf(sub, sizeof sub, "%s/m", dir);
  CHECK(run(avl, "--tables", sub, "--alpha-range", "0deg:4deg:2deg", "--mach", "0", "--length-unit", "m", NULL) == 0);
  snprintf(path, sizeof path, "%s/tables.yaml", sub);
  y = slurp(path);
  CHECK(y && strstr(y, "  about: [0.3 m, 0 m, 0.1 m]\n") && strstr(y, "Xref Yref Zref = 0.3 0 0.1") &&
        !strstr(y, "--ref"));
  if (y) CHECK_REL(block_value(y, "pp", "m", 5), Mf[3][3], 5e-9, 0);

  /* usage errors (exit 1), nothing written */
  snprintf(sub, sizeof sub, "%s/never", dir);
  CHECK(run(avl, "--tables", sub, "--alpha-range", "0deg:4deg:2deg", "--mach", "0", "--length-unit", "furlong2",
            NULL) == HQ_EUSAGE);
  CHECK(strstr(err, "--length-unit furlong2: not a length unit") != NULL);
  CHECK(run(avl, "--tables", sub, "--alpha-range", "0deg:4deg:2deg", "--mach", "0", "--length-unit", "s", NULL) ==
        HQ_EUSAGE);
  CHECK(run(avl, "--tables", sub, "--alpha-range", "0deg:4deg:2deg", "--mach", "0", "--length-unit", "ft^2", NULL) ==
        HQ_EUSAGE);
  CHECK(run(avl, "--tables", sub, "--alpha-range", "0deg:4deg:2deg", "--mach", "0", "--length-unit", "", NULL) ==
        HQ_EUSAGE);
  CHECK(run(avl, "--tables", sub, "--alpha-range", "0deg:4deg:2deg", "--mach", "0", "--length-unit", NULL) == HQ_EUSAGE);
  CHECK(run(avl, "--tables", sub, "--alpha-range", "0deg:4deg:2deg", "--mach", "0", "--ref", "1,2", NULL) == HQ_EUSAGE);
  CHECK(access(sub, F_OK) != 0);
  CHECK(run(avl, "--length-unit", "ft", NULL) == HQ_EUSAGE && strstr(err, "go with --tables") != NULL);
  CHECK(run(avl, "--second-order", NULL) == HQ_EUSAGE && strstr(err, "go with --tables") != NULL);
  /* --avl-control-derivatives: the control columns change, nothing else does (the flow is the same) */
  {
    static char plainout[1 << 16];
    CHECK(run("tests/vlm/data/wing.avl", "--alpha", "5deg", "--json", NULL) == 0);
    snprintf(plainout, sizeof plainout, "%s", out);
    CHECK(run("tests/vlm/data/wing.avl", "--alpha", "5deg", "--json", "--avl-control-derivatives", NULL) == 0);
    CHECK(strcmp(plainout, out) != 0);
    const char *c1 = strstr(plainout, "\"CL\""), *c2 = strstr(out, "\"CL\"");
    CHECK(c1 && c2 && strncmp(c1, c2, 40) == 0);
  }
  /* --second-order with --tables: recorded in the command line, cross and square tables written */
  snprintf(sub, sizeof sub, "%s/so", dir);
  CHECK(run(avl, "--tables", sub, "--alpha-range", "0deg:4deg:2deg", "--mach", "0", "--second-order", NULL) == 0);
  snprintf(path, sizeof path, "%s/tables.yaml", sub);
  {
    const char *y2 = slurp(path);
    CHECK(y2 && strstr(y2, "--mach 0 --second-order\n") != NULL);
    CHECK(y2 && strstr(y2, "* q_hat}") != NULL);
  }
  /* help */
  CHECK(run("--help", NULL) == 0 && strstr(out, "--length-unit UNIT") && strstr(out, "also with --tables"));

  /* the key table */
  int i, jj, power;
  CHECK_STR(hq_apparent_mass_key(0, &i, &jj, &power), "uu");
  CHECK(i == 0 && jj == 0 && power == 3);
  CHECK_STR(hq_apparent_mass_key(13, &i, &jj, &power), "wq");
  CHECK(i == 2 && jj == 4 && power == 4);
  CHECK_STR(hq_apparent_mass_key(20, &i, &jj, &power), "qr");
  CHECK(i == 4 && jj == 5 && power == 5);
  CHECK(hq_apparent_mass_key(21, NULL, NULL, NULL) == NULL && hq_apparent_mass_key(-1, NULL, NULL, NULL) == NULL);

  snprintf(path, sizeof path, "rm -rf '%s'", dir);
  CHECK(system(path) == 0);
  hq_vlm_free(v);
  hq_avl_free(g);
}

int main(void)
{
  test_wing();
  test_rules();
  test_fin();
  test_plane();
  test_cli();
  CHECK_DONE();
}
