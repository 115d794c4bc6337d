/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Run-time control allocation: virtual commands (roll, pitch and yaw moment coefficients) mapped
 * onto any number of control surfaces within their position and rate limits, and the control-law
 * type that puts an allocator into the aircraft's control-law slot.
 *
 * Weighted least squares with an active set (hq_alloc_wls), after
 *   O. Härkegård, "Efficient active set algorithms for solving constrained least squares problems
 *   in aircraft control allocation", Proc. 41st IEEE CDC, Las Vegas, 2002, section 4 (WLS), and
 *   O. Härkegård, S. T. Glad, "Resolving actuator redundancy - optimal control vs. control
 *   allocation", Automatica 41(1), 2005, 137-144:
 *
 *     min  ||W_u (u - u_d)||^2 + gamma ||W_v (B u - v)||^2   subject to  umin <= u <= umax,
 *      u
 *
 * the single-stage form of the two-stage problem (first minimise ||W_v (B u - v)|| over the box,
 * then ||W_u (u - u_d)|| among its minimisers). The two-stage problem is not solved here: the
 * single-stage solution approaches it as gamma grows, the moment error of a demand the surfaces
 * can meet being O(1/gamma) (for a demand v = B u' with u' in the box, gamma ||W_v (B u - v)||^2
 * <= ||W_u (u' - u_d)||^2, and in the interior the error is (I + gamma Bt Bt')^-1 of the demand
 * left, Bt = W_v B W_u^-1). gamma is the caller's: the default 1e6 is Härkegård's; it weighs the
 * moment error in the units of B and v against the deflections in rad, so a B of small
 * coefficients (a flying wing's 0.01 per rad) wants a larger gamma or a W_v that scales the axes
 * to order one (the control law below does the latter).
 *
 * W_v and W_u are diagonal (positive weights per axis and per surface). The active set
 * iterates as in the paper: solve the least-squares problem over the free surfaces (those not
 * in the working set), step towards its solution until a surface meets a bound (which joins the
 * working set), and at a feasible optimum of the free problem release the surface whose
 * Lagrange multiplier is most negative; stop when none is. The free problem is solved by hqkit's
 * own small dense QR, not LAPACK: substituting q = W_u (u - u_d) over the free set turns it into
 * min ||q||^2 + ||C q - r||^2 with C = sqrt(gamma) W_v B_F W_u^-1 (3 x nf), whose solution
 * C' (I + C C')^-1 r comes from a Householder QR of C' (nf x 3) and a 6 x 3 QR of [R'; I]: an
 * orthogonal reduction of the stacked least-squares problem (conditioning sqrt(gamma) |Bt|, not
 * its square as the normal equations would have), in O(nf) per iteration. The solution is
 * unique (W_u > 0 makes the problem strictly convex); a warm start from the previous call's
 * working set (kept in the hq_allocator) only saves iterations.
 *
 * The redistributed pseudo-inverse (hq_alloc_rpi), the comparison: the weighted pseudo-inverse
 * u = u_d + W_u^-2 B' (B W_u^-2 B')^-1 (v - B u_d) over the free surfaces; every surface it
 * drives past a bound is clipped there and left out, and the demand left is redistributed over
 * the rest, until none is past its bound or none is left (Virnig & Bodden, "Multivariable
 * control allocation and control law conditioning when control effectors limit", AIAA
 * 94-3609, 1994; K. A. Bordignon, "Constrained control allocation for systems with redundant
 * control effectors", PhD thesis, Virginia Tech, 1996). It is fast and never leaves the box,
 * but a surface clipped early stays clipped, so it can miss a demand the surfaces could meet
 * (tests/allocation measures how often). Where the free surfaces lose rank (fewer than three,
 * or parallel columns) it takes the least-squares (gamma) solution over them instead.
 *
 * All solvers work on the caller's storage: no allocation in a call, deterministic, and
 * re-entrant apart from the warm start an hq_allocator keeps. Every input is checked: no
 * surfaces or more than HQ_ALLOC_MAX, a bound not finite (a surface with no limit), umin > umax,
 * a non-finite B, v, u_d or weight, a weight not positive, gamma not positive: HQ_EUSAGE with a
 * message naming it, and u untouched (never a NaN). */
#ifndef HQKIT_ALLOCATION_H
#define HQKIT_ALLOCATION_H

#include "hqkit/dynamics.h"
#include "hqkit/allocation/horizon.h" /* allocation over a whole manoeuvre (CHOLMOD) */

#ifdef __cplusplus
extern "C" {
#endif

#define HQ_ALLOC_NAXES 3                  /* roll, pitch, yaw: the rows of B, in this order */
#define HQ_ALLOC_MAX HQ_AC_MAX_EFFECTORS  /* surfaces */
#define HQ_ALLOC_GAMMA_DEFAULT 1e6
#define HQ_ALLOC_ITER_DEFAULT 200

/* One allocation problem. Arrays are the caller's; B is row-major 3 x m (B[a * m + i]: moment
 * coefficient of axis a per rad of surface i). */
typedef struct {
  int m;                 /* surfaces, 1..HQ_ALLOC_MAX */
  const double *B;       /* 3 x m */
  const double *v;       /* 3: the virtual command (roll, pitch, yaw) */
  const double *umin;    /* m: the box (hq_alloc_box makes it from stops and rate limits), rad */
  const double *umax;
  const double *ud;      /* m: preferred deflections (NULL: 0); may lie outside the box */
  const double *wv;      /* 3: axis weights, the diagonal of W_v (NULL: 1) */
  const double *wu;      /* m: surface weights, the diagonal of W_u (NULL: 1) */
  double gamma;          /* weight of the moment error (0: HQ_ALLOC_GAMMA_DEFAULT) */
  int max_iter;          /* active-set iterations (0: HQ_ALLOC_ITER_DEFAULT) */
} hq_alloc_problem;

typedef struct {
  int iterations;        /* free-set solves */
  int converged;         /* 1: optimal (WLS) or no surface past a bound (RPI); 0: iteration limit */
  int nsaturated;        /* surfaces on a bound at the solution */
  double residual[HQ_ALLOC_NAXES]; /* B u - v */
} hq_alloc_info;

/* The warm start of the WLS solver for m surfaces: the working set and solution of the last
 * call. A plain struct (its fields are the solver's) so that it can live on the caller's
 * stack, as the control law's does to stay re-entrant; hq_allocator_alloc puts one on the heap. */
typedef struct {
  int m;
  int warm;                          /* the next call starts from ws and u */
  signed char ws[HQ_ALLOC_MAX];      /* -1: on umin, +1: on umax, 0: free */
  double u[HQ_ALLOC_MAX];
} hq_allocator;

/* Cold start for m surfaces (HQ_EUSAGE for m outside 1..HQ_ALLOC_MAX). */
hq_status hq_allocator_init(hq_allocator *a, int m, hq_diag *d);
hq_allocator *hq_allocator_alloc(int m, hq_diag *d);
void hq_allocator_free(hq_allocator *a);
/* Forget the warm start (the next call starts cold: u = u_d within the box, no surface held). */
void hq_allocator_reset(hq_allocator *a);
/* Set the warm start: ws (m entries, -1/0/+1; NULL: none held) and a starting point u (NULL:
 * u_d). The control law derives it from the actuator positions it is given. */
void hq_allocator_set_start(hq_allocator *a, const signed char *ws, const double *u);

/* Check a problem: HQ_OK, or HQ_EUSAGE with a message naming the bad input. */
hq_status hq_alloc_check(const hq_alloc_problem *p, hq_diag *d);

/* The box of one step: stops pmin..pmax intersected with uprev -/+ rate dt (rate NULL or an
 * entry 0: no rate limit; dt 0: position limits only). A uprev outside the stops gives the box
 * of the stop nearest to it (the surface cannot get back within the step). HQ_EUSAGE for
 * pmin > pmax, a non-finite value, a negative rate or dt. */
hq_status hq_alloc_box(int m, const double *pmin, const double *pmax, const double *rate, const double *uprev,
                       double dt, double *umin, double *umax, hq_diag *d);

/* Weighted least squares by the active set (above), warm-started from a's last working set
 * (a->m must be p->m). u (m) receives the solution, always within the box. HQ_OK when
 * optimal; HQ_ENUMERIC when the iteration limit was reached (u is then the last feasible
 * iterate, info->converged 0); HQ_EUSAGE for a bad problem. info may be NULL. */
hq_status hq_alloc_wls(hq_allocator *a, const hq_alloc_problem *p, double *u, hq_alloc_info *info, hq_diag *d);

/* Redistributed pseudo-inverse (above); p->wv and p->max_iter are not used (gamma only where
 * the free surfaces lose rank). HQ_OK, or HQ_EUSAGE for a bad problem. */
hq_status hq_alloc_rpi(const hq_alloc_problem *p, double *u, hq_alloc_info *info, hq_diag *d);

/* ---- the control-law type --------------------------------------------------------------- */

/* The allocation law for the aircraft's control-law slot (hq_aircraft_set_control_law). Virtual
 * commands from the pilot inputs: the roll, pitch and yaw moment coefficients that the model's
 * own mixing of the inputs would have produced on the law's effectors, v = B_in G_in u (G the
 * mixing gains, hq_effector.gain), with a FIXED B given as parameters (not re-derived from the
 * state at each call: hq_allocation_effectiveness fills it from the model's tables at an
 * operating point, e.g. a trim). v is then allocated onto the law's effectors (any subset of
 * the model's, each within its stops and, with dt > 0 and a state given, within its rate limit
 * over dt from the actuator's position) by WLS or RPI. Effectors outside the law's set keep the
 * model's mixing; a surface in the set with umin = umax (a stop pair made equal by the caller
 * through its box) is how a locked surface is flown. The law reads the state only (actuator
 * positions: the rate box and the warm start, the surfaces on a bound of their box starting in
 * the working set), keeps nothing between calls (its allocator lives on the stack), and so is
 * re-entrant. Non-finite pilot inputs give non-finite commands for the law's effectors, as the
 * mixing would. */
typedef struct {
  int neffectors;                         /* the law's effectors, 1..; 0: every effector of the model */
  int effector[HQ_AC_MAX_EFFECTORS];      /* their indices in the model */
  double B[HQ_ALLOC_NAXES][HQ_AC_MAX_EFFECTORS]; /* Cl, Cm, Cn (body axes, about the CG) per rad of
                                           * each model effector: hq_allocation_effectiveness */
  double ud[HQ_AC_MAX_EFFECTORS];         /* preferred deflection per model effector, rad (0) */
  double wu[HQ_AC_MAX_EFFECTORS];         /* weight per model effector (0: 1) */
  double wv[HQ_ALLOC_NAXES];              /* axis weights (0: 1 / the largest |B| of the axis over
                                           * the law's effectors, the axes scaled to order one) */
  double gamma;                           /* 0: HQ_ALLOCATION_LAW_GAMMA */
  double dt;                              /* rate-limit horizon, s (0: position limits only). The box is
                                           * about the actuator's position: for actuators with lag (second
                                           * order) it throttles them; leave their rates to the actuators */
  int rpi;                                /* 1: the redistributed pseudo-inverse instead of WLS */
} hq_allocation_law_params;

/* The law's gamma: with the axes scaled to order one, a moment error about 1e-10 of the
 * demand (the solver keeps its accuracy there: tests/allocation at 1e14). */
#define HQ_ALLOCATION_LAW_GAMMA 1e10

extern const hq_control_law_type *const hq_control_allocation;

/* Params with every effector of the aircraft's model, B from the model at the state x with the
 * pilot inputs u (hq_allocation_effectiveness), the defaults elsewhere. */
hq_status hq_allocation_law_params_init(hq_allocation_law_params *p, const hq_aircraft *ac, const double *x,
                                        const double *u, hq_diag *d);

/* B[a][k]: d(Cl, Cm, Cn)/d(deflection k), body axes about the CG, by central differences of
 * 1e-4 rad of the aircraft's aerodynamics at the state x (its air data; deflections from x's
 * actuator states, or the commands of u through the aircraft's law for an effector without
 * one). */
hq_status hq_allocation_effectiveness(const hq_aircraft *ac, const double *x, const double *u,
                                      double B[HQ_ALLOC_NAXES][HQ_AC_MAX_EFFECTORS], hq_diag *d);

#ifdef __cplusplus
}
#endif
#endif
