/* Matching, windows, resampling and the time-domain metrics against closed-form answers. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>

#include "helpers.h"

static const char *const KEY[] = {"theta_ddot_rad_s2"};

static double signal(double t) {
  return 40.0 * sin(2 * M_PI * 2.0 * t) + 10.0 * sin(2 * M_PI * 7.3 * t + 1.0);
}

static const cmp_criterion *crit(const cmp_result *r, const char *name) {
  for (size_t i = 0; i < r->ncrit; i++)
    if (!strcmp(r->crit[i].name, name)) return &r->crit[i];
  fail_msg("no criterion %s", name);
  return NULL;
}

static void test_identical(void **state) {
  (void)state;
  cmp_table a, b;
  make_table(&a, 4001, 0, 1e-3, 1, KEY, "a");
  make_table(&b, 4001, 0, 1e-3, 1, KEY, "b");
  for (size_t i = 0; i < a.n; i++)
    a.col[1][i] = b.col[1][i] = signal(a.col[0][i]);
  cmp_result r;
  px_err e = {0};
  assert_int_equal(cmp_compare(&a, &b, NULL, &r, &e), PX_OK);
  assert_int_equal(r.status, PX_OK);
  assert_int_equal(r.resampled, CMP_RESAMPLE_NONE);
  assert_int_equal(r.nchan, 1);
  assert_int_equal(r.nleft, 0);
  assert_int_equal(r.n, 4001);
  assert_string_equal(r.key, "theta_ddot_rad_s2");
  const cmp_channel *c = &r.chan[0];
  assert_true(c->criteria);
  assert_true(c->max_abs_err == 0 && c->rms_err == 0 && c->nrmse == 0);
  assert_true(c->peak_rel == 0 && c->rms_rel == 0);
  assert_true(fabs(c->corr - 1) < 1e-12);
  printf("identical: lag %g s\n", c->lag_s);
  assert_true(fabs(c->lag_s) < 1e-9);
  assert_true(fabs(c->xcorr_peak - 1) < 1e-9);
  assert_true(c->tube_outside == 0 && c->tube_points == 4001);
  /* the 6 default criteria, all passing */
  assert_int_equal(r.ncrit, 6);
  for (size_t i = 0; i < r.ncrit; i++)
    assert_true(r.crit[i].pass);
  cmp_result_free(&r);
  cmp_table_free(&a);
  cmp_table_free(&b);
}

/* sin(w t) against sin(w t - phi): lag phi / w, correlation cos(phi) */
static void test_phase_shift(void **state) {
  (void)state;
  const char *nm[] = {"y_m"};
  double f = 5.0, phi = 0.3, fs = 1000;
  size_t n = 20001; /* 20 s, 100 periods */
  cmp_table a, b;
  make_table(&a, n, 0, 1 / fs, 1, nm, "a");
  make_table(&b, n, 0, 1 / fs, 1, nm, "b");
  for (size_t i = 0; i < n; i++) {
    a.col[1][i] = sin(2 * M_PI * f * a.col[0][i]);
    b.col[1][i] = sin(2 * M_PI * f * a.col[0][i] - phi);
  }
  cmp_result r;
  px_err e = {0};
  int st = cmp_compare(&a, &b, NULL, &r, &e);
  assert_true(st == PX_OK || st == PX_FAIL);
  const cmp_channel *c = &r.chan[0];
  double lag = phi / (2 * M_PI * f);
  printf("phase %.2f rad: lag %.6f ms (exact %.6f), corr %.8f (cos %.8f), xcorr %.6f\n", phi,
         1e3 * c->lag_s, 1e3 * lag, c->corr, cos(phi), c->xcorr_peak);
  assert_true(fabs(c->lag_s - lag) < 0.01e-3); /* 1/100 of a sample */
  assert_true(fabs(c->corr - cos(phi)) < 1e-4);
  assert_true(fabs(c->xcorr_peak - 1) < 1e-3);
  /* no key channel: criteria on every channel; a 0.3 rad shift is far outside the tube */
  assert_string_equal(r.key, "*");
  assert_int_equal(r.status, PX_FAIL);
  assert_false(crit(&r, "tube_outside_frac")->pass);
  cmp_result_free(&r);

  /* negative: the test leads */
  for (size_t i = 0; i < n; i++)
    b.col[1][i] = sin(2 * M_PI * f * a.col[0][i] + phi);
  cmp_compare(&a, &b, NULL, &r, &e);
  assert_true(fabs(r.chan[0].lag_s + lag) < 0.01e-3);
  cmp_result_free(&r);
  cmp_table_free(&a);
  cmp_table_free(&b);
}

