/* SPDX-License-Identifier: GPL-3.0-or-later */
/* hqkit logdec FILE.csv --signal NAME: logarithmic decrement, transient peak ratio and a
 * damped-sinusoid fit on one signal of a time history (spec/method.md section 7). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/cli.h"
#include "hqkit/core/json.h"
#include "hqkit/signal.h"

#include "commands.h"

static const char logdec_help[] =
  "usage: hqkit logdec FILE.csv --signal NAME [--from T] [--to T] [--json]\n"
  "\n"
  "Damping and frequency of a free oscillation in one column of a time history.\n"
  "FILE.csv: '#' comments, a header row, numeric rows; the first column is time; each header\n"
  "names its column with a unit: hqkit's 'time [s],beta [deg],...', other tools'\n"
  "'time_s,beta_deg' (suffixes _s _ms _deg _rad _deg_s _dps _rad_s _m _ft _mps _fps _kt ...),\n"
  "or a plain 't,beta' (time then taken as seconds, the signal as it is).\n"
  "\n"
  "Method: extrema found with hysteresis above the noise, located between samples by a local\n"
  "least-squares polynomial, measured from a local mean that follows a drifting trim; then\n"
  "  wd = 2 pi / mean period of the positive peaks\n"
  "  delta = mean ln(x_k / x_k+1) over successive positive peaks (troughs if fewer than two)\n"
  "  zeta = delta / sqrt(4 pi^2 + delta^2),  wn = wd / sqrt(1 - zeta^2)\n"
  "plus the half-cycle transient peak ratio (TPR) and a least-squares fit of\n"
  "x = c + d t + A exp(-sigma t) cos(wd t + phi) (GSL trust region) as cross-checks.\n"
  "\n"
  "Options:\n"
  "  --signal NAME   column to analyse, by name without unit (beta) or as written\n"
  "  --from T        start of the free response, with unit (10s); default: start of file\n"
  "  --to T          end of the analysis window (300s); default: end of file\n"
  "  --json          one JSON object instead of text (SI units: s, rad/s)\n"
  "  -h, --help      this text\n"
  "\n"
  "Verdicts: ok; not oscillating (fewer than 3 usable peaks); divergent (growing amplitude:\n"
  "negative zeta and the time to double are reported); too short (too few samples, or the\n"
  "record ends while still oscillating).\n"
  "\n"
  "Exit codes: 0 verdict ok; 1 usage error; 2 bad file (message file:line:column);\n"
  "3 verdict not ok (not oscillating, divergent, too short); 4 file cannot be read.\n"
  "\n"
  "Example: hqkit logdec run.csv --signal beta --from 10s --to 300s\n";

static const char CMD[] = "logdec";

/* Value of option argv[*i] given as "--opt V" or "--opt=V"; NULL if it is not opt. */
static const char *opt_value(int argc, char **argv, int *i, const char *opt, int *missing) {
  size_t n = strlen(opt);
  const char *a = argv[*i];
  if (strncmp(a, opt, n) != 0) return NULL;
  if (a[n] == '=') return a + n + 1;
  if (a[n] != '\0') return NULL;
  if (*i + 1 >= argc) {
    *missing = 1;
    return NULL;
  }
  return argv[++*i];
}

/* SI value back to the column's unit, for display. */
static double to_unit(const hq_timehist *h, int col, double si) {
  return (si - h->unit[col].offset) / h->unit[col].scale;
}

