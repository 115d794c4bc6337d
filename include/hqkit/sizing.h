/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Control-surface sizing (spec/method.md section 8): which runs of trailing-edge parts, with
 * which hinge line, become which surfaces, so that every sizing case's needs are met inside the
 * deflection limits, at the least area.
 *
 * A region (the outer-wing trailing edge, a winglet) is cut into nstrip parts (0 inboard, the
 * last at the tip) and nhinge hinge positions; a candidate surface is a run of adjacent parts
 * with one hinge (no steps, no holes). Each part and hinge has an area and, at every sizing
 * case, a power on each axis the region serves: the moment coefficient per rad of the part's
 * pair of surfaces moved symmetrically (pitch, Cm) or antisymmetrically (roll, Cl), or, on a
 * winglet, the yawing moment of the pair moved together (yaw, Cn). A surface's power is the sum
 * of its parts' (the lattice is linear in the deflection), and a surface deflects either way, so
 * its power's sign does not matter, only its magnitude.
 *
 * A sizing case is a condition with needs that must be met at once: the moment coefficient
 * magnitude each axis must produce (from the minimum-authority search: the control's derivative
 * at the found factor times the deflection it used) and the deflection limit. A surface that
 * serves two axes (an elevon trims and rolls) shares its travel: |a| + |b| <= limit, a and b its
 * pitch and roll deflections. Whether a layout meets a case is then a small linear programme
 * solved exactly (hq_sizing_case_met: the shared surfaces give pitch in the order of least roll
 * lost per pitch gained, a fractional knapsack). */
#ifndef HQKIT_SIZING_H
#define HQKIT_SIZING_H

#include "hqkit/core.h"
#include "hqkit/vlm/lattice.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HQ_SIZING_MAX_SURFACES 4
#define HQ_SIZING_NAXES 2      /* a region serves at most two axes (pitch and roll, or yaw) */

/* A region's candidates at its sizing cases. */
typedef struct {
  int nstrip, nhinge, ncase, naxes;  /* naxes 1 (yaw) or 2 (pitch, roll) */
  const double *area;       /* [h * nstrip + s], m^2 (both sides) */
  const double *power;      /* [((c * nhinge + h) * nstrip + s) * naxes + axis], per rad, signed */
  const double *need;       /* [c * naxes + axis]: the moment coefficient each axis must give, >= 0 */
  const double *limit;      /* [c]: the deflection limit, rad, > 0 */
} hq_sizing_problem;

/* Function sets of a surface: bit a set when it serves axis a (1: the first axis, 2: the
 * second, 3: both, as an elevon). */
typedef struct {
  int s0, s1;               /* parts s0..s1, inclusive */
  int hinge;
  unsigned axes;
} hq_sizing_surface;

typedef struct {
  int nsurf;
  hq_sizing_surface surf[HQ_SIZING_MAX_SURFACES];
  double area;              /* m^2 */
  double margin;            /* the worst case's unused fraction of the limit, 1 - t (t: the
                               smallest scale of every limit with which that case is met) */
  int critical_case;        /* the case with the least margin */
} hq_sizing_layout;

/* Check the problem's shape and numbers (finite, needs >= 0, limits > 0). HQ_EUSAGE naming the
 * first bad entry. */
hq_status hq_sizing_problem_check(const hq_sizing_problem *p, hq_diag *d);

/* A surface's power on axis a at case c (signed sum of its parts'). */
double hq_sizing_surface_power(const hq_sizing_problem *p, const hq_sizing_surface *s, int c, int a);
double hq_sizing_surface_area(const hq_sizing_problem *p, const hq_sizing_surface *s);

/* Whether the layout meets case c with every surface's limit scaled by t (1: the case's). */
int hq_sizing_case_met(const hq_sizing_problem *p, const hq_sizing_layout *l, int c, double t);
/* The smallest scale t in (0, 1] of the limits with which case c is met (bisection to 1e-12),
 * or INFINITY when it is not met at t = 1. */
double hq_sizing_case_scale(const hq_sizing_problem *p, const hq_sizing_layout *l, int c);
/* Fill l->area, l->margin, l->critical_case; returns 1 when every case is met. */
int hq_sizing_evaluate(const hq_sizing_problem *p, hq_sizing_layout *l);

typedef struct {
  int max_surfaces;         /* surfaces per region, 1..HQ_SIZING_MAX_SURFACES; 3 */
  double min_margin;        /* every case met with its limits scaled by 1 - min_margin; 0 */
  unsigned allowed_axes;    /* bit mask of the axis sets a surface may serve (bit k: set k); all */
  long max_nodes;           /* stop the search after this many nodes (0: none): the best layout found
                               so far, not proven least (hq_sizing_stats.complete 0) */
} hq_sizing_options;

void hq_sizing_options_default(hq_sizing_options *o);

typedef struct {
  long nodes;               /* branch-and-bound nodes visited */
  int found;                /* 0: no layout meets every case (see hq_sizing_unmet), or none found
                               within max_nodes */
  int complete;             /* 1: the search ran to the end (the layout is the least); 0: stopped at
                               max_nodes */
} hq_sizing_stats;

/* The layout of least area that meets every case with the margin asked, exactly: branch and
 * bound over the surfaces from the tip inboard (a surface is a run, a hinge and an axis set). A
 * branch is cut when a Lagrangian bound on the area of any layout it leads to reaches the best
 * area found: with a weight on every case's need on every axis (raised once at the root by
 * subgradient ascent), any layout that meets every case has an area of at least the weighted needs
 * plus, over its surfaces, their area less the most their travel adds to the weighted moments; the
 * least of that sum over what is left (runs of the parts inboard, at most the surfaces left) is a
 * dynamic programme tabled once, so each bound is a look-up. A branch is also cut when even every
 * remaining part at its most powerful hinge, serving every axis at full travel, could not meet a
 * case. The layouts the programme picks during the ascent that meet every case give the search an
 * area to beat from the start. Ties go to the layout first in the search order (fewer surfaces, then
 * outboard runs, then lower hinge index, then axis set), so the answer is deterministic. HQ_EUSAGE
 * for a bad problem or options. */
