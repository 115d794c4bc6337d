/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "hqkit/core/diag.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void hq_diag_clear(hq_diag *d)
{
  if (d) memset(d, 0, sizeof *d);
}

hq_status hq_diag_set(hq_diag *d, hq_status status, const char *file, int line, int column,
                      const char *fmt, ...)
{
  if (!d) return status;
  d->status = status;
  snprintf(d->file, sizeof d->file, "%s", file ? file : "");
  d->line = line;
  d->column = column;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(d->message, sizeof d->message, fmt, ap);
  va_end(ap);
  return status;
}

void hq_diag_format(const hq_diag *d, char *buf, size_t n)
{
  if (d->file[0] && d->line > 0 && d->column > 0)
    snprintf(buf, n, "%s:%d:%d: error: %s", d->file, d->line, d->column, d->message);
  else if (d->file[0] && d->line > 0)
    snprintf(buf, n, "%s:%d: error: %s", d->file, d->line, d->message);
  else if (d->file[0])
    snprintf(buf, n, "%s: error: %s", d->file, d->message);
  else
    snprintf(buf, n, "error: %s", d->message);
}

const char *hq_status_name(hq_status s)
{
  switch (s) {
  case HQ_OK: return "ok";
  case HQ_EUSAGE: return "usage error";
  case HQ_EINPUT: return "input error";
  case HQ_ENUMERIC: return "numerical failure";
  case HQ_EIO: return "i/o error";
  case HQ_EREGRESS: return "regression";
  case HQ_ERANGE: return "out of table range";
  case HQ_ENOMEM: return "out of memory";
  case HQ_EINTERNAL: return "internal error";
  }
  return "unknown status";
}
