/* pitchx config: the parameter set and the run settings, read by the strict INI reader. The
 * status codes and the error type are core.h's, included here; the trace is trace.h's.
 *
 * This is the only code the analytic model (analytic/) and the multibody model (mbd/) share,
 * with the terrain samples (terrain/). Everything is SI inside, angles in radians; the config
 * keys a person types carry their unit in the name (rebound_angle_deg is read in degrees and
 * stored here in radians).
 *
 * Symbol table, paper (Section 3, Table 1) -> config key -> field of cfg_config (the vehicle
 * as data: the hull, station[0], and the gravity; docs/config.md, "The vehicle"):
 *   m    sprung mass                        [station] sprung_mass_kg         vehicle.hull.m
 *   I    sprung pitch inertia about hinge O [station] pitch_inertia_kgm2     vehicle.hull.I
 *   m1   unsprung mass (point, wheel centre)[station] unsprung_mass_kg       vehicle.station[0].m1
 *   kt   tyre vertical stiffness            [station] tire_stiffness_N_per_m vehicle.station[0].kt
 *   k    torsion bar stiffness              [station] torsion_stiffness_Nm_per_rad  ...station[0].k
 *   ct   torsion bar viscous damping        [station] torsion_damping_Nms_per_rad   ...station[0].ct
 *   L    hinge O to arm pivot, along body   [station] hinge_to_station_m     vehicle.station[0].L
 *   Lt   road arm length                    [station] arm_length_m           vehicle.station[0].Lt
 *   alpha rebound angle from vertical       [station] rebound_angle_deg      ...station[0].alpha
 *   d    arm pivot drop below the body line [station] pivot_drop_m           vehicle.station[0].d
 *   g    gravity                            [station] gravity_m_per_s2       vehicle.g
 *        tyre contact law                   [station] tire_contact           ...station[0].tire
 */
#ifndef PITCHX_CONFIG_H
#define PITCHX_CONFIG_H

#include "core.h"

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- parameter set */

typedef enum cfg_tire {
  CFG_TIRE_BILATERAL = 0, /* the paper's linear spring: it can pull the wheel down */
  CFG_TIRE_UNILATERAL = 1 /* the tyre only pushes; lift-off located as events */
} cfg_tire;

/* The vehicle (docs/config.md, "The vehicle"): a hull, its stations, and the external loads on
 * it. Today's config describes the paper's one station and its hull: the [station] section
 * fills hull and station[0] (nstation = 1, nload = 0), and cfg_check_vehicle refuses any
 * other shape, so an engine that needs one station can rely on it. The enums hold one kind
 * each today; each is where a new kind is added (a free hull, a hydro-gas strut). */

typedef enum cfg_support {
  CFG_SUPPORT_HINGE_O = 0 /* the paper's: the hull pitches about a hinge fixed at O */
} cfg_support;

typedef struct cfg_hull {
  cfg_support support; /* how the hull is held (default CFG_SUPPORT_HINGE_O) */
  double m;            /* sprung mass, kg, > 0; its centre of mass is at L/2 of station[0] in
                          the paper's model (the uniform hull from O to the station) */
  double I;            /* sprung pitch inertia about the hinge O, kg m^2, > m (L/2)^2 */
  int I_assumed;       /* 1 when pitch_inertia_kgm2 was omitted and I = m L^2 / 3 was assumed */
} cfg_hull;

typedef enum cfg_element {
  CFG_ELEMENT_TORSION_BAR = 0, /* torsion bar with a viscous damper: T = -(k phi + ct phi') */
  CFG_ELEMENT_HYDROGAS = 1     /* hydro-gas strut between a hull and an arm anchor (issue 22) */
} cfg_element;

/* The hydro-gas suspension unit ([hydrogas], docs/config.md; the law in vehicle/vehicle.h, the
 * geometry in docs/model.md, "The hydro-gas strut"): a polytropic gas spring with an orifice
 * and bleed damper, as a strut between the arm anchor R = P + r (sin(alpha + phi + delta),
 * -cos(alpha + phi + delta)) and the hull anchor C = P + (cx, cz), both in the hull frame. */
