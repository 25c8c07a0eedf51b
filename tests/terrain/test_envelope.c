/* The moving average: a sine of wavelength lambda keeps |sinc(B / lambda)| of its amplitude,
 * a constant stays constant, the mean of a long profile is kept. */
#include "terrain.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

/* amplitude of the lambda-sinusoid in z over [a, a + k lambda], by projection on a fine grid */
static double amplitude(const terrain *tr, double lam, double a, int k) {
  const int m = 20000 * k;
  double s = 0, c = 0, h = k * lam / m;
  for (int j = 0; j < m; j++) {
    double x = a + (j + 0.5) * h, z = terrain_height(tr, x);
    s += z * sin(2 * M_PI * x / lam);
    c += z * cos(2 * M_PI * x / lam);
  }
  return 2 * sqrt(s * s + c * c) / m;
}

static void terrain_envelope_scales_a_sine_by_sinc(void **state) {
  (void)state;
  const double B[] = {0.1, 0.3, 1.0, 2.5, 5.0, 7.5};
  for (size_t i = 0; i < sizeof B / sizeof *B; i++) {
    cfg_config c;
    cfg_defaults(&c);
    c.terrain.profile = CFG_PROF_SINE; /* 0.02 m amplitude, 5 m wavelength */
    c.terrain.envelope_m = B[i];
    terrain tr;
    px_err e = {0};
    assert_int_equal(terrain_build(&c.terrain, 12, &tr, &e), PX_OK); /* 66.7 m */
    double u = M_PI * B[i] / 5.0, want = fabs(sin(u) / u);
    double got = amplitude(&tr, 5.0, 10.0, 8) / 0.02;
    if (fabs(got - want) > 1e-3) fail_msg("B %g m: ratio %.6f, |sinc| %.6f", B[i], got, want);
    assert_non_null(strstr(tr.description, "moving average"));
    terrain_free(&tr);
  }
}

static void terrain_envelope_keeps_a_constant_and_the_mean(void **state) {
  (void)state;
  double x[200], z[200];
  for (int i = 0; i < 200; i++) {
    x[i] = 0.37 * i + 0.01 * (i % 3);
    z[i] = 0.123;
  }
  terrain tr;
  px_err e = {0};
  assert_int_equal(terrain_from_samples(x, z, 200, 1, 0, &tr, &e), PX_OK);
  assert_int_equal(terrain_envelope(&tr, 0.9, &e), PX_OK);
  assert_true(tr.n > 200);
  for (size_t i = 0; i < tr.n; i++)
    assert_true(fabs(tr.z[i] - 0.123) < 1e-15);
  for (size_t i = 1; i < tr.n; i++)
    assert_true(tr.x[i] > tr.x[i - 1]);
  assert_true(tr.x[0] == x[0] && tr.x[tr.n - 1] == x[199]);
  terrain_free(&tr);

  /* the measured course: the mean (trapezoid, over x) is kept, the RMS goes down */
  cfg_config c;
  cfg_defaults(&c);
  terrain raw, env;
  assert_int_equal(terrain_build(&c.terrain, 54, &raw, &e), PX_OK);
  c.terrain.envelope_m = 0.3;
  assert_int_equal(terrain_build(&c.terrain, 54, &env, &e), PX_OK);
  double m[2] = {0, 0}, ms[2] = {0, 0};
  const terrain *t2[2] = {&raw, &env};
  for (int k = 0; k < 2; k++) {
    const int q = 300000;
    for (int j = 0; j < q; j++) {
      double zz = terrain_height(t2[k], 304.65 * (j + 0.5) / q);
      m[k] += zz / q;
      ms[k] += zz * zz / q;
    }
  }
  assert_true(fabs(m[1] - m[0]) < 2e-5);
  double r0 = sqrt(ms[0] - m[0] * m[0]), r1 = sqrt(ms[1] - m[1] * m[1]);
  assert_true(r1 < r0 && r1 > 0.9 * r0); /* the course's RMS is mostly long wavelengths */
  /* exact at a sample: the mean of the piecewise-linear profile over [x - B/2, x + B/2] */
  double xq = 100.0, num = 0;
  const int q = 100000;
  for (int j = 0; j < q; j++)
    num += terrain_height(&raw, xq - 0.15 + 0.3 * (j + 0.5) / q) / q;
  assert_true(fabs(terrain_height(&env, xq) - num) < 1e-9);
  terrain_free(&raw);
  terrain_free(&env);
}

static void terrain_envelope_zero_base_is_identity_and_bad_base_refused(void **state) {
  (void)state;
  double x[2] = {0, 1}, z[2] = {0, 1};
  terrain tr;
  px_err e = {0};
  assert_int_equal(terrain_from_samples(x, z, 2, 1, 0, &tr, &e), PX_OK);
  assert_int_equal(terrain_envelope(&tr, 0, &e), PX_OK);
  assert_int_equal(tr.n, 2);
  assert_int_equal(terrain_envelope(&tr, -1, &e), PX_EINPUT);
  assert_int_equal(terrain_envelope(&tr, NAN, &e), PX_EINPUT);
  assert_int_equal(terrain_envelope(NULL, 1, &e), PX_EINPUT);
  terrain_free(&tr);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(terrain_envelope_scales_a_sine_by_sinc),
      cmocka_unit_test(terrain_envelope_keeps_a_constant_and_the_mean),
      cmocka_unit_test(terrain_envelope_zero_base_is_identity_and_bad_base_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
