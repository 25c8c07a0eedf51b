/* pitchx run: the pipeline. Settle, run both models on the same terrain samples, collect the
 * engine's trace from its own process, compare; and assemble the report contents of a run,
 * of `pitchx paper`'s combined page, of `pitchx compare` and of a run that could not
 * complete. The writers of reports/ only format what this module hands them.
 *
 * Naming: `ode` is the engine (the ode trace, ode.csv, --model ode), `mbd` the module that
 * builds the station in it. */
#ifndef PITCHX_RUN_H
#define PITCHX_RUN_H

#include "analytic.h"
#include "compare.h"
#include "config.h"
#include "mbd.h"
#include "models.h"
#include "ride.h"
#include "terrain.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- child processes */

/* Runs fn(shared, user) in a forked child process with `bytes` of zeroed memory shared with
 * the parent; the child ends with _exit(fn's return). The child is registered for killing on
 * an interrupt until run_child_wait. PX_ERUN (err says `what` and why) when no memory could
 * be mapped or no process forked. */
typedef int (*run_child_fn)(void *shared, void *user);
typedef struct run_child {
  pid_t pid; /* -1 when none */
  void *shared;
  size_t bytes;
} run_child;
int run_child_start(run_child *ch, const char *what, size_t bytes, run_child_fn fn, void *user,
                    px_err *err);
/* Waits for the child (unless reaped_status gives its status already) and unregisters it.
 * PX_ERUN when it was lost. The shared memory stays until run_child_release. */
int run_child_wait(run_child *ch, const char *what, const int *reaped_status, int *status,
                   px_err *err);
void run_child_release(run_child *ch);
/* What a child killed by signal sig most likely met, with the fix ("hint: ..."): SIGKILL the
 * out-of-memory killer or a job limit, SIGXCPU a CPU-time limit, a crash signal the step. */
const char *run_child_signal_hint(int sig);

/* ---------------------------------------------------------------- a model in its own process */

/* Runs the model m of c on tr (create, settle, simulate: its table, models.h) in a forked
 * child (run_child_start) that writes its rows into shared memory, for up to
 * duration_s * output_hz + 2 rows. The engine's abort or exit cannot take the caller down. */
int run_model_start(const model_ops *m, const cfg_config *c, const terrain *tr, run_child *ch,
                    px_err *err);
/* Rows the child has written so far (for progress lines). */
size_t run_model_rows(const run_child *ch);
/* Waits for it (unless reaped_status gives its status already) and appends its rows to out,
 * its statistics to st and its settlement to eq. PX_ERUN naming the model when the child died
 * of a signal (with run_child_signal_hint), exited on the engine's own error (m's exit_why
 * and exit_hint) or the rows did not fit in memory; the model's own error (its err and
 * status) otherwise. Releases the shared memory. */
int run_model_finish(const model_ops *m, run_child *ch, const int *reaped_status, trace *out,
                     run_stats *st, model_eq *eq, px_err *err);

/* ---------------------------------------------------------------- the pipeline */

/* Builds the terrain and settles the analytic station on Y(0). */
int run_settle(const cfg_config *c, terrain *tr, analytic_equilibrium *eq, px_err *err);

/* Prints the lift-off summary and solver statistics of one model run on stderr. */
void run_print_stats(FILE *f, const char *model, const cfg_config *c, const run_stats *st);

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
  ride_metrics m[RUN_MODEL_MAX]; /* per model, in run_result.model's order */
  double value[RUN_MODEL_MAX][RUN_RIDE_N];
  int above_limit[RUN_MODEL_MAX]; /* absorbed power >= limit_w */
  int above_shock[RUN_MODEL_MAX]; /* shock >= 2.5 g */
  int same_verdict;               /* every model on the same side of limit_w and of 2.5 g */
} run_ride;

/* The metric value of m (RUN_RIDE_*). */
double run_ride_value(const ride_metrics *m, int metric);

