/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Logarithmic decrement and damped-sinusoid fit on synthetic free responses with known zeta and
 * wn. Tolerance 0.5 % on zeta and wn: the acceptance figure of hqkit issue 4 ("within 0.5 %").
 * The signal is x(t) = c0 + d t + D sin(w0 t + 0.4) + exp(-zeta wn t) sin(wd t) + noise, sampled
 * at 100 Hz, i.e. a free response starting from zero as after a doublet. Noise: Gaussian from
 * GSL's mt19937 with a fixed seed. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "check.h"
#include "hqkit/signal.h"

#define M_PI 3.14159265358979323846

#define NMAX 30001
#define TOL 0.005   /* issue 4 acceptance: 0.5 % */

static double T[NMAX], X[NMAX];

typedef struct {
  double noise;   /* standard deviation, fraction of the initial amplitude */
  double slope;   /* linear drift, amplitude units per second */
  double sdrift;  /* slow sinusoidal drift amplitude, period = pratio damped periods */
  double pratio;
} drift;

static size_t make_signal(double zeta, double wn, drift dr, gsl_rng *r) {
  double wd = wn * sqrt(1 - zeta * zeta), sg = zeta * wn;
  /* long enough for six periods and for the envelope to fall below 0.25 % */
  double dur = fmin(300, fmax(6 * 2 * M_PI / wd, 6 / fabs(sg)));
  size_t n = (size_t)(dur * 100) + 1;
  double w0 = dr.pratio > 0 ? wd / dr.pratio : 0;
  gsl_rng_set(r, 12345);
  for (size_t k = 0; k < n; k++) {
    T[k] = 0.01 * (double)k;
    X[k] = 0.3 + dr.slope * T[k] + dr.sdrift * sin(w0 * T[k] + 0.4) + exp(-sg * T[k]) * sin(wd * T[k]) +
           (dr.noise > 0 ? dr.noise * gsl_ran_gaussian(r, 1.0) : 0.0);
  }
  return n;
}

static const double ZETAS[] = {0.02, 0.05, 0.1, 0.2, 0.3, 0.4};
static const double WNS[] = {0.4, 1.0, 2.5, 5.0};

/* The peak result is checked for zeta <= zpk_all at every wn and for zeta <= zpk_low when
 * wn <= wn_low; the fit for zeta <= zfit. */
static void run_grid(hq_logdec_workspace *w, gsl_rng *r, drift dr, double zpk_all, double zpk_low,
                     double wn_low, double zfit) {
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 4; j++) {
      double z = ZETAS[i], wn = WNS[j];
      size_t n = make_signal(z, wn, dr, r);
      hq_logdec_result res;
      hq_diag d;
      CHECK(hq_logdec_run(w, T, X, n, NULL, &res, &d) == HQ_OK);
      CHECK(res.verdict == HQ_LOGDEC_OK);
      CHECK(!res.amplitude_dependent);   /* one damped mode, with noise and drift: never flagged */
      if (z <= zpk_all || (z <= zpk_low && wn <= wn_low)) {
        CHECK_REL(res.zeta, z, TOL, 0);
        CHECK_REL(res.wn, wn, TOL, 0);
      }
      if (z <= zfit) {
        CHECK(res.fit_ok);
        CHECK_REL(res.fit_zeta, z, TOL, 0);
        CHECK_REL(res.fit_wn, wn, TOL, 0);
      }
      if (dr.noise > 0 && dr.sdrift == 0) {
        /* where the fit's model is exact, its reported 1-sigma uncertainty covers the actual
         * error (4 sigma; with a sinusoidal drift the error is systematic, not noise) */
        CHECK(fabs(res.fit_zeta - z) < 4 * res.fit_zeta_sd);
        CHECK(fabs(res.fit_wn - wn) < 4 * res.fit_wn_sd);
      }
    }
}