typedef struct cfg_hydrogas {
  double A;       /* piston area, m^2, > 0 */
  double V0;      /* gas volume at full rebound (phi = 0), m^3, > 0 */
  double p0;      /* gas charge pressure at V0, absolute, Pa, > 0 */
  double n;       /* polytropic index, in [1, 2] */
  double patm;    /* atmospheric pressure, Pa, >= 0 */
  double c_lin;   /* linear bleed damping, N s/m, >= 0 */
  double K_comp;  /* quadratic orifice coefficient in compression (l' < 0), N s^2/m^2, >= 0 */
  double K_reb;   /* and in rebound (l' >= 0), N s^2/m^2, >= 0 */
  double r;       /* arm anchor radius from the pivot, m, > 0 */
  double delta;   /* arm anchor angle ahead of the arm, rad */
  double cx, cz;  /* hull anchor from the pivot, C - P, in the hull frame, m */
  double phi_max; /* the arm's range 0 <= phi <= phi_max the load-time checks cover, rad */
} cfg_hydrogas;

typedef struct cfg_station {
  /* position on the hull */
  double L; /* hinge O to the arm pivot along the body, m, > 0 */
  double d; /* arm pivot drop below the body line, m, >= 0 */
  /* arm */
  double Lt;    /* road arm length, m, > 0 */
  double alpha; /* rebound angle of the arm from the vertical, rad, in (0, pi/2) */
  /* wheel */
  double m1; /* unsprung mass at the wheel centre, kg, > 0 */
  /* tyre */
  double kt;     /* tyre vertical stiffness, N/m, > 0 */
  cfg_tire tire; /* tyre contact law (default bilateral) */
  /* suspension element between hull and arm */
  cfg_element element; /* its kind ([station] suspension; default CFG_ELEMENT_TORSION_BAR) */
  double k;            /* torsion bar stiffness, N m/rad, > 0 (read, unused by a strut) */
  double ct;           /* torsion bar damping, N m s/rad, >= 0 (read, unused by a strut) */
  cfg_hydrogas hg;     /* element = CFG_ELEMENT_HYDROGAS: the strut ([hydrogas]) */
} cfg_station;

/* An external load on the hull. The fields are the ones each kind needs. A recoil pulse
 * ([recoil], docs/config.md) is applied by every engine; a crane payload is read from
 * [payload] (at most one), its values checked by cfg_check_vehicle_shape, and each engine
 * refuses the kinds it does not apply (cfg_check_vehicle_loads) before any work. */
typedef enum cfg_load_kind {
  CFG_LOAD_RECOIL_PULSE = 1, /* a gun's recoil: a force pulse along the bore */
  CFG_LOAD_CRANE_PAYLOAD = 2 /* a crane's payload: a mass hung from a point of the hull */
} cfg_load_kind;

typedef struct cfg_ext_load {
  cfg_load_kind kind;
  double x_m; /* where it acts along the hull from the hinge O, m (recoil: the trunnion) */
  double z_m; /* and its height above the body line, m */
  union {
    /* [recoil] (docs/config.md, docs/model.md "Weapon recoil"); the pulse F_R(t) is
       vehicle_recoil_force: 0 before fire_time_s, a linear rise to peak_force_N over rise_s,
       held to fire_time_s + duration_s, then 0; it acts at (x_m, z_m) along the bore,
       rearward: F = -F_R (cos(elevation + theta), sin(elevation + theta)) in the world */
    struct {
      double fire_time_s;   /* the shot, s from the run's t = 0 (after settlement), >= 0 */
      double rise_s;        /* the linear rise to the peak, s, in (0, duration_s] */
      double duration_s;    /* from the shot to the drop to 0, s, > 0 */
      double peak_force_N;  /* the recoil brake's force at its peak, N, > 0 */
      double elevation_rad; /* the bore's elevation above the hull's x axis, rad */
    } recoil;
    struct {              /* [payload]: a point mass on a rigid cable from the boom tip B
                               = (x_m, z_m) in the hull frame, hanging at B + l (sin psi,
                               -cos psi) with psi the cable's absolute angle from the downward
                               vertical (docs/model.md, "The crane payload") */
      double mass_kg;     /* m_p, the payload's mass, kg */
      double cable_m;     /* l, the cable's length from B to the payload, m */
      double damping_Nms; /* c_psi, the sheave's viscous damping, N m s/rad: a torque
                               -c_psi (psi' - theta') on the cable, its reaction on the hull */
    } crane;
  } u;
} cfg_ext_load;

