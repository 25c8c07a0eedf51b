/* mbd_fault: runs that cannot complete return PX_ERUN with the time, the state and the hint,
 * and never reach ODE's exit(1) or abort(): a step far past the tyre's stability limit, an
 * over-relaxed quick step, an error raised inside ODE itself; and bad input is PX_EINPUT. */
#include "ref.h"

#include <ode/ode.h>

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>

static void preset(cfg_config *c) {
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", c, &e), PX_OK);
}

/* the wheel hop's 2/omega stability bound of explicit springs is ~1e-2 s: 0.05 s diverges */
static void step_too_large(void **st) {
  (void)st;
  cfg_config c;
  preset(&c);
  c.mbd.step_s = 0.05;
  c.run.output_hz = 10.0;
  c.run.duration_s = 2.0;
  terrain tr;
  assert_int_equal(ref_flat(0.0, &tr), PX_OK);
  px_err e = {0};
  trace t;
  trace_init(&t);
  int rc = mbd_simulate(&c, &tr, trace_sink_memory(&t), NULL, NULL, &e);
  printf("  %s\n", e.msg);
  assert_int_equal(rc, PX_ERUN);
  assert_non_null(strstr(e.msg, "reduce step_s"));
  assert_non_null(strstr(e.msg, "t = "));
  trace_free(&t);
  terrain_free(&tr);
}

/* dWorldQuickStep with successive over-relaxation 1.9 runs away within 0.1 s on the course */
static void quick_over_relaxed(void **st) {
  (void)st;
  cfg_config c;
  preset(&c);
  c.mbd.stepper = CFG_STEPPER_QUICK;
  c.mbd.quick_iterations = 50;
  c.mbd.quick_sor = 1.9;
  c.mbd.step_s = 1e-4;
  c.run.duration_s = 1.0;
  terrain tr;
  px_err e = {0};
  assert_int_equal(terrain_build(&c.terrain, 1.0, &tr, &e), PX_OK);
  mbd_station *s = NULL;
  assert_int_equal(mbd_create(&c, &tr, &s, &e), PX_OK);
  analytic_equilibrium aeq;
  assert_int_equal(analytic_equilibrium_solve(&c.vehicle, 0.0, &aeq, &e), PX_OK);
  double x0[4] = {aeq.theta, aeq.phi, 0, 0};
  assert_int_equal(mbd_set_state(s, 0.0, x0, &e), PX_OK);
  int rc = PX_OK;
  for (long i = 0; i < 10000 && rc == PX_OK; i++)
    rc = mbd_step(s, &e);
  printf("  %s\n", e.msg);
  assert_int_equal(rc, PX_ERUN);
  assert_non_null(strstr(e.msg, "reduce step_s"));
  mbd_free(s);
  terrain_free(&tr);
}

/* an error raised inside ODE (dError, which exits after its handler) while the station runs
 * comes back as PX_ERUN and leaves the station refusing further steps. The error is raised by
 * ODE's own dError from the trace sink, which mbd_run calls between steps with the engine's
 * handlers in force: the same path as an error ODE raises in dWorldStep. */
static int raise_ode_error(void *user, const double row[TR_NCOL]) {
  int *rows = user;
  if (++*rows == 3) dError(42, "injected failure %d at t = %g s", 7, row[TR_T]);
  return PX_OK;
}

static void ode_error_returns(void **st) {
  (void)st;
  cfg_config c;
  preset(&c);
  c.run.duration_s = 0.01;
  terrain tr;
  assert_int_equal(ref_flat(0.0, &tr), PX_OK);
  px_err e = {0};
  mbd_station *s = NULL;
  assert_int_equal(mbd_create(&c, &tr, &s, &e), PX_OK);
  int rows = 0;
  trace_sink sink = {raise_ode_error, &rows};
  assert_int_equal(mbd_run(s, &c, sink, NULL, &e), PX_ERUN);
  printf("  %s\n", e.msg);
  assert_int_equal(rows, 3); /* abandoned at the error: no row after it */
  assert_non_null(strstr(e.msg, "injected failure 7 at t = 0.002 s"));
  assert_int_equal(mbd_step(s, &e), PX_ERUN);
  assert_non_null(strstr(e.msg, "unusable"));
  assert_int_equal(mbd_run(s, &c, sink, NULL, &e), PX_ERUN);
  assert_int_equal(rows, 3);
  mbd_free(s);
  terrain_free(&tr);
}

