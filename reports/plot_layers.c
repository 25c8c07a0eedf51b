/* The layers of a figure besides its lines: shaded x intervals, a filled band, vertical
 * markers with labels, and the legend (inside the top-right corner, or below the axis).
 * Called by plot.c on the open PLplot stream, in plot coordinates (log10 on log axes). */
#include "plot_internal.h"

#include <math.h>
#include <plplot.h>
#include <stdlib.h>

/* ---------------------------------------------------------------- spans */

/* x intervals over the full height, merged where the gap between two is under a pixel, so a
 * state that flickers on and off thousands of times draws as a few hundred rectangles */
void plot_draw_spans(const report_plot *p, const plot_range *r, double px_per_x) {
  if (!p->spans || !p->nspans) return;
  plcol0(PLOT_COL_SPAN);
  double a = NAN, b = NAN;
  for (size_t i = 0; i <= p->nspans; i++) {
    double x0 = NAN, x1 = NAN;
    if (i < p->nspans) {
      x0 = p->spans[i].x0, x1 = p->spans[i].x1;
      if (p->logx) x0 = x0 > 0 ? log10(x0) : NAN, x1 = x1 > 0 ? log10(x1) : NAN;
      if (!isfinite(x0) || !isfinite(x1) || x1 < x0) continue;
      x0 = fmax(x0, r->xlo), x1 = fmin(x1, r->xhi);
      if (x1 < x0) continue;
      if (isfinite(a) && (x0 - b) * px_per_x < 1.0) {
        b = fmax(b, x1);
        continue;
      }
    }
    if (isfinite(a)) {
      if ((b - a) * px_per_x < 1.0) b = a + 1.0 / px_per_x; /* at least a pixel wide */
      PLFLT xs[4] = {a, b, b, a}, ys[4] = {r->ylo, r->ylo, r->yhi, r->yhi};
      plfill(4, xs, ys);
    }
    a = x0, b = x1;
  }
}

/* ---------------------------------------------------------------- band */

/* the band as one polygon: hi forward, lo backward; with more points than 2 per pixel column
 * each column keeps its lowest lo and highest hi, so no excursion of the band is lost */
int plot_draw_band(const report_plot *p, const plot_range *r, size_t columns) {
  const report_band *b = &p->band;
  if (!b->n || !b->x || !b->lo || !b->hi) return PX_OK;
  size_t m = b->n > 2 * columns ? columns : b->n;
  double *xs = malloc(2 * m * sizeof *xs), *ys = malloc(2 * m * sizeof *ys);
  double *lo = malloc(m * sizeof *lo), *hi = malloc(m * sizeof *hi), *xc = malloc(m * sizeof *xc);
  int st = PX_ERUN;
  if (!xs || !ys || !lo || !hi || !xc) goto cleanup;
  size_t k = 0;
  if (m == b->n) {
    for (size_t i = 0; i < b->n; i++) {
      double x = p->logx ? (b->x[i] > 0 ? log10(b->x[i]) : NAN) : b->x[i];
      if (!isfinite(x) || !isfinite(b->lo[i]) || !isfinite(b->hi[i])) continue;
      xc[k] = x, lo[k] = b->lo[i], hi[k] = b->hi[i], k++;
    }
  } else {
    for (size_t c = 0; c < m; c++)
      lo[c] = INFINITY, hi[c] = -INFINITY;
    double w = (r->xhi - r->xlo) / (double)m;
    for (size_t i = 0; i < b->n; i++) {
      double x = p->logx ? (b->x[i] > 0 ? log10(b->x[i]) : NAN) : b->x[i];
      if (!isfinite(x) || !isfinite(b->lo[i]) || !isfinite(b->hi[i])) continue;
      if (x < r->xlo || x > r->xhi) continue;
      size_t c = (size_t)((x - r->xlo) / w);
      c = c >= m ? m - 1 : c;
      lo[c] = fmin(lo[c], b->lo[i]), hi[c] = fmax(hi[c], b->hi[i]);
    }
    for (size_t c = 0; c < m; c++)
      if (lo[c] <= hi[c]) xc[k] = r->xlo + ((double)c + 0.5) * w, lo[k] = lo[c], hi[k] = hi[c], k++;
  }
  for (size_t i = 0; i < k; i++) {
    xs[i] = xc[i], ys[i] = p->logy ? log10(fmax(hi[i], 1e-300)) : hi[i];
    xs[2 * k - 1 - i] = xc[i], ys[2 * k - 1 - i] = p->logy ? log10(fmax(lo[i], 1e-300)) : lo[i];
  }
  if (k >= 2) {
    plcol0(PLOT_COL_BAND);
    plfill((PLINT)(2 * k), xs, ys);
  }
  st = PX_OK;
cleanup:
  free(xs), free(ys), free(lo), free(hi), free(xc);
  return st;
}

