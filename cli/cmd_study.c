/* pitchx study: the solver-difference study (issue 5) and its outputs.
 *
 * Runs study_run (study.c) and writes DIR/study.csv (one row per run), DIR/study.json (the
 * rows, the fitted orders p of log10 err = p log10 h + log10 C, the reference's self-check
 * and the split D(h_user) = step part + model part D0) and DIR/study.html (work-precision
 * diagram, convergence plot, tables), the directory as a whole atomically.
 */
#include "args.h"
#include "commands.h"
#include "report.h"
#include "study.h"

#include <ode/version.h>
#include <sundials/sundials_config.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const cli_option options[] = {
    {"--deterministic", NULL,
     "write every wall time as 0 so that the files are byte-identical "
     "across runs"},
};

static const cli_spec spec = {
    .name = "study",
    .operands = "CONFIG",
    .summary = "Solver-difference study: every integrator over a tolerance or step ladder "
               "against a cvode-bdf rtol 1e-12 reference; fitted orders; the split of the ODE "
               "model's deviation into step error and model difference.",
    .min_operands = 1,
    .max_operands = 1,
    .out_metavar = "DIR",
    .out_help = "write study.csv, study.json and study.html into DIR, atomically as a whole "
                "(default: out/<config name>/study)",
    .options = options,
    .noptions = 1,
    .details = "CONFIG is a preset (paper, paper-knm) or an INI file. Runs: the reference "
               "(cvode-bdf rtol 1e-12, atol 1e-14) and its check (arkode-erk at the same "
               "tolerance); cvode-bdf, cvode-adams, arkode-erk, arkode-dirk at rtol 1e-3 .. "
               "1e-10 (atol = rtol/100); rk4 at 1e-3/2^k s; ODE dWorldStep from the coarsest "
               "stable step 1e-3/2^k s, halving, and at [mbd] step_s; dWorldQuickStep at step_s "
               "with 10 and 20 iterations. docs/study.md has the details.\n",
    .exits = "  0  success\n  2  bad input or usage\n  3  a run could not complete, or the "
             "output could not be written\n",
};

/* ---------------------------------------------------------------- helpers */

static const char *role_name(int role) {
  switch (role) {
  case STUDY_REFERENCE:
    return "reference";
  case STUDY_CHECK:
    return "reference-check";
  case STUDY_TOLERANCE:
    return "tolerance-ladder";
  case STUDY_RK4:
    return "step-ladder";
  case STUDY_WORLD:
    return "step-ladder";
  case STUDY_WORLD_USER:
    return "user-step";
  case STUDY_WORLD_PROBE:
    return "stability-probe";
  case STUDY_QUICK:
    return "quick-stepper";
  case STUDY_ARM:
    return "model-variant";
  default:
    return "?";
  }
}

/* %.10g, or an empty cell for a number that is not finite */
static void csv_num(FILE *f, double v) {
  if (isfinite(v))
    fprintf(f, ",%.10g", v);
  else
    fputc(',', f);
}

static void csv_long(FILE *f, long v) {
  if (v >= 0)
    fprintf(f, ",%ld", v);
  else
    fputc(',', f);
}

static int join(char *buf, size_t n, const char *dir, const char *name, px_err *err) {
  if ((size_t)snprintf(buf, n, "%s/%s", dir, name) >= n)
    return px_errorf(err, PX_EINPUT, "%s/%s: path too long", dir, name);
  return PX_OK;
}

/* mkdir -p of path's parent folders */
static int make_parents(const char *path, px_err *err) {
  char buf[4096];
  if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
    return px_errorf(err, PX_EINPUT, "%.200s...: output path too long", path);
  for (char *p = buf + 1; *p; p++) {
    if (*p != '/') continue;
    *p = '\0';
    if (mkdir(buf, 0777) != 0 && errno != EEXIST)
      return px_errorf(err, PX_ERUN, "%s: cannot create the folder: %s", buf, strerror(errno));
    *p = '/';
  }
  return PX_OK;
}

static void fmt_setting(char *buf, size_t n, const study_row *w) {
  if (isfinite(w->rtol))
    snprintf(buf, n, "rtol %.0e", w->rtol);
  else
    snprintf(buf, n, "step %.6g s", w->step_s);
}

