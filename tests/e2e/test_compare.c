/* pitchx compare end to end on traces with known answers: identical traces pass with zero
 * error; a 1 % gain fails a 0.5 % tolerance and passes a 2 % one; a foreign export in
 * degrees with other column names matches after --map and --scale; bad traces exit 2. */
#include "e2e.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

static char dir[4096];

static void write_trace(const char *name, const char *header, double gain, double phase,
                        double scale) {
  char path[4400];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  fprintf(f, "%s\n", header);
  for (int k = 0; k <= 4000; k++) {
    double t = k / 1000.0;
    double a = gain * (30 * sin(2 * M_PI * 2.0 * t + phase) + 8 * sin(2 * M_PI * 23.0 * t));
    fprintf(f, "%.17g,%.17g,%.17g\n", t, scale * 0.01 * sin(2 * M_PI * 2.0 * t), a);
  }
  fclose(f);
}

static int setup(void **state) {
  (void)state;
  if (th_tmpdir(dir)) return 1;
  write_trace("ref.csv", "t_s,theta_rad,theta_ddot_rad_s2", 1.0, 0.0, 1.0);
  write_trace("same.csv", "t_s,theta_rad,theta_ddot_rad_s2", 1.0, 0.0, 1.0);
  write_trace("gain.csv", "t_s,theta_rad,theta_ddot_rad_s2", 1.01, 0.0, 1.0);
  write_trace("adams.csv", "time,PITCH_DEG,PITCH_ACC", 1.0, 0.0, 180 / M_PI);
  return 0;
}
static int teardown(void **state) {
  (void)state;
  th_rmtree(dir);
  return 0;
}

static int compare(const char *a, const char *b, const char *extra, const char *sub) {
  char args[8192];
  snprintf(args, sizeof args, "compare '%s/%s' '%s/%s' --out '%s/%s' %s", dir, a, dir, b, dir, sub,
           extra);
  return e2e_pitchx(args, NULL, NULL);
}

static void identical_pass(void **state) {
  (void)state;
  assert_int_equal(compare("ref.csv", "same.csv", "", "same"), 0);
  char path[4400];
  snprintf(path, sizeof path, "%s/same/report.json", dir);
  int v = e2e_json_true(path, "all(c['max_abs_err']==0 and c['correlation']>0.999999999 and "
                              "abs(c['lag_s'])<1e-12 and c['name']==k and c['divergence'] is None "
                              "for k, c in r['comparison']['channels'].items()) and "
                              "r['status']=='ok' and r['verdict']=='pass' and "
                              "r['command']=='compare' and r['comparison']['divergence'] is None");
  E2E_EXPECT(v, 0);
  v = e2e_schema(path);
  E2E_EXPECT(v, 0);
  snprintf(path, sizeof path, "%s/same/junit.xml", dir);
  v = e2e_junit(path);
  E2E_EXPECT(v, 0);
}

/* the report shows each gated channel overlaid and as a difference in its tube, with the
 * channel's unit on the axes (rad, rad/s², (rad/s²)²/Hz), not a PSD labelled unit^2/Hz */
static void report_has_overlay_and_difference(void **state) {
  (void)state;
  assert_int_equal(compare("ref.csv", "gain.csv", "--peak-tol 0.005 --rms-tol 0.005", "fig"), 1);
  char args[9000];
  snprintf(args, sizeof args, "compare '%s/fig/report.html' '%s/fig/report.json'", dir, dir);
  int v = e2e_figures(args);
  E2E_EXPECT(v, 0);
  snprintf(args, sizeof args, "%s/fig/report.html", dir);
  char *html = th_slurp(args, NULL);
  assert_non_null(html);
  assert_null(strstr(html, "unit^2/Hz"));
  free(html);
}

static void gain_fails_tight_passes_loose(void **state) {
  (void)state;
  assert_int_equal(compare("ref.csv", "gain.csv", "--peak-tol 0.005 --rms-tol 0.005", "g1"), 1);
  assert_int_equal(
      compare("ref.csv", "gain.csv",
              "--peak-tol 0.02 --rms-tol 0.02 --tube-rel 0.05 --gate theta_ddot_rad_s2:nrmse=0.02",
              "g2"),
      0);
  char path[4400];
  snprintf(path, sizeof path, "%s/g1/report.json", dir);
  int v = e2e_json_true(path,
                        "abs(r['comparison']['channels']['theta_ddot_rad_s2']['rms_rel_diff']-0.01)"
                        "<1e-9 and r['verdict']=='fail' and r['status']=='ok' and "
                        "any(c['kind']=='rms' and not c['passed'] and 'outside' in c['sentence'] "
                        "for c in r['comparison']['criteria'])");
  E2E_EXPECT(v, 0);
  v = e2e_schema(path);
  E2E_EXPECT(v, 0);
  /* a CI server counts the failed criteria as failed, none as an error */
  snprintf(path, sizeof path, "%s/g1/junit.xml", dir);
  char *x = th_slurp(path, NULL);
  assert_non_null(x);
  assert_non_null(strstr(x, "message=\"RMS theta_ddot_rad_s2 deviation +1 % is outside ±0.5 %\""));
  free(x);
}

