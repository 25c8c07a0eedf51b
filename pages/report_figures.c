/* The figures of one reading (`pitchx run`, and each reading of `pitchx paper`): the paper's
 * Fig. 5, 6a, 6b and 6c/d, and what a reviewer needs to judge them: the peak of 6b zoomed so
 * that the two models can be told apart, each gated channel's difference in its tube with
 * the divergence marked, phi, the tyre force with its tension shaded, coherence and the
 * one-third-octave bands. The reference (analytic) is drawn wide and first, the test (ODE)
 * thin on top, dashed where the curves are smooth enough for dashes to read. */
#include "pages_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define ZOOM_HALF_S 0.25 /* the zoomed window around the peak: +- this, s */
/* the first pair's legend labels, as more_series names the further engines: "NAME (its
   table's summary), reference" and "..., test" */
typedef struct fig_labels {
  char ref[160], test[160];
} fig_labels;
static fig_labels labels_of(const run_result *r) {
  fig_labels l;
  const model_ops *a = r->model[r->pair[0].ref].ops, *o = r->model[r->pair[0].test].ops;
  snprintf(l.ref, sizeof l.ref, "%s (%s), reference", a->name, a->summary);
  snprintf(l.test, sizeof l.test, "%s (%s), test", o->name, o->summary);
  return l;
}

/* the captions, the models named by their tables (the first pair: ref, then test) */
static void captions(const run_result *r, run_figs *f) {
  const char *a = r->model[r->pair[0].ref].ops->name, *o = r->model[r->pair[0].test].ops->name;
  const size_t n = sizeof f->caption[0];
  snprintf(f->caption[0], n, "Terrain input at the wheel against time (the paper's Fig. 5).");
  snprintf(f->caption[1], n,
           "Pitch angle of both models overlaid (the paper's Fig. 6a): the %s model wide, the "
           "%s model thin on top.",
           a, o);
  snprintf(f->caption[2], n,
           "Pitch acceleration of both models overlaid (the paper's Fig. 6b): the %s model "
           "wide, the %s model thin on top.",
           a, o);
  snprintf(f->caption[3], n,
           "Pitch acceleration around its peak, zoomed: the %s model solid and wide, the %s "
           "model dashed and thin, so that the two can be told apart.",
           a, o);
  snprintf(f->caption[4], n,
           "Spectrum of pitch acceleration of each model overlaid (the paper's Fig. 6c and "
           "6d): Welch PSD on logarithmic axes, the linearized modes marked.");
  snprintf(f->caption[5], n,
           "Difference between the models' pitch acceleration (%s - %s) against time, in its "
           "tube.",
           o, a);
  snprintf(f->caption[6], n,
           "Difference between the models' pitch angle (%s - %s) against time, in its tube.", o, a);
  snprintf(f->caption[7], n, "Arm angle phi of both models overlaid.");
  snprintf(f->caption[8], n,
           "Tyre force of both models (compression positive); where the %s tyre pulls or has "
           "lifted off (F <= 0) the plot is shaded.",
           a);
  snprintf(f->caption[9], n,
           "Magnitude-squared coherence of the models' pitch acceleration against frequency.");
  snprintf(f->caption[10], n,
           "RMS of pitch acceleration in each one-third-octave band, both models.");
  snprintf(f->caption[11], n,
           "Pitch acceleration around the largest deviation between the models, zoomed: the "
           "reference solid and wide, the test dashed and thin.");
  snprintf(f->caption[12], n,
           "The one-third-octave gate: the level difference of each band of pitch acceleration, "
           "test against reference, with the gate's tolerance lines.");
  snprintf(f->caption[13], n,
           "Transmissibility of the terrain at the wheel to pitch acceleration, each model's H1 "
           "estimate from its own trace, the linearized modes marked.");
}

/* ---------------------------------------------------------------- time series */

/* with more than two models: the further engines' column col on top, thin and dashed (as
   many as the plot holds), their rows within [i0, i1) */
