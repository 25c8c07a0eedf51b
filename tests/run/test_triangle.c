/* The triangle in every report of `pitchx run` and of each `pitchx paper` reading (issue 20):
 * a model made wrong on purpose must be named as the one that stands apart.
 *
 * The wrong model is the analytic table registered as "analytic-stiff", whose create makes the
 * tyre 5 % stiffer (an override only it sees). Expected, independently of the reports' code:
 * its three pairs (against analytic, ode and mujoco) fail, since the stiffer tyre moves peak and
 * RMS of theta_ddot by more than the 0.45 % / 0.33 % gates, while the built-in models agree
 * with each other on this short paper-knm run; so it alone stands apart, and report.json
 * ("triangle": kind apart, apart analytic-stiff, every pair), report.md, report.html (the
 * sentence and the pairs' table), junit.xml (the triangle properties) say so, in the run's
 * folder and in both paper readings'. With two models (the same run seen as two) no report
 * has a triangle. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static char dir[] = "/tmp/pitchx-triangle-XXXXXX";
static model_ops stiff_ops;

static int stiff_create(const cfg_config *c, const terrain *tr, void **out, px_err *err) {
  cfg_config k = *c;
  k.vehicle.station[0].kt *= 1.05;
  return model_analytic_ops.create(&k, tr, out, err);
}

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

static char *file(const char *folder, const char *name) {
  char path[512];
  snprintf(path, sizeof path, "%s/%s", folder, name);
  return slurp(path);
}

static void want(const char *text, const char *what, const char *where) {
  if (!strstr(text, what)) fail_msg("%s lacks '%s'", where, what);
}

static void short_config(const char *preset, cfg_config *c) {
  px_err err = {0};
  if (cfg_preset(preset, c, &err)) fail_msg("%s", err.msg);
  c->run.duration_s = 1.5;
  c->ride.start_s = 0.2;
}

/* report.json against the schema where python3-jsonschema is found */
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

/* the four report files of one run's folder name analytic-stiff as the model apart; n models */
static void check_apart(const char *folder, size_t n) {
  const char *sentence = "Triangle: analytic-stiff differs from analytic, ode and mujoco (by ";
  char *json = file(folder, "report.json");
  want(json, "\"triangle\": {", folder);
  want(json, "\"kind\": \"apart\",\n    \"apart\": \"analytic-stiff\",\n    \"between\": null",
       folder);
  want(json, "\"sentence\": \"analytic-stiff differs from analytic, ode and mujoco (by ", folder);
  want(json, "\"deviation\": \"theta_ddot_rad_s2 nrmse\"", folder);
  /* every pair, its agreement: the three of analytic-stiff disagree, the others agree */
  assert_int_equal(count(json, "\"agree\": false"), n - 1);
  assert_int_equal(count(json, "\"agree\": true"), (n - 1) * (n - 2) / 2);
  free(json);
  char *md = file(folder, "report.md");
  want(md, "### The triangle: which model stands apart", folder);
  want(md, sentence, folder);
  want(md, "| analytic-stiff vs mujoco | information |", folder);
  free(md);
  char *html = file(folder, "report.html");
  want(html, sentence, folder);
  want(html, "<th scope=\"col\">smallest margin (tolerance / measured)</th>", folder);
  want(html, "<td>analytic-stiff vs analytic</td>", folder);
  free(html);
  char *xml = file(folder, "junit.xml");
  want(xml, "<property name=\"triangle_apart\" value=\"analytic-stiff\"/>", folder);
  want(xml, "<property name=\"triangle_kind\" value=\"apart\"/>", folder);
  want(xml, "<property name=\"triangle\" value=\"analytic-stiff differs from analytic, ode",
       folder);
  free(xml);
  check_schema(folder);
}

