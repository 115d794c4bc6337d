/* SPDX-License-Identifier: GPL-3.0-or-later */
/* A small SVG plot writer. The plot keeps copies of its series until written; writing is a
 * single pass that prints fixed-format numbers only, so the bytes depend on the data alone. */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hqkit/plot.h"

/* Okabe, M. and Ito, K. (2008), Color Universal Design, https://jfly.uni-koeln.de/color/:
 * blue, vermillion, bluish green, orange, reddish purple, sky blue, black, yellow (yellow last:
 * it is faint on white). */
static const char *const PALETTE[HQ_PLOT_NCOLORS] = {"#0072B2", "#D55E00", "#009E73", "#E69F00",
                                                     "#CC79A7", "#56B4E9", "#000000", "#F0E442"};
static const char *const DASHES[] = {NULL, "7 3", "2 2", "9 3 2 3", "4 4", "12 4"};
#define NDASH ((int)(sizeof DASHES / sizeof DASHES[0]))

const char *hq_plot_color(int i) { return PALETTE[((i % HQ_PLOT_NCOLORS) + HQ_PLOT_NCOLORS) % HQ_PLOT_NCOLORS]; }

enum { K_LINE, K_SCATTER, K_REGION };

typedef struct {
  int kind, n, color, dash, fill;
  double opacity;               /* region fill opacity */
  hq_marker marker;
  char *label;
  double *x, *y;
} item;

typedef struct {
  double x, y;
  char *text;
} note;

struct hq_plot {
  int w, h;
  char *title, *xlabel, *ylabel;
  char id[64];
  double xlo, xhi, ylo, yhi;
  int zero, equal, yflip;
  item *items;
  int nitems, capitems, nlines, nscatter;
  note *notes;
  int nnotes, capnotes;
};

static char *dup_or_null(const char *s) {
  if (!s) return NULL;
  size_t n = strlen(s) + 1;
  char *p = malloc(n);
  if (p) memcpy(p, s, n);
  return p;
}

hq_plot *hq_plot_alloc(int width, int height) {
  hq_plot *p = calloc(1, sizeof *p);
  if (!p) return NULL;
  p->w = width > 0 ? width : 720;
  p->h = height > 0 ? height : 450;
  strcpy(p->id, "hqplot");
  p->xlo = p->xhi = p->ylo = p->yhi = NAN;
  return p;
}

void hq_plot_free(hq_plot *p) {
  if (!p) return;
  for (int i = 0; i < p->nitems; i++) {
    free(p->items[i].label);
    free(p->items[i].x);
    free(p->items[i].y);
  }
  for (int i = 0; i < p->nnotes; i++) free(p->notes[i].text);
  free(p->items);
  free(p->notes);
  free(p->title);
  free(p->xlabel);
  free(p->ylabel);
  free(p);
}

static hq_status replace_str(char **dst, const char *s) {
  char *c = dup_or_null(s);
  if (s && !c) return HQ_ENOMEM;
  free(*dst);
  *dst = c;
  return HQ_OK;
}

hq_status hq_plot_set_title(hq_plot *p, const char *title) { return replace_str(&p->title, title); }

hq_status hq_plot_set_labels(hq_plot *p, const char *xlabel, const char *ylabel) {
  hq_status s = replace_str(&p->xlabel, xlabel);
  return s ? s : replace_str(&p->ylabel, ylabel);
}

void hq_plot_set_xrange(hq_plot *p, double lo, double hi) {
  p->xlo = lo;
  p->xhi = hi;
}

void hq_plot_set_yrange(hq_plot *p, double lo, double hi) {
  p->ylo = lo;
  p->yhi = hi;
}

hq_status hq_plot_set_id(hq_plot *p, const char *id) {
  size_t n = strlen(id);
  if (n == 0 || n >= sizeof p->id) return HQ_EINPUT;
  for (size_t i = 0; i < n; i++)
    if (!isalnum((unsigned char)id[i]) && id[i] != '-' && id[i] != '_') return HQ_EINPUT;
  memcpy(p->id, id, n + 1);
  return HQ_OK;
}

void hq_plot_set_zero_axes(hq_plot *p, int on) { p->zero = on != 0; }

