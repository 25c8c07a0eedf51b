/* The reports of `pitchx run`: traces, report.json (schema pitchx-report/2, see
 * reports/schema/report.schema.json), junit.xml, report.md and report.html with the figures
 * of pages/report_figures.c (the paper's Fig. 5, 6a, 6b, 6c/d and what a reviewer needs
 * besides: the peak zoomed, the differences in their tubes, phi, the tyre, coherence and
 * the one-third-octave bands). */
#include "pages.h"
#include "pages_internal.h"
#include "report.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* the engines' own libraries and versions, from the registry's tables (models/) */
void run_libraries(run_libs *l) {
  l->n = 0;
  for (size_t k = 0; k < model_count() && l->n < sizeof l->name / sizeof l->name[0]; k++) {
    const model_ops *m = model_at(k);
    const char *lib = MODEL_OP2(m, library) ? m->library : m->name;
    int seen = 0;
    for (size_t i = 0; i < l->n && !seen; i++)
      seen = strcmp(l->name[i], lib) == 0;
    if (seen) continue;
    l->name[l->n] = lib;
    l->version[l->n] = m->engine_version();
    size_t u = 0;
    for (const char *c = lib; *c && u + 1 < sizeof l->key[0]; c++)
      l->key[l->n][u++] = (char)tolower((unsigned char)*c);
    snprintf(l->key[l->n] + u, sizeof l->key[0] - u, "_version");
    l->n++;
  }
}

char *run_versions_words(char *buf, size_t n) {
  run_libs l;
  run_libraries(&l);
  size_t u = 0;
  buf[0] = '\0';
  for (size_t i = 0; i < l.n && u < n; i++)
    u += (size_t)snprintf(buf + u, n - u, "%s%s %s", i ? ", " : "", l.name[i], l.version[i]);
  return buf;
}

const cmp_channel *run_channel(const run_result *r, const char *name) {
  for (size_t i = 0; i < r->pair[0].cmp.nchan; i++)
    if (strcmp(r->pair[0].cmp.chan[i].name, name) == 0) return &r->pair[0].cmp.chan[i];
  return NULL;
}

/* ---------------------------------------------------------------- report.json */

typedef struct visit_ctx {
  report_json *j;
  char section[32];
  int open;
} visit_ctx;

static void visit_resolved(void *user, const char *section, const char *key, const char *value,
                           int is_default) {
  (void)is_default;
  visit_ctx *v = user;
  if (!v->open || strcmp(v->section, section) != 0) {
    if (v->open) report_json_end_object(v->j);
    report_json_key(v->j, section);
    report_json_begin_object(v->j);
    snprintf(v->section, sizeof v->section, "%s", section);
    v->open = 1;
  }
  /* numbers as JSON numbers (the shortest text that reads back: 0.35), the rest as text */
  char *end = NULL;
  int number = cfg_key_is_number(section, key);
  errno = 0;
  long long i = number ? strtoll(value, &end, 10) : 0;
  if (number && end != value && *end == '\0' && errno == 0) {
    report_json_kv_int(v->j, key, i); /* a count or a seed, exact */
    return;
  }
  double x = number ? strtod(value, &end) : NAN;
  if (number && end != value && *end == '\0' && isfinite(x))
    report_json_kv_number(v->j, key, x);
  else
    report_json_kv_string(v->j, key, value);
}

/* uni: a unilateral tyre, where kt (Y - z1) < 0 is lift-off, never a force: the tyre's force
 * stays >= 0, and the rows are reported as the lift-off fraction and the largest gap */
void run_json_stat_counts(report_json *j, const char *prefix, const run_stats *st) {
  static const char *const names[7] = {"steps",      "rhs_evals",   "jac_evals", "err_fails",
                                       "conv_fails", "root_events", "restarts"};
  long v[7] = {-1, -1, -1, -1, -1, -1, -1};
  if (st) {
    const long w[7] = {st->steps,      st->rhs_evals,   st->jac_evals, st->err_fails,
                       st->conv_fails, st->root_events, st->restarts};
    memcpy(v, w, sizeof v);
  }
  for (int i = 0; i < 7; i++) {
    char key[96];
    snprintf(key, sizeof key, "%.60s%s", prefix, names[i]);
    report_json_kv_int(j, key, v[i]);
  }
}

void run_json_more_pairs(report_json *j, const char *key, const run_result *r,
                         run_pair_members members) {
  report_json_key(j, key);
  report_json_begin_array(j);
  for (size_t p = 1; p < r->npair; p++) {
    const run_pair *q = &r->pair[p];
    report_json_begin_object(j);
    report_json_kv_string(j, "reference", r->model[q->ref].ops->name);
    report_json_kv_string(j, "test", r->model[q->test].ops->name);
    report_json_kv_bool(j, "gated", q->gated);
    members(j, r, q);
    report_json_end_object(j);
  }
  report_json_end_array(j);
}

static void json_stats(report_json *j, const char *method, const run_stats *st, size_t rows,
                       int det, int uni, double kt) {
  report_json_begin_object(j);
  report_json_kv_string(j, "method", method);
  run_json_stat_counts(j, "", st);
  if (st->rejected >= 0) { /* an engine with an adaptive step ([mbd] step = adaptive) */
    report_json_kv_int(j, "rejected_steps", st->rejected);
    report_json_kv_number(j, "step_min_s", st->step_min_s);
    report_json_kv_number(j, "step_max_s", st->step_max_s);
  }
  report_json_kv_number(j, "settle_s", st->settle_s);
  report_json_kv_number(j, "wall_s", det ? 0.0 : st->wall_s);
  report_json_kv_int(j, "rows", (long long)rows);
  report_json_kv_number(j, "tire_tensile_fraction", uni ? 0.0 : tire_summary_fraction(&st->tire));
  report_json_kv_number(j, "min_tire_force_N",
                        uni ? fmax(0.0, st->tire.min_force_N) : st->tire.min_force_N);
  if (uni) {
    report_json_kv_number(j, "tire_liftoff_fraction", tire_summary_fraction(&st->tire));
    report_json_kv_number(j, "max_liftoff_gap_m", fmax(0.0, -st->tire.min_force_N) / kt);
  }
  report_json_kv_number(j, "max_tire_force_N", st->tire.max_force_N);
  report_json_end_object(j);
}

/* the unit of a criterion's measured value and tolerance */
static const char *crit_unit(int kind) {
  return kind == CMP_K_BAND ? "dB" : "1";
}

