/* The hydro-gas strut in MuJoCo (preset paper-hsu), applied between its anchor points from
 * MuJoCo's own kinematics; checked against the test's own geometry:
 *   statics: the settled phi is the 0.2601 rad;
 *   energy: bleed and orifices off, flat ground, T + V from the config's masses and MuJoCo's
 *   body states, the gas potential from the test's own strut length
 *     l(phi) = |0.25 (sin(42 deg + phi + 120 deg), -cos(...)) - (-0.55, 0.35)|,
 *   is conserved by rk4 at its default 1 ms: no drift, a small oscillation. */
#include "mjref.h"
#include "vehicle.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

static double length(double phi) {
  double psi = (42.0 + 120.0) * M_PI / 180.0 + phi;
  return hypot(0.25 * sin(psi) + 0.55, -0.25 * cos(psi) - 0.35);
}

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
  double gas = vehicle_hydrogas_energy(&p->station[0].hg, length(0.0) - length(x[1]));
  return E + gas + 0.5 * p->station[0].kt * (z1 - Y) * (z1 - Y);
}

/* T + V over 5 s from the settled state released by 0.01 rad in phi, dampers off, rk4 at h:
 * its least-squares slope and largest excursion, each over the release energy */
static void drift(cfg_config *c, double h, double *slope_rel, double *osc_rel) {
  cfg_hydrogas *g = &c->vehicle.station[0].hg;
  g->c_lin = g->K_comp = g->K_reb = 0.0;
  c->mujoco.step_s = h;
  terrain tr;
  px_err e = {0};
  assert_int_equal(mjref_flat(0.0, &tr), PX_OK);
  mujoco_station *s = NULL;
  mujoco_equilibrium eq;
  assert_int_equal(mujoco_create(c, &tr, &s, &e), PX_OK);
  assert_int_equal(mujoco_settle(s, &eq, &e), PX_OK);
  double E_eq = energy(s, c, 0.0);
  double x0[4] = {eq.theta, eq.phi + 0.01, 0, 0};
  assert_int_equal(mujoco_set_state(s, 0.0, x0, &e), PX_OK);
  double E0 = energy(s, c, 0.0), scale = E0 - E_eq;
  double st_ = 0, se = 0, stt = 0, ste = 0, emax = 0;
  long n = 0, per = lround(1e-3 / h);
  for (long i = 0; i <= 5000 * per; i++) {
    double t = mujoco_time(s), E = energy(s, c, 0.0);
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
  printf("  rk4 %g s: release energy %.4g J; |E - E0| at most %.3g of it; drift %.3g of it per "
         "second\n",
         h, scale, emax / scale, slope / scale);
  assert_true(scale > 10.0);
  *slope_rel = slope / scale;
  *osc_rel = emax / scale;
  mujoco_free(s);
  terrain_free(&tr);
}

static void strut_statics_and_energy(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-hsu", &c, &e), PX_OK);
  terrain tr;
  assert_int_equal(mjref_flat(0.0, &tr), PX_OK);
  mujoco_station *s = NULL;
  mujoco_equilibrium eq;
  assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_OK);
  assert_int_equal(mujoco_settle(s, &eq, &e), PX_OK);
  printf("  MuJoCo settles at theta %.7f rad, phi %.7f rad (issue: phi 0.2601)\n", eq.theta,
         eq.phi);
  assert_true(fabs(eq.phi - 0.2601) < 5e-5);
  mujoco_free(s);

  terrain_free(&tr);
  /* RK4 takes a little energy from the 150 rad/s hop mode (|R(i w h)| < 1): its share of this
     small release (34 J, mostly the hop's) is larger than in the torsion bar's test; it falls
     with the step as the method's dissipation does */
  double d1, o1, d2, o2;
  drift(&c, 1e-3, &d1, &o1);
  drift(&c, 5e-4, &d2, &o2);
  assert_true(fabs(d1) < 4e-4 && o1 < 1e-3);
  assert_true(fabs(d2) < fabs(d1) / 8.0 && o2 < o1);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(strut_statics_and_energy)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
