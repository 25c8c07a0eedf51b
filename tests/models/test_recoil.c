/* The recoil pulse in every engine against an outside balance (issue 22, section 2): the
 * station's angular momentum about the hinge O after a short pulse equals the moment of the
 * pulse's impulse plus the time integral of the other external moments about O.
 *
 * Why the whole station and not the hull alone: the hull also takes the arm's reaction at the
 * pivot P and the torsion bar's torque, internal to hull + arm, which no trace column gives
 * whole. About O the station (hull, arm and wheel) has exactly three external moments besides
 * the recoil: the hull's weight, the wheel's weight and the tyre force (the hinge's reaction
 * passes through O). So, with the sign of theta (x towards z) and M = x F_z - z F_x,
 *   H = I theta' + m1 (X z' - Z x') + J (theta' + phi')        (J the arm body's own inertia)
 *   H(t_end) - H(0) = Q_R + int_0^t_end [-m g (L/2) cos(theta) - m1 g X + F_t X] dt
 * with the wheel centre (X, Z) = (L + Lt sin(alpha) + x1, -d - Lt cos(alpha) + z1) and its
 * velocity from the paper's kinematics (docs/model.md), every value from the engine's trace at
 * 100 kHz (the integral by the trapezoidal rule). The recoil's moment does not depend on theta
 * (the bore turns with the hull): T_x F_z - T_z F_x = F_R (t_z cos(eps) - t_x sin(eps)), so
 *   Q_R = J_R (t_z cos(eps) - t_x sin(eps)),  J_R = peak (duration - rise / 2)
 * by hand: peak 2e6 N, rise 0.1 ms, duration 1 ms: J_R = 1900 N s; T = (1.5, 1.2) m, eps = 0:
 * Q_R = 2280 N m s; with eps = 30 deg: 1900 (1.2 cos 30 - 1.5 sin 30) = 549.54 N m s. The pulse
 * is short so that the station moves little during it, yet the other moments are integrated,
 * not neglected: the balance is exact up to the engines' own errors. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "models.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static cfg_config cfg;
static terrain road;

static int setup(void **state) {
  (void)state;
  px_err err = {0};
  const char *sets[] = {"run.duration_s=0.004",     "run.output_hz=1e5",
                        "recoil.fire_time_s=0.001", "recoil.rise_s=1e-4",
                        "recoil.duration_s=1e-3",   "recoil.peak_force_N=2e6",
                        "mujoco.step_s=1e-5"};
  if (cfg_load("paper-recoil", sets, 7, &cfg, &err)) {
    fprintf(stderr, "setup: %s\n", err.msg);
    return -1;
  }
  return terrain_build(&cfg.terrain, cfg.run.duration_s, &road, &err);
}

static int teardown(void **state) {
  (void)state;
  terrain_free(&road);
  return 0;
}

/* H(t_end) - H(0) - int (other moments) dt, N m s, from the engine's trace */
static double momentum_balance(const char *engine, const cfg_config *c, double J) {
  const model_ops *ops = model_find(engine);
  if (!ops) skip();
  trace tr;
  memset(&tr, 0, sizeof tr);
  px_err err = {0};
  void *m = NULL;
  model_eq eq;
  run_stats st;
  int rc = ops->create(c, &road, &m, &err);
  if (!rc) rc = ops->settle(m, &eq, &err);
  if (!rc) rc = ops->simulate(m, trace_sink_memory(&tr), &st, &err);
  ops->free(m);
  if (rc) fail_msg("%s: %s", engine, err.msg);
  const cfg_station *s = &c->vehicle.station[0];
  double M = c->vehicle.hull.m, I = c->vehicle.hull.I, g = c->vehicle.g;
  double H[2] = {0, 0}, integral = 0.0, prev = 0.0, h = 1.0 / c->run.output_hz;
  for (size_t k = 0; k < tr.n; k++) {
    double th = tr.col[TR_THETA][k], ph = tr.col[TR_PHI][k];
    double thd = tr.col[TR_THETA_D][k], phd = tr.col[TR_PHI_D][k];
    double b = s->alpha + ph + th, sb = sin(b), cb = cos(b);
    double X = s->L + s->Lt * sin(s->alpha) + tr.col[TR_X1][k];
    double Z = -s->d - s->Lt * cos(s->alpha) + tr.col[TR_Z1][k];
    double xd = (s->Lt * cb - s->L * sin(th) + s->d * cos(th)) * thd + s->Lt * cb * phd;
    double zd = (s->Lt * sb + s->L * cos(th) + s->d * sin(th)) * thd + s->Lt * sb * phd;
    double moment = -M * g * 0.5 * s->L * cos(th) - s->m1 * g * X + tr.col[TR_FT][k] * X;
    if (k > 0) integral += 0.5 * h * (prev + moment);
    prev = moment;
    double Hk = I * thd + s->m1 * (X * zd - Z * xd) + J * (thd + phd);
    if (k == 0) H[0] = Hk;
    H[1] = Hk;
  }
  assert_int_equal(tr.n, 401);
  trace_free(&tr);
  return H[1] - H[0] - integral;
}

static void check(const char *engine, const cfg_config *c, double J, double want, double tol) {
  double got = momentum_balance(engine, c, J);
  printf("%s: angular momentum balance %.9g N m s, want %.9g (rel %.3g)\n", engine, got, want,
         fabs(got - want) / want);
  if (!(fabs(got - want) <= tol * want))
    fail_msg("%s: H change less the other moments %.9g N m s, want the recoil's %.9g (rel %.3g, "
             "tolerance %.3g)",
             engine, got, want, fabs(got - want) / want, tol);
}

static void analytic_balance(void **state) {
  (void)state;
  check("analytic", &cfg, 0.0, 2280.0, 1e-6);
  cfg_config c = cfg; /* the bore raised by 30 degrees: the moment arm changes */
  c.vehicle.load[0].u.recoil.elevation_rad = 30.0 * M_PI / 180.0;
  check("analytic", &c, 0.0, 1900.0 * (1.2 * sqrt(3.0) / 2.0 - 1.5 * 0.5), 1e-6);
  c = cfg; /* the fixed-step rk4, its steps split at the corners */
  c.analytic.integrator = CFG_INT_RK4;
  check("analytic", &c, 0.0, 2280.0, 1e-6);
}

static void ode_balance(void **state) {
  (void)state;
  check("ode", &cfg, cfg.mbd.arm_inertia_kgm2, 2280.0, 2e-4);
  cfg_config c = cfg;
  c.vehicle.load[0].u.recoil.elevation_rad = 30.0 * M_PI / 180.0;
  check("ode", &c, c.mbd.arm_inertia_kgm2, 1900.0 * (1.2 * sqrt(3.0) / 2.0 - 1.5 * 0.5), 2e-4);
}

static void mujoco_balance(void **state) {
  (void)state;
  check("mujoco", &cfg, cfg.mujoco.arm_inertia_kgm2, 2280.0, 1e-6);
  cfg_config c = cfg;
  c.vehicle.load[0].u.recoil.elevation_rad = 30.0 * M_PI / 180.0;
  check("mujoco", &c, c.mujoco.arm_inertia_kgm2, 1900.0 * (1.2 * sqrt(3.0) / 2.0 - 1.5 * 0.5),
        1e-6);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(analytic_balance),
                                     cmocka_unit_test(ode_balance),
                                     cmocka_unit_test(mujoco_balance)};
  return cmocka_run_group_tests(tests, setup, teardown);
}
