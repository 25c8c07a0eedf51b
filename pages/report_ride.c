/* The ride part of a run's reports: report.json's "ride" object, the ride table of report.md
 * and report.html, and the stderr summary. Each row: a metric of every model, each engine's
 * deviation (test - reference) / |reference|, and the verdicts against limit_w and 2.5 g. */
#include "pages.h"
#include "pages_internal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* the metrics of run_ride, in enum run_ride_metric order */
const run_ride_info run_ride_metrics[RUN_RIDE_N] = {
    {"ride_awz_rms_m_s2", "Wk RMS of a_z (m/s²)", "m/s²"},
    {"ride_aw_pitch_rms_rad_s2", "We RMS of θ̈ (rad/s²)", "rad/s²"},
    {"ride_aw_pitch_equiv_m_s2", "0.4 m/rad × We RMS of θ̈ (m/s²)", "m/s²"},
    {"ride_vdv_z_m_s175", "Wk VDV of a_z (m/s^1.75)", "m/s^1.75"},
    {"ride_mtvv_z_m_s2", "Wk MTVV of a_z (m/s²)", "m/s²"},
    {"ride_crest_z", "Wk crest factor of a_z (1)", "1"},
    {"ride_absorbed_power_w", "absorbed power (W)", "W"},
    {"ride_shock_peak_g", "NRMM shock: peak |a_z| below 30 Hz (g)", "g"},
};

/* ---------------------------------------------------------------- cells */

#define RIDE_ROWS (RUN_RIDE_N + 2)
#define RIDE_COLS (2 * RUN_MODEL_MAX + 1)

/* the table's columns: the metric, each model, each gated pair's deviation, the gate
 * (2 nmodel + 1) */
static size_t ride_ncol(const run_result *r) {
  return 2 * r->nmodel + 1;
}

/* the gate of metric i: "±0.66 % or ±1.67e-06 W" (docs/ride.md) */
static void gate_cell(const run_ride *d, int i, char *buf, size_t n) {
  if (d->tol_rel[i] > 0)
    snprintf(buf, n, "±%.3g %% or ±%.3g %s", 100 * d->tol_rel[i], d->floor[i],
             run_ride_metrics[i].unit);
  else
    snprintf(buf, n, "not gated");
}

static void ride_header(const run_result *r, char (*text)[64], const char **hdr) {
  size_t n = 0;
  snprintf(text[n++], 64, "ride metric");
  for (size_t k = 0; k < r->nmodel; k++)
    snprintf(text[n++], 64, "%s", r->model[k].ops->name);
  for (size_t p = 0; p + 1 < r->nmodel; p++) /* the gated pairs come first */
    if (r->nmodel == 2)
      snprintf(text[n++], 64, "deviation");
    else
      snprintf(text[n++], 64, "%s deviation", r->model[r->pair[p].test].ops->name);
  snprintf(text[n++], 64, "gate: relative, or absolute floor");
  for (size_t k = 0; k < n; k++)
    hdr[k] = text[k];
}

static void verdict_cells(const run_result *r, int row, char (*cell)[64]) {
  const run_ride *d = &r->ride;
  int shock = row == 1;
  const int *above = shock ? d->above_shock : d->above_limit;
  if (shock)
    snprintf(cell[0], 64, "verdict: NRMM shock against %.3g g", RIDE_SHOCK_LIMIT_G);
  else
    snprintf(cell[0], 64, "verdict: absorbed power against %.3g W", d->limit_w);
  size_t n = 1;
  for (size_t k = 0; k < r->nmodel; k++)
    snprintf(cell[n++], 64, "%s", above[k] ? "above" : "below");
  for (size_t p = 0; p + 1 < r->nmodel; p++)
    snprintf(cell[n++], 64, "%s",
             above[r->pair[p].ref] == above[r->pair[p].test] ? "same verdict" : "DIFFERENT");
  snprintf(cell[n++], 64, "%s", r->cfg.ride.gate_verdict ? "the same verdict" : "not gated");
}

