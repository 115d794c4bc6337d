/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The plan view of an AVL geometry (analysis key geometry): a well-formed SVG with one polygon
 * per surface side and per control run per side, on AVL's own test geometries and on a
 * constructed one whose control runs are known. */
#define _POSIX_C_SOURCE 200809L /* open_memstream */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hqkit/study/run.h"
#include "hqkit/plot.h"

static long count(const char *s, const char *what)
{
  long k = 0;
  for (const char *p = s; (p = strstr(p, what)); p += strlen(what)) k++;
  return k;
}

/* The SVG of a plan view in memory (caller frees), NULL on failure. */
static char *plan(const hq_avl *g, hq_status *st)
{
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  hq_diag d;
  *st = hq_study_plan_view(f, g, "plan", &d);
  fclose(f);
  if (*st) { free(buf); return NULL; }
  return buf;
}

static void well_formed(const char *svg)
{
  CHECK(strncmp(svg, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg ", 44) == 0);
  CHECK(count(svg, "<svg ") == 1 && count(svg, "</svg>\n") == 1);
  CHECK(strcmp(svg + strlen(svg) - 7, "</svg>\n") == 0);
  CHECK(count(svg, "<g") == count(svg, "</g>"));
  CHECK(count(svg, "<text") == count(svg, "</text>"));
  CHECK(count(svg, "nan") == 0 && count(svg, "inf") == 0);
}

/* polygons are the only closed paths with a fill attribute after the Z */
static long polygons(const char *svg) { return count(svg, "Z\" fill="); }

static void from_file(const char *path, long want_polygons, const char *const *legend, int nlegend)
{
  hq_avl *g = NULL;
  hq_diag d;
  CHECK(hq_avl_read(path, &g, &d) == HQ_OK);
  if (!g) return;
  hq_status st;
  char *svg = plan(g, &st);
  CHECK(st == HQ_OK && svg != NULL);
  if (svg) {
    well_formed(svg);
    printf("%s: %ld polygons\n", path, polygons(svg));
    CHECK(polygons(svg) == want_polygons);
    for (int k = 0; k < nlegend; k++) CHECK(count(svg, legend[k]) == 1);
  }
  free(svg);
  hq_avl_free(g);
}

int main(void)
{
  /* wing.avl: one surface with its YDUPLICATE image, flap and aileron over its whole span:
   * 2 outlines + 2 x 2 control polygons */
  static const char *const wing_legend[] = {">Wing</text>", ">control: flap</text>", ">control: aileron</text>"};
  from_file("tests/vlm/data/wing.avl", 6, wing_legend, 3);
  /* plane.avl: WING and STAB duplicated, FIN on the centreline (not duplicated), aileron,
   * elevator and rudder each over their surface: 5 outlines + 5 control polygons */
  static const char *const plane_legend[] = {">WING</text>", ">STAB</text>", ">FIN</text>", ">control: rudder</text>"};
  from_file("tests/vlm/data/plane.avl", 10, plane_legend, 4);
  /* the Flying-V: wing and winglet, each side; flap, elevator, elevon (two strips' worth of
   * sections, one run), rudder, each side */
  static const char *const fv_legend[] = {">control: elevon</text>", ">control: flap</text>", ">Winglet</text>"};
  from_file("models/flying-v/flying-v.avl", 4 + 8, fv_legend, 3);

  /* constructed: four sections; 'flap' on sections 1-3 (one run of two strips, 6 vertices),
   * 'tab' on sections 1 and 4 only (no two adjacent sections: no polygon, no legend entry) */
  static const char *const text =
    "constructed\n0\n0 0 0\n3 1 3\n0 0 0\n"
    "SURFACE\nW\n4 1.0\n"
    "SECTION\n0 0 0 1 0 2 1\nCONTROL\nflap 1 0.7 0 0 0 1\nCONTROL\ntab 1 0.9 0 0 0 1\n"
    "SECTION\n0 1 0 1 0 2 1\nCONTROL\nflap 1 0.7 0 0 0 1\n"
    "SECTION\n0 2 0 1 0 2 1\nCONTROL\nflap 1 0.7 0 0 0 1\n"
    "SECTION\n0 3 0 1 0 2 1\nCONTROL\ntab 1 0.9 0 0 0 1\n";
  hq_avl *g = NULL;
  hq_diag d;
  CHECK(hq_avl_parse(text, "constructed.avl", NULL, &g, &d) == HQ_OK);
  if (g) {
    hq_status st;
    char *svg = plan(g, &st);
    CHECK(svg != NULL);
    if (svg) {
      well_formed(svg);
      CHECK(polygons(svg) == 2);
      CHECK(count(svg, ">control: flap</text>") == 1 && count(svg, "control: tab") == 0);
      /* the flap polygon: 3 hinge points and 3 trailing-edge points (M + 5 L) */
      const char *flap = strstr(svg, "Z\" fill=");
      flap = flap ? strstr(flap + 1, "<path d=\"M") : NULL;
      CHECK(flap != NULL);
      if (flap) {
        const char *z = strchr(flap, 'Z');
        long nl = 0;
        for (const char *c = flap; c < z; c++) nl += *c == 'L';
        CHECK(nl == 5);
      }
    }
    free(svg);
    /* a surface with a single section has no outline: nothing to draw */
    g->surfaces[0].nsection = 1;
    svg = plan(g, &st);
    CHECK(svg == NULL && st == HQ_EINPUT);
    g->surfaces[0].nsection = 4;
    hq_avl_free(g);
  }

  /* the polygon API: fill opacity outside 0..1 is refused, too few vertices too */
  hq_plot *p = hq_plot_alloc(0, 0);
  double x[3] = {0, 1, 0}, y[3] = {0, 0, 1};
  CHECK(hq_plot_polygon(p, "a", x, y, 3, 0, 1.5) == HQ_EINPUT);
  CHECK(hq_plot_polygon(p, "a", x, y, 3, 0, -0.1) == HQ_EINPUT);
  CHECK(hq_plot_polygon(p, "a", x, y, 3, 0, NAN) == HQ_EINPUT);
  CHECK(hq_plot_polygon(p, "a", x, y, 2, 0, 0.5) == HQ_EINPUT);
  CHECK(hq_plot_polygon(p, "a", x, y, 3, 0, 0.5) == HQ_OK);
  hq_plot_free(p);
  CHECK_DONE();
}
