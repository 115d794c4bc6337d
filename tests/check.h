/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Minimal test harness: every check prints where it failed; main returns the failure count.
 * A test program ends with CHECK_DONE(), which prints "N passed, M failed"; a program that ran
 * no check at all fails too (it tested nothing, e.g. its loop never ran). */
#ifndef HQKIT_TESTS_CHECK_H
#define HQKIT_TESTS_CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int check_passed_, check_failed_;

#define CHECK(cond)                                                                     \
  do {                                                                                  \
    if (cond) check_passed_++;                                                          \
    else { check_failed_++; fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__,      \
                                    __LINE__, #cond); }                                 \
  } while (0)

/* |got - want| <= tol */
#define CHECK_ABS(got, want, tol)                                                       \
  do {                                                                                  \
    double g_ = (got), w_ = (want), t_ = (tol);                                         \
    if (fabs(g_ - w_) <= t_ && g_ == g_) check_passed_++;                               \
    else { check_failed_++; fprintf(stderr, "%s:%d: %s = %.12g, want %.12g +- %.3g\n",  \
                                    __FILE__, __LINE__, #got, g_, w_, t_); }            \
  } while (0)

/* relative tolerance, with an absolute floor for values near zero */
#define CHECK_REL(got, want, rel, absfloor)                                             \
  do {                                                                                  \
    double g_ = (got), w_ = (want);                                                     \
    double t_ = fmax((rel) * fabs(w_), (absfloor));                                     \
    if (fabs(g_ - w_) <= t_ && g_ == g_) check_passed_++;                               \
    else { check_failed_++; fprintf(stderr, "%s:%d: %s = %.12g, want %.12g (tol %.3g)\n",\
                                    __FILE__, __LINE__, #got, g_, w_, t_); }            \
  } while (0)

#define CHECK_STR(got, want)                                                            \
  do {                                                                                  \
    const char *g_ = (got), *w_ = (want);                                               \
    if (g_ && w_ && strcmp(g_, w_) == 0) check_passed_++;                               \
    else { check_failed_++; fprintf(stderr, "%s:%d: %s = \"%s\", want \"%s\"\n",        \
                                    __FILE__, __LINE__, #got, g_ ? g_ : "(null)",       \
                                    w_ ? w_ : "(null)"); }                              \
  } while (0)

#define CHECK_DONE()                                                                    \
  do {                                                                                  \
    printf("%s: %d passed, %d failed\n", __FILE__, check_passed_, check_failed_);       \
    if (check_passed_ + check_failed_ == 0) {                                           \
      fprintf(stderr, "%s: no check ran\n", __FILE__);                                   \
      return 1;                                                                         \
    }                                                                                   \
    return check_failed_ ? 1 : 0;                                                       \
  } while (0)

#endif
