/* The physical ranges of the key table (docs/config.md, "Physical ranges"): the smallest and
 * the largest value each bounded key accepts load; the next double outside either end is
 * refused with exit 2 and one line naming the file, the line, the key, the text read and the
 * accepted range, written out here by hand. And the steps against the wheel hop: a step at or
 * above the bound the docs give (hand-computed here) is refused at load with the step that
 * would work; just below it loads. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the paper-knm station, one line each (lines 2..10 after "[station]") */
static const char *const station[][2] = {
    {"sprung_mass_kg", "2000"},
    {"unsprung_mass_kg", "250"},
    {"tire_stiffness_N_per_m", "8e6"},
    {"torsion_stiffness_Nm_per_rad", "10050"},
    {"torsion_damping_Nms_per_rad", "1000"},
    {"hinge_to_station_m", "3"},
    {"arm_length_m", "0.35"},
    {"rebound_angle_deg", "42"},
    {"pivot_drop_m", "0.25"},
};

typedef struct range {
  const char *section, *key, *lo, *hi, *accepted;
  int lo_open, hi_open; /* the end is open: the value itself is refused, not the next one */
  const char *sets[4];  /* what the extreme needs besides (a step fine enough, ...) */
} range;

static const range ranges[] = {
    {"station", "sprung_mass_kg", "1", "1e7", "in [1, 1e+07] (kg)", 0, 0, {0}},
    /* m1 = 0.1 kg under the paper's damper: overdamped (zeta 4.4), steps below 2.6e-5 s */
    {"station",
     "unsprung_mass_kg",
     "0.1",
     "1e6",
     "in [0.1, 1e+06] (kg)",
     0,
     0,
     {"mbd.step_s=1e-5", "mujoco.step_s=1e-5"}},
    /* I: the least only with a hull whose m (L/2)^2 is below it */
    {"station",
     "pitch_inertia_kgm2",
     "1e-3",
     "1e12",
     "in [0.001, 1e+12] (kg m^2)",
     0,
     0,
     {"station.sprung_mass_kg=1", "station.hinge_to_station_m=0.01"}},
    /* MuJoCo's rk4 at its default 1 ms and ODE at its default largest step 1e-4 s are unstable
     * on the stiffest hops (docs/config.md, "Steps the station can run at"): the steps the load
     * check gives */
    {"station",
     "tire_stiffness_N_per_m",
     "1e3",
     "1e11",
     "in [1000, 1e+11] (N/m)",
     0,
     0,
     {"mujoco.step_s=5e-5", "mbd.step_s=5e-5"}},
    {"station",
     "torsion_stiffness_Nm_per_rad",
     "1",
     "1e9",
     "in [1, 1e+09] (N m/rad)",
     0,
     0,
     {"mujoco.step_s=2e-4"}},
    /* ct = 1e6: the hop is overdamped (zeta 91) and needs steps below 4.9e-5 s */
    {"station",
     "torsion_damping_Nms_per_rad",
     "0",
     "1e6",
     "in [0, 1e+06] (N m s/rad)",
     0,
     0,
     {"mbd.step_s=2.5e-5", "mujoco.step_s=1e-5"}},
    {"station", "hinge_to_station_m", "0.01", "100", "in [0.01, 100] (m)", 0, 0, {0}},
    /* Lt = 0.01 m: the bar's k / Lt^2 and ct / Lt^2 make the hop stiff, steps below 4.2e-5 s */
    {"station",
     "arm_length_m",
     "0.01",
     "10",
     "in [0.01, 10] (m)",
     0,
     0,
     {"mbd.step_s=2.5e-5", "mujoco.step_s=2.5e-5"}},
    {"station", "pivot_drop_m", "0", "10", "in [0, 10] (m)", 0, 0, {0}},
    {"station", "gravity_m_per_s2", "0.1", "100", "in [0.1, 100] (m/s^2)", 0, 0, {0}},
    /* 1e-3 Hz: one row in 1000 s, so a run long enough for one; 1e6 Hz: a step that divides */
    {"run",
     "output_hz",
     "1e-3",
     "1e6",
     "in [0.001, 1e+06] (Hz)",
     0,
     0,
     {"run.duration_s=1e6", "mbd.step_s=1e-6"}},
    {"run", "duration_s", "0", "1e6", "in (0, 1e+06] (s)", 1, 0, {0}},
    {"analytic", "rtol", "1e-15", "1", "in [1e-15, 1)", 0, 1, {0}},
    {"analytic", "atol", "1e-20", "1", "in [1e-20, 1]", 0, 0, {0}},
    {"analytic", "max_step_s", "1e-12", "1", "in [1e-12, 1] (s)", 0, 0, {0}},
    /* a 1 s ODE step only for a station whose hop is slow enough (0.09 rad/s); a 1e-12 s
     * largest step (step = adaptive, the default) with a smallest step no larger */
    {"mbd",
     "step_s",
     "1e-12",
     "1",
     "in [1e-12, 1] (s)",
     0,
     0,
     {"run.output_hz=1", "station.unsprung_mass_kg=1e6", "station.tire_stiffness_N_per_m=1e3",
      "mbd.min_step_s=1e-12"}},
    {"mbd", "cfm", "0", "1e-5", "in [0, 1e-05]", 0, 0, {0}},
    {"mbd", "settle_tol_rad", "1e-16", "1e-2", "in [1e-16, 0.01] (rad)", 0, 0, {0}},
    {"mbd", "settle_max_s", "0.1", "1e4", "in [0.1, 10000] (s)", 0, 0, {0}},
    {"mbd", "arm_inertia_kgm2", "1e-9", "100", "in [1e-09, 100] (kg m^2)", 0, 0, {0}},
};

