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
 * Method: a primal-dual interior point (Mehrotra's predictor-corrector, as in S. J. Wright,
 * "Primal-dual interior-point methods", SIAM 1997, ch. 10, and J. Nocedal, S. J. Wright,
 * "Numerical optimization", 2nd ed., 2006, section 16.6) on the convex QP in the N m
 * deflections with the 4 N m - 2 m bounds as inequalities. An interior point and not an active
 * set because the matrix of its Newton step, H + G' (Z / S) G (H the Hessian, G the
 * constraints, Z / S the barrier weights), keeps one sparsity pattern whatever constraints are
 * active: block tridiagonal, dense m x m blocks on the diagonal (W_u^2 + gamma B' W_v^2 B plus
 * the weights of the box and rate bounds) and diagonal blocks beside it (the rate bounds and the
 * smoothness), so it is analysed once and only refactorised, and the method needs some 15 to
 * 40 iterations whatever N; an active set over N m variables changes its working set one
 * bound at a time, thousands of iterations for a long manoeuvre, and an ADMM / augmented
 * Lagrangian needs thousands of iterations for 1e-9 accuracy. Each iteration is one
 * factorisation and two solves (predictor and corrector).
 *
 * The Newton matrix is factorised by CHOLMOD (SuiteSparse, T. A. Davis): cholmod_analyze once
 * in hq_horizon_alloc (natural ordering: the matrix is already banded, bandwidth 2 m - 1, so
 * its Cholesky factor fills only the band; simplicial LDL', no BLAS), cholmod_factorize at each
 * iteration into the same factor, cholmod_solve2 into the same dense workspaces: no allocation
 * in hq_horizon_solve (tests/allocation counts SuiteSparse's allocations to prove it). The cost
 * is O(N m^2) per iteration; the dense route (HQ_HORIZON_DENSE: the same matrix assembled as a
 * dense N m x N m one and factorised by LAPACK dpotrf/dpotrs inside the same iteration, for the
 * tests and the benchmark) costs O((N m)^3) and (N m)^2 doubles.
 *
 * Limits: every surface needs umin < umax (a locked surface is no unknown: leave it out and
 * subtract its moments from v) and a rate limit > 0 (a large one is none); dt > 0; uprev, when
 * given, within the stops. The result is strictly feasible (the iterates stay inside the bounds,
 * to rounding: tests check 1e-12 rad); its accuracy is set by tol, the relative size of the
 * stopping residuals (tests/allocation measures the distance to hq_alloc_wls and to the dense
 * route). */
#ifndef HQKIT_ALLOCATION_HORIZON_H
#define HQKIT_ALLOCATION_HORIZON_H

#include "hqkit/core.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { HQ_HORIZON_SPARSE = 0, HQ_HORIZON_DENSE = 1 }; /* the Newton matrix's factorisation */
#define HQ_HORIZON_ITER_DEFAULT 100
#define HQ_HORIZON_TOL_DEFAULT 1e-10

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
  int max_iter;          /* interior-point iterations (0: HQ_HORIZON_ITER_DEFAULT) */
  double tol;            /* relative stopping tolerance (0: HQ_HORIZON_TOL_DEFAULT) */
} hq_horizon_problem;

typedef struct {
  int iterations;        /* interior-point iterations (factorisations) */
  int converged;         /* 1: the stopping test met */
  double cost;           /* the objective above at the solution */
  double gap;            /* duality gap s'z at the solution (in the units of cost / 2) */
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

/* Solve (above). u (N x m, u[m k + i]) receives the deflection history. HQ_OK when the
 * stopping test was met; HQ_ENUMERIC when not within max_iter or a factorisation failed (u is
 * then the last iterate, strictly within the bounds); HQ_EUSAGE for a bad problem (u
 * untouched). info may be NULL. Deterministic; no allocation. */
hq_status hq_horizon_solve(hq_horizon *h, const hq_horizon_problem *p, double *u, hq_horizon_info *info, hq_diag *d);

#ifdef __cplusplus
}
#endif
#endif
