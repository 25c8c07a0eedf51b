/* The ride metrics of a run: each model's ISO 2631-1 metrics, absorbed power and shock figure
 * from its own trace (docs/ride.md), their deviation, the ride verdicts, and the [ride] gates
 * as criteria of the run's comparison (so that they flow into the verdict and JUnit).
 *
 *   per pair: dev_rel = (M_test - M_ref) / |M_ref|, gated |dev_rel| <= [ride] *_tol_rel, or
 *   |M_test - M_ref| <= floor = *_tol_rel x M_seen, M_seen the metric of the sinusoid a person
 *   just perceives (ISO 2631-1 Annex C.3, ride_perception_metrics; docs/ride.md)
 *   same verdict: (P_ref >= limit_w) == (P_test >= limit_w) and likewise for 2.5 g
 */
#include "run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

double run_ride_value(const ride_metrics *m, int metric) {
  switch (metric) {
  case RUN_RIDE_WK_RMS:
    return m->wk.rms;
  case RUN_RIDE_WE_RMS:
    return m->we.rms;
  case RUN_RIDE_WE_EQUIV:
    return m->we_equiv_m_s2;
  case RUN_RIDE_VDV:
    return m->wk.vdv;
  case RUN_RIDE_MTVV:
    return m->wk.mtvv;
  case RUN_RIDE_CREST:
    return m->wk.crest;
  case RUN_RIDE_ABSORBED:
    return m->absorbed_w;
  case RUN_RIDE_SHOCK:
    return m->shock_peak_g;
  default:
    return NAN;
  }
}

/* ---------------------------------------------------------------- one trace */

int run_ride_trace(const trace *tr, const cfg_config *c, ride_metrics *m, char *why, size_t n) {
  double dt = 1.0 / c->run.output_hz;
  return ride_compute(tr->col[TR_AZ], tr->col[TR_THETA_DD], tr->n, dt, c->ride.start_s, m, why, n);
}

/* the metrics of a run over its [compare] window: from the later of [ride] start_s and the
 * window's start to the window's end (filters still run from the first sample), so that the
 * ride gates judge the span every other gate judges */
static int window_trace(const trace *tr, const cfg_config *c, double t0, double t1, ride_metrics *m,
                        char *why, size_t n) {
  size_t rows = tr->n;
  while (rows > 0 && tr->col[TR_T][rows - 1] > t1 + 1e-9)
    rows--;
  return ride_compute(tr->col[TR_AZ], tr->col[TR_THETA_DD], rows, 1.0 / c->run.output_hz, t0, m,
                      why, n);
}

/* ---------------------------------------------------------------- gates */

/* the [ride] tolerance of a metric (0: not gated) and the channel it is read from */
static double metric_tol(const cfg_ride *g, int metric, const char **chan) {
  *chan = metric == RUN_RIDE_WE_RMS ? "theta_ddot_rad_s2" : "az_m_s2";
  switch (metric) {
  case RUN_RIDE_WK_RMS:
    return g->wk_rms_tol_rel;
  case RUN_RIDE_WE_RMS:
    return g->we_rms_tol_rel;
  case RUN_RIDE_VDV:
    return g->vdv_tol_rel;
  case RUN_RIDE_MTVV:
    return g->mtvv_tol_rel;
  case RUN_RIDE_ABSORBED:
    return g->absorbed_tol_rel;
  case RUN_RIDE_SHOCK:
    return g->shock_tol_rel;
  default:
    return 0.0;
  }
}

/* a criterion of res: relative deviation value against tol, and (metric >= 0) its absolute
 * difference diff against that metric's floor: margin tol / |value|, or floor / |diff| where
 * the floor allows more than tol |ref| */
