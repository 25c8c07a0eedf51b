/* The failure report (run_write_failure) and the ride report (run_write_ride) carry the same
 * provenance as a normal run's report (run_write_reports): in report.json / ride.json the
 * versions, the schema, the deterministic flag and the config's source; in junit.xml the
 * same <properties>; in report.md the same version and config line; and in every folder's
 * manifest the same invocation and version. Oracle: the normal run's own outputs, from a
 * short paper-knm run. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[] = "/tmp/pitchx-provenance-XXXXXX";

static char *slurp(const char *folder, const char *name) {
  char path[256];
  snprintf(path, sizeof path, "%s/%s/%s", dir, folder, name);
  FILE *f = fopen(path, "rb");
  if (!f) fail_msg("%s: cannot open", path);
  /* the whole file: a report.html of 14 figures is over 2 MB */
  if (fseek(f, 0, SEEK_END) != 0) fail_msg("%s: cannot seek", path);
  long len = ftell(f);
  rewind(f);
  if (len < 0) fail_msg("%s: cannot tell its size", path);
  char *s = malloc((size_t)len + 1);
  assert_non_null(s);
  size_t n = fread(s, 1, (size_t)len, f);
  fclose(f);
  s[n] = '\0';
  return s;
}

/* the JSON value after the first "key" at or after from (a string without its quotes, or
 * the literal up to , } or newline), into out */
static const char *json_value(const char *from, const char *key, char *out, size_t n) {
  char quoted[80];
  snprintf(quoted, sizeof quoted, "\"%s\"", key);
  const char *p = strstr(from, quoted);
  if (!p) fail_msg("no \"%s\" in the report", key);
  p += strlen(quoted);
  while (*p == ' ' || *p == ':')
    p++;
  size_t k = 0;
  if (*p == '"')
    for (p++; *p && *p != '"' && k + 1 < n; p++)
      out[k++] = *p == '\\' && p[1] ? *++p : *p;
  else
    for (; *p && !strchr(",}\n", *p) && k + 1 < n; p++)
      out[k++] = *p;
  out[k] = '\0';
  return p;
}

/* the provenance of a report.json-like file: every member of the preamble, and config.source */
static const char *const preamble[] = {"schema_version", "pitchx_version", "sundials_version",
                                       "ode_version", "deterministic"};
#define NPRE (sizeof preamble / sizeof preamble[0])

static void provenance(const char *json, char (*val)[512], char *command, char *source) {
  for (size_t i = 0; i < NPRE; i++)
    json_value(json, preamble[i], val[i], sizeof val[i]);
  json_value(json, "command", command, 64);
  const char *cfg = strstr(json, "\"config\"");
  assert_non_null(cfg);
  json_value(cfg, "source", source, 512);
}

/* the provenance in the <properties> block of a junit.xml: the block up to its first result
   property (triangle, triangle_kind, triangle_apart: with three or more models a completed
   run's triangle, which a run that could not complete has not) */
static char *properties(const char *xml) {
  const char *a = strstr(xml, "<properties>"), *b = a ? strstr(a, "</properties>") : NULL;
  if (!b) fail_msg("junit.xml without <properties>: %.200s", xml);
  const char *t = strstr(a, "<property name=\"triangle");
  if (t && t < b) b = t - 2; /* a property is indented by 6 spaces, "</properties>" by 4 */
  size_t n = (size_t)(b - a);
  char *s = malloc(n + 1);
  assert_non_null(s);
  memcpy(s, a, n);
  s[n] = '\0';
  return s;
}

/* the manifest's "command:" and "version:" lines */
static void manifest(const char *folder, char *lines, size_t n) {
  char *m = slurp(folder, ".pitchx-manifest");
  const char *c = strstr(m, "\ncommand: "), *v = strstr(m, "\nversion: ");
  assert_non_null(c);
  assert_non_null(v);
  const char *ce = strchr(c + 1, '\n'), *ve = strchr(v + 1, '\n');
  snprintf(lines, n, "%.*s|%.*s", (int)(ce - c - 1), c + 1, (int)(ve - v - 1), v + 1);
  free(m);
}

typedef int (*write_fn)(const char *tmp, void *user, px_err *err);