/* rows of ride_ncol cells: metric, each model, each gated pair's deviation */
static size_t ride_rows(const run_result *r, char (*cell)[64]) {
  const run_ride *d = &r->ride;
  size_t nc = ride_ncol(r), n = 0;
  for (int i = 0; i < RUN_RIDE_N; i++, n++) {
    char(*c)[64] = cell + nc * n;
    size_t m = 0;
    snprintf(c[m++], 64, "%s", run_ride_metrics[i].label);
    for (size_t k = 0; k < r->nmodel; k++)
      snprintf(c[m++], 64, "%.6g", d->value[k][i]);
    for (size_t p = 0; p + 1 < r->nmodel; p++)
      snprintf(c[m++], 64, "%+.4f %%", 100 * r->pair[p].ride_dev_rel[i]);
    gate_cell(d, i, c[m++], 64);
  }
  for (int v = 0; v < 2; v++, n++)
    verdict_cells(r, v, cell + nc * n);
  return n;
}

static void ride_caption(const run_ride *d, char *buf, size_t n) {
  char span[128];
  if (d->windowed && isfinite(d->end_s))
    snprintf(span, sizeof span, "%.4g s <= t <= %.4g s, the [compare] window", d->start_s,
             d->end_s);
  else if (d->windowed)
    snprintf(span, sizeof span, "t >= %.4g s, the [compare] window", d->start_s);
  else
    snprintf(span, sizeof span, "t >= %.4g s", d->start_s);
  snprintf(buf, n,
           "Ride at the point x = %.4g m from the hinge, %s (ISO 2631-1 Wk, We with "
           "k = %.2g m/rad; Pradko-Lee absorbed power; NRMM shock)",
           d->point_x_m, span, RIDE_K_PITCH_M_RAD);
}

/* ---------------------------------------------------------------- JSON */

static void json_model(report_json *j, const run_ride *d, size_t k) {
  report_json_begin_object(j);
  for (int i = 0; i < RUN_RIDE_N; i++)
    report_json_kv_number(j, run_ride_metrics[i].json, d->value[k][i]);
  report_json_kv_number(j, "ride_vdv_pitch_rad_s175", d->m[k].we.vdv);
  report_json_kv_number(j, "ride_mtvv_pitch_rad_s2", d->m[k].we.mtvv);
  report_json_kv_number(j, "ride_mtvv_ratio_z", d->m[k].wk.mtvv_ratio);
  report_json_kv_number(j, "ride_vdv_ratio_z", d->m[k].wk.vdv_ratio);
  report_json_kv_bool(j, "ride_crest_above_9_z", d->m[k].wk.crest_above_9);
  report_json_kv_number(j, "ride_shock_peak_m_s2", d->m[k].shock_peak_m_s2);
  report_json_kv_bool(j, "absorbed_above_limit", d->above_limit[k]);
  report_json_kv_bool(j, "shock_above_limit", d->above_shock[k]);
  report_json_end_object(j);
}

static void json_deviation(report_json *j, const run_pair *q) {
  report_json_key(j, "deviation_rel");
  report_json_begin_object(j);
  for (int i = 0; i < RUN_RIDE_N; i++)
    report_json_kv_number(j, run_ride_metrics[i].json, q->ride_dev_rel[i]);
  report_json_end_object(j);
}

/* each gated metric's gate: its relative tolerance and its absolute floor */
static void json_gates(report_json *j, const run_ride *d) {
  report_json_key(j, "gates");
  report_json_begin_object(j);
  report_json_kv_string(j, "rule",
                        "|test - reference| <= max(tol_rel |reference|, abs_floor), abs_floor = "
                        "tol_rel x perception_value, the metric of the sinusoid a person just "
                        "perceives (ISO 2631-1 Annex C.3, 0.015 m/s^2 peak) over the span");
  for (int i = 0; i < RUN_RIDE_N; i++) {
    if (!(d->tol_rel[i] > 0)) continue;
    report_json_key(j, run_ride_metrics[i].json);
    report_json_begin_object(j);
    report_json_kv_number(j, "tol_rel", d->tol_rel[i]);
    report_json_kv_number(j, "abs_floor", d->floor[i]);
    report_json_kv_number(j, "perception_value", d->perception[i]);
    report_json_kv_string(j, "unit", run_ride_metrics[i].unit);
    report_json_end_object(j);
  }
  report_json_end_object(j);
}

