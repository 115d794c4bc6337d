/* SPDX-License-Identifier: GPL-3.0-or-later */
/* hq_aero_eval_zeroed (the scaled effectors' increments with shared table lookups) against
 * separate hq_aero_eval calls, bit for bit: the Flying-V model, both datasets, states inside and
 * outside the tables' breakpoints (Mach below the calibration tables' 0.3 and above 0.85, alpha
 * beyond 24 deg), with rates (the data's rotation centre), every subset of effectors tried. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "load_model.h"

static double uniform(unsigned *seed, double lo, double hi)
{
  *seed = *seed * 1103515245u + 12345u;
  return lo + (hi - lo) * ((*seed >> 8) & 0xffffff) / (double)0xffffff;
}

static int same(const hq_aero_result *a, const hq_aero_result *b)
{
  return memcmp(a->coeff, b->coeff, sizeof a->coeff) == 0 && memcmp(a->coeff_ref, b->coeff_ref, sizeof a->coeff_ref) == 0 &&
         memcmp(a->force, b->force, sizeof a->force) == 0 && memcmp(a->moment, b->moment, sizeof a->moment) == 0 &&
         a->range_flags == b->range_flags && a->range_table == b->range_table;
}

int main(void)
{
  hq_model *m = load("models/flying-v/flying-v.yaml");
  if (!m) { CHECK_DONE(); }
  unsigned seed = 12345;
  int flap = hq_model_config(m, "flap"), ne = m->neffectors, bad = 0, cases = 0;
  CHECK(flap >= 0);
  for (int ds = 0; ds < m->ndatasets; ds++)
    for (int k = 0; k < 400; k++) {
      double mach = uniform(&seed, 0.15, 0.95), alpha = uniform(&seed, -8, 30) * M_PI / 180;
      double beta = uniform(&seed, -10, 10) * M_PI / 180, rate = k % 2 ? uniform(&seed, -0.3, 0.3) : 0;
      hq_air air;
      double vt = mach * 340.0;
      CHECK(hq_air_data(m, vt, alpha, beta, 1000.0, rate, -0.5 * rate, 0.7 * rate, &air, NULL) == HQ_OK);
      double config[HQ_MODEL_MAX_CONFIG] = {0}, defl[HQ_MODEL_MAX_EFFECTORS];
      config[flap] = uniform(&seed, 0, 40) * M_PI / 180;
      for (int e = 0; e < ne; e++) defl[e] = uniform(&seed, -25, 25) * M_PI / 180;
      unsigned subset = 1u + (unsigned)(k % ((1 << ne) - 1));
      int zero[HQ_MODEL_MAX_EFFECTORS], n = 0;
      for (int e = 0; e < ne; e++)
        if (subset >> e & 1u) zero[n++] = e;
      hq_aero_result full, want, without[HQ_MODEL_MAX_EFFECTORS];
      int nok;
      hq_status s = hq_aero_eval_zeroed(m, ds, m->mass_cases[0].cg, config, &air, defl, n, zero, &full, without, &nok);
      hq_status ws = hq_aero_eval(m, ds, m->mass_cases[0].cg, config, &air, defl, &want);
      CHECK(s == ws);
      if (s || ws) continue;
      CHECK(nok == n);
      bad += !same(&full, &want);
      for (int i = 0; i < n; i++) {
        double d2[HQ_MODEL_MAX_EFFECTORS];
        memcpy(d2, defl, sizeof d2);
        d2[zero[i]] = 0.0;
        CHECK(hq_aero_eval(m, ds, m->mass_cases[0].cg, config, &air, d2, &want) == HQ_OK);
        bad += !same(&without[i], &want);
      }
      cases++;
    }
  CHECK(cases == 800);
  CHECK(bad == 0);
  if (bad) fprintf(stderr, "%d results differ\n", bad);
  hq_model_free(m);
  CHECK_DONE();
}
