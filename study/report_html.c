/* study.html: the work-precision diagram, the convergence plot and the tables of the study. */
#include "study_internal.h"

#include <ode/version.h>
#include <sundials/sundials_config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct series_buf {
  double x[STUDY_MAX_ROWS], y[STUDY_MAX_ROWS];
  size_t n;
} series_buf;

/* ---------------------------------------------------------------- work-precision */

/* max theta error against cost, one curve per method: ode = 0 the analytic model's
 * integrators against right-hand-side evaluations, ode = 1 the engines against their steps
 * (two panels: an RHS evaluation and an engine step are not the same unit of work) */
static int plot_work_precision(const study_result *r, int ode, char **svg, px_err *err) {
  static const char *const wp_methods[5] = {"cvode-bdf", "cvode-adams", "arkode-erk", "arkode-dirk",
                                            "rk4"};
  series_buf sb[REPORT_PLOT_MAX_SERIES];
  memset(sb, 0, sizeof sb);
  report_plot wp;
  memset(&wp, 0, sizeof wp);
  wp.title = ode ? "work-precision: the engines" : "work-precision: the analytic model";
  wp.xlabel = ode ? "cost: engine steps (1), log scale"
                  : "cost: right-hand-side evaluations (1), log scale";
  wp.ylabel = "max |theta - theta_ref| (rad)";
  wp.logx = wp.logy = 1;
  wp.id = ode ? "wp-ode" : "wp";
  wp.legend = REPORT_LEGEND_BELOW;
  int ns = ode ? r->nengines : 5;
  if (ns > REPORT_PLOT_MAX_SERIES) ns = REPORT_PLOT_MAX_SERIES;
  for (int s = 0; s < ns; s++) {
    series_buf *b = &sb[s];
    const char *name = ode ? r->engines[s].method : wp_methods[s];
    for (size_t i = 0; i < r->nrows; i++) {
      const study_row *w = &r->rows[i];
      if (!w->ok || strcmp(w->method, name) != 0) continue;
      if (w->role != STUDY_TOLERANCE && w->role != STUDY_RK4 && w->role != STUDY_WORLD &&
          w->role != STUDY_ENGINE_TOL)
        continue;
      long cost = ode ? w->steps : w->rhs_evals;
      if (cost < 0) continue;
      b->x[b->n] = (double)cost;
      b->y[b->n++] = w->m.err_theta_max;
    }
    wp.series[s] = (report_series){b->x, b->y, b->n, 0, name, 0, 0};
  }
  wp.nseries = ns;
  wp.points = (1u << wp.nseries) - 1; /* each run a diamond: a rung is a measurement */
  return report_plot_lines(&wp, svg, err);
}

/* ---------------------------------------------------------------- convergence */

/* error against the ladder's setting and the self-convergence, for the step ladders (rk4 and
 * the engines at a fixed step; tol = 0) or the engines' tolerance ladders (tol = 1); *svg
 * stays NULL when there is no such ladder */
static int plot_convergence(const study_result *r, int tol, char **svg, px_err *err) {
  series_buf cb[REPORT_PLOT_MAX_SERIES];
  char labels[REPORT_PLOT_MAX_SERIES][96];
  memset(cb, 0, sizeof cb);
  report_plot cv;
  memset(&cv, 0, sizeof cv);
  cv.title = tol ? "convergence of the tolerance ladders" : "convergence";
  cv.xlabel = tol ? "tolerance (the engine's unit)" : "step h (s)";
  cv.ylabel = "theta error (rad)";
  cv.logx = cv.logy = 1;
  cv.id = tol ? "cv-tol" : "cv";
  cv.legend = REPORT_LEGEND_BELOW;
  int ns = 0;
  for (int o = 0; o < r->norders && ns + 2 <= REPORT_PLOT_MAX_SERIES; o++) {
    const study_order *od = &r->orders[o];
    if (od->is_tolerance != tol) continue;
    int role = o == 0 ? STUDY_RK4 : tol ? STUDY_ENGINE_TOL : STUDY_WORLD;
    series_buf *a = &cb[ns], *b = &cb[ns + 1];
    for (size_t i = 0; i < r->nrows; i++) {
      const study_row *w = &r->rows[i];
      if (!w->ok || w->role != role || strcmp(w->method, od->method) != 0) continue;
      a->x[a->n] = tol ? w->tol : w->step_s;
      a->y[a->n++] = w->m.err_theta_max;
    }
    for (int k = 0; k < od->nself; k++) {
      b->x[k] = od->self_h[k];
      b->y[k] = od->self_e[k];
    }
    b->n = (size_t)od->nself;
    snprintf(labels[ns], sizeof labels[ns], "%s: max |theta - theta_ref|", od->method);
    snprintf(labels[ns + 1], sizeof labels[ns + 1], "%s: max |theta_h - theta_h/2|", od->method);
    cv.series[ns] = (report_series){a->x, a->y, a->n, 0, labels[ns], 0, 0};
    cv.series[ns + 1] = (report_series){b->x, b->y, b->n, 0, labels[ns + 1], 1, 0};
    ns += 2;
  }
  if (ns == 0) return PX_OK;
  cv.nseries = ns;
  cv.points = (1u << ns) - 1;
  return report_plot_lines(&cv, svg, err);
}

