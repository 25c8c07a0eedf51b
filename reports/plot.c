/* Line figures with PLplot's svg device, returned as SVG text for inline HTML.
 *
 * PLplot only writes to files, so each figure is drawn on its own stream into a mkstemp file
 * in the system temp directory, read back and unlinked. The colour map is set in full (the
 * default colour 15 is white, colour 0 black-on-white only by accident of the device), and
 * long series are min/max decimated to two points per pixel column first. */
#include "plot_internal.h"

#include <errno.h>
#include <math.h>
#include <plplot.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

const unsigned report_palette[REPORT_PLOT_MAX_SERIES] = {
    0x0072B2, /* blue */
    0xD55E00, /* vermillion */
    0x009E73, /* bluish green */
    0xCC79A7, /* reddish purple */
    0xE69F00, /* orange */
    0x56B4E9  /* sky blue */
};

/* ---------------------------------------------------------------- small helpers */

static char abort_msg[256];

/* plabort() would print to stderr: keep the message instead, for err. */
static void on_abort(PLCHAR_VECTOR msg) {
  snprintf(abort_msg, sizeof abort_msg, "%s", msg ? msg : "");
}

/* '#' starts a PLplot text escape; a label is plain text, so double it. */
void plot_text(char *out, size_t n, const char *s) {
  size_t k = 0;
  for (; s && *s && k + 2 < n; s++) {
    if (*s == '#') out[k++] = '#';
    out[k++] = *s;
  }
  out[k] = '\0';
}

static void set_rgb(int slot, unsigned rgb) {
  plscol0(slot, (PLINT)((rgb >> 16) & 255), (PLINT)((rgb >> 8) & 255), (PLINT)(rgb & 255));
}

/* Replaces every occurrence of `from` by `to` in a malloc'd string; NULL when out of memory
 * (s is freed either way). */
static char *replace_all(char *s, const char *from, const char *to) {
  size_t nf = strlen(from), nt = strlen(to), count = 0;
  for (const char *p = s; (p = strstr(p, from)); p += nf)
    count++;
  if (count == 0) return s;
  char *out = malloc(strlen(s) + count * (nt > nf ? nt - nf : 0) + 1);
  if (!out) {
    free(s);
    return NULL;
  }
  char *o = out;
  const char *p = s, *q;
  while ((q = strstr(p, from))) {
    memcpy(o, p, (size_t)(q - p));
    o += q - p;
    memcpy(o, to, nt);
    o += nt;
    p = q + nf;
  }
  strcpy(o, p);
  free(s);
  return out;
}

/* A dashed series is drawn solid at its width plus DASH_MARK_WIDTH and given a
 * stroke-dasharray afterwards (dash_series): PLplot's svg device writes a dashed line as one
 * <polyline> per segment of every dash, about 160 bytes each, 1400 of them for one 10 s
 * curve (0.2 MB); one polyline with the same 9.17 px dashes and 6.11 px gaps (what plstyl's
 * 3 mm / 2 mm gave) draws the same curve. The mark is below what a stroke width shows. */
#define DASH_MARK_WIDTH 1.234e-5
#define DASH_ARRAY "9.17 6.11"

static char *dash_series(char *svg, const report_plot *p) {
  for (int s = 0; s < p->nseries && svg; s++) {
    if (!p->series[s].dashed) continue;
    double w = p->series[s].width > 0 ? p->series[s].width : 1.4;
    char from[64], to[96];
    snprintf(from, sizeof from, "stroke-width=\"%e\"", w + DASH_MARK_WIDTH);
    snprintf(to, sizeof to, "stroke-width=\"%e\" stroke-dasharray=\"" DASH_ARRAY "\"", w);
    svg = replace_all(svg, from, to);
  }
  return svg;
}

/* Every <polyline ...> on one line, without the default stroke-opacity="1.000000": PLplot
 * writes each attribute on its own indented line (about 70 of a polyline's 160 bytes).
 * In place (the text only shrinks). */
