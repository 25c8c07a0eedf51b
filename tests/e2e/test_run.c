/* pitchx run end to end: exit status, every file, the CSV schema, report.json against its
 * JSON Schema, junit.xml against the Jenkins schema, the page rendered with its plots, and a
 * run that cannot complete reported as an error. */
#include "e2e.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

static void run_reports(void **state) {
  (void)state;
  char args[8192], path[4400];
  /* a band gate of 0.4 dB (not the default 0.25) that its figure must draw */
  snprintf(args, sizeof args,
           "run paper-knm --set run.duration_s=4 --set compare.gate=theta_ddot_rad_s2:band=0.4 "
           "--out '%s/r'",
           e2e_dir);
  assert_int_equal(e2e_pitchx(args, NULL, NULL), 0);
  const char *files[] = {"analytic.csv", "ode.csv",   "terrain.csv", "report.json",
                         "junit.xml",    "report.md", "report.html"};
  for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
    snprintf(path, sizeof path, "%s/r/%s", e2e_dir, files[i]);
    assert_true(e2e_exists(path));
  }
  /* both traces carry the exact shared header and the same number of rows */
  for (int k = 0; k < 2; k++) {
    snprintf(path, sizeof path, "%s/r/%s", e2e_dir, k ? "ode.csv" : "analytic.csv");
    char *s = th_slurp(path, NULL);
    assert_non_null(s);
    assert_true(strncmp(s,
                        "t_s,terrain_m,theta_rad,phi_rad,theta_dot_rad_s,phi_dot_rad_s,"
                        "theta_ddot_rad_s2,phi_ddot_rad_s2,x1_m,z1_m,tire_force_N,"
                        "torsion_torque_Nm\n",
                        strlen("t_s,terrain_m,")) == 0);
    assert_int_equal(th_count(s, "\n"), 4001 + 1);
    free(s);
  }
  snprintf(path, sizeof path, "%s/r/report.json", e2e_dir);
  int v = e2e_schema(path);
  E2E_EXPECT(v, 0);
  /* the numbers in it are the physics: both equilibria agree, the verdict matches criteria */
  v = e2e_json_true(
      path, "r['comparison']['verdict']=='pass' and r['verdict']=='pass' and "
            "r['status']=='ok' and r['command']=='run' and "
            "all(c['passed'] for c in r['comparison']['criteria']) and "
            "abs(r['equilibrium']['difference']['theta_rad'])<1e-6 and "
            "abs(r['equilibrium']['difference']['phi_rad'])<1e-6 and "
            "r['config']['resolved']['station']['sprung_mass_kg']==2000 and "
            "type(r['config']['resolved']['station']['arm_length_m']) is float and "
            "r['config']['resolved']['station']['arm_length_m']==0.35 and "
            "r['config']['resolved']['station']['tire_contact']=='bilateral' and "
            "set(r['comparison']['channels'])>={'theta_ddot_rad_s2','theta_rad'} and "
            "all(c['kind'] and c['sentence'] and (c['margin']>=1 if c['margin'] is not None "
            "else c['name']=='ride_same_verdict' and c['passed']) "
            "for c in r['comparison']['criteria']) and "
            "any('m L^2/3' in a for a in r['config']['assumptions']) and "
            "r['sundials_version'].startswith('6.') and r['ode_version'] and "
            "1.5 < r['modes'][0]['fn_hz'] < 2.5");
  E2E_EXPECT(v, 0);
  /* numbers with the digits they deserve: no %.17g tail in the text a person reads */
  char *json = th_slurp(path, NULL);
  assert_non_null(json);
  assert_null(strstr(json, "0.34999999999999998"));
  assert_null(strstr(json, "0.0044999999999999997"));
  free(json);
  snprintf(path, sizeof path, "%s/r/junit.xml", e2e_dir);
  v = e2e_junit(path);
  E2E_EXPECT(v, 0);
  char *xml = th_slurp(path, NULL);
  assert_non_null(xml);
  assert_null(strstr(xml, "9999999"));
  assert_null(strstr(xml, "0000000"));
  assert_non_null(strstr(xml, "against tolerance 0.0045 1"));
  free(xml);
  snprintf(path, sizeof path, "%s/r/report.html", e2e_dir);
  char *html = th_slurp(path, NULL);
  assert_non_null(html);
  /* self-contained: the only URLs are the SVG namespace names, which nothing fetches */
  assert_int_equal(th_count(html, "http"),
                   th_count(html, "xmlns=\"http://www.w3.org/2000/svg\"") +
                       th_count(html, "xmlns:xlink=\"http://www.w3.org/1999/xlink\"") +
                       th_count(html, "http-equiv=\"Content-Security-Policy\""));
  assert_null(strstr(html, " src="));
  assert_null(strstr(html, "<script"));
  free(html);
  v = e2e_rendered_plots(path);
  if (v < 0) {
    print_message("chromium missing: render check skipped\n");
  } else {
    /* Fig. 5, 6a, 6b, 6b zoomed, 6c/d, the differences of theta_ddot and theta, phi, the
     * tyre, coherence, the one-third-octave bands */
    /* and the zoom at the largest deviation, the band gate, the transmissibility */
    assert_int_equal(v, 14);
  }
  /* the PSD's x axis is logarithmic and ends at twice the highest linear mode, every mode
   * marked with its frequency; each difference figure holds its tube */
  char args2[9000];
  snprintf(args2, sizeof args2, "gates '%s' '%s/r/report.json'", path, e2e_dir);
  v = e2e_figures(args2);
  E2E_EXPECT(v, 0);
  snprintf(args2, sizeof args2, "trans '%s' '%s/r/report.json'", path, e2e_dir);
  v = e2e_figures(args2);
  E2E_EXPECT(v, 0);
  snprintf(args2, sizeof args2, "psd '%s' '%s/r/report.json'", path, e2e_dir);
  v = e2e_figures(args2);
  E2E_EXPECT(v, 0);
}