static void json_window(report_json *j, const cmp_result *c) {
  report_json_begin_object(j);
  report_json_kv_number(j, "start_s", c->t0_s);
  report_json_kv_number(j, "end_s", c->t1_s);
  report_json_kv_int(j, "samples", (long long)c->n);
  report_json_kv_number(j, "dt_s", c->dt_s);
  report_json_kv_string(
      j, "resampled",
      c->resampled == CMP_RESAMPLE_NONE   ? "no"
      : c->resampled == CMP_RESAMPLE_TEST ? "test low-passed onto the reference grid (the coarser)"
      : c->resampled == CMP_RESAMPLE_REF  ? "reference low-passed onto the test grid (the coarser)"
                                          : "both interpolated linearly onto a uniform grid");
  report_json_kv_number(j, "anti_alias_cutoff_Hz", c->aa_cutoff_Hz);
  report_json_kv_number(j, "welch_segment_s", c->welch_seg_s);
  report_json_kv_int(j, "welch_segments", (long long)c->welch_nseg);
  report_json_kv_number(j, "psd_resolution_Hz", c->df_Hz);
  report_json_end_object(j);
}

/* 1 past the horizontal / in tension, 0 not, -1 unknown: true, false, null */
static void kv_flag(report_json *j, const char *key, int v) {
  report_json_key(j, key);
  if (v < 0)
    report_json_null(j);
  else
    report_json_bool(j, v);
}

static void json_side_state(report_json *j, const char *key, double th, double ph, int arm,
                            int ten) {
  report_json_key(j, key);
  report_json_begin_object(j);
  report_json_kv_number(j, "theta_rad", th);
  report_json_kv_number(j, "phi_rad", ph);
  kv_flag(j, "arm_past_horizontal", arm);
  kv_flag(j, "tyre_in_tension", ten);
  report_json_end_object(j);
}

/* the first time the channel leaves its tube, the state there, the verdict before it; null
 * when it never does (or is not gated) */
static void json_divergence(report_json *j, const cmp_channel *h) {
  report_json_key(j, "divergence");
  if (!h->criteria || !isfinite(h->t_diverge_s)) {
    report_json_null(j);
    return;
  }
  report_json_begin_object(j);
  report_json_kv_number(j, "t_diverge_s", h->t_diverge_s);
  json_side_state(j, "reference", h->div_ref_theta, h->div_ref_phi, h->div_ref_arm_up,
                  h->div_ref_tension);
  json_side_state(j, "test", h->div_test_theta, h->div_test_phi, h->div_test_arm_up,
                  h->div_test_tension);
  report_json_key(j, "before");
  report_json_begin_object(j);
  int judged = h->before_status == PX_OK || h->before_status == PX_FAIL;
  report_json_kv_number(j, "end_s", judged ? h->before_end_s : NAN);
  report_json_kv_string(j, "verdict",
                        !judged                     ? "not judged"
                        : h->before_status == PX_OK ? "pass"
                                                    : "fail");
  report_json_end_object(j);
  report_json_end_object(j);
}

static void json_bands(report_json *j, const cmp_result *c, const cmp_channel *h) {
  report_json_key(j, "third_octave_bands");
  report_json_begin_array(j);
  for (size_t k = 0; k < c->nband && h->ref_band_rms; k++) {
    report_json_begin_object(j);
    report_json_kv_number(j, "centre_Hz", c->band_centre_Hz[k]);
    report_json_kv_number(j, "rms_ref", h->ref_band_rms[k]);
    report_json_kv_number(j, "rms_test", h->test_band_rms[k]);
    report_json_kv_number(j, "rel_diff", h->band_rel[k]);
    report_json_kv_number(j, "level_diff_dB",
                          h->ref_band_rms[k] > 0 && h->test_band_rms[k] > 0
                              ? 20 * log10(h->test_band_rms[k] / h->ref_band_rms[k])
                              : NAN);
    report_json_end_object(j);
  }
  report_json_end_array(j);
  report_json_kv_int(j, "bands_with_energy", (long long)h->band_energy);
  report_json_kv_number(j, "band_max_level_diff_dB", h->band_max_dB);
  report_json_kv_number(j, "band_worst_Hz", h->band_worst_Hz);
}

static void json_channel_time(report_json *j, const cmp_channel *h) {
  report_json_kv_string(j, "name", h->name);
  report_json_kv_string(j, "test_name", h->test_name);
  report_json_kv_bool(j, "gated", h->criteria);
  report_json_kv_number(j, "scale", h->scale);
  report_json_kv_number(j, "peak_ref", h->ref_peak_abs);
  report_json_kv_number(j, "peak_test", h->test_peak_abs);
  report_json_kv_number(j, "peak_rel_diff", h->peak_rel);
  report_json_kv_number(j, "t_peak_ref_s", h->t_ref_peak_s);
  report_json_kv_number(j, "t_peak_test_s", h->t_test_peak_s);
  report_json_kv_number(j, "rms_ref", h->ref_rms);
  report_json_kv_number(j, "rms_test", h->test_rms);
  report_json_kv_number(j, "rms_rel_diff", h->rms_rel);
  report_json_kv_number(j, "ref_sd", h->ref_sd);
  report_json_kv_number(j, "test_sd", h->test_sd);
  report_json_kv_number(j, "max_abs_err", h->max_abs_err);
  report_json_kv_number(j, "t_max_abs_err_s", h->t_max_abs_err_s);
  report_json_kv_number(j, "rms_err", h->rms_err);
  report_json_kv_number(j, "abs_floor_channel_unit", h->abs_floor);
  report_json_kv_bool(j, "within_floor", h->within_floor);
  report_json_kv_number(j, "nrmse", h->nrmse);
  report_json_kv_number(j, "correlation", h->corr);
  report_json_kv_number(j, "lag_s", h->lag_s);
  report_json_kv_number(j, "coherence_weighted", h->coherence_weighted);
  report_json_kv_number(j, "tube_width", h->tube_width);
  report_json_kv_int(j, "tube_points", (long long)h->tube_points);
  report_json_kv_int(j, "tube_outside", (long long)h->tube_outside);
  report_json_kv_number(j, "tube_inside_frac", h->tube_inside_frac);
  report_json_kv_number(j, "tube_use", h->tube_use);
  report_json_kv_number(j, "tube_worst", h->tube_worst);
  report_json_kv_number(j, "t_tube_worst_s", h->t_tube_worst_s);
}