static void compact_polylines(char *svg) {
  static const char opaque[] = "stroke-opacity=\"1.000000\"";
  const size_t no = sizeof opaque - 1;
  char *o = svg;
  const char *p = svg;
  int in_tag = 0;
  while (*p) {
    if (!in_tag && !strncmp(p, "<polyline", 9)) in_tag = 1;
    if (in_tag && (*p == ' ' || *p == '\n')) {
      while (*p == ' ' || *p == '\n')
        p++;
      if (!strncmp(p, opaque, no)) { /* dropped; the blank after it is the next run */
        p += no;
        continue;
      }
      if (*p != '/') *o++ = ' '; /* one blank between attributes, none before the end */
      continue;
    }
    if (in_tag && *p == '>') in_tag = 0;
    *o++ = *p++;
  }
  *o = '\0';
}

static char *read_all(const char *path, px_err *err) {
  FILE *f = fopen(path, "rb");
  char *buf = NULL;
  if (!f) {
    px_errorf(err, PX_ERUN, "plot: cannot read back %s: %s", path, strerror(errno));
    return NULL;
  }
  if (fseek(f, 0, SEEK_END) != 0) goto fail;
  long len = ftell(f);
  if (len <= 0 || fseek(f, 0, SEEK_SET) != 0) goto fail;
  buf = malloc((size_t)len + 1);
  if (!buf || fread(buf, 1, (size_t)len, f) != (size_t)len) goto fail;
  buf[len] = '\0';
  fclose(f);
  return buf;
fail:
  px_errorf(err, PX_ERUN, "plot: cannot read back %s (%s)", path,
            errno ? strerror(errno) : "empty");
  free(buf);
  fclose(f);
  return NULL;
}

/* ---------------------------------------------------------------- data preparation */

/* Keeps the finite points (positive where the axis is logarithmic), in plot coordinates
 * (log10 on log axes). */
static size_t transform(const report_series *s, int logx, int logy, double *x, double *y) {
  size_t m = 0;
  for (size_t i = 0; i < s->n; i++) {
    double a = s->x[i], b = s->y[i];
    if (!isfinite(a) || !isfinite(b) || (logx && a <= 0) || (logy && b <= 0)) continue;
    x[m] = logx ? log10(a) : a;
    y[m] = logy ? log10(b) : b;
    m++;
  }
  return m;
}

static int nondecreasing(const double *x, size_t n) {
  for (size_t i = 1; i < n; i++)
    if (x[i] < x[i - 1]) return 0;
  return 1;
}

/* ---------------------------------------------------------------- SVG post-processing */

/* Inline-ready: drop the prolog and DOCTYPE, size in px instead of pt (PLplot writes the
 * page size as points, 4/3 larger on screen), add a class and an accessible name, and make
 * the clip-path ids unique on the page. */
static char *finish_svg(char *svg, int w, int h, const double pad[4], const report_plot *p,
                        const plot_range *r, const char *id, px_err *err) {
  const char *title = p->title;
  char *start = strstr(svg, "<svg");
  if (!start) {
    free(svg);
    px_errorf(err, PX_ERUN, "plot: PLplot output has no <svg> element");
    return NULL;
  }
  memmove(svg, start, strlen(start) + 1);

  char from[64], to[64];
  snprintf(from, sizeof from, "width=\"%dpt\"", w);
  snprintf(to, sizeof to, "width=\"%d\"", w);
  if (!(svg = replace_all(svg, from, to))) goto oom;
  snprintf(from, sizeof from, "height=\"%dpt\"", h);
  snprintf(to, sizeof to, "height=\"%d\"", h);
  if (!(svg = replace_all(svg, from, to))) goto oom;

  char clip[80];
  snprintf(clip, sizeof clip, "%s-clip", id);
  if (!(svg = replace_all(svg, "text-clipping", clip))) goto oom;
  if (!(svg = dash_series(svg, p))) goto oom;
  compact_polylines(svg);

  /* attributes after "<svg": class, role, aria-label (title escaped for an attribute) */
  char attrs[600];
  size_t k = (size_t)snprintf(attrs, sizeof attrs, " class=\"pxplot\" role=\"img\" aria-label=\"");
  for (const char *p = title ? title : ""; *p && k + 8 < sizeof attrs; p++) {
    const char *e = *p == '&' ? "&amp;" : *p == '<' ? "&lt;" : *p == '"' ? "&quot;" : NULL;
    if (e) {
      memcpy(attrs + k, e, strlen(e));
      k += strlen(e);
    } else if ((unsigned char)*p >= 0x20) {
      attrs[k++] = *p;
    }
  }
  double x0 = p->logx ? pow(10, r->xlo) : r->xlo, x1 = p->logx ? pow(10, r->xhi) : r->xhi;
  snprintf(
      attrs + k, sizeof attrs - k,
      "\" data-xscale=\"%s\" data-xmin=\"%.6g\" data-xmax=\"%.6g\" data-frame=\"%g %g %g %g\"%s",
      p->logx ? "log" : "lin", x0, x1, pad[0], pad[2], w - pad[1], h - pad[3],
      p->nxcats > 0 ? " data-xaxis=\"cat\"" : "");
  k = strlen(attrs);
  char *out = malloc(strlen(svg) + k + 1);
  if (!out) goto oom;
  memcpy(out, "<svg", 4);
  memcpy(out + 4, attrs, k);
  strcpy(out + 4 + k, svg + 4);
  free(svg);
  return out;
oom:
  free(svg);
  px_errorf(err, PX_ERUN, "plot: out of memory");
  return NULL;
}

