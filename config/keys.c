/* The key table: every config key once, with its field, unit, bounds and default. It drives
 * parsing, validation, cfg_visit and every message that says what a key accepts. */
#include "ini_internal.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define OFF(field) offsetof(cfg_config, field)
#define NONE_LO (-INFINITY)
#define NONE_HI (INFINITY)

static const char *const tire_names[] = {"bilateral", "unilateral"};
static const char *const stepper_names[] = {"world", "quick"};
static const char *const mbd_step_names[] = {"adaptive", "fixed"};
static const char *const onoff_names[] = {"off", "on"};
static const char *const suspension_names[] = {"torsion", "hydrogas"}; /* by cfg_element */
const char *const cfg_mj_integrator_names[3] = {"rk4", "euler", "implicit"};
static const char *const mj_integrator_names[] = {"rk4", "euler", "implicit"};
static const char *const mj_kinks_names[] = {"split", "straddle"};

const char *const cfg_sections[] = {"station", "run",     "analytic", "mbd",
                                    "terrain", "compare", "ride",     "mujoco",
                                    "recoil",  "payload", "hydrogas"};
const int cfg_nsections = (int)(sizeof cfg_sections / sizeof cfg_sections[0]);

/* number with bounds: lo, hi, lo_open, hi_open */
#define NUM(sec, key, field, unit, lo, hi, lo_open, hi_open, req, def, doc)                        \
  { sec, key, CFG_K_NUM, OFF(field), unit, lo, hi, lo_open, hi_open, req, NULL, 0, def, doc }
#define POS(sec, key, field, unit, def, doc)                                                       \
  NUM(sec, key, field, unit, 0, NONE_HI, 1, 0, 0, def, doc)
#define NONNEG(sec, key, field, unit, def, doc)                                                    \
  NUM(sec, key, field, unit, 0, NONE_HI, 0, 0, 0, def, doc)
#define ANY(sec, key, field, unit, def, doc)                                                       \
  NUM(sec, key, field, unit, NONE_LO, NONE_HI, 0, 0, 0, def, doc)
#define ENUM(sec, key, field, names, def, doc)                                                     \
  {                                                                                                \
    sec, key, CFG_K_ENUM, OFF(field), "", NONE_LO, NONE_HI, 0, 0, 0, names,                        \
        (int)(sizeof names / sizeof names[0]), def, doc                                            \
  }

/* the [hydrogas] section's keys, apart so that the station's other elements stay apart */
#define HG(key, field, unit, lo, hi, lo_open, def, doc)                                            \
  NUM("hydrogas", key, vehicle.station[0].hg.field, unit, lo, hi, lo_open, 0, 0, def, doc)
#define HYDROGAS_KEYS                                                                                \
  HG("piston_area_m2", A, "m^2", 0, 1, 1, "1.9635e-3", "piston area A (1.9635e-3: a 50 mm bore)"),   \
      HG("gas_volume_m3", V0, "m^3", 0, 1, 1, "3.0e-4",                                              \
         "gas volume V0 at full rebound (phi = 0)"),                                                 \
      HG("charge_pressure_Pa", p0, "Pa", 0, 1e9, 1, "2.5e6", "gas pressure p0 at V0, absolute"),     \
      HG("polytropic_index", n, "", 1, 2, 0, "1.4",                                                  \
         "polytropic index n of p V^n = const (1: isothermal, 1.4: adiabatic air or nitrogen)"),     \
      HG("atmospheric_pressure_Pa", patm, "Pa", 0, 2e5, 0, "101325",                                 \
         "pressure on the rod side of the piston, p_atm"),                                           \
      HG("bleed_damping_Ns_per_m", c_lin, "N s/m", 0, 1e8, 0, "4000",                                \
         "linear bleed damping c_lin of the strut's rate"),                                          \
      HG("orifice_compression_Ns2_per_m2", K_comp, "N s^2/m^2", 0, 1e10, 0, "5e4",                   \
         "quadratic orifice coefficient K while the strut shortens"),                                \
      HG("orifice_rebound_Ns2_per_m2", K_reb, "N s^2/m^2", 0, 1e10, 0, "1.5e5",                      \
         "quadratic orifice coefficient K while the strut lengthens (check valve closed)"),          \
      HG("arm_anchor_radius_m", r, "m", 0, 10, 1, "0.25", "arm anchor radius r from the pivot P"),   \
      {"hydrogas", "arm_anchor_offset_deg",                                                          \
       CFG_K_DEG,  OFF(vehicle.station[0].hg.delta),                                                 \
       "deg",      -360,                                                                             \
       360,        0,                                                                                \
       0,          0,                                                                                \
       NULL,       0,                                                                                \
       "120",      "arm anchor angle delta from the arm, towards its rotation (stored in radians)"}, \
      HG("hull_anchor_x_m", cx, "m", -10, 10, 0, "-0.55",                                            \
         "hull anchor C - P along the hull, c_x"),                                                   \
      HG("hull_anchor_z_m", cz, "m", -10, 10, 0, "0.35", "hull anchor C - P up the hull, c_z"), {    \
    "hydrogas", "arm_travel_deg", CFG_K_DEG, OFF(vehicle.station[0].hg.phi_max), "deg", 0, 180, 1,   \
        0, 0, NULL, 0, "30",                                                                         \
        "the arm's range from full rebound, 0 <= phi <= arm_travel_deg, over which the strut is "    \
        "checked (gas volume, length, the static point)"                                             \
  }

