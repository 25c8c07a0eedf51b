/* Transmissibility of pitch acceleration per model, from the traces: the H1 estimate
 * |H1(f)| = |P_Y,a(f)| / P_Y,Y(f) = sqrt(gamma^2(f) P_a,a(f) / P_Y,Y(f)) of a = theta_ddot
 * against the terrain Y at the wheel (Welch, the comparison's segment), drawn where the
 * coherence gamma^2 >= TRANS_COH_MIN, with the linearized modes marked. */
#include "pages_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TRANS_COH_MIN 0.5 /* bins below this coherence are left out: H1 is not a response there */

/* |H1| of model k over the compared window into h (bins 0 .. len/2), NaN where the coherence
 * is under TRANS_COH_MIN; 0 on no memory or too short a window */
static int h1_of(const run_result *r, size_t k, size_t len, double *h, double *coh_min) {
  const cmp_result *c = &r->pair[0].cmp;
  const trace *m = &r->model[k].out;
  size_t i0 = 0, i1 = m->n;
  while (i0 < m->n && m->col[TR_T][i0] < c->t0_s - 1e-9)
    i0++;
  while (i1 > i0 && m->col[TR_T][i1 - 1] > c->t1_s + 1e-9)
    i1--;
  size_t nb = len / 2 + 1;
  double *pyy = malloc(3 * nb * sizeof *pyy), *paa = pyy + nb, *coh = pyy + 2 * nb;
  if (!pyy || i1 - i0 < len) {
    free(pyy);
    return 0;
  }
  size_t ns = cmp_welch(m->col[TR_Y] + i0, m->col[TR_THETA_DD] + i0, i1 - i0, 1.0 / c->dt_s, len,
                        pyy, paa, coh);
  for (size_t b = 0; b < nb; b++) {
    int ok = ns && pyy[b] > 0 && coh[b] >= TRANS_COH_MIN;
    h[b] = ok ? sqrt(coh[b] * paa[b] / pyy[b]) : NAN;
    if (ok && b) *coh_min = fmin(*coh_min, coh[b]);
  }
  free(pyy);
  return ns > 0;
}

char *run_fig_transmissibility(const run_result *r, const run_fig_spec *s, double flim,
                               const report_marker *mk, int nmk, char *note, size_t nn,
                               px_err *err) {
  const cmp_result *c = &r->pair[0].cmp;
  size_t len = c->welch_len, nb = len / 2 + 1;
  size_t nm = r->nmodel < REPORT_PLOT_MAX_SERIES ? r->nmodel : REPORT_PLOT_MAX_SERIES;
  double *f = malloc((nb ? nb : 1) * (nm + 1) * sizeof *f), coh_min = 1;
  char *svg = NULL, lab[REPORT_PLOT_MAX_SERIES][128];
  if (!f || len < 4) {
    if (!f) px_errorf(err, PX_ERUN, "report: out of memory");
    free(f);
    return NULL;
  }
  report_plot p = {.title = s->title,
                   .xlabel = "frequency f (Hz), log scale",
                   .ylabel = "|H1| of θ̈ / Y ((rad/s²)/m)",
                   .logx = 1,
                   .logy = 1,
                   .xfixed = 1,
                   .xmin = 1.0 / (len * c->dt_s),
                   .xmax = flim,
                   .legend = REPORT_LEGEND_BELOW};
  for (size_t b = 0; b < nb; b++)
    f[b] = (double)b / (len * c->dt_s);
  for (size_t k = 0; k < nm; k++) {
    double *h = f + (k + 1) * nb;
    if (!h1_of(r, k, len, h, &coh_min)) continue;
    size_t drawn = 0; /* a log axis draws only finite, positive values */
    for (size_t b = 1; b < nb; b++)
      drawn += isfinite(h[b]) && h[b] > 0 && f[b] > 0 && f[b] <= flim;
    if (!drawn) continue;
    snprintf(lab[k], sizeof lab[k], "%s (H1 from its trace)", r->model[k].ops->name);
    p.series[p.nseries++] = (report_series){f + 1, h + 1, nb - 1, 0, lab[k], k > 0, k ? 1.2 : 2.4};
  }
  for (int i = 0; i < nmk && i < REPORT_PLOT_MAX_MARKERS; i++)
    p.markers[p.nmarkers++] = mk[i];
  snprintf(note, nn,
           "Welch %.3g s Hann segments over the compared window %.4g to %.4g s; bins where the "
           "coherence of Y with theta_ddot is under %.2g are left out (the lowest drawn: %.3g).",
           c->welch_seg_s, c->t0_s, c->t1_s, TRANS_COH_MIN, coh_min);
  if (p.nseries)
    svg = run_plot(&p, s->name, s->fig, err);
  else /* no input to respond to (a flat road), or nowhere coherent: no figure, and why */
    snprintf(note, nn,
             "Not drawn: no frequency bin up to %.4g Hz where the coherence of Y with "
             "theta_ddot reaches %.2g (the terrain hardly excites the station over the compared "
             "window %.4g to %.4g s).",
             flim, TRANS_COH_MIN, c->t0_s, c->t1_s);
  free(f);
  return svg;
}
