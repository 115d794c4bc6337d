/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Eigen-analysis: published F-16 and AVL eigenvalues, eigenvector residuals, deterministic
 * order and phase, workspace reuse, bad inputs. */
#include <complex.h>

#include "check.h"
#include "hqkit/linear/statespace.h"
#include "lin_data.h"

#define DATA "tests/linear/data/"

/* max_k ||A v_k - lambda_k v_k|| */
static double residual(size_t n, const double *A, const double *re, const double *im,
                       const double *vr, const double *vi) {
  double worst = 0.0;
  for (size_t k = 0; k < n; k++) {
    double complex lam = re[k] + I * im[k];
    double r2 = 0.0;
    for (size_t i = 0; i < n; i++) {
      double complex s = 0.0;
      for (size_t j = 0; j < n; j++) s += A[i * n + j] * (vr[k * n + j] + I * vi[k * n + j]);
      s -= lam * (vr[k * n + i] + I * vi[k * n + i]);
      r2 += creal(s * conj(s));
    }
    if (sqrt(r2) > worst) worst = sqrt(r2);
  }
  return worst;
}

/* unit norm; largest component real > 0; pairs adjacent, +imag first, exact conjugates */
static int normalised(size_t n, const double *re, const double *im, const double *vr,
                      const double *vi) {
  for (size_t k = 0; k < n; k++) {
    double nn = 0.0, big = 0.0;
    size_t kb = 0;
    for (size_t i = 0; i < n; i++) {
      double m = hypot(vr[k * n + i], vi[k * n + i]);
      nn += m * m;
      if (m > big * (1 + 1e-9)) { big = m; kb = i; }
    }
    if (fabs(sqrt(nn) - 1.0) > 1e-12) return 0;
    if (vi[k * n + kb] != 0.0 || vr[k * n + kb] <= 0.0) return 0;
    if (im[k] != 0.0) {
      if (im[k] < 0.0 || k + 1 >= n || re[k + 1] != re[k] || im[k + 1] != -im[k]) return 0;
      for (size_t i = 0; i < n; i++)
        if (vr[(k + 1) * n + i] != vr[k * n + i] || vi[(k + 1) * n + i] != -vi[k * n + i])
          return 0;
      k++;
    }
  }
  return 1;
}

static int ordered(size_t n, const double *re, const double *im) {
  for (size_t k = 1; k < n; k++)
    if (re[k] < re[k - 1] || (re[k] == re[k - 1] && im[k] != -im[k - 1] &&
                              fabs(im[k]) < fabs(im[k - 1])))
      return 0;
  return 1;
}

static void test_f16(void) {
  double A[16], B[4], re[4], im[4], vr[16], vi[16], wre[8], wim[8];
  hq_diag d;
  hq_eigen_workspace *w = hq_eigen_alloc(4);
  CHECK(w != NULL);
  /* longitudinal: eigenvalues.csv (numpy on the published matrix), 1e-4 relative */
  CHECK(lin_read_rows(DATA "f16_linear_longitudinal_nominal.csv", "A", 2, 4, A, 4) == 4);
  CHECK(lin_read_rows(DATA "f16_linear_longitudinal_nominal.csv", "B_elevator_deg", 2, 1, B, 4) == 4);
  CHECK_ABS(B[3], -1.7555e-01, 0.0); /* the reader sees the file as printed */
  CHECK(lin_read_f16_eigs(DATA "f16_eigenvalues.csv", "long_published", wre, wim, 8) == 3);
  CHECK(hq_eigen_solve(w, 4, A, re, im, vr, vi, &d) == HQ_OK);
  /* our order: -1.91177, -0.15070 +- 0.11533j, +0.09755 */
  CHECK_REL(re[0], wre[0], 1e-4, 0.0);
  CHECK_ABS(im[0], 0.0, 0.0);
  CHECK_REL(re[1], wre[2], 1e-4, 0.0);
  CHECK_REL(im[1], wim[2], 1e-4, 0.0);
  CHECK_REL(re[2], wre[2], 1e-4, 0.0);
  CHECK_REL(im[2], -wim[2], 1e-4, 0.0);
  CHECK_REL(re[3], wre[1], 1e-4, 0.0);
  CHECK(residual(4, A, re, im, vr, vi) < 1e-12 * 40.0);
  CHECK(normalised(4, re, im, vr, vi));
  CHECK(ordered(4, re, im));

  /* lateral, same workspace reused: -3.61521, -0.42264 +- 3.06337j, -0.01630 */
  CHECK(lin_read_rows(DATA "f16_linear_lateral_nominal.csv", "A", 2, 4, A, 4) == 4);
  CHECK(lin_read_f16_eigs(DATA "f16_eigenvalues.csv", "lat_published", wre, wim, 8) == 3);
  CHECK(hq_eigen_solve(w, 4, A, re, im, vr, vi, &d) == HQ_OK);
  CHECK_REL(re[0], wre[0], 1e-4, 0.0);
  CHECK_REL(re[1], wre[1], 1e-4, 0.0);
  CHECK_REL(im[1], wim[1], 1e-4, 0.0);
  CHECK_REL(im[2], -wim[1], 1e-4, 0.0);
  /* -0.01630 is printed with 5 decimals: half a unit of the last digit (5e-6) is the floor */
  CHECK_REL(re[3], wre[2], 1e-4, 5e-6);
  CHECK(residual(4, A, re, im, vr, vi) < 1e-12 * 40.0);
  CHECK(normalised(4, re, im, vr, vi));

  /* eigenvalues only */
  double re2[4], im2[4];
  CHECK(hq_eigen_solve(w, 4, A, re2, im2, NULL, NULL, &d) == HQ_OK);
  CHECK(memcmp(re, re2, sizeof re) == 0 && memcmp(im, im2, sizeof im) == 0);
  hq_eigen_free(w);
}