static void fmt_g(char *buf, size_t n, double v) {
  if (isfinite(v))
    snprintf(buf, n, "%.3g", v);
  else
    snprintf(buf, n, "-");
}

/* ---------------------------------------------------------------- study.csv */

static const char *const csv_header =
    "method,rtol,step_s,role,completed,err_theta_max_rad,err_theta_rms_rad,err_phi_max_rad,"
    "err_phi_rms_rad,err_thdd_max_rad_s2,err_thdd_rms_rad_s2,peak_thdd_rad_s2,rms_thdd_rad_s2,"
    "steps,rhs_evals,wall_s";

static int write_csv(const study_result *r, const char *path, px_err *err) {
  px_out o;
  int rc = px_out_open(&o, path, err);
  if (rc) return rc;
  fprintf(o.f, "%s\n", csv_header);
  for (size_t i = 0; i < r->nrows; i++) {
    const study_row *w = &r->rows[i];
    fprintf(o.f, "%s", w->method);
    csv_num(o.f, w->rtol);
    csv_num(o.f, w->step_s);
    fprintf(o.f, ",%s,%d", role_name(w->role), w->ok);
    const study_metrics *m = &w->m;
    csv_num(o.f, m->err_theta_max);
    csv_num(o.f, m->err_theta_rms);
    csv_num(o.f, m->err_phi_max);
    csv_num(o.f, m->err_phi_rms);
    csv_num(o.f, m->err_thdd_max);
    csv_num(o.f, m->err_thdd_rms);
    csv_num(o.f, m->peak_thdd);
    csv_num(o.f, m->rms_thdd);
    csv_long(o.f, w->steps);
    csv_long(o.f, w->rhs_evals);
    fprintf(o.f, ",%.6g\n", w->wall_s);
  }
  return px_out_commit(&o, err);
}

/* ---------------------------------------------------------------- study.json */

static void json_metrics(report_json *j, const study_metrics *m) {
  report_json_kv_number(j, "err_theta_max_rad", m->err_theta_max);
  report_json_kv_number(j, "err_theta_rms_rad", m->err_theta_rms);
  report_json_kv_number(j, "err_phi_max_rad", m->err_phi_max);
  report_json_kv_number(j, "err_phi_rms_rad", m->err_phi_rms);
  report_json_kv_number(j, "err_thdd_max_rad_s2", m->err_thdd_max);
  report_json_kv_number(j, "err_thdd_rms_rad_s2", m->err_thdd_rms);
  report_json_kv_number(j, "peak_thdd_rad_s2", m->peak_thdd);
  report_json_kv_number(j, "rms_thdd_rad_s2", m->rms_thdd);
}

static void json_fit(report_json *j, const char *key, const study_fit *f) {
  report_json_key(j, key);
  report_json_begin_object(j);
  report_json_kv_number(j, "order", f->order);
  report_json_kv_number(j, "log10_constant", f->intercept);
  report_json_kv_number(j, "r2", f->r2);
  report_json_kv_int(j, "points", f->n);
  report_json_end_object(j);
}

