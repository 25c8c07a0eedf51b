/* PLplot SVG figures: inline-ready SVG (no prolog, px size, unique ids), a spike in a long
 * series survives decimation into the drawn polyline at the height the axis mapping puts it,
 * the drawn point count is bounded, nothing is printed and no temporary is left behind. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "helpers.h"
#include "report.h"

/* Points of every <polyline> drawn with stroke colour `hex`: count, and the range of the
 * second coordinate (SVG user units, y measured up from the bottom in PLplot's frame). */
static size_t polyline_points(const char *svg, const char *hex, double *ymin, double *ymax) {
  char want[32];
  snprintf(want, sizeof want, "stroke=\"%s\"", hex);
  size_t n = 0;
  *ymin = INFINITY, *ymax = -INFINITY;
  for (const char *p = svg; (p = strstr(p, "<polyline")); p++) {
    const char *end = strstr(p, "/>");
    const char *st = strstr(p, want), *pts = strstr(p, "points=\"");
    if (!end || !st || st > end || !pts || pts > end) continue;
    pts += 8;
    while (*pts && *pts != '"') {
      char *e1, *e2;
      strtod(pts, &e1);
      if (*e1 != ',') break;
      double y = strtod(e1 + 1, &e2);
      n++;
      *ymin = fmin(*ymin, y), *ymax = fmax(*ymax, y);
      pts = e2;
      while (*pts == ' ')
        pts++;
    }
  }
  return n;
}

static void test_long_series(void **state) {
  (void)state;
  const size_t n = 200000;
  double *t = malloc(n * sizeof *t), *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b);
  assert_true(t && a && b);
  uint64_t s = 7;
  for (size_t i = 0; i < n; i++) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    t[i] = (double)i * 1e-4;
    a[i] = (double)(s >> 11) / 9007199254740992.0 * 2 - 1; /* noise in [-1, 1) */
    b[i] = 0.5 * sin(t[i]);
  }
  a[123456] = 5.0; /* data maximum */
  a[4321] = -3.0;  /* data minimum */
  report_plot p = {.title = "Noise with a spike",
                   .xlabel = "time t (s)",
                   .ylabel = "pitch acceleration (rad/s^2)",
                   .nseries = 2,
                   .id = "figA"};
  p.series[0] = (report_series){t, a, n, 0, "noisy", 0, 0};
  p.series[1] = (report_series){t, b, n, 0x112233, "sine # label", 0, 0};

  char dir[4096];
  assert_int_equal(th_tmpdir(dir), 0);
  const char *old = getenv("TMPDIR");
  char *saved = old ? strdup(old) : NULL;
  setenv("TMPDIR", dir, 1);

  /* capture anything PLplot would print */
  char cap[4200];
  snprintf(cap, sizeof cap, "%s.out", dir);
  fflush(stdout), fflush(stderr);
  int o1 = dup(1), o2 = dup(2), fd = open(cap, O_WRONLY | O_CREAT | O_TRUNC, 0600);
  assert_true(o1 >= 0 && o2 >= 0 && fd >= 0);
  dup2(fd, 1), dup2(fd, 2);
  char *svg = NULL;
  px_err e = {0, ""};
  int rc = report_plot_lines(&p, &svg, &e);
  fflush(stdout), fflush(stderr);
  dup2(o1, 1), dup2(o2, 2);
  close(o1), close(o2), close(fd);
  if (saved) {
    setenv("TMPDIR", saved, 1);
    free(saved);
  } else {
    unsetenv("TMPDIR");
  }
  assert_int_equal(rc, PX_OK);
  assert_int_equal(th_count_entries(dir), 0); /* temporary unlinked */
  th_rmtree(dir);
  size_t noise_len = 0;
  char *noise_out = th_slurp(cap, &noise_len);
  unlink(cap);
  if (noise_len) print_error("PLplot printed: %s\n", noise_out);
  assert_int_equal(noise_len, 0);
  free(noise_out);

  /* inline-ready */
  assert_non_null(svg);
  assert_true(strncmp(svg, "<svg class=\"pxplot\"", 19) == 0);
  assert_null(strstr(svg, "<?xml"));
  assert_null(strstr(svg, "<!DOCTYPE"));
  assert_non_null(strstr(svg, "width=\"900\""));
  assert_non_null(strstr(svg, "height=\"300\""));
  assert_non_null(strstr(svg, "aria-label=\"Noise with a spike\""));
  assert_null(strstr(svg, "text-clipping"));
  assert_non_null(strstr(svg, "figA-clip"));
  assert_non_null(strstr(svg, "</svg>"));

  /* layout (plot.c): 900 x 300, plot box from y = 50 to y = 300 - 34, y range padded by 5% of
   * the data range on each side, so the data max sits at 50 + 216 * 1.05/1.1 and the data
   * min at 50 + 216 * 0.05/1.1 */
  double ylo, yhi;
  size_t pts = polyline_points(svg, "#0072B2", &ylo, &yhi);
  assert_true(pts > 100);
  assert_true(pts <= 2 * 900 + 8); /* decimated: at most 2 per pixel column (+ line joins) */
  assert_true(fabs(yhi - (50 + 216 * 1.05 / 1.1)) < 1.5);
  assert_true(fabs(ylo - (50 + 216 * 0.05 / 1.1)) < 1.5);
  /* the explicit colour of the second series is used */
  assert_true(polyline_points(svg, "#112233", &ylo, &yhi) > 100);
  free(svg);
  free(t), free(a), free(b);
}

