/* SPDX-License-Identifier: GPL-3.0-or-later */
/* hqkit level CRITERION ...: evaluate one MIL-F-8785C criterion from given modal parameters and
 * print the value, the limits per Level, the Level and the rule that decided. */
#include "cli/cli.h"
#include "hqkit/hq.h"
#include "hqkit/core/json.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "commands.h"

static const char level_help[] =
  "usage: hqkit level CRITERION [options] [--json]\n"
  "\n"
  "Evaluate one MIL-F-8785C handling-qualities criterion and print the value, the limits for\n"
  "Levels 1-3, the Level (4 = worse than Level 3) and the rule that decided. The exit code is 0\n"
  "whatever the Level; 1 for a usage error.\n"
  "\n"
  "Common options:\n"
  "  --class C       aircraft class: I, II-L, II-C, III, IV (MIL-F-8785C 1.3)\n"
  "  --category K    flight-phase category: A, B, C (1.4)\n"
  "  --phase P       flight phase instead of --category: CO GA WD AR RC RR TF AS FF (A),\n"
  "                  CL CR LO RT D ED DE AD (B), TO CT PA WO L (C)\n"
  "  --json          print one JSON object (keys: criterion, class, category, level, value,\n"
  "                  limits, terms, rule, note, source)\n"
  "  -h, --help      this text\n"
  "Dimensional values carry their unit (a bare number is a usage error); damping ratios and\n"
  "--phi-beta are plain numbers.\n"
  "  frequencies: rad/s, deg/s, 1/s, Hz (cycles/s, times 2 pi)\n"
  "  times: s, ms, min      n/alpha: g/rad, g/deg\n"
  "\n"
  "Criteria:\n"
  "  short-period     --zeta Z --category K\n"
  "                   short-period damping ratio, Table IV\n"
  "  cap              --wn RATE --n-alpha N/ANGLE --class C --category K\n"
  "                   CAP = wn_sp^2/(n/alpha) with the Cat A wn_sp floors and the Cat C boxes,\n"
  "                   Figures 1-3\n"
  "  phugoid          --zeta Z --wn RATE\n"
  "                   phugoid damping; time to double >= 55 s for Level 3, 3.2.1.2\n"
  "  roll-mode        --tau TIME --class C --category K\n"
  "                   roll-mode time constant, Table VII (negative TIME: divergent)\n"
  "  spiral           (--t2 TIME | --stable) --category K\n"
  "                   spiral time to double bank, Table VIII\n"
  "  roll-spiral      --zeta-wn RATE --category K\n"
  "                   coupled roll-spiral oscillation zeta*wn (rad/s), 3.3.1.4\n"
  "  dutch-roll       --wn RATE --zeta Z --class C --category K [--phi-beta R] [--co-ga]\n"
  "                   [--waive-wn-min]\n"
  "                   Dutch roll, Table VI: zeta_req = max(zeta_min, (zeta*wn)_min/wn), at most\n"
  "                   0.7 for Class III; --phi-beta R = |phi/beta|_d (same angle units) applies\n"
  "                   the roll-sideslip coupling increment when wn^2 R > 20; --co-ga: Cat A phase\n"
  "                   CO or GA (implied by --phase CO/GA); --waive-wn-min: Class III exception\n"
  "                   from the wn_d minimum (needs procuring-activity approval; default: applied)\n"
  "  roll-performance --time TIME --class C --category K [--speed-range L|M|H]\n"
  "                   time to the Table IX bank-angle change: Class I, II Table IXa (angle by\n"
  "                   Class and Category), Class III Table IXf (30 deg; --speed-range needed)\n"
  "\n"
  "Example: hqkit level dutch-roll --wn 0.43rad/s --zeta 0.2 --class III --category C\n";

#define level_usage(...) hq_cli_usage_error("level", __VA_ARGS__)

typedef enum { Q_NONE, Q_RATE, Q_TIME, Q_NALPHA } qkind;

/* What each kind of value takes, for the usage message, and an example. */
static const struct { const char *takes, *example; } q_text[] = {
  {"a plain number (it is dimensionless)", "0.2"},
  {"a frequency with its unit: rad/s, deg/s, 1/s or Hz", "0.43rad/s"},
  {"a time with its unit: s, ms or min", "1.2s"},
  {"a load factor per angle with its unit: g/rad or g/deg", "2.7g/rad"},
};