static void into_folder(const char *folder, write_fn fn, void *user) {
  char path[256];
  px_outdir od;
  px_err e = {0};
  snprintf(path, sizeof path, "%s/%s", dir, folder);
  if (px_outdir_begin(&od, path, &e) || fn(od.tmp, user, &e) || px_outdir_commit(&od, &e))
    fail_msg("%s: %s", folder, e.msg);
}

static int write_run(const char *tmp, void *user, px_err *err) {
  return run_write_reports(user, tmp, 1, err);
}

static int write_fail(const char *tmp, void *user, px_err *err) {
  const cfg_config *c = user;
  px_err why = {PX_ERUN, "ode: step 12 diverged"};
  return run_write_failure(tmp, "run", c->name, c->source, &why, 1, err);
}

static int write_ride(const char *tmp, void *user, px_err *err) {
  const cfg_config *c = user;
  run_ride_eval ev[2] = {{10, 100, 2, {4, 4.1}, {0.5, 0.51}, PX_OK, 1},
                         {15, 100, 2, {7, 7.1}, {0.8, 0.81}, PX_OK, 1}};
  run_ride_course rc = {.profile = "apg",
                        .course_rms_m = NAN,
                        .ev = ev,
                        .nev = 2,
                        .nstep = 2,
                        .nmodel = 2,
                        .name = {"analytic", "ode"}};
  for (int k = 0; k < 2; k++)
    rc.lo_kmh[k] = 10, rc.hi_kmh[k] = 15, rc.limit_kmh[k] = 12.5, rc.monotonic[k] = 1;
  run_ride_opts o = {6, 10, 5, 15, 0.1, 0, NULL};
  return run_write_ride(&rc, 1, &o, c, tmp, 1, err);
}

/* A run whose reference gives no linearized modes says so (docs/reports.md): report.json has
 * "modes": [] with "modes_note" naming the reference and no "modes_stable", report.html a
 * sentence in place of the modes table and the PSD caption says no mode is marked; the
 * noise floors are abs_floor alone, and their source says why. The normal run's folder has
 * the modes (the paper's station: two) and none of those words. */
static void modes_said(const cfg_config *c) {
  char *with = slurp("run", "report.json"), *without = slurp("nomodes", "report.json");
  assert_non_null(strstr(with, "\"modes_stable\""));
  assert_non_null(strstr(with, "\"fn_hz\""));
  assert_null(strstr(with, "modes_note"));
  assert_null(strstr(without, "\"modes_stable\""));
  assert_null(strstr(without, "\"fn_hz\""));
  const char *note = strstr(without, "\"modes_note\"");
  assert_non_null(note);
  assert_non_null(strstr(note, "the reference model analytic gives none"));
  free(with), free(without);
  with = slurp("run", "report.html"), without = slurp("nomodes", "report.html");
  assert_non_null(strstr(with, "Linearized modes about"));
  assert_null(strstr(with, "No linearized modes"));
  assert_null(strstr(without, "Linearized modes about"));
  assert_non_null(strstr(without, "No linearized modes: the reference model analytic"));
  assert_non_null(strstr(without, "No mode is marked: the reference model analytic"));
  free(with), free(without);
  cmp_options o;
  cmp_options_init(&o, &c->compare);
  run_noise_floors(c, NULL, &o);
  assert_int_equal(o.nfloor, 0);
  assert_non_null(strstr(o.floor_source, "no linearized modes"));
}

static void twin_assumption(const cfg_config *c, char *buf, size_t n) {
  (void)c;
  snprintf(buf, n, "twin model: assumes what a twin assumes");
}

/* The first engine renamed "twin" ("a twin engine", its own assumption): report.md's opening
 * line, report.html's verdict line, captions and figure titles name it by its table, and
 * report.json's assumptions are its table's; no word of the engine it replaced (ode, ODE)
 * is left in those places. */
