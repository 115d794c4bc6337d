/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Logarithmic decrement on the extrema of a sampled free oscillation.
 *
 * Method (spec/hq-criteria.md section 10, spec/method.md section 7):
 * 1. noise: sigma = 1.4826 * median|second difference| / sqrt(6) (robust to a smooth signal);
 * 2. extrema: a hysteresis detector (a peak counts once the signal has fallen by h below it),
 *    which alternates peaks and troughs and ignores noise wiggles smaller than h;
 * 3. sub-sample location: least-squares quartic through the samples within +-T/4 of each
 *    extremum (a parabola when fewer than 9 samples), its turning point by Newton steps;
 * 4. local mean: the spacing-weighted second difference of successive extrema values cancels
 *    a linear mean and gives the half-cycle ratio r; then at each extremum a least-squares fit
 *    over the 7 extrema around it of e_j = mean polynomial (quadratic) + a (-r)^(j-k) gives the
 *    local mean, its slope and the amplitude a_k; each extremum is then located again on x minus
 *    that slope (the turning point of the oscillation itself) and the fit repeated;
 * 5. delta = mean ln(a_k / a_k+2) over same-sign extrema (positive peaks when there are two),
 *    wd = 2 pi / mean full period, zeta = delta / sqrt(4 pi^2 + delta^2), wn = wd/sqrt(1-zeta^2);
 * 6. cross-check: transient peak ratio of successive peak-to-peak values;
 * 7. least-squares damped sinusoid (dsfit.c) on the part where the oscillation stands out. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hqkit/core/util.h"
#include "signal/logdec_ws.h"

/* Constants of the method (not from a standard: choices explained where used). */
static const double HYST_NOISE = 8.0;      /* hysteresis in noise sigmas (noise p-p is ~8 sigma) */
static const double HYST_RANGE = 1e-3;     /* ... and at least this fraction of the signal range */
static const double SPACING_TOL = 0.3;     /* half periods beyond +-30 % of the first ones end the run */
static const size_t MIN_SAMPLES = 16;
/* half-width of the local polynomial around a turning point, in half periods (T/4: a quartic
 * follows the damped cosine there to 1e-3 and averages the noise of half the samples) */
static const double PEAK_HW = 0.5;
static const double LN2 = 0.69314718055994530942;
#define HQ_PI 3.14159265358979323846

const char *hq_logdec_verdict_name(hq_logdec_verdict v) {
  switch (v) {
  case HQ_LOGDEC_OK: return "ok";
  case HQ_LOGDEC_NOT_OSCILLATING: return "not oscillating";
  case HQ_LOGDEC_DIVERGENT: return "divergent";
  case HQ_LOGDEC_TOO_SHORT: return "too short";
  }
  return "unknown";
}

void hq_logdec_options_default(hq_logdec_options *o) {
  o->t_from = -INFINITY;
  o->t_to = INFINITY;
  o->min_amp_ratio = 0.01;
  o->noise_factor = 5.0;
  o->fit = 1;
  o->fit_maxiter = 200;
}

hq_logdec_workspace *hq_logdec_alloc(size_t nmax) {
  if (nmax < 8) return NULL;
  hq_logdec_workspace *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  w->nmax = nmax;
  w->ecap = nmax / 2 + 4;
  w->buf = malloc(nmax * sizeof *w->buf);
  w->ext = malloc(w->ecap * sizeof *w->ext);
  w->peaks = malloc(w->ecap * sizeof *w->peaks);
  w->dd = malloc(w->ecap * sizeof *w->dd);
  w->tk = malloc(w->ecap * sizeof *w->tk);
  w->ek = malloc(w->ecap * sizeof *w->ek);
  gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
  w->fit = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, nmax, HQ_DSFIT_NPAR);
  w->p0 = gsl_vector_alloc(HQ_DSFIT_NPAR);
  w->covar = gsl_matrix_alloc(HQ_DSFIT_NPAR, HQ_DSFIT_NPAR);
  if (!w->buf || !w->ext || !w->peaks || !w->dd || !w->tk || !w->ek || !w->fit || !w->p0 || !w->covar) {
    hq_logdec_free(w);
    return NULL;
  }
  return w;
}

