/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A streaming JSON writer with stable formatting (deterministic bytes: numbers printed
 * with %.10g unless asked otherwise, keys in the order written, two-space indentation;
 * containers opened with the _inline calls are written on one line). */
#ifndef HQKIT_JSON_H
#define HQKIT_JSON_H

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HQ_JSON_MAXDEPTH 32

typedef struct {
  FILE *f;
  int depth;
  int count[HQ_JSON_MAXDEPTH];   /* items written at each level */
  int pending_key;               /* a key was written, its value comes next */
  int inline_from;               /* 0, or the depth of the outermost container kept on one line */
} hq_json;

void hq_json_init(hq_json *j, FILE *f);
void hq_json_begin_object(hq_json *j);
void hq_json_end_object(hq_json *j);
void hq_json_begin_array(hq_json *j);
void hq_json_end_array(hq_json *j);
/* The container and everything in it on one line, items separated by ", ", e.g.
 * [1, 2] or {"name": "VT", "unit": "ft/s"} (matrix rows, small records); closed by
 * hq_json_end_object / hq_json_end_array. */
void hq_json_begin_object_inline(hq_json *j);
void hq_json_begin_array_inline(hq_json *j);
void hq_json_key(hq_json *j, const char *key);
void hq_json_string(hq_json *j, const char *s);    /* escapes " \ and control characters */
void hq_json_number(hq_json *j, double v);         /* NaN and Inf are written as null */
/* Like hq_json_number with %.<digits>g (1..17); HQ_JSON_EXACT: the shortest of 15..17 digits
 * that reads back as the same double. */
#define HQ_JSON_EXACT 0
void hq_json_number_digits(hq_json *j, double v, int digits);
void hq_json_int(hq_json *j, long v);
void hq_json_bool(hq_json *j, int v);
void hq_json_null(hq_json *j);
/* {"value": v, "unit": "deg"} */
void hq_json_quantity(hq_json *j, double v, const char *unit);
/* ends the document with a newline */
void hq_json_finish(hq_json *j);

#ifdef __cplusplus
}
#endif
#endif
