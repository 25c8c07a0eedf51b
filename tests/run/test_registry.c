/* A model registered from outside runs everywhere the registry reaches, through the generic
 * engine child.
 *
 * The analytic model under a second name, "analytic-rk4", whose create forces the rk4
 * integrator: registered here through model_register, found by model_find (the lookup of
 * `pitchx simulate --model`) and listed by model_names (its "accepted:" list), then run in the
 * forked child of run_model_start/run_model_finish. Oracle: the analytic model run in this
 * process with [analytic] integrator = rk4 (run_settle, analytic_simulate): the same rows bit
 * for bit, the same settlement, 300 steps of 1 ms over 0.3 s (rk4 takes exactly max_step_s),
 * and rows that differ from the default integrator's (so the second name did change the run).
 * The ODE table in the same child gives what mbd_simulate gives; a model that fails, exits or
 * aborts in the child is reported under its own name. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static cfg_config cfg;
static terrain road;

static int setup(void **state) {
  (void)state;
  px_err err = {0};
  if (cfg_preset("paper-knm", &cfg, &err)) return -1;
  cfg.run.duration_s = 0.3;
  return terrain_build(&cfg.terrain, cfg.run.duration_s, &road, &err);
}

static int teardown(void **state) {
  (void)state;
  terrain_free(&road);
  return 0;
}

/* ---------------------------------------------------------------- the test's models */

static int rk4_create(const cfg_config *c, const terrain *tr, void **out, px_err *err) {
  cfg_config k = *c;
  k.analytic.integrator = CFG_INT_RK4;
  return model_analytic_ops.create(&k, tr, out, err);
}

static int bad_create(const cfg_config *c, const terrain *tr, void **out, px_err *err) {
  (void)c, (void)tr;
  *out = NULL;
  return px_errorf(err, PX_EINPUT, "broken: [broken] key: read 1; accepted: 2");
}

static int exit_simulate(void *m, trace_sink sink, run_stats *st, px_err *err) {
  (void)m, (void)sink, (void)st, (void)err;
  _exit(5);
}

static int abort_simulate(void *m, trace_sink sink, run_stats *st, px_err *err) {
  (void)m, (void)sink, (void)st, (void)err;
  abort();
}

static model_ops rk4_ops, bad_ops, exit_ops, abort_ops;

static void register_all(void) {
  static int done;
  if (done) return;
  done = 1;
  px_err err = {0};
  rk4_ops = model_analytic_ops;
  rk4_ops.name = "analytic-rk4";
  rk4_ops.summary = "the paper's equations, fixed-step RK4";
  rk4_ops.create = rk4_create;
  bad_ops = model_analytic_ops;
  bad_ops.name = "broken";
  bad_ops.create = bad_create;
  exit_ops = model_analytic_ops;
  exit_ops.name = "exits";
  exit_ops.exit_why = "its own exit";
  exit_ops.exit_hint = "do not exit";
  exit_ops.simulate = exit_simulate;
  abort_ops = model_analytic_ops;
  abort_ops.name = "aborts";
  abort_ops.simulate = abort_simulate;
  const model_ops *all[] = {&rk4_ops, &bad_ops, &exit_ops, &abort_ops};
  for (int i = 0; i < 4; i++)
    if (model_register(all[i], &err)) fail_msg("%s", err.msg);
}

/* the model m through the generic child: its rows, statistics, settlement, status */
static int run_child_model(const model_ops *m, trace *out, run_stats *st, model_eq *eq,
                           px_err *err) {
  run_child ch;
  int rc = run_model_start(m, &cfg, &road, &ch, err);
  return rc ? rc : run_model_finish(m, &ch, NULL, out, st, eq, err);
}

static void assert_same_rows(const trace *a, const trace *b) {
  assert_int_equal(a->n, b->n);
  for (int k = 0; k < TR_NCOL; k++)
    assert_memory_equal(a->col[k], b->col[k], a->n * sizeof(double));
}

/* ---------------------------------------------------------------- the tests */

static void test_lookup(void **state) {
  (void)state;
  register_all();
  assert_ptr_equal(model_find("analytic-rk4"), &rk4_ops);
  char list[256];
  assert_string_equal(model_names(list, sizeof list, ", "),
                      "analytic, ode, mujoco, analytic-rk4, broken, exits, aborts");
}

