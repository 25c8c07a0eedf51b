/* pitchx run: the pipeline. Settle, run every model on the same terrain samples, collect each
 * engine's trace from its own process, compare; the result (run_result) and its report
 * contents are pages/'s (pages.h).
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
#include "pages.h"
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
int run_warn_modes(FILE *f, const cfg_config *c, const model_modes *md);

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
double run_noise_floor(const cfg_config *c, const model_modes *md, const char *channel);
/* the floors of every trace column into o (cmp_options_set_floor), and o->floor_source */
void run_noise_floors(const cfg_config *c, const model_modes *md, cmp_options *o);

#ifdef __cplusplus
}
#endif
#endif
