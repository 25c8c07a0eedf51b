/* The outputs of the study: study.csv (one row per run), study.json (the rows, the fitted
 * orders p of log10 err = p log10 h + log10 C, the reference's self-check and the split
 * D(h_user) = step part + model part D0) and the summary printed by `pitchx study`. The page,
 * study.html, is study/report_html.c. */
#include "study_internal.h"

#include <ode/version.h>
#include <sundials/sundials_config.h>

#include <math.h>
#include <string.h>

/* ---------------------------------------------------------------- helpers */

const char *study_role_name(int role) {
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
  case STUDY_ENGINE_TOL:
    return "tolerance-ladder";
  case STUDY_ENGINE_TOL_USER:
    return "user-tolerance";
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

void study_fmt_setting(char *buf, size_t n, const study_row *w) {
  if (isfinite(w->rtol))
    snprintf(buf, n, "rtol %.0e", w->rtol);
  else if (isfinite(w->tol))
    snprintf(buf, n, "tol %.6g", w->tol);
  else
    snprintf(buf, n, "step %.6g s", w->step_s);
}

void study_fmt_g(char *buf, size_t n, double v) {
  if (isfinite(v))
    snprintf(buf, n, "%.3g", v);
  else
    snprintf(buf, n, "-");
}

/* ---------------------------------------------------------------- study.csv */

static const char *const csv_header =
    "method,rtol,step_s,role,completed,err_theta_max_rad,err_theta_rms_rad,err_phi_max_rad,"
    "err_phi_rms_rad,err_thdd_max_rad_s2,err_thdd_rms_rad_s2,peak_thdd_rad_s2,rms_thdd_rad_s2,"
    "steps,rhs_evals,wall_s,engine,engine_tol,engine_tol_unit";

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
    fprintf(o.f, ",%s,%d", study_role_name(w->role), w->ok);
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
    fprintf(o.f, ",%.6g,%s", w->wall_s, w->engine >= 0 ? r->engines[w->engine].name : "");
    csv_num(o.f, w->tol);
    fprintf(o.f, ",%s\n", isfinite(w->tol) ? r->engines[w->engine].unit : "");
  }
  return px_out_commit(&o, err);
}

/* ---------------------------------------------------------------- study.json */

/* PREFIX_UNIT as a key: "tol" and "rad/s^2" give "tol_rad_s2", "kg m^2" "kg_m2" */
static const char *unit_key(char *buf, size_t n, const char *prefix, const char *unit) {
  size_t k = (size_t)snprintf(buf, n, "%s_", prefix);
  for (const char *u = unit; *u && k + 1 < n; u++)
    if (*u != '^') buf[k++] = (*u == '/' || *u == ' ') ? '_' : *u;
  buf[k < n ? k : n - 1] = '\0';
  return buf;
}

/* one quantity of a split, at_key naming the value at the user's setting */
static void json_split_q(report_json *j, const study_split *s, const char *at_key) {
  char key[64];
  snprintf(key, sizeof key, "%s_rad_s2", s->quantity ? s->quantity : "?");
  report_json_key(j, key);
  report_json_begin_object(j);
  report_json_kv_number(j, "reference", s->ref_value);
  report_json_kv_number(j, at_key, s->user_value);
  report_json_kv_number(j, "deviation_user_rel", s->dev_user_rel);
  report_json_kv_number(j, "deviation_finest_rel", s->dev_finest_rel);
  report_json_kv_number(j, "deviation_zero_step_rel", s->dev_zero_rel);
  report_json_kv_number(j, "deviation_zero_step_coarser_pair_rel", s->dev_zero_prev_rel);
  report_json_kv_number(j, "step_part_rel", s->step_part_rel);
  report_json_kv_number(j, "model_part_rel", s->model_part_rel);
  report_json_kv_number(j, "arm_inertia_div1000_delta_rel", s->arm_delta_rel);
  report_json_end_object(j);
}

