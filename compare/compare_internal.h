/* Private to compare/: the pieces cmp_compare assembles. */
#ifndef PITCHX_COMPARE_INTERNAL_H
#define PITCHX_COMPARE_INTERNAL_H

#include "compare.h"

/* "a, b, c" of a table's names (truncated to cap), for messages */
const char *cmp_name_list(const cmp_table *t, char *buf, size_t cap);

/* index of a criterion name in cmp_kind_names, or -1 */
int cmp_kind_from_name(const char *name);

/* ---------------------------------------------------------------- CSV (csv.c, csvfile.c) */

/* The CSV parser fed line by line: from a buffer (cmp_parse_csv_opt) or streamed from a file
 * (cmp_read_csv_opt), so a file is never held whole. */
typedef struct cmp_csv_state {
  const char *name; /* file name or label for messages */
  char delim;       /* ',', '\t', ';' or ' ' (runs of blanks) */
  cmp_table *t;
  size_t cap;     /* rows allocated per column */
  size_t reserve; /* rows to allocate at first (the file size's estimate), 0: 1024 */
  double *row;    /* nf values of the row being read */
  px_err *err;
  char **names; /* every header column's name (nf) */
  size_t nf;
  int *slot;                 /* per field: its column in t, or -1 (not kept) */
  const unsigned char *keep; /* cmp_csv_options.keep */
  size_t nkeep;
  long skip;
  double tscale;
  size_t hline, line, blank_line; /* the detected header's line; lines read; an empty one */
  int header, header_only;        /* header read; stop after it (cmp_read_csv_head) */
} cmp_csv_state;

int cmp__csv_begin(cmp_csv_state *p, const char *name, const cmp_csv_options *opt, cmp_table *t,
                   px_err *err);
void cmp__csv_detect(cmp_csv_state *p, const char *data, size_t len);
/* one line [ls, le) without its '\n' */
int cmp__csv_line(cmp_csv_state *p, const char *ls, const char *le);
/* the final checks (len: bytes read, 0 for an empty file) and cleanup; st: the status so far */
int cmp__csv_end(cmp_csv_state *p, int st, size_t len);

/* ---------------------------------------------------------------- matching (match.c) */

typedef struct cmp_match {
  size_t nch;         /* common channels */
  int *rcol, *tcol;   /* their columns in ref and test, in the reference's order */
  double *tscale;     /* per test column, the scale factor (1 when none) */
  const char **tname; /* per test column, its name after mapping */
} cmp_match;

/* map, scale, the common channels (and res->left); PX_EINPUT naming what is missing */
int cmp_match_columns(const cmp_table *ref, const cmp_table *test, const cmp_options *o,
                      cmp_result *res, cmp_match *m, px_err *err);
void cmp_match_free(cmp_match *m);

/* ---------------------------------------------------------------- grid (grid.c) */

enum { CMP_SRC_COPY = 0, CMP_SRC_LOWPASS = 1, CMP_SRC_LINEAR = 2 };

typedef struct cmp_grid {
  size_t n;     /* common samples */
  double *t;    /* their times, s, uniform */
  double dt;    /* the step, s */
  int how[2];   /* per trace (0 ref, 1 test): CMP_SRC_* */
  size_t at[2]; /* CMP_SRC_COPY: the trace's index of t[0] */
  double fc_Hz; /* the anti-alias cutoff of CMP_SRC_LOWPASS */
} cmp_grid;

/* the common window (res->t0_s, t1_s) and grid at the coarser rate (res->n, dt_s, resampled) */
/* Each trace holds at least CMP_MIN_WINDOW_SAMPLES of its own samples in the window both
 * cover (start_s, end_s applied): PX_OK, or PX_EINPUT naming the trace. Every test is checked
 * before the first comparison (cmp_compare_many), and again by cmp_grid_build. */
int cmp_window_check(const cmp_table *ref, const cmp_table *test, const cfg_compare *cfg,
                     px_err *err);
int cmp_grid_build(const cmp_table *ref, const cmp_table *test, const cfg_compare *cfg,
                   cmp_result *res, cmp_grid *g, px_err *err);
/* column j of tab (side 0 ref, 1 test) on the grid, times scale */
void cmp_grid_sample(const cmp_grid *g, const cmp_table *tab, int side, int j, double scale,
                     double *out);
void cmp_grid_free(cmp_grid *g);

/* ---------------------------------------------------------------- metrics */

/* time-domain metrics of one channel on the common grid (fills the time-domain fields) */
int cmp_time_metrics(const double *t, const double *ref, const double *test, size_t n, double dt,
                     size_t maxlag, cmp_channel *c);

/* Welch PSDs, coherence, peaks and bands of one channel; res holds the spectral grid */
int cmp_spectral_metrics(const double *ref, const double *test, const cmp_result *res,
                         cmp_channel *c);

/* builds the shared spectral grid of res (welch_len, freq_Hz, bands) */
int cmp_spectral_grid(cmp_result *res, double welch_segment_s);

/* tube test of test against ref on the common grid t (n samples, step dt); lo and hi (NULL
 * for none) get the tube as bounds on test - ref */
int cmp_tube(const double *t, const double *ref, const double *test, size_t n, double dt,
             const cfg_compare *cfg, cmp_channel *c, double *lo, double *hi);

/* parabolic vertex offset in (-0.5, 0.5)-ish of three equally spaced samples */
double cmp_parabolic(double ym, double y0, double yp);

/* ---------------------------------------------------------------- verdict (verdict.c) */

/* the gates of this comparison: defaults for opt->key, then cfg.gate, then opt->gate (out
 * holds cap >= nchan * CMP_K_N + CMP_MAX_GATES);
 * PX_EINPUT when a gated channel is not compared (naming the trace that lacks it) */
int cmp_resolve_gates(const cmp_table *ref, const cmp_table *test, const cmp_options *opt,
                      const cmp_result *res, cmp_gate *out, int cap, int *nout, px_err *err);
/* one criterion per gate, res->status from them */
int cmp_judge(cmp_result *res, const cmp_gate *g, int ng, const cfg_compare *cfg);

/* ---------------------------------------------------------------- divergence (divergence.c) */

/* the state at each gated channel's t_diverge_s and the verdict over the window before it */
int cmp_divergence(const cmp_table *ref, const cmp_table *test, const cmp_options *opt,
                   const cmp_match *m, cmp_result *res, px_err *err);

/* cmp_compare without the divergence pass (the window before a divergence is judged so) */
int cmp_compare_core(const cmp_table *ref, const cmp_table *test, const cmp_options *opt,
                     int with_divergence, cmp_result *res, px_err *err);

#endif
