/* RMS, VDV, MTVV, crest factor, absorbed power and the shock figure against closed forms. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ride.h"

#define DT 1e-3

/* written out here, never the code's own constants: the international foot is 0.3048 m exactly;
 * standard gravity 9.80665 m/s^2 (CGPM 1901); ISO 2631-1's limits: crest factor 9 (6.2.2),
 * MTVV/a_w 1.5 and VDV/(a_w T^1/4) 1.75 (6.3.3, eq. (6) and (7)); the default start 3 s
 * (docs/ride.md) */
static const double FT_PER_M = 1.0 / 0.3048, G0 = 9.80665;
static const double CREST_LIMIT = 9.0, MTVV_RATIO_LIMIT = 1.5, VDV_RATIO_LIMIT = 1.75;
static const double START_S = 3.0;

static double *sine(size_t n, double amp, double f) {
  double *x = malloc(n * sizeof *x);
  assert_non_null(x);
  for (size_t i = 0; i < n; i++)
    x[i] = amp * sin(2 * M_PI * f * DT * (double)i);
  return x;
}

static int near(double a, double b, double rel) {
  return fabs(a - b) <= rel * fabs(b);
}

/* ---------------------------------------------------------------- primitives */

/* A sin(2 pi f t) over whole periods: rms A/sqrt2, VDV = A (3T/8)^(1/4) (mean of sin^4 is
 * 3/8), MTVV = A/sqrt2 (every 1 s window holds whole periods), crest sqrt2 */
static void test_sine(void **state) {
  (void)state;
  size_t n = 10000; /* 10 s, 20 periods of 2 Hz, a sample on every crest */
  double A = 2.0, T = (double)n * DT, *x = sine(n, A, 2.0);
  assert_true(near(ride_rms(x, n), A / sqrt(2.0), 1e-12));
  assert_true(near(ride_vdv(x, n, DT), A * pow(3.0 * T / 8.0, 0.25), 1e-12));
  assert_true(near(ride_mtvv(x, n, DT, 1.0), A / sqrt(2.0), 1e-12));
  assert_true(near(ride_crest(x, n), sqrt(2.0), 1e-12));
  free(x);
}

/* c for T: rms c, VDV c T^(1/4), MTVV c, crest 1 */
static void test_constant(void **state) {
  (void)state;
  size_t n = 5000;
  double c = -0.7, T = (double)n * DT, x[5000];
  for (size_t i = 0; i < n; i++)
    x[i] = c;
  assert_true(near(ride_rms(x, n), fabs(c), 1e-12));
  assert_true(near(ride_vdv(x, n, DT), fabs(c) * pow(T, 0.25), 1e-12));
  assert_true(near(ride_mtvv(x, n, DT, 1.0), fabs(c), 1e-12));
  assert_true(near(ride_crest(x, n), 1.0, 1e-12));
  assert_true(isnan(ride_mtvv(x, 500, DT, 1.0))); /* shorter than the window */
}

/* one period of A sin at 5 Hz (L = 0.2 s, a sample on the crest) in 20 s of rest:
 * VDV = A (3L/8)^(1/4), MTVV = A sqrt(L/2 / 1 s), rms = A sqrt(L/2 / T), crest = sqrt(2T/L) */
static void test_single_burst(void **state) {
  (void)state;
  size_t n = 20000, i0 = 7000, len = 200;
  double A = 3.0, L = (double)len * DT, T = (double)n * DT;
  double *x = calloc(n, sizeof *x);
  assert_non_null(x);
  for (size_t i = 0; i < len; i++)
    x[i0 + i] = A * sin(2 * M_PI * 5.0 * DT * (double)i);
  assert_true(near(ride_vdv(x, n, DT), A * pow(3.0 * L / 8.0, 0.25), 1e-12));
  assert_true(near(ride_mtvv(x, n, DT, 1.0), A * sqrt(L / 2.0), 1e-12));
  assert_true(near(ride_rms(x, n), A * sqrt(L / 2.0 / T), 1e-12));
  assert_true(near(ride_crest(x, n), sqrt(2.0 * T / L), 1e-12));
  free(x);
}

/* ---------------------------------------------------------------- ride_compute */

static double iso_wk(double f) { /* ISO 2631-1 Annex A, written out again */
  const double tp = 2 * M_PI, q = 1 / sqrt(2.0);
  double complex p = I * tp * f;
  double w1 = tp * 0.4, w2 = tp * 100, w4 = tp * 12.5, w5 = tp * 2.37, w6 = tp * 3.35;
  double complex h = 1.0 / (1.0 + w1 / (q * p) + (w1 / p) * (w1 / p));
  h *= 1.0 / (1.0 + p / (q * w2) + (p / w2) * (p / w2));
  h *= (1.0 + p / w4) / (1.0 + p / (0.63 * w4) + (p / w4) * (p / w4));
  h *= (1.0 + p / (0.91 * w5) + (p / w5) * (p / w5)) /
       (1.0 + p / (0.91 * w6) + (p / w6) * (p / w6)) * (w5 / w6) * (w5 / w6);
  return cabs(h);
}