static int write_json(const study_result *r, const cfg_config *c, const char *path, px_err *err) {
  px_out o;
  int rc = px_out_open(&o, path, err);
  if (rc) return rc;
  report_json j;
  report_json_init(&j, o.f);
  report_json_begin_object(&j);
  report_json_kv_string(&j, "schema", "pitchx-study/1");
  report_json_kv_string(&j, "config", r->config);
  report_json_kv_string(&j, "config_source", c->source);
  report_json_kv_string(&j, "pitchx_version", px_version());
  report_json_kv_string(&j, "sundials_version", SUNDIALS_VERSION);
  report_json_kv_string(&j, "ode_version", dODE_VERSION);
  report_json_kv_string(&j, "terrain", r->terrain);
  report_json_kv_number(&j, "duration_s", r->duration_s);
  report_json_kv_number(&j, "output_hz", r->output_hz);
  report_json_kv_number(&j, "user_step_s", r->user_step_s);
  report_json_kv_number(&j, "wall_s", r->wall_s);
  report_json_key(&j, "warnings");
  report_json_begin_array(&j);
  for (int i = 0; i < c->nwarnings && i < 16; i++)
    report_json_string(&j, c->warnings[i]);
  report_json_end_array(&j);

  report_json_key(&j, "reference");
  report_json_begin_object(&j);
  report_json_kv_string(&j, "integrator", "cvode-bdf");
  report_json_kv_number(&j, "rtol", r->ref_rtol);
  report_json_kv_number(&j, "atol", r->ref_atol);
  report_json_kv_string(&j, "check_integrator", "arkode-erk");
  report_json_key(&j, "uncertainty");
  report_json_begin_object(&j);
  json_metrics(&j, &r->check);
  report_json_end_object(&j);
  report_json_end_object(&j);

  report_json_key(&j, "equilibrium");
  report_json_begin_object(&j);
  report_json_kv_number(&j, "analytic_theta_rad", r->eq_theta);
  report_json_kv_number(&j, "analytic_phi_rad", r->eq_phi);
  report_json_kv_number(&j, "ode_theta_rad", r->ode_eq_theta);
  report_json_kv_number(&j, "ode_phi_rad", r->ode_eq_phi);
  report_json_kv_number(&j, "ode_settle_tol_rad", r->settle_tol_rad);
  report_json_end_object(&j);

  report_json_key(&j, "runs");
  report_json_begin_array(&j);
  for (size_t i = 0; i < r->nrows; i++) {
    const study_row *w = &r->rows[i];
    report_json_begin_object(&j);
    report_json_kv_string(&j, "method", w->method);
    report_json_kv_string(&j, "role", role_name(w->role));
    if (isfinite(w->rtol)) report_json_kv_number(&j, "rtol", w->rtol);
    if (isfinite(w->step_s)) report_json_kv_number(&j, "step_s", w->step_s);
    if (w->quick_iterations) report_json_kv_int(&j, "quick_iterations", w->quick_iterations);
    report_json_kv_bool(&j, "completed", w->ok);
    if (!w->ok) report_json_kv_string(&j, "failure", w->note);
    if (w->ok) json_metrics(&j, &w->m);
    report_json_kv_int(&j, "steps", w->steps);
    report_json_kv_int(&j, "rhs_evals", w->rhs_evals);
    report_json_kv_number(&j, "wall_s", w->wall_s);
    report_json_end_object(&j);
  }
  report_json_end_array(&j);

  report_json_key(&j, "orders");
  report_json_begin_array(&j);
  for (int i = 0; i < r->norders; i++) {
    const study_order *od = &r->orders[i];
    report_json_begin_object(&j);
    report_json_kv_string(&j, "method", od->method);
    json_fit(&j, "err_theta_max_rad", &od->theta_max);
    json_fit(&j, "err_thdd_rms_rad_s2", &od->thdd_rms);
    json_fit(&j, "self_theta_max_rad", &od->self);
    report_json_kv_number(&j, "theta_fit_floor_rad", od->floor_rad);
    report_json_end_object(&j);
  }
  report_json_end_array(&j);

  report_json_key(&j, "quick");
  report_json_begin_object(&j);
  report_json_kv_bool(&j, "works", r->quick_works);
  report_json_kv_string(&j, "start",
                        "dWorldStep's settled pose at the user step (the quick "
                        "stepper's own settlement does not converge here)");
  report_json_end_object(&j);

  report_json_key(&j, "split");
  report_json_begin_object(&j);
  report_json_kv_number(&j, "user_step_s", r->user_step_s);
  report_json_kv_number(&j, "order_used", r->orders[1].thdd_rms.order);
  report_json_kv_number(&j, "arm_inertia_kgm2", r->arm_inertia_kgm2);
  for (int i = 0; i < 2; i++) {
    const study_split *s = &r->split[i];
    char key[64];
    snprintf(key, sizeof key, "%s_rad_s2", s->quantity ? s->quantity : "?");
    report_json_key(&j, key);
    report_json_begin_object(&j);
    report_json_kv_number(&j, "reference", s->ref_value);
    report_json_kv_number(&j, "ode_at_user_step", s->user_value);
    report_json_kv_number(&j, "deviation_user_rel", s->dev_user_rel);
    report_json_kv_number(&j, "deviation_finest_rel", s->dev_finest_rel);
    report_json_kv_number(&j, "deviation_zero_step_rel", s->dev_zero_rel);
    report_json_kv_number(&j, "deviation_zero_step_coarser_pair_rel", s->dev_zero_prev_rel);
    report_json_kv_number(&j, "step_part_rel", s->step_part_rel);
    report_json_kv_number(&j, "model_part_rel", s->model_part_rel);
    report_json_kv_number(&j, "arm_inertia_div1000_delta_rel", s->arm_delta_rel);
    report_json_end_object(&j);
  }
  report_json_end_object(&j);
  report_json_end_object(&j);
  rc = report_json_finish(&j, err);
  if (rc) {
    px_out_abort(&o);
    return rc;
  }
  return px_out_commit(&o, err);
}