/* ---------------------------------------------------------------- figure */

/* the plot's own checks: series count, labels with units, size */
static int check_plot(const report_plot *p, int w, int h, px_err *err) {
  if (p->nseries < 1 || p->nseries > REPORT_PLOT_MAX_SERIES)
    return px_errorf(err, PX_EINPUT, "plot '%s': %d series; accepted: 1..%d",
                     p->title ? p->title : "", p->nseries, REPORT_PLOT_MAX_SERIES);
  if (!p->xlabel || !p->ylabel || !*p->xlabel || !*p->ylabel)
    return px_errorf(err, PX_EINPUT, "plot '%s': axis labels (with units) are required",
                     p->title ? p->title : "");
  if (p->nxcats < 0 || p->nxcats > 1000 || (p->nxcats > 0 && (!p->xcats || p->logx)))
    return px_errorf(err, PX_EINPUT,
                     "plot '%s': %d categories on x%s; accepted: 0..1000, named, on a linear axis",
                     p->title ? p->title : "", p->nxcats, p->logx ? " (log axis)" : "");
  if (w < 200 || h < 120 || w > 4000 || h > 4000)
    return px_errorf(err, PX_EINPUT, "plot '%s': size %dx%d px; accepted: 200..4000 x 120..4000",
                     p->title ? p->title : "", w, h);
  return PX_OK;
}

/* the y range of the band's points inside [xlo, xhi] (plot coordinates) */
static void band_range(const report_plot *p, double xlo, double xhi, double *ylo, double *yhi) {
  const report_band *b = &p->band;
  for (size_t i = 0; b->x && b->lo && b->hi && i < b->n; i++) {
    double x = p->logx ? (b->x[i] > 0 ? log10(b->x[i]) : NAN) : b->x[i];
    if (!(x >= xlo && x <= xhi)) continue;
    for (int k = 0; k < 2; k++) {
      double v = k ? b->hi[i] : b->lo[i];
      if (p->logy) v = v > 0 ? log10(v) : NAN;
      if (isfinite(v)) *ylo = fmin(*ylo, v), *yhi = fmax(*yhi, v);
    }
  }
}

