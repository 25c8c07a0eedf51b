/* The pipeline: settle, run both models on the same terrain samples, compare.
 *
 * The engine beside the reference runs in a forked child (run/child.c) that writes its rows
 * into shared memory: one generic child that drives any registered model through its table
 * (models.h), create, settle, simulate, so that
 *  - it runs beside the analytic model on the second core, and
 *  - an abort or exit inside the engine (ODE's dDebug aborts, dError exits) cannot take the
 *    harness down: a child that dies is reported as a run that could not complete.
 */
#include "run.h"
#include "core.h"

#include <errno.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

/* ---------------------------------------------------------------- a model in its own process */

typedef struct shared_run {
  volatile size_t rows; /* rows written so far */
  size_t cap;
  int rc;
  px_err err;
  run_stats st;
  model_eq eq;
  double data[]; /* cap rows of TR_NCOL */
} shared_run;

static int shared_sink(void *user, const double row[TR_NCOL]) {
  shared_run *sh = user;
  if (sh->rows >= sh->cap) return PX_ERUN;
  memcpy(sh->data + sh->rows * TR_NCOL, row, TR_NCOL * sizeof(double));
  sh->rows = sh->rows + 1;
  return PX_OK;
}

typedef struct model_input {
  const model_ops *ops;
  const cfg_config *c;
  const terrain *tr;
  size_t cap;
} model_input;

/* the child: the model's create, settle and simulate into the shared rows */
static int model_child(void *shared, void *user) {
  shared_run *sh = shared;
  const model_input *in = user;
  sh->cap = in->cap;
  trace_sink sink = {shared_sink, sh};
  run_stats_init(&sh->st);
  void *m = NULL;
  sh->rc = in->ops->create(in->c, in->tr, &m, &sh->err);
  if (!sh->rc) sh->rc = in->ops->settle(m, &sh->eq, &sh->err);
  if (!sh->rc) sh->rc = in->ops->simulate(m, sink, &sh->st, &sh->err);
  in->ops->free(m);
  return 0; /* sh->rc says how it went; a nonzero exit is the engine's own error handler */
}

int run_model_start(const model_ops *m, const cfg_config *c, const terrain *tr, run_child *ch,
                    px_err *err) {
  model_input in = {m, c, tr, (size_t)llround(c->run.duration_s * c->run.output_hz) + 2};
  size_t bytes = sizeof(shared_run) + in.cap * TR_NCOL * sizeof(double);
  char what[96];
  snprintf(what, sizeof what, "%s: the engine", m->name);
  return run_child_start(ch, what, bytes, model_child, &in, err);
}

size_t run_model_rows(const run_child *ch) {
  const shared_run *sh = ch->shared;
  return sh ? sh->rows : 0;
}

int run_model_finish(const model_ops *m, run_child *ch, const int *reaped_status, trace *out,
                     run_stats *st, model_eq *eq, px_err *err) {
  int status = 0;
  char what[96];
  snprintf(what, sizeof what, "%s: the engine", m->name);
  int rc = run_child_wait(ch, what, reaped_status, &status, err);
  if (rc) goto cleanup;
  shared_run *sh = ch->shared;
  size_t rows = sh->rows;
  double tlast = rows ? sh->data[(rows - 1) * TR_NCOL + TR_T] : 0.0;
  if (WIFSIGNALED(status)) {
    rc = px_errorf(err, PX_ERUN,
                   "%s: the engine process died of signal %d (%s) after t = %.6g s: %s", m->name,
                   WTERMSIG(status), strsignal(WTERMSIG(status)), tlast,
                   run_child_signal_hint(WTERMSIG(status)));
    goto cleanup;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    rc = px_errorf(err, PX_ERUN,
                   "%s: the engine exited with status %d after t = %.6g s (%s); hint: %s", m->name,
                   WEXITSTATUS(status), tlast, m->exit_why, m->exit_hint);
    goto cleanup;
  }
  if (sh->rc) {
    *err = sh->err;
    rc = sh->rc;
    goto cleanup;
  }
  for (size_t i = 0; i < rows && !rc; i++)
    rc = trace_append(out, sh->data + i * TR_NCOL);
  if (rc) px_errorf(err, PX_ERUN, "%s: out of memory for %zu rows", m->name, rows);
  *st = sh->st;
  *eq = sh->eq;
cleanup:
  run_child_release(ch);
  return rc;
}

/* ---------------------------------------------------------------- both models */

/* A run allocates and frees many arrays of a few hundred kB (traces, the comparison's FFT
 * buffers). glibc serves each from a fresh mmap and unmaps it on free, so every page is
 * faulted in and zeroed again, which on this kind of virtual machine cost the comparison about
 * two thirds of its time (docs/performance.md). Keeping them in the heap avoids that. */
