/* Defaults and the built-in presets: Section 5 of the paper. */
#include "config.h"

#include <math.h>
#include <string.h>

void cfg_defaults(cfg_config *c) {
  memset(c, 0, sizeof *c);
  strcpy(c->dir, ".");
  cfg_station *s = &c->station;
  s->m = s->m1 = s->I = s->kt = s->k = s->ct = NAN;
  s->L = s->Lt = s->alpha = s->d = NAN;
  s->I_assumed = 0;
  s->g = 9.80665;
  s->tire = CFG_TIRE_BILATERAL;

  c->run.duration_s = 30.0;
  c->run.output_hz = 1000.0;

  c->analytic.integrator = CFG_INT_CVODE_BDF;
  c->analytic.rtol = 1e-8;
  c->analytic.atol = 1e-10;
  c->analytic.max_step_s = 1e-3;

  c->mbd.step_s = 5e-5;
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
  c->compare.tube_rel = 0.05;
  c->compare.tube_shift_s = 0.002;
  c->compare.abs_floor = 1e-9;
  c->compare.welch_segment_s = 4.0;
}

/* Section 5: m = 2000 kg, m1 = 250 kg, alpha = 42 deg, k = 10.05 "Nm/rad", ct = 1000 N m s/rad,
 * kt = 8000 kN/m, L = 3 m, Lt = 0.35 m, d = 0.25 m; 20 km/h over APG for 30 s. I is not given:
 * I = m L^2/3 (a uniform body about its end) is assumed and said so. */
static void paper_station(cfg_config *c, double k) {
  cfg_station *s = &c->station;
  s->m = 2000.0;
  s->m1 = 250.0;
  s->alpha = 42.0 * M_PI / 180.0;
  s->k = k;
  s->ct = 1000.0;
  s->kt = 8000e3;
  s->L = 3.0;
  s->Lt = 0.35;
  s->d = 0.25;
  s->I = s->m * s->L * s->L / 3.0;
  s->I_assumed = 1;
  c->terrain.profile = CFG_PROF_APG;
  c->terrain.speed_kmh = 20.0;
  c->run.duration_s = 30.0;
}

int cfg_preset(const char *name, cfg_config *c, px_err *err) {
  cfg_defaults(c);
  if (strcmp(name, "paper") == 0) {
    paper_station(c, 10.05);
  } else if (strcmp(name, "paper-knm") == 0) {
    paper_station(c, 10.05e3);
  } else {
    return px_errorf(err, PX_EINPUT,
                     "config '%s': no such preset and not a file (a file path contains '/' or "
                     "ends in '.ini'); accepted presets: paper, paper-knm",
                     name);
  }
  snprintf(c->name, sizeof c->name, "%s", name);
  snprintf(c->source, sizeof c->source, "preset %s", name);
  if (c->station.I_assumed)
    cfg_warn(c, "pitch_inertia_kgm2 not given: assumed I = m L^2/3 = %.6g kg m^2 (uniform body "
                "about its end)", c->station.I);
  if (c->station.k < 1000.0)
    cfg_warn(c, "torsion_stiffness_Nm_per_rad = %.6g as printed in the paper cannot hold the "
                "station up; the likely reading is %.6g N m/rad (preset paper-knm)",
             c->station.k, c->station.k * 1e3);
  return PX_OK;
}
