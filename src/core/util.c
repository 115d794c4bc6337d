/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Small helpers of the core (hqkit/util.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hqkit/core/util.h"

void *hq_zalloc(size_t count, size_t size) { return calloc(count ? count : 1, size ? size : 1); }

const char *hq_path_base_name(const char *path)
{
  size_t n = strlen(path);
  while (n > 1 && path[n - 1] == '/') n--;
  const char *p = path + n;
  while (p > path && p[-1] != '/') p--;
  return p;
}

int hq_dense_lu_solve(double *A, int n, double *b)
{
  for (int c = 0; c < n; c++) {
    int piv = c;
    for (int r = c + 1; r < n; r++)
      if (fabs(A[r * n + c]) > fabs(A[piv * n + c])) piv = r;
    if (!(fabs(A[piv * n + c]) > 1e-300)) return -1;
    if (piv != c) {
      for (int j = 0; j < n; j++) {
        double t = A[c * n + j];
        A[c * n + j] = A[piv * n + j];
        A[piv * n + j] = t;
      }
      double t = b[c];
      b[c] = b[piv];
      b[piv] = t;
    }
    for (int r = c + 1; r < n; r++) {
      double f = A[r * n + c] / A[c * n + c];
      for (int j = c; j < n; j++) A[r * n + j] -= f * A[c * n + j];
      b[r] -= f * b[c];
    }
  }
  for (int c = n - 1; c >= 0; c--) {
    double s = b[c];
    for (int j = c + 1; j < n; j++) s -= A[c * n + j] * b[j];
    b[c] = s / A[c * n + c];
  }
  return 0;
}