const cfg_key cfg_keys[] = {
    /* [station]: Section 5 of the paper; all required except I, g and the tyre law */
    /* the physical ranges and the reason for each bound: docs/config.md, "Physical ranges" */
    NUM("station", "sprung_mass_kg", vehicle.hull.m, "kg", 1, 1e7, 0, 0, 1, "", "sprung mass m"),
    NUM("station", "unsprung_mass_kg", vehicle.station[0].m1, "kg", 0.1, 1e6, 0, 0, 1, "",
        "unsprung mass m1, a point mass at the wheel centre"),
    NUM("station", "pitch_inertia_kgm2", vehicle.hull.I, "kg m^2", 1e-3, 1e12, 0, 0, 0, "",
        "sprung pitch inertia about the hinge O; > m (L/2)^2; omitted: m L^2/3 assumed"),
    NUM("station", "tire_stiffness_N_per_m", vehicle.station[0].kt, "N/m", 1e3, 1e11, 0, 0, 1, "",
        "tyre vertical stiffness kt"),
    NUM("station", "torsion_stiffness_Nm_per_rad", vehicle.station[0].k, "N m/rad", 1, 1e9, 0, 0, 1,
        "", "torsion bar stiffness k"),
    NUM("station", "torsion_damping_Nms_per_rad", vehicle.station[0].ct, "N m s/rad", 0, 1e6, 0, 0,
        1, "", "torsion bar viscous damping ct"),
    NUM("station", "hinge_to_station_m", vehicle.station[0].L, "m", 0.01, 100, 0, 0, 1, "",
        "hinge O to the arm pivot along the body, L"),
    NUM("station", "arm_length_m", vehicle.station[0].Lt, "m", 0.01, 10, 0, 0, 1, "",
        "road arm length Lt"),
    {"station", "rebound_angle_deg", CFG_K_DEG, OFF(vehicle.station[0].alpha), "deg", 0, 90, 1, 1,
     1, NULL, 0, "", "rebound angle alpha of the arm from the vertical (stored in radians)"},
    NUM("station", "pivot_drop_m", vehicle.station[0].d, "m", 0, 10, 0, 0, 1, "",
        "arm pivot drop d below the body line"),
    NUM("station", "gravity_m_per_s2", vehicle.g, "m/s^2", 0.1, 100, 0, 0, 0, "9.80665",
        "gravity g"),
    ENUM("station", "tire_contact", vehicle.station[0].tire, tire_names, "bilateral",
         "bilateral: the paper's linear spring; unilateral: the tyre only pushes"),
    ENUM("station", "suspension", vehicle.station[0].element, suspension_names, "torsion",
         "torsion: the torsion bar and its damper (the paper's); hydrogas: the [hydrogas] strut "
         "in its place (the torsion keys are still read, and unused)"),

    /* [run] */
    NUM("run", "duration_s", run.duration_s, "s", 0, 1e6, 1, 0, 0, "30",
        "simulated time after settlement; or give distance_m (not both); neither: a measured "
        "course runs its whole length, a generated profile 30 s"),
    NUM("run", "distance_m", run.distance_m, "m", 0, 1e9, 0, 0, 0, "0",
        "course length the run covers, instead of duration_s (0: the whole measured course "
        "from start_m); echoed as v duration_s when duration_s was given"),
    NUM("run", "output_hz", run.output_hz, "Hz", 1e-3, 1e6, 0, 0, 0, "1000",
        "output grid rate; t_k = k / output_hz"),

    /* [analytic] */
    ENUM("analytic", "integrator", analytic.integrator, cfg_integrator_names, "arkode-erk",
         "SUNDIALS method, or a fixed-step rk4"),
    NUM("analytic", "rtol", analytic.rtol, "", 1e-15, 1, 0, 1, 0, "1e-8", "relative tolerance"),
    NUM("analytic", "atol", analytic.atol, "", 1e-20, 1, 0, 0, 0, "1e-10", "absolute tolerance"),
    NUM("analytic", "max_step_s", analytic.max_step_s, "s", 1e-12, 1, 0, 0, 0, "1e-3",
        "largest step of the adaptive methods; the step of rk4"),

    /* [mbd] */
    ENUM("mbd", "step", mbd.step, mbd_step_names, "adaptive",
         "adaptive: the step follows a local error estimate (tol_rad_s2) between min_step_s and "
         "step_s, landing on every output time; fixed: every step is step_s (docs/mbd.md)"),
    NUM("mbd", "step_s", mbd.step_s, "s", 1e-12, 1, 0, 0, 0, "1e-4",
        "step = adaptive: the largest step; step = fixed: the ODE step, 1/output_hz an integer "
        "multiple of it, 5e-5 when not given"),
    NUM("mbd", "tol_rad_s2", mbd.tol_rad_s2, "rad/s^2", 1e-9, 1e9, 0, 0, 0, "10",
        "step = adaptive: the local error of the hinge rates per unit time, |a(t+h) - a(t)| / 2 "
        "(the distance between the engine's Euler step and the trapezoidal one, per second)"),
    NUM("mbd", "min_step_s", mbd.min_step_s, "s", 1e-12, 1, 0, 0, 0, "1e-7",
        "step = adaptive: the smallest step; a step this small is accepted whatever its error "
        "(counted in the statistics)"),
    ENUM("mbd", "stepper", mbd.stepper, stepper_names, "world",
         "world: dWorldStep (direct); quick: dWorldQuickStep (iterative)"),
    {"mbd", "quick_iterations", CFG_K_INT, OFF(mbd.quick_iterations), "", 1, 1e9, 0, 0, 0, NULL, 0,
     "100", "dWorldQuickStep iterations"},
    NUM("mbd", "quick_sor", mbd.quick_sor, "", 0, 2, 1, 1, 0, "1.3",
        "dWorldQuickStep over-relaxation"),
    NUM("mbd", "erp", mbd.erp, "", 0, 1, 0, 0, 0, "0.2", "error reduction parameter"),
    NUM("mbd", "cfm", mbd.cfm, "", 0, 1e-5, 0, 0, 0, "1e-10", "constraint force mixing"),
    NUM("mbd", "settle_tol_rad", mbd.settle_tol_rad, "rad", 1e-16, 1e-2, 0, 0, 0, "1e-10",
        "settling stops when the angles move less than this per step"),
    NUM("mbd", "settle_max_s", mbd.settle_max_s, "s", 0.1, 1e4, 0, 0, 0, "30",
        "settling gives up after this much relaxation time"),
    NUM("mbd", "arm_inertia_kgm2", mbd.arm_inertia_kgm2, "kg m^2", 1e-9, 100, 0, 0, 0, "1e-3",
        "rotary inertia of the arm+wheel body about its centre of mass; at least 1e-9 kg m^2 "
        "(below about 1e-16 ODE's own assertions fail; docs/hardening.md)"),

    /* [terrain] */
    ENUM("terrain", "profile", terrain.profile, cfg_profile_names, "apg", "base excitation"),
    POS("terrain", "speed_kmh", terrain.speed_kmh, "km/h", "20", "forward speed"),
    ANY("terrain", "start_m", terrain.start_m, "m", "0", "course position at t = 0"),
    NUM("terrain", "envelope_m", terrain.envelope_m, "m", 0, 10, 0, 0, 0, "0",
        "moving-average base length (0: point contact); at most 10 m, ten times a large road "
        "wheel's diameter (1e300 m flattened every course to its mean and passed)"),
    {"terrain", "file", CFG_K_PATH, OFF(terrain.file), "", NONE_LO, NONE_HI, 0, 0, 0, NULL, 0, "",
     "profile = csv: CSV file with header x_m,z_m; profile = crg: an OpenCRG file; relative to "
     "the config file's folder"},
    ANY("terrain", "v_m", terrain.v_m, "m", "0",
        "profile = crg: lateral position v of the longitudinal line (0: the reference line)"),

    {"terrain", "iso_class", CFG_K_CLASS, OFF(terrain.iso_class), "", NONE_LO, NONE_HI, 0, 0, 0,
     NULL, 0, "C", "ISO 8608 road class"},
    {"terrain", "seed", CFG_K_ULONG, OFF(terrain.seed), "", NONE_LO, NONE_HI, 0, 0, 0, NULL, 0, "1",
     "random seed of the iso8608 phases"},
    POS("terrain", "iso_dx_m", terrain.iso_dx_m, "m", "0.05",
        "iso8608 sample spacing; not given: the largest spacing <= 0.05 m whose kink rate v/dx "
        "is a multiple of output_hz (docs/terrain.md)"),
    POS("terrain", "iso_n_min_cpm", terrain.iso_n_min_cpm, "cycles/m", "0.011",
        "iso8608 lowest spatial frequency"),
    POS("terrain", "iso_n_max_cpm", terrain.iso_n_max_cpm, "cycles/m", "2.83",
        "iso8608 highest spatial frequency; > iso_n_min_cpm"),
    ANY("terrain", "bump_height_m", terrain.bump_height_m, "m", "0.05", "(1 - cos) bump height"),
    POS("terrain", "bump_length_m", terrain.bump_length_m, "m", "0.5", "bump length"),
    ANY("terrain", "bump_at_m", terrain.bump_at_m, "m", "2", "where the bump starts"),
    ANY("terrain", "sine_amplitude_m", terrain.sine_amplitude_m, "m", "0.02", "sine amplitude"),
    POS("terrain", "sine_wavelength_m", terrain.sine_wavelength_m, "m", "5", "sine wavelength"),
    ANY("terrain", "step_height_m", terrain.step_height_m, "m", "0.05", "step height"),
    ANY("terrain", "step_at_m", terrain.step_at_m, "m", "2", "where the step's ramp starts"),
    POS("terrain", "step_ramp_m", terrain.step_ramp_m, "m", "0.01",
        "length of the ramp that keeps the step continuous"),

    /* [compare] */
    NONNEG("compare", "start_s", compare.start_s, "s", "0", "comparison window start"),
    NONNEG("compare", "end_s", compare.end_s, "s", "0",
           "comparison window end (0: the end of the common window)"),
    NONNEG("compare", "peak_tol_rel", compare.peak_tol_rel, "", "0.0045",
           "relative tolerance on peak |theta_ddot|"),
    NONNEG("compare", "rms_tol_rel", compare.rms_tol_rel, "", "0.0033",
           "relative tolerance on RMS theta_ddot"),
    NONNEG("compare", "tube_abs", compare.tube_abs, "channel unit", "0",
           "tube half-width, absolute part (0: 5 % of the reference's standard deviation)"),
    NONNEG("compare", "tube_rel", compare.tube_rel, "", "0.02",
           "tube half-width, part relative to |reference|"),
    NONNEG("compare", "tube_shift_s", compare.tube_shift_s, "s", "0.002",
           "tube half-width in time"),
    NONNEG("compare", "abs_floor", compare.abs_floor, "channel unit", "1e-9",
           "differences below this are noise"),
    POS("compare", "welch_segment_s", compare.welch_segment_s, "s", "4", "Welch segment length"),
    {"compare", "gate", CFG_K_TEXT, OFF(compare.gate), "", NONE_LO, NONE_HI, 0, 0, 0, NULL, 0, "",
     "extra gates CHANNEL:CRITERION=TOL, comma-separated (criteria peak, rms, nrmse, corr, "
     "tube, band)"},

    /* [ride]: docs/ride.md; each *_tol_rel gates |ode - analytic| / |analytic|, 0: not gated */
    NONNEG("ride", "point_x_m", ride.point_x_m, "m", "0",
           "crew point on the hull, from the hinge along the hull (0: the station, x = L)"),
    NONNEG("ride", "start_s", ride.start_s, "s", "3",
           "ride metrics over t >= start_s (the weightings' 0.4 Hz transient is below 0.5 %)"),
    POS("ride", "limit_w", ride.limit_w, "W", "6", "absorbed-power ride limit (NRMM: 6 W)"),
    NONNEG("ride", "wk_rms_tol_rel", ride.wk_rms_tol_rel, "", "0.0033",
           "relative tolerance on the Wk RMS of a_z at the point"),
    NONNEG("ride", "we_rms_tol_rel", ride.we_rms_tol_rel, "", "0.0033",
           "relative tolerance on the We RMS of theta_ddot"),
    NONNEG("ride", "vdv_tol_rel", ride.vdv_tol_rel, "", "0.0033",
           "relative tolerance on the Wk VDV of a_z"),
    NONNEG("ride", "mtvv_tol_rel", ride.mtvv_tol_rel, "", "0.0033",
           "relative tolerance on the Wk MTVV of a_z"),
    NONNEG("ride", "absorbed_power_tol_rel", ride.absorbed_tol_rel, "", "0.0066",
           "relative tolerance on the absorbed power"),
    NONNEG("ride", "shock_tol_rel", ride.shock_tol_rel, "", "0.0045",
           "relative tolerance on the 30 Hz low-passed peak |a_z| (NRMM shock)"),
    ENUM("ride", "gate_verdict", ride.gate_verdict, onoff_names, "on",
         "on: the two models must agree on the limit_w and 2.5 g verdicts"),

    /* [mujoco]: the station in MuJoCo 2.2 (docs/mujoco.md) */
    ENUM("mujoco", "integrator", mujoco.integrator, mj_integrator_names, "rk4",
         "MuJoCo's integrator: rk4 (mjINT_RK4), euler (semi-implicit), implicit (in velocity)"),
    POS("mujoco", "step_s", mujoco.step_s, "s", "1e-3",
        "fixed MuJoCo step; 1/output_hz must be an integer multiple of it"),
    ENUM("mujoco", "kinks", mujoco.kinks, mj_kinks_names, "split",
         "split: a step that would straddle a terrain kink (a sample of the piecewise-linear "
         "profile) is split there, so that RK4 keeps its fourth order; straddle: the plain fixed "
         "step across them"),
    NUM("mujoco", "arm_inertia_kgm2", mujoco.arm_inertia_kgm2, "kg m^2", 1e-15, 1e3, 0, 0, 0,
        "1e-15",
        "rotary inertia of the arm+wheel body about the wheel centre; at least 1e-15 kg m^2 "
        "(MuJoCo's mjMINVAL): the paper's point mass as nearly as MuJoCo permits; at most "
        "1e3 kg m^2, a 1 t ring of 1 m radius (no road wheel; 1e9 does not settle in 60 s)"),

/* [recoil]: an optional section, a gun's recoil pulse on the hull (docs/config.md,
       "[recoil]"); given, every key but elevation_deg is required (load.c, finish_recoil) */
#define RECOIL(key, field, unit, lo, hi, lo_open, doc)                                             \
  NUM("recoil", key, recoil_section.field, unit, lo, hi, lo_open, 0, 0, "", doc)
    RECOIL("fire_time_s", u.recoil.fire_time_s, "s", 0, 1e6, 0,
           "the shot: the pulse starts, s from the run's t = 0 (after settlement)"),
    RECOIL("rise_s", u.recoil.rise_s, "s", 0, 1, 1,
           "the linear rise to peak_force_N; at most duration_s"),
    RECOIL("duration_s", u.recoil.duration_s, "s", 0, 1, 1,
           "from the shot to the drop to 0 (the recoil stroke)"),
    RECOIL("peak_force_N", u.recoil.peak_force_N, "N", 0, 1e7, 1,
           "the recoil brake's force at its peak, on this station's hull"),
    RECOIL("trunnion_x_m", x_m, "m", -100, 100, 0,
           "the trunnion along the hull from the hinge O (hull frame)"),
    RECOIL("trunnion_z_m", z_m, "m", -100, 100, 0,
           "the trunnion's height above the body line (hull frame)"),
#undef RECOIL
    {"recoil", "elevation_deg", CFG_K_DEG, OFF(recoil_section.u.recoil.elevation_rad), "deg", -45,
     90, 0, 0, 0, NULL, 0, "0",
     "the bore's elevation above the hull's x axis (stored in radians); the force acts along "
     "it, rearward"},
    /* [payload]: the crane payload, a pendulum on the hull (issue 22, docs/config.md
       "[payload]"). Optional; when given, every key but damping_Nms_per_rad is required
       (config/load.c, payload_from_keys): "" marks them in the default column. */
    NUM("payload", "mass_kg", payload_keys.u.crane.mass_kg, "kg", 0.1, 1e5, 0, 0, 0, "",
        "payload mass m_p, a point mass on the cable (a recovery vehicle's crane lifts up to "
        "about 30 t)"),
    NUM("payload", "boom_tip_x_m", payload_keys.x_m, "m", -100, 100, 0, 0, 0, "",
        "boom tip B along the hull from the hinge O, b_x (hull frame)"),
    NUM("payload", "boom_tip_z_m", payload_keys.z_m, "m", -100, 100, 0, 0, 0, "",
        "boom tip B above the body line, b_z (hull frame)"),
    NUM("payload", "cable_length_m", payload_keys.u.crane.cable_m, "m", 0.01, 100, 0, 0, 0, "",
        "cable length l from B to the payload (a rigid cable)"),
    NUM("payload", "damping_Nms_per_rad", payload_keys.u.crane.damping_Nms, "N m s/rad", 0, 1e6, 0,
        0, 0, "0",
        "sheave damping c_psi: a torque -c_psi (psi' - theta') on the cable, its reaction on "
        "the hull"),
    /* [hydrogas]: the strut of station.suspension = hydrogas (docs/config.md, "[hydrogas]");
       the defaults are issue 22's unit, the paper-hsu preset's */
    HYDROGAS_KEYS};
