/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The one control path: pilot inputs -> the aircraft's control law (the model's mixing matrix,
 * or a law plugged into the slot) -> effector commands within the stops; throttles -> engines;
 * and the settled operating point of actuators and engines. */
#include <stdlib.h>

#include "hqkit/dynamics.h"
#include "hqkit/core/util.h"

/* cmd_k = sum_i gain_ki u_i, in the order of the model's mixing entries */
static void mixing_commands(const void *state, const hq_aircraft *ac, const double *u, const double *x, double *cmd)
{
  (void)state;
  (void)x;
  const hq_model *m = ac->model;
  for (int k = 0; k < m->neffectors; k++) cmd[k] = hq_control_mixing_command(&m->effectors[k], u);
}

static const hq_control_law_type mixing_type = {"mixing", NULL, NULL, mixing_commands};
const hq_control_law_type *const hq_control_mixing = &mixing_type;

hq_control_law *hq_control_law_alloc(const hq_control_law_type *T, const hq_aircraft *ac, const void *params,
                                     hq_diag *d)
{
  if (!T || !T->commands || !ac) {
    hq_diag_set(d, HQ_EUSAGE, NULL, 0, 0, "control law: no type, no commands function or no aircraft");
    return NULL;
  }
  hq_control_law *law = malloc(sizeof *law);
  if (!law) { hq_diag_set(d, HQ_ENOMEM, NULL, 0, 0, "control law '%s': out of memory", T->name); return NULL; }
  law->type = T;
  law->state = NULL;
  if (T->alloc && !(law->state = T->alloc(ac, params, d))) {
    free(law);
    return NULL;
  }
  return law;
}

void hq_control_law_free(hq_control_law *law)
{
  if (!law) return;
  if (law->type->free) law->type->free(law->state);
  free(law);
}

void hq_aircraft_set_control_law(hq_aircraft *ac, const hq_control_law *law) { ac->law = law; }

const char *hq_control_law_name(const hq_aircraft *ac) { return ac->law ? ac->law->type->name : mixing_type.name; }

void hq_control_commands(const hq_aircraft *ac, const double *u, const double *x, double *cmd)
{
  if (ac->law) ac->law->type->commands(ac->law->state, ac, u, x, cmd);
  else mixing_commands(NULL, ac, u, x, cmd);
}

void hq_control_effector_commands(const hq_aircraft *ac, const double *u, const double *x, double *cmd)
{
  const hq_model *m = ac->model;
  if (ac->law) {
    ac->law->type->commands(ac->law->state, ac, u, x, cmd);
    for (int k = 0; k < m->neffectors; k++) cmd[k] = hq_clamp(cmd[k], m->effectors[k].min, m->effectors[k].max);
    return;
  }
  for (int k = 0; k < m->neffectors; k++) {
    const hq_effector *e = &m->effectors[k];
    cmd[k] = hq_clamp(hq_control_mixing_command(e, u), e->min, e->max);
  }
}

void hq_control_gains(const hq_aircraft *ac, double gain[HQ_AC_MAX_EFFECTORS][HQ_AC_MAX_INPUTS])
{
  const hq_model *m = ac->model;
  double u[HQ_AC_MAX_INPUTS] = {0}, c0[HQ_AC_MAX_EFFECTORS], c1[HQ_AC_MAX_EFFECTORS];
  hq_control_commands(ac, u, NULL, c0);
  for (int i = 0; i < ac->nu; i++) {
    u[i] = 1.0;
    hq_control_commands(ac, u, NULL, c1);
    u[i] = 0.0;
    for (int k = 0; k < m->neffectors; k++) gain[k][i] = c1[k] - c0[k];
  }
}

void hq_control_settle(const hq_aircraft *ac, const double *u, double *x)
{
  const hq_model *m = ac->model;
  for (int e = 0; e < m->nengines; e++)
    if (ac->engine_state[e] >= 0)
      x[ac->engine_state[e]] = hq_engine_steady_state(m, e, hq_control_engine_throttle(ac, e, u));
  double cmd[HQ_AC_MAX_EFFECTORS];
  if (ac->law) hq_control_effector_commands(ac, u, NULL, cmd);
  for (int k = 0; k < m->neffectors; k++) { /* trim settles at every iteration: the mixing inline */
    int s = ac->effector_state[k];
    if (s < 0) continue;
    const hq_effector *e = &m->effectors[k];
    x[s] = ac->law ? cmd[k] : hq_clamp(hq_control_mixing_command(e, u), e->min, e->max);
    if (e->order == HQ_ACT_SECOND_ORDER) x[s + 1] = 0.0;
  }
}
