/* Linearized modes, analytic_modes_compute, against the nonlinear model's own motion:
 *   - the analytic state matrix equals central differences of x' = (q', M^-1 f) at the
 *     equilibrium;
 *   - undamped (ct = 0): a small release from equilibrium, integrated here with RK4 for 20 s,
 *     has its spectral peaks (Hann window, zero-padded FFT, parabolic peak interpolation) at the
 *     modes' fn within 1 %;
 *   - damped: a least-squares fit of damped exponentials to a small release (Prony's method:
 *     a fourth-order linear recurrence fitted to theta and phi by QR, its roots z = e^(lambda dt))
 *     recovers every eigenvalue, so fd and zeta match within a few %.
 */
#include "amt.h"

#include <complex.h>
#include <fftw3.h>
#include <lapacke.h>
#undef I /* complex.h; I is the station's inertia below */

#define DEG (M_PI / 180.0)

typedef struct ode_user {
  const cfg_vehicle *s;
  double Y0;
} ode_user;

static void ode_rhs(void *user, double t, const double x[4], double dx[4]) {
  (void)t;
  ode_user *u = user;
  double qdd[2];
  analytic_accel(u->s, x, x + 2, u->Y0, qdd);
  dx[0] = x[2];
  dx[1] = x[3];
  dx[2] = qdd[0];
  dx[3] = qdd[1];
}

static void solve_both(const cfg_vehicle *s, analytic_equilibrium *eq, analytic_modes *md) {
  px_err err = {0, ""};
  int st = analytic_equilibrium_solve(s, 0.0, eq, &err);
  if (st != PX_OK) fail_msg("equilibrium: %s", err.msg);
  st = analytic_modes_compute(s, eq, md, &err);
  if (st != PX_OK) fail_msg("modes: %s", err.msg);
}

/* Integrates a release x0 = eq + dx0 with RK4 step h, recording the theta and phi deviations
 * every `every` steps into th[n], ph[n]. */
static void release(const cfg_vehicle *s, const analytic_equilibrium *eq, const double dx0[4],
                    double h, int every, size_t n, double *th, double *ph) {
  ode_user u = {s, eq->Y0};
  double x[4] = {eq->theta + dx0[0], eq->phi + dx0[1], dx0[2], dx0[3]};
  for (size_t k = 0; k < n; k++) {
    th[k] = x[0] - eq->theta;
    ph[k] = x[1] - eq->phi;
    for (int m = 0; m < every; m++)
      amt_rk4(ode_rhs, &u, 0.0, h, x);
  }
}

/* ---------------------------------------------------------------- state matrix */

static void analytic_model_modes_matrix(void **state) {
  (void)state;
  const char *names[2] = {"paper-knm", "paper"};
  for (int p = 0; p < 2; p++) {
    cfg_vehicle s = amt_preset(names[p]);
    analytic_equilibrium eq;
    analytic_modes md;
    solve_both(&s, &eq, &md);
    ode_user u = {&s, eq.Y0};
    double x0[4] = {eq.theta, eq.phi, 0.0, 0.0}, worst = 0.0;
    for (int j = 0; j < 4; j++) {
      double h = 1e-6, xp[4], xm[4], fp[4], fm[4];
      memcpy(xp, x0, sizeof xp);
      memcpy(xm, x0, sizeof xm);
      xp[j] += h;
      xm[j] -= h;
      ode_rhs(&u, 0.0, xp, fp);
      ode_rhs(&u, 0.0, xm, fm);
      double colmax = 0.0;
      for (int i = 0; i < 4; i++)
        colmax = fmax(colmax, fabs(md.A[i * 4 + j]));
      for (int i = 0; i < 4; i++) {
        double fd = (fp[i] - fm[i]) / (2.0 * h);
        double e = fabs(fd - md.A[i * 4 + j]) / colmax;
        worst = fmax(worst, e);
        if (e > 1e-6)
          fail_msg("%s: A[%d][%d] analytic %.10g, central difference %.10g", names[p], i, j,
                   md.A[i * 4 + j], fd);
      }
    }
    printf("%s: analytic state matrix = central differences of the nonlinear model within "
           "%.1e (relative to each column)\n",
           names[p], worst);
  }
}

/* ---------------------------------------------------------------- undamped spectra */

/* The two largest spectral peaks of x (Hann window, zero-padded to nfft), at least 0.5 Hz
 * apart, with parabolic interpolation of the log magnitude. */