const int cfg_nkeys = (int)(sizeof cfg_keys / sizeof cfg_keys[0]);

_Static_assert(sizeof cfg_keys / sizeof cfg_keys[0] <= CFG_MAX_KEYS,
               "cfg_config.given must have a slot per key");

int cfg_key_find(const char *section, const char *key) {
  for (int i = 0; i < cfg_nkeys; i++)
    if (strcmp(cfg_keys[i].section, section) == 0 && strcmp(cfg_keys[i].key, key) == 0) return i;
  return -1;
}

int cfg_key_is_number(const char *section, const char *key) {
  int i = cfg_key_find(section, key);
  if (i < 0) return 0;
  int t = cfg_keys[i].type;
  return t == CFG_K_NUM || t == CFG_K_DEG || t == CFG_K_INT || t == CFG_K_ULONG;
}

const char *cfg_key_default(const char *section, const char *key) {
  int i = section && key ? cfg_key_find(section, key) : -1;
  return i < 0 ? NULL : cfg_keys[i].def;
}

/* ---------------------------------------------------------------- what a key accepts */

static void append(char *buf, size_t n, const char *fmt, const char *s) {
  size_t used = strlen(buf);
  if (used < n) snprintf(buf + used, n - used, fmt, s);
}

void cfg_key_accepted(const cfg_key *k, char *buf, size_t n) {
  char lo[32], hi[32];
  snprintf(lo, sizeof lo, "%g", k->lo);
  snprintf(hi, sizeof hi, "%g", k->hi);
  buf[0] = '\0';
  switch (k->type) {
  case CFG_K_NUM:
  case CFG_K_DEG:
  case CFG_K_INT: {
    const char *what = k->type == CFG_K_INT ? "an integer" : "a finite number";
    int has_lo = isfinite(k->lo), has_hi = isfinite(k->hi);
    if (has_lo && has_hi)
      snprintf(buf, n, "%s in %s%s, %s%s", what, k->lo_open ? "(" : "[", lo, hi,
               k->hi_open ? ")" : "]");
    else if (has_lo)
      snprintf(buf, n, "%s %s %s", what, k->lo_open ? ">" : ">=", lo);
    else if (has_hi)
      snprintf(buf, n, "%s %s %s", what, k->hi_open ? "<" : "<=", hi);
    else
      snprintf(buf, n, "%s", what);
    if (k->unit[0]) {
      append(buf, n, " (%s)", k->unit);
    }
    break;
  }
  case CFG_K_ULONG:
    snprintf(buf, n, "an unsigned decimal integer (0 to %lu)", (unsigned long)-1);
    break;
  case CFG_K_ENUM:
    snprintf(buf, n, "one of ");
    for (int i = 0; i < k->nnames; i++)
      append(buf, n, i ? ", %s" : "%s", k->names[i]);
    break;
  case CFG_K_CLASS:
    snprintf(buf, n, "one letter A to H (ISO 8608 class, case-insensitive)");
    break;
  case CFG_K_PATH:
    snprintf(buf, n, "a file path of at most %d bytes", 4095);
    break;
  case CFG_K_TEXT:
    snprintf(buf, n, "text of at most %d bytes", 511);
    break;
  }
}

