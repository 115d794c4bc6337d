/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Numerical linearization: Jacobians by central differences with a Richardson comparison of
 * two steps (h and h/2) giving the result, an error estimate per entry and a reliability flag
 * per column; and the linear model x' = A x + B u, y = C x + D u of an aircraft at an
 * operating point, with names and units on every state, input and output.
 * Workspaces are allocated once; evaluation does not allocate. */
#ifndef HQKIT_LINEARIZE_H
#define HQKIT_LINEARIZE_H

#include <stddef.h>
#include <stdio.h>

#include "hqkit/dynamics.h"

#include "hqkit/linear/statespace.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- generic Jacobian ---- */

/* Column flags. INACCURATE and KINK make a column unreliable; OUT_OF_RANGE is information
 * (a function may set it, and bits from 1u << 8 up, through *flags). */
enum {
  HQ_JAC_INACCURATE = 1u,   /* rel_err > rel_tol: the two steps disagree */
  HQ_JAC_KINK = 2u,         /* slope jump inside the step (table breakpoint, limit, abs) */
  HQ_JAC_OUT_OF_RANGE = 4u  /* an evaluation of this column was outside table data */
};

/* f(z) -> f (nf values). May OR flags into *flags. A non-zero status stops the Jacobian. */
typedef hq_status (*hq_jac_fn)(void *ctx, const double *z, double *f, unsigned *flags);

typedef struct {
  double step;      /* h actually used: (z0 + h) - z0, exactly representable */
  double rel_err;   /* max over rows of |D(h) - D(h/2)| / max(|J|, 1e-6 max |column|) */
  double kink;      /* max over rows of |4th difference| / (h/2) (a slope jump in the step),
                       same normalization; ~ f'''' h^3 / 8 f' for a smooth f */
  unsigned flags;   /* HQ_JAC_* */
} hq_jac_column;

typedef struct {
  double rel_tol;   /* rel_err above this flags INACCURATE; <= 0 gives 1e-3 */
  double kink_tol;  /* kink above this flags KINK; <= 0 gives 1e-3 */
} hq_jac_options;

typedef struct hq_jacobian_workspace hq_jacobian_workspace;

/* For functions of nz variables with nf values. NULL when out of memory or a size is 0. */
hq_jacobian_workspace *hq_jacobian_alloc(size_t nz, size_t nf);
void hq_jacobian_free(hq_jacobian_workspace *w);

/* Columns k = 0..ncol-1 of the Jacobian with respect to z[cols[k]] (cols NULL: all nz, ncol
 * must equal nz), each with step steps[k] > 0. J and J_err are nf x ncol, row-major:
 * J = (4 D(h/2) - D(h)) / 3 (Richardson), J_err = |D(h) - D(h/2)|, a conservative bound on
 * the error of D(h/2) (the error of J is smaller still for smooth f). J_err, info and f0
 * (f at z0, nf values) may be NULL. 4 ncol + 1 evaluations; no allocation. */
hq_status hq_jacobian_eval(hq_jacobian_workspace *w, hq_jac_fn f, void *ctx, size_t nz, const double *z0,
                           const size_t *cols, size_t ncol, const double *steps, const hq_jac_options *opt,
                           size_t nf, double *J, double *J_err, hq_jac_column *info, double *f0, hq_diag *d);

/* ---- aircraft linear models ---- */

typedef enum { HQ_LIN_FULL = 0, HQ_LIN_LONGITUDINAL, HQ_LIN_LATERAL } hq_lin_partition;

typedef enum {
  HQ_LIN_PILOT_INPUTS = 0,  /* the model's pilot inputs (through its mixing) */
  HQ_LIN_EFFECTOR_INPUTS    /* each effector's deflection directly, then the throttle inputs;
                               implies bypass_actuators */
} hq_lin_input_kind;

