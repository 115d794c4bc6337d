/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Central-difference Jacobians with a Richardson comparison of two steps.
 *
 * For each column, f is evaluated at z0 +- h and z0 +- h/2:
 *   D(h) = (f(z0+h) - f(z0-h)) / 2h = f' + f''' h^2 / 6 + O(h^4)
 *   J    = (4 D(h/2) - D(h)) / 3    = f' + O(h^4)          (Richardson)
 *   err  = |D(h) - D(h/2)|          ~ f''' h^2 / 8, i.e. 3x the error of D(h/2)
 * so err bounds the error of J generously for smooth f.
 *
 * Kinks (a table breakpoint, a limit, |x| inside the step) are not smooth: the Richardson
 * model does not hold and the two steps may even agree (|x| at 0 gives 0 for both). They are
 * detected from the five points z0 - h, z0 - h/2, z0, z0 + h/2, z0 + h by the fourth
 * difference f(+h) - 4 f(+h/2) + 6 f(0) - 4 f(-h/2) + f(-h), which is f'''' h^4 / 16 for a
 * smooth f but of order S h for a slope jump S inside the step. Divided by h/2 it estimates
 * the jump; relative to the entry it is the kink measure (for smooth f: ~ f'''' h^3 / 8 f').
 * Five samples cannot tell every kink from a cubic (one position per interval fits a cubic
 * exactly); such a kink shows as a large f''', i.e. as INACCURATE. So every kink inside the
 * step that matters sets KINK or INACCURATE; both flags mean "unreliable". */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include "hqkit/linear/linearize.h"

struct hq_jacobian_workspace {
  size_t nz, nf;
  double *z;                       /* perturbed point */
  double *f0, *fp1, *fm1, *fp2, *fm2;  /* f at z0, z0 +- h, z0 +- h/2 */
};

void hq_jacobian_free(hq_jacobian_workspace *w)
{
  if (!w) return;
  free(w->z);
  free(w->f0);
  free(w);
}

hq_jacobian_workspace *hq_jacobian_alloc(size_t nz, size_t nf)
{
  if (nz == 0 || nf == 0 || nz > 1000000 || nf > 1000000) return NULL;
  hq_jacobian_workspace *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  w->nz = nz;
  w->nf = nf;
  w->z = calloc(nz, sizeof *w->z);
  w->f0 = calloc(5 * nf, sizeof *w->f0);  /* one block for the five f vectors */
  if (!w->z || !w->f0) {
    hq_jacobian_free(w);
    return NULL;
  }
  w->fp1 = w->f0 + nf;
  w->fm1 = w->f0 + 2 * nf;
  w->fp2 = w->f0 + 3 * nf;
  w->fm2 = w->f0 + 4 * nf;
  return w;
}

static hq_status call(hq_jac_fn f, void *ctx, const double *z, double *out, size_t nf, unsigned *flags,
                      size_t col, const char *where, hq_diag *d)
{
  hq_status s = f(ctx, z, out, flags);
  if (s) return hq_diag_set(d, s, NULL, 0, 0, "Jacobian: evaluation failed (%s) at %s of variable %zu",
                            hq_status_name(s), where, col);
  for (size_t i = 0; i < nf; i++)
    if (!isfinite(out[i]))
      return hq_diag_set(d, HQ_ENUMERIC, NULL, 0, 0, "Jacobian: value %zu is not finite at %s of variable %zu", i,
                         where, col);
  return HQ_OK;
}

hq_status hq_jacobian_eval(hq_jacobian_workspace *w, hq_jac_fn f, void *ctx, size_t nz, const double *z0,
                           const size_t *cols, size_t ncol, const double *steps, const hq_jac_options *opt,
                           size_t nf, double *J, double *J_err, hq_jac_column *info, double *f0, hq_diag *d)
{
  if (!w || !f || !z0 || !steps || !J)
    return hq_diag_set(d, HQ_EINTERNAL, NULL, 0, 0, "Jacobian: NULL argument");
  if (nz != w->nz || nf != w->nf)
    return hq_diag_set(d, HQ_EINTERNAL, NULL, 0, 0, "Jacobian: sizes %zu x %zu differ from the workspace's %zu x %zu",
                       nf, nz, w->nf, w->nz);
  if (!cols && ncol != nz)
    return hq_diag_set(d, HQ_EINTERNAL, NULL, 0, 0, "Jacobian: all columns requested but ncol %zu != %zu", ncol, nz);
  double rel_tol = opt && opt->rel_tol > 0 ? opt->rel_tol : 1e-3;
  double kink_tol = opt && opt->kink_tol > 0 ? opt->kink_tol : 1e-3;
  for (size_t i = 0; i < nz; i++) {
    if (!isfinite(z0[i])) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "Jacobian: variable %zu is not finite", i);
    w->z[i] = z0[i];
  }
  unsigned base_flags = 0;
  hq_status s = call(f, ctx, w->z, w->f0, nf, &base_flags, 0, "the operating point", d);
  if (s) return s;
  if (f0)
    for (size_t i = 0; i < nf; i++) f0[i] = w->f0[i];

  for (size_t k = 0; k < ncol; k++) {
    size_t c = cols ? cols[k] : k;
    if (c >= nz) return hq_diag_set(d, HQ_EINTERNAL, NULL, 0, 0, "Jacobian: column %zu beyond %zu variables", c, nz);
    double zc = z0[c];
    if (!(steps[k] > 0) || !isfinite(steps[k]))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "Jacobian: step of variable %zu must be positive and finite", c);
    /* a step that is exactly representable relative to zc, so the denominators are exact */
    double h = (zc + steps[k]) - zc;
    if (!(h > 0))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "Jacobian: step %g of variable %zu vanishes against its value %g",
                         steps[k], c, zc);
    double h2 = 0.5 * h;
    double zp1 = zc + h, zm1 = zc - h, zp2 = zc + h2, zm2 = zc - h2;
    unsigned flags = base_flags & ~(unsigned)(HQ_JAC_INACCURATE | HQ_JAC_KINK);
    w->z[c] = zp1;
    if ((s = call(f, ctx, w->z, w->fp1, nf, &flags, c, "+h", d))) return s;
    w->z[c] = zm1;
    if ((s = call(f, ctx, w->z, w->fm1, nf, &flags, c, "-h", d))) return s;
    w->z[c] = zp2;
    if ((s = call(f, ctx, w->z, w->fp2, nf, &flags, c, "+h/2", d))) return s;
    w->z[c] = zm2;
    if ((s = call(f, ctx, w->z, w->fm2, nf, &flags, c, "-h/2", d))) return s;
    w->z[c] = zc;
    double den1 = zp1 - zm1, den2 = zp2 - zm2;

    double colmax = 0;
    for (size_t i = 0; i < nf; i++) {
      double D1 = (w->fp1[i] - w->fm1[i]) / den1, D2 = (w->fp2[i] - w->fm2[i]) / den2;
      double R = (4.0 * D2 - D1) / 3.0;
      J[i * ncol + k] = R;
      if (J_err) J_err[i * ncol + k] = fabs(D1 - D2);
      if (fabs(R) > colmax) colmax = fabs(R);
    }
    /* entries below 1e-6 of the column's largest count as zero: their error is measured
     * against that floor, so round-off on a structural zero does not flag the column */
    double floor_ = 1e-6 * colmax;
    double rel = 0, kink = 0;
    for (size_t i = 0; i < nf; i++) {
      double D1 = (w->fp1[i] - w->fm1[i]) / den1, D2 = (w->fp2[i] - w->fm2[i]) / den2;
      double R = fabs(J[i * ncol + k]);
      double ref = R > floor_ ? R : floor_;
      /* from the four increments, so a value that does not change gives exactly 0 */
      double a = w->fp1[i] - w->fp2[i], b = w->fp2[i] - w->f0[i];
      double cc = w->f0[i] - w->fm2[i], e = w->fm2[i] - w->fm1[i];
      double d4 = (a - e) - 3.0 * (b - cc);
      double jump = fabs(d4) / h2;
      double er = fabs(D1 - D2);
      if (ref > 0) {
        er /= ref;
        jump /= ref;
      } else { /* an all-zero column: anything non-zero is relative to nothing */
        er = er > 0 ? INFINITY : 0;
        jump = jump > 0 ? INFINITY : 0;
      }
      if (er > rel) rel = er;
      if (jump > kink) kink = jump;
    }
    if (rel > rel_tol) flags |= HQ_JAC_INACCURATE;
    if (kink > kink_tol) flags |= HQ_JAC_KINK;
    if (info) {
      info[k].step = h;
      info[k].rel_err = rel;
      info[k].kink = kink;
      info[k].flags = flags;
    }
  }
  return HQ_OK;
}
