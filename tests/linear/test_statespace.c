/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Named state-space models: names, subsets, partitions, JSON/CSV/Octave writers, bad input. */
#include <stdlib.h>

#include "check.h"
#include "hqkit/linear/statespace.h"

/* Writer output into a string (tmpfile keeps the test free of fixed paths). */
static char text[8192];

static hq_status capture(hq_status (*writer)(const hq_statespace *, FILE *, hq_diag *),
                         const hq_statespace *ss) {
  hq_diag d;
  FILE *f = tmpfile();
  if (!f) return HQ_EIO;
  hq_status st = writer(ss, f, &d);
  rewind(f);
  size_t n = fread(text, 1, sizeof text - 1, f);
  text[n] = '\0';
  fclose(f);
  return st;
}

static hq_statespace *small_model(void) {
  hq_diag d;
  hq_statespace *ss = hq_statespace_alloc(2, 1, 1);
  CHECK(ss != NULL);
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 0, "VT", "m/s", &d) == HQ_OK);
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 1, "alpha", "rad", &d) == HQ_OK);
  CHECK(hq_statespace_set_name(ss, HQ_SS_INPUT, 0, "elevator", "rad", &d) == HQ_OK);
  CHECK(hq_statespace_set_name(ss, HQ_SS_OUTPUT, 0, "alpha_deg", "deg", &d) == HQ_OK);
  const double A[4] = {-0.02, 8.8, -0.00025, -1.0189};
  memcpy(ss->A, A, sizeof A);
  ss->B[0] = 0.1737;
  ss->B[1] = -0.0021499;
  ss->C[1] = 57.29577951308232; /* needs 16 digits to read back */
  ss->D[0] = 0.1 + 0.2;         /* needs 17 */
  return ss;
}