hq_status hq_sizing_optimal(const hq_sizing_problem *p, const hq_sizing_options *o, hq_sizing_layout *best,
                            hq_sizing_stats *st, hq_diag *d);

/* Margins closer than this are one level of the Pareto front. */
#define HQ_SIZING_PARETO_STEP 1e-9

/* The Pareto front of total area against worst-case margin: the layouts no other beats on both,
 * least area first (each the least area for every margin up to its own, its margin strictly above
 * the one before, by HQ_SIZING_PARETO_STEP at least). Exact, by the search above repeated: the least
 * area at o->min_margin, then at just above the margin that layout achieved, until no layout
 * reaches the margin (of equal areas the one with more margin is kept). front has room for
 * max_points; st (may be NULL) sums the nodes, found 0 for an empty front, complete 0 when a search
 * stopped at max_nodes or the front had more than max_points points (the first max_points kept).
 * HQ_EUSAGE as hq_sizing_optimal, or max_points < 1. */
hq_status hq_sizing_pareto(const hq_sizing_problem *p, const hq_sizing_options *o, int max_points,
                           hq_sizing_layout *front, int *npoints, hq_sizing_stats *st, hq_diag *d);

/* The method's sequential procedure (spec/method.md section 8), for a two-axis region (pitch,
 * roll): the aileron from the tip inboard, at the hinge and inboard edge of least area with which
 * roll_limit (the method's 15 deg) of travel meets every case's roll need; it is also the
 * elevator (an elevon, axes 3). Where the elevon alone does not meet every case within the full
 * limits (trim and pull-up with the roll), a pure elevator (axes 1) inboard of it at the same
 * hinge (the same chord ratio at the interface), as short as meets them. *found 0 when no
 * aileron meets the roll needs or no elevator completes the pitch: the layout is then empty.
 * HQ_EUSAGE for a bad problem, one axis, or a roll_limit not in (0, every case's limit]. */
hq_status hq_sizing_sequential(const hq_sizing_problem *p, double roll_limit, hq_sizing_layout *l, int *found,
                               hq_diag *d);

/* The first case (and axis) that no layout can meet: every part at its most powerful hinge
 * serving that axis alone at full travel falls short; -1 when none is. */
int hq_sizing_unmet(const hq_sizing_problem *p, int *axis);

/* ---- candidates from the lattice ---- */

typedef struct {
  double alpha, mach;       /* the sizing case's trim angle of attack (rad) and Mach number */
  double factor;            /* the dataset's calibration of the region's control derivatives at the
                               case (a RANS/VLM effectiveness factor k(alpha, M)); 1: the plain lattice */
} hq_sizing_condition;

/* A region's part areas (hq_vlm_region_areas, [h * nstrip + s]) and powers at each case
 * ([((c * nhinge + h) * nstrip + s) * naxes + a], per rad, the lattice's derivatives times the
 * case's factor): for naxes 2, the pitching moment Cm of the part with its image moved alike and
 * the body rolling moment Cl with the image moved opposite (the region's own sgndup is not used);
 * for naxes 1, the body yawing moment Cn with the region's sgndup (a mirrored fin pair's rudders
 * move the same way with -1). One
 * lattice per run of cases at the same Mach (Prandtl-Glauert); the geometry's own Mach is not
 * used. Errors: the lattice's (a bad region: HQ_EINPUT), HQ_EUSAGE for a bad case. */
hq_status hq_sizing_candidates_from_lattice(const hq_avl *g, const hq_vlm_options *o, const hq_vlm_region *rg, int naxes,
                                            int ncase, const hq_sizing_condition *cases, double *area, double *power,
                                            hq_diag *d);
/* The same on up to nthreads threads (at most HQ_SIZING_MAX_THREADS): the cases in contiguous runs,
 * cut where the Mach changes when it can; each case's powers are the same bytes on any number. */
#define HQ_SIZING_MAX_THREADS 16
hq_status hq_sizing_candidates_threads(const hq_avl *g, const hq_vlm_options *o, const hq_vlm_region *rg, int naxes,
                                       int ncase, const hq_sizing_condition *cases, double *area, double *power,
                                       int nthreads, hq_diag *d);

/* A layout's surfaces as model tables: for surface j (parts s0..s1 at its hinge) and side
 * (0 the image, y < 0; 1 the defined side), the derivative per rad of CX CY CZ Cl Cm Cn (the
 * model's body axes about the geometry's reference point, as hqkit vlm --tables writes them) at
 * every alpha (rad) and Mach of the grid: out[(((j * 2 + side) * 6 + k) * nalpha + ia) * nmach + im].
 * Deflections in the mirror sense (on a wing both sides positive trailing edge down), as the
 * lattice tables' per-side controls. One factorisation per Mach. The region's sgndup is not used. Errors: HQ_EUSAGE (a surface
 * outside the region, Mach outside [0, 1)), the lattice's. */
hq_status hq_sizing_layout_tables(const hq_avl *g, const hq_vlm_options *o, const hq_vlm_region *rg, int nsurf,
                                  const hq_sizing_surface *surf, int nalpha, const double *alpha, int nmach,
                                  const double *mach, double *out, hq_diag *d);

#ifdef __cplusplus
}
#endif
#endif
