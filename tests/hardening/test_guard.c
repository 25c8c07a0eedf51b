/* The cost guard (run/guard.c) and the settlement's bound, through the built binary.
 *
 *  - runs whose estimate exceeds a documented limit are refused before any work: exit 2, one
 *    line that gives the estimate, the limit and "--allow-long", nothing created, within
 *    seconds (before the guard they ran for hours or grew to 10 GB);
 *  - --allow-long is one shared option of run, paper, simulate and study, refused elsewhere;
 *  - the memory estimate (rows x 256 B x the models `pitchx --help` lists) against the measured growth of the peak RSS between two
 *    run lengths (the child's ru_maxrss): within a factor 0.5 .. 1.5;
 *  - the absurd stations (the old release took 68 s at kt = 1e12 and hours at 1e15)
 *    are refused at load now, exit 2 in one line with the key's range.
 */
#include "harness.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include <cmocka.h>

static char T[4096];

static hx_proc *run(const char *args, double timeout_s) {
  return hx_run_in(args, T, timeout_s);
}

/* exit 2, one error line holding each of the needles, no --out made */
static void refused(const char *args, const char *n1, const char *n2) {
  hx_proc *p = run(args, 30);
  char last[8192];
  int lines = hx_error_lines(p, last, sizeof last);
  printf("%s\n  -> exit %d: %s\n", args, p->code, last);
  assert_false(p->timed_out);
  assert_int_equal(p->code, 2);
  assert_int_equal(lines, 1);
  assert_non_null(strstr(last, n1));
  assert_non_null(strstr(last, n2));
  assert_non_null(strstr(last, "limit"));
  assert_non_null(strstr(last, "--allow-long"));
  char out[4200];
  snprintf(out, sizeof out, "%s/gout", T);
  assert_false(hx_exists(out));
}

static void refuses_tiny_steps(void **state) {
  (void)state;
  refused("run paper-knm --set analytic.max_step_s=1e-12 --out gout", "analytic steps", "3e+13");
  /* step = adaptive (the default): the estimate at the largest step, stating the bound */
  refused("run paper-knm --set mbd.step_s=1e-12 --set mbd.min_step_s=1e-12 --out gout",
          "ODE engine steps at the largest step", "6e+13");
  refused("simulate paper-knm --model ode --set mbd.step=fixed --set mbd.step_s=1e-12 --out gout",
          "ODE engine steps", "mbd.step_s");
  refused("simulate paper-knm --set analytic.max_step_s=1e-12 --out gout", "analytic steps",
          "max_step_s");
  refused("paper --set mbd.step_s=1e-12 --set mbd.min_step_s=1e-12 --out gout", "ODE engine steps",
          "pitchx paper");
  refused("study paper-knm --set analytic.max_step_s=1e-12 --out gout", "analytic steps",
          "pitchx study");
}

/* MuJoCo's own estimate: (60 s of settling at most + 30 s) / 1e-9 s = 9e10 steps, 2e8 the
 * limit; it ran silently for ever when MuJoCo was given the analytic model's estimate */
static void refuses_tiny_mujoco_steps(void **state) {
  (void)state;
  refused("simulate paper-knm --model mujoco --set mujoco.step_s=1e-9 --out gout",
          "pitchx simulate --model mujoco would take an estimated 9e+10 MuJoCo engine steps",
          "mujoco.step_s");
  refused("run paper-knm --set mujoco.step_s=1e-9 --out gout", "9e+10 MuJoCo engine steps",
          "pitchx run");
  refused("paper --set mujoco.step_s=1e-9 --out gout", "MuJoCo engine steps", "pitchx paper");
  /* to stdout: nothing written there either */
  hx_proc *p = run("simulate paper-knm --model mujoco --set mujoco.step_s=1e-9", 30);
  assert_false(p->timed_out);
  assert_int_equal(p->code, 2);
  assert_int_equal(strlen(p->out), 0);
  /* the other engines' refusals name their own steps and not MuJoCo's */
  p = run("run paper-knm --set mbd.step=fixed --set mbd.step_s=1e-12 --out gout", 30);
  assert_non_null(strstr(p->err, "estimated 6e+13 ODE engine steps"));
}

/* the registered models (`pitchx --help`): every one holds a trace of the run in memory */
static int nmodels(void) {
  char names[16][32];
  int n = hx_models(names, 16);
  assert_true(n >= 2);
  return n;
}