/* a Gaussian pulse delayed by a fraction of a sample */
static void test_subsample_lag(void **state) {
  (void)state;
  const char *nm[] = {"y_m"};
  double dt = 1e-3, d = 3.37e-3, s = 8e-3;
  cmp_table a, b;
  make_table(&a, 2001, 0, dt, 1, nm, "a");
  make_table(&b, 2001, 0, dt, 1, nm, "b");
  for (size_t i = 0; i < a.n; i++) {
    double t = a.col[0][i] - 1.0;
    a.col[1][i] = exp(-0.5 * t * t / (s * s));
    b.col[1][i] = exp(-0.5 * (t - d) * (t - d) / (s * s));
  }
  cmp_result r;
  px_err e = {0};
  cmp_compare(&a, &b, NULL, &r, &e);
  printf("pulse delayed %.4f ms: lag %.4f ms\n", 1e3 * d, 1e3 * r.chan[0].lag_s);
  assert_true(fabs(r.chan[0].lag_s - d) < 0.01 * dt);
  cmp_result_free(&r);
  cmp_table_free(&a);
  cmp_table_free(&b);
}

/* a 1 % gain fails 0.5 % tolerances and passes 2 % ones */
static void test_gain(void **state) {
  (void)state;
  cmp_table a, b;
  make_table(&a, 3001, 0, 1e-3, 1, KEY, "a");
  make_table(&b, 3001, 0, 1e-3, 1, KEY, "b");
  for (size_t i = 0; i < a.n; i++) {
    a.col[1][i] = signal(a.col[0][i]);
    b.col[1][i] = 1.01 * a.col[1][i];
  }
  cmp_options o;
  cmp_options_init(&o, NULL);
  o.cfg.peak_tol_rel = o.cfg.rms_tol_rel = 0.005;
  cmp_result r;
  px_err e = {0};
  assert_int_equal(cmp_compare(&a, &b, &o, &r, &e), PX_FAIL);
  assert_int_equal(r.status, PX_FAIL);
  const cmp_criterion *p = crit(&r, "peak_abs_rel"), *q = crit(&r, "rms_rel");
  assert_false(p->pass);
  assert_false(q->pass);
  assert_true(fabs(p->value - 0.01) < 1e-12 && fabs(q->value - 0.01) < 1e-12);
  assert_true(p->tolerance == 0.005);
  assert_true(crit(&r, "tube_outside_frac")->pass); /* 1 % is inside 2 % of |ref| */
  printf("%s\n%s\n", p->message, q->message);
  assert_non_null(strstr(p->message, "theta_ddot_rad_s2"));
  assert_non_null(strstr(p->message, "+1 %"));
  assert_non_null(strstr(p->message, "FAIL"));
  assert_true(fabs(r.chan[0].corr - 1) < 1e-12); /* a gain does not change the shape */
  assert_true(fabs(r.chan[0].nrmse - 0.01 * r.chan[0].ref_rms / r.chan[0].ref_sd) < 1e-12);
  assert_false(crit(&r, "nrmse")->pass); /* 1 % of the RMS is more than 1 % of the SD */
  cmp_result_free(&r);
  o.cfg.peak_tol_rel = o.cfg.rms_tol_rel = 0.02;
  assert_int_equal(cmp_options_add_gate(&o, "theta_ddot_rad_s2:nrmse=0.02", &e), PX_OK);
  assert_int_equal(cmp_compare(&a, &b, &o, &r, &e), PX_OK);
  assert_true(crit(&r, "peak_abs_rel")->pass && crit(&r, "rms_rel")->pass);
  cmp_result_free(&r);

  /* near-zero signals: differences below abs_floor pass whatever their relative size */
  for (size_t i = 0; i < a.n; i++)
    a.col[1][i] = 1e-12 * signal(a.col[0][i]), b.col[1][i] = 3 * a.col[1][i];
  o.cfg.peak_tol_rel = o.cfg.rms_tol_rel = 0.005;
  o.cfg.abs_floor = 1e-9;
  assert_int_equal(cmp_compare(&a, &b, &o, &r, &e), PX_OK);
  assert_true(fabs(crit(&r, "peak_abs_rel")->value - 2) < 1e-9);
  assert_non_null(strstr(crit(&r, "peak_abs_rel")->message, "below the channel's noise floor"));
  /* a pass that only the floor grants keeps its reason and claims no margin: the shape
     criteria (nrmse: 2 RMS over the SD, far past 1 %) as well as peak and RMS */
  const char *floored[] = {"peak_abs_rel", "rms_rel", "nrmse"};
  for (int i = 0; i < 3; i++) {
    const cmp_criterion *f = crit(&r, floored[i]);
    assert_non_null(f);
    assert_true(f->pass);
    assert_true(f->value > f->tolerance);
    assert_true(isinf(f->margin));
    assert_non_null(strstr(f->message, "noise floor"));
    assert_null(strstr(f->message, "margin"));
  }
  cmp_result_free(&r);
  cmp_table_free(&a);
  cmp_table_free(&b);
}