/* "[station]" with every line but skip, then "[section]\nkey = value" when section is not
 * [station] (a [station] key replaces its own line); returns the line the key is on */
static int build(char *buf, size_t n, const range *r, const char *value) {
  size_t o = (size_t)snprintf(buf, n, "[station]\n");
  int line = 1, at = 0;
  for (size_t i = 0; i < sizeof station / sizeof station[0]; i++) {
    const char *v = strcmp(station[i][0], r->key) ? station[i][1] : value;
    o += (size_t)snprintf(buf + o, n - o, "%s = %s\n", station[i][0], v);
    line++;
    if (v == value) at = line;
  }
  if (at) return at;
  if (strcmp(r->section, "station")) o += (size_t)snprintf(buf + o, n - o, "[%s]\n", r->section);
  snprintf(buf + o, n - o, "%s = %s\n", r->key, value);
  return line + (strcmp(r->section, "station") ? 2 : 1);
}

static int load(const range *r, const char *value, px_err *e, int *line) {
  char text[2048];
  *line = build(text, sizeof text, r, value);
  int nsets = 0;
  while (nsets < 4 && r->sets[nsets])
    nsets++;
  cfg_config c;
  return cfg_load_buffer("r.ini", text, strlen(text), r->sets, nsets, &c, e);
}

static void extremes_load(void **state) {
  (void)state;
  for (size_t i = 0; i < sizeof ranges / sizeof ranges[0]; i++) {
    const range *r = &ranges[i];
    for (int end = 0; end < 2; end++) {
      if (end ? r->hi_open : r->lo_open) continue;
      px_err e = {0};
      int line;
      const char *v = end ? r->hi : r->lo;
      if (load(r, v, &e, &line) != PX_OK)
        fail_msg("[%s] %s = %s: %s", r->section, r->key, v, e.msg);
    }
  }
}

static void next_outside_refused(void **state) {
  (void)state;
  for (size_t i = 0; i < sizeof ranges / sizeof ranges[0]; i++) {
    const range *r = &ranges[i];
    for (int end = 0; end < 2; end++) {
      double b = strtod(end ? r->hi : r->lo, NULL), open = end ? r->hi_open : r->lo_open;
      double x = open ? b : nextafter(b, end ? INFINITY : -INFINITY);
      char v[40], want[300];
      snprintf(v, sizeof v, "%.17g", x);
      px_err e = {0};
      int line, rc = load(r, v, &e, &line);
      snprintf(want, sizeof want, "r.ini:%d: [%s] %s: read '%s'; accepted: a finite number %s",
               line, r->section, r->key, v, r->accepted);
      if (rc != PX_EINPUT || strcmp(e.msg, want))
        fail_msg("[%s] %s = %s: rc %d\n  got  %s\n  want %s", r->section, r->key, v, rc, e.msg,
                 want);
    }
  }
}