static void keep_large_allocations(void) {
#ifdef __GLIBC__
  static int done;
  if (done) return;
  done = 1;
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

int run_begin(const cfg_config *c, run_result *r, px_err *err) {
  keep_large_allocations();
  memset(r, 0, sizeof *r);
  r->cfg = *c;
  trace_init(&r->analytic);
  trace_init(&r->ode);
  cmp_result_init(&r->cmp);
  run_stats_init(&r->st_analytic);
  run_stats_init(&r->st_ode);
  double t0 = px_now();
  int rc = run_settle(&r->cfg, &r->tr, &r->eq, err);
  if (!rc) rc = analytic_modes_compute(&r->cfg.station, &r->eq, &r->modes, err);
  if (!rc) run_warn_modes(stderr, &r->cfg, &r->modes);
  r->t_settle_s = px_now() - t0;
  if (rc) return rc;
  r->t_begin = px_now();
  r->engine = &model_ode_ops; /* the one engine beside the reference, for now */
  return run_model_start(r->engine, &r->cfg, &r->tr, &r->ode_child, err);
}

static int collect(run_result *r, int killit, px_err *err) {
  if (!r->ode_child.shared) return PX_OK;
  if (killit && !r->ode_reaped) kill(r->ode_child.pid, SIGKILL);
  model_eq eq;
  int rc = run_model_finish(r->engine, &r->ode_child, r->ode_reaped ? &r->ode_status : NULL,
                            &r->ode, &r->st_ode, &eq, err);
  if (!rc && eq.detail_size == sizeof r->meq) memcpy(&r->meq, eq.detail.bytes, sizeof r->meq);
  return rc;
}

int run_ode_done(run_result *r) {
  if (!r->ode_child.shared || r->ode_reaped) return 1;
  int status = 0;
  pid_t p = waitpid(r->ode_child.pid, &status, WNOHANG);
  if (p == 0 || (p < 0 && errno == EINTR)) return 0;
  if (p < 0) return 1; /* lost: run_finish's wait reports it */
  r->ode_reaped = 1;
  r->ode_status = status;
  r->t_ode_end = px_now();
  return 1;
}

int run_analytic(run_result *r, px_err *err) {
  double x0[4] = {r->eq.theta, r->eq.phi, 0.0, 0.0};
  double t0 = px_now();
  run_progress pr;
  trace_sink sink =
      run_progress_sink(&pr, trace_sink_memory(&r->analytic), "analytic", r->cfg.run.duration_s);
  int rc = analytic_simulate(&r->cfg, &r->tr, x0, sink, &r->st_analytic, err);
  r->t_analytic_s = px_now() - t0;
  if (rc) {
    px_err ignore;
    collect(r, 1, &ignore);
  }
  return rc;
}

int run_finish(run_result *r, px_err *err) {
  const cfg_config *c = &r->cfg;
  cmp_table ta, to;
  cmp_table_init(&ta);
  cmp_table_init(&to);
  if (run_progress_enabled() && r->ode_child.shared) { /* the engine's progress while waited for */
    run_progress pr;
    run_progress_sink(&pr, (trace_sink){0}, r->engine->name, c->run.duration_s);
    pr.t0 = pr.last = r->t_begin; /* the engine's time so far counts from its start */
    while (!run_ode_done(r)) {
      run_progress_note(&pr, (double)run_model_rows(&r->ode_child) / c->run.output_hz);
      usleep(200000);
    }
  }
  int reaped = r->ode_reaped;
  int rc = collect(r, 0, err);
  r->t_ode_s = (reaped ? r->t_ode_end : px_now()) - r->t_begin;
  if (rc) goto cleanup;

  double t0 = px_now();
  rc = cmp_table_from_trace(&r->analytic, "analytic", &ta, err);
  if (!rc) rc = cmp_table_from_trace(&r->ode, "ode", &to, err);
  if (rc) goto cleanup;
  cmp_options o;
  cmp_options_init(&o, &c->compare);
  o.arm_alpha_rad = c->station.alpha; /* for "the arm past the horizontal" at a divergence */
  run_noise_floors(c, &r->modes, &o); /* the models' noise (docs/compare.md, the noise floor) */
  rc = cmp_compare(&ta, &to, &o, &r->cmp, err);
  r->t_compare_s = px_now() - t0;
  if (rc == PX_OK || rc == PX_FAIL) r->verdict = rc;
  if (rc == PX_OK || rc == PX_FAIL) rc = run_ride_evaluate(r, err) ? PX_ERUN : r->verdict;
cleanup:
  cmp_table_free(&ta);
  cmp_table_free(&to);
  return rc;
}

int run_end(run_result *r, px_err *err) {
  int rc = run_analytic(r, err);
  return rc ? rc : run_finish(r, err);
}

int run_both(const cfg_config *c, run_result *r, px_err *err) {
  int rc = run_begin(c, r, err);
  return rc ? rc : run_end(r, err);
}

void run_free(run_result *r) {
  px_err ignore;
  collect(r, 1, &ignore);
  terrain_free(&r->tr);
  trace_free(&r->analytic);
  trace_free(&r->ode);
  cmp_result_free(&r->cmp);
}
