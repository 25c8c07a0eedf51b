/* Defaults and the built-in presets: Section 5 of the paper. */
#include "ini_internal.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

double cfg_ride_point_x(const cfg_config *c) {
  return c->ride.point_x_m > 0 ? c->ride.point_x_m : c->vehicle.station[0].L;
}

void cfg_defaults(cfg_config *c) {
  memset(c, 0, sizeof *c);
  strcpy(c->dir, ".");
  cfg_vehicle *v = &c->vehicle; /* the paper's: one station on a hinged hull, no load */
  v->hull.support = CFG_SUPPORT_HINGE_O;
  v->hull.m = v->hull.I = NAN;
  v->hull.I_assumed = 0;
  v->g = 9.80665;
  v->nstation = 1;
  v->nload = 0;
  cfg_station *s = &v->station[0];
  s->m1 = s->kt = s->k = s->ct = NAN;
  s->L = s->Lt = s->alpha = s->d = NAN;
  s->tire = CFG_TIRE_BILATERAL;
  s->element = CFG_ELEMENT_TORSION_BAR;
  s->hg = (cfg_hydrogas){.A = 1.9635e-3, /* [hydrogas]: issue 22's unit (paper-hsu) */
                         .V0 = 3.0e-4,
                         .p0 = 2.5e6,
                         .n = 1.4,
                         .patm = 101325.0,
                         .c_lin = 4000.0,
                         .K_comp = 5e4,
                         .K_reb = 1.5e5,
                         .r = 0.25,
                         .delta = 120.0 * M_PI / 180.0,
                         .cx = -0.55,
                         .cz = 0.35,
                         .phi_max = 30.0 * M_PI / 180.0};

  c->run.duration_s = 30.0;
  c->run.output_hz = 1000.0;

  c->analytic.integrator = CFG_INT_ARKODE_ERK;
  c->analytic.rtol = 1e-8;
  c->analytic.atol = 1e-10;
  c->analytic.max_step_s = 1e-3;

  c->mbd.step = CFG_MBD_ADAPTIVE;
  c->mbd.step_s = 1e-4; /* 5e-5 with step = fixed when not given (cfg_load) */
  c->mbd.tol_rad_s2 = 10.0;
  c->mbd.min_step_s = 1e-7;
  c->mbd.stepper = CFG_STEPPER_WORLD;
  c->mbd.quick_iterations = 100;
  c->mbd.quick_sor = 1.3;
  c->mbd.erp = 0.2;
  c->mbd.cfm = 1e-10;
  c->mbd.settle_tol_rad = 1e-10;
  c->mbd.settle_max_s = 30.0;
  c->mbd.arm_inertia_kgm2 = 1e-3;

  cfg_terrain *t = &c->terrain;
  t->profile = CFG_PROF_APG;
  t->speed_kmh = 20.0;
  t->start_m = 0.0;
  t->envelope_m = 0.0;
  t->iso_class = 'C';
  t->seed = 1;
  t->iso_dx_m = 0.05;
  t->iso_n_min_cpm = 0.011;
  t->iso_n_max_cpm = 2.83;
  t->bump_height_m = 0.05;
  t->bump_length_m = 0.5;
  t->bump_at_m = 2.0;
  t->sine_amplitude_m = 0.02;
  t->sine_wavelength_m = 5.0;
  t->step_height_m = 0.05;
  t->step_at_m = 2.0;
  t->step_ramp_m = 0.01;

  c->compare.start_s = 0.0;
  c->compare.end_s = 0.0;
  c->compare.peak_tol_rel = 0.0045;
  c->compare.rms_tol_rel = 0.0033;
  c->compare.tube_abs = 0.0;
  c->compare.tube_rel = 0.02;
  c->compare.tube_shift_s = 0.002;
  c->compare.abs_floor = 1e-9;
  c->compare.welch_segment_s = 4.0;

  c->ride.point_x_m = 0.0;
  c->ride.start_s = 3.0;
  c->ride.limit_w = 6.0;
  c->ride.wk_rms_tol_rel = 0.0033; /* the paper's RMS tolerance; 2.1x margin on paper-knm */
  c->ride.we_rms_tol_rel = 0.0033;
  c->ride.vdv_tol_rel = 0.0033;
  c->ride.mtvv_tol_rel = 0.0033;
  c->ride.absorbed_tol_rel = 0.0066; /* a mean square: twice the RMS tolerance */
  c->ride.shock_tol_rel = 0.0045;    /* a peak: the paper's peak tolerance */
  c->ride.gate_verdict = 1;

  c->mujoco.integrator = CFG_MJ_RK4;
  c->mujoco.step_s = 1e-3;
  c->mujoco.kinks = CFG_MJ_KINKS_SPLIT;
  c->mujoco.arm_inertia_kgm2 = 1e-15;

  /* [payload]: required when the section is given, so NaN until read; the sheave undamped */
  c->payload_keys.kind = CFG_LOAD_CRANE_PAYLOAD;
  c->payload_keys.x_m = c->payload_keys.z_m = NAN;
  c->payload_keys.u.crane.mass_kg = c->payload_keys.u.crane.cable_m = NAN;
  c->payload_keys.u.crane.damping_Nms = 0.0;
}

