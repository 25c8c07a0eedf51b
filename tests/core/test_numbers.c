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
      cmocka_unit_test(parse_finite),
      cmocka_unit_test(rng_reference_values),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
