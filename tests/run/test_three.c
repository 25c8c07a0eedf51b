/* A third model registered at run time is run, compared and reported by `pitchx run` and
 * `pitchx paper` (their library pipelines: run_both + run_write_reports, run_paper) with no
 * other change.
 *
 * The model is the analytic table under the name "analytic-rk4" (registered after the built-in
 * engines, listed by hand below) whose create forces the rk4
 * integrator (1 ms steps). Expected, independently of the reports' code:
 *  - the built-in engines and then the test's model in registry order, every engine against
 *    the analytic reference (gated), then every pair of engines (information);
 *  - NAME.csv for each model, 1.5 s at 1 kHz: a header and rows 0..1500;
 *  - report.json names the model in "models", in "runs", in "equilibrium", in the ride metrics
 *    and in "more_comparisons" (both of its pairs, the engine pair not gated);
 *  - junit.xml has its cases under pitchx.paper-knm.analytic-rk4_vs_analytic and, skipped
 *    (information only), under pitchx.paper-knm.analytic-rk4_vs_ode; report.md a section each;
 *  - the verdict is every gated pair's: with the third model's tyre stiffer by 5 % its pair
 *    fails (peak and RMS of theta_ddot move by more than the 0.45 % / 0.33 % gates) and so
 *    does the run, while ode against analytic still passes;
 *  - `pitchx paper`: both readings' folders hold analytic-rk4.csv, the combined report.json
 *    and junit.xml carry its pairs;
 *  - `pitchx ride` (run_ride_course_search + run_write_ride, 20 m at 5 and 10 km/h, no bisection): the
 *    third model's absorbed power at every speed (within 0.1 % of the reference's: rk4 at 1 ms
 *    against CVODE), its object, columns and table column in ride.json, ride.csv, ride.html;
 *  - `pitchx sweep` (sweep_exec + sweep_gather, a 2-case grid, --keep-runs): each case file
 *    lists its two further pairs with their criteria, each kept run holds analytic-rk4.csv,
 *    and the gathered sweep.csv has the gated pair's criteria as columns (not the engine
 *    pair's). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "run.h"
#include "speed.h"
#include "sweep.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[] = "/tmp/pitchx-three-XXXXXX";
/* the engines built into pitchx, in registry order (analytic/, mbd/, mujoco/: docs/architecture.md;
 * written here by hand, not read from the registry under test); the test's model registers
 * after them, so a run has NB + 1 models */
static const char *const builtin[] = {"analytic", "ode", "mujoco"};
#define NB (int)(sizeof builtin / sizeof builtin[0])
#define NM (NB + 1)
static int stiffer; /* 1: the third model's tyre is 5 % stiffer (read in the child after fork) */

static int rk4_create(const cfg_config *c, const terrain *tr, void **out, px_err *err) {
  cfg_config k = *c;
  k.analytic.integrator = CFG_INT_RK4;
  if (stiffer) k.vehicle.station[0].kt *= 1.05;
  return model_analytic_ops.create(&k, tr, out, err);
}

static const char *rk4_method(const cfg_config *c) {
  (void)c;
  return "rk4";
}
static void rk4_settings(const cfg_config *c, char *buf, size_t n) {
  snprintf(buf, n, "rk4, step %.3g s", c->analytic.max_step_s);
}

static model_ops rk4_ops;

static char *slurp(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) fail_msg("%s: cannot open", path);
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *s = malloc((size_t)n + 1);
  assert_non_null(s);
  assert_int_equal(fread(s, 1, (size_t)n, f), (size_t)n);
  s[n] = '\0';
  fclose(f);
  return s;
}

static size_t count(const char *s, const char *what) {
  size_t n = 0;
  for (const char *p = s; (p = strstr(p, what)); p += strlen(what))
    n++;
  return n;
}

static void want(const char *text, const char *file, const char *what) {
  if (!strstr(text, what)) fail_msg("%s lacks '%s'", file, what);
}

/* report.json against reports/schema/report.schema.json where python3-jsonschema is found
   (the e2e tests' check; skipped silently without it, the e2e tests say so) */
static void check_schema(const char *folder) {
  if (system("python3 -c 'import jsonschema' 2>/dev/null") != 0) return;
  char cmd[1024];
  snprintf(cmd, sizeof cmd,
           "python3 -c 'import json,sys,jsonschema; s=json.load(open(sys.argv[1])); "
           "jsonschema.validators.validator_for(s)(s).validate(json.load(open(sys.argv[2])))' "
           "'%s/reports/schema/report.schema.json' '%s/report.json'",
           PITCHX_SOURCE_DIR, folder);
  if (system(cmd) != 0) fail_msg("%s/report.json does not validate against the schema", folder);
}

