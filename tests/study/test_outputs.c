/* study_outputs: `pitchx study` on a short bump case writes the documented files.
 *
 * study.csv: the documented header (units in the names) and one row per run listed in
 * study.json; study.json parses (python3's json, skipped without python3) and carries the fitted
 * orders, which on this problem must be the theory's (rk4 about 4, dWorldStep about 1), fitted
 * over at least three rungs in the asymptotic range, the finest local order also the theory's;
 * the split's D0 from the two finest rungs agrees with the next-coarser pair's to within 20 % of
 * the finest rung's deviation (measured 5 % and 8 %; the Richardson terms swapped put it at 200 %),
 * and model part + step part = the deviation at the user's step;
 * --deterministic makes two runs byte-identical; bad input exits 2.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

static char dir[512];

static int run(const char *cmd) {
  int st = system(cmd);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static char *slurp(const char *path, size_t *n) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  char *buf = malloc(1 << 20);
  *n = buf ? fread(buf, 1, (1 << 20) - 1, f) : 0;
  fclose(f);
  if (buf) buf[*n] = '\0';
  return buf;
}

static int setup(void **state) {
  (void)state;
  snprintf(dir, sizeof dir, "%s/study_outputs.%ld", PITCHX_BINARY_DIR, (long)getpid());
  return 0;
}

static int teardown(void **state) {
  (void)state;
  char cmd[1200];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  return run(cmd) == 0 ? 0 : -1;
}

static int study(const char *out) {
  char cmd[2048];
  snprintf(cmd, sizeof cmd,
           "'%s' study paper-knm --set terrain.profile=bump --set run.duration_s=1 "
           "--set mbd.step=fixed --deterministic --out '%s' > '%s.stdout' 2> '%s.stderr'",
           PITCHX_EXE, out, out, out);
  return run(cmd);
}

static void test_files(void **state) {
  (void)state;
  char a[700], b[700], path[800];
  snprintf(a, sizeof a, "%s/a", dir);
  snprintf(b, sizeof b, "%s/b", dir);
  char cmd[8192];
  snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
  assert_int_equal(run(cmd), 0);
  assert_int_equal(study(a), 0);

  /* csv header and rows */
  size_t n;
  snprintf(path, sizeof path, "%s/study.csv", a);
  char *csv = slurp(path, &n);
  assert_non_null(csv);
  const char *hdr = "method,rtol,step_s,role,completed,err_theta_max_rad,err_theta_rms_rad,"
                    "err_phi_max_rad,err_phi_rms_rad,err_thdd_max_rad_s2,err_thdd_rms_rad_s2,"
                    "peak_thdd_rad_s2,rms_thdd_rad_s2,steps,rhs_evals,wall_s\n";
  assert_memory_equal(csv, hdr, strlen(hdr));
  int lines = 0, fields_ok = 1;
  for (char *p = csv + strlen(hdr); *p;) {
    char *e = strchr(p, '\n');
    assert_non_null(e);
    int commas = 0;
    for (char *q = p; q < e; q++)
      commas += *q == ',';
    fields_ok &= commas == 15;
    lines++;
    p = e + 1;
  }
  assert_true(fields_ok);
  /* the planned runs: 2 reference, 4 x 8 tolerances, 5 rk4, >= 5 world, user, arm, 2 quick */
  assert_true(lines >= 2 + 32 + 5 + 5 + 1 + 2);
  assert_non_null(strstr(csv, "\nrk4,,0.001,step-ladder,1,"));
  assert_non_null(strstr(csv, "\node-world,,0.001,step-ladder,1,"));

  /* the summary names the rungs each order is fitted over and their local orders */
  snprintf(path, sizeof path, "%s.stdout", a);
  char *out = slurp(path, &n);
  assert_non_null(out);
  assert_non_null(strstr(out, "order ode-world  theta max   "));
  assert_non_null(strstr(out, " finest of 6 rungs (0.001 .. 3.125e-05 s); local orders 1."));
  assert_non_null(strstr(out, "extrapolated to h = 0 with order 1."));
  assert_null(strstr(out, "not in the asymptotic range"));
  free(out);

  /* json: parses, one run per csv row, orders present and as the theory says, each over at
   * least three rungs in the asymptotic range whose finest local order is the theory's */
  snprintf(path, sizeof path, "%s/study.json", a);
  if (run("command -v python3 > /dev/null 2>&1") != 0) {
    free(csv);
    skip();
  }
  snprintf(
      cmd, sizeof cmd,
      "python3 -c \"import json,sys; d=json.load(open(sys.argv[1])); "
      "o={x['method']: x for x in d['orders']}; "
      "assert len(d['runs']) == %d, len(d['runs']); "
      "p4=o['rk4']['err_theta_max_rad']['order']; p1=o['ode-world']['err_theta_max_rad']['order']; "
      "print('fitted orders: rk4', p4, 'ode-world', p1); "
      "assert 3.5 < p4 < 4.5 and 0.8 < p1 < 1.2; "
      "f=[(m, k, o[m][k]) for m in o for k in ('err_theta_max_rad', 'err_thdd_rms_rad_s2')]; "
      "assert all(a['asymptotic'] and a['points'] >= 3 and sum(a['rung_used']) == a['points'] "
      "and len(a['local_orders']) == len(a['rung_step_s']) - 1 for m, k, a in f), f; "
      "print('finest local orders:', [(m, k, a['local_orders'][-1]) for m, k, a in f]); "
      "assert all(abs(a['local_orders'][-1] - (4 if m == 'rk4' else 1)) < (0.5 if m == 'rk4' "
      "else 0.15) for m, k, a in f); "
      "assert d['split']['order_in_asymptotic_range'] and "
      "d['split']['order_used'] == o['ode-world']['err_thdd_rms_rad_s2']['order']; "
      "assert d['reference']['uncertainty']['err_theta_max_rad'] < 1e-9; "
      "assert 'peak_thdd_rad_s2' in d['split'] and 'rms_thdd_rad_s2' in d['split']; "
      "s=[d['split'][k] for k in ('peak_thdd_rad_s2', 'rms_thdd_rad_s2')]; "
      "print('D0 finest pair, coarser pair, finest D:', [(x['deviation_zero_step_rel'], "
      "x['deviation_zero_step_coarser_pair_rel'], x['deviation_finest_rel']) for x in s]); "
      "assert all(abs(x['deviation_zero_step_rel'] - x['deviation_zero_step_coarser_pair_rel']) "
      "< 0.2 * abs(x['deviation_finest_rel']) for x in s); "
      "assert all(x['model_part_rel'] == x['deviation_zero_step_rel'] and "
      "abs(x['model_part_rel'] + x['step_part_rel'] - x['deviation_user_rel']) < 1e-15 "
      "for x in s)\" '%s'",
      lines, path);
  assert_int_equal(run(cmd), 0);
  free(csv);

  /* study.html (issue 24): a conclusion sentence with the deviation of peak |theta''| at the
   * user's step (from study.json, to 4 decimals of a percent); the run table's peak and RMS
   * theta'' with the digits that show a deviation (each cell reads back within 1e-6 of the
   * JSON's value: 3 digits, 67.5, did not); each run a marker (a filled diamond, 5 points, in
   * a series colour) on the work-precision panels */
  snprintf(cmd, sizeof cmd,
           "python3 -c \"import json, re, sys; d = json.load(open(sys.argv[1] + '/study.json')); "
           "h = open(sys.argv[1] + '/study.html').read(); "
           "dev = 100 * d['split']['peak_thdd_rad_s2']['deviation_user_rel']; "
           "assert re.search('Conclusion: .*deviation of %%+.4f %%%%' %% dev, h), dev; "
           "t = h[h.index('every run against the reference'):]; "
           "rows = re.findall('<tr>(.*?)</tr>', t); "
           "vals = [[c for c in re.findall('<td[^>]*>([^<]*)</td>', r)] for r in rows]; "
           "runs = [x for x in d['runs'] if x['completed']]; "
           "done = [v for v in vals if v and 'did not complete' not in v[2]]; "
           "assert len(done) == len(runs), (len(done), len(runs)); "
           "assert all(abs(float(v[12]) - x['peak_thdd_rad_s2']) <= 1e-6 * x['peak_thdd_rad_s2'] "
           "and abs(float(v[13]) - x['rms_thdd_rad_s2']) <= 1e-6 * x['rms_thdd_rad_s2'] "
           "for v, x in zip(done, runs)); "
           "wp = re.findall(r'<svg[^>]*aria-label=.work-precision.*?</svg>', h, re.S); "
           "assert len(wp) == 2; "
           "assert all(len(re.findall(r'fill=.#[0-9A-F]{6}.[^>]*points=.([^ ]+ ){4}[^ ]+.', w)) "
           ">= 5 for w in wp)\" '%s'",
           a);
  assert_int_equal(run(cmd), 0);

  /* deterministic: the same bytes again */
  assert_int_equal(study(b), 0);
  static const char *const names[] = {"study.csv", "study.json", "study.html"};
  for (int i = 0; i < 3; i++) {
    snprintf(cmd, sizeof cmd, "cmp -s '%s/%s' '%s/%s'", a, names[i], b, names[i]);
    assert_int_equal(run(cmd), 0);
  }
}

static void test_bad_input(void **state) {
  (void)state;
  char cmd[1200];
  snprintf(cmd, sizeof cmd, "'%s' study no-such-preset --out '%s/x' > /dev/null 2>&1", PITCHX_EXE,
           dir);
  assert_int_equal(run(cmd), 2);
  snprintf(cmd, sizeof cmd, "'%s' study paper-knm --set run.duration_s=-1 > /dev/null 2>&1",
           PITCHX_EXE);
  assert_int_equal(run(cmd), 2);
  snprintf(cmd, sizeof cmd, "'%s' study > /dev/null 2>&1", PITCHX_EXE);
  assert_int_equal(run(cmd), 2);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_files),
      cmocka_unit_test(test_bad_input),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