/* ---------------------------------------------------------------- study.html */

typedef struct series_buf {
  double x[STUDY_MAX_ROWS], y[STUDY_MAX_ROWS];
  size_t n;
} series_buf;

static int write_html(const study_result *r, const cfg_config *c, const char *path, px_err *err) {
  px_out o;
  char *svg1 = NULL, *svg2 = NULL;
  char **cells = NULL;
  int rc = px_out_open(&o, path, err);
  if (rc) return rc;

  /* work-precision: max theta error against cost */
  static const char *const wp_methods[6] = {"cvode-bdf",   "cvode-adams", "arkode-erk",
                                            "arkode-dirk", "rk4",         "ode-world"};
  series_buf sb[6];
  memset(sb, 0, sizeof sb);
  report_plot wp;
  memset(&wp, 0, sizeof wp);
  wp.title = "work-precision";
  wp.xlabel = "cost: RHS evaluations (analytic) or engine steps (ODE)";
  wp.ylabel = "max |theta - theta_ref| (rad)";
  wp.logx = wp.logy = 1;
  wp.id = "wp";
  for (int s = 0; s < 6; s++) {
    for (size_t i = 0; i < r->nrows; i++) {
      const study_row *w = &r->rows[i];
      if (!w->ok || strcmp(w->method, wp_methods[s]) != 0) continue;
      if (w->role != STUDY_TOLERANCE && w->role != STUDY_RK4 && w->role != STUDY_WORLD) continue;
      long cost = w->rhs_evals >= 0 ? w->rhs_evals : w->steps;
      sb[s].x[sb[s].n] = (double)cost;
      sb[s].y[sb[s].n++] = w->m.err_theta_max;
    }
    wp.series[s] = (report_series){sb[s].x, sb[s].y, sb[s].n, 0, wp_methods[s], 0};
  }
  wp.nseries = 6;
  rc = report_plot_lines(&wp, &svg1, err);
  if (rc) goto cleanup;

  /* convergence: error against step for the fixed-step methods */
  series_buf cb[4];
  memset(cb, 0, sizeof cb);
  report_plot cv;
  memset(&cv, 0, sizeof cv);
  cv.title = "convergence";
  cv.xlabel = "step h (s)";
  cv.ylabel = "theta error (rad)";
  cv.logx = cv.logy = 1;
  cv.id = "cv";
  static const int cv_roles[2] = {STUDY_RK4, STUDY_WORLD};
  static const char *const cv_labels[4] = {
      "rk4: max |theta - theta_ref|", "ode-world: max |theta - theta_ref|",
      "rk4: max |theta_h - theta_h/2|", "ode-world: max |theta_h - theta_h/2|"};
  for (int s = 0; s < 2; s++) {
    for (size_t i = 0; i < r->nrows; i++) {
      const study_row *w = &r->rows[i];
      if (!w->ok || w->role != cv_roles[s]) continue;
      cb[s].x[cb[s].n] = w->step_s;
      cb[s].y[cb[s].n++] = w->m.err_theta_max;
    }
    const study_order *od = &r->orders[s];
    for (int k = 0; k < od->nself; k++) {
      cb[2 + s].x[k] = od->self_h[k];
      cb[2 + s].y[k] = od->self_e[k];
    }
    cb[2 + s].n = (size_t)od->nself;
  }
  for (int s = 0; s < 4; s++)
    cv.series[s] = (report_series){cb[s].x, cb[s].y, cb[s].n, 0, cv_labels[s], s >= 2};
  cv.nseries = 4;
  rc = report_plot_lines(&cv, &svg2, err);
  if (rc) goto cleanup;

  report_html h;
  char title[400], buf[2048];
  snprintf(title, sizeof title, "pitchx study: %s", r->config);
  report_html_begin(&h, o.f, title);
  report_html_heading(&h, 1, title);
  snprintf(buf, sizeof buf,
           "Every run of the analytic model (eq. (1)-(4)) and of the ODE model is held against "
           "one reference, the analytic model by cvode-bdf at rtol %.0e, atol %.0e, on the "
           "output grid t_k = k/%g Hz over %g s. Terrain: %s",
           r->ref_rtol, r->ref_atol, r->output_hz, r->duration_s, r->terrain);
  report_html_paragraph(&h, buf);
  for (int i = 0; i < c->nwarnings && i < 16; i++)
    report_html_paragraph(&h, c->warnings[i]);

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
  report_html_kv_table(&h, "reference and its self-check (arkode-erk at the same tolerance)", kv,
                       sizeof kv / sizeof kv[0]);

  report_html_heading(&h, 2, "Work-precision");
  report_html_figure(&h, svg1,
                     "Max theta error against the reference versus cost, log-log. Adaptive "
                     "methods: rtol 1e-3 .. 1e-10; fixed-step methods: steps 1e-3/2^k s.");
  report_html_heading(&h, 2, "Convergence of the fixed-step methods");
  report_html_figure(&h, svg2,
                     "Solid: max theta error against the reference versus step. Dashed: "
                     "max |theta_h - theta_h/2| between successive rungs, plotted at h "
                     "(self-convergence, no reference involved).");

  /* orders */
  {
    static const char *const hd[] = {
        "method", "order (theta max)", "R^2", "points", "order (theta'' rms)",
        "R^2",    "order (self)",      "R^2"};
    char c8[2][8][32];
    const char *cp[16];
    for (int i = 0; i < 2; i++) {
      const study_order *od = &r->orders[i];
      snprintf(c8[i][0], 32, "%s", od->method);
      fmt_g(c8[i][1], 32, od->theta_max.order);
      fmt_g(c8[i][2], 32, od->theta_max.r2);
      snprintf(c8[i][3], 32, "%d", od->theta_max.n);
      fmt_g(c8[i][4], 32, od->thdd_rms.order);
      fmt_g(c8[i][5], 32, od->thdd_rms.r2);
      fmt_g(c8[i][6], 32, od->self.order);
      fmt_g(c8[i][7], 32, od->self.r2);
      for (int k = 0; k < 8; k++)
        cp[i * 8 + k] = c8[i][k];
    }
    report_html_table(&h, "observed orders: least-squares slope of log10 error against log10 h", 8,
                      hd, cp, 2);
  }

  /* split */
  {
    static const char *const hd[] = {"quantity",
                                     "reference (rad/s^2)",
                                     "ODE at step_s (rad/s^2)",
                                     "deviation at step_s",
                                     "deviation at finest step",
                                     "extrapolated to h = 0 (Richardson)",
                                     "h = 0 (Richardson, next-coarser pair)",
                                     "step part",
                                     "model part",
                                     "arm inertia / 1000 changes by"};
    enum { NS = 10 };
    char cs[2][NS][48];
    const char *cp[2 * NS];
    for (int i = 0; i < 2; i++) {
      const study_split *s = &r->split[i];
      snprintf(cs[i][0], 48, "%s", i == 0 ? "peak |theta''|" : "RMS theta''");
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
    snprintf(buf, sizeof buf,
             "the ODE model's deviation from the reference at step_s = %g s, split by "
             "Richardson extrapolation of the two finest rungs with the fitted order %.3g",
             r->user_step_s, r->orders[1].thdd_rms.order);
    report_html_table(&h, buf, NS, hd, cp, 2);
  }

  /* every run */
  {
    static const char *const hd[] = {"method",
                                     "setting",
                                     "role",
                                     "theta max (rad)",
                                     "theta rms (rad)",
                                     "phi max (rad)",
                                     "phi rms (rad)",
                                     "theta'' max (rad/s^2)",
                                     "theta'' rms (rad/s^2)",
                                     "peak theta'' (rad/s^2)",
                                     "rms theta'' (rad/s^2)",
                                     "steps",
                                     "RHS evals",
                                     "wall (s)"};
    enum { NC = 14 };
    cells = calloc(r->nrows * NC, sizeof *cells);
    if (!cells) {
      rc = px_errorf(err, PX_ERUN, "study: no memory");
      goto cleanup;
    }
    for (size_t i = 0; i < r->nrows; i++) {
      const study_row *w = &r->rows[i];
      char t[NC][64];
      snprintf(t[0], 64, "%s", w->method);
      fmt_setting(t[1], 64, w);
      snprintf(t[2], 64, "%s%s", role_name(w->role), w->ok ? "" : " (did not complete)");
      const double *mv = &w->m.err_theta_max;
      for (int k = 0; k < 8; k++)
        fmt_g(t[3 + k], 64, mv[k]);
      if (w->steps >= 0)
        snprintf(t[11], 64, "%ld", w->steps);
      else
        snprintf(t[11], 64, "-");
      if (w->rhs_evals >= 0)
        snprintf(t[12], 64, "%ld", w->rhs_evals);
      else
        snprintf(t[12], 64, "-");
      snprintf(t[13], 64, "%.3g", w->wall_s);
      for (int k = 0; k < NC; k++) {
        cells[i * NC + k] = strdup(t[k]);
        if (!cells[i * NC + k]) {
          rc = px_errorf(err, PX_ERUN, "study: no memory");
          goto cleanup;
        }
      }
    }
    report_html_table(&h, "every run against the reference", NC, hd, (const char *const *)cells,
                      r->nrows);
  }
  for (size_t i = 0; i < r->nrows; i++)
    if (!r->rows[i].ok) {
      snprintf(buf, sizeof buf, "%s at %g s did not complete: %s", r->rows[i].method,
               r->rows[i].step_s, r->rows[i].note);
      report_html_paragraph(&h, buf);
    }
  if (!r->quick_works)
    report_html_paragraph(&h, "dWorldQuickStep: no tried setting completed the run (see above).");
  snprintf(buf, sizeof buf, "Whole study: %.3g s wall time.", r->wall_s);
  report_html_paragraph(&h, buf);
  rc = report_html_end(&h, err);
  if (rc) goto cleanup;
  rc = px_out_commit(&o, err);
  o.f = NULL;

cleanup:
  if (rc && o.f) px_out_abort(&o);
  if (cells) {
    for (size_t i = 0; i < r->nrows * 14; i++)
      free(cells[i]);
    free(cells);
  }
  free(svg1);
  free(svg2);
  return rc;
}

/* ---------------------------------------------------------------- stdout summary */

static void print_summary(const study_result *r, FILE *f) {
  fprintf(f, "pitchx study %s: %g s at %g Hz, reference cvode-bdf rtol %.0e\n", r->config,
          r->duration_s, r->output_hz, r->ref_rtol);
  fprintf(f,
          "reference self-check (arkode-erk): max |dtheta| %.3g rad, max |dphi| %.3g rad, "
          "max |dtheta''| %.3g rad/s^2\n\n",
          r->check.err_theta_max, r->check.err_phi_max, r->check.err_thdd_max);
  fprintf(f, "%-20s %-14s %11s %11s %11s %11s %10s %9s\n", "method", "setting", "thmax_rad",
          "thddrms", "peak_thdd", "rms_thdd", "cost", "wall_s");
  for (size_t i = 0; i < r->nrows; i++) {
    const study_row *w = &r->rows[i];
    char s[32];
    fmt_setting(s, sizeof s, w);
    if (!w->ok) {
      fprintf(f, "%-20s %-14s did not complete\n", w->method, s);
      continue;
    }
    long cost = w->rhs_evals >= 0 ? w->rhs_evals : w->steps;
    fprintf(f, "%-20s %-14s %11.3e %11.3e %11.6g %11.6g %10ld %9.3f\n", w->method, s,
            w->m.err_theta_max, w->m.err_thdd_rms, w->m.peak_thdd, w->m.rms_thdd, cost, w->wall_s);
  }
  fprintf(f, "\n");
  for (int i = 0; i < r->norders; i++) {
    const study_order *o = &r->orders[i];
    fprintf(f,
            "order %-10s theta max: %.3f (R^2 %.4f, %d pts)  theta'' rms: %.3f (R^2 %.4f)  "
            "self: %.3f (R^2 %.4f)\n",
            o->method, o->theta_max.order, o->theta_max.r2, o->theta_max.n, o->thdd_rms.order,
            o->thdd_rms.r2, o->self.order, o->self.r2);
  }
  for (int i = 0; i < 2; i++) {
    const study_split *s = &r->split[i];
    fprintf(f,
            "split %-9s at step %g s: deviation %+.4f %% = step %+.4f %% + model %+.4f %% "
            "(finest step %+.4f %%)\n",
            s->quantity, r->user_step_s, 100 * s->dev_user_rel, 100 * s->step_part_rel,
            100 * s->model_part_rel, 100 * s->dev_finest_rel);
    fprintf(f,
            "      %-9s extrapolated to h = 0: Richardson %+.4f %% (from the next-coarser "
            "pair %+.4f %%); arm inertia / 1000 changes it by %+.4f %%\n",
            "", 100 * s->dev_zero_rel, 100 * s->dev_zero_prev_rel, 100 * s->arm_delta_rel);
  }
  for (size_t i = 0; i < r->nrows; i++) {
    const study_row *w = &r->rows[i];
    if (w->role != STUDY_QUICK) continue;
    if (w->ok)
      fprintf(f,
              "%s (from dWorldStep's settled pose): peak theta'' %+.2f %%, RMS %+.2f %% "
              "from the reference\n",
              w->method, 100 * (w->m.peak_thdd / r->split[0].ref_value - 1),
              100 * (w->m.rms_thdd / r->split[1].ref_value - 1));
    else
      fprintf(f, "%s did not complete: %s\n", w->method, w->note);
  }
  if (!r->quick_works) fprintf(f, "dWorldQuickStep: no tried setting completed the run\n");
  fprintf(f, "wall time %.1f s\n", r->wall_s);
}

/* ---------------------------------------------------------------- command */

static void progress(void *user, int i, const char *label) {
  double *t0 = user;
  fprintf(stderr, "\rpitchx study: [%2d] %-40s %6.1f s", i + 1, label, px_now() - *t0);
  fflush(stderr);
}

int cmd_study(int argc, char **argv) {
  cli_args a;
  px_err err = {0};
  int started = cli_start(&spec, argc, argv, &a);
  if (started >= 0) return started;
  int deterministic = a.values[0] != NULL;
  static cfg_config c;
  int rc = cli_load_config(&a, 0, &c);
  if (rc) return rc;
  study_result *r = calloc(1, sizeof *r);
  if (!r) return cli_fail(&(px_err){PX_ERUN, "study: no memory"});
  char dir[4096], path[4200];
  px_outdir d;
  int begun = 0;
  if (a.out)
    snprintf(dir, sizeof dir, "%s", a.out);
  else
    snprintf(dir, sizeof dir, "out/%s/study", c.name);

  int tty = isatty(STDERR_FILENO);
  double t0 = px_now();
  study_plan plan;
  study_plan_default(&plan);
  rc = study_run(&c, &plan, tty ? progress : NULL, &t0, r, &err);
  if (tty) fprintf(stderr, "\r%70s\r", "");
  if (rc) goto cleanup;
  if (deterministic) {
    for (size_t i = 0; i < r->nrows; i++)
      r->rows[i].wall_s = 0;
    r->wall_s = 0;
  }

  rc = make_parents(dir, &err);
  if (rc) goto cleanup;
  rc = px_outdir_begin(&d, dir, &err);
  if (rc) goto cleanup;
  begun = 1;
  if ((rc = join(path, sizeof path, d.tmp, "study.csv", &err)) || (rc = write_csv(r, path, &err)))
    goto cleanup;
  if ((rc = join(path, sizeof path, d.tmp, "study.json", &err)) ||
      (rc = write_json(r, &c, path, &err)))
    goto cleanup;
  if ((rc = join(path, sizeof path, d.tmp, "study.html", &err)) ||
      (rc = write_html(r, &c, path, &err)))
    goto cleanup;
  rc = px_outdir_commit(&d, &err);
  begun = 0;
  if (rc) goto cleanup;
  print_summary(r, stdout);
  printf("wrote %s/study.csv, study.json, study.html\n", dir);
  if (fflush(stdout) != 0) rc = px_errorf(&err, PX_ERUN, "stdout: write failed");

cleanup:
  if (begun) px_outdir_abort(&d);
  free(r);
  return rc ? cli_fail(&err) : PX_OK;
}