/* the test on a coarser grid and another span: the reference is low-passed onto the test's
 * samples in the common window, less the anti-alias kernel's half-length at the ends */
static void test_resample(void **state) {
  (void)state;
  const char *na[] = {"theta_rad", "only_ref_m"}, *nb[] = {"only_test_m", "theta_rad"};
  cmp_table a, b;
  make_table(&a, 2001, 0, 1e-3, 2, na, "a");
  make_table(&b, 1681, 0.1, 1.0 / 700, 2, nb, "b"); /* 0.1 .. 2.5 s */
  for (size_t i = 0; i < a.n; i++)
    a.col[1][i] = sin(2 * M_PI * a.col[0][i]);
  for (size_t i = 0; i < b.n; i++)
    b.col[2][i] = sin(2 * M_PI * b.col[0][i]);
  cmp_result r;
  px_err e = {0};
  int st = cmp_compare(&a, &b, NULL, &r, &e);
  assert_true(st == PX_OK || st == PX_FAIL);
  assert_int_equal(r.resampled, CMP_RESAMPLE_REF);
  size_t k1 = 0; /* the test's samples in [0.1, 2 - 8/700] */
  while (k1 < b.n && b.col[0][k1] <= 2.0 - 8.0 / 700 + 1e-12)
    k1++;
  assert_true(fabs(r.t0_s - 0.1) < 1e-12 && fabs(r.t1_s - b.col[0][k1 - 1]) < 1e-12);
  assert_int_equal(r.n, k1);
  assert_true(fabs(r.dt_s - 1.0 / 700) < 1e-12);
  assert_true(fabs(r.aa_cutoff_Hz - 350) < 1e-9);
  assert_int_equal(r.nchan, 1);
  assert_string_equal(r.chan[0].name, "theta_rad");
  /* a 1 Hz sine passes a 350 Hz low-pass unchanged: the error is the kernel's, far below the
     h^2/8 max|f''| of linear interpolation at 700 Hz */
  double bound = pow(1.0 / 700, 2) / 8 * 4 * M_PI * M_PI;
  printf("resampled: max error %.3g (linear would be %.3g)\n", r.chan[0].max_abs_err, bound);
  assert_true(r.chan[0].max_abs_err <= 0.1 * bound);
  assert_int_equal(r.nleft, 2);
  assert_string_equal(r.left[0].name, "only_ref_m");
  assert_int_equal(r.left[0].side, CMP_SIDE_REF);
  assert_string_equal(r.left[1].name, "only_test_m");
  assert_int_equal(r.left[1].side, CMP_SIDE_TEST);
  cmp_result_free(&r);

  /* a reference on a non-uniform grid: both onto a uniform one */
  for (size_t i = 1; i + 1 < a.n; i += 2)
    a.col[0][i] += 0.3e-3;
  for (size_t i = 0; i < a.n; i++)
    a.col[1][i] = sin(2 * M_PI * a.col[0][i]);
  st = cmp_compare(&a, &b, NULL, &r, &e);
  assert_true(st == PX_OK || st == PX_FAIL);
  assert_int_equal(r.resampled, CMP_RESAMPLE_BOTH);
  assert_true(r.chan[0].max_abs_err < 1e-4);
  cmp_result_free(&r);
  cmp_table_free(&a);
  cmp_table_free(&b);
}