/* a sine through the whole chain: weighted rms |Wk| A / sqrt2, crest sqrt2, MTVV = rms,
 * VDV = rms (3/2)^(1/4) T^(1/4) */
static void test_compute_sine(void **state) {
  (void)state;
  size_t n = 33000;
  double A = 1.5, f = 5.0, *x = sine(n, A, f);
  ride_metrics m;
  char why[RIDE_WHY_MAX];
  assert_int_equal(ride_compute(x, NULL, n, DT, START_S, &m, why, sizeof why), RIDE_OK);
  double r = iso_wk(f) * A / sqrt(2.0);
  assert_int_equal(m.first, 3000);
  assert_true(near(m.duration_s, 30.0, 1e-12));
  assert_true(near(m.wk.rms, r, 1e-3));
  assert_true(near(m.wk.crest, sqrt(2.0), 2e-3));
  assert_true(near(m.wk.mtvv, r, 1e-3));
  assert_true(near(m.wk.vdv, r * pow(1.5 * 30.0, 0.25), 1e-3));
  assert_false(m.wk.crest_above_9);
  assert_true(isnan(m.we.rms) && isnan(m.we_equiv_m_s2));
  free(x);
}

/* MTVV through ride_compute on a burst: four periods of A sin(2 pi 8 t) (L = 0.5 s) at t = 10 s
 * in 20 s of rest. The weighted burst carries the energy |Wk(8 Hz)|^2 A^2 / 2 L (its spectrum's
 * main lobe, 8 +- 2 Hz, sits where Wk is nearly flat), all of it inside one 1 s window
 * (ISO 2631-1 6.3.1, tau = 1 s), so
 *   MTVV = |Wk| A / sqrt2 * sqrt(L / 1 s)   (a 0.5 s window would give sqrt(L / 0.5 s): +41 %),
 * within the edges' spread (3 %; measured 1.3 %). Exactly: the largest RMS of the weighted signal
 * over any 1000 consecutive samples (1 s at 1 kHz), every window summed one by one here. */
static void test_compute_mtvv_burst(void **state) {
  (void)state;
  size_t n = 20000, i0 = 10000, len = 500;
  double A = 2.0, f = 8.0, L = (double)len * DT;
  double *x = calloc(n, sizeof *x), *y = calloc(n, sizeof *y);
  assert_true(x && y);
  for (size_t i = 0; i < len; i++)
    x[i0 + i] = A * sin(2 * M_PI * f * DT * (double)i);
  ride_metrics m;
  char why[RIDE_WHY_MAX];
  assert_int_equal(ride_compute(x, NULL, n, DT, 3.0, &m, why, sizeof why), RIDE_OK);
  double closed = iso_wk(f) * A / sqrt(2.0) * sqrt(L / 1.0);
  ride_filter wk;
  assert_int_equal(ride_weighting_filter(&wk, RIDE_WK, 1.0 / DT, why, sizeof why), RIDE_OK);
  ride_filter_apply(&wk, x, y, n);
  double best = 0;
  for (size_t a = 3000; a + 1000 <= n; a++) {
    double s = 0;
    for (size_t i = a; i < a + 1000; i++)
      s += y[i] * y[i];
    best = fmax(best, sqrt(s / 1000.0));
  }
  print_message("MTVV %.6f m/s^2: closed form %.6f, 1 s windows by hand %.6f\n", m.wk.mtvv, closed,
                best);
  assert_true(near(m.wk.mtvv, closed, 0.03));
  assert_true(near(m.wk.mtvv, best, 1e-9));
  free(x);
  free(y);
}

/* |H(j 2 pi f)| of the Pradko-Lee filter, written out again */
static double pradko_lee(double f) {
  double complex s = I * 2 * M_PI * f;
  return cabs(14.5 * s * (s + 44.0) / ((s + 63.0) * (s * s + 24.0 * s + 750.0)));
}