#define CFG_STATION_MAX 8 /* stations a cfg_vehicle can hold */
#define CFG_LOAD_MAX 4    /* external loads a cfg_vehicle can hold */

typedef struct cfg_vehicle {
  cfg_hull hull;
  double g;     /* gravity acting on the vehicle, m/s^2, > 0 (default 9.80665) */
  int nstation; /* stations in use, station[0..nstation); 1 (the paper's) */
  cfg_station station[CFG_STATION_MAX];
  int nload; /* external loads, load[0..nload); 0, or 1 with a [recoil] section */
  cfg_ext_load load[CFG_LOAD_MAX];
} cfg_vehicle;

/* hydrogas.c: the strut as cfg_load checks it, from its own small geometry (the engines have
 * their own): over the arm's range 0 <= phi <= phi_max, the strut's length l(phi) = |R - C|,
 * its shortest, the gas volume V = V0 - A (l0 - l) at its smallest, and the static point as the
 * first phi where the gas holds the wheel load's moment about the pivot, m g (L/2) Lt sin(beta)
 * / (L + Lt sin(beta)) with beta = alpha + phi (the hinged hull at theta = 0; docs/config.md,
 * "[hydrogas]"). */
typedef struct cfg_hg_scan {
  double l0;           /* strut length at phi = 0, m */
  double l_min;        /* shortest over the range, m, at phi_l_min */
  double phi_l_min;    /* rad */
  double V_min;        /* smallest gas volume over the range, m^3 (V0 - A (l0 - l_min)) */
  double x_max;        /* the compression at the end of the range, l0 - l(phi_max), m */
  double phi_static;   /* the static point (NaN when the gas cannot hold the load in range) */
  double x_static;     /* its compression, m (NaN likewise) */
  double M_end, M_req; /* at phi_max: the gas's moment about the pivot and the load's, N m */
} cfg_hg_scan;
void cfg_hydrogas_scan(const cfg_vehicle *v, cfg_hg_scan *out);
/* The strut's largest stiffness on the arm, |d(F_gas dl/dphi)/dphi| (N m/rad), and linear
 * damping c_lin (dl/dphi)^2 (N m s/rad) over the arm's range: cfg_hop_estimate's k and ct for a
 * strut. */
void cfg_hydrogas_arm_max(const cfg_vehicle *v, double *k, double *c);
/* The strut's length at phi from the [hydrogas] geometry, m. */
double cfg_hydrogas_length(const cfg_hydrogas *hg, double alpha, double phi);

/* ---------------------------------------------------------------- run settings */

typedef struct cfg_run {
  double duration_s; /* simulated time after settlement, s, > 0 (default 30) */
  double distance_m; /* course length the run covers, m, >= 0: given instead of duration_s
                        (duration_s = distance_m / v), or derived from it (v duration_s); 0 as
                        given means the whole measured course from start_m */
  int whole_course;  /* 1 when neither was given (or distance_m = 0 was): a measured course
                        runs from start_m to its end once, a generated profile duration_s
                        (terrain_resolve_run sets both fields) */
  double output_hz;  /* output grid rate, Hz, > 0 (default 1000); t_k = k / output_hz */
} cfg_run;

typedef enum cfg_integrator {
  CFG_INT_CVODE_BDF = 0,
  CFG_INT_CVODE_ADAMS,
  CFG_INT_ARKODE_ERK,
  CFG_INT_ARKODE_DIRK,
  CFG_INT_RK4,
  CFG_INT_COUNT
} cfg_integrator;

/* Names as typed in the config: "cvode-bdf", "cvode-adams", "arkode-erk", "arkode-dirk",
 * "rk4". Indexed by cfg_integrator. */
extern const char *const cfg_integrator_names[CFG_INT_COUNT];

typedef struct cfg_analytic {
  cfg_integrator integrator; /* default arkode-erk (docs/performance.md) */
  double rtol;               /* relative tolerance, in (0, 1) (default 1e-8) */
  double atol;               /* absolute tolerance, > 0 (default 1e-10) */
  double max_step_s;         /* max step of the adaptive methods, the step of rk4, s, > 0
                                (default 1e-3) */
} cfg_analytic;

