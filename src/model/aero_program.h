/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The compiled form of a dataset for the evaluation loop (private to src/model). */
#ifndef HQKIT_MODEL_AERO_PROGRAM_H
#define HQKIT_MODEL_AERO_PROGRAM_H

#include "hqkit/model.h"

/* Load-time compiled form of a dataset for the evaluation loop (aero_eval.c): flat arrays in
 * which each distinct table input is searched in its breakpoints once per evaluation, each
 * distinct (table, inputs) pair looked up once and each distinct "times" factor evaluated
 * once, with the operations of hq_table_eval and hq_expr_eval (so the same bits as evaluating
 * the terms one by one). Results go to slots: slot 0 holds 1, then the lookups, the factors
 * and the constants. A term is c[coeff] += ((k s[a]) s[b]) ((ks s[c]) s[d]), a missing part
 * being slot 0; a product with 1 is exact, so when at most two of k, s[a], s[b] are not 1 and
 * there is no scale the term is the same as c[coeff] += s[x] s[y] (k going to a slot). */
#define HQ_AERO_MAX_AXES 32      /* beyond these a dataset is evaluated term by term */
#define HQ_AERO_MAX_LOOKUPS 128
#define HQ_AERO_MAX_FACTORS 64
#define HQ_AERO_MAX_CONSTS 64
#define HQ_AERO_FACTOR_SLOT (1 + HQ_AERO_MAX_LOOKUPS)
#define HQ_AERO_CONST_SLOT (HQ_AERO_FACTOR_SLOT + HQ_AERO_MAX_FACTORS)
#define HQ_AERO_MAX_SLOTS (HQ_AERO_CONST_SLOT + HQ_AERO_MAX_CONSTS)

typedef struct {
  int shape;              /* HQ_EXPR_VAR, _ABS, _SIGN, _MUL_K, _DIV_K inline; others through hq_expr_eval */
  int var;
  double k;
  const hq_expr *expr;
} hq_aero_input;

typedef struct {          /* one distinct (input, breakpoints) */
  hq_aero_input in;
  const double *bp;
  int n, uniform;
  double inv_h, lo, hi;   /* lo = bp[0], hi = bp[n-1] */
} hq_aero_axis;

typedef struct {          /* one distinct (table, inputs); its result goes to slot 1 + its index */
  const hq_table *table;
  int table_index;        /* into hq_model.tables, for hq_outputs.range_table */
  int fast;               /* multilinear 1-D or 2-D: interpolated inline while its axes are inside */
  int linear_out;         /* fast, and every dimension extrapolates linearly: inline outside too */
  int ndim;
  int axis[HQ_TABLE_MAXDIM];
} hq_aero_lookup;

typedef struct {          /* a fast lookup, for the loop taken when every axis is inside */
  const double *values;
  long s0;                /* n[1] (2-D) */
  int slot, axis0, axis1;
} hq_aero_lut;

typedef struct {
  int coeff;
  int x, y;               /* c[coeff] += s[x] s[y], unless general */
  int general;            /* the full product below */
  int a, b, c, d;         /* slots */
  double k, ks;           /* the value's and the scale's constants */
} hq_aero_cterm;

struct hq_aero_program {
  int naxes, nlookups, nfactors, nconsts, nterms;
  double consts[HQ_AERO_MAX_CONSTS]; /* copied to their slots on every evaluation */
  int nlut1, nlut2, nslow;
  hq_aero_axis *axes;
  hq_aero_lookup *lookups;
  hq_aero_input *factors; /* slot HQ_AERO_FACTOR_SLOT + index */
  hq_aero_lut *lut1, *lut2;
  int *slow;              /* lookups that are not fast, in order */
  hq_aero_cterm *terms;
};
typedef struct hq_aero_program hq_aero_program;

#endif
