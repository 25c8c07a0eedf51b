/* Building the table for a profile: each cfg_terrain profile becomes samples (x_i, z_i).
 *
 *   apg      the KRC 1.5-inch RMS course, built in (terrain/courses.c, terrain/krc_data.c)
 *   krc-*    the five KRC ride courses, built in (the same)
 *   crg      one longitudinal line of an OpenCRG file (terrain/crg*.c)
 *   csv      a file, header x_m,z_m (terrain/csv.c)
 *   iso8608  sum of sinusoids by inverse FFT, G_d(n) = G_d(n0) (n/n0)^-2 (terrain/iso8608.c)
 *   bump     z = h/2 (1 - cos(2 pi (x - a) / l)) on [a, a + l], 0 elsewhere
 *   sine     z = A sin(2 pi x / lambda)
 *   step     z = 0 before a, a linear ramp to h over r, h after a + r
 *   flat     z = 0
 *
 * Every table covers the run [start_m, start_m + v T], v = speed_kmh / 3.6. Generated
 * profiles extend 1 m + envelope_m beyond both ends, so that an integrator that steps a
 * little past T and the moving average near the ends both see the profile itself.
 */
#include "terrain_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- helpers */

static int alloc_table(terrain *out, size_t n, px_err *err) {
  out->x = malloc(n * sizeof *out->x);
  out->z = malloc(n * sizeof *out->z);
  if (!out->x || !out->z)
    return px_errorf(err, PX_ERUN, "terrain: out of memory for %zu samples", n);
  out->n = n;
  return PX_OK;
}

/* grid k dx for k in [floor(lo/dx), ceil(hi/dx)] */
static int grid(const char *what, double lo, double hi, double dx, long long *k0, size_t *n,
                px_err *err) {
  double a = floor(lo / dx), b = ceil(hi / dx);
  double cnt = b - a + 1;
  if (!(fabs(a) < 0x1p52 && fabs(b) < 0x1p52) || cnt < 2)
    return px_errorf(err, PX_EINPUT,
                     "terrain %s: spacing %g m over [%g, %g] m is not representable; accepted: a "
                     "spacing doubles resolve over the run",
                     what, dx, lo, hi);
  if (!(cnt <= (double)TERRAIN_MAX_SAMPLES))
    return px_errorf(err, PX_EINPUT,
                     "terrain %s: %.0f samples of %g m needed over [%g, %g] m; accepted: at most "
                     "%zu (a coarser spacing or a shorter run)",
                     what, cnt, dx, lo, hi, TERRAIN_MAX_SAMPLES);
  *k0 = (long long)a;
  *n = (size_t)cnt;
  return PX_OK;
}

const char *terrain_sample_fault(double x0, double z0, double x1, double z1, int first) {
  if (!(fabs(z1) <= TERRAIN_MAX_ABS_Z_M)) return "a height beyond +-1e5 m (ten times any on Earth)";
  if (first) return NULL;
  double dx = x1 - x0;
  if (!isfinite(dx)) return "the step in x from the previous sample overflows";
  if (!isfinite((z1 - z0) / dx)) return "the slope from the previous sample overflows";
  return NULL;
}

int terrain_covers(const char *what, const double *x, size_t n, const cfg_terrain *cfg, double lo,
                   double hi, double duration_s, px_err *err) {
  double v = cfg->speed_kmh / 3.6, tol = 1e-9 * (1 + fabs(hi));
  if (lo < x[0] - tol || lo >= x[n - 1])
    return px_errorf(err, PX_EINPUT,
                     "%s: start_m %g m is outside the profile [%g, %g] m; accepted: start_m in "
                     "[%g, %g)",
                     what, lo, x[0], x[n - 1], x[0], x[n - 1]);
  if (hi > x[n - 1] + tol) {
    double tmax = floor((x[n - 1] - lo) / v * 1e3 + 1e-6) / 1e3; /* ms, never above */
    return px_errorf(err, PX_EINPUT,
                     "%s: the profile covers %g m (from start_m %g m to %g m) but %g s at %g km/h "
                     "needs %g m; the longest duration it covers at this speed is %.3f s",
                     what, x[n - 1] - lo, lo, x[n - 1], duration_s, cfg->speed_kmh, hi - lo, tmax);
  }
  return PX_OK;
}

