/* The crane payload (issue 22, section 3) in the analytic model: the statics the issue quotes
 * (theta = -0.0310 rad, phi = 0.3647 rad, from an independent computation), the 3-DOF equations
 * against their own energy (conserved with the dampers off, a test-local RK4 over the
 * right-hand side) and power balance (the sheave's -c_psi (psi' - theta')^2 with the dampers
 * on), the n-DOF functions equal to the paper's two without a payload, and three modes. */
#include "amt.h"

/* paper-knm with the issue's payload: m_p 500 kg, B (2.0, 1.5) m, l 2.0 m, c_psi 50 N m s/rad */
static cfg_vehicle payload_vehicle(void) {
  cfg_vehicle v = amt_preset("paper-knm");
  v.nload = 1;
  v.load[0] = (cfg_ext_load){.kind = CFG_LOAD_CRANE_PAYLOAD, .x_m = 2.0, .z_m = 1.5};
  v.load[0].u.crane.mass_kg = 500.0;
  v.load[0].u.crane.cable_m = 2.0;
  v.load[0].u.crane.damping_Nms = 50.0;
  return v;
}

static void statics_are_the_issues(void **state) {
  (void)state;
  cfg_vehicle v = payload_vehicle();
  assert_int_equal(analytic_ndof(&v), 3);
  double q[3];
  int it = 0;
  px_err e = {0, ""};
  if (analytic_statics_n(&v, 0.0, q, &it, &e)) fail_msg("%s", e.msg);
  if (fabs(q[0] - -0.0310) > 5e-5 || fabs(q[1] - 0.3647) > 5e-5 || fabs(q[2]) > 1e-12)
    fail_msg("statics theta %.6f phi %.6f psi %.3g rad; the issue: -0.0310, 0.3647, 0", q[0], q[1],
             q[2]);
  /* the engines that do not apply the payload refuse it */
  assert_int_equal(analytic_statics_n(&v, 0.0, q, &it, &e), PX_OK);
  cfg_vehicle w = v;
  w.load[0].kind = CFG_LOAD_RECOIL_PULSE;
  assert_int_equal(analytic_statics_n(&w, 0.0, q, &it, &e), PX_EINPUT);
}

/* without a payload the n-DOF functions are the paper's two */
static void two_dof_without_payload(void **state) {
  (void)state;
  cfg_vehicle v = amt_preset("paper-knm");
  assert_int_equal(analytic_ndof(&v), 2);
  double q[2] = {0.01, 0.3}, qd[2] = {0.2, -1.0}, a2[2], an[2];
  analytic_accel(&v, q, qd, 0.01, a2);
  assert_int_equal(analytic_accel_n(&v, q, qd, 0.01, an), 0);
  for (int i = 0; i < 2; i++)
    assert_true(fabs(an[i] - a2[i]) <= 1e-12 * fabs(a2[i]));
  assert_true(analytic_energy_n(&v, q, qd, 0.01, NULL, NULL) ==
              analytic_energy(&v, q, qd, 0.01, NULL, NULL));
}

typedef struct sys {
  const cfg_vehicle *v;
  double Y;
} sys;

static void rhs6(const sys *s, const double x[6], double dx[6]) {
  double qdd[3];
  assert_int_equal(analytic_accel_n(s->v, x, x + 3, s->Y, qdd), 0);
  for (int i = 0; i < 3; i++) {
    dx[i] = x[3 + i];
    dx[3 + i] = qdd[i];
  }
}

