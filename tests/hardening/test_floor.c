/* The noise floor of a run (docs/compare.md, "The noise floor"): a flat road passes through
 * the real pipeline because the models' differences there are the ODE model's settling
 * residual, below the floor; and the floor lets no real deviation through: a 1 % scaled copy
 * of a tiny bump's response fails the RMS gate, and a trace right in peak and RMS but wrong in
 * shape fails the shape gates. Oracles: the flat road's exact response is zero (both models'
 * theta_ddot is noise), a scale of 1.01 is a +1 % RMS deviation by construction, and a time
 * reversal keeps every sample's value (so peak and RMS exactly) while changing the shape. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "compare.h"
#include "config.h"
#include "run.h"

static const cmp_criterion *crit(const cmp_result *r, const char *chan, const char *name) {
  for (size_t i = 0; i < r->ncrit; i++)
    if (!strcmp(r->crit[i].channel, chan) && !strcmp(r->crit[i].name, name)) return &r->crit[i];
  fail_msg("no criterion %s on %s", name, chan);
  return NULL;
}

static const cmp_channel *chan(const cmp_result *r, const char *name) {
  for (size_t i = 0; i < r->nchan; i++)
    if (!strcmp(r->chan[i].name, name)) return &r->chan[i];
  fail_msg("no channel %s", name);
  return NULL;
}

static void load(cfg_config *c, const char *const *sets, int n) {
  px_err e = {0};
  assert_int_equal(cfg_load("paper-knm", sets, n, c, &e), PX_OK);
}

/* flat road: both models at rest; every criterion (ride ones too) passes, theta_ddot by the
 * floor, which is above the measured difference and far below any real response */
static void test_flat_road_passes(void **state) {
  (void)state;
  static const char *const sets[] = {"terrain.profile=flat", "run.duration_s=10"};
  cfg_config c;
  load(&c, sets, 2);
  run_result r;
  px_err e = {0};
  int v = run_both(&c, &r, &e);
  for (size_t i = 0; i < r.pair[0].cmp.ncrit; i++)
    if (!r.pair[0].cmp.crit[i].pass) print_message("failing: %s\n", r.pair[0].cmp.crit[i].message);
  assert_int_equal(v, PX_OK);
  const cmp_channel *h = chan(&r.pair[0].cmp, "theta_ddot_rad_s2");
  assert_true(h->within_floor);
  assert_true(h->max_abs_err > c.compare.abs_floor); /* the old floor alone would fail it */
  assert_true(h->max_abs_err <= h->abs_floor);
  /* the floor is the rule's: C_2 D max_i w_i^2 shape_i(theta), D = settle_tol_rad here, with
   * C_2 = 4 as docs/compare.md documents it (written out, not the code's RUN_NOISE_C2) */
  double want = 0;
  for (int i = 0; i < r.modes.n; i++) {
    double w = 2 * M_PI * r.modes.mode[i].fn_hz;
    want = fmax(want, 4.0 * w * w * r.modes.mode[i].shape[0] * c.mbd.settle_tol_rad);
  }
  assert_float_equal(h->abs_floor, want, 1e-12 * want);
  /* every trace column but the forces and torques is within its floor on a flat road */
  for (size_t i = 0; i < r.pair[0].cmp.nchan; i++) {
    const char *nm = r.pair[0].cmp.chan[i].name;
    if (strstr(nm, "_N")) continue;
    if (!r.pair[0].cmp.chan[i].within_floor) print_message("%s above its floor\n", nm);
    assert_true(r.pair[0].cmp.chan[i].within_floor);
  }
  run_free(&r);
}

/* the smallest bump this test calls a real response: 1 um, a theta_ddot RMS of 3e-5 rad/s^2,
 * 2e4 times the ODE's noise at rest */
