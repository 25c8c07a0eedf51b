/* mbd_energy: with ct = 0 on flat ground, T + V computed from the bodies' states
 *   T = sum (m |v|^2 + w . I w) / 2
 *   V = m g z_hull + m1 g z_wheel + k phi^2 / 2 + kt (z1 - Y)^2 / 2
 * is conserved by the engine up to the symplectic Euler oscillation: no secular drift. */
#include "ref.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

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
  return E + 0.5 * p->station[0].k * x[1] * x[1] + 0.5 * p->station[0].kt * (z1 - Y) * (z1 - Y);
}

static void conserved(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  c.vehicle.station[0].ct = 0.0;
  terrain tr;
  assert_int_equal(ref_flat(0.0, &tr), PX_OK);
  mbd_station *s = NULL;
  mbd_equilibrium eq;
  assert_int_equal(mbd_create(&c, &tr, &s, &e), PX_OK);
  assert_int_equal(mbd_settle(s, &eq, &e), PX_OK);
  double E_eq = energy(s, &c.vehicle, 0.0);
  double x0[4] = {eq.theta + 0.01, eq.phi + 0.05, 0, 0};
  assert_int_equal(mbd_set_state(s, 0.0, x0, &e), PX_OK);
  double E0 = energy(s, &c.vehicle, 0.0), scale = E0 - E_eq;
  /* least-squares slope of E(t) over 5 s, sampled every 1 ms */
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
  printf("  release energy %.3f J; |E - E0| up to %.3g J (%.2e of it); drift %.3g J/s (%.2e of "
         "it per s)\n",
         scale, emax, emax / scale, slope, slope / scale);
  /* symplectic Euler keeps a bounded O(h) energy error without secular drift: measured 3.9e-3
   * of the release energy as oscillation and 1.2e-6 per second as fitted slope (the fit of an
   * oscillation over 5 s, and the joints' ERP/CFM correction). A drift of 1e-4 of it per second
   * (0.3 % over a 30 s run) would be a real leak: 80 times what is measured */
  assert_true(fabs(slope) < 1e-4 * scale);
  assert_true(emax < 1e-2 * scale);
  mbd_free(s);
  terrain_free(&tr);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(conserved)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
