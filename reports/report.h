/* pitchx reports: the writers behind report.json, junit.xml, report.md, report.html and the
 * CSV traces. They know nothing about where the numbers come from (compare/, the models): the
 * CLI feeds them strings, numbers, tables and series.
 *
 * Every writer is deterministic: the same calls give the same bytes (no clock, no host name,
 * no addresses in the output; JUnit times and timestamps are zeroed in deterministic mode).
 * Functions that write to a FILE* report a failed write (ferror, ENOSPC) as PX_ERUN; files
 * named by a path are written atomically through px_out (core.h).
 */
#ifndef PITCHX_REPORT_H
#define PITCHX_REPORT_H

#include <stddef.h>
#include <stdio.h>
#include <time.h>

#include "core.h"
#include "trace.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- JSON writer */

/* A streaming, pretty-printed JSON writer (2-space indent, one member per line, keys in the
 * order they are written). Strings are escaped per RFC 8259 (", \, and every control char
 * below 0x20); valid UTF-8 passes through unchanged, invalid bytes become U+FFFD so that the
 * output is always valid UTF-8 JSON. Numbers are printed as the shortest text that reads back
 * to the same double (report_fmt_shortest: 0.35, not 0.34999999999999998);
 * NaN and +-Inf are written as null and counted in nonfinite. Misuse (a value where a key is
 * due, unbalanced ends, nesting past REPORT_JSON_MAX_DEPTH) is recorded and reported by
 * report_json_finish. */
#define REPORT_JSON_MAX_DEPTH 32
typedef struct report_json {
  FILE *f;
  int depth;                        /* open containers */
  char kind[REPORT_JSON_MAX_DEPTH]; /* 'o' object or 'a' array per level */
  int count[REPORT_JSON_MAX_DEPTH]; /* members written so far per level */
  int want_value;                   /* 1 after a key, until its value */
  int done;                         /* the top-level value is complete */
  long nonfinite;                   /* numbers written as null because not finite */
  char misuse[160];                 /* first misuse, "" when none */
} report_json;

void report_json_init(report_json *j, FILE *f);
void report_json_begin_object(report_json *j);
void report_json_end_object(report_json *j);
void report_json_begin_array(report_json *j);
void report_json_end_array(report_json *j);
void report_json_key(report_json *j, const char *key);  /* inside an object, before a value */
void report_json_string(report_json *j, const char *s); /* NULL writes null */
void report_json_number(report_json *j, double v);      /* shortest round trip, non-finite: null */
void report_json_int(report_json *j, long long v);
void report_json_bool(report_json *j, int b);
void report_json_null(report_json *j);
/* key + value shorthands. report_json_kv_number also writes a sibling member
 * "<key>_nonfinite": "nan" | "inf" | "-inf" when v is not finite, so a reader can tell a
 * missing number from an overflowed one. */
void report_json_kv_string(report_json *j, const char *key, const char *s);
void report_json_kv_number(report_json *j, const char *key, double v);
void report_json_kv_int(report_json *j, const char *key, long long v);
void report_json_kv_bool(report_json *j, const char *key, int b);
/* Ends the document with a newline and checks it: PX_EINPUT on misuse or an unfinished
 * document, PX_ERUN when the stream had a write error. */
int report_json_finish(report_json *j, px_err *err);

/* ---------------------------------------------------------------- JUnit XML */

/* One criterion as a JUnit test case, in one of four outcomes:
 *   passed            <system-out> with the sentence and the numbers;
 *   failed            <failure type="tolerance" message=SENTENCE>, the numbers in its body;
 *   skipped (not gated, information only) <skipped>SENTENCE</skipped>: a consumer counts it as
 *                     skipped, never as passed, and the sentence carries the real verdict;
 *   error (the run could not complete) <error type="run" message=MESSAGE>: counted in errors.
 * SENTENCE is c->sentence when given (e.g. "RMS theta_ddot_rad_s2 deviation -0.156 % is
 * outside ±0.33 %"), else "measured X UNIT against tolerance Y UNIT". Measured values are
 * written with %.6g, tolerances with the shortest text that reads back to the same double
 * (report_fmt_shortest: 0.0045, not 0.0044999999999999997). */
