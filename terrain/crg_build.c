/* OpenCRG files: reading one, taking its longitudinal line at v_m, and the crg profile.
 *
 *   z(u_i; v_m) = (1 - s) z(u_i, v_j) + s z(u_i, v_j+1) + bank(u_i) v_m,
 *   v_j <= v_m <= v_j+1,  s = (v_m - v_j) / (v_j+1 - v_j)
 * with v_m beyond the outer long sections held at them (OpenCRG's border mode "keep last").
 */
#include "crg_internal.h"
#include "terrain_internal.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

void terrain_crg_free(terrain_crg *g) {
  if (!g) return;
  free(g->u);
  free(g->v);
  free(g->z);
  free(g->bank);
  memset(g, 0, sizeof *g);
}

int terrain_parse_crg_buffer(const char *name, const char *data, size_t len, terrain_crg *out,
                             px_err *err) {
  if (!out) return px_errorf(err, PX_EINPUT, "terrain crg: no output given");
  memset(out, 0, sizeof *out);
  if (!name) name = "<buffer>";
  if (!data && len) return px_errorf(err, PX_EINPUT, "%s: no data", name);
  if (len > TERRAIN_CRG_MAX_BYTES)
    return px_errorf(err, PX_EINPUT, "%s: %zu bytes; accepted: at most %llu bytes (256 MiB)", name,
                     len, TERRAIN_CRG_MAX_BYTES);
  crg_header h;
  memset(&h, 0, sizeof h);
  int rc = crg_parse_header(name, data, len, &h, err);
  if (!rc && !h.format[0]) snprintf(h.format, sizeof h.format, "KRBI"); /* the default */
  if (!rc) rc = crg_parse_data(name, data, len, &h, out, err);
  free(h.ch);
  if (rc) terrain_crg_free(out);
  return rc;
}

int terrain_read_crg(const char *path, terrain_crg *out, px_err *err) {
  if (out) memset(out, 0, sizeof *out);
  if (!path || !*path)
    return px_errorf(err, PX_EINPUT,
                     "terrain crg: no file given; accepted: [terrain] file = a path to an OpenCRG "
                     "file");
  struct stat st;
  if (stat(path, &st) != 0)
    return px_errorf(err, PX_EINPUT, "%s: cannot open: %s; accepted: a readable OpenCRG file", path,
                     strerror(errno));
  if (!S_ISREG(st.st_mode))
    return px_errorf(err, PX_EINPUT, "%s: %s; accepted: an OpenCRG file", path,
                     S_ISDIR(st.st_mode) ? "is a directory" : "not a regular file");
  if ((unsigned long long)st.st_size > TERRAIN_CRG_MAX_BYTES)
    return px_errorf(err, PX_EINPUT, "%s: %lld bytes; accepted: at most %llu bytes (256 MiB)", path,
                     (long long)st.st_size, TERRAIN_CRG_MAX_BYTES);
  FILE *f = fopen(path, "rb");
  if (!f)
    return px_errorf(err, PX_EINPUT, "%s: cannot open: %s; accepted: a readable OpenCRG file", path,
                     strerror(errno));
  int rc = PX_OK;
  size_t cap = (size_t)st.st_size + 1, n = 0;
  char *buf = malloc(cap);
  if (!buf) {
    rc = px_errorf(err, PX_ERUN, "%s: out of memory for %zu bytes", path, cap);
    goto cleanup;
  }
  n = fread(buf, 1, cap, f);
  if (ferror(f)) {
    rc = px_errorf(err, PX_EINPUT, "%s: cannot read: %s", path, strerror(errno));
    goto cleanup;
  }
  if (n == cap) {
    rc = px_errorf(err, PX_EINPUT,
                   "%s: the file grew while it was read; accepted: a file that "
                   "stays as it is",
                   path);
    goto cleanup;
  }
  rc = terrain_parse_crg_buffer(path, buf, n, out, err);
cleanup:
  free(buf);
  fclose(f);
  return rc;
}

