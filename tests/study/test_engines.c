/* study_engines: `pitchx study` fits every engine's order and splits its deviation (issues 20
 * and 21), on a 1-s sine course (smooth: a classical method shows its order).
 *
 * - MuJoCo's RK4: its self-convergence order (no reference involved) is 4 within 0.3; its
 *   semi-implicit Euler's theta'' RMS order is 1 within 0.1 (the methods' theory).
 * - The arm's rotary inertia is a model difference: with [mujoco] arm_inertia_kgm2 = 1e-3 the
 *   extrapolated RMS theta'' model part is above 0.001 %, the arm variant (inertia / 1000)
 *   removes at least half of it and the study names it; with 1e-12 kg m^2 (a point mass, as the
 *   analytic model has) the model part is under a tenth of that.
 * - [mbd] step = adaptive: the ODE ladder is a ladder of tolerances, 4, 2, 1, 1/2, 1/4, 1/8
 *   times [mbd] tol_rad_s2, each rung with its engine steps; the order is fitted against the
 *   tolerance and against the work; the split adds up when there is an order.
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

static int setup(void **state) {
  (void)state;
  snprintf(dir, sizeof dir, "%s/study_engines.%ld", PITCHX_BINARY_DIR, (long)getpid());
  char cmd[700];
  snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
  return run(cmd) == 0 ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  char cmd[700];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  return run(cmd) == 0 ? 0 : -1;
}

/* pitchx study on the sine course with the sets, into dir/name */
static void study(const char *name, const char *sets) {
  char cmd[2048];
  snprintf(cmd, sizeof cmd,
           "'%s' study paper-knm --set terrain.profile=sine --set run.duration_s=1 %s "
           "--deterministic --out '%s/%s' > '%s/%s.stdout' 2> '%s/%s.stderr'",
           PITCHX_EXE, sets, dir, name, dir, name, dir, name);
  assert_int_equal(run(cmd), 0);
}

/* python3 PROGRAM on dir/name/study.json as d (skips without python3) */
static void check(const char *name, const char *program) {
  if (run("command -v python3 > /dev/null 2>&1") != 0) skip();
  char cmd[8192];
  snprintf(cmd, sizeof cmd,
           "python3 -c \"import json, sys; d = json.load(open(sys.argv[1])); "
           "o = {x['method']: x for x in d['orders']}; "
           "e = {}; f = {x['method']: x for x in d['engines']}; "
           "[e.setdefault(x['name'], x) for x in d['engines']]; %s\" '%s/%s/study.json'",
           program, dir, name);
  assert_int_equal(run(cmd), 0);
}

static void test_mujoco_orders(void **state) {
  (void)state;
  study("rk4", "--set mbd.step=fixed --set mujoco.integrator=rk4");
  check("rk4", "a = o['mujoco-rk4']['self_theta_max_rad']; print('rk4 self order', a['order']); "
               "assert a['asymptotic'] and abs(a['order'] - 4) < 0.3; "
               "assert e['mujoco']['ladder'] == 'step' and "
               "e['mujoco']['setting_key'] == 'mujoco.step_s'");
  study("euler", "--set mbd.step=fixed --set mujoco.integrator=euler");
  check("euler", "a = o['mujoco-euler']['err_thdd_rms_rad_s2']; print('euler order', a['order']); "
                 "assert a['asymptotic'] and abs(a['order'] - 1) < 0.1; "
                 "r = [x['step_s'] for x in d['runs'] if x['method'] == 'mujoco-euler' and "
                 "x['role'] == 'step-ladder']; "
                 "assert r == [1e-3 / 2 ** k for k in range(6)], r");
}

static void test_arm_inertia(void **state) {
  (void)state;
  study("arm3", "--set mbd.step=fixed --set mujoco.arm_inertia_kgm2=1e-3");
  study("arm12", "--set mbd.step=fixed --set mujoco.arm_inertia_kgm2=1e-12");
  char prog[2048];
  snprintf(prog, sizeof prog,
           "m = e['mujoco']['rms_thdd_rad_s2']; print('model part at 1e-3', "
           "m['model_part_rel'], 'arm delta', m['arm_inertia_div1000_delta_rel']); "
           "assert m['model_part_rel'] > 1e-5; "
           "assert -m['arm_inertia_div1000_delta_rel'] > 0.5 * m['model_part_rel']; "
           "assert 'the arm' in e['mujoco']['model_difference'] and "
           "'mujoco.arm_inertia_kgm2' in e['mujoco']['model_difference']; "
           "t = json.load(open(sys.argv[1].replace('arm3', 'arm12'))); "
           "s = [x for x in t['engines'] if x['name'] == 'mujoco'][0]['rms_thdd_rad_s2']; "
           "print('model part at 1e-12', s['model_part_rel']); "
           "assert abs(s['model_part_rel']) < 0.1 * m['model_part_rel']");
  check("arm3", prog);
  char path[700];
  snprintf(path, sizeof path, "%s/arm3.stdout", dir);
  FILE *f = fopen(path, "r");
  assert_non_null(f);
  char line[4096];
  int named = 0;
  while (fgets(line, sizeof line, f))
    named |= strstr(line, "model difference: mujoco-rk4: a model difference remains") != NULL &&
             strstr(line, "the arm's rotary inertia is the model difference") != NULL;
  fclose(f);
  assert_true(named);
}

static void test_adaptive_tolerance_ladder(void **state) {
  (void)state;
  study("adaptive", "--set mbd.step=adaptive --set mbd.tol_rad_s2=0.4");
  check("adaptive",
        "x = e['ode']; assert x['ladder'] == 'tolerance' and x['setting_key'] == "
        "'mbd.tol_rad_s2' and x['user_value_rad_s2'] == 0.4, x; "
        "r = [w for w in d['runs'] if w['method'] == 'ode-world' and w['role'] == "
        "'tolerance-ladder']; t = [w['tol'] for w in r]; "
        "assert t == [0.4 * 2 ** (2 - k) for k in range(6)], t; "
        "assert all(w['steps'] > 0 and 'step_s' not in w for w in r); "
        "print('steps per rung', [w['steps'] for w in r]); "
        "assert r[-1]['steps'] > r[0]['steps']; "
        "a = o['ode-world']; assert a['ladder'] == 'tolerance' and "
        "a['err_thdd_rms_rad_s2']['rung_tol_rad_s2'] == sorted(t, reverse=True) and "
        "'err_thdd_rms_rad_s2_against_work' in a; "
        "s = x['rms_thdd_rad_s2']; "
        "assert s['model_part_rel'] is None or abs(s['model_part_rel'] + s['step_part_rel'] - "
        "s['deviation_user_rel']) < 1e-15; "
        /* the split holds at the adaptive step: the fixed step's ladder, first order, splits
           the config's own run (the tolerance ladder need not converge at any order) */
        "z = f['ode-world-fixed']; assert z['splits'] == 'ode-world' and z['ladder'] == 'step', z; "
        "assert z['order_in_asymptotic_range'] and abs(z['order_used'] - 1) < 0.15, z; "
        "q = z['rms_thdd_rad_s2']; "
        "assert q['deviation_user_rel'] == s['deviation_user_rel'], (q, s); "
        "assert q['model_part_rel'] is not None and abs(q['model_part_rel'] + "
        "q['step_part_rel'] - q['deviation_user_rel']) < 1e-15, q");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_mujoco_orders),
      cmocka_unit_test(test_arm_inertia),
      cmocka_unit_test(test_adaptive_tolerance_ladder),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
