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

/* Builds the table for cfg, long enough to cover [0, duration_s], that is course positions
 * [start_m, start_m + v duration_s] (generated profiles extend 1 m + envelope_m beyond both
 * ends), then applies terrain_envelope when cfg->envelope_m > 0 (PX_EINPUT with a message
 * naming the file and what was read when a csv profile is malformed or shorter than the
 * run, or when the built-in apg course is shorter than the run; docs/terrain.md). out is
 * zeroed first and must be released with terrain_free (nothing to release on error). */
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

/* Centred moving average of z over base length base_m (the wheel and track enveloping short
 * wavelengths), exact for the piecewise-linear table, sampled at every x_i and x_i +- base_m/2
 * (terrain/envelope.c); base_m == 0 leaves the table as it is, base_m < 0 or NaN is
 * PX_EINPUT. Appends to description. */
int terrain_envelope(terrain *tr, double base_m, px_err *err);

/* ---------------------------------------------------------------- csv profiles */

/* The csv format (docs/terrain.md): header exactly x_m,z_m, then rows "x,z" of two decimal
 * numbers, x strictly increasing, at least two rows. CRLF accepted, final newline optional,
 * a UTF-8 byte-order mark accepted, spaces and tabs around a field ignored; blank lines,
 * extra columns, hex, NaN and Inf rejected. */
#define TERRAIN_CSV_MAX_LINE 4096                    /* bytes per line, without the newline */
#define TERRAIN_CSV_MAX_BYTES (256ull * 1024 * 1024) /* bytes per file, checked before reading */

/* Parses len bytes of csv text (need not be NUL-terminated). name is the file name used in
 * messages ("FILE:LINE:COLUMN: ..."). On PX_OK *x and *z are malloc'd arrays of *n >= 2
 * samples that the caller frees; on error they are NULL and err says what and where. */
int terrain_parse_csv_buffer(const char *name, const char *data, size_t len, double **x, double **z,
                             size_t *n, px_err *err);

/* The same for a file: refuses directories and files larger than TERRAIN_CSV_MAX_BYTES
 * (by stat, before reading). */
int terrain_read_csv(const char *path, double **x, double **z, size_t *n, px_err *err);

/* ---------------------------------------------------------------- iso 8608 */

/* G_d(n0) of ISO 8608 class cls ('A'..'H', either case), m^3 (16e-6 for A, x4 per class);
 * NAN for any other character. */
double terrain_iso8608_gd0(char cls);

/* Number of sinusoids the iso8608 profile uses over a table of length_m on the band
 * [n_min, n_max] cycles/m: max(1000, ceil((n_max - n_min) length_m)), at most 65536, so that
 * the line spacing dn = (n_max - n_min) / N does not make the profile repeat (period 1/dn)
 * within the run. Component i sits at n_i = n_min + (i + 1/2) dn. */
size_t terrain_iso8608_components(double n_min, double n_max, double length_m);

#ifdef __cplusplus
}
#endif
#endif
