/* pitchx compare: reading traces and measuring the deviation between two of them.
 *
 * A reference trace (ours, usually the analytic model) and one or more test traces (the
 * multibody model, or an ADAMS / Chrono / MATLAB export) are tables whose first column is time.
 * Columns are matched by name, both are put on the coarser trace's grid over the common window
 * (the finer one low-passed first, so the result does not depend on the order), and every
 * common channel gets time-domain metrics (peak, RMS, errors, NRMSE, correlation, lag),
 * frequency-domain metrics (Welch PSD, peaks, one-third-octave bands, coherence) and a tube
 * test. Gates (criteria with tolerances, on theta_ddot and theta by default) give a verdict,
 * PX_OK or PX_FAIL, and the first time each gated channel leaves its tube is named with the
 * state there.
 *
 * Typical use (the `pitchx compare` command is this and a report):
 *   cmp_table ref, test; cmp_options o; cmp_result r; px_err e;
 *   cmp_read_csv("a.csv", &ref, &e); cmp_read_csv_opt("b.tab", &csv_opt, &test, &e);
 *   cmp_options_init(&o, &cfg.compare); cmp_options_add_map(&o, "theta_ddot_rad_s2=THDD", &e);
 *   int st = cmp_compare(&ref, &test, &o, &r, &e);   // PX_OK, PX_FAIL, PX_EINPUT or PX_ERUN
 *   ... render r ...; cmp_result_free(&r); cmp_table_free(&ref); cmp_table_free(&test);
 *
 * Every definition (units, scaling, rules) is spelled out in docs/compare.md. Values that are
 * undefined (a relative difference against an exact zero, a correlation of a constant) are NaN
 * or +-Inf; a JSON writer must write them as null.
 */
#ifndef PITCHX_COMPARE_H
#define PITCHX_COMPARE_H

#include <stddef.h>

#include "config.h"
#include "trace.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- limits */

#define CMP_NAME_MAX 128            /* column name bytes, including the NUL */
#define CMP_MAX_COLS 4096           /* columns per table, time included */
#define CMP_LINE_MAX (1024 * 1024)  /* bytes per CSV line, without the line break */
#define CMP_FILE_MAX (512ull << 20) /* bytes per CSV file (512 MiB), checked by stat first */
#define CMP_MAX_MAP 64              /* map and scale entries each */
#define CMP_NPEAK 5                 /* dominant PSD peaks kept per trace and channel */
#define CMP_DEFAULT_KEY "theta_ddot_rad_s2"
/* Samples of its own that each trace must hold in the comparison window: the run's verdict
 * floor (CFG_MIN_VERDICT_ROWS); the spectra, the tube and the RMS of fewer are noise, and a
 * trace with one sample there (a test scaled by --time-scale 1e-5) was compared by
 * interpolating it. */
#define CMP_MIN_WINDOW_SAMPLES 64

/* ---------------------------------------------------------------- table */

/* A trace as columns of doubles plus a count. Column 0 is time in s, finite and strictly
 * increasing; every value is finite. The table owns its memory (cmp_table_free). */
typedef struct cmp_table {
  size_t n;         /* rows, >= 2 once read */
  size_t ncol;      /* columns, time included, >= 2 */
  char **name;      /* ncol NUL-terminated names, unique; name[0] is the time column */
  double **col;     /* ncol arrays of n values */
  char source[512]; /* where it came from, for messages: the path, or a label */
  size_t ndropped;  /* columns of the file not kept (cmp_csv_options.keep): their names, */
  char **dropped;   /* listed as left out of the comparison */
  size_t hdr_line;  /* read from a file: its header's line (1-based); 0: not from a file */
} cmp_table;

void cmp_table_init(cmp_table *t); /* an empty table, safe to free */
void cmp_table_free(cmp_table *t); /* frees and empties; t may be NULL */

/* Allocates ncol columns of n zeros with the given names (copied), for building a table in
 * code. PX_EINPUT on bad names (empty, too long, duplicate), PX_ERUN on no memory. */
int cmp_table_alloc(cmp_table *t, size_t ncol, const char *const *names, size_t n,
                    const char *source, px_err *err);

