/* The tube test, the gates and the criteria of the verdict.
 *
 * Tube (after csv-compare, on the common grid): point i is inside when
 *   min_{|t_j - t_i| <= s} ref_j - w_i <= test_i <= max_{|t_j - t_i| <= s} ref_j + w_i,
 *   w_i = max(A + tube_rel |ref_i|, F),  F the channel's floor (cmp_channel.abs_floor),
 *   A = tube_abs, or CMP_TUBE_ABS_SD x the
 *   reference's standard deviation when tube_abs is 0;  s = tube_shift_s.
 * An absolute floor (so that a zero crossing has a width) plus a relative part (so that a
 * peak has one in proportion).
 */
#include "compare_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int cmp_tube(const double *t, const double *ref, const double *test, size_t n, double dt,
             const cfg_compare *cfg, cmp_channel *c, double *lo, double *hi) {
  double A = cfg->tube_abs > 0 ? cfg->tube_abs : CMP_TUBE_ABS_SD * c->ref_sd;
  size_t k = cfg->tube_shift_s > 0 ? (size_t)floor(cfg->tube_shift_s / dt + 1e-9) : 0;
  c->tube_width = A;
  c->tube_points = n;
  c->tube_outside = 0;
  c->tube_use = 0;
  c->tube_worst = 0;
  c->t_tube_worst_s = NAN;
  c->t_diverge_s = NAN;
  /* monotone deques of indices in [i - k, i + k]: max at dmax[hmax], min at dmin[hmin] */
  size_t *dmax = malloc(n * sizeof *dmax), *dmin = malloc(n * sizeof *dmin);
  if (!dmax || !dmin) {
    free(dmax);
    free(dmin);
    return PX_ERUN;
  }
  size_t hmax = 0, tmax = 0, hmin = 0, tmin = 0, next = 0;
  for (size_t i = 0; i < n; i++) {
    while (next < n && next <= i + k) {
      while (tmax > hmax && ref[dmax[tmax - 1]] <= ref[next])
        tmax--;
      dmax[tmax++] = next;
      while (tmin > hmin && ref[dmin[tmin - 1]] >= ref[next])
        tmin--;
      dmin[tmin++] = next;
      next++;
    }
    while (dmax[hmax] + k < i)
      hmax++;
    while (dmin[hmin] + k < i)
      hmin++;
    double w = fmax(A + cfg->tube_rel * fabs(ref[i]), c->abs_floor);
    double d = fmax(ref[dmin[hmin]] - test[i], test[i] - ref[dmax[hmax]]);
    if (lo) lo[i] = ref[dmin[hmin]] - ref[i] - w, hi[i] = ref[dmax[hmax]] - ref[i] + w;
    if (w > 0 && d / w > c->tube_use) c->tube_use = d / w;
    if (d > w) {
      if (!c->tube_outside) c->t_diverge_s = t[i];
      c->tube_outside++;
      if (d - w > c->tube_worst) c->tube_worst = d - w, c->t_tube_worst_s = t[i];
    }
  }
  free(dmax);
  free(dmin);
  c->tube_inside_frac = n ? 1.0 - (double)c->tube_outside / (double)n : NAN;
  return PX_OK;
}

/* ---------------------------------------------------------------- gates */

static int find_chan(const cmp_result *r, const char *name) {
  for (size_t i = 0; i < r->nchan; i++)
    if (!strcmp(r->chan[i].name, name)) return (int)i;
  return -1;
}

static double default_tol(int kind, const cfg_compare *cfg) {
  switch (kind) {
  case CMP_K_PEAK:
    return cfg->peak_tol_rel;
  case CMP_K_RMS:
    return cfg->rms_tol_rel;
  case CMP_K_NRMSE:
    return CMP_DEFAULT_NRMSE;
  case CMP_K_CORR:
    return CMP_DEFAULT_CORR;
  case CMP_K_TUBE:
    return CMP_DEFAULT_TUBE_OUT;
  default:
    return CMP_DEFAULT_BAND_DB;
  }
}

/* a gated channel that is not compared: which trace lacks it */
static int missing(const cmp_table *ref, const cmp_table *test, const char *name, const char *why,
                   px_err *err) {
  char lb[1024], at[32] = "";
  int in_ref = cmp_table_find(ref, name) > 0;
  const cmp_table *lacks = in_ref ? test : ref;
  if (lacks->hdr_line) snprintf(at, sizeof at, ":%zu", lacks->hdr_line); /* its header's line */
  return px_errorf(err, PX_EINPUT,
                   "%s channel '%s' is not in the %s %s%s (its columns: %s); accepted: a channel "
                   "both traces have (--map %s=THEIRS), or --key/--gate naming one",
                   why, name, in_ref ? "test trace" : "reference", lacks->source, at,
                   cmp_name_list(lacks, lb, 700), name);
}

/* the gate list being built: at most cap entries */
typedef struct gate_list {
  cmp_gate *g;
  int n, cap;
} gate_list;