static void test_clean(hq_logdec_workspace *w, gsl_rng *r) {
  /* no noise, constant mean: every case, both methods; also the relations of
   * hq-criteria.md section 10 between the reported quantities */
  run_grid(w, r, (drift){0, 0, 0, 0}, 1, 1, 10, 1);
  size_t n = make_signal(0.1, 2.5, (drift){0, 0, 0, 0}, r);
  hq_logdec_result res;
  CHECK(hq_logdec_run(w, T, X, n, NULL, &res, NULL) == HQ_OK);
  CHECK_REL(res.zeta, res.delta / sqrt(4 * M_PI * M_PI + res.delta * res.delta), 1e-12, 0);
  CHECK_REL(res.wn, res.wd / sqrt(1 - res.zeta * res.zeta), 1e-12, 0);
  CHECK_REL(res.zeta_tpr, 0.1, TOL, 0);
  CHECK_REL(res.t_half, log(2.0) / (0.1 * 2.5), TOL, 0);
  CHECK(isnan(res.t_double));
  /* peaks alternate in sign, are located between samples and lie on the curve: extrema of
   * exp(-sg t) sin(wd t) at t_k = (atan2(wd, sg) + k pi) / wd. The quartic over +-T/4 that
   * averages the noise is biased by the damping's asymmetry: 1.7 ms late (1/6 of the 10 ms
   * step) and 0.04 % low at zeta 0.1, the same for every peak, so it cancels in periods and
   * ratios; checked to 2 ms and 0.1 %. */
  CHECK(res.npeaks >= 10);
  for (int k = 0; k + 1 < res.npeaks; k++) CHECK(res.peaks[k].amp * res.peaks[k + 1].amp < 0);
  double wd = 2.5 * sqrt(1 - 0.01), sg = 0.25;
  for (int k = 1; k <= 4; k++) {
    double tk = (atan2(wd, sg) + k * M_PI) / wd;
    CHECK_ABS(res.peaks[k].t, tk, 2e-3);
    CHECK_REL(res.peaks[k].amp, exp(-sg * tk) * sin(wd * tk), 1e-3, 0);
    CHECK_ABS(res.peaks[k].mean, 0.3, 1e-4);
  }
}

static void test_noise_linear_drift(hq_logdec_workspace *w, gsl_rng *r) {
  /* noise 0.5 % of the initial amplitude, drift 0.002/s. Peaks within 0.5 % up to zeta 0.2
   * (above, only 3-4 extrema stand out of the noise); fit within 0.5 % up to zeta 0.3 and
   * within 4 of its reported standard deviations everywhere. */
  run_grid(w, r, (drift){0.005, 0.002, 0, 0}, 0.2, 0.2, 10, 0.3);
}

static void test_linear_drift(hq_logdec_workspace *w, gsl_rng *r) {
  /* strong linear drift, no noise: the local mean cancels a linear drift exactly once there are
   * four extrema or more (zeta <= 0.3 here) */
  run_grid(w, r, (drift){0, 0.005, 0, 0}, 0.3, 0.3, 10, 1);
}

static void test_sine_drift(hq_logdec_workspace *w, gsl_rng *r) {
  /* slow sinusoidal drift of 0.2 x the amplitude, period 30 damped periods, plus linear drift and
   * noise: peaks within 0.5 % up to zeta 0.1, fit up to zeta 0.2 */
  run_grid(w, r, (drift){0.005, 0.002, 0.2, 30}, 0.1, 0.1, 10, 0.2);
}

static void test_from(hq_logdec_workspace *w) {
  /* a forced part (a large pulse) before t = 10 s is ignored with t_from = 10 s */
  double z = 0.05, wn = 1.5, wd = wn * sqrt(1 - z * z);
  size_t n = 8001;
  for (size_t k = 0; k < n; k++) {
    T[k] = 0.01 * (double)k;
    double u = T[k] - 10;
    X[k] = u < 0 ? (T[k] > 5 && T[k] < 7 ? 4.0 : 0.0) : exp(-z * wn * u) * sin(wd * u);
  }
  hq_logdec_options o;
  hq_logdec_options_default(&o);
  o.t_from = 10;
  hq_logdec_result res;
  CHECK(hq_logdec_run(w, T, X, n, &o, &res, NULL) == HQ_OK);
  CHECK(res.verdict == HQ_LOGDEC_OK);
  CHECK_REL(res.zeta, z, TOL, 0);
  CHECK_REL(res.wn, wn, TOL, 0);
  CHECK(res.peaks[0].t > 10);
  /* the window end: only up to 40 s */
  o.t_to = 40;
  CHECK(hq_logdec_run(w, T, X, n, &o, &res, NULL) == HQ_OK);
  CHECK(res.peaks[res.npeaks - 1].t <= 40);
  CHECK_REL(res.zeta, z, TOL, 0);
  CHECK(res.n_used == 3001);
}