/* an export in deg/s^2 under another name: map and scale */
static void test_map_scale(void **state) {
  (void)state;
  const char *nb[] = {"PITCH_ACC_DEG", "theta_rad"};
  const char *na[] = {"theta_ddot_rad_s2", "theta_rad"};
  cmp_table a, b;
  make_table(&a, 2001, 0, 1e-3, 2, na, "ours.csv");
  make_table(&b, 2001, 0, 1e-3, 2, nb, "adams.csv");
  for (size_t i = 0; i < a.n; i++) {
    a.col[1][i] = signal(a.col[0][i]);
    b.col[1][i] = a.col[1][i] * 180 / M_PI;
    a.col[2][i] = b.col[2][i] = 0.01 * a.col[0][i];
  }
  cmp_options o;
  cmp_result r;
  px_err e = {0};
  cmp_options_init(&o, NULL);
  /* without the map the gated theta_ddot_rad_s2 is missing from the test: an error, never a
     silent switch to another channel */
  assert_int_equal(cmp_compare(&a, &b, &o, &r, &e), PX_EINPUT);
  printf("%s\n", e.msg);
  assert_non_null(strstr(e.msg, "default gated channel 'theta_ddot_rad_s2' is not in the test "
                                "trace adams.csv"));
  cmp_result_free(&r);

  assert_int_equal(cmp_options_add_map(&o, " theta_ddot_rad_s2 = PITCH_ACC_DEG", &e), PX_OK);
  assert_int_equal(cmp_compare(&a, &b, &o, &r, &e), PX_FAIL); /* degrees against radians */
  assert_true(fabs(r.chan[0].rms_rel - (180 / M_PI - 1)) < 1e-9);
  cmp_result_free(&r);
  char spec[64];
  snprintf(spec, sizeof spec, "theta_ddot_rad_s2=%.17g", M_PI / 180);
  assert_int_equal(cmp_options_add_scale(&o, spec, &e), PX_OK);
  assert_int_equal(cmp_compare(&a, &b, &o, &r, &e), PX_OK);
  assert_int_equal(r.nchan, 2);
  assert_string_equal(r.key, "theta_ddot_rad_s2");
  assert_string_equal(r.chan[0].test_name, "PITCH_ACC_DEG");
  assert_true(fabs(r.chan[0].scale - M_PI / 180) < 1e-15);
  assert_true(r.chan[0].max_abs_err < 1e-12);
  assert_true(r.chan[0].criteria && r.chan[1].criteria); /* theta_ddot and theta gated */
  assert_int_equal(r.ncrit, 12);
  cmp_result_free(&r);

  /* refusals */
  cmp_options bad;
  cmp_options_init(&bad, NULL);
  assert_int_equal(cmp_options_add_map(&bad, "theta_rad", &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "accepted: ours=theirs"));
  assert_int_equal(cmp_options_add_scale(&bad, "theta_rad=abc", &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "accepted: a finite nonzero number"));
  assert_int_equal(cmp_options_add_map(&bad, "theta_ddot_rad_s2=NOPE", &e), PX_OK);
  assert_int_equal(cmp_compare(&a, &b, &bad, &r, &e), PX_EINPUT);
  printf("%s\n", e.msg);
  assert_non_null(strstr(e.msg, "the test trace adams.csv has no column 'NOPE'"));
  assert_non_null(strstr(e.msg, "PITCH_ACC_DEG"));
  cmp_result_free(&r);
  cmp_options_init(&bad, NULL);
  assert_int_equal(cmp_options_add_map(&bad, "nope=PITCH_ACC_DEG", &e), PX_OK);
  assert_int_equal(cmp_compare(&a, &b, &bad, &r, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "the reference ours.csv has no column 'nope'"));
  cmp_options_init(&bad, NULL);
  assert_int_equal(cmp_options_add_scale(&bad, "PITCH_ACC=2", &e), PX_OK);
  assert_int_equal(cmp_compare(&a, &b, &bad, &r, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "no channel 'PITCH_ACC' after mapping"));
  cmp_options_init(&bad, NULL);
  snprintf(bad.key, sizeof bad.key, "phi_rad");
  assert_int_equal(cmp_compare(&a, &b, &bad, &r, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "key channel 'phi_rad'"));
  cmp_result_free(&r);
  cmp_table_free(&a);
  cmp_table_free(&b);
}

