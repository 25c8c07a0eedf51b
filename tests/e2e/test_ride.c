/* pitchx ride end to end, and the ride metrics of both models in a run's report.
 *
 * The crossing known by construction: a direct `pitchx run` at v* = 13 km/h on a sine road
 * measures the analytic model's absorbed power P*; `pitchx ride --limit-w P*` over the same
 * distance must then bracket v* in a bracket no wider than --tol-kmh, with P < P* below the
 * bracket and P >= P* above it in every evaluation (absorbed power rises with speed there). */
#include "e2e.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#define SINE                                                                                       \
  "paper-knm --set terrain.profile=sine --set terrain.sine_wavelength_m=1 "                        \
  "--set terrain.sine_amplitude_m=0.005 --set run.distance_m=20 --set ride.start_s=1"

/* the first "key": number after the object "analytic" in report.json */
static double analytic_number(const char *path, const char *key) {
  char *s = th_slurp(path, NULL);
  assert_non_null(s);
  const char *p = strstr(s, "\"ride\"");
  assert_non_null(p);
  p = strstr(p, "\"analytic\"");
  assert_non_null(p);
  p = strstr(p, key);
  assert_non_null(p);
  p = strchr(p, ':');
  double v = strtod(p + 1, NULL);
  free(s);
  return v;
}

static void ride_bisection_brackets_known_crossing(void **state) {
  (void)state;
  char args[8192], path[4400];
  snprintf(args, sizeof args, "run " SINE " --set terrain.speed_kmh=13 --out '%s/r'", e2e_dir);
  int st = e2e_pitchx(args, NULL, NULL);
  assert_true(st == 0 || st == 1);
  snprintf(path, sizeof path, "%s/r/report.json", e2e_dir);
  double pstar = analytic_number(path, "\"ride_absorbed_power_w\"");
  assert_true(pstar > 0);
  snprintf(args, sizeof args,
           "ride " SINE " --limit-w %.17g --speed-from 8 --speed-step 8 --speed-max 24 "
           "--tol-kmh 0.5 --out '%s/ride'",
           pstar, e2e_dir);
  assert_int_equal(e2e_pitchx(args, NULL, NULL), 0);
  const char *files[] = {"ride.json", "ride.csv", "ride.html"};
  for (size_t i = 0; i < 3; i++) {
    snprintf(path, sizeof path, "%s/ride/%s", e2e_dir, files[i]);
    assert_true(e2e_exists(path));
  }
  snprintf(path, sizeof path, "%s/ride/ride.csv", e2e_dir);
  char *csv = th_slurp(path, NULL);
  assert_non_null(csv);
  /* a column group per quantity, in it one column per model `pitchx --help` lists */
  char names[16][32], head[4096] = "speed_kmh,distance_m";
  int nm = e2e_models(names, 16);
  assert_true(nm >= 2);
  static const char *const group[4][2] = {{"absorbed_power_", "_W"},
                                          {"wk_rms_", "_m_s2"},
                                          {"ride_limiting_speed_", "_kmh"},
                                          {"status_", ""}};
  for (int g = 0; g < 4; g++)
    for (int m = 0; m < nm; m++)
      snprintf(head + strlen(head), sizeof head - strlen(head), ",%s%s%s", group[g][0], names[m],
               group[g][1]);
  strcat(head, "\n");
  assert_non_null(strstr(csv, head));
  free(csv);
  snprintf(path, sizeof path, "%s/ride/ride.json", e2e_dir);
  char expr[2048];
  snprintf(expr, sizeof expr,
           "[c['analytic']['bracket_lo_kmh'] <= 13 <= c['analytic']['bracket_hi_kmh'] and "
           "c['analytic']['bracket_hi_kmh'] - c['analytic']['bracket_lo_kmh'] <= 0.5 and "
           "c['analytic']['monotonic'] and c['ode']['bracket_hi_kmh'] - "
           "c['ode']['bracket_lo_kmh'] <= 0.5 and "
           "all((e['absorbed_power_analytic_W'] < %.17g) == (e['speed_kmh'] <= "
           "c['analytic']['bracket_lo_kmh']) for e in c['evaluations']) and "
           "abs(c['ode']['ride_limiting_speed_kmh'] - 13) < 0.5 "
           "for c in r['courses']] == [True]",
           pstar);
  int v = e2e_json_true(path, expr);
  E2E_EXPECT(v, 0);
}

/* the two models' ride metrics on a short paper-knm run: within the default gates (which
 * are criteria of the run) and the same ride verdict */
