/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The linear module: numerical Jacobians and linear models of the aircraft, state-space objects, eigen-analysis and mode naming. */
#ifndef HQKIT_LINEAR_MODULE_H
#define HQKIT_LINEAR_MODULE_H

#include "hqkit/linear/statespace.h"
#include "hqkit/linear/linearize.h"
#include "hqkit/linear/modes.h"

#endif