/* ---------------------------------------------------------------- parsing values */

/* core's strict reading (px_parse_number); an underflow reads as its value, 0 or subnormal */
static int parse_double(const char *text, double *out, char *why, size_t nwhy) {
  static const char *const reason[] = {
      [PX_NUM_EMPTY] = "empty value",
      [PX_NUM_NONE] = "not a number",
      [PX_NUM_OVERFLOW] = "out of the range of a double",
      [PX_NUM_NONFINITE] = "not finite",
  };
  const char *end = text;
  enum px_num_status st = px_parse_number(text, out, &end);
  if (st == PX_NUM_OK || st == PX_NUM_UNDERFLOW) return PX_OK;
  if (st == PX_NUM_TRAILING)
    snprintf(why, nwhy, "trailing text '%.40s' after the number", end);
  else
    snprintf(why, nwhy, "%s", reason[st]);
  return PX_EINPUT;
}

static int in_bounds(const cfg_key *k, double v) {
  if (k->lo_open ? !(v > k->lo) : !(v >= k->lo)) return 0;
  if (k->hi_open ? !(v < k->hi) : !(v <= k->hi)) return 0;
  return 1;
}

int cfg_check_number(const char *who, const char *section, const char *key, double v, px_err *err) {
  int i = cfg_key_find(section, key);
  const cfg_key *k = i >= 0 ? &cfg_keys[i] : NULL;
  if (!k || (k->type != CFG_K_NUM && k->type != CFG_K_DEG && k->type != CFG_K_INT))
    return px_errorf(err, PX_EINPUT, "%s: [%s] %s: not a numeric key of the key table", who,
                     section, key);
  double shown = k->type == CFG_K_DEG ? v * 180.0 / M_PI : v;
  if (isfinite(v) && in_bounds(k, shown) && (k->type != CFG_K_INT || shown == floor(shown)))
    return PX_OK;
  char acc[256];
  cfg_key_accepted(k, acc, sizeof acc);
  return px_errorf(err, PX_EINPUT, "%s: [%s] %s: read %.17g; accepted: %s", who, section, key,
                   shown, acc);
}

