/* SPDX-License-Identifier: GPL-3.0-or-later */
/* JSON writer: exact bytes for nesting, empty containers, escaping, number formatting. */
#define _POSIX_C_SOURCE 200809L
#include "hqkit/core/json.h"

#include <stdlib.h>

#include "check.h"

static char *buf;
static size_t len;

static hq_json *start(hq_json *j)
{
  FILE *f = open_memstream(&buf, &len);
  if (!f) exit(2);
  hq_json_init(j, f);
  return j;
}

/* Close the stream and return its bytes (caller frees). */
static char *stop(hq_json *j)
{
  fclose(j->f);
  return buf;
}

int main(void)
{
  hq_json j;
  char *s;

  /* nested document */
  start(&j);
  hq_json_begin_object(&j);
  hq_json_key(&j, "name");
  hq_json_string(&j, "F-16");
  hq_json_key(&j, "level");
  hq_json_int(&j, 1);
  hq_json_key(&j, "ok");
  hq_json_bool(&j, 1);
  hq_json_key(&j, "bad");
  hq_json_bool(&j, 0);
  hq_json_key(&j, "none");
  hq_json_null(&j);
  hq_json_key(&j, "alpha");
  hq_json_quantity(&j, 2.5, "deg");
  hq_json_key(&j, "list");
  hq_json_begin_array(&j);
  hq_json_number(&j, 1);
  hq_json_number(&j, 0.1);
  hq_json_begin_object(&j);
  hq_json_key(&j, "x");
  hq_json_number(&j, -3);
  hq_json_end_object(&j);
  hq_json_end_array(&j);
  hq_json_key(&j, "empty_a");
  hq_json_begin_array(&j);
  hq_json_end_array(&j);
  hq_json_key(&j, "empty_o");
  hq_json_begin_object(&j);
  hq_json_end_object(&j);
  hq_json_end_object(&j);
  hq_json_finish(&j);
  s = stop(&j);
  CHECK_STR(s, "{\n"
               "  \"name\": \"F-16\",\n"
               "  \"level\": 1,\n"
               "  \"ok\": true,\n"
               "  \"bad\": false,\n"
               "  \"none\": null,\n"
               "  \"alpha\": {\"value\": 2.5, \"unit\": \"deg\"},\n"
               "  \"list\": [\n"
               "    1,\n"
               "    0.1,\n"
               "    {\n"
               "      \"x\": -3\n"
               "    }\n"
               "  ],\n"
               "  \"empty_a\": [],\n"
               "  \"empty_o\": {}\n"
               "}\n");
  free(s);

  /* numbers: %.10g, integers without decimals, -0 as 0, NaN/Inf as null */
  start(&j);
  hq_json_begin_array(&j);
  hq_json_number(&j, 3.0);
  hq_json_number(&j, -0.0);
  hq_json_number(&j, 1.0 / 3.0);
  hq_json_number(&j, 123456789012.0);
  hq_json_number(&j, 1e-7);
  hq_json_number(&j, -2.5e20);
  hq_json_number(&j, NAN);
  hq_json_number(&j, INFINITY);
  hq_json_number(&j, -INFINITY);
  hq_json_int(&j, -42);
  hq_json_quantity(&j, NAN, "m");
  hq_json_quantity(&j, -0.0, "m");
  hq_json_end_array(&j);
  hq_json_finish(&j);
  s = stop(&j);
  CHECK_STR(s, "[\n  3,\n  0,\n  0.3333333333,\n  1.23456789e+11,\n  1e-07,\n  -2.5e+20,\n  null,\n  null,\n"
               "  null,\n  -42,\n  {\"value\": null, \"unit\": \"m\"},\n  {\"value\": 0, \"unit\": \"m\"}\n]\n");
  free(s);

  /* string escaping: quote, backslash, control characters; UTF-8 passes through */
  start(&j);
  hq_json_string(&j, "a\"b\\c\n\t\r\b\f\x01\x1f\x7f caf\xc3\xa9 /");
  hq_json_finish(&j);
  s = stop(&j);
  CHECK_STR(s, "\"a\\\"b\\\\c\\n\\t\\r\\b\\f\\u0001\\u001f\x7f caf\xc3\xa9 /\"\n");
  free(s);

  /* keys are escaped too; NULL string -> null */
  start(&j);
  hq_json_begin_object(&j);
  hq_json_key(&j, "we\"ird");
  hq_json_string(&j, NULL);
  hq_json_end_object(&j);
  hq_json_finish(&j);
  s = stop(&j);
  CHECK_STR(s, "{\n  \"we\\\"ird\": null\n}\n");
  free(s);

  /* top-level scalar and top-level empty array */
  start(&j);
  hq_json_number(&j, 42);
  hq_json_finish(&j);
  s = stop(&j);
  CHECK_STR(s, "42\n");
  free(s);
  start(&j);
  hq_json_begin_array(&j);
  hq_json_end_array(&j);
  hq_json_finish(&j);
  s = stop(&j);
  CHECK_STR(s, "[]\n");
  free(s);

  /* nesting beyond HQ_JSON_MAXDEPTH-1 levels: the too-deep container becomes null, the rest stays valid */
  start(&j);
  for (int i = 0; i < 40; i++) hq_json_begin_array(&j);
  hq_json_number(&j, 1);
  for (int i = 0; i < 40; i++) hq_json_end_array(&j);
  hq_json_finish(&j);
  s = stop(&j);
  {
    int opens = 0, closes = 0;
    for (const char *q = s; *q; q++) opens += *q == '[', closes += *q == ']';
    CHECK(opens == HQ_JSON_MAXDEPTH - 1 && closes == HQ_JSON_MAXDEPTH - 1);
    CHECK(strstr(s, "null") != NULL && strchr(s, '1') == NULL);
    CHECK(s[strlen(s) - 2] == ']' && j.depth == 0);
  }
  free(s);
  /* one-line containers: inside a pretty document, nested, empty; pretty again after */
  start(&j);
  hq_json_begin_object(&j);
  hq_json_key(&j, "states");
  hq_json_begin_array_inline(&j);
  hq_json_begin_object(&j);   /* nested: on the line too */
  hq_json_key(&j, "name");
  hq_json_string(&j, "VT");
  hq_json_key(&j, "unit");
  hq_json_string(&j, "ft/s");
  hq_json_end_object(&j);
  hq_json_begin_object_inline(&j);
  hq_json_end_object(&j);
  hq_json_quantity(&j, 1, "m");
  hq_json_end_array(&j);
  hq_json_key(&j, "A");
  hq_json_begin_array(&j);
  hq_json_begin_array_inline(&j);
  hq_json_number(&j, 1);
  hq_json_number(&j, -2);
  hq_json_end_array(&j);
  hq_json_begin_array_inline(&j);
  hq_json_end_array(&j);
  hq_json_end_array(&j);
  hq_json_key(&j, "after");
  hq_json_begin_array(&j);
  hq_json_int(&j, 3);
  hq_json_end_array(&j);
  hq_json_end_object(&j);
  hq_json_finish(&j);
  s = stop(&j);
  CHECK_STR(s, "{\n"
               "  \"states\": [{\"name\": \"VT\", \"unit\": \"ft/s\"}, {}, {\"value\": 1, \"unit\": \"m\"}],\n"
               "  \"A\": [\n"
               "    [1, -2],\n"
               "    []\n"
               "  ],\n"
               "  \"after\": [\n"
               "    3\n"
               "  ]\n"
               "}\n");
  CHECK(j.depth == 0 && j.inline_from == 0);
  free(s);

  /* chosen digits; HQ_JSON_EXACT: shortest that reads back; NaN, Inf and -0 as always */
  start(&j);
  hq_json_begin_array_inline(&j);
  hq_json_number_digits(&j, 1.0 / 3.0, 6);
  hq_json_number_digits(&j, 0.1, 17);
  hq_json_number_digits(&j, 0.1, HQ_JSON_EXACT);
  hq_json_number_digits(&j, 57.29577951308232, HQ_JSON_EXACT);
  hq_json_number_digits(&j, 0.1 + 0.2, HQ_JSON_EXACT);
  hq_json_number_digits(&j, -0.0, HQ_JSON_EXACT);
  hq_json_number_digits(&j, -0.0, 6);
  hq_json_number_digits(&j, NAN, HQ_JSON_EXACT);
  hq_json_number_digits(&j, -INFINITY, 6);
  hq_json_number_digits(&j, 2.5, 40);
  hq_json_end_array(&j);
  hq_json_finish(&j);
  s = stop(&j);
  CHECK_STR(s, "[0.333333, 0.10000000000000001, 0.1, 57.29577951308232, 0.30000000000000004, 0, 0, null, null, "
               "2.5]\n");
  free(s);
  CHECK_DONE();
}
