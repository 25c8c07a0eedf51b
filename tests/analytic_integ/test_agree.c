/* Independent integrators against each other on a bump response, and RK4's observed order.
 * Five methods (BDF, Adams, Cash-Karp ERK, SDIRK, classic RK4) share only the right-hand
 * side; if any of them stepped wrongly over the terrain kinks or interpolated its output
 * badly, it would part from the others. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "integ_common.h"

static void bump_run(cfg_integrator in, double rtol, double max_step, trace *tr, run_stats *st) {
  cfg_config c = preset(in, rtol, 1e-12);
  c.run.duration_s = 1.0;
  c.run.output_hz = 1000.0;
  c.analytic.max_step_s = max_step;
  terrain ter;
  bump_terrain(0.05, 1.0, 0.5, 0.01, 5.0, &ter);
  double q[2];
  equilibrium(&c.vehicle, 0.0, q);
  double x0[4] = {q[0], q[1], 0.0, 0.0};
  px_err e = {0};
  int rc = run(&c, &ter, x0, tr, st, NULL, &e);
  if (rc) fprintf(stderr, "%s\n", e.msg);
  assert_int_equal(rc, PX_OK);
  terrain_free(&ter);
}

static void test_five_agree(void **state) {
  (void)state;
  trace ref, tr[CFG_INT_COUNT];
  run_stats st;
  bump_run(CFG_INT_CVODE_BDF, 1e-12, 1e-3, &ref, &st);
  double range = 0;
  for (size_t i = 0; i < ref.n; i++) {
    double d = fabs(ref.col[TR_THETA][i] - ref.col[TR_THETA][0]);
    if (d > range) range = d;
  }
  assert_true(range > 1e-3); /* the bump moves the body visibly */
  for (int in = 0; in < CFG_INT_COUNT; in++) {
    int rk4 = in == CFG_INT_RK4;
    bump_run((cfg_integrator)in, 1e-10, rk4 ? 1e-4 : 1e-3, &tr[in], &st);
    double dth = max_abs_diff(&tr[in], &ref, TR_THETA), dph = max_abs_diff(&tr[in], &ref, TR_PHI);
    printf("%-12s %s: max |theta - ref| %.3g rad, |phi - ref| %.3g rad, %ld steps, %ld rhs, "
           "%ld restarts (theta range %.3g rad)\n",
           cfg_integrator_names[in], rk4 ? "h 1e-4 s" : "rtol 1e-10", dth, dph, st.steps,
           st.rhs_evals, st.restarts, range);
    assert_int_equal(tr[in].n, ref.n);
    assert_true(dth < 1e-9);
    assert_true(dph < 1e-8);
  }
  /* the reference itself against rk4 at a step far finer again */
  trace fine;
  bump_run(CFG_INT_RK4, 1e-8, 2.5e-5, &fine, &st);
  double d = max_abs_diff(&fine, &ref, TR_THETA);
  printf("rk4 h 2.5e-5 s against cvode-bdf rtol 1e-12: %.3g rad\n", d);
  assert_true(d < 1e-9);
  for (int in = 0; in < CFG_INT_COUNT; in++)
    trace_free(&tr[in]);
  trace_free(&ref);
  trace_free(&fine);
}

/* self-convergence on a smooth input (a damped release on flat ground, no kinks):
 * e(h) = max |x_h - x_{h/2}| shrinks by 2^4 per halving */
static void test_rk4_order(void **state) {
  (void)state;
  cfg_config c = preset(CFG_INT_RK4, 1e-8, 1e-10);
  c.run.duration_s = 1.0;
  c.run.output_hz = 100.0;
  terrain ter;
  flat_terrain(0.0, 5.0, &ter);
  double q[2];
  equilibrium(&c.vehicle, 0.0, q);
  double x0[4] = {q[0] + 0.01, q[1] + 0.05, 0.0, 0.0};
  double hs[4] = {2e-3, 1e-3, 5e-4, 2.5e-4};
  trace tr[4];
  run_stats st;
  px_err e = {0};
  for (int i = 0; i < 4; i++) {
    c.analytic.max_step_s = hs[i];
    assert_int_equal(run(&c, &ter, x0, &tr[i], &st, NULL, &e), PX_OK);
  }
  double err[3];
  for (int i = 0; i < 3; i++)
    err[i] = max_abs_diff(&tr[i], &tr[i + 1], TR_PHI);
  for (int i = 0; i < 2; i++) {
    double p = log2(err[i] / err[i + 1]);
    printf("rk4 h %g -> %g s: e = %.3g, %g -> %g: e = %.3g, observed order %.3f\n", hs[i],
           hs[i + 1], err[i], hs[i + 1], hs[i + 2], err[i + 1], p);
    assert_true(fabs(p - 4.0) < 0.2);
  }
  for (int i = 0; i < 4; i++)
    trace_free(&tr[i]);
  terrain_free(&ter);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_five_agree),
      cmocka_unit_test(test_rk4_order),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