/* 1 when every model is on the same side of the limit (shock: of 2.5 g) */
static int all_same(const run_result *r, const int *above) {
  for (size_t k = 1; k < r->nmodel; k++)
    if (above[k] != above[0]) return 0;
  return 1;
}

/* a pair after the first (only with more than two models): its deviations and verdict */
static void pair_members(report_json *j, const run_result *r, const run_pair *q) {
  (void)r;
  json_deviation(j, q);
  report_json_kv_bool(j, "same_verdict", q->ride_same_verdict);
}

void run_json_ride(report_json *j, const run_result *r) {
  const run_ride *d = &r->ride;
  report_json_key(j, "ride");
  report_json_begin_object(j);
  report_json_kv_bool(j, "evaluated", d->evaluated);
  report_json_kv_string(j, "not_evaluated_because", d->evaluated ? NULL : d->why);
  report_json_kv_number(j, "point_x_m", d->point_x_m);
  report_json_kv_number(j, "start_s", d->start_s);
  report_json_kv_number(j, "duration_s", d->evaluated ? d->m[0].duration_s : NAN);
  report_json_kv_number(j, "limit_w", d->limit_w);
  report_json_kv_number(j, "shock_limit_g", RIDE_SHOCK_LIMIT_G);
  report_json_kv_number(j, "k_pitch_m_rad", RIDE_K_PITCH_M_RAD);
  if (d->evaluated) {
    for (size_t k = 0; k < r->nmodel; k++) {
      report_json_key(j, r->model[k].ops->name);
      json_model(j, d, k);
    }
    if (r->npair) json_deviation(j, &r->pair[0]);
    json_gates(j, d);
  }
  report_json_kv_bool(j, "same_absorbed_verdict", d->evaluated && all_same(r, d->above_limit));
  report_json_kv_bool(j, "same_shock_verdict", d->evaluated && all_same(r, d->above_shock));
  report_json_kv_bool(j, "same_verdict", d->evaluated && d->same_verdict);
  if (d->evaluated && r->npair > 1) run_json_more_pairs(j, "more_pairs", r, pair_members);
  report_json_end_object(j);
}

/* ---------------------------------------------------------------- Markdown, HTML, stderr */

int run_md_ride(FILE *f, const run_result *r, px_err *err) {
  const run_ride *d = &r->ride;
  char cap[512];
  ride_caption(d, cap, sizeof cap);
  fprintf(f, "\n%s.\n\n", cap);
  if (!d->evaluated) {
    fprintf(f, "Ride metrics not evaluated: %s.\n", d->why);
    return PX_OK;
  }
  char cell[RIDE_COLS * RIDE_ROWS][64], htext[RIDE_COLS][64];
  const char *cp[RIDE_COLS * RIDE_ROWS], *hdr[RIDE_COLS];
  size_t nc = ride_ncol(r), n = ride_rows(r, cell);
  for (size_t i = 0; i < nc * n; i++)
    cp[i] = cell[i];
  ride_header(r, htext, hdr);
  int rc = report_md_table(f, nc, hdr, cp, n, err);
  for (size_t k = 0; k < r->nmodel && !rc; k++)
    if (d->m[k].wk.crest_above_9)
      fprintf(f,
              "\n- %s: crest factor %.3g > 9: ISO 2631-1 6.2.2, the basic RMS method may "
              "underestimate; MTVV / a_w = %.3g (6.3.3: > 1.5), VDV / (a_w T^1/4) = %.3g "
              "(> 1.75).\n",
              r->model[k].ops->name, d->m[k].wk.crest, d->m[k].wk.mtvv_ratio, d->m[k].wk.vdv_ratio);
  return rc;
}

