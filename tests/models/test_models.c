/* The registry and the built-in engine tables.
 *
 * Lookups and iteration: the two built-in engines, in order, by name; model_register's
 * refusals (version, name, duplicates, missing operations) and an accepted table found by
 * name. The tables wrap, and change nothing: the analytic table's settle and simulate give
 * bit for bit what analytic_equilibrium_solve and analytic_simulate give called directly, the
 * ODE table's what mbd_simulate gives (rows, steps, settlement). Oracle: the engines' own
 * public functions, over 0.3 s of paper-knm. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "analytic.h"
#include "mbd.h"
#include "models.h"
#include "mujoco.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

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

static void test_builtin(void **state) {
  (void)state;
  assert_true(model_count() >= 3);
  assert_string_equal(model_at(0)->name, "analytic");
  assert_string_equal(model_at(1)->name, "ode");
  assert_ptr_equal(model_find("analytic"), &model_analytic_ops);
  assert_ptr_equal(model_find("ode"), &model_ode_ops);
  assert_string_equal(model_at(2)->name, "mujoco");
  assert_ptr_equal(model_find("mujoco"), &model_mujoco_ops);
  assert_null(model_find("adams"));
  assert_null(model_find(""));
  assert_null(model_find(NULL));
  assert_null(model_at(model_count()));
  for (size_t i = 0; i < model_count(); i++) {
    const model_ops *m = model_at(i);
    assert_int_equal(m->version, 4);
    assert_true(strlen(m->summary) > 5);
    const char *v = m->engine_version(); /* "7.1.1", "0.16.2": digits and dots */
    assert_true(v[0] >= '0' && v[0] <= '9' && strchr(v, '.'));
  }
  char buf[64];
  assert_string_equal(model_names(buf, sizeof buf, ", "), "analytic, ode, mujoco");
  assert_string_equal(model_names(buf, 6, "|"), "analy");
}

