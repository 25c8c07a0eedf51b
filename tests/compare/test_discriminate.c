/* The discrimination table: the default criteria against traces whose rightness is known.
 *
 * The reference is the analytic model of paper-knm (30 s, 1 kHz), run here through the public
 * analytic/ API. Right rows must pass every default criterion: the ODE model at its default
 * step (mbd/ API), the analytic model under another integrator (arkode-dirk, rtol 1e-6), the
 * analytic model at 512 Hz exported as a foreign file would be (degrees, time in ms, three
 * metadata lines, tab-separated) and read back through cmp_parse_csv_opt, and the ODE pair with
 * the arguments swapped. Wrong rows keep the peak and RMS of theta_ddot (so the paper's two
 * criteria cannot see them) and must fail, each on the criterion named in its row. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <fftw3.h>
#include <stdio.h>

#include "analytic.h"
#include "helpers.h"
#include "mbd.h"
#include "terrain.h"

static cmp_table ref, ode;
static cfg_config cfg;
static terrain tr;

static int run_analytic(const cfg_config *c, cmp_table *out) {
  px_err e = {0};
  analytic_equilibrium eq;
  double Y0;
  terrain_eval(&tr, 0.0, &Y0, NULL, NULL);
  if (analytic_equilibrium_solve(&c->vehicle, Y0, &eq, &e)) return 1;
  double x0[4] = {eq.theta, eq.phi, 0, 0};
  trace t;
  trace_init(&t);
  int st = analytic_simulate(c, &tr, x0, trace_sink_memory(&t), NULL, &e);
  if (!st) st = cmp_table_from_trace(&t, "analytic", out, &e);
  trace_free(&t);
  if (st) printf("analytic: %s\n", e.msg);
  return st;
}

static int setup(void **state) {
  (void)state;
  px_err e = {0};
  if (cfg_preset("paper-knm", &cfg, &e)) return 1;
  if (terrain_build(&cfg.terrain, cfg.run.duration_s, &tr, &e)) return 1;
  if (run_analytic(&cfg, &ref)) return 1;
  trace t;
  trace_init(&t);
  int st = mbd_simulate(&cfg, &tr, trace_sink_memory(&t), NULL, NULL, &e);
  if (!st) st = cmp_table_from_trace(&t, "ode", &ode, &e);
  trace_free(&t);
  return st;
}

static int teardown(void **state) {
  (void)state;
  cmp_table_free(&ref);
  cmp_table_free(&ode);
  terrain_free(&tr);
  return 0;
}

/* ---------------------------------------------------------------- wrong traces */

enum { W_OSC, W_LAG, W_SCRAMBLE, W_SINE, W_N };