#define HQ_DIM_PER_ANGLE ((hq_dim){0, 0, 0, 0, -1})

/* text -> SI through the units parser: "0.43rad/s", "0.43 rad/s"; a bare number only for a
 * dimensionless kind. Returns 0, or prints a usage message naming opt and the unit it takes. */
static int level_quantity(const char *opt, const char *text, qkind kind, double *si)
{
  char err[300], other[300], buf[128];
  const char *parsed = text;
  int off = 0;
  hq_status s;
  switch (kind) {
  case Q_RATE:   /* a damping zeta*wn is as much 1/s as rad/s: both are taken */
    s = hq_quantity_parse(text, HQ_DIM_RATE, 1, si, &off, err, sizeof err);
    if (s && hq_quantity_parse(text, HQ_DIM_FREQUENCY, 1, si, &off, other, sizeof other) == HQ_OK) s = HQ_OK;
    break;
  case Q_TIME: s = hq_quantity_parse(text, HQ_DIM_TIME, 1, si, &off, err, sizeof err); break;
  case Q_NALPHA: {
    /* a load factor in g is a plain number, and "g" alone is the gram: "2.7g/rad" is 2.7 1/rad */
    const char *g = strstr(text, "g/");
    if (g && snprintf(buf, sizeof buf, "%.*s 1%s", (int)(g - text), text, g + 1) < (int)sizeof buf) parsed = buf;
    s = hq_quantity_parse(parsed, HQ_DIM_PER_ANGLE, 1, si, &off, err, sizeof err);
    break;
  }
  default: s = hq_quantity_parse(text, HQ_DIM_NONE, 1, si, &off, err, sizeof err); break;
  }
  if (!s) return 0;
  level_usage("%s %s: %s; %s takes %s, e.g. %s %s", opt, text, err, opt, q_text[kind].takes, opt,
              q_text[kind].example);
  return 1;
}

/* Options of the command; which ones a criterion takes is in level_criteria. */
enum {
  O_CLASS = 1 << 0, O_CATEGORY = 1 << 1, O_WN = 1 << 2, O_ZETA = 1 << 3, O_NALPHA = 1 << 4,
  O_TAU = 1 << 5, O_T2 = 1 << 6, O_STABLE = 1 << 7, O_ZETAWN = 1 << 8, O_PHIBETA = 1 << 9,
  O_TIME = 1 << 10, O_SPEED = 1 << 11, O_COGA = 1 << 12, O_WAIVE = 1 << 13
};

static const struct { const char *name; unsigned bit; int takes_value; qkind kind; } level_opts[] = {
  {"--class", O_CLASS, 1, Q_NONE},       {"--category", O_CATEGORY, 1, Q_NONE},
  {"--phase", O_CATEGORY, 1, Q_NONE},    {"--wn", O_WN, 1, Q_RATE},
  {"--zeta", O_ZETA, 1, Q_NONE},         {"--n-alpha", O_NALPHA, 1, Q_NALPHA},
  {"--tau", O_TAU, 1, Q_TIME},           {"--t2", O_T2, 1, Q_TIME},
  {"--stable", O_STABLE, 0, Q_NONE},     {"--zeta-wn", O_ZETAWN, 1, Q_RATE},
  {"--phi-beta", O_PHIBETA, 1, Q_NONE},  {"--time", O_TIME, 1, Q_TIME},
  {"--speed-range", O_SPEED, 1, Q_NONE}, {"--co-ga", O_COGA, 0, Q_NONE},
  {"--waive-wn-min", O_WAIVE, 0, Q_NONE},
};

typedef enum { C_SP, C_CAP, C_PHUGOID, C_ROLL, C_SPIRAL, C_RS, C_DR, C_RP } crit_id;

static const struct { const char *name; crit_id id; unsigned required, optional; } level_criteria[] = {
  {"short-period", C_SP, O_ZETA | O_CATEGORY, O_CLASS},
  {"cap", C_CAP, O_WN | O_NALPHA | O_CLASS | O_CATEGORY, 0},
  {"phugoid", C_PHUGOID, O_ZETA | O_WN, O_CLASS | O_CATEGORY},
  {"roll-mode", C_ROLL, O_TAU | O_CLASS | O_CATEGORY, 0},
  {"spiral", C_SPIRAL, O_CATEGORY, O_T2 | O_STABLE | O_CLASS},
  {"roll-spiral", C_RS, O_ZETAWN | O_CATEGORY, O_CLASS},
  {"dutch-roll", C_DR, O_WN | O_ZETA | O_CLASS | O_CATEGORY, O_PHIBETA | O_COGA | O_WAIVE},
  {"roll-performance", C_RP, O_TIME | O_CLASS | O_CATEGORY, O_SPEED},
};

