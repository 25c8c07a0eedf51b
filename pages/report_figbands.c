/* The one-third-octave gate drawn as it judges: the level difference of each band, test
 * against reference, 20 log10(test / ref) in dB, with the gate's +-tolerance lines (the
 * band_level_dB criterion's own tolerance, from the config); the bands below the energy floor
 * are drawn apart, for they are not gated. */
#include "pages_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define BAND_RGB 0x111111    /* the gated bands' differences */
#define UNGATED_RGB 0x8C959F /* the bands below the energy floor */
#define TOL_RGB 0xCF222E     /* the tolerance lines */

/* the tolerance of the band criterion on channel h (NaN: the channel has none) */
static double band_tolerance(const cmp_result *c, const cmp_channel *h) {
  for (size_t i = 0; i < c->ncrit; i++)
    if (c->crit[i].kind == CMP_K_BAND && !strcmp(c->crit[i].channel, h->name))
      return c->crit[i].tolerance;
  return NAN;
}

/* the level differences of the bands below flim: gated (within CMP_BAND_FLOOR_DB of the
 * strongest reference band) into (xg, yg), the rest into (xu, yu); returns the largest |dB|
 * of the gated ones */
static double band_levels(const cmp_result *c, const cmp_channel *h, double flim, double *xg,
                          double *yg, size_t *ng, double *xu, double *yu, size_t *nu) {
  double top = 0, worst = 0;
  for (size_t k = 0; k < c->nband; k++)
    top = fmax(top, h->ref_band_rms[k]);
  *ng = *nu = 0;
  for (size_t k = 0; k < c->nband && c->band_lo_Hz[k] < flim; k++) {
    double r = h->ref_band_rms[k], t = h->test_band_rms[k];
    if (!(r > 0) || !(t > 0)) continue;
    double db = 20 * log10(t / r);
    if (20 * log10(r / top) >= -CMP_BAND_FLOOR_DB) {
      xg[*ng] = c->band_centre_Hz[k], yg[(*ng)++] = db;
      worst = fmax(worst, fabs(db));
    } else {
      xu[*nu] = c->band_centre_Hz[k], yu[(*nu)++] = db;
    }
  }
  return worst;
}

char *run_fig_band_diff(const cmp_result *c, const cmp_channel *h, const run_fig_spec *s,
                        double flim, char *note, size_t nn, px_err *err) {
  size_t nb = c->nband ? c->nband : 1, ng, nu;
  double tol = band_tolerance(c, h), *buf = malloc(4 * nb * sizeof *buf);
  char *svg = NULL, tl[128];
  if (!buf || !h->ref_band_rms || !isfinite(tol)) {
    if (!buf) px_errorf(err, PX_ERUN, "report: out of memory");
    free(buf);
    return NULL;
  }
  double *xg = buf, *yg = buf + nb, *xu = buf + 2 * nb, *yu = buf + 3 * nb;
  double worst = band_levels(c, h, flim, xg, yg, &ng, xu, yu, &nu);
  double lim = 1.25 * fmax(worst, tol), tx[2] = {c->band_lo_Hz[0], flim};
  double up[2] = {tol, tol}, dn[2] = {-tol, -tol};
  size_t kept = 0, off = 0; /* ungated bands past the axis are left out, and counted */
  for (size_t i = 0; i < nu; i++)
    if (fabs(yu[i]) <= lim)
      xu[kept] = xu[i], yu[kept++] = yu[i];
    else
      off++;
  snprintf(tl, sizeof tl, "tolerance ±%.3g dB (the one-third-octave gate)", tol);
  report_plot p = {.title = s->title,
                   .xlabel = "one-third-octave band centre f (Hz), log scale",
                   .ylabel = "level difference test / reference (dB)",
                   .nseries = 4,
                   .logx = 1,
                   .xfixed = 1,
                   .xmin = tx[0],
                   .xmax = flim,
                   .yfixed = 1,
                   .ymin = -lim,
                   .ymax = lim,
                   .points = 3u,
                   .nolines = 2u,
                   .legend = REPORT_LEGEND_BELOW};
  p.series[0] =
      (report_series){xg, yg, ng, BAND_RGB, "gated bands (within 30 dB of the strongest)", 0, 1.2};
  p.series[1] =
      (report_series){xu, yu, kept, UNGATED_RGB, "bands below the floor (not gated)", 0, 1.0};
  p.series[2] = (report_series){tx, up, 2, TOL_RGB, tl, 1, 1.2};
  p.series[3] = (report_series){tx, dn, 2, TOL_RGB, NULL, 1, 1.2};
  snprintf(note, nn,
           "The gate holds the largest |difference| over the %zu gated bands, %.3g dB, to "
           "±%.3g dB.",
           ng, worst, tol);
  if (off) {
    size_t k = strlen(note);
    snprintf(note + k, nn - k, " %zu band%s below the floor lie%s off the axis.", off,
             off == 1 ? "" : "s", off == 1 ? "s" : "");
  }
  svg = run_plot(&p, s->name, s->fig, err);
  free(buf);
  return svg;
}
