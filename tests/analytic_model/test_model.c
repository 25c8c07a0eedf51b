/* The model of analytic/model.c against Lagrange's equations built here from docs/model.md alone:
 *
 *   P = (L cos th + d sin th, L sin th - d cos th),  W = P + Lt (sin b, -cos b), b = alpha+phi+th
 *   T = I th'^2/2 + m1 |W'|^2/2,  V = m g (L/2) sin th + m1 g W_z + k phi^2/2 + kt (z1 - Y)^2/2,
 *   D = ct phi'^2/2,  z1 = W_z(q) - W_z(0)
 *   d/dt dT/dq' - dT/dq + dV/dq + dD/dq' = 0   =>   M_L q'' = f_L with
 *   M_L = d2T/dq'2,  f_L = dT/dq - (d2T/dq' dq) q' - dV/dq - dD/dq'.
 *
 * Every derivative here is a finite difference of T, V, D and W; nothing is taken from model.c
 * except what is being checked (analytic_mass_matrix, analytic_forces, analytic_energy,
 * analytic_power, analytic_accel).
 */
#include "amt.h"

/* ---------------------------------------------------------------- the Lagrangian, test-local */

static void geom_W(const cfg_vehicle *s, const double q[2], double W[2]) {
  double th = q[0], b = s->station[0].alpha + q[1] + th;
  double P[2] = {s->station[0].L * cos(th) + s->station[0].d * sin(th),
                 s->station[0].L * sin(th) - s->station[0].d * cos(th)};
  W[0] = P[0] + s->station[0].Lt * sin(b);
  W[1] = P[1] - s->station[0].Lt * cos(b);
}

/* W' = J q' with J = dW/dq by fourth-order central differences along each coordinate, so that
 * T is exactly quadratic in q' */
static void geom_Wdot(const cfg_vehicle *s, const double q[2], const double qd[2], double Wd[2]) {
  const double e = 1e-3, c[4] = {-2.0, -1.0, 1.0, 2.0};
  Wd[0] = Wd[1] = 0.0;
  for (int j = 0; j < 2; j++) {
    double a[4][2];
    for (int k = 0; k < 4; k++) {
      double qq[2] = {q[0], q[1]};
      qq[j] += c[k] * e;
      geom_W(s, qq, a[k]);
    }
    for (int i = 0; i < 2; i++)
      Wd[i] += (a[0][i] - 8.0 * a[1][i] + 8.0 * a[2][i] - a[3][i]) / (12.0 * e) * qd[j];
  }
}

static double lag_T(const cfg_vehicle *s, const double q[2], const double qd[2]) {
  double Wd[2];
  geom_Wdot(s, q, qd, Wd);
  return 0.5 * s->hull.I * qd[0] * qd[0] + 0.5 * s->station[0].m1 * (Wd[0] * Wd[0] + Wd[1] * Wd[1]);
}

static double lag_V(const cfg_vehicle *s, const double q[2], double Y) {
  double W[2], W0[2], zero[2] = {0.0, 0.0};
  geom_W(s, q, W);
  geom_W(s, zero, W0);
  double z1 = W[1] - W0[1];
  return s->hull.m * s->g * 0.5 * s->station[0].L * sin(q[0]) + s->station[0].m1 * s->g * W[1] +
         0.5 * s->station[0].k * q[1] * q[1] + 0.5 * s->station[0].kt * (z1 - Y) * (z1 - Y);
}

/* fourth-order central derivative of g along direction v */
typedef double (*scalar_fn)(const cfg_vehicle *s, const double a[2], const double b[2], double Y,
                            int which);
static double d4(scalar_fn g, const cfg_vehicle *s, const double a[2], const double b[2], double Y,
                 int which, int var, const double v[2], double h) {
  double c[4] = {-2.0, -1.0, 1.0, 2.0}, val[4];
  for (int k = 0; k < 4; k++) {
    double aa[2] = {a[0], a[1]}, bb[2] = {b[0], b[1]};
    double *x = var == 0 ? aa : bb;
    x[0] += c[k] * h * v[0];
    x[1] += c[k] * h * v[1];
    val[k] = g(s, aa, bb, Y, which);
  }
  return (val[0] - 8.0 * val[1] + 8.0 * val[2] - val[3]) / (12.0 * h);
}

static double wrap_T(const cfg_vehicle *s, const double q[2], const double qd[2], double Y,
                     int which) {
  (void)Y;
  (void)which;
  return lag_T(s, q, qd);
}
static double wrap_V(const cfg_vehicle *s, const double q[2], const double qd[2], double Y,
                     int which) {
  (void)qd;
  (void)which;
  return lag_V(s, q, Y);
}
/* p_i = dT/dq'_i (T is quadratic in q', so the central difference is exact but for round-off) */
static double wrap_p(const cfg_vehicle *s, const double q[2], const double qd[2], double Y,
                     int which) {
  double e[2] = {which == 0, which == 1};
  return d4(wrap_T, s, q, qd, Y, 0, 1, e, 1e-2);
}

