/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Output channels of a simulation, their units, in-memory histories and the CSV format. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim/sim_internal.h"

/* Display conversions: SI value times scale. 1 ft = 0.3048 m, 1 lbf = 4.4482216152605 N,
 * 1 psf = 47.880258980336 Pa (exact definitions of the international foot and pound). */
#define FT 0.3048
#define LBF 4.4482216152605
#define PSF 47.880258980336

const char *hq_sim_si_unit(hq_sim_quantity q)
{
  switch (q) {
  case HQ_SIM_Q_TIME: return "s";
  case HQ_SIM_Q_ANGLE: return "rad";
  case HQ_SIM_Q_RATE: return "rad/s";
  case HQ_SIM_Q_LENGTH: return "m";
  case HQ_SIM_Q_SPEED: return "m/s";
  case HQ_SIM_Q_FORCE: return "N";
  case HQ_SIM_Q_PRESSURE: return "Pa";
  case HQ_SIM_Q_LOAD: return "g";
  case HQ_SIM_Q_PERCENT: return "percent";
  default: return "";
  }
}

const char *hq_sim_display_unit(hq_sim_quantity q, hq_sim_units u, double *scale)
{
  int ft = u == HQ_SIM_UNITS_FT;
  double k = 1.0;
  const char *name;
  switch (q) {
  case HQ_SIM_Q_TIME: name = "s"; break;
  case HQ_SIM_Q_ANGLE: name = "deg"; k = 180.0 / M_PI; break;
  case HQ_SIM_Q_RATE: name = "deg/s"; k = 180.0 / M_PI; break;
  case HQ_SIM_Q_LENGTH: name = ft ? "ft" : "m"; k = ft ? 1.0 / FT : 1.0; break;
  case HQ_SIM_Q_SPEED: name = ft ? "ft/s" : "m/s"; k = ft ? 1.0 / FT : 1.0; break;
  case HQ_SIM_Q_FORCE: name = ft ? "lbf" : "N"; k = ft ? 1.0 / LBF : 1.0; break;
  case HQ_SIM_Q_PRESSURE: name = ft ? "psf" : "Pa"; k = ft ? 1.0 / PSF : 1.0; break;
  case HQ_SIM_Q_LOAD: name = "g"; break;
  case HQ_SIM_Q_PERCENT: name = "percent"; break;
  default: name = "-"; break;
  }
  if (scale) *scale = k;
  return name;
}

static hq_sim_quantity quantity_of(const char *si_unit)
{
  static const struct { const char *u; hq_sim_quantity q; } map[] = {
    {"rad", HQ_SIM_Q_ANGLE}, {"rad/s", HQ_SIM_Q_RATE}, {"m", HQ_SIM_Q_LENGTH}, {"m/s", HQ_SIM_Q_SPEED},
    {"N", HQ_SIM_Q_FORCE},   {"Pa", HQ_SIM_Q_PRESSURE}, {"percent", HQ_SIM_Q_PERCENT}, {"s", HQ_SIM_Q_TIME},
    {"g", HQ_SIM_Q_LOAD},
  };
  for (size_t i = 0; si_unit && i < sizeof map / sizeof map[0]; i++)
    if (strcmp(si_unit, map[i].u) == 0) return map[i].q;
  return HQ_SIM_Q_NONE;
}

static void add(hq_sim *s, const char *name, const char *suffix, hq_sim_quantity q, int src, int index)
{
  if (s->nchan >= HQ_SIM_MAX_CHANNELS) return;   /* cannot happen: the maximum counts every kind */
  hq_sim_channel *c = &s->chan[s->nchan++];
  size_t a = strlen(name), b = strlen(suffix), cap = sizeof c->name - 1;
  if (a > cap) a = cap;
  if (b > cap - a) b = cap - a;
  memcpy(c->name, name, a);
  memcpy(c->name + a, suffix, b);
  c->name[a + b] = 0;
  c->quantity = q;
  c->source = src;
  c->index = index;
}