/* ---------------------------------------------------------------- the page's top */

/* the study's conclusion, a sentence per engine: how far its peak |theta''| is from the
 * reference at the user's setting, how much of it is numerical error and how much the model;
 * then what the model part is (study_engine_words) */
static void html_headline(report_html *h, const study_result *r) {
  char buf[1024];
  for (int e = 0; e < r->nengines; e++) {
    const study_engine *en = &r->engines[e];
    const study_split *s = &en->split[0];
    const char *what = en->is_tolerance ? "tolerance" : "step";
    if (isfinite(s->step_part_rel) && isfinite(s->model_part_rel))
      snprintf(buf, sizeof buf,
               "Conclusion: at %s = %g %s the %s model's peak pitch acceleration |θ̈| is %.6g "
               "rad/s² against the reference's %.6g rad/s², a deviation of %+.4f %%: %+.4f %% is "
               "the engine's %s "
               "error (it goes as the %s to the power %.2f) and %+.4f %% remains at %s = 0, "
               "the difference between the two models themselves.",
               en->key, en->user_value, en->unit, en->name, s->user_value, s->ref_value,
               100 * s->dev_user_rel, 100 * s->step_part_rel, what, what, en->split_order,
               100 * s->model_part_rel, en->is_tolerance ? "tol" : "h");
    else
      snprintf(buf, sizeof buf,
               "Conclusion: at %s = %g %s the %s model's peak pitch acceleration |θ̈| is %.6g "
               "rad/s² against the reference's %.6g rad/s², a deviation of %+.4f %%; it is not "
               "split into %s error "
               "and model difference, because its ladder is not in its asymptotic range.",
               en->key, en->user_value, en->unit, en->name, s->user_value, s->ref_value,
               100 * s->dev_user_rel, what);
    report_html_paragraph(h, buf);
    study_engine_words(en, buf, sizeof buf);
    report_html_paragraph(h, buf);
  }
}

