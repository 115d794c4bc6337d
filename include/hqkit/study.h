/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The study module: analysis files, running a study over its conditions, reports, regression checks. */
#ifndef HQKIT_STUDY_MODULE_H
#define HQKIT_STUDY_MODULE_H

#include "hqkit/study/analysis.h"
#include "hqkit/study/run.h"
#include "hqkit/study/regress.h"

#endif
