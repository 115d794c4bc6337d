/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Plots written as self-contained SVG: time histories (line plots of several series),
 * scatter charts with marker shapes, labelled points and filled/outlined regions (Level
 * boundaries), and a complex-plane root map. Axes get ticks at "nice" numbers (1, 2, 5 x 10^k),
 * labels carry units, series take the Okabe-Ito colour-blind-safe palette (and dash patterns, so
 * they stay apart in grey). Output is deterministic: the same plot gives the same bytes (fixed
 * number formats, no time stamps, ids from the plot's id prefix). */
#ifndef HQKIT_SVG_H
#define HQKIT_SVG_H

#include <stdio.h>

#include "hqkit/core/diag.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  HQ_MARK_CIRCLE = 0,
  HQ_MARK_SQUARE,
  HQ_MARK_TRIANGLE,
  HQ_MARK_DIAMOND,
  HQ_MARK_TRIANGLE_DOWN,
  HQ_MARK_CROSS,
  HQ_MARK_PLUS,
  HQ_MARK_NMARKERS
} hq_marker;

#define HQ_PLOT_NCOLORS 8
/* Okabe & Ito (2008), "Color Universal Design": the series colours in order, "#rrggbb". */
const char *hq_plot_color(int i);

typedef struct hq_plot hq_plot;

/* A plot of width x height pixels (0, 0: 720 x 450). NULL if out of memory. */
hq_plot *hq_plot_alloc(int width, int height);
void hq_plot_free(hq_plot *p);

/* Title and axis labels, units included ("time [s]"); strings are copied, NULL clears. */
hq_status hq_plot_set_title(hq_plot *p, const char *title);
hq_status hq_plot_set_labels(hq_plot *p, const char *xlabel, const char *ylabel);
/* Axis ranges; NaN bounds are taken from the data (and rounded out to ticks). */
void hq_plot_set_xrange(hq_plot *p, double lo, double hi);
void hq_plot_set_yrange(hq_plot *p, double lo, double hi);
/* Prefix of the ids inside the SVG (clip path): distinct per plot when several are embedded in
 * one HTML page. Default "hqplot". Letters, digits, '-' and '_' only. */
hq_status hq_plot_set_id(hq_plot *p, const char *id);
/* Draw the lines x = 0 and y = 0 when inside the ranges (root maps). */
void hq_plot_set_zero_axes(hq_plot *p, int on);

/* A polyline through n points (copied), next palette colour and dash pattern; label in the
 * legend (NULL: none). Non-finite points break the line. */
hq_status hq_plot_line(hq_plot *p, const char *label, const double *x, const double *y, int n);
/* n markers of one shape (copied), next palette colour; label in the legend. */
hq_status hq_plot_scatter(hq_plot *p, const char *label, const double *x, const double *y, int n,
                          hq_marker m);
/* A polygon (n >= 3 vertices): filled with a light tint of colour (palette index) when fill,
 * outlined always; label in the legend. */
hq_status hq_plot_region(hq_plot *p, const char *label, const double *x, const double *y, int n,
                         int color, int fill);
/* A polygon like hq_plot_region, filled with colour (palette index) at fill_opacity (0: outline
 * only, 1: solid; HQ_EINPUT outside 0..1): plan views, filled areas. */
hq_status hq_plot_polygon(hq_plot *p, const char *label, const double *x, const double *y, int n, int color,
                          double fill_opacity);
/* hq_plot_scatter with a given palette colour instead of the next one (series drawn twice, e.g.
 * linear model and nonlinear run, keep one colour). */
hq_status hq_plot_scatter_color(hq_plot *p, const char *label, const double *x, const double *y, int n,
                                hq_marker m, int color);
/* Equal scales: a data unit is the same length on both axes (the shorter range is widened about
 * its centre); for drawings such as plan views. */
void hq_plot_set_equal_scale(hq_plot *p, int on);
/* The y axis grows downwards (a plan view with the nose up and x aft). */
void hq_plot_set_yflip(hq_plot *p, int on);

/* Text at a data point, offset a few pixels up and right (labelled points, region names). */
hq_status hq_plot_text(hq_plot *p, double x, double y, const char *text);

/* Root map: axes "real [1/s]" and "imaginary [rad/s]", zero axes on, and one marker set per
 * condition: hq_plot_rootmap_add(p, "M 0.25 MLW", re, im, n, marker). */
hq_status hq_plot_rootmap_init(hq_plot *p, const char *title);
hq_status hq_plot_rootmap_add(hq_plot *p, const char *label, const double *re, const double *im, int n,
                              hq_marker m);

/* Write the SVG document. HQ_EIO if the stream reports an error, HQ_EINPUT if there is
 * nothing to draw or a range is empty. */
hq_status hq_plot_write(const hq_plot *p, FILE *f, hq_diag *d);

/* "Nice" ticks covering [lo, hi]: step 1, 2 or 5 x 10^k giving about target ticks; fills
 * *first, *step and returns the tick count (0 if lo, hi are not finite or lo > hi). */
int hq_plot_nice_ticks(double lo, double hi, int target, double *first, double *step);

#ifdef __cplusplus
}
#endif
#endif