/* the version-2 operations for the reports: the built-in tables' words and fields */
static void test_report_ops(void **state) {
  (void)state;
  cfg_config c;
  px_err err = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &err), PX_OK);
  c.analytic.integrator = CFG_INT_CVODE_BDF;
  assert_string_equal(model_analytic_ops.method(&c), "cvode-bdf");
  assert_string_equal(model_ode_ops.method(&c), "world");
  char buf[128], res[128];
  model_ode_ops.settings(&c, buf, sizeof buf);
  assert_string_equal(buf, "world, adaptive step 1e-07 to 0.0001 s, tol 10 rad/s^2");
  c.mbd.step = CFG_MBD_FIXED;
  c.mbd.step_s = 5e-5;
  model_ode_ops.settings(&c, buf, sizeof buf);
  assert_string_equal(buf, "world, step 5e-05 s");
  assert_string_equal(model_analytic_ops.library, "SUNDIALS");
  assert_string_equal(model_ode_ops.library, "ODE");
  /* an analytic record of known values, its fields in `pitchx equilibrium`'s order */
  analytic_equilibrium ae = {0};
  ae.theta = 0.5;
  ae.iterations = 7;
  ae.stable = 1;
  snprintf(ae.note, sizeof ae.note, "a note");
  model_eq eq = {0};
  eq.detail_size = sizeof ae;
  memcpy(eq.detail.bytes, &ae, sizeof ae);
  model_field f[MODEL_FIELD_MAX];
  int n = model_analytic_ops.eq_fields(&eq, f, MODEL_FIELD_MAX);
  assert_int_equal(n, 11);
  assert_string_equal(f[0].key, "Y0_m");
  assert_string_equal(f[2].key, "theta_deg");
  assert_true(fabs(f[2].x - 28.64788975654116) < 1e-12); /* 0.5 rad in degrees */
  assert_string_equal(f[7].key, "iterations");
  assert_int_equal(f[7].kind, MODEL_FIELD_INT);
  assert_int_equal(f[7].i, 7);
  assert_int_equal(f[8].kind, MODEL_FIELD_BOOL);
  assert_string_equal(f[10].s, "a note");
  model_analytic_ops.eq_words(&eq, buf, res, sizeof buf);
  assert_string_equal(buf, "KINSOL");
  /* an ODE record read as an analytic one is refused (its size differs) */
  mbd_equilibrium me = {0};
  me.steps = 42;
  eq.detail_size = sizeof me;
  memcpy(eq.detail.bytes, &me, sizeof me);
  assert_int_equal(model_analytic_ops.eq_fields(&eq, f, MODEL_FIELD_MAX), 0);
  n = model_ode_ops.eq_fields(&eq, f, MODEL_FIELD_MAX);
  assert_int_equal(n, 7);
  assert_string_equal(f[5].key, "settle_steps");
  assert_int_equal(f[5].i, 42);
  /* MuJoCo's table: its integrator and step, its library, its own record */
  assert_string_equal(model_mujoco_ops.method(&c), "rk4");
  model_mujoco_ops.settings(&c, buf, sizeof buf);
  assert_string_equal(buf, "rk4, step 0.001 s, split at terrain kinks");
  /* the cost guard's MuJoCo steps: 60 s of settling at most and the 30 s run at 1 ms, plus one
     per 0.05 m sample the apg course passes at 20 km/h in 30 s (3333.3) with the split */
  model_cost mc;
  model_mujoco_ops.cost(&c, &mc);
  assert_true(fabs(mc.steps - (90000.0 + 30.0 * (20.0 / 3.6) / 0.05)) < 1e-6);
  c.mujoco.kinks = CFG_MJ_KINKS_STRADDLE;
  model_mujoco_ops.cost(&c, &mc);
  assert_true(fabs(mc.steps - 90000.0) < 1e-6);
  c.mujoco.kinks = CFG_MJ_KINKS_SPLIT;
  c.mujoco.integrator = CFG_MJ_EULER;
  c.mujoco.step_s = 2.5e-4;
  assert_string_equal(model_mujoco_ops.method(&c), "euler");
  model_mujoco_ops.settings(&c, buf, sizeof buf);
  assert_string_equal(buf, "euler, step 0.00025 s, split at terrain kinks");
  c.mujoco.kinks = CFG_MJ_KINKS_STRADDLE;
  model_mujoco_ops.settings(&c, buf, sizeof buf);
  assert_string_equal(buf, "euler, step 0.00025 s");
  assert_string_equal(model_mujoco_ops.library, "MuJoCo");
  assert_int_equal(model_mujoco_ops.eq_fields(&eq, f, MODEL_FIELD_MAX), 0); /* ODE's record */
  mujoco_equilibrium je = {0};
  je.phi = 1.0;
  je.residual_Nm = 2e-13;
  je.relax_steps = 1234;
  je.newton_its = 3;
  je.omega2_hi_s2 = 900.0;
  eq.detail_size = sizeof je;
  memcpy(eq.detail.bytes, &je, sizeof je);
  n = model_mujoco_ops.eq_fields(&eq, f, MODEL_FIELD_MAX);
  assert_int_equal(n, 14);
  assert_string_equal(f[4].key, "phi_deg");
  assert_true(fabs(f[4].x - 57.29577951308232) < 1e-12); /* 1 rad in degrees */
  assert_string_equal(f[5].key, "residual_Nm");
  assert_true(f[5].x == 2e-13);
  assert_string_equal(f[7].key, "relax_steps");
  assert_int_equal(f[7].kind, MODEL_FIELD_INT);
  assert_int_equal(f[7].i, 1234);
  assert_string_equal(f[10].key, "newton_iterations");
  assert_int_equal(f[10].i, 3);
  assert_string_equal(f[13].key, "omega2_hi_s2");
  assert_true(f[13].x == 900.0);
  model_mujoco_ops.eq_words(&eq, buf, res, sizeof buf);
  assert_string_equal(buf, "relaxation + Newton");
  assert_string_equal(res, "residual 2e-13 N m");
}

static int no_create(const cfg_config *c, const terrain *tr, void **out, px_err *err) {
  (void)c, (void)tr, (void)err;
  *out = NULL;
  return PX_ERUN;
}

