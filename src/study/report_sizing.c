/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sizing report (hqkit/study/sizing.h): sizing.md (per region, the wing's and the rudder's:
 * the layouts per dataset and for both, optimal and the method's sequential side by side, the
 * Pareto front of area against margin, the cases with their needs), sizing.csv (one row per surface
 * of each layout, the front's points as layouts "pareto 1", ...) and sizing.json (stable keys,
 * analyses/README.md). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hqkit/core/json.h"
#include "report_internal.h"

#define DEG (180.0 / M_PI)

static const char *function_name(const hq_study_sizing *z, unsigned ax)
{
  return z->naxes == 1 ? "rudder" : ax == 3 ? "elevon" : ax == 1 ? "elevator" : "aileron";
}

/* "manoeuvre at condition, mass case (dataset)" of a search */
void hq_report_sizing_case_name(const hq_analysis *a, const hq_study *s, int search, char *out, size_t n)
{
  const hq_study_cell *c = &s->cells[s->searches[search].cell];
  const hq_analysis_point *p = &s->points[c->point];
  snprintf(out, n, "%s at %s, %s (%s)", a->manoeuvres[c->manoeuvre].type->name, a->conditions[p->condition].label,
           a->model->mass_cases[p->mass_case].name, a->model->datasets[p->dataset].name);
}

/* "24.72 to 32.00 m, x/c 0.75, elevon; ..." */
static void surfaces_md(FILE *f, const hq_study_sizing *z, const hq_sizing_layout *l)
{
  for (int k = 0; k < l->nsurf; k++) {
    const hq_sizing_surface *u = &l->surf[k];
    fprintf(f, "%s%.2f to %.2f m, x/c %.2f, %s", k ? "; " : "", z->y[u->s0], z->y[u->s1 + 1],
            z->region->xhinge[u->hinge], function_name(z, u->axes));
  }
}

static void layout_md(FILE *f, const hq_analysis *a, const hq_study *s, const hq_study_sizing *z,
                      const hq_study_sizing_problem *P, const char *what, int found, int proven,
                      const hq_sizing_layout *l)
{
  fprintf(f, "| %s | %s | ", P->label, what);
  if (!found) { fprintf(f, "no layout | - | - | - |\n"); return; }
  surfaces_md(f, z, l);
  char cn[400] = "-";
  if (l->critical_case >= 0) hq_report_sizing_case_name(a, s, z->cases[P->cases[l->critical_case]].search, cn, sizeof cn);
  fprintf(f, " | %.3f%s | %.1f %% | %s |\n", l->area, proven ? "" : " (best found, not proven least)", 100 * l->margin, cn);
}

/* The Pareto front of each problem: a row per point, least area first. */
static void pareto_md(FILE *f, const hq_analysis *a, const hq_study *s, const hq_study_sizing *z)
{
  int points = 0;
  for (int p = 0; p < z->nproblems; p++) points += z->problem[p].npareto;
  fprintf(f, "Pareto front of area against worst-case margin: each point is the least area with which every case is "
             "met with at least its margin, the margins rising (the exact search repeated just above each point's "
             "margin; hqkit/sizing.h)");
  if (points) fprintf(f, "; chart: sizing-pareto-%s.svg (in manoeuvres.html)", z->naxes == 2 ? "wing" : "rudder");
  fprintf(f, ".\n\n| cases | point | area, both sides (m^2) | worst margin | surfaces (per side, m along the surface) | "
             "critical case |\n|---|---|---|---|---|---|\n");
  for (int p = 0; p < z->nproblems; p++) {
    const hq_study_sizing_problem *P = &z->problem[p];
    if (!P->npareto) fprintf(f, "| %s | - | no layout | - | - | - |\n", P->label);
    for (int i = 0; i < P->npareto; i++) {
      const hq_sizing_layout *l = &P->pareto[i];
      char cn[400] = "-";
      if (l->critical_case >= 0) hq_report_sizing_case_name(a, s, z->cases[P->cases[l->critical_case]].search, cn, sizeof cn);
      fprintf(f, "| %s | %d | %.3f | %.2f %% | ", P->label, i + 1, l->area, 100 * l->margin);
      surfaces_md(f, z, l);
      fprintf(f, " | %s |\n", cn);
    }
  }
  for (int p = 0, first = 1; p < z->nproblems; p++)
    if (!z->problem[p].pareto_complete && z->problem[p].ncases) {
      fprintf(f, "%s- %s: the front is not complete (a search stopped at `max_nodes`, or more than %d points).\n",
              first ? "\n" : "", z->problem[p].label, HQ_STUDY_SIZING_MAX_PARETO);
      first = 0;
    }
}