static void two_peaks(const double *x, size_t n, double fs, double peak[2]) {
  const int nfft = 1 << 20;
  double *in = fftw_alloc_real((size_t)nfft);
  fftw_complex *out = fftw_alloc_complex((size_t)nfft / 2 + 1);
  double *mag = malloc(sizeof(double) * (size_t)(nfft / 2 + 1));
  assert_non_null(in);
  assert_non_null(out);
  assert_non_null(mag);
  fftw_plan plan = fftw_plan_dft_r2c_1d(nfft, in, out, FFTW_ESTIMATE);
  for (int k = 0; k < nfft; k++)
    in[k] = 0.0;
  for (size_t k = 0; k < n; k++)
    in[k] = x[k] * (0.5 - 0.5 * cos(2.0 * M_PI * (double)k / (double)(n - 1)));
  fftw_execute(plan);
  for (int k = 0; k <= nfft / 2; k++)
    mag[k] = cabs(out[k]);
  double df = fs / nfft;
  int lo = (int)(0.2 / df), hi = (int)(100.0 / df);
  int best[2] = {-1, -1};
  for (int p = 0; p < 2; p++) {
    for (int k = lo; k < hi; k++) {
      if (mag[k] < mag[k - 1] || mag[k] < mag[k + 1]) continue;
      if (p == 1 && abs(k - best[0]) * df < 0.5) continue;
      if (best[p] < 0 || mag[k] > mag[best[p]]) best[p] = k;
    }
    int k = best[p];
    double a = log(mag[k - 1]), b = log(mag[k]), c = log(mag[k + 1]);
    peak[p] = (k + 0.5 * (a - c) / (a - 2.0 * b + c)) * df;
  }
  fftw_destroy_plan(plan);
  fftw_free(in);
  fftw_free(out);
  free(mag);
}

static void analytic_model_modes_undamped_spectrum(void **state) {
  (void)state;
  const char *names[2] = {"paper-knm", "paper"};
  for (int p = 0; p < 2; p++) {
    cfg_vehicle s = amt_preset(names[p]);
    s.station[0].ct = 0.0;
    analytic_equilibrium eq;
    analytic_modes md;
    solve_both(&s, &eq, &md);
    assert_true(md.stable);
    assert_int_equal(md.n, 2);
    const double h = 5e-4, T = 20.0;
    const size_t n = (size_t)(T / h);
    double *th = malloc(sizeof(double) * n), *ph = malloc(sizeof(double) * n);
    assert_non_null(th);
    assert_non_null(ph);
    double dx0[4] = {1e-4, 1e-3, 0.0, 0.0};
    release(&s, &eq, dx0, h, 1, n, th, ph);
    double pk[2];
    two_peaks(ph, n, 1.0 / h, pk);
    for (int m = 0; m < 2; m++) {
      const analytic_mode *mo = &md.mode[m];
      assert_true(mo->oscillatory);
      assert_true(fabs(mo->zeta) < 1e-9);
      double best = fabs(pk[0] - mo->fn_hz) < fabs(pk[1] - mo->fn_hz) ? pk[0] : pk[1];
      double e = fabs(best - mo->fn_hz) / mo->fn_hz;
      printf("%s, ct = 0: mode %d fn %.4f Hz, spectral peak of phi %.4f Hz (%.3f %%)\n", names[p],
             m, mo->fn_hz, best, 100.0 * e);
      assert_true(e < 0.01);
    }
    /* and the two peaks are the two modes, nothing else */
    for (int k = 0; k < 2; k++) {
      double e0 = fabs(pk[k] - md.mode[0].fn_hz) / md.mode[0].fn_hz;
      double e1 = fabs(pk[k] - md.mode[1].fn_hz) / md.mode[1].fn_hz;
      assert_true(fmin(e0, e1) < 0.01);
    }
    free(th);
    free(ph);
  }
}

/* ---------------------------------------------------------------- damped: Prony fit */

/* Fits x[k] = a1 x[k-1] + ... + a4 x[k-4] to both channels (each scaled to max 1) by least
 * squares (QR) and returns the four roots as continuous eigenvalues log(z) / dt. */
static void prony4(const double *th, const double *ph, size_t n_, double dt, double re[4],
                   double im[4]) {
  if (n_ < 8 || n_ > 100000) {
    fail_msg("prony4: %zu samples", n_);
    return;
  }
  int n = (int)n_;
  double sth = 0.0, sph = 0.0;
  for (int k = 0; k < n; k++) {
    sth = fmax(sth, fabs(th[k]));
    sph = fmax(sph, fabs(ph[k]));
  }
  int rows = 2 * (n - 4);
  size_t nrows = 2 * (n_ - 4);
  double *A = malloc(sizeof(double) * nrows * 4), *b = malloc(sizeof(double) * nrows);
  assert_non_null(A);
  assert_non_null(b);
  for (int c = 0; c < 2; c++) {
    const double *x = c ? ph : th;
    double sc = c ? sph : sth;
    for (int k = 4; k < n; k++) {
      int r = c * (n - 4) + (k - 4);
      for (int j = 0; j < 4; j++)
        A[r * 4 + j] = x[k - 1 - j] / sc;
      b[r] = x[k] / sc;
    }
  }
  lapack_int info = LAPACKE_dgels(LAPACK_ROW_MAJOR, 'N', rows, 4, 1, A, 4, b, 1);
  assert_int_equal(info, 0);
  /* companion matrix of z^4 - a1 z^3 - a2 z^2 - a3 z - a4 */
  double C[16] = {b[0], b[1], b[2], b[3], 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}, zr[4], zi[4];
  info = LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', 4, C, 4, zr, zi, NULL, 1, NULL, 1);
  assert_int_equal(info, 0);
  for (int j = 0; j < 4; j++) {
    re[j] = log(hypot(zr[j], zi[j])) / dt;
    im[j] = atan2(zi[j], zr[j]) / dt;
  }
  free(A);
  free(b);
}

