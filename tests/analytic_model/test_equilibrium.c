/* Static settlement, analytic_equilibrium_solve, against independent oracles:
 *   - the residual max |f(q)| of analytic_forces at the returned q, recomputed here;
 *   - the rest state of a strongly damped release from rebound, integrated here with a
 *     test-local fixed-step RK4 and a generalized viscous damping C q' (a different damping law
 *     from the solver's own release);
 *   - a minimum, not a saddle: the stiffness -df/dq by central differences is positive definite;
 *   - the printed k = 10.05 N m/rad has a saddle near phi = -44 deg (found here by a plain
 *     Newton) that the modes report unstable, and the solver must not return it.
 */
#include "amt.h"

#define DEG (M_PI / 180.0)

typedef struct named {
  const char *name;
  cfg_vehicle s;
} named;

static int parameter_sets(named out[6]) {
  out[0] = (named){"paper-knm", amt_preset("paper-knm")};
  out[1] = (named){"paper", amt_preset("paper")};
  out[2] = (named){"k = 25e3", amt_preset("paper-knm")};
  out[2].s.station[0].k = 25e3;
  out[3] = (named){"d = 0", amt_preset("paper-knm")};
  out[3].s.station[0].d = 0.0;
  out[4] = (named){"alpha = 30 deg", amt_preset("paper-knm")};
  out[4].s.station[0].alpha = 30.0 * DEG;
  out[5] = (named){"unilateral tyre", amt_preset("paper-knm")};
  out[5].s.station[0].tire = CFG_TIRE_UNILATERAL;
  return 6;
}

static double max_force(const cfg_vehicle *s, const double q[2], double Y0) {
  double zero[2] = {0.0, 0.0}, f[2];
  analytic_forces(s, q, zero, Y0, f);
  return fmax(fabs(f[0]), fabs(f[1]));
}

/* stiffness by central differences of analytic_forces; positive definite at a minimum */
static int fd_min(const cfg_vehicle *s, const double q[2], double Y0) {
  double K[4], zero[2] = {0.0, 0.0}, h = 1e-6;
  for (int j = 0; j < 2; j++) {
    double qp[2] = {q[0], q[1]}, qm[2] = {q[0], q[1]}, fp[2], fm[2];
    qp[j] += h;
    qm[j] -= h;
    analytic_forces(s, qp, zero, Y0, fp);
    analytic_forces(s, qm, zero, Y0, fm);
    for (int i = 0; i < 2; i++)
      K[i * 2 + j] = -(fp[i] - fm[i]) / (2.0 * h);
  }
  return K[0] > 0.0 && K[0] * K[3] - K[1] * K[2] > 0.0;
}

/* ---------------------------------------------------------------- damped release, test-local */

typedef struct damped {
  const cfg_vehicle *s;
  double Y0, c[2]; /* generalized damping, N m s/rad, on theta and phi */
} damped;

static void damped_rhs(void *user, double t, const double x[4], double dx[4]) {
  (void)t;
  damped *d = user;
  double M[4], f[2];
  analytic_mass_matrix(d->s, x, M);
  analytic_forces(d->s, x, x + 2, d->Y0, f);
  f[0] -= d->c[0] * x[2];
  f[1] -= d->c[1] * x[3];
  double det = M[0] * M[3] - M[1] * M[2];
  dx[0] = x[2];
  dx[1] = x[3];
  dx[2] = (M[3] * f[0] - M[1] * f[1]) / det;
  dx[3] = (M[0] * f[1] - M[2] * f[0]) / det;
}

/* Releases the station at rebound with damping of about 3 Hz critical on each coordinate's
 * own inertia, and returns where it comes to rest (|q'| < 1e-10 rad/s). */
static double release(const cfg_vehicle *s, double Y0, double q[2]) {
  double M0[4], zero[2] = {0.0, 0.0};
  analytic_mass_matrix(s, zero, M0);
  damped d = {s, Y0, {2.0 * 2.0 * M_PI * 3.0 * M0[0], 2.0 * 2.0 * M_PI * 3.0 * M0[3]}};
  double x[4] = {0.0, 0.0, 0.0, 0.0}, t = 0.0, h = 5e-4;
  while (t < 120.0) {
    amt_rk4(damped_rhs, &d, t, h, x);
    t += h;
    if (fabs(x[2]) < 1e-10 && fabs(x[3]) < 1e-10 && t > 0.1) break;
  }
  q[0] = x[0];
  q[1] = x[1];
  return t;
}

/* ---------------------------------------------------------------- tests */