static void lagrange(const cfg_vehicle *s, const double q[2], const double qd[2], double Y,
                     double ML[4], double fL[2]) {
  const double h = 1e-3;
  for (int i = 0; i < 2; i++) {
    double ei[2] = {i == 0, i == 1};
    for (int j = 0; j < 2; j++) {
      double ej[2] = {j == 0, j == 1};
      /* d2T/dq'_i dq'_j: derivative of p_i along e_j in q' */
      double c[4] = {-2.0, -1.0, 1.0, 2.0}, v[4];
      for (int k = 0; k < 4; k++) {
        double qq[2] = {qd[0] + c[k] * 1e-2 * ej[0], qd[1] + c[k] * 1e-2 * ej[1]};
        v[k] = wrap_p(s, q, qq, Y, i);
      }
      ML[i * 2 + j] = (v[0] - 8.0 * v[1] + 8.0 * v[2] - v[3]) / (12.0 * 1e-2);
    }
    double dTdq = d4(wrap_T, s, q, qd, Y, 0, 0, ei, h);
    double mixed = d4(wrap_p, s, q, qd, Y, i, 0, qd, h); /* (d2T/dq'_i dq) q' */
    double dVdq = d4(wrap_V, s, q, qd, Y, 0, 0, ei, h);
    double dDdqd = i == 1 ? s->station[0].ct * qd[1] : 0.0; /* D = ct phi'^2 / 2 */
    fL[i] = dTdq - mixed - dVdq - dDdqd;
  }
}

static cfg_vehicle varied(int which) {
  cfg_vehicle s = amt_preset("paper-knm");
  if (which == 1) s = amt_preset("paper");
  if (which == 2) {
    s.station[0].d = 0.0;
    s.station[0].alpha = 30.0 * M_PI / 180.0;
    s.station[0].k = 25e3;
  }
  if (which == 3) {
    s.station[0].L = 1.7;
    s.station[0].Lt = 0.5;
    s.station[0].d = 0.4;
    s.hull.I = 9000.0;
    s.station[0].m1 = 400.0;
  }
  return s;
}

static void random_state(uint64_t *rng, double q[2], double qd[2], double *Y) {
  q[0] = amt_uniform(rng, -0.6, 0.6);
  q[1] = amt_uniform(rng, -2.5, 2.5);
  qd[0] = amt_uniform(rng, -3.0, 3.0);
  qd[1] = amt_uniform(rng, -8.0, 8.0);
  *Y = amt_uniform(rng, -0.08, 0.08);
}

/* ---------------------------------------------------------------- tests */

static void analytic_model_mass_matrix_spd(void **state) {
  (void)state;
  uint64_t rng = 0x9e3779b97f4a7c15ULL;
  for (int w = 0; w < 4; w++) {
    cfg_vehicle s = varied(w);
    for (int n = 0; n < 500; n++) {
      double q[2] = {amt_uniform(&rng, -M_PI, M_PI), amt_uniform(&rng, -2.0 * M_PI, 2.0 * M_PI)};
      double M[4];
      analytic_mass_matrix(&s, q, M);
      assert_true(M[1] == M[2]);
      /* Cholesky: both pivots positive; the smallest eigenvalue is bounded below by
       * det / trace, and det >= I m1 Lt^2 (the m1 J^T J part is PSD with det 0 when rank 1) */
      double det = M[0] * M[3] - M[1] * M[2];
      assert_true(M[0] > 0.0);
      assert_true(det > 0.0);
      assert_true(det >= 0.999999 * s.hull.I * s.station[0].m1 * s.station[0].Lt * s.station[0].Lt);
    }
  }
  printf("M(q) symmetric positive definite at 2000 random q over 4 parameter sets\n");
}