/* [payload] (issue 22): each end of each key's range passes the range (the load then stops at
 * the section's other required keys or at the refusal while no engine simulates the payload,
 * never at the key's range); the next double outside each end is refused with the message */
static const range payload_ranges[] = {
    {"payload", "mass_kg", "0.1", "1e5", "in [0.1, 100000] (kg)", 0, 0, {0}},
    {"payload", "boom_tip_x_m", "-100", "100", "in [-100, 100] (m)", 0, 0, {0}},
    {"payload", "boom_tip_z_m", "-100", "100", "in [-100, 100] (m)", 0, 0, {0}},
    {"payload", "cable_length_m", "0.01", "100", "in [0.01, 100] (m)", 0, 0, {0}},
    {"payload", "damping_Nms_per_rad", "0", "1e6", "in [0, 1e+06] (N m s/rad)", 0, 0, {0}},
};

static void payload_ranges_checked(void **state) {
  (void)state;
  for (size_t i = 0; i < sizeof payload_ranges / sizeof payload_ranges[0]; i++) {
    const range *r = &payload_ranges[i];
    for (int end = 0; end < 2; end++) {
      const char *in = end ? r->hi : r->lo;
      px_err e = {0};
      int line;
      assert_int_equal(load(r, in, &e, &line), PX_EINPUT);
      if (strstr(e.msg, "accepted: a finite number in"))
        fail_msg("[payload] %s = %s refused by its range: %s", r->key, in, e.msg);
      double x = nextafter(strtod(in, NULL), end ? INFINITY : -INFINITY);
      char v[40], want[300];
      snprintf(v, sizeof v, "%.17g", x);
      int rc = load(r, v, &e, &line);
      snprintf(want, sizeof want, "r.ini:%d: [payload] %s: read '%s'; accepted: a finite number %s",
               line, r->key, v, r->accepted);
      if (rc != PX_EINPUT || strcmp(e.msg, want))
        fail_msg("[payload] %s = %s: rc %d\n  got  %s\n  want %s", r->key, v, rc, e.msg, want);
    }
  }
}

/* a whole [payload] section (the values) is refused at its first line, exit 2, while no
 * engine simulates the payload: no engine may run the config without it. One key alone is
 * refused for the section's other required keys. */
static void payload_refused_until_simulated(void **state) {
  (void)state;
  static const char ini[] = "[station]\nsprung_mass_kg = 2000\nunsprung_mass_kg = 250\n"
                            "tire_stiffness_N_per_m = 8e6\ntorsion_stiffness_Nm_per_rad = 10050\n"
                            "torsion_damping_Nms_per_rad = 1000\nhinge_to_station_m = 3\n"
                            "arm_length_m = 0.35\nrebound_angle_deg = 42\npivot_drop_m = 0.25\n"
                            "[payload]\nmass_kg = 500\nboom_tip_x_m = 2.0\nboom_tip_z_m = 1.5\n"
                            "cable_length_m = 2.0\ndamping_Nms_per_rad = 50\n";
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_load_buffer("p.ini", ini, strlen(ini), NULL, 0, &c, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "p.ini:12: [payload] mass_kg: read '500'; accepted: no "
                                "[payload] section yet (no engine simulates the crane payload"));
  assert_int_equal(cfg_load("paper-payload", NULL, 0, &c, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "preset paper-payload:"));
  assert_non_null(strstr(e.msg, "[payload] mass_kg: read '500'"));
  const char *one[] = {"payload.cable_length_m=3"};
  assert_int_equal(cfg_load("paper-knm", one, 1, &c, &e), PX_EINPUT);
  assert_string_equal(e.msg, "--set #1: [payload] required keys missing: mass_kg, boom_tip_x_m, "
                             "boom_tip_z_m; accepted: a [payload] section that gives all of "
                             "mass_kg, boom_tip_x_m, boom_tip_z_m, cable_length_m "
                             "(damping_Nms_per_rad defaults to 0)");
  /* without the section: no load, nothing listed of [payload] */
  assert_int_equal(cfg_load("paper-knm", NULL, 0, &c, &e), PX_OK);
  assert_int_equal(c.vehicle.nload, 0);
}

