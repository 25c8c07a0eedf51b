/* mujoco_fault: every engine failure is PX_ERUN with one line naming the time and the state,
 * and the process carries on (no abort, no exit, no MUJOCO_LOG.TXT written):
 * - a step of 1 s (the state runs away);
 * - a tyre of 8e9 N/m with the semi-implicit Euler integrator at 1 ms (unstable);
 * - a NaN reaching the engine: the config refuses NaN (PX_EINPUT naming the key), so it comes
 *   through the API, in a terrain sample: with rk4 a stage of the step turns the state NaN;
 *   with euler the forward pass's qacc turns NaN, MuJoCo warns (d->warning) and resets its
 *   data; either way pitchx names the state before that step;
 * - mju_error called while the engine runs (from the trace sink, inside the run): the error
 *   handler jumps back, the station is then unusable;
 * - bad input before any work: a step that does not divide the output interval, an arm
 *   inertia below MuJoCo's floor, an unknown integrator in a hand-filled config, an unsprung
 *   mass below its key's range (1e-16 kg, which MuJoCo's compiler would refuse too), an arm
 *   inertia above its range (1e300 kg m^2), a station within every key's range whose mass
 *   matrix MuJoCo cannot factor (condition number above 1e12). */
#include "mjref.h"

#include <math.h>
#include <mujoco/mujoco.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void preset(cfg_config *c) {
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", c, &e), PX_OK);
}

/* a run (create, settle, run) that must fail with PX_ERUN; the message is checked for the
 * time and the state */
static void must_fail(const cfg_config *c, const terrain *tr, const char *expect) {
  px_err e = {0};
  trace out;
  trace_init(&out);
  int rc = mjref_mujoco(c, tr, &out, NULL, NULL, &e);
  printf("  %s\n", e.msg);
  assert_int_equal(rc, PX_ERUN);
  assert_non_null(strstr(e.msg, "mujoco: "));
  assert_non_null(strstr(e.msg, " at t = "));
  assert_non_null(strstr(e.msg, "theta = "));
  assert_non_null(strstr(e.msg, "phi_dot = "));
  assert_null(strchr(e.msg, '\n'));
  if (expect) assert_non_null(strstr(e.msg, expect));
  trace_free(&out);
}

static void step_of_one_second(void **st) {
  (void)st;
  cfg_config c;
  preset(&c);
  c.run.output_hz = 1.0;
  c.mujoco.step_s = 1.0;
  terrain tr;
  px_err e = {0};
  assert_int_equal(terrain_build(&c.terrain, c.run.duration_s, &tr, &e), PX_OK);
  must_fail(&c, &tr, "step_s (now 1 s)");
  terrain_free(&tr);
}

static void stiff_tyre_euler(void **st) {
  (void)st;
  cfg_config c;
  preset(&c);
  c.vehicle.station[0].kt = 8e9;
  c.mujoco.integrator = CFG_MJ_EULER;
  terrain tr;
  assert_int_equal(mjref_flat(0.0, &tr), PX_OK);
  must_fail(&c, &tr, "or use integrator = rk4");
  terrain_free(&tr);
}

static void nan_reaches_the_engine(void **st) {
  (void)st;
  cfg_config c;
  preset(&c);
  /* the config refuses it, naming the key */
  px_err e = {0};
  const char *sets[] = {"station.tire_stiffness_N_per_m=nan"};
  cfg_config d;
  assert_int_equal(cfg_load("paper-knm", sets, 1, &d, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "tire_stiffness_N_per_m"));
  /* so does mujoco_create, for a config filled by hand */
  c.vehicle.station[0].kt = NAN;
  terrain flat;
  assert_int_equal(mjref_flat(0.0, &flat), PX_OK);
  mujoco_station *s = NULL;
  assert_int_equal(mujoco_create(&c, &flat, &s, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "tire_stiffness_N_per_m"));
  assert_null(s);
  terrain_free(&flat);
  /* a NaN in the road from x = 2 m (0.36 s at 20 km/h): a terrain through the public struct */
  preset(&c);
  c.run.duration_s = 1.0;
  double x[6] = {-10.0, 0.0, 2.0, 2.8, 3.0, 100.0}, z[6] = {0, 0, 0, NAN, 0, 0};
  terrain road = {.n = 6, .x = x, .z = z, .v = 20.0 / 3.6, .start_m = 0.0};
  /* rk4: the step from 0.36 s (x = 2 m less a rounding) reads the NaN in its stages */
  must_fail(&c, &road, "at t = 0.36 s (theta = -0.02");
  trace out;
  trace_init(&out);
  assert_int_equal(mjref_mujoco(&c, &road, &out, NULL, NULL, &e), PX_ERUN);
  assert_non_null(strstr(e.msg, "gave a state that is not finite"));
  printf("  %zu rows before the NaN\n", out.n);
  assert_true(out.n == 360); /* rows 0 .. 0.359 s: the row at 0.36 s is the failed step's */
  for (size_t i = 0; i < out.n; i++)
    for (int k = 0; k < TR_NCOL; k++)
      assert_true(isfinite(out.col[k][i]));
  trace_free(&out);
  /* euler has one stage: the forward pass at 0.361 s gets a NaN qacc and MuJoCo warns */
  c.mujoco.integrator = CFG_MJ_EULER;
  must_fail(&c, &road, "MuJoCo warned (Nan, Inf or huge value in QACC");
  trace_init(&out);
  assert_int_equal(mjref_mujoco(&c, &road, &out, NULL, NULL, &e), PX_ERUN);
  assert_non_null(strstr(e.msg, "at t = 0.361 s (theta = -0.02"));
  trace_free(&out);
}