static void test_log_axes_and_ids(void **state) {
  (void)state;
  enum { N = 500 };
  static double f[N], psd[N];
  for (int i = 0; i < N; i++) {
    f[i] = i * 0.1; /* f = 0 cannot go on a log axis: skipped */
    psd[i] = i % 50 == 7 ? -1.0 : 1.0 / (1 + pow((f[i] - 1.3) / 0.1, 2)) + 1e-6;
  }
  report_plot p = {.title = "PSD",
                   .xlabel = "frequency f (Hz)",
                   .ylabel = "PSD ((rad/s^2)^2/Hz)",
                   .nseries = 1,
                   .logx = 1,
                   .logy = 1};
  p.series[0] = (report_series){f, psd, N, 0, "analytic", 1, 0};
  char *s1 = NULL, *s2 = NULL;
  px_err e = {0, ""};
  assert_int_equal(report_plot_lines(&p, &s1, &e), PX_OK);
  assert_int_equal(report_plot_lines(&p, &s2, &e), PX_OK);
  /* default ids differ between figures, so two can share a page */
  assert_null(strstr(s1, "text-clipping"));
  char id1[64] = "", id2[64] = "";
  sscanf(strstr(s1, "id=\"") + 4, "%63[^\"]", id1);
  sscanf(strstr(s2, "id=\"") + 4, "%63[^\"]", id2);
  assert_string_not_equal(id1, id2);
  free(s1), free(s2);
}

static void test_bad_input(void **state) {
  (void)state;
  double x[3] = {0, 1, 2}, y[3] = {1, 2, 3}, nan3[3] = {NAN, NAN, NAN}, neg[3] = {-1, -2, 0};
  report_plot p = {.xlabel = "t (s)", .ylabel = "y (m)", .nseries = 1};
  p.series[0] = (report_series){x, y, 3, 0, NULL, 0, 0};
  char *svg = NULL;
  px_err e = {0, ""};
  report_plot q = p;
  q.nseries = 0;
  assert_int_equal(report_plot_lines(&q, &svg, &e), PX_EINPUT);
  q = p;
  q.ylabel = NULL;
  assert_int_equal(report_plot_lines(&q, &svg, &e), PX_EINPUT);
  q = p;
  q.series[0].y = nan3;
  assert_int_equal(report_plot_lines(&q, &svg, &e), PX_EINPUT);
  q = p;
  q.series[0].y = neg;
  q.logy = 1;
  assert_int_equal(report_plot_lines(&q, &svg, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "log"));
  q = p;
  q.width_px = 50;
  assert_int_equal(report_plot_lines(&q, &svg, &e), PX_EINPUT);
  assert_null(svg);
  /* a range of 1e-13 next to values of 1 (a coherence of 1) draws, and ends: PLplot's tick
   * loop would never finish with a tick step that vanishes beside the values */
  double flat[3] = {1, 1 + 1e-13, 1 - 1e-13};
  q = p;
  q.series[0].y = flat;
  assert_int_equal(report_plot_lines(&q, &svg, &e), PX_OK);
  free(svg);
  svg = NULL;
  /* a single point (degenerate ranges) still draws */
  q = p;
  q.series[0].n = 1;
  assert_int_equal(report_plot_lines(&q, &svg, &e), PX_OK);
  free(svg);
}

