/* Figures that the run, paper and compare reports share: a channel's unit from its name, the
 * figure ids, and the figures of one compared channel (the two traces overlaid, the
 * difference in its tube, the PSD on log axes, coherence, the one-third-octave bands). */
#include "pages_internal.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define CLIP_TUBES 4.0    /* a difference plot's y axis is at most this many tubes high */
#define KEEP_TUBE 0.001   /* and at least +- this fraction of the tube's absolute half-width */
#define SHORT_QUANTITY 18 /* longer quantities stay out of a PSD's y label (the title has it) */
#define DIFF_RGB                                                                                   \
  0x111111 /* the difference curve (not the axes' 0x1F2328; 0 would pick the palette) */

/* ---------------------------------------------------------------- units and ids */

/* the unit spelled out from a column name's suffix (theta_ddot_rad_s2 -> rad/s²), longest
 * suffix first; "" when the name carries none */
const char *run_unit_of(const char *name) {
  static const char *const map[][2] = {
      {"_rad_s2", "rad/s²"}, {"_deg_s2", "deg/s²"}, {"_m_s2", "m/s²"}, {"_rad_s", "rad/s"},
      {"_deg_s", "deg/s"},   {"_m_s", "m/s"},       {"_Nm", "N m"},    {"_rad", "rad"},
      {"_deg", "deg"},       {"_mm", "mm"},         {"_m", "m"},       {"_N", "N"},
      {"_kN", "kN"},         {"_Hz", "Hz"},         {"_s", "s"},       {"_g", "g"}};
  size_t n = strlen(name);
  for (size_t i = 0; i < sizeof map / sizeof map[0]; i++) {
    size_t k = strlen(map[i][0]);
    if (n > k && !strcmp(name + n - k, map[i][0])) return map[i][1];
  }
  return "";
}

/* "(rad/s²)" for a label, or "(unit of NAME: none in its name)" */
void run_unit_label(const char *name, int squared_per_hz, char *out, size_t n) {
  const char *u = run_unit_of(name);
  int compound = strchr(u, '/') || strchr(u, ' ');
  if (!*u)
    snprintf(out, n, "(%s, its name carries no unit)", squared_per_hz ? "unit²/Hz" : "unit");
  else if (squared_per_hz)
    snprintf(out, n, compound ? "((%s)²/Hz)" : "(%s²/Hz)", u);
  else
    snprintf(out, n, "(%s)", u);
}

/* the id prefix "px-NAME-figN", NAME with every byte other than a letter, digit or '-' as
 * '_': unique on a page that shows several readings, and the same whichever process draws
 * it and whatever it drew before (report_plot_lines's default counts the plots drawn in the
 * process, which depended on the order the engine processes of `pitchx paper` ended in) */
char *run_plot(report_plot *p, const char *name, int fig, px_err *err) {
  char safe[257], id[300];
  size_t n = 0;
  for (; name[n] && n < sizeof safe - 1; n++)
    safe[n] = isalnum((unsigned char)name[n]) || name[n] == '-' ? name[n] : '_';
  safe[n] = '\0';
  snprintf(id, sizeof id, "px-%s-fig%d", safe, fig + 1);
  p->id = id;
  char *svg = NULL;
  int rc = report_plot_lines(p, &svg, err);
  p->id = NULL;
  return rc ? NULL : svg;
}

/* ---------------------------------------------------------------- spectra */

double run_psd_limit(const cmp_result *c, double fmode_max_hz) {
  double nyq = c->npsd > 1 ? c->freq_Hz[c->npsd - 1] : NAN;
  return isfinite(fmode_max_hz) && fmode_max_hz > 0 ? fmin(2 * fmode_max_hz, nyq) : nyq;
}

/* a spectrum's y label, "WHAT of QUANTITY (unit)" (squared_per_hz: the unit's square per Hz),
 * or "WHAT (unit)": the axis is 216 px high, so a long quantity is left to the title */