static void test_register(void **state) {
  (void)state;
  px_err err = {0};
  static model_ops t; /* the registry keeps the pointer */
  t = model_analytic_ops;
  t.name = "twin";
  t.version = 0;
  assert_int_equal(model_register(&t, &err), PX_EINPUT);
  assert_non_null(strstr(err.msg, "version: read 0; accepted: 1 to 4"));
  t.version = 5; /* a table of a newer interface than this build's */
  assert_int_equal(model_register(&t, &err), PX_EINPUT);
  t.version = 1; /* a version-1 table: its version-2 fields are never read */
  assert_null(MODEL_OP2(&t, method));
  assert_null(MODEL_OP2(&t, eq_fields));
  assert_null(MODEL_OP2(&t, library));
  t.version = 2; /* a version-2 table: its version-3 field (linear_modes) is never read */
  assert_ptr_equal(MODEL_OP2(&t, method), model_analytic_ops.method);
  assert_non_null(t.linear_modes);
  assert_null(MODEL_OP3(&t, linear_modes));
  t.version = 3;
  assert_ptr_equal(MODEL_OP3(&t, linear_modes), model_analytic_ops.linear_modes);
  t.version = 2;
  static model_ops o; /* a version-2 table: its version-3 knob is never read */
  o = model_ode_ops;
  o.version = 2;
  assert_null(MODEL_OP3(&o, knob));
  o.version = 3;
  assert_ptr_equal(MODEL_OP3(&o, knob), model_ode_ops.knob);
  t.name = "Twin Model";
  assert_int_equal(model_register(&t, &err), PX_EINPUT);
  assert_non_null(strstr(err.msg, "name: read 'Twin Model'"));
  t.name = "ode";
  assert_int_equal(model_register(&t, &err), PX_EINPUT);
  assert_non_null(strstr(err.msg, "not yet registered"));
  t.name = "twin";
  t.settle = NULL;
  assert_int_equal(model_register(&t, &err), PX_EINPUT);
  assert_null(model_find("twin"));
  size_t n = model_count();
  t = model_analytic_ops;
  t.name = "twin";
  t.create = no_create;
  assert_int_equal(model_register(&t, &err), PX_OK);
  assert_int_equal(model_count(), n + 1);
  assert_ptr_equal(model_at(n), &t); /* the pointer as given */
  assert_ptr_equal(model_find("twin"), &t);
}

/* both traces' rows, bit for bit */
static void assert_same_rows(const trace *a, const trace *b) {
  assert_int_equal(a->n, b->n);
  for (int k = 0; k < TR_NCOL; k++)
    assert_memory_equal(a->col[k], b->col[k], a->n * sizeof(double));
}

static void run_ops(const model_ops *ops, const cfg_config *c, trace *out, model_eq *eq,
                    run_stats *st) {
  px_err err = {0};
  void *m = NULL;
  int rc = ops->create(c, &road, &m, &err);
  if (!rc) rc = ops->settle(m, eq, &err);
  if (!rc) rc = ops->simulate(m, trace_sink_memory(out), st, &err);
  ops->free(m);
  if (rc) fail_msg("%s: %s", ops->name, err.msg);
}

static void test_analytic_table(void **state) {
  (void)state;
  px_err err = {0};
  double Y0;
  terrain_eval(&road, 0.0, &Y0, NULL, NULL);
  analytic_equilibrium eq;
  assert_int_equal(analytic_equilibrium_solve(&cfg.vehicle, Y0, &eq, &err), PX_OK);
  double x0[4] = {eq.theta, eq.phi, 0.0, 0.0};
  trace direct, viaops;
  trace_init(&direct);
  trace_init(&viaops);
  run_stats st0, st1;
  run_stats_init(&st0);
  assert_int_equal(analytic_simulate(&cfg, &road, x0, trace_sink_memory(&direct), &st0, &err),
                   PX_OK);
  model_eq meq;
  run_ops(&model_analytic_ops, &cfg, &viaops, &meq, &st1);
  assert_true(meq.theta == eq.theta && meq.phi == eq.phi && meq.residual == eq.residual_Nm);
  assert_string_equal(meq.residual_unit, "N m");
  assert_int_equal(meq.detail_size, sizeof eq);
  assert_memory_equal(meq.detail.bytes, &eq, sizeof eq);
  assert_int_equal(direct.n, 301); /* 0.3 s at 1 kHz, both ends */
  assert_same_rows(&direct, &viaops);
  assert_int_equal(st0.steps, st1.steps);
  assert_int_equal(st0.rhs_evals, st1.rhs_evals);
  trace_free(&direct);
  trace_free(&viaops);
}

/* the analytic table's linear_modes: what analytic_modes_compute gives about the same
   settlement, field for field; the ODE and MuJoCo tables give none */