static void foreign_export_mapped(void **state) {
  (void)state;
  char extra[512];
  snprintf(extra, sizeof extra,
           "--map theta_rad=PITCH_DEG --map theta_ddot_rad_s2=PITCH_ACC --scale "
           "theta_rad=%.17g",
           M_PI / 180);
  assert_int_equal(compare("ref.csv", "adams.csv", extra, "m"), 0);
  /* without the map nothing matches: refused as bad input */
  assert_int_equal(compare("ref.csv", "adams.csv", "", "m2"), 2);
  char path[4400];
  snprintf(path, sizeof path, "%s/m2", dir);
  assert_false(e2e_exists(path));
}

/* an ADAMS-style export (metadata lines, tabs, time in ms, degrees) read as it is */
static void foreign_export_as_exported(void **state) {
  (void)state;
  char path[4400];
  snprintf(path, sizeof path, "%s/adams.tab", dir);
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  fprintf(f, "Model: station\nUnits: ms, deg\nExported 2026-12-15\nTime [ms]\tPITCH\tPITCH_ACC\n");
  for (int k = 0; k <= 4000; k++) {
    double t = k / 1000.0, a = 30 * sin(2 * M_PI * 2.0 * t) + 8 * sin(2 * M_PI * 23.0 * t);
    fprintf(f, "%.10g\t%.17g\t%.17g\n", 1e3 * t, 180 / M_PI * 0.01 * sin(2 * M_PI * 2.0 * t),
            180 / M_PI * a);
  }
  fclose(f);
  char extra[1024];
  snprintf(extra, sizeof extra,
           "--map theta_rad=PITCH --map theta_ddot_rad_s2=PITCH_ACC --scale theta_rad=%.17g "
           "--scale theta_ddot_rad_s2=%.17g",
           M_PI / 180, M_PI / 180);
  char with[1200];
  snprintf(with, sizeof with, "%s --time-scale 0.001", extra);
  assert_int_equal(compare("ref.csv", "adams.tab", with, "x1"), 0);
  /* left in ms: refused as a unit mistake, nothing written */
  assert_int_equal(compare("ref.csv", "adams.tab", extra, "x2"), 2);
  snprintf(path, sizeof path, "%s/x2", dir);
  assert_false(e2e_exists(path));
  /* --scale on the time column points to --time-scale */
  assert_int_equal(compare("ref.csv", "adams.tab", "--scale 'Time [ms]=0.001'", "x3"), 2);
  /* two tests in one go: one folder each */
  snprintf(with, sizeof with, "'%s/gain.csv'", dir); /* a third operand */
  assert_int_equal(compare("ref.csv", "same.csv", with, "x4"), 1);
  snprintf(path, sizeof path, "%s/x4/test-2/report.json", dir);
  assert_true(e2e_exists(path));
  int v = e2e_json_true(path, "r['comparison']['verdict']=='fail' and r['verdict']=='fail'");
  E2E_EXPECT(v, 0);
  /* and a summary page that links each test's page, with its verdict */
  snprintf(path, sizeof path, "%s/x4/report.html", dir);
  char *html = th_slurp(path, NULL);
  assert_non_null(html);
  assert_non_null(strstr(html, "1 of 2 tests fail against the reference"));
  const char *row1 = strstr(html, "same.csv</td><td class=\"pass\">pass</td>");
  const char *row2 = strstr(html, "gain.csv</td><td class=\"fail\">fail</td>");
  assert_non_null(row1);
  assert_non_null(row2);
  assert_non_null(strstr(row1, "<a href=\"test-1/report.html\">"));
  assert_non_null(strstr(row2, "<a href=\"test-2/report.html\">"));
  free(html);
  for (int k = 1; k <= 2; k++) {
    snprintf(path, sizeof path, "%s/x4/test-%d/report.html", dir, k);
    assert_true(e2e_exists(path));
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(identical_pass),
      cmocka_unit_test(report_has_overlay_and_difference),
      cmocka_unit_test(gain_fails_tight_passes_loose),
      cmocka_unit_test(foreign_export_mapped),
      cmocka_unit_test(foreign_export_as_exported),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
