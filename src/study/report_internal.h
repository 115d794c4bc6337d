/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The figures of a study report (report_plots.c), used by report.c. */
#ifndef HQKIT_REPORT_INTERNAL_H
#define HQKIT_REPORT_INTERNAL_H

#include <stdio.h>

#include "hqkit/study/run.h"

hq_status hq_report_dutch_roll_chart(FILE *f, const hq_analysis *a, const hq_study *s, hq_category cat, hq_diag *d);
hq_status hq_report_root_map(FILE *f, const hq_analysis *a, const hq_study *s, hq_diag *d);
hq_status hq_report_dutch_roll_histories(FILE *f, const hq_analysis *a, const hq_study *s, int condition, hq_diag *d);

#endif
