/* The ride point's acceleration as the analytic model computes it: analytic_row's az column,
 * the formula that runs (analytic/model.c; analytic/simulate.c scales it to [ride] point_x_m),
 * against the hinged-hull kinematics derived here by hand:
 *   z_p   = L sin(theta)
 *   z_p'  = L theta' cos(theta)
 *   z_p'' = L (theta'' cos(theta) - theta'^2 sin(theta)),
 * with theta, theta', theta'' read from the same row (theta'' is the model's own solve). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "analytic.h"
#include "config.h"

static cfg_config c;

static double row_az(double th, double phi, double thd, double phid, double row[TR_NCOL]) {
  const double x[4] = {th, phi, thd, phid};
  analytic_row(&c.vehicle, 0.0, 0.0, x, row);
  return row[TR_AZ];
}

/* theta = 0: sin = 0, cos = 1, so a_z = L theta'' whatever theta' is (no centripetal part) */
static void level_hull_is_tangential_only(void **state) {
  (void)state;
  double row[TR_NCOL];
  const double L = c.vehicle.station[0].L;
  for (int k = 0; k < 3; k++) {
    double az = row_az(0.0, 0.2, 1.5 * k, -0.3, row);
    assert_true(fabs(row[TR_THETA_DD]) > 1e-3); /* a real tangential part */
    assert_true(fabs(az - L * row[TR_THETA_DD]) <= 1e-12 * fabs(az));
  }
}

/* theta = pi/6: cos = sqrt(3)/2, sin = 1/2 exactly, so
 *   a_z = L (theta'' sqrt(3)/2 - theta'^2 / 2); at theta' = 2 rad/s: L (0.8660254 theta'' - 2) */
static void tilted_hull_both_terms(void **state) {
  (void)state;
  double row[TR_NCOL];
  const double L = c.vehicle.station[0].L;
  const double th = M_PI / 6, thd = 2.0;
  double az = row_az(th, 0.25, thd, 0.4, row);
  double want = L * (row[TR_THETA_DD] * 0.8660254037844386 - thd * thd * 0.5);
  assert_true(fabs(want) > 0.1);
  assert_true(fabs(az - want) <= 1e-12 * fabs(want));
  /* the centripetal part alone: the same state and theta' doubled changes a_z by
   * -L (4 - 1) theta'^2 / 2 plus L cos(theta) times the change in theta'' */
  double row2[TR_NCOL];
  double az2 = row_az(th, 0.25, 2 * thd, 0.4, row2);
  double dwant =
      L * ((row2[TR_THETA_DD] - row[TR_THETA_DD]) * 0.8660254037844386 - 3.0 * thd * thd * 0.5);
  assert_true(fabs((az2 - az) - dwant) <= 1e-12 * (fabs(az) + fabs(az2)));
}

/* a sweep of states: the general formula, each term written out */
static void general_states(void **state) {
  (void)state;
  double row[TR_NCOL];
  const double L = c.vehicle.station[0].L;
  for (int k = 0; k < 40; k++) {
    double th = -0.4 + 0.021 * k, phi = 0.1 + 0.01 * k, thd = -1.3 + 0.07 * k, phid = 0.2;
    double az = row_az(th, phi, thd, phid, row);
    double want = L * row[TR_THETA_DD] * cos(th) - L * thd * thd * sin(th);
    assert_true(fabs(az - want) <= 1e-12 * fabs(want) + 1e-12);
  }
}

int main(void) {
  px_err e = {0};
  if (cfg_load("paper-knm", NULL, 0, &c, &e) != PX_OK) return 1;
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(level_hull_is_tangential_only),
      cmocka_unit_test(tilted_hull_both_terms),
      cmocka_unit_test(general_states),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
