/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Names of the 21 independent entries of an apparent-mass matrix (models/README.md, "Apparent
 * mass"): the model loader reads them, hqkit vlm writes them. */
#ifndef HQKIT_APPARENT_MASS_KEY_H
#define HQKIT_APPARENT_MASS_KEY_H

#ifdef __cplusplus
extern "C" {
#endif

#define HQ_APPARENT_MASS_NKEYS 21

/* Key k (0..20: uu vv ww uv uw vw, up uq ur vp vq vr wp wq wr, pp qq rr pq pr qr) with its row i
 * and column j over (u v w p q r) and the power of length of its unit (3, 4 or 5); NULL outside
 * 0..20. i, j, power may be NULL. */
const char *hq_apparent_mass_key(int k, int *i, int *j, int *power);

#ifdef __cplusplus
}
#endif
#endif