/* Computes every model's ride metrics of r into r->ride, each pair's deviations into its
 * run_pair, and appends the [ride] gates (the *_tol_rel that are > 0, and gate_verdict) to
 * each pair's criteria, updating its cmp.status and r->verdict (the gated pairs'). A span too short for the metrics leaves r->ride.evaluated 0 with the reason and
 * gates nothing. PX_OK, or PX_ERUN (no memory). */
struct run_result;
int run_ride_evaluate(struct run_result *r, px_err *err);

/* The ride metrics of one trace (its az_m_s2 and theta_ddot_rad_s2 columns) with c's [ride]
 * start_s. RIDE_OK, RIDE_EINPUT (why says it) or RIDE_ERUN. */
int run_ride_trace(const trace *tr, const cfg_config *c, ride_metrics *m, char *why, size_t n);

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

/* One course's search (run/ride_speed.c), a unit a sweep case can call. Per model k <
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

/* Every model's absorbed power and Wk RMS over the whole course (whole = 1) or c's distance at
 * speed v. PX_OK, PX_EINPUT (e.g. the run too short for the metrics), PX_ERUN. */
int run_ride_eval_at(const cfg_config *c, double v_kmh, int whole, run_ride_eval *e, px_err *err);
/* The search on c's course (the top of run/ride_speed.c). rc freed by run_ride_course_free. */
int run_ride_course_search(const cfg_config *c, const run_ride_opts *o, run_ride_course *rc,
                           px_err *err);
void run_ride_course_free(run_ride_course *rc);

/* The most a search can cost, before any work (run/ride_speed.c): every stepped speed's run
 * checked by the cost guard's limits and the verdict's plausibility, and the estimated wall
 * time of all of them plus the bisections of both models, 2 ceil(log2(step / tol)) runs at the
 * first (slowest) speed's cost. PX_EINPUT for more than RUN_RIDE_MAX_SPEEDS stepped speeds, a
 * tolerance outside [RUN_RIDE_MIN_TOL_KMH, step], or a run above the guard's limits (unless
 * allow_long). The caller adds up the courses against RUN_RIDE_MAX_WALL_S. */
#define RUN_RIDE_MAX_SPEEDS 1000
#define RUN_RIDE_MIN_TOL_KMH 1e-3
#define RUN_RIDE_MAX_WALL_S 7200.0 /* a whole `pitchx ride`, estimated: 2 h */
typedef struct run_ride_cost {
  int runs;      /* at most this many runs of both models */
  double wall_s; /* estimated, at most */
} run_ride_cost;
int run_ride_guard(const cfg_config *c, const run_ride_opts *o, int allow_long, run_ride_cost *cost,
                   px_err *err);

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
  analytic_equilibrium eq; /* the reference's settlement (its model_eq detail) */
  analytic_modes modes;    /* linearized about it */
  size_t nmodel;           /* every registered model, the reference first (at most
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

/* Settles, runs every model on the same terrain samples and compares them (every engine
 * against the reference, every pair of engines). Returns PX_OK/PX_FAIL (the verdict) or
 * PX_EINPUT/PX_ERUN. r must be released with run_free in every case. */
int run_both(const cfg_config *c, run_result *r, px_err *err);

/* The same in two halves, so that several configs' engine processes run at once:
 * begin builds the terrain, settles the reference and starts every engine in its own
 * process; end runs the reference, collects the engines' traces and compares. Call run_end (or
 * run_free) after a begin. */
int run_begin(const cfg_config *c, run_result *r, px_err *err);
int run_end(run_result *r, px_err *err);

/* run_end in two halves, so that a caller with several runs can compare (and write) the
 * first whose engine processes have ended while another still runs: run_reference runs the
 * reference model (on failure it stops the engine processes); run_finish collects the
 * engines' traces (waiting for the processes) and compares. run_end is the two in a row. */
int run_reference(run_result *r, px_err *err);
int run_finish(run_result *r, px_err *err);