/* transform, then find the data ranges (x fixed when asked; y over the points inside x) */
static int prepare_series(const report_plot *p, prepared *ser, plot_range *r, px_err *err) {
  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
  const char *t = p->title ? p->title : "";
  if (p->xfixed && !(p->xmax > p->xmin && (!p->logx || p->xmin > 0)))
    return px_errorf(err, PX_EINPUT, "plot '%s': fixed x range [%g, %g]; accepted: xmin < xmax%s",
                     t, p->xmin, p->xmax, p->logx ? ", xmin > 0 on a log axis" : "");
  if (p->xfixed) xlo = p->logx ? log10(p->xmin) : p->xmin, xhi = p->logx ? log10(p->xmax) : p->xmax;
  int fixed = p->xfixed || p->nxcats > 0;
  if (p->nxcats > 0) xlo = -0.5, xhi = p->nxcats - 0.5;
  for (int s = 0; s < p->nseries; s++) {
    const report_series *rs = &p->series[s];
    if (rs->n && (!rs->x || !rs->y))
      return px_errorf(err, PX_EINPUT, "plot '%s': series %d has no data arrays", t, s);
    ser[s].x = malloc((rs->n + 1) * sizeof(double));
    ser[s].y = malloc((rs->n + 1) * sizeof(double));
    if (!ser[s].x || !ser[s].y)
      return px_errorf(err, PX_ERUN, "plot: out of memory for %zu points", rs->n);
    ser[s].n = transform(rs, p->logx, p->logy, ser[s].x, ser[s].y);
    for (size_t i = 0; i < ser[s].n && !fixed; i++)
      xlo = fmin(xlo, ser[s].x[i]), xhi = fmax(xhi, ser[s].x[i]);
  }
  /* the y range over the points before yfit_x (when cut), or over all of them when none is
     before it (a difference that leaves its tube at the first point) */
  for (int cut = p->yfit_cut; cut >= 0 && !(ylo <= yhi); cut--)
    for (int s = 0; s < p->nseries; s++)
      for (size_t i = 0; i < ser[s].n; i++)
        if (ser[s].x[i] >= xlo && ser[s].x[i] <= xhi && (!cut || ser[s].x[i] < p->yfit_x))
          ylo = fmin(ylo, ser[s].y[i]), yhi = fmax(yhi, ser[s].y[i]);
  if (!(ylo <= yhi))
    return px_errorf(err, PX_EINPUT, "plot '%s': no finite point to draw%s", t,
                     p->logx || p->logy ? " on the log axis"
                     : fixed            ? " in the x range"
                                        : "");
  if (!p->band_free) band_range(p, xlo, xhi, &ylo, &yhi);
  if (p->ykeep_lo < p->ykeep_hi && !p->logy)
    ylo = fmin(ylo, p->ykeep_lo), yhi = fmax(yhi, p->ykeep_hi);
  /* a single value, a range too narrow for a tick step, or values that are all zero to a
   * reader are widened to a readable range (report_axis_range) */
  if (!fixed) report_axis_range(&xlo, &xhi, p->logx, 0);
  report_axis_range(&ylo, &yhi, p->logy, 0.05);
  if (p->yfixed && p->ymax > p->ymin && (!p->logy || p->ymin > 0))
    ylo = p->logy ? log10(p->ymin) : p->ymin, yhi = p->logy ? log10(p->ymax) : p->ymax;
  *r = (plot_range){xlo, xhi, ylo, yhi};
  return PX_OK;
}

/* decimate in place: the output never outgrows the input */
static int decimate_series(const report_plot *p, prepared *ser, const plot_range *r, size_t columns,
                           px_err *err) {
  for (int s = 0; s < p->nseries; s++) {
    if (ser[s].n <= 2 * columns || !nondecreasing(ser[s].x, ser[s].n)) continue;
    double *xo = malloc(2 * columns * sizeof(double)), *yo = malloc(2 * columns * sizeof(double));
    if (!xo || !yo) {
      free(xo), free(yo);
      return px_errorf(err, PX_ERUN, "plot: out of memory");
    }
    ser[s].n =
        report_decimate_minmax(ser[s].x, ser[s].y, ser[s].n, r->xlo, r->xhi, columns, xo, yo);
    free(ser[s].x), free(ser[s].y);
    ser[s].x = xo, ser[s].y = yo;
  }
  return PX_OK;
}

/* the temporary file PLplot writes to (tmp stays "" when none could be made) */
static int make_tmp(char *tmp, size_t n, px_err *err) {
  const char *dir = getenv("TMPDIR");
  if (!dir || !*dir) dir = "/tmp";
  snprintf(tmp, n, "%s/pitchx-plot-XXXXXX", dir);
  int fd = mkstemp(tmp);
  if (fd < 0) {
    tmp[0] = '\0';
    return px_errorf(err, PX_ERUN, "plot: cannot create a temporary file in %s: %s", dir,
                     strerror(errno));
  }
  close(fd);
  return PX_OK;
}