/* absorbed power of A sin(2 pi f t) m/s^2 = |H|^2 (A ft/m)^2 / 2 W */
static void test_absorbed_power(void **state) {
  (void)state;
  const double fr[] = {0.5, 1.0, 2.0, 4.36, 8.0, 16.0, 31.5, 63.0};
  size_t n = 65000;
  for (int k = 0; k < 8; k++) {
    double A = 2.0, *x = sine(n, A, fr[k]), aft = A * FT_PER_M;
    double want = pradko_lee(fr[k]) * pradko_lee(fr[k]) * aft * aft / 2.0;
    ride_metrics m;
    char why[RIDE_WHY_MAX];
    assert_int_equal(ride_compute(x, NULL, n, DT, 5.0, &m, why, sizeof why), RIDE_OK);
    printf("absorbed power %5.2f Hz: %.6f W, |H|^2 A^2/2 %.6f W, %+.4f %%\n", fr[k], m.absorbed_w,
           want, 100 * (m.absorbed_w / want - 1));
    assert_true(near(m.absorbed_w, want, 0.01));
    assert_true(near(m.absorbed_w, want, 0.002)); /* what the design holds */
    assert_int_equal(m.absorbed_above_limit, m.absorbed_w >= 6.0);
    free(x);
  }
}

/* the 6 W verdict on either side of the limit: amplitude scaled for 5.75 W and 6.25 W at 4 Hz
 * (a limit moved by 5 % changes one of the two) */
static void test_absorbed_verdict(void **state) {
  (void)state;
  size_t n = 40000;
  double h = pradko_lee(4.0);
  for (int k = 0; k < 2; k++) {
    double P = k ? 6.25 : 5.75, A = sqrt(2.0 * P) / (h * FT_PER_M), *x = sine(n, A, 4.0);
    ride_metrics m;
    char why[RIDE_WHY_MAX];
    assert_int_equal(ride_compute(x, NULL, n, DT, 5.0, &m, why, sizeof why), RIDE_OK);
    assert_true(near(m.absorbed_w, P, 0.01));
    assert_int_equal(m.absorbed_above_limit, k);
    free(x);
  }
}

/* the shock figure: a slow 3 g half-sine bump passes the 30 Hz low-pass (peak 3 g, flagged);
 * a 200 Hz, 5 g sine is cut by the Butterworth 1/sqrt(1 + (f/fc)^8) (not flagged) */
static void test_shock(void **state) {
  (void)state;
  size_t n = 10000;
  double *x = calloc(n, sizeof *x), g = G0;
  assert_non_null(x);
  for (size_t i = 0; i < 500; i++) /* 2 Hz half sine from t = 4 s */
    x[4000 + i] = 3.0 * g * sin(M_PI * (double)i / 500.0);
  ride_metrics m;
  char why[RIDE_WHY_MAX];
  assert_int_equal(ride_compute(x, NULL, n, DT, 3.0, &m, why, sizeof why), RIDE_OK);
  assert_true(near(m.shock_peak_g, 3.0, 0.01));
  assert_true(m.shock_above_limit);
  /* either side of the 2.5 g limit: 2.42 g is not flagged, 2.58 g is (a limit moved 5 % changes
   * one of the two) */
  static const double hb[2] = {2.42, 2.58};
  for (int k = 0; k < 2; k++) {
    for (size_t i = 0; i < 500; i++)
      x[4000 + i] = hb[k] * g * sin(M_PI * (double)i / 500.0);
    assert_int_equal(ride_compute(x, NULL, n, DT, 3.0, &m, why, sizeof why), RIDE_OK);
    assert_true(near(m.shock_peak_g, hb[k], 0.01));
    assert_int_equal(m.shock_above_limit, k);
  }
  free(x);
  x = sine(n, 5.0 * g, 200.0);
  assert_int_equal(ride_compute(x, NULL, n, DT, 3.0, &m, why, sizeof why), RIDE_OK);
  double want = 5.0 / sqrt(1.0 + pow(200.0 / 30.0, 8.0));
  printf("shock 200 Hz: %.6f g, Butterworth %.6f g\n", m.shock_peak_g, want);
  assert_true(near(m.shock_peak_g, want, 0.05));
  assert_false(m.shock_above_limit);
  free(x);
}

/* start_s skips the settling transient: a 40 m/s^2 step for the first 0.5 s, then a sine */
static void test_start_skip(void **state) {
  (void)state;
  size_t n = 30000;
  double A = 1.0, f = 6.3, *x = sine(n, A, f);
  for (size_t i = 0; i < 500; i++)
    x[i] += 40.0;
  ride_metrics m0, m3;
  char why[RIDE_WHY_MAX];
  assert_int_equal(ride_compute(x, NULL, n, DT, 0.0, &m0, why, sizeof why), RIDE_OK);
  assert_int_equal(ride_compute(x, NULL, n, DT, START_S, &m3, why, sizeof why), RIDE_OK);
  double r = iso_wk(f) * A / sqrt(2.0);
  assert_true(near(m3.wk.rms, r, 5e-3));
  assert_true(m0.wk.peak > 10.0 * m3.wk.peak); /* the step is in the full span */
  free(x);
}