static void spectrum_label(char *buf, size_t n, const char *what, const run_fig_spec *s,
                           const char *name, int squared_per_hz) {
  char unit[96];
  run_unit_label(name, squared_per_hz, unit, sizeof unit);
  if (strlen(s->quantity) > SHORT_QUANTITY)
    snprintf(buf, n, "%s %s", what, unit);
  else
    snprintf(buf, n, "%s of %s %s", what, s->quantity, unit);
}

/* both traces of a spectrum, n points of x: the reference wide, the test thin and dashed on top */
static void spectrum_series(report_plot *p, const double *x, const double *ref, const double *test,
                            size_t n, const run_fig_spec *s) {
  p->series[0] = (report_series){x, ref, n, 0, s->ref, 0, 2.4};
  p->series[1] = (report_series){x, test, n, 0, s->test, 1, 1.2};
}

/* Welch PSD of both traces, log-log, from the first bin to flim, markers as given */
char *run_fig_psd(const cmp_result *c, const cmp_channel *h, const run_fig_spec *s, double flim,
                  const report_marker *mk, int nmk, px_err *err) {
  char ylab[160];
  spectrum_label(ylab, sizeof ylab, "PSD", s, h->name, 1);
  report_plot p = {.title = s->title,
                   .xlabel = "frequency f (Hz), log scale",
                   .ylabel = ylab,
                   .nseries = 2,
                   .logx = 1,
                   .logy = 1,
                   .xfixed = 1,
                   .xmin = c->freq_Hz[1],
                   .xmax = flim,
                   .legend = REPORT_LEGEND_BELOW};
  spectrum_series(&p, c->freq_Hz + 1, h->ref_psd + 1, h->test_psd + 1, c->npsd - 1, s);
  for (int i = 0; i < nmk && i < REPORT_PLOT_MAX_MARKERS; i++)
    p.markers[p.nmarkers++] = mk[i];
  return run_plot(&p, s->name, s->fig, err);
}

/* magnitude-squared coherence of the two traces against frequency, log x */
char *run_fig_coherence(const cmp_result *c, const cmp_channel *h, const run_fig_spec *s,
                        double flim, px_err *err) {
  report_plot p = {.title = s->title,
                   .xlabel = "frequency f (Hz), log scale",
                   .ylabel = "coherence (1)",
                   .nseries = 1,
                   .logx = 1,
                   .xfixed = 1,
                   .xmin = c->freq_Hz[1],
                   .xmax = flim,
                   .legend = REPORT_LEGEND_BELOW};
  p.series[0] = (report_series){c->freq_Hz + 1,
                                h->coherence + 1,
                                c->npsd - 1,
                                0,
                                "magnitude-squared coherence, reference with test",
                                0,
                                1.6};
  return run_plot(&p, s->name, s->fig, err);
}

/* the RMS in each one-third-octave band, as steps over the band edges, both traces */
char *run_fig_bands(const cmp_result *c, const cmp_channel *h, const run_fig_spec *s, double flim,
                    px_err *err) {
  size_t nb = c->nband, m = 0;
  double *x = malloc((2 * nb + 1) * sizeof *x), *yr = malloc((2 * nb + 1) * sizeof *yr);
  double *yt = malloc((2 * nb + 1) * sizeof *yt);
  char *svg = NULL, ylab[160];
  if (!x || !yr || !yt || !h->ref_band_rms) {
    if (h->ref_band_rms) px_errorf(err, PX_ERUN, "report: out of memory");
    goto cleanup;
  }
  for (size_t k = 0; k < nb; k++) {
    if (c->band_lo_Hz[k] >= flim) break;
    x[m] = c->band_lo_Hz[k], x[m + 1] = fmin(c->band_hi_Hz[k], flim);
    yr[m] = yr[m + 1] = h->ref_band_rms[k];
    yt[m] = yt[m + 1] = h->test_band_rms[k];
    m += 2;
  }
  spectrum_label(ylab, sizeof ylab, "band RMS", s, h->name, 0);
  report_plot p = {.title = s->title,
                   .xlabel = "one-third-octave band, frequency f (Hz), log scale",
                   .ylabel = ylab,
                   .nseries = 2,
                   .logx = 1,
                   .logy = 1,
                   .legend = REPORT_LEGEND_BELOW};
  spectrum_series(&p, x, yr, yt, m, s);
  svg = run_plot(&p, s->name, s->fig, err);
cleanup:
  free(x), free(yr), free(yt);
  return svg;
}

