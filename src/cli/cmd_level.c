/* SPDX-License-Identifier: GPL-3.0-or-later */
/* hqkit level CRITERION ...: evaluate one MIL-F-8785C criterion from given modal parameters and
 * print the value, the limits per Level, the Level and the rule that decided.
 * The small command-line helpers are static here until the shared cli.c exists. */
#include "cli/cli.h"
#include "hqkit/hq.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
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
  "Values take an optional unit; a bare number is in the unit shown.\n"
  "  frequencies: rad/s (default), 1/s, deg/s, Hz (cycles/s, times 2 pi)\n"
  "  times: s (default), ms, min      n/alpha: g/rad (default), g/deg\n"
  "\n"
  "Criteria:\n"
  "  short-period     --zeta Z --category K\n"
  "                   short-period damping ratio, Table IV\n"
  "  cap              --wn W --n-alpha N --class C --category K\n"
  "                   CAP = wn_sp^2/(n/alpha) with the Cat A wn_sp floors and the Cat C boxes,\n"
  "                   Figures 1-3\n"
  "  phugoid          --zeta Z --wn W\n"
  "                   phugoid damping; time to double >= 55 s for Level 3, 3.2.1.2\n"
  "  roll-mode        --tau T --class C --category K\n"
  "                   roll-mode time constant, Table VII (negative T: divergent)\n"
  "  spiral           (--t2 T | --stable) --category K\n"
  "                   spiral time to double bank, Table VIII\n"
  "  roll-spiral      --zeta-wn X --category K\n"
  "                   coupled roll-spiral oscillation zeta*wn (rad/s), 3.3.1.4\n"
  "  dutch-roll       --wn W --zeta Z --class C --category K [--phi-beta R] [--co-ga]\n"
  "                   [--waive-wn-min]\n"
  "                   Dutch roll, Table VI: zeta_req = max(zeta_min, (zeta*wn)_min/wn), at most\n"
  "                   0.7 for Class III; --phi-beta R = |phi/beta|_d (same angle units) applies\n"
  "                   the roll-sideslip coupling increment when wn^2 R > 20; --co-ga: Cat A phase\n"
  "                   CO or GA (implied by --phase CO/GA); --waive-wn-min: Class III exception\n"
  "                   from the wn_d minimum (needs procuring-activity approval; default: applied)\n"
  "  roll-performance --time T --class C --category K [--speed-range L|M|H]\n"
  "                   time to the Table IX bank-angle change: Class I, II Table IXa (angle by\n"
  "                   Class and Category), Class III Table IXf (30 deg; --speed-range needed)\n"
  "\n"
  "Example: hqkit level dutch-roll --wn 0.43rad/s --zeta 0.2 --class III --category C\n";

/* ---- small helpers (static until cli.c provides the shared ones) ---- */

static int level_usage(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int level_usage(const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "hqkit level: ");
  vfprintf(stderr, fmt, ap);
  fprintf(stderr, "\n(see hqkit level --help)\n");
  va_end(ap);
  return HQ_EUSAGE;
}

static int level_is_help(const char *arg)
{
  return strcmp(arg, "-h") == 0 || strcmp(arg, "--help") == 0;
}

typedef enum { Q_NONE, Q_RATE, Q_TIME, Q_NALPHA } qkind;

static const struct { qkind kind; const char *unit; double scale; } level_units[] = {
  {Q_RATE, "rad/s", 1.0}, {Q_RATE, "1/s", 1.0}, {Q_RATE, "/s", 1.0},
  {Q_RATE, "deg/s", 0.017453292519943295}, {Q_RATE, "Hz", 6.283185307179586},
  {Q_TIME, "s", 1.0}, {Q_TIME, "ms", 1e-3}, {Q_TIME, "min", 60.0},
  {Q_NALPHA, "g/rad", 1.0}, {Q_NALPHA, "g/deg", 57.29577951308232},
};