typedef struct {
  /* states: a list of names (as hq_aircraft_state_name) or, when NULL, a partition:
   * FULL: every state; LONGITUDINAL: VT alpha theta q (+ altitude with add_position), engine
   * states, actuator states of effectors not classed lateral (hq_statespace_class);
   * LATERAL: beta phi p r (+ psi with add_position), actuator states of effectors not
   * classed pitch/thrust. Unselected states are held at x0 (truncation). */
  const char *const *states;
  size_t n_states;
  hq_lin_partition partition;
  int add_position;
  /* inputs: names, or NULL for all of input_kind (with a partition: pitch/thrust-class and
   * unclassed inputs for LONGITUDINAL, lateral-class and unclassed for LATERAL). */
  hq_lin_input_kind input_kind;
  const char *const *inputs;
  size_t n_inputs;
  /* outputs by name: alpha beta VT nz ny nx gamma p q r phi theta psi altitude mach qbar
   * climb_rate, or any state name. NULL: no outputs. */
  const char *const *outputs;
  size_t n_outputs;
  int bypass_actuators;  /* deflection = command, no actuator states */
  int steady_engines;    /* engine state = its steady value at the throttle, no engine states */
  int per_degree;        /* input columns in rad scaled to per degree (unit "deg") */
  double step_scale;     /* multiplies every default step; <= 0 gives 1 */
  const char *const *step_names;  /* override the step (SI) of these states/inputs */
  const double *step_values;
  size_t n_steps;
  hq_jac_options jac;
} hq_linearize_options;

/* Result of hq_linearizer_eval, owned by the linearizer, valid until the next eval or free. */
typedef struct {
  const hq_statespace *ss;      /* A, B, C, D with names and units */
  const double *A_err, *B_err;  /* |D(h) - D(h/2)| per entry, same layout and units */
  const double *C_err, *D_err;
  const hq_jac_column *x_col;   /* n: per state column */
  const hq_jac_column *u_col;   /* m: per input column (step in SI, rad) */
  const double *x0, *u0;        /* operating point of the selected states and inputs, SI */
  const double *xdot0;          /* n: state derivatives at the point (trim residual) */
  const double *y0;             /* p: output values at the point */
  size_t n_unreliable;          /* columns flagged INACCURATE or KINK */
  long evaluations;             /* model evaluations of the last eval */
} hq_linearization;

typedef struct hq_linearizer hq_linearizer;

/* Resolve names and layout for aircraft built on ac->model; opt NULL gives the defaults
 * (all states and pilot inputs, no outputs). Unknown or repeated names: HQ_EUSAGE. */
hq_linearizer *hq_linearizer_alloc(const hq_aircraft *ac, const hq_linearize_options *opt, hq_diag *d);
void hq_linearizer_free(hq_linearizer *L);

/* Linearize at x0 (ac->nx values, the aircraft's own layout; actuator entries are ignored
 * when actuators are bypassed) and u0 (ac->nu pilot inputs). ac must use the same model as
 * at alloc; its dataset, mass case, CG, configuration may differ. With effector inputs the
 * operating deflections are the commands from u0. No allocation. */
hq_status hq_linearizer_eval(hq_linearizer *L, const hq_aircraft *ac, const double *x0, const double *u0,
                             hq_diag *d);
const hq_linearization *hq_linearizer_result(const hq_linearizer *L);

/* The model as JSON (hq_statespace_write_json's keys) plus its accuracy: state_columns and
 * input_columns [{name, unit, step, rel_error, kink, inaccurate, kink_inside_step,
 * out_of_table_range}], x0, xdot0, unreliable_columns, evaluations. */
hq_status hq_linearization_write_json(const hq_linearization *lin, FILE *f, hq_diag *d);

/* One call: alloc, eval, copy of the model into *out (free with hq_statespace_free). */
hq_status hq_linearize(const hq_aircraft *ac, const double *x0, const double *u0, const hq_linearize_options *opt,
                       hq_statespace **out, hq_diag *d);

/* Default central-difference step of a variable with this unit at value v:
 * "m/s" 1e-5 max(|v|, 10); "rad", "rad/s" 1e-4 max(|v|, 1); "m" 1e-5 max(|v|, 1000);
 * "percent" 1e-5 max(|v|, 100); "" (throttle, fractions) 1e-4 max(|v|, 1); else 1e-5 max(|v|, 1). */
double hq_linearize_default_step(const char *unit, double v);

#ifdef __cplusplus
}
#endif
#endif