/* 1 when every engine process of r has ended (reaped without blocking; run_finish then does
 * not wait), 0 while one runs. */
int run_engines_done(run_result *r);
void run_free(run_result *r);

/* Writes analytic.csv, ode.csv, terrain.csv, report.json, junit.xml, report.md and
 * report.html for r into the folder dir (which exists). */
int run_write_reports(const run_result *r, const char *dir, int deterministic, px_err *err);

/* report.json (status "error"), junit.xml (one failing case "run_completed") and report.md
 * for a run that could not complete, into dir. */
int run_write_failure(const char *dir, const char *command, const char *name, const char *source,
                      const px_err *why, int det, px_err *err);

/* The ride metrics of r, both models and their deviation, and the ride verdict, on f. */
void run_print_ride(FILE *f, const run_result *r);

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

/* ---------------------------------------------------------------- pitchx paper */

typedef struct run_paper_times {
  double wait_s;        /* waited for the engine processes, s */
  double write_s[2];    /* paper's folder; starting paper-knm's writer, s */
  double combined_s;    /* the combined report, s */
  double models_s;      /* from the start to the last comparison, s */
  int failure_reported; /* 1: the run could not complete and dir holds the failure report */
} run_paper_times;

/* `pitchx paper`'s pipeline: both readings (c[0] "paper", k as printed; c[1] "paper-knm")
 * through both models at once, then DIR/paper/, DIR/paper-knm/ (run_write_reports) and the
 * combined page (run_write_paper) into dir as a whole (px_outdir). Returns paper-knm's
 * verdict, PX_OK or PX_FAIL, with each reading's in verdict[]; PX_EINPUT or PX_ERUN with err,
 * after writing the failure report into dir when the runs could not complete. r[0] and r[1]
 * are set up here and must be released with run_free in every case. */
int run_paper(const cfg_config c[2], const char *dir, int det, run_result r[2], int verdict[2],
              run_paper_times *t, px_err *err);

/* The combined report of `pitchx paper` (both readings side by side: printed is `paper`, knm
 * is `paper-knm`): report.html, report.md, report.json and junit.xml into dir. */
int run_write_paper(const run_result *printed, const run_result *knm, const char *dir, int det,
                    px_err *err);

/* The reports of `pitchx compare` (report.json, junit.xml, report.md, report.html) of res,
 * a comparison of two traces read from files, into dir. */
int run_write_compare(const cmp_result *res, const char *dir, int det, px_err *err);

/* ---------------------------------------------------------------- words (run/report_words.c) */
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
#define RUN_NFIG 11
typedef struct run_figs {
  char *svg[RUN_NFIG];
  char note[RUN_NFIG][512];
} run_figs;
int run_figures(const run_result *r, run_figs *f, px_err *err);
void run_figs_free(run_figs *f);

/* The JSON of `pitchx equilibrium` (md NULL) and `pitchx modes` into f. */
int run_write_static_json(FILE *f, const cfg_config *c, const analytic_equilibrium *eq,
                          const analytic_modes *md, px_err *err);

/* settle.c: the road's height span under the run, refused above this (a unit mistake) */
#define RUN_TERRAIN_MAX_PP_M 10.0
int run_terrain_plausible(const cfg_config *c, const terrain *tr, px_err *err);

/* ---------------------------------------------------------------- the cost guard (guard.c) */

/* What a command will cost, from the config alone (the formulas are guard.c's and
 * docs/hardening.md's). */