typedef enum cfg_stepper {
  CFG_STEPPER_WORLD = 0, /* dWorldStep, the direct (accurate) solver */
  CFG_STEPPER_QUICK = 1  /* dWorldQuickStep, iterative */
} cfg_stepper;

typedef enum cfg_mbd_step {
  CFG_MBD_ADAPTIVE = 0, /* the step follows a local error estimate against tol_rad_s2 */
  CFG_MBD_FIXED = 1     /* every step is step_s */
} cfg_mbd_step;

typedef struct cfg_mbd {
  cfg_mbd_step step;       /* default adaptive */
  double step_s;           /* fixed: the engine step, s, > 0, dividing 1/output_hz; adaptive:
                              the largest step */
  double tol_rad_s2;       /* adaptive: local error per unit time of the hinge rates, rad/s^2 */
  double min_step_s;       /* adaptive: the smallest step, s (a step there is accepted as is) */
  cfg_stepper stepper;     /* default world */
  int quick_iterations;    /* dWorldQuickStep iterations, >= 1 */
  double quick_sor;        /* dWorldQuickStep over-relaxation, in (0, 2) */
  double erp;              /* error reduction parameter, in [0, 1] */
  double cfm;              /* constraint force mixing, >= 0 */
  double settle_tol_rad;   /* settle stops when |dtheta|,|dphi| per step scaled, rad, > 0 */
  double settle_max_s;     /* settle gives up after this much relaxation time, s, > 0 */
  double arm_inertia_kgm2; /* small rotary inertia given to the arm+wheel body about its own
                              centre of mass (the analytic model has a point mass), kg m^2, > 0 */
} cfg_mbd;

typedef enum cfg_profile {
  CFG_PROF_APG = 0, /* built-in stand-in for the unpublished APG course */
  CFG_PROF_ISO8608,
  CFG_PROF_CSV,
  CFG_PROF_BUMP,
  CFG_PROF_SINE,
  CFG_PROF_STEP,
  CFG_PROF_FLAT,
  CFG_PROF_KRC_1IN, /* the five KRC ride courses, built in (terrain/krc_data.c) */
  CFG_PROF_KRC_1P5IN,
  CFG_PROF_KRC_2IN,
  CFG_PROF_KRC_3IN,
  CFG_PROF_KRC_4IN,
  CFG_PROF_CRG, /* one longitudinal line of an OpenCRG file (terrain/crg*.c) */
  CFG_PROF_COUNT
} cfg_profile;

/* "apg", "iso8608", "csv", "bump", "sine", "step", "flat", "krc-1in", "krc-1p5in", "krc-2in",
 * "krc-3in", "krc-4in", "crg". Indexed by cfg_profile. */
extern const char *const cfg_profile_names[CFG_PROF_COUNT];

typedef struct cfg_terrain {
  cfg_profile profile; /* default apg */
  double speed_kmh;    /* forward speed, km/h, > 0 (default 20) */
  double start_m;      /* course position at t = 0, m (default 0) */
  double envelope_m;   /* moving-average base length, m, >= 0 (default 0: point contact) */
  /* csv */
  char file[4096];         /* profile = csv or crg: path as resolved (relative to the config's
                              folder when it was relative); header x_m,z_m */
  char file_as_read[4096]; /* the path exactly as written in the config */
  double v_m;              /* profile = crg: lateral position of the longitudinal line, m
                              (default 0: the reference line) */
  /* iso8608: sum of sinusoids, amplitudes sqrt(2 G_d(n) dn) */
  char iso_class;       /* 'A'..'H' (default 'C') */
  unsigned long seed;   /* random seed (default 1) */
  double iso_dx_m;      /* sample spacing of the generated profile, m (default 0.05) */
  double iso_n_min_cpm; /* lowest spatial frequency, cycles/m (default 0.011) */
  double iso_n_max_cpm; /* highest spatial frequency, cycles/m (default 2.83) */
  /* bump: a (1 - cos) bump */
  double bump_height_m; /* default 0.05 */
  double bump_length_m; /* default 0.5 */
  double bump_at_m;     /* course position where the bump starts, m (default 2) */
  /* sine */
  double sine_amplitude_m;  /* default 0.02 */
  double sine_wavelength_m; /* default 5 */
  /* step: a ramp of step_ramp_m so that the profile stays continuous */
  double step_height_m; /* default 0.05 */
  double step_at_m;     /* default 2 */
  double step_ramp_m;   /* > 0, default 0.01 */
} cfg_terrain;

