/* core's shared helpers against values written out by hand: px_parse_finite, the one strict
 * reading of a number (sweep factors and plans, the CRG reader), and px_rng, the one PRNG
 * (sweep designs, ISO 8608 phases): the reference outputs of splitmix64 from state 0
 * (prng.di.unimi.it's splitmix64.c) and of xoshiro256** from {1, 2, 3, 4}. */
#include "core.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void parse_finite(void **state) {
  (void)state;
  double v = -7.0;
  assert_int_equal(px_parse_finite("0.35", &v), 1);
  assert_true(v == 0.35);
  assert_int_equal(px_parse_finite("-1e3", &v), 1);
  assert_true(v == -1000.0);
  assert_int_equal(px_parse_finite(" 2", &v), 1); /* strtod skips leading blanks */
  assert_true(v == 2.0);
  v = -7.0;
  const char *bad[] = {"", "x", "2 ", "2s", "1e999", "inf", "nan", "-", "."};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    if (px_parse_finite(bad[i], &v) != 0) fail_msg("'%s' was taken as %g", bad[i], v);
    assert_true(v == -7.0); /* untouched */
  }
}

/* px_parse_number, the one strict reading behind the key table, the command-line options
 * (ride, compare), compare's --scale and --gate and PITCHX_PROGRESS_EVERY_S: each input's
 * status written out by hand, in the order of the checks */
static void parse_number_rules(void **state) {
  (void)state;
  static const struct {
    const char *s;
    enum px_num_status st;
    double v; /* for OK and UNDERFLOW */
    int rest; /* offset *rest points at */
  } cases[] = {
      {"", PX_NUM_EMPTY, 0, 0},
      {"x", PX_NUM_NONE, 0, 0},
      {" ", PX_NUM_NONE, 0, 0},
      {"-", PX_NUM_NONE, 0, 0},
      {"inf", PX_NUM_NONFINITE, 0, 3},
      {"-Infinity", PX_NUM_NONFINITE, 0, 9},
      {"nan", PX_NUM_NONFINITE, 0, 3},
      {"1e400", PX_NUM_OVERFLOW, 0, 5},
      {"-1e400", PX_NUM_OVERFLOW, 0, 6},
      {"1e400x", PX_NUM_TRAILING, 0, 5}, /* the text after the number first */
      {"1 ", PX_NUM_TRAILING, 0, 1},
      {"2kg", PX_NUM_TRAILING, 0, 1},
      {" 1", PX_NUM_OK, 1.0, 2},    /* a leading blank is skipped, as strtod does */
      {"0x10", PX_NUM_OK, 16.0, 4}, /* hexadecimal is read, as strtod does */
      {"1e-400", PX_NUM_UNDERFLOW, 0.0, 6},
      {"-2.5e-300", PX_NUM_OK, -2.5e-300, 9},
      {"0.35", PX_NUM_OK, 0.35, 4},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    double v = -7.0;
    const char *rest = NULL;
    enum px_num_status st = px_parse_number(cases[i].s, &v, &rest);
    if (st != cases[i].st) fail_msg("'%s': status %d, expected %d", cases[i].s, st, cases[i].st);
    assert_true(rest == cases[i].s + cases[i].rest);
    int read = st == PX_NUM_OK || st == PX_NUM_UNDERFLOW;
    assert_true(read ? v == cases[i].v : v == -7.0);
    assert_int_equal(px_parse_finite(cases[i].s, &v), read);
  }
  assert_int_equal(px_parse_number("4e-320", &(double){0}, NULL), PX_NUM_UNDERFLOW); /* subnormal */
}

/* px_parse_decimal, the key table's integers and the sweep file's counts: by hand */
static void parse_decimal_rules(void **state) {
  (void)state;
  static const struct {
    const char *s;
    int sign_ok;
    enum px_num_status st;
    unsigned long long mag;
    int neg;
  } cases[] = {
      {"", 1, PX_NUM_EMPTY, 0, 0},
      {"+", 1, PX_NUM_NONE, 0, 0},
      {"-", 1, PX_NUM_NONE, 0, 0},
      {"12", 0, PX_NUM_OK, 12, 0},
      {"+12", 1, PX_NUM_OK, 12, 0},
      {"-12", 1, PX_NUM_OK, 12, 1},
      {"-12", 0, PX_NUM_NONE, 0, 0}, /* no sign where it is not asked for */
      {"+-5", 1, PX_NUM_NONE, 0, 0},
      {" 1", 1, PX_NUM_NONE, 0, 0}, /* unlike strtol, no blank */
      {"1 ", 1, PX_NUM_NONE, 0, 0},
      {"0x10", 1, PX_NUM_NONE, 0, 0},
      {"1e3", 1, PX_NUM_NONE, 0, 0},
      {"1.5", 1, PX_NUM_NONE, 0, 0},
      {"007", 0, PX_NUM_OK, 7, 0},
      {"18446744073709551615", 0, PX_NUM_OK, 18446744073709551615ULL, 0},
      {"18446744073709551616", 0, PX_NUM_OVERFLOW, 0, 0},
      {"-99999999999999999999999", 1, PX_NUM_OVERFLOW, 0, 0},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    unsigned long long mag = 77;
    int neg = 5;
    enum px_num_status st = px_parse_decimal(cases[i].s, cases[i].sign_ok, &mag, &neg);
    if (st != cases[i].st) fail_msg("'%s': status %d, expected %d", cases[i].s, st, cases[i].st);
    if (st == PX_NUM_OK)
      assert_true(mag == cases[i].mag && neg == cases[i].neg);
    else
      assert_true(mag == 77 && neg == 5); /* untouched */
  }
}