static int push(gate_list *l, const char *chan, int kind, double tol) {
  cmp_gate *out = l->g;
  int *n = &l->n;
  for (int i = 0; i < *n; i++)
    if (!strcmp(out[i].channel, chan) && out[i].kind == kind) {
      out[i].tol = tol;
      return PX_OK;
    }
  if (*n >= l->cap) return PX_EINPUT;
  snprintf(out[*n].channel, CMP_NAME_MAX, "%s", chan);
  out[*n].kind = kind;
  out[*n].tol = tol;
  (*n)++;
  return PX_OK;
}

static void push_all(gate_list *l, const char *chan, const cfg_compare *cfg) {
  for (int k = 0; k < CMP_K_N; k++)
    push(l, chan, k, default_tol(k, cfg)); /* cap holds CMP_K_N per compared channel */
}

int cmp_resolve_gates(const cmp_table *ref, const cmp_table *test, const cmp_options *opt,
                      const cmp_result *res, cmp_gate *out, int cap, int *nout, px_err *err) {
  static const char *const dflt[] = {CMP_DEFAULT_KEY, "theta_rad"};
  const cfg_compare *cfg = &opt->cfg;
  gate_list l = {out, 0, cap};
  int any = 0;
  *nout = 0;
  if (!opt->key[0]) {
    for (int d = 0; d < 2; d++) {
      int in_ref = cmp_table_find(ref, dflt[d]) > 0, compared = find_chan(res, dflt[d]) >= 0;
      int in_test = 0;
      for (size_t j = 1; j < test->ncol; j++)
        in_test |= !strcmp(test->name[j], dflt[d]);
      for (int i = 0; i < opt->nmap; i++)
        in_test |= !strcmp(opt->map[i].ours, dflt[d]);
      if (compared) {
        push_all(&l, dflt[d], cfg);
        any = 1;
      } else if (in_ref || in_test) {
        return missing(ref, test, dflt[d], "default gated", err);
      }
    }
  }
  if (!strcmp(opt->key, "*") || (!opt->key[0] && !any))
    for (size_t c = 0; c < res->nchan; c++)
      push_all(&l, res->chan[c].name, cfg);
  if (opt->key[0] && strcmp(opt->key, "*")) {
    if (find_chan(res, opt->key) < 0) return missing(ref, test, opt->key, "key", err);
    push_all(&l, opt->key, cfg);
  }
  cmp_options user;
  cmp_options_init(&user, cfg);
  if (cfg->gate[0]) {
    px_err e = {0};
    int st = cmp_options_add_gate(&user, cfg->gate, &e);
    if (st) return px_errorf(err, st, "[compare] gate: %s", e.msg);
  }
  for (int i = 0; i < opt->ngate && user.ngate < CMP_MAX_GATES; i++)
    user.gate[user.ngate++] = opt->gate[i];
  for (int i = 0; i < user.ngate; i++) {
    const cmp_gate *g = &user.gate[i];
    if (find_chan(res, g->channel) < 0) return missing(ref, test, g->channel, "gated", err);
    if (push(&l, g->channel, g->kind, g->tol))
      return px_errorf(err, PX_EINPUT, "gates: more than %d; accepted: fewer", cap);
  }
  *nout = l.n;
  return PX_OK;
}

/* ---------------------------------------------------------------- criteria */

static const char *const crit_names[CMP_K_N] = {
    "peak_abs_rel", "rms_rel", "nrmse", "corr", "tube_outside_frac", "band_level_dB"};

static int add_crit(cmp_result *r, const cmp_gate *g, double value, int pass, double margin,
                    const char *msg) {
  cmp_criterion *c = realloc(r->crit, (r->ncrit + 1) * sizeof *c);
  if (!c) return PX_ERUN;
  r->crit = c;
  c += r->ncrit++;
  memset(c, 0, sizeof *c);
  snprintf(c->name, sizeof c->name, "%s", crit_names[g->kind]);
  snprintf(c->channel, sizeof c->channel, "%s", g->channel);
  c->kind = g->kind;
  c->value = value;
  c->tolerance = g->tol;
  c->pass = pass;
  c->margin = margin;
  snprintf(c->message, sizeof c->message, "%s", msg);
  return PX_OK;
}

static double ratio(double tol, double v) {
  return v != 0 ? tol / fabs(v) : INFINITY;
}

