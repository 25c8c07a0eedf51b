/* The output grid, the fused right-hand side against model.c, kink splitting, and the
 * failure paths of analytic_simulate. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

#include "integ_common.h"

/* analytic_fused_accel (integ_accel, the integrators' fused form) against analytic_accel */
static void test_fused_rhs(void **state) {
  (void)state;
  cfg_config c = preset(CFG_INT_RK4, 1e-8, 1e-10);
  srand(7);
  double worst = 0;
  for (int tire = 0; tire < 2; tire++) {
    c.vehicle.station[0].tire = (cfg_tire)tire;
    analytic_fused p;
    analytic_fused_init(&p, &c.vehicle);
    for (int i = 0; i < 2000; i++) {
      double u[5];
      for (int j = 0; j < 5; j++)
        u[j] = (double)rand() / RAND_MAX - 0.5;
      double x[4] = {0.4 * u[0], 1.5 * u[1], 4 * u[2], 40 * u[3]}, Y = 0.2 * u[4];
      double a[2], b[2];
      analytic_accel(&c.vehicle, x, x + 2, Y, a);
      analytic_fused_accel(&p, x, Y, b);
      for (int j = 0; j < 2; j++) {
        double d = fabs(a[j] - b[j]) / (1.0 + fabs(a[j]));
        if (d > worst) worst = d;
      }
      double z1;
      analytic_wheel(&c.vehicle, x, NULL, &z1);
      assert_true(fabs(z1 - analytic_fused_z1(&p, x)) < 1e-15);
    }
  }
  printf("fused q'' against analytic_accel: worst relative difference %.3g\n", worst);
  assert_true(worst < 1e-12);
}

/* N + 1 rows, t exactly k / output_hz, first row x0 (all integrators, kinks off the grid) */
static void test_grid_rows(void **state) {
  (void)state;
  terrain ter;
  bump_terrain(0.03, 0.3, 0.5, 0.0123, 5.0, &ter);
  for (int in = 0; in < CFG_INT_COUNT; in++) {
    cfg_config c = preset((cfg_integrator)in, 1e-8, 1e-10);
    c.run.duration_s = 0.3337;
    c.run.output_hz = 300.0; /* 1/300 is not a binary fraction */
    double q[2];
    equilibrium(&c.vehicle, 0.0, q);
    double x0[4] = {q[0] + 1e-3, q[1] - 2e-3, 0.01, -0.2};
    trace tr;
    run_stats st;
    px_err e = {0};
    assert_int_equal(run(&c, &ter, x0, &tr, &st, NULL, &e), PX_OK);
    long N = llround(c.run.duration_s * c.run.output_hz);
    assert_int_equal(tr.n, (size_t)N + 1);
    for (size_t k = 0; k < tr.n; k++)
      assert_true(tr.col[TR_T][k] == (double)k / 300.0);
    assert_true(tr.col[TR_THETA][0] == x0[0] && tr.col[TR_PHI][0] == x0[1]);
    assert_true(tr.col[TR_THETA_D][0] == x0[2] && tr.col[TR_PHI_D][0] == x0[3]);
    assert_int_equal(st.tire.rows, tr.n);
    assert_true(st.steps > 0 && st.rhs_evals >= st.steps && st.wall_s >= 0);
    assert_true(st.restarts > 0); /* the bump's kinks were stopped at */
    trace_free(&tr);
  }
  terrain_free(&ter);
}

/* rk4 at a coarse step over kinks that fall inside steps: splitting keeps fourth order, so
 * its error against a tight CVODE run falls by about 16 per halving */
