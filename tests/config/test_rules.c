/* The rules config/ writes once for every module: the [ride] point (cfg_ride_point_x), the
 * whole number of ODE steps per output interval (cfg_steps_per_output) and a numeric key's
 * range from the key table (cfg_check_number), against values worked out by hand. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "config.h"

#include <math.h>
#include <string.h>

static void ride_point_is_the_station_unless_given(void **state) {
  (void)state;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  assert_true(cfg_ride_point_x(&c) == 3.0); /* hinge_to_station_m = 3 */
  c.ride.point_x_m = 1.25;
  assert_true(cfg_ride_point_x(&c) == 1.25);
}

static void steps_per_output(void **state) {
  (void)state;
  assert_int_equal(cfg_steps_per_output(1000, 5e-5), 20);     /* 1e-3 / 5e-5 */
  assert_int_equal(cfg_steps_per_output(1000, 6.25e-6), 160); /* 1e-3 / 6.25e-6 */
  assert_int_equal(cfg_steps_per_output(0.5, 2.0), 1);        /* one 2 s step per row */
  assert_int_equal(cfg_steps_per_output(1000, 3e-5), 0);      /* 33.3 steps */
  assert_int_equal(cfg_steps_per_output(1000, 2e-3), 0);      /* half a step */
  assert_int_equal(cfg_steps_per_output(0, 5e-5), 0);
  assert_int_equal(cfg_steps_per_output(1000, NAN), 0);
}

static void check_number_uses_the_key_table(void **state) {
  (void)state;
  px_err e = {0};
  assert_int_equal(cfg_check_number("t", "mbd", "step_s", 1.0, &e), PX_OK); /* [1e-12, 1] */
  assert_int_equal(cfg_check_number("t", "mbd", "step_s", 1.0000000000000002, &e), PX_EINPUT);
  assert_int_equal(cfg_check_number("t", "mbd", "step_s", 0.0, &e), PX_EINPUT);
  assert_non_null(
      strstr(e.msg, "t: [mbd] step_s: read 0; accepted: a finite number in [1e-12, 1] (s)"));
  assert_int_equal(cfg_check_number("t", "mbd", "erp", 1.0, &e), PX_OK);           /* [0, 1] */
  assert_int_equal(cfg_check_number("t", "mbd", "quick_sor", 2.0, &e), PX_EINPUT); /* (0, 2) */
  assert_int_equal(cfg_check_number("t", "mbd", "quick_iterations", 2.5, &e), PX_EINPUT);
  /* a _deg key takes radians and speaks degrees: 42 deg in (0, 90), 90 deg not */
  assert_int_equal(cfg_check_number("t", "station", "rebound_angle_deg", 42 * M_PI / 180, &e),
                   PX_OK);
  assert_int_equal(cfg_check_number("t", "station", "rebound_angle_deg", M_PI / 2, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "read 90;"));
  assert_int_equal(cfg_check_number("t", "station", "sprung_mass_kg", INFINITY, &e), PX_EINPUT);
  assert_int_equal(cfg_check_number("t", "station", "tire_contact", 1, &e), PX_EINPUT);
  assert_int_equal(cfg_check_number("t", "station", "no_such_key", 1, &e), PX_EINPUT);
}

/* cfg_check_vehicle: every [station] value against the key table, then the parallel-axis
 * bound I > m (L/2)^2 worked out by hand: m = 1000 kg, L = 2 m gives 1000 kg m^2 */
static void check_station_ranges_and_inertia(void **state) {
  (void)state;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  assert_int_equal(cfg_check_vehicle("t", &c.vehicle, &e), PX_OK);
  c.vehicle.hull.m = 1000.0;
  c.vehicle.station[0].L = 2.0;
  c.vehicle.hull.I = 1000.0; /* equal to m (L/2)^2: no inertia left about the centre of mass */
  assert_int_equal(cfg_check_vehicle("t", &c.vehicle, &e), PX_EINPUT);
  assert_non_null(
      strstr(e.msg, "t: [station] pitch_inertia_kgm2: read 1000; accepted: > m (L/2)^2"));
  c.vehicle.hull.I = 1000.5;
  assert_int_equal(cfg_check_vehicle("t", &c.vehicle, &e), PX_OK);
  c.vehicle.station[0].m1 = 1e-16; /* below the key's range, 0.1 kg */
  assert_int_equal(cfg_check_vehicle("t", &c.vehicle, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "t: [station] unsprung_mass_kg: read 9.9999999999999998e-17"));
}

/* cfg_check_vehicle_shape on hand-built vehicles: a config can only describe the paper's one
 * station on its hinge with no load, so every other shape is refused with one line naming what
 * was read, never run as its station 0; and cfg_check_vehicle (what mbd/ and mujoco/ call)
 * refuses it before any value */
