/* Energy oracles of docs/model.md for analytic_simulate:
 *   ct = 0, Y constant:       T + V is conserved;
 *   damping, moving terrain:  E(t) - E(0) = integral of (-ct phi'^2 + F Y') dt.
 * E and the power come from model.c (analytic_energy, analytic_power); the integrators use
 * their own fused right-hand side, so these also check the two against each other. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include "integ_common.h"

static double energy_row(const cfg_vehicle *s, const trace *tr, size_t i) {
  double q[2] = {tr->col[TR_THETA][i], tr->col[TR_PHI][i]};
  double qd[2] = {tr->col[TR_THETA_D][i], tr->col[TR_PHI_D][i]};
  return analytic_energy(s, q, qd, tr->col[TR_Y][i], NULL, NULL);
}

/* release from (theta_eq + 0.01, phi_eq + 0.05) on flat ground without damping */
static void conservation(cfg_integrator in, double rtol, double tol_rel) {
  cfg_config c = preset(in, rtol, 1e-14);
  c.vehicle.station[0].ct = 0.0;
  c.run.duration_s = 10.0;
  c.run.output_hz = 200.0;
  terrain ter;
  flat_terrain(0.0, 20.0 / 3.6, &ter);
  double q[2];
  equilibrium(&c.vehicle, 0.0, q);
  double zero[2] = {0, 0}, Vrest;
  analytic_energy(&c.vehicle, q, zero, 0.0, NULL, &Vrest);
  double x0[4] = {q[0] + 0.01, q[1] + 0.05, 0.0, 0.0};
  trace tr;
  run_stats st;
  px_err e = {0};
  int rc = run(&c, &ter, x0, &tr, &st, NULL, &e);
  if (rc) fprintf(stderr, "%s\n", e.msg);
  assert_int_equal(rc, PX_OK);
  double E0 = energy_row(&c.vehicle, &tr, 0), put_in = E0 - Vrest, dmax = 0;
  assert_true(put_in > 100.0); /* the disturbance stores kJ in the tyre and torsion bar */
  for (size_t i = 0; i < tr.n; i++) {
    double d = fabs(energy_row(&c.vehicle, &tr, i) - E0);
    if (d > dmax) dmax = d;
  }
  printf("%-12s rtol %g: E0 - V_rest = %.6g J, max |E - E0| = %.3g J (%.3g of it), %ld steps\n",
         cfg_integrator_names[in], rtol, put_in, dmax, dmax / put_in, st.steps);
  assert_true(dmax < tol_rel * put_in);
  trace_free(&tr);
  terrain_free(&ter);
}

/* BDF is not built for undamped oscillation: at rtol 1e-12 its local errors (each about
 * rtol |phi|, and phi is mostly the static 0.26 rad, not the 0.05 rad swing) add up over about
 * 150 000 steps to 2.2e-8 of the disturbance energy; at 1e-13 it is well inside 1e-8. */
static void test_conservation_bdf(void **state) {
  (void)state;
  conservation(CFG_INT_CVODE_BDF, 1e-12, 4e-8);
  conservation(CFG_INT_CVODE_BDF, 1e-13, 1e-8);
}

static void test_conservation_erk(void **state) {
  (void)state;
  conservation(CFG_INT_ARKODE_ERK, 1e-12, 1e-8);
}

/* Simpson's rule per pair of output intervals; the bump's samples fall on even output indices,
 * so Y' is constant within each pair (read at its middle) and the integrand is smooth there. */
static void balance(cfg_integrator in, double rtol, cfg_tire tire, double bump_h, double tol_rel,
                    double max_step, double hz) {
  cfg_config c = preset(in, rtol, 1e-12);
  c.vehicle.station[0].tire = tire;
  c.run.duration_s = 0.8;
  c.run.output_hz = hz;
  c.analytic.max_step_s = max_step;
  double v = 5.0;
  terrain ter;
  bump_terrain(bump_h, 1.0, 0.5, 0.01, v, &ter); /* samples every 2 ms = 20 output intervals */
  double q[2];
  equilibrium(&c.vehicle, 0.0, q);
  double x0[4] = {q[0], q[1], 0.0, 0.0};
  trace tr;
  run_stats st;
  px_err e = {0};
  int rc = run(&c, &ter, x0, &tr, &st, NULL, &e);
  if (rc) fprintf(stderr, "%s\n", e.msg);
  assert_int_equal(rc, PX_OK);
  assert_int_equal(tr.n % 2, 1);
  double h = 1.0 / c.run.output_hz, W = 0, Wabs = 0, worst = 0;
  const cfg_vehicle *s = &c.vehicle;
  double E0 = energy_row(s, &tr, 0);
  for (size_t i = 0; i + 2 < tr.n; i += 2) {
    double Yd;
    terrain_eval(&ter, tr.col[TR_T][i + 1], NULL, &Yd, NULL);
    double P[3];
    for (int j = 0; j < 3; j++) {
      size_t r = i + (size_t)j;
      double phd = tr.col[TR_PHI_D][r];
      P[j] = -s->station[0].ct * phd * phd + tr.col[TR_FT][r] * Yd;
    }
    W += h / 3.0 * (P[0] + 4 * P[1] + P[2]);
    Wabs += h / 3.0 * (fabs(P[0]) + 4 * fabs(P[1]) + fabs(P[2]));
    double d = fabs(energy_row(s, &tr, i + 2) - E0 - W);
    if (d > worst) worst = d;
  }
  printf("%-12s rtol %g %s bump %g m: energy moved %.6g J, worst |dE - W| = %.3g J (%.3g of "
         "it); %ld steps, %ld roots, tensile rows %zu\n",
         cfg_integrator_names[in], rtol, tire ? "unilateral" : "bilateral", bump_h, Wabs, worst,
         worst / Wabs, st.steps, st.root_events, st.tire.tensile_rows);
  assert_true(Wabs > 10.0);
  assert_true(worst < tol_rel * Wabs);
  if (tire == CFG_TIRE_UNILATERAL) {
    assert_true(st.root_events >= 2);
    assert_true(st.tire.tensile_rows > 0); /* lift-off visible in the bilateral spring force */
    for (size_t i = 0; i < tr.n; i++)
      assert_true(tr.col[TR_FT][i] >= 0.0);
  }
  trace_free(&tr);
  terrain_free(&ter);
}

static void test_balance_all(void **state) {
  (void)state;
  for (int in = 0; in < CFG_INT_COUNT; in++)
    balance((cfg_integrator)in, 1e-10, CFG_TIRE_BILATERAL, 0.05, 2e-8,
            in == CFG_INT_RK4 ? 5e-5 : 1e-3, 1e4);
}

/* Lift-off: the power has a kink at each contact change, which Simpson's rule on the output
 * grid resolves only to O(h^2) there; hence the finer output grid. */
static void test_unilateral_all(void **state) {
  (void)state;
  for (int in = 0; in < CFG_INT_COUNT; in++)
    balance((cfg_integrator)in, 1e-10, CFG_TIRE_UNILATERAL, 0.05, 3e-7,
            in == CFG_INT_RK4 ? 2.5e-5 : 1e-3, 4e4);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_conservation_bdf),
      cmocka_unit_test(test_conservation_erk),
      cmocka_unit_test(test_balance_all),
      cmocka_unit_test(test_unilateral_all),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
