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
/* general "times" factors whose sines and cosines of a variable ("cos(alpha)") are evaluated
 * once per evaluation, at variable HQ_AERO_TRIG_VAR + j, before the factors */
#define HQ_AERO_MAX_HOISTED 16
#define HQ_AERO_MAX_TRIG 8
#define HQ_AERO_TRIG_VAR (HQ_AV_NFIXED + HQ_MODEL_MAX_EFFECTORS + HQ_MODEL_MAX_CONFIG)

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
  /* of the lookups on this axis, for their range flags when it is outside (they depend on the
   * axes alone): the first in order, the dimensions it is (bit d), and whether one of them has
   * the error policy there */
  int first_lookup;
  unsigned dims, error;
} hq_aero_axis;

typedef struct {          /* one distinct (table, inputs); its result goes to slot 1 + its index */
  const hq_table *table;
  int table_index;        /* into hq_model.tables, for hq_outputs.range_table */
  int fast;               /* multilinear 1-D or 2-D: interpolated inline (outside too, but for NaN or
                             the error policy, which go through hq_table_eval in order) */
  int ndim;
  int axis[HQ_TABLE_MAXDIM];
  unsigned clamp, error;  /* bit d: dimension d's policy outside is clamp, error */
} hq_aero_lookup;

typedef struct {          /* a fast lookup, for the loop taken when every axis is inside */
  const double *values;
  long s0;                /* n[1] (2-D) */
  int slot, axis0, axis1;
  unsigned clamp;         /* bit d: dimension d clamps outside (else extrapolates linearly) */
} hq_aero_lut;

/* The fast 2-D lookups on one pair of axes, their values interleaved so that one cell's corners
 * of every member lie side by side: value (i0, i1) of member g at ((i0 s0) + i1) n + g. The
 * corner weights are then formed once for the group (the same products hq_table_lerp2 forms,
 * so the same bits) and the members' sums run over contiguous memory. */
typedef struct {
  const double *values;
  long s0;                /* n[1] of the members */
  int axis0, axis1, n;
  unsigned clamp;         /* as hq_aero_lut's, the same for every member */
  int first;              /* the members' slots: group_slot[first .. first + n - 1] */
} hq_aero_group2;

typedef struct {
  int coeff;
  int x, y;               /* c[coeff] += s[x] s[y], unless general */
  int general;            /* the full product below */
  int a, b, c, d;         /* slots */
  double k, ks;           /* the value's and the scale's constants */
} hq_aero_cterm;

/* A stretch of terms summed again without an effector (hq_aero_eval_zeroed): terms [start, end)
 * of coefficient coeff, from the full sum's post[from] (the sum once term from is added), from 0
 * (the coefficient's first terms), or from the coefficient's sum so far without the effector. */
enum { HQ_AERO_FROM_ZERO = -1, HQ_AERO_FROM_AGAIN = -2 };
typedef struct {
  int coeff, start, end, from;
} hq_aero_segment;

struct hq_aero_program {
  int naxes, nlookups, nfactors, nconsts, nterms;
  double consts[HQ_AERO_MAX_CONSTS]; /* copied to their slots on every evaluation */
  int nlut1, nlut2, nslow;
  hq_aero_axis *axes;
  hq_aero_lookup *lookups;
  hq_aero_input *factors; /* slot HQ_AERO_FACTOR_SLOT + index */
  hq_aero_lut *lut1, *lut2;
  int *slow;              /* lookups that are not fast, in order */
  int ntrig;              /* the hoisted functions: fn (HQ_EXPR_FN_SIN or _COS) of variable var */
  int trig_fn[HQ_AERO_MAX_TRIG], trig_var[HQ_AERO_MAX_TRIG];
  hq_expr *hoisted;       /* HQ_AERO_MAX_HOISTED rewritten copies the factors may point to */
  unsigned axis_effectors; /* bit e: a table input reads effector e's deflection */
  unsigned *factor_effectors; /* per factor, bit e: it reads effector e's deflection */
  unsigned *term_effectors;   /* per term, the same of its factors */
  int segment_first[HQ_MODEL_MAX_EFFECTORS], nsegments[HQ_MODEL_MAX_EFFECTORS];
  hq_aero_segment *segments;  /* each effector's, in term order */
  int ngroups2;           /* lut2 regrouped by axis pair and policies */
  hq_aero_group2 *groups2;
  int *group_slot;
  hq_aero_cterm *terms;
};
typedef struct hq_aero_program hq_aero_program;

#endif