static int add_crit(cmp_result *res, const char *name, const char *chan, double value, double tol,
                    int pass, const char *msg, const run_ride *d, int metric, double diff,
                    double ref) {
  cmp_criterion *k = realloc(res->crit, (res->ncrit + 1) * sizeof *k);
  if (!k) return PX_ERUN;
  res->crit = k;
  k += res->ncrit++;
  memset(k, 0, sizeof *k);
  snprintf(k->name, sizeof k->name, "%s", name);
  snprintf(k->channel, sizeof k->channel, "%s", chan);
  k->kind = CMP_K_RMS;
  k->value = value;
  k->tolerance = tol;
  k->margin = value != 0 ? tol / fabs(value) : INFINITY;
  if (metric >= 0) {
    k->abs_floor = d->floor[metric];
    snprintf(k->abs_floor_unit, sizeof k->abs_floor_unit, "%s", run_ride_metrics[metric].unit);
    if (!(tol * fabs(ref) >= k->abs_floor)) /* the floor allows more than the tolerance */
      k->margin = diff != 0 ? k->abs_floor / fabs(diff) : INFINITY;
  }
  k->pass = pass;
  snprintf(k->message, sizeof k->message, "%s", msg);
  if (!pass) res->status = PX_FAIL;
  return PX_OK;
}

/* the deviation of metric i of pair q in words, with its gate */
static void gate_words(const run_result *r, const run_pair *q, int i, double tol, int noise,
                       int by_floor, int pass, char *msg, size_t n) {
  const run_ride *d = &r->ride;
  const char *rn = r->model[q->ref].ops->name, *tn = r->model[q->test].ops->name;
  double v = q->ride_dev_rel[i], diff = d->value[q->test][i] - d->value[q->ref][i];
  const char *u = run_ride_metrics[i].unit;
  char why[160] = "";
  if (by_floor)
    snprintf(why, sizeof why, " (a difference of %.3g %s, within the absolute floor)", diff, u);
  else if (noise && !(fabs(v) <= tol))
    snprintf(why, sizeof why, " (the channel differs by less than its noise floor)");
  snprintf(msg, n,
           "ride: %s: %s %.6g, %s %.6g, deviation %+.4g %% (tolerance %.4g %% or %.3g %s "
           "absolute)%s: %s",
           run_ride_metrics[i].label, rn, d->value[q->ref][i], tn, d->value[q->test][i], 100 * v,
           100 * tol, d->floor[i], u, why, pass ? "pass" : "FAIL");
}

/* the [ride] gates of pair q onto its criteria */
static int gate_metrics(run_result *r, run_pair *q) {
  const run_ride *d = &r->ride;
  const char *rn = r->model[q->ref].ops->name, *tn = r->model[q->test].ops->name;
  size_t a = q->ref, b = q->test;
  for (int i = 0; i < RUN_RIDE_N; i++) {
    const char *chan;
    double tol = metric_tol(&r->cfg.ride, i, &chan);
    if (!(tol > 0)) continue;
    double v = q->ride_dev_rel[i], diff = d->value[b][i] - d->value[a][i];
    int noise = 0; /* the channel agrees within its noise floor at every sample */
    for (size_t c = 0; c < q->cmp.nchan; c++)
      if (!strcmp(q->cmp.chan[c].name, chan)) noise = q->cmp.chan[c].within_floor;
    int rel = isfinite(v) && fabs(v) <= tol;
    int by_floor = !rel && isfinite(diff) && fabs(diff) <= d->floor[i];
    int pass = rel || by_floor || noise;
    char name[32], msg[512];
    snprintf(name, sizeof name, "%.24s_rel", run_ride_metrics[i].json);
    gate_words(r, q, i, tol, noise, by_floor, pass, msg, sizeof msg);
    if (add_crit(&q->cmp, name, chan, v, tol, pass, msg, d, i, diff, d->value[a][i]))
      return PX_ERUN;
  }
  if (!r->cfg.ride.gate_verdict) return PX_OK;
  int differ = (d->above_limit[a] != d->above_limit[b]) + (d->above_shock[a] != d->above_shock[b]);
  char msg[512];
  snprintf(msg, sizeof msg,
           "ride: verdicts: absorbed power %.4g / %.4g W against %.4g W (%s / %s), shock %.4g / "
           "%.4g g against %.4g g (%s / %s), %s / %s: %s",
           d->value[a][RUN_RIDE_ABSORBED], d->value[b][RUN_RIDE_ABSORBED], d->limit_w,
           d->above_limit[a] ? "above" : "below", d->above_limit[b] ? "above" : "below",
           d->value[a][RUN_RIDE_SHOCK], d->value[b][RUN_RIDE_SHOCK], RIDE_SHOCK_LIMIT_G,
           d->above_shock[a] ? "above" : "below", d->above_shock[b] ? "above" : "below", rn, tn,
           differ ? "the models DISAGREE" : "the same verdict");
  return add_crit(&q->cmp, "ride_same_verdict", "az_m_s2", differ, 0.0, differ == 0, msg, d, -1,
                  0.0, 0.0);
}

