/* The outputs of `pitchx ride`: ride.json (the limiting speeds, crossings, every evaluation),
 * ride.csv (one row per evaluation), ride.html (absorbed power against speed for every model
 * with the limit line; over several courses, the ride-limiting speed against course RMS) and,
 * over several courses, ride-roughness.svg. */
#include "pages.h"
#include "pages_internal.h"
#include "report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the plots' series: every model, then the limit line (the first REPORT_PLOT_MAX_SERIES - 1) */
static size_t plotted(const run_ride_course *rc) {
  return rc->nmodel < REPORT_PLOT_MAX_SERIES - 1 ? rc->nmodel : REPORT_PLOT_MAX_SERIES - 1;
}

/* ---------------------------------------------------------------- how a search ended */

const char *const run_ride_status_names[3] = {"found", "not_reached", "exceeded_at_start"};

void run_ride_explain(const run_ride_course *rc, int k, const run_ride_opts *o, char *buf,
                      size_t n) {
  double pmax = -INFINITY, vmax = NAN;
  for (size_t i = 0; i < rc->nev; i++)
    if (rc->ev[i].p_w[k] > pmax) {
      pmax = rc->ev[i].p_w[k];
      vmax = rc->ev[i].speed_kmh;
    }
  if (rc->status[k] == RUN_RIDE_FOUND)
    snprintf(buf, n, "ride-limiting speed %.4g km/h (bracket %.4g..%.4g km/h)", rc->limit_kmh[k],
             rc->lo_kmh[k], rc->hi_kmh[k]);
  else if (rc->status[k] == RUN_RIDE_NOT_REACHED)
    snprintf(buf, n,
             "no ride-limiting speed: the limit %.4g W is never reached, absorbed power stays "
             "below it up to --speed-max %.4g km/h (at most %.4g W, at %.4g km/h); raise "
             "--speed-max (or lower --limit-w)",
             o->limit_w, o->max_kmh, pmax, vmax);
  else
    snprintf(buf, n,
             "no ride-limiting speed: the limit %.4g W is already exceeded at the first speed, "
             "%.4g W at --speed-from %.4g km/h, so the ride-limiting speed is at or below %.4g "
             "km/h; lower --speed-from",
             o->limit_w, rc->nev ? rc->ev[0].p_w[k] : NAN, o->from_kmh, o->from_kmh);
}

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
  for (int k = 0; k < (int)rc->nmodel; k++) {
    char why[512];
    run_ride_explain(rc, k, o, why, sizeof why);
    report_json_key(j, rc->name[k]);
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
  kv_or_null(j, "limit_speed_difference_kmh",
             rc->nmodel > 1 ? rc->limit_kmh[1] - rc->limit_kmh[0] : NAN);
  if (rc->nmodel > 2) { /* every further engine's against the reference */
    report_json_key(j, "more_limit_speed_differences_kmh");
    report_json_begin_object(j);
    for (size_t k = 2; k < rc->nmodel; k++)
      kv_or_null(j, rc->name[k], rc->limit_kmh[k] - rc->limit_kmh[0]);
    report_json_end_object(j);
  }
  report_json_key(j, "evaluations");
  report_json_begin_array(j);
  for (size_t i = 0; i < rc->nev; i++) {
    const run_ride_eval *e = &rc->ev[i];
    report_json_begin_object(j);
    report_json_kv_number(j, "speed_kmh", e->speed_kmh);
    report_json_kv_number(j, "distance_m", e->distance_m);
    char key[96];
    for (size_t k = 0; k < rc->nmodel; k++) {
      snprintf(key, sizeof key, "absorbed_power_%s_W", rc->name[k]);
      report_json_kv_number(j, key, e->p_w[k]);
    }
    for (size_t k = 0; k < rc->nmodel; k++) {
      snprintf(key, sizeof key, "wk_rms_%s_m_s2", rc->name[k]);
      report_json_kv_number(j, key, e->wk_rms[k]);
    }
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

/* one group of ride.csv's header: PREFIX_NAME_SUFFIX for every model */
static void csv_group(FILE *f, const run_ride_course *rc, const char *prefix, const char *suffix) {
  for (size_t k = 0; k < rc->nmodel; k++)
    fprintf(f, ",%s%s%s", prefix, rc->name[k], suffix);
}

static int write_csv(const run_ride_course *rc, size_t n, const char *path, px_err *err) {
  px_out out;
  int st = px_out_open(&out, path, err);
  if (st) return st;
  /* the models of the first course (every course's are the registry's) */
  const run_ride_course none = {.nmodel = 0};
  const run_ride_course *r0 = n ? &rc[0] : &none;
  fprintf(out.f, "profile,course_rms_m,speed_kmh,distance_m");
  csv_group(out.f, r0, "absorbed_power_", "_W");
  csv_group(out.f, r0, "wk_rms_", "_m_s2");
  csv_group(out.f, r0, "ride_limiting_speed_", "_kmh");
  csv_group(out.f, r0, "status_", "");
  fprintf(out.f, "\n");
  for (size_t i = 0; i < n; i++) {
    /* the course's figures on each of its rows; an empty cell where there is none */
    char rms[32] = "", lim[RUN_MODEL_MAX][32] = {""};
    if (isfinite(rc[i].course_rms_m)) snprintf(rms, sizeof rms, "%.17g", rc[i].course_rms_m);
    for (size_t m = 0; m < rc[i].nmodel; m++)
      if (isfinite(rc[i].limit_kmh[m])) snprintf(lim[m], 32, "%.17g", rc[i].limit_kmh[m]);
    for (size_t k = 0; k < rc[i].nev; k++) {
      const run_ride_eval *e = &rc[i].ev[k];
      fprintf(out.f, "%s,%s,%.17g,%.17g", rc[i].profile, rms, e->speed_kmh, e->distance_m);
      for (size_t m = 0; m < rc[i].nmodel; m++)
        fprintf(out.f, ",%.17g", e->p_w[m]);
      for (size_t m = 0; m < rc[i].nmodel; m++)
        fprintf(out.f, ",%.17g", e->wk_rms[m]);
      for (size_t m = 0; m < rc[i].nmodel; m++)
        fprintf(out.f, ",%s", lim[m]);
      for (size_t m = 0; m < rc[i].nmodel; m++)
        fprintf(out.f, ",%s", run_ride_status_names[rc[i].status[m]]);
      fprintf(out.f, "\n");
    }
  }
  return px_out_finish(&out, PX_OK, err);
}

/* ---------------------------------------------------------------- figures */

/* absorbed power against speed: every model's evaluations as points joined, the limit line,
 * and a marker at each model's ride-limiting speed found (the legend below, off the crossing) */
static int power_figure(const run_ride_course *rc, const run_ride_opts *o, int idx, char **svg,
                        px_err *err) {
  size_t n = rc->nev, nm = plotted(rc);
  double *x = malloc((n + 1) * sizeof *x), *y = malloc((nm ? nm : 1) * (n + 1) * sizeof *y);
  int st = PX_ERUN;
  if (!x || !y) goto cleanup;
  for (size_t i = 0; i < n; i++) {
    x[i] = rc->ev[i].speed_kmh;
    for (size_t k = 0; k < nm; k++)
      y[k * (n + 1) + i] = rc->ev[i].p_w[k];
  }
  double lx[2] = {n ? x[0] : 0, n ? x[n - 1] : 1}, ly[2] = {o->limit_w, o->limit_w};
  char title[96], id[32], lim[64], lab[REPORT_PLOT_MAX_MARKERS][96];
  snprintf(title, sizeof title, "absorbed power against speed, %s", rc->profile);
  snprintf(id, sizeof id, "ridep%d", idx);
  snprintf(lim, sizeof lim, "limit %.4g W", o->limit_w);
  report_plot p = {.title = title,
                   .xlabel = "speed (km/h); each point an evaluated speed",
                   .ylabel = "absorbed power (W)",
                   .nseries = (int)nm + 1,
                   .logy = 1,
                   .id = id,
                   .legend = REPORT_LEGEND_BELOW};
  for (size_t k = 0; k < nm; k++) { /* the reference solid, the engines dashed */
    p.series[k] = (report_series){x, y + k * (n + 1), n, 0, rc->name[k], k > 0, 0};
    p.points |= 1u << k;
  }
  p.series[nm] = (report_series){lx, ly, 2, 0x000000, lim, 1, 0};
  for (size_t k = 0; k < nm && p.nmarkers < REPORT_PLOT_MAX_MARKERS; k++) {
    if (rc->status[k] != RUN_RIDE_FOUND) continue;
    snprintf(lab[p.nmarkers], sizeof lab[0], "%s: limit found %.4g km/h", rc->name[k],
             rc->limit_kmh[k]);
    p.markers[p.nmarkers] = (report_marker){rc->limit_kmh[k], lab[p.nmarkers], 0xCF222E, 1};
    p.nmarkers++;
  }
  st = report_plot_lines(&p, svg, err);
cleanup:
  free(x);
  free(y);
  if (st == PX_ERUN && !err->msg[0]) px_errorf(err, PX_ERUN, "ride: out of memory");
  return st;
}

/* the ride-limiting speed of every model per course, the courses as categories in order of
 * their RMS elevation, each named with it (two courses are two labelled points, not a line
 * over an unlabelled 4.47 .. 4.72 mm axis) */
int run_ride_roughness_svg(const run_ride_course *rc, size_t n, char **svg, px_err *err) {
  static double x[REPORT_PLOT_MAX_SERIES][64], y[REPORT_PLOT_MAX_SERIES][64];
  static char cat[64][64];
  const char *cats[64];
  size_t m[REPORT_PLOT_MAX_SERIES] = {0}, nm = n ? plotted(&rc[0]) : 0, ord[64], nc = 0;
  for (size_t i = 0; i < n && i < 64; i++) { /* by RMS, a course without one last */
    size_t j = nc++;
    double ri = isfinite(rc[i].course_rms_m) ? rc[i].course_rms_m : INFINITY;
    for (; j > 0; j--) {
      double rj = isfinite(rc[ord[j - 1]].course_rms_m) ? rc[ord[j - 1]].course_rms_m : INFINITY;
      if (rj <= ri) break;
      ord[j] = ord[j - 1];
    }
    ord[j] = i;
  }
  for (size_t c = 0; c < nc; c++) {
    const run_ride_course *q = &rc[ord[c]];
    if (isfinite(q->course_rms_m))
      snprintf(cat[c], sizeof cat[c], "%s, RMS %.3g mm", q->profile, 1000 * q->course_rms_m);
    else
      snprintf(cat[c], sizeof cat[c], "%s", q->profile);
    cats[c] = cat[c];
    for (size_t k = 0; k < nm; k++)
      if (isfinite(q->limit_kmh[k])) x[k][m[k]] = (double)c, y[k][m[k]++] = q->limit_kmh[k];
  }
  report_plot p = {.title = "ride-limiting speed against course roughness",
                   .xlabel = "course, in order of RMS elevation",
                   .ylabel = "ride-limiting speed (km/h)",
                   .nseries = (int)nm,
                   .id = "rideroughness",
                   .xcats = cats,
                   .nxcats = (int)nc,
                   .nolines = (1u << REPORT_PLOT_MAX_SERIES) - 1, /* courses: no line between */
                   .legend = REPORT_LEGEND_BELOW};
  for (size_t k = 0; k < nm; k++) {
    p.series[k] = (report_series){x[k], y[k], m[k], 0, rc[0].name[k], k > 0, 0};
    p.points |= 1u << k;
  }
  return report_plot_lines(&p, svg, err);
}

/* ---------------------------------------------------------------- ride.html */

/* course, RMS, each model's limit, each engine's difference from the reference, monotonic */
static void course_table(report_html *h, const run_ride_course *rc, size_t n) {
  size_t nm = n ? rc[0].nmodel : 2, nc = 2 + nm + (nm > 1 ? nm - 1 : 0) + 1;
  char(*hcell)[64] = calloc(nc, 64);
  const char **hdr = calloc(nc, sizeof *hdr);
  char(*cell)[64] = calloc(n * nc + 1, 64);
  const char **cp = calloc(n * nc + 1, sizeof *cp);
  if (!hcell || !hdr || !cell || !cp) goto cleanup;
  size_t u = 0;
  snprintf(hcell[u++], 64, "course");
  snprintf(hcell[u++], 64, "RMS (mm)");
  for (size_t k = 0; k < nm; k++)
    snprintf(hcell[u++], 64, "%s limit (km/h)", n ? rc[0].name[k] : "");
  for (size_t k = 1; k < nm; k++)
    if (nm == 2)
      snprintf(hcell[u++], 64, "difference (km/h)");
    else
      snprintf(hcell[u++], 64, "%s - %s (km/h)", rc[0].name[k], rc[0].name[0]);
  snprintf(hcell[u++], 64, "monotonic");
  for (size_t k = 0; k < nc; k++)
    hdr[k] = hcell[k];
  for (size_t i = 0; i < n; i++) {
    char(*c)[64] = cell + nc * i;
    size_t j = 0;
    snprintf(c[j++], 64, "%s", rc[i].profile);
    if (isfinite(rc[i].course_rms_m))
      snprintf(c[j++], 64, "%.4g", 1000 * rc[i].course_rms_m);
    else
      snprintf(c[j++], 64, "(generated)");
    for (size_t k = 0; k < nm; k++, j++)
      if (rc[i].status[k] == RUN_RIDE_FOUND)
        snprintf(c[j], 64, "%.4g", rc[i].limit_kmh[k]);
      else if (rc[i].status[k] == RUN_RIDE_NOT_REACHED)
        snprintf(c[j], 64, "none: never reached");
      else
        snprintf(c[j], 64, "none: exceeded at the first speed");
    for (size_t k = 1; k < nm; k++, j++)
      if (isfinite(rc[i].limit_kmh[k] - rc[i].limit_kmh[0]))
        snprintf(c[j], 64, "%.3g", rc[i].limit_kmh[k] - rc[i].limit_kmh[0]);
      else
        snprintf(c[j], 64, "(no speed)");
    int mono = 1;
    for (size_t k = 0; k < nm; k++)
      mono &= rc[i].monotonic[k] != 0;
    snprintf(c[j++], 64, "%s", mono ? "yes" : "NO");
    for (size_t q = 0; q < nc; q++)
      cp[nc * i + q] = c[q];
  }
  report_html_table(h, "Ride-limiting speed per course", nc, hdr, cp, n);
cleanup:
  free(hcell);
  free(hdr);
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
  if (rough)
    report_html_figure(&h, rough,
                       n && rc[0].nmodel > 2
                           ? "Ride-limiting speed against course RMS, every model."
                           : "Ride-limiting speed against course RMS, both models.");
  for (size_t i = 0; i < n && !st; i++) {
    char *svg = NULL;
    st = power_figure(&rc[i], o, (int)i, &svg, err);
    if (!st) report_html_figure(&h, svg, "Absorbed power against speed; dashed: the limit.");
    free(svg);
    for (int k = 0; k < (int)rc[i].nmodel && !st; k++) {
      if (rc[i].status[k] != RUN_RIDE_FOUND) {
        char why[512];
        run_ride_explain(&rc[i], k, o, why, sizeof why);
        snprintf(p, sizeof p, "%s, %s: %s.", rc[i].profile, rc[i].name[k], why);
        report_html_paragraph(&h, p);
      }
      if (!rc[i].monotonic[k]) {
        snprintf(p, sizeof p,
                 "%s, %s: absorbed power is not monotonic in speed: %d crossings "
                 "over the step grid (ride.json lists them).",
                 rc[i].profile, rc[i].name[k], rc[i].ncross[k]);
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
