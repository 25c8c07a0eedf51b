/* mbd_static: the settled state against the analytic equilibrium (KINSOL), the hinge sign
 * conventions against ODE's own joint readings, the accelerations from rest against eq. (1)
 * and (4), and row 0 of a run against the analytic equilibrium column by column. */
#include "ref.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

static void preset(const char *name, cfg_config *c) {
  px_err e = {0};
  assert_int_equal(cfg_preset(name, c, &e), PX_OK);
}

/* a third station, far from the paper's: stiffer bar, shorter drop, heavier wheel */
static void other_station(cfg_config *c) {
  preset("paper-knm", c);
  c->vehicle.station[0].k = 25e3;
  c->vehicle.station[0].d = 0.1;
  c->vehicle.station[0].alpha = 30.0 * M_PI / 180.0;
  c->vehicle.station[0].m1 = 400.0;
  c->vehicle.hull.I = 7000.0;
  c->vehicle.station[0].kt = 2e6;
}

static void check_settle(const cfg_config *c, double tol_rad) {
  terrain tr;
  assert_int_equal(ref_flat(0.0, &tr), PX_OK);
  px_err e = {0};
  mbd_station *s = NULL;
  mbd_equilibrium eq;
  analytic_equilibrium aeq;
  assert_int_equal(mbd_create(c, &tr, &s, &e), PX_OK);
  assert_int_equal(mbd_settle(s, &eq, &e), PX_OK);
  assert_int_equal(analytic_equilibrium_solve(&c->vehicle, 0.0, &aeq, &e), PX_OK);
  printf("  %s k=%g: mbd theta %.9f phi %.9f deg, analytic %.9f %.9f deg; %.2f s simulated, "
         "%ld resets, residual %.2g rad/s^2\n",
         c->name, c->vehicle.station[0].k, eq.theta * 180 / M_PI, eq.phi * 180 / M_PI,
         aeq.theta * 180 / M_PI, aeq.phi * 180 / M_PI, eq.settle_s, eq.resets, eq.residual_rad_s2);
  assert_true(fabs(eq.theta - aeq.theta) < tol_rad);
  assert_true(fabs(eq.phi - aeq.phi) < tol_rad);
  assert_true(eq.residual_rad_s2 < 1e-3);
  assert_true(eq.Y0 == 0.0);
  /* at rest at t = 0 */
  double x[4];
  mbd_coords(s, x);
  assert_true(mbd_time(s) == 0.0 && x[2] == 0.0 && x[3] == 0.0);
  mbd_free(s);
  terrain_free(&tr);
}

/* The equilibrium of symplectic Euler at rest is the exact static balance, so only the
 * relaxation tolerance (settle_tol_rad = 1e-10 rad per release cycle, ~1e-9 rad left) and the
 * joints' compliance (cfm) separate the two: 1e-7 rad is a hundred times that. */
static void settle_paper_knm(void **st) {
  (void)st;
  cfg_config c;
  preset("paper-knm", &c);
  check_settle(&c, 1e-7);
}

static void settle_paper_printed_k(void **st) {
  (void)st;
  cfg_config c;
  preset("paper", &c);
  check_settle(&c, 1e-7); /* the arm swings past the horizontal to ~149 deg */
}

static void settle_other_station(void **st) {
  (void)st;
  cfg_config c;
  other_station(&c);
  check_settle(&c, 1e-7);
}

static void settle_is_step_independent(void **st) {
  (void)st;
  cfg_config c;
  preset("paper-knm", &c);
  c.mbd.step_s = 2e-4;
  check_settle(&c, 1e-7);
}

/* ODE's own joint readings agree with the placement in sign: +theta raises the far end,
 * +phi lifts the wheel, and the wheel lands where eq. (2) and (3) put it. The rates mbd_coords
 * gives are ODE's hinge readings (dJointGetHingeAngleRate); the angles it gives come from the
 * bodies' rotations, and one step later each has moved by h times the new rate (ODE's
 * x+ = x + h v+). 64 steps run: the engine checks every 64 steps that ODE's hinge angles
 * (dJointGetHingeAngle) agree with those body readings and fails the step when they do not. */
static void hinge_signs(void **st) {
  (void)st;
  cfg_config c;
  preset("paper-knm", &c);
  terrain tr;
  assert_int_equal(ref_flat(0.0, &tr), PX_OK);
  px_err e = {0};
  mbd_station *s = NULL;
  assert_int_equal(mbd_create(&c, &tr, &s, &e), PX_OK);
  const double xs[3][4] = {{0.1, 0.0, 0.5, 0.0}, {0.0, 0.3, 0.0, -2.0}, {-0.2, 2.5, 1.0, 7.0}};
  const double h = c.mbd.step_s;
  for (int i = 0; i < 3; i++) {
    double x[4], x1, z1, ax1, az1;
    assert_int_equal(mbd_set_state(s, 0.0, xs[i], &e), PX_OK);
    mbd_coords(s, x);
    assert_true(fabs(x[2] - xs[i][2]) < 1e-12);
    assert_true(fabs(x[3] - xs[i][3]) < 1e-12);
    mbd_wheel(s, &x1, &z1);
    analytic_wheel(&c.vehicle, xs[i], &ax1, &az1);
    assert_true(fabs(x1 - ax1) < 1e-12 && fabs(z1 - az1) < 1e-12);
    assert_int_equal(mbd_step(s, &e), PX_OK);
    mbd_coords(s, x);
    assert_true(fabs(x[0] - xs[i][0] - h * x[2]) < 1e-9);
    assert_true(fabs(x[1] - xs[i][1] - h * x[3]) < 1e-9);
    for (int k = 1; k < 64; k++)
      if (mbd_step(s, &e) != PX_OK) fail_msg("step %d from pose %d: %s", k + 1, i, e.msg);
  }
  mbd_body b[2];
  assert_int_equal(mbd_set_state(s, 0.0, xs[0], &e), PX_OK);
  mbd_bodies(s, b);
  assert_true(b[0].pos_m[2] > 0.1); /* +theta raised the hull's centre of mass */
  mbd_free(s);
  terrain_free(&tr);
}

