/* The numbers of an axis (report_axis_ticks, report_axis_range): every axis gets at least three
 * distinct tick labels, a log axis spanning less than a decade included, and a degenerate or
 * near-zero range becomes a readable one. Expected ticks are written out by hand. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report.h"

/* n ticks, inside [lo, hi], increasing, with distinct texts */
static int ticks(double lo, double hi, int lg, report_tick *t) {
  int n = report_axis_ticks(lo, hi, lg, t, REPORT_AXIS_MAX_TICKS);
  for (int i = 0; i < n; i++) {
    assert_true(t[i].v >= lo - 1e-12 * fabs(lo) && t[i].v <= hi + 1e-12 * fabs(hi));
    if (i) assert_true(t[i].v > t[i - 1].v);
    for (int j = 0; j < i; j++)
      assert_string_not_equal(t[i].text, t[j].text);
  }
  return n;
}

static void expect(const report_tick *t, int n, const char *const *want, int nw) {
  assert_int_equal(n, nw);
  for (int i = 0; i < n; i++)
    assert_string_equal(t[i].text, want[i]);
}

static void test_log_under_a_decade(void **state) {
  (void)state;
  report_tick t[REPORT_AXIS_MAX_TICKS];
  /* 4 .. 9: no decade inside, 1-2-5 gives only 5, 1-2-3-5 too: 4, 5, ..., 9 */
  static const char *const w1[] = {"4", "5", "6", "7", "8", "9"};
  expect(t, ticks(4, 9, 1, t), w1, 6);
  assert_true(fabs(t[0].pos - log10(4)) < 1e-12);
  /* 0.244 .. 47.5 Hz (a PSD): two decades 1 and 10 only, so 1-2-5: 0.5 1 2 5 10 20 */
  static const char *const w2[] = {"0.5", "1", "2", "5", "10", "20"};
  expect(t, ticks(0.244141, 47.5198, 1, t), w2, 6);
  /* 3 .. 40 W (absorbed power): 5, 10, 20 with 1-2-5 */
  static const char *const w3[] = {"5", "10", "20"};
  expect(t, ticks(3, 40, 1, t), w3, 3);
  /* 4.47 .. 4.72: under a factor of 1.5, linear ticks 4.5 4.6 4.7 on the log axis */
  static const char *const w4[] = {"4.50", "4.55", "4.60", "4.65", "4.70"};
  expect(t, ticks(4.47, 4.72, 1, t), w4, 5);
  assert_true(fabs(t[2].pos - log10(4.6)) < 1e-12);
  /* four decades: the decades */
  static const char *const w5[] = {"10^-3", "10^-2", "10^-1", "10^0"};
  expect(t, ticks(5e-4, 2, 1, t), w5, 4);
  /* 2e-6 .. 3e-5: m x 10^d where plain text would be long */
  int n = ticks(2e-6, 3e-5, 1, t);
  assert_true(n >= 3);
  assert_string_equal(t[0].text, "2\xc3\x97"
                                 "10^-6");
  assert_string_equal(t[2].text, "10^-5");
  /* 12 decades: every second one */
  assert_int_equal(ticks(1e-9, 1e3, 1, t), 6);
  assert_string_equal(t[1].text, "10^-6");
}

static void test_linear(void **state) {
  (void)state;
  report_tick t[REPORT_AXIS_MAX_TICKS];
  static const char *const w1[] = {"0", "2", "4", "6", "8"};
  expect(t, ticks(-0.4, 8.4, 0, t), w1, 5);
  static const char *const w2[] = {"-0.04", "-0.02", "0", "0.02"};
  expect(t, ticks(-0.05, 0.03, 0, t), w2, 4);
  /* a coherence of 0.99997 .. 1: decimals that tell the ticks apart */
  static const char *const w3[] = {"0.999970", "0.999975", "0.999980", "0.999985",
                                   "0.999990", "0.999995", "1.000000"};
  expect(t, ticks(0.999968, 1.000001, 0, t), w3, 7);
  /* a narrow range far from 0, and huge values */
  assert_true(ticks(1e9, 1e9 + 3, 0, t) >= 3);
  assert_true(ticks(-3e12, 7e12, 0, t) >= 3);
  assert_string_equal(t[0].text, "-2e+12");
  assert_string_equal(t[1].text, "0");
  /* one notation per axis: 0 .. 0.0018 plain (a 5e-04 beside 0.0010 read badly), 2e-6 .. 3e-5
   * in e-notation with one mantissa digit each */
  static const char *const w4[] = {"0", "0.0005", "0.0010", "0.0015"};
  expect(t, ticks(-0.0001, 0.0018, 0, t), w4, 4);
  static const char *const w5[] = {"5.0e-06", "1.0e-05", "1.5e-05",
                                   "2.0e-05", "2.5e-05", "3.0e-05"};
  expect(t, ticks(2e-6, 3e-5, 0, t), w5, 6);
  /* each span from 1e-12 to 1e12 at a few offsets: 3 to 17 labels */
  for (double s = 1e-12; s < 1e12; s *= 3.7)
    for (double off = -2; off <= 2; off += 1.3) {
      int n = ticks(off * s, off * s + s, 0, t);
      assert_true(n >= 3 && n <= 17);
    }
  for (double a = 1e-30; a < 1e30; a *= 7.9) {
    int n = ticks(a, a * 1.3, 1, t);
    assert_true(n >= 3);
    n = ticks(a, a * 1e4, 1, t);
    assert_true(n >= 3 && n <= 12);
  }
}

static void test_range(void **state) {
  (void)state;
  /* [0, 1e-300] (a Morris chart of zero effects): zero to a reader, drawn -1 .. 1 */
  double lo = 0, hi = 1e-300;
  report_axis_range(&lo, &hi, 0, 0.05);
  assert_true(lo == -1 && hi == 1);
  report_tick t[REPORT_AXIS_MAX_TICKS];
  assert_true(ticks(lo, hi, 0, t) >= 3);
  /* one value: +- 10 % */
  lo = hi = 67.5;
  report_axis_range(&lo, &hi, 0, 0.05);
  assert_true(fabs(lo - 60.75) < 1e-12 && fabs(hi - 74.25) < 1e-12);
  /* 1 to 12 digits: one value */
  lo = 1 - 1e-13, hi = 1;
  report_axis_range(&lo, &hi, 0, 0.05);
  assert_true(fabs(lo - 0.9) < 1e-9 && fabs(hi - 1.1) < 1e-9);
  /* a real range: padded by 5 % of its width */
  lo = 2, hi = 4;
  report_axis_range(&lo, &hi, 0, 0.05);
  assert_true(fabs(lo - 1.9) < 1e-12 && fabs(hi - 4.1) < 1e-12);
  /* log10 units: one decade value gets +- half a decade; small log values are not zero */
  lo = hi = -250;
  report_axis_range(&lo, &hi, 1, 0.05);
  assert_true(lo == -250.5 && hi == -249.5);
  /* non-finite or reversed input */
  lo = NAN, hi = 1;
  report_axis_range(&lo, &hi, 0, 0.05);
  assert_true(lo == -1 && hi == 1);
  lo = 5, hi = 3;
  report_axis_range(&lo, &hi, 0, 0);
  assert_true(lo == 3 && hi == 5);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_log_under_a_decade),
      cmocka_unit_test(test_linear),
      cmocka_unit_test(test_range),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