/* One region's layouts, notes and cases. */
static void region_md(FILE *f, const hq_analysis *a, const hq_study *s, const hq_study_sizing *z)
{
  const hq_analysis_sizing_region *c = z->region;
  fprintf(f, "## %s\n\nRegion: surface %s of %s, %.2f to %.2f m along it in %d equal parts, hinges at x/c",
          z->naxes == 2 ? "Outer wing: pitch and roll" : "Rudder: yaw", c->surface, hq_path_base_name(a->geometry_path),
          c->y0, c->y1, c->nparts);
  for (int h = 0; h < c->nhinges; h++) fprintf(f, "%s %.2f", h ? "," : "", c->xhinge[h]);
  if (z->naxes == 2)
    fprintf(f, ". Needs: the searches of '%s' (pitch) and '%s' (roll), a roll case with the trim's pitch at its point.\n\n",
            a->sizing.pitch, a->sizing.roll);
  else
    fprintf(f, ". Needs: the searches of '%s' (yaw); the sequential layout is the method's: the whole span at the "
               "hinge of least area that meets every case.\n\n", a->sizing.yaw);
  if (!z->done) {
    fprintf(f, "Not sized: %s.\n\n", z->message);
    return;
  }
  fprintf(f, "| cases | layout | surfaces (per side, m along the surface) | area, both sides (m^2) | worst margin | "
             "critical case |\n|---|---|---|---|---|---|\n");
  for (int p = 0; p < z->nproblems; p++) {
    const hq_study_sizing_problem *P = &z->problem[p];
    layout_md(f, a, s, z, P, "optimal", P->optimal_found, P->optimal_complete, &P->optimal);
    layout_md(f, a, s, z, P, "sequential (method)", P->sequential_found, 1, &P->sequential);
  }
  fprintf(f, "\n");
  for (int p = 0; p < z->nproblems; p++) {
    const hq_study_sizing_problem *P = &z->problem[p];
    char cn[400];
    if (P->optimal_found && P->sequential_found)
      fprintf(f, "- %s: the optimal layout is %.1f %% smaller than the sequential one (%d cases).\n", P->label,
              100 * (1 - P->optimal.area / P->sequential.area), P->ncases);
    if (P->nunmet) {
      hq_report_sizing_case_name(a, s, z->cases[P->unmet_case].search, cn, sizeof cn);
      fprintf(f, "- %s: no layout of this region meets %d case%s, set aside: the first, %s, needs more %s than "
                 "every part at its best hinge gives; the layouts above meet the other %d.\n", P->label, P->nunmet,
              P->nunmet == 1 ? "" : "s", cn, z->naxes == 1 ? "yaw" : P->unmet_axis == 0 ? "pitch" : "roll", P->ncases);
    }
    if (P->nunsized) {
      hq_report_sizing_case_name(a, s, P->first_unsized, cn, sizeof cn);
      fprintf(f, "- %s: %d search%s not met at any factor, left out (the first: %s: %s).\n", P->label, P->nunsized,
              P->nunsized == 1 ? "" : "es", cn, s->searches[P->first_unsized].result.reason);
    }
  }
  fprintf(f, "\n");
  pareto_md(f, a, s, z);
  if (z->naxes == 2)
    fprintf(f, "\n| case | pitch need (Cm) | roll need (Cl) | within (deg) | alpha (deg) | Mach | calibration |\n"
               "|---|---|---|---|---|---|---|\n");
  else
    fprintf(f, "\n| case | yaw need (Cn) | within (deg) | alpha (deg) | Mach | calibration |\n|---|---|---|---|---|---|\n");
  for (int i = 0; i < z->ncases; i++) {
    const hq_study_sizing_case *k = &z->cases[i];
    char cn[400];
    hq_report_sizing_case_name(a, s, k->search, cn, sizeof cn);
    fprintf(f, "| %s | %.5f", cn, k->need[0]);
    if (z->naxes == 2) fprintf(f, " | %.5f", k->need[1]);
    fprintf(f, " | %.2f | %.2f | %.3f | %.3f |\n", k->limit * DEG, k->alpha * DEG, k->mach, k->factor);
  }
  fprintf(f, "\n");
}