void run_html_ride(report_html *h, const run_result *r) {
  const run_ride *d = &r->ride;
  char cap[512];
  ride_caption(d, cap, sizeof cap);
  if (!d->evaluated) {
    char p[800];
    snprintf(p, sizeof p, "%s: not evaluated: %s.", cap, d->why);
    report_html_paragraph(h, p);
    return;
  }
  char cell[RIDE_COLS * RIDE_ROWS][64], htext[RIDE_COLS][64];
  const char *cp[RIDE_COLS * RIDE_ROWS], *hdr[RIDE_COLS];
  size_t nc = ride_ncol(r), n = ride_rows(r, cell);
  for (size_t i = 0; i < nc * n; i++)
    cp[i] = cell[i];
  ride_header(r, htext, hdr);
  report_html_table(h, cap, nc, hdr, cp, n);
}

/* "a / b / c" of each model's side of a limit */
static void sides(const run_result *r, const int *above, char *buf, size_t n) {
  size_t used = 0;
  buf[0] = '\0';
  for (size_t k = 0; k < r->nmodel && used < n; k++)
    used += (size_t)snprintf(buf + used, n - used, "%s%s", k ? " / " : "",
                             above[k] ? "above" : "below");
}

/* s followed by blanks to `cols` columns on a terminal: UTF-8 continuation bytes and the
 * combining marks U+0300..U+036F (the dots of θ̈) take none */
static size_t pad_label(char *buf, size_t n, const char *s, size_t cols) {
  size_t w = 0, u = (size_t)snprintf(buf, n, "%s", s);
  for (const unsigned char *p = (const unsigned char *)s; *p; p++)
    w += (*p & 0xC0) != 0x80 && !(*p == 0xCC || (*p == 0xCD && p[1] <= 0xAF));
  while (w++ < cols && u + 1 < n)
    buf[u++] = ' ', buf[u] = '\0';
  return u < n ? u : n - 1;
}

void run_print_ride(FILE *f, const run_result *r) {
  const run_ride *d = &r->ride;
  if (!d->evaluated) {
    fprintf(f, "pitchx: ride: not evaluated: %s\n", d->why);
    return;
  }
  char line[1024];
  size_t u = 0;
  for (size_t k = 0; k < r->nmodel && u < sizeof line; k++)
    u += (size_t)snprintf(line + u, sizeof line - u, "%s, ", r->model[k].ops->name);
  char span[96];
  if (d->windowed && isfinite(d->end_s))
    snprintf(span, sizeof span, "%.4g s <= t <= %.4g s (the [compare] window)", d->start_s,
             d->end_s);
  else
    snprintf(span, sizeof span, "t >= %.4g s%s", d->start_s,
             d->windowed ? " (the [compare] window)" : "");
  fprintf(f, "pitchx: ride at x = %.4g m, %s (%sdeviation):\n", d->point_x_m, span, line);
  for (int i = 0; i < RUN_RIDE_N; i++) {
    u = (size_t)snprintf(line, sizeof line, "pitchx:   ");
    u += pad_label(line + u, sizeof line - u, run_ride_metrics[i].label, 40);
    for (size_t k = 0; k < r->nmodel && u < sizeof line; k++)
      u += (size_t)snprintf(line + u, sizeof line - u, " %12.6g", d->value[k][i]);
    for (size_t p = 0; p + 1 < r->nmodel && u < sizeof line; p++)
      u += (size_t)snprintf(line + u, sizeof line - u, " %+9.4f %%",
                            100 * r->pair[p].ride_dev_rel[i]);
    fprintf(f, "%s\n", line);
  }
  char sa[256], ss[256];
  sides(r, d->above_limit, sa, sizeof sa);
  sides(r, d->above_shock, ss, sizeof ss);
  fprintf(f, "pitchx:   ride verdict: %s (absorbed power %s %.3g W, shock %s %.3g g)\n",
          d->same_verdict ? (r->nmodel == 2 ? "the same in both models" : "the same in every model")
                          : "the models DISAGREE",
          sa, d->limit_w, ss, RIDE_SHOCK_LIMIT_G);
}