/* Copies one of our own traces (trace.h, the 13 columns of trace_columns) so that an
 * in-process run skips the CSV round trip. Checks what cmp_read_csv checks (>= 2 rows,
 * finite values, strictly increasing time): PX_EINPUT naming row and column if not. */
int cmp_table_from_trace(const trace *tr, const char *source, cmp_table *t, px_err *err);

/* Checks a table built in code: ncol >= 2, n >= 2, finite, time strictly increasing. */
int cmp_table_check(const cmp_table *t, px_err *err);

/* Index of the column named name, or -1. */
int cmp_table_find(const cmp_table *t, const char *name);

/* How cmp_read_csv_opt reads a foreign export. */
typedef struct cmp_csv_options {
  long skip_rows;    /* < 0: detect leading metadata lines; else skip exactly this many lines */
  double time_scale; /* the time column is multiplied by it (0.001 for ms); 0 or 1: none */
  const unsigned char *keep; /* NULL: every column; else keep[j] != 0 keeps header column j
                                (j < nkeep; time always), the rest are only named in
                                cmp_table.dropped: memory for what is compared alone */
  size_t nkeep;
} cmp_csv_options;

#define CMP_ROWS_MAX                                                                               \
  1e7 /* rows a compare reads without --allow-long (estimated from the file
                            size and its first rows: 2.8 h at 1 kHz, 2.6 GB of our CSV) */
#define CMP_HEAD_MAX (4u << 20) /* bytes read to find the header and the first row */

/* The header of a CSV trace and nothing more: t gets every column's name (n = 0, no data),
 * read from the first CMP_HEAD_MAX bytes with cmp_read_csv_opt's detection and checks, so a
 * missing column is said before any row is read (the head's first rows are checked, never
 * kept). *est_rows: the data rows the file would hold, (file size - the first row's offset)
 * over the mean bytes of its first rows (up to 1000; 0 when no row is in the first bytes).
 * Refusals as cmp_read_csv_opt's. */
int cmp_read_csv_head(const char *path, const cmp_csv_options *opt, cmp_table *t, double *est_rows,
                      px_err *err);

/* Reads a CSV trace. The format (docs/compare.md): optional leading comment lines starting
 * with '#'; a header of comma-separated names (surrounding blanks and double quotes removed),
 * the first being "t", "time" (any case) or ending in "_s"; then at least 2 rows of exactly as
 * many fields, each a decimal number (no NaN, Inf, hex or trailing characters); time strictly
 * increasing; LF or CRLF line ends; trailing empty lines allowed. Limits: CMP_FILE_MAX bytes
 * (stat first, then while reading), CMP_LINE_MAX bytes per line, CMP_MAX_COLS columns,
 * CMP_NAME_MAX - 1 bytes per name. On error t is left empty and err holds
 * "FILE:LINE:COLUMN: what was read; accepted: ..." with PX_EINPUT (PX_ERUN: no memory). */
int cmp_read_csv(const char *path, cmp_table *t, px_err *err);

/* The same parser on a buffer of len bytes (need not be NUL-terminated); name is used in
 * messages in place of the path. The fuzzer's entry point. */
int cmp_parse_csv(const char *data, size_t len, const char *name, cmp_table *t, px_err *err);

/* The same with the reading options of foreign exports (cmp_csv_options, below): delimiter
 * detected, metadata lines skipped, time scaled. opt NULL: detect, no scaling. */
int cmp_read_csv_opt(const char *path, const cmp_csv_options *opt, cmp_table *t, px_err *err);
int cmp_parse_csv_opt(const char *data, size_t len, const char *name, const cmp_csv_options *opt,
                      cmp_table *t, px_err *err);

/* ---------------------------------------------------------------- options */

typedef struct cmp_map {
  char ours[CMP_NAME_MAX];   /* the name in the reference */
  char theirs[CMP_NAME_MAX]; /* the test trace's column that is renamed to it */
} cmp_map;

typedef struct cmp_scale {
  char ours[CMP_NAME_MAX]; /* a column of the test trace, named after mapping */
  double factor;           /* the test column is multiplied by it (unit conversion) */
} cmp_scale;