static double deg_rad(double d) {
  return d * 3.14159265358979323846 / 180.0;
}

/* px_fmt_shortest, the three rules it serves, on values worked out by hand */
static void fmt_shortest_rules(void **state) {
  (void)state;
  char b[64];
  const px_shortest from15 = {.min_prec = 15}, plain = {.min_prec = 1, .plain = 1};
  /* %g at the fewest digits: 1 digit reads 100000 back, and %.1g writes it with an exponent */
  assert_int_equal(px_fmt_shortest(b, sizeof b, 100000.0, NULL), 5);
  assert_string_equal(b, "1e+05");
  px_fmt_shortest(b, sizeof b, 100000.0, &plain); /* the sweep's: no exponent below 1e16 */
  assert_string_equal(b, "100000");
  px_fmt_shortest(b, sizeof b, 100000.0, &from15); /* the reports': as %.15g writes it */
  assert_string_equal(b, "100000");
  px_fmt_shortest(b, sizeof b, 1e15, &from15); /* %.15g: exponent 15 >= precision 15 */
  assert_string_equal(b, "1e+15");
  px_fmt_shortest(b, sizeof b, 1e15, &plain); /* 16 digits before the exponent goes */
  assert_string_equal(b, "1000000000000000");
  px_fmt_shortest(b, sizeof b, 1e16, &plain); /* plain only below 1e16 */
  assert_string_equal(b, "1e+16");
  px_fmt_shortest(b, sizeof b, 1e-5, &plain); /* nor below 1e-4 */
  assert_string_equal(b, "1e-05");
  px_fmt_shortest(b, sizeof b, 0.1 + 0.2, NULL); /* 0.30000000000000004: 17 digits */
  assert_string_equal(b, "0.30000000000000004");
  px_fmt_shortest(b, sizeof b, 0.35, &from15);
  assert_string_equal(b, "0.35");
  px_fmt_shortest(b, sizeof b, 4.9406564584124654e-324, &from15); /* subnormal: from 1 digit */
  assert_string_equal(b, "5e-324");
  px_fmt_shortest(b, sizeof b, 0.0, &from15);
  assert_string_equal(b, "0");
  px_fmt_shortest(b, sizeof b, INFINITY, &plain);
  assert_string_equal(b, "inf");
  /* degrees held in radians: 30 deg as radians comes back as 3e+01 (30 plain), though 30 deg -> rad -> deg
   * is 29.999999999999996, the shortest text that reads back to itself */
  double rad = deg_rad(30.0), deg = rad * 180.0 / 3.14159265358979323846;
  px_fmt_shortest(b, sizeof b, deg, NULL);
  assert_string_equal(b, "29.999999999999996");
  const px_shortest back = {.min_prec = 1, .back = deg_rad, .back_to = rad};
  px_fmt_shortest(b, sizeof b, deg, &back); /* %.1g: one digit reads back, with an exponent */
  assert_string_equal(b, "3e+01");
  const px_shortest back_plain = {.min_prec = 1, .plain = 1, .back = deg_rad, .back_to = rad};
  px_fmt_shortest(b, sizeof b, deg, &back_plain);
  assert_string_equal(b, "30");
}

static void rng_reference_values(void **state) {
  (void)state;
  uint64_t st = 0;
  assert_true(px_splitmix64(&st) == 0xe220a8397b1dcdafULL);
  assert_true(px_splitmix64(&st) == 0x6e789e6aa1b965f4ULL);
  px_rng g = {{1, 2, 3, 4}};
  assert_true(px_rng_next(&g) == 11520); /* rotl(2 * 5, 7) * 9 */
  assert_true(px_rng_next(&g) == 0);
  /* unit: the top 53 bits, so the state {1, 2, 3, 4} gives 11520 >> 11 = 5, times 2^-53 */
  px_rng h = {{1, 2, 3, 4}};
  assert_true(px_rng_unit(&h) == 5.0 / 9007199254740992.0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(parse_finite),         cmocka_unit_test(parse_number_rules),
      cmocka_unit_test(parse_decimal_rules),  cmocka_unit_test(fmt_shortest_rules),
      cmocka_unit_test(rng_reference_values),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