static void test_rk4_kink_split(void **state) {
  (void)state;
  terrain ter;
  bump_terrain(0.05, 1.0, 0.5, 0.0137, 5.0, &ter); /* a sample every 2.74 ms */
  cfg_config c = preset(CFG_INT_CVODE_BDF, 1e-12, 1e-13);
  c.run.duration_s = 0.6;
  c.run.output_hz = 100.0;
  double q[2];
  equilibrium(&c.vehicle, 0.0, q);
  double x0[4] = {q[0], q[1], 0, 0};
  trace ref, a, b, nosplit;
  run_stats st;
  px_err e = {0};
  assert_int_equal(run(&c, &ter, x0, &ref, &st, NULL, &e), PX_OK);
  c.analytic.integrator = CFG_INT_RK4;
  c.analytic.max_step_s = 1e-3;
  assert_int_equal(run(&c, &ter, x0, &a, &st, NULL, &e), PX_OK);
  assert_true(st.restarts > 30);
  analytic_sim_opts o;
  analytic_sim_opts_default(&o);
  o.kink_stops = 0;
  assert_int_equal(run(&c, &ter, x0, &nosplit, &st, &o, &e), PX_OK);
  c.analytic.max_step_s = 5e-4;
  assert_int_equal(run(&c, &ter, x0, &b, &st, NULL, &e), PX_OK);
  double ea = max_abs_diff(&a, &ref, TR_PHI), eb = max_abs_diff(&b, &ref, TR_PHI);
  double en = max_abs_diff(&nosplit, &ref, TR_PHI);
  printf("rk4 over kinks: h 1 ms %.3g rad (without splitting %.3g), 0.5 ms %.3g rad: "
         "order %.2f\n",
         ea, en, eb, log2(ea / eb));
  assert_true(log2(ea / eb) > 3.5);
  assert_true(en > 2 * ea);
  trace_free(&ref);
  trace_free(&a);
  trace_free(&b);
  trace_free(&nosplit);
  terrain_free(&ter);
}

static int refuse_at_5(void *user, const double row[TR_NCOL]) {
  int *n = user;
  (void)row;
  return ++*n == 5 ? PX_ERUN : PX_OK;
}

static void test_failures(void **state) {
  (void)state;
  terrain ter;
  bump_terrain(0.05, 1.0, 0.5, 0.01, 5.0, &ter);
  cfg_config c0 = preset(CFG_INT_CVODE_BDF, 1e-8, 1e-10);
  double q[2];
  equilibrium(&c0.vehicle, 0.0, q);
  double x0[4] = {q[0], q[1], 0, 0};
  trace tr;
  run_stats st;
  px_err e;
  /* a NaN parameter: every integrator stops with PX_ERUN, the time and a hint */
  for (int in = 0; in < CFG_INT_COUNT; in++) {
    cfg_config c = preset((cfg_integrator)in, 1e-8, 1e-10);
    c.run.duration_s = 0.5;
    c.vehicle.station[0].kt = NAN;
    memset(&e, 0, sizeof e);
    assert_int_equal(run(&c, &ter, x0, &tr, &st, NULL, &e), PX_ERUN);
    printf("%s: %s\n", cfg_integrator_names[in], e.msg);
    assert_non_null(strstr(e.msg, "t = "));
    assert_non_null(strstr(e.msg, "hint: "));
    trace_free(&tr);
  }
  /* too little work allowed: CV_TOO_MUCH_WORK */
  analytic_sim_opts o;
  analytic_sim_opts_default(&o);
  o.max_num_steps = 3;
  cfg_config c = preset(CFG_INT_CVODE_BDF, 1e-3, 1e-6);
  c.run.duration_s = 2.0;
  memset(&e, 0, sizeof e);
  assert_int_equal(run(&c, &ter, x0, &tr, &st, &o, &e), PX_ERUN);
  printf("cvode-bdf, max 3 steps: %s\n", e.msg);
  assert_non_null(strstr(e.msg, "CV_TOO_MUCH_WORK"));
  assert_non_null(strstr(e.msg, "t = "));
  assert_non_null(strstr(e.msg, "hint: "));
  assert_true(tr.n >= 1);
  trace_free(&tr);
  /* a sink that refuses a row stops the run with its status, for every integrator */
  for (int in = 0; in < CFG_INT_COUNT; in++) {
    c = preset((cfg_integrator)in, 1e-8, 1e-10);
    c.run.duration_s = 0.5;
    int n = 0;
    trace_sink sink = {refuse_at_5, &n};
    assert_int_equal(analytic_simulate(&c, &ter, x0, sink, &st, &e), PX_ERUN);
    assert_int_equal(n, 5);
  }
  /* bad input */
  c = preset(CFG_INT_RK4, 1e-8, 1e-10);
  trace_sink none = {NULL, NULL};
  assert_int_equal(analytic_simulate(&c, &ter, x0, none, &st, &e), PX_EINPUT);
  assert_int_equal(analytic_simulate(NULL, &ter, x0, trace_sink_memory(&tr), &st, &e), PX_EINPUT);
  c.analytic.max_step_s = -1;
  assert_int_equal(analytic_simulate(&c, &ter, x0, trace_sink_memory(&tr), NULL, &e), PX_EINPUT);
  terrain_free(&ter);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_fused_rhs),
      cmocka_unit_test(test_grid_rows),
      cmocka_unit_test(test_rk4_kink_split),
      cmocka_unit_test(test_failures),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
