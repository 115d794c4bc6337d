/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Named linear state-space models x' = A x + B u, y = C x + D u, and their eigen-analysis.
 * Matrices are row-major doubles: A[i*n + j] is d(x_i')/d(x_j). Every state, input and output
 * carries a short identifier ("VT", "alpha", "elevator") and a unit ("m/s", "rad", "percent"). */
#ifndef HQKIT_STATESPACE_H
#define HQKIT_STATESPACE_H

#include <stddef.h>
#include <stdio.h>

#include "hqkit/core/diag.h"
#include "hqkit/core/json.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HQ_SS_NAME_MAX 32 /* identifier: letter or '_' first, then letters, digits, '_' */
#define HQ_SS_UNIT_MAX 24 /* printable ASCII without quotes, backslash or comma; may be "" */

typedef struct {
  char name[HQ_SS_NAME_MAX];
  char unit[HQ_SS_UNIT_MAX];
} hq_ss_signal;

typedef struct {
  size_t n, m, p;        /* states, inputs, outputs */
  double *A, *B, *C, *D; /* n x n, n x m, p x n, p x m, row-major, zero after alloc */
  hq_ss_signal *x;       /* n state names and units */
  hq_ss_signal *u;       /* m input names and units */
  hq_ss_signal *y;       /* p output names and units */
} hq_statespace;

typedef enum { HQ_SS_STATE, HQ_SS_INPUT, HQ_SS_OUTPUT } hq_ss_kind;

typedef enum { HQ_SS_LONGITUDINAL, HQ_SS_LATERAL } hq_ss_axis;

/* What a signal name means physically, from a fixed alias table (statespace.c), exact and
 * case-sensitive: "VT"/"u" speed, "alpha"/"w", "theta", "q", "beta"/"v", "phi", "p", "r", "psi",
 * "north"/"x", "east"/"y", "altitude"/"h"/"z"; prefixes "power", "thrust", "engine", "rpm"
 * engine; prefixes "elevator", "stabilator", "throttle", "flap" pitch/thrust control;
 * "aileron", "rudder", "spoiler" lateral control. */
typedef enum {
  HQ_SC_SPEED, HQ_SC_ALPHA, HQ_SC_THETA, HQ_SC_Q,
  HQ_SC_BETA, HQ_SC_PHI, HQ_SC_P, HQ_SC_R,
  HQ_SC_PSI, HQ_SC_NORTH, HQ_SC_EAST, HQ_SC_ALTITUDE,
  HQ_SC_ENGINE, HQ_SC_PITCH_CONTROL, HQ_SC_LATERAL_CONTROL, HQ_SC_OTHER,
  HQ_SC_COUNT
} hq_ss_class;

hq_ss_class hq_statespace_class(const char *name);

/* n >= 1; m and p may be 0. Matrices zeroed, names "" (they must be set before use).
 * Returns NULL when out of memory or n == 0. */
hq_statespace *hq_statespace_alloc(size_t n, size_t m, size_t p);
void hq_statespace_free(hq_statespace *ss);

/* Name signal i of the given kind. unit may be NULL (""). */
hq_status hq_statespace_set_name(hq_statespace *ss, hq_ss_kind kind, size_t i, const char *name,
                                 const char *unit, hq_diag *d);

/* Index of the signal called name, or -1. */
long hq_statespace_find(const hq_statespace *ss, hq_ss_kind kind, const char *name);

/* Every name set, valid and unique within its kind, every matrix entry finite. */
hq_status hq_statespace_validate(const hq_statespace *ss, hq_diag *d);

/* New model with the listed states, inputs and outputs, in the listed order. A NULL list
 * keeps all signals of that kind; a non-NULL list with count 0 keeps none. Unknown or
 * repeated names are input errors. *out is NULL on error; free it with hq_statespace_free. */
hq_status hq_statespace_select(const hq_statespace *ss, const char *const *states, size_t ns,
                               const char *const *inputs, size_t ni, const char *const *outputs,
                               size_t no, hq_statespace **out, hq_diag *d);

/* Longitudinal or lateral-directional partition, chosen by name (see statespace.c for the
 * name table). Longitudinal: speed, alpha, theta, q, altitude, north, engine and pitch
 * actuator states, pitch/thrust inputs. Lateral: beta, phi, p, r, psi, east, roll/yaw
 * actuator states and inputs. Outputs are kept when their C and D rows use only kept
 * states and inputs. Error when none of the axis' core states is present. */
hq_status hq_statespace_partition(const hq_statespace *ss, hq_ss_axis axis, hq_statespace **out,
                                  hq_diag *d);

/* Writers: numbers with the fewest of 15..17 digits that read back exactly. They check the
 * model (hq_statespace_validate) and report HQ_EIO when the stream fails. */
hq_status hq_statespace_write_json(const hq_statespace *ss, FILE *f, hq_diag *d);
/* The keys of hq_statespace_write_json (n, m, p, states, inputs, outputs, A, B, C, D) into the
 * object open in j, for documents that add their own keys (hq_linearization_write_json).
 * Checks the model first and writes nothing when it is not valid. */
hq_status hq_statespace_json_members(const hq_statespace *ss, hq_json *j, hq_diag *d);
/* CSV, one entry per line: matrix,row,row_unit,col,col_unit,value (all entries, zeros too). */
hq_status hq_statespace_write_csv(const hq_statespace *ss, FILE *f, hq_diag *d);
/* Octave/MATLAB script: A, B, C, D, name and unit cell arrays, a commented ss(...) call. */
hq_status hq_statespace_write_octave(const hq_statespace *ss, FILE *f, hq_diag *d);

/* ---- eigen-analysis (LAPACK dgeev) ---- */

typedef struct hq_eigen_workspace hq_eigen_workspace;

/* Workspace for n x n matrices; all memory dgeev needs is taken here. NULL on failure. */
hq_eigen_workspace *hq_eigen_alloc(size_t n);
void hq_eigen_free(hq_eigen_workspace *w);

/* Eigenvalues and right eigenvectors of the row-major n x n matrix A (n must equal the
 * workspace size). Output order is deterministic: real-or-pair units sorted by real part,
 * then |imag|, ascending; a conjugate pair is adjacent, +imag first. Eigenvector k is
 * v_re[k*n + i] + j v_im[k*n + i]: unit 2-norm, its largest-magnitude component (the
 * first within 1e-9 relative of the largest) real and positive; a pair's vectors are exact
 * conjugates. v_re and v_im may both be NULL (eigenvalues only). No allocation. */
hq_status hq_eigen_solve(hq_eigen_workspace *w, size_t n, const double *A, double *re, double *im,
                         double *v_re, double *v_im, hq_diag *d);

#ifdef __cplusplus
}
#endif
#endif
