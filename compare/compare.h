/* pitchx compare: reading traces and measuring the deviation between two of them.
 *
 * A reference trace (ours, usually the analytic model) and a test trace (the multibody model,
 * or an ADAMS / Chrono / MATLAB export) are tables whose first column is time in seconds.
 * Columns are matched by name, the test is resampled onto the reference's grid when the grids
 * differ, and every common channel gets time-domain metrics (peak, RMS, errors, correlation,
 * lag), frequency-domain metrics (Welch PSD, peaks, one-third-octave band RMS, coherence) and
 * a tube test. Criteria with tolerances give a verdict, PX_OK or PX_FAIL.
 *
 * Typical use (the `pitchx compare` command is this and a report):
 *   cmp_table ref, test; cmp_options o; cmp_result r; px_err e;
 *   cmp_read_csv("a.csv", &ref, &e); cmp_read_csv("b.csv", &test, &e);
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

/* ---------------------------------------------------------------- table */

/* A trace as columns of doubles plus a count. Column 0 is time in s, finite and strictly
 * increasing; every value is finite. The table owns its memory (cmp_table_free). */
typedef struct cmp_table {
  size_t n;         /* rows, >= 2 once read */
  size_t ncol;      /* columns, time included, >= 2 */
  char **name;      /* ncol NUL-terminated names, unique; name[0] is the time column */
  double **col;     /* ncol arrays of n values */
  char source[512]; /* where it came from, for messages: the path, or a label */
} cmp_table;

void cmp_table_init(cmp_table *t); /* an empty table, safe to free */
void cmp_table_free(cmp_table *t); /* frees and empties; t may be NULL */

/* Allocates ncol columns of n zeros with the given names (copied), for building a table in
 * code. PX_EINPUT on bad names (empty, too long, duplicate), PX_ERUN on no memory. */
int cmp_table_alloc(cmp_table *t, size_t ncol, const char *const *names, size_t n,
                    const char *source, px_err *err);

/* Copies one of our own traces (config.h, the 12 columns of trace_columns) so that an
 * in-process run skips the CSV round trip. Checks what cmp_read_csv checks (>= 2 rows,
 * finite values, strictly increasing time): PX_EINPUT naming row and column if not. */
int cmp_table_from_trace(const trace *tr, const char *source, cmp_table *t, px_err *err);

/* Checks a table built in code: ncol >= 2, n >= 2, finite, time strictly increasing. */
int cmp_table_check(const cmp_table *t, px_err *err);

/* Index of the column named name, or -1. */
int cmp_table_find(const cmp_table *t, const char *name);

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

/* ---------------------------------------------------------------- options */

typedef struct cmp_map {
  char ours[CMP_NAME_MAX];   /* the name in the reference */
  char theirs[CMP_NAME_MAX]; /* the test trace's column that is renamed to it */
} cmp_map;

typedef struct cmp_scale {
  char ours[CMP_NAME_MAX]; /* a column of the test trace, named after mapping */
  double factor;           /* the test column is multiplied by it (unit conversion) */
} cmp_scale;

typedef struct cmp_options {
  cfg_compare cfg;        /* window start_s/end_s, tolerances, tube, welch_segment_s */
  char key[CMP_NAME_MAX]; /* criteria channel: "" = theta_ddot_rad_s2 when it is compared,
                             otherwise every channel; "*" = every channel; else that name */
  double max_lag_s;       /* half-range of the lag search, s; <= 0: a quarter of the window
                             (always at most half of it) */
  int nmap;
  cmp_map map[CMP_MAX_MAP];
  int nscale;
  cmp_scale scale[CMP_MAX_MAP];
} cmp_options;

/* Defaults: cfg copied from c, or cfg_defaults()'s compare section when c is NULL; key "";
 * max_lag_s 0; no map, no scale. */
void cmp_options_init(cmp_options *o, const cfg_compare *c);

/* "ours=theirs" (the test trace's column theirs is compared with the reference's ours) and
 * "ours=factor" (a finite nonzero number). PX_EINPUT with the spec in the message when
 * malformed, a name repeats, or the table is full. */
int cmp_options_add_map(cmp_options *o, const char *spec, px_err *err);
int cmp_options_add_scale(cmp_options *o, const char *spec, px_err *err);

/* ---------------------------------------------------------------- result */

enum cmp_side {
  CMP_SIDE_REF = 0, /* the column exists only in the reference */
  CMP_SIDE_TEST = 1 /* the column exists only in the test trace (original name) */
};

enum cmp_resample {
  CMP_RESAMPLE_NONE = 0, /* the test had the reference's grid in the window */
  CMP_RESAMPLE_TEST = 1, /* the test was interpolated (linearly) onto the reference's grid */
  CMP_RESAMPLE_BOTH = 2  /* the reference's grid was not uniform: both were interpolated onto
                            a uniform grid of the same number of points over the window */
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
  double nrmse;                       /* rms_err / (ref_max - ref_min), dimensionless */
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

  /* tube: every test point in the window against the reference (see docs/compare.md) */
  double tube_width;       /* half-width in value, unit */
  size_t tube_points;      /* test points checked */
  size_t tube_outside;     /* of which outside the tube */
  double tube_inside_frac; /* 1 - outside / points */
  double tube_worst;       /* largest distance outside the tube, unit (0: none) */
  double t_tube_worst_s;   /* where, s (NaN when none) */
} cmp_channel;

typedef struct cmp_criterion {
  char name[32]; /* "peak_abs_rel", "rms_rel" or "tube_inside_frac" */
  char channel[CMP_NAME_MAX];
  double value;      /* measured: the relative difference, or the inside fraction */
  double tolerance;  /* |value| <= tolerance passes; for the tube value >= tolerance */
  int pass;          /* 1 pass, 0 fail */
  char message[512]; /* one line with the numbers, units and the verdict */
} cmp_criterion;

typedef struct cmp_result {
  int status; /* PX_OK when every criterion passed, else PX_FAIL */
  char ref_source[512], test_source[512];
  char key[CMP_NAME_MAX]; /* criteria channel, or "*" for every channel */

  /* common grid */
  double t0_s, t1_s; /* the compared window, s */
  size_t n;          /* common samples */
  double dt_s;       /* their spacing, s (mean when the reference is not uniform) */
  int resampled;     /* enum cmp_resample */
  double max_lag_s;  /* the lag search half-range used, s */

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