/* "engines": every engine's ladder, its split and its arm variant */
static void json_engines(report_json *j, const study_result *r) {
  report_json_key(j, "engines");
  report_json_begin_array(j);
  for (int e = 0; e < r->nengines; e++) {
    const study_engine *en = &r->engines[e];
    char k[64], words[1024];
    report_json_begin_object(j);
    report_json_kv_string(j, "name", en->name);
    report_json_kv_string(j, "method", en->method);
    report_json_kv_string(j, "ladder", en->is_tolerance ? "tolerance" : "step");
    if (en->split_of >= 0) /* the step ladder that splits the run of a tolerance ladder */
      report_json_kv_string(j, "splits", r->engines[en->split_of].method);
    report_json_kv_string(j, "setting_key", en->key);
    report_json_kv_string(j, "setting_unit", en->unit);
    report_json_kv_number(j, unit_key(k, sizeof k, "user_value", en->unit), en->user_value);
    report_json_kv_number(j, unit_key(k, sizeof k, "ladder_start", en->unit), en->ladder_start);
    report_json_kv_int(j, "ladder_rungs", en->ladder_rungs);
    report_json_kv_number(j, "ladder_ratio", 0.5);
    report_json_kv_number(j, "settled_theta_rad", en->eq_theta);
    report_json_kv_number(j, "settled_phi_rad", en->eq_phi);
    report_json_kv_number(j, "order_used", en->split_order);
    report_json_kv_string(j, "order_from",
                          en->order_from_self ? "self_theta_max_rad, asymptotic range"
                                              : "err_thdd_rms_rad_s2, asymptotic range");
    report_json_kv_number(j, "thdd_nrmse_user", en->nrmse_user);
    report_json_kv_number(j, "thdd_nrmse_finest", en->nrmse_finest);
    report_json_kv_bool(j, "order_in_asymptotic_range", isfinite(en->split_order));
    report_json_key(j, "arm_inertia");
    report_json_begin_object(j);
    report_json_kv_string(j, "key", en->arm_key);
    report_json_kv_number(j, "value_kgm2", en->arm_value);
    report_json_kv_bool(j, "variant_run", en->arm_row >= 0);
    if (en->arm_row < 0) report_json_kv_string(j, "note", en->arm_note);
    report_json_end_object(j);
    json_split_q(j, &en->split[0], "at_user_setting");
    json_split_q(j, &en->split[1], "at_user_setting");
    study_engine_words(en, words, sizeof words);
    report_json_kv_string(j, "model_difference", words);
    report_json_end_object(j);
  }
  report_json_end_array(j);
}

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

/* one study_asym: the fit over the asymptotic range (null order when there is none), the
 * rungs with their local orders, and the all-rung fit for comparison */
static void json_fit(report_json *j, const char *key, const study_asym *a, const char *x) {
  char k1[96], k2[96];
  snprintf(k1, sizeof k1, "coarsest_used_%s", x);
  snprintf(k2, sizeof k2, "rung_%s", x);
  report_json_key(j, key);
  report_json_begin_object(j);
  report_json_kv_bool(j, "asymptotic", a->asymptotic);
  report_json_kv_number(j, "order", a->fit.order);
  report_json_kv_number(j, "log10_constant", a->fit.intercept);
  report_json_kv_number(j, "r2", a->fit.r2);
  report_json_kv_int(j, "points", a->fit.n);
  report_json_kv_number(j, "order_tolerance_rel", a->tol_rel);
  report_json_kv_number(j, k1, a->asymptotic ? a->h[a->first_used] : (double)NAN);
  report_json_key(j, k2);
  report_json_begin_array(j);
  for (int k = 0; k < a->nrungs; k++)
    report_json_number(j, a->h[k]);
  report_json_end_array(j);
  report_json_key(j, "rung_used");
  report_json_begin_array(j);
  for (int k = 0; k < a->nrungs; k++)
    report_json_bool(j, a->asymptotic && k >= a->first_used);
  report_json_end_array(j);
  report_json_key(j, "local_orders"); /* [k]: between rung_step_s[k] and rung_step_s[k+1] */
  report_json_begin_array(j);
  for (int k = 0; k + 1 < a->nrungs; k++)
    report_json_number(j, a->local_order[k]);
  report_json_end_array(j);
  report_json_key(j, "all_rungs");
  report_json_begin_object(j);
  report_json_kv_number(j, "order", a->all.order);
  report_json_kv_number(j, "r2", a->all.r2);
  report_json_kv_int(j, "points", a->all.n);
  report_json_end_object(j);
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
    report_json_kv_string(&j, "role", study_role_name(w->role));
    if (w->engine >= 0) report_json_kv_string(&j, "engine", r->engines[w->engine].name);
    if (isfinite(w->rtol)) report_json_kv_number(&j, "rtol", w->rtol);
    if (isfinite(w->tol)) report_json_kv_number(&j, "tol", w->tol);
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
    const char *xk = "step_s";
    char xb[64];
    for (int e = 0; od->is_tolerance && e < r->nengines; e++)
      if (r->engines[e].order == i) xk = unit_key(xb, sizeof xb, "tol", r->engines[e].unit);
    report_json_kv_string(&j, "ladder", od->is_tolerance ? "tolerance" : "step");
    json_fit(&j, "err_theta_max_rad", &od->theta_max, xk);
    json_fit(&j, "err_thdd_rms_rad_s2", &od->thdd_rms, xk);
    json_fit(&j, "self_theta_max_rad", &od->self, xk);
    json_fit(&j, "err_thdd_rms_rad_s2_against_work", &od->work, "mean_step_s");
    report_json_kv_number(&j, "theta_fit_floor_rad", od->floor_rad);
    report_json_kv_number(&j, "thdd_fit_floor_rad_s2", od->floor_thdd_rad_s2);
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
  report_json_kv_number(&j, "order_used", r->split_order);
  report_json_kv_string(&j, "order_from", "ode-world err_thdd_rms_rad_s2, asymptotic range");
  report_json_kv_bool(&j, "order_in_asymptotic_range", isfinite(r->split_order));
  report_json_kv_number(&j, "arm_inertia_kgm2", r->arm_inertia_kgm2);
  for (int i = 0; i < 2; i++)
    json_split_q(&j, &r->split[i], "ode_at_user_step");
  report_json_end_object(&j);
  json_engines(&j, r);
  report_json_end_object(&j);
  rc = report_json_finish(&j, err);
  if (rc) {
    px_out_abort(&o);
    return rc;
  }
  return px_out_commit(&o, err);
}