hq_status hq_report_write_sizing_markdown(FILE *f, const hq_report *rep)
{
  const hq_analysis *a = rep->a;
  const hq_study *s = rep->s;
  const hq_analysis_sizing *c = &a->sizing;
  fprintf(f, "# Control-surface sizing: %s\n\n", a->name);
  fprintf(f, "Every case within the travel its search's control used (at most %.1f deg); the sequential procedure's "
             "aileron sized for %.1f deg (spec/method.md section 8). A case's need is the moment its control made at the "
             "factor found; the regions' powers the lattice's, times each dataset's calibration (hqkit/study/sizing.h). "
             "Regenerate with hqkit run %s.\n\n", c->limit * DEG, c->aileron_travel * DEG, a->path);
  region_md(f, a, s, s->sizing);
  if (s->sizing->rudder) region_md(f, a, s, s->sizing->rudder);
  return ferror(f) ? HQ_EIO : HQ_OK;
}

static void layout_csv(FILE *f, const hq_study_sizing *z, const hq_study_sizing_problem *P, const char *what, int found,
                       int proven, const hq_sizing_layout *l)
{
  const char *region = z->naxes == 2 ? "wing" : "rudder";
  if (!found) {
    fprintf(f, "%s,", region);
    hq_report_csv_quoted(f, P->label);
    fprintf(f, ",%s,0,0,,,,,,,,\n", what);
    return;
  }
  for (int k = 0; k < l->nsurf; k++) {
    const hq_sizing_surface *u = &l->surf[k];
    fprintf(f, "%s,", region);
    hq_report_csv_quoted(f, P->label);
    fprintf(f, ",%s,1,%d,%.6g,%.6g,%d,%d,%.6g,%.6g,%.6g,%s\n", what, proven, l->area, l->margin, l->critical_case + 1,
            k + 1, z->y[u->s0], z->y[u->s1 + 1], z->region->xhinge[u->hinge], function_name(z, u->axes));
  }
}

hq_status hq_report_write_sizing_csv(FILE *f, const hq_report *rep)
{
  fprintf(f, "region,cases,layout,found,proven,area_m2,margin,critical_case,surface,from_m,to_m,hinge_xc,function\n");
  for (const hq_study_sizing *z = rep->s->sizing; z; z = z->rudder)
    for (int p = 0; z->done && p < z->nproblems; p++) {
      const hq_study_sizing_problem *P = &z->problem[p];
      layout_csv(f, z, P, "optimal", P->optimal_found, P->optimal_complete, &P->optimal);
      layout_csv(f, z, P, "sequential", P->sequential_found, 1, &P->sequential);
      for (int i = 0; i < P->npareto; i++) {
        char what[32];
        snprintf(what, sizeof what, "pareto %d", i + 1);
        layout_csv(f, z, P, what, 1, P->pareto_complete, &P->pareto[i]);
      }
    }
  return ferror(f) ? HQ_EIO : HQ_OK;
}

static void layout_json(hq_json *j, const hq_analysis *a, const hq_study *s, const hq_study_sizing *z,
                        const hq_study_sizing_problem *P, int found, int proven, const hq_sizing_layout *l)
{
  hq_json_begin_object(j);
  hq_json_key(j, "found"); hq_json_bool(j, found);
  if (found) {
    hq_json_key(j, "proven_least"); hq_json_bool(j, proven);
    hq_json_key(j, "area"); hq_json_quantity(j, l->area, "m^2");
    hq_json_key(j, "margin"); hq_json_number(j, l->margin);
    char cn[400] = "";
    if (l->critical_case >= 0) hq_report_sizing_case_name(a, s, z->cases[P->cases[l->critical_case]].search, cn, sizeof cn);
    hq_json_key(j, "critical_case"); hq_json_string(j, cn);
    hq_json_key(j, "surfaces");
    hq_json_begin_array(j);
    for (int k = 0; k < l->nsurf; k++) {
      const hq_sizing_surface *u = &l->surf[k];
      hq_json_begin_object_inline(j);
      hq_json_key(j, "from"); hq_json_quantity(j, z->y[u->s0], "m");
      hq_json_key(j, "to"); hq_json_quantity(j, z->y[u->s1 + 1], "m");
      hq_json_key(j, "hinge_xc"); hq_json_number(j, z->region->xhinge[u->hinge]);
      hq_json_key(j, "function"); hq_json_string(j, function_name(z, u->axes));
      hq_json_end_object(j);
    }
    hq_json_end_array(j);
  }
  hq_json_end_object(j);
}

