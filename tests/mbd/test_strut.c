/* The hydro-gas strut in ODE (preset paper-hsu): the engine applies the strut between its two
 * anchor points from the bodies' own states; checked here against the test's own geometry.
 *   statics: ODE's settled phi is the 0.2601 rad;
 *   energy: with the bleed and the orifices off, on flat ground, T + V computed from the bodies'
 *   states, the gas potential from the strut length of the test's own formula
 *     l(phi) = |0.25 (sin(42 deg + phi + 120 deg), -cos(...)) - (-0.55, 0.35)|,
 *   is conserved up to the symplectic Euler oscillation, with no secular drift. */
#include "ref.h"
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

static double energy(const mbd_station *s, const cfg_vehicle *p, double Y) {
  mbd_body b[2];
  double x[4], z1;
  mbd_bodies(s, b);
  mbd_coords(s, x);
  mbd_wheel(s, NULL, &z1);
  double E = 0;
  for (int k = 0; k < 2; k++) {
    const double *v = b[k].vel_m_s, *w = b[k].omega_rad_s, *I = b[k].inertia_kgm2;
    E += 0.5 * b[k].mass_kg * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        E += 0.5 * w[i] * I[3 * i + j] * w[j];
    E += b[k].mass_kg * p->g * b[k].pos_m[2];
  }
  double gas = vehicle_hydrogas_energy(&p->station[0].hg, length(0.0) - length(x[1]));
  return E + gas + 0.5 * p->station[0].kt * (z1 - Y) * (z1 - Y);
}

static void strut_statics_and_energy(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-hsu", &c, &e), PX_OK);
  c.mbd.step = CFG_MBD_FIXED;
  c.mbd.step_s = 5e-5;
  terrain tr;
  assert_int_equal(ref_flat(0.0, &tr), PX_OK);
  mbd_station *s = NULL;
  mbd_equilibrium eq;
  assert_int_equal(mbd_create(&c, &tr, &s, &e), PX_OK);
  assert_int_equal(mbd_settle(s, &eq, &e), PX_OK);
  printf("  ODE settles at theta %.7f rad, phi %.7f rad (issue: phi 0.2601)\n", eq.theta, eq.phi);
  assert_true(fabs(eq.phi - 0.2601) < 5e-5);
  mbd_free(s);

  cfg_hydrogas *g = &c.vehicle.station[0].hg;
  g->c_lin = g->K_comp = g->K_reb = 0.0;
  assert_int_equal(mbd_create(&c, &tr, &s, &e), PX_OK);
  assert_int_equal(mbd_settle(s, &eq, &e), PX_OK);
  double E_eq = energy(s, &c.vehicle, 0.0);
  double x0[4] = {eq.theta, eq.phi + 0.01, 0, 0};
  assert_int_equal(mbd_set_state(s, 0.0, x0, &e), PX_OK);
  double E0 = energy(s, &c.vehicle, 0.0), scale = E0 - E_eq;
  double st_ = 0, se = 0, stt = 0, ste = 0, emax = 0;
  long n = 0, per = lround(1e-3 / c.mbd.step_s);
  for (long i = 0; i <= 5000; i++) {
    double t = mbd_time(s), E = energy(s, &c.vehicle, 0.0);
    st_ += t;
    se += E - E0;
    stt += t * t;
    ste += t * (E - E0);
    emax = fmax(emax, fabs(E - E0));
    n++;
    for (long j = 0; j < per; j++)
      assert_int_equal(mbd_step(s, &e), PX_OK);
  }
  double slope = (n * ste - st_ * se) / (n * stt - st_ * st_);
  printf("  release energy %.4g J; |E - E0| up to %.3g J (%.2e of it); drift %.3g J/s (%.2e of "
         "it per s)\n",
         scale, emax, emax / scale, slope, slope / scale);
  assert_true(scale > 10.0);
  /* as the torsion bar's test (test_energy.c): a bounded O(h) oscillation, no leak */
  assert_true(fabs(slope) < 1e-4 * scale);
  assert_true(emax < 1e-2 * scale);
  mbd_free(s);
  terrain_free(&tr);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(strut_statics_and_energy)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