static void more_series(report_plot *p, const run_result *r, int col, size_t i0, size_t i1,
                        char (*label)[128]) {
  for (size_t k = 2; k < r->nmodel && p->nseries < REPORT_PLOT_MAX_SERIES; k++) {
    const trace *m = &r->model[k].out;
    size_t end = i1 < m->n ? i1 : m->n;
    if (end <= i0) continue;
    snprintf(label[k], 128, "%s (%s), test", r->model[k].ops->name, r->model[k].ops->summary);
    p->series[p->nseries++] =
        (report_series){m->col[TR_T] + i0, m->col[col] + i0, end - i0, 0, label[k], 1, 0.9};
  }
}

/* two trace columns overlaid over [i0, i1) of the run (the analytic time) */
static char *overlay(const run_result *r, int col, size_t i0, size_t i1, int zoom,
                     const char *title, const char *ylabel, int fig, const report_marker *mk,
                     px_err *err) {
  const trace *a = &r->model[0].out, *o = &r->model[1].out;
  report_plot p = {.title = title,
                   .xlabel = "time t (s)",
                   .ylabel = ylabel,
                   .nseries = 2,
                   .legend = REPORT_LEGEND_BELOW};
  fig_labels l = labels_of(r);
  p.series[0] = (report_series){a->col[TR_T] + i0, a->col[col] + i0, i1 - i0, 0, l.ref, 0, 2.4};
  p.series[1] = (report_series){o->col[TR_T] + i0, o->col[col] + i0, i1 - i0, 0, l.test, zoom,
                                zoom ? 1.3 : 0.9};
  char label[RUN_MODEL_MAX][128];
  more_series(&p, r, col, i0, i1, label);
  if (mk) p.markers[p.nmarkers++] = *mk;
  return run_plot(&p, r->cfg.name, fig, err);
}

/* the samples within ZOOM_HALF_S of the reference's peak of pitch acceleration (worst: of
 * the largest difference between the models) */
static int zoom_range(const run_result *r, size_t n, int worst, size_t *i0, size_t *i1,
                      double *tp) {
  const cmp_channel *h = run_channel(r, "theta_ddot_rad_s2");
  const double *t = r->model[0].out.col[TR_T];
  if (!h || n < 2) return 0;
  *tp = worst ? h->t_max_abs_err_s : h->t_ref_peak_s;
  if (!isfinite(*tp)) return 0;
  *i0 = 0, *i1 = n;
  while (*i0 < n && t[*i0] < *tp - ZOOM_HALF_S)
    (*i0)++;
  while (*i1 > *i0 && t[*i1 - 1] > *tp + ZOOM_HALF_S)
    (*i1)--;
  return *i1 - *i0 >= 2;
}

/* the tyre force with the intervals where the analytic tyre does not push (F <= 0) shaded */
static char *tyre(const run_result *r, size_t n, const char *title, int fig, px_err *err) {
  const trace *a = &r->model[0].out, *o = &r->model[1].out;
  const double *t = a->col[TR_T], *F = a->col[TR_FT];
  report_span *sp = malloc((n / 2 + 1) * sizeof *sp);
  size_t ns = 0;
  if (!sp) {
    px_errorf(err, PX_ERUN, "report: out of memory");
    return NULL;
  }
  for (size_t i = 0; i < n; i++) {
    if (!(F[i] <= 0)) continue;
    size_t j = i;
    while (j + 1 < n && F[j + 1] <= 0)
      j++;
    double dt = n > 1 ? t[1] - t[0] : 0;
    sp[ns++] = (report_span){t[i] - 0.5 * dt, t[j] + 0.5 * dt};
    i = j;
  }
  fig_labels l = labels_of(r);
  char span[160];
  snprintf(span, sizeof span, "%s tyre in tension or lifted off (F <= 0)",
           r->model[r->pair[0].ref].ops->name);
  report_plot p = {.title = title,
                   .xlabel = "time t (s)",
                   .ylabel = "tyre force F, compression positive (N)",
                   .nseries = 2,
                   .legend = REPORT_LEGEND_BELOW,
                   .spans = sp,
                   .nspans = ns,
                   .span_label = span};
  p.series[0] = (report_series){t, F, n, 0, l.ref, 0, 2.4};
  p.series[1] = (report_series){o->col[TR_T], o->col[TR_FT], n, 0, l.test, 0, 0.9};
  char label[RUN_MODEL_MAX][128];
  more_series(&p, r, TR_FT, 0, n, label);
  char *svg = run_plot(&p, r->cfg.name, fig, err);
  free(sp);
  return svg;
}

