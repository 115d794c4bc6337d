/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Axis ticks at "nice" numbers: the step is 1, 2 or 5 times a power of ten, chosen as the
 * smallest of those not below (hi - lo) / target (P. Heckbert, "Nice numbers for graph
 * labels", Graphics Gems, 1990). */
#include <math.h>

#include "hqkit/plot.h"

int hq_plot_nice_ticks(double lo, double hi, int target, double *first, double *step) {
  if (!isfinite(lo) || !isfinite(hi) || lo > hi || target < 1) return 0;
  double span = hi - lo;
  if (span == 0) span = fabs(lo) > 0 ? fabs(lo) * 0.1 : 1.0;
  double raw = span / target, mag = pow(10, floor(log10(raw)));
  static const double NICE[] = {1, 2, 5, 10};
  double st = 10 * mag;
  for (int i = 0; i < 4; i++)
    if (NICE[i] * mag >= raw * (1 - 1e-9)) {
      st = NICE[i] * mag;
      break;
    }
  double f = ceil(lo / st - 1e-9) * st;
  int n = (int)floor((hi - f) / st + 1e-9) + 1;
  if (n < 1) n = 1;
  *first = f;
  *step = st;
  return n;
}