/* ---------------------------------------------------------------- time domain */

/* both traces of a channel on the common grid, the reference wide and the test thin on top */
char *run_fig_overlay(const cmp_result *c, const cmp_channel *h, const run_fig_spec *s,
                      px_err *err) {
  char ylab[160], unit[96];
  run_unit_label(h->name, 0, unit, sizeof unit);
  snprintf(ylab, sizeof ylab, "%s %s", s->quantity, unit);
  report_plot p = {.title = s->title,
                   .xlabel = "time t (s)",
                   .ylabel = ylab,
                   .nseries = 2,
                   .legend = REPORT_LEGEND_BELOW};
  p.series[0] = (report_series){c->t_s, h->ref_y, c->n, 0, s->ref, 0, 2.4};
  p.series[1] = (report_series){c->t_s, h->test_y, c->n, 0, s->test, 0, 0.9};
  return run_plot(&p, s->name, s->fig, err);
}

/* the y range of a difference figure: the difference's own range (before the divergence, when
 * it leaves the tube), at least +-KEEP_TUBE of the tube's absolute half-width, with the tube
 * and what runs past clipped; a difference past CLIP_TUBES tubes before any divergence cuts
 * the axis there instead. d[*worst] is the largest |d|. */
static void difference_range(report_plot *p, const cmp_result *c, const cmp_channel *h,
                             const double *d, size_t *worst, char *note, size_t nnote) {
  double ext = 0, narrow = INFINITY, dmax = 0, before = 0, lo = INFINITY, hi = -INFINITY;
  const char *u = run_unit_of(h->name);
  int cut = isfinite(h->t_diverge_s);
  *worst = 0;
  for (size_t i = 0; i < c->n; i++) {
    ext = fmax(ext, fmax(fabs(h->tube_lo[i]), fabs(h->tube_hi[i])));
    narrow = fmin(narrow, fmin(-h->tube_lo[i], h->tube_hi[i]));
    if (!isfinite(d[i])) continue;
    if (fabs(d[i]) > dmax) dmax = fabs(d[i]), *worst = i;
    if (cut && c->t_s[i] >= h->t_diverge_s) continue;
    lo = fmin(lo, d[i]), hi = fmax(hi, d[i]), before = fmax(before, fabs(d[i]));
  }
  size_t k = strlen(note);
  if (ext > 0 && before > CLIP_TUBES * ext) {
    p->yfixed = 1, p->ymin = -CLIP_TUBES * ext, p->ymax = CLIP_TUBES * ext;
    snprintf(note + k, nnote - k,
             " The y axis is cut at +-%.3g %s (%g times the tube); the difference reaches %.3g %s.",
             CLIP_TUBES * ext, u, CLIP_TUBES, dmax, u);
    return;
  }
  p->band_free = 1;
  p->ykeep_lo = -KEEP_TUBE * h->tube_width, p->ykeep_hi = KEEP_TUBE * h->tube_width;
  p->yfit_cut = cut, p->yfit_x = h->t_diverge_s;
  double top = fmax(fmax(hi, p->ykeep_hi), -fmin(lo, p->ykeep_lo));
  if (cut && dmax > top)
    snprintf(note + k, nnote - k,
             " The y axis follows the difference before the models part; after it the difference "
             "runs off the axis, to %.3g %s.",
             dmax, u);
  else if (isfinite(narrow) && narrow > top)
    snprintf(note + k, nnote - k,
             " The y axis follows the difference; the tube, +-%.3g %s at its narrowest, is wider "
             "than the axis everywhere (drawn clipped): the difference uses at most %.3g %% of it.",
             narrow, u, 100 * h->tube_use);
}

