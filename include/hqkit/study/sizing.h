/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Control-surface sizing as a step of a study (`sizing:`): the needs of the authority searches
 * become sizing cases, and the region of the geometry's trailing edge is sized against them
 * (hqkit/sizing.h), with each dataset's cases alone and with both at once.
 *
 * A case is one search of the pitch or the roll control that was met (found, or not needed): its
 * need on that axis is the moment coefficient the control made in the run at the factor found,
 * |derivative x deflection| (0 when not needed), at the cell's trim angle of attack and Mach
 * number, within the travel that control used there (the trim margin's 20 deg, the others' stops,
 * at most the study's limit). A roll case also carries the pitch need of the same point's search of the pitch control
 * in the trim-margin manoeuvre, when there is one: the elevon trims while it rolls, and its travel
 * must hold both. A search "not met at any factor" cannot be sized: it is named in the result, and
 * the layouts are sized without it. The region's powers are the lattice's about the geometry's
 * reference point, times the dataset's calibration table at the case. The winglet's rudder region
 * (`rudder:`) is sized the same way for yaw, from the searches of the yaw control, with the
 * method's rule as the sequential layout: the whole span, the hinge of least area that meets every
 * case (spec/method.md section 8: "span fixed, hinge line varied"). Each problem also has the
 * Pareto front of area against worst-case margin. */
#ifndef HQKIT_STUDY_SIZING_H
#define HQKIT_STUDY_SIZING_H

#include "hqkit/sizing.h"
#include "hqkit/study/analysis.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HQ_STUDY_SIZING_MAX_PARETO 256

typedef struct {
  int search;                  /* the study's search it comes from */
  int point;                   /* the cell's point */
  int dataset;                 /* model index */
  int axis;                    /* the wing: 0 pitch, 1 roll; the rudder: 0 yaw */
  double alpha, mach, factor;  /* the cell's trim, the calibration there */
  double need[2];              /* pitch, roll (the rudder: yaw, 0): moment coefficients */
  double limit;                /* rad: the travel the search's control used at the factor found (the
                                  manoeuvre's own: 20 deg for the trim margin, the stop for the others),
                                  within the study's limit */
  int trim_search;             /* a roll case: the search its pitch need is from, or -1 */
} hq_study_sizing_case;

typedef struct {
  char label[64];              /* the dataset's name, or "both datasets" */
  int ncases;
  int *cases;                  /* indices into hq_study_sizing.cases */
  int nunsized;                /* searches of the two controls not met at any factor, left out */
  int first_unsized;           /* the first of them (a search index), or -1 */
  int optimal_found, optimal_complete, sequential_found;
  long nodes;
  hq_sizing_layout optimal, sequential;
  int npareto;                 /* the Pareto front of area against worst-case margin (hq_sizing_pareto),
                                  least area first */
  int pareto_complete;         /* 0: a search stopped at max_nodes, or more than HQ_STUDY_SIZING_MAX_PARETO points */
  hq_sizing_layout *pareto;     /* [npareto] (room for HQ_STUDY_SIZING_MAX_PARETO) */
  int nunmet;                  /* cases beyond the whole region (every part at its best hinge), set aside:
                                  the layouts meet the others */
  int unmet_case, unmet_axis;  /* the first of them (index into cases) and its axis, or -1 */
} hq_study_sizing_problem;

typedef struct hq_study_sizing {
  int done;
  char message[300];           /* not done: why */
  int naxes;                   /* 2: the wing (pitch, roll); 1: the rudder (yaw) */
  const hq_analysis_sizing_region *region;
  double y[65];                /* the parts' edges, m along the surface (nparts + 1) */
  int ncases;
  hq_study_sizing_case *cases;
  int nproblems;               /* one per dataset, then both together (when the study has two or more) */
  hq_study_sizing_problem problem[HQ_ANALYSIS_MAX_LIST + 1];
  double *area, *power;        /* the region's candidates at every case (hq_sizing_problem layout) */
  struct hq_study_sizing *rudder;  /* the winglet's region (`rudder:`), NULL without */
} hq_study_sizing;

struct hq_study;

/* The lattice region of an analysis region on geometry g (its arc fractions; naxes 1 the rudder's
 * pairing, 2 the wing's); -1 when the geometry has no such surface. */
int hq_study_sizing_vlm_region(const hq_avl *g, const hq_analysis_sizing_region *rc, int naxes, hq_vlm_region *rg);

/* Size the analysis' region against the study's searches (after they ran), into *out (allocated
 * here: hq_study_sizing_free), the lattice's cases on up to nthreads threads (the same bytes on
 * any number). A study without `sizing:` gets NULL. Errors: the lattice's, HQ_ENOMEM. */
hq_status hq_study_size(const hq_analysis *a, const struct hq_study *s, int nthreads, hq_study_sizing **out,
                        hq_diag *d);
void hq_study_sizing_free(hq_study_sizing *z);

#ifdef __cplusplus
}
#endif
#endif