static void json_channel(report_json *j, const cmp_result *c, const cmp_channel *h) {
  report_json_begin_object(j);
  json_channel_time(j, h);
  report_json_key(j, "psd_peaks");
  report_json_begin_array(j);
  for (int k = 0; k < h->nref_peaks; k++) {
    report_json_begin_object(j);
    report_json_kv_number(j, "ref_Hz", h->ref_peak_Hz[k]);
    report_json_kv_number(j, "test_Hz", h->peak_match_Hz[k]);
    report_json_kv_number(j, "freq_rel_diff", h->peak_freq_rel[k]);
    report_json_kv_number(j, "ref_psd", h->ref_peak_psd[k]);
    report_json_end_object(j);
  }
  report_json_end_array(j);
  json_bands(j, c, h);
  json_divergence(j, h);
  report_json_end_object(j);
}

static void json_criteria(report_json *j, const cmp_result *c) {
  report_json_key(j, "criteria");
  report_json_begin_array(j);
  for (size_t i = 0; i < c->ncrit; i++) {
    const cmp_criterion *k = &c->crit[i];
    char words[512];
    run_criterion_sentence(c, k, words, sizeof words);
    report_json_begin_object(j);
    report_json_kv_string(j, "name", k->name);
    report_json_kv_string(j, "channel", k->channel);
    report_json_kv_string(j, "kind",
                          k->kind >= 0 && k->kind < CMP_K_N ? cmp_kind_names[k->kind] : "unknown");
    report_json_kv_number(j, "measured", k->value);
    report_json_kv_number(j, "tolerance", k->tolerance);
    report_json_kv_string(j, "unit", crit_unit(k->kind));
    report_json_kv_number(j, "margin", k->margin);
    if (k->abs_floor > 0) { /* a ride gate's absolute floor (docs/ride.md) */
      report_json_kv_number(j, "abs_floor", k->abs_floor);
      report_json_kv_string(j, "abs_floor_unit", k->abs_floor_unit);
    }
    report_json_kv_bool(j, "passed", k->pass);
    report_json_kv_string(j, "sentence", words);
    report_json_kv_string(j, "message", k->message);
    report_json_end_object(j);
  }
  report_json_end_array(j);
}

void run_json_comparison(report_json *j, const cmp_result *c) {
  report_json_begin_object(j);
  report_json_key(j, "window");
  json_window(j, c);
  report_json_key(j, "left_out");
  report_json_begin_array(j);
  for (size_t i = 0; i < c->nleft; i++) {
    report_json_begin_object(j);
    report_json_kv_string(j, "name", c->left[i].name);
    report_json_kv_string(j, "only_in", c->left[i].side == CMP_SIDE_REF ? "reference" : "test");
    report_json_end_object(j);
  }
  report_json_end_array(j);
  report_json_key(j, "channels"); /* keyed by the reference's channel name */
  report_json_begin_object(j);
  for (size_t i = 0; i < c->nchan; i++) {
    report_json_key(j, c->chan[i].name);
    json_channel(j, c, &c->chan[i]);
  }
  report_json_end_object(j);
  json_criteria(j, c);
  char words[1024];
  run_verdict_words(c, words, sizeof words);
  report_json_kv_string(j, "summary", words);
  run_divergence_sentence(c, "reference", "test", words, sizeof words);
  report_json_key(j, "divergence");
  if (words[0])
    report_json_string(j, words);
  else
    report_json_null(j);
  report_json_kv_string(j, "verdict", c->status == PX_OK ? "pass" : "fail");
  report_json_end_object(j);
}

/* the top-level status and verdict every report.json carries: "ok" and "pass" or "fail" */
void run_json_outcome(report_json *j, int verdict) {
  report_json_kv_string(j, "status", "ok");
  report_json_kv_string(j, "verdict", verdict == PX_OK ? "pass" : "fail");
}

void run_json_header(report_json *j, const char *command, int det) {
  report_json_kv_string(j, "schema_version", "pitchx-report/2");
  report_json_kv_string(j, "pitchx_version", px_version());
  run_libs l;
  run_libraries(&l);
  for (size_t i = 0; i < l.n; i++)
    report_json_kv_string(j, l.key[i], l.version[i]);
  report_json_kv_bool(j, "deterministic", det);
  report_json_kv_string(j, "command", command);
}

/* DIR/NAME opened through px_out: the preamble of every report file written into a folder */
int run_out_open(px_out *o, const char *dir, const char *name, px_err *err) {
  char path[4400];
  int rc = px_path_join(path, sizeof path, dir, name, err);
  return rc ? rc : px_out_open(o, path, err);
}

/* DIR/NAME opened through px_out as a JSON document, its top-level object begun */
int run_json_open_named(px_out *o, report_json *j, const char *dir, const char *name, px_err *err) {
  int rc = run_out_open(o, dir, name, err);
  if (rc) return rc;
  report_json_init(j, o->f);
  report_json_begin_object(j);
  return PX_OK;
}

int run_json_open(px_out *o, report_json *j, const char *dir, px_err *err) {
  return run_json_open_named(o, j, dir, "report.json", err);
}

void run_json_config_ref(report_json *j, const char *name, const char *source) {
  report_json_key(j, "config");
  report_json_begin_object(j);
  report_json_kv_string(j, "name", name);
  report_json_kv_string(j, "source", source);
  report_json_end_object(j);
}

size_t run_junit_props(report_kv props[RUN_JUNIT_MAXPROPS], const char *name, const char *source) {
  static run_libs l; /* the strings the props point to */
  run_libraries(&l);
  size_t n = 0;
  props[n++] = (report_kv){"config", name};
  props[n++] = (report_kv){"source", source};
  props[n++] = (report_kv){"pitchx_version", px_version()};
  for (size_t i = 0; i < l.n && n < RUN_JUNIT_MAXPROPS; i++)
    props[n++] = (report_kv){l.key[i], l.version[i]};
  return n;
}

/* DIR/report.html opened through px_out, the page begun with title as its title and heading */
int run_html_open(px_out *o, report_html *h, const char *dir, const char *title, px_err *err) {
  int rc = run_out_open(o, dir, "report.html", err);
  if (rc) return rc;
  report_html_begin(h, o->f, title);
  report_html_heading(h, 1, title);
  return PX_OK;
}

/* ---------------------------------------------------------------- the models of a run */

/* the method a model ran with, for "runs": its table's word, else the table's name */
const char *run_model_method(const run_model *m, const cfg_config *c) {
  const char *(*method)(const cfg_config *) = MODEL_OP2(m->ops, method);
  return method ? method(c) : m->ops->name;
}