/* A channel's noise floor, in the channel's own unit: a difference at or below
 * max(cfg.abs_floor, noise) is noise (docs/compare.md, "The noise floor"). */
typedef struct cmp_floor {
  char ours[CMP_NAME_MAX]; /* the reference's name */
  double noise;            /* the models' estimated noise on it, channel unit, >= 0 */
} cmp_floor;

/* The criteria a gate can ask for (docs/compare.md, "Verdict"). */
enum cmp_kind {
  CMP_K_PEAK = 0,  /* |peak_rel| <= tol */
  CMP_K_RMS = 1,   /* |rms_rel| <= tol */
  CMP_K_NRMSE = 2, /* rms_err / (the reference's RMS about its mean) <= tol */
  CMP_K_CORR = 3,  /* Pearson correlation >= tol */
  CMP_K_TUBE = 4,  /* fraction of test points outside the tube <= tol */
  CMP_K_BAND = 5,  /* max |band level difference| over the bands holding energy <= tol, dB */
  CMP_K_N = 6
};

/* "peak", "rms", "nrmse", "corr", "tube", "band" */
extern const char *const cmp_kind_names[CMP_K_N];

/* One criterion on one channel. */
typedef struct cmp_gate {
  char channel[CMP_NAME_MAX];
  int kind;   /* enum cmp_kind */
  double tol; /* in the criterion's own sense (see enum cmp_kind) */
} cmp_gate;

#define CMP_MAX_GATES 64
/* Default tolerances of the shape criteria (measured margins in docs/compare.md); peak and RMS
 * come from [compare] peak_tol_rel and rms_tol_rel (the paper's 0.45 % and 0.33 %). */
#define CMP_DEFAULT_NRMSE 0.01
#define CMP_DEFAULT_CORR 0.9999
#define CMP_DEFAULT_TUBE_OUT 0.0
#define CMP_DEFAULT_BAND_DB 0.25
#define CMP_BAND_FLOOR_DB 30.0 /* bands within this of the strongest band hold energy */
#define CMP_TUBE_ABS_SD 0.05   /* tube_abs = 0: the absolute part is this x the reference's SD */
#define CMP_UNIT_LO 250.0      /* spans or steps whose ratio lies in [LO, HI] (or 1000 x that) */
#define CMP_UNIT_HI 4000.0     /* look like ms (or us) read as s */

typedef struct cmp_options {
  cfg_compare cfg;        /* window start_s/end_s, tolerances, tube, welch_segment_s, gate */
  char key[CMP_NAME_MAX]; /* gated channels: "" = the default gates (theta_ddot_rad_s2 and
                             theta_rad, those the reference has), or every common channel when
                             the reference has neither; "*" = every channel; else that name */
  double max_lag_s;       /* half-range of the lag search, s; <= 0: a quarter of the window
                             (always at most half of it) */
  double arm_alpha_rad;   /* the station's rebound angle alpha, for "the arm past the
                             horizontal" at a divergence (cos(alpha + phi + theta) < 0); NaN:
                             unknown (cmp_options_init) */
  int nmap;
  cmp_map map[CMP_MAX_MAP];
  int nscale;
  cmp_scale scale[CMP_MAX_MAP];
  int nfloor; /* per-channel noise floors (cmp_options_set_floor); the rest use cfg.abs_floor */
  cmp_floor floor[CMP_MAX_MAP];
  char floor_source[160]; /* where the noise floors come from, for the reports ("" none) */
  int ngate; /* gates given by the user (cmp_options_add_gate, and cfg.gate): each replaces
                the default gate of the same channel and criterion, or adds one */
  cmp_gate gate[CMP_MAX_GATES];
} cmp_options;

/* Defaults: cfg copied from c, or cfg_defaults()'s compare section when c is NULL; key "";
 * max_lag_s 0; no map, no scale, no gates (cfg.gate is read by cmp_compare). */
void cmp_options_init(cmp_options *o, const cfg_compare *c);

/* "ours=theirs" (the test trace's column theirs is compared with the reference's ours) and
 * "ours=factor" (a finite nonzero number). PX_EINPUT with the spec in the message when
 * malformed, a name repeats, or the table is full. */