/* Section 5: m = 2000 kg, m1 = 250 kg, alpha = 42 deg, k = 10.05 "Nm/rad", ct = 1000 N m s/rad,
 * kt = 8000 kN/m, L = 3 m, Lt = 0.35 m, d = 0.25 m; 20 km/h over APG for 30 s. I is not given:
 * I = m L^2/3 (a uniform body about its end) is assumed and said so. The presets are INI text
 * read by the same strict reader as a file, so a preset and a file saying the same thing give
 * the same config. */
#define PAPER_STATION(k)                                                                           \
  PAPER_VEHICLE(k, "30")                                                                           \
  "[terrain]\n"                                                                                    \
  "profile = apg\n"                                                                                \
  "speed_kmh = 20\n"
#define PAPER_VEHICLE(k, dur)                                                                      \
  "[station]\n"                                                                                    \
  "sprung_mass_kg = 2000\n"                                                                        \
  "unsprung_mass_kg = 250\n"                                                                       \
  "# pitch_inertia_kgm2: not in the paper; m L^2/3 is assumed\n"                                   \
  "tire_stiffness_N_per_m = 8000e3\n"                                                              \
  "torsion_stiffness_Nm_per_rad = " k "\n"                                                         \
  "torsion_damping_Nms_per_rad = 1000\n"                                                           \
  "hinge_to_station_m = 3\n"                                                                       \
  "arm_length_m = 0.35\n"                                                                          \
  "rebound_angle_deg = 42\n"                                                                       \
  "pivot_drop_m = 0.25\n"                                                                          \
  "[run]\n"                                                                                        \
  "duration_s = " dur "\n"

/* paper-knm on a flat road at 20 km/h, firing at 2 s (issue 22, section 2): this station's
 * share of a 120 mm gun's recoil brake force (0.6 to 1.0 MN over a 34 to 43 ms stroke for the
 * whole gun: docs/model.md "Weapon recoil"), a 5 ms rise, 40 ms, the trunnion 1.5 m ahead of O
 * and 1.2 m above the body line, the bore level with the hull (elevation 0); 10 s */
#define PAPER_RECOIL                                                                               \
  PAPER_VEHICLE("10.05e3", "10")                                                                   \
  "# the likely reading: kN m/rad\n"                                                               \
  "[terrain]\n"                                                                                    \
  "profile = flat\n"                                                                               \
  "speed_kmh = 20\n"                                                                               \
  "[recoil]\n"                                                                                     \
  "fire_time_s = 2\n"                                                                              \
  "rise_s = 0.005\n"                                                                               \
  "duration_s = 0.040\n"                                                                           \
  "peak_force_N = 2e5\n"                                                                           \
  "trunnion_x_m = 1.5\n"                                                                           \
  "trunnion_z_m = 1.2\n"                                                                           \
  "elevation_deg = 0\n"                                                                            \
  "# the road is flat and the station at rest until the shot: the weightings start at rest,\n"     \
  "# and the ride metrics include the firing (from 3 s they would measure only the filters'\n"     \
  "# ringing after it, a difference of nearly cancelling parts)\n"                                 \
  "[ride]\n"                                                                                       \
  "start_s = 1\n"