/* one model's settlement object in "equilibrium": the engine's own record as its table gives
 * it, else the angles and the residual every engine gives */
/* why a run has no modes: its reference's table has no linear_modes operation */
static void no_modes_words(const run_result *r, char *buf, size_t n) {
  snprintf(buf, n,
           "No linearized modes: the reference model %s gives none (its table has no "
           "linear_modes operation), so no mode is listed or marked on the spectrum, and the "
           "noise floors are abs_floor alone.",
           r->model[0].ops->name);
}

static void json_model_eq(report_json *j, const run_result *r, size_t k) {
  run_json_model_eq(j, r->model[k].ops, &r->model[k].eq);
}

static void json_eq_difference(report_json *j, const model_eq *e, const model_eq *ref) {
  report_json_begin_object(j);
  report_json_kv_number(j, "theta_rad", e->theta - ref->theta);
  report_json_kv_number(j, "phi_rad", e->phi - ref->phi);
  report_json_kv_number(j, "theta_deg", (e->theta - ref->theta) * 180 / M_PI);
  report_json_kv_number(j, "phi_deg", (e->phi - ref->phi) * 180 / M_PI);
  report_json_end_object(j);
}

/* "models" (with more than two): each model's name, engine version and role */
static void json_models(report_json *j, const run_result *r) {
  report_json_key(j, "models");
  report_json_begin_array(j);
  for (size_t k = 0; k < r->nmodel; k++) {
    report_json_begin_object(j);
    report_json_kv_string(j, "name", r->model[k].ops->name);
    report_json_kv_string(j, "engine_version", r->model[k].ops->engine_version());
    report_json_kv_string(j, "role", k ? "test" : "reference");
    report_json_end_object(j);
  }
  report_json_end_array(j);
}

static void comparison_members(report_json *j, const run_result *r, const run_pair *q) {
  (void)r;
  report_json_key(j, "comparison");
  run_json_comparison(j, &q->cmp);
}

/* "more_comparisons" (with more than two models): every pair after the first */
void run_json_more_comparisons(report_json *j, const run_result *r) {
  run_json_more_pairs(j, "more_comparisons", r, comparison_members);
}

/* the suspension element in words when it is not the paper's torsion bar: 0 (nothing said) for
 * a torsion bar, so that its reports stay as they were */
static int suspension_sentence(const cfg_config *c, char *buf, size_t n) {
  const cfg_station *s = &c->vehicle.station[0];
  if (s->element != CFG_ELEMENT_HYDROGAS) return 0;
  const cfg_hydrogas *g = &s->hg;
  snprintf(buf, n,
           "Suspension: the hydro-gas strut of [hydrogas] in place of the torsion bar "
           "(station.suspension = hydrogas; docs/model.md, \"The hydro-gas strut\"): piston "
           "%.6g m^2, gas %.6g m^3 charged to %.6g MPa (absolute), polytropic index %.3g, bleed "
           "%.6g N s/m, orifice %.6g / %.6g N s^2/m^2 (compression / rebound), anchors r = %.6g "
           "m at %.6g deg and C - P = (%.6g, %.6g) m, l0 = %.4f m; the element column is "
           "strut_torque_Nm, its moment on the arm.",
           g->A, g->V0, g->p0 * 1e-6, g->n, g->c_lin, g->K_comp, g->K_reb, g->r,
           g->delta * 180.0 / M_PI, g->cx, g->cz, cfg_hydrogas_length(g, s->alpha, 0.0));
  return 1;
}

/* the members of one reading's report, inside an open object */
void run_json_run_members(report_json *j, const run_result *r, int det) {
  const cfg_config *c = &r->cfg;
  report_json_key(j, "config");
  report_json_begin_object(j);
  report_json_kv_string(j, "name", c->name);
  report_json_kv_string(j, "source", c->source);
  report_json_key(j, "resolved");
  report_json_begin_object(j);
  visit_ctx v = {j, "", 0};
  cfg_visit(c, visit_resolved, &v);
  if (v.open) report_json_end_object(j);
  report_json_end_object(j);
  report_json_key(j, "assumptions");
  report_json_begin_array(j);
  char line[512];
  if (c->vehicle.hull.I_assumed) {
    snprintf(line, sizeof line,
             "pitch_inertia_kgm2 not given: I = m L^2/3 = %.6g kg m^2 assumed (uniform body "
             "about its end)",
             c->vehicle.hull.I);
    report_json_string(j, line);
  }
  report_json_string(j, c->vehicle.station[0].tire == CFG_TIRE_BILATERAL
                            ? "tyre: bilateral linear spring as in the paper (it can pull)"
                            : "tyre: unilateral spring (it only pushes)");
  char susp[1024];
  if (suspension_sentence(c, susp, sizeof susp)) report_json_string(j, susp);
  if (c->terrain.profile == CFG_PROF_APG)
    report_json_string(j, "the paper's APG profile is not published: apg is a stand-in, the "
                          "measured KRC 1.5-inch RMS course");
  for (size_t k = 0; k < r->nmodel; k++) { /* each engine's own (its table's assumption) */
    void (*said)(const cfg_config *, char *, size_t) = MODEL_OP3(r->model[k].ops, assumption);
    line[0] = '\0';
    if (said) said(c, line, sizeof line);
    if (line[0]) report_json_string(j, line);
  }
  report_json_end_array(j);
  report_json_key(j, "warnings");
  report_json_begin_array(j);
  for (int i = 0; i < c->nwarnings; i++)
    report_json_string(j, c->warnings[i]);
  if (r->model[0].eq.note[0]) report_json_string(j, r->model[0].eq.note);
  report_json_end_array(j);
  report_json_end_object(j);

  report_json_key(j, "terrain");
  report_json_begin_object(j);
  report_json_kv_string(j, "description", r->tr.description);
  report_json_kv_int(j, "samples", (long long)r->tr.n);
  report_json_kv_number(j, "speed_m_s", r->tr.v);
  report_json_kv_number(j, "start_m", r->tr.start_m);
  report_json_end_object(j);

  report_json_key(j, "equilibrium");
  report_json_begin_object(j);
  for (size_t k = 0; k < r->nmodel; k++) {
    report_json_key(j, r->model[k].ops->name);
    json_model_eq(j, r, k);
  }
  for (size_t k = 1; k < r->nmodel; k++) { /* each engine's against the reference's */
    if (k == 2) {
      report_json_key(j, "differences");
      report_json_begin_object(j);
    }
    report_json_key(j, k == 1 ? "difference" : r->model[k].ops->name);
    json_eq_difference(j, &r->model[k].eq, &r->model[0].eq);
  }
  if (r->nmodel > 2) report_json_end_object(j);
  report_json_end_object(j);

  if (r->has_modes) report_json_kv_bool(j, "modes_stable", r->modes.stable);
  report_json_key(j, "modes");
  run_json_modes(j, &r->modes); /* [] without them, and modes_note says why */
  if (!r->has_modes) {
    char why[256];
    no_modes_words(r, why, sizeof why);
    report_json_kv_string(j, "modes_note", why);
  }

  report_json_key(j, "runs");
  report_json_begin_object(j);
  for (size_t k = 0; k < r->nmodel; k++) {
    const run_model *m = &r->model[k];
    report_json_key(j, m->ops->name);
    json_stats(j, run_model_method(m, c), &m->st, m->out.n, det,
               c->vehicle.station[0].tire == CFG_TIRE_UNILATERAL, c->vehicle.station[0].kt);
  }
  report_json_end_object(j);

  if (r->nmodel > 2) json_models(j, r);
  report_json_key(j, "comparison");
  run_json_comparison(j, &r->pair[0].cmp);
  if (r->nmodel > 2) run_json_more_comparisons(j, r);
  run_triangle t;
  if (r->nmodel > 2 && run_triangle_of(r, &t)) run_json_triangle(j, r, &t);
  run_json_ride(j, r);
  run_json_recoil(j, r);

  report_json_key(j, "timing");
  report_json_begin_object(j);
  report_json_kv_number(j, "settle_s", det ? 0 : r->t_settle_s);
  for (size_t k = 0; k < r->nmodel; k++) {
    char key[64];
    snprintf(key, sizeof key, "%s_run_s", r->model[k].ops->name);
    report_json_kv_number(j, key, det ? 0 : r->model[k].t_run_s);
  }
  report_json_kv_number(j, "compare_s", det ? 0 : r->t_compare_s);
  report_json_end_object(j);
}

