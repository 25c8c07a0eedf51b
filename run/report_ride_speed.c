/* The outputs of `pitchx ride`: ride.json (the limiting speeds, crossings, every evaluation),
 * ride.csv (one row per evaluation), ride.html (absorbed power against speed for both models
 * with the limit line; over several courses, the ride-limiting speed against course RMS) and,
 * over several courses, ride-roughness.svg. */
#include "run.h"
#include "run_internal.h"
#include "report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const model_name[2] = {"analytic", "ode"};

/* ---------------------------------------------------------------- ride.json */

/* a number, or null when there is none (status and explanation say why; never "nan") */
static void kv_or_null(report_json *j, const char *key, double v) {
  if (isfinite(v)) {
    report_json_kv_number(j, key, v);
  } else {
    report_json_key(j, key);
    report_json_null(j);
  }
}

static void json_course(report_json *j, const run_ride_course *rc, const run_ride_opts *o,
                        int det) {
  report_json_begin_object(j);
  report_json_kv_string(j, "profile", rc->profile);
  kv_or_null(j, "course_rms_m", rc->course_rms_m);
  report_json_kv_bool(j, "whole_course", rc->whole_course);
  for (int k = 0; k < 2; k++) {
    char why[512];
    run_ride_explain(rc, k, o, why, sizeof why);
    report_json_key(j, model_name[k]);
    report_json_begin_object(j);
    report_json_kv_string(j, "status", run_ride_status_names[rc->status[k]]);
    report_json_kv_string(j, "explanation", why);
    kv_or_null(j, "ride_limiting_speed_kmh", rc->limit_kmh[k]);
    kv_or_null(j, "bracket_lo_kmh", rc->lo_kmh[k]);
    kv_or_null(j, "bracket_hi_kmh", rc->hi_kmh[k]);
    report_json_kv_bool(j, "limit_below_start_speed", rc->below_from[k]);
    report_json_kv_bool(j, "monotonic", rc->monotonic[k]);
    report_json_key(j, "crossings");
    report_json_begin_array(j);
    for (int i = 0; i < rc->ncross[k]; i++) {
      report_json_begin_object(j);
      report_json_kv_number(j, "lo_kmh", rc->cross[k][i].lo_kmh);
      report_json_kv_number(j, "hi_kmh", rc->cross[k][i].hi_kmh);
      report_json_kv_string(j, "direction", rc->cross[k][i].upward ? "up" : "down");
      report_json_end_object(j);
    }
    report_json_end_array(j);
    report_json_end_object(j);
  }
  kv_or_null(j, "limit_speed_difference_kmh", rc->limit_kmh[1] - rc->limit_kmh[0]);
  report_json_key(j, "evaluations");
  report_json_begin_array(j);
  for (size_t i = 0; i < rc->nev; i++) {
    const run_ride_eval *e = &rc->ev[i];
    report_json_begin_object(j);
    report_json_kv_number(j, "speed_kmh", e->speed_kmh);
    report_json_kv_number(j, "distance_m", e->distance_m);
    report_json_kv_number(j, "absorbed_power_analytic_W", e->p_w[0]);
    report_json_kv_number(j, "absorbed_power_ode_W", e->p_w[1]);
    report_json_kv_number(j, "wk_rms_analytic_m_s2", e->wk_rms[0]);
    report_json_kv_number(j, "wk_rms_ode_m_s2", e->wk_rms[1]);
    report_json_kv_string(j, "run_verdict", e->run_verdict == PX_OK ? "pass" : "fail");
    report_json_kv_number(j, "wall_s", det ? 0 : e->wall_s);
    report_json_end_object(j);
  }
  report_json_end_array(j);
  report_json_end_object(j);
}

/* ride.json: the preamble every report.json carries (run_json_header), the config's name and
 * source as a run's report gives them, the options, then every course */
static int write_json(const run_ride_course *rc, size_t n, const run_ride_opts *o,
                      const cfg_config *c, const char *dir, int det, px_err *err) {
  px_out out;
  report_json j;
  int st = run_json_open_named(&out, &j, dir, "ride.json", err);
  if (st) return st;
  run_json_header(&j, "ride", det);
  run_json_config_ref(&j, c->name, c->source);
  report_json_kv_number(&j, "limit_w", o->limit_w);
  report_json_kv_number(&j, "speed_from_kmh", o->from_kmh);
  report_json_kv_number(&j, "speed_step_kmh", o->step_kmh);
  report_json_kv_number(&j, "speed_max_kmh", o->max_kmh);
  report_json_kv_number(&j, "tolerance_kmh", o->tol_kmh);
  report_json_kv_number(&j, "point_x_m", cfg_ride_point_x(c));
  report_json_kv_number(&j, "start_s", c->ride.start_s);
  report_json_key(&j, "courses");
  report_json_begin_array(&j);
  for (size_t i = 0; i < n; i++)
    json_course(&j, &rc[i], o, det);
  report_json_end_array(&j);
  report_json_end_object(&j);
  st = report_json_finish(&j, err);
  return px_out_finish(&out, st, err);
}