int cmp_options_add_map(cmp_options *o, const char *spec, px_err *err);
int cmp_options_add_scale(cmp_options *o, const char *spec, px_err *err);

/* Sets (or replaces) the noise floor of channel ours, in its unit (finite, >= 0). PX_EINPUT
 * when the table is full or the value is not finite and >= 0. */
int cmp_options_set_floor(cmp_options *o, const char *ours, double noise, px_err *err);

/* The floor a channel is judged with: max(cfg.abs_floor, its noise floor if set). */
double cmp_options_floor(const cmp_options *o, const char *ours);

/* "CHANNEL:CRITERION=TOL", or several separated by ',' or ';' (the [compare] gate key's
 * syntax). CRITERION is one of cmp_kind_names. PX_EINPUT naming the spec when malformed. */
int cmp_options_add_gate(cmp_options *o, const char *spec, px_err *err);

/* ---------------------------------------------------------------- result */

enum cmp_side {
  CMP_SIDE_REF = 0, /* the column exists only in the reference */
  CMP_SIDE_TEST = 1 /* the column exists only in the test trace (original name) */
};

enum cmp_resample {
  CMP_RESAMPLE_NONE = 0, /* both traces have the same samples in the window */
  CMP_RESAMPLE_TEST = 1, /* the test (the finer, or the same rate at other times) was
                            low-passed and resampled onto the reference's samples */
  CMP_RESAMPLE_BOTH = 2, /* a grid was not uniform: both were interpolated linearly onto a
                            uniform grid at the coarser mean step over the window */
  CMP_RESAMPLE_REF = 3   /* the reference (the finer) was low-passed and resampled onto the
                            test's samples */
};

typedef struct cmp_left_out {
  char name[CMP_NAME_MAX];
  int side; /* enum cmp_side */
} cmp_left_out;

/* One compared channel. "ref" is the reference, "test" the test trace after map and scale,
 * both on the common grid; "unit" is the channel's own unit (the one in its name). Relative
 * differences are (test - ref) / |ref|, dimensionless (0.01 = 1 %). */