/* "0.43", "0.43rad/s", "0.43 rad/s" -> SI. Returns 0, or prints a usage message and returns 1. */
static int level_quantity(const char *opt, const char *text, qkind kind, double *si)
{
  char *end = NULL;
  double v = strtod(text, &end);
  if (end == text || !isfinite(v))
    return level_usage("%s: expected a number, got \"%s\"", opt, text), 1;
  while (*end == ' ') end++;
  if (*end == '\0') { *si = v; return 0; }
  for (size_t i = 0; i < sizeof level_units / sizeof level_units[0]; i++)
    if (level_units[i].kind == kind && strcmp(end, level_units[i].unit) == 0) {
      *si = v * level_units[i].scale;
      return 0;
    }
  static const char *const want[] = {"no unit", "rad/s, 1/s, deg/s or Hz", "s, ms or min",
                                     "g/rad or g/deg"};
  return level_usage("%s: unknown unit \"%s\" in \"%s\" (expected %s)", opt, end, text, want[kind]), 1;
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

static void json_string(const char *s)
{
  putchar('"');
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\') printf("\\%c", c);
    else if (c < 0x20) printf("\\u%04x", c);
    else putchar(c);
  }
  putchar('"');
}

static void json_number(double v)
{
  if (isfinite(v)) printf("%.10g", v);
  else printf("null");
}

static void print_json(const hq_level_result *r, const level_args *a)
{
  printf("{\"criterion\":");
  json_string(r->criterion);
  printf(",\"class\":");
  if (a->seen & O_CLASS) json_string(hq_criteria_class_name(a->cls));
  else printf("null");
  printf(",\"category\":");
  if (a->cat_seen) json_string(hq_criteria_category_name(a->cat));
  else printf("null");
  printf(",\"level\":%d,\"value\":", r->level);
  json_number(r->value);
  printf(",\"limits\":[");
  for (int lv = 0; lv < 3; lv++) {
    printf("%s{\"level\":%d,\"min\":", lv ? "," : "", lv + 1);
    json_number(r->min[lv]);
    printf(",\"max\":");
    json_number(r->max[lv]);
    printf("}");
  }
  printf("],\"terms\":[");
  for (int i = 0; i < r->nterms; i++) {
    const hq_level_term *t = &r->term[i];
    printf("%s{\"name\":", i ? "," : "");
    json_string(t->name);
    printf(",\"unit\":");
    json_string(t->unit);
    printf(",\"value\":");
    json_number(t->value);
    printf(",\"strict\":%s,\"level\":%d,\"min\":[", t->strict ? "true" : "false", t->level);
    for (int lv = 0; lv < 3; lv++) { if (lv) putchar(','); json_number(t->min[lv]); }
    printf("],\"max\":[");
    for (int lv = 0; lv < 3; lv++) { if (lv) putchar(','); json_number(t->max[lv]); }
    printf("]}");
  }
  printf("],\"rule\":");
  json_string(r->rule);
  printf(",\"note\":");
  json_string(r->note);
  printf(",\"source\":");
  json_string(r->source);
  printf("}\n");
}

/* ---- the command ---- */

