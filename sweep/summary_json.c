/* sweep.json: the design, the summary (counts, worst case, the sensitivity of each gated
 * criterion's measured value: Morris mu, mu*, sigma for a Morris design, standardized
 * regression coefficients with R^2 for grid and lhs) and every case. Schema:
 * reports/schema/sweep.schema.json. */
#include "exec_internal.h"
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void json_design(report_json *j, const sweep_spec *s) {
  report_json_key(j, "design");
  report_json_begin_object(j);
  report_json_kv_string(j, "name", sweep_design_names[s->design]);
  report_json_kv_int(j, "cases", s->ncases);
  if (s->design == SWEEP_LHS) report_json_kv_int(j, "n", s->n);
  if (s->design != SWEEP_GRID) report_json_kv_int(j, "seed", (long long)s->seed);
  if (s->design == SWEEP_MORRIS) {
    report_json_kv_int(j, "r", s->r);
    report_json_kv_int(j, "levels", s->levels);
  }
  report_json_key(j, "factors");
  report_json_begin_array(j);
  for (int f = 0; f < s->nfactors; f++) {
    const sweep_factor *x = &s->factors[f];
    report_json_begin_object(j);
    report_json_kv_string(j, "key", x->key);
    report_json_kv_bool(j, "range", x->is_range);
    report_json_key(j, "levels");
    report_json_begin_array(j);
    for (int l = 0; l < x->nlevels; l++) {
      char t[64];
      sweep_factor_level(x, l, t, sizeof t);
      report_json_string(j, x->is_range ? t : x->levels[l]);
    }
    report_json_end_array(j);
    report_json_end_object(j);
  }
  report_json_end_array(j);
  report_json_end_object(j);
}

static void json_sensitivity(report_json *j, const sweep_table *t, int col, double *y) {
  const sweep_plan *p = t->plan;
  sweep_table_column(t, col, y);
  px_err e = {0};
  report_json_key(j, "sensitivity");
  report_json_begin_object(j);
  if (p->design == SWEEP_MORRIS) {
    sweep_morris_effect ef[SWEEP_MAX_FACTORS];
    int rc = sweep_morris(p, y, ef, &e);
    report_json_kv_string(j, "method", "morris");
    if (rc) report_json_kv_string(j, "error", e.msg);
    report_json_key(j, "factors");
    report_json_begin_array(j);
    for (int f = 0; !rc && f < p->nfactors; f++) {
      report_json_begin_object(j);
      report_json_kv_string(j, "key", p->keys[f]);
      report_json_kv_number(j, "mu", ef[f].mu);
      report_json_kv_number(j, "mu_star", ef[f].mu_star);
      report_json_kv_number(j, "sigma", ef[f].sigma);
      report_json_kv_int(j, "effects", ef[f].nee);
      report_json_end_object(j);
    }
  } else {
    double src[SWEEP_MAX_FACTORS], r2 = NAN;
    int rc = sweep_src(p, y, src, &r2, &e);
    report_json_kv_string(j, "method", "src");
    if (rc) report_json_kv_string(j, "error", e.msg);
    report_json_kv_number(j, "r2", rc ? NAN : r2);
    report_json_key(j, "factors");
    report_json_begin_array(j);
    for (int f = 0; !rc && f < p->nfactors; f++) {
      report_json_begin_object(j);
      report_json_kv_string(j, "key", p->keys[f]);
      report_json_kv_number(j, "src", src[f]);
      report_json_end_object(j);
    }
  }
  report_json_end_array(j);
  report_json_end_object(j);
}

static void json_summary(report_json *j, const sweep_table *t, double *y) {
  int missing = t->ncases - t->npass - t->nfail - t->nerror;
  report_json_key(j, "summary");
  report_json_begin_object(j);
  report_json_kv_int(j, "cases", t->ncases);
  report_json_kv_int(j, "pass", t->npass);
  report_json_kv_int(j, "fail", t->nfail);
  report_json_kv_int(j, "error", t->nerror);
  report_json_kv_int(j, "missing", missing);
  report_json_kv_string(j, "status", t->nerror || missing ? "error" : t->nfail ? "fail" : "pass");
  report_json_key(j, "worst_case");
  if (t->worst < 0) {
    report_json_null(j);
  } else {
    char name[1024], link[64];
    sweep_case_name(t->plan, t->worst, name, sizeof name);
    snprintf(link, sizeof link, "runs/%d/report.html", t->worst);
    report_json_begin_object(j);
    report_json_kv_int(j, "id", t->worst);
    report_json_kv_string(j, "name", name);
    report_json_key(j, "run_report"); /* null: the report could not be written (exit 3) */
    if (t->worst_report)
      report_json_string(j, link);
    else
      report_json_null(j);
    report_json_end_object(j);
  }
  report_json_key(j, "criteria");
  report_json_begin_array(j);
  for (int c = 0; c < t->ncol; c++) {
    report_json_begin_object(j);
    report_json_kv_string(j, "channel", t->col[c].channel);
    report_json_kv_string(j, "name", t->col[c].name);
    report_json_kv_string(j, "pair", t->col[c].pair);
    report_json_kv_bool(j, "gated", t->col[c].gated);
    report_json_kv_string(j, "unit", t->col[c].unit);
    report_json_kv_number(j, "tolerance", t->col[c].tolerance);
    json_sensitivity(j, t, c, y);
    report_json_end_object(j);
  }
  report_json_end_array(j);
  report_json_end_object(j);
}