static hq_status add_item(hq_plot *p, int kind, const char *label, const double *x, const double *y, int n) {
  if (n < 0 || (n > 0 && (!x || !y))) return HQ_EINPUT;
  if (p->nitems == p->capitems) {
    int cap = p->capitems ? 2 * p->capitems : 8;
    item *ni = realloc(p->items, (size_t)cap * sizeof *ni);
    if (!ni) return HQ_ENOMEM;
    p->items = ni;
    p->capitems = cap;
  }
  item *it = &p->items[p->nitems];
  memset(it, 0, sizeof *it);
  it->kind = kind;
  it->n = n;
  it->label = dup_or_null(label);
  it->x = malloc((size_t)(n ? n : 1) * sizeof *it->x);
  it->y = malloc((size_t)(n ? n : 1) * sizeof *it->y);
  if ((label && !it->label) || !it->x || !it->y) {
    free(it->label);
    free(it->x);
    free(it->y);
    return HQ_ENOMEM;
  }
  if (n) {
    memcpy(it->x, x, (size_t)n * sizeof *x);
    memcpy(it->y, y, (size_t)n * sizeof *y);
  }
  p->nitems++;
  return HQ_OK;
}

hq_status hq_plot_line(hq_plot *p, const char *label, const double *x, const double *y, int n) {
  hq_status s = add_item(p, K_LINE, label, x, y, n);
  if (s) return s;
  item *it = &p->items[p->nitems - 1];
  it->color = p->nlines % HQ_PLOT_NCOLORS;
  it->dash = p->nlines % NDASH;
  p->nlines++;
  return HQ_OK;
}

hq_status hq_plot_scatter(hq_plot *p, const char *label, const double *x, const double *y, int n,
                          hq_marker m) {
  if ((int)m < 0 || m >= HQ_MARK_NMARKERS) return HQ_EINPUT;
  hq_status s = add_item(p, K_SCATTER, label, x, y, n);
  if (s) return s;
  item *it = &p->items[p->nitems - 1];
  it->color = p->nscatter % HQ_PLOT_NCOLORS;
  it->marker = m;
  p->nscatter++;
  return HQ_OK;
}

hq_status hq_plot_region(hq_plot *p, const char *label, const double *x, const double *y, int n,
                         int color, int fill) {
  if (n < 3) return HQ_EINPUT;
  hq_status s = add_item(p, K_REGION, label, x, y, n);
  if (s) return s;
  item *it = &p->items[p->nitems - 1];
  it->color = ((color % HQ_PLOT_NCOLORS) + HQ_PLOT_NCOLORS) % HQ_PLOT_NCOLORS;
  it->fill = fill != 0;
  it->opacity = 0.15;
  return HQ_OK;
}

hq_status hq_plot_polygon(hq_plot *p, const char *label, const double *x, const double *y, int n, int color,
                          double fill_opacity) {
  if (!(fill_opacity >= 0 && fill_opacity <= 1)) return HQ_EINPUT;
  hq_status s = hq_plot_region(p, label, x, y, n, color, fill_opacity > 0);
  if (s) return s;
  p->items[p->nitems - 1].opacity = fill_opacity;
  return HQ_OK;
}

hq_status hq_plot_scatter_color(hq_plot *p, const char *label, const double *x, const double *y, int n,
                                hq_marker m, int color) {
  hq_status s = hq_plot_scatter(p, label, x, y, n, m);
  if (s) return s;
  p->items[p->nitems - 1].color = ((color % HQ_PLOT_NCOLORS) + HQ_PLOT_NCOLORS) % HQ_PLOT_NCOLORS;
  return HQ_OK;
}

void hq_plot_set_equal_scale(hq_plot *p, int on) { p->equal = on != 0; }
void hq_plot_set_yflip(hq_plot *p, int on) { p->yflip = on != 0; }

hq_status hq_plot_text(hq_plot *p, double x, double y, const char *text) {
  if (!text || !isfinite(x) || !isfinite(y)) return HQ_EINPUT;
  if (p->nnotes == p->capnotes) {
    int cap = p->capnotes ? 2 * p->capnotes : 8;
    note *nn = realloc(p->notes, (size_t)cap * sizeof *nn);
    if (!nn) return HQ_ENOMEM;
    p->notes = nn;
    p->capnotes = cap;
  }
  char *t = dup_or_null(text);
  if (!t) return HQ_ENOMEM;
  p->notes[p->nnotes++] = (note){x, y, t};
  return HQ_OK;
}

