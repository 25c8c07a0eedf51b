/* One case of a sweep: run it (cfg_load with the case's overrides and the user's, then
 * run_both: settle, both models, compare, verdict) and write DIR/cases/ID.json; read such a
 * file back for the gathering step. */
#include "exec_internal.h"
#include "report.h"
#include "run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

const char *const sweep_stat_names[SWEEP_NSTAT] = {
    "analytic_steps",      "analytic_rhs_evals",   "analytic_jac_evals", "analytic_err_fails",
    "analytic_conv_fails", "analytic_root_events", "analytic_restarts",  "ode_steps"};
const char *const sweep_time_names[SWEEP_NTIME] = {"settle_s", "analytic_s", "ode_s", "compare_s",
                                                   "case_s"};

const char *sweep_status_name(int status) {
  return status == PX_OK ? "pass" : status == PX_FAIL ? "fail" : "error";
}

void sweep_case_name(const sweep_plan *p, int id, char *buf, size_t n) {
  const char *const *sets = sweep_case_sets(p, id);
  buf[0] = '\0';
  for (int f = 0; f < p->nfactors; f++) {
    size_t used = strlen(buf);
    snprintf(buf + used, n - used, "%s%s", f ? " " : "", sets[f]);
  }
}

/* ---------------------------------------------------------------- writing */

typedef struct case_out {
  int id, status;
  const char *message;
  const run_result *r; /* NULL when the run did not produce one */
  int has_run;
  int det;
  double t0;       /* px_now() at the case's start */
  uint64_t digest; /* of the resolved config (sweep_config_digest) */
  int has_digest;
} case_out;

static const char *crit_unit(const cmp_criterion *k) {
  return k->kind == CMP_K_BAND ? "dB" : "1";
}

static void case_json_criteria(report_json *j, const cmp_result *res);
static void case_json_more_pairs(report_json *j, const run_result *r);

static void case_json_body(report_json *j, const sweep_plan *p, const case_out *c) {
  report_json_kv_int(j, "id", c->id);
  report_json_kv_string(j, "status", sweep_status_name(c->status));
  report_json_kv_int(j, "exit_status", c->status);
  report_json_kv_string(j, "message", c->message);
  char hex[24] = "";
  if (c->has_digest) snprintf(hex, sizeof hex, "%016llx", (unsigned long long)c->digest);
  report_json_kv_string(j, "config_digest", hex);
  report_json_key(j, "sets");
  report_json_begin_array(j);
  const char *const *sets = sweep_case_sets(p, c->id);
  for (int f = 0; f < p->nfactors; f++)
    report_json_string(j, sets[f]);
  report_json_end_array(j);
  report_json_key(j, "models"); /* in slot order: the reference, then every engine */
  report_json_begin_array(j);
  for (size_t m = 0; c->r && m < c->r->nmodel; m++)
    report_json_string(j, c->r->model[m].ops->name);
  report_json_end_array(j);
  report_json_key(j, "criteria");
  case_json_criteria(j, c->r ? &c->r->pair[0].cmp : NULL);
  if (c->r && c->r->nmodel > 2) case_json_more_pairs(j, c->r);
}

/* the criteria of one pair (none without a run) */
static void case_json_criteria(report_json *j, const cmp_result *res) {
  report_json_begin_array(j);
  for (size_t i = 0; res && i < res->ncrit; i++) {
    const cmp_criterion *k = &res->crit[i];
    report_json_begin_object(j);
    report_json_kv_string(j, "channel", k->channel);
    report_json_kv_string(j, "name", k->name);
    report_json_kv_number(j, "measured", k->value);
    report_json_kv_number(j, "tolerance", k->tolerance);
    report_json_kv_string(j, "unit", crit_unit(k));
    report_json_kv_number(j, "margin", k->margin);
    report_json_kv_bool(j, "passed", k->pass);
    report_json_end_object(j);
  }
  report_json_end_array(j);
}

/* with more than two models: a pair after the first, with its criteria */
static void pair_members(report_json *j, const run_result *r, const run_pair *q) {
  (void)r;
  report_json_kv_string(j, "verdict", q->cmp.status == PX_OK ? "pass" : "fail");
  report_json_key(j, "criteria");
  case_json_criteria(j, &q->cmp);
}

