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

/* the reference's instance (run in this process) and every engine's process */
static int start_models(run_result *r, px_err *err) {
  const model_ops *ref = r->model[0].ops;
  int rc = ref->create(&r->cfg, &r->tr, &r->ref_instance, err);
  if (!rc) rc = ref->settle(r->ref_instance, &r->model[0].eq, err);
  if (rc) return rc;
  int (*modes)(void *, model_modes *, px_err *) = MODEL_OP3(ref, linear_modes);
  r->has_modes = modes != NULL;
  if (!modes) return PX_OK; /* no modes: the reports say so, the floors are abs_floor alone */
  rc = modes(r->ref_instance, &r->modes, err);
  if (!rc) run_warn_modes(stderr, &r->cfg, &r->modes);
  return rc;
}

/* the pairs: every engine against the reference (gated), then every pair of engines */
static void make_pairs(run_result *r) {
  r->npair = 0;
  for (size_t i = 0; i < r->nmodel; i++)
    for (size_t k = i + 1; k < r->nmodel; k++)
      if (i == 0) r->pair[r->npair++] = (run_pair){.ref = 0, .test = k, .gated = 1};
  for (size_t i = 1; i < r->nmodel; i++)
    for (size_t k = i + 1; k < r->nmodel; k++)
      r->pair[r->npair++] = (run_pair){.ref = i, .test = k, .gated = 0};
  for (size_t p = 0; p < r->npair; p++)
    cmp_result_init(&r->pair[p].cmp);
}

int run_begin(const cfg_config *c, run_result *r, px_err *err) {
  keep_large_allocations();
  memset(r, 0, sizeof *r);
  r->cfg = *c;
  r->nmodel = model_count() < RUN_MODEL_MAX ? model_count() : RUN_MODEL_MAX;
  for (size_t k = 0; k < r->nmodel; k++) {
    run_model *m = &r->model[k];
    m->ops = model_at(k);
    m->child = (run_child){-1, NULL, 0};
    trace_init(&m->out);
    run_stats_init(&m->st);
  }
  make_pairs(r);
  double t0 = px_now();
  int rc = model_check_all(&r->cfg, err); /* an element an engine does not build: before work */
  if (rc) return rc;
  rc = terrain_build(&r->cfg.terrain, r->cfg.run.duration_s, &r->tr, err);
  if (!rc) rc = run_terrain_plausible(&r->cfg, &r->tr, err);
  if (!rc) rc = start_models(r, err);
  r->t_settle_s = px_now() - t0;
  if (rc) return rc;
  r->t_begin = px_now();
  for (size_t k = 1; k < r->nmodel && !rc; k++) /* all at once, beside the reference */
    rc = run_model_start(r->model[k].ops, &r->cfg, &r->tr, &r->model[k].child, err);
  return rc;
}

static int collect_one(run_model *m, int killit, px_err *err) {
  if (!m->child.shared) return PX_OK;
  if (killit && !m->reaped) kill(m->child.pid, SIGKILL);
  return run_model_finish(m->ops, &m->child, m->reaped ? &m->status : NULL, &m->out, &m->st, &m->eq,
                          err);
}

/* every engine's rows, in order; the first error wins and the rest are stopped */
static int collect(run_result *r, int killit, double t_begin, px_err *err) {
  int rc = PX_OK;
  for (size_t k = 1; k < r->nmodel; k++) {
    run_model *m = &r->model[k];
    int reaped = m->reaped, running = m->child.shared != NULL;
    px_err ignore;
    int e = collect_one(m, killit || rc, rc ? &ignore : err);
    if (running) m->t_run_s = (reaped ? m->t_end : px_now()) - t_begin;
    if (!rc) rc = e;
  }
  return rc;
}

static int engine_done(run_model *m) {
  if (!m->child.shared || m->reaped) return 1;
  int status = 0;
  pid_t p = waitpid(m->child.pid, &status, WNOHANG);
  if (p == 0 || (p < 0 && errno == EINTR)) return 0;
  if (p < 0) return 1; /* lost: run_finish's wait reports it */
  m->reaped = 1;
  m->status = status;
  m->t_end = px_now();
  return 1;
}