typedef struct report_case {
  const char *classname; /* e.g. "pitchx.paper.ode_vs_analytic"; NULL -> suite name */
  const char *name;      /* criterion name, e.g. "peak_theta_ddot_rel" (required) */
  int passed;            /* 1 pass, 0 fail */
  double measured;       /* measured value, in unit */
  double tolerance;      /* the tolerance it was held to, in unit */
  const char *unit;      /* unit of measured and tolerance, e.g. "1" or "rad/s^2"; NULL -> "" */
  const char *message;   /* optional extra line (criterion description), NULL for none */
  double time_s;         /* time spent on this case, s (written 0 when deterministic) */
  int skipped;           /* 1: information only, not gated (<skipped>); passed is ignored */
  int error;             /* 1: the run could not complete (<error>, message is the reason) */
  const char *sentence;  /* the outcome as one sentence; NULL: the measured-against line */
} report_case;

typedef struct report_kv {
  const char *key;
  const char *value;
} report_kv;

/* One reading (one testsuite). */
typedef struct report_suite {
  const char *name; /* required */
  const report_case *cases;
  size_t ncases;
  const report_kv *props; /* optional <properties>, e.g. config name, versions */
  size_t nprops;
} report_suite;

/* Writes <testsuites name=...> holding one <testsuite> per suite (for `pitchx paper`, one per
 * reading), with tests, failures, errors and skipped counted per suite and in total. timestamp is written as ISO 8601 UTC (1970-01-01T00:00:00 when deterministic);
 * case and suite times are 0 when deterministic. Valid against reports/junit/jenkins-junit.xsd.
 * PX_EINPUT for a missing name, PX_ERUN on a write error. */
int report_junit_write_suites(FILE *f, const char *name, const report_suite *suites, size_t nsuites,
                              time_t timestamp, int deterministic, px_err *err);
/* One suite: the same document with a single <testsuite>. */
int report_junit_write(FILE *f, const char *suite, const report_case *cases, size_t n,
                       time_t timestamp, int deterministic, px_err *err);

/* ---------------------------------------------------------------- figures (PLplot SVG) */

#define REPORT_PLOT_MAX_SERIES 6
typedef struct report_series {
  const double *x, *y; /* n points; non-finite points (and <= 0 on a log axis) are skipped */
  size_t n;
  unsigned rgb;      /* colour 0xRRGGBB; 0 picks the palette colour of the series index */
  const char *label; /* legend label; NULL or "" for no legend entry */
  int dashed;        /* 1 draws a dashed line */
  double width;      /* line width, px; 0 -> 1.4 (a thinner line drawn last stays readable
                        on top of a wider one) */
} report_series;

/* A vertical line across the plot at x (data units), its label beside it near the top. */
#define REPORT_PLOT_MAX_MARKERS 8
typedef struct report_marker {
  double x;
  const char *label; /* e.g. "14.46 Hz"; NULL for none */
  unsigned rgb;      /* 0 -> the axis colour */
  int dashed;
} report_marker;

/* A filled band between lo(x) and hi(x), drawn under the lines (a tolerance tube, say). */
typedef struct report_band {
  const double *x, *lo, *hi; /* n points, x non-decreasing; non-finite points are skipped */
  size_t n;
  unsigned rgb;      /* 0 -> light grey-blue; drawn at 35 % opacity */
  const char *label; /* legend entry (a colour box) */
} report_band;

/* An x interval shaded over the full height (a state such as the tyre in tension). */
typedef struct report_span {
  double x0, x1;
} report_span;

enum { REPORT_LEGEND_INSIDE = 0, REPORT_LEGEND_BELOW = 1 };