static void test_writers(void) {
  hq_statespace *ss = small_model();
  CHECK(capture(hq_statespace_write_json, ss) == HQ_OK);
  CHECK_STR(text,
            "{\n"
            "  \"n\": 2,\n"
            "  \"m\": 1,\n"
            "  \"p\": 1,\n"
            "  \"states\": [{\"name\": \"VT\", \"unit\": \"m/s\"}, {\"name\": \"alpha\", \"unit\": \"rad\"}],\n"
            "  \"inputs\": [{\"name\": \"elevator\", \"unit\": \"rad\"}],\n"
            "  \"outputs\": [{\"name\": \"alpha_deg\", \"unit\": \"deg\"}],\n"
            "  \"A\": [\n"
            "    [-0.02, 8.8],\n"
            "    [-0.00025, -1.0189]\n"
            "  ],\n"
            "  \"B\": [\n"
            "    [0.1737],\n"
            "    [-0.0021499]\n"
            "  ],\n"
            "  \"C\": [\n"
            "    [0, 57.29577951308232]\n"
            "  ],\n"
            "  \"D\": [\n"
            "    [0.30000000000000004]\n"
            "  ]\n"
            "}\n");
  CHECK(capture(hq_statespace_write_csv, ss) == HQ_OK);
  CHECK_STR(text,
            "matrix,row,row_unit,col,col_unit,value\n"
            "A,VT,m/s,VT,m/s,-0.02\n"
            "A,VT,m/s,alpha,rad,8.8\n"
            "A,alpha,rad,VT,m/s,-0.00025\n"
            "A,alpha,rad,alpha,rad,-1.0189\n"
            "B,VT,m/s,elevator,rad,0.1737\n"
            "B,alpha,rad,elevator,rad,-0.0021499\n"
            "C,alpha_deg,deg,VT,m/s,0\n"
            "C,alpha_deg,deg,alpha,rad,57.29577951308232\n"
            "D,alpha_deg,deg,elevator,rad,0.30000000000000004\n");
  CHECK(capture(hq_statespace_write_octave, ss) == HQ_OK);
  CHECK_STR(text,
            "% hqkit linear model: 2 states, 1 inputs, 1 outputs\n"
            "A = [\n"
            "  -0.02 8.8;\n"
            "  -0.00025 -1.0189\n"
            "];\n"
            "B = [\n"
            "  0.1737;\n"
            "  -0.0021499\n"
            "];\n"
            "C = [\n"
            "  0 57.29577951308232\n"
            "];\n"
            "D = [\n"
            "  0.30000000000000004\n"
            "];\n"
            "state_names = {'VT', 'alpha'};\n"
            "state_units = {'m/s', 'rad'};\n"
            "input_names = {'elevator'};\n"
            "input_units = {'rad'};\n"
            "output_names = {'alpha_deg'};\n"
            "output_units = {'deg'};\n"
            "% sys = ss(A, B, C, D, 'StateName', state_names, 'InputName', input_names, "
            "'OutputName', output_names);\n");
  /* a model without inputs and outputs: empty matrices keep their shape */
  hq_diag d;
  hq_statespace *a = hq_statespace_alloc(1, 0, 0);
  CHECK(hq_statespace_set_name(a, HQ_SS_STATE, 0, "r", "rad/s", &d) == HQ_OK);
  a->A[0] = -0.0;
  CHECK(capture(hq_statespace_write_octave, a) == HQ_OK);
  CHECK(strstr(text, "A = [\n  0\n];\nB = zeros(1, 0);\nC = zeros(0, 1);\nD = zeros(0, 0);\n") != NULL);
  CHECK(strstr(text, "input_names = {};\n") != NULL);
  CHECK(capture(hq_statespace_write_json, a) == HQ_OK);
  CHECK(strstr(text, "\"B\": [\n    []\n  ],\n  \"C\": [],\n  \"D\": []\n}\n") != NULL);
  CHECK(capture(hq_statespace_write_csv, a) == HQ_OK);
  CHECK_STR(text, "matrix,row,row_unit,col,col_unit,value\nA,r,rad/s,r,rad/s,0\n");
  /* same model, same bytes */
  char first[8192];
  CHECK(capture(hq_statespace_write_json, ss) == HQ_OK);
  strcpy(first, text);
  CHECK(capture(hq_statespace_write_json, ss) == HQ_OK);
  CHECK_STR(text, first);
  /* bad: a failing stream, an unnamed signal, a NaN entry */
  FILE *full = fopen("/dev/full", "w");
  if (full) {
    CHECK(hq_statespace_write_csv(ss, full, &d) == HQ_EIO);
    fclose(full);
  }
  CHECK(hq_statespace_write_csv(ss, NULL, &d) == HQ_EINTERNAL);
  hq_statespace *u = hq_statespace_alloc(2, 0, 0);
  CHECK(hq_statespace_set_name(u, HQ_SS_STATE, 0, "q", "rad/s", &d) == HQ_OK);
  CHECK(capture(hq_statespace_write_json, u) == HQ_EINPUT);
  CHECK_STR(text, "");
  CHECK(hq_statespace_set_name(u, HQ_SS_STATE, 1, "q", "rad/s", &d) == HQ_OK);
  CHECK(hq_statespace_validate(u, &d) == HQ_EINPUT);
  CHECK(strstr(d.message, "used twice") != NULL);
  CHECK(hq_statespace_set_name(u, HQ_SS_STATE, 1, "theta", "rad", &d) == HQ_OK);
  CHECK(hq_statespace_validate(u, &d) == HQ_OK);
  u->A[3] = NAN;
  CHECK(hq_statespace_validate(u, &d) == HQ_EINPUT);
  CHECK(strstr(d.message, "A(2,2)") != NULL);
  CHECK(capture(hq_statespace_write_octave, u) == HQ_EINPUT);
  hq_statespace_free(u);
  hq_statespace_free(a);
  hq_statespace_free(ss);
}