hq_status hq_plot_rootmap_init(hq_plot *p, const char *title) {
  hq_status s = hq_plot_set_title(p, title);
  if (!s) s = hq_plot_set_labels(p, "real [1/s]", "imaginary [rad/s]");
  p->zero = 1;
  return s;
}

hq_status hq_plot_rootmap_add(hq_plot *p, const char *label, const double *re, const double *im, int n,
                              hq_marker m) {
  return hq_plot_scatter(p, label, re, im, n, m);
}

/* ---- writing ------------------------------------------------------------------------- */

static void put_escaped(FILE *f, const char *s) {
  for (; *s; s++) {
    switch (*s) {
    case '&': fputs("&amp;", f); break;
    case '<': fputs("&lt;", f); break;
    case '>': fputs("&gt;", f); break;
    case '"': fputs("&quot;", f); break;
    case '\'': fputs("&apos;", f); break;
    default:
      if ((unsigned char)*s >= 0x20 || *s == '\t') fputc(*s, f);
    }
  }
}

/* Tick label with as many decimals as the step needs; never "-0". */
static void tick_label(char *buf, size_t n, double v, double step) {
  int dec = (int)ceil(-log10(step) - 1e-9);
  if (dec < 0) dec = 0;
  if (dec > 12) dec = 12;
  if (fabs(v) < 0.5 * step) v = 0;
  if (fabs(v) >= 1e7 || (v != 0 && fabs(v) < 1e-6)) snprintf(buf, n, "%.3g", v);
  else snprintf(buf, n, "%.*f", dec, v);
}

typedef struct {
  double x0, y0, pw, ph;        /* plot area in pixels */
  double xlo, xhi, ylo, yhi;    /* data range */
  int flip;                     /* y grows downwards */
} frame;

static double px(const frame *fr, double x) { return fr->x0 + (x - fr->xlo) / (fr->xhi - fr->xlo) * fr->pw; }
static double py(const frame *fr, double y) {
  double t = (y - fr->ylo) / (fr->yhi - fr->ylo) * fr->ph;
  return fr->flip ? fr->y0 + t : fr->y0 + fr->ph - t;
}

/* Data range of all items on one axis (0: x, 1: y) and the notes. */
static void data_range(const hq_plot *p, int axis, double *lo, double *hi) {
  *lo = INFINITY;
  *hi = -INFINITY;
  for (int i = 0; i < p->nitems; i++) {
    const double *v = axis ? p->items[i].y : p->items[i].x;
    for (int k = 0; k < p->items[i].n; k++)
      if (isfinite(v[k]) && isfinite(axis ? p->items[i].x[k] : p->items[i].y[k])) {
        *lo = fmin(*lo, v[k]);
        *hi = fmax(*hi, v[k]);
      }
  }
  for (int i = 0; i < p->nnotes; i++) {
    double v = axis ? p->notes[i].y : p->notes[i].x;
    *lo = fmin(*lo, v);
    *hi = fmax(*hi, v);
  }
}

/* Final range: given bounds kept, missing ones from the data rounded out to ticks. */
static int axis_range(const hq_plot *p, int axis, double glo, double ghi, double *lo, double *hi) {
  double dlo, dhi;
  data_range(p, axis, &dlo, &dhi);
  double a = isnan(glo) ? dlo : glo, b = isnan(ghi) ? dhi : ghi;
  if (!isfinite(a) || !isfinite(b) || a > b) return 0;
  if (a == b) {
    double d = a != 0 ? 0.1 * fabs(a) : 1;
    if (isnan(glo)) a -= d;
    if (isnan(ghi)) b += d;
    if (a == b) return 0;
  }
  double first, step;
  hq_plot_nice_ticks(a, b, 6, &first, &step);
  if (isnan(glo)) a = floor(a / step + 1e-9) * step;
  if (isnan(ghi)) b = ceil(b / step - 1e-9) * step;
  *lo = a;
  *hi = b;
  return 1;
}

