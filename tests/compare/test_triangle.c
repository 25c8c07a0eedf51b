/* The triangle sentence (cmp_triangle_verdict) on synthetic pair outcomes: every branch of the
 * rule in docs/compare.md ("The triangle"), with n = 2, 3 and 4, ties, unknown deviations and
 * the refusals. Expected sentences and pairs are written out by hand. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "compare.h"

static const char *const NAMES[] = {"analytic", "ode", "mujoco", "chrono"};

/* pairs from a matrix: pass[i][j] and dev[i][j] for i < j, laid out by hand in the documented
 * order (0,1), (0,2), ..., (0,n-1), (1,2), ... */
static cmp_triangle verdict(size_t n, const int pass[4][4], const double dev[4][4]) {
  cmp_pair_outcome p[6];
  size_t k = 0;
  for (size_t i = 0; i < n; i++)
    for (size_t j = i + 1; j < n; j++)
      p[k].pass = pass[i][j], p[k].dev = dev[i][j], k++;
  cmp_triangle t;
  px_err e = {0};
  assert_int_equal(cmp_triangle_verdict(n, NAMES, p, &t, &e), PX_OK);
  printf("  n = %zu: %s\n", n, t.sentence);
  assert_null(strchr(t.sentence, '\n'));
  return t;
}

static void pair_order(void **state) {
  (void)state;
  const size_t want4[4][4] = {{0, 0, 1, 2}, {0, 0, 3, 4}, {0, 0, 0, 5}, {0}};
  for (size_t i = 0; i < 4; i++)
    for (size_t j = i + 1; j < 4; j++)
      assert_int_equal(cmp_pair_index(4, i, j), want4[i][j]);
  assert_int_equal(cmp_pair_index(3, 1, 2), 2);
  assert_int_equal(cmp_pair_index(2, 0, 1), 0);
  assert_int_equal(cmp_pair_index(8, 6, 7), 27);
}

/* One case: the models, the pass and deviation matrices (i < j), what the rule must give.
 * The expected sentences are written out by hand from the rule in docs/compare.md. */
typedef struct tcase {
  size_t n;
  int pass[4][4];
  double dev[4][4];
  cmp_triangle_kind kind;
  int model, p0, p1;    /* model named, pair named */
  const char *sentence; /* NULL: not checked */
} tcase;

static const tcase cases[] = {
    /* n = 2 */
    {2,
     {{0, 1}},
     {{0, 0.0005}},
     CMP_TRI_AGREE,
     -1,
     0,
     1,
     "analytic and ode agree (deviation 0.05 %)"},
    {2,
     {{0, 0}},
     {{0, 0.012}},
     CMP_TRI_DIFFER,
     -1,
     0,
     1,
     "analytic and ode differ (deviation 1.2 %): two models cannot say which one is off"},
    /* any nonzero pass agrees; an unknown deviation is n/a */
    {2, {{0, 7}}, {{0, NAN}}, CMP_TRI_AGREE, -1, 0, 1, "analytic and ode agree (deviation n/a)"},
    /* n = 3, all agree: the largest and the closest pair */
    {3,
     {{0, 1, 1}, {0, 0, 1}},
     {{0, 0.0005, 0.003}, {0, 0, 0.002}},
     CMP_TRI_AGREE,
     -1,
     0,
     2,
     "all three agree (largest pair deviation 0.3 %, analytic and mujoco; closest analytic and "
     "ode, 0.05 %)"},
    /* ties: the first pair in order, both ways */
    {3,
     {{0, 1, 1}, {0, 0, 1}},
     {{0, 0.001, 0.001}, {0, 0, 0.001}},
     CMP_TRI_AGREE,
     -1,
     0,
     1,
     "all three agree (largest pair deviation 0.1 %, analytic and ode; closest analytic and ode, "
     "0.1 %)"},
    {3, {{0, 1, 1}, {0, 0, 1}}, {{0, 0.0005, 0.002}, {0, 0, 0.002}}, CMP_TRI_AGREE, -1, 0, 2, NULL},
    /* an unknown deviation is never the largest, nor the smallest, while a number is there */
    {3,
     {{0, 1, 1}, {0, 0, 1}},
     {{0, NAN, 0.002}, {0, 0, 0.001}},
     CMP_TRI_AGREE,
     -1,
     0,
     2,
     "all three agree (largest pair deviation 0.2 %, analytic and mujoco; closest ode and "
     "mujoco, 0.1 %)"},
    /* n = 3, one apart: an engine, the reference, the other engine */
    {3,
     {{0, 0, 1}, {0, 0, 0}},
     {{0, 0.02, 0.0005}, {0, 0, 0.012}},
     CMP_TRI_APART,
     1,
     0,
     2,
     "ode differs from analytic and mujoco (by 1.2 % at the least), which agree within 0.05 %: "
     "look at ode"},
    {3,
     {{0, 0, 0}, {0, 0, 1}},
     {{0, 0.003, 0.003}, {0, 0, 0.0002}},
     CMP_TRI_APART,
     0,
     1,
     2,
     "analytic (the reference) differs from ode and mujoco (by 0.3 % at the least), which agree "
     "within 0.02 %: look at analytic"},
    {3, {{0, 1, 0}, {0, 0, 0}}, {{0, 0.003, 0.003}, {0, 0, 0.0002}}, CMP_TRI_APART, 2, 0, 1, NULL},
    /* n = 3, between: analytic, then ode */
    {3,
     {{0, 1, 1}, {0, 0, 0}},
     {{0, 0.002, 0.003}, {0, 0, 0.008}},
     CMP_TRI_BETWEEN,
     0,
     1,
     2,
     "ode and mujoco differ (0.8 %), though each agrees with analytic, which lies between them: "
     "no single model stands apart"},
    {3, {{0, 1, 0}, {0, 0, 1}}, {{0, 0.002, 0.003}, {0, 0, 0.008}}, CMP_TRI_BETWEEN, 1, 0, 2, NULL},
    /* n = 3, none: the smallest deviation, a tie won by the first pair */
    {3,
     {{0}},
     {{0, 0.05, 0.02}, {0, 0, 0.02}},
     CMP_TRI_NONE,
     -1,
     0,
     2,
     "no two agree (smallest pair deviation 2 %, analytic and mujoco)"},
    /* n = 4: chrono apart; chrono agreeing with mujoco alone; two camps; all; none */
    {4,
     {{0, 1, 1, 0}, {0, 0, 1, 0}},
     {{0, 0.0005, 0.001, 0.03}, {0, 0, 0.0007, 0.02}, {0, 0, 0, 0.04}},
     CMP_TRI_APART,
     3,
     0,
     2,
     "chrono differs from analytic, ode and mujoco (by 2 % at the least), which agree with each "
     "other within 0.1 %: look at chrono"},
    {4,
     {{0, 1, 1, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}},
     {{0, 0.0005, 0.001, 0.03}, {0, 0, 0.0007, 0.02}, {0, 0, 0, 0.04}},
     CMP_TRI_MIXED,
     -1,
     -1,
     -1,
     NULL},
    {4,
     {{0, 1, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 1}},
     {{0, 0.0005, 0.01, 0.01}, {0, 0, 0.01, 0.01}, {0, 0, 0, 0.0002}},
     CMP_TRI_MIXED,
     -1,
     -1,
     -1,
     "no single model stands apart; the pairs that agree: analytic and ode (0.05 %); mujoco and "
     "chrono (0.02 %)"},
    {4,
     {{0, 1, 1, 1}, {0, 0, 1, 1}, {0, 0, 0, 1}},
     {{0, 0.0005, 0.01, 0.01}, {0, 0, 0.01, 0.01}, {0, 0, 0, 0.0002}},
     CMP_TRI_AGREE,
     -1,
     0,
     2,
     "all four agree (largest pair deviation 1 %, analytic and mujoco; closest mujoco and chrono, "
     "0.02 %)"},
    {4,
     {{0}},
     {{0, 0.0005, 0.01, 0.01}, {0, 0, 0.01, 0.01}, {0, 0, 0, 0.0002}},
     CMP_TRI_NONE,
     -1,
     2,
     3,
     NULL},
};