void hq_sim_make_channels(hq_sim *s)
{
  const hq_aircraft *ac = &s->ac0;
  const hq_model *m = ac->model;
  char name[HQ_NAME_MAX + 8];
  const char *unit;
  s->nchan = 0;
  add(s, "time", "", HQ_SIM_Q_TIME, HQ_SIM_SRC_TIME, 0);
  for (int i = 0; i < HQ_X_NRIGID; i++) {
    hq_aircraft_state_name(ac, i, name, sizeof name, &unit);
    add(s, name, "", quantity_of(unit), HQ_SIM_SRC_STATE, i);
  }
  for (int k = 0; k < HQ_NOUTPUTS; k++)
    if (hq_output_in_history((hq_output)k))
      add(s, hq_output_name((hq_output)k), "", quantity_of(hq_output_unit((hq_output)k)), HQ_SIM_SRC_OUTPUT, k);
  for (int e = 0; e < m->nengines; e++) {
    int st = ac->engine_state[e];
    if (st >= 0) {
      hq_aircraft_state_name(ac, st, name, sizeof name, &unit);
      add(s, name, "", quantity_of(unit), HQ_SIM_SRC_STATE, st);
    }
    if (m->nengines > 1) add(s, "thrust_", m->engines[e].name, HQ_SIM_Q_FORCE, HQ_SIM_SRC_ENGINE_THRUST, e);
  }
  for (int k = 0; k < m->neffectors; k++) {
    add(s, m->effectors[k].name, "", HQ_SIM_Q_ANGLE, HQ_SIM_SRC_DEFLECTION, k);
    if (ac->effector_state[k] >= 0 && m->effectors[k].order == HQ_ACT_SECOND_ORDER)
      add(s, m->effectors[k].name, "_rate", HQ_SIM_Q_RATE, HQ_SIM_SRC_STATE, ac->effector_state[k] + 1);
  }
  for (int i = 0; i < ac->nu; i++) {
    hq_aircraft_input_name(ac, i, name, sizeof name, &unit);
    add(s, name, "_input", quantity_of(unit), HQ_SIM_SRC_INPUT, i);
  }
}

double hq_sim_channel_value(const hq_sim *s, const hq_sim_channel *c, double t, const double *x, const double *u,
                            const hq_outputs *y)
{
  switch (c->source) {
  case HQ_SIM_SRC_TIME: return t;
  case HQ_SIM_SRC_STATE: return x[c->index];
  case HQ_SIM_SRC_OUTPUT: return hq_output_value(&s->ac, (hq_output)c->index, y);
  case HQ_SIM_SRC_ENGINE_THRUST: return y->thrust[c->index];
  case HQ_SIM_SRC_DEFLECTION: return y->deflection[c->index];
  case HQ_SIM_SRC_INPUT: return u[c->index];
  default: return 0.0;
  }
}

int hq_sim_channels(const hq_sim *s, const hq_sim_channel **chan)
{
  if (chan) *chan = s->chan;
  return s->nchan;
}

hq_sim_history *hq_sim_history_alloc(const hq_sim *s)
{
  hq_sim_history *h = calloc(1, sizeof *h);
  if (!h) return NULL;
  double steps = ceil(s->opt.t_end / s->opt.dt - 1e-9);
  h->cap = (size_t)(steps / s->opt.decimation) + 2;
  h->nchan = s->nchan;
  memcpy(h->chan, s->chan, (size_t)s->nchan * sizeof s->chan[0]);
  h->data = malloc(h->cap * (size_t)h->nchan * sizeof *h->data);
  if (!h->data) {
    free(h);
    return NULL;
  }
  return h;
}

void hq_sim_history_free(hq_sim_history *h)
{
  if (!h) return;
  free(h->data);
  free(h);
}

int hq_sim_history_column(const hq_sim_history *h, const char *name)
{
  for (int c = 0; c < h->nchan; c++)
    if (strcmp(h->chan[c].name, name) == 0) return c;
  return -1;
}

int hq_sim_write_header(FILE *f, const hq_sim_channel *chan, int nchan, hq_sim_units units)
{
  for (int c = 0; c < nchan; c++)
    if (fprintf(f, "%s%s [%s]", c ? "," : "", chan[c].name, hq_sim_display_unit(chan[c].quantity, units, NULL)) < 0)
      return -1;
  return fputc('\n', f) == EOF ? -1 : 0;
}

/* %.10g keeps the bytes a function of the doubles only */
int hq_sim_write_row(FILE *f, const hq_sim_channel *chan, int nchan, hq_sim_units units, const double *v,
                     size_t stride)
{
  for (int c = 0; c < nchan; c++) {
    double k;
    hq_sim_display_unit(chan[c].quantity, units, &k);
    double x = v[(size_t)c * stride] * k;
    if (x == 0) x = 0;  /* no "-0" */
    if (fprintf(f, c ? ",%.10g" : "%.10g", x) < 0) return -1;
  }
  return fputc('\n', f) == EOF ? -1 : 0;
}

hq_status hq_sim_history_write_csv(const hq_sim_history *h, FILE *f, hq_sim_units units, hq_diag *d)
{
  int bad = hq_sim_write_header(f, h->chan, h->nchan, units);
  for (size_t i = 0; !bad && i < h->n; i++) bad = hq_sim_write_row(f, h->chan, h->nchan, units, h->data + i, h->cap);
  if (!bad) bad = fflush(f) != 0;
  return bad ? hq_diag_set(d, HQ_EIO, NULL, 0, 0, "could not write the time history") : HQ_OK;
}
