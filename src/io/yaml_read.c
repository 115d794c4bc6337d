/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Typed access to YAML nodes, each failure naming file:line:column. */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "hqkit/io.h"

hq_status hq_yread_scalar(const hq_yread *L, hq_ynode *n, const char *what)
{
  if (!n || n->kind != HQ_YNODE_SCALAR)
    return hq_ynode_error(L->doc, n, L->d, "%s: expected a single value, got a %s", what,
                          n && n->kind == HQ_YNODE_SEQUENCE ? "list" : "mapping");
  return HQ_OK;
}

hq_status hq_yread_quantity(const hq_yread *L, hq_ynode *n, hq_dim dim, double *si)
{
  hq_status s = hq_yread_scalar(L, n, "quantity");
  if (s) return s;
  char err[300];
  int off = 0;
  s = hq_quantity_parse(n->text, dim, 1, si, &off, err, sizeof err);
  if (s)
    return hq_diag_set(L->d, HQ_EINPUT, L->doc->path, n->line, n->column + (off > 0 ? off : 0), "%s", err);
  return HQ_OK;
}

hq_status hq_yread_require(const hq_yread *L, hq_ynode *m, const char *key, const char *what, hq_ynode **out)
{
  *out = hq_ynode_get(m, key);
  if (!*out) return hq_ynode_error(L->doc, m, L->d, "missing key '%s' in %s", key, what);
  return HQ_OK;
}

hq_status hq_yread_key_quantity(const hq_yread *L, hq_ynode *m, const char *key, hq_dim dim, int required,
                               double *si)
{
  hq_ynode *n = hq_ynode_get(m, key);
  if (!n) return required ? hq_ynode_error(L->doc, m, L->d, "missing key '%s'", key) : HQ_OK;
  return hq_yread_quantity(L, n, dim, si);
}

hq_status hq_yread_key_name(const hq_yread *L, hq_ynode *m, const char *key, int required, char *out, size_t n)
{
  hq_ynode *v = hq_ynode_get(m, key);
  if (!v) return required ? hq_ynode_error(L->doc, m, L->d, "missing key '%s'", key) : HQ_OK;
  hq_status s = hq_yread_scalar(L, v, key);
  if (s) return s;
  size_t len = strlen(v->text);
  if (len == 0 || len >= n)
    return hq_ynode_error(L->doc, v, L->d, "%s: a name of 1 to %zu characters is needed", key, n - 1);
  for (size_t i = 0; i < len; i++) {
    unsigned char c = (unsigned char)v->text[i];
    if (!(isalnum(c) || c == '_' || c == '-' || (c == '.' && i > 0)) || (i == 0 && !isalpha(c)))
      return hq_diag_set(L->d, HQ_EINPUT, L->doc->path, v->line, v->column + (int)i,
                         "%s: '%s' is not a name (letters, digits, '_' and '-', starting with a letter)", key,
                         v->text);
  }
  memcpy(out, v->text, len + 1);
  return HQ_OK;
}

hq_status hq_yread_key_text(const hq_yread *L, hq_ynode *m, const char *key, char *out, size_t n)
{
  hq_ynode *v = hq_ynode_get(m, key);
  if (!v) return HQ_OK;
  hq_status s = hq_yread_scalar(L, v, key);
  if (s) return s;
  /* a text that does not fit is an error, not a silent cut */
  if (strlen(v->text) >= n)
    return hq_ynode_error(L->doc, v, L->d, "%s: %zu characters, at most %zu", key, strlen(v->text), n - 1);
  snprintf(out, n, "%s", v->text);
  return HQ_OK;
}

hq_status hq_yread_expect(const hq_yread *L, hq_ynode *n, hq_ynode_kind kind, const char *what)
{
  static const char *const kinds[] = {"a single value", "a list", "a mapping (key: value)"};
  if (!n || n->kind != kind)
    return hq_ynode_error(L->doc, n, L->d, "%s: expected %s, got %s", what, kinds[kind],
                          n ? kinds[n->kind] : "nothing");
  return HQ_OK;
}