/* ---------------------------------------------------------------- markers */

/* the label rows of the markers (row[i], -1 for none) and how many rows they take: each label,
 * in the order given, goes to the first of three rows where it overlaps no label placed
 * before it (widths estimated at 6.2 px a character at the markers' text size); when none is
 * free, the row i % 3. A label in the right fifth sits left of its line. */
int plot_marker_rows(const report_plot *p, const plot_range *r, double frame_px, int *row) {
  double a[3][REPORT_PLOT_MAX_MARKERS], b[3][REPORT_PLOT_MAX_MARKERS];
  int n[3] = {0, 0, 0}, used = 0;
  for (int i = 0; i < p->nmarkers && i < REPORT_PLOT_MAX_MARKERS; i++) {
    const report_marker *mk = &p->markers[i];
    double x = p->logx ? (mk->x > 0 ? log10(mk->x) : NAN) : mk->x;
    row[i] = -1;
    if (!isfinite(x) || x < r->xlo || x > r->xhi || !mk->label || !*mk->label) continue;
    size_t chars = 0;
    for (const unsigned char *q = (const unsigned char *)mk->label; *q; q++)
      chars += (*q & 0xC0) != 0x80;
    double fx = (x - r->xlo) / (r->xhi - r->xlo), px = fx * frame_px, len = 6.2 * (double)chars;
    double lo = fx > 0.8 ? px - 5 - len : px + 1, hi = fx > 0.8 ? px - 1 : px + 5 + len;
    int k = 0;
    for (; k < 3; k++) {
      int clash = 0;
      for (int j = 0; j < n[k]; j++)
        clash |= lo < b[k][j] + 4 && hi > a[k][j] - 4;
      if (!clash) break;
    }
    if (k == 3) k = i % 3;
    a[k][n[k]] = lo, b[k][n[k]] = hi, n[k]++;
    row[i] = k;
    used = k + 1 > used ? k + 1 : used;
  }
  return used;
}

/* the top of the y range raised so that the markers' label rows sit in a lane above the data
 * (0.04 + 0.075 a row of the height), not over a curve; none on a fixed y range */
void plot_marker_lane(const report_plot *p, plot_range *r, double frame_px) {
  int row[REPORT_PLOT_MAX_MARKERS];
  int rows = plot_marker_rows(p, r, frame_px, row);
  if (!rows || p->yfixed) return;
  r->yhi = r->ylo + (r->yhi - r->ylo) / (1 - (0.04 + 0.075 * rows));
}

/* vertical lines with their labels near the top, in the rows plot_marker_rows gives them */
void plot_draw_markers(const report_plot *p, const plot_range *r, double frame_px) {
  PLINT mark = 1500, space = 1500;
  int row[REPORT_PLOT_MAX_MARKERS];
  plot_marker_rows(p, r, frame_px, row);
  for (int i = 0; i < p->nmarkers && i < REPORT_PLOT_MAX_MARKERS; i++) {
    const report_marker *mk = &p->markers[i];
    double x = p->logx ? (mk->x > 0 ? log10(mk->x) : NAN) : mk->x;
    if (!isfinite(x) || x < r->xlo || x > r->xhi) continue;
    plcol0(PLOT_COL_MARKER + i);
    plwidth(1.2);
    if (mk->dashed) plstyl(1, &mark, &space);
    PLFLT xs[2] = {x, x}, ys[2] = {r->ylo, r->yhi};
    plline(2, xs, ys);
    plstyl(0, NULL, NULL);
    if (row[i] < 0) continue;
    char lab[256];
    plot_text(lab, sizeof lab, mk->label);
    double fx = (x - r->xlo) / (r->xhi - r->xlo), dx = 0.006 * (r->xhi - r->xlo);
    double y = r->yhi - (0.06 + 0.075 * row[i]) * (r->yhi - r->ylo);
    plschr(0, 0.75);
    if (fx > 0.8)
      plptex(x - dx, y, 1, 0, 1.0, lab);
    else
      plptex(x + dx, y, 1, 0, 0.0, lab);
    plschr(0, 0.9);
  }
}