typedef struct cfg_compare {
  double start_s;         /* comparison window start, s (default 0) */
  double end_s;           /* window end, s; <= 0 means the end of the common window */
  double peak_tol_rel;    /* relative tolerance on peak |theta_ddot| (default 0.0045) */
  double rms_tol_rel;     /* relative tolerance on RMS theta_ddot (default 0.0033) */
  double tube_abs;        /* tube half-width, absolute part, channel unit (default 0: 5 % of
                             the reference's standard deviation) */
  double tube_rel;        /* tube half-width, part relative to |reference| (default 0.02) */
  double tube_shift_s;    /* tube half-width in time, s (default 0.002) */
  double abs_floor;       /* absolute floor below which differences are noise (default 1e-9) */
  double welch_segment_s; /* Welch segment length, s (default 4) */
  char gate[512];         /* extra gates "CHANNEL:CRITERION=TOL, ..." (docs/compare.md) */
} cfg_compare;

/* [ride]: ISO 2631-1 metrics and absorbed power at the crew point (docs/ride.md). Each
 * *_tol_rel gates the relative difference |ode - analytic| / |analytic| of one metric; 0 leaves
 * that metric reported but not gated. */
typedef struct cfg_ride {
  double point_x_m;        /* crew point along the hull from the hinge, m; 0: the station, L */
  double start_s;          /* metrics over t >= start_s, s (default RIDE_DEFAULT_START_S, 3) */
  double limit_w;          /* absorbed-power ride limit, W (default 6) */
  double wk_rms_tol_rel;   /* Wk RMS of a_z (default 0.0033; defaults in docs/ride.md) */
  double we_rms_tol_rel;   /* We RMS of theta_ddot */
  double vdv_tol_rel;      /* Wk VDV of a_z */
  double mtvv_tol_rel;     /* Wk MTVV of a_z */
  double absorbed_tol_rel; /* absorbed power */
  double shock_tol_rel;    /* legacy NRMM shock peak */
  int gate_verdict;        /* 1: the two models must give the same 6 W and 2.5 g verdicts */
} cfg_ride;

/* [mujoco]: the station in MuJoCo (mujoco/, docs/mujoco.md). */
typedef enum cfg_mj_integrator {
  CFG_MJ_RK4 = 0,     /* mjINT_RK4, classical 4th-order Runge-Kutta */
  CFG_MJ_EULER = 1,   /* mjINT_EULER, semi-implicit Euler */
  CFG_MJ_IMPLICIT = 2 /* mjINT_IMPLICIT, implicit in velocity */
} cfg_mj_integrator;

/* How the MuJoCo run meets the terrain's kinks (Y(t) is piecewise linear). */
typedef enum cfg_mj_kinks {
  CFG_MJ_KINKS_SPLIT = 0,   /* no engine step straddles a kink: the step is split at it */
  CFG_MJ_KINKS_STRADDLE = 1 /* the plain fixed step across them (before 2026-12-22) */
} cfg_mj_kinks;

typedef struct cfg_mujoco {
  cfg_mj_integrator integrator; /* default rk4 */
  cfg_mj_kinks kinks;           /* default split */
  double step_s;                /* fixed engine step, s, > 0; must divide 1/output_hz */
  double arm_inertia_kgm2;      /* rotary inertia of the arm+wheel body about the wheel centre,
                                   kg m^2, >= 1e-15 (MuJoCo's mjMINVAL; the paper's point mass
                                   is 0) */
} cfg_mujoco;

/* "rk4", "euler", "implicit". Indexed by cfg_mj_integrator. */
extern const char *const cfg_mj_integrator_names[3];

/* Slots in cfg_config.given: at least the number of config keys. */
#define CFG_MAX_KEYS 128