static void print_text(const char *path, const hq_timehist *h, int col, const hq_logdec_result *r,
                       double t0, double t1) {
  const char *u = h->units[col];
  printf("file %s, signal %s%s%s%s, window %.3f s to %.3f s (%zu samples)\n", path, h->names[col],
         *u ? " [" : "", u, *u ? "]" : "", t0, t1, r->n_used);
  printf("noise (std. dev.)       %.4g%s%s\n", to_unit(h, col, r->noise) - to_unit(h, col, 0), *u ? " " : "", u);
  if (r->npeaks > 0) {
    printf("peaks used (%d):\n", r->npeaks);
    printf("     k       t [s]       value   local mean    amplitude%s%s%s\n", *u ? "  [" : "", u, *u ? "]" : "");
    for (int k = 0; k < r->npeaks; k++) {
      const hq_logdec_peak *p = &r->peaks[k];
      double v = to_unit(h, col, p->x), m = to_unit(h, col, p->mean);
      printf("  %4d  %10.4f  %10.5g  %11.5g  %11.5g\n", k + 1, p->t, v, m, v - m);
    }
  }
  if (isfinite(r->zeta)) {
    printf("log decrement (%s peaks, %d ratios)\n", r->sign_used > 0 ? "positive" : "negative", r->nratios);
    printf("  damped frequency wd   %.5f rad/s (period %.4f s)\n", r->wd, r->period);
    printf("  decrement delta       %.5f\n", r->delta);
    printf("  damping ratio zeta    %.5f\n", r->zeta);
    printf("  undamped wn           %.5f rad/s\n", r->wn);
    printf("  zeta*wn               %.5f rad/s\n", r->zeta * r->wn);
    if (isfinite(r->t_half)) printf("  time to half          %.3f s\n", r->t_half);
    if (isfinite(r->t_double)) printf("  time to double        %.3f s\n", r->t_double);
    if (isfinite(r->zeta_first))
      printf("  first / last cycle    zeta %.5f / %.5f%s\n", r->zeta_first, r->zeta_last,
             r->amplitude_dependent ? "  (opposite signs: the damping changes with amplitude; zeta above is the mean)" : "");
  }
  if (isfinite(r->zeta_tpr)) printf("transient peak ratio    TPR %.5f, zeta %.5f\n", r->tpr, r->zeta_tpr);
  if (r->fit_ok) {
    printf("damped-sinusoid fit (%.3f s to %.3f s, %d iterations, rms residual %.4g%s%s)\n", r->fit_t0, r->fit_t1,
           r->fit_iter, to_unit(h, col, r->fit_rms) - to_unit(h, col, 0), *u ? " " : "", u);
    printf("  zeta                  %.5f +- %.5f\n", r->fit_zeta, r->fit_zeta_sd);
    printf("  wn                    %.5f +- %.5f rad/s\n", r->fit_wn, r->fit_wn_sd);
    if (isfinite(r->zeta)) {
      printf("  fit - peaks: zeta %+.5f (%+.2f %%), wn %+.5f rad/s (%+.2f %%)\n", r->fit_zeta - r->zeta,
             100 * (r->fit_zeta - r->zeta) / fabs(r->zeta), r->fit_wn - r->wn, 100 * (r->fit_wn - r->wn) / r->wn);
    }
  } else if (r->npeaks >= 3) {
    printf("damped-sinusoid fit: did not converge\n");
  }
  printf("verdict: %s\n", hq_logdec_verdict_name(r->verdict));
}

static void json_num_or_null(hq_json *j, const char *key, double v) {
  hq_json_key(j, key);
  hq_json_number(j, v);   /* NaN becomes null */
}

static void print_json(const char *path, const hq_timehist *h, int col, const hq_logdec_result *r,
                       double t0, double t1) {
  hq_json j;
  hq_json_init(&j, stdout);
  hq_json_begin_object(&j);
  hq_json_key(&j, "file");
  hq_json_string(&j, path);
  hq_json_key(&j, "signal");
  hq_json_string(&j, h->names[col]);
  hq_json_key(&j, "unit");
  hq_json_string(&j, h->units[col]);
  json_num_or_null(&j, "from_s", t0);
  json_num_or_null(&j, "to_s", t1);
  hq_json_key(&j, "samples");
  hq_json_int(&j, (long)r->n_used);
  hq_json_key(&j, "verdict");
  hq_json_string(&j, hq_logdec_verdict_name(r->verdict));
  json_num_or_null(&j, "noise_si", r->noise);
  hq_json_key(&j, "peaks");
  hq_json_begin_array(&j);
  for (int k = 0; k < r->npeaks; k++) {
    hq_json_begin_object(&j);
    json_num_or_null(&j, "t_s", r->peaks[k].t);
    json_num_or_null(&j, "value_si", r->peaks[k].x);
    json_num_or_null(&j, "mean_si", r->peaks[k].mean);
    json_num_or_null(&j, "amplitude_si", r->peaks[k].amp);
    hq_json_end_object(&j);
  }
  hq_json_end_array(&j);
  hq_json_key(&j, "peak_sign");
  hq_json_int(&j, r->sign_used);
  json_num_or_null(&j, "period_s", r->period);
  json_num_or_null(&j, "wd_rad_s", r->wd);
  json_num_or_null(&j, "delta", r->delta);
  json_num_or_null(&j, "zeta", r->zeta);
  json_num_or_null(&j, "wn_rad_s", r->wn);
  json_num_or_null(&j, "t_half_s", r->t_half);
  json_num_or_null(&j, "t_double_s", r->t_double);
  json_num_or_null(&j, "tpr", r->tpr);
  json_num_or_null(&j, "zeta_tpr", r->zeta_tpr);
  json_num_or_null(&j, "zeta_first_cycle", r->zeta_first);
  json_num_or_null(&j, "zeta_last_cycle", r->zeta_last);
  hq_json_key(&j, "amplitude_dependent");
  hq_json_bool(&j, r->amplitude_dependent);
  hq_json_key(&j, "fit");
  if (r->fit_ok) {
    hq_json_begin_object(&j);
    json_num_or_null(&j, "zeta", r->fit_zeta);
    json_num_or_null(&j, "zeta_sd", r->fit_zeta_sd);
    json_num_or_null(&j, "wn_rad_s", r->fit_wn);
    json_num_or_null(&j, "wn_sd_rad_s", r->fit_wn_sd);
    json_num_or_null(&j, "wd_rad_s", r->fit_wd);
    json_num_or_null(&j, "sigma_1_s", r->fit_sigma);
    json_num_or_null(&j, "rms_si", r->fit_rms);
    json_num_or_null(&j, "t0_s", r->fit_t0);
    json_num_or_null(&j, "t1_s", r->fit_t1);
    hq_json_key(&j, "iterations");
    hq_json_int(&j, r->fit_iter);
    json_num_or_null(&j, "zeta_minus_peaks", r->fit_zeta - r->zeta);
    json_num_or_null(&j, "wn_minus_peaks_rad_s", r->fit_wn - r->wn);
    hq_json_end_object(&j);
  } else {
    hq_json_null(&j);
  }
  hq_json_end_object(&j);
  hq_json_finish(&j);
}