/* ---------------------------------------------------------------- spectra */

/* the highest natural frequency of the linearized modes, Hz (NaN: none) */
static double highest_mode(const model_modes *md) {
  double f = NAN;
  for (int i = 0; i < md->n; i++)
    if (isfinite(md->mode[i].fn_hz) && md->mode[i].fn_hz > 0)
      f = isfinite(f) ? fmax(f, md->mode[i].fn_hz) : md->mode[i].fn_hz;
  return f;
}

/* Fig. 6c/d with the linear modes marked; the limit and why, in the note */
static char *psd(const run_result *r, const cmp_channel *h, char *note, size_t nn, px_err *err) {
  report_marker mk[4];
  char lab[4][64], title[400];
  double top = highest_mode(&r->modes);
  int nm = 0;
  for (int i = 0; i < r->modes.n && nm < 4; i++) {
    const model_mode *m = &r->modes.mode[i];
    if (!isfinite(m->fn_hz) || m->fn_hz <= 0) continue;
    snprintf(lab[nm], sizeof lab[nm], "mode %d: %.4g Hz%s", i + 1, m->fn_hz,
             m->oscillatory ? "" : " (overdamped)");
    mk[nm] = (report_marker){m->fn_hz, lab[nm], 0x6E7781, 1};
    nm++;
  }
  double flim = run_psd_limit(&r->pair[0].cmp, top);
  double kink = terrain_kink_rate_hz(&r->tr);
  snprintf(title, sizeof title, "Fig. 6c/d: PSD of pitch acceleration, Welch %.3g s Hann (%s)",
           r->pair[0].cmp.welch_seg_s, r->cfg.name);
  snprintf(note, nn, "The frequency axis ends at %.4g Hz: %s (Nyquist %.4g Hz).", flim,
           isfinite(top) && 2 * top <= r->pair[0].cmp.freq_Hz[r->pair[0].cmp.npsd - 1]
               ? "twice the highest linear mode"
               : "the Nyquist frequency of the compared grid",
           r->pair[0].cmp.freq_Hz[r->pair[0].cmp.npsd - 1]);
  if (!r->has_modes) {
    size_t k = strlen(note);
    snprintf(note + k, nn - k,
             " No mode is marked: the reference model %s gives no linearized modes.",
             r->model[0].ops->name);
  }
  if (isfinite(kink)) {
    size_t k = strlen(note);
    snprintf(note + k, nn - k,
             " The linear terrain table kinks at %.4g Hz: its images sit at "
             "multiples of that.",
             kink);
  }
  fig_labels l = labels_of(r);
  char ref[192], test[192];
  snprintf(ref, sizeof ref, "%s (Fig. 6c)", l.ref);
  snprintf(test, sizeof test, "%s (Fig. 6d)", l.test);
  run_fig_spec s = {r->cfg.name, 4, title, "pitch acceleration", ref, test, NULL};
  return run_fig_psd(&r->pair[0].cmp, h, &s, flim, mk, nm, err);
}

/* the transmissibility figure with the PSD's modes and limit */
static char *transmissibility(const run_result *r, char *note, size_t nn, px_err *err) {
  report_marker mk[4];
  char lab[4][64], title[400];
  int nm = 0;
  for (int i = 0; r->has_modes && i < r->modes.n && nm < 4; i++) {
    const model_mode *m = &r->modes.mode[i];
    if (!isfinite(m->fn_hz) || m->fn_hz <= 0) continue;
    snprintf(lab[nm], sizeof lab[nm], "mode %d: %.4g Hz", i + 1, m->fn_hz);
    mk[nm] = (report_marker){m->fn_hz, lab[nm], 0x6E7781, 1};
    nm++;
  }
  double flim = run_psd_limit(&r->pair[0].cmp, highest_mode(&r->modes));
  snprintf(title, sizeof title, "Transmissibility Y to pitch acceleration, H1 per model (%s)",
           r->cfg.name);
  run_fig_spec s = {r->cfg.name, 13, title, "pitch acceleration", NULL, NULL, NULL};
  return run_fig_transmissibility(r, &s, flim, mk, nm, note, nn, err);
}