static int write_json(const run_result *r, const char *path, int det, px_err *err) {
  px_out o;
  int rc = px_out_open(&o, path, err);
  if (rc) return rc;
  report_json j;
  report_json_init(&j, o.f);
  report_json_begin_object(&j);
  run_json_header(&j, "run", det);
  run_json_outcome(&j, r->verdict);
  run_json_run_members(&j, r, det);
  report_json_end_object(&j);
  rc = report_json_finish(&j, err);
  return px_out_finish(&o, rc, err);
}

/* ---------------------------------------------------------------- junit.xml */

size_t run_junit_cmp_cases(const cmp_result *c, const char *cls, report_case *cases, size_t max,
                           run_case_text *text, int info, double time_s) {
  size_t n = 0;
  for (size_t i = 0; i < c->ncrit && n < max; i++, n++) {
    const cmp_criterion *k = &c->crit[i];
    run_case_text *t = &text[n];
    char words[512];
    run_criterion_sentence(c, k, words, sizeof words);
    snprintf(t->cls, sizeof t->cls, "%s", cls);
    snprintf(t->name, sizeof t->name, "%s.%s", k->channel, k->name);
    if (info)
      snprintf(t->sentence, sizeof t->sentence, "information only, not gated: %s: %s",
               k->pass ? "PASS" : "FAIL", words);
    else
      snprintf(t->sentence, sizeof t->sentence, "%s", words);
    cases[n] =
        (report_case){t->cls,     t->name, k->pass, k->value, k->tolerance, crit_unit(k->kind),
                      k->message, time_s,  info,    0,        t->sentence};
  }
  return n;
}

/* every pair's cases, the first pair's first: the engines against the reference under
   pitchx.CONFIG.TEST_vs_REF (gated unless info), the pairs of engines the same way, always
   information only */
size_t run_junit_cases(const run_result *r, report_case *cases, size_t max, run_case_text *text,
                       int info, int det) {
  size_t n = 0;
  for (size_t p = 0; p < r->npair && n < max; p++) {
    const run_pair *q = &r->pair[p];
    char cls[256];
    snprintf(cls, sizeof cls, "pitchx.%s.%s_vs_%s", r->cfg.name, r->model[q->test].ops->name,
             r->model[q->ref].ops->name);
    n += run_junit_cmp_cases(&q->cmp, cls, cases + n, max - n, text + n, info || !q->gated,
                             det ? 0 : r->t_compare_s);
  }
  return n;
}

static int write_junit(const run_result *r, const char *path, int det, px_err *err) {
  size_t max = RUN_JUNIT_PAIR_CASES * (r->npair ? r->npair : 1);
  report_case *cases = calloc(max, sizeof *cases);
  run_case_text *text = calloc(max, sizeof *text);
  int rc = PX_OK;
  px_out o;
  if (!cases || !text) {
    rc = px_errorf(err, PX_ERUN, "report: out of memory");
    goto done;
  }
  size_t n = run_junit_cases(r, cases, max, text, 0, det);
  report_kv props[RUN_JUNIT_MAXPROPS + RUN_JUNIT_TRIPROPS];
  size_t np = run_junit_props(props, r->cfg.name, r->cfg.source);
  run_triangle t;
  if (r->nmodel > 2) np += run_junit_triangle_props(r, &t, props + np);
  report_suite s = {r->cfg.name, cases, n, props, np};
  if ((rc = px_out_open(&o, path, err))) goto done;
  rc = report_junit_write_suites(o.f, "pitchx", &s, 1, det ? 0 : time(NULL), det, err);
  rc = px_out_finish(&o, rc, err);
done:
  free(cases);
  free(text);
  return rc;
}

/* ---------------------------------------------------------------- tables shared by md/html */

static void fmt(char *b, size_t n, const char *f, double v) {
  if (!isfinite(v))
    snprintf(b, n, "n/a");
  else
    snprintf(b, n, f, v);
}

/* rows: quantity, analytic, ode, deviation; cells out[nrows][4][64], cells[k] = cell[k] for
 * each of the 4 maxrows cells (a table's cells) */