static void check_csv(const char *folder, const char *name, size_t rows) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s.csv", folder, name);
  char *s = slurp(path);
  assert_int_equal(count(s, "\n"), rows + 1);
  free(s);
}

static void short_config(const char *preset, cfg_config *c) {
  px_err err = {0};
  if (cfg_preset(preset, c, &err)) fail_msg("%s", err.msg);
  c->run.duration_s = 1.5;
  c->ride.start_s = 0.2; /* the ride metrics too, on this short run */
}

/* the files of one run's folder: each model's trace, report.json, junit.xml, report.md */
static void check_run_folder(const char *folder, const char *cfgname, size_t rows) {
  for (int k = 0; k < NB; k++)
    check_csv(folder, builtin[k], rows);
  check_csv(folder, "analytic-rk4", rows);
  char path[512], cls[128];
  snprintf(path, sizeof path, "%s/report.json", folder);
  char *json = slurp(path);
  want(json, path, "\"models\": [");
  want(json, path, "\"name\": \"analytic-rk4\"");
  want(json, path, "\"more_comparisons\": [");
  want(json, path, "\"more_pairs\": [");
  /* its pairs, against each built-in model, x (cmp, ride, triangle) */
  assert_int_equal(count(json, "\"test\": \"analytic-rk4\""), 3 * NB);
  want(json, path,
       "\"reference\": \"ode\",\n      \"test\": \"analytic-rk4\",\n      \"gated\": "
       "false");
  want(json, path, "\"analytic-rk4_run_s\"");
  want(json, path, "\"analytic-rk4\": {\n      \"method\": \"rk4\"");
  /* runs, equilibrium and ride: an object each */
  assert_true(count(json, "\"analytic-rk4\": {") >= 3);
  free(json);
  snprintf(path, sizeof path, "%s/junit.xml", folder);
  char *xml = slurp(path);
  snprintf(cls, sizeof cls, "classname=\"pitchx.%s.analytic-rk4_vs_analytic\"", cfgname);
  want(xml, path, cls);
  snprintf(cls, sizeof cls, "classname=\"pitchx.%s.analytic-rk4_vs_ode\"", cfgname);
  want(xml, path, cls);
  free(xml);
  snprintf(path, sizeof path, "%s/report.md", folder);
  char *md = slurp(path);
  want(md, path, "### analytic-rk4 vs analytic (gated");
  want(md, path, "### analytic-rk4 vs ode (information only");
  free(md);
  snprintf(path, sizeof path, "%s/report.html", folder);
  char *html = slurp(path);
  want(html, path, "analytic-rk4 vs ode (information only");
  free(html);
  check_schema(folder);
}

static void test_run_reports_three_models(void **state) {
  (void)state;
  static cfg_config c;
  static run_result r;
  short_config("paper-knm", &c);
  px_err err = {0};
  int rc = run_both(&c, &r, &err);
  if (rc != PX_OK) fail_msg("run: %d: %s", rc, err.msg);
  assert_int_equal(r.nmodel, NM);
  for (int k = 0; k < NB; k++)
    assert_string_equal(r.model[k].ops->name, builtin[k]);
  assert_ptr_equal(r.model[NM - 1].ops, &rk4_ops);
  /* every engine against the reference (gated), then every pair of engines (information) */
  assert_int_equal(r.npair, NM * (NM - 1) / 2);
  int p = 0;
  for (int i = 0; i < NM; i++)
    for (int k = i + 1; k < NM; k++) {
      int at = i == 0 ? k - 1 : p; /* gated pairs first */
      if (i == 0) {
        assert_int_equal(r.pair[at].ref, 0);
        assert_int_equal(r.pair[at].test, k);
        assert_int_equal(r.pair[at].gated, 1);
      }
      p++;
    }
  p = NM - 1;
  for (int i = 1; i < NM; i++)
    for (int k = i + 1; k < NM; k++, p++) {
      assert_int_equal(r.pair[p].ref, i);
      assert_int_equal(r.pair[p].test, k);
      assert_int_equal(r.pair[p].gated, 0);
    }
  for (int q = 0; q < NM * (NM - 1) / 2; q++)
    assert_true(r.pair[q].cmp.ncrit > 0);
  /* rk4 at 1 ms against CVODE: the same answer well within the gates */
  assert_int_equal(r.pair[NM - 2].cmp.status, PX_OK);
  char folder[256];
  snprintf(folder, sizeof folder, "%s/run", dir);
  assert_int_equal(mkdir(folder, 0777), 0);
  if (run_write_reports(&r, folder, 1, &err)) fail_msg("%s", err.msg);
  check_run_folder(folder, "paper-knm", 1501);
  /* the overlaid figures draw the third model's curve: the same figures of the same run seen
     with two models are shorter; the terrain figure (no model) is the same */
  static run_result two;
  two = r;
  two.nmodel = 2;
  run_figs f3, f2;
  if (run_figures(&r, &f3, &err) || run_figures(&two, &f2, &err)) fail_msg("%s", err.msg);
  assert_string_equal(f3.svg[0], f2.svg[0]);
  static const int overlaid[] = {1, 2, 3, 7, 8}; /* 6a, 6b, the zoom, phi, the tyre */
  for (int i = 0; i < 5; i++)
    assert_true(strlen(f3.svg[overlaid[i]]) > strlen(f2.svg[overlaid[i]]) + 1000);
  run_figs_free(&f3);
  run_figs_free(&f2);
  run_free(&r);
}