static void test_rk4_in_the_child(void **state) {
  (void)state;
  register_all();
  px_err err = {0};
  /* in process, the analytic model with integrator = rk4 */
  cfg_config k = cfg;
  k.analytic.integrator = CFG_INT_RK4;
  analytic_equilibrium eq;
  terrain tr = {0};
  assert_int_equal(run_settle(&k, &tr, &eq, &err), PX_OK);
  double x0[4] = {eq.theta, eq.phi, 0.0, 0.0};
  trace direct, child, dflt;
  trace_init(&direct);
  trace_init(&child);
  trace_init(&dflt);
  run_stats st0, st1, st2;
  run_stats_init(&st0);
  assert_int_equal(analytic_simulate(&k, &tr, x0, trace_sink_memory(&direct), &st0, &err), PX_OK);
  terrain_free(&tr);

  /* the registered name, found as simulate finds it, in the generic child */
  model_eq meq;
  const model_ops *m = model_find("analytic-rk4");
  assert_non_null(m);
  if (run_child_model(m, &child, &st1, &meq, &err)) fail_msg("%s", err.msg);
  assert_int_equal(direct.n, 301);
  assert_same_rows(&direct, &child);
  assert_true(meq.theta == eq.theta && meq.phi == eq.phi);
  assert_int_equal(st1.steps, 300); /* 0.3 s of 1 ms steps */
  assert_int_equal(st1.steps, st0.steps);

  /* the default integrator differs: the second name ran rk4 */
  if (run_child_model(&model_analytic_ops, &dflt, &st2, &meq, &err)) fail_msg("%s", err.msg);
  assert_int_equal(dflt.n, 301);
  assert_memory_not_equal(dflt.col[TR_THETA], child.col[TR_THETA], 301 * sizeof(double));
  assert_true(st2.steps != 300);
  trace_free(&direct);
  trace_free(&child);
  trace_free(&dflt);
}

static void test_ode_in_the_child(void **state) {
  (void)state;
  px_err err = {0};
  trace direct, child;
  trace_init(&direct);
  trace_init(&child);
  run_stats st0, st1;
  mbd_equilibrium eq;
  assert_int_equal(mbd_simulate(&cfg, &road, trace_sink_memory(&direct), &st0, &eq, &err), PX_OK);
  model_eq meq;
  if (run_child_model(&model_ode_ops, &child, &st1, &meq, &err)) fail_msg("%s", err.msg);
  assert_same_rows(&direct, &child);
  assert_int_equal(st0.steps, st1.steps);
  assert_int_equal(meq.detail_size, sizeof eq);
  assert_memory_equal(meq.detail.bytes, &eq, sizeof eq);
  trace_free(&direct);
  trace_free(&child);
}

static void test_failures_named(void **state) {
  (void)state;
  register_all();
  px_err err = {0};
  trace t;
  trace_init(&t);
  run_stats st;
  model_eq eq;
  assert_int_equal(run_child_model(model_find("broken"), &t, &st, &eq, &err), PX_EINPUT);
  assert_string_equal(err.msg, "broken: [broken] key: read 1; accepted: 2");
  assert_int_equal(run_child_model(model_find("exits"), &t, &st, &eq, &err), PX_ERUN);
  assert_string_equal(err.msg, "exits: the engine exited with status 5 after t = 0 s (its own "
                               "exit); hint: do not exit");
  assert_int_equal(run_child_model(model_find("aborts"), &t, &st, &eq, &err), PX_ERUN);
  assert_non_null(strstr(err.msg, "aborts: the engine process died of signal 6"));
  assert_int_equal(t.n, 0);
  trace_free(&t);
}

/* the cost guard takes each table's own estimate: paper-knm over 0.3 s, by hand:
   ODE (30 s settle_max_s + 0.3 s) / 1e-4 s (the default largest step), MuJoCo (60 s + 0.3 s) /
   1e-3 s + the 33.3 samples of 0.05 m the apg course passes in 0.3 s at 20 km/h, analytic
   max(0.3 s / 1e-3 s, 301 rows); a table without cost (or of version 1) the largest */
static void test_guard_costs(void **state) {
  (void)state;
  static run_estimate e;
  run_guard_estimate(&cfg, RUN_GUARD_RUN, &e);
  size_t n = model_count() < RUN_MODEL_MAX ? model_count() : RUN_MODEL_MAX;
  assert_int_equal(e.nmodel, n);
  int seen = 0;
  for (size_t i = 0; i < e.nmodel; i++) {
    const char *name = e.model[i]->name;
    double want = !strcmp(name, "ode")        ? 303000.0
                  : !strcmp(name, "mujoco")   ? 60300.0 + 0.3 * (20.0 / 3.6) / 0.05
                  : !strcmp(name, "analytic") ? 301.0
                                              : -1.0;
    if (want < 0) continue;
    seen++;
    if (!(fabs(e.cost[i].steps - want) <= 1e-9 * want))
      fail_msg("%s: %g steps, expected %g", name, e.cost[i].steps, want);
  }
  assert_int_equal(seen, 3);
  static model_ops t;
  t = model_analytic_ops;
  t.name = "nocost";
  t.cost = NULL;
  run_guard_estimate_model(&cfg, &t, &e);
  assert_int_equal(e.nmodel, 1);
  assert_true(fabs(e.cost[0].steps - 303000.0) <= 1e-9 * 303000.0);
  assert_non_null(strstr(e.cost[0].what, "gives no cost"));
  t = model_analytic_ops;
  t.version = 1; /* MODEL_OP2: its cost is not read */
  run_guard_estimate_model(&cfg, &t, &e);
  assert_true(fabs(e.cost[0].steps - 303000.0) <= 1e-9 * 303000.0);
  run_guard_estimate_model(&cfg, &model_analytic_ops, &e);
  assert_true(fabs(e.cost[0].steps - 301.0) <= 1e-9);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_lookup),           cmocka_unit_test(test_guard_costs),
      cmocka_unit_test(test_rk4_in_the_child), cmocka_unit_test(test_ode_in_the_child),
      cmocka_unit_test(test_failures_named),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