typedef struct {
  unsigned seen;
  hq_aircraft_class cls;
  hq_category cat;
  int cat_seen, co_ga, json;
  double wn, zeta, n_alpha, tau, t2, zeta_wn, phi_beta, time;
  hq_speed_range speed;
} level_args;

/* Parse the value of option o into a; 0 or a usage error. */
static int level_set(level_args *a, int o, const char *val)
{
  hq_diag d;
  hq_diag_clear(&d);
  const char *name = level_opts[o].name;
  unsigned bit = level_opts[o].bit;
  switch (bit) {
  case O_CLASS:
    if (hq_criteria_parse_class(val, &a->cls, &d)) return level_usage("%s: %s", name, d.message);
    return 0;
  case O_CATEGORY: {
    hq_category c;
    int co_ga = 0;
    hq_status s = strcmp(name, "--phase") == 0 ? hq_criteria_parse_phase(val, &c, &co_ga, &d)
                                               : hq_criteria_parse_category(val, &c, &d);
    if (s) return level_usage("%s: %s", name, d.message);
    if (a->cat_seen && c != a->cat)
      return level_usage("%s %s disagrees with the category given before (%s)", name, val,
                         hq_criteria_category_name(a->cat));
    a->cat = c;
    a->cat_seen = 1;
    a->co_ga |= co_ga;
    return 0;
  }
  case O_SPEED:
    if (hq_criteria_parse_speed_range(val, &a->speed, &d)) return level_usage("%s: %s", name, d.message);
    return 0;
  default: break;
  }
  double v;
  if (level_quantity(name, val, level_opts[o].kind, &v)) return HQ_EUSAGE;
  switch (bit) {
  case O_WN: a->wn = v; break;
  case O_ZETA: a->zeta = v; break;
  case O_NALPHA: a->n_alpha = v; break;
  case O_TAU: a->tau = v; break;
  case O_T2: a->t2 = v; break;
  case O_ZETAWN: a->zeta_wn = v; break;
  case O_PHIBETA: a->phi_beta = v; break;
  case O_TIME: a->time = v; break;
  default: break;
  }
  return 0;
}

/* ---- printing ---- */

static void print_limit_text(const hq_level_term *t, int lv)
{
  double mn = t->min[lv], mx = t->max[lv];
  const char *lt = t->strict ? "<" : "<=", *gt = t->strict ? ">" : ">=";
  const char *sp = t->unit[0] ? " " : "";
  if (!isnan(mn) && !isnan(mx)) printf("%g %s %s %s %g%s%s", mn, lt, t->name, lt, mx, sp, t->unit);
  else if (!isnan(mn)) printf("%s %s %g%s%s", t->name, gt, mn, sp, t->unit);
  else if (!isnan(mx)) printf("%s %s %g%s%s", t->name, lt, mx, sp, t->unit);
}

static void print_text(const hq_level_result *r, const level_args *a)
{
  printf("criterion: %s", r->criterion);
  if (a->seen & O_CLASS) printf(", Class %s", hq_criteria_class_name(a->cls));
  if (a->cat_seen) printf(", Category %s", hq_criteria_category_name(a->cat));
  printf("\nvalue:     ");
  for (int i = 0; i < r->nterms; i++) {
    const hq_level_term *t = &r->term[i];
    if (isinf(t->value)) printf("%s%s = inf (no divergence)", i ? ", " : "", t->name);
    else printf("%s%s = %g%s%s", i ? ", " : "", t->name, t->value, t->unit[0] ? " " : "", t->unit);
  }
  for (int lv = 0; lv < 3; lv++) {
    printf("\n%s Level %d: ", lv ? "          " : "limits:   ", lv + 1);
    int any = 0;
    for (int i = 0; i < r->nterms; i++) {
      const hq_level_term *t = &r->term[i];
      if (isnan(t->min[lv]) && isnan(t->max[lv])) continue;
      if (any) printf(", ");
      print_limit_text(t, lv);
      any = 1;
    }
    if (!any) printf(r->level == HQ_LEVEL_WORSE && r->nterms && isnan(r->term[0].min[0]) &&
                             isnan(r->term[0].max[0]) ? "not permitted" : "no limit");
  }
  if (r->level == HQ_LEVEL_WORSE) printf("\nlevel:     4 (worse than Level 3)\n");
  else printf("\nlevel:     %d\n", r->level);
  printf("rule:      %s\n", r->rule);
  if (r->note[0]) printf("note:      %s\n", r->note);
  printf("source:    %s\n", r->source);
}