/* test - ref against time in the tube (the band the tube test allows), with the compared
 * window, the first exit from the tube and the largest difference marked; note gets what the
 * caption should add */
char *run_fig_difference(const cmp_result *c, const cmp_channel *h, const run_fig_spec *s,
                         char *note, size_t nnote, px_err *err) {
  double *d = malloc((c->n ? c->n : 1) * sizeof *d);
  char *svg = NULL, ylab[200], unit[96], tube[160], lab[4][96];
  if (!d) {
    px_errorf(err, PX_ERUN, "report: out of memory");
    return NULL;
  }
  for (size_t i = 0; i < c->n; i++)
    d[i] = h->test_y[i] - h->ref_y[i];
  run_unit_label(h->name, 0, unit, sizeof unit);
  snprintf(ylab, sizeof ylab, "%s difference %s", s->quantity, unit);
  snprintf(tube, sizeof tube, "the tube (half-width %.3g %s + %s)", h->tube_width,
           run_unit_of(h->name), "relative part");
  report_plot p = {.title = s->title,
                   .xlabel = "time t (s)",
                   .ylabel = ylab,
                   .nseries = 1,
                   .legend = REPORT_LEGEND_BELOW};
  p.series[0] = (report_series){c->t_s, d, c->n, DIFF_RGB, s->diff, 0, 1.0};
  p.band = (report_band){c->t_s, h->tube_lo, h->tube_hi, c->n, 0x56B4E9, tube};
  snprintf(lab[0], sizeof lab[0], "window start %.4g s", c->t0_s);
  snprintf(lab[1], sizeof lab[1], "window end %.4g s", c->t1_s);
  p.markers[0] = (report_marker){c->t0_s, lab[0], 0x009E73, 1};
  p.markers[1] = (report_marker){c->t1_s, lab[1], 0x009E73, 1};
  p.nmarkers = 2;
  snprintf(note, nnote,
           "The shaded tube is what the tube test allows around zero (half-width %.3g %s plus "
           "the relative part, widened by the time shift); compared over %.4g to %.4g s.",
           h->tube_width, run_unit_of(h->name), c->t0_s, c->t1_s);
  if (isfinite(h->t_diverge_s)) {
    snprintf(lab[2], sizeof lab[2], "leaves the tube at %.4g s", h->t_diverge_s);
    p.markers[p.nmarkers++] = (report_marker){h->t_diverge_s, lab[2], 0xD55E00, 0};
    size_t k = strlen(note);
    snprintf(note + k, nnote - k,
             " The models part at t = %.4g s, where the difference first leaves the tube.",
             h->t_diverge_s);
  }
  size_t w = 0;
  difference_range(&p, c, h, d, &w, note, nnote);
  if (c->n) {
    /* the largest difference: a point on the curve and a marker naming it */
    snprintf(lab[3], sizeof lab[3], "worst %.3g %s at %.4g s", d[w], run_unit_of(h->name),
             c->t_s[w]);
    p.markers[p.nmarkers++] = (report_marker){c->t_s[w], lab[3], 0xCC79A7, 1};
    p.series[1] = (report_series){c->t_s + w, d + w, 1, 0xCC79A7, NULL, 0, 1.0};
    p.nseries = 2, p.points = 2u, p.nolines = 2u;
    size_t k = strlen(note);
    snprintf(note + k, nnote - k, " The largest difference, %.3g %s at t = %.4g s, is marked.",
             d[w], run_unit_of(h->name), c->t_s[w]);
  }
  svg = run_plot(&p, s->name, s->fig, err);
  free(d);
  return svg;
}
