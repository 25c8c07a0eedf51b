/* pitchx terrain: the base excitation at the road wheel.
 *
 *   Y(t) = z(start_m + v t),  v = speed_kmh / 3.6
 *
 * Every profile becomes one table of samples (x_i, z_i), x strictly increasing, read by
 * linear interpolation. Both models read the same table through terrain_eval, so they are
 * driven by identical samples. Between two samples Y is linear in t, so the samples' times
 * (terrain_next_kink) are the places an adaptive integrator should stop and restart.
 */
#ifndef PITCHX_TERRAIN_H
#define PITCHX_TERRAIN_H

#include "config.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct terrain {
  size_t n;              /* samples, >= 2 */
  double *x;             /* course position, m, strictly increasing */
  double *z;             /* elevation, m */
  double v;              /* forward speed, m/s, > 0 */
  double start_m;        /* course position at t = 0, m */
  char description[512]; /* what this profile is, for every output that uses it (source,
                            attribution, class and seed, envelope) */
} terrain;

/* Builds the table for cfg, long enough to cover [0, duration_s] (PX_EINPUT with a message
 * naming the file and what was read when a csv profile is malformed or shorter than the
 * run). out is zeroed first and must be released with terrain_free. */
int terrain_build(const cfg_terrain *cfg, double duration_s, terrain *out, px_err *err);

/* Builds from given samples (copied). For tests and for callers with their own tables.
 * PX_EINPUT when n < 2 or x is not strictly increasing or a value is not finite. */
int terrain_from_samples(const double *x, const double *z, size_t n, double speed_m_s,
                         double start_m, terrain *out, px_err *err);

void terrain_free(terrain *tr);

/* z(x) by linear interpolation; held constant beyond the ends. */
double terrain_height(const terrain *tr, double x);

/* Y(t) and dY/dt (the slope of the segment t lies in, right-sided at a sample). Either
 * output pointer may be NULL. hint may be NULL; otherwise it caches the segment index between
 * calls, so that sequential evaluation costs O(1). */
void terrain_eval(const terrain *tr, double t, double *Y, double *Ydot, size_t *hint);

/* Time of the first sample strictly after t (INFINITY when there is none). */
double terrain_next_kink(const terrain *tr, double t, size_t *hint);

/* Moving average of z over base length base_m (the wheel and track enveloping short
 * wavelengths); base_m <= 0 leaves the table as it is. */
int terrain_envelope(terrain *tr, double base_m, px_err *err);

#ifdef __cplusplus
}
#endif
#endif
