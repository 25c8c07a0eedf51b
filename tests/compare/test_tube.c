/* The tube: a spike shifted beyond tube_shift_s fails, one within it passes. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>

#include "helpers.h"

static const char *const NM[] = {"theta_ddot_rad_s2"};

static double spike(double t, double at) {
  double s = 2e-3;
  return 10 * exp(-0.5 * (t - at) * (t - at) / (s * s));
}

static void run(double shift_s, double tube_shift_s, cmp_result *r) {
  cmp_table a, b;
  make_table(&a, 2001, 0, 1e-3, 1, NM, "a");
  make_table(&b, 2001, 0, 1e-3, 1, NM, "b");
  for (size_t i = 0; i < a.n; i++) {
    a.col[1][i] = spike(a.col[0][i], 1.0);
    b.col[1][i] = spike(a.col[0][i], 1.0 + shift_s);
  }
  cmp_options o;
  cmp_options_init(&o, NULL);
  o.cfg.tube_rel = 0;
  o.cfg.tube_abs = 0.2; /* 0.2 of a 10 high spike */
  o.cfg.tube_shift_s = tube_shift_s;
  o.cfg.peak_tol_rel = o.cfg.rms_tol_rel = 1; /* only the tube decides */
  px_err e = {0};
  assert_int_equal(cmp_options_add_gate(&o,
                                        "theta_ddot_rad_s2:nrmse=1e9, theta_ddot_rad_s2:corr=0; "
                                        "theta_ddot_rad_s2:band=1e9",
                                        &e),
                   PX_OK);
  int st = cmp_compare(&a, &b, &o, r, &e);
  assert_int_equal(st, r->status);
  cmp_table_free(&a);
  cmp_table_free(&b);
}

static const cmp_criterion *tube(const cmp_result *r) {
  for (size_t i = 0; i < r->ncrit; i++)
    if (!strcmp(r->crit[i].name, "tube_outside_frac")) return &r->crit[i];
  fail();
  return NULL;
}

static void test_shifted_spike(void **state) {
  (void)state;
  cmp_result r;
  run(3e-3, 5e-3, &r); /* within the shift */
  assert_int_equal(r.status, PX_OK);
  assert_true(fabs(r.chan[0].tube_width - 0.2) < 1e-12);
  assert_int_equal(r.chan[0].tube_outside, 0);
  assert_true(tube(&r)->pass && tube(&r)->value == 0.0);
  printf("%s\n", tube(&r)->message);
  cmp_result_free(&r);

  run(12e-3, 5e-3, &r); /* beyond it */
  assert_int_equal(r.status, PX_FAIL);
  const cmp_channel *c = &r.chan[0];
  /* the worst point is the test's peak at 1.012 s; the reference's largest value within
   * +-5 ms of it is at 1.007 s */
  double worst = 10 - 0.2 - spike(1.007, 1.0);
  printf("%s\n", tube(&r)->message);
  assert_true(fabs(c->t_tube_worst_s - 1.012) < 1e-9);
  assert_true(fabs(c->tube_worst - worst) < 1e-9);
  assert_true(c->tube_outside > 0 && c->tube_outside < 30);
  assert_true(fabs(c->tube_inside_frac - (1.0 - (double)c->tube_outside / 2001)) < 1e-15);
  assert_false(tube(&r)->pass);
  assert_non_null(strstr(tube(&r)->message, "outside the tube"));
  assert_non_null(strstr(tube(&r)->message, "t = 1.012 s"));
  cmp_result_free(&r);

  run(3e-3, 0, &r); /* no shift allowed: a value tube, which a 3 ms shift leaves */
  assert_int_equal(r.status, PX_FAIL);
  cmp_result_free(&r);
}

/* the tube is judged on the common grid, so it is the same whichever trace is named first up
 * to its width's reference term; the first point outside is the divergence time */