typedef struct report_plot {
  const char *title;  /* may be NULL */
  const char *xlabel; /* with unit, e.g. "time t (s)" (required) */
  const char *ylabel; /* with unit, e.g. "pitch acceleration (rad/s^2)" (required) */
  report_series series[REPORT_PLOT_MAX_SERIES];
  int nseries;    /* 1 .. REPORT_PLOT_MAX_SERIES */
  int logx, logy; /* 1 for a log10 axis (PSDs) */
  int width_px;   /* 0 -> 900 */
  int height_px;  /* 0 -> 300 (plus the legend's rows when it sits below) */
  const char *id; /* prefix for ids inside the SVG, unique per page; NULL -> "pxplotN"
                     with N counting calls in this process, which depends on what the
                     process drew before (and, after a fork, on when it forked): a page
                     that must be byte-reproducible names its figures */
  int xfixed;     /* 1: the x axis spans exactly [xmin, xmax] (data units, > 0 on a log
                           axis); the y range then fits the points inside it */
  double xmin, xmax;
  int yfixed; /* 1: the y axis spans exactly [ymin, ymax]; lines beyond are clipped */
  double ymin, ymax;
  int legend; /* REPORT_LEGEND_INSIDE (top right) or REPORT_LEGEND_BELOW (under the
                           axis label, never over a curve) */
  report_marker markers[REPORT_PLOT_MAX_MARKERS];
  int nmarkers;
  report_band band;          /* band.n == 0: none */
  int band_free;             /* 1: the band does not widen the y range (it is drawn clipped to the
                        frame), so the series decide it: a difference inside a wide tube */
  double ykeep_lo, ykeep_hi; /* ykeep_lo < ykeep_hi: the y range takes in at least this
                                interval (a floor, so a zero difference is no 1e-300 axis) */
  int yfit_cut; /* 1: the y range fits only the points with x < yfit_x (linear x); the rest
                    are drawn clipped (a difference after its divergence) */
  double yfit_x;
  const report_span *spans;
  size_t nspans;
  unsigned span_rgb; /* 0 -> light red; drawn at 30 % opacity */
  const char *span_label;
  const char *const *xcats; /* nxcats > 0: a categorical x axis, category i at x = i (the
                               series' x are indices), labelled xcats[i]; never log */
  int nxcats;
  unsigned points;  /* bit s: series s gets a filled diamond at each of its points (a few
                        measured points, categories) */
  unsigned nolines; /* bit s: series s is drawn without its line (points only) */
} report_plot;

/* The default palette (colour-blind safe, Okabe-Ito), used when a series' rgb is 0. */
extern const unsigned report_palette[REPORT_PLOT_MAX_SERIES];

/* The numbers of an axis, as report_plot_lines draws them (public so that a test can hold the
 * rules to account). report_axis_range pads the data range [*lo, *hi] by frac of its width on
 * each side (in log10 units when logscale: pass log10 values); a range of one value (or below
 * 1e-9 of its magnitude) becomes value +- 10 % (+- 1 at 0, +- half a decade on a log axis),
 * and values all below 1e-200 in magnitude are zero to a reader: [-1, 1]. */
void report_axis_range(double *lo, double *hi, int logscale, double frac);

/* One tick label: the value (data units), its place on the axis (the value, or log10 of it on
 * a log axis) and its text ("0.25", "1.5e+07", "10^-3", "2\u00d710^-5": "^" starts the
 * exponent, which the figure sets as a superscript). */
typedef struct report_tick {
  double v, pos;
  char text[32];
} report_tick;
#define REPORT_AXIS_MAX_TICKS 40
/* The labelled ticks of an axis drawn over [lo, hi] (data units, 0 < lo on a log axis), up to
 * max, in increasing order; returns how many. A linear axis: the multiples of the coarsest
 * 1-2-5 step that gives at most 7 of them, or a finer one when that gives fewer than 3, each
 * printed with the decimals its step needs (the whole axis in e-notation when its largest
 * |value| is past 1e7 or below 1e-3, or its step under 1e-8). A log axis:
 * every decade (every k-th, k = ceil(decades/6)) when that gives 3 or more; else 1, 2, 5 of
 * each decade, then 1, 2, 3, 5, then 1 .. 9; and for a span under a factor of about 1.5 the
 * linear ticks placed on it. So any lo < hi gets at least three distinct labels. */