static void case_json_more_pairs(report_json *j, const run_result *r) {
  run_json_more_pairs(j, "more_pairs", r, pair_members);
}

/* sweep_stat_names: the reference's seven counts (run_json_stat_counts), then ode_steps */
static void case_json_stats(report_json *j, const case_out *c) {
  report_json_key(j, "stats");
  report_json_begin_object(j);
  run_json_stat_counts(j, "analytic_", c->r ? &c->r->model[0].st : NULL);
  report_json_kv_int(j, sweep_stat_names[SWEEP_NSTAT - 1], c->r ? c->r->model[1].st.steps : -1);
  for (size_t m = 2; c->r && m < c->r->nmodel; m++) { /* every further model's, by its name */
    char key[96];
    snprintf(key, sizeof key, "%.40s_steps", c->r->model[m].ops->name);
    report_json_kv_int(j, key, c->r->model[m].st.steps);
    snprintf(key, sizeof key, "%.40s_rejected_steps", c->r->model[m].ops->name);
    report_json_kv_int(j, key, c->r->model[m].st.rejected);
  }
  report_json_end_object(j);
  double t[SWEEP_NTIME] = {0};
  if (c->r && !c->det) {
    t[0] = c->r->t_settle_s, t[1] = c->r->model[0].t_run_s, t[2] = c->r->model[1].t_run_s;
    t[3] = c->r->t_compare_s;
    t[4] = px_now() - c->t0;
  }
  report_json_key(j, "times");
  report_json_begin_object(j);
  for (int i = 0; i < SWEEP_NTIME; i++)
    report_json_kv_number(j, sweep_time_names[i], t[i]);
  for (size_t m = 2; c->r && m < c->r->nmodel; m++) {
    char key[96];
    snprintf(key, sizeof key, "%.40s_s", c->r->model[m].ops->name);
    report_json_kv_number(j, key, c->det ? 0 : c->r->model[m].t_run_s);
  }
  report_json_end_object(j);
  report_json_kv_bool(j, "run_report", c->has_run);
}

static int case_path(char *buf, size_t n, const char *dir, const char *sub, int id, const char *ext,
                     px_err *err) {
  char name[64], folder[4200];
  snprintf(name, sizeof name, "%d%s", id, ext);
  if (px_path_join(folder, sizeof folder, dir, sub, err)) return PX_EINPUT;
  return px_path_join(buf, n, folder, name, err);
}

static int case_write(const sweep_plan *p, const char *dir, const case_out *c, px_err *err) {
  char path[4400];
  int rc = case_path(path, sizeof path, dir, "cases", c->id, ".json", err);
  if (rc || (rc = sweep_own_folder(dir, "cases", err)) || (rc = px_mkdir_parents(path, err)))
    return rc;
  px_out o;
  if ((rc = px_out_open(&o, path, err))) return rc;
  report_json j;
  report_json_init(&j, o.f);
  report_json_begin_object(&j);
  report_json_kv_string(&j, "schema", "pitchx-sweep-case/1");
  case_json_body(&j, p, c);
  case_json_stats(&j, c);
  report_json_end_object(&j);
  rc = report_json_finish(&j, err);
  return px_out_finish(&o, rc, err);
}

int sweep_case_write_error(const sweep_plan *p, int id, const char *dir, int status,
                           const char *message, px_err *err) {
  case_out c = {id, status, message, NULL, 0, 1, 0, 0, 0};
  px_err ignore = {0};
  c.has_digest = sweep_case_digest(p, id, &c.digest, &ignore) == PX_OK;
  return case_write(p, dir, &c, err);
}

/* ---------------------------------------------------------------- running */