/* a copy of the reference with theta_ddot replaced by defect w */
static void make_wrong(int w, cmp_table *out) {
  px_err e;
  const char *names[TR_NCOL];
  for (size_t j = 0; j < ref.ncol; j++)
    names[j] = ref.name[j];
  assert_int_equal(cmp_table_alloc(out, ref.ncol, names, ref.n, "wrong", &e), PX_OK);
  for (size_t j = 0; j < ref.ncol; j++)
    memcpy(out->col[j], ref.col[j], ref.n * sizeof(double));
  int jd = cmp_table_find(&ref, "theta_ddot_rad_s2");
  const double *x = ref.col[jd], *t = ref.col[0];
  double *y = out->col[jd];
  size_t n = ref.n, ip = 0;
  double ms = 0;
  for (size_t i = 0; i < n; i++) {
    ms += x[i] * x[i];
    if (fabs(x[i]) > fabs(x[ip])) ip = i;
  }
  double rms = sqrt(ms / (double)n);
  if (w == W_OSC) { /* + a 13 Hz sine of RMS 5 % of the signal's */
    for (size_t i = 0; i < n; i++)
      y[i] = x[i] + 0.05 * rms * sqrt(2.0) * sin(2 * M_PI * 13.0 * t[i]);
  } else if (w == W_LAG) { /* 2 ms late: two samples at 1 kHz */
    for (size_t i = 0; i < n; i++)
      y[i] = x[i >= 2 ? i - 2 : 0];
  } else if (w == W_SINE) { /* 0.95 x + 2.33 rad/s^2 at 7.7 Hz: the example */
    for (size_t i = 0; i < n; i++)
      y[i] = 0.95 * x[i] + 2.33 * sin(2 * M_PI * 7.7 * t[i]);
  } else { /* the same amplitude spectrum, every phase random */
    fftw_complex *X = fftw_malloc((n / 2 + 1) * sizeof *X);
    double *b = fftw_malloc(n * sizeof *b);
    memcpy(b, x, n * sizeof *b);
    fftw_plan p = fftw_plan_dft_r2c_1d((int)n, b, X, FFTW_ESTIMATE);
    fftw_execute(p);
    fftw_destroy_plan(p);
    rng r = {0x9E3779B97F4A7C15ULL, 0, 0};
    for (size_t k = 1; k < n / 2 + 1; k++) {
      double a = hypot(X[k][0], X[k][1]), ph = 2 * M_PI * rng_uniform(&r);
      X[k][0] = a * cos(ph);
      X[k][1] = a * sin(ph);
    }
    p = fftw_plan_dft_c2r_1d((int)n, X, b, FFTW_ESTIMATE);
    fftw_execute(p);
    fftw_destroy_plan(p);
    for (size_t i = 0; i < n; i++)
      y[i] = b[i] / (double)n;
    fftw_free(X);
    fftw_free(b);
  }
  y[ip] = x[ip]; /* the peak sample kept */
}

static const struct {
  const char *defect;
  const char *caught_by; /* the criterion that must fail */
} wrong_rows[W_N] = {
    {"an added 13 Hz oscillation of 5 % RMS, peak kept", "nrmse"},
    {"a lag of 2 ms", "nrmse"},
    {"a phase-scrambled copy with the same spectrum", "corr"},
    {"0.95 x reference + 2.33 rad/s^2 at 7.7 Hz, peak kept", "band_level_dB"},
};

static const cmp_criterion *crit(const cmp_result *r, const char *chan, const char *name) {
  for (size_t i = 0; i < r->ncrit; i++)
    if (!strcmp(r->crit[i].channel, chan) && !strcmp(r->crit[i].name, name)) return &r->crit[i];
  return NULL;
}

static void print(const char *row, const cmp_result *r) {
  printf("%s: %s\n", row, r->status == PX_OK ? "PASS" : "FAIL");
  for (size_t i = 0; i < r->ncrit; i++)
    printf("  %s\n", r->crit[i].message);
}

static void test_wrong_rows_fail(void **state) {
  (void)state;
  for (int w = 0; w < W_N; w++) {
    cmp_table bad;
    make_wrong(w, &bad);
    cmp_result r;
    px_err e = {0};
    int st = cmp_compare(&ref, &bad, NULL, &r, &e);
    print(wrong_rows[w].defect, &r);
    assert_int_equal(st, PX_FAIL);
    /* the paper's criteria do not see these defects; the shape criteria must */
    const cmp_criterion *c = crit(&r, "theta_ddot_rad_s2", wrong_rows[w].caught_by);
    assert_non_null(c);
    assert_false(c->pass);
    c = crit(&r, "theta_ddot_rad_s2", "peak_abs_rel");
    assert_true(fabs(c->value) < 0.0045);
    cmp_result_free(&r);
    cmp_table_free(&bad);
  }
}

/* ---------------------------------------------------------------- right traces */

static void expect_pass(const char *row, const cmp_table *a, const cmp_table *b,
                        const cmp_options *o, double min_margin) {
  cmp_result r;
  px_err e = {0};
  int st = cmp_compare(a, b, o, &r, &e);
  if (st != PX_OK && st != PX_FAIL) printf("%s: %s\n", row, e.msg);
  print(row, &r);
  assert_int_equal(st, PX_OK);
  for (size_t i = 0; i < r.ncrit; i++)
    assert_true(r.crit[i].margin >= min_margin);
  cmp_result_free(&r);
}