static void region_json(hq_json *j, const hq_analysis *a, const hq_study *s, const hq_study_sizing *z)
{
  hq_json_begin_object(j);
  hq_json_key(j, "region"); hq_json_string(j, z->naxes == 2 ? "wing" : "rudder");
  hq_json_key(j, "surface"); hq_json_string(j, z->region->surface);
  hq_json_key(j, "from"); hq_json_quantity(j, z->region->y0, "m");
  hq_json_key(j, "to"); hq_json_quantity(j, z->region->y1, "m");
  hq_json_key(j, "parts"); hq_json_int(j, z->region->nparts);
  hq_json_key(j, "done"); hq_json_bool(j, z->done);
  hq_json_key(j, "message"); hq_json_string(j, z->message);
  hq_json_key(j, "problems");
  hq_json_begin_array(j);
  for (int p = 0; z->done && p < z->nproblems; p++) {
    const hq_study_sizing_problem *P = &z->problem[p];
    hq_json_begin_object(j);
    hq_json_key(j, "cases"); hq_json_string(j, P->label);
    hq_json_key(j, "ncases"); hq_json_int(j, P->ncases);
    hq_json_key(j, "left_out"); hq_json_int(j, P->nunsized);
    hq_json_key(j, "beyond_region"); hq_json_int(j, P->nunmet);
    hq_json_key(j, "optimal"); layout_json(j, a, s, z, P, P->optimal_found, P->optimal_complete, &P->optimal);
    hq_json_key(j, "sequential"); layout_json(j, a, s, z, P, P->sequential_found, 1, &P->sequential);
    hq_json_key(j, "pareto_complete"); hq_json_bool(j, P->pareto_complete);
    hq_json_key(j, "pareto");
    hq_json_begin_array(j);
    for (int i = 0; i < P->npareto; i++) layout_json(j, a, s, z, P, 1, P->pareto_complete, &P->pareto[i]);
    hq_json_end_array(j);
    hq_json_end_object(j);
  }
  hq_json_end_array(j);
  hq_json_key(j, "cases");
  hq_json_begin_array(j);
  for (int i = 0; z->done && i < z->ncases; i++) {
    const hq_study_sizing_case *k = &z->cases[i];
    char cn[400];
    hq_report_sizing_case_name(a, s, k->search, cn, sizeof cn);
    hq_json_begin_object_inline(j);
    hq_json_key(j, "case"); hq_json_string(j, cn);
    hq_json_key(j, z->naxes == 2 ? "pitch_need" : "yaw_need"); hq_json_number(j, k->need[0]);
    if (z->naxes == 2) { hq_json_key(j, "roll_need"); hq_json_number(j, k->need[1]); }
    hq_json_key(j, "within"); hq_json_quantity(j, k->limit * DEG, "deg");
    hq_json_key(j, "alpha"); hq_json_quantity(j, k->alpha * DEG, "deg");
    hq_json_key(j, "mach"); hq_json_number(j, k->mach);
    hq_json_key(j, "calibration"); hq_json_number(j, k->factor);
    hq_json_end_object(j);
  }
  hq_json_end_array(j);
  hq_json_end_object(j);
}

hq_status hq_report_write_sizing_json(FILE *f, const hq_report *rep)
{
  const hq_analysis *a = rep->a;
  hq_json j;
  hq_json_init(&j, f);
  hq_json_begin_object(&j);
  hq_json_key(&j, "study"); hq_json_string(&j, a->name);
  hq_json_key(&j, "limit"); hq_json_quantity(&j, a->sizing.limit * DEG, "deg");
  hq_json_key(&j, "aileron_travel"); hq_json_quantity(&j, a->sizing.aileron_travel * DEG, "deg");
  hq_json_key(&j, "regions");
  hq_json_begin_array(&j);
  for (const hq_study_sizing *z = rep->s->sizing; z; z = z->rudder) region_json(&j, a, rep->s, z);
  hq_json_end_array(&j);
  hq_json_end_object(&j);
  hq_json_finish(&j);
  return ferror(f) ? HQ_EIO : HQ_OK;
}