/* ---------------------------------------------------------------- the model difference */

/* RMS theta'' (the split's second quantity) decides: a model part beyond the extrapolation's
 * own uncertainty |D0 - D0'| (and 0.001 %) is a model difference, and the arm variant says how
 * much of it the arm's rotary inertia is */
/* where engine e's deviation is measured: "KEY = V UNIT", or for the step ladder that splits a
 * tolerance ladder's run "the config's settings, split by fixed KEY" */
static const char *setting(const study_engine *e, char *buf, size_t n) {
  if (e->split_of >= 0)
    snprintf(buf, n, "the config's settings (split by the ladder of fixed %s)", e->key);
  else
    snprintf(buf, n, "%s = %g %s", e->key, e->user_value, e->unit);
  return buf;
}

void study_engine_words(const study_engine *e, char *buf, size_t n) {
  const study_split *pk = &e->split[0], *rm = &e->split[1];
  char at[160];
  if (!isfinite(rm->model_part_rel)) {
    snprintf(buf, n,
             "%s: its %s ladder is not in the asymptotic range, so its deviation at %s "
             "(RMS theta'' %+.4f %%) is not split into numerical error and model difference",
             e->method, e->is_tolerance ? "tolerance" : "step", setting(e, at, sizeof at),
             100 * rm->dev_user_rel);
    return;
  }
  double m = rm->model_part_rel, u = fabs(rm->dev_zero_rel - rm->dev_zero_prev_rel);
  if (!isfinite(u)) u = 0;
  size_t k;
  if (fabs(m) <= fmax(u, 1e-5)) {
    k = (size_t)snprintf(buf, n,
                         "%s: its deviation at %s is numerical error: RMS theta'' %+.4f "
                         "%% = %s %+.4f %% + model %+.4f %% (the model part within its "
                         "extrapolation's uncertainty %.4f %%)",
                         e->method, setting(e, at, sizeof at), 100 * rm->dev_user_rel,
                         e->is_tolerance ? "tolerance" : "step", 100 * rm->step_part_rel, 100 * m,
                         100 * u);
    if (k < n && e->arm_row >= 0)
      snprintf(buf + k, n - k, "; the arm's inertia / 1000 changes it by %+.4f %%",
               100 * rm->arm_delta_rel);
    return;
  }
  k = (size_t)snprintf(
      buf, n,
      "%s: a model difference remains at %s -> 0: RMS theta'' %+.4f %% (peak "
      "%+.4f %%; extrapolation uncertainty %.4f %%), of a deviation of %+.4f %% at "
      "%g %s; theta'' NRMSE %.4f %% at the finest rung",
      e->method, e->key, 100 * m, 100 * pk->model_part_rel, 100 * u, 100 * rm->dev_user_rel,
      e->user_value, e->unit, 100 * e->nrmse_finest);
  if (k >= n) return;
  if (e->arm_row < 0) {
    snprintf(buf + k, n - k, "; arm inertia variant %s", e->arm_note);
    return;
  }
  double f = -rm->arm_delta_rel / m;
  snprintf(buf + k, n - k,
           "; with the arm's rotary inertia (%s = %g kg m^2; the analytic model has a point "
           "mass) 1000x smaller it changes by %+.4f %%, %.0f %% of it: %s",
           e->arm_key, e->arm_value, 100 * rm->arm_delta_rel, 100 * f,
           f >= 0.5   ? "the arm's rotary inertia is the model difference"
           : f >= 0.1 ? "the arm's rotary inertia is part of the model difference"
                      : "the model difference is not the arm's rotary inertia");
}

/* ---------------------------------------------------------------- stdout summary */