static void test_ode_default_step(void **state) {
  (void)state;
  /* the default: the adaptive, centred step with a largest step of 1e-4 s (issue 21) */
  assert_int_equal(cfg.mbd.step, CFG_MBD_ADAPTIVE);
  assert_true(fabs(cfg.mbd.step_s - 1e-4) < 1e-18);
  expect_pass("ODE at the default step", &ref, &ode, NULL, 2.0);
}

static void test_swapped(void **state) {
  (void)state;
  expect_pass("ODE against the analytic model, swapped", &ode, &ref, NULL, 2.0);
}

static void test_other_integrator(void **state) {
  (void)state;
  cfg_config c = cfg;
  c.analytic.integrator = CFG_INT_CVODE_BDF;
  c.analytic.rtol = 1e-6;
  cmp_table other;
  assert_int_equal(run_analytic(&c, &other), 0);
  expect_pass("analytic, cvode-bdf at rtol 1e-6", &ref, &other, NULL, 2.0);
  cmp_table_free(&other);
}

/* the analytic model at 512 Hz, written as an ADAMS-style export and read back */
static void test_foreign_export(void **state) {
  (void)state;
  cfg_config c = cfg;
  c.run.output_hz = 512;
  cmp_table a512;
  assert_int_equal(run_analytic(&c, &a512), 0);
  int jt = cmp_table_find(&a512, "theta_rad"), jd = cmp_table_find(&a512, "theta_ddot_rad_s2");
  size_t cap = 64 * a512.n + 256, len = 0;
  char *buf = malloc(cap);
  len += (size_t)snprintf(buf + len, cap - len,
                          "Model: station 1\nExported by a multibody code\nUnits: ms, deg\n"
                          "Time [ms]\tPITCH [deg]\tPITCH_ACC [deg/s^2]\n");
  double d = 180 / M_PI;
  for (size_t i = 0; i < a512.n; i++)
    len += (size_t)snprintf(buf + len, cap - len, "%.10g\t%.12g\t%.12g\n", 1e3 * a512.col[0][i],
                            d * a512.col[jt][i], d * a512.col[jd][i]);
  cmp_table f;
  px_err e = {0};
  cmp_csv_options co = {-1, 0.001, NULL, 0};
  int st = cmp_parse_csv_opt(buf, len, "adams.tab", &co, &f, &e);
  if (st) printf("%s\n", e.msg);
  assert_int_equal(st, PX_OK);
  assert_int_equal(f.ncol, 3);
  assert_true(fabs(f.col[0][f.n - 1] - 30.0) < 1e-9);
  /* read in ms, the same file is refused as a unit mistake */
  cmp_table ms;
  assert_int_equal(cmp_parse_csv_opt(buf, len, "adams.tab", NULL, &ms, &e), PX_OK);
  assert_int_equal(cmp_check_time_units(&ref, &ms, &e), PX_EINPUT);
  printf("%s\n", e.msg);
  assert_non_null(strstr(e.msg, "--time-scale 0.001"));
  cmp_table_free(&ms);
  assert_int_equal(cmp_check_time_units(&ref, &f, &e), PX_OK);

  cmp_options o;
  cmp_options_init(&o, NULL);
  char spec[128];
  assert_int_equal(cmp_options_add_map(&o, "theta_rad=PITCH [deg]", &e), PX_OK);
  assert_int_equal(cmp_options_add_map(&o, "theta_ddot_rad_s2=PITCH_ACC [deg/s^2]", &e), PX_OK);
  snprintf(spec, sizeof spec, "theta_rad=%.17g", 1 / d);
  assert_int_equal(cmp_options_add_scale(&o, spec, &e), PX_OK);
  snprintf(spec, sizeof spec, "theta_ddot_rad_s2=%.17g", 1 / d);
  assert_int_equal(cmp_options_add_scale(&o, spec, &e), PX_OK);
  expect_pass("analytic at 512 Hz, degrees, ms, metadata, tabs", &ref, &f, &o, 1.25);
  expect_pass("the same, swapped", &a512, &ref, NULL, 1.25);
  free(buf);
  cmp_table_free(&f);
  cmp_table_free(&a512);
}