/* ---------------------------------------------------------------- ride.csv */

static int write_csv(const run_ride_course *rc, size_t n, const char *path, px_err *err) {
  px_out out;
  int st = px_out_open(&out, path, err);
  if (st) return st;
  fprintf(out.f, "profile,course_rms_m,speed_kmh,distance_m,absorbed_power_analytic_W,"
                 "absorbed_power_ode_W,wk_rms_analytic_m_s2,wk_rms_ode_m_s2,"
                 "ride_limiting_speed_analytic_kmh,ride_limiting_speed_ode_kmh,"
                 "status_analytic,status_ode\n");
  for (size_t i = 0; i < n; i++) {
    /* the course's figures on each of its rows; an empty cell where there is none */
    char rms[32] = "", lim[2][32] = {"", ""};
    if (isfinite(rc[i].course_rms_m)) snprintf(rms, sizeof rms, "%.17g", rc[i].course_rms_m);
    for (int m = 0; m < 2; m++)
      if (isfinite(rc[i].limit_kmh[m])) snprintf(lim[m], 32, "%.17g", rc[i].limit_kmh[m]);
    for (size_t k = 0; k < rc[i].nev; k++) {
      const run_ride_eval *e = &rc[i].ev[k];
      fprintf(out.f, "%s,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s,%s,%s,%s\n", rc[i].profile, rms,
              e->speed_kmh, e->distance_m, e->p_w[0], e->p_w[1], e->wk_rms[0], e->wk_rms[1], lim[0],
              lim[1], run_ride_status_names[rc[i].status[0]],
              run_ride_status_names[rc[i].status[1]]);
    }
  }
  return px_out_finish(&out, PX_OK, err);
}

/* ---------------------------------------------------------------- figures */

static int power_figure(const run_ride_course *rc, const run_ride_opts *o, int idx, char **svg,
                        px_err *err) {
  size_t n = rc->nev;
  double *x = malloc((n + 1) * sizeof *x), *y = malloc(2 * (n + 1) * sizeof *y);
  int st = PX_ERUN;
  if (!x || !y) goto cleanup;
  for (size_t i = 0; i < n; i++) {
    x[i] = rc->ev[i].speed_kmh;
    y[i] = rc->ev[i].p_w[0];
    y[n + 1 + i] = rc->ev[i].p_w[1];
  }
  double lx[2] = {n ? x[0] : 0, n ? x[n - 1] : 1}, ly[2] = {o->limit_w, o->limit_w};
  char title[96], id[32];
  snprintf(title, sizeof title, "absorbed power against speed, %s", rc->profile);
  snprintf(id, sizeof id, "ridep%d", idx);
  report_plot p = {.title = title,
                   .xlabel = "speed (km/h)",
                   .ylabel = "absorbed power (W)",
                   .nseries = 3,
                   .logy = 1,
                   .id = id};
  p.series[0] = (report_series){x, y, n, 0, "analytic", 0, 0};
  p.series[1] = (report_series){x, y + n + 1, n, 0, "ode", 1, 0};
  p.series[2] = (report_series){lx, ly, 2, 0x000000, "limit", 1, 0};
  st = report_plot_lines(&p, svg, err);
cleanup:
  free(x);
  free(y);
  if (st == PX_ERUN && !err->msg[0]) px_errorf(err, PX_ERUN, "ride: out of memory");
  return st;
}

int run_ride_roughness_svg(const run_ride_course *rc, size_t n, char **svg, px_err *err) {
  double x[2][64], y[2][64];
  size_t m[2] = {0, 0};
  for (size_t i = 0; i < n && i < 64; i++)
    for (int k = 0; k < 2; k++)
      if (isfinite(rc[i].limit_kmh[k])) {
        x[k][m[k]] = 1000 * rc[i].course_rms_m;
        y[k][m[k]++] = rc[i].limit_kmh[k];
      }
  report_plot p = {.title = "ride-limiting speed (6 W) against course roughness",
                   .xlabel = "course RMS elevation (mm)",
                   .ylabel = "ride-limiting speed (km/h)",
                   .nseries = 2,
                   .id = "rideroughness"};
  p.series[0] = (report_series){x[0], y[0], m[0], 0, "analytic", 0, 0};
  p.series[1] = (report_series){x[1], y[1], m[1], 0, "ode", 1, 0};
  return report_plot_lines(&p, svg, err);
}

/* ---------------------------------------------------------------- ride.html */

