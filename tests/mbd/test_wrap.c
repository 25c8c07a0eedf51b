/* mbd_wrap: the arm spun through several whole turns. The hull is made nearly immovable
 * (I = 1e9 kg m^2) and the tyre negligible (kt = 1 N/m), so the arm is a pendulum with the
 * printed torsion bar k = 10.05 N m/rad, started at 30 rad/s: ODE's hinge angle wraps at
 * +-pi, and phi must come out continuous and equal to the analytic model's phi. */
#include "ref.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

static void several_turns(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper", &c, &e), PX_OK);
  c.vehicle.hull.I = 1e9;
  c.vehicle.station[0].kt = 1e3; /* the key table's least: the arm still spins several turns */
  c.vehicle.station[0].ct = 0.0;
  c.run.duration_s = 1.0;
  c.mbd.step = CFG_MBD_FIXED; /* mbd_step: the engine's own fixed step, 5e-5 s */
  c.mbd.step_s = 5e-5;
  terrain tr;
  assert_int_equal(ref_flat(0.0, &tr), PX_OK);
  double x0[4] = {0, 0, 0, 30.0};
  trace a;
  trace_init(&a);
  assert_int_equal(ref_analytic(&c, &tr, x0, &a), PX_OK);
  mbd_station *s = NULL;
  assert_int_equal(mbd_create(&c, &tr, &s, &e), PX_OK);
  assert_int_equal(mbd_set_state(s, 0.0, x0, &e), PX_OK);
  long per = lround(1e-3 / c.mbd.step_s);
  double prev = 0, maxdiff = 0, maxjump = 0;
  for (size_t k = 0; k < a.n; k++) {
    double x[4];
    mbd_coords(s, x);
    maxdiff = fmax(maxdiff, fabs(x[1] - a.col[TR_PHI][k]));
    if (k > 0) maxjump = fmax(maxjump, fabs(x[1] - prev));
    prev = x[1];
    for (long j = 0; j < per; j++)
      assert_int_equal(mbd_step(s, &e), PX_OK);
  }
  double turns = a.col[TR_PHI][a.n - 1] / (2 * M_PI);
  printf("  %.2f turns in 1 s; max |phi - analytic| %.3g rad; largest change between 1 ms rows "
         "%.3g rad\n",
         turns, maxdiff, maxjump);
  assert_true(turns > 3.0);
  assert_true(maxjump < 0.05); /* 30 rad/s at most, plus gravity: no 2 pi jumps */
  assert_true(maxdiff < 1e-3);
  mbd_free(s);
  trace_free(&a);
  terrain_free(&tr);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(several_turns)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
