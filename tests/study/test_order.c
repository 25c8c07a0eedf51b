/* study_order: the study's least-squares order fit (study_fit_loglog) on problems with a
 * closed-form solution; the fit over the asymptotic range (study_fit_asymptotic) and Richardson
 * extrapolation (study_richardson) on synthetic ladders whose order and limit are known.
 *
 *   theta'' = -(k / I) theta,  theta(0) = A, theta'(0) = 0:  theta(t) = A cos(w t), w^2 = k / I
 *
 * built in ODE itself (one body on a hinge to the world at its centre of mass, the torsional
 * spring torque -k theta applied before every dWorldStep) and integrated by a classic RK4 written
 * here. Symplectic Euler started away from equilibrium is first order; RK4 is fourth order.
 */
#include "study.h"

#include <ode/ode.h>

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

static const double kI = 2.0, kK = 2.0 * 4.0 * M_PI * M_PI; /* w = 2 pi rad/s: 1 Hz */
static const double kA = 0.1, kT = 2.0;                     /* amplitude rad, span s */

/* max over the steps of |theta_h(t_n) - A cos(w t_n)| with ODE's dWorldStep */
static double ode_oscillator_error(double h) {
  dWorldID world = dWorldCreate();
  dWorldSetGravity(world, 0, 0, 0);
  dBodyID b = dBodyCreate(world);
  dMass m;
  dMassSetZero(&m);
  dMassSetParameters(&m, 1.0, 0, 0, 0, kI, kI, kI, 0, 0, 0);
  dBodySetMass(b, &m);
  dBodySetPosition(b, 0, 0, 0);
  dJointID j = dJointCreateHinge(world, 0);
  dJointAttach(j, b, 0);
  dJointSetHingeAnchor(j, 0, 0, 0);
  dJointSetHingeAxis(j, 0, 1, 0);
  /* displace by A about the hinge axis: the hinge reads relative to the attach pose */
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0, 1, 0, kA);
  dBodySetRotation(b, R);
  double a0 = dJointGetHingeAngle(j); /* +A or -A by ODE's sign convention */
  assert_true(fabs(fabs(a0) - kA) < 1e-12);
  double w = sqrt(kK / kI), emax = 0;
  long n = lround(kT / h);
  for (long i = 1; i <= n; i++) {
    dJointAddHingeTorque(j, -kK * dJointGetHingeAngle(j));
    dWorldStep(world, h);
    double e = fabs(dJointGetHingeAngle(j) - a0 * cos(w * (double)i * h));
    if (e > emax) emax = e;
  }
  dWorldDestroy(world);
  return emax;
}

static void rhs(const double y[2], double f[2]) {
  f[0] = y[1];
  f[1] = -(kK / kI) * y[0];
}

static double rk4_oscillator_error(double h) {
  double y[2] = {kA, 0}, w = sqrt(kK / kI), emax = 0;
  long n = lround(kT / h);
  for (long i = 1; i <= n; i++) {
    double k1[2], k2[2], k3[2], k4[2], t[2];
    rhs(y, k1);
    for (int c = 0; c < 2; c++)
      t[c] = y[c] + 0.5 * h * k1[c];
    rhs(t, k2);
    for (int c = 0; c < 2; c++)
      t[c] = y[c] + 0.5 * h * k2[c];
    rhs(t, k3);
    for (int c = 0; c < 2; c++)
      t[c] = y[c] + h * k3[c];
    rhs(t, k4);
    for (int c = 0; c < 2; c++)
      y[c] += h / 6.0 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
    double e = fabs(y[0] - kA * cos(w * (double)i * h));
    if (e > emax) emax = e;
  }
  return emax;
}

/* the fit itself on exact power laws, and its R^2 on a scattered set */
static void test_fit_exact(void **state) {
  (void)state;
  double h[5], e[5];
  for (int i = 0; i < 5; i++) {
    h[i] = 1e-2 / ldexp(1.0, i);
    e[i] = 3.0 * h[i] * h[i];
  }
  study_fit f;
  assert_int_equal(study_fit_loglog(h, e, 5, &f), 5);
  assert_true(fabs(f.order - 2.0) < 1e-12);
  assert_true(fabs(f.intercept - log10(3.0)) < 1e-12);
  assert_true(fabs(f.r2 - 1.0) < 1e-12);
  /* a point with zero error and a NaN are skipped, not fitted */
  e[1] = 0.0;
  e[3] = NAN;
  assert_int_equal(study_fit_loglog(h, e, 5, &f), 3);
  assert_true(fabs(f.order - 2.0) < 1e-12);
  /* scatter lowers R^2: log10 e = 0, 1, 0, 1 against x = 0..3 has slope 0.2, R^2 0.2 */
  double hx[4] = {1, 10, 100, 1000}, ey[4] = {1, 10, 1, 10};
  study_fit_loglog(hx, ey, 4, &f);
  assert_true(fabs(f.order - 0.2) < 1e-12);
  assert_true(fabs(f.r2 - 0.2) < 1e-12);
  /* one point: no fit */
  assert_int_equal(study_fit_loglog(hx, ey, 1, &f), 1);
  assert_true(isnan(f.order) && isnan(f.r2));
}