size_t run_summary_rows(const cmp_result *c, char (*cell)[64], const char **cells, size_t maxrows) {
  const cmp_channel *h = NULL;
  for (size_t i = 0; i < c->nchan && !h; i++)
    if (strcmp(c->chan[i].name, "theta_ddot_rad_s2") == 0) h = &c->chan[i];
  size_t n = 0;
  for (size_t k = 0; k < 4 * maxrows; k++)
    cells[k] = cell[k];
  if (!h || maxrows < 2) return 0;
  snprintf(cell[0], 64, "peak pitch acceleration |θ̈| (rad/s²)");
  fmt(cell[1], 64, "%.4f", h->ref_peak_abs);
  fmt(cell[2], 64, "%.4f", h->test_peak_abs);
  fmt(cell[3], 64, "%+.4f %%", 100 * h->peak_rel);
  n++;
  snprintf(cell[4], 64, "RMS pitch acceleration θ̈ (rad/s²)");
  fmt(cell[5], 64, "%.4f", h->ref_rms);
  fmt(cell[6], 64, "%.4f", h->test_rms);
  fmt(cell[7], 64, "%+.4f %%", 100 * h->rms_rel);
  n++;
  return n;
}

/* ---------------------------------------------------------------- report.md */

/* the name of pair p's reference (side 0) or test (side 1) */
static const char *pair_name(const run_result *r, size_t p, int side) {
  return r->model[side ? r->pair[p].test : r->pair[p].ref].ops->name;
}

/* "REF vs TEST" and whether it is gated */
static void pair_title(const run_result *r, size_t p, char *buf, size_t n) {
  snprintf(buf, n, "%s vs %s (%s)", pair_name(r, p, 1), pair_name(r, p, 0),
           r->pair[p].gated ? "gated: an engine against the reference"
                            : "information only: two engines, not gated");
}

/* with more than two models: which run, and what is gated */
static void models_sentence(const run_result *r, char *buf, size_t n) {
  size_t u = (size_t)snprintf(buf, n, "Models:");
  for (size_t k = 0; k < r->nmodel && u < n; k++)
    u += (size_t)snprintf(buf + u, n - u, "%s %s (%s %s)", k ? "," : "", r->model[k].ops->name,
                          k ? "engine" : "the reference,", r->model[k].ops->engine_version());
  if (u < n)
    snprintf(buf + u, n - u,
             ". Every engine is compared with the reference and gated; every pair of engines is "
             "compared too, as information.");
}

/* a pair after the first (more than two models): its section of report.md */
static int md_pair(FILE *f, const run_result *r, size_t p, px_err *err) {
  const cmp_result *c = &r->pair[p].cmp;
  char title[256];
  pair_title(r, p, title, sizeof title);
  fprintf(f, "\n### %s\n\n", title);
  char cell[8][64];
  const char *cells[8];
  size_t nr = run_summary_rows(c, cell, cells, 2);
  const char *hdr[4] = {"quantity", pair_name(r, p, 0), pair_name(r, p, 1), "deviation"};
  int rc = report_md_table(f, 4, hdr, cells, nr, err);
  if (rc) return rc;
  fprintf(f, "\n");
  run_criteria_table cc;
  if (!run_criteria_cells(c, &cc)) return px_errorf(err, PX_ERUN, "report: out of memory");
  rc = report_md_table(f, RUN_CRIT_COLS, run_criteria_header, cc.cells, c->ncrit, err);
  run_criteria_free(&cc);
  if (rc) return rc;
  char words[2048];
  run_md_verdict(f, c, r->pair[p].gated ? "" : " (information only)");
  if (run_divergence_sentence(c, pair_name(r, p, 0), pair_name(r, p, 1), words, sizeof words))
    fprintf(f, "\n%s\n", words);
  return PX_OK;
}

static int write_md(const run_result *r, const char *path, px_err *err) {
  px_out o;
  int rc = px_out_open(&o, path, err);
  if (rc) return rc;
  FILE *f = o.f;
  fprintf(f, "## pitchx run `%s`: %s\n\n", r->cfg.name, r->verdict == PX_OK ? "PASS" : "FAIL");
  char ver[512];
  fprintf(f,
          "%s (%s; test) against %s (%s; reference), %g s (%g m) at %g km/h; pitchx %s, %s; "
          "config `%s`.\n\n",
          r->model[1].ops->name, r->model[1].ops->summary, r->model[0].ops->name,
          r->model[0].ops->summary, r->cfg.run.duration_s, r->cfg.run.distance_m,
          r->cfg.terrain.speed_kmh, px_version(), run_versions_words(ver, sizeof ver),
          r->cfg.source);
  char susp[1024];
  if (suspension_sentence(&r->cfg, susp, sizeof susp)) fprintf(f, "%s\n\n", susp);
  if (r->nmodel > 2) {
    char line[1024];
    models_sentence(r, line, sizeof line);
    fprintf(f, "%s\n\n", line);
    if ((rc = run_md_triangle(f, r, err))) goto fail;
  }
  char cell[8][64];
  const char *cells[8];
  size_t nr = run_summary_rows(&r->pair[0].cmp, cell, cells, 2);
  const char *hdr[4] = {"quantity", pair_name(r, 0, 0), pair_name(r, 0, 1), "deviation"};
  rc = report_md_table(f, 4, hdr, cells, nr, err);
  if (rc || (rc = run_md_ride(f, r, err))) goto fail;
  fprintf(f, "\n");
  run_criteria_table cc;
  if (!run_criteria_cells(&r->pair[0].cmp, &cc)) {
    rc = px_errorf(err, PX_ERUN, "report: out of memory");
    goto fail;
  }
  rc = report_md_table(f, RUN_CRIT_COLS, run_criteria_header, cc.cells, r->pair[0].cmp.ncrit, err);
  run_criteria_free(&cc);
  if (rc) goto fail;
  char words[2048];
  run_md_verdict(f, &r->pair[0].cmp, "");
  if (run_divergence_sentence(&r->pair[0].cmp, pair_name(r, 0, 0), pair_name(r, 0, 1), words,
                              sizeof words))
    fprintf(f, "\n%s\n", words);
  for (size_t p = 1; p < r->npair && !rc; p++)
    rc = md_pair(f, r, p, err);
  if (rc) goto fail;
  for (int i = 0; i < r->cfg.nwarnings; i++)
    fprintf(f, "\n- note: %s", r->cfg.warnings[i]);
  fprintf(f, "\n");
  return px_out_commit(&o, err);
fail:
  return px_out_finish(&o, rc, err);
}

/* ---------------------------------------------------------------- report.html */

