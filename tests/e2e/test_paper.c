/* pitchx paper end to end: both readings side by side, the exit status is paper-knm's
 * verdict, the combined reports validate, and the paper's figures stand beside ours. */
#include "e2e.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

static void paper_full(void **state) {
  (void)state;
  char args[8192], path[4400];
  /* the real job: 30 s over the built-in course, both readings */
  snprintf(args, sizeof args, "paper --out '%s/p'", e2e_dir);
  assert_int_equal(e2e_pitchx(args, NULL, NULL), 0);
  const char *files[] = {"report.json",           "junit.xml",           "report.md",
                         "report.html",           "paper/report.json",   "paper/ode.csv",
                         "paper-knm/report.json", "paper-knm/junit.xml", "paper-knm/report.html"};
  for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
    snprintf(path, sizeof path, "%s/p/%s", e2e_dir, files[i]);
    assert_true(e2e_exists(path));
  }
  snprintf(path, sizeof path, "%s/p/report.json", e2e_dir);
  int v = e2e_schema(path);
  E2E_EXPECT(v, 0);
  /* ours beats the paper's own agreement on the gated reading; both readings are there */
  v = e2e_json_true(path,
                    "r['config']['name']=='paper-knm' and r['comparison']['verdict']=='pass' and "
                    "r['status']=='ok' and r['verdict']=='pass' and r['command']=='paper' and "
                    "[x['name'] for x in r['readings']]==['paper-knm','paper'] and "
                    "[x['verdict'] for x in r['readings']]==['pass','fail'] and "
                    "abs(r['comparison']['channels']['theta_ddot_rad_s2']['peak_rel_diff'])<0.0045 "
                    "and abs(r['comparison']['channels']['theta_ddot_rad_s2']['rms_rel_diff'])"
                    "<0.0033 and "
                    "r['paper_figures']['peak_theta_ddot_adams_rad_s2']==42.23");
  E2E_EXPECT(v, 0);
  /* the printed reading settles with the arm near 149 deg, said plainly */
  snprintf(path, sizeof path, "%s/p/paper/report.json", e2e_dir);
  v = e2e_json_true(path, "abs(r['equilibrium']['analytic']['phi_deg']-149.4)<0.5 and "
                          "r['equilibrium']['analytic']['implausible'] and "
                          "any('kN' in w for w in r['config']['warnings'])");
  E2E_EXPECT(v, 0);
  /* the printed reading parts from the equations where the arm swings past the horizontal,
   * just before the end: the divergence is found, with the state there */
  snprintf(path, sizeof path, "%s/p/report.json", e2e_dir);
  v = e2e_json_true(path, "[d for d in [r['readings'][1]['comparison']['channels']"
                          "['theta_ddot_rad_s2']['divergence']] if 29.5<=d['t_diverge_s']<=30 "
                          "and d['reference']['arm_past_horizontal'] and "
                          "d['test']['arm_past_horizontal'] and "
                          "d['before']['verdict'] in ('pass','fail')] and "
                          "r['readings'][0]['comparison']['divergence'] is None");
  E2E_EXPECT(v, 0);
  snprintf(path, sizeof path, "%s/p/junit.xml", e2e_dir);
  v = e2e_junit(path);
  E2E_EXPECT(v, 0);
  /* read as a CI server does, with the models `pitchx --help` lists (N): a pair's 19 criteria
   * for each of the N (N - 1) / 2 pairs of a reading, the N - 1 against the reference gated,
   * the engine pairs information only (skipped); paper-knm's gated pairs pass, every case of
   * the printed reading is skipped, not passed */
  char names[16][32];
  int nm = e2e_models(names, 16);
  assert_true(nm >= 2);
  int pairs = nm * (nm - 1) / 2, gated = nm - 1;
  v = th_junitparser_counts(path, 19 * gated, 0, 19 * (pairs - gated) + 19 * pairs, 0);
  E2E_EXPECT(v, 0);
  /* paper-knm's own folder is `pitchx run paper-knm`'s report: its gated pairs pass */
  snprintf(path, sizeof path, "%s/p/paper-knm/junit.xml", e2e_dir);
  v = th_junitparser_counts(path, 19 * gated, 0, 19 * (pairs - gated), 0);
  E2E_EXPECT(v, 0);
  snprintf(path, sizeof path, "%s/p/junit.xml", e2e_dir);
  char *x = th_slurp(path, NULL);
  assert_non_null(x);
  assert_int_equal(th_count(x, "<testsuite "), 2);
  free(x);
  snprintf(path, sizeof path, "%s/p/report.md", e2e_dir);
  char *md = th_slurp(path, NULL);
  assert_non_null(md);
  assert_non_null(strstr(md, "42.04"));
  assert_non_null(strstr(md, "not published"));
  /* a column per engine beside the paper's MATLAB and ADAMS figures, and each reading's
   * triangle (MuJoCo and ODE both pass paper-knm: all three agree) */
  assert_non_null(strstr(md, "| MBD (ADAMS / ode) | mujoco | deviation (ADAMS / ode) | "
                             "deviation (mujoco) | tolerance | verdict |"));
  assert_non_null(strstr(md, "\n- paper-knm triangle: all three agree (largest pair deviation "));
  assert_non_null(strstr(md, "\n- paper (information) triangle: "));
  free(md);
  /* the printed reading's own report says in words where and why the models part */
  snprintf(path, sizeof path, "%s/p/paper/report.md", e2e_dir);
  md = th_slurp(path, NULL);
  assert_non_null(md);
  const char *at = strstr(md, "The models part at t ≈ ");
  assert_non_null(at);
  double t = strtod(at + strlen("The models part at t ≈ "), NULL);
  assert_true(t >= 29.5 && t <= 30);
  assert_non_null(strstr(at, "the arm is past the horizontal"));
  assert_non_null(strstr(at, "Over the window before it"));
  free(md);
  snprintf(path, sizeof path, "%s/p/paper-knm/report.md", e2e_dir);
  md = th_slurp(path, NULL);
  assert_non_null(md);
  assert_null(strstr(md, "The models part"));
  free(md);
  snprintf(path, sizeof path, "%s/p/report.html", e2e_dir);
  v = e2e_rendered_plots(path);
  E2E_EXPECT(v, 28); /* fourteen figures per reading */
  /* the printed reading parts from the other at t ~ 29.81 s (the default adaptive ODE step;
   * 29.89 s at the fixed 5e-5 s): its difference figures show the tube and mark where the
   * difference leaves it (both gated channels, 29.81 and 29.88 s) */
  char args2[9000];
  snprintf(args2, sizeof args2, "diverge '%s/p/paper/report.html' 29.78 29.92", e2e_dir);
  v = e2e_figures(args2);
  E2E_EXPECT(v, 0);
  /* paper-knm's difference stays far inside its tube: the y range follows the difference, not
   * the tube, so the curve spans most of the frame, and its largest value is marked */
  snprintf(args2, sizeof args2, "diffspan '%s/p/paper-knm/report.html' 0.3", e2e_dir);
  v = e2e_figures(args2);
  E2E_EXPECT(v, 0);
  for (int k = 0; k < 2; k++) {
    snprintf(args2, sizeof args2, "psd '%s/p/%s/report.html' '%s/p/%s/report.json'", e2e_dir,
             k ? "paper-knm" : "paper", e2e_dir, k ? "paper-knm" : "paper");
    v = e2e_figures(args2);
    E2E_EXPECT(v, 0);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(paper_full),
  };
  return cmocka_run_group_tests(tests, e2e_setup, e2e_teardown);
}