/* the crest flag at ISO 2631-1's 9 (6.2.2): a 5 Hz sine with one 40 ms half-sine pulse of
 * growing height at t = 10 s; its weighted crest factor climbs through 9, and the flag follows crest > 9 for every
 * height, with crests found both within 4 % below and within 4 % above 9 */
static void test_crest_limit(void **state) {
  (void)state;
  size_t n = 20000;
  double *x = sine(n, 1.0, 5.0), *y = sine(n, 1.0, 5.0), lo = INFINITY, hi = 0;
  int below = 0, above = 0;
  for (int k = 0; k < 360; k++) {
    double h = 2.0 * pow(1.01, k);
    for (size_t i = 0; i < 40; i++)
      y[10000 + i] = x[10000 + i] + h * sin(M_PI * (double)i / 40.0);
    ride_metrics m;
    char why[RIDE_WHY_MAX];
    assert_int_equal(ride_compute(y, NULL, n, DT, 3.0, &m, why, sizeof why), RIDE_OK);
    lo = fmin(lo, m.wk.crest), hi = fmax(hi, m.wk.crest);
    assert_int_equal(m.wk.crest_above_9, m.wk.crest > 9.0);
    below += m.wk.crest > 9.0 / 1.04 && m.wk.crest <= 9.0;
    above += m.wk.crest > 9.0 && m.wk.crest < 9.0 * 1.04;
  }
  print_message("crest factors %.3g .. %.3g; within 4 %% of 9: %d below, %d above\n", lo, hi, below,
                above);
  assert_true(below > 0 && above > 0);
  free(x);
  free(y);
}

/* a sparse train of impulses: crest far above 9, flagged, and the MTVV / VDV ratios high */
static void test_crest_advice(void **state) {
  (void)state;
  size_t n = 60000;
  double *x = calloc(n, sizeof *x);
  assert_non_null(x);
  for (size_t i = 5000; i < n; i += 10000)
    x[i] = 100.0;
  ride_metrics m;
  char why[RIDE_WHY_MAX];
  assert_int_equal(ride_compute(x, NULL, n, DT, 3.0, &m, why, sizeof why), RIDE_OK);
  assert_true(m.wk.crest > CREST_LIMIT);
  assert_true(m.wk.crest_above_9);
  assert_true(m.wk.mtvv_ratio > MTVV_RATIO_LIMIT);
  assert_true(m.wk.vdv_ratio > VDV_RATIO_LIMIT);
  free(x);
}

/* pitch channel: We on theta'' and k = 0.4 m/rad */
static void test_pitch_channel(void **state) {
  (void)state;
  size_t n = 20000;
  double *a = sine(n, 1.0, 3.0), *th = sine(n, 2.0, 1.0);
  ride_metrics m;
  char why[RIDE_WHY_MAX];
  assert_int_equal(ride_compute(a, th, n, DT, 3.0, &m, why, sizeof why), RIDE_OK);
  double r = ride_weighting_mag(RIDE_WE, 1.0) * 2.0 / sqrt(2.0);
  assert_true(near(m.we.rms, r, 2e-3));
  assert_true(near(m.we_equiv_m_s2, 0.4 * m.we.rms, 1e-12));
  free(a);
  free(th);
}

static void test_bad_input(void **state) {
  (void)state;
  double x[3000] = {0};
  ride_metrics m;
  char why[RIDE_WHY_MAX] = "";
  assert_int_equal(ride_compute(x, NULL, 3000, 0.01, 0.0, &m, why, sizeof why), RIDE_EINPUT);
  assert_non_null(strstr(why, "time step"));
  assert_int_equal(ride_compute(x, NULL, 3000, DT, 2.5, &m, why, sizeof why), RIDE_EINPUT);
  assert_non_null(strstr(why, "start_s"));
  x[17] = NAN;
  assert_int_equal(ride_compute(x, NULL, 3000, DT, 0.0, &m, why, sizeof why), RIDE_EINPUT);
  assert_non_null(strstr(why, "sample 17"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_sine),
      cmocka_unit_test(test_constant),
      cmocka_unit_test(test_single_burst),
      cmocka_unit_test(test_compute_sine),
      cmocka_unit_test(test_compute_mtvv_burst),
      cmocka_unit_test(test_crest_limit),
      cmocka_unit_test(test_absorbed_power),
      cmocka_unit_test(test_absorbed_verdict),
      cmocka_unit_test(test_shock),
      cmocka_unit_test(test_start_skip),
      cmocka_unit_test(test_crest_advice),
      cmocka_unit_test(test_pitch_channel),
      cmocka_unit_test(test_bad_input),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