static void json_three(hq_json *j, const char *key, const double v[3])
{
  hq_json_key(j, key);
  hq_json_begin_array(j);
  for (int lv = 0; lv < 3; lv++) hq_json_number(j, v[lv]);
  hq_json_end_array(j);
}

static void print_json(const hq_level_result *r, const level_args *a)
{
  hq_json j;
  hq_json_init(&j, stdout);
  hq_json_begin_object(&j);
  hq_json_key(&j, "criterion"); hq_json_string(&j, r->criterion);
  hq_json_key(&j, "class"); hq_json_string(&j, a->seen & O_CLASS ? hq_criteria_class_name(a->cls) : NULL);
  hq_json_key(&j, "category"); hq_json_string(&j, a->cat_seen ? hq_criteria_category_name(a->cat) : NULL);
  hq_json_key(&j, "level"); hq_json_int(&j, r->level);
  hq_json_key(&j, "value"); hq_json_number(&j, r->value);
  hq_json_key(&j, "limits");
  hq_json_begin_array(&j);
  for (int lv = 0; lv < 3; lv++) {
    hq_json_begin_object(&j);
    hq_json_key(&j, "level"); hq_json_int(&j, lv + 1);
    hq_json_key(&j, "min"); hq_json_number(&j, r->min[lv]);
    hq_json_key(&j, "max"); hq_json_number(&j, r->max[lv]);
    hq_json_end_object(&j);
  }
  hq_json_end_array(&j);
  hq_json_key(&j, "terms");
  hq_json_begin_array(&j);
  for (int i = 0; i < r->nterms; i++) {
    const hq_level_term *t = &r->term[i];
    hq_json_begin_object(&j);
    hq_json_key(&j, "name"); hq_json_string(&j, t->name);
    hq_json_key(&j, "unit"); hq_json_string(&j, t->unit);
    hq_json_key(&j, "value"); hq_json_number(&j, t->value);
    hq_json_key(&j, "strict"); hq_json_bool(&j, t->strict);
    hq_json_key(&j, "level"); hq_json_int(&j, t->level);
    json_three(&j, "min", t->min);
    json_three(&j, "max", t->max);
    hq_json_end_object(&j);
  }
  hq_json_end_array(&j);
  hq_json_key(&j, "rule"); hq_json_string(&j, r->rule);
  hq_json_key(&j, "note"); hq_json_string(&j, r->note);
  hq_json_key(&j, "source"); hq_json_string(&j, r->source);
  hq_json_end_object(&j);
  hq_json_finish(&j);
}

/* ---- the command ---- */