int hq_cmd_logdec(int argc, char **argv) {
  const char *path = NULL, *signal = NULL;
  int json = 0;
  hq_logdec_options opt;
  hq_logdec_options_default(&opt);
  for (int i = 1; i < argc; i++) {
    const char *v;
    int missing = 0;
    if (hq_cli_is_help(argv[i])) {
      fputs(logdec_help, stdout);
      return 0;
    } else if (!strcmp(argv[i], "--json")) {
      json = 1;
    } else if ((v = opt_value(argc, argv, &i, "--signal", &missing)) != NULL) {
      signal = v;
    } else if ((v = opt_value(argc, argv, &i, "--from", &missing)) != NULL) {
      if (hq_cli_quantity(CMD, "--from", v, HQ_DIM_TIME, &opt.t_from)) return HQ_EUSAGE;
    } else if ((v = opt_value(argc, argv, &i, "--to", &missing)) != NULL) {
      if (hq_cli_quantity(CMD, "--to", v, HQ_DIM_TIME, &opt.t_to)) return HQ_EUSAGE;
    } else if (missing) {
      return hq_cli_usage_error(CMD, "%s needs a value", argv[i]);
    } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
      return hq_cli_usage_error(CMD, "unknown option '%s'", argv[i]);
    } else if (!path) {
      path = argv[i];
    } else {
      return hq_cli_usage_error(CMD, "one file only ('%s' and '%s')", path, argv[i]);
    }
  }
  if (!path) return hq_cli_usage_error(CMD, "no time-history file given");
  if (!signal) return hq_cli_usage_error(CMD, "--signal NAME is required");
  if (!(opt.t_to > opt.t_from))
    return hq_cli_usage_error(CMD, "--to (%g s) must be after --from (%g s)", opt.t_to, opt.t_from);

  hq_diag d;
  hq_diag_clear(&d);
  hq_timehist *h = hq_timehist_read(path, &d);
  if (!h) return hq_cli_fail(&d);
  int col = hq_timehist_column(h, signal);
  if (col < 0 || col == 0) {
    fprintf(stderr, "hqkit: %s: %s '%s'; columns:", path, col == 0 ? "the time column is not a signal:" : "no column",
            signal);
    for (int k = 1; k < h->ncol; k++) fprintf(stderr, " %s", h->names[k]);
    fputc('\n', stderr);
    hq_timehist_free(h);
    return HQ_EUSAGE;
  }
  hq_logdec_workspace *w = hq_logdec_alloc(h->n < 8 ? 8 : h->n);
  if (!w) {
    hq_timehist_free(h);
    hq_diag_set(&d, HQ_ENOMEM, NULL, 0, 0, "out of memory");
    return hq_cli_fail(&d);
  }
  const double *t = hq_timehist_col(h, 0);
  hq_logdec_result r;
  hq_status st = hq_logdec_run(w, t, hq_timehist_col(h, col), h->n, &opt, &r, &d);
  int rc;
  if (st != HQ_OK) {
    if (!d.file[0]) snprintf(d.file, sizeof d.file, "%s", path);
    rc = hq_cli_fail(&d);
  } else {
    double t0 = h->n ? fmax(opt.t_from, t[0]) : NAN, t1 = h->n ? fmin(opt.t_to, t[h->n - 1]) : NAN;
    if (json) print_json(path, h, col, &r, t0, t1);
    else print_text(path, h, col, &r, t0, t1);
    rc = r.verdict == HQ_LOGDEC_OK ? 0 : HQ_ENUMERIC;
  }
  hq_logdec_free(w);
  hq_timehist_free(h);
  return rc;
}