static void test_analytic_modes(void **state) {
  (void)state;
  px_err err = {0};
  double Y0;
  terrain_eval(&road, 0.0, &Y0, NULL, NULL);
  analytic_equilibrium eq;
  analytic_modes md;
  assert_int_equal(analytic_equilibrium_solve(&cfg.vehicle, Y0, &eq, &err), PX_OK);
  assert_int_equal(analytic_modes_compute(&cfg.vehicle, &eq, &md, &err), PX_OK);
  void *m = NULL;
  model_eq meq;
  model_modes mm;
  assert_int_equal(model_analytic_ops.create(&cfg, &road, &m, &err), PX_OK);
  assert_int_equal(model_analytic_ops.linear_modes(m, &mm, &err), PX_ERUN); /* not settled */
  assert_int_equal(model_analytic_ops.settle(m, &meq, &err), PX_OK);
  assert_int_equal(MODEL_OP3(&model_analytic_ops, linear_modes)(m, &mm, &err), PX_OK);
  model_analytic_ops.free(m);
  assert_int_equal(mm.n, 2); /* the paper's station: two oscillatory modes */
  assert_int_equal(mm.n, md.n);
  assert_int_equal(mm.stable, md.stable);
  for (int i = 0; i < md.n; i++) {
    assert_int_equal(mm.mode[i].oscillatory, md.mode[i].oscillatory);
    assert_true(mm.mode[i].re == md.mode[i].re && mm.mode[i].im == md.mode[i].im);
    assert_true(mm.mode[i].fn_hz == md.mode[i].fn_hz && mm.mode[i].zeta == md.mode[i].zeta);
    assert_true(mm.mode[i].fd_hz == md.mode[i].fd_hz && mm.mode[i].tau_s == md.mode[i].tau_s);
    assert_true(mm.mode[i].shape[0] == md.mode[i].shape[0]);
    assert_true(mm.mode[i].shape[1] == md.mode[i].shape[1]);
  }
  assert_null(MODEL_OP3(&model_ode_ops, linear_modes));
  assert_null(MODEL_OP3(&model_mujoco_ops, linear_modes));
}

static void test_ode_table(void **state) {
  (void)state;
  px_err err = {0};
  trace direct, viaops;
  trace_init(&direct);
  trace_init(&viaops);
  run_stats st0, st1;
  mbd_equilibrium eq;
  assert_int_equal(mbd_simulate(&cfg, &road, trace_sink_memory(&direct), &st0, &eq, &err), PX_OK);
  model_eq meq;
  run_ops(&model_ode_ops, &cfg, &viaops, &meq, &st1);
  assert_true(meq.theta == eq.theta && meq.phi == eq.phi && meq.residual == eq.residual_rad);
  assert_int_equal(meq.detail_size, sizeof eq);
  assert_memory_equal(meq.detail.bytes, &eq, sizeof eq);
  assert_int_equal(direct.n, 301);
  assert_same_rows(&direct, &viaops);
  assert_int_equal(st0.steps, st1.steps);
  assert_int_equal(st1.rhs_evals, -1); /* an engine: nothing adaptive to count */
  assert_true(st0.settle_s == st1.settle_s && st1.settle_s > 0);
  assert_true(st1.wall_s > 0);
  trace_free(&direct);
  trace_free(&viaops);

  /* the grid is checked before any work, as mbd_simulate does */
  cfg_config bad = cfg;
  bad.mbd.step = CFG_MBD_FIXED;
  bad.mbd.step_s = 3e-4; /* no whole fraction of 1 ms */
  void *m = (void *)&bad;
  assert_int_equal(model_ode_ops.create(&bad, &road, &m, &err), PX_EINPUT);
  assert_null(m);
  assert_non_null(strstr(err.msg, "step_s: read 0.00029999999999999997"));
}

static void test_mujoco_table(void **state) {
  (void)state;
  px_err err = {0};
  trace direct, viaops;
  trace_init(&direct);
  trace_init(&viaops);
  run_stats st0, st1;
  run_stats_init(&st0);
  mujoco_equilibrium eq;
  mujoco_station *s = NULL;
  assert_int_equal(mujoco_create(&cfg, &road, &s, &err), PX_OK);
  assert_int_equal(mujoco_settle(s, &eq, &err), PX_OK);
  assert_int_equal(mujoco_run(s, &cfg, trace_sink_memory(&direct), &st0, &err), PX_OK);
  mujoco_free(s);
  model_eq meq;
  run_ops(&model_mujoco_ops, &cfg, &viaops, &meq, &st1);
  assert_true(meq.theta == eq.theta && meq.phi == eq.phi && meq.residual == eq.residual_Nm);
  assert_string_equal(meq.residual_unit, "N m");
  assert_int_equal(meq.detail_size, sizeof eq);
  assert_memory_equal(meq.detail.bytes, &eq, sizeof eq);
  assert_int_equal(direct.n, 301);
  assert_same_rows(&direct, &viaops);
  assert_int_equal(st0.steps, st1.steps);
  assert_int_equal(st1.steps, 300); /* 1 ms steps, the last row a forward pass only */
  assert_int_equal(st1.rhs_evals, -1);
  assert_true(st1.settle_s == eq.settle_s && st1.settle_s > 0);
  trace_free(&direct);
  trace_free(&viaops);

  /* the grid is checked before any work */
  cfg_config bad = cfg;
  bad.mujoco.step_s = 3e-4; /* no whole fraction of 1 ms */
  void *m = (void *)&bad;
  assert_int_equal(model_mujoco_ops.create(&bad, &road, &m, &err), PX_EINPUT);
  assert_null(m);
  assert_non_null(strstr(err.msg, "[mujoco] step_s: read 0.00029999999999999997"));
}