/* Parse argv into the criterion's index *c and a. 0, -1 after printing help, or an exit code. */
static int level_parse(int argc, char **argv, int *crit, level_args *a)
{
  if (argc < 2) return level_usage("missing CRITERION");
  if (hq_cli_is_help(argv[1])) { fputs(level_help, stdout); return -1; }
  int c = -1;
  for (size_t i = 0; i < sizeof level_criteria / sizeof level_criteria[0]; i++)
    if (strcmp(argv[1], level_criteria[i].name) == 0) c = (int)i;
  if (c < 0)
    return level_usage("unknown criterion \"%s\" (expected short-period, cap, phugoid, roll-mode, "
                       "spiral, roll-spiral, dutch-roll or roll-performance)", argv[1]);

  memset(a, 0, sizeof *a);
  a->phi_beta = NAN;
  for (int i = 2; i < argc; i++) {
    const char *arg = argv[i];
    if (hq_cli_is_help(arg)) { fputs(level_help, stdout); return -1; }
    if (strcmp(arg, "--json") == 0) { a->json = 1; continue; }
    const char *eq = strchr(arg, '=');
    size_t len = eq ? (size_t)(eq - arg) : strlen(arg);
    int o = -1;
    for (size_t k = 0; k < sizeof level_opts / sizeof level_opts[0]; k++)
      if (strlen(level_opts[k].name) == len && strncmp(arg, level_opts[k].name, len) == 0) o = (int)k;
    if (o < 0) return level_usage("unknown option \"%s\"", arg);
    unsigned bit = level_opts[o].bit;
    if (!((level_criteria[c].required | level_criteria[c].optional) & bit))
      return level_usage("%s does not apply to %s", level_opts[o].name, level_criteria[c].name);
    if ((a->seen & bit) && bit != O_CATEGORY)
      return level_usage("%s given twice", level_opts[o].name);
    a->seen |= bit;
    if (!level_opts[o].takes_value) {
      if (eq) return level_usage("%s takes no value", level_opts[o].name);
      if (bit == O_STABLE) a->t2 = INFINITY;
      if (bit == O_COGA) a->co_ga = 1;
      continue;
    }
    const char *val = eq ? eq + 1 : (i + 1 < argc ? argv[++i] : NULL);
    if (!val) return level_usage("%s needs a value", level_opts[o].name);
    if (level_set(a, o, val)) return HQ_EUSAGE;
  }
  unsigned missing = level_criteria[c].required & ~a->seen;
  if (missing)
    for (size_t k = 0; k < sizeof level_opts / sizeof level_opts[0]; k++)
      if (missing & level_opts[k].bit)
        return level_usage("%s needs %s", level_criteria[c].name,
                           level_opts[k].bit == O_CATEGORY ? "--category (or --phase)" : level_opts[k].name);
  *crit = c;
  return 0;
}

/* Evaluate criterion c on a into *r; 0 or an exit code after a message. */
static int level_evaluate(int c, const level_args *a, hq_level_result *r)
{
  hq_diag d;
  hq_diag_clear(&d);
  hq_status s = HQ_OK;
  switch (level_criteria[c].id) {
  case C_SP: s = hq_criteria_short_period_damping(a->zeta, a->cat, r, &d); break;
  case C_CAP: s = hq_criteria_cap(a->wn, a->n_alpha, a->cls, a->cat, r, &d); break;
  case C_PHUGOID: s = hq_criteria_phugoid(a->zeta, a->wn, r, &d); break;
  case C_ROLL: s = hq_criteria_roll_mode(a->tau, a->cls, a->cat, r, &d); break;
  case C_SPIRAL:
    if (!(a->seen & (O_T2 | O_STABLE))) return level_usage("spiral needs --t2 or --stable");
    if ((a->seen & O_T2) && (a->seen & O_STABLE)) return level_usage("spiral takes --t2 or --stable, not both");
    s = hq_criteria_spiral(a->t2, (a->seen & O_STABLE) != 0, a->cat, r, &d);
    break;
  case C_RS: s = hq_criteria_roll_spiral(a->zeta_wn, a->cat, r, &d); break;
  case C_DR: {
    hq_dutch_roll_options opt = {a->co_ga, (a->seen & O_WAIVE) != 0};
    s = hq_criteria_dutch_roll(a->wn, a->zeta, a->phi_beta, a->cls, a->cat, &opt, r, &d);
    break;
  }
  case C_RP:
    if (a->cls == HQ_CLASS_III && !(a->seen & O_SPEED))
      return level_usage("roll-performance for Class III needs --speed-range L, M or H");
    s = hq_criteria_roll_performance(a->time, a->speed, a->cls, a->cat, r, &d);
    break;
  }
  /* Every input of this command is a command-line argument: bad values are usage errors. */
  if (s == HQ_EINPUT) return level_usage("%s", d.message);
  if (s != HQ_OK) {
    fprintf(stderr, "hqkit level: %s: %s\n", hq_status_name(s), d.message);
    return s;
  }
  return 0;
}

int hq_cmd_level(int argc, char **argv)
{
  int c = -1;
  level_args a;
  hq_level_result r;
  int rc = level_parse(argc, argv, &c, &a);
  if (rc) return rc < 0 ? 0 : rc;
  if ((rc = level_evaluate(c, &a, &r))) return rc;
  if (a.json) print_json(&r, &a);
  else print_text(&r, &a);
  return 0;
}