/* The whole resolved configuration. */
typedef struct cfg_config {
  char name[256];      /* preset name, or the file's base name without ".ini" */
  char source[4096];   /* "preset paper", or the path of the INI file as given */
  char dir[4096];      /* folder relative paths are resolved against ("." for presets) */
  cfg_vehicle vehicle; /* [station]: the hull and station[0] */
  cfg_run run;
  cfg_analytic analytic;
  cfg_mbd mbd;
  cfg_terrain terrain;
  cfg_compare compare;
  cfg_ride ride;
  cfg_mujoco mujoco;
  cfg_ext_load recoil_section; /* [recoil] as read (kind CFG_LOAD_RECOIL_PULSE): cfg_load appends
                                  it to vehicle.load when the config has a [recoil] section */
  cfg_ext_load payload_keys;   /* [payload] as read (the key table's fields): when the section is
                                  given, cfg_load appends it to vehicle.load as a crane payload */
  int nwarnings;
  char warnings[16][512]; /* notes every output repeats (assumed inertia, printed k, ...) */
  unsigned char given[CFG_MAX_KEYS]; /* per key of the key table (cfg_visit order): 1 when the
                                        source or a --set gave it, 0 for a default */
  int given_at[CFG_MAX_KEYS]; /* where: the file's line (> 0), -N for --set #N, 0 a default */
} cfg_config;

/* Where [section] key of c was given, for a message that engines write after cfg_load: "FILE:LINE"
 * (the source, "preset NAME" for a preset, and the line), "--set #N", or the source alone for a
 * default. Into buf of n bytes; returns buf. */
char *cfg_key_where(const cfg_config *c, const char *section, const char *key, char *buf, size_t n);

/* Fills every field with its documented default; station fields that are required are
 * set to NaN so that validation can tell they were never given. */
void cfg_defaults(cfg_config *c);

/* The [ride] point along the hull from the hinge, m: point_x_m when given (> 0), else the
 * station, L. The one place that rule is written. */
double cfg_ride_point_x(const cfg_config *c);

/* The key table's range of a numeric key, the one source of truth for it: PX_OK when v (in the
 * unit the struct stores: radians for a _deg key) is finite and within [section] key's bounds,
 * else PX_EINPUT with "who: [section] key: read V; accepted: WHAT" in err, V and WHAT in the
 * key's own unit, WHAT as cfg_load says it. For an engine that checks a cfg_config filled by
 * hand (cfg_load checks each value as it reads it). An unknown or non-numeric key is PX_EINPUT. */
int cfg_check_number(const char *who, const char *section, const char *key, double v, px_err *err);

/* The shape of the vehicle today's engines can run: one station (nstation = 1), the hull on
 * its hinge at O, a torsion bar with damper, external loads of known kinds with their values
 * within their keys' ranges (a recoil pulse against [recoil], cfg_check_recoil; at most one
 * crane payload against [payload]; each engine checks the tyre law it knows, and the loads it
 * applies: cfg_check_vehicle_loads). Anything else is PX_EINPUT with one line "who: vehicle
 * ...: read ...; accepted: ..." (or "who: [SECTION] KEY: read V; accepted: ..."): a count of
 * stations other than 1 is refused here rather than station 0 used alone; a load of an unknown
 * kind is refused as unknown. */
int cfg_check_vehicle_shape(const char *who, const cfg_vehicle *v, px_err *err);

/* A recoil pulse (kind CFG_LOAD_RECOIL_PULSE) against the [recoil] key ranges (messages "who:
 * [recoil] KEY: read V; accepted: ..."), then rise_s <= duration_s. PX_OK or PX_EINPUT. */
int cfg_check_recoil(const char *who, const cfg_ext_load *l, px_err *err);

/* The pulse's corners (fire_time_s, + rise_s, + duration_s) must lie on the output grid
 * t_k = k / output_hz (within 1e-9 of an output interval), so that every engine lands on them
 * (docs/model.md, "Weapon recoil: the corners"); and the pulse must end within the run
 * (fire_time_s + duration_s <= duration_s). PX_OK, or PX_EINPUT naming the [recoil] key. Every
 * engine calls it on each recoil load of the config it runs. */
int cfg_check_recoil_run(const char *who, const cfg_ext_load *l, const cfg_run *run, px_err *err);

/* cfg_check_recoil_run on every recoil load of v, for the run the engine is given. */
int cfg_check_loads_run(const char *who, const cfg_vehicle *v, const cfg_run *run, px_err *err);

/* The loads an engine applies, as a mask of (1u << kind) bits: CFG_LOADS_NONE, CFG_LOADS_RECOIL
 * (every engine today), CFG_LOADS_CRANE for an engine that has the crane payload's pendulum. */