static void every_branch(void **state) {
  (void)state;
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    const tcase *k = &cases[c];
    cmp_triangle t = verdict(k->n, k->pass, k->dev);
    if (t.kind != k->kind || t.model != k->model || t.pair[0] != k->p0 || t.pair[1] != k->p1 ||
        (k->sentence && strcmp(t.sentence, k->sentence)))
      fail_msg("case %zu: kind %d model %d pair (%d, %d): %s", c, t.kind, t.model, t.pair[0],
               t.pair[1], t.sentence);
  }
}

/* the parts beside the sentence: the closest pair, the distance of the model apart */
static void the_parts(void **state) {
  (void)state;
  cmp_triangle t = verdict(3, cases[3].pass, cases[3].dev);
  assert_true(t.dev == 0.003 && t.near_dev == 0.0005 && t.near[0] == 0 && t.near[1] == 1);
  t = verdict(3, cases[7].pass, cases[7].dev);
  assert_true(t.apart_by == 0.012 && t.dev == 0.0005 && t.near[0] == -1);
  t = verdict(2, cases[0].pass, cases[0].dev);
  assert_true(t.near[0] == -1 && isnan(t.apart_by));
}

static void refusals(void **state) {
  (void)state;
  cmp_pair_outcome p[28] = {{1, 0}};
  cmp_triangle t;
  px_err e = {0};
  const char *nine[9] = {"a", "b", "c", "d", "e", "f", "g", "h", "i"};
  assert_int_equal(cmp_triangle_verdict(1, NAMES, p, &t, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "read 1 models; accepted: 2 to 8"));
  assert_int_equal(cmp_triangle_verdict(9, nine, p, &t, &e), PX_EINPUT);
  assert_int_equal(cmp_triangle_verdict(8, nine, p, &t, &e), PX_OK);
  assert_string_equal(t.sentence,
                      "no single model stands apart; the pairs that agree: a and b (0 %)");
  const char *twice[] = {"ode", "analytic", "ode"};
  assert_int_equal(cmp_triangle_verdict(3, twice, p, &t, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "models 0 and 2 are both 'ode'"));
  const char *empty[] = {"ode", ""};
  assert_int_equal(cmp_triangle_verdict(2, empty, p, &t, &e), PX_EINPUT);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(pair_order),
      cmocka_unit_test(every_branch),
      cmocka_unit_test(the_parts),
      cmocka_unit_test(refusals),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