/* A vehicle of two stations, filled by hand (no config file can give one yet): every built-in
 * engine refuses it with one line naming the count, at create or at settle, rather than run
 * station 0 alone */
static void test_one_station_only(void **state) {
  (void)state;
  cfg_config two = cfg;
  two.vehicle.nstation = 2;
  two.vehicle.station[1] = two.vehicle.station[0];
  two.vehicle.station[1].L = 1.5;
  const char *names[] = {"analytic", "ode", "mujoco"};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
    const model_ops *ops = model_find(names[i]);
    assert_non_null(ops);
    px_err err = {0};
    void *m = NULL;
    model_eq eq;
    int rc = ops->create(&two, &road, &m, &err);
    if (rc == PX_OK) rc = ops->settle(m, &eq, &err);
    if (m) ops->free(m);
    assert_int_equal(rc, PX_EINPUT);
    if (!strstr(err.msg, "vehicle: read 2 stations; accepted: 1"))
      fail_msg("%s: %s", names[i], err.msg);
    assert_null(strchr(err.msg, '\n'));
  }
}

/* A crane payload filled by hand (issue 22; a config file's [payload] is refused at load while
 * no engine simulates it): no built-in engine runs without it. Each refuses it with one line
 * naming the load, at create or at settle, before any work, and, where settling is reached,
 * at simulate too (the analytic integrators hold the paper's two degrees of freedom). */
static void test_payload_refused(void **state) {
  (void)state;
  cfg_config p = cfg;
  p.vehicle.nload = 1;
  p.vehicle.load[0] = (cfg_ext_load){.kind = CFG_LOAD_CRANE_PAYLOAD, .x_m = 2.0, .z_m = 1.5};
  p.vehicle.load[0].u.crane.mass_kg = 500.0;
  p.vehicle.load[0].u.crane.cable_m = 2.0;
  p.vehicle.load[0].u.crane.damping_Nms = 50.0;
  const char *names[] = {"analytic", "ode", "mujoco"};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
    const model_ops *ops = model_find(names[i]);
    assert_non_null(ops);
    px_err err = {0};
    void *m = NULL;
    model_eq eq;
    int rc = ops->create(&p, &road, &m, &err);
    if (rc == PX_OK) rc = ops->settle(m, &eq, &err);
    if (m) ops->free(m);
    assert_int_equal(rc, PX_EINPUT);
    if (!strstr(err.msg, "vehicle load 1: read a crane payload ([payload]); accepted: no "
                         "external load"))
      fail_msg("%s: %s", names[i], err.msg);
    assert_null(strchr(err.msg, '\n'));
  }
}

/* every built-in engine builds the hydro-gas strut (model_check_all passes it); an engine whose
 * check refuses it stops model_check_all before any work, with its own line */
static int refuses_strut(const cfg_config *c, px_err *err) {
  return c->vehicle.station[0].element == CFG_ELEMENT_HYDROGAS
             ? px_errorf(err, PX_EINPUT, "nostrut: [station] suspension: read 'hydrogas'")
             : PX_OK;
}

static void test_strut_check(void **state) {
  (void)state;
  cfg_config c;
  px_err err = {0};
  assert_int_equal(cfg_preset("paper-hsu", &c, &err), PX_OK);
  assert_int_equal(model_check_all(&c, &err), PX_OK);
  static model_ops t;
  t = model_analytic_ops;
  t.name = "nostrut";
  t.check = refuses_strut;
  assert_int_equal(model_register(&t, &err), PX_OK);
  assert_int_equal(model_check_all(&c, &err), PX_EINPUT);
  assert_string_equal(err.msg, "nostrut: [station] suspension: read 'hydrogas'");
  assert_int_equal(cfg_preset("paper-knm", &c, &err), PX_OK);
  assert_int_equal(model_check_all(&c, &err), PX_OK);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_payload_refused),  cmocka_unit_test(test_builtin),
      cmocka_unit_test(test_register),         cmocka_unit_test(test_report_ops),
      cmocka_unit_test(test_analytic_table),   cmocka_unit_test(test_ode_table),
      cmocka_unit_test(test_mujoco_table),     cmocka_unit_test(test_analytic_modes),
      cmocka_unit_test(test_one_station_only), cmocka_unit_test(test_strut_check),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
