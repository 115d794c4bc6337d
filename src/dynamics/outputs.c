/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The one table of named derived outputs (beyond the states), read by linearization,
 * simulation histories and reports. */
#include <string.h>

#include "hqkit/dynamics.h"

static const struct {
  const char *name, *unit;
  int in_history;   /* a column of every simulation's time history */
} outputs[HQ_NOUTPUTS] = {
  [HQ_OUT_GAMMA] = {"gamma", "rad", 1},         [HQ_OUT_NZ] = {"nz", "g", 1},
  [HQ_OUT_NY] = {"ny", "g", 1},                 [HQ_OUT_NX] = {"nx", "g", 0},
  [HQ_OUT_MACH] = {"mach", "", 1},              [HQ_OUT_QBAR] = {"qbar", "Pa", 1},
  [HQ_OUT_CLIMB_RATE] = {"climb_rate", "m/s", 0}, [HQ_OUT_THRUST] = {"thrust", "N", 1},
  [HQ_OUT_TRACK] = {"track", "rad", 0},
};

const char *hq_output_name(hq_output k) { return (unsigned)k < HQ_NOUTPUTS ? outputs[k].name : "?"; }
const char *hq_output_unit(hq_output k) { return (unsigned)k < HQ_NOUTPUTS ? outputs[k].unit : ""; }
int hq_output_in_history(hq_output k) { return (unsigned)k < HQ_NOUTPUTS && outputs[k].in_history; }

int hq_output_find(const char *name)
{
  for (int k = 0; k < HQ_NOUTPUTS; k++)
    if (strcmp(outputs[k].name, name) == 0) return k;
  return -1;
}

void hq_output_list(char *buf, size_t n)
{
  size_t len = 0;
  if (n) buf[0] = 0;
  for (int k = 0; k < HQ_NOUTPUTS && len + 1 < n; k++) {
    size_t w = strlen(outputs[k].name) + (k ? 1 : 0);
    if (len + w >= n) break;
    if (k) buf[len++] = ' ';
    strcpy(buf + len, outputs[k].name);
    len += strlen(outputs[k].name);
  }
}

double hq_output_value(const hq_aircraft *ac, hq_output k, const hq_outputs *y)
{
  switch (k) {
  case HQ_OUT_GAMMA: return y->gamma;
  case HQ_OUT_NZ: return y->nz;
  case HQ_OUT_NY: return y->ny;
  case HQ_OUT_NX: return y->nx;
  case HQ_OUT_MACH: return y->air.mach;
  case HQ_OUT_QBAR: return y->air.qbar;
  case HQ_OUT_CLIMB_RATE: return y->climb_rate;
  case HQ_OUT_THRUST: {
    double T = 0;
    for (int e = 0; e < ac->model->nengines; e++) T += y->thrust[e];
    return T;
  }
  case HQ_OUT_TRACK: return y->track;
  default: return 0.0;
  }
}
