/* Private to terrain/: the built-in course and shared helpers. */
#ifndef PITCHX_TERRAIN_INTERNAL_H
#define PITCHX_TERRAIN_INTERNAL_H

#include "terrain.h"

/* Largest table a generated profile may have (about 0.5 GB of samples). */
#define TERRAIN_MAX_SAMPLES ((size_t)1 << 25)

/* The largest |height| a measured table (csv, crg) may hold, m: ten times the highest and the
 * deepest point on Earth (8.8 km, 11 km), and far from overflow, so that the differences and
 * slopes the interpolation and the tyre envelope take stay finite (1e308 gave inf and -nan). */
#define TERRAIN_MAX_ABS_Z_M 1e5
/* Sample (x1, z1) of a measured table after (x0, z0) (the first when first = 1): NULL when it
 * holds, else what is wrong, in words, for the reader to locate ("height ... above ...", "the
 * slope from the previous sample overflows", ...); terrain/build.c */
const char *terrain_sample_fault(double x0, double z0, double x1, double z1, int first);

/* A measured table must cover [lo, hi] = [start_m, start_m + v duration_s]; PX_EINPUT with a
 * message (what is the table's name) that says how far it goes and the longest duration it
 * covers at this speed. terrain/build.c */
int terrain_covers(const char *what, const double *x, size_t n, const cfg_terrain *cfg, double lo,
                   double hi, double duration_s, px_err *err);

/* The built-in courses (apg, krc-*), copied into out (terrain/courses.c). */
int terrain_build_course(const cfg_terrain *cfg, double lo, double hi, double duration_s,
                         terrain *out, px_err *err);

/* profile = crg: the line v = cfg->v_m of cfg->file (terrain/crg_build.c). */
int terrain_build_crg(const cfg_terrain *cfg, double lo, double hi, double duration_s, terrain *out,
                      px_err *err);

/* Fills x[j] = (k0 + j) dx and z[j], j < n, with the iso8608 profile of period m dx by one
 * inverse FFT of size m; *ms is the expected mean square sum a_k^2 / 2, *nlines the number of
 * lines. PX_ERUN when out of memory. */
int terrain_iso8608_fill(const cfg_terrain *cfg, size_t m, long long k0, double dx, double *x,
                         double *z, size_t n, double *ms, size_t *nlines, px_err *err);

#endif
