/* Plausibility of a run that ends in a verdict, from the config alone (docs/hardening.md):
 *
 *   the excitation: a sine road of wavelength lambda at speed v excites f = v / lambda; above
 *   the output grid's Nyquist frequency output_hz / 2 the compared traces alias it, so a
 *   verdict on them says nothing about the motion;
 *   the samples: a verdict needs at least CFG_MIN_VERDICT_ROWS output rows (duration_s *
 *   output_hz + 1): the spectra, the tube and the RMS of a handful of samples are noise.
 */
#include "config.h"

#include <math.h>

int cfg_plausible_verdict(const cfg_config *c, px_err *err) {
  double nyq = 0.5 * c->run.output_hz, rows = floor(c->run.duration_s * c->run.output_hz) + 1.0;
  if (c->terrain.profile == CFG_PROF_SINE) {
    double f = c->terrain.speed_kmh / 3.6 / c->terrain.sine_wavelength_m;
    if (!(f < nyq))
      return px_errorf(err, PX_EINPUT,
                       "%s: terrain.profile = sine at speed_kmh = %g with sine_wavelength_m = "
                       "%g excites %.4g Hz, at or above the output grid's Nyquist frequency "
                       "%.4g Hz (run.output_hz / 2): the compared traces would alias it; "
                       "accepted: speed / wavelength below output_hz / 2 (raise run.output_hz, "
                       "lower speed_kmh or lengthen sine_wavelength_m)",
                       c->name, c->terrain.speed_kmh, c->terrain.sine_wavelength_m, f, nyq);
  }
  if (!(rows >= CFG_MIN_VERDICT_ROWS))
    return px_errorf(err, PX_EINPUT,
                     "%s: run.duration_s = %g at run.output_hz = %g gives %.0f output samples, "
                     "too few for a verdict; accepted: duration_s * output_hz + 1 >= %d",
                     c->name, c->run.duration_s, c->run.output_hz, rows, CFG_MIN_VERDICT_ROWS);
  /* and the compared window [start_s, end_s] of it, as compare refuses it after the run */
  double end = c->compare.end_s > 0 ? fmin(c->compare.end_s, c->run.duration_s) : c->run.duration_s;
  double wrows = end > c->compare.start_s
                     ? floor((end - c->compare.start_s) * c->run.output_hz + 1e-9) + 1.0
                     : 0.0;
  if (!(wrows >= CFG_MIN_VERDICT_ROWS))
    return px_errorf(err, PX_EINPUT,
                     "%s: [compare] start_s = %g s, end_s = %g s on a run of %g s at "
                     "run.output_hz = %g leave %.0f output samples to compare, too few for a "
                     "verdict; accepted: (end - start_s) * output_hz + 1 >= %d (end: end_s, or "
                     "the run's end when end_s is 0)",
                     c->name, c->compare.start_s, c->compare.end_s, c->run.duration_s,
                     c->run.output_hz, wrows, CFG_MIN_VERDICT_ROWS);
  return PX_OK;
}

/* one mass on a spring and a damper: omega, zeta */
static void hop(double m, double k, double c, double *omega, double *zeta) {
  *omega = sqrt(k / m);
  *zeta = c / (2.0 * sqrt(k * m));
}

void cfg_hop_estimate(const cfg_config *c, cfg_hop *h) {
  const cfg_station *s = &c->vehicle.station[0];
  double lt2 = s->Lt * s->Lt, k = s->kt + s->k / lt2, d = s->ct / lt2;
  if (s->element == CFG_ELEMENT_HYDROGAS) { /* the strut's largest over the arm's range */
    double ka, ca;
    cfg_hydrogas_arm_max(&c->vehicle, &ka, &ca);
    k = s->kt + ka / lt2;
    d = ca / lt2;
  }
  hop(s->m1 + c->mbd.arm_inertia_kgm2 / lt2, k, d, &h->omega_ode, &h->zeta_ode);
  h->bound_ode = 2.0 / (h->omega_ode * (h->zeta_ode + sqrt(h->zeta_ode * h->zeta_ode + 1.0)));
  hop(s->m1, k, d, &h->omega, &h->zeta);
  double z = h->zeta, lambda = z > 1.0 ? h->omega * (z + sqrt(z * z - 1.0)) : h->omega;
  h->bound_rk4 = 2.78 / lambda;
  h->h_ode = CFG_HOP_MARGIN * h->bound_ode;
  h->h_rk4 = CFG_HOP_MARGIN * h->bound_rk4;
}
