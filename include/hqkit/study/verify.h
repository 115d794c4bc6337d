/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The verification of the sized layouts (`sizing: {verify: true}`; spec/method.md section 8, issue
 * 11 item 6): every manoeuvre of the study re-flown, nonlinear, at every point (each condition with
 * each dataset), on a model whose surfaces are the layout's, through the run-time allocation.
 *
 * A layout is the wing region's (optimal or the method's sequential) with, when the study sizes
 * the rudder too, the rudder region's of the same kind, both from the sizing of every dataset's
 * cases at once (the layout must hold with either). Its model is the study's with the effectors
 * each region `replaces:` removed and the layout's surfaces added (hq_model_with_surfaces), one per
 * side, their derivative tables from the lattice on the grid of the model's own tables
 * (hq_sizing_layout_tables) times the region's calibration in each dataset; stops at the sizing
 * limit; actuator dynamics of the first replaced effector, rates of the replaced effector that
 * serves the same input (a roll-serving surface the fastest roll one's, a pitch-only one the
 * pitch one's, a rudder the rudder's). The pilot's inputs mix onto them in the mirror sense of
 * the tables: pitch alike on both sides, roll opposite, yaw moving both rudders the same way.
 *
 * Each run: the aircraft trimmed with that mixing, B (Cl, Cm, Cn per rad of every layout surface)
 * taken there, the allocation law (WLS within the stops; the actuators hold the rates) put in the control
 * slot over the layout's surfaces, the aircraft trimmed again through it, and the manoeuvre flown
 * with the offline pilot as the study flies it. A layout that fails a manoeuvre is reported as
 * failing, with its first failed check. */
#ifndef HQKIT_STUDY_VERIFY_H
#define HQKIT_STUDY_VERIFY_H

#include "hqkit/manoeuvre.h"
#include "hqkit/study/sizing.h"

#ifdef __cplusplus
extern "C" {
#endif

#define HQ_VERIFY_MAX_LAYOUTS 2   /* optimal, sequential */

typedef struct {
  char label[32];                 /* "optimal", "sequential (method)" */
  int ready;                      /* its model was built: the runs are flown */
  char message[300];              /* not ready: why (no layout, not sized) */
  hq_model *model;                /* the study's model with the layout's surfaces */
  int neffectors;                 /* the layout's surfaces in the model (both sides) */
  int effector[2 * 2 * HQ_SIZING_MAX_SURFACES];
  double area;                    /* m^2, wing and rudder */
  const hq_sizing_layout *wing, *rudder;  /* into the sizing's problems; rudder NULL without */
} hq_study_layout;

/* One cell (a manoeuvre at a point) re-flown with one layout. */
typedef struct {
  int layout, cell;
  int flown;
  char message[600];              /* not flown: why */
  hq_manoeuvre_result result;
  double largest;                 /* rad: the largest |deflection| of the layout's surfaces */
  int largest_effector;           /* the model effector it was on, -1 */
} hq_study_verify_run;

typedef struct hq_study_verify {
  int nlayouts;
  hq_study_layout layout[HQ_VERIFY_MAX_LAYOUTS];
  int nruns;
  hq_study_verify_run *runs;      /* layout-major, the cells' order within */
} hq_study_verify;

struct hq_study;

/* Build the layouts' models after the sizing (s->sizing); NULL *out without `verify`. Errors: the
 * lattice's, the model's, HQ_ENOMEM. */
hq_status hq_study_verify_prepare(const hq_analysis *a, const struct hq_study *s, hq_study_verify **out, hq_diag *d);
/* Fly one run (fills only its own slot; a run that cannot be trimmed or flown is a result with its reason). */
hq_status hq_study_verify_fly(const hq_analysis *a, const struct hq_study *s, hq_study_verify_run *r, hq_diag *d);
void hq_study_verify_free(hq_study_verify *v);

#ifdef __cplusplus
}
#endif
#endif