void study_fmt_order(char *buf, size_t n, const study_asym *a) {
  if (a->asymptotic)
    snprintf(buf, n, "%.3f", a->fit.order);
  else
    snprintf(buf, n, "not in the asymptotic range");
}

/* one line per fit: the order over the rungs used, which rungs, every local order */
static void print_order(FILE *f, const char *method, const char *what, const study_asym *a,
                        const char *unit) {
  char ord[64], lo[16 * STUDY_LADDER_MAX] = "";
  size_t used = 0;
  study_fmt_order(ord, sizeof ord, a);
  for (int k = 0; k + 1 < a->nrungs && used < sizeof lo; k++)
    used += (size_t)snprintf(lo + used, sizeof lo - used, " %.2f", a->local_order[k]);
  if (a->asymptotic)
    fprintf(f,
            "order %-10s %-11s %s (R^2 %.4f) over the %d finest of %d rungs (%.4g .. %.4g %s); "
            "local orders%s (within %.0f %%; all rungs: %.3f)\n",
            method, what, ord, a->fit.r2, a->fit.n, a->nrungs, a->h[a->first_used],
            a->h[a->nrungs - 1], unit, lo, 100 * a->tol_rel, a->all.order);
  else
    fprintf(f,
            "order %-10s %-11s %s: fewer than 3 of %d rungs have local orders within %.0f %% of "
            "their fit; local orders%s\n",
            method, what, ord, a->nrungs, 100 * a->tol_rel, a->nrungs > 1 ? lo : " none");
}

/* one engine's split, two lines per quantity, then what it means */
static void print_split(FILE *f, const study_engine *e) {
  const char *h = e->is_tolerance ? "tol" : "h";
  char at[160];
  for (int i = 0; i < 2; i++) {
    const study_split *s = &e->split[i];
    char arm[96] = "arm inertia / 1000: not run";
    if (isfinite(s->arm_delta_rel))
      snprintf(arm, sizeof arm, "arm inertia / 1000 changes it by %+.4f %%",
               100 * s->arm_delta_rel);
    if (!isfinite(s->dev_zero_rel)) {
      fprintf(f,
              "split %s %-9s at %s: deviation %+.4f %% (finest rung %+.4f %%); "
              "numerical and model parts: not in the asymptotic range (no order to "
              "extrapolate with)\n",
              e->name, s->quantity, setting(e, at, sizeof at), 100 * s->dev_user_rel,
              100 * s->dev_finest_rel);
      continue;
    }
    fprintf(f,
            "split %s %-9s at %s: deviation %+.4f %% = %s %+.4f %% + model %+.4f %% "
            "(finest rung %+.4f %%)\n",
            e->name, s->quantity, setting(e, at, sizeof at), 100 * s->dev_user_rel,
            e->is_tolerance ? "tolerance" : "step", 100 * s->step_part_rel, 100 * s->model_part_rel,
            100 * s->dev_finest_rel);
    fprintf(f,
            "      %-9s extrapolated to %s = 0 with order %.3f%s: Richardson %+.4f %% (from the "
            "next-coarser pair %+.4f %%); %s\n",
            "", h, e->split_order, e->order_from_self ? " (self-convergence)" : "",
            100 * s->dev_zero_rel, 100 * s->dev_zero_prev_rel, arm);
  }
  char words[1024];
  study_engine_words(e, words, sizeof words);
  fprintf(f, "model difference: %s\n", words);
}

void study_print_summary(const study_result *r, FILE *f) {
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
    study_fmt_setting(s, sizeof s, w);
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
    const char *u = "s";
    for (int e = 0; e < r->nengines; e++)
      if (r->engines[e].order == i) u = r->engines[e].unit;
    print_order(f, o->method, "theta max", &o->theta_max, u);
    print_order(f, o->method, "theta'' rms", &o->thdd_rms, u);
    print_order(f, o->method, "self", &o->self, u);
    if (o->is_tolerance) print_order(f, o->method, "vs work", &o->work, "s mean step");
  }
  for (int e = 0; e < r->nengines; e++)
    print_split(f, &r->engines[e]);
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

/* ---------------------------------------------------------------- all three files */

int study_write(const study_result *r, const cfg_config *c, const char *dir, px_err *err) {
  char path[4200];
  int rc;
  if ((rc = px_path_join(path, sizeof path, dir, "study.csv", err)) ||
      (rc = write_csv(r, path, err)))
    return rc;
  if ((rc = px_path_join(path, sizeof path, dir, "study.json", err)) ||
      (rc = write_json(r, c, path, err)))
    return rc;
  if ((rc = px_path_join(path, sizeof path, dir, "study.html", err)) ||
      (rc = study_write_html(r, c, path, err)))
    return rc;
  return PX_OK;
}