static void marker_svg(FILE *f, hq_marker m, double x, double y, const char *col) {
  const double r = 4.5;
  switch (m) {
  case HQ_MARK_CIRCLE:
    fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"%s\" stroke=\"#000000\" stroke-width=\"0.6\"/>\n",
            x, y, r, col);
    break;
  case HQ_MARK_SQUARE:
    fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"%s\" stroke=\"#000000\" "
               "stroke-width=\"0.6\"/>\n", x - 0.9 * r, y - 0.9 * r, 1.8 * r, 1.8 * r, col);
    break;
  case HQ_MARK_TRIANGLE:
    fprintf(f, "<path d=\"M%.2f,%.2fL%.2f,%.2fL%.2f,%.2fZ\" fill=\"%s\" stroke=\"#000000\" stroke-width=\"0.6\"/>\n",
            x, y - 1.15 * r, x + r, y + 0.6 * r, x - r, y + 0.6 * r, col);
    break;
  case HQ_MARK_TRIANGLE_DOWN:
    fprintf(f, "<path d=\"M%.2f,%.2fL%.2f,%.2fL%.2f,%.2fZ\" fill=\"%s\" stroke=\"#000000\" stroke-width=\"0.6\"/>\n",
            x, y + 1.15 * r, x + r, y - 0.6 * r, x - r, y - 0.6 * r, col);
    break;
  case HQ_MARK_DIAMOND:
    fprintf(f, "<path d=\"M%.2f,%.2fL%.2f,%.2fL%.2f,%.2fL%.2f,%.2fZ\" fill=\"%s\" stroke=\"#000000\" "
               "stroke-width=\"0.6\"/>\n", x, y - 1.2 * r, x + r, y, x, y + 1.2 * r, x - r, y, col);
    break;
  case HQ_MARK_CROSS:
    fprintf(f, "<path d=\"M%.2f,%.2fL%.2f,%.2fM%.2f,%.2fL%.2f,%.2f\" stroke=\"%s\" stroke-width=\"2\"/>\n",
            x - r, y - r, x + r, y + r, x - r, y + r, x + r, y - r, col);
    break;
  default:
    fprintf(f, "<path d=\"M%.2f,%.2fL%.2f,%.2fM%.2f,%.2fL%.2f,%.2f\" stroke=\"%s\" stroke-width=\"2\"/>\n",
            x - r, y, x + r, y, x, y - r, x, y + r, col);
    break;
  }
}

static void line_svg(FILE *f, const frame *fr, const item *it) {
  int open = 0;
  for (int k = 0; k < it->n; k++) {
    if (!isfinite(it->x[k]) || !isfinite(it->y[k])) {
      if (open) fputs("\"/>\n", f);
      open = 0;
      continue;
    }
    if (!open) {
      fprintf(f, "<path fill=\"none\" stroke=\"%s\" stroke-width=\"1.8\"", hq_plot_color(it->color));
      if (DASHES[it->dash]) fprintf(f, " stroke-dasharray=\"%s\"", DASHES[it->dash]);
      fprintf(f, " d=\"M%.2f,%.2f", px(fr, it->x[k]), py(fr, it->y[k]));
      open = 1;
    } else {
      fprintf(f, "L%.2f,%.2f", px(fr, it->x[k]), py(fr, it->y[k]));
    }
  }
  if (open) fputs("\"/>\n", f);
}

/* Number of labelled items, and the legend's width for the longest label (about 7 px per
 * character at 12 px); 0 without labels. */
static double legend_width(const hq_plot *p, int *nleg) {
  size_t maxlab = 0;
  *nleg = 0;
  for (int i = 0; i < p->nitems; i++)
    if (p->items[i].label) {
      size_t l = strlen(p->items[i].label);
      if (l > maxlab) maxlab = l;
      (*nleg)++;
    }
  return *nleg ? 44 + 7.0 * (double)maxlab : 0;
}

/* The plot area in pixels and the data range it shows (axis ranges, room for title, tick
 * labels and legend, equal scale when asked). */
