/* Private to reports/: the pieces of a figure that plot.c and plot_layers.c share. */
#ifndef PITCHX_PLOT_INTERNAL_H
#define PITCHX_PLOT_INTERNAL_H

#include "report.h"

/* cmap0 slots: background, axes, grid, the series, the band, the spans, the markers */
enum {
  PLOT_COL_BG = 0,
  PLOT_COL_AXIS = 1,
  PLOT_COL_GRID = 2,
  PLOT_COL_SERIES = 3, /* .. 8 */
  PLOT_COL_BAND = 9,
  PLOT_COL_SPAN = 10,
  PLOT_COL_MARKER = 11 /* .. 11 + REPORT_PLOT_MAX_MARKERS - 1, past 16 set by plscmap0n */
};
#define PLOT_NCOL (PLOT_COL_MARKER + REPORT_PLOT_MAX_MARKERS)
#define PLOT_LEGEND_COLS 3 /* entries per row of a legend below the axis */
#define PLOT_LEGEND_MAX (REPORT_PLOT_MAX_SERIES + 2)
#define PLOT_LEGEND_ROW_PX 22 /* height of one legend row below the axis (text_spacing 2.2) */

/* the drawn window in data (or log10) units */
typedef struct plot_range {
  double xlo, xhi, ylo, yhi;
} plot_range;

/* a series in plot coordinates (log10 on log axes), finite points only */
typedef struct prepared {
  double *x, *y;
  size_t n;
} prepared;

/* where the legend goes: a corner inside the frame, or below the axis label */
enum { PLOT_LEGEND_TR, PLOT_LEGEND_TL, PLOT_LEGEND_BR, PLOT_LEGEND_BL, PLOT_LEGEND_OUT };

/* plain text for PLplot: '#' (its escape character) doubled */
void plot_text(char *out, size_t n, const char *s);

void plot_draw_spans(const report_plot *p, const plot_range *r, double px_per_x);
int plot_draw_band(const report_plot *p, const plot_range *r, size_t columns);
/* the markers' label rows (row[i] per marker, -1 unlabelled or off the axis); rows used */
int plot_marker_rows(const report_plot *p, const plot_range *r, double frame_px, int *row);
/* raises r->yhi so that the label rows sit in a lane above the data (not on a fixed range) */
void plot_marker_lane(const report_plot *p, plot_range *r, double frame_px);
void plot_draw_markers(const report_plot *p, const plot_range *r, double frame_px);
/* rows a legend below the axis takes (0 when no entry has a label) */
int plot_legend_rows(const report_plot *p);
/* the corner of the frame (frame_w x frame_h px) whose legend box would cover the fewest
 * points of the series (none: the first such of top right, top left, bottom right, bottom
 * left; top corners only when no marker label lane is there), or PLOT_LEGEND_OUT when every
 * corner would cover some */
int plot_legend_place(const report_plot *p, const prepared *ser, const plot_range *r,
                      double frame_w, double frame_h);
/* place from plot_legend_place; below_offset: the legend's distance under the viewport, in
 * viewport heights, when it sits below */
void plot_draw_legend(const report_plot *p, int place, double below_offset);

#endif
