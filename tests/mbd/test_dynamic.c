/* mbd_dynamic: paper-knm driven over the measured 1.5-inch course (the built-in apg profile,
 * 30 s at 20 km/h) and over a bump, against the analytic model (cvode-bdf, rtol 1e-8): peak and
 * RMS pitch acceleration within the paper's own MATLAB-ADAMS deviations (0.45 % and 0.33 %)
 * at the default step. */
#include "ref.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

static void against_analytic(cfg_config *c, const char *what, double peak_tol, double rms_tol) {
  px_err e = {0};
  terrain tr;
  assert_int_equal(terrain_build(&c->terrain, c->run.duration_s, &tr, &e), PX_OK);
  trace m, a;
  trace_init(&m);
  trace_init(&a);
  run_stats st;
  mbd_equilibrium eq;
  analytic_equilibrium aeq;
  assert_int_equal(mbd_simulate(c, &tr, trace_sink_memory(&m), &st, &eq, &e), PX_OK);
  assert_int_equal(analytic_equilibrium_solve(&c->vehicle, eq.Y0, &aeq, &e), PX_OK);
  double x0[4] = {aeq.theta, aeq.phi, 0, 0};
  assert_int_equal(ref_analytic(c, &tr, x0, &a), PX_OK);
  assert_int_equal(m.n, a.n);
  double pm, rm, pa, ra;
  ref_peak_rms(m.col[TR_THETA_DD], 0, m.n, &pm, &rm);
  ref_peak_rms(a.col[TR_THETA_DD], 0, a.n, &pa, &ra);
  printf("  %s, step %g s: peak theta'' %.5f vs %.5f rad/s^2 (%+.4f %%), RMS %.5f vs %.5f "
         "(%+.4f %%), tyre tensile %.1f %% of rows\n",
         what, c->mbd.step_s, pm, pa, 100 * (pm - pa) / pa, rm, ra, 100 * (rm - ra) / ra,
         100 * tire_summary_fraction(&st.tire));
  assert_true(fabs(pm - pa) < peak_tol * pa);
  assert_true(fabs(rm - ra) < rms_tol * ra);
  trace_free(&m);
  trace_free(&a);
  terrain_free(&tr);
}

static void course_default_step(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  assert_int_equal(c.terrain.profile, CFG_PROF_APG);
  against_analytic(&c, "1.5-inch course 30 s", 0.0045, 0.0033);
}

static void bump_default_step(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  c.terrain.profile = CFG_PROF_BUMP; /* 50 mm (1 - cos) over 0.5 m, 2 m ahead */
  c.run.duration_s = 3.0;
  against_analytic(&c, "bump 3 s", 0.0045, 0.0033);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(course_default_step),
      cmocka_unit_test(bump_default_step),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
