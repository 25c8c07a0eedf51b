/* mujoco_energy: with the damper off (ct = 0) on flat ground, T + V computed here from the
 * config's masses and inertias and MuJoCo's body positions and velocities,
 *   T = sum (m |v|^2 + I_yy w^2) / 2     (hull: I - m (L/2)^2 about its centre of mass;
 *                                          arm: [mujoco] arm_inertia_kgm2 about the wheel)
 *   V = m g z_hull + m1 g z_wheel + k phi^2 / 2 + kt (z1 - Y)^2 / 2
 * is conserved: no secular drift, and the oscillation of RK4's O(h^4) error small. Released
 * 0.01 rad / 0.05 rad from the settled state, 5 s: rk4 at its default 1 ms, euler at 5e-5 s. */
#include "mjref.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

static double energy(const mujoco_station *s, const cfg_config *c, double Y) {
  const cfg_vehicle *p = &c->vehicle;
  mujoco_body b[2];
  double x[4], z1;
  mujoco_bodies(s, b);
  mujoco_coords(s, x);
  mujoco_wheel(s, NULL, &z1);
  const double mass[2] = {p->hull.m, p->station[0].m1};
  const double iyy[2] = {p->hull.I - p->hull.m * 0.25 * p->station[0].L * p->station[0].L,
                         c->mujoco.arm_inertia_kgm2};
  double E = 0;
  for (int k = 0; k < 2; k++) {
    const double *v = b[k].vel_m_s;
    E += 0.5 * mass[k] * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    E += 0.5 * iyy[k] * b[k].omega_rad_s * b[k].omega_rad_s;
    E += mass[k] * p->g * b[k].pos_m[2];
  }
  return E + 0.5 * p->station[0].k * x[1] * x[1] + 0.5 * p->station[0].kt * (z1 - Y) * (z1 - Y);
}

static void conserved_with(cfg_mj_integrator integ, double h, double drift_tol, double osc_tol) {
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  c.vehicle.station[0].ct = 0.0;
  c.mujoco.integrator = integ;
  c.mujoco.step_s = h;
  terrain tr;
  assert_int_equal(mjref_flat(0.0, &tr), PX_OK);
  mujoco_station *s = NULL;
  mujoco_equilibrium eq;
  assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_OK);
  assert_int_equal(mujoco_settle(s, &eq, &e), PX_OK);
  double E_eq = energy(s, &c, 0.0);
  double x0[4] = {eq.theta + 0.01, eq.phi + 0.05, 0, 0};
  assert_int_equal(mujoco_set_state(s, 0.0, x0, &e), PX_OK);
  double E0 = energy(s, &c, 0.0), scale = E0 - E_eq;
  /* least-squares slope of E(t) over 5 s, every 1 ms */
  double st_ = 0, se = 0, stt = 0, ste = 0, emax = 0;
  long n = 0, per = lround(1e-3 / h);
  for (long i = 0; i <= 5000 * per; i++) {
    double t = mujoco_time(s), E = energy(s, &c, 0.0);
    emax = fmax(emax, fabs(E - E0));
    if (i % per == 0) {
      st_ += t;
      se += E - E0;
      stt += t * t;
      ste += t * (E - E0);
      n++;
    }
    if (mujoco_step(s, &e)) fail_msg("%s", e.msg);
  }
  double slope = (n * ste - st_ * se) / (n * stt - st_ * st_);
  printf("  integrator %d: release energy %.6g J; |E - E0| at most %.3g of it; drift %.3g J/s "
         "(%.3g of it per second)\n",
         (int)integ, scale, emax / scale, slope, slope / scale);
  assert_true(scale > 1000.0);
  assert_true(fabs(slope) / scale < drift_tol);
  assert_true(emax / scale < osc_tol);
  mujoco_free(s);
  terrain_free(&tr);
}

static void conserved_rk4(void **st) {
  (void)st;
  /* measured: drift -4.8e-5 of the release energy per second (RK4's own damping of the
     150 rad/s hop mode, |R(i w h)| < 1), oscillation 2.4e-4; bounds twice and four times that.
     The ODE model's bound is 1e-4 per second too (0.3 % over 30 s would be a real leak). */
  conserved_with(CFG_MJ_RK4, 1e-3, 1e-4, 1e-3);
}

static void conserved_euler(void **st) {
  (void)st;
  /* semi-implicit Euler at the ODE model's 5e-5 s. In generalized coordinates with M(q) it is
     not symplectic (ODE's maximal coordinates have constant body masses): measured, the energy
     grows by 4.8e-4 of the release energy per second at 5e-5 s and 2.6e-4 at 2.5e-5 s (first
     order, the method's), oscillating within 6.3e-3; bounds twice that */
  conserved_with(CFG_MJ_EULER, 5e-5, 1e-3, 1.3e-2);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(conserved_rk4),
      cmocka_unit_test(conserved_euler),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