static void test_avl(void) {
  double M[12 * 15], A[144], re[12], im[12], vr[144], vi[144];
  hq_diag d;
  CHECK(lin_read_rows(DATA "avl_plane_system_matrix_shipped.csv", NULL, 1, 15, M, 12) == 12);
  for (int i = 0; i < 12; i++)
    for (int j = 0; j < 12; j++) A[i * 12 + j] = M[i * 15 + j];
  CHECK_ABS(A[9 * 12 + 11], 64.5394, 0.0); /* y row, psi column: V */
  hq_eigen_workspace *w = hq_eigen_alloc(12);
  CHECK(hq_eigen_solve(w, 12, A, re, im, vr, vi, &d) == HQ_OK);
  /* plane.eig (shipped with AVL). Tolerance: the matrix is printed with 4 decimals, so the
   * large roots agree to about 1e-4 relative (README of data/avl-cases) and the small spiral
   * and phugoid real parts to about 0.2 %; 5e-4 and 3e-3 relative are used. */
  CHECK_REL(re[0], -12.907391, 5e-4, 0.0);   /* roll */
  CHECK_REL(re[1], -7.0458219, 5e-4, 0.0);   /* short period */
  CHECK_REL(im[1], 6.6507334, 5e-4, 0.0);
  CHECK_REL(re[3], -0.24627495, 5e-4, 0.0);  /* Dutch roll */
  CHECK_REL(im[3], 2.0653901, 5e-4, 0.0);
  CHECK_REL(re[5], -0.40459605e-2, 3e-3, 0.0); /* phugoid */
  CHECK_REL(im[5], 0.56021121, 5e-4, 0.0);
  for (int k = 7; k < 11; k++) CHECK_ABS(hypot(re[k], im[k]), 0.0, 1e-9); /* x, y, z, psi */
  CHECK_REL(re[11], 0.92339096e-2, 3e-3, 0.0); /* spiral, unstable */
  CHECK(residual(12, A, re, im, vr, vi) < 1e-9);
  CHECK(normalised(12, re, im, vr, vi));
  CHECK(ordered(12, re, im));

  /* determinism: same input, same bytes, also after the workspace saw another matrix */
  double re2[12], im2[12], vr2[144], vi2[144], I3[144] = {0};
  for (int i = 0; i < 12; i++) I3[i * 12 + i] = (double)(i % 3);
  CHECK(hq_eigen_solve(w, 12, I3, re2, im2, vr2, vi2, &d) == HQ_OK);
  CHECK(hq_eigen_solve(w, 12, A, re2, im2, vr2, vi2, &d) == HQ_OK);
  CHECK(memcmp(re, re2, sizeof re) == 0 && memcmp(im, im2, sizeof im) == 0);
  CHECK(memcmp(vr, vr2, sizeof vr) == 0 && memcmp(vi, vi2, sizeof vi) == 0);

  /* a permuted state order (P A P^T) gives the same eigenvalues in the same order and the
   * permuted eigenvectors, whatever order dgeev finds them in */
  size_t perm[12] = {11, 4, 7, 0, 9, 2, 5, 10, 1, 6, 3, 8};
  double Ap[144], rep[12], imp[12], vrp[144], vip[144];
  for (int i = 0; i < 12; i++)
    for (int j = 0; j < 12; j++) Ap[i * 12 + j] = A[perm[i] * 12 + perm[j]];
  CHECK(hq_eigen_solve(w, 12, Ap, rep, imp, vrp, vip, &d) == HQ_OK);
  double dev = 0.0, vdev = 0.0;
  for (int k = 0; k < 7; k++) { /* simple roots before the zero block */
    dev = fmax(dev, hypot(rep[k] - re[k], imp[k] - im[k]) / hypot(re[k], im[k]));
    for (int i = 0; i < 12; i++)
      vdev = fmax(vdev, hypot(vrp[k * 12 + i] - vr[k * 12 + perm[i]],
                              vip[k * 12 + i] - vi[k * 12 + perm[i]]));
  }
  CHECK(dev < 1e-12);
  CHECK(vdev < 1e-9);
  CHECK_REL(rep[11], re[11], 1e-9, 0.0);
  hq_eigen_free(w);
}