/* the INI key and --gate: a user gates any channel; a gated channel missing is an error */
static void test_user_gates(void **state) {
  (void)state;
  cfg_config c;
  px_err e = {0};
  const char *sets[] = {"compare.gate=theta_ddot_rad_s2:nrmse=0.00005, phi_rad:corr=0.9999"};
  assert_int_equal(cfg_load("paper-knm", sets, 1, &c, &e), PX_OK);
  cmp_options o;
  cmp_options_init(&o, &c.compare);
  cmp_result r;
  assert_int_equal(cmp_compare(&ref, &ode, &o, &r, &e), PX_FAIL); /* 0.0103 % > 0.005 % */
  assert_false(crit(&r, "theta_ddot_rad_s2", "nrmse")->pass);
  assert_true(fabs(crit(&r, "theta_ddot_rad_s2", "nrmse")->tolerance - 0.00005) < 1e-18);
  assert_true(crit(&r, "phi_rad", "corr")->pass);
  assert_int_equal(r.ncrit, 13);
  cmp_result_free(&r);

  /* --gate after the INI: the later one wins */
  assert_int_equal(cmp_options_add_gate(&o, "theta_ddot_rad_s2:nrmse=0.01", &e), PX_OK);
  assert_int_equal(cmp_compare(&ref, &ode, &o, &r, &e), PX_OK);
  cmp_result_free(&r);

  /* refusals */
  assert_int_equal(cmp_options_add_gate(&o, "theta_rad:wiggle=1", &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "accepted: peak, rms, nrmse, corr, tube, band"));
  assert_int_equal(cmp_options_add_gate(&o, "theta_rad:corr=1.5", &e), PX_EINPUT);
  assert_int_equal(cmp_options_add_gate(&o, "no_such_m:rms=0.1", &e), PX_OK);
  assert_int_equal(cmp_compare(&ref, &ode, &o, &r, &e), PX_EINPUT);
  printf("%s\n", e.msg);
  assert_non_null(strstr(e.msg, "gated channel 'no_such_m' is not in the reference"));
  cmp_options_init(&o, &c.compare);
  snprintf(o.cfg.gate, sizeof o.cfg.gate, "theta_rad=0.1");
  assert_int_equal(cmp_compare(&ref, &ode, &o, &r, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "[compare] gate: gate 'theta_rad=0.1'"));
}

/* swapped arguments: every metric the same up to the choice of denominator */
static void check_swap(const cmp_table *a, const cmp_table *b) {
  cmp_result f, s;
  px_err e = {0};
  int v1 = cmp_compare(a, b, NULL, &f, &e), v2 = cmp_compare(b, a, NULL, &s, &e);
  assert_true(v1 == PX_OK && v2 == PX_OK);
  assert_int_equal(f.n, s.n);
  assert_true(f.t0_s == s.t0_s && f.t1_s == s.t1_s && f.dt_s == s.dt_s);
  for (size_t i = 0; i < f.nchan; i++) {
    const cmp_channel *x = &f.chan[i], *y = &s.chan[i];
    double tol = 1e-12;
    /* the same samples: symmetric measures are equal */
    assert_true(fabs(x->rms_err - y->rms_err) <= tol * x->rms_err + 1e-300);
    assert_true(x->max_abs_err == y->max_abs_err);
    assert_true(fabs(x->corr - y->corr) <= tol);
    assert_true(fabs(x->lag_s + y->lag_s) <= 1e-9);
    assert_true(fabs(x->coherence_weighted - y->coherence_weighted) <= 0.02);
    /* relative ones: (b - a)/a against (a - b)/b */
    assert_true(fabs(y->peak_rel + x->peak_rel / (1 + x->peak_rel)) <= tol);
    assert_true(fabs(y->rms_rel + x->rms_rel / (1 + x->rms_rel)) <= tol);
    assert_true(fabs(y->nrmse * y->ref_sd - x->nrmse * x->ref_sd) <= tol * x->rms_err);
    if (x->band_energy == y->band_energy && x->band_worst_Hz == y->band_worst_Hz)
      assert_true(fabs(x->band_max_dB - y->band_max_dB) <= 1e-9);
    /* the tube's width has the reference in it: outside counts agree when both have none */
    assert_true(x->tube_outside == 0 && y->tube_outside == 0);
  }
  cmp_result_free(&f);
  cmp_result_free(&s);
}