static void test_names(void) {
  hq_diag d;
  hq_statespace *ss = hq_statespace_alloc(2, 1, 0);
  CHECK(hq_statespace_alloc(0, 1, 1) == NULL);
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 0, "power_1", "percent", &d) == HQ_OK);
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 1, "_x2", NULL, &d) == HQ_OK);
  CHECK_STR(ss->x[1].unit, "");
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 2, "p", "rad/s", &d) == HQ_EINPUT);
  CHECK(hq_statespace_set_name(ss, HQ_SS_OUTPUT, 0, "p", "rad/s", &d) == HQ_EINPUT);
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 0, "1p", "", &d) == HQ_EINPUT);
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 0, "p q", "", &d) == HQ_EINPUT);
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 0, "", "", &d) == HQ_EINPUT);
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 0, "a_name_that_is_far_too_long_for_it", "", &d) == HQ_EINPUT);
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 0, "p", "m,s", &d) == HQ_EINPUT);
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 0, "p", "\"m\"", &d) == HQ_EINPUT);
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 0, "p", "it's", &d) == HQ_EINPUT);
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 0, "p", "a unit far too long for it", &d) == HQ_EINPUT);
  CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, 0, NULL, "", &d) == HQ_EINTERNAL);
  CHECK_STR(ss->x[0].name, "power_1"); /* unchanged by the rejected calls */
  CHECK(hq_statespace_find(ss, HQ_SS_STATE, "power_1") == 0);
  CHECK(hq_statespace_find(ss, HQ_SS_STATE, "_x2") == 1);
  CHECK(hq_statespace_find(ss, HQ_SS_STATE, "x") == -1);
  CHECK(hq_statespace_find(ss, HQ_SS_INPUT, "power_1") == -1);
  hq_statespace_free(ss);
  hq_statespace_free(NULL);
  /* classes */
  CHECK(hq_statespace_class("VT") == HQ_SC_SPEED);
  CHECK(hq_statespace_class("u") == HQ_SC_SPEED);
  CHECK(hq_statespace_class("w") == HQ_SC_ALPHA);
  CHECK(hq_statespace_class("v") == HQ_SC_BETA);
  CHECK(hq_statespace_class("the") == HQ_SC_THETA);
  CHECK(hq_statespace_class("altitude") == HQ_SC_ALTITUDE);
  CHECK(hq_statespace_class("power_2") == HQ_SC_ENGINE);
  CHECK(hq_statespace_class("thrust1") == HQ_SC_ENGINE);
  CHECK(hq_statespace_class("powerful") == HQ_SC_OTHER);
  CHECK(hq_statespace_class("elevator_rate") == HQ_SC_PITCH_CONTROL);
  CHECK(hq_statespace_class("rudder") == HQ_SC_LATERAL_CONTROL);
  CHECK(hq_statespace_class("V") == HQ_SC_OTHER); /* ambiguous: not guessed */
  CHECK(hq_statespace_class(NULL) == HQ_SC_OTHER);
}

/* 13 states, 4 inputs, 4 outputs; entry (i, j) = 100 i + j + 1 where coupled */
static hq_statespace *full_model(void) {
  static const char *xs[] = {"VT", "alpha", "theta", "q", "beta", "phi", "p", "r", "psi",
                             "north", "east", "altitude", "power_1"};
  static const char *xu[] = {"m/s", "rad", "rad", "rad/s", "rad", "rad", "rad/s", "rad/s",
                             "rad", "m", "m", "m", "percent"};
  static const char *us[] = {"elevator", "throttle", "aileron", "rudder"};
  static const char *ys[] = {"nz", "ay", "mixed", "VT_out"};
  hq_diag d;
  hq_statespace *ss = hq_statespace_alloc(13, 4, 4);
  for (size_t i = 0; i < 13; i++) CHECK(hq_statespace_set_name(ss, HQ_SS_STATE, i, xs[i], xu[i], &d) == HQ_OK);
  for (size_t i = 0; i < 4; i++) CHECK(hq_statespace_set_name(ss, HQ_SS_INPUT, i, us[i], "rad", &d) == HQ_OK);
  for (size_t i = 0; i < 4; i++) CHECK(hq_statespace_set_name(ss, HQ_SS_OUTPUT, i, ys[i], "", &d) == HQ_OK);
  for (size_t i = 0; i < 13; i++) {
    for (size_t j = 0; j < 13; j++) ss->A[i * 13 + j] = 100.0 * (double)i + (double)j + 1.0;
    for (size_t j = 0; j < 4; j++) ss->B[i * 4 + j] = -(100.0 * (double)i + (double)j + 1.0);
  }
  ss->C[0 * 13 + 1] = 1.0; ss->C[0 * 13 + 3] = 2.0; ss->D[0 * 4 + 0] = 3.0; /* nz */
  ss->C[1 * 13 + 4] = 1.0; ss->C[1 * 13 + 7] = 2.0; ss->D[1 * 4 + 3] = 3.0; /* ay */
  ss->C[2 * 13 + 1] = 1.0; ss->C[2 * 13 + 4] = 1.0;                        /* mixed */
  ss->C[3 * 13 + 0] = 1.0;                                                  /* VT_out */
  return ss;
}

