/* study_reference: the study's reference is trustworthy to the level it claims.
 *
 * Two independent tight solutions of eq. (1)-(4), cvode-bdf (variable-order BDF, Newton) and
 * arkode-erk (Dormand-Prince 7(4,5), explicit), both at rtol 1e-12, atol 1e-14, from the settled
 * equilibrium over a 0.05 m bump, must agree to better than 1e-9 rad in theta on every output
 * row. And the metrics that measure every run: a known offset comes back as that offset.
 */
#include "study.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

static cfg_config cfg;

static int solve(cfg_integrator integ, const terrain *tr, const double x0[4], trace *out) {
  cfg_config c = cfg;
  c.analytic.integrator = integ;
  c.analytic.rtol = 1e-12;
  c.analytic.atol = 1e-14;
  run_stats st;
  px_err err = {0};
  int rc = analytic_simulate(&c, tr, x0, trace_sink_memory(out), &st, &err);
  if (rc) print_error("%s\n", err.msg);
  return rc;
}

static void test_two_tight_solutions_agree(void **state) {
  (void)state;
  px_err err = {0};
  const char *sets[] = {"terrain.profile=bump", "run.duration_s=1.5"};
  assert_int_equal(cfg_load("paper-knm", sets, 2, &cfg, &err), PX_OK);
  terrain tr = {0};
  assert_int_equal(terrain_build(&cfg.terrain, cfg.run.duration_s, &tr, &err), PX_OK);
  double Y0;
  terrain_eval(&tr, 0.0, &Y0, NULL, NULL);
  analytic_equilibrium eq;
  assert_int_equal(analytic_equilibrium_solve(&cfg.vehicle, Y0, &eq, &err), PX_OK);
  double x0[4] = {eq.theta, eq.phi, 0, 0};
  trace a, b;
  trace_init(&a);
  trace_init(&b);
  assert_int_equal(solve(CFG_INT_CVODE_BDF, &tr, x0, &a), PX_OK);
  assert_int_equal(solve(CFG_INT_ARKODE_ERK, &tr, x0, &b), PX_OK);
  study_metrics m;
  assert_int_equal(study_metrics_compute(&a, &b, &m, &err), PX_OK);
  print_message("cvode-bdf vs arkode-erk at 1e-12 over the bump: max |dtheta| %.3g rad, "
                "max |dphi| %.3g rad, max |dtheta''| %.3g rad/s^2, peak theta'' %.6g rad/s^2\n",
                m.err_theta_max, m.err_phi_max, m.err_thdd_max, m.peak_thdd);
  assert_true(m.err_theta_max < 1e-9);
  /* the bump really moves the station: the agreement is not that of two resting states */
  assert_true(m.peak_thdd > 1.0);

  /* the metrics: an offset of 1e-6 rad in theta on every row, 2 rad/s^2 on one row */
  for (size_t i = 0; i < b.n; i++) {
    b.col[TR_THETA][i] = a.col[TR_THETA][i] + 1e-6;
    b.col[TR_PHI][i] = a.col[TR_PHI][i];
    b.col[TR_THETA_DD][i] = a.col[TR_THETA_DD][i];
  }
  b.col[TR_THETA_DD][7] += 2.0;
  assert_int_equal(study_metrics_compute(&a, &b, &m, &err), PX_OK);
  assert_true(fabs(m.err_theta_max - 1e-6) < 1e-15);
  assert_true(fabs(m.err_theta_rms - 1e-6) < 1e-15);
  assert_true(m.err_phi_max == 0.0);
  assert_true(fabs(m.err_thdd_max - 2.0) < 1e-12);
  assert_true(fabs(m.err_thdd_rms - 2.0 / sqrt((double)a.n)) < 1e-12);
  /* a grid that does not match is refused */
  b.col[TR_T][3] += 1e-6;
  assert_int_equal(study_metrics_compute(&a, &b, &m, &err), PX_EINPUT);
  b.n--;
  assert_int_equal(study_metrics_compute(&a, &b, &m, &err), PX_EINPUT);
  trace_free(&a);
  trace_free(&b);
  terrain_free(&tr);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_two_tight_solutions_agree),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
