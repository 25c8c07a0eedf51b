/* The analytic model with issue 22's hydro-gas strut (preset paper-hsu):
 *   the issue's independent figures, to their quoted digits: l0 = 0.6372 m; the static point
 *   phi = 0.2601 rad with a strut force of 10.44 kN and a linearized arm stiffness of
 *   10.09 kN m/rad;
 *   the strut's generalized force is F dl/dphi on phi alone (a central difference of the
 *   test's own length formula, with the issue's numbers typed here);
 *   with the dampers off, T + V (the gas potential in V) is conserved by the integrators. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "integ_common.h"

#include <string.h>

static cfg_config hsu(void) {
  cfg_config c;
  px_err e = {0};
  if (cfg_preset("paper-hsu", &c, &e) != PX_OK) {
    fprintf(stderr, "cfg_preset: %s\n", e.msg);
    abort();
  }
  return c;
}

/* the strut's length from the issue's anchors: R = P + 0.25 (sin(42 deg + phi + 120 deg),
   -cos(...)), C = P + (-0.55, 0.35) */
static double length(double phi) {
  double psi = (42.0 + 120.0) * M_PI / 180.0 + phi;
  return hypot(0.25 * sin(psi) + 0.55, -0.25 * cos(psi) - 0.35);
}

static void within(const char *what, double got, double want, double half_digit) {
  printf("%s: %.6g (issue: %.6g)\n", what, got, want);
  if (!(fabs(got - want) <= half_digit)) fail_msg("%s: got %.9g, want %.9g", what, got, want);
}

static void statics_match_the_issue(void **state) {
  (void)state;
  cfg_config c = hsu();
  const cfg_station *s = &c.vehicle.station[0];
  analytic_strut_state st;
  analytic_strut(s, 0.0, 0.0, &st);
  within("l0 m", st.l0, 0.6372, 5e-5);
  within("l0 m (test's formula)", length(0.0), 0.6372, 5e-5);
  analytic_equilibrium eq;
  px_err e = {0};
  assert_int_equal(analytic_equilibrium_solve(&c.vehicle, 0.0, &eq, &e), PX_OK);
  within("static phi rad", eq.phi, 0.2601, 5e-5);
  analytic_strut(s, eq.phi, 0.0, &st);
  within("strut force N", st.F, 10.44e3, 5.0);
  within("arm stiffness N m/rad", st.k_arm, 10.09e3, 5.0);
  /* dl/dphi and the stiffness from the test's own length, by central differences */
  double h = 1e-5, dl = (length(eq.phi + h) - length(eq.phi - h)) / (2 * h);
  within("dl/dphi m/rad", st.dl, dl, 1e-8);
  analytic_strut_state p, m;
  analytic_strut(s, eq.phi + h, 0.0, &p);
  analytic_strut(s, eq.phi - h, 0.0, &m);
  within("-dQ/dphi N m/rad", st.k_arm, -(p.Q - m.Q) / (2 * h), 1e-3);
  /* the model's equations: phi's generalized force carries Q, theta's does not */
  double q[2] = {eq.theta, eq.phi}, zero[2] = {0, 0}, f[2], g[2];
  cfg_vehicle off = c.vehicle;
  off.station[0].hg.p0 = off.station[0].hg.patm = 0.0; /* no gas force: F_gas = 0 */
  analytic_forces(&c.vehicle, q, zero, 0.0, f);
  analytic_forces(&off, q, zero, 0.0, g);
  within("f_theta without the gas", g[0], f[0], 1e-9);
  within("f_phi - f_phi(no gas) N m", f[1] - g[1], st.Q, 1e-6);
  /* the trace's element column is Q */
  double row[TR_NCOL], x[4] = {eq.theta, eq.phi, 0.0, 0.0};
  analytic_row(&c.vehicle, 0.0, 0.0, x, row);
  within("strut_torque_Nm", row[TR_TQ], st.Q, 1e-9);
}

static double energy_row(const cfg_vehicle *s, const trace *tr, size_t i) {
  double q[2] = {tr->col[TR_THETA][i], tr->col[TR_PHI][i]};
  double qd[2] = {tr->col[TR_THETA_D][i], tr->col[TR_PHI_D][i]};
  return analytic_energy(s, q, qd, tr->col[TR_Y][i], NULL, NULL);
}

/* released from (theta_eq, phi_eq + 0.01) on flat ground, bleed and orifices off: the arm and
   the hull swing in both modes within the arm's range (a larger release, 0.05 rad, stores kJ in
   the tyre, throws the hull and swings the arm past full rebound, where the strut's preload
   drives it on: no unit has a rebound stop in the issue's model) */
static void energy_conserved_with_dampers_off(void **state) {
  (void)state;
  cfg_config c = hsu();
  cfg_hydrogas *g = &c.vehicle.station[0].hg;
  g->c_lin = g->K_comp = g->K_reb = 0.0;
  c.analytic.integrator = CFG_INT_ARKODE_ERK;
  c.analytic.rtol = 1e-12;
  c.analytic.atol = 1e-14;
  c.run.duration_s = 5.0;
  c.run.output_hz = 200.0;
  terrain ter;
  flat_terrain(0.0, 20.0 / 3.6, &ter);
  double q[2];
  equilibrium(&c.vehicle, 0.0, q);
  double zero[2] = {0, 0}, Vrest;
  analytic_energy(&c.vehicle, q, zero, 0.0, NULL, &Vrest);
  double x0[4] = {q[0], q[1] + 0.01, 0.0, 0.0};
  trace tr;
  run_stats st;
  px_err e = {0};
  int rc = run(&c, &ter, x0, &tr, &st, NULL, &e);
  if (rc) fprintf(stderr, "%s\n", e.msg);
  assert_int_equal(rc, PX_OK);
  double E0 = energy_row(&c.vehicle, &tr, 0), put_in = E0 - Vrest, dmax = 0, swing = 0;
  for (size_t i = 0; i < tr.n; i++) {
    dmax = fmax(dmax, fabs(energy_row(&c.vehicle, &tr, i) - E0));
    swing = fmax(swing, fabs(tr.col[TR_PHI][i] - q[1]));
  }
  printf("strut, dampers off: E0 - V_rest = %.6g J, max |E - E0| = %.3g J (%.3g of it), phi "
         "swing %.3g rad\n",
         put_in, dmax, dmax / put_in, swing);
  assert_true(put_in > 10.0);
  assert_true(swing > 0.009 && swing < 0.2); /* undamped, inside the arm's range */
  assert_true(dmax < 1e-8 * put_in);
  trace_free(&tr);
  terrain_free(&ter);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(statics_match_the_issue),
      cmocka_unit_test(energy_conserved_with_dampers_off),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