static void test_nothing_common(void **state) {
  (void)state;
  const char *na[] = {"theta_rad"}, *nb[] = {"THETA"};
  cmp_table a, b;
  make_table(&a, 100, 0, 1e-3, 1, na, "ours.csv");
  make_table(&b, 100, 0, 1e-3, 1, nb, "theirs.csv");
  cmp_result r;
  px_err e = {0};
  assert_int_equal(cmp_compare(&a, &b, NULL, &r, &e), PX_EINPUT);
  printf("%s\n", e.msg);
  assert_non_null(strstr(e.msg, "no column of the test trace theirs.csv (t_s, THETA) matches the "
                                "reference ours.csv (t_s, theta_rad)"));
  assert_non_null(strstr(e.msg, "accepted: equal names, or a map ours=theirs"));
  assert_int_equal(r.nchan, 0);
  cmp_table_free(&a);
  cmp_table_free(&b);
}

/* differences outside the window do not count; an empty window is refused */
static void test_window(void **state) {
  (void)state;
  cmp_table a, b;
  make_table(&a, 3001, 0, 1e-3, 1, KEY, "a");
  make_table(&b, 3001, 0, 1e-3, 1, KEY, "b");
  for (size_t i = 0; i < a.n; i++) {
    a.col[1][i] = b.col[1][i] = signal(a.col[0][i]);
    if (a.col[0][i] < 0.5 || a.col[0][i] > 2.5) b.col[1][i] += 100;
  }
  cmp_options o;
  cmp_options_init(&o, NULL);
  cmp_result r;
  px_err e = {0};
  assert_int_equal(cmp_compare(&a, &b, &o, &r, &e), PX_FAIL);
  cmp_result_free(&r);
  o.cfg.start_s = 0.5;
  o.cfg.end_s = 2.5;
  assert_int_equal(cmp_compare(&a, &b, &o, &r, &e), PX_OK);
  assert_true(fabs(r.t0_s - 0.5) < 1e-12 && fabs(r.t1_s - 2.5) < 1e-12);
  assert_int_equal(r.n, 2001);
  assert_true(r.chan[0].max_abs_err == 0);
  assert_int_equal(r.chan[0].tube_points, 2001);
  cmp_result_free(&r);
  o.cfg.start_s = 5;
  o.cfg.end_s = 0;
  assert_int_equal(cmp_compare(&a, &b, &o, &r, &e), PX_EINPUT);
  printf("%s\n", e.msg);
  assert_non_null(strstr(e.msg, "window [5, 3] s holds 0 samples of the coarser trace"));
  assert_non_null(strstr(e.msg, "start_s 5"));
  cmp_table_free(&a);
  cmp_table_free(&b);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_identical),      cmocka_unit_test(test_phase_shift),
      cmocka_unit_test(test_subsample_lag),  cmocka_unit_test(test_gain),
      cmocka_unit_test(test_resample),       cmocka_unit_test(test_map_scale),
      cmocka_unit_test(test_nothing_common), cmocka_unit_test(test_window),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
