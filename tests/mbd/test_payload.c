/* The crane payload (issue 22) in ODE: a third body hinged to the hull at the boom tip (a rigid
 * cable), the sheave a torque pair on that hinge. Its statics are the issue's (theta = -0.0310
 * rad, phi = 0.3647 rad, from an independent computation), the cable hangs plumb, and with the
 * dampers off T + V of the three bodies, computed from their states
 *   T = sum (m |v|^2 + w . I w) / 2,   V = sum m g z + k phi^2 / 2 + kt (z1 - Y)^2 / 2
 * is conserved up to the symplectic Euler oscillation (as mbd_energy for two bodies); with the
 * sheave on it falls. The engine's model refuses the payload (models_registry): this is the
 * station builder's own physics. */
#include "ref.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

static cfg_config payload_config(void) {
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  cfg_vehicle *v = &c.vehicle;
  v->nload = 1;
  v->load[0] = (cfg_ext_load){.kind = CFG_LOAD_CRANE_PAYLOAD, .x_m = 2.0, .z_m = 1.5};
  v->load[0].u.crane.mass_kg = 500.0;
  v->load[0].u.crane.cable_m = 2.0;
  v->load[0].u.crane.damping_Nms = 50.0;
  return c;
}

static double energy(const mbd_station *s, const cfg_vehicle *p, double Y) {
  mbd_body b[3];
  double x[4], z1;
  mbd_bodies(s, b);
  assert_int_equal(mbd_payload(s, NULL, NULL, &b[2]), 1);
  mbd_coords(s, x);
  mbd_wheel(s, NULL, &z1);
  double E = 0;
  for (int k = 0; k < 3; k++) {
    const double *v = b[k].vel_m_s, *w = b[k].omega_rad_s, *I = b[k].inertia_kgm2;
    E += 0.5 * b[k].mass_kg * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        E += 0.5 * w[i] * I[3 * i + j] * w[j];
    E += b[k].mass_kg * p->g * b[k].pos_m[2];
  }
  return E + 0.5 * p->station[0].k * x[1] * x[1] + 0.5 * p->station[0].kt * (z1 - Y) * (z1 - Y);
}

static void statics_are_the_issues(void **st) {
  (void)st;
  cfg_config c = payload_config();
  terrain tr;
  px_err e = {0};
  assert_int_equal(ref_flat(0.0, &tr), PX_OK);
  mbd_station *s = NULL;
  mbd_equilibrium eq;
  if (mbd_create(&c, &tr, &s, &e)) fail_msg("%s", e.msg);
  if (mbd_settle(s, &eq, &e)) fail_msg("%s", e.msg);
  double psi = 1.0;
  assert_int_equal(mbd_payload(s, &psi, NULL, NULL), 1);
  printf("  ODE statics theta %.6f phi %.6f psi %.3g rad\n", eq.theta, eq.phi, psi);
  if (fabs(eq.theta - -0.0310) > 5e-5 || fabs(eq.phi - 0.3647) > 5e-5 || fabs(psi) > 1e-6)
    fail_msg("theta %.6f phi %.6f psi %.3g; the issue: -0.0310, 0.3647, 0", eq.theta, eq.phi, psi);
  mbd_free(s);
  terrain_free(&tr);
}

/* secs s from the settled pose with the cable swung out 0.3 rad: returns the least-squares
 * slope and the largest |E - E0| over the release energy scale, and the energy lost */
static void swing(double ct, double c_psi, double step_s, long secs, double *slope, double *emax,
                  double *drop) {
  cfg_config c = payload_config();
  c.vehicle.station[0].ct = ct;
  c.mbd.step_s = step_s;
  c.vehicle.load[0].u.crane.damping_Nms = c_psi;
  terrain tr;
  px_err e = {0};
  assert_int_equal(ref_flat(0.0, &tr), PX_OK);
  mbd_station *s = NULL;
  mbd_equilibrium eq;
  if (mbd_create(&c, &tr, &s, &e) || mbd_settle(s, &eq, &e)) fail_msg("%s", e.msg);
  double E_eq = energy(s, &c.vehicle, 0.0);
  double x0[4] = {eq.theta + 0.01, eq.phi + 0.05, 0, 0};
  assert_int_equal(mbd_set_state(s, 0.0, x0, &e), PX_OK);
  assert_int_equal(mbd_set_payload(s, 0.3, 0.0, &e), PX_OK);
  double E0 = energy(s, &c.vehicle, 0.0), scale = E0 - E_eq;
  double st_ = 0, se = 0, stt = 0, ste = 0, E = E0;
  long n = 0, per = lround(1e-3 / c.mbd.step_s);
  *emax = 0;
  for (long i = 0; i <= 1000 * secs; i++) {
    double t = mbd_time(s);
    E = energy(s, &c.vehicle, 0.0);
    st_ += t;
    se += E - E0;
    stt += t * t;
    ste += t * (E - E0);
    *emax = fmax(*emax, fabs(E - E0));
    n++;
    for (long j = 0; j < per; j++)
      if (mbd_step(s, &e)) fail_msg("%s", e.msg);
  }
  *slope = (n * ste - st_ * se) / (n * stt - st_ * st_) / scale;
  *emax /= scale;
  *drop = (E0 - E) / scale;
  printf("  ct %g c_psi %g: release energy %.3f J; |E - E0| up to %.2e of it, slope %.2e of it "
         "per s, %.3f of it lost at %ld s\n",
         ct, c_psi, scale, *emax, *slope, *drop, secs);
  mbd_free(s);
  terrain_free(&tr);
}

static void energy_with_dampers_off(void **st) {
  (void)st;
  double slope, emax, drop;
  swing(0.0, 0.0, 5e-5, 20, &slope, &emax, &drop);
  /* the bounds of mbd_energy: no secular drift above 1e-4 of the release energy per second,
   * the symplectic Euler oscillation below 1e-2 of it; over 20 s, seven of the pendulum's
   * 2.8 s periods, so that its slow oscillation is not fitted as a slope. At 5e-5 s (the fixed
   * default): measured slope -9.3e-6 per s. The ODE step loses energy on the cable's hinge
   * faster than it does on two bodies: -1.2e-4 per s at 1e-4 s (the adaptive default's largest
   * step), -9.3e-6 at 5e-5 s, -2.1e-6 at 2.5e-5 s, converging to 0 with the step: a numerical
   * loss of the engine (its constraint correction), not of the model */
  assert_true(fabs(slope) < 1e-4);
  assert_true(emax < 1e-2);
}

/* the sheave alone removes the swing's energy. By hand: the swing holds m_p g l (1 - cos 0.3)
 * = 438 J, 0.044 of the release energy; c_psi = 500 N m s/rad damps the pendulum at
 * zeta = c / (2 m_p l^2 w) = 0.057 (w = sqrt(g / l) = 2.21 rad/s), so 1 - exp(-2 zeta w 5 s) =
 * 72 % of it, 0.032, is gone at 5 s; a torque pair that leaked or fed energy would miss it */
static void sheave_dissipates(void **st) {
  (void)st;
  double slope, emax, drop;
  swing(0.0, 500.0, 5e-5, 5, &slope, &emax, &drop);
  assert_true(drop > 0.02 && drop < 0.045);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(statics_are_the_issues),
                                     cmocka_unit_test(energy_with_dampers_off),
                                     cmocka_unit_test(sheave_dissipates)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