static void test_select_partition(void) {
  hq_diag d;
  hq_statespace *ss = full_model(), *out = NULL;
  const char *st[] = {"q", "alpha"}, *in[] = {"rudder"}, *ou[] = {"mixed"};
  CHECK(hq_statespace_select(ss, st, 2, in, 1, ou, 1, &out, &d) == HQ_OK);
  CHECK(out && out->n == 2 && out->m == 1 && out->p == 1);
  if (out) {
    CHECK_STR(out->x[0].name, "q");
    CHECK_STR(out->x[1].unit, "rad");
    CHECK_ABS(out->A[0], 304.0, 0.0);       /* (q, q) */
    CHECK_ABS(out->A[1], 302.0, 0.0);       /* (q, alpha) */
    CHECK_ABS(out->A[2], 104.0, 0.0);       /* (alpha, q) */
    CHECK_ABS(out->B[0], -304.0, 0.0);      /* (q, rudder) */
    CHECK_ABS(out->C[0], 0.0, 0.0);
    CHECK_ABS(out->C[1], 1.0, 0.0);
    CHECK(hq_statespace_validate(out, &d) == HQ_OK);
  }
  hq_statespace_free(out);
  /* NULL lists keep everything; count 0 keeps none */
  CHECK(hq_statespace_select(ss, NULL, 0, in, 0, NULL, 0, &out, &d) == HQ_OK);
  CHECK(out && out->n == 13 && out->m == 0 && out->p == 4);
  if (out) CHECK(memcmp(out->A, ss->A, 169 * sizeof(double)) == 0);
  hq_statespace_free(out);
  /* bad selections */
  const char *unknown[] = {"alpha", "gamma"}, *twice[] = {"p", "p"};
  CHECK(hq_statespace_select(ss, unknown, 2, NULL, 0, NULL, 0, &out, &d) == HQ_EINPUT);
  CHECK(out == NULL && strstr(d.message, "gamma") != NULL);
  CHECK(hq_statespace_select(ss, twice, 2, NULL, 0, NULL, 0, &out, &d) == HQ_EINPUT);
  CHECK(strstr(d.message, "twice") != NULL);
  CHECK(hq_statespace_select(ss, st, 0, NULL, 0, NULL, 0, &out, &d) == HQ_EINPUT);
  CHECK(hq_statespace_select(ss, NULL, 0, unknown, 2, NULL, 0, &out, &d) == HQ_EINPUT);
  CHECK(hq_statespace_select(ss, NULL, 0, NULL, 0, twice, 14, &out, &d) == HQ_EINPUT);
  CHECK(hq_statespace_select(NULL, NULL, 0, NULL, 0, NULL, 0, &out, &d) == HQ_EINTERNAL);

  /* longitudinal: VT alpha theta q north altitude power_1 / elevator throttle / nz VT_out */
  CHECK(hq_statespace_partition(ss, HQ_SS_LONGITUDINAL, &out, &d) == HQ_OK);
  CHECK(out && out->n == 7 && out->m == 2 && out->p == 2);
  if (out) {
    const char *want[] = {"VT", "alpha", "theta", "q", "north", "altitude", "power_1"};
    for (size_t i = 0; i < 7; i++) CHECK_STR(out->x[i].name, want[i]);
    CHECK_STR(out->u[0].name, "elevator");
    CHECK_STR(out->u[1].name, "throttle");
    CHECK_STR(out->y[0].name, "nz");
    CHECK_STR(out->y[1].name, "VT_out");
    CHECK_ABS(out->A[4 * 7 + 6], 100.0 * 9 + 12 + 1, 0.0); /* (north, power_1) */
    CHECK_ABS(out->D[0], 3.0, 0.0);
  }
  hq_statespace_free(out);
  /* lateral: beta phi p r psi east / aileron rudder / ay */
  CHECK(hq_statespace_partition(ss, HQ_SS_LATERAL, &out, &d) == HQ_OK);
  CHECK(out && out->n == 6 && out->m == 2 && out->p == 1);
  if (out) {
    const char *want[] = {"beta", "phi", "p", "r", "psi", "east"};
    for (size_t i = 0; i < 6; i++) CHECK_STR(out->x[i].name, want[i]);
    CHECK_STR(out->u[1].name, "rudder");
    CHECK_STR(out->y[0].name, "ay");
    CHECK_ABS(out->C[3], 2.0, 0.0);  /* ay from r */
    CHECK_ABS(out->D[1], 3.0, 0.0);  /* ay from rudder */
  }
  hq_statespace_free(out);
  hq_statespace_free(ss);
  /* no lateral states at all */
  hq_statespace *lon = hq_statespace_alloc(2, 0, 0);
  CHECK(hq_statespace_set_name(lon, HQ_SS_STATE, 0, "alpha", "rad", &d) == HQ_OK);
  CHECK(hq_statespace_set_name(lon, HQ_SS_STATE, 1, "q", "rad/s", &d) == HQ_OK);
  CHECK(hq_statespace_partition(lon, HQ_SS_LATERAL, &out, &d) == HQ_EINPUT);
  CHECK(out == NULL && strstr(d.message, "lateral") != NULL);
  CHECK(hq_statespace_partition(lon, HQ_SS_LONGITUDINAL, &out, &d) == HQ_OK);
  hq_statespace_free(out);
  hq_statespace_free(lon);
}

int main(void) {
  test_writers();
  test_names();
  test_select_partition();
  CHECK_DONE();
}