static void test_divergent(hq_logdec_workspace *w, gsl_rng *r) {
  /* zeta = -0.03, wn = 1.2: growing; time to double = ln 2 / (-zeta wn) (8785C 6.2.1 via
   * hq-criteria.md section 10) = 19.25 s */
  double z = -0.03, wn = 1.2;
  size_t n = make_signal(z, wn, (drift){0.002, 0.001, 0, 0}, r);
  n = 6001;   /* 60 s: the amplitude grows by exp(2.16) */
  hq_logdec_result res;
  CHECK(hq_logdec_run(w, T, X, n, NULL, &res, NULL) == HQ_OK);
  CHECK(res.verdict == HQ_LOGDEC_DIVERGENT);
  CHECK_STR(hq_logdec_verdict_name(res.verdict), "divergent");
  CHECK(res.zeta < 0);
  CHECK_REL(res.zeta, z, TOL, 0);
  CHECK_REL(res.wn, wn, TOL, 0);
  CHECK_REL(res.t_double, log(2.0) / (-z * wn), TOL, 0);
  CHECK(isnan(res.t_half));
  CHECK(res.fit_ok);
  CHECK_REL(res.fit_zeta, z, TOL, 0);
}

static void test_not_oscillating(hq_logdec_workspace *w, gsl_rng *r) {
  /* first-order decay with noise: no turning points */
  gsl_rng_set(r, 7);
  size_t n = 3001;
  for (size_t k = 0; k < n; k++) {
    T[k] = 0.01 * (double)k;
    X[k] = 2.0 * exp(-T[k] / 3.0) + 0.005 * gsl_ran_gaussian(r, 1.0);
  }
  hq_logdec_result res;
  CHECK(hq_logdec_run(w, T, X, n, NULL, &res, NULL) == HQ_OK);
  CHECK(res.verdict == HQ_LOGDEC_NOT_OSCILLATING);
  CHECK_STR(hq_logdec_verdict_name(res.verdict), "not oscillating");
  CHECK(res.npeaks == 0);
  CHECK(isnan(res.zeta));
  CHECK(!res.fit_ok);
  /* heavily damped (zeta 0.8): one overshoot only */
  double z = 0.8, wn = 2, wd = wn * sqrt(1 - z * z);
  for (size_t k = 0; k < n; k++) X[k] = exp(-z * wn * T[k]) * sin(wd * T[k]);
  CHECK(hq_logdec_run(w, T, X, n, NULL, &res, NULL) == HQ_OK);
  CHECK(res.verdict == HQ_LOGDEC_NOT_OSCILLATING);
  /* a constant */
  for (size_t k = 0; k < n; k++) X[k] = 1.5;
  CHECK(hq_logdec_run(w, T, X, n, NULL, &res, NULL) == HQ_OK);
  CHECK(res.verdict == HQ_LOGDEC_NOT_OSCILLATING);
}

static void test_too_short(hq_logdec_workspace *w) {
  /* one and a quarter cycles of a lightly damped oscillation: the record ends while oscillating */
  double z = 0.05, wn = 1, wd = wn * sqrt(1 - z * z);
  size_t n = (size_t)(1.25 * 2 * M_PI / wd * 100);
  for (size_t k = 0; k < n; k++) {
    T[k] = 0.01 * (double)k;
    X[k] = exp(-z * wn * T[k]) * sin(wd * T[k]);
  }
  hq_logdec_result res;
  CHECK(hq_logdec_run(w, T, X, n, NULL, &res, NULL) == HQ_OK);
  CHECK(res.verdict == HQ_LOGDEC_TOO_SHORT);
  CHECK_STR(hq_logdec_verdict_name(res.verdict), "too short");
  /* fewer than 16 samples */
  CHECK(hq_logdec_run(w, T, X, 10, NULL, &res, NULL) == HQ_OK);
  CHECK(res.verdict == HQ_LOGDEC_TOO_SHORT);
}