/* ---------------------------------------------------------------- profiles */

static int build_csv(const cfg_terrain *cfg, double lo, double hi, double T, terrain *out,
                     px_err *err) {
  double *x = NULL, *z = NULL;
  size_t n = 0;
  int rc = terrain_read_csv(cfg->file, &x, &z, &n, err);
  if (rc) return rc;
  char what[4200];
  snprintf(what, sizeof what, "%s:%zu:1", cfg->file, n + 1);
  if ((rc = terrain_covers(what, x, n, cfg, lo, hi, T, err))) {
    free(x);
    free(z);
    return rc;
  }
  out->x = x;
  out->z = z;
  out->n = n;
  const char *shown = cfg->file_as_read[0] ? cfg->file_as_read : cfg->file;
  snprintf(out->description, sizeof out->description, "csv %.400s: %zu samples over [%g, %g] m",
           shown, n, x[0], x[n - 1]);
  return PX_OK;
}

static int build_iso(const cfg_terrain *cfg, double lo, double hi, terrain *out, px_err *err) {
  double g0 = terrain_iso8608_gd0(cfg->iso_class);
  double nmin = cfg->iso_n_min_cpm, nmax = cfg->iso_n_max_cpm, dx = cfg->iso_dx_m;
  if (isnan(g0))
    return px_errorf(err, PX_EINPUT, "terrain iso8608: iso_class '%c'; accepted: A to H",
                     cfg->iso_class ? cfg->iso_class : '?');
  if (!(dx > 0) || !isfinite(dx))
    return px_errorf(err, PX_EINPUT, "terrain iso8608: iso_dx_m %g; accepted: > 0", dx);
  if (!(nmin > 0) || !(nmax > nmin) || !isfinite(nmax))
    return px_errorf(err, PX_EINPUT,
                     "terrain iso8608: band [%g, %g] cycles/m; accepted: 0 < iso_n_min_cpm < "
                     "iso_n_max_cpm",
                     nmin, nmax);
  if (!(nmax * dx < 0.5))
    return px_errorf(err, PX_EINPUT,
                     "terrain iso8608: iso_n_max_cpm %g is above the Nyquist frequency %g "
                     "cycles/m of iso_dx_m %g; accepted: iso_n_max_cpm < 1 / (2 iso_dx_m)",
                     nmax, 0.5 / dx, dx);
  long long k0;
  size_t n;
  int rc = grid("iso8608", lo, hi, dx, &k0, &n, err);
  if (rc) return rc;
  size_t m = terrain_iso8608_period(nmin, dx, n);
  if (!m)
    return px_errorf(err, PX_EINPUT,
                     "terrain iso8608: a period of more than %zu samples of %g m is needed (the "
                     "table's %zu samples, and 4 / iso_n_min_cpm = %g m); accepted: a coarser "
                     "iso_dx_m, a higher iso_n_min_cpm or a shorter run",
                     TERRAIN_MAX_SAMPLES, dx, n, 4 / nmin);
  if ((rc = alloc_table(out, n, err))) return rc;
  double ms = 0;
  size_t nc = 0;
  if ((rc = terrain_iso8608_fill(cfg, m, k0, dx, out->x, out->z, n, &ms, &nc, err))) return rc;
  char cls = cfg->iso_class >= 'a' ? (char)(cfg->iso_class - 'a' + 'A') : cfg->iso_class;
  snprintf(out->description, sizeof out->description,
           "iso8608 class %c (G_d(0.1 cycles/m) = %g m^3, slope -2), %zu sinusoids on [%g, %g] "
           "cycles/m spaced 1/%g m (inverse FFT of %zu points), seed %lu, dx %g m, over [%g, %g] "
           "m; expected RMS %.2f mm",
           cls, g0, nc, nmin, nmax, (double)m * dx, m, cfg->seed, dx, out->x[0], out->x[n - 1],
           1e3 * sqrt(ms));
  return PX_OK;
}