/* the criterion of gate g on channel h: value, pass, margin and the sentence */
static int judge_one(cmp_result *r, const cmp_channel *h, const cmp_gate *g,
                     const cfg_compare *cfg) {
  char msg[512], tail[96];
  double v = NAN, m = NAN, tol = g->tol;
  int pass = 0;
  const char *nm = h->name;
  /* differences at or below the channel's floor are noise: its shape criteria pass */
  int noise = h->within_floor;
  switch (g->kind) {
  case CMP_K_PEAK:
  case CMP_K_RMS: {
    int pk = g->kind == CMP_K_PEAK;
    double a = pk ? h->ref_peak_abs : h->ref_rms, b = pk ? h->test_peak_abs : h->test_rms;
    v = pk ? h->peak_rel : h->rms_rel;
    int floor_ok = fabs(b - a) <= h->abs_floor;
    pass = fabs(v) <= tol || floor_ok;
    m = ratio(tol, v);
    snprintf(
        msg, sizeof msg, "%s: %s %.6g against the reference's %.6g, %+.3g %%, is %s ±%.3g %%%s", nm,
        pk ? "peak |x|" : "RMS", b, a, 100 * v, fabs(v) <= tol ? "within" : "outside", 100 * tol,
        floor_ok && fabs(v) > tol ? " (difference below the channel's noise floor)" : "");
    break;
  }
  case CMP_K_NRMSE:
    v = h->nrmse;
    pass = v <= tol;
    m = ratio(tol, v);
    snprintf(msg, sizeof msg, "%s: NRMSE (error RMS over the reference's SD) %.3g %% is %s %.3g %%",
             nm, 100 * v, pass ? "within" : "above", 100 * tol);
    break;
  case CMP_K_CORR:
    v = h->corr;
    pass = v >= tol;
    m = v < 1 ? (1 - tol) / (1 - v) : INFINITY;
    snprintf(msg, sizeof msg, "%s: correlation %.6f is %s the minimum %.6g", nm, v,
             pass ? "above" : "below", tol);
    break;
  case CMP_K_TUBE:
    v = 1.0 - h->tube_inside_frac;
    pass = v <= tol;
    m = tol > 0 ? ratio(tol, v) : (h->tube_use > 0 ? 1.0 / h->tube_use : INFINITY);
    if (h->tube_outside)
      snprintf(msg, sizeof msg,
               "%s: %zu of %zu points (%.3g %%) outside the tube (allowed %.3g %%; half-width "
               "%.4g + %.3g |ref|, %.4g s in time), the first at t = %.6g s, the worst %.4g "
               "outside at t = %.6g s",
               nm, h->tube_outside, h->tube_points, 100 * v, 100 * tol, h->tube_width,
               cfg->tube_rel, cfg->tube_shift_s, h->t_diverge_s, h->tube_worst, h->t_tube_worst_s);
    else
      snprintf(msg, sizeof msg,
               "%s: all %zu points inside the tube (half-width %.4g + %.3g |ref|, %.4g s in "
               "time), using at most %.3g of it",
               nm, h->tube_points, h->tube_width, cfg->tube_rel, cfg->tube_shift_s, h->tube_use);
    break;
  default:
    v = h->band_max_dB;
    pass = !(v > tol);
    m = ratio(tol, v);
    if (isnan(v))
      snprintf(msg, sizeof msg,
               "%s: no one-third-octave band holds energy (window too short for "
               "a spectrum): not judged",
               nm);
    else
      snprintf(msg, sizeof msg,
               "%s: one-third-octave band levels differ by at most %.3g dB (at %.3g Hz, over the "
               "%zu bands within %.0f dB of the strongest), %s ±%.3g dB",
               nm, v, h->band_worst_Hz, h->band_energy, CMP_BAND_FLOOR_DB,
               pass ? "within" : "outside", tol);
    break;
  }
  int by_floor = !pass && noise && g->kind >= CMP_K_NRMSE;
  pass = pass || by_floor;
  /* a pass that only the floor grants has no margin against the tolerance (its value is past
     it): the sentence says why it passed, and the margin is left infinite, not below 1 */
  int floor_pass = by_floor || (pass && isfinite(m) && m < 1);
  if (floor_pass) m = INFINITY;
  if (by_floor)
    snprintf(tail, sizeof tail, " (difference below the channel's noise floor): pass");
  else if (pass && isfinite(m))
    snprintf(tail, sizeof tail, ": pass (margin %.3gx)", m);
  else
    snprintf(tail, sizeof tail, ": %s", pass ? "pass" : "FAIL");
  size_t len = strlen(msg);
  snprintf(msg + len, sizeof msg - len, "%s", tail);
  return add_crit(r, g, v, pass, m, msg);
}

int cmp_judge(cmp_result *res, const cmp_gate *g, int ng, const cfg_compare *cfg) {
  for (size_t c = 0; c < res->nchan; c++)
    res->chan[c].criteria = 0;
  for (int i = 0; i < ng; i++) {
    int c = find_chan(res, g[i].channel);
    if (c < 0) continue; /* cmp_resolve_gates refused it already */
    res->chan[c].criteria = 1;
    if (judge_one(res, &res->chan[c], &g[i], cfg)) return PX_ERUN;
  }
  res->status = PX_OK;
  for (size_t i = 0; i < res->ncrit; i++)
    if (!res->crit[i].pass) res->status = PX_FAIL;
  return PX_OK;
}
