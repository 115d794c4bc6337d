/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Small helpers of the core that every module uses: clamping, zeroed allocation, the base
 * name of a path, and dense solves of small systems (on the caller's storage, no allocation). */
#ifndef HQKIT_UTIL_H
#define HQKIT_UTIL_H

#include <math.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* v limited to [lo, hi] (NaN stays NaN). */
static inline double hq_clamp(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }

/* calloc that returns a valid pointer for count 0 too (NULL only when memory is exhausted). */
void *hq_zalloc(size_t count, size_t size);

/* The last component of a path ("a/b/c.yaml" -> "c.yaml", "dir/" -> "dir/"), pointing into it. */
const char *hq_path_base_name(const char *path);

/* Solve A x = b for symmetric positive definite A (n x n, row-major with row stride lda) by
 * Cholesky in place: A's lower triangle receives L, b receives x. 0, or -1 when A is not
 * positive definite (A and b are then partly overwritten). */
static inline int hq_dense_cholesky_solve(double *A, int n, int lda, double *b)
{ /* inline: the trim's every iteration and the apparent-mass equations of motion solve with it */
  for (int j = 0; j < n; j++) {
    double s = A[j * lda + j];
    for (int k = 0; k < j; k++) s -= A[j * lda + k] * A[j * lda + k];
    if (!(s > 0)) return -1;
    A[j * lda + j] = sqrt(s);
    for (int i = j + 1; i < n; i++) {
      double t = A[i * lda + j];
      for (int k = 0; k < j; k++) t -= A[i * lda + k] * A[j * lda + k];
      A[i * lda + j] = t / A[j * lda + j];
    }
  }
  for (int i = 0; i < n; i++) { /* L z = b */
    double t = b[i];
    for (int k = 0; k < i; k++) t -= A[i * lda + k] * b[k];
    b[i] = t / A[i * lda + i];
  }
  for (int i = n - 1; i >= 0; i--) { /* L^T x = z */
    double t = b[i];
    for (int k = i + 1; k < n; k++) t -= A[k * lda + i] * b[k];
    b[i] = t / A[i * lda + i];
  }
  return 0;
}

/* Solve A x = b (n x n, row-major, stride n) by Gaussian elimination with partial pivoting, in
 * place (b receives x). 0, or -1 when a pivot is below 1e-300 in magnitude (singular). */
int hq_dense_lu_solve(double *A, int n, double *b);

#ifdef __cplusplus
}
#endif
#endif