typedef struct cmp_channel {
  char name[CMP_NAME_MAX];      /* the reference's name */
  char test_name[CMP_NAME_MAX]; /* the test trace's original name (differs when mapped) */
  double scale;                 /* factor applied to the test column, 1 when none */
  double abs_floor;             /* the floor used: max(cfg.abs_floor, the channel's noise
                                   floor), channel unit (cmp_options_floor) */
  int within_floor;             /* 1 when rms_err and max_abs_err are both <= abs_floor: the
                                   traces agree within noise at every sample */
  int criteria;                 /* 1 when the verdict has criteria on this channel */

  /* time domain, over the n common samples */
  double ref_mean, test_mean;         /* unit */
  double ref_min, ref_max;            /* unit; the range is ref_max - ref_min */
  double ref_peak_abs, test_peak_abs; /* max |x|, unit */
  double t_ref_peak_s, t_test_peak_s; /* where the peaks are, s */
  double peak_rel;                    /* (test_peak_abs - ref_peak_abs) / ref_peak_abs */
  double ref_rms, test_rms;           /* sqrt(mean x^2), unit (not mean-removed) */
  double rms_rel;                     /* (test_rms - ref_rms) / ref_rms */
  double max_abs_err;                 /* max |test - ref|, unit */
  double t_max_abs_err_s;             /* where, s */
  double rms_err;                     /* sqrt(mean (test - ref)^2), unit */
  double ref_sd, test_sd;             /* RMS about the mean (standard deviation), unit */
  double nrmse;                       /* rms_err / ref_sd, dimensionless (0 when rms_err is 0) */
  double corr;                        /* Pearson correlation, in [-1, 1]; NaN if constant */
  double lag_s;                       /* cross-correlation maximum, s, > 0: test lags the
                                         reference (test(t) ~ ref(t - lag_s)); sub-sample */
  double xcorr_peak;                  /* normalized cross-correlation at lag_s, in [-1, 1] */

  /* frequency domain (arrays of cmp_result.npsd / .nband values; NULL when npsd == 0) */
  double *ref_psd, *test_psd;       /* one-sided Welch PSD, unit^2/Hz, at cmp_result.freq_Hz */
  double *coherence;                /* magnitude-squared coherence, in [0, 1] */
  double ref_psd_var, test_psd_var; /* integral of the PSD, sum psd * df, unit^2 (~ variance) */
  double coherence_weighted;        /* sum coherence * ref_psd / sum ref_psd, in [0, 1] */
  int nref_peaks, ntest_peaks;      /* <= CMP_NPEAK, by decreasing PSD */
  double ref_peak_Hz[CMP_NPEAK];    /* refined peak frequency, Hz */
  double ref_peak_psd[CMP_NPEAK];   /* PSD at the peak bin, unit^2/Hz */
  double test_peak_Hz[CMP_NPEAK];
  double test_peak_psd[CMP_NPEAK];
  double peak_match_Hz[CMP_NPEAK];      /* for each reference peak, the nearest test peak, Hz */
  double peak_freq_rel[CMP_NPEAK];      /* (peak_match_Hz - ref_peak_Hz) / ref_peak_Hz */
  double *ref_band_rms, *test_band_rms; /* RMS in each one-third-octave band, unit */
  double *band_rel;                     /* (test - ref) / ref per band; NaN when ref band is 0 */
  size_t band_energy;   /* bands holding energy: within CMP_BAND_FLOOR_DB of the strongest */
  double band_max_dB;   /* max over them of |20 log10(test / ref)|, dB (NaN: none) */
  double band_worst_Hz; /* the centre of that band, Hz */

  /* tube on the common grid: w_i = tube_abs + tube_rel |ref_i| (see docs/compare.md) */
  double tube_width;       /* the absolute part of the half-width (tube_abs, or CMP_TUBE_ABS_SD
                              x ref_sd when tube_abs is 0), unit */
  size_t tube_points;      /* points checked */
  size_t tube_outside;     /* of which outside the tube */
  double tube_inside_frac; /* 1 - outside / points */
  double tube_use;         /* max_i of the distance from the shifted envelope over w_i: <= 1
                              inside (the margin is 1 / tube_use) */
  double tube_worst;       /* largest distance outside the tube, unit (0: none) */
  double t_tube_worst_s;   /* where, s (NaN when none) */

  /* divergence: the first time the test leaves the tube (gated channels; NaN: never) */
  double t_diverge_s;
  double div_ref_theta, div_test_theta;  /* theta_rad there (NaN: no such column), rad */
  double div_ref_phi, div_test_phi;      /* phi_rad there, rad */
  int div_ref_arm_up, div_test_arm_up;   /* 1 the arm past the horizontal, 0 not, -1 unknown */
  int div_ref_tension, div_test_tension; /* 1 tyre in tension (tire_force_N < 0), 0, -1 unknown */
  int before_status;   /* the verdict of every gate over [t0, t_diverge_s): PX_OK, PX_FAIL, or
                          -1 when not computed (no divergence, or too short a window before) */
  double before_end_s; /* the end of that window, s */

  /* the compared samples, for plots (cmp_result.n values at cmp_result.t_s; NULL unless the
     channel has criteria): both traces on the common grid, and the tube as bounds on the
     difference test - ref (inside when tube_lo_i <= test_i - ref_i <= tube_hi_i, i.e.
     tube_lo_i = min_env_i - ref_i - w_i, tube_hi_i = max_env_i - ref_i + w_i) */
  double *ref_y, *test_y, *tube_lo, *tube_hi;
} cmp_channel;

typedef struct cmp_criterion {
  char name[32]; /* "peak_abs_rel", "rms_rel", "nrmse", "corr", "tube_outside_frac" or
                    "band_level_dB" */
  char channel[CMP_NAME_MAX];
  int kind;          /* enum cmp_kind */
  double value;      /* measured, in the criterion's sense */
  double tolerance;  /* |value| <= tolerance passes; for corr value >= tolerance */
  double margin;     /* tolerance / |value| (for corr (1 - tol) / (1 - value)): >= 1 passes;
                        infinite when nothing limits it (a zero value, or a pass that only the
                        channel's noise floor grants) */
  int pass;          /* 1 pass, 0 fail */
  char message[512]; /* one line with the numbers, units and the verdict */
  double abs_floor;  /* a relative criterion's absolute floor: a difference at or below it
                        passes, in abs_floor_unit (0: none; the ride gates set it) */
  char abs_floor_unit[16];
} cmp_criterion;