static int raise_error(void *user, const double row[TR_NCOL]) {
  int *rows = user;
  if (++*rows == 3) {
    char msg[64];
    snprintf(msg, sizeof msg, "injected failure at t = %g s", row[TR_T]);
    mju_error(msg);
  }
  return PX_OK;
}

static void mju_error_returns(void **st) {
  (void)st;
  cfg_config c;
  preset(&c);
  c.run.duration_s = 0.01;
  terrain tr;
  assert_int_equal(mjref_flat(0.0, &tr), PX_OK);
  px_err e = {0};
  mujoco_station *s = NULL;
  assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_OK);
  assert_int_equal(mujoco_settle(s, NULL, &e), PX_OK);
  int rows = 0;
  trace_sink sink = {raise_error, &rows};
  assert_int_equal(mujoco_run(s, &c, sink, NULL, &e), PX_ERUN);
  printf("  %s\n", e.msg);
  assert_int_equal(rows, 3); /* abandoned at the error: no row after it */
  assert_non_null(strstr(e.msg, "MuJoCo error: injected failure at t = 0.002 s"));
  assert_non_null(strstr(e.msg, "theta = "));
  assert_int_equal(mujoco_step(s, &e), PX_ERUN);
  assert_non_null(strstr(e.msg, "unusable"));
  mujoco_free(s);
  /* the handlers are restored once the last station is gone */
  assert_null(mju_user_error);
  assert_null(mjcb_passive);
  terrain_free(&tr);
}

static void bad_input(void **st) {
  (void)st;
  cfg_config c;
  terrain tr;
  assert_int_equal(mjref_flat(0.0, &tr), PX_OK);
  px_err e = {0};
  mujoco_station *s = NULL;
  preset(&c);
  c.mujoco.step_s = 3e-4;
  assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "[mujoco] step_s"));
  preset(&c);
  c.mujoco.arm_inertia_kgm2 = 1e-16;
  assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_EINPUT);
  printf("  %s\n", e.msg);
  assert_non_null(strstr(e.msg, "[mujoco] arm_inertia_kgm2: read 9.9999999999999998e-17"));
  preset(&c);
  c.mujoco.integrator = (cfg_mj_integrator)7;
  assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "[mujoco] integrator: read 7"));
  preset(&c);
  /* below what MuJoCo's compiler accepts: once within the key's range (and refused by the
   * compiler, "compiler refused ... Object name = arm"), now below its physical range (0.1 kg,
   * docs/config.md), refused by the engine's own check of the hand-filled config first */
  c.vehicle.station[0].m1 = 1e-16;
  assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_EINPUT);
  printf("  %s\n", e.msg);
  assert_non_null(strstr(e.msg, "[station] unsprung_mass_kg: read 9.9999999999999998e-17"));
  assert_non_null(strstr(e.msg, "[0.1, 1e+06] (kg)"));
  assert_null(strstr(e.msg, "compiler refused"));
  assert_null(strchr(e.msg, '\n'));
  /* the arm inertia's range: 1e300 reached the settling and failed there (exit 3, "reduce
     [mujoco] step_s"); at most 1e3 kg m^2 */
  preset(&c);
  c.mujoco.arm_inertia_kgm2 = 1e300;
  assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_EINPUT);
  printf("  %s\n", e.msg);
  assert_non_null(strstr(e.msg, "[mujoco] arm_inertia_kgm2"));
  assert_non_null(strstr(e.msg, "1000"));
  preset(&c);
  c.mujoco.arm_inertia_kgm2 = 1e3;
  assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_OK);
  mujoco_free(s);
  s = NULL;
  /* a station within every key's range (docs/config.md) whose mass matrix MuJoCo cannot factor
     to its precision: the heaviest pitch inertia (1e12 kg m^2) over the lightest arm, 0.1 kg at
     0.01 m (m1 Lt^2 = 1e-5 kg m^2 on phi): a condition number near 1e17, far above 1e12. An arm
     of 1 nm or a pivot 1e9 m down, within the ranges of before, ended at settling with exit 3
     and "reduce [mujoco] step_s" */
  preset(&c);
  c.vehicle.hull.I = 1e12;
  c.vehicle.station[0].m1 = 0.1;
  c.vehicle.station[0].Lt = 0.01;
  assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_EINPUT);
  printf("  %s\n", e.msg);
  assert_non_null(strstr(e.msg, "condition number"));
  assert_null(s);
  /* the lightest arm on paper-knm's hull still passes (condition about 6e8) */
  preset(&c);
  c.vehicle.station[0].m1 = 0.1;
  c.vehicle.station[0].Lt = 0.01;
  assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_OK);
  mujoco_free(s);
  s = NULL;
  preset(&c);
  c.vehicle.hull.I = 4000.0; /* below m (L/2)^2 = 4500 */
  assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "pitch_inertia_kgm2"));
  assert_null(s);
  terrain_free(&tr);
}

static void no_log_file(void **st) {
  (void)st;
  /* MuJoCo's own warning path writes MUJOCO_LOG.TXT in the working directory */
  assert_int_equal(access("MUJOCO_LOG.TXT", F_OK), -1);
}

int main(void) {
  char dir[] = "/tmp/pitchx-mujoco-fault-XXXXXX";
  if (!mkdtemp(dir) || chdir(dir) != 0) return 1;
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(step_of_one_second),
      cmocka_unit_test(stiff_tyre_euler),
      cmocka_unit_test(nan_reaches_the_engine),
      cmocka_unit_test(mju_error_returns),
      cmocka_unit_test(bad_input),
      cmocka_unit_test(no_log_file),
  };
  int rc = cmocka_run_group_tests(tests, NULL, NULL);
  if (chdir("/") == 0) rmdir(dir);
  return rc;
}
