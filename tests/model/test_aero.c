/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The model module: unit conversion at load (the F-16 model file against hand conversions),
 * the moment-reference transfer for a CG shift (against the F-16 code's own formula),
 * stability-axis coefficients turned to body axes, and datasets changing exactly the terms
 * they name. */
#include "check.h"
#include "load_model.h"
#include "hqkit/dynamics.h"

#define DEG (M_PI / 180.0)
/* NIST SP 811 (2008) App. B: exact definitions */
#define FT 0.3048
#define LBF 4.4482216152605
#define SLUG (LBF / FT)


/* Coefficients at one state, through the build-up only. */
static void coeffs(const hq_aircraft *ac, double vt, double alpha, double beta, double alt, double p, double q, double r,
                   const double *defl, hq_outputs *y)
{
  hq_air air;
  CHECK(hq_air_data(ac->model, vt, alpha, beta, alt, p, q, r, &air, NULL) == HQ_OK);
  CHECK(hq_aircraft_aero_eval(ac, &air, defl, &y->aero) == HQ_OK);
  y->air = air;  /* the aerodynamics fill only y->aero */
}

/* models/f16/f16.yaml, numbers as written there, converted by hand. */
static void test_f16_units(const hq_model *m)
{
  CHECK_REL(m->S, 300 * FT * FT, 1e-15, 0);           /* 27.870912 m^2 */
  CHECK_REL(m->b, 30 * FT, 1e-15, 0);                 /* 9.144 m */
  CHECK_REL(m->c, 11.32 * FT, 1e-15, 0);              /* 3.450336 m */
  CHECK_REL(m->gravity, 32.17 * FT, 1e-15, 0);        /* 9.805416 m/s^2 */
  const hq_mass_case *mc = &m->mass_cases[0];
  CHECK_REL(mc->mass, 20500 * LBF / (32.17 * FT), 1e-14, 0);  /* weight / g = 637.2397 slug */
  CHECK_REL(mc->mass / SLUG, 20500 / 32.17, 1e-14, 0);
  CHECK_REL(mc->inertia[0][0], 9496 * SLUG * FT * FT, 1e-14, 0);  /* 12874.8 kg m^2 */
  CHECK_REL(mc->inertia[1][1], 55814 * SLUG * FT * FT, 1e-14, 0);
  CHECK_REL(mc->inertia[2][2], 63100 * SLUG * FT * FT, 1e-14, 0);
  CHECK_REL(mc->inertia[0][2], -982 * SLUG * FT * FT, 1e-14, 0);  /* Ixz > 0 enters J as -Ixz */
  CHECK_REL(mc->inertia[2][0], -982 * SLUG * FT * FT, 1e-14, 0);
  CHECK_ABS(mc->inertia[0][1], 0, 0);
  CHECK_REL(mc->cg[0], -0.35 * 11.32 * FT, 1e-14, 0);   /* 0.35 MAC aft of the leading edge at x = 0 */
  CHECK_REL(m->aero_ref[0], -0.35 * 11.32 * FT, 1e-14, 0);
  CHECK(m->nengines == 1);
  CHECK_REL(m->engines[0].angular_momentum, 160 * SLUG * FT * FT, 1e-14, 0);
  CHECK(m->engines[0].dynamics == HQ_ENGINE_F16_POWER && m->engines[0].f16_throttle_law);
  int e = hq_model_effector(m, "elevator");
  CHECK(e >= 0);
  if (e >= 0) {
    CHECK_REL(m->effectors[e].max, 25 * DEG, 1e-15, 0);
    CHECK_REL(m->effectors[e].rate_max, 60 * DEG, 1e-15, 0);
    CHECK_REL(m->effectors[e].tau, 0.049505, 1e-15, 0);
  }
  CHECK(m->ndatasets == 2 && hq_model_dataset(m, "textbook") == 0 && hq_model_dataset(m, "daveml-2004") == 1);
}

/* CG shift on the F-16 (data about XCGR = 0.35 MAC). Stevens & Lewis's F16 routine moves the
 * moments to the CG with CM = CM + CZ (XCGR - XCG) and CN = CN - CY (XCGR - XCG) CBAR / B;
 * forces and Cl are unchanged (the CG moves along x only). */
static void test_cg_transfer_f16(const hq_model *m)
{
  hq_aircraft ac;
  hq_diag d;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  double defl[HQ_AC_MAX_EFFECTORS] = {0};
  defl[hq_model_effector(m, "elevator")] = -3 * DEG;
  defl[hq_model_effector(m, "aileron")] = 5 * DEG;
  defl[hq_model_effector(m, "rudder")] = -4 * DEG;
  hq_outputs y35, y30, y38;
  double vt = 500 * FT, alt = 10000 * FT;
  coeffs(&ac, vt, 10 * DEG, 5 * DEG, alt, 0.2, 0.1, -0.1, defl, &y35);
  for (int i = 0; i < 6; i++) CHECK_ABS(y35.aero.coeff[i], y35.aero.coeff_ref[i], 1e-15);  /* CG at the reference */
  CHECK(hq_aircraft_set_cg_mac(&ac, 0.30, &d) == HQ_OK);
  CHECK_ABS(hq_aircraft_cg_mac(&ac), 0.30, 1e-14);
  coeffs(&ac, vt, 10 * DEG, 5 * DEG, alt, 0.2, 0.1, -0.1, defl, &y30);
  CHECK(hq_aircraft_set_cg_mac(&ac, 0.38, &d) == HQ_OK);
  coeffs(&ac, vt, 10 * DEG, 5 * DEG, alt, 0.2, 0.1, -0.1, defl, &y38);
  double cbar = 11.32, b = 30;
  for (int i = 0; i < 6; i++) CHECK_ABS(y30.aero.coeff_ref[i], y35.aero.coeff_ref[i], 1e-15);
  CHECK_ABS(y30.aero.coeff[HQ_CX], y35.aero.coeff[HQ_CX], 1e-15);
  CHECK_ABS(y30.aero.coeff[HQ_CY], y35.aero.coeff[HQ_CY], 1e-15);
  CHECK_ABS(y30.aero.coeff[HQ_CZ], y35.aero.coeff[HQ_CZ], 1e-15);
  CHECK_ABS(y30.aero.coeff[HQ_CL_ROLL], y35.aero.coeff[HQ_CL_ROLL], 1e-15);
  CHECK_ABS(y30.aero.coeff[HQ_CM], y35.aero.coeff_ref[HQ_CM] + y35.aero.coeff[HQ_CZ] * (0.35 - 0.30), 1e-13);
  CHECK_ABS(y30.aero.coeff[HQ_CN], y35.aero.coeff_ref[HQ_CN] - y35.aero.coeff[HQ_CY] * (0.35 - 0.30) * cbar / b, 1e-13);
  CHECK_ABS(y38.aero.coeff[HQ_CM], y35.aero.coeff_ref[HQ_CM] + y35.aero.coeff[HQ_CZ] * (0.35 - 0.38), 1e-13);
  CHECK_ABS(y38.aero.coeff[HQ_CN], y35.aero.coeff_ref[HQ_CN] - y35.aero.coeff[HQ_CY] * (0.35 - 0.38) * cbar / b, 1e-13);
  /* the shift is not trivially zero at this state */
  CHECK(fabs(y30.aero.coeff[HQ_CM] - y35.aero.coeff[HQ_CM]) > 1e-3);
  /* the moment itself: M_cg = M_ref + (x_ref - x_cg) x F; pitch: -dx * Z with dx = x_ref - x_cg */
  double dx = m->aero_ref[0] - hq_model_mac_x(m, 0.38);
  CHECK_REL(y38.aero.moment[1], y38.air.qbar * m->S * m->c * y35.aero.coeff_ref[HQ_CM] - dx * y38.aero.force[2], 1e-12, 1e-9);
}

/* The constructed box model: CZ = -0.5, CY = 0.1, Cm = 0.01, Cn = 0.002 about 0.25 MAC; CG
 * moved to 0.30 MAC: Cm = 0.01 + (-0.5)(0.25 - 0.30) = 0.035, Cn = 0.002 - 0.1 (0.25 - 0.30) 2/10 = 0.003. */
static void test_cg_transfer_box(void)
{
  hq_model *m = load("tests/model/data/box.yaml");
  if (!m) return;
  hq_aircraft ac;
  hq_diag d;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  CHECK(hq_aircraft_set_config(&ac, "cz_cmd", -0.5, &d) == HQ_OK);
  CHECK(hq_aircraft_set_config(&ac, "cy_cmd", 0.1, &d) == HQ_OK);
  CHECK(hq_aircraft_set_config(&ac, "cm_cmd", 0.01, &d) == HQ_OK);
  CHECK(hq_aircraft_set_config(&ac, "cn_cmd", 0.002, &d) == HQ_OK);
  CHECK(hq_aircraft_set_config(&ac, "no_such", 1, &d) == HQ_EUSAGE);
  CHECK(hq_aircraft_set_cg_mac(&ac, 0.30, &d) == HQ_OK);
  double defl[HQ_AC_MAX_EFFECTORS] = {0};
  hq_outputs y;
  coeffs(&ac, 100, 0, 0, 0, 0, 0, 0, defl, &y);
  CHECK_ABS(y.aero.coeff[HQ_CM], 0.035, 1e-15);
  CHECK_ABS(y.aero.coeff[HQ_CN], 0.003, 1e-15);
  CHECK_ABS(y.aero.coeff[HQ_CL_ROLL], 0, 1e-15);
  CHECK_ABS(y.aero.coeff_ref[HQ_CM], 0.01, 1e-15);
  hq_model_free(m);
}

/* Stability axes are body axes turned by alpha about y. With CD, CY, CL, Cl, Cm, Cn given:
 *   CX = -CD cos(a) + CL sin(a),  CZ = -CD sin(a) - CL cos(a),
 *   Cl_body = Cl cos(a) - Cn sin(a),  Cn_body = Cl sin(a) + Cn cos(a),  CY and Cm unchanged.
 * At alpha 10 deg, CD 0.05, CL 0.8, Cl 0.01, Cn 0.003:
 *   CX = 0.08967815, CZ = -0.79652861, Cl = 0.00932713, Cn = 0.00469091. */
static void test_stability_axes(void)
{
  hq_model *m = load("tests/model/data/stability.yaml");
  if (!m) return;
  CHECK(m->stability_axes == 1);
  CHECK_STR(hq_model_coeff_name(m, HQ_CX), "CD");
  CHECK_STR(hq_model_coeff_name(m, HQ_CZ), "CL");
  hq_aircraft ac;
  hq_diag d;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  static const struct { const char *name; double v; } set[] = {
    {"cd_cmd", 0.05}, {"cy_cmd", 0.02}, {"cl_cmd", 0.8}, {"croll_cmd", 0.01}, {"cm_cmd", -0.02}, {"cn_cmd", 0.003}};
  for (size_t i = 0; i < sizeof set / sizeof set[0]; i++) CHECK(hq_aircraft_set_config(&ac, set[i].name, set[i].v, &d) == HQ_OK);
  double defl[HQ_AC_MAX_EFFECTORS] = {0};
  hq_outputs y;
  double a = 10 * DEG;
  coeffs(&ac, 100, a, 0, 0, 0, 0, 0, defl, &y);
  CHECK_ABS(y.aero.coeff_ref[HQ_CX], 0.05, 1e-15);   /* as given, in the model's axes */
  CHECK_ABS(y.aero.coeff_ref[HQ_CZ], 0.8, 1e-15);
  CHECK_ABS(y.aero.coeff[HQ_CX], -0.05 * cos(a) + 0.8 * sin(a), 1e-15);
  CHECK_ABS(y.aero.coeff[HQ_CZ], -0.05 * sin(a) - 0.8 * cos(a), 1e-15);
  CHECK_ABS(y.aero.coeff[HQ_CX], 0.08967815, 1e-8);
  CHECK_ABS(y.aero.coeff[HQ_CZ], -0.79652861, 1e-8);
  CHECK_ABS(y.aero.coeff[HQ_CY], 0.02, 1e-15);
  CHECK_ABS(y.aero.coeff[HQ_CM], -0.02, 1e-15);
  CHECK_ABS(y.aero.coeff[HQ_CL_ROLL], 0.00932713, 1e-8);
  CHECK_ABS(y.aero.coeff[HQ_CN], 0.00469091, 1e-8);
  /* alpha = 0: the axes coincide, CX = -CD, CZ = -CL */
  coeffs(&ac, 100, 0, 0, 0, 0, 0, 0, defl, &y);
  CHECK_ABS(y.aero.coeff[HQ_CX], -0.05, 1e-15);
  CHECK_ABS(y.aero.coeff[HQ_CZ], -0.8, 1e-15);
  /* body forces are qbar S times the body coefficients */
  CHECK_REL(y.aero.force[2], y.air.qbar * m->S * -0.8, 1e-15, 0);
  hq_model_free(m);
}

/* data/datasets.yaml at alpha 5 deg, elevator 2 deg (0.034906585 rad):
 *   base:     CX = -0.03, CZ = CZ0(5 deg) - 0.4 de = -0.5 - 0.013962634 = -0.513962634,
 *             Cm = 0.02 - 1.2 de = -0.021887902, Cl = 0
 *   replaced: CZde -> -0.3 de:  CZ = -0.510471976 (nothing else)
 *   scaled:   Cmde x 0.5:       Cm = 0.02 - 0.6 de = -0.000943951 (nothing else)
 *   added:    + Cl0 = 0.004     (nothing else)
 *   removed:  - CX0             CX = 0 (nothing else) */
static void test_datasets(void)
{
  hq_model *m = load("tests/model/data/datasets.yaml");
  if (!m) return;
  CHECK(m->ndatasets == 5);
  static const char *const names[] = {"base", "replaced", "scaled", "added", "removed"};
  for (int i = 0; i < 5 && i < m->ndatasets; i++) CHECK_STR(m->datasets[i].name, names[i]);
  int nbase = m->datasets[0].nterms;
  CHECK(nbase == 5);
  CHECK(m->datasets[1].nterms == nbase && m->datasets[2].nterms == nbase);
  CHECK(m->datasets[3].nterms == nbase + 1 && m->datasets[4].nterms == nbase - 1);
  hq_aircraft ac;
  hq_diag d;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  CHECK(ac.dataset == 0);
  CHECK(hq_aircraft_set_dataset(&ac, "rans", &d) == HQ_EUSAGE);
  double de = 2 * DEG, defl[HQ_AC_MAX_EFFECTORS] = {0};
  defl[hq_model_effector(m, "elevator")] = de;
  double base[6] = {-0.03, 0, -0.5 - 0.4 * de, 0, 0.02 - 1.2 * de, 0};
  double want[5][6];
  for (int k = 0; k < 5; k++)
    for (int i = 0; i < 6; i++) want[k][i] = base[i];
  want[1][HQ_CZ] = -0.5 - 0.3 * de;
  want[2][HQ_CM] = 0.02 - 0.6 * de;
  want[3][HQ_CL_ROLL] = 0.004;
  want[4][HQ_CX] = 0;
  CHECK_ABS(base[HQ_CZ], -0.513962634, 1e-9);
  CHECK_ABS(want[1][HQ_CZ], -0.510471976, 1e-9);
  CHECK_ABS(want[2][HQ_CM], -0.000943951, 1e-9);
  for (int k = 0; k < 5; k++) {
    CHECK(hq_aircraft_set_dataset(&ac, names[k], &d) == HQ_OK);
    CHECK(ac.dataset == k);
    hq_outputs y;
    coeffs(&ac, 100, 5 * DEG, 0, 0, 0, 0, 0, defl, &y);
    for (int i = 0; i < 6; i++) {
      if (fabs(y.aero.coeff_ref[i] - want[k][i]) > 1e-15)
        fprintf(stderr, "dataset %s, coefficient %d: %.15g, want %.15g\n", names[k], i, y.aero.coeff_ref[i], want[k][i]);
      CHECK_ABS(y.aero.coeff_ref[i], want[k][i], 1e-15);
    }
  }
  hq_model_free(m);
}

int main(void)
{
  hq_model *f16 = load("models/f16/f16.yaml");
  if (f16) {
    test_f16_units(f16);
    test_cg_transfer_f16(f16);
    hq_model_free(f16);
  }
  test_cg_transfer_box();
  test_stability_axes();
  test_datasets();
  CHECK_DONE();
}