/* title, what is held against what, the reference's self-check and the two figures */
static void html_top(report_html *h, FILE *f, const study_result *r, const cfg_config *c,
                     const char *const svg_wp[2], const char *const svg_cv[2]) {
  char title[400], buf[2048];
  snprintf(title, sizeof title, "pitchx study: %s", r->config);
  report_html_begin(h, f, title);
  report_html_heading(h, 1, title);
  html_headline(h, r);
  snprintf(buf, sizeof buf,
           "Every run of the analytic model (eq. (1)-(4)) and of every engine is held against "
           "one reference, the analytic model by cvode-bdf at rtol %.0e, atol %.0e, on the "
           "output grid t_k = k/%g Hz over %g s. Terrain: %s",
           r->ref_rtol, r->ref_atol, r->output_hz, r->duration_s, r->terrain);
  report_html_paragraph(h, buf);
  for (int i = 0; i < c->nwarnings && i < 16; i++)
    report_html_paragraph(h, c->warnings[i]);

  char v_ref[5][64];
  snprintf(v_ref[0], 64, "%.3g rad", r->check.err_theta_max);
  snprintf(v_ref[1], 64, "%.3g rad", r->check.err_phi_max);
  snprintf(v_ref[2], 64, "%.3g rad/s^2", r->check.err_thdd_max);
  snprintf(v_ref[3], 64, "%.9g rad", r->eq_theta);
  snprintf(v_ref[4], 64, "%.9g rad", r->ode_eq_theta);
  report_kv kv[] = {{"config", r->config},
                    {"pitchx", px_version()},
                    {"SUNDIALS", SUNDIALS_VERSION},
                    {"ODE", dODE_VERSION},
                    {"reference uncertainty, max |theta_erk - theta_bdf|", v_ref[0]},
                    {"reference uncertainty, max |phi_erk - phi_bdf|", v_ref[1]},
                    {"reference uncertainty, max |theta''_erk - theta''_bdf|", v_ref[2]},
                    {"analytic equilibrium theta", v_ref[3]},
                    {"ODE settled theta (user step)", v_ref[4]}};
  report_html_kv_table(h, "reference and its self-check (arkode-erk at the same tolerance)", kv,
                       sizeof kv / sizeof kv[0]);

  report_html_heading(h, 2, "Work-precision");
  report_html_figure(h, svg_wp[0],
                     "The analytic model: max theta error against the reference versus "
                     "right-hand-side evaluations, log-log. Adaptive methods: rtol 1e-3 .. "
                     "1e-10; rk4: steps 1e-3/2^k s.");
  report_html_figure(h, svg_wp[1],
                     "The engines: max theta error against the reference versus engine steps, "
                     "log-log, over each engine's ladder (its step halved, or in an adaptive "
                     "mode its tolerance). A step is not an RHS evaluation, so the two panels "
                     "do not share an axis.");
  report_html_heading(h, 2, "Convergence of the fixed-step methods");
  if (svg_cv[0])
    report_html_figure(h, svg_cv[0],
                       "Solid: max theta error against the reference versus step. Dashed: "
                       "max |theta_h - theta_h/2| between successive rungs, plotted at h "
                       "(self-convergence, no reference involved).");
  if (svg_cv[1])
    report_html_figure(h, svg_cv[1],
                       "The engines in an adaptive mode: max theta error against the reference "
                       "versus the tolerance (solid) and max |theta_tol - theta_tol/2| between "
                       "successive rungs (dashed).");
}

/* ---------------------------------------------------------------- orders */

static void html_orders(report_html *h, const study_result *r) {
  static const char *const hd[] = {"method",        "fit",        "order",
                                   "R^2",           "rungs used", "local orders (coarse to fine)",
                                   "all-rung order"};
  enum { NC = 7, NR = 3 * (1 + STUDY_ENGINE_MAX) };
  char c[NR][NC][160];
  const char *cp[NR * NC];
  static const char *const what[3] = {"theta max", "theta'' rms", "self-convergence"};
  int nr = 0;
  for (int i = 0; i < r->norders && i < 1 + STUDY_ENGINE_MAX; i++) {
    const study_order *od = &r->orders[i];
    const study_asym *a3[3] = {&od->theta_max, &od->thdd_rms, &od->self};
    nr += 3;
    for (int f = 0; f < 3; f++) {
      const study_asym *a = a3[f];
      char(*row)[160] = c[i * 3 + f];
      snprintf(row[0], 160, "%s", od->method);
      snprintf(row[1], 160, "%s", what[f]);
      study_fmt_order(row[2], 160, a);
      if (isfinite(a->fit.r2))
        snprintf(row[3], 160, "%.4f", a->fit.r2);
      else
        snprintf(row[3], 160, "-");
      if (a->asymptotic)
        snprintf(row[4], 160, "%d of %d (%.4g .. %.4g %s)", a->fit.n, a->nrungs,
                 a->h[a->first_used], a->h[a->nrungs - 1], od->is_tolerance ? "tol" : "s");
      else
        snprintf(row[4], 160, "0 of %d", a->nrungs);
      size_t used = 0;
      row[5][0] = '\0';
      for (int k = 0; k + 1 < a->nrungs && used < 160; k++)
        used +=
            (size_t)snprintf(row[5] + used, 160 - used, "%s%.2f", k ? " " : "", a->local_order[k]);
      study_fmt_g(row[6], 160, a->all.order);
      for (int k = 0; k < NC; k++)
        cp[(i * 3 + f) * NC + k] = row[k];
    }
  }
  char cap[300];
  snprintf(cap, sizeof cap,
           "observed orders: least-squares slope of log10 error against log10 h over the finest "
           "rungs whose local orders log(e_k/e_k+1)/log(h_k/h_k+1) are within %.0f %% of it "
           "(at least three, else not in the asymptotic range)",
           100 * r->orders[0].theta_max.tol_rel);
  report_html_table(h, cap, NC, hd, cp, (size_t)nr);
}