typedef struct cmp_result {
  int status; /* PX_OK when every criterion passed, else PX_FAIL */
  char ref_source[512], test_source[512];
  char key[CMP_NAME_MAX]; /* criteria channel, or "*" for every channel */

  /* common grid */
  double t0_s, t1_s;          /* the compared window, s */
  size_t n;                   /* common samples */
  double dt_s;                /* their spacing, s: the coarser trace's */
  double ref_dt_s, test_dt_s; /* each trace's mean step over its own span, s */
  int resampled;              /* enum cmp_resample */
  double aa_cutoff_Hz;        /* the anti-alias low-pass's cutoff when one was applied, else 0 */
  double max_lag_s;           /* the lag search half-range used, s */
  double *t_s;                /* the n common sample times, s (for plots) */

  size_t nchan;
  cmp_channel *chan; /* in the reference's column order */
  size_t nleft;
  cmp_left_out *left; /* columns not compared, with their side */

  /* spectral grid, shared by all channels */
  size_t welch_len;   /* segment length, samples, a power of two (0: too few) */
  double welch_seg_s; /* welch_len * dt_s, s */
  size_t welch_nseg;  /* segments averaged (50 % overlap) */
  size_t npsd;        /* welch_len / 2 + 1 bins, 0 .. fs/2 */
  double df_Hz;       /* bin spacing, 1 / welch_seg_s */
  double *freq_Hz;    /* npsd bin frequencies, Hz */
  size_t nband;
  double *band_centre_Hz;          /* 10^(k/10) Hz */
  double *band_lo_Hz, *band_hi_Hz; /* centre * 10^(-+1/20) */

  size_t ncrit;
  cmp_criterion *crit;
} cmp_result;

void cmp_result_init(cmp_result *r);
void cmp_result_free(cmp_result *r); /* r may be NULL */

/* Compares test against ref. Returns PX_OK or PX_FAIL (the verdict, also in res->status) with
 * res filled; or PX_EINPUT (no common column, a map or scale naming a missing column, an empty
 * window) or PX_ERUN (no memory, FFTW failure) with err filled and res empty. res must be
 * freed with cmp_result_free in every case. opt may be NULL for the defaults. */
int cmp_compare(const cmp_table *ref, const cmp_table *test, const cmp_options *opt,
                cmp_result *res, px_err *err);

/* One reference against ntest tests: res[i] is cmp_compare(ref, tests[i]). Returns PX_OK when
 * every test passes, PX_FAIL when one fails, or the first error (PX_EINPUT / PX_ERUN, naming
 * the test) with every res[i] freed. res must hold ntest results, each freed by the caller. */
int cmp_compare_many(const cmp_table *ref, const cmp_table *const *tests, size_t ntest,
                     const cmp_options *opt, cmp_result *res, px_err *err);

/* ---------------------------------------------------------------- the triangle */

/* Which model stands apart, from the pairwise verdicts of n models (docs/compare.md, "The
 * triangle"). Model 0 is the reference. A pair agrees when it passed its gates; its deviation
 * is its representative deviation, a fraction (the theta_ddot NRMSE of the pair, CMP_DEFAULT_KEY,
 * printed as a percentage; NaN when unknown). Pairs come in cmp_pair_index order: every model
 * against the reference, then every pair of the others: (0,1), (0,2), ..., (0,n-1), (1,2), ...
 * A pure function: no model runs, nothing is read or written. */