#define CFG_LOADS_NONE 0u
#define CFG_LOADS_RECOIL (1u << CFG_LOAD_RECOIL_PULSE)
#define CFG_LOADS_CRANE (1u << CFG_LOAD_CRANE_PAYLOAD)

/* PX_OK when every load of v is of a kind in `applies`; else PX_EINPUT with one line "who:
 * vehicle load K: read a crane payload ([payload]); accepted: ... (who does not apply one
 * yet)". Each engine calls it before any work, so that no engine runs a config without a load
 * the config gives. */
int cfg_check_vehicle_loads(const char *who, const cfg_vehicle *v, unsigned applies, px_err *err);

/* The vehicle's crane payload (its load of kind CFG_LOAD_CRANE_PAYLOAD), or NULL when it has
 * none: the one place that finds it. */
const cfg_ext_load *cfg_vehicle_payload(const cfg_vehicle *v);

/* cfg_check_vehicle_shape, cfg_check_vehicle_loads(CFG_LOADS_RECOIL) (the ODE and MuJoCo
 * engines apply no crane payload yet), then every [station] value an engine reads (hull m and I, station
 * m1, L, kt, k, ct, Lt, alpha, d, and g) against the key table's range (cfg_check_number,
 * messages "who: [station] KEY: read V; accepted: ..."), then the one bound that joins two
 * keys: the hull's inertia about its centre of mass must be positive, I > m (L/2)^2. For an
 * engine that checks a cfg_config filled by hand; the first value out of range is PX_EINPUT. */
int cfg_check_vehicle(const char *who, const cfg_vehicle *v, px_err *err);
/* cfg_check_vehicle for an engine that applies the loads of the mask `applies`
 * (cfg_check_vehicle_loads): the ODE station builder, which has the crane payload's body. */
int cfg_check_vehicle_applying(const char *who, const cfg_vehicle *v, unsigned applies,
                               px_err *err);

/* The number of [mbd] step_s steps in one output interval 1/output_hz when that is a whole
 * number, within 1e-9 relative; 0 when it is not (or either value is not positive and finite).
 * The rule cfg_load enforces and the ODE engine steps by. */
long cfg_steps_per_output(double output_hz, double step_s);

/* Section 5 of the paper: "paper" (k = 10.05 N m/rad as printed) or "paper-knm"
 * (k = 10.05e3 N m/rad); "paper-payload", paper-knm with issue 22's crane payload. Returns PX_EINPUT for an unknown name. Validated, like cfg_load. */
int cfg_preset(const char *name, cfg_config *c, px_err *err);

/* Loads CONFIG as the CLI takes it: a preset name, or an INI file when the argument contains
 * '/' or ends in ".ini". Then applies each of the nsets "section.key=value" overrides in
 * order, then validates (required keys, ranges, the parallel-axis bound on I) and derives
 * defaults (I = m L^2/3). On error fills err with one line naming file, line, key, what was
 * read and what is accepted, and returns PX_EINPUT. */
int cfg_load(const char *arg, const char *const *sets, int nsets, cfg_config *c, px_err *err);

/* plausible.c: what a run that ends in a verdict (run, paper, study) needs beyond the ranges:
 * excitation below the output Nyquist frequency, at least CFG_MIN_VERDICT_ROWS output rows.
 * PX_EINPUT with the figures and what is accepted. */
#define CFG_MIN_VERDICT_ROWS 64
int cfg_plausible_verdict(const cfg_config *c, px_err *err);

/* plausible.c: the fixed steps against the station's fastest motion, from the config alone
 * (docs/config.md, "Steps the station can run at"). The wheel hop as one mass on two springs
 * and a damper: m_e = m1 (the analytic model's point mass; ODE adds the arm body's J / Lt^2,
 * J = [mbd] arm_inertia_kgm2), k_e = kt + k / Lt^2, c_e = ct / Lt^2 (a hydro-gas strut: cfg_hydrogas_arm_max for k, ct), omega = sqrt(k_e / m_e),
 * zeta = c_e / (2 sqrt(k_e m_e)): an upper bound on the hop's rate (the arm's angle only
 * lowers the tyre's share). The largest step each fixed-step integrator is stable at on it:
 * ODE's semi-implicit Euler (the tyre and the bar are explicit forces)
 * 2 / (omega (zeta + sqrt(zeta^2 + 1))); the analytic model's rk4 2.78 / |lambda|, |lambda| =
 * omega (zeta + sqrt(zeta^2 - 1)) when zeta > 1, else omega. cfg_load refuses [mbd] step_s
 * (and [analytic] max_step_s with integrator = rk4) at or above CFG_HOP_MARGIN of its bound:
 * the estimate leaves the hull's coupling out, and a 0.01 m arm ran away in ODE at 0.96 of it. */
