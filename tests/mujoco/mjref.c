/* Shared helpers of the mujoco tests (see mjref.h). */
#include "mjref.h"

#include <math.h>
#include <string.h>

int mjref_analytic(const cfg_config *c, const terrain *ter, trace *tr, px_err *err) {
  double Y0;
  terrain_eval(ter, 0.0, &Y0, NULL, NULL);
  analytic_equilibrium eq;
  int rc = analytic_equilibrium_solve(&c->vehicle, Y0, &eq, err);
  if (rc) return rc;
  double x0[4] = {eq.theta, eq.phi, 0.0, 0.0};
  run_stats st;
  return analytic_simulate(c, ter, x0, trace_sink_memory(tr), &st, err);
}

int mjref_mujoco(const cfg_config *c, const terrain *ter, trace *tr, mujoco_equilibrium *eq,
                 run_stats *st, px_err *err) {
  mujoco_station *s = NULL;
  mujoco_equilibrium local;
  run_stats lst;
  run_stats_init(&lst);
  int rc = mujoco_create(c, ter, &s, err);
  if (!rc) rc = mujoco_settle(s, eq ? eq : &local, err);
  if (!rc) rc = mujoco_run(s, c, trace_sink_memory(tr), st ? st : &lst, err);
  mujoco_free(s);
  return rc;
}

int mjref_compare(const cfg_config *c, const trace *ref, const trace *test, cmp_result *res) {
  px_err e = {0};
  cmp_table a, b;
  cmp_table_init(&a);
  cmp_table_init(&b);
  cmp_result_init(res);
  int rc = cmp_table_from_trace(ref, "analytic", &a, &e);
  if (!rc) rc = cmp_table_from_trace(test, "mujoco", &b, &e);
  cmp_options o;
  cmp_options_init(&o, &c->compare);
  if (!rc) rc = cmp_compare(&a, &b, &o, res, &e);
  cmp_table_free(&a);
  cmp_table_free(&b);
  return rc;
}

double mjref_min_margin(const cmp_result *res, const char **which) {
  double m = INFINITY;
  for (size_t i = 0; i < res->ncrit; i++)
    if (res->crit[i].margin < m) {
      m = res->crit[i].margin;
      if (which) *which = res->crit[i].message;
    }
  return m;
}

double mjref_nrmse(const cmp_result *res, const char *name) {
  for (size_t i = 0; i < res->nchan; i++)
    if (strcmp(res->chan[i].name, name) == 0) return res->chan[i].nrmse;
  return NAN;
}

int mjref_flat(double y, terrain *tr) {
  double x[2] = {-1e3, 1e4}, z[2] = {y, y};
  px_err e = {0};
  return terrain_from_samples(x, z, 2, 20.0 / 3.6, 0.0, tr, &e);
}