/* the svg device on the stream made for this figure, its colours and viewport */
static int start_device(const report_plot *p, const char *tmp, int w, int h, const double pad[4],
                        const plot_range *r, px_err *err) {
  abort_msg[0] = '\0';
  plsabort(on_abort);
  plsdev("svg");
  plsfnam(tmp);
  plspage(0, 0, w, h, 0, 0);
  plscmap0n(PLOT_NCOL);
  set_rgb(PLOT_COL_BG, 0xFFFFFF);
  set_rgb(PLOT_COL_AXIS, 0x1F2328);
  set_rgb(PLOT_COL_GRID, 0xDADDE2);
  for (int s = 0; s < REPORT_PLOT_MAX_SERIES; s++)
    set_rgb(PLOT_COL_SERIES + s, p->series[s].rgb ? p->series[s].rgb : report_palette[s]);
  unsigned band = p->band.rgb ? p->band.rgb : 0x7F9FBF, span = p->span_rgb ? p->span_rgb : 0xE06666;
  plscol0a(PLOT_COL_BAND, (PLINT)(band >> 16 & 255), (PLINT)(band >> 8 & 255), (PLINT)(band & 255),
           0.35);
  plscol0a(PLOT_COL_SPAN, (PLINT)(span >> 16 & 255), (PLINT)(span >> 8 & 255), (PLINT)(span & 255),
           0.3);
  for (int m = 0; m < REPORT_PLOT_MAX_MARKERS; m++)
    set_rgb(PLOT_COL_MARKER + m, p->markers[m].rgb ? p->markers[m].rgb : 0x1F2328);
  plinit();
  if (abort_msg[0])
    return px_errorf(err, PX_ERUN, "plot: PLplot could not start the svg device: %s", abort_msg);
  pladv(0);
  plschr(0, 0.9);
  const double left = pad[0], right = pad[1], top = pad[2], bottom = pad[3];
  plvpor(left / w, 1 - right / w, bottom / h, 1 - top / h);
  plwind(r->xlo, r->xhi, r->ylo, r->yhi);
  return PX_OK;
}

/* characters of UTF-8 text */
static size_t utf8_chars(const char *s) {
  size_t c = 0;
  for (const unsigned char *q = (const unsigned char *)s; q && *q; q++)
    c += (*q & 0xC0) != 0x80;
  return c;
}

/* a tick's text for PLplot: "^" starts a superscript exponent */
static void tick_text(char *out, size_t n, const char *s) {
  const char *c = strchr(s, '^');
  if (c)
    snprintf(out, n, "%.*s#u%s#d", (int)(c - s), s, c + 1);
  else
    snprintf(out, n, "%s", s);
}

/* grid under everything, then the frame and ticks, then the tick numbers (report_axis_ticks:
 * at least three per axis; PLplot's own would label only the decades of a log axis, none on
 * one spanning less than a decade); returns the width of the widest y number, px */