static void run_reports_ride_agreement(void **state) {
  (void)state;
  char args[8192], path[4400];
  snprintf(args, sizeof args, "run paper-knm --set run.duration_s=8 --out '%s/k'", e2e_dir);
  assert_int_equal(e2e_pitchx(args, NULL, NULL), 0);
  snprintf(path, sizeof path, "%s/k/report.json", e2e_dir);
  int v = e2e_schema(path);
  E2E_EXPECT(v, 0);
  v = e2e_json_true(path, "r['ride']['evaluated'] and r['ride']['same_verdict'] and "
                          "abs(r['ride']['deviation_rel']['ride_awz_rms_m_s2']) < 0.0033 and "
                          "abs(r['ride']['deviation_rel']['ride_absorbed_power_w']) < 0.0066 and "
                          "r['ride']['analytic']['ride_absorbed_power_w'] > 6 and "
                          "len([c for c in r['comparison']['criteria'] if c['name'].startswith("
                          "'ride_')]) == 7");
  E2E_EXPECT(v, 0);
  snprintf(path, sizeof path, "%s/k/report.md", e2e_dir);
  char *md = th_slurp(path, NULL);
  assert_non_null(md);
  assert_non_null(strstr(md, "absorbed power (W)"));
  free(md);
}

/* a run with a [compare] window: the ride gates judge the window, as every other gate does
 * (before, they reported the span from [ride] start_s to the run's end) */
static void ride_gates_follow_the_window(void **state) {
  (void)state;
  char args[8192], path[4400];
  snprintf(args, sizeof args,
           "run paper-knm --set run.duration_s=8 --set compare.start_s=4 --set compare.end_s=7 "
           "--deterministic --out '%s/w'",
           e2e_dir);
  assert_int_equal(e2e_pitchx(args, NULL, NULL), 0);
  snprintf(path, sizeof path, "%s/w/report.json", e2e_dir);
  int v = e2e_json_true(path, "r['ride']['evaluated'] and r['ride']['start_s'] == 4 and "
                              "abs(r['ride']['duration_s'] - 3) < 0.01");
  E2E_EXPECT(v, 0);
  snprintf(path, sizeof path, "%s/w/report.md", e2e_dir);
  char *md = th_slurp(path, NULL);
  assert_non_null(md);
  assert_non_null(strstr(md, "4 s <= t <= 7 s, the [compare] window"));
  free(md);
}

/* options that would run for days, or never cover anything, are refused before any run: exit
 * 2, one line naming the option, nothing written; and the estimate is printed for the rest */
static void ride_refuses_absurd_searches_before_work(void **state) {
  (void)state;
  static const char *const bad[][2] = {
      {"--speed-step 1e-9", "--speed-step: read 1e-09 km/h, which steps 9.5e+10 speeds"},
      {"--speed-max 1e9", "accepted: at most 1000 stepped speeds"},
      {"--tol-kmh 1e-12", "--tol-kmh: read 1e-12 km/h; accepted: from 0.001 km/h"},
      {"--tol-kmh 6", "--tol-kmh: read 6 km/h; accepted: from 0.001 km/h to the speed step"},
      {"--courses krc-1in,nope", "--courses: read 'nope'; accepted:"},
      {"--courses ,", "--courses: read ','; accepted: a comma-separated list of 1 to 16"},
      {"--speed-from 0.01", "the ride search's run at 0.01 km/h (109674 s) would take"},
      {"--courses krc-1in,krc-2in,krc-3in,krc-4in --speed-from 0.6 --speed-step 0.1 "
       "--speed-max 100",
       "above the limit of 120 min"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    char args[8192], err[4400], out[4400];
    snprintf(out, sizeof out, "%s/absurd", e2e_dir);
    snprintf(err, sizeof err, "%s/absurd.err", e2e_dir);
    snprintf(args, sizeof args, "ride paper-knm %s --out '%s'", bad[i][0], out);
    int st = e2e_pitchx(args, NULL, err);
    char *msg = th_slurp(err, NULL);
    assert_non_null(msg);
    if (st != 2 || !strstr(msg, bad[i][1]))
      fail_msg("ride %s: exit %d, stderr: %s (expected: %s)", bad[i][0], st, msg, bad[i][1]);
    free(msg);
    assert_false(e2e_exists(out));
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(run_reports_ride_agreement),
      cmocka_unit_test(ride_gates_follow_the_window),
      cmocka_unit_test(ride_bisection_brackets_known_crossing),
      cmocka_unit_test(ride_refuses_absurd_searches_before_work),
  };
  return cmocka_run_group_tests(tests, e2e_setup, e2e_teardown);
}