static void rk4_6(const sys *s, double h, double x[6]) {
  double k1[6], k2[6], k3[6], k4[6], y[6];
  rhs6(s, x, k1);
  for (int i = 0; i < 6; i++)
    y[i] = x[i] + 0.5 * h * k1[i];
  rhs6(s, y, k2);
  for (int i = 0; i < 6; i++)
    y[i] = x[i] + 0.5 * h * k2[i];
  rhs6(s, y, k3);
  for (int i = 0; i < 6; i++)
    y[i] = x[i] + h * k3[i];
  rhs6(s, y, k4);
  for (int i = 0; i < 6; i++)
    x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

/* 4 s from the static point with the cable swung out 0.3 rad and the hull pitching, on a flat
 * road: with ct = c_psi = 0 the energy stays (RK4 at 1e-4 s: its own error is ~1e-10 of the
 * swing); with the dampers on, E(t) - E(0) is the integral of analytic_power_n */
static double run(const cfg_vehicle *v, double *dissipated, double *swing) {
  double q[3];
  px_err e = {0, ""};
  if (analytic_statics_n(v, 0.0, q, NULL, &e)) fail_msg("%s", e.msg);
  double x[6] = {q[0], q[1], 0.3, 0.05, 0.0, 0.0}, h = 1e-4;
  sys s = {v, 0.0};
  double E0 = analytic_energy_n(v, x, x + 3, 0.0, NULL, NULL), W = 0.0, dev = 0.0;
  double P = analytic_power_n(v, x, x + 3, 0.0, 0.0);
  *swing = 0.0;
  for (int k = 0; k < 40000; k++) {
    rk4_6(&s, h, x);
    double Pn = analytic_power_n(v, x, x + 3, 0.0, 0.0), T;
    W += 0.5 * h * (P + Pn); /* the work of the dampers, trapezoidal */
    P = Pn;
    double E = analytic_energy_n(v, x, x + 3, 0.0, &T, NULL);
    dev = fmax(dev, fabs(E - E0 - W));
    *swing = fmax(*swing, T);
  }
  *dissipated = -W;
  return dev;
}

static void energy_with_dampers_off(void **state) {
  (void)state;
  cfg_vehicle v = payload_vehicle();
  v.station[0].ct = 0.0;
  v.load[0].u.crane.damping_Nms = 0.0;
  double W, swing, dev = run(&v, &W, &swing);
  assert_true(swing > 100.0); /* the payload swings: m_p g l (1 - cos 0.3) = 438 J */
  assert_true(W == 0.0);
  if (dev > 1e-8 * swing) fail_msg("energy drift %.3g J of a swing of %.3g J", dev, swing);
}

static void power_balance_with_dampers(void **state) {
  (void)state;
  cfg_vehicle v = payload_vehicle();
  v.station[0].ct = 0.0; /* the sheave alone: its torque pair's power */
  v.load[0].u.crane.damping_Nms = 500.0;
  double W, swing, dev = run(&v, &W, &swing);
  assert_true(W > 1.0);
  if (dev > 1e-6 * W) fail_msg("balance off by %.3g J of %.3g J dissipated", dev, W);
}

/* three modes, the pendulum's near sqrt(g / l) / 2 pi = 0.352 Hz (independent undamped
 * eigenvalues of K - w^2 M at the static point, M and K of the issue's formulas by hand and
 * finite differences of the potential: 0.35145, 1.6868 and 25.193 Hz, to 0.5 %) */
static void three_modes(void **state) {
  (void)state;
  cfg_vehicle v = payload_vehicle();
  double q[3];
  px_err e = {0, ""};
  if (analytic_statics_n(&v, 0.0, q, NULL, &e)) fail_msg("%s", e.msg);
  v.station[0].ct = 0.0;
  v.load[0].u.crane.damping_Nms = 0.0;
  analytic_mode m[6];
  int n = 0;
  if (analytic_modes_n(&v, q, 0.0, m, &n, &e)) fail_msg("%s", e.msg);
  assert_int_equal(n, 3);
  const double want[3] = {0.35145, 1.6868, 25.193};
  for (int i = 0; i < 3; i++)
    if (fabs(m[i].fn_hz - want[i]) > 5e-3 * want[i])
      fail_msg("mode %d: %.5g Hz; independent %.5g Hz", i + 1, m[i].fn_hz, want[i]);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(statics_are_the_issues), cmocka_unit_test(two_dof_without_payload),
      cmocka_unit_test(energy_with_dampers_off), cmocka_unit_test(power_balance_with_dampers),
      cmocka_unit_test(three_modes)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