static void test_run_names_the_wrong_model(void **state) {
  (void)state;
  static cfg_config c;
  static run_result r;
  short_config("paper-knm", &c);
  px_err err = {0};
  int rc = run_both(&c, &r, &err);
  assert_int_equal(rc, PX_FAIL);
  assert_int_equal(r.nmodel, 4);
  assert_ptr_equal(r.model[3].ops, &stiff_ops);
  run_triangle t;
  assert_int_equal(run_triangle_of(&r, &t), 1);
  assert_int_equal(t.t.kind, CMP_TRI_APART);
  assert_int_equal(t.t.model, 3);
  char folder[256];
  snprintf(folder, sizeof folder, "%s/run", dir);
  assert_int_equal(mkdir(folder, 0777), 0);
  if (run_write_reports(&r, folder, 1, &err)) fail_msg("%s", err.msg);
  check_apart(folder, 4);

  /* the same run seen with two models: no triangle in any report */
  static run_result two;
  two = r;
  two.nmodel = 2;
  two.npair = 1;
  assert_int_equal(run_triangle_of(&two, &t), 0);
  snprintf(folder, sizeof folder, "%s/two", dir);
  assert_int_equal(mkdir(folder, 0777), 0);
  if (run_write_reports(&two, folder, 1, &err)) fail_msg("%s", err.msg);
  static const char *const names[] = {"report.json", "report.md", "report.html", "junit.xml"};
  for (int i = 0; i < 4; i++) {
    char *s = file(folder, names[i]);
    if (strstr(s, "riangle")) fail_msg("%s/%s has a triangle with two models", folder, names[i]);
    free(s);
  }
  run_free(&r);
}

static void test_paper_names_the_wrong_model(void **state) {
  (void)state;
  static cfg_config c[2];
  static run_result r[2];
  short_config("paper", &c[0]);
  short_config("paper-knm", &c[1]);
  char out[256], folder[512];
  snprintf(out, sizeof out, "%s/paper", dir);
  px_err err = {0};
  int verdict[2];
  run_paper_times pt;
  int rc = run_paper(c, out, 1, r, verdict, &pt, &err);
  if (rc != PX_OK && rc != PX_FAIL) fail_msg("paper: %d: %s", rc, err.msg);
  snprintf(folder, sizeof folder, "%s/paper-knm", out);
  check_apart(folder, 4);
  /* the combined page: paper-knm's triangle at the top and in its reading; the JUnit suite */
  char *json = file(out, "report.json");
  assert_true(count(json, "\"apart\": \"analytic-stiff\"") >= 2);
  free(json);
  char *md = file(out, "report.md");
  want(md, "- paper-knm triangle: analytic-stiff differs from analytic, ode and mujoco", out);
  /* the table: a column per engine beside MATLAB and ADAMS, a deviation column per engine; the
     gated reading's rows fail (the stiff model's peak and RMS are off by more than the gates) */
  want(md,
       "| MBD (ADAMS / ode) | mujoco | analytic-stiff | deviation (ADAMS / ode) | deviation "
       "(mujoco) | deviation (analytic-stiff) | tolerance | verdict |",
       out);
  assert_int_equal(count(md, "| 0.45 % | fail |") + count(md, "| 0.33 % | fail |") >= 2, 1);
  free(md);
  char *xml = file(out, "junit.xml");
  assert_true(count(xml, "<property name=\"triangle\" value=") == 2);
  want(xml, "<property name=\"triangle_apart\" value=\"analytic-stiff\"/>", out);
  free(xml);
  char *html = file(out, "report.html");
  want(html, "Triangle: analytic-stiff differs from analytic, ode and mujoco", out);
  free(html);
  for (int k = 0; k < 2; k++)
    run_free(&r[k]);
}

static int setup(void **state) {
  (void)state;
  stiff_ops = model_analytic_ops;
  stiff_ops.name = "analytic-stiff";
  stiff_ops.summary = "the paper's equations with a 5 % stiffer tyre (wrong on purpose)";
  stiff_ops.create = stiff_create;
  px_err err = {0};
  if (model_register(&stiff_ops, &err)) return -1;
  return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  char cmd[128];
  if (getenv("KEEP")) return 0;
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  return system(cmd) == 0 ? 0 : -1;
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_run_names_the_wrong_model),
      cmocka_unit_test(test_paper_names_the_wrong_model),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