int terrain_crg_line(const terrain_crg *g, double v_m, const char *name, double **x, double **z,
                     size_t *n, px_err *err) {
  *x = *z = NULL;
  *n = 0;
  if (!isfinite(v_m))
    return px_errorf(err, PX_EINPUT, "%s: v_m %g; accepted: a finite lateral position (m)", name,
                     v_m);
  size_t nv = g->nv, j = 0;
  double s = 0;
  if (nv > 1 && v_m >= g->v[nv - 1])
    j = nv - 2, s = 1;
  else if (nv > 1 && v_m > g->v[0]) {
    while (j + 2 < nv && g->v[j + 1] <= v_m)
      j++;
    s = (v_m - g->v[j]) / (g->v[j + 1] - g->v[j]);
  }
  double *xs = malloc(g->nu * sizeof *xs), *zs = malloc(g->nu * sizeof *zs);
  if (!xs || !zs) {
    free(xs);
    free(zs);
    return px_errorf(err, PX_ERUN, "%s: out of memory for %zu samples", name, g->nu);
  }
  for (size_t i = 0; i < g->nu; i++) {
    const double *row = g->z + i * nv;
    double a = row[j], b = nv > 1 ? row[j + 1] : a;
    double zi = s == 0 ? a : s == 1 ? b : (1 - s) * a + s * b;
    if (isnan(zi)) {
      char secs[80];
      if (nv > 1)
        snprintf(secs, sizeof secs, "v = %g m and v = %g m", g->v[j], g->v[j + 1]);
      else
        snprintf(secs, sizeof secs, "v = %g m", g->v[0]);
      free(xs);
      free(zs);
      return px_errorf(err, PX_EINPUT,
                       "%s: row %zu (u = %.9g m) has no elevation at v = %g m (a missing value "
                       "in the long sections at %s); accepted: a grid with every value the line "
                       "needs",
                       name, i + 1, g->u[i], v_m, secs);
    }
    xs[i] = g->u[i];
    zs[i] = g->bank ? zi + g->bank[i] * v_m : zi;
    const char *fault =
        terrain_sample_fault(i ? xs[i - 1] : 0, i ? zs[i - 1] : 0, xs[i], zs[i], i == 0);
    if (fault) {
      double zz = zs[i];
      free(xs);
      free(zs);
      return px_errorf(err, PX_EINPUT,
                       "%s: row %zu (u = %.9g m) reads the elevation %.9g m at v = %g m: %s; "
                       "accepted: elevations (with banking) within +-1e5 m whose slopes along u "
                       "are finite",
                       name, i + 1, g->u[i], zz, v_m, fault);
    }
  }
  *x = xs;
  *z = zs;
  *n = g->nu;
  return PX_OK;
}

int terrain_build_crg(const cfg_terrain *cfg, double lo, double hi, double duration_s, terrain *out,
                      px_err *err) {
  terrain_crg g;
  int rc = terrain_read_crg(cfg->file, &g, err);
  if (rc) return rc;
  double *x = NULL, *z = NULL;
  size_t n = 0;
  rc = terrain_crg_line(&g, cfg->v_m, cfg->file, &x, &z, &n, err);
  if (!rc) {
    char what[4200];
    snprintf(what, sizeof what, "%s (line v = %g m)", cfg->file, cfg->v_m);
    rc = terrain_covers(what, x, n, cfg, lo, hi, duration_s, err);
  }
  if (rc) {
    free(x);
    free(z);
    terrain_crg_free(&g);
    return rc;
  }
  out->x = x;
  out->z = z;
  out->n = n;
  const char *shown = cfg->file_as_read[0] ? cfg->file_as_read : cfg->file;
  snprintf(out->description, sizeof out->description,
           "crg %.400s (%s, %zu x %zu grid): the line v = %g m, %zu samples over [%g, %g] m", shown,
           g.format, g.nu, g.nv, cfg->v_m, n, x[0], x[n - 1]);
  terrain_crg_free(&g);
  return PX_OK;
}