/* DIR/runs/ID/: the full run report (or the failure report) as a whole */
static int case_keep(const run_result *r, const char *dir, int id, const px_err *why, int det,
                     px_err *err) {
  char path[4400];
  int rc = case_path(path, sizeof path, dir, "runs", id, "", err);
  if (rc || (rc = sweep_own_folder(dir, "runs", err)) || (rc = px_mkdir_parents(path, err)))
    return rc;
  px_outdir od;
  if ((rc = px_outdir_begin(&od, path, err))) return rc;
  if (r)
    rc = run_write_reports(r, od.tmp, det, err);
  else
    rc = run_write_failure(od.tmp, "sweep", "case", "sweep", why, det, err);
  if (rc || (rc = px_outdir_commit(&od, err))) px_outdir_abort(&od);
  return rc;
}

/* the smallest margin over the case's criteria, as the gathering step ranks the cases */
static double case_margin(const run_result *r) {
  double m = INFINITY;
  for (size_t p = 0; p < r->npair; p++) /* every gated pair's (every engine's) */
    for (size_t i = 0; r->pair[p].gated && i < r->pair[p].cmp.ncrit; i++)
      if (r->pair[p].cmp.crit[i].margin < m) m = r->pair[p].cmp.crit[i].margin;
  return m;
}

int sweep_case_run(const sweep_plan *p, const char *base, int id, const sweep_exec_opts *o,
                   int keep_run, px_err *err) {
  (void)base; /* the plan's (sweep_case_config) */
  static cfg_config cfg;
  static run_result r;
  double t0 = px_now();
  px_err why = {0};
  /* the report an earlier run of this case kept (of another config, when --resume re-runs a
     stale case) must not stand for this run's: the gathering takes runs/ID/ as the case's */
  char old[4400];
  if (case_path(old, sizeof old, o->dir, "runs", id, "", &why) == PX_OK &&
      px_outdir_remove(old, &why) != PX_OK)
    px_eprintf("pitchx: note: case %d: %s\n", id, px_escape(why.msg, old, sizeof old));
  why = (px_err){0};
  int status = sweep_case_config(p, id, &cfg, &why);
  uint64_t digest = status == PX_OK ? sweep_config_digest(&cfg) : 0;
  int has_digest = status == PX_OK;
  if (status == PX_OK) status = terrain_resolve_run(&cfg, &why); /* a whole course by default */
  int ran = 0, began = status == PX_OK;
  if (began) {
    status = run_both(&cfg, &r, &why);
    ran = status == PX_OK || status == PX_FAIL;
  }
  char message[1024] = "";
  if (!ran) snprintf(message, sizeof message, "%s", why.msg);
  for (size_t p = 0; ran && p < r.npair && !message[0]; p++) { /* the first gated failure */
    const run_pair *q = &r.pair[p];
    for (size_t i = 0; q->gated && i < q->cmp.ncrit && !message[0]; i++)
      if (!q->cmp.crit[i].pass && p)
        snprintf(message, sizeof message, "%s vs %s: %s", r.model[q->test].ops->name,
                 r.model[q->ref].ops->name, q->cmp.crit[i].message);
      else if (!q->cmp.crit[i].pass)
        snprintf(message, sizeof message, "%s", q->cmp.crit[i].message);
  }
  int keep = keep_run || o->report_only || status != PX_OK;
  /* a passing case that may be the worst keeps its report now (sweep/worst.c); its result
     says run_report false, and the gathering keeps or removes the report */
  int maybe_worst = !keep && status == PX_OK && sweep_worst_claim(o->dir, case_margin(&r));
  int rc = PX_OK;
  if ((keep || maybe_worst) && (status == PX_OK || status == PX_FAIL || status == PX_ERUN))
    rc = case_keep(ran ? &r : NULL, o->dir, id, &why, o->deterministic, err);
  if (maybe_worst && rc) { /* only a report kept ahead of time: the gathering re-runs it, and
                              says so when that fails too */
    rc = PX_OK;
    err->code = 0;
    err->msg[0] = '\0';
  }
  case_out c = {id,
                status,
                message,
                ran ? &r : NULL,
                keep && rc == PX_OK && status != PX_EINPUT,
                o->deterministic,
                t0,
                digest,
                has_digest};
  /* the gathering's re-run writes the report, never the result */
  if (rc == PX_OK && !o->report_only) rc = case_write(p, o->dir, &c, err);
  if (began) run_free(&r);
  return rc ? PX_ERUN : status;
}