static void test_ode_world_first_order(void **state) {
  (void)state;
  dInitODE2(0);
  double h[6], e[6];
  for (int i = 0; i < 6; i++) {
    h[i] = 2e-3 / ldexp(1.0, i);
    e[i] = ode_oscillator_error(h[i]);
  }
  dCloseODE();
  study_fit f;
  study_fit_loglog(h, e, 6, &f);
  print_message("dWorldStep on the oscillator: order %.4f, R^2 %.6f, errors %.3g .. %.3g rad\n",
                f.order, f.r2, e[0], e[5]);
  assert_true(fabs(f.order - 1.0) < 0.2);
  assert_true(f.r2 > 0.99);
}

static void test_rk4_fourth_order(void **state) {
  (void)state;
  double h[5], e[5];
  for (int i = 0; i < 5; i++) {
    h[i] = 0.05 / ldexp(1.0, i);
    e[i] = rk4_oscillator_error(h[i]);
  }
  study_fit f;
  study_fit_loglog(h, e, 5, &f);
  print_message("rk4 on the oscillator: order %.4f, R^2 %.6f, errors %.3g .. %.3g rad\n", f.order,
                f.r2, e[0], e[4]);
  assert_true(fabs(f.order - 4.0) < 0.2);
  assert_true(f.r2 > 0.99);
}

/* ---------------------------------------------------------------- the asymptotic range */

enum { NR = 7 }; /* h_k = 1e-3 / 2^k, k < NR */

/* e(h) = C h^p on the fine rungs k >= 2 (h_2 = 2.5e-4); the coarsest two pre-asymptotic: either another
 * power q (continuous at h_2) or C h^p + K h^(p+1) with K h_0 = 20 (the h^(p+1) term 20x the
 * leading one at h_0) */
static void ladder(double p, int kind, double h[NR], double e[NR]) {
  const double C = 0.05 / pow(2.5e-4, p); /* e(h_2) = 0.05: differences well above rounding */
  for (int k = 0; k < NR; k++) {
    h[k] = 1e-3 / ldexp(1.0, k);
    e[k] = C * pow(h[k], p);
  }
  for (int k = 0; k < 2; k++) {
    if (kind == 0)
      e[k] = C * pow(h[2], p) * pow(h[k] / h[2], p / 3.0);
    else
      e[k] += C * (20.0 / h[0]) * pow(h[k], p + 1.0);
  }
}

/* order p recovered over the five pure rungs, not the biased all-rung slope */
static void check_recovers(double p, int kind) {
  double h[NR], e[NR];
  ladder(p, kind, h, e);
  study_asym a;
  assert_int_equal(study_fit_asymptotic(h, e, NR, 0.15, &a), NR - 2);
  print_message("p = %g, kind %d: order %.12f over %d rungs (all rungs %.4f)\n", p, kind,
                a.fit.order, a.fit.n, a.all.order);
  assert_true(a.asymptotic);
  assert_true(fabs(a.fit.order - p) < 1e-9);
  assert_int_equal(a.first_used, 2);
  assert_int_equal(a.nrungs, NR);
  assert_true(fabs(a.h[a.first_used] - 2.5e-4) < 1e-18);
  for (int k = 2; k + 1 < NR; k++) /* the pure rungs' local orders are p exactly */
    assert_true(fabs(a.local_order[k] - p) < 1e-9);
  assert_true(fabs(a.all.order - p) > 0.15 * p); /* the old fit would have been biased */
}

static void test_asymptotic_recovers_order(void **state) {
  (void)state;
  check_recovers(1.0, 0);
  check_recovers(1.0, 1);
  check_recovers(4.0, 0);
  check_recovers(4.0, 1);
  /* the rungs in any order (finest first) and a step ratio of 3: the general log ratio */
  double h[5], e[5];
  for (int k = 0; k < 5; k++) {
    h[k] = 1e-4 * pow(3.0, k);
    e[k] = 0.5 * h[k] * h[k];
  }
  study_asym a;
  assert_int_equal(study_fit_asymptotic(h, e, 5, 0.15, &a), 5);
  assert_true(fabs(a.fit.order - 2.0) < 1e-9 && fabs(a.local_order[0] - 2.0) < 1e-9);
  assert_true(a.h[0] > a.h[4]);
}