static void course_table(report_html *h, const run_ride_course *rc, size_t n) {
  enum { NC = 6 };
  const char *hdr[NC] = {"course",           "RMS (mm)",          "analytic limit (km/h)",
                         "ode limit (km/h)", "difference (km/h)", "monotonic"};
  char(*cell)[64] = calloc(n * NC, 64);
  const char **cp = calloc(n * NC, sizeof *cp);
  if (!cell || !cp) goto cleanup;
  for (size_t i = 0; i < n; i++) {
    char(*c)[64] = cell + NC * i;
    snprintf(c[0], 64, "%s", rc[i].profile);
    if (isfinite(rc[i].course_rms_m))
      snprintf(c[1], 64, "%.4g", 1000 * rc[i].course_rms_m);
    else
      snprintf(c[1], 64, "(generated)");
    for (int k = 0; k < 2; k++)
      if (rc[i].status[k] == RUN_RIDE_FOUND)
        snprintf(c[2 + k], 64, "%.4g", rc[i].limit_kmh[k]);
      else if (rc[i].status[k] == RUN_RIDE_NOT_REACHED)
        snprintf(c[2 + k], 64, "none: never reached");
      else
        snprintf(c[2 + k], 64, "none: exceeded at the first speed");
    if (isfinite(rc[i].limit_kmh[1] - rc[i].limit_kmh[0]))
      snprintf(c[4], 64, "%.3g", rc[i].limit_kmh[1] - rc[i].limit_kmh[0]);
    else
      snprintf(c[4], 64, "(no speed)");
    snprintf(c[5], 64, "%s", rc[i].monotonic[0] && rc[i].monotonic[1] ? "yes" : "NO");
    for (int j = 0; j < NC; j++)
      cp[NC * i + j] = c[j];
  }
  report_html_table(h, "Ride-limiting speed per course", NC, hdr, cp, n);
cleanup:
  free(cell);
  free(cp);
}

static int write_html(const run_ride_course *rc, size_t n, const run_ride_opts *o,
                      const cfg_config *c, const char *path, const char *rough, px_err *err) {
  px_out out;
  int st = px_out_open(&out, path, err);
  if (st) return st;
  report_html h;
  report_html_begin(&h, out.f, "pitchx ride");
  report_html_heading(&h, 1, "pitchx ride: the ride-limiting speed");
  char p[1024];
  snprintf(p, sizeof p,
           "Config %s; the lowest speed at which the Pradko-Lee absorbed power at x = %.4g m "
           "reaches %.4g W, stepped from %.4g km/h by %.4g km/h, the first crossing bisected to "
           "%.3g km/h; every run covers the whole course.",
           c->source, cfg_ride_point_x(c), o->limit_w, o->from_kmh, o->step_kmh, o->tol_kmh);
  report_html_paragraph(&h, p);
  course_table(&h, rc, n);
  if (rough) report_html_figure(&h, rough, "Ride-limiting speed against course RMS, both models.");
  for (size_t i = 0; i < n && !st; i++) {
    char *svg = NULL;
    st = power_figure(&rc[i], o, (int)i, &svg, err);
    if (!st) report_html_figure(&h, svg, "Absorbed power against speed; dashed: the limit.");
    free(svg);
    for (int k = 0; k < 2 && !st; k++) {
      if (rc[i].status[k] != RUN_RIDE_FOUND) {
        char why[512];
        run_ride_explain(&rc[i], k, o, why, sizeof why);
        snprintf(p, sizeof p, "%s, %s: %s.", rc[i].profile, model_name[k], why);
        report_html_paragraph(&h, p);
      }
      if (!rc[i].monotonic[k]) {
        snprintf(p, sizeof p,
                 "%s, %s: absorbed power is not monotonic in speed: %d crossings "
                 "over the step grid (ride.json lists them).",
                 rc[i].profile, model_name[k], rc[i].ncross[k]);
        report_html_paragraph(&h, p);
      }
    }
  }
  if (!st) st = report_html_end(&h, err);
  return px_out_finish(&out, st, err);
}

int run_write_ride(const run_ride_course *rc, size_t n, const run_ride_opts *o, const cfg_config *c,
                   const char *dir, int det, px_err *err) {
  char path[4200];
  char *rough = NULL;
  int st = PX_OK;
  if (n > 1 && (st = run_ride_roughness_svg(rc, n, &rough, err))) return st;
  st = write_json(rc, n, o, c, dir, det, err);
  snprintf(path, sizeof path, "%s/ride.csv", dir);
  if (!st) st = write_csv(rc, n, path, err);
  snprintf(path, sizeof path, "%s/ride.html", dir);
  if (!st) st = write_html(rc, n, o, c, path, rough, err);
  if (!st && rough) {
    px_out out;
    snprintf(path, sizeof path, "%s/ride-roughness.svg", dir);
    if (!(st = px_out_open(&out, path, err))) {
      fprintf(out.f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n%s\n", rough);
      st = px_out_finish(&out, PX_OK, err);
    }
  }
  free(rough);
  return st;
}