static hq_status layout(const hq_plot *p, frame *fr, int *nleg, hq_diag *d) {
  if (p->nitems == 0 && p->nnotes == 0) return hq_diag_set(d, HQ_EINPUT, NULL, 0, 0, "plot: nothing to draw");
  if (!axis_range(p, 0, p->xlo, p->xhi, &fr->xlo, &fr->xhi) || !axis_range(p, 1, p->ylo, p->yhi, &fr->ylo, &fr->yhi))
    return hq_diag_set(d, HQ_EINPUT, NULL, 0, 0, "plot: empty or invalid axis range");
  double legw = legend_width(p, nleg);
  fr->x0 = 72;
  fr->y0 = p->title ? 36 : 16;
  fr->pw = p->w - fr->x0 - 20 - legw;
  fr->ph = p->h - fr->y0 - 54;
  if (fr->pw < 40 || fr->ph < 40) return hq_diag_set(d, HQ_EINPUT, NULL, 0, 0, "plot: too small for its legend");
  fr->flip = p->yflip;
  if (p->equal) { /* one data unit is as many pixels on both axes: widen the shorter range about its centre */
    double u = fmax((fr->xhi - fr->xlo) / fr->pw, (fr->yhi - fr->ylo) / fr->ph), c;
    c = 0.5 * (fr->xlo + fr->xhi);
    fr->xlo = c - 0.5 * u * fr->pw;
    fr->xhi = c + 0.5 * u * fr->pw;
    c = 0.5 * (fr->ylo + fr->yhi);
    fr->ylo = c - 0.5 * u * fr->ph;
    fr->yhi = c + 0.5 * u * fr->ph;
  }
  return HQ_OK;
}

/* The document's head: XML declaration, svg element, title, background, the plot area's clip. */
static void write_head(FILE *f, const hq_plot *p, const frame *fr) {
  fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\" "
             "font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n", p->w, p->h, p->w, p->h);
  if (p->title) {
    fputs("<title>", f);
    put_escaped(f, p->title);
    fputs("</title>\n", f);
  }
  fprintf(f, "<rect x=\"0\" y=\"0\" width=\"%d\" height=\"%d\" fill=\"#ffffff\"/>\n", p->w, p->h);
  fprintf(f, "<defs><clipPath id=\"%s-clip\"><rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\"/>"
             "</clipPath></defs>\n", p->id, fr->x0, fr->y0, fr->pw, fr->ph);
}

/* Grid lines, then the tick labels of both axes. */
static void write_grid(FILE *f, const frame *fr) {
  char buf[64];
  double first, step;
  int nt = hq_plot_nice_ticks(fr->xlo, fr->xhi, 6, &first, &step);
  fputs("<g stroke=\"#d9d9d9\" stroke-width=\"0.8\">\n", f);
  for (int i = 0; i < nt; i++) {
    double v = first + i * step, X = px(fr, v);
    fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n", X, fr->y0, X, fr->y0 + fr->ph);
  }
  int ntx = nt;
  double fx = first, sx = step;
  nt = hq_plot_nice_ticks(fr->ylo, fr->yhi, 6, &first, &step);
  for (int i = 0; i < nt; i++) {
    double v = first + i * step, Y = py(fr, v);
    fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n", fr->x0, Y, fr->x0 + fr->pw, Y);
  }
  fputs("</g>\n<g fill=\"#000000\">\n", f);
  for (int i = 0; i < ntx; i++) {
    double v = fx + i * sx;
    tick_label(buf, sizeof buf, v, sx);
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\">%s</text>\n", px(fr, v), fr->y0 + fr->ph + 16, buf);
  }
  for (int i = 0; i < nt; i++) {
    double v = first + i * step;
    tick_label(buf, sizeof buf, v, step);
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"end\">%s</text>\n", fr->x0 - 6, py(fr, v) + 4, buf);
  }
  fputs("</g>\n", f);
}

/* The data, clipped to the plot area: regions under the zero axes under lines under markers. */
static void write_data(FILE *f, const hq_plot *p, const frame *fr) {
  fprintf(f, "<g clip-path=\"url(#%s-clip)\">\n", p->id);
  for (int i = 0; i < p->nitems; i++) {
    const item *it = &p->items[i];
    if (it->kind != K_REGION) continue;
    fprintf(f, "<path d=\"");
    for (int k = 0; k < it->n; k++) fprintf(f, "%c%.2f,%.2f", k ? 'L' : 'M', px(fr, it->x[k]), py(fr, it->y[k]));
    fprintf(f, "Z\" fill=\"%s\" fill-opacity=\"%.3g\" stroke=\"%s\" stroke-width=\"1.5\"/>\n",
            it->fill ? hq_plot_color(it->color) : "none", it->fill ? it->opacity : 1.0, hq_plot_color(it->color));
  }
  if (p->zero) {
    if (fr->xlo < 0 && fr->xhi > 0)
      fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#555555\" stroke-width=\"1\"/>\n",
              px(fr, 0), fr->y0, px(fr, 0), fr->y0 + fr->ph);
    if (fr->ylo < 0 && fr->yhi > 0)
      fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"#555555\" stroke-width=\"1\"/>\n",
              fr->x0, py(fr, 0), fr->x0 + fr->pw, py(fr, 0));
  }
  for (int i = 0; i < p->nitems; i++)
    if (p->items[i].kind == K_LINE) line_svg(f, fr, &p->items[i]);
  for (int i = 0; i < p->nitems; i++) {
    const item *it = &p->items[i];
    if (it->kind != K_SCATTER) continue;
    for (int k = 0; k < it->n; k++)
      if (isfinite(it->x[k]) && isfinite(it->y[k]))
        marker_svg(f, it->marker, px(fr, it->x[k]), py(fr, it->y[k]), hq_plot_color(it->color));
  }
  fputs("</g>\n", f);
}