static void bad_input(void **st) {
  (void)st;
  cfg_config c;
  terrain tr;
  assert_int_equal(ref_flat(0.0, &tr), PX_OK);
  px_err e = {0};
  preset(&c);
  c.mbd.step = CFG_MBD_FIXED;
  c.mbd.step_s = 3e-5; /* does not divide 1 ms */
  assert_int_equal(mbd_simulate(&c, &tr, trace_sink_memory(NULL), NULL, NULL, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "step_s"));
  preset(&c);
  c.vehicle.hull.I = 4000.0; /* below m (L/2)^2 = 4500 */
  mbd_station *s = NULL;
  assert_int_equal(mbd_create(&c, &tr, &s, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "pitch_inertia_kgm2"));
  assert_null(s);
  preset(&c);
  c.mbd.quick_sor = 2.5;
  assert_int_equal(mbd_create(&c, &tr, &s, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "quick_sor"));
  preset(&c);
  c.mbd.settle_max_s = 0.1; /* the least the key table takes: far too short to settle */
  assert_int_equal(mbd_create(&c, &tr, &s, &e), PX_OK);
  assert_int_equal(mbd_settle(s, NULL, &e), PX_ERUN);
  assert_non_null(strstr(e.msg, "settle_max_s"));
  mbd_free(s);
  terrain_free(&tr);
}

/* the engine's ranges are the key table's: what cfg_load takes mbd_create takes, and what it
 * refuses mbd_create refuses (a 2 s step at 0.5 Hz output; an arm inertia below 1e-9 kg m^2;
 * a hinge at 0 m; a rebound angle of 90 deg) */
static void bounds_are_the_key_table(void **st) {
  (void)st;
  static const struct {
    const char *set[2];
    const char *key;
    int want;
  } cases[] = {
      {{"mbd.step_s=2", "run.output_hz=0.5"}, "step_s", PX_EINPUT}, /* [1e-12, 1] s */
      {{"mbd.arm_inertia_kgm2=1e-12", "run.output_hz=1000"}, "arm_inertia_kgm2", PX_EINPUT},
      {{"station.hinge_to_station_m=0", "run.output_hz=1000"}, "hinge_to_station_m", PX_EINPUT},
      {{"station.rebound_angle_deg=90", "run.output_hz=1000"}, "rebound_angle_deg", PX_EINPUT},
  };
  terrain tr;
  assert_int_equal(ref_flat(0.0, &tr), PX_OK);
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    cfg_config c;
    px_err e = {0};
    const char *sets[3] = {cases[i].set[0], cases[i].set[1], "run.duration_s=4"};
    assert_int_equal(cfg_load("paper-knm", sets, 3, &c, &e), cases[i].want);
    /* the same value given by hand, past cfg_load */
    preset(&c);
    c.run.duration_s = 4;
    if (i == 0) c.mbd.step_s = 2.0, c.run.output_hz = 0.5;
    if (i == 1) c.mbd.arm_inertia_kgm2 = 1e-12;
    if (i == 2) c.vehicle.station[0].L = 0.0;
    if (i == 3) c.vehicle.station[0].alpha = 0.5 * M_PI;
    mbd_station *s = NULL;
    e.msg[0] = '\0';
    int rc = mbd_create(&c, &tr, &s, &e);
    if (rc != cases[i].want)
      fail_msg("%s: mbd_create %d, cfg_load %d: %s", sets[0], rc, cases[i].want, e.msg);
    if (rc != PX_OK && !strstr(e.msg, cases[i].key)) fail_msg("%s: %s", cases[i].key, e.msg);
    mbd_free(s);
  }
  terrain_free(&tr);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(bounds_are_the_key_table),
      cmocka_unit_test(step_too_large),
      cmocka_unit_test(quick_over_relaxed),
      cmocka_unit_test(ode_error_returns),
      cmocka_unit_test(bad_input),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