static void analytic_model_equilibrium_residuals(void **state) {
  (void)state;
  named sets[6];
  int n = parameter_sets(sets);
  for (int i = 0; i < n; i++) {
    const cfg_vehicle *s = &sets[i].s;
    for (int y = 0; y < 2; y++) {
      double Y0 = y ? 0.05 : 0.0;
      analytic_equilibrium eq;
      px_err err = {0, ""};
      int st = analytic_equilibrium_solve(s, Y0, &eq, &err);
      if (st != PX_OK) fail_msg("%s: status %d: %s", sets[i].name, st, err.msg);
      double q[2] = {eq.theta, eq.phi};
      double r = max_force(s, q, Y0), rel = r / amt_force_ref(s);
      assert_true(rel < 1e-9);
      assert_true(fabs(eq.residual_Nm - r) <= 1e-12 * amt_force_ref(s));
      assert_true(fabs(eq.residual_rel - rel) <= 1e-15);
      assert_true(eq.stable);
      assert_true(fd_min(s, q, Y0));
      assert_true(eq.Y0 == Y0);
      printf("%-16s Y0 = %.2f m: theta %9.4f deg, phi %9.4f deg, residual %.2e N m "
             "(rel %.2e), %d Newton iterations, implausible %d\n",
             sets[i].name, Y0, eq.theta / DEG, eq.phi / DEG, r, rel, eq.iterations, eq.implausible);
    }
  }
}

static void analytic_model_equilibrium_presets(void **state) {
  (void)state;
  analytic_equilibrium eq;
  px_err err = {0, ""};
  cfg_vehicle s = amt_preset("paper-knm");
  assert_int_equal(analytic_equilibrium_solve(&s, 0.0, &eq, &err), PX_OK);
  assert_true(eq.theta / DEG > -1.3 && eq.theta / DEG < -1.1);
  assert_true(eq.phi / DEG > 14.5 && eq.phi / DEG < 15.0);
  assert_true(eq.stable);
  assert_int_equal(eq.implausible, 0);

  s = amt_preset("paper");
  assert_int_equal(analytic_equilibrium_solve(&s, 0.0, &eq, &err), PX_OK);
  assert_true(eq.theta / DEG > -12.5 && eq.theta / DEG < -11.3);
  assert_true(eq.phi / DEG > 148.0 && eq.phi / DEG < 151.0);
  assert_true(eq.stable);
  assert_int_equal(eq.implausible, 1);
  assert_non_null(strstr(eq.note, "kN"));
  assert_non_null(strstr(eq.note, "torsion_stiffness_Nm_per_rad"));
  printf("paper: %s\n", eq.note);
}

/* the solver's state is where a damped release from rebound, integrated here, comes to rest */
static void analytic_model_equilibrium_release(void **state) {
  (void)state;
  named sets[6];
  int n = parameter_sets(sets);
  for (int i = 0; i < n; i++) {
    const cfg_vehicle *s = &sets[i].s;
    analytic_equilibrium eq;
    px_err err = {0, ""};
    assert_int_equal(analytic_equilibrium_solve(s, 0.0, &eq, &err), PX_OK);
    double q[2];
    double t = release(s, 0.0, q);
    double dq = fmax(fabs(q[0] - eq.theta), fabs(q[1] - eq.phi));
    printf("%-16s release at rest after %.1f s at theta %9.4f, phi %9.4f deg; solver differs "
           "by %.1e rad\n",
           sets[i].name, t, q[0] / DEG, q[1] / DEG, dq);
    assert_true(t < 120.0);
    assert_true(dq < 1e-7);
  }
}

/* and where the physical station comes to rest: released at rebound with only the bar's own
 * damper ct, no artificial damping */
static void analytic_model_equilibrium_physical_release(void **state) {
  (void)state;
  const char *names[2] = {"paper-knm", "paper"};
  const double T[2] = {15.0, 60.0};
  for (int p = 0; p < 2; p++) {
    cfg_vehicle s = amt_preset(names[p]);
    analytic_equilibrium eq;
    px_err err = {0, ""};
    assert_int_equal(analytic_equilibrium_solve(&s, 0.0, &eq, &err), PX_OK);
    damped d = {&s, 0.0, {0.0, 0.0}};
    double x[4] = {0.0, 0.0, 0.0, 0.0}, h = 5e-4, phimax = 0.0;
    for (double t = 0.0; t < T[p]; t += h) {
      amt_rk4(damped_rhs, &d, t, h, x);
      phimax = fmax(phimax, x[1]);
    }
    double dq = fmax(fabs(x[0] - eq.theta), fabs(x[1] - eq.phi));
    printf("%s: released with ct only, after %.0f s at theta %.5f, phi %.5f deg (largest phi "
           "%.2f deg); solver differs by %.1e rad\n",
           names[p], T[p], x[0] / DEG, x[1] / DEG, phimax / DEG, dq);
    assert_true(dq < 1e-7);
  }
}