static void analytic_model_lagrange(void **state) {
  (void)state;
  uint64_t rng = 12345;
  double worst_M = 0.0, worst_f = 0.0;
  for (int w = 0; w < 4; w++) {
    cfg_vehicle s = varied(w);
    for (int n = 0; n < 40; n++) {
      double q[2], qd[2], Y;
      random_state(&rng, q, qd, &Y);
      double ML[4], fL[2], M[4], f[2];
      lagrange(&s, q, qd, Y, ML, fL);
      analytic_mass_matrix(&s, q, M);
      analytic_forces(&s, q, qd, Y, f);
      double mscale =
          s.hull.I + s.station[0].m1 * pow(s.station[0].L + s.station[0].Lt + s.station[0].d, 2);
      for (int i = 0; i < 4; i++) {
        double e = fabs(ML[i] - M[i]) / mscale;
        worst_M = fmax(worst_M, e);
        if (e > 1e-9)
          fail_msg("set %d state %d: M[%d] model %.12g, Lagrange %.12g", w, n, i, M[i], ML[i]);
      }
      /* force scale: gravity, tyre and centripetal moments at this state */
      double W[2], W0[2], zero[2] = {0.0, 0.0};
      geom_W(&s, q, W);
      geom_W(&s, zero, W0);
      double arm = s.station[0].L + s.station[0].Lt + s.station[0].d;
      double fscale = amt_force_ref(&s) + s.station[0].kt * fabs(W[1] - W0[1] - Y) * arm +
                      s.station[0].m1 * arm * arm * (qd[0] * qd[0] + qd[1] * qd[1]) +
                      s.station[0].ct * fabs(qd[1]) + s.station[0].k * fabs(q[1]);
      for (int i = 0; i < 2; i++) {
        double e = fabs(fL[i] - f[i]) / fscale;
        worst_f = fmax(worst_f, e);
        if (e > 1e-8)
          fail_msg("set %d state %d: f[%d] model %.12g, Lagrange %.12g (scale %.3g)", w, n, i, f[i],
                   fL[i], fscale);
      }
    }
  }
  printf("eq. (1), (4) = Lagrange's equations of T, V, D (finite differences): worst relative "
         "|M - M_L| %.2e, |f - f_L| %.2e over 160 random states\n",
         worst_M, worst_f);
}

typedef struct ode_user {
  const cfg_vehicle *s;
  double Y0, Ydot;
} ode_user;

static void ode_rhs(void *user, double t, const double x[4], double dx[4]) {
  ode_user *u = user;
  double qdd[2];
  analytic_accel(u->s, x, x + 2, u->Y0 + u->Ydot * t, qdd);
  dx[0] = x[2];
  dx[1] = x[3];
  dx[2] = qdd[0];
  dx[3] = qdd[1];
}

/* d(T+V)/dt along analytic_accel, by a fourth-order central difference in time of
 * analytic_energy over RK4 steps of +-h and +-2h, against analytic_power. */
static void analytic_model_energy_power(void **state) {
  (void)state;
  uint64_t rng = 777;
  double worst = 0.0;
  for (int w = 0; w < 4; w++) {
    cfg_vehicle s = varied(w);
    for (int n = 0; n < 40; n++) {
      double q[2], qd[2], Y;
      random_state(&rng, q, qd, &Y);
      if (n % 4 == 0)
        s.station[0].ct = 0.0; /* conservative: power 0 */
      else
        s.station[0].ct = varied(w).station[0].ct;
      ode_user u = {&s, Y, n % 4 == 1 ? 0.0 : amt_uniform(&rng, -0.5, 0.5)};
      const double h = 2e-6; /* RK4 error ~ w^5 h^4 E, round-off ~ eps E / h */
      double E[4], c[4] = {-2.0, -1.0, 1.0, 2.0};
      for (int k = 0; k < 4; k++) {
        double x[4] = {q[0], q[1], qd[0], qd[1]};
        double hs = c[k] > 0 ? h : -h;
        for (int m = 0; m < (int)fabs(c[k]); m++)
          amt_rk4(ode_rhs, &u, m * hs, hs, x);
        E[k] = analytic_energy(&s, x, x + 2, Y + u.Ydot * c[k] * h, NULL, NULL);
      }
      double dEdt = (E[0] - 8.0 * E[1] + 8.0 * E[2] - E[3]) / (12.0 * h);
      double P = analytic_power(&s, q, qd, Y, u.Ydot);
      double T, V;
      analytic_energy(&s, q, qd, Y, &T, &V);
      /* scale: the rates of the separate energy terms */
      double z1;
      analytic_wheel(&s, q, NULL, &z1);
      double scale = s.station[0].ct * qd[1] * qd[1] + fabs(s.station[0].kt * (Y - z1) * u.Ydot) +
                     1e-3 * (fabs(T) + fabs(V)) + 1.0;
      double e = fabs(dEdt - P) / scale;
      worst = fmax(worst, e);
      if (e > 1e-6)
        fail_msg("set %d state %d: d(T+V)/dt = %.10g W, analytic_power = %.10g W", w, n, dEdt, P);
      /* the energy of model.c is the energy of docs/model.md built here; model.c measures the
       * wheel's height from rebound (z1), docs/model.md from O (W_z): a constant m1 g W_z(0) apart */
      double Tl = lag_T(&s, q, qd), Vl = lag_V(&s, q, Y), W0[2], zero[2] = {0.0, 0.0};
      geom_W(&s, zero, W0);
      assert_true(fabs(T - Tl) <= 1e-9 * (fabs(Tl) + 1.0));
      assert_true(fabs(V - (Vl - s.station[0].m1 * s.g * W0[1])) <= 1e-9 * (fabs(Vl) + 1.0));
    }
  }
  printf("d(T+V)/dt along analytic_accel = analytic_power within %.2e (relative) at 160 states\n",
         worst);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(analytic_model_mass_matrix_spd),
      cmocka_unit_test(analytic_model_lagrange),
      cmocka_unit_test(analytic_model_energy_power),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