void hq_logdec_free(hq_logdec_workspace *w) {
  if (!w) return;
  free(w->buf);
  free(w->ext);
  free(w->peaks);
  free(w->dd);
  free(w->tk);
  free(w->ek);
  if (w->fit) gsl_multifit_nlinear_free(w->fit);
  if (w->p0) gsl_vector_free(w->p0);
  if (w->covar) gsl_matrix_free(w->covar);
  free(w);
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median_inplace(double *v, size_t n) {
  qsort(v, n, sizeof *v, cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Least-squares polynomial of degree deg (2 or 4) through x - slope (t - tc) on samples [lo, hi],
 * in u = t - tc: c[0] + c[1] u + ... ; 0 if singular. A quartic follows the damped cosine
 * around a turning point closely (a parabola over +-T/8 is biased in time and height). */
static int fit_poly(const double *t, const double *x, size_t lo, size_t hi, double tc, double slope,
                    int deg, double *c) {
  double s = 0.5 * (t[hi] - t[lo]);
  if (!(s > 0)) return 0;
  int np = deg + 1;
  size_t im = (lo + hi) / 2;
  double xr = x[im] - slope * (t[im] - tc);
  double S[9] = {0}, R[5] = {0}, A[25];
  for (size_t i = lo; i <= hi; i++) {
    double u = (t[i] - tc) / s, y = x[i] - slope * (t[i] - tc) - xr, up = 1;
    for (int k = 0; k <= 2 * deg; k++) {
      S[k] += up;
      if (k < np) R[k] += up * y;
      up *= u;
    }
  }
  for (int r = 0; r < np; r++)
    for (int q = 0; q < np; q++) A[r * np + q] = S[r + q];
  if (hq_dense_lu_solve(A, np, R)) return 0;
  double sc = 1;
  for (int k = 0; k < 5; k++) {
    c[k] = k < np ? R[k] / sc : 0;
    sc *= s;
  }
  c[0] += xr;
  return 1;
}

/* Index range of samples within +-hw of tc inside [i0, i1], at least one either side. */
static void local_range(const double *t, size_t i0, size_t i1, size_t ic, double hw,
                        size_t *lo, size_t *hi) {
  size_t a = ic, b = ic;
  while (a > i0 && t[ic] - t[a - 1] <= hw) a--;
  while (b < i1 && t[b + 1] - t[ic] <= hw) b++;
  if (a == ic && a > i0) a--;
  if (b == ic && b < i1) b++;
  *lo = a;
  *hi = b;
}

/* Nearest sample index to time tv within [i0, i1] (t increasing). */
static size_t nearest(const double *t, size_t i0, size_t i1, size_t guess, double tv) {
  size_t i = guess;
  while (i < i1 && t[i + 1] <= tv) i++;
  while (i > i0 && t[i] > tv) i--;
  if (i < i1 && fabs(t[i + 1] - tv) < fabs(t[i] - tv)) i++;
  return i;
}

/* Refine extremum e: parabola around the sample, then again around the vertex. Returns 0
 * when the turning point is not inside the window by hw (an edge is not an extremum). */
static int refine(const double *t, const double *x, size_t i0, size_t i1, double hw,
                  double slope, hq_logdec_ext_ *e) {
  size_t ic = (size_t)e->idx;
  e->tc = t[ic];
  memset(e->c, 0, sizeof e->c);
  e->c[0] = x[ic];
  e->slope = slope;
  e->tx = t[ic];
  for (int pass = 0; pass < 2; pass++) {
    size_t lo, hi;
    local_range(t, i0, i1, ic, hw, &lo, &hi);
    double c[5];
    int deg = hi - lo >= 8 ? 4 : 2;
    if (hi - lo < 2 || !fit_poly(t, x, lo, hi, t[ic], slope, deg, c)) return 0;
    if (!(c[2] * e->sign < 0)) return 0;   /* curvature of the wrong sign: not a turning point */
    double u = -c[1] / (2 * c[2]);
    for (int it = 0; it < 8 && deg == 4; it++) {   /* Newton on p'(u) = 0 from the parabola's vertex */
      double d1 = c[1] + u * (2 * c[2] + u * (3 * c[3] + u * 4 * c[4]));
      double d2 = 2 * c[2] + u * (6 * c[3] + u * 12 * c[4]);
      if (!(d2 * e->sign < 0)) return 0;
      u -= d1 / d2;
    }
    if (fabs(u) > fmax(hw, t[hi] - t[lo])) return 0;
    e->tc = t[ic];
    memcpy(e->c, c, sizeof c);
    e->tx = t[ic] + u;
    if (e->tx - 0.5 * hw < t[i0] || e->tx + 0.5 * hw > t[i1]) return 0;
    ic = nearest(t, i0, i1, ic, e->tx);
    e->idx = (int)ic;
  }
  return 1;
}

static double parabola_at(const hq_logdec_ext_ *e, double tv) {
  double u = tv - e->tc;
  const double *c = e->c;
  return c[0] + u * (c[1] + e->slope + u * (c[2] + u * (c[3] + u * c[4])));
}

/* Hysteresis detector over [i0, i1]; returns the number of extrema stored in w->ext. */
static int detect(hq_logdec_workspace *w, const double *x, size_t i0, size_t i1, double h) {
  int n = 0, state = 0;
  size_t imax = i0, imin = i0;
  for (size_t i = i0; i <= i1; i++) {
    if (state >= 0 && x[i] > x[imax]) imax = i;
    if (state <= 0 && x[i] < x[imin]) imin = i;
    int found = 0, sign = 0;
    size_t at = 0;
    if (state >= 0 && x[i] < x[imax] - h) {
      found = 1; sign = 1; at = imax; state = -1; imin = i;
    } else if (state <= 0 && x[i] > x[imin] + h) {
      found = 1; sign = -1; at = imin; state = 1; imax = i;
    }
    /* an extremum on the first samples is the window edge, not a turning point */
    if (found && at > i0 + 1 && (size_t)n < w->ecap) {
      w->ext[n].idx = (int)at;
      w->ext[n].sign = sign;
      n++;
    }
  }
  return n;
}

/* Half-cycle ratio s = -r from the spacing-weighted second differences D_k, which vanish for a
 * linear mean and follow D_k+1 / D_k = s for a damped oscillation. 0 if not usable. */
static double ratio_from_dd(hq_logdec_workspace *w, int n, const double *tk, const double *ek) {
  for (int k = 1; k < n - 1; k++) {
    double hm = tk[k] - tk[k - 1], hp = tk[k + 1] - tk[k];
    w->dd[k] = ((ek[k + 1] - ek[k]) * hm - (ek[k] - ek[k - 1]) * hp) * 2.0 / (hm + hp);
  }
  double slog = 0;
  int cnt = 0;
  for (int k = 1; k < n - 2; k++) {
    double q = -w->dd[k + 1] / w->dd[k];
    if (q > 0 && isfinite(q)) {
      slog += log(q);
      cnt++;
    }
  }
  return cnt ? -exp(slog / cnt) : 0;
}

/* Local mean, its slope and the amplitude at each extremum k: a least-squares fit over the
 * (up to) 7 extrema around k of e_j = q0 + q1 u + q2 u^2 + a s^(j-k), u = (t_j - t_k)/h, with
 * the half-cycle ratio s fixed. The polynomial is quadratic for 5 or more extrema (a slowly
 * curving drift), linear for 4, constant for 3. */
static void regress_means(hq_logdec_workspace *w, int n, const double *tk, const double *ek,
                          double s, double *slope) {
  int deg = n >= 5 ? 2 : n == 4 ? 1 : 0, np = deg + 2, L = n < 7 ? n : 7;
  double h = (tk[n - 1] - tk[0]) / (n - 1);
  for (int k = 0; k < n; k++) {
    int lo = k - L / 2;
    if (lo < 0) lo = 0;
    if (lo + L > n) lo = n - L;
    double A[16] = {0}, bv[4] = {0};
    for (int j = lo; j < lo + L; j++) {
      double u = (tk[j] - tk[k]) / h, phi[4];
      int q = 0;
      phi[q++] = 1;
      if (deg >= 1) phi[q++] = u;
      if (deg >= 2) phi[q++] = u * u;
      phi[q++] = pow(s, j - k);
      for (int r = 0; r < np; r++) {
        bv[r] += phi[r] * ek[j];
        for (int c = 0; c < np; c++) A[r * np + c] += phi[r] * phi[c];
      }
    }
    hq_logdec_peak *pk = &w->peaks[k];
    if (hq_dense_lu_solve(A, np, bv)) {
      pk->mean = ek[k];
      pk->amp = 0;
      slope[k] = 0;
      continue;
    }
    pk->mean = bv[0];
    pk->amp = bv[np - 1];
    slope[k] = deg >= 1 ? bv[1] / h : 0;
  }
}

/* Least-squares slope of ln|a_k| against k: the mean half-cycle ln r. */
static double ratio_from_amps(const hq_logdec_peak *pk, int n) {
  double sk = 0, sy = 0, skk = 0, sky = 0;
  int m = 0;
  for (int k = 0; k < n; k++) {
    if (!(fabs(pk[k].amp) > 0)) continue;
    double y = log(fabs(pk[k].amp));
    sk += k;
    sy += y;
    skk += (double)k * k;
    sky += k * y;
    m++;
  }
  double den = m * skk - sk * sk;
  if (m < 2 || !(den > 0)) return 0;
  return -exp((m * sky - sk * sy) / den);
}

/* Means, amplitudes and drift-corrected times of extrema ext[0, n) (n >= 3). After a first
 * estimate of the local mean, each extremum is located again on x minus the local slope of
 * the mean, so that its parabola window is centred on the turning point of the oscillation
 * itself (same phase in every cycle: the fit's bias then cancels in the ratios). */
static void analyse_extrema(hq_logdec_workspace *w, int n, const double *t, const double *x,
                            size_t i0, size_t i1, double hw) {
  hq_logdec_ext_ *e = w->ext;
  double *tk = w->tk, *ek = w->ek, *slope = w->dd + 0;   /* slope[] reuses dd after each ratio */
  double s = -1;
  for (int k = 0; k < n; k++) {
    tk[k] = e[k].tx;
    ek[k] = parabola_at(&e[k], tk[k]);
  }
  for (int pass = 0; pass < 3; pass++) {
    if (n == 3) {
      /* constant mean m with e_k - m geometric: Aitken's formula gives m, hence s */
      double den = ek[0] + ek[2] - 2 * ek[1];
      double m = fabs(den) > 0 ? (ek[0] * ek[2] - ek[1] * ek[1]) / den : 0.5 * (ek[0] + ek[1]);
      s = (ek[0] - m) != 0 ? (ek[1] - m) / (ek[0] - m) : -1;
    } else {
      s = ratio_from_dd(w, n, tk, ek);   /* exact for a linear mean */
    }
    if (!(s < 0)) s = -1;
    for (int it = 0; n >= 5 && it < 3; it++) {
      /* a curving mean: refine s with the local quadratic means */
      regress_means(w, n, tk, ek, s, slope);
      double s2 = ratio_from_amps(w->peaks, n);
      if (s2 < 0) s = s2;
    }
    regress_means(w, n, tk, ek, s, slope);
    if (n < 4 || pass == 2) break;
    for (int k = 0; k < n; k++) {
      hq_logdec_ext_ keep = e[k];
      if (!refine(t, x, i0, i1, hw, slope[k], &e[k])) e[k] = keep;
      tk[k] = e[k].tx;
      ek[k] = parabola_at(&e[k], tk[k]);
    }
  }
  for (int k = 0; k < n; k++) {
    w->peaks[k].t = tk[k];
    w->peaks[k].x = ek[k];
  }
}

/* The local-mean curve through the extrema (cubic Hermite, Catmull-Rom tangents), held at its
 * end values outside them, minus its least-squares line: the part of the drift that a
 * straight line does not follow. */
static double mean_wiggle(const hq_logdec_peak *pk, int n, double lc, double ld, double tv) {
  double m;
  if (tv <= pk[0].t) {
    m = pk[0].mean - (lc + ld * pk[0].t) + (lc + ld * tv);
  } else if (tv >= pk[n - 1].t) {
    m = pk[n - 1].mean - (lc + ld * pk[n - 1].t) + (lc + ld * tv);
  } else {
    int k = 0;
    while (k < n - 2 && pk[k + 1].t < tv) k++;
    double h = pk[k + 1].t - pk[k].t, u = (tv - pk[k].t) / h;
    int a = k > 0 ? k - 1 : k, b = k + 2 < n ? k + 2 : k + 1;
    double d0 = (pk[k + 1].mean - pk[a].mean) / (pk[k + 1].t - pk[a].t) * h;
    double d1 = (pk[b].mean - pk[k].mean) / (pk[b].t - pk[k].t) * h;
    double u2 = u * u, u3 = u2 * u;
    m = (2 * u3 - 3 * u2 + 1) * pk[k].mean + (u3 - 2 * u2 + u) * d0 + (-2 * u3 + 3 * u2) * pk[k + 1].mean +
        (u3 - u2) * d1;
  }
  return m - (lc + ld * tv);
}

static void set_nan_result(hq_logdec_result *res) {
  memset(res, 0, sizeof *res);
  res->period = res->wd = res->delta = res->zeta = res->wn = NAN;
  res->t_double = res->t_half = res->tpr = res->zeta_tpr = res->zeta_first = res->zeta_last = NAN;
  res->fit_t0 = res->fit_t1 = res->fit_c = res->fit_d = res->fit_A = res->fit_phi = NAN;
  res->fit_sigma = res->fit_wd = res->fit_zeta = res->fit_wn = NAN;
  res->fit_zeta_sd = res->fit_wn_sd = res->fit_rms = NAN;
}

/* The arguments and samples are usable: finite, time strictly increasing, a window that ends
 * after it starts. */
static hq_status check_input(const hq_logdec_workspace *w, const double *t, const double *x, size_t n,
                             const hq_logdec_options *opt, hq_diag *d) {
  if (!w || !t || !x) return hq_diag_set(d, HQ_EINTERNAL, NULL, 0, 0, "logdec: NULL argument");
  if (n > w->nmax)
    return hq_diag_set(d, HQ_EINPUT, NULL, 0, 0, "logdec: %zu samples, workspace holds %zu", n, w->nmax);
  if (!(opt->min_amp_ratio >= 0 && opt->min_amp_ratio < 1) || !(opt->noise_factor >= 0) ||
      opt->fit_maxiter < 1 || isnan(opt->t_from) || isnan(opt->t_to))
    return hq_diag_set(d, HQ_EINPUT, NULL, 0, 0, "logdec: option out of range");
  if (!(opt->t_to > opt->t_from))
    return hq_diag_set(d, HQ_EINPUT, NULL, 0, 0, "logdec: window end %g s is not after its start %g s",
                       opt->t_to, opt->t_from);
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(t[i]) || !isfinite(x[i]))
      return hq_diag_set(d, HQ_EINPUT, NULL, 0, 0, "logdec: sample %zu is not finite", i + 1);
    if (i > 0 && !(t[i] > t[i - 1]))
      return hq_diag_set(d, HQ_EINPUT, NULL, 0, 0,
                         "logdec: time is not strictly increasing at sample %zu (%g s after %g s)",
                         i + 1, t[i], t[i - 1]);
  }
  return HQ_OK;
}

/* Step 1: the noise sigma of samples [i0, i1] (m of them) into res->noise, and the hysteresis
 * of the extrema detector; 0 when the signal is constant (nothing oscillates). */
static int noise_and_hysteresis(hq_logdec_workspace *w, const double *x, size_t i0, size_t i1, size_t m,
                                hq_logdec_result *res, double *h) {
  for (size_t i = i0 + 1; i < i1; i++) w->buf[i - i0 - 1] = fabs(x[i + 1] - 2 * x[i] + x[i - 1]);
  double sig = 1.4826 * median_inplace(w->buf, m - 2) / sqrt(6.0);
  res->noise = sig;
  double xmin = x[i0], xmax = x[i0];
  for (size_t i = i0; i <= i1; i++) {
    xmin = fmin(xmin, x[i]);
    xmax = fmax(xmax, x[i]);
  }
  if (!(xmax > xmin)) return 0;
  *h = fmax(HYST_NOISE * sig, HYST_RANGE * (xmax - xmin));
  return 1;
}

/* Steps 2-3: the extrema in w->ext, located between samples, alternating in sign; *half gets
 * the median half period of the detected ones (NaN when none). Returns their number. */
static int locate_extrema(hq_logdec_workspace *w, const double *t, const double *x, size_t i0, size_t i1,
                          double h, double *half) {
  int ne = detect(w, x, i0, i1, h);
  *half = NAN;
  if (ne >= 2) {
    int k = 0;
    for (int j = 0; j + 1 < ne; j++) w->buf[k++] = t[w->ext[j + 1].idx] - t[w->ext[j].idx];
    *half = median_inplace(w->buf, (size_t)k);
  } else if (ne == 1) {
    *half = t[w->ext[0].idx] - t[i0];
  }
  int k = 0;
  for (int j = 0; j < ne; j++)
    if (refine(t, x, i0, i1, PEAK_HW * *half, 0.0, &w->ext[j])) w->ext[k++] = w->ext[j];
  ne = k;
  /* a rejected edge extremum leaves two of a sign in a row: keep the alternating run */
  for (int j = 0; j + 1 < ne; j++)
    if (w->ext[j].sign == w->ext[j + 1].sign) {
      ne = j + 1;
      break;
    }
  return ne;
}

/* The run of extrema of regular spacing from the start (spacing within SPACING_TOL of the
 * median of the first ones). Returns its length. */
static int regular_run(hq_logdec_workspace *w, int ne) {
  if (ne < 3) return ne;
  int k = 0, nref = ne - 1 < 5 ? ne - 1 : 5;
  for (int j = 0; j < nref; j++) w->buf[k++] = w->ext[j + 1].tx - w->ext[j].tx;
  double sref = median_inplace(w->buf, (size_t)k);
  for (int j = 0; j + 1 < ne; j++) {
    double s = w->ext[j + 1].tx - w->ext[j].tx;
    if (fabs(s - sref) > SPACING_TOL * sref) return j + 1;
  }
  return ne;
}

/* Step 4: local means and amplitudes (w->peaks); keep the run of usable amplitudes (above
 * the option's fraction of the largest and the noise, of the expected sign) around the
 * largest, and analyse that run again. Returns its length. */
static int usable_amplitudes(hq_logdec_workspace *w, int ne, const double *t, const double *x, size_t i0,
                             size_t i1, double hw, const hq_logdec_options *opt, double sig) {
  for (int iter = 0; iter < 4 && ne >= 3; iter++) {
    analyse_extrema(w, ne, t, x, i0, i1, hw);
    double amax = 0;
    int kmax = 0;
    for (int k = 0; k < ne; k++)
      if (fabs(w->peaks[k].amp) > amax) {
        amax = fabs(w->peaks[k].amp);
        kmax = k;
      }
    double thr = fmax(opt->min_amp_ratio * amax, opt->noise_factor * sig);
    int a = kmax, b = kmax;
    while (a > 0 && fabs(w->peaks[a - 1].amp) >= thr && w->peaks[a - 1].amp * w->ext[a - 1].sign > 0) a--;
    while (b < ne - 1 && fabs(w->peaks[b + 1].amp) >= thr && w->peaks[b + 1].amp * w->ext[b + 1].sign > 0) b++;
    if (a == 0 && b == ne - 1) break;
    if (a > 0) memmove(w->ext, w->ext + a, (size_t)(b - a + 1) * sizeof *w->ext);
    ne = b - a + 1;
    if (ne >= 3 && iter == 3) analyse_extrema(w, ne, t, x, i0, i1, hw);
  }
  return ne;
}

/* Step 5: the decrement on same-sign extrema (positive peaks when there are two), the damped
 * period, zeta and wn. */
static void decrement(const hq_logdec_peak *pk, int ne, hq_logdec_result *res) {
  int npos = 0;
  for (int k = 0; k < ne; k++)
    if (pk[k].amp > 0) npos++;
  int sgn = npos >= 2 ? 1 : -1;
  double sl = 0, tfirst = NAN, tlast = NAN;
  int nr = 0, kprev = -1;
  for (int k = 0; k < ne; k++) {
    if (pk[k].amp * sgn <= 0) continue;
    if (kprev >= 0) {
      sl += log(pk[kprev].amp / pk[k].amp);
      nr++;
    } else {
      tfirst = pk[k].t;
    }
    tlast = pk[k].t;
    kprev = k;
  }
  res->sign_used = sgn;
  res->nratios = nr;
  res->period = (tlast - tfirst) / nr;
  res->wd = 2 * HQ_PI / res->period;
  res->delta = sl / nr;
  res->zeta = res->delta / sqrt(4 * HQ_PI * HQ_PI + res->delta * res->delta);
  res->wn = res->wd / sqrt(1 - res->zeta * res->zeta);
}

/* First and last full cycle on their own, from peak-to-peak values (no model of the mean,
 * which assumes one ratio throughout): d = ln(|x_k+1 - x_k| / |x_k+3 - x_k+2|); the noise can
 * make about sqrt(2) noise / |peak-to-peak| of each logarithm. Needs six extrema. */
static void first_and_last_cycle(const hq_logdec_peak *pk, int ne, hq_logdec_result *res) {
  if (ne < 6) return;
  double lr[2], u[2];
  for (int e = 0; e < 2; e++) {
    int k = e ? ne - 4 : 0;
    double p0 = fabs(pk[k + 1].x - pk[k].x), p2 = fabs(pk[k + 3].x - pk[k + 2].x);
    lr[e] = log(p0 / p2);
    u[e] = res->noise * 1.41421356237 * sqrt(1.0 / (p0 * p0) + 1.0 / (p2 * p2));
  }
  res->zeta_first = lr[0] / sqrt(4 * HQ_PI * HQ_PI + lr[0] * lr[0]);
  res->zeta_last = lr[1] / sqrt(4 * HQ_PI * HQ_PI + lr[1] * lr[1]);
  /* both beyond the noise and beyond zeta 0.005 (a damping that small is neutral for
   * handling-quality purposes: the Level boundaries are 0.02 and up) */
  const double floor_d = 2 * HQ_PI * 0.005;
  res->amplitude_dependent = lr[0] * lr[1] < 0 && fabs(lr[0]) > fmax(3 * u[0], floor_d) &&
                             fabs(lr[1]) > fmax(3 * u[1], floor_d);
}

/* The verdict from the sign of the decrement, with the time to double or to half. */
static void verdict_and_times(hq_logdec_result *res) {
  double szw = res->zeta * res->wn;
  if (res->delta < 0) {
    res->verdict = HQ_LOGDEC_DIVERGENT;
    res->t_double = LN2 / (-szw);
  } else {
    res->verdict = HQ_LOGDEC_OK;
    if (szw > 0) res->t_half = LN2 / szw;
  }
}

/* Step 6: transient peak ratio, from successive peak-to-peak values (the offset cancels). */
static void transient_peak_ratio(const hq_logdec_peak *pk, int ne, hq_logdec_result *res) {
  double tl = 0;
  int nt = 0;
  for (int k = 0; k + 2 < ne; k++) {
    double p1 = pk[k + 1].x - pk[k].x, p2 = pk[k + 2].x - pk[k + 1].x;
    double q = -p2 / p1;
    if (q > 0 && isfinite(q)) {
      tl += log(q);
      nt++;
    }
  }
  if (nt) {
    double lt = tl / nt;
    res->tpr = exp(lt);
    res->zeta_tpr = -lt / sqrt(HQ_PI * HQ_PI + lt * lt);
  }
}

/* Step 7: least-squares damped sinusoid from a quarter period before the first extremum to a
 * half period after the last (the part where the oscillation stands out of the noise). */
static void fit_sinusoid(hq_logdec_workspace *w, const double *t, const double *x, size_t i0, size_t i1, int ne,
                         const hq_logdec_options *opt, hq_logdec_result *res) {
  double ta = fmax(t[i0], w->peaks[0].t - 0.25 * res->period);
  double tb = fmin(t[i1], w->peaks[ne - 1].t + 0.5 * res->period);
  if (res->verdict == HQ_LOGDEC_DIVERGENT) tb = t[i1];
  size_t fa = i0, fb = i1;
  while (fa < i1 && t[fa] < ta) fa++;
  while (fb > fa && t[fb] > tb) fb--;
  size_t fm = fb - fa + 1;
  /* take out the curving part of the drift found by the peak analysis: the fit's own mean
   * is a straight line */
  double st = 0, sm = 0, stt = 0, stm = 0;
  for (int k = 0; k < ne; k++) {
    st += w->peaks[k].t;
    sm += w->peaks[k].mean;
    stt += w->peaks[k].t * w->peaks[k].t;
    stm += w->peaks[k].t * w->peaks[k].mean;
  }
  double den = ne * stt - st * st;
  double ld = ne >= 4 && den > 0 ? (ne * stm - st * sm) / den : 0, lc = (sm - ld * st) / ne;
  for (size_t i = 0; i < fm; i++)
    w->buf[i] = x[fa + i] - (ne >= 4 ? mean_wiggle(w->peaks, ne, lc, ld, t[fa + i]) : 0.0);
  if (fm > 3 * HQ_DSFIT_NPAR) hq_logdec_fit_(w, t + fa, w->buf, 0, fm, opt->fit_maxiter, res);
}

hq_status hq_logdec_run(hq_logdec_workspace *w, const double *t, const double *x, size_t n,
                        const hq_logdec_options *opt, hq_logdec_result *res, hq_diag *d) {
  hq_logdec_options defo;
  if (!opt) {
    hq_logdec_options_default(&defo);
    opt = &defo;
  }
  set_nan_result(res);
  hq_status st = check_input(w, t, x, n, opt, d);
  if (st) return st;
  size_t i0 = 0, i1;
  while (i0 < n && t[i0] < opt->t_from) i0++;
  i1 = i0;
  while (i1 < n && t[i1] <= opt->t_to) i1++;
  if (i1 == i0)
    return hq_diag_set(d, HQ_EINPUT, NULL, 0, 0, "logdec: no samples between %g s and %g s",
                       opt->t_from, opt->t_to);
  size_t m = i1 - i0;
  i1--;
  res->n_used = m;
  res->verdict = HQ_LOGDEC_TOO_SHORT;
  if (m < MIN_SAMPLES) return HQ_OK;

  double h;
  int oscillates = noise_and_hysteresis(w, x, i0, i1, m, res, &h);
  res->verdict = HQ_LOGDEC_NOT_OSCILLATING;
  if (!oscillates) return HQ_OK;
  double half;
  int ne = locate_extrema(w, t, x, i0, i1, h, &half);
  ne = regular_run(w, ne);
  ne = usable_amplitudes(w, ne, t, x, i0, i1, PEAK_HW * half, opt, res->noise);
  if (ne < 3) {
    /* the record ends within a half period of the last turning point: cut while oscillating */
    if (ne >= 1 && isfinite(half) && t[i1] - w->ext[ne - 1].tx < 1.5 * half)
      res->verdict = HQ_LOGDEC_TOO_SHORT;
    return HQ_OK;
  }
  res->peaks = w->peaks;
  res->npeaks = ne;

  decrement(w->peaks, ne, res);
  first_and_last_cycle(w->peaks, ne, res);
  verdict_and_times(res);
  transient_peak_ratio(w->peaks, ne, res);
  if (opt->fit) fit_sinusoid(w, t, x, i0, i1, ne, opt, res);
  return HQ_OK;
}