static void run_failure_is_reported(void **state) {
  (void)state;
  char args[8192], path[4400];
  /* dWorldQuickStep over-relaxed: the engine runs away within 0.11 s (a step too large for the
   * tyre is refused before work now, exit 2: tests/e2e/extremes.sh) */
  snprintf(args, sizeof args,
           "run paper-knm --set run.duration_s=4 --set mbd.stepper=quick --set "
           "mbd.quick_iterations=50 --set mbd.quick_sor=1.9 --set mbd.step_s=1e-4 --out '%s/f'",
           e2e_dir);
  snprintf(path, sizeof path, "%s/f.err", e2e_dir);
  assert_int_equal(e2e_pitchx(args, NULL, path), 3);
  char *err = th_slurp(path, NULL);
  assert_non_null(err);
  assert_non_null(strstr(err, "reduce step_s"));
  free(err);
  snprintf(path, sizeof path, "%s/f/report.json", e2e_dir);
  int v = e2e_json_true(path, "r['status']=='error' and r['verdict']=='error' and "
                              "'reduce step_s' in r['error']['message']");
  E2E_EXPECT(v, 0);
  snprintf(path, sizeof path, "%s/f/junit.xml", e2e_dir);
  char *x = th_slurp(path, NULL);
  assert_non_null(x);
  /* an error with the real reason, not a tolerance failure */
  assert_null(strstr(x, "<failure"));
  assert_non_null(strstr(x, "<error type=\"run\" message=\""));
  assert_non_null(strstr(x, "errors=\"1\""));
  free(x);
  v = e2e_junit(path);
  E2E_EXPECT(v, 0);
  v = th_junitparser_counts(path, 0, 0, 0, 1);
  E2E_EXPECT(v, 0);
  snprintf(path, sizeof path, "%s/f/report.json", e2e_dir);
  v = e2e_schema(path);
  E2E_EXPECT(v, 0);
  snprintf(path, sizeof path, "%s/f/analytic.csv", e2e_dir);
  assert_false(e2e_exists(path)); /* no half run left to be read as a result */
}

/* a run too short for the ride metrics (2 s with [ride] start_s 3 s): ride.duration_s is
 * written as null with duration_s_nonfinite "nan", which the schema refused */
static void short_run_schema(void **state) {
  (void)state;
  char args[8192], path[4400];
  snprintf(args, sizeof args, "run paper-knm --set run.duration_s=2 --deterministic --out '%s/s'",
           e2e_dir);
  snprintf(path, sizeof path, "%s/s.err", e2e_dir);
  assert_int_equal(e2e_pitchx(args, NULL, path), 0);
  snprintf(path, sizeof path, "%s/s/report.json", e2e_dir);
  int v = e2e_json_true(path, "r['ride']['evaluated']==False and r['ride']['duration_s'] is None");
  E2E_EXPECT(v, 0);
  v = e2e_schema(path);
  E2E_EXPECT(v, 0);
}

/* an adaptive ODE run (the default) reports its step statistics in report.json (runs.ode:
 * rejected_steps, step_min_s <= step_max_s <= the default [mbd] step_s, 1e-4 s); a fixed-step
 * run has none of them */
static void adaptive_stats_reported(void **state) {
  (void)state;
  char args[8192], path[4400];
  snprintf(args, sizeof args,
           "run paper-knm --set run.duration_s=1.5 --set ride.start_s=0.2 --deterministic "
           "--out '%s/ad'",
           e2e_dir);
  snprintf(path, sizeof path, "%s/ad.err", e2e_dir);
  assert_int_equal(e2e_pitchx(args, NULL, path), 0);
  snprintf(path, sizeof path, "%s/ad/report.json", e2e_dir);
  int v = e2e_json_true(path, "r['runs']['ode']['rejected_steps']>=0 and "
                              "0<r['runs']['ode']['step_min_s']<=r['runs']['ode']['step_max_s']"
                              "<=1e-4*(1+1e-12) and r['runs']['ode']['steps']>=15000 and "
                              "'rejected_steps' not in r['runs']['analytic']");
  E2E_EXPECT(v, 0);
  v = e2e_schema(path);
  E2E_EXPECT(v, 0);
  snprintf(args, sizeof args,
           "run paper-knm --set run.duration_s=1.5 --set ride.start_s=0.2 --set mbd.step=fixed "
           "--deterministic --out '%s/fx'",
           e2e_dir);
  snprintf(path, sizeof path, "%s/fx.err", e2e_dir);
  assert_int_equal(e2e_pitchx(args, NULL, path), 0);
  snprintf(path, sizeof path, "%s/fx/report.json", e2e_dir);
  v = e2e_json_true(path, "'rejected_steps' not in r['runs']['ode']");
  E2E_EXPECT(v, 0);
}