#define CFG_HOP_MARGIN 0.8
typedef struct cfg_hop {
  double omega_ode, zeta_ode, bound_ode, h_ode; /* rad/s, 1, s (stability bound), s (accepted) */
  double omega, zeta, bound_rk4, h_rk4;         /* the point mass's, for the analytic model */
} cfg_hop;
void cfg_hop_estimate(const cfg_config *c, cfg_hop *h);

/* As cfg_load for an INI text held in memory (data[0..len), no NUL needed): name stands for
 * the file in messages, gives c->name (its base name without ".ini") and the folder that
 * relative paths resolve against. The same strict reader and limits as for a file. */
int cfg_load_buffer(const char *name, const char *data, size_t len, const char *const *sets,
                    int nsets, cfg_config *c, px_err *err);

/* Reader limits (docs/config.md): a line holds at most CFG_LINE_MAX bytes without its line
 * end; a file at most CFG_FILE_MAX bytes. */
#define CFG_LINE_MAX 4096
#define CFG_FILE_MAX (1024 * 1024)

/* ---------------------------------------------------------------- the INI reader */

/* The strict tokenizer behind cfg_load, public so that other pitchx INI files (sweep files)
 * are read with the same rules, limits and messages. Called for each "[section]" header and
 * each "key = value" line, with value already stripped of a trailing " #" / " ;" comment and
 * trimmed. Returning nonzero stops the read with that status (err filled by the callback). */
typedef struct cfg_ini_handler {
  int (*section)(void *user, const char *name, int line, int col, px_err *err);
  int (*pair)(void *user, const char *key, const char *value, int line, px_err *err);
  void *user;
} cfg_ini_handler;

/* Tokenizes data[0..len) (name used in messages). Rejects NUL and other control bytes, lines
 * over CFG_LINE_MAX, lines without '=', unterminated or empty section headers, empty keys and
 * names over 128 bytes. *npairs counts the key lines seen. PX_OK or PX_EINPUT (or a
 * handler's status). */
int cfg_ini_parse(const char *name, const char *data, size_t len, const cfg_ini_handler *h,
                  int *npairs, px_err *err);

/* Reads a whole file of at most CFG_FILE_MAX bytes into *out (malloc'd, caller frees; not
 * NUL-terminated) with the config reader's messages; a larger regular file is refused by its
 * size before a byte is read. PX_OK, PX_EINPUT or PX_ERUN (no memory). */
int cfg_ini_read_file(const char *path, char **out, size_t *len, px_err *err);

/* Levenshtein edit distance (bytes, case-insensitive), capped at 255: for did-you-mean. */
int cfg_edit_distance(const char *a, const char *b);

/* Adds a warning line to c->warnings (dropped silently past 16). */
void cfg_warn(cfg_config *c, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Visits every key of the resolved config in table order: section, key, the value as text
 * (numbers %.17g, angles in the key's unit), and whether the value is a default that the
 * source did not set. For reports ("the config as resolved"). */
typedef void (*cfg_visit_fn)(void *user, const char *section, const char *key, const char *value,
                             int is_default);
void cfg_visit(const cfg_config *c, cfg_visit_fn fn, void *user);
/* 1 when the key's value is a number (its cfg_visit text reads back with strtod), 0 for
 * names, paths, text and unknown keys: for writers that type what cfg_visit lists. */
int cfg_key_is_number(const char *section, const char *key);
/* The key table's default of a key as text, in the key's unit (what docs/config.md's default
 * column and the messages say): "" when the key is required or its default is derived (I = m
 * L^2/3) or empty (terrain.file, compare.gate); NULL for an unknown key. cfg_defaults must
 * give the same value (tests/config/test_keytable.c). */
const char *cfg_key_default(const char *section, const char *key);

#ifdef __cplusplus
}
#endif
#endif