/* the crane payload's values against the key table's ranges, named by their [payload] keys */
static int check_payload(const char *who, const cfg_ext_load *p, px_err *err) {
  static const char *const keys[] = {"mass_kg", "boom_tip_x_m", "boom_tip_z_m", "cable_length_m",
                                     "damping_Nms_per_rad"};
  const double vals[] = {p->u.crane.mass_kg, p->x_m, p->z_m, p->u.crane.cable_m,
                         p->u.crane.damping_Nms};
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
    int rc = cfg_check_number(who, "payload", keys[i], vals[i], err);
    if (rc != PX_OK) return rc;
  }
  return PX_OK;
}

static const char *load_kind_name(cfg_load_kind kind) {
  return kind == CFG_LOAD_RECOIL_PULSE ? "recoil pulse" : "crane payload ([payload])";
}

int cfg_check_vehicle_shape(const char *who, const cfg_vehicle *v, px_err *err) {
  if (v->nstation != 1)
    return px_errorf(err, PX_EINPUT,
                     "%s: vehicle: read %d stations; accepted: 1 (the [station] section's; no "
                     "engine runs several stations yet)",
                     who, v->nstation);
  if (v->hull.support != CFG_SUPPORT_HINGE_O)
    return px_errorf(err, PX_EINPUT,
                     "%s: vehicle hull: read support kind %d; accepted: %d (the hinge at O)", who,
                     (int)v->hull.support, (int)CFG_SUPPORT_HINGE_O);
  const cfg_station *s = &v->station[0];
  if (s->element != CFG_ELEMENT_TORSION_BAR && s->element != CFG_ELEMENT_HYDROGAS)
    return px_errorf(err, PX_EINPUT,
                     "%s: vehicle station 1: read suspension element kind %d; accepted: %d (the "
                     "torsion bar with damper), %d (the hydro-gas strut)",
                     who, (int)s->element, (int)CFG_ELEMENT_TORSION_BAR, (int)CFG_ELEMENT_HYDROGAS);
  if (v->nload < 0 || v->nload > CFG_LOAD_MAX)
    return px_errorf(err, PX_EINPUT, "%s: vehicle: read %d external loads; accepted: 0 to %d", who,
                     v->nload, CFG_LOAD_MAX);
  int ncrane = 0;
  for (int i = 0; i < v->nload; i++) {
    cfg_load_kind kind = v->load[i].kind;
    if (kind != CFG_LOAD_RECOIL_PULSE && kind != CFG_LOAD_CRANE_PAYLOAD)
      return px_errorf(err, PX_EINPUT,
                       "%s: vehicle load %d: read unknown kind %d; accepted: %d (recoil pulse), "
                       "%d (crane payload)",
                       who, i + 1, (int)kind, (int)CFG_LOAD_RECOIL_PULSE,
                       (int)CFG_LOAD_CRANE_PAYLOAD);
    if (kind == CFG_LOAD_RECOIL_PULSE) {
      int rc = cfg_check_recoil(who, &v->load[i], err);
      if (rc != PX_OK) return rc;
      continue;
    }
    if (++ncrane > 1)
      return px_errorf(err, PX_EINPUT,
                       "%s: vehicle load %d: read a second crane payload; accepted: at most one "
                       "(the [payload] section's)",
                       who, i + 1);
    int rc = check_payload(who, &v->load[i], err);
    if (rc != PX_OK) return rc;
  }
  return PX_OK;
}

