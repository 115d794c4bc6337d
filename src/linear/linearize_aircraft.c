/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Linear models of an aircraft at an operating point: the layout of what is perturbed
 * (states, pilot inputs or effector deflections), names and units, and the Jacobian of
 * [x' ; y] = [f(x, u) ; g(x, u)] from hq_jacobian_eval.
 *
 * How the EoM are evaluated without touching them:
 * - bypass_actuators: a private copy of the aircraft with every effector_state = -1;
 *   hq_dynamics_eval then applies each effector's command (mixing of the pilot inputs,
 *   within limits) directly as its deflection, and the actuator states are gone.
 * - steady_engines: engine_state = -1, so the EoM use hq_engine_steady_state(throttle).
 * - effector inputs: the private aircraft points at a shallow copy of the model whose
 *   effectors are first order, so every effector gets a position slot after the states;
 *   the EoM take that slot as the deflection (the mixing is skipped) and its derivative is
 *   ignored. The slots are the perturbed "inputs". The operating deflections come from one
 *   bypassed evaluation at u0 (deflection = command).
 * The state vector keeps the Stevens & Lewis order; unselected states are held at x0.
 *
 * Step sizes (hq_linearize_default_step): the central difference has truncation error
 * ~ f''' h^2 / 6 and round-off ~ eps |f| / h, balanced near h ~ eps^(1/3) ~ 6e-6 of the
 * variable's scale; the Richardson step h/2 removes the h^2 term, so steps of 1e-5..1e-4 of
 * the scale are accurate to round-off. Tables are piecewise linear, which argues for small
 * steps: 1e-4 rad = 0.006 deg is far inside the 5 deg breakpoint spacing typical of
 * aerodynamic tables. Speeds use 1e-5 of max(|VT|, 10 m/s) (1.5 mm/s at 150 m/s), altitude
 * 1e-5 of max(|h|, 1000 m), engine power 1e-5 of 100 percent, throttle 1e-4. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hqkit/dynamics.h"
#include "hqkit/core/util.h"
#include "hqkit/linear/linearize.h"

#define DEG (M_PI / 180.0)

/* Outputs: a state (code = its index in the evaluation layout's rigid block) or a derived
 * output of the dynamics' table (code = -1 - its hq_output). */
#define DERIVED_CODE(k) (-1 - (int)(k))

struct hq_linearizer {
  const hq_model *model;
  int ac_nx, ac_nu;
  hq_model mcopy;       /* effector inputs: model with first-order effectors */
  hq_effector *eff;
  int effector_mode, bypass, steady;
  int nxs, nxe;         /* states of the evaluation layout; plus effector slots */
  int map[HQ_AC_MAX_STATES];            /* evaluation state -> aircraft state */
  int eng_state[HQ_AC_MAX_ENGINES], eff_state[HQ_AC_MAX_EFFECTORS];
  size_t n, m, p, nz, nf;
  size_t *cols;         /* n + m: z index of each column */
  int *out_code;        /* p */
  double *u_scale;      /* m: 1 or pi/180 */
  double *step_fixed;   /* n + m: override (SI) or 0 */
  const char **col_unit;/* n + m: SI unit of each column's variable (static strings) */
  double step_scale;
  hq_jac_options jac;
  double *steps, *z0, *J, *Jerr, *f0, *xdot_full;
  hq_jacobian_workspace *jw;
  hq_jac_column *info;
  hq_statespace *ss;
  double *Aerr, *Berr, *Cerr, *Derr, *x0, *u0, *xdot0, *y0;
  double *numbers;      /* the block that u_scale ... y0 are carved from */
  hq_linearization res;
  hq_aircraft acw;      /* evaluation aircraft, set per eval */
  long nevals;
};

double hq_linearize_default_step(const char *unit, double v)
{
  double a = fabs(v);
  if (!unit) unit = "";
  if (strcmp(unit, "m/s") == 0) return 1e-5 * fmax(a, 10.0);
  if (strcmp(unit, "rad") == 0 || strcmp(unit, "rad/s") == 0) return 1e-4 * fmax(a, 1.0);
  if (strcmp(unit, "m") == 0) return 1e-5 * fmax(a, 1000.0);
  if (strcmp(unit, "percent") == 0) return 1e-5 * fmax(a, 100.0);
  if (unit[0] == '\0') return 1e-4 * fmax(a, 1.0);
  return 1e-5 * fmax(a, 1.0);
}

void hq_linearizer_free(hq_linearizer *L)
{
  if (!L) return;
  free(L->eff);
  free(L->numbers);
  free(L->cols);
  free(L->out_code);
  free(L->col_unit);
  free(L->info);
  hq_jacobian_free(L->jw);
  hq_statespace_free(L->ss);
  free(L);
}



/* the evaluation aircraft: ac with the linearizer's layout */
static void make_eval_aircraft(const hq_linearizer *L, const hq_aircraft *ac, hq_aircraft *acw)
{
  *acw = *ac;
  if (L->effector_mode) acw->model = &L->mcopy;
  memcpy(acw->engine_state, L->eng_state, sizeof acw->engine_state);
  memcpy(acw->effector_state, L->eff_state, sizeof acw->effector_state);
  acw->nx = L->nxe;
}

static hq_status build_layout(hq_linearizer *L, const hq_aircraft *ac, hq_diag *d)
{
  const hq_model *m = ac->model;
  int nx = HQ_X_NRIGID;
  for (int i = 0; i < HQ_X_NRIGID; i++) L->map[i] = i;
  for (int e = 0; e < HQ_AC_MAX_ENGINES; e++) L->eng_state[e] = -1;
  for (int k = 0; k < HQ_AC_MAX_EFFECTORS; k++) L->eff_state[k] = -1;
  for (int e = 0; e < m->nengines; e++)
    if (ac->engine_state[e] >= 0 && !L->steady) {
      L->eng_state[e] = nx;
      L->map[nx++] = ac->engine_state[e];
    }
  for (int k = 0; k < m->neffectors; k++)
    if (ac->effector_state[k] >= 0 && !L->bypass) {
      L->eff_state[k] = nx;
      L->map[nx++] = ac->effector_state[k];
      if (m->effectors[k].order == HQ_ACT_SECOND_ORDER) L->map[nx++] = ac->effector_state[k] + 1;
    }
  L->nxs = nx;
  if (L->effector_mode) {
    L->eff = hq_zalloc((size_t)m->neffectors, sizeof *L->eff);
    if (!L->eff) return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "linearize: out of memory");
    L->mcopy = *m;
    for (int k = 0; k < m->neffectors; k++) {
      L->eff[k] = m->effectors[k];
      L->eff[k].order = HQ_ACT_FIRST_ORDER; /* deflection = its slot; the slot's rate is not used */
      L->eff[k].tau = 1.0;
      L->eff[k].rate_max = 0;
      L->eff_state[k] = nx++;
    }
    L->mcopy.effectors = L->eff;
  }
  L->nxe = nx;
  return HQ_OK;
}

/* names of the evaluation states and inputs */
typedef struct {
  char name[HQ_NAME_MAX + 16]; /* as the model spells it; hq_statespace_set_name checks the length */
  const char *unit;
  size_t z;      /* index in z */
  int cls;       /* hq_ss_class */
  int group;     /* states: 0 rigid, 1 engine, 2 actuator */
} cand;

static int find_cand(const cand *c, int n, const char *name)
{
  for (int i = 0; i < n; i++)
    if (strcmp(c[i].name, name) == 0) return i;
  return -1;
}

static hq_status pick(const cand *c, int nc, const char *const *names, size_t count, const char *what, int *sel,
                      size_t *nsel, hq_diag *d)
{
  *nsel = 0;
  for (size_t i = 0; i < count; i++) {
    if (!names[i]) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: %s name %zu is NULL", what, i);
    int k = find_cand(c, nc, names[i]);
    if (k < 0) {
      char list[600] = "";
      size_t len = 0;
      for (int j = 0; j < nc && len + HQ_NAME_MAX + 19 < sizeof list; j++)
        len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", j ? ", " : "", c[j].name);
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: no %s named '%s' (there are: %s)", what, names[i], list);
    }
    for (size_t j = 0; j < *nsel; j++)
      if (sel[j] == k) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: %s '%s' listed twice", what, names[i]);
    sel[(*nsel)++] = k;
  }
  return HQ_OK;
}

static int keep_state_in_partition(const cand *c, hq_lin_partition part)
{
  if (c->group == 1) return part == HQ_LIN_LONGITUDINAL;
  if (c->group == 2)
    return part == HQ_LIN_LONGITUDINAL ? c->cls != HQ_SC_LATERAL_CONTROL
                                       : c->cls != HQ_SC_PITCH_CONTROL && c->cls != HQ_SC_ENGINE;
  return 0;
}

static int keep_input_in_partition(int cls, hq_lin_partition part)
{
  if (part == HQ_LIN_LONGITUDINAL) return cls != HQ_SC_LATERAL_CONTROL;
  return cls != HQ_SC_PITCH_CONTROL && cls != HQ_SC_ENGINE;
}

static hq_status check_options(const hq_aircraft *ac, const hq_linearize_options *opt, hq_diag *d)
{
  if (!ac || !ac->model) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: no aircraft");
  if (opt->partition < HQ_LIN_FULL || opt->partition > HQ_LIN_LATERAL ||
      (opt->input_kind != HQ_LIN_PILOT_INPUTS && opt->input_kind != HQ_LIN_EFFECTOR_INPUTS))
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: unknown partition or input kind");
  if (opt->states && opt->n_states == 0) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: an empty list of states");
  if ((opt->n_steps && (!opt->step_names || !opt->step_values)) || (opt->n_outputs && !opt->outputs) ||
      (opt->n_inputs && !opt->inputs))
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: a name list with a count but no array");
  return HQ_OK;
}

/* What the columns are chosen from (set-up only): the states of the evaluation layout and
 * the inputs, with the selection made from them. */
typedef struct {
  cand *sc, *ic;
  int ncs, nci;
  int *sel_x, *sel_u;
} lin_candidates;

static void candidates_free(lin_candidates *c)
{
  free(c->sc);
  free(c->ic);
  free(c->sel_x);
  free(c->sel_u);
}

static hq_status list_candidates(const hq_linearizer *L, const hq_aircraft *ac, const hq_linearize_options *opt,
                                 lin_candidates *c, hq_diag *d)
{
  const hq_model *m = ac->model;
  hq_aircraft tmpl;
  make_eval_aircraft(L, ac, &tmpl);
  tmpl.model = m; /* names from the real model */
  c->ncs = L->nxs;
  c->nci = 0;
  c->sc = hq_zalloc((size_t)c->ncs, sizeof *c->sc);
  c->ic = hq_zalloc((size_t)(m->neffectors + m->ninputs), sizeof *c->ic);
  c->sel_x = hq_zalloc((size_t)c->ncs + opt->n_states, sizeof *c->sel_x);
  c->sel_u = hq_zalloc((size_t)(m->neffectors + m->ninputs) + opt->n_inputs, sizeof *c->sel_u);
  if (!c->sc || !c->ic || !c->sel_x || !c->sel_u) return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "linearize: out of memory");
  for (int i = 0; i < c->ncs; i++) {
    cand *s = &c->sc[i];
    hq_aircraft_state_name(&tmpl, i, s->name, sizeof s->name, &s->unit);
    s->z = (size_t)i;
    s->group = 0;
    for (int e = 0; e < m->nengines; e++)
      if (L->eng_state[e] == i) s->group = 1;
    if (i >= HQ_X_NRIGID && s->group == 0) s->group = 2;
    s->cls = (int)hq_statespace_class(s->name);
  }
  if (L->effector_mode)
    for (int k = 0; k < m->neffectors; k++, c->nci++) {
      snprintf(c->ic[c->nci].name, sizeof c->ic[c->nci].name, "%s", m->effectors[k].name);
      c->ic[c->nci].unit = "rad";
      c->ic[c->nci].z = (size_t)L->eff_state[k];
    }
  for (int i = 0; i < m->ninputs; i++) {
    if (L->effector_mode && !m->inputs[i].is_throttle) continue;
    cand *in = &c->ic[c->nci++];
    hq_aircraft_input_name(ac, i, in->name, sizeof in->name, &in->unit);
    in->z = (size_t)(L->nxe + i);
  }
  for (int i = 0; i < c->nci; i++) c->ic[i].cls = (int)hq_statespace_class(c->ic[i].name);
  return HQ_OK;
}

/* The states and inputs linearized: named, or a partition's. */
static hq_status select_columns(const hq_linearize_options *opt, lin_candidates *c, size_t *n, size_t *mm, hq_diag *d)
{
  hq_status st;
  *n = *mm = 0;
  if (opt->states) {
    if ((st = pick(c->sc, c->ncs, opt->states, opt->n_states, "state", c->sel_x, n, d))) return st;
  } else if (opt->partition == HQ_LIN_FULL) {
    for (int i = 0; i < c->ncs; i++) c->sel_x[(*n)++] = i;
  } else {
    static const char *const lon[] = {"VT", "alpha", "theta", "q"}, *const lat[] = {"beta", "phi", "p", "r"};
    const char *const *core = opt->partition == HQ_LIN_LONGITUDINAL ? lon : lat;
    const char *posname = opt->partition == HQ_LIN_LONGITUDINAL ? "altitude" : "psi";
    for (int j = 0; j < 4; j++) c->sel_x[(*n)++] = find_cand(c->sc, c->ncs, core[j]);
    if (opt->add_position) c->sel_x[(*n)++] = find_cand(c->sc, c->ncs, posname);
    for (int i = HQ_X_NRIGID; i < c->ncs; i++)
      if (keep_state_in_partition(&c->sc[i], opt->partition)) c->sel_x[(*n)++] = i;
  }
  if (opt->inputs) {
    if ((st = pick(c->ic, c->nci, opt->inputs, opt->n_inputs, "input", c->sel_u, mm, d))) return st;
  } else {
    for (int i = 0; i < c->nci; i++)
      if (opt->states || opt->partition == HQ_LIN_FULL || keep_input_in_partition(c->ic[i].cls, opt->partition))
        c->sel_u[(*mm)++] = i;
  }
  return HQ_OK;
}

/* Every array of the evaluation, sized for n states, m inputs and p outputs: the numbers in
 * one block (carved below), the rest each its own. */
static hq_status alloc_workspace(hq_linearizer *L, size_t n, size_t mm, size_t p, hq_diag *d)
{
  size_t nc = n + mm;
  L->n = n;
  L->m = mm;
  L->p = p;
  L->nf = n + p;
  const size_t len[] = {mm, nc, nc, L->nz, L->nf * nc, L->nf * nc, L->nf, (size_t)L->nxe,
                        n * n, n * mm, p * n, p * mm, n, mm, n, p};
  double **dst[] = {&L->u_scale, &L->step_fixed, &L->steps, &L->z0, &L->J, &L->Jerr, &L->f0, &L->xdot_full,
                    &L->Aerr, &L->Berr, &L->Cerr, &L->Derr, &L->x0, &L->u0, &L->xdot0, &L->y0};
  size_t total = 0;
  for (size_t i = 0; i < sizeof len / sizeof len[0]; i++) total += len[i];
  L->numbers = hq_zalloc(total, sizeof *L->numbers);
  L->cols = hq_zalloc(nc, sizeof *L->cols);
  L->out_code = hq_zalloc(p, sizeof *L->out_code);
  L->col_unit = hq_zalloc(nc, sizeof *L->col_unit);
  L->info = hq_zalloc(nc, sizeof *L->info);
  L->ss = hq_statespace_alloc(n, mm, p);
  L->jw = hq_jacobian_alloc(L->nz, L->nf);
  if (!L->numbers || !L->cols || !L->out_code || !L->col_unit || !L->info || !L->ss || !L->jw)
    return hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "linearize: out of memory");
  double *next = L->numbers;
  for (size_t i = 0; i < sizeof len / sizeof len[0]; i++) {
    *dst[i] = next;
    next += len[i];
  }
  return HQ_OK;
}

/* The selected states and inputs as columns: their place in z, unit and name. */
static hq_status name_columns(hq_linearizer *L, const hq_linearize_options *opt, const lin_candidates *c, hq_diag *d)
{
  hq_status st;
  size_t n = L->n;
  for (size_t i = 0; i < n; i++) {
    const cand *s = &c->sc[c->sel_x[i]];
    L->cols[i] = s->z;
    L->col_unit[i] = s->unit;
    if ((st = hq_statespace_set_name(L->ss, HQ_SS_STATE, i, s->name, s->unit, d))) return st;
  }
  for (size_t j = 0; j < L->m; j++) {
    const cand *in = &c->ic[c->sel_u[j]];
    L->cols[n + j] = in->z;
    L->col_unit[n + j] = in->unit;
    int deg = opt->per_degree && strcmp(in->unit, "rad") == 0;
    L->u_scale[j] = deg ? DEG : 1.0;
    if ((st = hq_statespace_set_name(L->ss, HQ_SS_INPUT, j, in->name, deg ? "deg" : in->unit, d))) return st;
  }
  return HQ_OK;
}

/* Each output: a derived output of the dynamics' table, or a state. */
static hq_status resolve_outputs(hq_linearizer *L, const hq_linearize_options *opt, const lin_candidates *c, hq_diag *d)
{
  for (size_t o = 0; o < L->p; o++) {
    const char *name = opt->outputs[o];
    if (!name) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: output name %zu is NULL", o);
    int k = hq_output_find(name);
    const char *unit;
    hq_status st;
    if (k >= 0) {
      L->out_code[o] = DERIVED_CODE(k);
      unit = hq_output_unit((hq_output)k);
    } else if ((k = find_cand(c->sc, c->ncs, name)) >= 0) {
      L->out_code[o] = k;
      unit = c->sc[k].unit;
    } else {
      char list[256];
      hq_output_list(list, sizeof list);
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: no output named '%s' (outputs: %s, or a state name)", name,
                         list);
    }
    if ((st = hq_statespace_set_name(L->ss, HQ_SS_OUTPUT, o, name, unit, d))) return st;
    for (size_t q = 0; q < o; q++)
      if (strcmp(opt->outputs[q], name) == 0)
        return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: output '%s' listed twice", name);
  }
  return HQ_OK;
}

/* Steps given for some states or inputs, instead of the default of their unit. */
static hq_status resolve_steps(hq_linearizer *L, const hq_linearize_options *opt, hq_diag *d)
{
  for (size_t s = 0; s < opt->n_steps; s++) {
    const char *name = opt->step_names[s];
    double v = opt->step_values[s];
    long k = name ? hq_statespace_find(L->ss, HQ_SS_STATE, name) : -1;
    long j = name && k < 0 ? hq_statespace_find(L->ss, HQ_SS_INPUT, name) : -1;
    if (k < 0 && j < 0)
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: step for '%s', which is no selected state or input",
                         name ? name : "(null)");
    if (!(v > 0) || !isfinite(v))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: step for '%s' must be positive and finite", name);
    L->step_fixed[k >= 0 ? (size_t)k : L->n + (size_t)j] = v;
  }
  L->step_scale = opt->step_scale > 0 ? opt->step_scale : 1.0;
  L->jac = opt->jac;
  return HQ_OK;
}

/* The result points into the linearizer's arrays. */
static void wire_result(hq_linearizer *L)
{
  L->res.ss = L->ss;
  L->res.A_err = L->Aerr;
  L->res.B_err = L->Berr;
  L->res.C_err = L->Cerr;
  L->res.D_err = L->Derr;
  L->res.x_col = L->info;
  L->res.u_col = L->info + L->n;
  L->res.x0 = L->x0;
  L->res.u0 = L->u0;
  L->res.xdot0 = L->xdot0;
  L->res.y0 = L->y0;
}

hq_linearizer *hq_linearizer_alloc(const hq_aircraft *ac, const hq_linearize_options *opt, hq_diag *d)
{
  static const hq_linearize_options defaults;
  if (!opt) opt = &defaults;
  if (check_options(ac, opt, d)) return NULL;
  hq_linearizer *L = calloc(1, sizeof *L);
  if (!L) { hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "linearize: out of memory"); return NULL; }
  const hq_model *m = ac->model;
  L->model = m;
  L->ac_nx = ac->nx;
  L->ac_nu = ac->nu;
  L->effector_mode = opt->input_kind == HQ_LIN_EFFECTOR_INPUTS;
  L->bypass = opt->bypass_actuators || L->effector_mode;
  L->steady = opt->steady_engines;
  lin_candidates c = {0};
  size_t n, mm;
  hq_status s;
  if ((s = build_layout(L, ac, d)) || (s = list_candidates(L, ac, opt, &c, d)) ||
      (s = select_columns(opt, &c, &n, &mm, d)))
    goto fail;
  L->nz = (size_t)L->nxe + (size_t)m->ninputs;
  if ((s = alloc_workspace(L, n, mm, opt->outputs ? opt->n_outputs : 0, d)) || (s = name_columns(L, opt, &c, d)) ||
      (s = resolve_outputs(L, opt, &c, d)) || (s = resolve_steps(L, opt, d)))
    goto fail;
  wire_result(L);
  candidates_free(&c);
  return L;
fail:
  candidates_free(&c);
  hq_linearizer_free(L);
  return NULL;
}

static double output_value(const hq_aircraft *ac, int code, const hq_outputs *y, const double *x)
{
  return code < 0 ? hq_output_value(ac, (hq_output)(-1 - code), y) : x[code];
}

/* z = [evaluation x | pilot u] -> f = [selected x' | outputs] */
static hq_status lin_fn(void *ctx, const double *z, double *f, unsigned *flags)
{
  hq_linearizer *L = ctx;
  hq_outputs y;
  L->nevals++;
  hq_status s = hq_dynamics_eval(&L->acw, z, z + L->nxe, L->xdot_full, &y);
  if (s) return s;
  if (y.range_flags) *flags |= HQ_JAC_OUT_OF_RANGE;
  for (size_t i = 0; i < L->n; i++) f[i] = L->xdot_full[L->cols[i]];
  for (size_t o = 0; o < L->p; o++) f[L->n + o] = output_value(&L->acw, L->out_code[o], &y, z);
  return HQ_OK;
}

hq_status hq_linearizer_eval(hq_linearizer *L, const hq_aircraft *ac, const double *x0, const double *u0, hq_diag *d)
{
  if (!L || !ac || !x0 || !u0) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: NULL argument");
  if (ac->model != L->model || ac->nx != L->ac_nx || ac->nu != L->ac_nu)
    return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: the aircraft is not built on the linearizer's model");
  L->nevals = 0;
  make_eval_aircraft(L, ac, &L->acw);
  for (int i = 0; i < L->nxs; i++) L->z0[i] = x0[L->map[i]];
  for (int i = 0; i < ac->nu; i++) L->z0[L->nxe + i] = u0[i];
  for (size_t i = 0; i < L->nz; i++)
    if (!isfinite(L->z0[i]))
      return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: operating point value %zu is not finite", i);
  if (L->effector_mode) { /* deflections = commands at u0, from one bypassed evaluation */
    hq_aircraft acb = L->acw;
    acb.model = ac->model;
    for (int k = 0; k < HQ_AC_MAX_EFFECTORS; k++) acb.effector_state[k] = -1;
    acb.nx = L->nxs;
    hq_outputs y;
    L->nevals++;
    hq_status s = hq_dynamics_eval(&acb, L->z0, L->z0 + L->nxe, L->xdot_full, &y);
    if (s) return hq_diag_set(d, s, NULL, 0, 0, "linearize: the model cannot be evaluated at the operating point (%s)",
                              hq_status_name(s));
    for (int k = 0; k < ac->model->neffectors; k++) L->z0[L->eff_state[k]] = y.deflection[k];
  }
  size_t n = L->n, m = L->m, p = L->p, nc = n + m;
  for (size_t k = 0; k < nc; k++)
    L->steps[k] = L->step_fixed[k] > 0 ? L->step_fixed[k]
                                       : L->step_scale * hq_linearize_default_step(L->col_unit[k], L->z0[L->cols[k]]);
  hq_status s = hq_jacobian_eval(L->jw, lin_fn, L, L->nz, L->z0, L->cols, nc, L->steps, &L->jac, L->nf, L->J,
                                 L->Jerr, L->info, L->f0, d);
  L->res.evaluations = L->nevals;
  if (s) return s;
  hq_statespace *ss = L->ss;
  size_t bad = 0;
  for (size_t k = 0; k < nc; k++)
    if (L->info[k].flags & (HQ_JAC_INACCURATE | HQ_JAC_KINK)) bad++;
  L->res.n_unreliable = bad;
  for (size_t i = 0; i < L->nf; i++) {
    for (size_t k = 0; k < nc; k++) {
      double v = L->J[i * nc + k], e = L->Jerr[i * nc + k];
      if (k >= n) {
        v *= L->u_scale[k - n];
        e *= L->u_scale[k - n];
      }
      if (i < n && k < n) { ss->A[i * n + k] = v; L->Aerr[i * n + k] = e; }
      else if (i < n) { ss->B[i * m + k - n] = v; L->Berr[i * m + k - n] = e; }
      else if (k < n) { ss->C[(i - n) * n + k] = v; L->Cerr[(i - n) * n + k] = e; }
      else { ss->D[(i - n) * m + k - n] = v; L->Derr[(i - n) * m + k - n] = e; }
    }
  }
  for (size_t i = 0; i < n; i++) {
    L->x0[i] = L->z0[L->cols[i]];
    L->xdot0[i] = L->f0[i];
  }
  for (size_t j = 0; j < m; j++) L->u0[j] = L->z0[L->cols[n + j]];
  for (size_t o = 0; o < p; o++) L->y0[o] = L->f0[n + o];
  return HQ_OK;
}

const hq_linearization *hq_linearizer_result(const hq_linearizer *L) { return L ? &L->res : NULL; }

hq_status hq_linearize(const hq_aircraft *ac, const double *x0, const double *u0, const hq_linearize_options *opt,
                       hq_statespace **out, hq_diag *d)
{
  hq_diag local;
  if (!d) d = &local;
  if (!out) return hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "linearize: NULL output");
  *out = NULL;
  hq_linearizer *L = hq_linearizer_alloc(ac, opt, d);
  if (!L) return d->status;
  hq_status s = hq_linearizer_eval(L, ac, x0, u0, d);
  if (!s) s = hq_statespace_select(L->ss, NULL, 0, NULL, 0, NULL, 0, out, d);
  hq_linearizer_free(L);
  return s;
}