int hq_cmd_level(int argc, char **argv)
{
  if (argc < 2) return level_usage("missing CRITERION");
  if (level_is_help(argv[1])) { fputs(level_help, stdout); return 0; }
  int c = -1;
  for (size_t i = 0; i < sizeof level_criteria / sizeof level_criteria[0]; i++)
    if (strcmp(argv[1], level_criteria[i].name) == 0) c = (int)i;
  if (c < 0)
    return level_usage("unknown criterion \"%s\" (expected short-period, cap, phugoid, roll-mode, "
                       "spiral, roll-spiral, dutch-roll or roll-performance)", argv[1]);

  level_args a;
  memset(&a, 0, sizeof a);
  a.phi_beta = NAN;
  for (int i = 2; i < argc; i++) {
    const char *arg = argv[i];
    if (level_is_help(arg)) { fputs(level_help, stdout); return 0; }
    if (strcmp(arg, "--json") == 0) { a.json = 1; continue; }
    const char *eq = strchr(arg, '=');
    size_t len = eq ? (size_t)(eq - arg) : strlen(arg);
    int o = -1;
    for (size_t k = 0; k < sizeof level_opts / sizeof level_opts[0]; k++)
      if (strlen(level_opts[k].name) == len && strncmp(arg, level_opts[k].name, len) == 0) o = (int)k;
    if (o < 0) return level_usage("unknown option \"%s\"", arg);
    unsigned bit = level_opts[o].bit;
    if (!((level_criteria[c].required | level_criteria[c].optional) & bit))
      return level_usage("%s does not apply to %s", level_opts[o].name, level_criteria[c].name);
    if ((a.seen & bit) && bit != O_CATEGORY)
      return level_usage("%s given twice", level_opts[o].name);
    a.seen |= bit;
    if (!level_opts[o].takes_value) {
      if (eq) return level_usage("%s takes no value", level_opts[o].name);
      if (bit == O_STABLE) a.t2 = INFINITY;
      if (bit == O_COGA) a.co_ga = 1;
      continue;
    }
    const char *val = eq ? eq + 1 : (i + 1 < argc ? argv[++i] : NULL);
    if (!val) return level_usage("%s needs a value", level_opts[o].name);
    if (level_set(&a, o, val)) return HQ_EUSAGE;
  }
  unsigned missing = level_criteria[c].required & ~a.seen;
  if (missing)
    for (size_t k = 0; k < sizeof level_opts / sizeof level_opts[0]; k++)
      if (missing & level_opts[k].bit)
        return level_usage("%s needs %s", level_criteria[c].name,
                           level_opts[k].bit == O_CATEGORY ? "--category (or --phase)" : level_opts[k].name);

  hq_level_result r;
  hq_diag d;
  hq_diag_clear(&d);
  hq_status s = HQ_OK;
  switch (level_criteria[c].id) {
  case C_SP: s = hq_criteria_short_period_damping(a.zeta, a.cat, &r, &d); break;
  case C_CAP: s = hq_criteria_cap(a.wn, a.n_alpha, a.cls, a.cat, &r, &d); break;
  case C_PHUGOID: s = hq_criteria_phugoid(a.zeta, a.wn, &r, &d); break;
  case C_ROLL: s = hq_criteria_roll_mode(a.tau, a.cls, a.cat, &r, &d); break;
  case C_SPIRAL:
    if (!(a.seen & (O_T2 | O_STABLE))) return level_usage("spiral needs --t2 or --stable");
    if ((a.seen & O_T2) && (a.seen & O_STABLE)) return level_usage("spiral takes --t2 or --stable, not both");
    s = hq_criteria_spiral(a.t2, (a.seen & O_STABLE) != 0, a.cat, &r, &d);
    break;
  case C_RS: s = hq_criteria_roll_spiral(a.zeta_wn, a.cat, &r, &d); break;
  case C_DR: {
    hq_dutch_roll_options opt = {a.co_ga, (a.seen & O_WAIVE) != 0};
    s = hq_criteria_dutch_roll(a.wn, a.zeta, a.phi_beta, a.cls, a.cat, &opt, &r, &d);
    break;
  }
  case C_RP:
    if (a.cls == HQ_CLASS_III && !(a.seen & O_SPEED))
      return level_usage("roll-performance for Class III needs --speed-range L, M or H");
    s = hq_criteria_roll_performance(a.time, a.speed, a.cls, a.cat, &r, &d);
    break;
  }
  /* Every input of this command is a command-line argument: bad values are usage errors. */
  if (s == HQ_EINPUT) return level_usage("%s", d.message);
  if (s != HQ_OK) {
    fprintf(stderr, "hqkit level: %s: %s\n", hq_status_name(s), d.message);
    return s;
  }
  if (a.json) print_json(&r, &a);
  else print_text(&r, &a);
  return 0;
}