/* the text of the SVG with PLplot's character references (&#x41;) decoded, so labels can be
 * searched for as written */
static char *svg_text(const char *svg) {
  char *out = malloc(strlen(svg) + 1), *o = out;
  assert_non_null(out);
  for (const char *p = svg; *p;) {
    unsigned cp;
    int len;
    if (sscanf(p, "&#x%x;%n", &cp, &len) == 1 && len > 0) {
      if (cp < 0x80) {
        *o++ = (char)cp;
      } else if (cp < 0x800) {
        *o++ = (char)(0xC0 | cp >> 6), *o++ = (char)(0x80 | (cp & 63));
      } else {
        *o++ = (char)(0xE0 | cp >> 12), *o++ = (char)(0x80 | (cp >> 6 & 63));
        *o++ = (char)(0x80 | (cp & 63));
      }
      p += len;
    } else {
      *o++ = *p++;
    }
  }
  *o = '\0';
  return out;
}

/* x (first coordinate) and y ranges of the polylines whose attributes hold `attr`, leaving
 * out those of fewer than 8 points (a legend's colour box, say) */
static size_t polyline_xy(const char *svg, const char *attr, double *xmin, double *xmax,
                          double *ymin, double *ymax) {
  size_t n = 0;
  *xmin = INFINITY, *xmax = -INFINITY, *ymin = INFINITY, *ymax = -INFINITY;
  for (const char *p = svg; (p = strstr(p, "<polyline")); p++) {
    const char *end = strstr(p, "/>"), *st = strstr(p, attr), *pts = strstr(p, "points=\"");
    if (!end || !st || st > end || !pts || pts > end) continue;
    size_t m = 0;
    double a = INFINITY, b = -INFINITY, c = INFINITY, d = -INFINITY;
    for (pts += 8; *pts && *pts != '"';) {
      char *e1;
      double x = strtod(pts, &e1);
      if (*e1 != ',') break;
      double y = strtod(e1 + 1, &e1);
      m++, a = fmin(a, x), b = fmax(b, x), c = fmin(c, y), d = fmax(d, y);
      for (pts = e1; *pts == ' ';)
        pts++;
    }
    if (m < 8) continue;
    n += m, *xmin = fmin(*xmin, a), *xmax = fmax(*xmax, b);
    *ymin = fmin(*ymin, c), *ymax = fmax(*ymax, d);
  }
  return n;
}

static size_t polyline_x(const char *svg, const char *attr, double *xmin, double *xmax) {
  double a, b;
  return polyline_xy(svg, attr, xmin, xmax, &a, &b);
}

/* a fixed log x range clips the lines to it and is stated on the root; a band fills between
 * its bounds at the heights the axis mapping predicts; a marker is a vertical line at its x
 * with its label; 2000 flickering spans merge into at most one rectangle per pixel column;
 * a legend below the axis makes the figure taller instead of covering a curve */