/* ---------------------------------------------------------------- legend */

/* entries and the longest label, in bytes of UTF-8 counted as characters */
static int legend_count(const report_plot *p, size_t *longest) {
  const char *l[PLOT_LEGEND_MAX];
  int n = 0;
  for (int s = 0; s < p->nseries; s++)
    if (p->series[s].label && *p->series[s].label) l[n++] = p->series[s].label;
  if (p->band.n && p->band.label && *p->band.label) l[n++] = p->band.label;
  if (p->nspans && p->span_label && *p->span_label) l[n++] = p->span_label;
  *longest = 0;
  for (int i = 0; i < n; i++) {
    size_t c = 0;
    for (const unsigned char *q = (const unsigned char *)l[i]; *q; q++)
      c += (*q & 0xC0) != 0x80;
    *longest = c > *longest ? c : *longest;
  }
  return n;
}

/* columns of a legend below the axis: as many (up to PLOT_LEGEND_COLS) as the longest label
 * lets fit in the plot's width (PLplot sizes a column at about 12 px per character) */
static int legend_cols(const report_plot *p, int n, size_t longest) {
  double w = (p->width_px > 0 ? p->width_px : 900) - 120;
  int c = PLOT_LEGEND_COLS;
  while (c > 1 && (w / c - 40) / 12.0 < (double)longest)
    c--;
  return n < c ? (n ? n : 1) : c;
}

int plot_legend_rows(const report_plot *p) {
  size_t longest;
  int n = legend_count(p, &longest), c = legend_cols(p, n, longest);
  return n ? (n + c - 1) / c : 0;
}

typedef struct legend_entries {
  PLINT opt[PLOT_LEGEND_MAX], tcol[PLOT_LEGEND_MAX], lcol[PLOT_LEGEND_MAX];
  PLINT lsty[PLOT_LEGEND_MAX], bcol[PLOT_LEGEND_MAX], bpat[PLOT_LEGEND_MAX], zero[PLOT_LEGEND_MAX];
  PLFLT lwid[PLOT_LEGEND_MAX], bscale[PLOT_LEGEND_MAX], fzero[PLOT_LEGEND_MAX];
  char labels[PLOT_LEGEND_MAX][256];
  const char *texts[PLOT_LEGEND_MAX], *syms[PLOT_LEGEND_MAX];
  PLINT n;
} legend_entries;

static void add_entry(legend_entries *e, const char *label, int box, int col, int dashed,
                      double width) {
  PLINT k = e->n++;
  plot_text(e->labels[k], sizeof e->labels[k], label);
  e->opt[k] = box ? PL_LEGEND_COLOR_BOX : PL_LEGEND_LINE;
  e->tcol[k] = PLOT_COL_AXIS;
  e->lcol[k] = col, e->bcol[k] = col;
  e->lsty[k] = dashed ? 2 : 1;
  e->lwid[k] = width;
  e->bpat[k] = 0, e->bscale[k] = 0.6;
  e->zero[k] = 0, e->fzero[k] = 0;
  e->texts[k] = e->labels[k];
  e->syms[k] = "";
}

/* the legend box inside the frame, as fractions of it: width and height (PLplot's legend at
 * text scale 0.8: about 6.6 px a character, 21 px a row, and the sample line) */