/* one model's row of the settlement table: name (method), theta, phi, residual */
static void eq_cells(const run_model *m, char (*row)[64]) {
  void (*words)(const model_eq *, char *, char *, size_t) = MODEL_OP2(m->ops, eq_words);
  char how[64] = "its own method", res[64];
  if (words)
    words(&m->eq, how, res, sizeof res);
  else
    snprintf(res, sizeof res, "residual %.2g %s", m->eq.residual,
             m->eq.residual_unit ? m->eq.residual_unit : "");
  snprintf(row[0], 64, "%s (%.40s)", m->ops->name, how);
  fmt(row[1], 64, "%.6f", m->eq.theta * 180 / M_PI);
  fmt(row[2], 64, "%.6f", m->eq.phi * 180 / M_PI);
  snprintf(row[3], 64, "%s", res);
}

/* one model's row of the runs table: its settings and its figures (an adaptive integrator's
   right-hand sides besides the steps) */
static void run_cells(const run_model *m, const cfg_config *c, char (*row)[96]) {
  void (*settings)(const cfg_config *, char *, size_t) = MODEL_OP2(m->ops, settings);
  char set[80];
  if (settings)
    settings(c, set, sizeof set);
  else
    snprintf(set, sizeof set, "%s", run_model_method(m, c));
  snprintf(row[0], 96, "%s: %s", m->ops->name, set);
  if (m->st.rhs_evals >= 0)
    snprintf(row[1], 96, "%ld steps, %ld rhs evaluations", m->st.steps, m->st.rhs_evals);
  else
    snprintf(row[1], 96, "%ld steps", m->st.steps);
}

/* a pair after the first (more than two models): its part of report.html */
static void html_pair(report_html *h, const run_result *r, size_t p, int level) {
  const cmp_result *c = &r->pair[p].cmp;
  char title[256], words[2048];
  pair_title(r, p, title, sizeof title);
  report_html_heading(h, level, title);
  run_html_verdict_list(h, c, r->pair[p].gated ? "" : " (information only)");
  if (run_divergence_sentence(c, pair_name(r, p, 0), pair_name(r, p, 1), words, sizeof words))
    report_html_paragraph(h, words);
  char cell[8][64], href[80], htest[80];
  const char *cells[8];
  size_t nr = run_summary_rows(c, cell, cells, 2);
  snprintf(href, sizeof href, "%s (reference)", pair_name(r, p, 0));
  snprintf(htest, sizeof htest, "%s (test)", pair_name(r, p, 1));
  const char *hdr[4] = {"quantity", href, htest, "deviation"};
  report_html_table(h, "Pitch acceleration", 4, hdr, cells, nr);
  run_criteria_table cc;
  if (run_criteria_cells(c, &cc))
    report_html_table(h, "Criteria", RUN_CRIT_COLS, run_criteria_header, cc.cells, c->ncrit);
  run_criteria_free(&cc);
}

void run_html_reading(report_html *h, const run_result *r, const run_figs *figs, int level) {
  char buf[1024];
  const cfg_config *c = &r->cfg;
  snprintf(buf, sizeof buf,
           "%s: %s against the %s model, peak %+.4f %% and RMS %+.4f %% in pitch "
           "acceleration (tolerances %.2f %% and %.2f %%).",
           r->verdict == PX_OK ? "all criteria pass" : "a criterion fails", pair_name(r, 0, 1),
           pair_name(r, 0, 0),
           run_channel(r, "theta_ddot_rad_s2") ? 100 * run_channel(r, "theta_ddot_rad_s2")->peak_rel
                                               : NAN,
           run_channel(r, "theta_ddot_rad_s2") ? 100 * run_channel(r, "theta_ddot_rad_s2")->rms_rel
                                               : NAN,
           100 * c->compare.peak_tol_rel, 100 * c->compare.rms_tol_rel);
  report_html_verdict(h, r->verdict == PX_OK, buf);
  char words[2048];
  run_html_verdict_list(h, &r->pair[0].cmp, "");
  if (run_divergence_sentence(&r->pair[0].cmp, pair_name(r, 0, 0), pair_name(r, 0, 1), words,
                              sizeof words))
    report_html_paragraph(h, words);
  if (r->nmodel > 2) {
    models_sentence(r, words, sizeof words);
    report_html_paragraph(h, words);
    run_html_triangle(h, r);
  }
  if (suspension_sentence(c, words, sizeof words)) report_html_paragraph(h, words);
  for (int i = 0; i < c->nwarnings; i++)
    report_html_paragraph(h, c->warnings[i]);
  if (r->model[0].eq.note[0]) report_html_paragraph(h, r->model[0].eq.note);

  char cell[8][64];
  const char *cells[8];
  size_t nr = run_summary_rows(&r->pair[0].cmp, cell, cells, 2);
  char href[80], htest[80];
  snprintf(href, sizeof href, "%s (reference)", pair_name(r, 0, 0));
  snprintf(htest, sizeof htest, "%s (test)", pair_name(r, 0, 1));
  const char *hdr[4] = {"quantity", href, htest, "deviation"};
  report_html_table(h, "Pitch acceleration, the paper's two figures of merit", 4, hdr, cells, nr);

  char eqc[RUN_MODEL_MAX + 1][4][64];
  const char *eh[4] = {"equilibrium", "theta (deg)", "phi (deg)", "note"};
  size_t ne = 0;
  for (size_t k = 0; k < r->nmodel; k++, ne++)
    eq_cells(&r->model[k], eqc[ne]);
  snprintf(eqc[ne][0], 64, "difference");
  fmt(eqc[ne][1], 64, "%.3g", (r->model[1].eq.theta - r->model[0].eq.theta) * 180 / M_PI);
  fmt(eqc[ne][2], 64, "%.3g", (r->model[1].eq.phi - r->model[0].eq.phi) * 180 / M_PI);
  snprintf(eqc[ne][3], 64, "%s - %s", pair_name(r, 0, 1), pair_name(r, 0, 0));
  ne++;
  const char *ec[4 * (RUN_MODEL_MAX + 1)];
  for (size_t i = 0; i < 4 * ne; i++)
    ec[i] = eqc[i / 4][i % 4];
  report_html_table(h, "Static settlement", 4, eh, ec, ne);

  char mc[MODEL_MODES_MAX][5][64];
  const char *mh[5] = {"mode", "natural frequency (Hz)", "damping ratio", "damped frequency (Hz)",
                       "decay time constant 1/(zeta omega_n) (s)"};
  const char *mcp[5 * MODEL_MODES_MAX];
  for (int i = 0; i < r->modes.n; i++) {
    const model_mode *m = &r->modes.mode[i];
    snprintf(mc[i][0], 64, "%d (%s)", i + 1, m->oscillatory ? "oscillatory" : "overdamped");
    fmt(mc[i][1], 64, "%.4f", m->fn_hz);
    fmt(mc[i][2], 64, "%.4f", m->zeta);
    fmt(mc[i][3], 64, "%.4f", m->oscillatory ? m->fd_hz : NAN);
    fmt(mc[i][4], 64, "%.4g", m->re < 0 ? -1.0 / m->re : NAN);
    for (int k = 0; k < 5; k++)
      mcp[5 * i + k] = mc[i][k];
  }
  if (r->has_modes) {
    char title[160];
    snprintf(title, sizeof title, "Linearized modes about the %s equilibrium",
             r->model[0].ops->name);
    report_html_table(h, title, 5, mh, mcp, (size_t)r->modes.n);
  } else {
    no_modes_words(r, words, sizeof words);
    report_html_paragraph(h, words);
  }

  run_html_ride(h, r);
  run_criteria_table cc;
  if (run_criteria_cells(&r->pair[0].cmp, &cc))
    report_html_table(h, "Criteria", RUN_CRIT_COLS, run_criteria_header, cc.cells,
                      r->pair[0].cmp.ncrit);
  run_criteria_free(&cc);
  for (size_t p = 1; p < r->npair; p++)
    html_pair(h, r, p, level);

  char tcell[RUN_MODEL_MAX + 2][2][96];
  const char *th[2] = {"model run", "figures"};
  size_t nt = 0;
  for (size_t k = 0; k < r->nmodel; k++, nt++)
    run_cells(&r->model[k], c, tcell[nt]);
  if (c->vehicle.station[0].tire == CFG_TIRE_UNILATERAL) {
    snprintf(tcell[nt][0], 96, "wheel lifted off (unilateral tyre)");
    snprintf(tcell[nt][1], 96, "%.2f %% of the time, largest gap %.4g m",
             100 * tire_summary_fraction(&r->model[0].st.tire),
             fmax(0.0, -r->model[0].st.tire.min_force_N) / c->vehicle.station[0].kt);
  } else {
    snprintf(tcell[nt][0], 96, "tyre in tension (lift-off)");
    snprintf(tcell[nt][1], 96, "%.2f %% of the time, most tensile %.4g N",
             100 * tire_summary_fraction(&r->model[0].st.tire), r->model[0].st.tire.min_force_N);
  }
  nt++;
  snprintf(tcell[nt][0], 96, "terrain");
  snprintf(tcell[nt][1], 96, "%zu samples at %.4g m/s", r->tr.n, r->tr.v);
  nt++;
  const char *tcp[2 * (RUN_MODEL_MAX + 2)];
  for (size_t i = 0; i < 2 * nt; i++)
    tcp[i] = tcell[i / 2][i % 2];
  report_html_table(h, "Runs", 2, th, tcp, nt);
  report_html_paragraph(h, r->tr.description);

  run_versions_words(words, sizeof words);
  const char *ver = words;
  /* each zoom beside the other, the band gate after the bands */
  static const int order[RUN_NFIG] = {0, 1, 2, 3, 11, 4, 13, 5, 6, 7, 8, 9, 10, 12};
  for (int o = 0; o < RUN_NFIG; o++) {
    int i = order[o];
    if (!figs->svg[i]) { /* a figure left out says why, where its note gives a reason */
      if (!strncmp(figs->note[i], "Not drawn", 9)) report_html_paragraph(h, figs->note[i]);
      continue;
    }
    char cap[1024];
    snprintf(cap, sizeof cap, "%s%s%s Config %s (%s), pitchx %s, %s.", figs->caption[i],
             figs->note[i][0] ? " " : "", figs->note[i], c->name, c->source, px_version(), ver);
    report_html_figure(h, figs->svg[i], cap);
  }
}