/* D(h) = D0 + sign C h^p with a pre-asymptotic coarse pair: the order from the differences
 * |D_k - D_{k+1}| = C h_k^p (1 - 2^-p) over the asymptotic range, then Richardson of the two
 * finest rungs gives D0 to rounding; the all-rung order would not */
static void test_richardson_limit(void **state) {
  (void)state;
  static const double p_true[2] = {1.0, 4.0};
  for (int i = 0; i < 2; i++) {
    for (int kind = 0; kind < 2; kind++) {
      double h[NR], e[NR], d[NR], dd[NR - 1];
      const double D0 = 1.5e-3;
      ladder(p_true[i], kind, h, e);
      for (int k = 0; k < NR; k++)
        d[k] = D0 - e[k];
      for (int k = 0; k + 1 < NR; k++)
        dd[k] = fabs(d[k] - d[k + 1]);
      study_asym a;
      assert_true(study_fit_asymptotic(h, dd, NR - 1, 0.15, &a) >= 3);
      assert_true(fabs(a.fit.order - p_true[i]) < 1e-9);
      double z = study_richardson(h[NR - 2], d[NR - 2], h[NR - 1], d[NR - 1], a.fit.order);
      double zall = study_richardson(h[NR - 2], d[NR - 2], h[NR - 1], d[NR - 1], a.all.order);
      double zprev = study_richardson(h[NR - 3], d[NR - 3], h[NR - 2], d[NR - 2], a.fit.order);
      print_message("p = %g kind %d: D0 %.15g (next-coarser pair %.15g), with the all-rung "
                    "order %.6g: %.6g\n",
                    p_true[i], kind, z, zprev, a.all.order, zall);
      assert_true(fabs(z - D0) < 1e-12 * D0 + 1e-15);
      assert_true(fabs(zprev - D0) < 1e-12 * D0 + 1e-15);
      assert_true(fabs(zall - D0) > 1e-6 * D0);
    }
  }
  /* D0 = D_h + (D_h - D_2h) / (2^p - 1) by hand: D_2h = 0.3, D_h = 0.2, p = 1 -> 0.1 */
  assert_true(fabs(study_richardson(2e-4, 0.3, 1e-4, 0.2, 1.0) - 0.1) < 1e-15);
  assert_true(isnan(study_richardson(2e-4, 0.3, 1e-4, 0.2, NAN)));
  assert_true(isnan(study_richardson(2e-4, 0.3, 1e-4, 0.2, 0.0)));
}

/* The split as the study computes it (study_split_compute) on a synthetic world ladder with a
 * known limit: D(h) = D0 + C h^p, Q(h) = Q_ref (1 + D(h)), rungs h_k = 1e-3 / 2^k (k < 6,
 * coarsest first) and the user's step 5e-5 s one past them. Richardson from the two finest
 * rungs and from the next-coarser pair both give D0 exactly; the step part at the user's step is
 * C h_user^p. D0 = 1.1e-5 and C h = -5e-4 at the finest rung are the sizes of the paper-knm
 * study's peak theta'' split (docs/study.md). */
static void test_split_known_limit(void **state) {
  (void)state;
  static const double p_true[2] = {1.0, 2.0};
  for (int i = 0; i < 2; i++) {
    const double p = p_true[i], D0 = 1.1e-5, ref = 14.7, hu = 5e-5;
    const double C = -5e-4 / pow(3.125e-5, p);
    double h[7], q[7];
    for (int k = 0; k < 6; k++) {
      h[k] = 1e-3 / ldexp(1.0, k);
      q[k] = ref * (1.0 + D0 + C * pow(h[k], p));
    }
    h[6] = hu;
    q[6] = ref * (1.0 + D0 + C * pow(hu, p));
    const double arm = ref * (1.0 + D0 + C * pow(hu, p) + 2e-5);
    study_split sp;
    study_split_compute(&sp, "peak_thdd", ref, h, q, 6, 6, p, arm);
    print_message("p = %g: D0 %.12g (coarser pair %.12g), model part %.12g, step part %.12g\n", p,
                  sp.dev_zero_rel, sp.dev_zero_prev_rel, sp.model_part_rel, sp.step_part_rel);
    const double tol = 1e-12;
    assert_true(fabs(sp.dev_zero_rel - D0) < tol);
    assert_true(fabs(sp.dev_zero_prev_rel - D0) < tol);
    assert_true(fabs(sp.model_part_rel - D0) < tol);
    assert_true(fabs(sp.step_part_rel - C * pow(hu, p)) < tol);
    assert_true(fabs(sp.dev_user_rel - (D0 + C * pow(hu, p))) < tol);
    assert_true(fabs(sp.dev_finest_rel - (D0 + C * pow(3.125e-5, p))) < tol);
    assert_true(fabs(sp.arm_delta_rel - 2e-5) < tol);
    assert_true(fabs(sp.user_value - q[6]) == 0.0 && sp.ref_value == ref);
  }
  /* no order (not asymptotic): no D0 and no parts, the measured deviations still given */
  double h[3] = {2e-4, 1e-4, 5e-5}, q[3] = {1.03, 1.02, 1.01};
  study_split sp;
  study_split_compute(&sp, "rms_thdd", 1.0, h, q, 2, 2, NAN, NAN);
  assert_true(isnan(sp.dev_zero_rel) && isnan(sp.model_part_rel) && isnan(sp.step_part_rel));
  assert_true(isnan(sp.arm_delta_rel));
  assert_true(fabs(sp.dev_user_rel - 0.01) < 1e-15 && fabs(sp.dev_finest_rel - 0.02) < 1e-15);
}

