/* study_order: the study's least-squares order fit (study_fit_loglog) on problems with a
 * closed-form solution.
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

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_fit_exact),
      cmocka_unit_test(test_ode_world_first_order),
      cmocka_unit_test(test_rk4_fourth_order),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