int report_axis_ticks(double lo, double hi, int logscale, report_tick *t, int max);
/* Thins the n ticks t of an axis over [lo, hi] (in tick positions: log10 on a log axis) drawn
 * len_px long so that no two kept labels are closer than gap_px: on a log axis the decades
 * keep their place first, then 5, 2 and 3 of each decade, then the rest; a linear axis's
 * evenly spaced ticks keep every one that fits, first to last. Three or fewer ticks are kept
 * as they are. Returns how many remain (in order, at the front of t). */
int report_axis_thin(report_tick *t, int n, int logscale, double lo, double hi, double len_px,
                     double gap_px);

/* Draws p with PLplot's svg device into a temporary file, reads it back and returns the SVG
 * element as a malloc'd string (free() it) ready for inline HTML: no XML prolog, no DOCTYPE,
 * width/height in px, class="pxplot", and the drawn x range as data-xscale="lin"|"log",
 * data-xmin, data-xmax (data units, %.6g). Series longer than 2 points per pixel column are
 * decimated with report_decimate_minmax. PX_EINPUT for a bad plot (no series, no labels,
 * no finite point), PX_ERUN when PLplot or the temporary file fails. */
int report_plot_lines(const report_plot *p, char **svg_out, px_err *err);

/* Min/max decimation: splits [x0, x1] into `columns` equal bins and keeps, per bin, the
 * points with the smallest and the largest y (in their original order; one point if they
 * coincide). Points outside [x0, x1] or with non-finite x or y are dropped. x must be
 * non-decreasing (if it goes backwards, output stops at the 2 * columns bound, never beyond).
 * Writes at most 2 * columns points to xo, yo and returns how many. Every local extreme that is the
 * extreme of its bin survives, so peaks are never lost. */
size_t report_decimate_minmax(const double *x, const double *y, size_t n, double x0, double x1,
                              size_t columns, double *xo, double *yo);

/* ---------------------------------------------------------------- HTML page */

/* One self-contained HTML5 page streamed to a FILE*: inline CSS, inline SVG, no scripts and
 * no external fetch. Text is HTML-escaped; invalid UTF-8 becomes U+FFFD. Table cells that
 * parse entirely as a number are right-aligned; cells "pass"/"fail" (any case) are coloured. */
typedef struct report_html {
  FILE *f;
  int figures; /* figures written, numbers the captions */
  int tables;
} report_html;

void report_html_begin(report_html *h, FILE *f, const char *title);
/* s as HTML text into buf (size n > 0, always terminated; cut between characters, never inside
 * an entity), by the page's own rules, for a caller that writes markup of its own (an SVG of
 * its own, a link): every value from a user's file must go through it. Returns buf. */
const char *report_html_escape(const char *s, char *buf, size_t n);
void report_html_heading(report_html *h, int level, const char *text); /* level 1..4 */
void report_html_paragraph(report_html *h, const char *text);
/* A verdict banner: "PASS" in green or "FAIL" in red, followed by text. */
void report_html_verdict(report_html *h, int passed, const char *text);
/* A sentence that states an outcome: a paragraph of class "outcome pass" or "outcome fail",
 * led by the word PASS or FAIL in bold, with a green or red rule (never colour alone). */
void report_html_outcome(report_html *h, int passed, const char *text);
/* A bulleted list (class "fail": the failing criteria), each item escaped; none when n is 0. */
void report_html_list(report_html *h, const char *const *items, size_t n);
void report_html_kv_table(report_html *h, const char *caption, const report_kv *kv, size_t n);
/* ncols header cells, then nrows rows of ncols cells, row-major (cells[r * ncols + c]);
 * a NULL cell is written empty. caption may be NULL. */