static int build_bump(const cfg_terrain *cfg, double lo, double hi, terrain *out, px_err *err) {
  double h = cfg->bump_height_m, l = cfg->bump_length_m, a = cfg->bump_at_m;
  if (!isfinite(h) || !(l > 0) || !isfinite(l) || !isfinite(a))
    return px_errorf(err, PX_EINPUT,
                     "terrain bump: height %g m, length %g m, at %g m; accepted: finite, length "
                     "> 0",
                     h, l, a);
  const size_t nb = 201; /* 200 intervals over the bump */
  size_t n = nb + (lo < a) + (hi > a + l), j = 0;
  int rc = alloc_table(out, n, err);
  if (rc) return rc;
  if (lo < a) out->x[j] = lo, out->z[j++] = 0;
  for (size_t i = 0; i < nb; i++, j++) {
    out->x[j] = i + 1 == nb ? a + l : a + l * (double)i / (double)(nb - 1);
    out->z[j] = i + 1 == nb ? 0 : 0.5 * h * (1 - cos(2 * M_PI * (double)i / (double)(nb - 1)));
  }
  if (hi > a + l) out->x[j] = hi, out->z[j++] = 0;
  snprintf(out->description, sizeof out->description,
           "bump: (1 - cos) bump %g m high and %g m long starting at %g m (200 intervals), flat "
           "elsewhere",
           h, l, a);
  return PX_OK;
}

static int build_sine(const cfg_terrain *cfg, double lo, double hi, terrain *out, px_err *err) {
  double A = cfg->sine_amplitude_m, lam = cfg->sine_wavelength_m;
  if (!isfinite(A) || !(lam > 0) || !isfinite(lam))
    return px_errorf(err, PX_EINPUT,
                     "terrain sine: amplitude %g m, wavelength %g m; accepted: finite, wavelength "
                     "> 0",
                     A, lam);
  long long k0;
  size_t n;
  double dx = lam / 200;
  int rc = grid("sine", lo, hi, dx, &k0, &n, err);
  if (rc || (rc = alloc_table(out, n, err))) return rc;
  for (size_t j = 0; j < n; j++) {
    long long k = k0 + (long long)j, r = ((k % 200) + 200) % 200;
    out->x[j] = (double)k * dx;
    out->z[j] = A * sin(2 * M_PI * (double)r / 200.0);
  }
  snprintf(out->description, sizeof out->description,
           "sine: %g m amplitude, %g m wavelength, sampled every %g m", A, lam, dx);
  return PX_OK;
}

static int build_step(const cfg_terrain *cfg, double lo, double hi, terrain *out, px_err *err) {
  double h = cfg->step_height_m, a = cfg->step_at_m, r = cfg->step_ramp_m;
  if (!isfinite(h) || !isfinite(a) || !(r > 0) || !isfinite(r))
    return px_errorf(err, PX_EINPUT,
                     "terrain step: height %g m, at %g m, ramp %g m; accepted: finite, ramp > 0", h,
                     a, r);
  size_t n = 2 + (lo < a) + (hi > a + r), j = 0;
  int rc = alloc_table(out, n, err);
  if (rc) return rc;
  if (lo < a) out->x[j] = lo, out->z[j++] = 0;
  out->x[j] = a, out->z[j++] = 0;
  out->x[j] = a + r, out->z[j++] = h;
  if (hi > a + r) out->x[j] = hi, out->z[j++] = h;
  snprintf(out->description, sizeof out->description,
           "step: %g m up at %g m over a linear ramp of %g m, flat elsewhere", h, a, r);
  return PX_OK;
}

static int build_flat(double lo, double hi, terrain *out, px_err *err) {
  int rc = alloc_table(out, 2, err);
  if (rc) return rc;
  out->x[0] = lo, out->x[1] = hi;
  out->z[0] = out->z[1] = 0;
  snprintf(out->description, sizeof out->description, "flat: z = 0");
  return PX_OK;
}

/* ---------------------------------------------------------------- entry */