/* two identical rotation blocks: repeated complex pairs must stay paired (+, -, +, -),
 * real roots with equal real parts ordered by |imag| */
static void test_order(void) {
  double A[36] = {0}, re[6], im[6], vr[36], vi[36];
  hq_diag d;
  double blk[4] = {-1.0, 2.0, -2.0, -1.0}; /* -1 +- 2j */
  for (int b = 0; b < 2; b++)
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++) A[(2 * b + i) * 6 + 2 * b + j] = blk[i * 2 + j];
  A[4 * 6 + 4] = -1.0; /* real -1: before the pairs with the same real part */
  A[5 * 6 + 5] = -3.0;
  hq_eigen_workspace *w = hq_eigen_alloc(6);
  CHECK(hq_eigen_solve(w, 6, A, re, im, vr, vi, &d) == HQ_OK);
  CHECK_ABS(re[0], -3.0, 1e-14);
  CHECK_ABS(re[1], -1.0, 1e-14);
  CHECK_ABS(im[1], 0.0, 0.0);
  CHECK_ABS(im[2], 2.0, 1e-14);
  CHECK_ABS(im[3], -2.0, 1e-14);
  CHECK_ABS(im[4], 2.0, 1e-14);
  CHECK_ABS(im[5], -2.0, 1e-14);
  CHECK(normalised(6, re, im, vr, vi));
  CHECK(residual(6, A, re, im, vr, vi) < 1e-13);

  /* bad inputs */
  CHECK(hq_eigen_solve(w, 5, A, re, im, vr, vi, &d) == HQ_EINPUT);
  CHECK(strstr(d.message, "workspace") != NULL);
  A[7] = NAN;
  CHECK(hq_eigen_solve(w, 6, A, re, im, vr, vi, &d) == HQ_EINPUT);
  CHECK(strstr(d.message, "A(2,2)") != NULL);
  A[7] = INFINITY;
  CHECK(hq_eigen_solve(w, 6, A, re, im, vr, vi, &d) == HQ_EINPUT);
  A[7] = -1.0;
  CHECK(hq_eigen_solve(w, 6, A, re, im, vr, NULL, &d) == HQ_EINTERNAL);
  CHECK(hq_eigen_solve(w, 6, NULL, re, im, NULL, NULL, &d) == HQ_EINTERNAL);
  CHECK(hq_eigen_solve(NULL, 6, A, re, im, NULL, NULL, &d) == HQ_EINTERNAL);
  CHECK(hq_eigen_alloc(0) == NULL);
  hq_eigen_free(NULL);
  hq_eigen_free(w);

  /* 1 x 1 */
  double one = -2.5, r1, i1, v1r, v1i;
  w = hq_eigen_alloc(1);
  CHECK(hq_eigen_solve(w, 1, &one, &r1, &i1, &v1r, &v1i, &d) == HQ_OK);
  CHECK_ABS(r1, -2.5, 0.0);
  CHECK_ABS(v1r, 1.0, 0.0);
  CHECK_ABS(v1i, 0.0, 0.0);
  hq_eigen_free(w);
}

int main(void) {
  test_f16();
  test_avl();
  test_order();
  CHECK_DONE();
}