static void vehicle_shape_is_checked(void **state) {
  (void)state;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  assert_int_equal(c.vehicle.nstation, 1);
  assert_int_equal(c.vehicle.nload, 0);
  assert_int_equal(cfg_check_vehicle_shape("t", &c.vehicle, &e), PX_OK);

  cfg_vehicle v = c.vehicle;
  v.nstation = 2;
  v.station[1] = v.station[0];
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_EINPUT);
  assert_string_equal(e.msg, "t: vehicle: read 2 stations; accepted: 1 (the [station] section's; "
                             "no engine runs several stations yet)");
  assert_int_equal(cfg_check_vehicle("mbd", &v, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "mbd: vehicle: read 2 stations;"));
  v.nstation = 0;
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "read 0 stations"));

  v = c.vehicle;
  v.hull.support = (cfg_support)1;
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "t: vehicle hull: read support kind 1; accepted: 0"));

  v = c.vehicle;
  v.station[0].element = (cfg_element)3;
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "t: vehicle station 1: read suspension element kind 3;"));

  v = c.vehicle; /* a load of a kind no code knows, then each known kind: a recoil pulse is
                    applied (checked against the [recoil] ranges), a crane payload is not */
  v.nload = 1;
  v.load[0].kind = (cfg_load_kind)9;
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_EINPUT);
  assert_string_equal(e.msg, "t: vehicle load 1: read unknown kind 9; accepted: 1 (recoil pulse), "
                             "2 (crane payload)");
  v.load[0].kind = CFG_LOAD_RECOIL_PULSE; /* all fields 0: rise_s = 0 is refused */
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "t: [recoil] rise_s: read 0; accepted: a finite number in (0, 1]"));
  v.load[0].u.recoil.rise_s = 0.005;
  v.load[0].u.recoil.duration_s = 0.004; /* shorter than its rise */
  v.load[0].u.recoil.peak_force_N = 2e5;
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "t: [recoil] rise_s: read 0.005"));
  assert_non_null(strstr(e.msg, "accepted: at most duration_s"));
  v.load[0].u.recoil.duration_s = 0.04;
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_OK);
  /* every engine applies a recoil pulse */
  assert_int_equal(cfg_check_vehicle_loads("ode", &v, CFG_LOADS_RECOIL, &e), PX_OK);
  /* the crane payload of issue 22: its values checked by their [payload] keys, at most one,
   * and refused by every engine that does not apply it (cfg_check_vehicle: mbd/, mujoco/) */
  v.load[0] = (cfg_ext_load){.kind = CFG_LOAD_CRANE_PAYLOAD, .x_m = 2.0, .z_m = 1.5};
  v.load[0].u.crane.mass_kg = 500.0;
  v.load[0].u.crane.cable_m = 2.0;
  v.load[0].u.crane.damping_Nms = 50.0;
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_OK);
  assert_ptr_equal(cfg_vehicle_payload(&v), &v.load[0]);
  assert_null(cfg_vehicle_payload(&c.vehicle));
  assert_int_equal(cfg_check_vehicle_loads("analytic", &v, CFG_LOADS_CRANE, &e), PX_OK);
  assert_int_equal(cfg_check_vehicle_loads("ode", &v, CFG_LOADS_NONE, &e), PX_EINPUT);
  assert_string_equal(e.msg, "ode: vehicle load 1: read a crane payload ([payload]); accepted: "
                             "no external load (ode does not apply one yet)");
  assert_int_equal(cfg_check_vehicle("mbd", &v, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "mbd: vehicle load 1: read a crane payload ([payload])"));
  v.load[0].u.crane.cable_m = 0.0;
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_EINPUT);
  assert_string_equal(e.msg, "t: [payload] cable_length_m: read 0; accepted: a finite number in "
                             "[0.01, 100] (m)");
  v.load[0].u.crane.cable_m = 2.0;
  v.load[0].u.crane.damping_Nms = NAN;
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "t: [payload] damping_Nms_per_rad: read nan;"));
  v.load[0].u.crane.damping_Nms = 50.0;
  v.nload = 2;
  v.load[1] = v.load[0];
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "t: vehicle load 2: read a second crane payload; accepted: at "
                                "most one"));
  v.nload = 5;
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "read 5 external loads; accepted: 0 to 4"));
  v.nload = -1;
  assert_int_equal(cfg_check_vehicle_shape("t", &v, &e), PX_EINPUT);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(ride_point_is_the_station_unless_given),
      cmocka_unit_test(steps_per_output),
      cmocka_unit_test(check_number_uses_the_key_table),
      cmocka_unit_test(check_station_ranges_and_inertia),
      cmocka_unit_test(vehicle_shape_is_checked),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