static void test_layers(void **state) {
  (void)state;
  enum { N = 2000 };
  static double f[N], y[N], lo[N], hi[N];
  static report_span sp[N / 2];
  for (int i = 0; i < N; i++) {
    f[i] = 0.01 * (i + 1); /* 0.01 .. 20 Hz */
    y[i] = 0.5 * sin(0.05 * i);
    lo[i] = -1, hi[i] = 1;
  }
  for (int i = 0; i < N / 2; i++)
    sp[i] = (report_span){f[2 * i], f[2 * i] + 0.004}; /* gaps of 0.006 Hz, far below a pixel */
  report_plot p = {.title = "layers",
                   .xlabel = "frequency f (Hz)",
                   .ylabel = "y (m)",
                   .nseries = 1,
                   .logx = 1,
                   .xfixed = 1,
                   .xmin = 0.1,
                   .xmax = 10,
                   .legend = REPORT_LEGEND_BELOW,
                   .nmarkers = 1,
                   .spans = sp,
                   .nspans = N / 2,
                   .span_rgb = 0xAA0011,
                   .span_label = "state"};
  p.series[0] = (report_series){f, y, N, 0x112233, "curve", 0, 1.0};
  p.band = (report_band){f, lo, hi, N, 0x33AA55, "band"};
  p.markers[0] = (report_marker){1.0, "mode 1: 1 Hz", 0x7700CC, 1};
  char *svg = NULL;
  px_err e = {0, ""};
  assert_int_equal(report_plot_lines(&p, &svg, &e), PX_OK);
  assert_non_null(strstr(svg, "data-xscale=\"log\" data-xmin=\"0.1\" data-xmax=\"10\""));
  /* one legend row (3 short entries) below: 300 + 22 + 10 px high */
  assert_non_null(strstr(svg, "height=\"332\""));
  /* plot box: x from 104 to 900 - 16, y from 50 + 32 to 332 - 34; lines clipped to it */
  double x0, x1;
  assert_true(polyline_x(svg, "stroke=\"#112233\"", &x0, &x1) > 100);
  assert_true(x0 >= 104 - 0.5 && x1 <= 884 + 0.5);
  /* the band spans y in [-1, 1] (the data range, then padded by 5 % of its width: [-1.1,
   * 1.1]), and the marker's one label row takes a lane of 0.04 + 0.075 of the height above
   * it, so the range drawn is [-1.1, -1.1 + 2.2 / (1 - 0.115)] */
  double ylo, yhi, bx = 82, by = 332 - 34, span = 2.2 / (1 - 0.115);
  assert_true(polyline_xy(svg, "fill=\"#33AA55\"", &x0, &x1, &ylo, &yhi) > 100);
  assert_true(fabs(yhi - (bx + (by - bx) * 2.1 / span)) < 1.5);
  assert_true(fabs(ylo - (bx + (by - bx) * 0.1 / span)) < 1.5);
  /* the marker at 1 Hz: the middle of the two decades */
  assert_true(polyline_xy(svg, "stroke=\"#7700CC\"", &x0, &x1, &ylo, &yhi) == 0); /* dashes */
  for (const char *q = svg; (q = strstr(q, "stroke=\"#7700CC\"")); q++) {
    const char *pts = strstr(q, "points=\"");
    double px = strtod(pts + 8, NULL);
    x0 = fmin(x0, px), x1 = fmax(x1, px);
  }
  assert_true(fabs(x0 - (104 + 780 * 0.5)) < 1 && fabs(x1 - x0) < 1e-6);
  char *text = svg_text(svg);
  assert_non_null(strstr(text, "mode 1: 1 Hz"));
  free(text);
  /* spans merged: far fewer rectangles than the 1000 given, at most one per pixel column */
  size_t nspan = 0;
  for (const char *q = svg; (q = strstr(q, "fill=\"#AA0011\"")); q++)
    nspan++;
  assert_true(nspan >= 1 && nspan <= 780 + 1);
  free(svg);
}

/* where PLplot put the text holding `label` (the decoded SVG): the translation of its
 * transform, in PLplot's frame (y up from the bottom); 0 when the label is not there */
static int text_at(const char *text, const char *label, double *x, double *y) {
  const char *at = strstr(text, label);
  if (!at) return 0;
  const char *m = NULL;
  for (const char *q = text; (q = strstr(q, "matrix(")) && q < at; q++)
    m = q;
  if (!m) return 0;
  double a, b, c, d;
  return sscanf(m, "matrix(%lf %lf %lf %lf %lf %lf", &a, &b, &c, &d, x, y) == 6;
}

/* the legend inside takes a corner with no data: a line from bottom left to top right leaves
 * the top left corner free; a curve over the whole frame sends it below the axis (the figure
 * grows by a row). Marker labels sit in a lane above every data point, and two markers close
 * together get different rows. */