/* Released from rest at poses around the equilibrium, the first step's change of the hinge
 * rates over h is M^-1 f of eq. (1) and (4): every force's sign (gravity, the bar torque of
 * dJointAddHingeTorque, the tyre) and the mass matrix. Velocities are zero: ODE enforces the
 * joints at the velocity level, so centripetal terms enter through ERP over a few steps, not
 * in one step from a state set by hand. The arm's own inertia (1e-3 kg m^2 against m1 Lt^2 =
 * 31 kg m^2) moves the answer by ~3e-5 relatively. */
static void accel_from_rest(void **st) {
  (void)st;
  cfg_config c;
  preset("paper-knm", &c);
  c.mbd.cfm = 0.0; /* a soft joint (cfm 1e-10) takes ~3e-4 of the first step's load into
                      its own stretch; running, that stretch is established and cfm 1e-10 or 0
                      give the same peak and RMS to 4e-7 */
  terrain tr;
  assert_int_equal(ref_flat(0.01, &tr), PX_OK);
  px_err e = {0};
  mbd_station *s = NULL;
  assert_int_equal(mbd_create(&c, &tr, &s, &e), PX_OK);
  double h = c.mbd.step_s;
  for (int i = 0; i < 9; i++) {
    double x[4] = {-0.02 + 0.01 * (i % 3), 0.1 + 0.15 * (i / 3), 0, 0}, x2[4], qdd[2];
    assert_int_equal(mbd_set_state(s, 0.0, x, &e), PX_OK);
    assert_int_equal(mbd_step(s, &e), PX_OK);
    mbd_coords(s, x2);
    analytic_accel(&c.vehicle, x, x + 2, 0.01, qdd);
    double scale = fmax(fabs(qdd[0]), fabs(qdd[1]));
    assert_true(fabs(x2[2] / h - qdd[0]) < 1e-4 * scale + 1e-6);
    assert_true(fabs(x2[3] / h - qdd[1]) < 1e-4 * scale + 1e-6);
  }
  mbd_free(s);
  terrain_free(&tr);
}

/* Row 0 of a run is the settled state; its columns mean what the analytic model's mean. */
static void row0_columns(void **st) {
  (void)st;
  cfg_config c;
  preset("paper-knm", &c);
  c.run.duration_s = 0.05;
  c.run.output_hz = 200.0;
  c.mbd.step = CFG_MBD_FIXED; /* the step count below is the fixed step's */
  c.mbd.step_s = 5e-5;
  terrain tr;
  assert_int_equal(ref_flat(0.0, &tr), PX_OK);
  trace t;
  trace_init(&t);
  px_err e = {0};
  run_stats rs;
  mbd_equilibrium eq;
  analytic_equilibrium aeq;
  assert_int_equal(mbd_simulate(&c, &tr, trace_sink_memory(&t), &rs, &eq, &e), PX_OK);
  assert_int_equal(analytic_equilibrium_solve(&c.vehicle, 0.0, &aeq, &e), PX_OK);
  assert_int_equal(t.n, 11);
  for (size_t k = 0; k < t.n; k++)
    assert_true(t.col[TR_T][k] == (double)k / 200.0);
  double row[TR_NCOL], x4[4] = {aeq.theta, aeq.phi, 0, 0};
  analytic_row(&c.vehicle, 0.0, 0.0, x4, row);
  const double tol[TR_NCOL] = {0,    0,    1e-7, 1e-7, 1e-9, 1e-9, 1e-3,
                               1e-3, 1e-7, 1e-7, 1.0,  1e-3, 3e-3};
  /* angles as the settle test; tyre force kt = 8e6 N/m times z1's 1e-7 m; torque k phi;
     a_z at x = L = 3 m: L times the theta_ddot tolerance */
  for (int j = 0; j < TR_NCOL; j++) {
    double d = fabs(t.col[j][0] - row[j]);
    if (d > tol[j])
      printf("  column %s: mbd %.12g analytic %.12g\n", trace_columns[j], t.col[j][0], row[j]);
    assert_true(d <= tol[j]);
  }
  assert_true(rs.steps ==
              10 * 100 + 1); /* 100 steps per 5 ms row, one more for the last acceleration */
  assert_true(rs.tire.rows == 11 && rs.tire.tensile_rows == 0);
  assert_true(rs.settle_s > 0 && rs.wall_s > 0);
  trace_free(&t);
  terrain_free(&tr);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(settle_paper_knm),     cmocka_unit_test(settle_paper_printed_k),
      cmocka_unit_test(settle_other_station), cmocka_unit_test(settle_is_step_independent),
      cmocka_unit_test(hinge_signs),          cmocka_unit_test(accel_from_rest),
      cmocka_unit_test(row0_columns),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