/* ---------------------------------------------------------------- split */

/* one engine's split table: peak and RMS theta'' */
static void html_split_engine(report_html *h, const study_engine *en) {
  char buf[2048], at[96];
  snprintf(at, sizeof at, "%s at %s (rad/s^2)", en->name, en->key);
  const char *hd[] = {"quantity",
                      "reference (rad/s^2)",
                      at,
                      "deviation at the config's setting",
                      "deviation at the finest rung",
                      "extrapolated to 0 (Richardson)",
                      "0 (Richardson, next-coarser pair)",
                      en->is_tolerance ? "tolerance part" : "step part",
                      "model part",
                      "arm inertia / 1000 changes by"};
  enum { NS = 10 };
  char cs[2][NS][48];
  const char *cp[2 * NS];
  for (int i = 0; i < 2; i++) {
    const study_split *s = &en->split[i];
    snprintf(cs[i][0], 48, "%s", i == 0 ? "peak |θ̈| (rad/s²)" : "RMS θ̈ (rad/s²)");
    snprintf(cs[i][1], 48, "%.6g", s->ref_value);
    snprintf(cs[i][2], 48, "%.6g", s->user_value);
    const double pct[7] = {s->dev_user_rel,      s->dev_finest_rel, s->dev_zero_rel,
                           s->dev_zero_prev_rel, s->step_part_rel,  s->model_part_rel,
                           s->arm_delta_rel};
    for (int k = 0; k < 7; k++) {
      if (isfinite(pct[k]))
        snprintf(cs[i][3 + k], 48, "%.4f %%", 100 * pct[k]);
      else
        snprintf(cs[i][3 + k], 48, "-");
    }
    for (int k = 0; k < NS; k++)
      cp[i * NS + k] = cs[i][k];
  }
  if (isfinite(en->split_order))
    snprintf(buf, sizeof buf,
             "%s's deviation from the reference at %s = %g %s, split by Richardson "
             "extrapolation of the two finest rungs with the order over the asymptotic range%s, "
             "%.3f",
             en->method, en->key, en->user_value, en->unit,
             en->order_from_self ? " of the self-convergence (the error against the reference "
                                   "levels off at the model difference)"
                                 : "",
             en->split_order);
  else
    snprintf(buf, sizeof buf,
             "%s's deviation from the reference at %s = %g %s; not split: its ladder is not in "
             "the asymptotic range, so there is no order to extrapolate with",
             en->method, en->key, en->user_value, en->unit);
  report_html_table(h, buf, NS, hd, cp, 2);
  if (en->arm_row < 0 && en->arm_key[0]) {
    snprintf(buf, sizeof buf, "%s: the arm inertia variant was %s", en->method, en->arm_note);
    report_html_paragraph(h, buf);
  }
}

static void html_split(report_html *h, const study_result *r) {
  report_html_heading(h, 2, "Numerical error and model difference");
  for (int e = 0; e < r->nengines; e++)
    html_split_engine(h, &r->engines[e]);
}

/* ---------------------------------------------------------------- every run */