static void refuses_memory(void **state) {
  (void)state;
  /* 1e8 rows in memory: grew to 10.4 GB RSS before the guard (two models); 256 B a row for
   * each registered model (hardening_memory's measured 25.6 MB for 50 000 rows of two) */
  char gb[64];
  snprintf(gb, sizeof gb, "%.3g GB", 1e8 * 256.0 * nmodels() / 1e9);
  refused("run paper-knm --set run.duration_s=1e5 --set terrain.profile=flat --out gout",
          "bytes held in memory", gb);
  refused("run paper-knm --set run.duration_s=1e5 --set terrain.profile=flat --out gout",
          "256 B per model", gb);
}

static void allow_long_is_shared(void **state) {
  (void)state;
  hx_proc *p = run("run paper-knm --allow-long --set run.duration_s=0.2 --out ok", 120);
  assert_true(p->code == 0 || p->code == 1);
  p = run("simulate paper-knm --allow-long --set run.duration_s=0.2 --out ok.csv", 120);
  assert_int_equal(p->code, 0);
  p = run("equilibrium paper-knm --allow-long", 30);
  assert_int_equal(p->code, 2);
  assert_non_null(strstr(p->err, "unknown option '--allow-long'"));
  p = run("run --help", 30);
  assert_non_null(strstr(p->out, "--allow-long"));
}

static double peak_rss(const char *args) {
  hx_proc *p = run(args, 300);
  assert_true(p->code == 0 || p->code == 1);
  return 1024.0 * (double)p->ru.ru_maxrss;
}

static void memory_estimate_holds(void **state) {
  (void)state;
#ifdef PITCHX_SANITIZED
  skip(); /* AddressSanitizer's shadow memory and quarantine are not the run's memory */
#endif
  const char *base = "run paper-knm --set terrain.profile=flat --set analytic.max_step_s=1 "
                     "--set mbd.step_s=1e-3 --out m --set run.duration_s=";
  char a0[512], a1[512];
  snprintf(a0, sizeof a0, "%s10", base);
  snprintf(a1, sizeof a1, "%s60", base);
  /* 50 000 rows more, 256 B a row for each registered model */
  int n = nmodels();
  double growth = peak_rss(a1) - peak_rss(a0), estimate = 50000.0 * 256.0 * n;
  printf("run 10 s -> 60 s, %d models: peak RSS grows %.1f MB; the guard's estimate %.1f MB\n", n,
         growth / 1e6, estimate / 1e6);
  assert_true(growth > 0.5 * estimate && growth < 1.5 * estimate);
}

/* stations far outside what a tracked vehicle could be (these used to reach the equilibrium
 * solver, which had to end them with exit 0 or 3): refused at load now, exit 2 in one line
 * naming the key, the value read and the accepted range (docs/config.md, "Physical ranges") */
static void absurd_stations_refused(void **state) {
  (void)state;
  static const char *sets[][3] = {
      {"station.tire_stiffness_N_per_m=1e15", "tire_stiffness_N_per_m: read '1e15'",
       "[1000, 1e+11] (N/m)"},
      {"station.tire_stiffness_N_per_m=1e12", "read '1e12'", "[1000, 1e+11] (N/m)"},
      {"station.unsprung_mass_kg=1e-12", "unsprung_mass_kg: read '1e-12'", "[0.1, 1e+06] (kg)"},
      {"station.sprung_mass_kg=1e-12", "sprung_mass_kg: read '1e-12'", "[1, 1e+07] (kg)"},
      {"station.arm_length_m=1e6", "arm_length_m: read '1e6'", "[0.01, 10] (m)"},
      {"station.hinge_to_station_m=1e-9", "hinge_to_station_m: read '1e-9'", "[0.01, 100] (m)"},
  };
  for (size_t i = 0; i < sizeof sets / sizeof *sets; i++) {
    char a[256], last[8192];
    snprintf(a, sizeof a, "equilibrium paper-knm --set %s", sets[i][0]);
    hx_proc *p = run(a, 60);
    int lines = hx_error_lines(p, last, sizeof last);
    printf("%-55s exit %d: %s\n", a, p->code, last);
    assert_false(p->timed_out);
    assert_int_equal(p->code, 2);
    assert_int_equal(lines, 1);
    assert_non_null(strstr(last, "--set #1: [station] "));
    assert_non_null(strstr(last, sets[i][1]));
    assert_non_null(strstr(last, sets[i][2]));
  }
}

static int setup(void **state) {
  (void)state;
  snprintf(T, sizeof T, "%s/guard", hx_scratch());
  return mkdir(T, 0777);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(refuses_tiny_steps),    cmocka_unit_test(refuses_tiny_mujoco_steps),
      cmocka_unit_test(refuses_memory),        cmocka_unit_test(allow_long_is_shared),
      cmocka_unit_test(memory_estimate_holds), cmocka_unit_test(absurd_stations_refused),
  };
  return cmocka_run_group_tests(tests, setup, NULL);
}
