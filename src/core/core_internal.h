/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Internals of the core module shared by its parsers (expressions and quantities). */
#ifndef HQKIT_CORE_INTERNAL_H
#define HQKIT_CORE_INTERNAL_H

#include <stddef.h>

/* Length of the decimal number at s: [+-, when with_sign] digits [. digits] [e [+-] digits], or
 * . digits; 0 if none. An exponent without digits is left out ("2e" scans as "2"), so that the
 * unit or operator after a number is read as such. Both parsers use it: one number syntax. */
size_t hq_core_scan_decimal(const char *s, int with_sign);

#endif