/* The documented asymptotic-range tolerance, 15 % (docs/study.md, `pitchx study --help`), as
 * study_plan_default sets it: three rungs with local orders 1 and x fit the order (1 + x) / 2
 * (the least-squares slope of three equally spaced points), so the coarse local order is off by
 * d = (x - 1) / (x + 1), x = (1 + d) / (1 - d). d = 14.6 % is in the range, 15.4 % is not: a
 * tolerance moved by 3 % either way changes one of the two. */
static void test_default_tolerance(void **state) {
  (void)state;
  study_plan plan;
  study_plan_default(&plan);
  double h[3] = {1e-3, 5e-4, 2.5e-4};
  static const double d[2] = {0.146, 0.154};
  for (int i = 0; i < 2; i++) {
    double x = (1 + d[i]) / (1 - d[i]);
    double e[3] = {1.0, 0.5, 0.5 / pow(2.0, x)};
    study_asym a;
    int used = study_fit_asymptotic(h, e, 3, plan.order_tol_rel, &a);
    print_message("local orders 1 and %.6f: %d rungs used at tolerance %g\n", x, used,
                  plan.order_tol_rel);
    assert_int_equal(used, i == 0 ? 3 : 0);
    if (i == 0) assert_true(fabs(a.fit.order - (1 + x) / 2) < 1e-9);
  }
}

/* no asymptotic range: no order, no extrapolation */
static void test_not_asymptotic(void **state) {
  (void)state;
  study_asym a;
  /* errors that wander: local orders 1.74, -0.74, 2.32, -1, 1.32 */
  double h[6], e[6] = {1e-2, 3e-3, 5e-3, 1e-3, 2e-3, 8e-4};
  for (int k = 0; k < 6; k++)
    h[k] = 1e-3 / ldexp(1.0, k);
  assert_int_equal(study_fit_asymptotic(h, e, 6, 0.15, &a), 0);
  assert_false(a.asymptotic);
  assert_true(isnan(a.fit.order) && a.fit.n == 0);
  assert_int_equal(a.nrungs, 6);
  assert_true(isfinite(a.all.order)); /* a number that would look like an order */
  assert_true(isnan(study_richardson(h[4], e[4], h[5], e[5], a.fit.order)));
  /* converging at the coarse end only, flat (no convergence) on the finest three */
  double f[6] = {8e-3, 4e-3, 2e-3, 1e-3, 1e-3, 1e-3};
  assert_int_equal(study_fit_asymptotic(h, f, 6, 0.15, &a), 0);
  assert_true(isnan(a.fit.order));
  /* the finest three's local orders 1.0 and 1.5: 20 % from their fit 1.25, outside 15 % */
  double g[3] = {1.0, 0.5, 0.5 / pow(2.0, 1.5)};
  assert_int_equal(study_fit_asymptotic(h, g, 3, 0.15, &a), 0);
  assert_int_equal(study_fit_asymptotic(h, g, 3, 0.25, &a), 3);
  assert_true(fabs(a.fit.order - 1.25) < 1e-9);
  /* two rungs are not a range */
  assert_int_equal(study_fit_asymptotic(h, e, 2, 0.15, &a), 0);
  assert_true(isnan(a.fit.order));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_fit_exact),        cmocka_unit_test(test_asymptotic_recovers_order),
      cmocka_unit_test(test_richardson_limit), cmocka_unit_test(test_split_known_limit),
      cmocka_unit_test(test_not_asymptotic),   cmocka_unit_test(test_ode_world_first_order),
      cmocka_unit_test(test_rk4_fourth_order), cmocka_unit_test(test_default_tolerance),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