static void test_symmetric(void **state) {
  (void)state;
  check_swap(&ref, &ode);
  cfg_config c = cfg;
  c.run.output_hz = 512;
  cmp_table a512;
  assert_int_equal(run_analytic(&c, &a512), 0);
  check_swap(&ref, &a512);
  cmp_result r;
  px_err e = {0};
  assert_int_equal(cmp_compare(&ref, &a512, NULL, &r, &e), PX_OK);
  assert_int_equal(r.resampled, CMP_RESAMPLE_REF); /* the finer one is low-passed */
  assert_true(fabs(r.dt_s - 1.0 / 512) < 1e-15 && fabs(r.aa_cutoff_Hz - 256) < 1e-9);
  cmp_result_free(&r);
  cmp_table_free(&a512);
}

/* the printed stiffness (preset paper): the models part near the end, where the arm swings up
 * past the horizontal; the window before it is judged too (as information) */
static void test_paper_divergence(void **state) {
  (void)state;
  cfg_config c;
  px_err e = {0};
  terrain keep = tr;
  assert_int_equal(cfg_preset("paper", &c, &e), PX_OK);
  assert_int_equal(terrain_build(&c.terrain, c.run.duration_s, &tr, &e), PX_OK);
  cmp_table a, m;
  assert_int_equal(run_analytic(&c, &a), 0);
  trace t;
  trace_init(&t);
  assert_int_equal(mbd_simulate(&c, &tr, trace_sink_memory(&t), NULL, NULL, &e), PX_OK);
  assert_int_equal(cmp_table_from_trace(&t, "ode", &m, &e), PX_OK);
  trace_free(&t);
  terrain_free(&tr);
  tr = keep;
  cmp_options o;
  cmp_options_init(&o, &c.compare);
  o.arm_alpha_rad = c.vehicle.station[0].alpha;
  cmp_result r;
  assert_int_equal(cmp_compare(&a, &m, &o, &r, &e), PX_FAIL);
  const cmp_channel *h = &r.chan[cmp_table_find(&a, "theta_ddot_rad_s2") - 1];
  printf("paper: theta_ddot leaves its tube at %.4f s: phi %.4f / %.4f rad, theta %.4f / %.4f "
         "rad, arm past the horizontal %d / %d, tyre in tension %d / %d; before: %s\n",
         h->t_diverge_s, h->div_ref_phi, h->div_test_phi, h->div_ref_theta, h->div_test_theta,
         h->div_ref_arm_up, h->div_test_arm_up, h->div_ref_tension, h->div_test_tension,
         h->before_status == PX_OK ? "pass" : "fail");
  assert_true(h->t_diverge_s > 29.8 && h->t_diverge_s < 29.95);
  /* the arm well up past the horizontal in both (at rest phi is 0.26 rad in paper-knm) */
  assert_true(h->div_ref_phi > 2.0 && h->div_test_phi > 2.0);
  assert_true(h->div_ref_arm_up == 1 && h->div_test_arm_up == 1);
  assert_true(h->before_status == PX_OK || h->before_status == PX_FAIL);
  assert_true(fabs(h->before_end_s - (h->t_diverge_s - 1e-3)) < 1e-9);
  cmp_result_free(&r);
  cmp_table_free(&a);
  cmp_table_free(&m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ode_default_step), cmocka_unit_test(test_swapped),
      cmocka_unit_test(test_other_integrator), cmocka_unit_test(test_foreign_export),
      cmocka_unit_test(test_wrong_rows_fail),  cmocka_unit_test(test_paper_divergence),
      cmocka_unit_test(test_symmetric),        cmocka_unit_test(test_user_gates),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