static int html_runs(report_html *h, const study_result *r, px_err *err) {
  int rc = PX_OK;
  static const char *const hd[] = {"method",
                                   "setting",
                                   "role",
                                   "wall (s)",
                                   "steps",
                                   "RHS evals",
                                   "theta max (rad)",
                                   "theta rms (rad)",
                                   "phi max (rad)",
                                   "phi rms (rad)",
                                   "theta'' max (rad/s^2)",
                                   "theta'' rms (rad/s^2)",
                                   "peak theta'' (rad/s^2)",
                                   "rms theta'' (rad/s^2)"};
  enum { NC = 14 };
  char **cells = calloc(r->nrows * NC, sizeof *cells);
  if (!cells) return px_errorf(err, PX_ERUN, "study: no memory");
  for (size_t i = 0; i < r->nrows; i++) {
    const study_row *w = &r->rows[i];
    char t[NC][64];
    snprintf(t[0], 64, "%s", w->method);
    study_fmt_setting(t[1], 64, w);
    snprintf(t[2], 64, "%s%s", study_role_name(w->role), w->ok ? "" : " (did not complete)");
    snprintf(t[3], 64, "%.3g", w->wall_s);
    if (w->steps >= 0)
      snprintf(t[4], 64, "%ld", w->steps);
    else
      snprintf(t[4], 64, "-");
    if (w->rhs_evals >= 0)
      snprintf(t[5], 64, "%ld", w->rhs_evals);
    else
      snprintf(t[5], 64, "-");
    const double *mv = &w->m.err_theta_max;
    for (int k = 0; k < 8; k++) /* errors: 3 digits; the values themselves: 7, which show a
                                   deviation of 1e-6 of them (67.5 hid one of 0.04 %) */
      if (k < 6)
        study_fmt_g(t[6 + k], 64, mv[k]);
      else if (isfinite(mv[k]))
        snprintf(t[6 + k], 64, "%.7g", mv[k]);
      else
        snprintf(t[6 + k], 64, "-");
    for (int k = 0; k < NC; k++) {
      cells[i * NC + k] = strdup(t[k]);
      if (!cells[i * NC + k]) {
        rc = px_errorf(err, PX_ERUN, "study: no memory");
        goto cleanup;
      }
    }
  }
  report_html_table(h, "every run against the reference", NC, hd, (const char *const *)cells,
                    r->nrows);
cleanup:
  for (size_t i = 0; i < r->nrows * NC; i++)
    free(cells[i]);
  free(cells);
  return rc;
}

/* ---------------------------------------------------------------- notes */

/* the runs that did not complete, and the study's wall time */
static void html_notes(report_html *h, const study_result *r) {
  char buf[2048];
  for (size_t i = 0; i < r->nrows; i++)
    if (!r->rows[i].ok) {
      char set[64];
      study_fmt_setting(set, sizeof set, &r->rows[i]);
      snprintf(buf, sizeof buf, "%s at %s did not complete: %s", r->rows[i].method, set,
               r->rows[i].note);
      report_html_paragraph(h, buf);
    }
  if (!r->quick_works)
    report_html_paragraph(h, "dWorldQuickStep: no tried setting completed the run (see above).");
  snprintf(buf, sizeof buf, "Whole study: %.3g s wall time.", r->wall_s);
  report_html_paragraph(h, buf);
}

int study_write_html(const study_result *r, const cfg_config *c, const char *path, px_err *err) {
  px_out o;
  char *svg_wp[2] = {NULL, NULL}, *svg_cv[2] = {NULL, NULL};
  int rc = px_out_open(&o, path, err);
  if (rc) return rc;
  if ((rc = plot_work_precision(r, 0, &svg_wp[0], err))) goto cleanup;
  if ((rc = plot_work_precision(r, 1, &svg_wp[1], err))) goto cleanup;
  if ((rc = plot_convergence(r, 0, &svg_cv[0], err))) goto cleanup;
  if ((rc = plot_convergence(r, 1, &svg_cv[1], err))) goto cleanup;
  report_html h;
  html_top(&h, o.f, r, c, (const char *const *)svg_wp, (const char *const *)svg_cv);
  html_orders(&h, r);
  html_split(&h, r);
  if ((rc = html_runs(&h, r, err))) goto cleanup;
  html_notes(&h, r);
  if ((rc = report_html_end(&h, err))) goto cleanup;
  rc = px_out_commit(&o, err);
  o.f = NULL;
cleanup:
  if (rc && o.f) px_out_abort(&o);
  free(svg_wp[0]);
  free(svg_wp[1]);
  free(svg_cv[0]);
  free(svg_cv[1]);
  return rc;
}
