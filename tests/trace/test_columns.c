/* The trace's columns as the vehicle gives them (trace_column_count, trace_column_name).
 *
 * The paper's one-station vehicle: exactly the 13 names analytic.csv and ode.csv have always
 * had, in their order, spelled out here (what outside readers of those files read), and the
 * same as trace_columns. Two stations, filled by hand (no config can give them yet): the rule
 * of docs/reports.md, "Trace columns", worked out by hand: the hull's columns once, each
 * station's repeated in place with its prefix s1_, s2_. And the refusals: a column past the
 * end, a station count outside [1, CFG_STATION_MAX], a buffer too small. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "trace.h"

#include <string.h>

static cfg_vehicle paper(void) {
  cfg_config c;
  px_err e = {0};
  if (cfg_preset("paper-knm", &c, &e) != PX_OK) fail_msg("cfg_preset: %s", e.msg);
  return c.vehicle;
}

static void check_names(const cfg_vehicle *v, const char *const *want, int n) {
  assert_int_equal(trace_column_count(v), n);
  for (int j = 0; j < n; j++) {
    char name[TRACE_NAME_MAX];
    assert_int_equal(trace_column_name(v, j, name, sizeof name), PX_OK);
    if (strcmp(name, want[j]) != 0) fail_msg("column %d: '%s'; expected '%s'", j, name, want[j]);
  }
  char name[TRACE_NAME_MAX] = "x";
  assert_int_equal(trace_column_name(v, n, name, sizeof name), PX_EINPUT);
  assert_string_equal(name, "");
  assert_int_equal(trace_column_name(v, -1, name, sizeof name), PX_EINPUT);
}

static void one_station_has_todays_names(void **state) {
  (void)state;
  static const char *const want[] = {
      "t_s",           "terrain_m",         "theta_rad",       "phi_rad", "theta_dot_rad_s",
      "phi_dot_rad_s", "theta_ddot_rad_s2", "phi_ddot_rad_s2", "x1_m",    "z1_m",
      "tire_force_N",  "torsion_torque_Nm", "az_m_s2"};
  cfg_vehicle v = paper();
  check_names(&v, want, 13);
  assert_int_equal(TR_NCOL, 13);
  for (int j = 0; j < 13; j++)
    assert_string_equal(trace_columns[j], want[j]);
}

static void two_stations_prefix_each_stations_columns(void **state) {
  (void)state;
  static const char *const want[] = {
      "t_s",
      "s1_terrain_m",
      "s2_terrain_m",
      "theta_rad",
      "s1_phi_rad",
      "s2_phi_rad",
      "theta_dot_rad_s",
      "s1_phi_dot_rad_s",
      "s2_phi_dot_rad_s",
      "theta_ddot_rad_s2",
      "s1_phi_ddot_rad_s2",
      "s2_phi_ddot_rad_s2",
      "s1_x1_m",
      "s2_x1_m",
      "s1_z1_m",
      "s2_z1_m",
      "s1_tire_force_N",
      "s2_tire_force_N",
      "s1_torsion_torque_Nm",
      "s2_torsion_torque_Nm",
      "az_m_s2",
  };
  cfg_vehicle v = paper();
  v.nstation = 2;
  v.station[1] = v.station[0];
  v.station[1].L = 1.5;
  check_names(&v, want, 21);
}

static void refusals(void **state) {
  (void)state;
  cfg_vehicle v = paper();
  char name[TRACE_NAME_MAX];
  v.nstation = 0;
  assert_int_equal(trace_column_count(&v), 0);
  assert_int_equal(trace_column_name(&v, 0, name, sizeof name), PX_EINPUT);
  v.nstation = CFG_STATION_MAX + 1;
  assert_int_equal(trace_column_count(&v), 0);
  v.nstation = CFG_STATION_MAX; /* the most a vehicle holds: 5 + 8 n columns */
  assert_int_equal(trace_column_count(&v), 5 + 8 * CFG_STATION_MAX);
  v.nstation = 1;
  char small[4];
  assert_int_equal(trace_column_name(&v, 2, small, sizeof small), PX_EINPUT); /* theta_rad */
  assert_string_equal(small, "");
  assert_int_equal(trace_column_name(&v, 0, small, sizeof small), PX_OK); /* t_s fits */
  assert_string_equal(small, "t_s");
  v.station[0].element = (cfg_element)7; /* a kind with no column name */
  assert_int_equal(trace_column_name(&v, 11, name, sizeof name), PX_EINPUT);
  assert_int_equal(trace_column_name(&v, 10, name, sizeof name), PX_OK);
  assert_string_equal(name, "tire_force_N");
}

/* a crane payload (issue 22) adds its cable's angle and rates after today's 13 columns */
static void payload_adds_psi(void **state) {
  (void)state;
  static const char *const want[] = {"t_s",
                                     "terrain_m",
                                     "theta_rad",
                                     "phi_rad",
                                     "theta_dot_rad_s",
                                     "phi_dot_rad_s",
                                     "theta_ddot_rad_s2",
                                     "phi_ddot_rad_s2",
                                     "x1_m",
                                     "z1_m",
                                     "tire_force_N",
                                     "torsion_torque_Nm",
                                     "az_m_s2",
                                     "psi_rad",
                                     "psi_dot_rad_s",
                                     "psi_ddot_rad_s2"};
  cfg_vehicle v = paper();
  v.nload = 1;
  v.load[0] = (cfg_ext_load){.kind = CFG_LOAD_CRANE_PAYLOAD, .x_m = 2.0, .z_m = 1.5};
  check_names(&v, want, 16);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(payload_adds_psi),
      cmocka_unit_test(one_station_has_todays_names),
      cmocka_unit_test(two_stations_prefix_each_stations_columns),
      cmocka_unit_test(refusals),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
