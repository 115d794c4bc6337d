/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the analysis loader's parts share (private to src/study): analysis_load.c reads the file
 * and calls the readers of the keys that have a file of their own. */
#ifndef HQKIT_ANALYSIS_INTERNAL_H
#define HQKIT_ANALYSIS_INTERNAL_H

#include "hqkit/io.h"
#include "hqkit/study/analysis.h"

/* `manoeuvres:` (list may be NULL: none) and `manoeuvre_settings:` (settings may be NULL: the
 * defaults), checked against the model and the conditions already read (analysis_manoeuvres.c;
 * format: analyses/README.md). */
hq_status hq_analysis_read_manoeuvres(const hq_yread *r, hq_analysis *a, hq_ynode *list, hq_ynode *settings);

/* `sizing:` (node may be NULL: none), checked against the geometry, the model and the manoeuvres'
 * searches (analysis_sizing.c). */
hq_status hq_analysis_read_sizing(const hq_yread *r, hq_analysis *a, hq_ynode *node);

#endif
