/* The analytic profiles at known points, coverage of the run, and refused settings. */
#include "terrain.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

static cfg_terrain base(cfg_profile p) {
  cfg_config c;
  cfg_defaults(&c);
  c.terrain.profile = p;
  return c.terrain;
}

static void build(const cfg_terrain *t, double T, terrain *tr) {
  px_err e = {0};
  int rc = terrain_build(t, T, tr, &e);
  if (rc) fail_msg("terrain_build: %s", e.msg);
  /* the table is valid and covers the run */
  assert_true(tr->n >= 2);
  for (size_t i = 1; i < tr->n; i++)
    assert_true(tr->x[i] > tr->x[i - 1]);
  assert_true(tr->x[0] <= t->start_m);
  assert_true(tr->x[tr->n - 1] >= t->start_m + t->speed_kmh / 3.6 * T);
  assert_true(fabs(tr->v - t->speed_kmh / 3.6) < 1e-15);
  assert_true(tr->description[0] != '\0');
}

static void terrain_bump_shape(void **state) {
  (void)state;
  cfg_terrain t = base(CFG_PROF_BUMP); /* 0.05 m over 0.5 m from 2 m */
  terrain tr;
  build(&t, 3, &tr);
  const double h = 0.05;
  assert_true(fabs(terrain_height(&tr, 0.0)) < 1e-15);
  assert_true(fabs(terrain_height(&tr, 1.999)) < 1e-15);
  assert_true(fabs(terrain_height(&tr, 2.0)) < 1e-15);
  assert_true(fabs(terrain_height(&tr, 2.125) - h / 2) < 1e-12);
  assert_true(fabs(terrain_height(&tr, 2.25) - h) < 1e-12);
  assert_true(fabs(terrain_height(&tr, 2.375) - h / 2) < 1e-12);
  assert_true(fabs(terrain_height(&tr, 2.5)) < 1e-15);
  assert_true(fabs(terrain_height(&tr, 10.0)) < 1e-15);
  /* between samples within the linear-interpolation bound h/2 (2 pi / 200)^2 / 8 */
  for (double x = 2.0; x <= 2.5; x += 0.0007) {
    double want = 0.5 * h * (1 - cos(2 * M_PI * (x - 2.0) / 0.5));
    assert_true(fabs(terrain_height(&tr, x) - want) < 0.5 * h * pow(2 * M_PI / 200, 2) / 8 + 1e-15);
  }
  terrain_free(&tr);
}

static void terrain_sine_shape(void **state) {
  (void)state;
  cfg_terrain t = base(CFG_PROF_SINE); /* 0.02 m, 5 m */
  t.start_m = 3.3;
  terrain tr;
  build(&t, 10, &tr);
  const double A = 0.02, lam = 5;
  assert_true(fabs(terrain_height(&tr, 5.0)) < 1e-15);
  assert_true(fabs(terrain_height(&tr, 6.25) - A) < 1e-15);
  assert_true(fabs(terrain_height(&tr, 7.5)) < 1e-15);
  assert_true(fabs(terrain_height(&tr, 8.75) + A) < 1e-15);
  assert_true(fabs(terrain_height(&tr, 51.25) - A) < 1e-15);
  for (double x = 3.3; x < 55; x += 0.0131) {
    double want = A * sin(2 * M_PI * x / lam);
    assert_true(fabs(terrain_height(&tr, x) - want) < A * pow(2 * M_PI / 200, 2) / 8 + 1e-15);
  }
  terrain_free(&tr);
}

static void terrain_step_shape(void **state) {
  (void)state;
  cfg_terrain t = base(CFG_PROF_STEP); /* 0.05 m at 2 m over 0.01 m */
  terrain tr;
  build(&t, 2, &tr);
  assert_true(terrain_height(&tr, 0.0) == 0);
  assert_true(terrain_height(&tr, 2.0) == 0);
  assert_true(fabs(terrain_height(&tr, 2.005) - 0.025) < 1e-12);
  assert_true(fabs(terrain_height(&tr, 2.01) - 0.05) < 1e-15);
  assert_true(fabs(terrain_height(&tr, 9.0) - 0.05) < 1e-15);
  /* continuous: no jump anywhere */
  double prev = terrain_height(&tr, 1.9);
  for (double x = 1.9; x < 2.1; x += 1e-5) {
    double z = terrain_height(&tr, x);
    assert_true(fabs(z - prev) <= 0.05 / 0.01 * 1e-5 * 1.0001);
    prev = z;
  }
  terrain_free(&tr);
}

