/* Min/max decimation: on a long noisy series with two spikes, every bin's extremes survive
 * (hence the global ones), output points are input points in order, and the length is
 * bounded by 2 x columns whatever the input. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "report.h"

static double noise(uint64_t *s) {
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*s >> 11) / 9007199254740992.0 * 2 - 1;
}

static void test_long_noisy(void **state) {
  (void)state;
  const size_t n = 1000003, columns = 800;
  double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
  double *xo = malloc(2 * columns * sizeof *xo), *yo = malloc(2 * columns * sizeof *yo);
  double *bmin = malloc(columns * sizeof *bmin), *bmax = malloc(columns * sizeof *bmax);
  assert_true(x && y && xo && yo && bmin && bmax);
  uint64_t s = 42;
  for (size_t i = 0; i < n; i++) {
    x[i] = (double)i * 1e-3;
    y[i] = 0.3 * sin(x[i]) + noise(&s);
  }
  y[777777] = 5.0;  /* the peak a stride-k subsampling would miss */
  y[123457] = -4.0; /* and the trough */
  const double x0 = x[0], x1 = x[n - 1];

  size_t m = report_decimate_minmax(x, y, n, x0, x1, columns, xo, yo);
  assert_true(m <= 2 * columns);
  assert_true(m >= columns); /* every bin holds points here */

  /* the extremes of each bin, computed directly */
  const double w = (x1 - x0) / (double)columns;
  for (size_t b = 0; b < columns; b++)
    bmin[b] = INFINITY, bmax[b] = -INFINITY;
  for (size_t i = 0; i < n; i++) {
    size_t b = (size_t)((x[i] - x0) / w);
    if (b >= columns) b = columns - 1;
    bmin[b] = fmin(bmin[b], y[i]);
    bmax[b] = fmax(bmax[b], y[i]);
  }

  int seen_peak = 0, seen_trough = 0;
  size_t *found_min = calloc(columns, sizeof *found_min),
         *found_max = calloc(columns, sizeof *found_max);
  assert_true(found_min && found_max);
  for (size_t k = 0; k < m; k++) {
    /* an input point, unchanged */
    size_t i = (size_t)llround(xo[k] / 1e-3);
    assert_true(i < n);
    assert_true(xo[k] == x[i] && yo[k] == y[i]);
    if (k) assert_true(xo[k] > xo[k - 1]);
    size_t b = (size_t)((xo[k] - x0) / w);
    if (b >= columns) b = columns - 1;
    if (yo[k] == bmin[b]) found_min[b] = 1;
    if (yo[k] == bmax[b]) found_max[b] = 1;
    seen_peak |= yo[k] == 5.0;
    seen_trough |= yo[k] == -4.0;
  }
  for (size_t b = 0; b < columns; b++) {
    assert_true(found_min[b]);
    assert_true(found_max[b]);
  }
  assert_true(seen_peak);
  assert_true(seen_trough);
  free(found_min), free(found_max);
  free(x), free(y), free(xo), free(yo), free(bmin), free(bmax);
}

static void test_edges(void **state) {
  (void)state;
  double x[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  double y[] = {0, NAN, 2, 3, INFINITY, 5, 6, 7, 8, 9, 10};
  double xo[22], yo[22];
  /* 11 bins on [0, 10]: one point each; non-finite points dropped; x == x1 kept */
  size_t m = report_decimate_minmax(x, y, 11, 0, 10, 11, xo, yo);
  assert_int_equal(m, 9);
  assert_true(xo[m - 1] == 10 && yo[m - 1] == 10);
  /* a window drops what lies outside it */
  m = report_decimate_minmax(x, y, 11, 2.5, 7.5, 5, xo, yo);
  assert_int_equal(m, 4); /* 3, 5, 6, 7 (4 was inf) */
  assert_true(xo[0] == 3 && xo[3] == 7);
  /* nothing to do */
  assert_int_equal(report_decimate_minmax(x, y, 11, 0, 10, 0, xo, yo), 0);
  assert_int_equal(report_decimate_minmax(x, y, 11, 5, 5, 4, xo, yo), 0);
  assert_int_equal(report_decimate_minmax(NULL, y, 11, 0, 10, 4, xo, yo), 0);
}

/* x that goes backwards re-opens bins; the output still never passes 2 x columns */
static void test_bounded_on_unsorted(void **state) {
  (void)state;
  enum { N = 5000, C = 10 };
  static double x[N], y[N], xo[2 * C + 1], yo[2 * C + 1];
  for (int i = 0; i < N; i++)
    x[i] = (double)(i % 97), y[i] = (double)((i * 7919) % 101);
  xo[2 * C] = yo[2 * C] = -12345; /* canary */
  size_t m = report_decimate_minmax(x, y, N, 0, 96, C, xo, yo);
  assert_true(m <= 2 * C);
  assert_true(xo[2 * C] == -12345 && yo[2 * C] == -12345);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_long_noisy),
      cmocka_unit_test(test_edges),
      cmocka_unit_test(test_bounded_on_unsorted),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