static double draw_axes(const report_plot *p, const plot_range *r, int w, int h,
                        const double pad[4]) {
  report_tick t[2][REPORT_AXIS_MAX_TICKS];
  int n[2];
  double step[2] = {0, 0};
  for (int axis = 0; axis < 2; axis++) {
    int lg = axis ? p->logy : p->logx;
    double lo = axis ? r->ylo : r->xlo, hi = axis ? r->yhi : r->xhi;
    n[axis] = report_axis_ticks(lg ? pow(10, lo) : lo, lg ? pow(10, hi) : hi, lg, t[axis],
                                REPORT_AXIS_MAX_TICKS);
    if (!lg && n[axis] >= 2) step[axis] = t[axis][1].v - t[axis][0].v;
    /* labels that would touch are left out (a log axis under a decade gets 1 .. 9 of it):
       a y label is a line high (superscripts included), an x label as wide as its text */
    double len = axis ? h - pad[2] - pad[3] : w - pad[0] - pad[1], widest_px = 0;
    for (int k = 0; k < n[axis]; k++)
      widest_px = fmax(widest_px, 7.3 * (double)utf8_chars(t[axis][k].text));
    if (lg)
      n[axis] = report_axis_thin(t[axis], n[axis], 1, lo, hi, len, axis ? 24.0 : widest_px + 8);
  }
  if (p->nxcats > 0) { /* one tick per category, labelled by its name (drawn as plain text) */
    n[0] = p->nxcats < REPORT_AXIS_MAX_TICKS ? p->nxcats : REPORT_AXIS_MAX_TICKS;
    for (int k = 0; k < n[0]; k++) {
      t[0][k].v = t[0][k].pos = k;
      snprintf(t[0][k].text, sizeof t[0][k].text, "%s", p->xcats[k] ? p->xcats[k] : "");
    }
    step[0] = 1;
  }
  char xopt[16], yopt[16];
  snprintf(xopt, sizeof xopt, "g%s", p->logx ? "l" : "");
  snprintf(yopt, sizeof yopt, "g%s", p->logy ? "l" : "");
  plcol0(PLOT_COL_GRID);
  plwidth(0.6);
  plbox(xopt, step[0], 0, yopt, step[1], 0);
  snprintf(xopt, sizeof xopt, "bct%s%s", p->nxcats > 0 ? "" : "s", p->logx ? "l" : "");
  snprintf(yopt, sizeof yopt, "bcts%s", p->logy ? "l" : "");
  plcol0(PLOT_COL_AXIS);
  plwidth(1.0);
  plbox(xopt, step[0], 0, yopt, step[1], 0);
  double widest = 0;
  for (int axis = 0; axis < 2; axis++) {
    double lo = axis ? r->ylo : r->xlo, hi = axis ? r->yhi : r->xhi;
    for (int k = 0; k < n[axis]; k++) {
      char lab[80];
      if (axis == 0 && p->nxcats > 0)
        plot_text(lab, sizeof lab, t[axis][k].text);
      else
        tick_text(lab, sizeof lab, t[axis][k].text);
      double f = (t[axis][k].pos - lo) / (hi - lo);
      if (axis) {
        plmtex("lv", 0.5, f, 1.0, lab);
        widest = fmax(widest, 7.3 * (double)utf8_chars(t[axis][k].text));
        continue;
      }
      /* a number at the frame's right end kept inside the figure: justified leftwards */
      double x = pad[0] + f * (w - pad[0] - pad[1]), len = 7.3 * (double)utf8_chars(lab), j = 0.5;
      if (x + 0.5 * len > w - 3) j = fmin(1.0, 1 - (w - 3 - x) / len);
      plmtex("b", 1.5, f, j, lab);
    }
  }
  return widest;
}

/* the axis labels and the title. The y label is centred on the frame, moved along it when
 * it would run past the figure's top or bottom, and set smaller when it is longer than the
 * figure is high (PLplot's sans-serif at scale 0.9 is about 7.3 px a character); it sits
 * left of the widest y number (a character height is about 11.2 px at that scale) */
static void draw_labels(const report_plot *p, int h, const double pad[4], double ytick_px) {
  char xl[512], yl[512], tl[512];
  plcol0(PLOT_COL_AXIS);
  plot_text(xl, sizeof xl, p->xlabel);
  plot_text(yl, sizeof yl, p->ylabel);
  plot_text(tl, sizeof tl, p->title);
  plmtex("b", 3.2, 0.5, 0.5, xl);
  double len = 7.3 * (double)utf8_chars(p->ylabel), room = h - 8.0, scale = 1.0;
  if (len > room) scale = room / len, len = room;
  double top = pad[2], bottom = h - pad[3], c = 0.5 * (top + bottom); /* y down, px */
  if (c - 0.5 * len < 4) c = 4 + 0.5 * len;
  if (c + 0.5 * len > h - 4) c = h - 4 - 0.5 * len;
  plschr(0, 0.9 * scale);
  double disp = fmin(9.0, fmax(6.8, (ytick_px + 26) / 11.2));
  plmtex("l", disp / scale, (bottom - c) / (bottom - top), 0.5, yl);
  plschr(0, 0.9);
  if (tl[0]) {
    plschr(0, 1.05);
    plmtex("t", 1.0, 0.0, 0.0, tl);
    plschr(0, 0.9);
  }
}

/* the lines, dashed where asked, and a filled diamond (4 px from its centre) at each point of a
 * series drawn with points; px_x, px_y: pixels per plot unit */