#define CMP_TRIANGLE_MAX 8 /* models */
typedef struct cmp_pair_outcome {
  int pass;   /* 1: the pair passed its gates (the two agree) */
  double dev; /* the pair's representative deviation, a fraction */
} cmp_pair_outcome;
typedef enum cmp_triangle_kind {
  CMP_TRI_AGREE,   /* every pair agrees (n = 2: the one pair) */
  CMP_TRI_DIFFER,  /* n = 2: the pair does not agree: two models cannot say which is off */
  CMP_TRI_APART,   /* n >= 3: one model agrees with none of the others, which all agree */
  CMP_TRI_BETWEEN, /* n = 3: two pairs agree, one does not: the model in both lies between */
  CMP_TRI_MIXED,   /* n >= 4: some pairs agree, in no pattern above */
  CMP_TRI_NONE     /* n >= 3: no pair agrees */
} cmp_triangle_kind;
typedef struct cmp_triangle {
  cmp_triangle_kind kind;
  int model;       /* APART: the model that stands apart; BETWEEN: the one between; else -1 */
  int pair[2];     /* the pair the sentence names, i < j: AGREE, APART: of the agreeing pairs
                      the one of largest deviation; DIFFER, BETWEEN: the pair that disagrees;
                      NONE: the pair of smallest deviation; MIXED: -1 */
  double dev;      /* that pair's deviation (NaN for MIXED) */
  int near[2];     /* AGREE with n >= 3: the pair of smallest deviation; else -1 */
  double near_dev; /* its deviation */
  double apart_by; /* APART: the smallest deviation of the model apart from another */
  char sentence[1024];
} cmp_triangle;
/* The index of pair (i, j), i < j < n, in the order above. */
size_t cmp_pair_index(size_t n, size_t i, size_t j);
/* Fills out from n (2 to CMP_TRIANGLE_MAX) names and n (n - 1) / 2 pairs; PX_OK, or PX_EINPUT
 * (n out of range, a NULL or empty name, two names alike) with err filled. */
int cmp_triangle_verdict(size_t n, const char *const *names, const cmp_pair_outcome *pairs,
                         cmp_triangle *out, px_err *err);

/* Refuses (PX_EINPUT, naming both spans and steps and the --time-scale that fixes it) two time
 * columns whose spans or mean steps differ by a ratio in [CMP_UNIT_LO, CMP_UNIT_HI] or 1000 x
 * that, either way round: ms (or us) read as s. A short excerpt (ratio 30) is not refused. */
int cmp_check_time_units(const cmp_table *ref, const cmp_table *test, px_err *err);

/* Before any row is read: the columns the comparison of test against ref with opt would use,
 * from their headers alone (tables with names and no rows, cmp_read_csv_head). PX_EINPUT as
 * cmp_compare would give it (a map or scale naming a missing column, no common column, a
 * gated channel that a trace lacks, naming the file as FILE:LINE, its header's line, and the
 * columns it has; every refusal is one line). keep_ref and
 * keep_test (ref->ncol and test->ncol flags) get 1 for every column the comparison reads:
 * time, the common channels, and theta_rad, phi_rad, tire_force_N (the state at a
 * divergence); flags already 1 stay (the union over several tests). */
int cmp_check_columns(const cmp_table *ref, const cmp_table *test, const cmp_options *opt,
                      unsigned char *keep_ref, unsigned char *keep_test, px_err *err);

/* ---------------------------------------------------------------- building blocks */
/* Exposed for tests and for other modules; all on uniformly sampled arrays. */

/* Welch PSD of x (n samples at fs Hz) with a periodic Hann window of len samples (any len >=
 * 4), 50 % overlap, per-segment mean removed, one-sided, unit^2/Hz: psd[k], k = 0..len/2.
 * When y is not NULL also the PSD of y in psd_y and the magnitude-squared coherence in coh
 * (either may be NULL). Returns the number of segments, or 0 on bad input / no memory. */
size_t cmp_welch(const double *x, const double *y, size_t n, double fs, size_t len, double *psd,
                 double *psd_y, double *coh);

/* Lag of y against x in samples (sub-sample, > 0: y lags) at the maximum of the
 * cross-correlation within |lag| <= maxlag; *peak gets the normalized value. NaN if either is
 * constant. PX_ERUN on no memory / FFTW failure. */
int cmp_xcorr_lag(const double *x, const double *y, size_t n, size_t maxlag, double *lag,
                  double *peak);

#ifdef __cplusplus
}
#endif
#endif