int run_engines_done(run_result *r) {
  int done = 1;
  for (size_t k = 1; k < r->nmodel; k++)
    done &= engine_done(&r->model[k]);
  return done;
}

static void free_reference(run_result *r) {
  if (r->nmodel && r->ref_instance) r->model[0].ops->free(r->ref_instance);
  r->ref_instance = NULL;
}

int run_reference(run_result *r, px_err *err) {
  run_model *m = &r->model[0];
  double t0 = px_now();
  run_progress pr;
  trace_sink sink =
      run_progress_sink(&pr, trace_sink_memory(&m->out), m->ops->name, r->cfg.run.duration_s);
  int rc = m->ops->simulate(r->ref_instance, sink, &m->st, err);
  free_reference(r);
  m->t_run_s = px_now() - t0;
  if (rc) {
    px_err ignore;
    collect(r, 1, r->t_begin, &ignore);
  }
  return rc;
}

/* the engines' progress while waited for */
static void wait_progress(run_result *r) {
  size_t k = 1;
  while (k < r->nmodel) {
    run_model *m = &r->model[k];
    if (!m->child.shared || engine_done(m)) {
      k++;
      continue;
    }
    run_progress pr;
    run_progress_sink(&pr, (trace_sink){0}, m->ops->name, r->cfg.run.duration_s);
    pr.t0 = pr.last = r->t_begin; /* the engine's time so far counts from its start */
    while (!engine_done(m)) {
      size_t rows = run_model_rows(&m->child); /* row k is at t = k / output_hz */
      run_progress_note(&pr, rows ? (double)(rows - 1) / r->cfg.run.output_hz : 0.0);
      usleep(200000);
    }
  }
}

/* every pair's comparison; the verdict is the gated pairs' */
static int compare_pairs(run_result *r, px_err *err) {
  const cfg_config *c = &r->cfg;
  cmp_table tab[RUN_MODEL_MAX];
  for (size_t k = 0; k < r->nmodel; k++)
    cmp_table_init(&tab[k]);
  int rc = PX_OK;
  for (size_t k = 0; k < r->nmodel && !rc; k++)
    rc = cmp_table_from_trace(&r->model[k].out, r->model[k].ops->name, &tab[k], err);
  cmp_options o;
  cmp_options_init(&o, &c->compare);
  o.arm_alpha_rad =
      c->vehicle.station[0].alpha; /* for "the arm past the horizontal" at a divergence */
  run_noise_floors(c, r->has_modes ? &r->modes : NULL,
                   &o); /* the models' noise (docs/compare.md, the noise floor) */
  int verdict = PX_OK;
  for (size_t p = 0; p < r->npair && !rc; p++) {
    run_pair *q = &r->pair[p];
    int v = cmp_compare(&tab[q->ref], &tab[q->test], &o, &q->cmp, err);
    if (v == PX_FAIL && q->gated) verdict = PX_FAIL;
    if (v != PX_OK && v != PX_FAIL) rc = v;
  }
  for (size_t k = 0; k < r->nmodel; k++)
    cmp_table_free(&tab[k]);
  if (!rc) r->verdict = verdict;
  return rc ? rc : verdict;
}

int run_finish(run_result *r, px_err *err) {
  if (run_progress_enabled()) wait_progress(r);
  int rc = collect(r, 0, r->t_begin, err);
  if (rc) return rc;
  double t0 = px_now();
  rc = compare_pairs(r, err);
  r->t_compare_s = px_now() - t0;
  if (rc == PX_OK || rc == PX_FAIL) rc = run_ride_evaluate(r, err) ? PX_ERUN : r->verdict;
  return rc;
}

int run_end(run_result *r, px_err *err) {
  int rc = run_reference(r, err);
  return rc ? rc : run_finish(r, err);
}

int run_both(const cfg_config *c, run_result *r, px_err *err) {
  int rc = run_begin(c, r, err);
  return rc ? rc : run_end(r, err);
}

void run_free(run_result *r) {
  px_err ignore;
  collect(r, 1, r->t_begin, &ignore);
  free_reference(r);
  terrain_free(&r->tr);
  for (size_t k = 0; k < r->nmodel; k++)
    trace_free(&r->model[k].out);
  for (size_t p = 0; p < r->npair; p++)
    cmp_result_free(&r->pair[p].cmp);
}