/* ---------------------------------------------------------------- all of them */

/* The shot of a recoil pulse ([recoil]) as a marker at fire_time_s, labelled with the peak
 * force: NULL without a recoil load (the figures are then those of before) */
static const report_marker *fire_marker(const run_result *r, report_marker *mk, char *lab,
                                        size_t n) {
  const cfg_vehicle *v = &r->cfg.vehicle;
  for (int i = 0; i < v->nload; i++) {
    const cfg_ext_load *l = &v->load[i];
    if (l->kind != CFG_LOAD_RECOIL_PULSE) continue;
    snprintf(lab, n, "fire at %.4g s (recoil %.3g kN, %.3g ms)", l->u.recoil.fire_time_s,
             l->u.recoil.peak_force_N / 1e3, l->u.recoil.duration_s * 1e3);
    *mk = (report_marker){l->u.recoil.fire_time_s, lab, 0xCF222E, 1};
    return mk;
  }
  return NULL;
}

static int fig_time(const run_result *r, run_figs *f, size_t n, px_err *err) {
  char title[400];
  const char *cn = r->cfg.name;
  const trace *a = &r->model[0].out;
  snprintf(title, sizeof title, "Fig. 5: base excitation at the wheel (%s)", cn);
  report_plot p = {.title = title, .xlabel = "time t (s)", .ylabel = "terrain Y (m)", .nseries = 1};
  p.series[0] = (report_series){a->col[TR_T], a->col[TR_Y], a->n, 0, "terrain Y(t)", 0, 0};
  if (!(f->svg[0] = run_plot(&p, cn, 0, err))) return 1;
  report_marker fire;
  char fire_lab[128];
  const report_marker *fm = fire_marker(r, &fire, fire_lab, sizeof fire_lab);
  snprintf(title, sizeof title, "Fig. 6a: sprung mass pitch angle (%s)", cn);
  if (!(f->svg[1] = overlay(r, TR_THETA, 0, n, 0, title, "pitch theta (rad)", 1, fm, err)))
    return 1;
  snprintf(title, sizeof title, "Fig. 6b: sprung mass pitch acceleration (%s)", cn);
  if (!(f->svg[2] =
            overlay(r, TR_THETA_DD, 0, n, 0, title, "pitch acceleration (rad/s²)", 2, fm, err)))
    return 1;
  size_t i0, i1;
  double tp;
  if (zoom_range(r, n, 0, &i0, &i1, &tp)) {
    snprintf(title, sizeof title, "Fig. 6b zoomed: +-%.3g s around the peak at t = %.4g s (%s)",
             ZOOM_HALF_S, tp, cn);
    if (!(f->svg[3] = overlay(r, TR_THETA_DD, i0, i1, 1, title, "pitch acceleration (rad/s²)", 3,
                              NULL, err)))
      return 1;
  }
  const cmp_channel *h = run_channel(r, "theta_ddot_rad_s2");
  if (h && zoom_range(r, n, 1, &i0, &i1, &tp)) {
    char lab[96];
    snprintf(title, sizeof title,
             "Fig. 6b zoomed at the largest deviation: +-%.3g s around t = %.4g s (%s)",
             ZOOM_HALF_S, tp, cn);
    snprintf(lab, sizeof lab, "largest |ode - analytic| %.3g rad/s²", h->max_abs_err);
    report_marker mk = {tp, lab, 0xCC79A7, 1};
    if (!(f->svg[11] = overlay(r, TR_THETA_DD, i0, i1, 1, title, "pitch acceleration (rad/s²)", 11,
                               &mk, err)))
      return 1;
  }
  snprintf(title, sizeof title, "Arm angle phi (%s)", cn);
  if (!(f->svg[7] = overlay(r, TR_PHI, 0, n, 0, title, "arm angle phi (rad)", 7, fm, err)))
    return 1;
  snprintf(title, sizeof title, "Tyre force and contact state (%s)", cn);
  if (!(f->svg[8] = tyre(r, n, title, 8, err))) return 1;
  return 0;
}

