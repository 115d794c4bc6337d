/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The apparent-mass entry names, in one place for the reader and the writer. */
#include "hqkit/core/apparent_mass_key.h"

#include <stddef.h>

static const struct { const char *key; int i, j; } keys[HQ_APPARENT_MASS_NKEYS] = {
  {"uu", 0, 0}, {"vv", 1, 1}, {"ww", 2, 2}, {"uv", 0, 1}, {"uw", 0, 2}, {"vw", 1, 2},
  {"up", 0, 3}, {"uq", 0, 4}, {"ur", 0, 5}, {"vp", 1, 3}, {"vq", 1, 4}, {"vr", 1, 5},
  {"wp", 2, 3}, {"wq", 2, 4}, {"wr", 2, 5},
  {"pp", 3, 3}, {"qq", 4, 4}, {"rr", 5, 5}, {"pq", 3, 4}, {"pr", 3, 5}, {"qr", 4, 5},
};

const char *hq_apparent_mass_key(int k, int *i, int *j, int *power)
{
  if (k < 0 || k >= HQ_APPARENT_MASS_NKEYS) return NULL;
  if (i) *i = keys[k].i;
  if (j) *j = keys[k].j;
  if (power) *power = 3 + (keys[k].i >= 3) + (keys[k].j >= 3);
  return keys[k].key;
}