/* ---------------------------------------------------------------- a run */

int run_ride_evaluate(run_result *r, px_err *err) {
  run_ride *d = &r->ride;
  const cfg_config *c = &r->cfg;
  memset(d, 0, sizeof *d);
  d->point_x_m = cfg_ride_point_x(c);
  d->start_s = fmax(c->ride.start_s, c->compare.start_s);
  d->end_s = c->compare.end_s > 0 ? c->compare.end_s : INFINITY;
  d->windowed = c->compare.start_s > c->ride.start_s || c->compare.end_s > 0;
  d->limit_w = c->ride.limit_w;
  for (size_t k = 0; k < r->nmodel; k++) {
    char why[RIDE_WHY_MAX];
    int st = window_trace(&r->model[k].out, c, d->start_s, d->end_s, &d->m[k], why, sizeof why);
    if (st == RIDE_ERUN) return px_errorf(err, PX_ERUN, "ride: %s", why);
    if (st != RIDE_OK) {
      snprintf(d->why, sizeof d->why, "%s trace: %s", r->model[k].ops->name, why);
      return PX_OK;
    }
    for (int i = 0; i < RUN_RIDE_N; i++)
      d->value[k][i] = run_ride_value(&d->m[k], i);
    d->above_limit[k] = d->m[k].absorbed_w >= d->limit_w;
    d->above_shock[k] = d->m[k].shock_above_limit;
  }
  ride_metrics seen; /* the sinusoid a person just perceives, over the same span */
  ride_perception_metrics(d->m[0].duration_s, &seen);
  for (int i = 0; i < RUN_RIDE_N; i++) {
    const char *chan;
    d->tol_rel[i] = metric_tol(&c->ride, i, &chan);
    d->perception[i] = run_ride_value(&seen, i);
    d->floor[i] = d->tol_rel[i] > 0 ? d->tol_rel[i] * d->perception[i] : 0.0;
  }
  d->same_verdict = 1;
  for (size_t p = 0; p < r->npair; p++) {
    run_pair *q = &r->pair[p];
    for (int i = 0; i < RUN_RIDE_N; i++)
      q->ride_dev_rel[i] = (d->value[q->test][i] - d->value[q->ref][i]) / fabs(d->value[q->ref][i]);
    q->ride_same_verdict = d->above_limit[q->ref] == d->above_limit[q->test] &&
                           d->above_shock[q->ref] == d->above_shock[q->test];
    d->same_verdict &= q->ride_same_verdict;
  }
  d->evaluated = 1;
  int verdict = PX_OK;
  for (size_t p = 0; p < r->npair; p++) {
    if (gate_metrics(r, &r->pair[p]))
      return px_errorf(err, PX_ERUN, "ride: no memory for the gates");
    if (r->pair[p].gated && r->pair[p].cmp.status != PX_OK) verdict = PX_FAIL;
  }
  r->verdict = verdict;
  return PX_OK;
}