/* A recoil pulse's fields against the [recoil] ranges, then rise_s <= duration_s. */
int cfg_check_recoil(const char *who, const cfg_ext_load *l, px_err *err) {
  static const char *const keys[] = {"fire_time_s",  "rise_s",       "duration_s",   "peak_force_N",
                                     "trunnion_x_m", "trunnion_z_m", "elevation_deg"};
  const double vals[] = {l->u.recoil.fire_time_s,
                         l->u.recoil.rise_s,
                         l->u.recoil.duration_s,
                         l->u.recoil.peak_force_N,
                         l->x_m,
                         l->z_m,
                         l->u.recoil.elevation_rad};
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
    int rc = cfg_check_number(who, "recoil", keys[i], vals[i], err);
    if (rc != PX_OK) return rc;
  }
  if (!(l->u.recoil.rise_s <= l->u.recoil.duration_s))
    return px_errorf(err, PX_EINPUT,
                     "%s: [recoil] rise_s: read %.17g; accepted: at most duration_s = %.17g s "
                     "(the pulse rises, then holds its peak until duration_s)",
                     who, l->u.recoil.rise_s, l->u.recoil.duration_s);
  return PX_OK;
}

int cfg_check_recoil_run(const char *who, const cfg_ext_load *l, const cfg_run *run, px_err *err) {
  double t0 = l->u.recoil.fire_time_s, hz = run->output_hz;
  const double corner[3] = {t0, t0 + l->u.recoil.rise_s, t0 + l->u.recoil.duration_s};
  static const char *const name[3] = {"fire_time_s", "fire_time_s + rise_s",
                                      "fire_time_s + duration_s"};
  for (int i = 0; i < 3; i++) {
    double k = corner[i] * hz;
    if (!(fabs(k - round(k)) <= 1e-6))
      return px_errorf(err, PX_EINPUT,
                       "%s: [recoil] %s = %.9g s lies between two output times (run.output_hz "
                       "= %g); accepted: the pulse's corners on the output grid k / output_hz, "
                       "where every engine lands (e.g. %.9g s)",
                       who, name[i], corner[i], hz, floor(k + 0.5) / hz);
  }
  if (!(corner[2] <= run->duration_s * (1 + 1e-12)))
    return px_errorf(err, PX_EINPUT,
                     "%s: [recoil] fire_time_s + duration_s = %.9g s ends after the run's %.17g "
                     "s; accepted: a pulse that ends within [run] duration_s",
                     who, corner[2], run->duration_s);
  return PX_OK;
}