static void json_case(report_json *j, const sweep_table *t, int i) {
  const sweep_case *c = &t->cases[i];
  const char *const *sets = sweep_case_sets(t->plan, i);
  report_json_begin_object(j);
  report_json_kv_int(j, "id", i);
  report_json_key(j, "values");
  report_json_begin_object(j);
  for (int f = 0; f < t->plan->nfactors; f++)
    report_json_kv_string(j, t->plan->keys[f], strchr(sets[f], '=') + 1);
  report_json_end_object(j);
  report_json_kv_string(j, "status", c->present ? sweep_status_name(c->status) : "missing");
  report_json_kv_string(j, "message", c->message);
  report_json_key(j, "criteria");
  report_json_begin_array(j);
  for (int k = 0; k < c->ncrit; k++) {
    report_json_begin_object(j);
    report_json_kv_string(j, "channel", c->crit[k].channel);
    report_json_kv_string(j, "name", c->crit[k].name);
    report_json_kv_number(j, "measured", c->crit[k].measured);
    report_json_kv_number(j, "tolerance", c->crit[k].tolerance);
    report_json_kv_bool(j, "passed", c->crit[k].pass);
    report_json_kv_bool(j, "gated", c->crit[k].gated);
    report_json_end_object(j);
  }
  report_json_end_array(j);
  report_json_key(j, "stats");
  report_json_begin_object(j);
  for (int k = 0; k < SWEEP_NSTAT; k++)
    report_json_kv_number(j, sweep_stat_names[k], c->present ? c->stat[k] : NAN);
  for (int m = 0; m < c->nextra; m++) { /* every model after the first two, by its name */
    char key[96];
    snprintf(key, sizeof key, "%.40s_steps", c->extra_name[m]);
    report_json_kv_number(j, key, c->present ? c->extra_steps[m] : NAN);
  }
  report_json_end_object(j);
  report_json_key(j, "times");
  report_json_begin_object(j);
  for (int k = 0; k < SWEEP_NTIME; k++)
    report_json_kv_number(j, sweep_time_names[k], t->det || !c->present ? 0 : c->time_s[k]);
  for (int m = 0; m < c->nextra; m++) {
    char key[96];
    snprintf(key, sizeof key, "%.40s_s", c->extra_name[m]);
    report_json_kv_number(j, key, t->det || !c->present ? 0 : c->extra_time_s[m]);
  }
  report_json_end_object(j);
  report_json_kv_bool(j, "run_report", c->has_run);
  report_json_end_object(j);
}

int sweep_write_json(const sweep_table *t, const char *path, px_err *err) {
  double *y = malloc(((size_t)t->ncases + 1) * sizeof *y);
  if (!y) return px_errorf(err, PX_ERUN, "sweep: no memory");
  px_out o;
  int rc = px_out_open(&o, path, err);
  if (rc) goto cleanup;
  report_json j;
  report_json_init(&j, o.f);
  report_json_begin_object(&j);
  report_json_kv_string(&j, "schema", "pitchx-sweep/1");
  report_json_kv_string(&j, "pitchx_version", px_version());
  report_json_kv_string(&j, "sweep", t->spec->name);
  report_json_kv_string(&j, "base", t->spec->base);
  report_json_key(&j, "sets"); /* the user's --set lines, after every case's own */
  report_json_begin_array(&j);
  for (int i = 0; i < t->plan->nuser_sets; i++)
    report_json_string(&j, t->plan->user_sets[i]);
  report_json_end_array(&j);
  json_design(&j, t->spec);
  json_summary(&j, t, y);
  report_json_key(&j, "cases");
  report_json_begin_array(&j);
  for (int i = 0; i < t->ncases; i++)
    json_case(&j, t, i);
  report_json_end_array(&j);
  report_json_end_object(&j);
  rc = report_json_finish(&j, err);
  rc = px_out_finish(&o, rc, err);
cleanup:
  free(y);
  return rc;
}