/* the printed reading's saddle: a plain Newton finds it, the modes call it unstable and the
 * solver steps past it */
static void analytic_model_equilibrium_saddle(void **state) {
  (void)state;
  cfg_vehicle s = amt_preset("paper");
  double q[2] = {2.0 * DEG, -44.0 * DEG}, zero[2] = {0.0, 0.0};
  for (int it = 0; it < 50; it++) {
    double f[2], K[4], h = 1e-7;
    analytic_forces(&s, q, zero, 0.0, f);
    for (int j = 0; j < 2; j++) {
      double qp[2] = {q[0], q[1]}, qm[2] = {q[0], q[1]}, fp[2], fm[2];
      qp[j] += h;
      qm[j] -= h;
      analytic_forces(&s, qp, zero, 0.0, fp);
      analytic_forces(&s, qm, zero, 0.0, fm);
      for (int i = 0; i < 2; i++)
        K[i * 2 + j] = (fp[i] - fm[i]) / (2.0 * h);
    }
    double det = K[0] * K[3] - K[1] * K[2];
    q[0] -= (K[3] * f[0] - K[1] * f[1]) / det;
    q[1] -= (K[0] * f[1] - K[2] * f[0]) / det;
  }
  assert_true(max_force(&s, q, 0.0) / amt_force_ref(&s) < 1e-10);
  assert_true(q[1] / DEG > -46.0 && q[1] / DEG < -42.0);
  assert_false(fd_min(&s, q, 0.0));
  analytic_equilibrium sad;
  memset(&sad, 0, sizeof sad);
  sad.theta = q[0];
  sad.phi = q[1];
  analytic_modes md;
  px_err err = {0, ""};
  assert_int_equal(analytic_modes_compute(&s, &sad, &md, &err), PX_OK);
  assert_int_equal(md.stable, 0);
  int positive = 0;
  for (int j = 0; j < 4; j++)
    positive += md.eig_re[j] > 1.0;
  assert_true(positive >= 1);
  printf("paper saddle at theta %.3f, phi %.3f deg: unstable (eigenvalues %.3g %.3g %.3g %.3g)\n",
         q[0] / DEG, q[1] / DEG, md.eig_re[0], md.eig_re[1], md.eig_re[2], md.eig_re[3]);

  analytic_equilibrium eq;
  assert_int_equal(analytic_equilibrium_solve(&s, 0.0, &eq, &err), PX_OK);
  assert_true(fabs(eq.phi - q[1]) > 90.0 * DEG);
}

static void analytic_model_equilibrium_errors(void **state) {
  (void)state;
  analytic_equilibrium eq;
  px_err err = {0, ""};
  cfg_vehicle s = amt_preset("paper-knm");
  assert_int_equal(analytic_equilibrium_solve(NULL, 0.0, &eq, &err), PX_EINPUT);
  assert_int_equal(analytic_equilibrium_solve(&s, 0.0, NULL, &err), PX_EINPUT);
  assert_int_equal(analytic_equilibrium_solve(&s, NAN, &eq, &err), PX_EINPUT);
  s.station[0].k = NAN;
  assert_int_equal(analytic_equilibrium_solve(&s, 0.0, &eq, &err), PX_EINPUT);
  assert_non_null(strstr(err.msg, "torsion_stiffness_Nm_per_rad"));
  s = amt_preset("paper-knm");
  s.station[0].kt = -1.0;
  assert_int_equal(analytic_equilibrium_solve(&s, 0.0, &eq, &err), PX_EINPUT);
  assert_non_null(strstr(err.msg, "tire_stiffness_N_per_m"));
  analytic_modes md;
  assert_int_equal(analytic_modes_compute(&s, NULL, &md, &err), PX_EINPUT);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(analytic_model_equilibrium_residuals),
      cmocka_unit_test(analytic_model_equilibrium_presets),
      cmocka_unit_test(analytic_model_equilibrium_release),
      cmocka_unit_test(analytic_model_equilibrium_physical_release),
      cmocka_unit_test(analytic_model_equilibrium_saddle),
      cmocka_unit_test(analytic_model_equilibrium_errors),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