int cfg_check_loads_run(const char *who, const cfg_vehicle *v, const cfg_run *run, px_err *err) {
  for (int i = 0; i < v->nload && i < CFG_LOAD_MAX; i++) {
    if (v->load[i].kind != CFG_LOAD_RECOIL_PULSE) continue;
    int rc = cfg_check_recoil_run(who, &v->load[i], run, err);
    if (rc != PX_OK) return rc;
  }
  return PX_OK;
}

/* the [hydrogas] values against the key table's ranges */
static int check_hydrogas_numbers(const char *who, const cfg_hydrogas *g, px_err *err) {
  static const char *const keys[] = {"piston_area_m2",
                                     "gas_volume_m3",
                                     "charge_pressure_Pa",
                                     "polytropic_index",
                                     "atmospheric_pressure_Pa",
                                     "bleed_damping_Ns_per_m",
                                     "orifice_compression_Ns2_per_m2",
                                     "orifice_rebound_Ns2_per_m2",
                                     "arm_anchor_radius_m",
                                     "arm_anchor_offset_deg",
                                     "hull_anchor_x_m",
                                     "hull_anchor_z_m",
                                     "arm_travel_deg"};
  const double vals[] = {g->A,     g->V0, g->p0,    g->n,  g->patm, g->c_lin,  g->K_comp,
                         g->K_reb, g->r,  g->delta, g->cx, g->cz,   g->phi_max};
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
    int rc = cfg_check_number(who, "hydrogas", keys[i], vals[i], err);
    if (rc != PX_OK) return rc;
  }
  return PX_OK;
}

int cfg_check_vehicle_loads(const char *who, const cfg_vehicle *v, unsigned applies, px_err *err) {
  for (int i = 0; i < v->nload && i < CFG_LOAD_MAX; i++) {
    cfg_load_kind kind = v->load[i].kind;
    if ((unsigned)kind < 32 && (applies & (1u << kind))) continue;
    return px_errorf(err, PX_EINPUT,
                     "%s: vehicle load %d: read a %s; accepted: no external load (%s does not "
                     "apply one yet)",
                     who, i + 1, load_kind_name(kind), who);
  }
  return PX_OK;
}

const cfg_ext_load *cfg_vehicle_payload(const cfg_vehicle *v) {
  for (int i = 0; v && i < v->nload && i < CFG_LOAD_MAX; i++)
    if (v->load[i].kind == CFG_LOAD_CRANE_PAYLOAD) return &v->load[i];
  return NULL;
}

int cfg_check_vehicle(const char *who, const cfg_vehicle *v, px_err *err) {
  return cfg_check_vehicle_applying(who, v, CFG_LOADS_RECOIL, err);
}

int cfg_check_vehicle_applying(const char *who, const cfg_vehicle *v, unsigned applies,
                               px_err *err) {
  int rc = cfg_check_vehicle_shape(who, v, err);
  if (rc == PX_OK) rc = cfg_check_vehicle_loads(who, v, applies, err);
  if (rc != PX_OK) return rc;
  static const char *const keys[] = {"sprung_mass_kg",
                                     "unsprung_mass_kg",
                                     "hinge_to_station_m",
                                     "pitch_inertia_kgm2",
                                     "tire_stiffness_N_per_m",
                                     "torsion_stiffness_Nm_per_rad",
                                     "torsion_damping_Nms_per_rad",
                                     "arm_length_m",
                                     "rebound_angle_deg",
                                     "pivot_drop_m",
                                     "gravity_m_per_s2"};
  const cfg_hull *h = &v->hull;
  const cfg_station *p = &v->station[0];
  const double vals[] = {h->m, p->m1, p->L, h->I, p->kt, p->k, p->ct, p->Lt, p->alpha, p->d, v->g};
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
    rc = cfg_check_number(who, "station", keys[i], vals[i], err);
    if (rc != PX_OK) return rc;
  }
  if (!(h->I > h->m * 0.25 * p->L * p->L))
    return px_errorf(err, PX_EINPUT,
                     "%s: [station] pitch_inertia_kgm2: read %.17g; accepted: > m (L/2)^2 = "
                     "%.17g kg m^2 (the hull needs a positive inertia about its centre of mass)",
                     who, h->I, h->m * 0.25 * p->L * p->L);
  if (p->element == CFG_ELEMENT_HYDROGAS) rc = check_hydrogas_numbers(who, &p->hg, err);
  return rc;
}

