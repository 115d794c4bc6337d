/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The analysis keys of the sizing manoeuvres: `manoeuvres:` (the library's manoeuvres by name,
 * each with the controls whose minimum authority is searched and, optionally, the conditions it
 * is flown at) and `manoeuvre_settings:` (the pilot's inputs and gains, the step, the settling
 * time, the failed engine, the search's largest factor and tolerance). Every value is checked
 * here against the model and the conditions, with file:line:column (analyses/README.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis_internal.h"

/* Pilot inputs per axis: `inputs: {roll: aileron, yaw: rudder, pitch: elevator, thrust: throttle}`. */
static hq_status read_inputs(const hq_yread *r, const hq_model *m, hq_ynode *n, hq_manoeuvre_settings *s)
{
  hq_status st = hq_yread_expect(r, n, HQ_YNODE_MAPPING, "manoeuvre_settings: inputs");
  if (st) return st;
  static const char *const keys[] = {"roll", "yaw", "pitch", "thrust", NULL};
  char *dst[] = {s->roll, s->yaw, s->pitch, s->thrust};
  for (int k = 0; keys[k]; k++) {
    hq_ynode *v = hq_ynode_get(n, keys[k]);
    if (!v) continue;
    if ((st = hq_yread_key_name(r, n, keys[k], 0, dst[k], HQ_NAME_MAX))) return st;
    if (hq_model_input(m, dst[k]) < 0)
      return hq_ynode_error(r->doc, v, r->d, "inputs: the model '%s' has no input '%s'", m->name, dst[k]);
  }
  return hq_ynode_check_keys(r->doc, n, "manoeuvre_settings: inputs", keys, r->d);
}

/* A gain: a quantity of its dimension that carries its unit even where the dimension is none
 * (5000 deg/rad): a bare 5000 would silently be read as rad per rad, 57 times the method's. */
static hq_status read_gain(const hq_yread *r, hq_ynode *m, const char *key, hq_dim dim, const char *example, double *v)
{
  hq_ynode *n = hq_ynode_get(m, key);
  if (!n) return HQ_OK;
  hq_status st = hq_yread_scalar(r, n, key);
  if (st) return st;
  char *end;
  strtod(n->text, &end);
  while (*end == ' ') end++;
  if (end == n->text || !*end)
    return hq_ynode_error(r->doc, n, r->d, "%s: a gain needs its unit (e.g. %s)", key, example);
  if ((st = hq_yread_quantity(r, n, dim, v))) return st;
  if (!(*v >= 0)) return hq_ynode_error(r->doc, n, r->d, "%s: a gain must not be negative (the loop's sign is found from the model)", key);
  return HQ_OK;
}

/* A bank or sideslip gain in either form (hq_pilot_gain_parse), its form in *form (1 the method's, 2 per
 * the input's effect; untouched when absent). */
static hq_status read_loop_gain(const hq_yread *r, hq_ynode *m, const char *key, int rate, double *v, int *form)
{
  hq_ynode *n = hq_ynode_get(m, key);
  if (!n) return HQ_OK;
  hq_status st = hq_yread_scalar(r, n, key);
  if (st) return st;
  char err[300];
  int pe;
  if (hq_pilot_gain_parse(n->text, rate, v, &pe, err, sizeof err)) {
    if (strcmp(err, "missing unit") == 0) snprintf(err, sizeof err, "a gain needs its unit");
    else if (!strstr(err, "negative")) { /* not a gain of either form: the method's form's complaint, at the unit */
      hq_status q = hq_yread_quantity(r, n, rate ? HQ_DIM_TIME : HQ_DIM_NONE, v);
      if (q) return q;
    }
    return hq_ynode_error(r->doc, n, r->d, "%s: %s (a gain with its unit, e.g. %s, or per the input's effect %s)", key, err,
                          rate ? "1000 deg*s/rad" : "5000 deg/rad", rate ? "4 1/s" : "9 1/s^2");
  }
  *form = pe ? 2 : 1;
  return HQ_OK;
}

/* `gains:` of manoeuvre_settings, or of one manoeuvre (what, for the messages) over s. */
static hq_status read_gains(const hq_yread *r, hq_ynode *n, const char *what, hq_manoeuvre_settings *s)
{
  char ctx[96];
  snprintf(ctx, sizeof ctx, "%s: gains", what);
  hq_status st = hq_yread_expect(r, n, HQ_YNODE_MAPPING, ctx);
  if (st) return st;
  const hq_dim per_speed = {-1, 0, 1, 0, 0}, per_accel = {-1, 0, 2, 0, 0}, per_length = {-1, 0, 0, 0, 0};
  int form[4] = {0, 0, 0, 0};
  if ((st = read_loop_gain(r, n, "kp_bank", 0, &s->gains.kp_bank, &form[0])) ||
      (st = read_loop_gain(r, n, "kd_bank", 1, &s->gains.kd_bank, &form[1])) ||
      (st = read_loop_gain(r, n, "kp_sideslip", 0, &s->gains.kp_sideslip, &form[2])) ||
      (st = read_loop_gain(r, n, "kd_sideslip", 1, &s->gains.kd_sideslip, &form[3])) ||
      (st = read_gain(r, n, "kp_path", HQ_DIM_FREQUENCY, "2 1/s", &s->kp_path)) ||
      (st = read_gain(r, n, "kd_path", HQ_DIM_NONE, "0.5 deg/deg", &s->kd_path)) ||
      (st = read_gain(r, n, "kp_speed", per_speed, "0.1 s/m", &s->kp_speed)) ||
      (st = read_gain(r, n, "kd_speed", per_accel, "0.2 s^2/m", &s->kd_speed)) ||
      (st = read_gain(r, n, "ki_speed", per_length, "0.02 1/m", &s->ki_speed)) ||
      (st = read_gain(r, n, "kp_pitch", HQ_DIM_FREQUENCY, "6 1/s", &s->kp_pitch)) ||
      (st = read_gain(r, n, "ki_pitch", ((hq_dim){0, 0, -2, 0, 0}), "4 1/s^2", &s->ki_pitch)) ||
      (st = read_gain(r, n, "heading", HQ_DIM_NONE, "2 deg/deg", &s->heading_gain)))
    return st;
  /* a loop's kp and kd in one form; one given alone takes the other's from what it is over */
  static const char *const loop[2] = {"bank", "sideslip"};
  int *per_effect[2] = {&s->gains.bank_per_effect, &s->gains.sideslip_per_effect};
  for (int k = 0; k < 2; k++) {
    int f0 = *per_effect[k] ? 2 : 1, fp = form[2 * k] ? form[2 * k] : f0, fd = form[2 * k + 1] ? form[2 * k + 1] : f0;
    if (fp != fd) {
      char key[16];
      snprintf(key, sizeof key, "k%c_%s", form[2 * k] ? 'p' : 'd', loop[k]);
      return hq_ynode_error(r->doc, hq_ynode_get(n, key), r->d, "%s: kp_%s and kd_%s in one form: both the input per error "
                            "(deg/rad, deg*s/rad) or both per the input's effect (1/s^2, 1/s)%s", key, loop[k], loop[k],
                            form[2 * k] && form[2 * k + 1] ? "" : "; give both");
    }
    *per_effect[k] = fp == 2;
  }
  static const char *const keys[] = {"kp_bank", "kd_bank", "kp_sideslip", "kd_sideslip", "kp_path", "kd_path",
                                     "kp_speed", "kd_speed", "ki_speed", "kp_pitch", "ki_pitch", "heading", NULL};
  return hq_ynode_check_keys(r->doc, n, ctx, keys, r->d);
}

static hq_status read_authority_options(const hq_yread *r, hq_ynode *n, hq_authority_options *o)
{
  hq_status st = hq_yread_expect(r, n, HQ_YNODE_MAPPING, "manoeuvre_settings: authority");
  if (st) return st;
  hq_ynode *x;
  if ((x = hq_ynode_get(n, "k_max"))) {
    if ((st = hq_yread_quantity(r, x, HQ_DIM_NONE, &o->k_max))) return st;
    if (!(o->k_max >= 1) || !isfinite(o->k_max))
      return hq_ynode_error(r->doc, x, r->d, "k_max: the largest factor tried must be at least 1");
  }
  if ((x = hq_ynode_get(n, "tolerance"))) {
    if ((st = hq_yread_quantity(r, x, HQ_DIM_NONE, &o->tol))) return st;
    if (!(o->tol > 0 && o->tol < 1))
      return hq_ynode_error(r->doc, x, r->d, "tolerance: the bisection's relative bracket must be in (0, 1), got %g", o->tol);
  }
  static const char *const keys[] = {"k_max", "tolerance", NULL};
  return hq_ynode_check_keys(r->doc, n, "manoeuvre_settings: authority", keys, r->d);
}

static hq_status read_settings(const hq_yread *r, hq_analysis *a, hq_ynode *n)
{
  hq_manoeuvre_settings *s = &a->manoeuvre_settings;
  const hq_model *m = a->model;
  hq_status st = hq_yread_expect(r, n, HQ_YNODE_MAPPING, "manoeuvre_settings");
  if (st) return st;
  hq_ynode *x;
  if ((x = hq_ynode_get(n, "inputs")) && (st = read_inputs(r, m, x, s))) return st;
  if ((x = hq_ynode_get(n, "gains")) && (st = read_gains(r, x, "manoeuvre_settings", s))) return st;
  if ((x = hq_ynode_get(n, "authority")) && (st = read_authority_options(r, x, &a->authority))) return st;
  if ((x = hq_ynode_get(n, "dt"))) {
    if ((st = hq_yread_quantity(r, x, HQ_DIM_TIME, &s->dt))) return st;
    if (!(s->dt > 0 && s->dt <= 0.1)) return hq_ynode_error(r->doc, x, r->d, "dt: the step must be in (0, 0.1 s]");
  }
  if ((x = hq_ynode_get(n, "settle"))) {
    if ((st = hq_yread_quantity(r, x, HQ_DIM_TIME, &s->settle))) return st;
    if (!(s->settle > 0)) return hq_ynode_error(r->doc, x, r->d, "settle: the steady manoeuvres' duration must be positive");
  }
  if ((x = hq_ynode_get(n, "failed_engine"))) {
    double e;
    if ((st = hq_yread_quantity(r, x, HQ_DIM_NONE, &e))) return st;
    if (e != floor(e) || e < 1 || e > m->nengines)
      return hq_ynode_error(r->doc, x, r->d, "failed_engine: an engine number from 1 to %d", m->nengines);
    s->failed_engine = (int)e - 1;
  }
  if ((x = hq_ynode_get(n, "drag_rudder"))) { /* {input: NAME, deflection: ANGLE} */
    if ((st = hq_yread_expect(r, x, HQ_YNODE_MAPPING, "drag_rudder")) ||
        (st = hq_yread_key_name(r, x, "input", 1, s->drag_rudder, sizeof s->drag_rudder)) ||
        (st = hq_yread_key_quantity(r, x, "deflection", HQ_DIM_ANGLE, 1, &s->drag_rudder_deflection)))
      return st;
    if (hq_model_input(m, s->drag_rudder) < 0)
      return hq_ynode_error(r->doc, hq_ynode_get(x, "input"), r->d, "drag_rudder: the model has no input '%s'",
                            s->drag_rudder);
    if (!(s->drag_rudder_deflection > 0 && s->drag_rudder_deflection < M_PI / 2))
      return hq_ynode_error(r->doc, hq_ynode_get(x, "deflection"), r->d, "drag_rudder: deflection must be above 0 and "
                            "below 90 deg");
    static const char *const dkeys[] = {"input", "deflection", NULL};
    if ((st = hq_ynode_check_keys(r->doc, x, "drag_rudder", dkeys, r->d))) return st;
  }
  static const char *const keys[] = {"inputs", "gains", "authority", "dt", "settle", "failed_engine", "drag_rudder", NULL};
  return hq_ynode_check_keys(r->doc, n, "manoeuvre_settings", keys, r->d);
}

/* A control an authority search can scale: an effector, or a pilot input that drives one. */
static int is_control(const hq_aircraft *ac, const char *name)
{
  const hq_model *m = ac->model;
  if (hq_model_effector(m, name) >= 0) return 1;
  int in = hq_model_input(m, name);
  if (in < 0) return 0;
  double G[HQ_AC_MAX_EFFECTORS][HQ_AC_MAX_INPUTS];
  hq_control_gains(ac, G);
  for (int k = 0; k < m->neffectors; k++)
    if (G[k][in] != 0) return 1;
  return 0;
}

static hq_status read_controls(const hq_yread *r, const hq_aircraft *ac, hq_ynode *n, hq_analysis_manoeuvre *e)
{
  hq_status st = hq_yread_expect(r, n, HQ_YNODE_SEQUENCE, "authority");
  if (st) return st;
  if (n->n > HQ_ANALYSIS_MAX_CONTROLS) return hq_ynode_error(r->doc, n, r->d, "authority: at most %d controls", HQ_ANALYSIS_MAX_CONTROLS);
  for (int i = 0; i < n->n; i++) {
    hq_ynode *c = n->items[i];
    if ((st = hq_yread_scalar(r, c, "authority"))) return st;
    if (strlen(c->text) >= HQ_NAME_MAX || !is_control(ac, c->text))
      return hq_ynode_error(r->doc, c, r->d, "authority: the model '%s' has no effector or surface input '%s'", ac->model->name,
                            c->text);
    for (int k = 0; k < e->ncontrols; k++)
      if (strcmp(e->control[k], c->text) == 0) return hq_ynode_error(r->doc, c, r->d, "authority: '%s' is listed twice", c->text);
    snprintf(e->control[e->ncontrols++], HQ_NAME_MAX, "%s", c->text);
  }
  return HQ_OK;
}

static hq_status read_conditions(const hq_yread *r, const hq_analysis *a, hq_ynode *n, hq_analysis_manoeuvre *e)
{
  hq_status st = hq_yread_expect(r, n, HQ_YNODE_SEQUENCE, "conditions");
  if (st) return st;
  if (n->n == 0 || n->n > HQ_ANALYSIS_MAX_LIST)
    return hq_ynode_error(r->doc, n, r->d, "conditions: 1 to %d condition names", HQ_ANALYSIS_MAX_LIST);
  for (int i = 0; i < n->n; i++) {
    hq_ynode *c = n->items[i];
    if ((st = hq_yread_scalar(r, c, "conditions"))) return st;
    int k = 0;
    while (k < a->nconditions && strcmp(a->conditions[k].label, c->text) != 0) k++;
    if (k == a->nconditions) return hq_ynode_error(r->doc, c, r->d, "conditions: the study has no condition '%s'", c->text);
    for (int j = 0; j < e->nconditions; j++)
      if (e->conditions[j] == k) return hq_ynode_error(r->doc, c, r->d, "conditions: '%s' is listed twice", c->text);
    e->conditions[e->nconditions++] = k;
  }
  return HQ_OK;
}

static hq_status read_entry(const hq_yread *r, const hq_analysis *a, const hq_aircraft *ac, hq_ynode *n,
                            hq_analysis_manoeuvre *e)
{
  hq_status st;
  memset(e, 0, sizeof *e);
  e->settings = a->manoeuvre_settings;
  e->line = n->line;
  e->column = n->column;
  hq_ynode *nm = n;
  if (n->kind == HQ_YNODE_MAPPING) {
    if ((st = hq_yread_require(r, n, "name", "manoeuvre", &nm))) return st;
  }
  if ((st = hq_yread_scalar(r, nm, "manoeuvre"))) return st;
  if (!(e->type = hq_manoeuvre_find(nm->text)))
    return hq_ynode_error(r->doc, nm, r->d, "manoeuvres: no manoeuvre '%s' (hqkit manoeuvre --list names them)", nm->text);
  if (n->kind != HQ_YNODE_MAPPING) return HQ_OK;
  hq_ynode *x;
  if ((x = hq_ynode_get(n, "authority")) && (st = read_controls(r, ac, x, e))) return st;
  if ((x = hq_ynode_get(n, "conditions")) && (st = read_conditions(r, a, x, e))) return st;
  if ((x = hq_ynode_get(n, "gains"))) { /* this manoeuvre's pilot, over the study's */
    char what[80];
    snprintf(what, sizeof what, "manoeuvre %s", e->type->name);
    if ((st = read_gains(r, x, what, &e->settings))) return st;
    e->own_gains = 1;
  }
  static const char *const keys[] = {"name", "authority", "conditions", "gains", NULL};
  return hq_ynode_check_keys(r->doc, n, "manoeuvre", keys, r->d);
}

hq_status hq_analysis_read_manoeuvres(const hq_yread *r, hq_analysis *a, hq_ynode *list, hq_ynode *settings)
{
  hq_manoeuvre_settings_default(&a->manoeuvre_settings);
  hq_authority_options_default(&a->authority);
  a->nmanoeuvres = 0;
  hq_status st;
  if (settings && (st = read_settings(r, a, settings))) return st;
  if (!list) return HQ_OK;
  if ((st = hq_yread_expect(r, list, HQ_YNODE_SEQUENCE, "manoeuvres"))) return st;
  if (list->n == 0 || list->n > HQ_ANALYSIS_MAX_MANOEUVRES)
    return hq_ynode_error(r->doc, list, r->d, "manoeuvres: 1 to %d manoeuvres", HQ_ANALYSIS_MAX_MANOEUVRES);
  hq_aircraft ac;
  if ((st = hq_aircraft_init(&ac, a->model, r->d))) return st;
  for (int i = 0; i < list->n; i++) {
    hq_analysis_manoeuvre *e = &a->manoeuvres[i];
    if ((st = read_entry(r, a, &ac, list->items[i], e))) return st;
    for (int k = 0; k < i; k++)
      if (a->manoeuvres[k].type == e->type)
        return hq_ynode_error(r->doc, list->items[i], r->d, "manoeuvres: '%s' is listed twice", e->type->name);
    a->nmanoeuvres++;
  }
  return HQ_OK;
}