static int fig_compare(const run_result *r, run_figs *f, px_err *err) {
  char title[400];
  const char *cn = r->cfg.name;
  const cmp_channel *h = run_channel(r, "theta_ddot_rad_s2"), *th = run_channel(r, "theta_rad");
  if (h && r->pair[0].cmp.npsd > 1 && !(f->svg[4] = psd(r, h, f->note[4], sizeof f->note[4], err)))
    return 1;
  if (h && r->pair[0].cmp.welch_len >= 4 &&
      !(f->svg[13] = transmissibility(r, f->note[13], sizeof f->note[13], err)) && err->code)
    return 1;
  const cmp_channel *d[2] = {h, th};
  char diff[160]; /* test - reference */
  snprintf(diff, sizeof diff, "%s - %s", r->model[r->pair[0].test].ops->name,
           r->model[r->pair[0].ref].ops->name);
  const char *q[2] = {"pitch acceleration", "pitch angle"};
  for (int k = 0; k < 2; k++) {
    if (!d[k] || !d[k]->ref_y || !r->pair[0].cmp.t_s) continue;
    snprintf(title, sizeof title, "Difference of the models' %s: %s, in its tube (%s)", q[k], diff,
             cn);
    run_fig_spec s = {cn, 5 + k, title, q[k], NULL, NULL, diff};
    if (!(f->svg[5 + k] = run_fig_difference(&r->pair[0].cmp, d[k], &s, f->note[5 + k],
                                             sizeof f->note[5 + k], err)))
      return 1;
  }
  if (!h || r->pair[0].cmp.npsd <= 1) return 0;
  const cmp_channel *hh = h;
  double flim = run_psd_limit(&r->pair[0].cmp, highest_mode(&r->modes));
  snprintf(title, sizeof title, "Coherence of the models' pitch acceleration (%s)", cn);
  fig_labels l = labels_of(r);
  run_fig_spec s = {cn, 9, title, "pitch acceleration", l.ref, l.test, NULL};
  if (hh->coherence && !(f->svg[9] = run_fig_coherence(&r->pair[0].cmp, hh, &s, flim, err)))
    return 1;
  snprintf(title, sizeof title, "One-third-octave bands of pitch acceleration (%s)", cn);
  s.fig = 10, s.title = title;
  if (hh->ref_band_rms && r->pair[0].cmp.nband &&
      !(f->svg[10] = run_fig_bands(&r->pair[0].cmp, hh, &s, flim, err)))
    return 1;
  snprintf(title, sizeof title,
           "The one-third-octave gate: band level differences of pitch "
           "acceleration (%s)",
           cn);
  s.fig = 12, s.title = title;
  if (hh->ref_band_rms && r->pair[0].cmp.nband &&
      !(f->svg[12] = run_fig_band_diff(&r->pair[0].cmp, hh, &s, flim, f->note[12],
                                       sizeof f->note[12], err)) &&
      err->code)
    return 1;
  return 0;
}

int run_figures(const run_result *r, run_figs *f, px_err *err) {
  memset(f, 0, sizeof *f);
  captions(r, f);
  size_t n = r->model[0].out.n < r->model[1].out.n ? r->model[0].out.n : r->model[1].out.n;
  if (fig_time(r, f, n, err) || fig_compare(r, f, err)) {
    run_figs_free(f);
    return err->code ? err->code : PX_ERUN;
  }
  return PX_OK;
}

void run_figs_free(run_figs *f) {
  for (int i = 0; i < RUN_NFIG; i++)
    free(f->svg[i]);
  memset(f, 0, sizeof *f);
}