static void legend_box(const report_plot *p, double frame_w, double frame_h, double *fw,
                       double *fh) {
  size_t longest = 0;
  int n = legend_count(p, &longest);
  *fw = (70 + 6.6 * (double)longest) / frame_w;
  *fh = (21.0 * n + 10) / frame_h;
}

int plot_legend_place(const report_plot *p, const prepared *ser, const plot_range *r,
                      double frame_w, double frame_h) {
  size_t longest;
  if (!legend_count(p, &longest)) return PLOT_LEGEND_TR;
  double fw, fh;
  legend_box(p, frame_w, frame_h, &fw, &fh);
  int row[REPORT_PLOT_MAX_MARKERS], lane = plot_marker_rows(p, r, frame_w, row) > 0;
  size_t count[4] = {0, 0, 0, 0};
  for (int s = 0; s < p->nseries; s++)
    for (size_t i = 0; i < ser[s].n; i++) {
      double fx = (ser[s].x[i] - r->xlo) / (r->xhi - r->xlo);
      double fy = (ser[s].y[i] - r->ylo) / (r->yhi - r->ylo);
      int right = fx >= 1 - 0.01 - fw - 0.01, left = fx <= 0.01 + fw + 0.01;
      int topp = fy >= 1 - 0.02 - fh - 0.02, bottom = fy <= 0.02 + fh + 0.02;
      count[PLOT_LEGEND_TR] += right && topp;
      count[PLOT_LEGEND_TL] += left && topp;
      count[PLOT_LEGEND_BR] += right && bottom;
      count[PLOT_LEGEND_BL] += left && bottom;
    }
  for (int c = lane ? PLOT_LEGEND_BR : PLOT_LEGEND_TR; c <= PLOT_LEGEND_BL; c++)
    if (count[c] == 0) return c;
  return PLOT_LEGEND_OUT;
}

/* the labelled series, then the band and the shaded state as colour boxes */
void plot_draw_legend(const report_plot *p, int place, double below_offset) {
  legend_entries e;
  e.n = 0;
  for (int s = 0; s < p->nseries; s++)
    if (p->series[s].label && *p->series[s].label)
      add_entry(&e, p->series[s].label, 0, PLOT_COL_SERIES + s, p->series[s].dashed,
                p->series[s].width > 0 ? p->series[s].width : 1.4);
  if (p->band.n && p->band.label && *p->band.label)
    add_entry(&e, p->band.label, 1, PLOT_COL_BAND, 0, 1);
  if (p->nspans && p->span_label && *p->span_label)
    add_entry(&e, p->span_label, 1, PLOT_COL_SPAN, 0, 1);
  if (!e.n) return;
  PLFLT lw, lh;
  plschr(0, 0.8);
  int below = place == PLOT_LEGEND_OUT;
  size_t longest = 0;
  int count = legend_count(p, &longest);
  int cols = legend_cols(p, count, longest);
  PLINT ncol = below ? cols : 1;
  PLINT nrow = below ? (e.n + ncol - 1) / ncol : e.n;
  static const PLINT corner[4] = {
      PL_POSITION_TOP | PL_POSITION_RIGHT, PL_POSITION_TOP | PL_POSITION_LEFT,
      PL_POSITION_BOTTOM | PL_POSITION_RIGHT, PL_POSITION_BOTTOM | PL_POSITION_LEFT};
  PLINT pos = below ? PL_POSITION_BOTTOM | PL_POSITION_OUTSIDE : corner[place] | PL_POSITION_INSIDE;
  PLINT o = PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX | (below ? PL_LEGEND_ROW_MAJOR : 0);
  pllegend(&lw, &lh, o, pos, below ? 0 : 0.01, below ? below_offset : 0.02, 0.05, PLOT_COL_BG,
           PLOT_COL_GRID, 1, nrow, ncol, e.n, e.opt, 0.6, 0.9, 2.2, 0.0, e.tcol, e.texts, e.bcol,
           e.bpat, e.bscale, e.lwid, e.lcol, e.lsty, e.lwid, e.zero, e.fzero, e.zero, e.syms);
  plschr(0, 0.9);
}
