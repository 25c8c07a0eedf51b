/* mujoco_convergence: RK4's order through MuJoCo, on a road whose height changes at a constant
 * rate (two samples: Y(t) = Y0 + s v t, no kink in the run), from a state released away from
 * rest. The tyre force reads Y at each stage's time (d->time: t, t + h/2, t + h/2, t + h), so
 * the error falls as h^4: the ratio of the errors at h and h/2 is about 16. Had the callback read
 * Y at the step's start for every stage, the forcing would be first order. Reference: the
 * analytic model with cvode-bdf at rtol 1e-12. Errors: max |theta - theta_ref| over 2 s. Measured:
 * 4.7e-5, 1.7e-6, 8.5e-8 rad at 4, 2, 1 ms (ratios 26.9 and 20.5, still above the asymptotic
 * 16); with Y read at the step's start, 2.0 and 2.0. */
#include "mjref.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

static double max_err(const trace *a, const trace *b, int col) {
  double m = 0;
  for (size_t i = 0; i < a->n && i < b->n; i++)
    m = fmax(m, fabs(a->col[col][i] - b->col[col][i]));
  return m;
}

static void fourth_order(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  c.run.duration_s = 2.0;
  c.run.output_hz = 250.0;
  c.analytic.integrator = CFG_INT_CVODE_BDF;
  c.analytic.rtol = 1e-12;
  c.analytic.atol = 1e-14;
  double x[2] = {-10.0, 1e4}, z[2] = {-0.2, 0.2 + 1e4 * 0.02};
  terrain road;
  assert_int_equal(terrain_from_samples(x, z, 2, 20.0 / 3.6, 0.0, &road, &e), PX_OK);
  /* released 0.01 rad and 0.05 rad from the rebound-side of the settled pose, at rest */
  double x0[4] = {-0.0212 + 0.01, 0.2573 + 0.05, 0.0, 0.0};
  trace ref;
  trace_init(&ref);
  run_stats rs;
  assert_int_equal(analytic_simulate(&c, &road, x0, trace_sink_memory(&ref), &rs, &e), PX_OK);
  const double h[3] = {4e-3, 2e-3, 1e-3};
  double err[3];
  for (int k = 0; k < 3; k++) {
    c.mujoco.step_s = h[k];
    mujoco_station *s = NULL;
    assert_int_equal(mujoco_create(&c, &road, &s, &e), PX_OK);
    assert_int_equal(mujoco_set_state(s, 0.0, x0, &e), PX_OK);
    trace m;
    trace_init(&m);
    if (mujoco_run(s, &c, trace_sink_memory(&m), NULL, &e)) fail_msg("%s", e.msg);
    assert_int_equal(m.n, ref.n);
    err[k] = max_err(&ref, &m, TR_THETA);
    printf("  h = %g s: max |theta - theta_ref| = %.3g rad, max |phi - phi_ref| = %.3g rad\n", h[k],
           err[k], max_err(&ref, &m, TR_PHI));
    trace_free(&m);
    mujoco_free(s);
  }
  double r1 = err[0] / err[1], r2 = err[1] / err[2];
  printf("  ratios per halving: %.2f, %.2f (order %.2f, %.2f)\n", r1, r2, log2(r1), log2(r2));
  /* fourth order: 16 per halving; 8 (third) or less fails */
  assert_true(r1 > 11.0 && r2 > 11.0);
  assert_true(err[2] < 1e-6);
  trace_free(&ref);
  terrain_free(&road);
}

/* The same on a piecewise-linear road whose slope jumps every 0.03713 m (6.68 ms at 20 km/h, on
 * no step's end at 2, 1 or 0.5 ms): with [mujoco] kinks = split every step that would straddle
 * a kink is split at it, Y is linear within each engine step and RK4 keeps its fourth order
 * (ratios about 16 per halving); with kinks = straddle each straddled kink leaves a local error
 * of order h^2 and the run is second order (ratios about 4): the cause of the order 2 of the
 * study's bump ladder (docs/mujoco.md, "Terrain kinks"). */
static void fourth_order_on_kinks(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  c.run.duration_s = 2.0;
  c.run.output_hz = 250.0;
  c.analytic.integrator = CFG_INT_CVODE_BDF;
  c.analytic.rtol = 1e-12;
  c.analytic.atol = 1e-14;
  enum { NS = 400 };
  double x[NS], z[NS];
  for (int i = 0; i < NS; i++) { /* a 1.3 m wave, 2 cm, plus a 5 mm zig-zag */
    x[i] = -1.0 + 0.03713 * i;
    z[i] = 0.02 * sin(2 * M_PI * x[i] / 1.3) + ((i % 2) ? 0.005 : 0.0);
  }
  long nkinks = 0; /* samples strictly inside the 2 s run (300) */
  for (int i = 0; i < NS; i++)
    nkinks += x[i] > 0.0 && x[i] < 2.0 * 20.0 / 3.6;
  terrain road;
  assert_int_equal(terrain_from_samples(x, z, NS, 20.0 / 3.6, 0.0, &road, &e), PX_OK);
  double x0[4] = {-0.0212, 0.2573, 0.0, 0.0};
  trace ref;
  trace_init(&ref);
  run_stats rs;
  assert_int_equal(analytic_simulate(&c, &road, x0, trace_sink_memory(&ref), &rs, &e), PX_OK);
  const double h[3] = {2e-3, 1e-3, 5e-4};
  double ratio[2][2];
  for (int kinks = 0; kinks < 2; kinks++) {
    double err[3];
    c.mujoco.kinks = kinks ? CFG_MJ_KINKS_STRADDLE : CFG_MJ_KINKS_SPLIT;
    for (int k = 0; k < 3; k++) {
      c.mujoco.step_s = h[k];
      mujoco_station *s = NULL;
      assert_int_equal(mujoco_create(&c, &road, &s, &e), PX_OK);
      assert_int_equal(mujoco_set_state(s, 0.0, x0, &e), PX_OK);
      trace m;
      trace_init(&m);
      run_stats ms;
      run_stats_init(&ms);
      if (mujoco_run(s, &c, trace_sink_memory(&m), &ms, &e)) fail_msg("%s", e.msg);
      assert_int_equal(m.n, ref.n);
      err[k] = max_err(&ref, &m, TR_THETA_DD);
      /* each sample the run crosses inside a step: split once each */
      if (!kinks) assert_int_equal(ms.restarts, nkinks);
      if (!kinks) assert_int_equal(ms.steps, (long)(2.0 / h[k] + 0.5) + ms.restarts);
      if (kinks) assert_int_equal(ms.restarts, -1);
      printf("  kinks = %s, h = %g s: max |theta'' - ref| = %.3g rad/s^2, %ld steps\n",
             kinks ? "straddle" : "split", h[k], err[k], ms.steps);
      trace_free(&m);
      mujoco_free(s);
    }
    ratio[kinks][0] = err[0] / err[1];
    ratio[kinks][1] = err[1] / err[2];
    printf("  ratios per halving: %.2f, %.2f\n", ratio[kinks][0], ratio[kinks][1]);
  }
  assert_true(ratio[0][0] > 11.0 && ratio[0][1] > 11.0); /* split: fourth order */
  assert_true(ratio[1][0] < 8.0 && ratio[1][1] < 8.0);   /* straddle: second */
  trace_free(&ref);
  terrain_free(&road);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(fourth_order),
      cmocka_unit_test(fourth_order_on_kinks),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