static void words_from_tables(void) {
  char *md = slurp("renamed", "report.md");
  assert_non_null(strstr(md, "twin (a twin engine; test) against analytic (the paper's "
                             "equations, SUNDIALS; reference)"));
  assert_null(strstr(md, "ODE rigid-body"));
  free(md);
  char *html = slurp("renamed", "report.html");
  assert_non_null(strstr(html, "twin against the analytic model, peak"));
  assert_non_null(strstr(html, "the analytic model wide, the twin model thin on top"));
  assert_non_null(strstr(html, "(twin - analytic)"));
  assert_null(strstr(html, "ODE model"));
  assert_null(strstr(html, "ode - analytic"));
  free(html);
  char *json = slurp("renamed", "report.json");
  assert_non_null(strstr(json, "twin model: assumes what a twin assumes"));
  assert_null(strstr(json, "ode model: arm body"));
  free(json);
  json = slurp("run", "report.json");
  assert_non_null(strstr(json, "ode model: arm body rotary inertia"));
  assert_non_null(strstr(json, "mujoco model: arm body rotary inertia"));
  free(json);
}

static void failure_and_ride_carry_a_runs_provenance(void **state) {
  (void)state;
  static run_result r;
  cfg_config c;
  px_err e = {0};
  const char *sets[] = {"run.duration_s=2", "ride.start_s=0.5"};
  char *argv[] = {"pitchx", "run", "paper-knm", "--set", "run.duration_s=2", NULL};
  px_set_invocation(5, argv);
  if (cfg_load("paper-knm", sets, 2, &c, &e)) fail_msg("%s", e.msg);
  int st = run_both(&c, &r, &e);
  if (st != PX_OK && st != PX_FAIL) fail_msg("run: %s", e.msg);
  into_folder("run", write_run, &r);
  into_folder("fail", write_fail, &c);
  into_folder("ride", write_ride, &c);
  /* the same run as a reference model without linear_modes would leave it (run_begin:
     has_modes 0, no modes) */
  r.has_modes = 0;
  memset(&r.modes, 0, sizeof r.modes);
  into_folder("nomodes", write_run, &r);
  /* the same run with its first engine renamed: the reports' words come from its table */
  static model_ops renamed;
  renamed = *r.model[1].ops;
  renamed.name = "twin";
  renamed.summary = "a twin engine";
  renamed.assumption = twin_assumption;
  r.model[1].ops = &renamed;
  into_folder("renamed", write_run, &r);
  run_free(&r);
  modes_said(&c);
  words_from_tables();

  const char *folder[] = {"run", "fail", "ride"},
             *file[] = {"report.json", "report.json", "ride.json"};
  const char *command[] = {"run", "run", "ride"};
  char val[3][NPRE][512], cmd[3][64], source[3][512], man[3][1024];
  for (int k = 0; k < 3; k++) {
    char *json = slurp(folder[k], file[k]);
    provenance(json, val[k], cmd[k], source[k]);
    free(json);
    manifest(folder[k], man[k], sizeof man[k]);
    assert_string_equal(cmd[k], command[k]);
    assert_string_equal(source[k], c.source);
    for (size_t i = 0; i < NPRE; i++)
      if (strcmp(val[k][i], val[0][i]))
        fail_msg("%s/%s: %s is '%s'; the run report's: '%s'", folder[k], file[k], preamble[i],
                 val[k][i], val[0][i]);
    assert_string_equal(man[k], man[0]);
  }
  assert_non_null(strstr(man[0], "command: pitchx run paper-knm --set run.duration_s=2|"));

  char *run_xml = slurp("run", "junit.xml"), *fail_xml = slurp("fail", "junit.xml");
  char *pr = properties(run_xml), *pf = properties(fail_xml);
  assert_string_equal(pf, pr);
  assert_non_null(strstr(fail_xml, "run_completed"));
  free(pr), free(pf), free(run_xml), free(fail_xml);

  char *run_md = slurp("run", "report.md"), *fail_md = slurp("fail", "report.md");
  const char *line = strstr(run_md, "; pitchx ");
  assert_non_null(line);
  const char *end = strstr(line, "`.\n");
  assert_non_null(end);
  char prov[1024];
  snprintf(prov, sizeof prov, "%.*s", (int)(end + 3 - (line + 2)), line + 2);
  if (!strstr(fail_md, prov)) fail_msg("report.md of the failure lacks '%s'", prov);
  free(run_md), free(fail_md);
}

static int setup(void **state) {
  (void)state;
  return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  char cmd[128];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  return system(cmd) == 0 ? 0 : -1;
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(failure_and_ride_carry_a_runs_provenance)};
  return cmocka_run_group_tests(tests, setup, teardown);
}