/* the cost guard counts every trace: 1501 rows x 256 B x NM held, x (530 + 244 (NM - 2)) B
 * written */
static void test_guard_counts_three_models(void **state) {
  (void)state;
  static cfg_config c;
  short_config("paper-knm", &c);
  run_estimate e;
  run_guard_estimate(&c, RUN_GUARD_RUN, &e);
  assert_true(fabs(e.memory_B - 1501.0 * 256.0 * NM) < 1e-6);
  assert_true(fabs(e.output_B - 1501.0 * (530.0 + 244.0 * (NM - 2))) < 1e-6);
}

static void test_third_model_gates_the_verdict(void **state) {
  (void)state;
  static cfg_config c;
  static run_result r;
  short_config("paper-knm", &c);
  px_err err = {0};
  stiffer = 1;
  int rc = run_both(&c, &r, &err);
  stiffer = 0;
  assert_int_equal(rc, PX_FAIL);
  assert_int_equal(r.verdict, PX_FAIL);
  assert_int_equal(r.pair[0].cmp.status, PX_OK);        /* ode against analytic */
  assert_int_equal(r.pair[NM - 2].cmp.status, PX_FAIL); /* the stiffer model against analytic */
  char folder[256]; /* its report.json: verdict fail with the first comparison's pass */
  snprintf(folder, sizeof folder, "%s/fail", dir);
  assert_int_equal(mkdir(folder, 0777), 0);
  if (run_write_reports(&r, folder, 1, &err)) fail_msg("%s", err.msg);
  check_schema(folder);
  run_free(&r);
}

static void test_paper_reports_three_models(void **state) {
  (void)state;
  static cfg_config c[2];
  static run_result r[2];
  short_config("paper", &c[0]);
  short_config("paper-knm", &c[1]);
  char out[256];
  snprintf(out, sizeof out, "%s/paper", dir);
  px_err err = {0};
  int verdict[2];
  run_paper_times t;
  int rc = run_paper(c, out, 1, r, verdict, &t, &err);
  if (rc != PX_OK && rc != PX_FAIL) fail_msg("paper: %d: %s", rc, err.msg);
  char folder[512];
  snprintf(folder, sizeof folder, "%s/paper-knm", out);
  check_run_folder(folder, "paper-knm", 1501);
  snprintf(folder, sizeof folder, "%s/paper", out);
  check_run_folder(folder, "paper", 1501);
  char path[512];
  snprintf(path, sizeof path, "%s/report.json", out);
  char *json = slurp(path);
  /* paper-knm's members, then each reading's more_comparisons */
  assert_int_equal(count(json, "\"more_comparisons\": ["), 3);
  free(json);
  snprintf(path, sizeof path, "%s/junit.xml", out);
  char *xml = slurp(path);
  want(xml, path, "classname=\"pitchx.paper-knm.analytic-rk4_vs_analytic\"");
  want(xml, path, "classname=\"pitchx.paper.analytic-rk4_vs_ode\"");
  free(xml);
  snprintf(path, sizeof path, "%s/report.md", out);
  char *md = slurp(path);
  want(md, path, "| mujoco | analytic-rk4 | deviation (ADAMS / ode) |");
  free(md);
  for (int k = 0; k < 2; k++)
    run_free(&r[k]);
}

