/* pitchx pages: the report contents. What one run, `pitchx paper`'s combined page, `pitchx
 * compare`, `pitchx ride`'s search and a run that could not complete hand to the writers of
 * reports/: the run's result type (run_result, filled by run/'s pipeline and only read here),
 * the sentences built from a comparison, the figures, and every report folder's files. Nothing
 * here runs a model: `pitchx compare` links this module and not the pipeline (run/).
 *
 * The names keep the run_ prefix they had in run/, where these types and writers were first
 * (docs/architecture.md). */
#ifndef PITCHX_PAGES_H
#define PITCHX_PAGES_H

#include "compare.h"
#include "config.h"
#include "models.h"
#include "ride.h"
#include "terrain.h"

#include <sys/types.h>

#ifdef __cplusplus
extern "C" {
#endif

/* An engine's forked process while it runs (run/'s run_child_start), held in its run_model. */
typedef struct run_child {
  pid_t pid; /* -1 when none */
  void *shared;
  size_t bytes;
} run_child;

/* ---------------------------------------------------------------- ride metrics (run/ride.c) */

/* The ride metrics of a run, each model's from its own trace: a_z at the [ride] point is the
 * az_m_s2 column each model wrote (analytic: from its pitch state; ode: from the hull body's
 * point velocity), theta_ddot its theta_ddot_rad_s2 column (docs/ride.md). */
enum run_ride_metric {
  RUN_RIDE_WK_RMS = 0, /* Wk RMS of a_z, m/s^2 */
  RUN_RIDE_WE_RMS,     /* We RMS of theta_ddot, rad/s^2 */
  RUN_RIDE_WE_EQUIV,   /* 0.4 m/rad x We RMS, m/s^2 */
  RUN_RIDE_VDV,        /* Wk VDV of a_z, m/s^1.75 */
  RUN_RIDE_MTVV,       /* Wk MTVV of a_z, m/s^2 */
  RUN_RIDE_CREST,      /* Wk crest factor of a_z, 1 */
  RUN_RIDE_ABSORBED,   /* Pradko-Lee absorbed power, W */
  RUN_RIDE_SHOCK,      /* 30 Hz low-passed peak |a_z|, g */
  RUN_RIDE_N
};
typedef struct run_ride_info {
  const char *json;  /* the report.json field stem, unit in the name */
  const char *label; /* for people, unit in it */
  const char *unit;  /* the metric's unit alone, for a gate's absolute floor */
} run_ride_info;
extern const run_ride_info run_ride_metrics[RUN_RIDE_N];

/* models in one run: the reference and up to RUN_MODEL_MAX - 1 engines beside it */
#define RUN_MODEL_MAX 8
/* every engine against the reference, then every pair of engines */
#define RUN_PAIR_MAX (RUN_MODEL_MAX * (RUN_MODEL_MAX - 1) / 2)

typedef struct run_ride {
  int evaluated;               /* 1: every model's metrics computed */
  char why[RIDE_WHY_MAX + 64]; /* when not evaluated: why (e.g. the span is too short) */
  double point_x_m, start_s, limit_w;
  double end_s; /* the span's end: the [compare] window's end_s (INFINITY: the run's end) */
  int windowed; /* 1: the [compare] window narrows the span (start_s is its start, or later) */
  ride_metrics m[RUN_MODEL_MAX]; /* per model, in run_result.model's order */
  double value[RUN_MODEL_MAX][RUN_RIDE_N];
  int above_limit[RUN_MODEL_MAX]; /* absorbed power >= limit_w */
  int above_shock[RUN_MODEL_MAX]; /* shock >= 2.5 g */
  int same_verdict;               /* every model on the same side of limit_w and of 2.5 g */
  /* each metric's gate (run/ride.c, docs/ride.md "The absolute floor of the ride gates"):
   * |M_test - M_ref| <= max(tol_rel |M_ref|, floor); floor = tol_rel x perception, the metric
   * of the sinusoid a person just perceives (ride_perception_metrics) over the span */
  double tol_rel[RUN_RIDE_N];    /* the [ride] *_tol_rel (0: not gated) */
  double perception[RUN_RIDE_N]; /* the metric at the perception level, its unit */
  double floor[RUN_RIDE_N];      /* the absolute floor, its unit (0: not gated) */
} run_ride;

/* ---------------------------------------------------------------- ride-limiting speed */

/* One evaluation of the search: every model of a run over the whole course at speed_kmh. */
typedef struct run_ride_eval {
  double speed_kmh;
  double distance_m;            /* what the run covered, m */
  size_t nmodel;                /* the run's models (run_result.nmodel) */
  double p_w[RUN_MODEL_MAX];    /* absorbed power, W, per model: 0 the reference */
  double wk_rms[RUN_MODEL_MAX]; /* Wk RMS of a_z, m/s^2 */
  int run_verdict;              /* the run's own comparison verdict, PX_OK or PX_FAIL */
  double wall_s;
} run_ride_eval;

typedef struct run_ride_cross {
  double lo_kmh, hi_kmh; /* the step bracket */
  int upward;            /* 1: P rises through the limit, 0: falls back below it */
} run_ride_cross;

#define RUN_RIDE_MAX_CROSS 16
typedef struct run_ride_opts {
  double limit_w;            /* default 6 (the config's [ride] limit_w) */
  double from_kmh, step_kmh; /* stepping: from, from + step, ... */
  double max_kmh;            /* the highest stepped speed */
  double tol_kmh;            /* bisection until hi - lo <= tol (default 0.1) */
  int full_range;            /* 1: step up to max even when every model is above the limit */
  FILE *progress;            /* one line per evaluation, or NULL */
} run_ride_opts;

/* One course's search (speed/ride_speed.c), a unit a sweep case can call. Per model k <
 * nmodel (the run's, in its order; name[k] its registered name): */
typedef struct run_ride_course {
  char profile[32];
  double course_rms_m;    /* the built-in course's RMS elevation, m (NaN for others) */
  int whole_course;       /* 1: every run covered the course from start_m to its end */
  run_ride_eval *ev;      /* every evaluation, sorted by speed */
  size_t nev, cap, nstep; /* nstep: how many were steps (the rest bisection) */
  size_t nmodel;
  const char *name[RUN_MODEL_MAX];
  double lo_kmh[RUN_MODEL_MAX], hi_kmh[RUN_MODEL_MAX]; /* the final bracket of the first
                                                          crossing */
  double limit_kmh[RUN_MODEL_MAX]; /* its midpoint; NaN unless status is RUN_RIDE_FOUND */
  int below_from[RUN_MODEL_MAX];   /* 1: P >= limit already at from_kmh (the limit is below it) */
  int status[RUN_MODEL_MAX];       /* enum run_ride_status: how the search of each model ended */
  run_ride_cross cross[RUN_MODEL_MAX][RUN_RIDE_MAX_CROSS];
  int ncross[RUN_MODEL_MAX];
  int monotonic[RUN_MODEL_MAX]; /* 0: several crossings, or a downward one, over the step grid */
} run_ride_course;

/* How one model's search ended: a crossing bisected (the speed and bracket are finite); P below
 * the limit at every speed up to max_kmh (no speed: raise --speed-max); P at or above it
 * already at from_kmh (the speed is at or below it: lower --speed-from). Names as in ride.json's
 * and ride.csv's "status": run_ride_status_names[status]. */
enum run_ride_status { RUN_RIDE_FOUND = 0, RUN_RIDE_NOT_REACHED = 1, RUN_RIDE_ABOVE_AT_START = 2 };
extern const char *const run_ride_status_names[3];
/* One sentence for model k of rc (no trailing period): the speed and bracket, or which of the
 * two other endings happened with the powers read and what to change, in words. */
void run_ride_explain(const run_ride_course *rc, int k, const run_ride_opts *o, char *buf,
                      size_t n);

/* ride.json, ride.csv and ride.html of n course searches into dir (which exists); with n > 1
 * also ride-roughness.svg, the ride-limiting speed against course RMS. */
int run_write_ride(const run_ride_course *rc, size_t n, const run_ride_opts *o, const cfg_config *c,
                   const char *dir, int det, px_err *err);

/* One model of a run: slot 0 is the reference (model_at(0)), run in this process; every
 * other runs in its own generic child (run_model_start), all started at once. */
typedef struct run_model {
  const model_ops *ops;
  trace out;       /* its rows */
  run_stats st;    /* its statistics */
  model_eq eq;     /* its own settlement (the engine's record in eq.detail) */
  double t_run_s;  /* wall time of its run, s (a child's: from its start to its end) */
  run_child child; /* an engine's process while it runs (run_begin .. run_finish) */
  int reaped;      /* 1 when run_engines_done has reaped the process; status holds */
  int status;      /* its wait status */
  double t_end;    /* px_now() when the process was seen to have ended */
} run_model;

/* One comparison of a run: model test against model ref (indices into run_result.model).
 * The first nmodel - 1 pairs are every engine against the reference (gated: the verdict is
 * theirs), then every pair of engines (ref < test; information, not gated). */
typedef struct run_pair {
  size_t ref, test;
  int gated;
  cmp_result cmp;
  double ride_dev_rel[RUN_RIDE_N]; /* (M_test - M_ref) / |M_ref| */
  int ride_same_verdict;           /* both on the same side of limit_w and of 2.5 g */
} run_pair;

/* Everything one `pitchx run` produces for one config. */
typedef struct run_result {
  cfg_config cfg;
  terrain tr;
  model_modes modes; /* the reference's, linearized about its settlement (linear_modes) */
  int has_modes;     /* 0: the reference's table has no linear_modes (modes.n is 0) */
  size_t nmodel;     /* every registered model, the reference first (at most
                              RUN_MODEL_MAX) */
  run_model model[RUN_MODEL_MAX];
  size_t npair;
  run_pair pair[RUN_PAIR_MAX];
  run_ride ride;     /* every model's ride metrics (run_ride_evaluate, in run_finish) */
  int verdict;       /* PX_OK or PX_FAIL: every gated pair's cmp.status */
  double t_settle_s; /* wall time per stage, s */
  double t_compare_s;
  double t_report_s;
  double t_begin;
  void *ref_instance; /* the reference's instance between run_begin and run_reference */
} run_result;

/* Writes analytic.csv, ode.csv, terrain.csv, report.json, junit.xml, report.md and
 * report.html for r into the folder dir (which exists). */
int run_write_reports(const run_result *r, const char *dir, int deterministic, px_err *err);

/* report.json (status "error"), junit.xml (one failing case "run_completed") and report.md
 * for a run that could not complete, into dir. */
int run_write_failure(const char *dir, const char *command, const char *name, const char *source,
                      const px_err *why, int det, px_err *err);

/* report.json's arrays of the pairs after the first (more than two models: report.json's
 * "more_comparisons" and ride "more_pairs", a sweep case's "more_pairs"): under `key`, an
 * object per pair p >= 1 with "reference", "test" and "gated", then what members(j, r, q)
 * writes into it. */
struct report_json;
typedef void (*run_pair_members)(struct report_json *j, const run_result *r, const run_pair *q);
void run_json_more_pairs(struct report_json *j, const char *key, const run_result *r,
                         run_pair_members members);

/* A model's solver counts as members of an open object, each key prefix + name: steps,
 * rhs_evals, jac_evals, err_fails, conv_fails, root_events, restarts (-1: the model has none;
 * st NULL: every count -1). report.json's "stats" of each model, a sweep case's "stats". */
void run_json_stat_counts(struct report_json *j, const char *prefix, const run_stats *st);

/* The ride metrics of r, both models and their deviation, and the ride verdict, on f. */
void run_print_ride(FILE *f, const run_result *r);

/* With a recoil load ([recoil]): a stderr line per model, its peak pitch after the shot (the
 * signed largest theta - theta(fire_time_s), rad and deg, and when); nothing without one. */
void run_print_recoil(const run_result *r);

/* The comparison of channel `name` in r (NULL when it was not compared). */
const cmp_channel *run_channel(const run_result *r, const char *name);

/* ---------------------------------------------------------------- the triangle (triangle.c) */

/* Which model stands apart (compare.h, cmp_triangle_verdict) in a run of three or more models
 * (docs/reports.md, "The triangle"): a pair agrees when its cmp.status is PX_OK (every one of
 * its criteria passed, the [ride] gates included); its deviation is its theta_ddot_rad_s2
 * NRMSE (error RMS over the reference's SD), which names and ranks pairs but never decides
 * agreement; its margin the smallest of its criteria's. pair[], margin[] in cmp_pair_index
 * order, which is r->pair's (run_pair[i] the index into r->pair). */
typedef struct run_triangle {
  cmp_triangle t;
  size_t npair;
  cmp_pair_outcome pair[RUN_PAIR_MAX];
  double margin[RUN_PAIR_MAX]; /* NaN: no criterion; infinite: nothing limits any */
  size_t run_pair[RUN_PAIR_MAX];
} run_triangle;
/* 1 with t filled when r has more than two models (and at most CMP_TRIANGLE_MAX); 0 and no
 * triangle otherwise: with two models every report stays as it was. */
int run_triangle_of(const run_result *r, run_triangle *t);
/* "agree", "differ", "apart", "between", "mixed", "none": by cmp_triangle_kind */
extern const char *const run_triangle_kinds[6];

/* The combined report of `pitchx paper` (both readings side by side: printed is `paper`, knm
 * is `paper-knm`): report.html, report.md, report.json and junit.xml into dir. */
int run_write_paper(const run_result *printed, const run_result *knm, const char *dir, int det,
                    px_err *err);

/* One reading of `pitchx paper`: run_write_reports into dir/name, a folder created here. */
int run_write_reading(const run_result *r, const char *dir, const char *name, int det, px_err *err);

/* The reports of `pitchx compare` (report.json, junit.xml, report.md, report.html) of res,
 * a comparison of two traces read from files, into dir. */
int run_write_compare(const cmp_result *res, const char *dir, int det, px_err *err);
/* `pitchx compare REF T1 T2 ...`: DIR/report.html, the summary of the ntest comparisons (each
 * test's trace, verdict, failing criteria, smallest margin and a link to DIR/test-K/report.html) */
int run_write_compare_summary(const cmp_result *res, const char *const *paths, int ntest,
                              const char *dir, px_err *err);

/* ---------------------------------------------------------------- words (pages/report_words.c) */
/* Sentences built from what was compared, for every report and the stderr summaries; each
 * writes at most n bytes into buf (NUL-terminated) and returns strlen(buf). */

/* One criterion in words: "RMS theta_ddot_rad_s2 deviation -0.156 % is outside ±0.33 %". */
size_t run_criterion_sentence(const cmp_result *c, const cmp_criterion *k, char *buf, size_t n);

/* The verdict over every criterion: "12 of 12 criteria pass" or "10 of 12 criteria pass;
 * failing: theta_ddot_rad_s2 rms_rel, theta_rad nrmse". */
size_t run_verdict_words(const cmp_result *c, char *buf, size_t n);

/* Where and why the traces part, from the first gated channel to leave its tube: the time,
 * the state there (theta, phi, the arm past the horizontal, the tyre in tension) and the
 * verdict over the window before it. ref and test name the two sides ("analytic", "ode").
 * 0 and buf "" when no gated channel leaves its tube. */
size_t run_divergence_sentence(const cmp_result *c, const char *ref, const char *test, char *buf,
                               size_t n);

/* terrain.csv of r (t_s, x_m, terrain_m) at path, atomically. */
int run_write_terrain_csv(const run_result *r, const char *path, px_err *err);

/* The figures of one run as SVG text, for report.html (NULL when not drawn): the paper's
 * Fig. 5, 6a, 6b, the peak of 6b zoomed, 6c/d (the PSD on log axes with the linear modes),
 * the difference of each gated channel in its tube, phi, the tyre force with its tension
 * shaded, coherence and the one-third-octave bands; note[i] is what the caption adds (the
 * frequency limit, a divergence). Free with run_figs_free. */
#define RUN_NFIG                                                                                   \
  14 /* and (11) theta_ddot zoomed at the largest deviation, (12) the band gate,
                       (13) the transmissibility */
typedef struct run_figs {
  char *svg[RUN_NFIG];
  char note[RUN_NFIG][512];
  char caption[RUN_NFIG][512]; /* what each shows, the models named by their tables */
} run_figs;
int run_figures(const run_result *r, run_figs *f, px_err *err);
void run_figs_free(run_figs *f);

/* The JSON of `pitchx equilibrium` (md NULL) and `pitchx modes` into f: the settlement eq of
 * model m (its eq_fields) and its linear modes. */
int run_write_static_json(FILE *f, const cfg_config *c, const model_ops *m, const model_eq *eq,
                          const model_modes *md, px_err *err);

/* settle.c: the road's height span under the run, refused above this (a unit mistake) */
#ifdef __cplusplus
}
#endif
#endif
