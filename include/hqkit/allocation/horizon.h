/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Allocation over a whole manoeuvre at once: the deflection history u_0 .. u_{N-1} (m surfaces
 * each) that meets a time history of virtual commands v_0 .. v_{N-1} best,
 *
 *   min  sum_k ||W_u (u_k - u_d)||^2 + gamma ||W_v (B u_k - v_k)||^2 + smooth sum_{k>=1} ||u_k - u_{k-1}||^2
 *   subject to  umin <= u_k <= umax,  |u_k - u_{k-1}| <= rate dt  (k >= 1),
 *               and |u_0 - uprev| <= rate dt when uprev is given,
 *
 * with a fixed B (3 x m) and diagonal W_u, W_v as in hq_alloc_wls. The time steps are coupled
 * only by the rate limits (and the smoothness term), so the solver sees the whole history: its
 * optimum is a lower bound on the cost of any causal allocator under the same limits (a causal
 * allocator's history is one feasible point of this problem; hq_alloc_wls stepped with
 * hq_alloc_box is one), and shows which surfaces a manoeuvre drives to their stops or rates
 * however the allocation is done.
 *
 * Method: ADMM with polishing, as in OSQP (B. Stellato, G. Banjac, P. Goulart, A. Bemporad,
 * S. Boyd, "OSQP: an operator splitting solver for quadratic programs", Math. Prog. Comp. 12,
 * 2020; S. Boyd et al., "Distributed optimization and statistical learning via the alternating
 * direction method of multipliers", Found. Trends Mach. Learn. 3(1), 2011), on the QP in the
 * N m deflections with the boxes and the rate differences as the constraint rows l <= A x <= h.
 * The deflections are scaled to a unit Hessian diagonal, so the iteration does not depend on
 * gamma. ADMM's matrix P + sigma I + rho A'A is block tridiagonal (dense m x m blocks on the
 * diagonal, diagonal ones beside it) and fixed: it is factorised once (again only when rho is
 * retuned, rarely), each iteration is one solve and vector updates. ADMM is stopped at a modest
 * accuracy (tol, on its primal and dual residuals), and its active set gives an equality-
 * constrained QP (the deflections on a stop eliminated, the rate bounds met as equalities) whose
 * quasi-definite KKT system is solved directly, with iterative refinement: the polished point.
 * It is accepted only when it is a KKT point of the whole problem (feasible to 1e-13 rad, its
 * multipliers of the right signs), which makes it the optimum to rounding; otherwise the active
 * set is corrected a few times and, failing that, ADMM goes on at a tighter tol; after three
 * polishes a primal active-set method (J. Nocedal, S. J. Wright, "Numerical optimization", 2nd
 * ed., 2006, algorithm 16.3) finishes from ADMM's iterate made feasible, with the same KKT
 * system at each step (at gamma 1e5..1e6 ADMM is slow along the directions B cannot see, whose
 * curvature is only W_u^2, and its active set can be far off there). An interior
 * point needs a new factorisation at each of its iterations and, at gamma 1e5..1e6 with rate
 * limits met, broke down on the ill-conditioned barrier terms (this branch's history); ADMM's
 * factorisation is of a well-conditioned matrix and the accuracy comes from the polish.
 *
 * Both systems are factorised by CHOLMOD (SuiteSparse, T. A. Davis): analysed once in
 * hq_horizon_alloc (natural ordering: the matrices are banded, their factors fill only the
 * band), ADMM's by simplicial LL', the polishing system by simplicial LDL', into the same
 * factors and dense workspaces at each solve: hqkit's own code allocates nothing in
 * hq_horizon_solve, the dense route nothing at all, but CHOLMOD's numeric factorisations allocate
 * their own temporaries (about 4000 calls per solve in tests/allocation/test_horizon_no_alloc.c).
 * The cost is
 * O(N m^2) per ADMM iteration and O(N m^3) per factorisation; the dense route (HQ_HORIZON_DENSE:
 * LAPACK dpotrf/dpotrs on the dense ADMM matrix, dsytrf/dsytrs on the dense KKT system, for the
 * tests and the benchmark) costs O((N m)^2) per iteration and O((N m)^3) per factorisation.
 *
 * Limits: every surface needs umin < umax (a locked surface is no unknown: leave it out and
 * subtract its moments from v) and a rate limit > 0 (a large one is none); dt > 0; uprev, when
 * given, within the stops. The polished result is on its stops exactly and within its rate
 * limits to 1e-13 rad; tests/allocation compares it with an independent active-set solve. */
#ifndef HQKIT_ALLOCATION_HORIZON_H
#define HQKIT_ALLOCATION_HORIZON_H

#include "hqkit/core.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { HQ_HORIZON_SPARSE = 0, HQ_HORIZON_DENSE = 1 }; /* the factorisations: CHOLMOD or LAPACK */
#define HQ_HORIZON_ITER_DEFAULT 20000
#define HQ_HORIZON_TOL_DEFAULT 1e-6

typedef struct {
  int N;                 /* time steps, >= 1 */
  int m;                 /* surfaces, 1..HQ_ALLOC_MAX */
  const double *B;       /* 3 x m, row-major (as hq_alloc_problem) */
  const double *v;       /* N x 3: v[3 k + a], axis a at step k */
  const double *umin;    /* m: stops, rad (umin < umax) */
  const double *umax;
  const double *rate;    /* m: rate limits, rad/s (> 0) */
  double dt;             /* time step, s (> 0) */
  const double *uprev;   /* m: deflections before step 0 (NULL: u_0 free within the stops) */
  const double *ud;      /* m: preferred deflections (NULL: 0) */
  const double *wv;      /* 3: axis weights (NULL: 1) */
  const double *wu;      /* m: surface weights (NULL: 1) */
  double gamma;          /* weight of the moment error (0: HQ_ALLOC_GAMMA_DEFAULT) */
  double smooth;         /* weight of the steps' squared differences (0: none; >= 0) */
  int max_iter;          /* ADMM iterations, at most (0: HQ_HORIZON_ITER_DEFAULT) */
  double tol;            /* ADMM's residuals before the first polish (0: HQ_HORIZON_TOL_DEFAULT) */
} hq_horizon_problem;

typedef struct {
  int iterations;        /* ADMM iterations */
  int factorisations;    /* of ADMM's matrix (1 + the changes of rho) */
  int polishes;          /* polishing attempts plus the active-set method's steps */
  int converged;         /* 1: polished, a KKT point of the problem */
  double cost;           /* the objective above at the solution */
  double kkt;            /* the polished point's largest stationarity or sign error (units of cost / 2 per rad) */
  double max_rate_use;   /* largest |u_k - u_{k-1}| / (rate dt) (1: on a rate limit) */
  double max_violation;  /* largest amount by which u leaves a bound, rad (0 to rounding) */
  double max_deflection; /* largest |u_k,i|, rad */
} hq_horizon_info;

/* The workspace for N steps of m surfaces with the given factorisation (HQ_HORIZON_SPARSE or
 * HQ_HORIZON_DENSE): everything hq_horizon_solve uses, the sparse route's pattern analysed.
 * NULL with d set (HQ_EUSAGE for bad sizes, HQ_ENOMEM, HQ_ENUMERIC if CHOLMOD fails). */
typedef struct hq_horizon hq_horizon;
hq_horizon *hq_horizon_alloc(int N, int m, int solver, hq_diag *d);
void hq_horizon_free(hq_horizon *h);

/* Check a problem for a workspace (N and m must be the workspace's): HQ_OK or HQ_EUSAGE naming
 * the bad input (N < 1, a non-finite value, rate <= 0, dt <= 0, umin >= umax, ...). */
hq_status hq_horizon_check(const hq_horizon *h, const hq_horizon_problem *p, hq_diag *d);

/* Solve (above). u (N x m, u[m k + i]) receives the deflection history. HQ_OK when polished;
 * HQ_ENUMERIC when no polish was accepted within max_iter or a factorisation failed (u is then
 * the last ADMM iterate, clipped to the stops, its rate limits met to about tol); HQ_EUSAGE for
 * a bad problem (u untouched). info may be NULL. Deterministic; no allocation. */
hq_status hq_horizon_solve(hq_horizon *h, const hq_horizon_problem *p, double *u, hq_horizon_info *info, hq_diag *d);

#ifdef __cplusplus
}
#endif
#endif