/* The text notes at their data points, and the frame around the plot area. */
static void write_notes_and_frame(FILE *f, const hq_plot *p, const frame *fr) {
  for (int i = 0; i < p->nnotes; i++) {
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"11\">", px(fr, p->notes[i].x) + 6, py(fr, p->notes[i].y) - 6);
    put_escaped(f, p->notes[i].text);
    fputs("</text>\n", f);
  }
  fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"none\" stroke=\"#000000\" "
             "stroke-width=\"1\"/>\n", fr->x0, fr->y0, fr->pw, fr->ph);
}

/* Axis labels and title. */
static void write_labels(FILE *f, const hq_plot *p, const frame *fr) {
  if (p->xlabel) {
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" font-size=\"13\">", fr->x0 + fr->pw / 2,
            fr->y0 + fr->ph + 38);
    put_escaped(f, p->xlabel);
    fputs("</text>\n", f);
  }
  if (p->ylabel) {
    double yx = 18, yy = fr->y0 + fr->ph / 2;
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" text-anchor=\"middle\" font-size=\"13\" transform=\"rotate(-90 %.2f %.2f)\">",
            yx, yy, yx, yy);
    put_escaped(f, p->ylabel);
    fputs("</text>\n", f);
  }
  if (p->title) {
    fprintf(f, "<text x=\"%.2f\" y=\"22\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">", fr->x0 + fr->pw / 2);
    put_escaped(f, p->title);
    fputs("</text>\n", f);
  }
}

/* The legend, right of the plot area: a line, marker or swatch and the label of each item. */
static void write_legend(FILE *f, const hq_plot *p, const frame *fr) {
  double lx = fr->x0 + fr->pw + 14, ly = fr->y0 + 4;
  fprintf(f, "<g font-size=\"12\">\n");
  int row = 0;
  for (int i = 0; i < p->nitems; i++) {
    const item *it = &p->items[i];
    if (!it->label) continue;
    double yy = ly + 18 * row + 9;
    const char *col = hq_plot_color(it->color);
    if (it->kind == K_LINE) {
      fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" stroke-width=\"1.8\"", lx, yy,
              lx + 26, yy, col);
      if (DASHES[it->dash]) fprintf(f, " stroke-dasharray=\"%s\"", DASHES[it->dash]);
      fputs("/>\n", f);
    } else if (it->kind == K_SCATTER) {
      marker_svg(f, it->marker, lx + 13, yy, col);
    } else {
      fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"26\" height=\"10\" fill=\"%s\" fill-opacity=\"%.3g\" stroke=\"%s\" "
                 "stroke-width=\"1.5\"/>\n", lx, yy - 5, it->fill ? col : "none", it->fill ? it->opacity : 1.0, col);
    }
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\">", lx + 32, yy + 4);
    put_escaped(f, it->label);
    fputs("</text>\n", f);
    row++;
  }
  fputs("</g>\n", f);
}

hq_status hq_plot_write(const hq_plot *p, FILE *f, hq_diag *d) {
  frame fr = {0}; /* every field is set by the layout; zeroed for the optimizer's flow analysis */
  int nleg = 0;
  hq_status st = layout(p, &fr, &nleg, d);
  if (st) return st;
  write_head(f, p, &fr);
  write_grid(f, &fr);
  write_data(f, p, &fr);
  write_notes_and_frame(f, p, &fr);
  write_labels(f, p, &fr);
  if (nleg) write_legend(f, p, &fr);
  fputs("</svg>\n", f);
  if (ferror(f)) return hq_diag_set(d, HQ_EIO, NULL, 0, 0, "plot: write error");
  return HQ_OK;
}
