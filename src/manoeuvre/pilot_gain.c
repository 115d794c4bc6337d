/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A bank or sideslip loop's gain as text, in either of its two forms (hqkit/manoeuvre.h
 * hq_pilot_gain_parse): the method's input per error, or the acceleration per error that the
 * pilot turns into input by the input's effect. The unit tells them apart, so it is required. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "hqkit/core/units.h"
#include "hqkit/manoeuvre.h"

hq_status hq_pilot_gain_parse(const char *text, int rate, double *si, int *per_effect, char *err, size_t errlen)
{
  /* kp: angle per angle or 1/s^2; kd: angle per angular rate (s) or 1/s */
  const hq_dim input_form = rate ? HQ_DIM_TIME : HQ_DIM_NONE;
  const hq_dim effect_form = rate ? HQ_DIM_FREQUENCY : (hq_dim){0, 0, -2, 0, 0};
  int off = 0;
  char other[200];
  if (!text) {
    snprintf(err, errlen, "missing gain");
    return HQ_EINPUT;
  }
  if (hq_quantity_parse(text, input_form, 1, si, &off, err, errlen) == HQ_OK) {
    *per_effect = 0;
    if (!rate) { /* a ratio of angles: the parser takes a bare number, which would be rad per rad */
      char *end;
      (void)strtod(text, &end);
      while (*end == ' ' || *end == '\t') end++;
      if (!*end) {
        snprintf(err, errlen, "missing unit");
        return HQ_EINPUT;
      }
    }
  } else if (hq_quantity_parse(text, effect_form, 1, si, &off, other, sizeof other) == HQ_OK) {
    *per_effect = 1;
  } else {
    return HQ_EINPUT; /* the method's form's complaint */
  }
  if (!(*si >= 0)) {
    snprintf(err, errlen, "a gain must not be negative");
    return HQ_EINPUT;
  }
  return HQ_OK;
}