int cfg_key_set(const cfg_key *k, const char *text, const char *dir, cfg_config *c, char *why,
                size_t nwhy) {
  char *field = (char *)c + k->off;
  why[0] = '\0';
  switch (k->type) {
  case CFG_K_NUM:
  case CFG_K_DEG: {
    double v;
    if (parse_double(text, &v, why, nwhy)) return PX_EINPUT;
    if (!in_bounds(k, v)) return PX_EINPUT;
    /* same expression as the paper preset had: deg * M_PI / 180 */
    *(double *)field = k->type == CFG_K_DEG ? v * M_PI / 180.0 : v;
    return PX_OK;
  }
  case CFG_K_INT:
  case CFG_K_ULONG: {
    /* core's strict reading (px_parse_decimal): a sign for INT only; past a long (INT) or an
     * unsigned long (ULONG) is what strtol's and strtoul's ERANGE refused */
    int sign = k->type == CFG_K_INT, neg = 0;
    unsigned long long mag = 0, max = sign ? (unsigned long long)LONG_MAX : ULONG_MAX;
    enum px_num_status st = px_parse_decimal(text, sign, &mag, &neg);
    if (st == PX_NUM_OK && !(mag > max + (unsigned long long)neg)) {
      double v = neg ? -(double)mag : (double)mag;
      if (sign && !in_bounds(k, v)) return PX_EINPUT;
      if (sign)
        *(int *)field = (int)v;
      else
        *(unsigned long *)field = (unsigned long)mag;
      return PX_OK;
    }
    if (st == PX_NUM_EMPTY || st == PX_NUM_NONE)
      snprintf(why, nwhy, "%s",
               st == PX_NUM_EMPTY ? "empty value"
               : sign             ? "not a decimal integer"
                                  : "not an unsigned decimal integer");
    else if (!sign)
      snprintf(why, nwhy, "too large");
    return PX_EINPUT;
  }
  case CFG_K_ENUM:
    for (int i = 0; i < k->nnames; i++) {
      if (strcmp(text, k->names[i]) == 0) {
        /* every enum field of cfg_config is an int-sized enum */
        *(int *)field = i;
        return PX_OK;
      }
    }
    if (!text[0]) snprintf(why, nwhy, "empty value");
    return PX_EINPUT;
  case CFG_K_CLASS: {
    char ch = (char)toupper((unsigned char)text[0]);
    if (!text[0] || text[1] || ch < 'A' || ch > 'H') {
      if (!text[0]) snprintf(why, nwhy, "empty value");
      return PX_EINPUT;
    }
    *field = ch;
    return PX_OK;
  }
  case CFG_K_PATH: {
    if (!text[0]) {
      snprintf(why, nwhy, "empty value");
      return PX_EINPUT;
    }
    const size_t cap = sizeof c->terrain.file;
    if (strlen(text) >= cap) {
      snprintf(why, nwhy, "path too long");
      return PX_EINPUT;
    }
    char resolved[sizeof c->terrain.file];
    int n;
    if (text[0] == '/' || !dir || !dir[0] || strcmp(dir, ".") == 0)
      n = snprintf(resolved, sizeof resolved, "%s", text);
    else
      n = snprintf(resolved, sizeof resolved, "%s/%s", dir, text);
    if (n < 0 || (size_t)n >= sizeof resolved) {
      snprintf(why, nwhy, "path too long once joined to the config's folder '%.60s'", dir);
      return PX_EINPUT;
    }
    memcpy(field, resolved, (size_t)n + 1);
    /* the only path key is terrain.file; keep what was written beside it */
    if (k->off == OFF(terrain.file)) snprintf(c->terrain.file_as_read, cap, "%s", text);
    return PX_OK;
  }
  case CFG_K_TEXT:
    if (strlen(text) >= sizeof c->compare.gate) {
      snprintf(why, nwhy, "longer than %zu bytes", sizeof c->compare.gate - 1);
      return PX_EINPUT;
    }
    snprintf(field, sizeof c->compare.gate, "%s", text);
    return PX_OK;
  }
  return PX_EINPUT;
}

/* ---------------------------------------------------------------- formatting values */

static double deg_to_rad(double deg) {
  return deg * M_PI / 180.0; /* cfg_key_set's expression */
}

void cfg_key_format(const cfg_key *k, const cfg_config *c, char *buf, size_t n) {
  const char *field = (const char *)c + k->off;
  switch (k->type) {
  case CFG_K_NUM:
    snprintf(buf, n, "%.17g", *(const double *)field);
    break;
  case CFG_K_DEG: {
    /* the shortest decimal that reads back to exactly these radians, as cfg_key_set reads */
    double rad = *(const double *)field;
    px_shortest rule = {.min_prec = 1, .back = deg_to_rad, .back_to = rad};
    px_fmt_shortest(buf, n, rad * 180.0 / M_PI, &rule);
    break;
  }
  case CFG_K_INT:
    snprintf(buf, n, "%d", *(const int *)field);
    break;
  case CFG_K_ULONG:
    snprintf(buf, n, "%lu", *(const unsigned long *)field);
    break;
  case CFG_K_ENUM: {
    int i = *(const int *)field;
    snprintf(buf, n, "%s", i >= 0 && i < k->nnames ? k->names[i] : "?");
    break;
  }
  case CFG_K_CLASS:
    snprintf(buf, n, "%c", *field);
    break;
  case CFG_K_PATH:
  case CFG_K_TEXT:
    snprintf(buf, n, "%s", field);
    break;
  }
}

/* ---------------------------------------------------------------- suggestions */

int cfg_edit_distance(const char *a, const char *b) {
  size_t na = strlen(a), nb = strlen(b);
  if (na > 254 || nb > 254) return 255;
  unsigned char row[256];
  for (size_t j = 0; j <= nb; j++)
    row[j] = (unsigned char)j;
  for (size_t i = 1; i <= na; i++) {
    unsigned char diag = row[0];
    row[0] = (unsigned char)i;
    for (size_t j = 1; j <= nb; j++) {
      unsigned char up = row[j];
      int best = diag + (tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]));
      if (up + 1 < best) best = up + 1;
      if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
      row[j] = (unsigned char)(best > 255 ? 255 : best);
      diag = up;
    }
  }
  return row[nb];
}
