/* Reading the table: interpolation, Y(t) = z(start + v t), dY/dt, kinks, and the hint. */
#include "terrain.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* a table with uneven spacing: x_0 = -1.3, steps in [0.01, 0.5) */
static uint64_t rs = 12345;
static double urand(void) {
  rs = rs * 6364136223846793005ull + 1442695040888963407ull;
  return (double)(rs >> 11) * 0x1.0p-53;
}

#define N 500
static terrain tr;
static double X[N], Z[N];
static const double V = 20.0 / 3.6, S0 = 0.7;

static int setup(void **state) {
  (void)state;
  X[0] = -1.3;
  Z[0] = 0.01;
  for (int i = 1; i < N; i++) {
    X[i] = X[i - 1] + 0.01 + 0.49 * urand();
    Z[i] = 0.1 * (urand() - 0.5);
  }
  px_err e = {0};
  return terrain_from_samples(X, Z, N, V, S0, &tr, &e);
}

static int teardown(void **state) {
  (void)state;
  terrain_free(&tr);
  return 0;
}

static void terrain_height_exact_at_samples_linear_between(void **state) {
  (void)state;
  for (int i = 0; i < N; i++)
    assert_true(terrain_height(&tr, X[i]) == Z[i]);
  for (int i = 0; i + 1 < N; i++) {
    for (double f = 0.1; f < 1; f += 0.2) {
      double xq = X[i] + f * (X[i + 1] - X[i]);
      double want = Z[i] + (xq - X[i]) / (X[i + 1] - X[i]) * (Z[i + 1] - Z[i]);
      assert_true(fabs(terrain_height(&tr, xq) - want) < 1e-15);
    }
  }
  /* held beyond the ends */
  assert_true(terrain_height(&tr, X[0] - 5) == Z[0]);
  assert_true(terrain_height(&tr, X[N - 1] + 5) == Z[N - 1]);
}

static void terrain_eval_y_and_ydot_follow_the_t_mapping(void **state) {
  (void)state;
  for (int i = 0; i + 1 < N; i++) {
    double slope = (Z[i + 1] - Z[i]) / (X[i + 1] - X[i]);
    double xm = 0.5 * (X[i] + X[i + 1]), tm = (xm - S0) / V;
    double Y, Yd;
    terrain_eval(&tr, tm, &Y, &Yd, NULL);
    assert_true(fabs(Y - 0.5 * (Z[i] + Z[i + 1])) < 1e-12);
    assert_true(fabs(Yd - slope * V) < 1e-9 * (1 + fabs(slope * V)));
    /* Ydot is the derivative of Y: central difference inside the segment */
    double h = 1e-4 * (X[i + 1] - X[i]) / V, Yp, Ym;
    terrain_eval(&tr, tm + h, &Yp, NULL, NULL);
    terrain_eval(&tr, tm - h, &Ym, NULL, NULL);
    assert_true(fabs((Yp - Ym) / (2 * h) - Yd) < 1e-6 * (1 + fabs(Yd)));
    /* at the sample time itself */
    terrain_eval(&tr, (X[i] - S0) / V, &Y, NULL, NULL);
    assert_true(fabs(Y - Z[i]) < 1e-12);
  }
  double Y, Yd;
  terrain_eval(&tr, (X[0] - S0) / V - 1, &Y, &Yd, NULL);
  assert_true(Y == Z[0] && Yd == 0);
  terrain_eval(&tr, (X[N - 1] - S0) / V + 1, &Y, &Yd, NULL);
  assert_true(Y == Z[N - 1] && Yd == 0);
  terrain_eval(&tr, 0.3, NULL, NULL, NULL); /* both outputs optional */
}

static void terrain_next_kink_is_the_next_sample_time(void **state) {
  (void)state;
  for (int i = 0; i + 1 < N; i++) {
    double ti = (X[i] - S0) / V, tn = (X[i + 1] - S0) / V;
    double tm = 0.5 * (ti + tn);
    assert_true(fabs(terrain_next_kink(&tr, tm, NULL) - tn) < 1e-12 * (1 + fabs(tn)));
    /* from a kink itself, the next one (strictly after) */
    double k = terrain_next_kink(&tr, ti, NULL);
    assert_true(k > ti);
    assert_true(fabs(k - tn) < 1e-12 * (1 + fabs(tn)));
  }
  assert_true(fabs(terrain_next_kink(&tr, (X[0] - S0) / V - 3, NULL) - (X[0] - S0) / V) < 1e-12);
  assert_true(isinf(terrain_next_kink(&tr, (X[N - 1] - S0) / V, NULL)));
  assert_true(isinf(terrain_next_kink(&tr, (X[N - 1] - S0) / V + 1, NULL)));
}

static void terrain_hint_equals_no_hint_over_a_random_sweep(void **state) {
  (void)state;
  double t0 = (X[0] - S0) / V - 0.5, t1 = (X[N - 1] - S0) / V + 0.5;
  size_t h1 = 0, h2 = 0;
  /* sequential sweep, then random jumps (with a stale hint), then sample times exactly */
  for (int pass = 0; pass < 3; pass++) {
    for (int k = 0; k < 20000; k++) {
      double t = pass == 0   ? t0 + (t1 - t0) * k / 20000.0
                 : pass == 1 ? t0 + (t1 - t0) * urand()
                             : (X[k % N] - S0) / V;
      double Ya, Yda, Yb, Ydb;
      terrain_eval(&tr, t, &Ya, &Yda, &h1);
      terrain_eval(&tr, t, &Yb, &Ydb, NULL);
      assert_true(Ya == Yb && Yda == Ydb);
      assert_true(terrain_next_kink(&tr, t, &h2) == terrain_next_kink(&tr, t, NULL));
    }
  }
}

static void terrain_from_samples_refuses_bad_tables(void **state) {
  (void)state;
  terrain t;
  px_err e = {0};
  double x[3] = {0, 1, 1}, z[3] = {0, 0, 0};
  assert_int_equal(terrain_from_samples(x, z, 3, 1, 0, &t, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "strictly increasing"));
  assert_int_equal(terrain_from_samples(x, z, 1, 1, 0, &t, &e), PX_EINPUT);
  x[2] = 2;
  z[1] = NAN;
  assert_int_equal(terrain_from_samples(x, z, 3, 1, 0, &t, &e), PX_EINPUT);
  z[1] = 0;
  assert_int_equal(terrain_from_samples(x, z, 3, 0, 0, &t, &e), PX_EINPUT);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(terrain_height_exact_at_samples_linear_between),
      cmocka_unit_test(terrain_eval_y_and_ydot_follow_the_t_mapping),
      cmocka_unit_test(terrain_next_kink_is_the_next_sample_time),
      cmocka_unit_test(terrain_hint_equals_no_hint_over_a_random_sweep),
      cmocka_unit_test(terrain_from_samples_refuses_bad_tables),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