/* the paper-knm hop, by hand: m_e = 250 + 1e-3/0.35^2 kg, k_e = 8e6 + 10050/0.35^2 N/m,
 * c_e = 1000/0.35^2 N s/m; omega = sqrt(k_e/m_e), zeta = c_e/(2 sqrt(k_e m_e)); ODE's bound
 * 2/(omega (zeta + sqrt(zeta^2 + 1))) = 0.0101593 s, of which 80 % is accepted */
static void steps_against_the_hop(void **state) {
  (void)state;
  double me = 250 + 1e-3 / 0.1225, ke = 8e6 + 10050 / 0.1225, ce = 1000 / 0.1225;
  double w = sqrt(ke / me), z = ce / (2 * sqrt(ke * me)), b = 2 / (w * (z + sqrt(z * z + 1)));
  assert_true(fabs(b - 0.0101593) < 1e-7);
  double h = 0.8 * b;
  cfg_config c;
  px_err e = {0};
  /* 1/output_hz = 0.01016 s, one step: just below the bound, then 1.0005 x it */
  char s1[64], s2[64], s3[64];
  snprintf(s1, sizeof s1, "run.output_hz=%.17g", 1.0 / (0.9995 * h));
  snprintf(s2, sizeof s2, "mbd.step_s=%.17g", 0.9995 * h);
  const char *ok[] = {s1, s2, "run.duration_s=10"};
  assert_int_equal(cfg_load("paper-knm", ok, 3, &c, &e), PX_OK);
  snprintf(s1, sizeof s1, "run.output_hz=%.17g", 1.0 / (1.0005 * h));
  snprintf(s3, sizeof s3, "mbd.step_s=%.17g", 1.0005 * h);
  const char *bad[] = {s1, s3, "run.duration_s=10"};
  assert_int_equal(cfg_load("paper-knm", bad, 3, &c, &e), PX_EINPUT);
  printf("  %s\n", e.msg);
  assert_non_null(strstr(e.msg, "--set #2: [mbd] step_s: read '"));
  assert_non_null(strstr(e.msg, "179.8 rad/s (28.62 Hz, damping ratio 0.0908)"));
  /* at most half the bound, a whole fraction of 1/output_hz = 1.0005 h: a half of it */
  assert_non_null(strstr(e.msg, "unstable from about 0.0102 s; accepted: step_s below 0.00813 s "
                                "(80 % of that), e.g. 0.00406577 s (2 steps per output interval"));
  /* rk4: 2.78 / omega of the point mass (zeta < 1) = 0.0154616 s, 80 % of it accepted */
  double wa = sqrt(ke / 250.0), ba = 2.78 / wa, ha = 0.8 * ba;
  assert_true(fabs(ba - 0.0154616) < 1e-7);
  snprintf(s2, sizeof s2, "analytic.max_step_s=%.17g", 1.0005 * ha);
  const char *rk[] = {"analytic.integrator=rk4", s2};
  assert_int_equal(cfg_load("paper-knm", rk, 2, &c, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "--set #2: [analytic] max_step_s (integrator = rk4): read '"));
  assert_non_null(
      strstr(e.msg, "makes rk4 unstable from about 0.0155 s; accepted: max_step_s below 0.0124 s"));
  snprintf(s2, sizeof s2, "analytic.max_step_s=%.17g", 0.9995 * ha);
  assert_int_equal(cfg_load("paper-knm", rk, 2, &c, &e), PX_OK);
  const char *erk[] = {"analytic.integrator=arkode-erk", s2}; /* adaptive: not checked */
  snprintf(s2, sizeof s2, "analytic.max_step_s=%.17g", 2 * ha);
  assert_int_equal(cfg_load("paper-knm", erk, 2, &c, &e), PX_OK);
  /* the default step, a stiff tyre on a light wheel: the default step is blamed where the
   * config gives it, with one that works */
  const char *stiff[] = {"station.tire_stiffness_N_per_m=1e11", "station.unsprung_mass_kg=0.1"};
  assert_int_equal(cfg_load("paper-knm", stiff, 2, &c, &e), PX_EINPUT);
  printf("  %s\n", e.msg);
  assert_non_null(strstr(e.msg, "preset paper-knm: [mbd] step_s: read '0.0001' s"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(extremes_load),          cmocka_unit_test(next_outside_refused),
      cmocka_unit_test(payload_ranges_checked), cmocka_unit_test(payload_refused_until_simulated),
      cmocka_unit_test(steps_against_the_hop),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