static void draw_lines(const report_plot *p, const prepared *ser, double px_x, double px_y) {
  for (int s = 0; s < p->nseries; s++) {
    if (ser[s].n == 0) continue;
    plcol0(PLOT_COL_SERIES + s);
    double w = p->series[s].width > 0 ? p->series[s].width : 1.4;
    /* a dashed series solid, marked by its width for dash_series */
    plwidth(p->series[s].dashed ? w + DASH_MARK_WIDTH : w);
    if (!(p->nolines >> s & 1)) plline((PLINT)ser[s].n, ser[s].x, ser[s].y);
    plwidth(w); /* nothing drawn after it carries the mark */
    for (size_t i = 0; (p->points >> s & 1) && i < ser[s].n; i++) {
      double x = ser[s].x[i], y = ser[s].y[i], dx = 4 / px_x, dy = 4 / px_y;
      PLFLT xs[4] = {x - dx, x, x + dx, x}, ys[4] = {y, y + dy, y, y - dy};
      plfill(4, xs, ys);
    }
  }
}

int report_plot_lines(const report_plot *p, char **svg_out, px_err *err) {
  static unsigned long counter = 0;
  prepared ser[REPORT_PLOT_MAX_SERIES] = {{0}};
  char tmp[4096] = "";
  char *svg = NULL;
  int status = PX_OK, stream_open = 0;
  PLINT old_stream = 0;

  if (!p || !svg_out) return px_errorf(err, PX_EINPUT, "report_plot_lines: NULL plot or output");
  *svg_out = NULL;
  int w = p->width_px > 0 ? p->width_px : 900, h = p->height_px > 0 ? p->height_px : 300;
  if ((status = check_plot(p, w, h, err))) return status;
  const double top = p->title && *p->title ? 34 : 14;
  size_t columns = (size_t)(w - 104 - 16); /* the frame's width, px */
  plot_range r = {0, 0, 0, 0};
  if ((status = prepare_series(p, ser, &r, err)) ||
      (status = decimate_series(p, ser, &r, columns, err)) ||
      (status = make_tmp(tmp, sizeof tmp, err)))
    goto cleanup;
  plot_marker_lane(p, &r, (double)columns);
  /* inside: the corner that covers no data (or the fewest points), else below the axis */
  int place = p->legend == REPORT_LEGEND_BELOW
                  ? PLOT_LEGEND_OUT
                  : plot_legend_place(p, ser, &r, (double)columns, h - top - 50.0);
  int rows = place == PLOT_LEGEND_OUT ? plot_legend_rows(p) : 0;
  double legend_px = rows ? PLOT_LEGEND_ROW_PX * rows + 10 : 0;
  h += (int)legend_px;
  /* layout in pixels: room for tick labels and axis labels left and below, the title above,
   * and the legend's rows under the axis label when it sits below */
  const double pad[4] = {104, 16, top, 50 + legend_px}; /* l r t b */

  /* a fresh stream per figure, so figures never share state */
  plgstrm(&old_stream);
  PLINT strm;
  plmkstrm(&strm);
  stream_open = 1;
  if ((status = start_device(p, tmp, w, h, pad, &r, err))) goto cleanup;
  double ytick_px = draw_axes(p, &r, w, h, pad);
  plot_draw_spans(p, &r, (double)columns / (r.xhi - r.xlo));
  if ((status = plot_draw_band(p, &r, columns))) {
    px_errorf(err, status, "plot: out of memory for the band");
    goto cleanup;
  }
  draw_labels(p, h, pad, ytick_px);
  draw_lines(p, ser, (double)columns / (r.xhi - r.xlo), (h - pad[2] - pad[3]) / (r.yhi - r.ylo));
  plot_draw_markers(p, &r, (double)columns);
  plot_draw_legend(p, place, 46.0 / (h - pad[2] - pad[3]));
  plend1();
  stream_open = 0;
  plsstrm(old_stream);

  if (!(svg = read_all(tmp, err))) {
    status = PX_ERUN;
    goto cleanup;
  }
  char idbuf[64];
  if (!p->id) snprintf(idbuf, sizeof idbuf, "pxplot%lu", ++counter);
  svg = finish_svg(svg, w, h, pad, p, &r, p->id ? p->id : idbuf, err);
  if (!svg) {
    status = PX_ERUN;
    goto cleanup;
  }
  *svg_out = svg;

cleanup:
  if (stream_open) {
    plend1();
    plsstrm(old_stream);
  }
  if (tmp[0]) unlink(tmp);
  for (int s = 0; s < REPORT_PLOT_MAX_SERIES; s++)
    free(ser[s].x), free(ser[s].y);
  return status;
}