static void terrain_flat_is_zero_over_the_run(void **state) {
  (void)state;
  cfg_terrain t = base(CFG_PROF_FLAT);
  t.start_m = -4;
  terrain tr;
  build(&t, 30, &tr);
  assert_int_equal(tr.n, 2);
  double Y, Yd;
  terrain_eval(&tr, 12.3, &Y, &Yd, NULL);
  assert_true(Y == 0 && Yd == 0);
  terrain_free(&tr);
}

static void terrain_apg_shorter_than_the_run_is_refused(void **state) {
  (void)state;
  cfg_terrain t = base(CFG_PROF_APG);
  terrain tr;
  px_err e = {0};
  build(&t, 54.8, &tr); /* 304.4 m of 304.65 m */
  terrain_free(&tr);
  assert_int_equal(terrain_build(&t, 60, &tr, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "304.65 m"));
  assert_non_null(strstr(e.msg, "20 km/h"));
  assert_non_null(strstr(e.msg, "54.837 s"));
  assert_null(tr.x);
  t.start_m = 10;
  assert_int_equal(terrain_build(&t, 54, &tr, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "53.037 s"));
  t.start_m = -1;
  assert_int_equal(terrain_build(&t, 1, &tr, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "start_m"));
}

static void terrain_bad_settings_are_refused(void **state) {
  (void)state;
  terrain tr;
  px_err e = {0};
  cfg_terrain t = base(CFG_PROF_BUMP);
  t.bump_length_m = 0;
  assert_int_equal(terrain_build(&t, 1, &tr, &e), PX_EINPUT);
  t = base(CFG_PROF_SINE);
  t.sine_wavelength_m = -1;
  assert_int_equal(terrain_build(&t, 1, &tr, &e), PX_EINPUT);
  t.sine_wavelength_m = 1e-9; /* too many samples */
  assert_int_equal(terrain_build(&t, 100, &tr, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "at most"));
  t = base(CFG_PROF_STEP);
  t.step_ramp_m = 0;
  assert_int_equal(terrain_build(&t, 1, &tr, &e), PX_EINPUT);
  t = base(CFG_PROF_ISO8608);
  t.iso_class = 'J';
  assert_int_equal(terrain_build(&t, 1, &tr, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "A to H"));
  t.iso_class = 'C';
  t.iso_n_max_cpm = 11; /* Nyquist of 0.05 m is 10 cycles/m */
  assert_int_equal(terrain_build(&t, 1, &tr, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "Nyquist"));
  t = base(CFG_PROF_BUMP);
  t.bump_length_m = 1e-300; /* collapses in double precision */
  assert_int_equal(terrain_build(&t, 1, &tr, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "degenerate"));
  assert_null(tr.x);
  t = base(CFG_PROF_SINE);
  t.sine_wavelength_m = 1e-300;
  assert_int_equal(terrain_build(&t, 1, &tr, &e), PX_EINPUT);
  t = base(CFG_PROF_FLAT);
  t.start_m = 1e300;
  assert_int_equal(terrain_build(&t, 1, &tr, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "1e9"));
  t = base(CFG_PROF_FLAT);
  t.speed_kmh = 0;
  assert_int_equal(terrain_build(&t, 1, &tr, &e), PX_EINPUT);
  t.speed_kmh = 20;
  assert_int_equal(terrain_build(&t, NAN, &tr, &e), PX_EINPUT);
  t.envelope_m = -0.1;
  assert_int_equal(terrain_build(&t, 1, &tr, &e), PX_EINPUT);
  assert_int_equal(terrain_build(NULL, 1, &tr, &e), PX_EINPUT);
  assert_int_equal(terrain_build(&t, 1, NULL, &e), PX_EINPUT);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(terrain_bump_shape),
      cmocka_unit_test(terrain_sine_shape),
      cmocka_unit_test(terrain_step_shape),
      cmocka_unit_test(terrain_flat_is_zero_over_the_run),
      cmocka_unit_test(terrain_apg_shorter_than_the_run_is_refused),
      cmocka_unit_test(terrain_bad_settings_are_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