/* the fitted eigenvalue nearest to a mode */
static int nearest(const double re[4], const double im[4], double mre, double mim) {
  int best = 0;
  for (int j = 1; j < 4; j++)
    if (hypot(re[j] - mre, im[j] - mim) < hypot(re[best] - mre, im[best] - mim)) best = j;
  return best;
}

static void analytic_model_modes_damped_fit(void **state) {
  (void)state;
  const char *names[2] = {"paper-knm", "paper"};
  const double window_s[2] = {0.8, 3.0};
  for (int p = 0; p < 2; p++) {
    cfg_vehicle s = amt_preset(names[p]);
    analytic_equilibrium eq;
    analytic_modes md;
    solve_both(&s, &eq, &md);
    assert_true(md.stable);
    const double h = 2.5e-4, dt = 4e-3;
    const int every = (int)lround(dt / h);
    const size_t n = (size_t)(window_s[p] / dt);
    double *th = malloc(sizeof(double) * n), *ph = malloc(sizeof(double) * n);
    assert_non_null(th);
    assert_non_null(ph);
    double dx0[4] = {1e-6, 1e-5, -2e-5, 3e-4}; /* small: the linear response */
    release(&s, &eq, dx0, h, every, n, th, ph);
    double re[4], im[4];
    prony4(th, ph, n, dt, re, im);
    for (int m = 0; m < md.n; m++) {
      const analytic_mode *mo = &md.mode[m];
      int j = nearest(re, im, mo->re, mo->im);
      double mag = hypot(re[j], im[j]);
      double zeta = -re[j] / mag, fd = fabs(im[j]) / (2.0 * M_PI), fn = mag / (2.0 * M_PI);
      printf("%s: mode %d %s fn %.4f Hz zeta %.4f fd %.4f Hz | fitted fn %.4f Hz zeta %.4f "
             "fd %.4f Hz\n",
             names[p], m, mo->oscillatory ? "pair" : "real", mo->fn_hz, mo->zeta, mo->fd_hz, fn,
             zeta, fd);
      assert_true(fabs(fn - mo->fn_hz) < 0.02 * mo->fn_hz);
      if (mo->oscillatory) {
        assert_true(fabs(fd - mo->fd_hz) < 0.02 * mo->fd_hz);
        /* zeta within 3 % of itself, or 3 % of the pair's rate scale when it is tiny */
        assert_true(fabs(zeta - mo->zeta) < 0.03 * fmax(mo->zeta, 0.01));
      } else {
        assert_true(fabs(im[j]) < 1e-6 * mag);
        assert_true(fabs(re[j] - mo->re) < 0.02 * fabs(mo->re));
      }
    }
    free(th);
    free(ph);
  }
}

/* 10.05 kN m/rad: a heavily damped pitch pair near 2 Hz, a wheel hop near 24 Hz */
static void analytic_model_modes_paper_knm(void **state) {
  (void)state;
  cfg_vehicle s = amt_preset("paper-knm");
  analytic_equilibrium eq;
  analytic_modes md;
  solve_both(&s, &eq, &md);
  assert_int_equal(md.n, 2);
  const analytic_mode *pitch = &md.mode[0], *hop = &md.mode[1];
  printf("paper-knm: pitch %s fn %.3f Hz zeta %.3f; wheel hop fn %.3f Hz zeta %.3f\n",
         pitch->oscillatory ? "pair" : "overdamped", pitch->fn_hz, pitch->zeta, hop->fn_hz,
         hop->zeta);
  assert_true(pitch->oscillatory); /* underdamped, zeta in [0.6, 0.9] */
  assert_true(pitch->zeta > 0.6 && pitch->zeta < 0.9);
  assert_true(pitch->fn_hz > 1.8 && pitch->fn_hz < 2.3);
  assert_true(hop->oscillatory);
  assert_true(hop->fn_hz > 22.0 && hop->fn_hz < 26.0);
  assert_true(md.stable);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(analytic_model_modes_matrix),
      cmocka_unit_test(analytic_model_modes_undamped_spectrum),
      cmocka_unit_test(analytic_model_modes_damped_fit),
      cmocka_unit_test(analytic_model_modes_paper_knm),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