/* paper-knm with issue 22's hydro-gas unit in place of the torsion bar (the bar's keys stay,
 * unused): a 50 mm bore (A = pi 0.025^2 = 1.9635e-3 m^2), 0.3 L of gas charged to 2.5 MPa */
#define PAPER_HSU                                                                                  \
  "[station]\n"                                                                                    \
  "suspension = hydrogas\n"                                                                        \
  "[hydrogas]\n"                                                                                   \
  "piston_area_m2 = 1.9635e-3\n"                                                                   \
  "gas_volume_m3 = 3.0e-4\n"                                                                       \
  "charge_pressure_Pa = 2.5e6\n"                                                                   \
  "polytropic_index = 1.4\n"                                                                       \
  "atmospheric_pressure_Pa = 101325\n"                                                             \
  "bleed_damping_Ns_per_m = 4000\n"                                                                \
  "orifice_compression_Ns2_per_m2 = 5e4\n"                                                         \
  "orifice_rebound_Ns2_per_m2 = 1.5e5\n"                                                           \
  "arm_anchor_radius_m = 0.25\n"                                                                   \
  "arm_anchor_offset_deg = 120\n"                                                                  \
  "hull_anchor_x_m = -0.55\n"                                                                      \
  "hull_anchor_z_m = 0.35\n"

static const struct {
  const char *name;
  const char *ini;
} presets[] = {
    {"paper", PAPER_STATION("10.05") "# as printed in the paper: N m/rad\n"},
    {"paper-knm", PAPER_STATION("10.05e3") "# the likely reading: kN m/rad\n"},
    {"paper-recoil", PAPER_RECOIL},
    /* issue 22, section 3: paper-knm with a crane payload on the hull */
    {"paper-payload", PAPER_STATION("10.05e3") "# the likely reading: kN m/rad\n"
                                               "[payload]\n"
                                               "mass_kg = 500\n"
                                               "boom_tip_x_m = 2.0\n"
                                               "boom_tip_z_m = 1.5\n"
                                               "cable_length_m = 2.0\n"
                                               "damping_Nms_per_rad = 50\n"},
    {"paper-hsu", PAPER_STATION("10.05e3") PAPER_HSU},
};

const char *cfg_preset_ini(const char *name) {
  if (!name) return NULL;
  for (size_t i = 0; i < sizeof presets / sizeof presets[0]; i++)
    if (strcmp(presets[i].name, name) == 0) return presets[i].ini;
  return NULL;
}

int cfg_preset(const char *name, cfg_config *c, px_err *err) {
  if (!c) return px_errorf(err, PX_EINPUT, "cfg_preset: no config to fill");
  return cfg_load_preset(name ? name : "", NULL, 0, c, err);
}

const char *const cfg_integrator_names[CFG_INT_COUNT] = {"cvode-bdf", "cvode-adams", "arkode-erk",
                                                         "arkode-dirk", "rk4"};

const char *const cfg_profile_names[CFG_PROF_COUNT] = {
    "apg",     "iso8608",   "csv",     "bump",    "sine",    "step", "flat",
    "krc-1in", "krc-1p5in", "krc-2in", "krc-3in", "krc-4in", "crg"};

void cfg_warn(cfg_config *c, const char *fmt, ...) {
  if (c->nwarnings >= (int)(sizeof c->warnings / sizeof c->warnings[0])) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(c->warnings[c->nwarnings], sizeof c->warnings[0], fmt, ap);
  va_end(ap);
  c->nwarnings++;
}