static void test_placement(void **state) {
  (void)state;
  enum { N = 400 };
  static double x[N], up[N], noise[N];
  uint64_t s = 3;
  for (int i = 0; i < N; i++) {
    x[i] = i / (double)(N - 1);
    up[i] = x[i];
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    noise[i] = (double)(s >> 11) / 9007199254740992.0;
  }
  report_plot p = {.xlabel = "x (m)", .ylabel = "y (m)", .nseries = 1};
  p.series[0] = (report_series){x, up, N, 0x0000FF, "a rising line", 0, 0};
  char *svg = NULL;
  px_err e = {0, ""};
  assert_int_equal(report_plot_lines(&p, &svg, &e), PX_OK);
  char *text = svg_text(svg);
  double lx, ly;
  assert_true(text_at(text, "a rising line", &lx, &ly));
  /* frame 104 .. 884 wide, 50 .. 286 high (no title, PLplot's y up): top left quarter */
  assert_true(lx < 104 + 0.5 * 780);
  assert_true(ly > 50 + 0.5 * 236);
  assert_non_null(strstr(svg, "height=\"300\""));
  free(text), free(svg);

  p.series[0].y = noise;
  assert_int_equal(report_plot_lines(&p, &svg, &e), PX_OK);
  assert_non_null(strstr(svg, "height=\"332\"")); /* one legend row below: 22 + 10 px */
  text = svg_text(svg);
  assert_true(text_at(text, "a rising line", &lx, &ly));
  assert_true(ly < 50);
  free(text), free(svg);

  /* markers 1 and 4, 0.01 apart (8 px): rows apart (a stagger by index, i % 3, put them on
   * one), both above the data's highest point */
  p.series[0].y = up;
  p.series[0].label = NULL;
  p.nmarkers = 4;
  p.markers[0] = (report_marker){0.5, "mode 1: 0.5 Hz", 0, 1};
  p.markers[1] = (report_marker){0.05, "start", 0, 1};
  p.markers[2] = (report_marker){0.95, "end", 0, 1};
  p.markers[3] = (report_marker){0.51, "mode 2: 0.51 Hz", 0, 1};
  assert_int_equal(report_plot_lines(&p, &svg, &e), PX_OK);
  text = svg_text(svg);
  double x1, y1, x2, y2, a, b, ylo, yhi;
  assert_true(text_at(text, "mode 1: 0.5 Hz", &x1, &y1));
  assert_true(text_at(text, "mode 2: 0.51 Hz", &x2, &y2));
  assert_true(fabs(y1 - y2) > 10);
  assert_true(polyline_xy(svg, "stroke=\"#0000FF\"", &a, &b, &ylo, &yhi) > 100);
  assert_true(fmin(y1, y2) - 6 > yhi);
  free(text), free(svg);
}

/* a categorical x axis: one tick per category at x = i, labelled by its name, stated on the
 * root; a series drawn as points only has its diamonds (filled, 5 points) and no line */
static void test_categories(void **state) {
  (void)state;
  double x[2] = {0, 1}, y[2] = {4.47, 4.72};
  const char *const cats[2] = {"krc-1in", "krc-4in"};
  report_plot p = {.xlabel = "course", .ylabel = "speed (km/h)", .nseries = 1};
  p.series[0] = (report_series){x, y, 2, 0x0000FF, NULL, 0, 0};
  p.xcats = cats, p.nxcats = 2, p.points = 1, p.nolines = 1;
  char *svg = NULL;
  px_err e = {0, ""};
  assert_int_equal(report_plot_lines(&p, &svg, &e), PX_OK);
  assert_non_null(strstr(svg, "data-xaxis=\"cat\""));
  char *text = svg_text(svg);
  double x1, y1, x2, y2;
  assert_true(text_at(text, "krc-1in", &x1, &y1) && text_at(text, "krc-4in", &x2, &y2));
  /* the frame spans x = -0.5 .. 1.5 over 104 .. 884 px: categories at 1/4 and 3/4 */
  assert_true(fabs(x1 - (104 + 780 * 0.25)) < 1 && fabs(x2 - (104 + 780 * 0.75)) < 1);
  size_t diamonds = 0;
  for (const char *q = svg; (q = strstr(q, "fill=\"#0000FF\"")); q++)
    diamonds++;
  assert_int_equal(diamonds, 2);
  size_t lines = 0; /* polylines stroked in the series colour and not filled: its line */
  for (const char *q = svg; (q = strstr(q, "<polyline")); q++) {
    const char *end = strstr(q, "/>"), *st = strstr(q, "stroke=\"#0000FF\""),
               *fn = strstr(q, "fill=\"none\"");
    lines += st && fn && st < end && fn < end;
  }
  assert_int_equal(lines, 0);
  free(text), free(svg);
  p.logx = 1; /* categories on a log axis: refused */
  assert_int_equal(report_plot_lines(&p, &svg, &e), PX_EINPUT);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_long_series), cmocka_unit_test(test_log_axes_and_ids),
      cmocka_unit_test(test_bad_input),   cmocka_unit_test(test_layers),
      cmocka_unit_test(test_placement),   cmocka_unit_test(test_categories),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