static void test_ride_reports_three_models(void **state) {
  (void)state;
  static cfg_config c;
  short_config("paper-knm", &c);
  c.run.distance_m = 20; /* the same-output check's ride: 20 m at 5 to 10 km/h */
  c.ride.start_s = 3;
  run_ride_opts o = {c.ride.limit_w, 5, 5, 10, 5, 0, NULL}; /* two runs, no bisection */
  static run_ride_course rc;
  px_err err = {0};
  if (run_ride_course_search(&c, &o, &rc, &err)) fail_msg("ride: %s", err.msg);
  assert_int_equal(rc.nmodel, NM);
  assert_string_equal(rc.name[NM - 1], "analytic-rk4");
  assert_true(rc.nev >= 2);
  for (size_t i = 0; i < rc.nev; i++) { /* rk4 at 1 ms gives the reference's power */
    assert_int_equal(rc.ev[i].nmodel, NM);
    assert_true(rc.ev[i].p_w[NM - 1] > 0);
    assert_true(fabs(rc.ev[i].p_w[NM - 1] / rc.ev[i].p_w[0] - 1) < 1e-3);
  }
  char out[256], path[512];
  snprintf(out, sizeof out, "%s/ride", dir);
  assert_int_equal(mkdir(out, 0777), 0);
  if (run_write_ride(&rc, 1, &o, &c, out, 1, &err)) fail_msg("%s", err.msg);
  snprintf(path, sizeof path, "%s/ride.json", out);
  char *json = slurp(path);
  want(json, path, "\"analytic-rk4\": {");
  want(json, path, "\"absorbed_power_analytic-rk4_W\"");
  want(json, path, "\"more_limit_speed_differences_kmh\"");
  free(json);
  snprintf(path, sizeof path, "%s/ride.csv", out);
  char *csv = slurp(path);
  char col[128];
  snprintf(col, sizeof col, ",wk_rms_%s_m_s2,wk_rms_analytic-rk4_m_s2,", builtin[NB - 1]);
  want(csv, path, col);
  snprintf(col, sizeof col, ",status_%s,status_analytic-rk4\n", builtin[NB - 1]);
  want(csv, path, col);
  free(csv);
  snprintf(path, sizeof path, "%s/ride.html", out);
  char *html = slurp(path);
  want(html, path, "analytic-rk4 limit (km/h)");
  free(html);
  run_ride_course_free(&rc);
}

static void test_sweep_reports_three_models(void **state) {
  (void)state;
  static const char text[] = "[sweep]\nbase = paper-knm\nterrain.speed_kmh = 20, 30\n";
  static sweep_spec spec;
  sweep_plan plan;
  px_err err = {0};
  if (sweep_load_buffer("three.ini", text, strlen(text), 0, &spec, &err)) fail_msg("%s", err.msg);
  if (sweep_plan_build(&spec, &plan, &err)) fail_msg("%s", err.msg);
  static const char *const sets[] = {"run.duration_s=1.5", "ride.start_s=0.2"};
  sweep_plan_user_sets(&plan, sets, 2);
  char out[256];
  snprintf(out, sizeof out, "%s/sweep", dir);
  sweep_exec_opts o = {
      .dir = out, .jobs = 1, .deterministic = 1, .keep_runs = 1, .sets = sets, .nsets = 2};
  if (sweep_exec(&spec, &plan, &o, &err)) fail_msg("sweep: %s", err.msg);
  int rc = sweep_gather(&spec, &plan, &o, 0, NULL, NULL, &err);
  if (rc != PX_OK && rc != PX_FAIL) fail_msg("gather: %d: %s", rc, err.msg);
  char path[512];
  snprintf(path, sizeof path, "%s/sweep.csv", out);
  char *csv = slurp(path); /* every pair's criteria as columns (the engine pairs' are
                              information, issue 20), every further model's steps and time */
  want(csv, path, ",analytic-rk4_vs_analytic:theta_ddot_rad_s2.");
  want(csv, path, ",analytic-rk4_vs_ode:theta_ddot_rad_s2.");
  want(csv, path, ",analytic-rk4_steps,t_analytic-rk4_s,");
  free(csv);
  for (int id = 0; id < 2; id++) {
    snprintf(path, sizeof path, "%s/cases/%d.json", out, id);
    char *json = slurp(path);
    want(json, path, "\"more_pairs\": [");
    assert_int_equal(count(json, "\"test\": \"analytic-rk4\""), NB); /* against each */
    free(json);
    snprintf(path, sizeof path, "%s/runs/%d", out, id);
    check_run_folder(path, "paper-knm", 1501);
  }
  sweep_plan_free(&plan);
  sweep_spec_free(&spec);
}

static int setup(void **state) {
  (void)state;
  rk4_ops = model_analytic_ops;
  rk4_ops.name = "analytic-rk4";
  rk4_ops.summary = "the paper's equations, fixed-step RK4";
  rk4_ops.create = rk4_create;
  rk4_ops.method = rk4_method; /* the table's own words in the reports */
  rk4_ops.settings = rk4_settings;
  px_err err = {0};
  if (model_register(&rk4_ops, &err)) return -1;
  return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  char cmd[128];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  return system(cmd) == 0 ? 0 : -1;
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_run_reports_three_models),
      cmocka_unit_test(test_guard_counts_three_models),
      cmocka_unit_test(test_third_model_gates_the_verdict),
      cmocka_unit_test(test_paper_reports_three_models),
      cmocka_unit_test(test_ride_reports_three_models),
      cmocka_unit_test(test_sweep_reports_three_models),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
