/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The 17 DAVE-ML F-16 coefficient check cases (bjax/DAVE-ML-Schema, Demos/F16_aero_verify.m;
 * copy in tests/validation/data/aero_checkcases_daveml.csv), evaluated through the shipped model
 * file models/f16/f16.yaml and its build-up, dataset daveml-2004 (older Cl table; the check
 * cases need it, see the data README). Source tolerance: 1e-6 on every coefficient. */
#include "check.h"
#include "hqkit/core/csv.h"
#include "hqkit/dynamics.h"

#define DEG (M_PI / 180.0)
#define FT 0.3048

int main(void)
{
  hq_diag d;
  hq_model *m = hq_model_load("models/f16/f16.yaml", &d);
  CHECK(m != NULL);
  if (!m) { fprintf(stderr, "%s:%d:%d %s\n", d.file, d.line, d.column, d.message); CHECK_DONE(); }
  hq_csv *c = hq_csv_read("tests/validation/data/aero_checkcases_daveml.csv", 0, &d);
  CHECK(c != NULL);
  if (!c) { hq_model_free(m); CHECK_DONE(); }
  hq_aircraft ac;
  CHECK(hq_aircraft_init(&ac, m, &d) == HQ_OK);
  CHECK(hq_aircraft_set_dataset(&ac, "daveml-2004", &d) == HQ_OK);
  int col_vt = hq_csv_column(c, "VT"), col_cx = hq_csv_column(c, "CX");
  CHECK(col_vt >= 0 && col_cx >= 0);
  CHECK(c->nrow == 17);
  int ie = hq_model_effector(m, "elevator"), ia = hq_model_effector(m, "aileron"), ir = hq_model_effector(m, "rudder");
  for (int row = 0; row < c->nrow; row++) {
    double vt = hq_csv_at(c, row, col_vt) * FT;
    double alpha = hq_csv_at(c, row, col_vt + 1) * DEG, beta = hq_csv_at(c, row, col_vt + 2) * DEG;
    double p = hq_csv_at(c, row, col_vt + 3), q = hq_csv_at(c, row, col_vt + 4), r = hq_csv_at(c, row, col_vt + 5);
    double defl[3];
    defl[ie] = hq_csv_at(c, row, col_vt + 6) * DEG;
    defl[ia] = hq_csv_at(c, row, col_vt + 7) * DEG;
    defl[ir] = hq_csv_at(c, row, col_vt + 8) * DEG;
    CHECK(hq_aircraft_set_cg_mac(&ac, hq_csv_at(c, row, col_vt + 9), &d) == HQ_OK);
    hq_air air;
    CHECK(hq_air_data(m, vt, alpha, beta, 0.0, p, q, r, &air, &d) == HQ_OK);
    hq_outputs y;
    CHECK(hq_aircraft_aero_eval(&ac, &air, defl, &y.aero) == HQ_OK);
    for (int k = 0; k < 6; k++) {
      double want = hq_csv_at(c, row, col_cx + k);
      if (fabs(y.aero.coeff[k] - want) > 1e-6)
        fprintf(stderr, "case %d coefficient %s: %.12g vs %.12g\n", row + 1, c->names[col_cx + k], y.aero.coeff[k], want);
      CHECK_ABS(y.aero.coeff[k], want, 1e-6);
    }
  }
  hq_csv_free(c);
  hq_model_free(m);
  CHECK_DONE();
}