typedef enum run_guard_kind {
  RUN_GUARD_RUN,      /* pitchx run: every model, every trace in memory */
  RUN_GUARD_PAPER,    /* pitchx paper: two such runs */
  RUN_GUARD_SIMULATE, /* pitchx simulate: one model, streamed (run_guard_check_model) */
  RUN_GUARD_STUDY,    /* pitchx study: the run plus the solver ladders */
  RUN_GUARD_COUNT
} run_guard_kind;
typedef struct run_estimate {
  double rows;     /* output rows per model */
  double memory_B; /* held in memory */
  double output_B; /* written */
  double wall_s;   /* rough wall time, the models side by side */
  size_t nmodel;   /* the models estimated: simulate's one, or every model of the run */
  const model_ops *model[RUN_MODEL_MAX];
  model_cost cost[RUN_MODEL_MAX]; /* each one's steps (the settlement's bound included) */
} run_estimate;
#define RUN_GUARD_MAX_STEPS 2e8    /* per model: about 8 min of ODE steps */
#define RUN_GUARD_MAX_MEMORY_B 2e9 /* 2 GB held in memory */
#define RUN_GUARD_MAX_OUTPUT_B 4e9 /* 4 GB written */
#define RUN_PROGRESS_MIN_S 10.0    /* progress lines for runs estimated longer than this */
/* The estimate of a run, paper or study: every model the run runs (run_begin's), each by its
 * table's cost operation. */
void run_guard_estimate(const cfg_config *c, run_guard_kind k, run_estimate *e);
/* The estimate of `pitchx simulate --model NAME` for the model m: its table's own. */
void run_guard_estimate_model(const cfg_config *c, const model_ops *m, run_estimate *e);
/* PX_EINPUT (with the estimate, the limit, the engine's words and how to proceed) when an
 * estimate exceeds its limit and allow_long is 0; turns the progress lines on when the run is
 * estimated long. run_guard_check: run, paper, study; run_guard_check_model: simulate of m. */
int run_guard_check(const cfg_config *c, run_guard_kind k, int allow_long, px_err *err);
int run_guard_check_model(const cfg_config *c, const model_ops *m, int allow_long, px_err *err);

/* Progress on stderr, a line every 5 s: "pitchx: progress: MODEL 42.0 % (t = ...), ..." */
typedef struct run_progress {
  trace_sink inner;
  const char *model;
  double duration_s, t0, last;
  unsigned long rows;
} run_progress;
void run_progress_enable(int on);
int run_progress_enabled(void);
/* a sink that passes rows on to inner and notes their time (inner itself when disabled) */
trace_sink run_progress_sink(run_progress *p, trace_sink inner, const char *model,
                             double duration_s);
void run_progress_note(run_progress *p, double t_sim);

/* One "pitchx: warning: " line on f for each oscillatory mode at or above run.output_hz / 2;
 * returns their number. */
int run_warn_modes(FILE *f, const cfg_config *c, const analytic_modes *md);

/* The noise floor of one of our trace columns in a run of both models (docs/compare.md, "The
 * noise floor"): the ODE model starts from a settlement that stops when its angles move less
 * than mbd.settle_tol_rad per cycle, so it carries a free motion of about
 * D = max(settle_tol_rad, RUN_NOISE_MIN_RAD) rad in each of the station's linear modes. A
 * channel whose unit is the k-th time derivative of an angle or a length (_rad, _m: k = 0;
 * _rad_s, _m_s: 1; _rad_s2, _m_s2: 2) gets noise = C_k D max_i (w_i^k s_i), w_i = 2 pi fn_hz
 * of mode i and s_i its shape in the channel's angle (theta..., phi...; 1 for other channels);
 * other units 0 (abs_floor alone). The analytic model's own noise at rest (1e-13 rad/s^2 on
 * theta_ddot) is not added. */
#define RUN_NOISE_MIN_RAD 1e-11 /* the engine's rounding floor of settled angles (measured) */
#define RUN_NOISE_C0 100.0      /* angles and lengths */
#define RUN_NOISE_C1 10.0       /* their rates */
#define RUN_NOISE_C2 4.0        /* their accelerations */
double run_noise_floor(const cfg_config *c, const analytic_modes *md, const char *channel);
/* the floors of every trace column into o (cmp_options_set_floor), and o->floor_source */
void run_noise_floors(const cfg_config *c, const analytic_modes *md, cmp_options *o);

#ifdef __cplusplus
}
#endif
#endif
