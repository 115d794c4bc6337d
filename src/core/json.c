/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Streaming JSON writer. Layout: one item per line, two-space indentation, empty
 * containers as {} and [], quantities and the _inline containers on one line. Output bytes
 * depend only on the calls made (numbers %.10g or the digits asked for, in the C locale,
 * negative zero as 0), so reports compare byte for byte. */
#include "hqkit/core/json.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void hq_json_init(hq_json *j, FILE *f)
{
  memset(j, 0, sizeof *j);
  j->f = f;
}

/* Levels deeper than HQ_JSON_MAXDEPTH-1 are a caller bug: their content is dropped and the
 * container is written as null, so the document stays valid. */
static int suppressed(const hq_json *j) { return j->depth >= HQ_JSON_MAXDEPTH; }

static void indent(hq_json *j, int depth)
{
  fputc('\n', j->f);
  for (int i = 0; i < depth; i++) fputs("  ", j->f);
}

/* Separator and indentation before a value (or a key) at the current level. */
static void before_item(hq_json *j)
{
  if (j->pending_key) {
    j->pending_key = 0;
    return;
  }
  if (j->depth > 0) {
    if (j->inline_from && j->depth >= j->inline_from) {
      if (j->count[j->depth] > 0) fputs(", ", j->f);
    } else {
      if (j->count[j->depth] > 0) fputc(',', j->f);
      indent(j, j->depth);
    }
  }
  j->count[j->depth]++;
}

static void write_string(FILE *f, const char *s)
{
  fputc('"', f);
  for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
    switch (*p) {
    case '"': fputs("\\\"", f); break;
    case '\\': fputs("\\\\", f); break;
    case '\b': fputs("\\b", f); break;
    case '\f': fputs("\\f", f); break;
    case '\n': fputs("\\n", f); break;
    case '\r': fputs("\\r", f); break;
    case '\t': fputs("\\t", f); break;
    default:
      if (*p < 0x20) fprintf(f, "\\u%04x", *p);
      else fputc(*p, f);
    }
  }
  fputc('"', f);
}

static void write_number_digits(FILE *f, double v, int digits)
{
  if (!isfinite(v)) {
    fputs("null", f);
    return;
  }
  if (v == 0.0) v = 0.0; /* -0 -> 0 */
  if (digits > 0) {
    fprintf(f, "%.*g", digits > 17 ? 17 : digits, v);
    return;
  }
  char buf[40];
  for (int prec = 15; prec <= 17; prec++) {
    snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (strtod(buf, NULL) == v) break;
  }
  fputs(buf, f);
}

static void write_number(FILE *f, double v) { write_number_digits(f, v, 10); }

static void open_container(hq_json *j, char c, int on_one_line)
{
  if (suppressed(j)) {
    j->depth++;
    return;
  }
  before_item(j);
  if (j->depth + 1 >= HQ_JSON_MAXDEPTH) {
    fputs("null", j->f);
    j->depth = HQ_JSON_MAXDEPTH; /* suppress until the matching end */
    return;
  }
  fputc(c, j->f);
  j->depth++;
  j->count[j->depth] = 0;
  if (on_one_line && !j->inline_from) j->inline_from = j->depth;
}

/* After closing a container: leave one-line mode when its outermost container is closed. */
static void end_inline(hq_json *j)
{
  if (j->inline_from > j->depth) j->inline_from = 0;
}

static void close_container(hq_json *j, char c)
{
  if (j->depth <= 0) return;
  if (j->depth > HQ_JSON_MAXDEPTH) {
    j->depth--;
    return;
  }
  if (j->depth == HQ_JSON_MAXDEPTH) {
    j->depth = HQ_JSON_MAXDEPTH - 1;
    j->pending_key = 0;
    end_inline(j);
    return;
  }
  int had = j->count[j->depth] > 0;
  int on_one_line = j->inline_from && j->depth >= j->inline_from;
  j->depth--;
  j->pending_key = 0;
  end_inline(j);
  if (had && !on_one_line) indent(j, j->depth);
  fputc(c, j->f);
}

void hq_json_begin_object(hq_json *j) { open_container(j, '{', 0); }
void hq_json_end_object(hq_json *j) { close_container(j, '}'); }
void hq_json_begin_array(hq_json *j) { open_container(j, '[', 0); }
void hq_json_end_array(hq_json *j) { close_container(j, ']'); }
void hq_json_begin_object_inline(hq_json *j) { open_container(j, '{', 1); }
void hq_json_begin_array_inline(hq_json *j) { open_container(j, '[', 1); }

void hq_json_key(hq_json *j, const char *key)
{
  if (suppressed(j)) return;
  before_item(j);
  write_string(j->f, key ? key : "");
  fputs(": ", j->f);
  j->pending_key = 1;
}

void hq_json_string(hq_json *j, const char *s)
{
  if (suppressed(j)) return;
  before_item(j);
  if (s) write_string(j->f, s);
  else fputs("null", j->f);
}

void hq_json_number(hq_json *j, double v)
{
  if (suppressed(j)) return;
  before_item(j);
  write_number(j->f, v);
}

void hq_json_number_digits(hq_json *j, double v, int digits)
{
  if (suppressed(j)) return;
  before_item(j);
  write_number_digits(j->f, v, digits);
}

void hq_json_int(hq_json *j, long v)
{
  if (suppressed(j)) return;
  before_item(j);
  fprintf(j->f, "%ld", v);
}

void hq_json_bool(hq_json *j, int v)
{
  if (suppressed(j)) return;
  before_item(j);
  fputs(v ? "true" : "false", j->f);
}

void hq_json_null(hq_json *j)
{
  if (suppressed(j)) return;
  before_item(j);
  fputs("null", j->f);
}

void hq_json_quantity(hq_json *j, double v, const char *unit)
{
  if (suppressed(j)) return;
  before_item(j);
  fputs("{\"value\": ", j->f);
  write_number(j->f, v);
  fputs(", \"unit\": ", j->f);
  write_string(j->f, unit ? unit : "");
  fputc('}', j->f);
}

void hq_json_finish(hq_json *j)
{
  fputc('\n', j->f);
}
