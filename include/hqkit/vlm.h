/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The vlm module: AVL geometry files, the vortex lattice, and model tables from it. */
#ifndef HQKIT_VLM_MODULE_H
#define HQKIT_VLM_MODULE_H

#include "hqkit/vlm/avl.h"
#include "hqkit/vlm/lattice.h"
#include "hqkit/vlm/tables.h"

#endif
