/* Pieces of the run report that the other report assemblers reuse. Private to pages/. */
#ifndef PITCHX_PAGES_INTERNAL_H
#define PITCHX_PAGES_INTERNAL_H

#include "pages.h"
#include "report.h"

/* The engine libraries of the registry's models, each once in registry order: the name for
 * people ("SUNDIALS"), its report key ("sundials_version") and its version. */
typedef struct run_libs {
  size_t n;
  const char *name[MODEL_MAX + 2], *version[MODEL_MAX + 2];
  char key[MODEL_MAX + 2][48];
} run_libs;
void run_libraries(run_libs *l);
/* "SUNDIALS 7.1.1, ODE 0.16.2" into buf; returns buf */
char *run_versions_words(char *buf, size_t n);
/* an engine's settlement object (its eq_fields, else model_eq's own) and the modes array
   (pages/report_static.c) */
void run_json_model_eq(report_json *j, const model_ops *ops, const model_eq *eq);
void run_json_modes(report_json *j, const model_modes *md);
/* DIR/NAME opened through px_out (px_path_join, px_out_open); DIR/report.json the same, with
 * j on it and its top-level object begun; DIR/report.html with h on it, the page begun with
 * title as its title and level-1 heading */
int run_out_open(px_out *o, const char *dir, const char *name, px_err *err);
int run_json_open(px_out *o, report_json *j, const char *dir, px_err *err);
/* DIR/NAME as a JSON document, as run_json_open does for report.json */
int run_json_open_named(px_out *o, report_json *j, const char *dir, const char *name, px_err *err);
/* "config": {"name", "source"}: how every report names the config it ran */
void run_json_config_ref(report_json *j, const char *name, const char *source);
/* the <properties> of a run's JUnit suite: config, source and the three versions */
#define RUN_JUNIT_MAXPROPS (3 + MODEL_MAX + 2)
/* returns their number */
size_t run_junit_props(report_kv props[RUN_JUNIT_MAXPROPS], const char *name, const char *source);
int run_html_open(px_out *o, report_html *h, const char *dir, const char *title, px_err *err);
void run_json_header(report_json *j, const char *command, int det);
void run_json_run_members(report_json *j, const run_result *r, int det);
void run_json_comparison(report_json *j, const cmp_result *c);
/* "more_comparisons": every pair of r after the first (written only with more than two models) */
void run_json_more_comparisons(report_json *j, const run_result *r);
/* "status": "ok" and "verdict": "pass" | "fail" (PX_OK or not) */
void run_json_outcome(report_json *j, int verdict);
/* the text behind one JUnit case: classname, name and the sentence */
typedef struct run_case_text {
  char cls[256], name[256], sentence[768];
} run_case_text;
/* one case per criterion of r into cases (at most max), its strings in text[max]; info = 1
 * makes every case <skipped> with "information only, not gated: PASS|FAIL: sentence" */
size_t run_junit_cases(const run_result *r, report_case *cases, size_t max, run_case_text *text,
                       int info, int det);
/* the same for any comparison, under classname cls */
size_t run_junit_cmp_cases(const cmp_result *c, const char *cls, report_case *cases, size_t max,
                           run_case_text *text, int info, double time_s);
/* the method model m ran with ("cvode-bdf", "world"; another table: its name) */
const char *run_model_method(const run_model *m, const cfg_config *c);
/* JUnit cases of every pair: at most this many per pair */
#define RUN_JUNIT_PAIR_CASES 64
void run_html_reading(report_html *h, const run_result *r, const run_figs *figs, int level);
/* the ride part of the reports (pages/report_ride.c) */
void run_json_ride(report_json *j, const run_result *r);
/* report.json's "recoil" object (report_recoil.c): nothing without a recoil load */
void run_json_recoil(report_json *j, const run_result *r);
int run_md_ride(FILE *f, const run_result *r, px_err *err);
void run_html_ride(report_html *h, const run_result *r);
/* quantity, reference, test, deviation of theta_ddot: peak and RMS (2 rows) */
size_t run_summary_rows(const cmp_result *c, char (*cell)[64], const char **cells, size_t maxrows);

/* the triangle's parts of the reports (pages/triangle.c), each written only when
   run_triangle_of gives one: "triangle" in report.json; a section with the sentence and the
   pairs' table in report.md; the sentence and the table in report.html */
void run_json_triangle(report_json *j, const run_result *r, const run_triangle *t);
int run_md_triangle(FILE *f, const run_result *r, px_err *err);
void run_html_triangle(report_html *h, const run_result *r);
#define RUN_TRI_COLS 5
extern const char *const run_triangle_header[RUN_TRI_COLS];
typedef struct run_triangle_cells {
  char text[RUN_PAIR_MAX][RUN_TRI_COLS][64];
  const char *cells[RUN_PAIR_MAX * RUN_TRI_COLS];
} run_triangle_cells;
/* the triangle's <properties> of a run's JUnit suite: triangle (the sentence), triangle_kind
   and triangle_apart (the model's name or "none"), into props; returns their number (0: no
   triangle). The strings live in t. */
