/* The ride point's acceleration in the two models' traces, each against the hinged-hull
 * kinematics written out here (point_az):
 *   a_z = x_p (theta_ddot cos(theta) - theta_dot^2 sin(theta)).
 * ode: the az_m_s2 column is the forward difference of the hull body's point velocity read
 * from ODE (mbd/simulate.c), a different computation from the same motion: it must match the
 * formula applied to the engine's own theta columns to O(h), h = 5e-5 s. analytic: the column
 * at a [ride] point_x_m other than L (scaled in integ_emit) against the formula at that point.
 * And a run's ride metrics: both models evaluated, within the default gates on paper-knm. */
#include "analytic.h"
#include "mbd.h"
#include "ride.h"
#include "run.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

static cfg_config c;
static run_result r;

/* z_p = x_p sin(theta), so z_p'' = x_p (theta'' cos(theta) - theta'^2 sin(theta)) */
static double point_az(double x_p, double th, double thd, double thdd) {
  return x_p * thdd * cos(th) - x_p * thd * thd * sin(th);
}

/* RMS of (column - formula at x_p) over RMS of the formula, from row 1 on */
static double rel_err(const trace *t, double x_p) {
  double se = 0, sr = 0;
  for (size_t i = 1; i < t->n; i++) {
    double f = point_az(x_p, t->col[TR_THETA][i], t->col[TR_THETA_D][i], t->col[TR_THETA_DD][i]);
    se += (t->col[TR_AZ][i] - f) * (t->col[TR_AZ][i] - f);
    sr += f * f;
  }
  return sqrt(se / sr);
}

static void point_acceleration_both_models(void **state) {
  (void)state;
  px_err e = {0};
  const char *sets[] = {"run.duration_s=4", "ride.point_x_m=2"};
  assert_int_equal(cfg_load("paper-knm", sets, 2, &c, &e), PX_OK);
  int st = run_both(&c, &r, &e);
  assert_true(st == PX_OK || st == PX_FAIL);
  double ea = rel_err(&r.model[0].out, 2.0), eo = rel_err(&r.model[1].out, 2.0);
  print_message("a_z against the formula at x = 2 m: analytic %.3g, ode %.3g (relative RMS)\n", ea,
                eo);
  assert_true(ea < 1e-12);
  assert_true(eo < 1e-5); /* measured 3.0e-7: O(h) of the forward difference */
  /* and not a copy: the ode column is not the formula to rounding */
  assert_true(eo > 1e-12);
  /* 4 s with start_s 3 leaves 1 s: evaluated */
  assert_true(r.ride.evaluated);
  assert_true(fabs(r.ride.point_x_m - 2.0) < 1e-15);
  run_free(&r);
}

static void ride_metrics_within_default_gates(void **state) {
  (void)state;
  px_err e = {0};
  const char *sets[] = {"run.duration_s=8"};
  assert_int_equal(cfg_load("paper-knm", sets, 1, &c, &e), PX_OK);
  assert_int_equal(run_both(&c, &r, &e), PX_OK);
  assert_true(r.ride.evaluated && r.ride.same_verdict);
  print_message(
      "paper-knm 8 s: Wk RMS %+.4f %%, We RMS %+.4f %%, VDV %+.4f %%, MTVV %+.4f %%, "
      "P %+.4f %%, shock %+.4f %%\n",
      100 * r.pair[0].ride_dev_rel[RUN_RIDE_WK_RMS], 100 * r.pair[0].ride_dev_rel[RUN_RIDE_WE_RMS],
      100 * r.pair[0].ride_dev_rel[RUN_RIDE_VDV], 100 * r.pair[0].ride_dev_rel[RUN_RIDE_MTVV],
      100 * r.pair[0].ride_dev_rel[RUN_RIDE_ABSORBED],
      100 * r.pair[0].ride_dev_rel[RUN_RIDE_SHOCK]);
  int nride = 0;
  for (size_t i = 0; i < r.pair[0].cmp.ncrit; i++)
    if (!strncmp(r.pair[0].cmp.crit[i].name, "ride_", 5)) {
      nride++;
      assert_true(r.pair[0].cmp.crit[i].pass);
    }
  assert_int_equal(nride, 7);
  /* a gate tighter than the measured deviation fails the run's verdict */
  run_free(&r);
  const char *tight[] = {"run.duration_s=8", "ride.absorbed_power_tol_rel=1e-6"};
  assert_int_equal(cfg_load("paper-knm", tight, 2, &c, &e), PX_OK);
  assert_int_equal(run_both(&c, &r, &e), PX_FAIL);
  run_free(&r);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(point_acceleration_both_models),
      cmocka_unit_test(ride_metrics_within_default_gates),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