void report_html_table(report_html *h, const char *caption, size_t ncols, const char *const *header,
                       const char *const *cells, size_t nrows);
/* svg as returned by report_plot_lines (inserted verbatim), caption escaped. */
void report_html_figure(report_html *h, const char *svg, const char *caption);
void report_html_preformatted(report_html *h, const char *text);
/* Closes the page; PX_ERUN when the stream had a write error. */
int report_html_end(report_html *h, px_err *err);

/* ---------------------------------------------------------------- Markdown */

/* A GitHub-flavoured table: header row, delimiter row (---: for columns whose every cell is
 * a number), rows. '|' is escaped, newlines become spaces. PX_ERUN on a write error. */
int report_md_table(FILE *f, size_t ncols, const char *const *header, const char *const *cells,
                    size_t nrows, px_err *err);

/* ---------------------------------------------------------------- CSV traces */

/* Writes the text snprintf(buf, 32, "%.17g", v) gives, byte for byte, into buf (at least 32
 * bytes) and returns its length; exact integer arithmetic instead of printf for
 * 1e-16 <= |v| < 1.7e38 (about 20 times faster), snprintf itself elsewhere. */
int report_fmt_g17(char *buf, double v);

/* The shortest %.{15,16,17}g text of v that strtod reads back to exactly v (for finite v; %.17g
 * text otherwise), into buf (at least 32 bytes); returns its length. With %g's trailing zeros
 * removed, the first of 15, 16, 17 digits that round-trips is the shortest decimal that does
 * (for subnormals every precision is tried). */
int report_fmt_shortest(char *buf, double v);

/* Writes tr as CSV: the header trace_columns joined by ',', then one row per sample with
 * %.17g numbers (nan, inf as printed by C). Atomic (px_out): on any failure the target is
 * untouched and the temporary removed. PX_ERUN with the path and strerror on failure. */
int report_write_trace_csv(const char *path, const trace *tr, px_err *err);

/* Streaming CSV: a trace_sink that writes each row as it arrives. */
typedef struct report_csv_sink {
  px_out out;      /* the atomic file (unused when streaming to a caller's FILE*) */
  FILE *f;         /* where rows go */
  int own;         /* 1 when f is out.f (opened by report_csv_sink_open) */
  char name[4096]; /* path (or the caller's name for the stream) for messages */
  size_t rows;     /* rows written */
  px_err err;      /* first write error; err.code PX_OK while none */
} report_csv_sink;

/* Opens path atomically, writes the header and fills *sink (fn returns PX_ERUN on a write
 * error, which stops the model run). */
int report_csv_sink_open(report_csv_sink *s, const char *path, trace_sink *sink, px_err *err);
/* The same on a FILE* the caller owns (stdout for example); name is used in messages. */
int report_csv_sink_stream(report_csv_sink *s, FILE *f, const char *name, trace_sink *sink,
                           px_err *err);
/* commit = 1: flush and (for a path) rename into place; a write error seen earlier or now
 * returns PX_ERUN naming the path with strerror, and the temporary is removed.
 * commit = 0: abort, the temporary is removed. */
int report_csv_sink_close(report_csv_sink *s, int commit, px_err *err);

/* The same three with the header of vehicle v (trace_column_name): its element's column is
 * torsion_torque_Nm for a torsion bar (the header above, byte for byte) and strut_torque_Nm for
 * a hydro-gas strut. Not thread-safe (the header is chosen for the one call). */
int report_write_trace_csv_for(const char *path, const trace *tr, const cfg_vehicle *v,
                               px_err *err);
int report_csv_sink_open_for(report_csv_sink *s, const char *path, const cfg_vehicle *v,
                             trace_sink *sink, px_err *err);
int report_csv_sink_stream_for(report_csv_sink *s, FILE *f, const char *name, const cfg_vehicle *v,
                               trace_sink *sink, px_err *err);

#ifdef __cplusplus
}
#endif
#endif