static void test_bad_input(hq_logdec_workspace *w) {
  hq_logdec_result res;
  hq_diag d;
  size_t n = 100;
  for (size_t k = 0; k < n; k++) {
    T[k] = 0.1 * (double)k;
    X[k] = sin(T[k]);
  }
  CHECK(hq_logdec_run(w, T, X, NMAX + 1, NULL, &res, &d) == HQ_EINPUT);
  T[50] = T[49];
  CHECK(hq_logdec_run(w, T, X, n, NULL, &res, &d) == HQ_EINPUT);
  CHECK(strstr(d.message, "strictly increasing") != NULL);
  T[50] = 5.0;
  X[20] = NAN;
  CHECK(hq_logdec_run(w, T, X, n, NULL, &res, &d) == HQ_EINPUT);
  CHECK(strstr(d.message, "not finite") != NULL);
  X[20] = sin(T[20]);
  hq_logdec_options o;
  hq_logdec_options_default(&o);
  o.t_from = 5;
  o.t_to = 4;
  CHECK(hq_logdec_run(w, T, X, n, &o, &res, &d) == HQ_EINPUT);
  o.t_from = 100;
  o.t_to = 200;
  CHECK(hq_logdec_run(w, T, X, n, &o, &res, &d) == HQ_EINPUT);
  CHECK(strstr(d.message, "no samples") != NULL);
  hq_logdec_options_default(&o);
  o.min_amp_ratio = 1.5;
  CHECK(hq_logdec_run(w, T, X, n, &o, &res, &d) == HQ_EINPUT);
  CHECK(hq_logdec_alloc(3) == NULL);
}

/* A damping that changes with amplitude: an envelope that decays at zeta 0.1 for 20 s and then
 * grows at zeta -0.03 (wn 1 rad/s), as a nonlinear response that is damped at large amplitude and
 * divergent at small: flagged, the first cycle's zeta near +0.1 and the last's near -0.03 (from
 * peak-to-peak values, so the mean's model, which this signal breaks, does not enter); with 1 %
 * noise too. */
static void test_amplitude_dependent(hq_logdec_workspace *w, gsl_rng *r) {
  const double wn = 1.0, z1 = 0.1, z2 = -0.03, tc = 20.0;
  for (int noisy = 0; noisy < 2; noisy++) {
    size_t n = 12001;
    gsl_rng_set(r, 777);
    for (size_t k = 0; k < n; k++) {
      double t = 0.01 * (double)k, env = t < tc ? exp(-z1 * wn * t) : exp(-z1 * wn * tc - z2 * wn * (t - tc));
      T[k] = t;
      X[k] = env * sin(wn * sqrt(1 - z1 * z1) * t) + (noisy ? 0.01 * gsl_ran_gaussian(r, 1.0) : 0.0);
    }
    hq_logdec_result res;
    CHECK(hq_logdec_run(w, T, X, n, NULL, &res, NULL) == HQ_OK);
    CHECK(res.amplitude_dependent);
    CHECK(fabs(res.zeta_first - z1) < 0.01);
    CHECK(fabs(res.zeta_last - z2) < 0.01);
  }
  /* a near-neutral one, +0.003 then -0.003: below zeta 0.005, not flagged (a damping that small
   * is neutral for grading) */
  {
    size_t n2 = 20001;
    for (size_t k = 0; k < n2; k++) {
      double t = 0.01 * (double)k, env = t < 100 ? exp(-0.003 * t) : exp(-0.3 + 0.003 * (t - 100));
      T[k] = t;
      X[k] = env * sin(t);
    }
    hq_logdec_result rn;
    CHECK(hq_logdec_run(w, T, X, n2, NULL, &rn, NULL) == HQ_OK);
    CHECK(rn.zeta_first > 0 && rn.zeta_last < 0 && !rn.amplitude_dependent);
  }
  /* a clean damped sinusoid: first and last cycle equal the mean */
  size_t n = make_signal(0.1, 1.0, (drift){0, 0, 0, 0}, r);
  hq_logdec_result res;
  CHECK(hq_logdec_run(w, T, X, n, NULL, &res, NULL) == HQ_OK);
  CHECK(!res.amplitude_dependent);
  CHECK_REL(res.zeta_first, res.zeta, 0.005, 0);
  CHECK_REL(res.zeta_last, res.zeta, 0.005, 0);
}

int main(void) {
  hq_logdec_workspace *w = hq_logdec_alloc(NMAX);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  CHECK(w != NULL);
  test_clean(w, r);
  test_noise_linear_drift(w, r);
  test_linear_drift(w, r);
  test_sine_drift(w, r);
  test_from(w);
  test_divergent(w, r);
  test_amplitude_dependent(w, r);
  test_not_oscillating(w, r);
  test_too_short(w);
  test_bad_input(w);
  gsl_rng_free(r);
  hq_logdec_free(w);
  CHECK_DONE();
}