static int write_html(const run_result *r, const run_figs *figs, const char *path, px_err *err) {
  px_out o;
  int rc = px_out_open(&o, path, err);
  if (rc) return rc;
  report_html h;
  char title[512];
  snprintf(title, sizeof title, "pitchx run %s", r->cfg.name);
  report_html_begin(&h, o.f, title);
  report_html_heading(&h, 1, title);
  run_html_reading(&h, r, figs, 2);
  rc = report_html_end(&h, err);
  return px_out_finish(&o, rc, err);
}

/* ---------------------------------------------------------------- terrain.csv and all files */

int run_write_terrain_csv(const run_result *r, const char *path, px_err *err) {
  px_out o;
  int rc = px_out_open(&o, path, err);
  if (rc) return rc;
  fprintf(o.f, "t_s,x_m,terrain_m\n");
  const trace *a = &r->model[0].out;
  for (size_t i = 0; i < a->n; i++) {
    /* %.17g each (report_fmt_g17 writes the same bytes without printf) */
    char line[3 * 32];
    size_t n = 0;
    const double v[3] = {a->col[TR_T][i], r->tr.start_m + r->tr.v * a->col[TR_T][i],
                         a->col[TR_Y][i]};
    for (int k = 0; k < 3; k++) {
      n += (size_t)report_fmt_g17(line + n, v[k]);
      line[n++] = k < 2 ? ',' : '\n';
    }
    fwrite(line, 1, n, o.f);
  }
  return px_out_commit(&o, err);
}

int run_write_reports(const run_result *r, const char *dir, int det, px_err *err) {
  char path[4400];
  run_figs figs;
  int rc;
#define PATH(name)                                                                                 \
  if ((rc = px_path_join(path, sizeof path, dir, name, err))) return rc
  for (size_t k = 0; k < r->nmodel; k++) { /* NAME.csv, each model's trace */
    char name[96];
    snprintf(name, sizeof name, "%s.csv", r->model[k].ops->name);
    PATH(name);
    if ((rc = report_write_trace_csv_for(path, &r->model[k].out, &r->cfg.vehicle, err))) return rc;
  }
  PATH("terrain.csv");
  if ((rc = run_write_terrain_csv(r, path, err))) return rc;
  PATH("report.json");
  if ((rc = write_json(r, path, det, err))) return rc;
  PATH("junit.xml");
  if ((rc = write_junit(r, path, det, err))) return rc;
  PATH("report.md");
  if ((rc = write_md(r, path, err))) return rc;
  if ((rc = run_figures(r, &figs, err))) return rc;
  PATH("report.html");
  rc = write_html(r, &figs, path, err);
  run_figs_free(&figs);
#undef PATH
  return rc;
}