/* a flat road excites nothing: the transmissibility has no coherent bin, so the run's pages
 * leave that figure out with a sentence saying why (it ended the run with exit 3: "no finite
 * point to draw on the log axis"), and the difference figures still draw (their tube can be
 * left at the first point) */
static void flat_road_reports(void **state) {
  (void)state;
  char args[8192], path[4400];
  snprintf(args, sizeof args,
           "run paper-knm --set terrain.profile=flat --set run.duration_s=2 --set ride.start_s=0.2 "
           "--deterministic --out '%s/flat'",
           e2e_dir);
  snprintf(path, sizeof path, "%s/flat.err", e2e_dir);
  int code = e2e_pitchx(args, NULL, path);
  assert_true(code == 0 || code == 1); /* a verdict, whichever */
  snprintf(path, sizeof path, "%s/flat/report.html", e2e_dir);
  FILE *f = fopen(path, "rb");
  assert_non_null(f);
  static char html[8 << 20];
  size_t n = fread(html, 1, sizeof html - 1, f);
  fclose(f);
  html[n] = '\0';
  assert_non_null(strstr(html, "Not drawn: no frequency bin"));
  assert_null(strstr(html, "aria-label=\"Transmissibility"));
  assert_non_null(strstr(html, "aria-label=\"Difference of the models"));
}

/* the triangle on stderr and in every report: the ODE model's fixed first-order step at 10 times
 * its default (theta_ddot NRMSE 2.6 % against a 1 % gate) differs from the analytic and MuJoCo
 * models, which agree; mbd.step and mbd.step_s are keys only the ODE model reads */
static void run_names_the_model_apart(void **state) {
  (void)state;
  char args[8192], path[4400];
  snprintf(args, sizeof args,
           "run paper-knm --set run.duration_s=1.5 --set ride.start_s=0.2 --set mbd.step=fixed "
           "--set mbd.step_s=5e-4 --deterministic --out '%s/t'",
           e2e_dir);
  snprintf(path, sizeof path, "%s/t.err", e2e_dir);
  assert_int_equal(e2e_pitchx(args, NULL, path), 1);
  char *err = th_slurp(path, NULL);
  assert_non_null(err);
  if (!strstr(err, "\npitchx: paper-knm: triangle: ode differs from analytic and mujoco (by "))
    fail_msg("stderr lacks the triangle naming ode:\n%s", err);
  /* every pair named alike */
  assert_non_null(strstr(err, "\npitchx: paper-knm: ode vs analytic (gated): FAIL, "));
  assert_non_null(strstr(err, "\npitchx: paper-knm: mujoco vs analytic (gated): PASS, "));
  assert_non_null(strstr(err, "\npitchx: paper-knm: mujoco vs ode (information): FAIL, "));
  free(err);
  snprintf(path, sizeof path, "%s/t/report.json", e2e_dir);
  int v = e2e_json_true(path, "r['triangle']['kind']=='apart' and r['triangle']['apart']=='ode' "
                              "and len(r['triangle']['pairs'])==3");
  E2E_EXPECT(v, 0);
  v = e2e_schema(path);
  E2E_EXPECT(v, 0);
  snprintf(path, sizeof path, "%s/t/junit.xml", e2e_dir);
  char *x = th_slurp(path, NULL);
  assert_non_null(x);
  assert_non_null(strstr(x, "<property name=\"triangle_apart\" value=\"ode\"/>"));
  free(x);
  v = e2e_junit(path);
  E2E_EXPECT(v, 0);
  static const char *const pages[] = {"report.md", "report.html"};
  for (int i = 0; i < 2; i++) {
    snprintf(path, sizeof path, "%s/t/%s", e2e_dir, pages[i]);
    char *s = th_slurp(path, NULL);
    assert_non_null(s);
    if (!strstr(s, "Triangle: ode differs from analytic and mujoco (by "))
      fail_msg("%s lacks the triangle naming ode", path);
    free(s);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(run_reports),
      cmocka_unit_test(run_failure_is_reported),
      cmocka_unit_test(run_names_the_model_apart),
      cmocka_unit_test(short_run_schema),
      cmocka_unit_test(adaptive_stats_reported),
      cmocka_unit_test(flat_road_reports),
  };
  return cmocka_run_group_tests(tests, e2e_setup, e2e_teardown);
}