static void tiny_bump(run_result *r, cfg_config *c) {
  static const char *const sets[] = {"terrain.profile=bump", "terrain.bump_height_m=1e-6",
                                     "run.duration_s=5"};
  load(c, sets, 3);
  px_err e = {0};
  int v = run_both(c, r, &e);
  assert_true(v == PX_OK || v == PX_FAIL);
}

static void tables(const run_result *r, cmp_table *a, cmp_table *b, cmp_options *o) {
  px_err e = {0};
  cmp_table_init(a);
  cmp_table_init(b);
  assert_int_equal(cmp_table_from_trace(&r->model[0].out, "analytic", a, &e), PX_OK);
  assert_int_equal(cmp_table_from_trace(&r->model[1].out, "ode", b, &e), PX_OK);
  cmp_options_init(o, &r->cfg.compare);
  run_noise_floors(&r->cfg, &r->modes, o);
}

/* a 1 % scaled copy of the tiny bump's ODE response fails the RMS gate (+1 % against 0.33 %):
 * the floor is well below the response */
static void test_scaled_copy_fails(void **state) {
  (void)state;
  cfg_config c;
  run_result r;
  tiny_bump(&r, &c);
  cmp_table a, b;
  cmp_options o;
  tables(&r, &a, &b, &o);
  px_err e = {0};
  assert_int_equal(cmp_options_add_scale(&o, "theta_ddot_rad_s2=1.01", &e), PX_OK);
  cmp_result res;
  assert_int_equal(cmp_compare(&a, &b, &o, &res, &e), PX_FAIL);
  const cmp_criterion *k = crit(&res, "theta_ddot_rad_s2", "rms_rel");
  assert_false(k->pass);
  assert_true(k->value > 0.009 && k->value < 0.011);
  assert_false(chan(&res, "theta_ddot_rad_s2")->within_floor);
  /* and unscaled, the same pair passes its RMS gate on the response itself */
  cmp_result_free(&res);
  cmp_options_init(&o, &r.cfg.compare);
  run_noise_floors(&r.cfg, &r.modes, &o);
  cmp_compare(&a, &b, &o, &res, &e);
  k = crit(&res, "theta_ddot_rad_s2", "rms_rel");
  assert_true(k->pass && fabs(k->value) <= k->tolerance);
  cmp_result_free(&res);
  cmp_table_free(&a);
  cmp_table_free(&b);
  run_free(&r);
}

/* the analytic response reversed in time as the test: the same samples, so the same peak and
 * RMS, but the wrong shape: NRMSE, correlation and the tube fail, never floored away */
static void test_shape_wrong_fails(void **state) {
  (void)state;
  cfg_config c;
  run_result r;
  tiny_bump(&r, &c);
  cmp_table a, b;
  cmp_options o;
  tables(&r, &a, &b, &o);
  int j = cmp_table_find(&b, "theta_ddot_rad_s2"), i = cmp_table_find(&a, "theta_ddot_rad_s2");
  assert_true(i > 0 && j > 0 && a.n == b.n);
  for (size_t k = 0; k < b.n; k++)
    b.col[j][k] = a.col[i][a.n - 1 - k];
  px_err e = {0};
  cmp_result res;
  assert_int_equal(cmp_compare(&a, &b, &o, &res, &e), PX_FAIL);
  assert_true(crit(&res, "theta_ddot_rad_s2", "peak_abs_rel")->pass);
  assert_true(crit(&res, "theta_ddot_rad_s2", "rms_rel")->pass);
  assert_false(crit(&res, "theta_ddot_rad_s2", "nrmse")->pass);
  assert_false(crit(&res, "theta_ddot_rad_s2", "corr")->pass);
  assert_false(crit(&res, "theta_ddot_rad_s2", "tube_outside_frac")->pass);
  cmp_result_free(&res);
  cmp_table_free(&a);
  cmp_table_free(&b);
  run_free(&r);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_flat_road_passes),
      cmocka_unit_test(test_scaled_copy_fails),
      cmocka_unit_test(test_shape_wrong_fails),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