static void test_grid_and_width(void **state) {
  (void)state;
  cmp_table a, b;
  make_table(&a, 2001, 0, 1e-3, 1, NM, "a");
  make_table(&b, 2001, 0, 1e-3, 1, NM, "b");
  for (size_t i = 0; i < a.n; i++)
    a.col[1][i] = b.col[1][i] = sin(2 * M_PI * a.col[0][i]);
  b.col[1][1200] -= 3; /* at 1.2 s */
  cmp_options o;
  cmp_options_init(&o, NULL);
  o.cfg.tube_shift_s = 0;
  o.cfg.tube_rel = 0.05;
  o.cfg.tube_abs = 0.1;
  o.cfg.peak_tol_rel = o.cfg.rms_tol_rel = 10; /* the spike doubles the peak */
  px_err e = {0};
  assert_int_equal(cmp_options_add_gate(&o,
                                        "theta_ddot_rad_s2:nrmse=1e9,theta_ddot_rad_s2:corr=0,"
                                        "theta_ddot_rad_s2:band=1e9",
                                        &e),
                   PX_OK);
  cmp_result r;
  assert_int_equal(cmp_compare(&a, &b, &o, &r, &e), PX_FAIL);
  const cmp_channel *c = &r.chan[0];
  double ref = sin(2 * M_PI * 1.2), w = 0.1 + 0.05 * fabs(ref);
  assert_int_equal(c->tube_points, 2001);
  assert_int_equal(c->tube_outside, 1);
  assert_true(fabs(c->t_tube_worst_s - 1.2) < 1e-12 && fabs(c->t_diverge_s - 1.2) < 1e-12);
  assert_true(fabs(c->tube_worst - (3 - w)) < 1e-12);
  assert_true(fabs(c->tube_use - 3 / w) < 1e-9);
  /* the divergence's state: these traces have no theta, phi or tyre column */
  assert_true(isnan(c->div_ref_theta) && c->div_ref_arm_up == -1 && c->div_ref_tension == -1);
  assert_int_equal(c->before_status, PX_OK); /* 1.2 s before it, every gate passes */
  cmp_result_free(&r);

  /* allowed fraction outside: one point of 2001 */
  assert_int_equal(cmp_options_add_gate(&o, "theta_ddot_rad_s2:tube=0.001", &e), PX_OK);
  assert_int_equal(cmp_compare(&a, &b, &o, &r, &e), PX_OK);
  cmp_result_free(&r);
  /* tube_abs and abs_floor widen it */
  o.ngate = 3;
  o.cfg.tube_abs = 3.5;
  assert_int_equal(cmp_compare(&a, &b, &o, &r, &e), PX_OK);
  assert_true(r.chan[0].tube_width == 3.5);
  cmp_result_free(&r);
  o.cfg.tube_abs = 0;
  o.cfg.tube_rel = 0;
  o.cfg.abs_floor = 4;
  assert_int_equal(cmp_compare(&a, &b, &o, &r, &e), PX_OK);
  cmp_result_free(&r);
  cmp_table_free(&a);
  cmp_table_free(&b);
}

/* The tube's documented parts as the defaults set them (docs/compare.md, "Tube"): the absolute
 * part 5 % of the reference's SD (tube_abs = 0), the relative part 2 % of |ref|, the shift
 * 2 ms. Written out here, never read from the code's constants. */
static void test_default_parts(void **state) {
  (void)state;
  px_err e = {0};
  /* width: sin(2 pi t) over 2 s with the test 3 above it at t = 1.25 s, where ref = 1 is the
   * largest value within +-2 ms: distance 3, w = 0.05 sd + 0.02 * 1, tube_use = 3 / w */
  cmp_table a, b;
  make_table(&a, 2001, 0, 1e-3, 1, NM, "a");
  make_table(&b, 2001, 0, 1e-3, 1, NM, "b");
  double mean = 0, ss = 0;
  for (size_t i = 0; i < a.n; i++) {
    a.col[1][i] = b.col[1][i] = sin(2 * M_PI * 1e-3 * (double)i);
    mean += a.col[1][i] / (double)a.n;
  }
  for (size_t i = 0; i < a.n; i++)
    ss += (a.col[1][i] - mean) * (a.col[1][i] - mean);
  double sd = sqrt(ss / (double)a.n);
  b.col[1][1250] += 3;
  cmp_options o;
  cmp_options_init(&o, NULL);
  cmp_result r;
  cmp_compare(&a, &b, &o, &r, &e);
  const cmp_channel *c = &r.chan[0];
  double w = 0.05 * sd + 0.02 * fabs(a.col[1][1250]);
  print_message("default tube: width %.9g (0.05 sd = %.9g), use %.9g (3 / w = %.9g)\n",
                c->tube_width, 0.05 * sd, c->tube_use, 3 / w);
  assert_true(fabs(c->tube_width - 0.05 * sd) < 1e-12);
  assert_int_equal(c->tube_outside, 1);
  assert_true(fabs(c->tube_use - 3 / w) < 1e-9 * (3 / w));
  assert_true(fabs(c->tube_worst - (3 - w)) < 1e-12);
  cmp_result_free(&r);
  cmp_table_free(&a);
  cmp_table_free(&b);
  /* shift: on a 0.1 ms grid, a spike moved 2.0 ms stays inside a tube of no width, 2.1 ms leaves
   * it (a shift of 1.9 or 2.1 ms would change one of the two) */
  static const double moved[2] = {2.0e-3, 2.1e-3};
  for (int q = 0; q < 2; q++) {
    make_table(&a, 20001, 0, 1e-4, 1, NM, "a");
    make_table(&b, 20001, 0, 1e-4, 1, NM, "b");
    for (size_t i = 0; i < a.n; i++) {
      a.col[1][i] = spike(a.col[0][i], 1.0);
      b.col[1][i] = spike(a.col[0][i], 1.0 + moved[q]);
    }
    cmp_options_init(&o, NULL);
    o.cfg.tube_rel = 0;
    o.cfg.tube_abs = 1e-6;
    cmp_compare(&a, &b, &o, &r, &e);
    print_message("spike moved %.1f ms: %zu points outside the default 2 ms shift\n",
                  moved[q] * 1e3, (size_t)r.chan[0].tube_outside);
    if (q == 0)
      assert_int_equal(r.chan[0].tube_outside, 0);
    else
      assert_true(r.chan[0].tube_outside > 10);
    cmp_result_free(&r);
    cmp_table_free(&a);
    cmp_table_free(&b);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_shifted_spike),
      cmocka_unit_test(test_grid_and_width),
      cmocka_unit_test(test_default_parts),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