#define RUN_JUNIT_TRIPROPS 3
size_t run_junit_triangle_props(const run_result *r, run_triangle *t, report_kv *props);
/* pair, role, theta_ddot NRMSE (%), smallest margin, verdict: one row per pair */
size_t run_triangle_rows(const run_result *r, const run_triangle *t, run_triangle_cells *c);

/* ---------------------------------------------------------------- figures (report_figlib.c) */

/* what one figure of a compared channel shows and how it is named */
typedef struct run_fig_spec {
  const char *name;     /* the reading (or report) name, for the id px-NAME-figN */
  int fig;              /* its index on the page, 0-based */
  const char *title;    /* the figure title */
  const char *quantity; /* what the y axis shows, e.g. "pitch acceleration" (the unit is added
                           from the channel's name) */
  const char *ref, *test, *diff; /* legend labels */
} run_fig_spec;

const char *run_unit_of(const char *name);
void run_unit_label(const char *name, int squared_per_hz, char *out, size_t n);
char *run_plot(report_plot *p, const char *name, int fig, px_err *err);
/* the PSD's upper limit: twice the highest linear mode (NaN or <= 0: none), at most the
 * Nyquist frequency of the compared grid (the coarser trace's) */
double run_psd_limit(const cmp_result *c, double fmode_max_hz);
char *run_fig_psd(const cmp_result *c, const cmp_channel *h, const run_fig_spec *s, double flim,
                  const report_marker *mk, int nmk, px_err *err);
char *run_fig_coherence(const cmp_result *c, const cmp_channel *h, const run_fig_spec *s,
                        double flim, px_err *err);
char *run_fig_bands(const cmp_result *c, const cmp_channel *h, const run_fig_spec *s, double flim,
                    px_err *err);
char *run_fig_overlay(const cmp_result *c, const cmp_channel *h, const run_fig_spec *s,
                      px_err *err);
char *run_fig_difference(const cmp_result *c, const cmp_channel *h, const run_fig_spec *s,
                         char *note, size_t nnote, px_err *err);
/* the one-third-octave gate: each band's level difference (dB) below flim with the band
 * criterion's +-tolerance lines; NULL (err untouched) when the channel has no band gate */
char *run_fig_band_diff(const cmp_result *c, const cmp_channel *h, const run_fig_spec *s,
                        double flim, char *note, size_t nn, px_err *err);

/* |H1| of theta_ddot against the terrain Y per model from its trace (Welch, coherence >= 0.5),
 * log-log to flim, markers as given (pages/report_figtrans.c) */
char *run_fig_transmissibility(const run_result *r, const run_fig_spec *s, double flim,
                               const report_marker *mk, int nmk, char *note, size_t nn,
                               px_err *err);

/* ---------------------------------------------------------------- criteria (report_criteria.c) */

/* The criteria table of report.md and report.html: criterion (in words, with its unit),
 * measured, allowed, margin (report.json's), verdict, and why it fails (failing rows). */
#define RUN_CRIT_COLS 6
#define RUN_CRIT_CELL 512
extern const char *const run_criteria_header[RUN_CRIT_COLS];
typedef struct run_criteria_table {
  char (*text)[RUN_CRIT_CELL];
  const char **cells;
} run_criteria_table;
/* 0 when out of memory (t then freed) */
int run_criteria_cells(const cmp_result *c, run_criteria_table *t);
void run_criteria_free(run_criteria_table *t);
/* "RMS of θ̈ (rad/s²), relative deviation" */
void run_criterion_label(const cmp_criterion *k, char *buf, size_t n);
/* the measured and allowed values as the table prints them ("+0.041 %", "±0.45 %") */
void run_criterion_values(const cmp_criterion *k, char *measured, char *allowed, size_t n);
/* a correlation v with the decimals (4 to 12) that tell it from tol, never "1" for v < 1,
 * into measured, and "≥ tol" into allowed */
void run_corr_digits(double v, double tol, char *measured, char *allowed, size_t n);
/* "all 12 criteria pass" or "2 of 12 criteria fail: NAME; NAME" (names in words) */
size_t run_failing_words(const cmp_result *c, char *buf, size_t n);
/* the verdict sentence led by PASS or FAIL, and the failing criteria as a list, each with its
 * reason; suffix goes after "pass"/"fail" (e.g. " (information only)") */
void run_md_verdict(FILE *f, const cmp_result *c, const char *suffix);
void run_html_verdict_list(report_html *h, const cmp_result *c, const char *suffix);

#endif