int terrain_build(const cfg_terrain *cfg, double duration_s, terrain *out, px_err *err) {
  if (!out) return px_errorf(err, PX_EINPUT, "terrain: no output table given");
  memset(out, 0, sizeof *out);
  if (!cfg) return px_errorf(err, PX_EINPUT, "terrain: no terrain settings given");
  double v = cfg->speed_kmh / 3.6;
  if (!(v > 0) || !isfinite(v))
    return px_errorf(err, PX_EINPUT, "terrain: speed_kmh %g; accepted: finite and > 0",
                     cfg->speed_kmh);
  if (!(duration_s > 0) || !isfinite(duration_s))
    return px_errorf(err, PX_EINPUT, "terrain: duration_s %g; accepted: finite and > 0",
                     duration_s);
  if (!isfinite(cfg->start_m))
    return px_errorf(err, PX_EINPUT, "terrain: start_m %g; accepted: finite", cfg->start_m);
  if (!(cfg->envelope_m >= 0) || !isfinite(cfg->envelope_m))
    return px_errorf(err, PX_EINPUT, "terrain: envelope_m %g; accepted: finite and >= 0 m",
                     cfg->envelope_m);

  double lo = cfg->start_m, hi = cfg->start_m + v * duration_s;
  if (!(fabs(lo) <= 1e9 && fabs(hi) <= 1e9))
    return px_errorf(err, PX_EINPUT,
                     "terrain: the run spans [%g, %g] m; accepted: course positions within "
                     "+-1e9 m",
                     lo, hi);
  double pad = 1.0 + cfg->envelope_m;
  int rc;
  switch (cfg->profile) {
  case CFG_PROF_APG:
  case CFG_PROF_KRC_1IN:
  case CFG_PROF_KRC_1P5IN:
  case CFG_PROF_KRC_2IN:
  case CFG_PROF_KRC_3IN:
  case CFG_PROF_KRC_4IN:
    rc = terrain_build_course(cfg, lo, hi, duration_s, out, err);
    break;
  case CFG_PROF_CRG:
    rc = terrain_build_crg(cfg, lo, hi, duration_s, out, err);
    break;

  case CFG_PROF_CSV:
    rc = build_csv(cfg, lo, hi, duration_s, out, err);
    break;
  case CFG_PROF_ISO8608:
    rc = build_iso(cfg, lo - pad, hi + pad, out, err);
    break;
  case CFG_PROF_BUMP:
    rc = build_bump(cfg, lo - pad, hi + pad, out, err);
    break;
  case CFG_PROF_SINE:
    rc = build_sine(cfg, lo - pad, hi + pad, out, err);
    break;
  case CFG_PROF_STEP:
    rc = build_step(cfg, lo - pad, hi + pad, out, err);
    break;
  case CFG_PROF_FLAT:
    rc = build_flat(lo - pad, hi + pad, out, err);
    break;
  default:
    rc = px_errorf(err, PX_EINPUT,
                   "terrain: profile %d; accepted: apg, iso8608, csv, bump, sine, "
                   "step, flat, krc-1in, krc-1p5in, krc-2in, krc-3in, krc-4in, crg",
                   (int)cfg->profile);
  }
  /* settings at the edge of double precision (a 1e-300 m bump) must not give a bad table */
  if (!rc && out->n < 2)
    rc = px_errorf(err, PX_EINPUT, "terrain %s: the settings give %zu samples; accepted: >= 2",
                   cfg_profile_names[cfg->profile], out->n);
  for (size_t i = 0; !rc && i < out->n; i++) {
    const char *fault =
        i ? terrain_sample_fault(out->x[i - 1], out->z[i - 1], out->x[i], out->z[i], 0)
          : terrain_sample_fault(0, 0, out->x[i], out->z[i], 1);
    if (!isfinite(out->x[i]) || !isfinite(out->z[i]) || (i && !(out->x[i] > out->x[i - 1])))
      rc = px_errorf(err, PX_EINPUT,
                     "terrain %s: the settings give a degenerate table (sample %zu at x %g m); "
                     "accepted: lengths and positions that doubles resolve",
                     cfg_profile_names[cfg->profile], i, out->x[i]);
    else if (fault) /* heights whose differences overflow gave inf and -nan (bump 1e308 m) */
      rc = px_errorf(err, PX_EINPUT,
                     "terrain %s: sample %zu (x %g m, z %g m): %s; accepted: heights within "
                     "+-1e5 m (bump_height_m, step_height_m, sine_amplitude_m) whose slopes "
                     "are finite (a step_ramp_m that is not vanishingly small)",
                     cfg_profile_names[cfg->profile], i, out->x[i], out->z[i], fault);
  }
  if (!rc) {
    out->v = v;
    out->start_m = cfg->start_m;
    if (cfg->envelope_m > 0) rc = terrain_envelope(out, cfg->envelope_m, err);
  }
  if (rc) terrain_free(out);
  return rc;
}
