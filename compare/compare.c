/* cmp_compare: match columns, find the common window and grid, measure, judge, and find where
 * the traces part. The pieces: match.c (map, scale, common channels), grid.c (window, grid,
 * anti-alias resampling), metrics.c and spectral.c (measurements), verdict.c (tube, gates,
 * criteria), divergence.c (the first exit from the tube and the state there). */
#include "compare_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- result */

void cmp_result_init(cmp_result *r) {
  memset(r, 0, sizeof *r);
}

void cmp_result_free(cmp_result *r) {
  if (!r) return;
  for (size_t i = 0; r->chan && i < r->nchan; i++) {
    cmp_channel *c = &r->chan[i];
    free(c->ref_psd);
    free(c->test_psd);
    free(c->coherence);
    free(c->ref_band_rms);
    free(c->test_band_rms);
    free(c->band_rel);
    free(c->ref_y);
    free(c->test_y);
    free(c->tube_lo);
    free(c->tube_hi);
  }
  free(r->t_s);
  free(r->chan);
  free(r->left);
  free(r->freq_Hz);
  free(r->band_centre_Hz);
  free(r->band_lo_Hz);
  free(r->band_hi_Hz);
  free(r->crit);
  memset(r, 0, sizeof *r);
}

/* ---------------------------------------------------------------- measuring */

/* every metric of every common channel on the grid */
static int measure(const cmp_table *ref, const cmp_table *test, const cmp_options *opt,
                   const cmp_match *m, const cmp_grid *g, cmp_result *res) {
  int st = PX_ERUN;
  double *rbuf = malloc(g->n * sizeof *rbuf), *sbuf = malloc(g->n * sizeof *sbuf);
  size_t n = g->n;
  size_t maxlag = opt->max_lag_s > 0 ? (size_t)llround(opt->max_lag_s / g->dt) : n / 4;
  if (maxlag > n / 2) maxlag = n / 2;
  res->max_lag_s = (double)maxlag * g->dt;
  res->nchan = m->nch;
  res->chan = calloc(m->nch, sizeof *res->chan);
  if (!rbuf || !sbuf || !res->chan) goto cleanup;
  if (cmp_spectral_grid(res, opt->cfg.welch_segment_s)) goto cleanup;
  for (size_t c = 0; c < m->nch; c++) {
    cmp_channel *ch = &res->chan[c];
    int jr = m->rcol[c], jt = m->tcol[c];
    snprintf(ch->name, sizeof ch->name, "%s", ref->name[jr]);
    snprintf(ch->test_name, sizeof ch->test_name, "%s", test->name[jt]);
    ch->scale = m->tscale[jt];
    ch->before_status = -1;
    ch->abs_floor = cmp_options_floor(opt, ch->name);
    cmp_grid_sample(g, ref, 0, jr, 1.0, rbuf);
    cmp_grid_sample(g, test, 1, jt, ch->scale, sbuf);
    if (cmp_time_metrics(g->t, rbuf, sbuf, n, g->dt, maxlag, ch)) goto cleanup;
    ch->within_floor = ch->rms_err <= ch->abs_floor && ch->max_abs_err <= ch->abs_floor;
    if (cmp_spectral_metrics(rbuf, sbuf, res, ch) ||
        cmp_tube(g->t, rbuf, sbuf, n, g->dt, &opt->cfg, ch, NULL, NULL))
      goto cleanup;
  }
  st = PX_OK;
cleanup:
  free(rbuf);
  free(sbuf);
  return st;
}

/* the compared samples and the tube's bounds of every channel with criteria, for plots
 * (sampled again rather than kept from measure, so a wide table never holds them all) */
static int keep_series(const cmp_table *ref, const cmp_table *test, const cmp_options *opt,
                       const cmp_match *m, const cmp_grid *g, cmp_result *res) {
  size_t n = g->n, bytes = (n ? n : 1) * sizeof(double);
  if (!(res->t_s = malloc(bytes))) return PX_ERUN;
  memcpy(res->t_s, g->t, n * sizeof(double));
  for (size_t c = 0; c < m->nch; c++) {
    cmp_channel *ch = &res->chan[c];
    if (!ch->criteria) continue;
    ch->ref_y = malloc(bytes), ch->test_y = malloc(bytes);
    ch->tube_lo = malloc(bytes), ch->tube_hi = malloc(bytes);
    if (!ch->ref_y || !ch->test_y || !ch->tube_lo || !ch->tube_hi) return PX_ERUN;
    cmp_grid_sample(g, ref, 0, m->rcol[c], 1.0, ch->ref_y);
    cmp_grid_sample(g, test, 1, m->tcol[c], ch->scale, ch->test_y);
    /* the same tube test once more (the same numbers), now keeping its bounds */
    if (cmp_tube(g->t, ch->ref_y, ch->test_y, n, g->dt, &opt->cfg, ch, ch->tube_lo, ch->tube_hi))
      return PX_ERUN;
  }
  return PX_OK;
}

/* ---------------------------------------------------------------- compare */

int cmp_compare_core(const cmp_table *ref, const cmp_table *test, const cmp_options *opt,
                     int with_divergence, cmp_result *res, px_err *err) {
  cmp_match m = {0};
  cmp_grid g = {0};
  cmp_gate *gates = NULL;
  int ng = 0, st = PX_OK, cap = 0;
  if ((st = cmp_table_check(ref, err)) || (st = cmp_table_check(test, err))) goto cleanup;
  snprintf(res->ref_source, sizeof res->ref_source, "%s", ref->source);
  snprintf(res->test_source, sizeof res->test_source, "%s", test->source);
  if ((st = cmp_match_columns(ref, test, opt, res, &m, err))) goto cleanup;
  if ((st = cmp_grid_build(ref, test, &opt->cfg, res, &g, err))) {
    if (st == PX_ERUN) goto nomem;
    goto cleanup;
  }
  if (measure(ref, test, opt, &m, &g, res)) goto nomem;
  cap = (int)res->nchan * CMP_K_N + CMP_MAX_GATES;
  if (!(gates = malloc((size_t)cap * sizeof *gates))) goto nomem;
  if ((st = cmp_resolve_gates(ref, test, opt, res, gates, cap, &ng, err))) goto cleanup;
  const char *key = opt->key[0] ? opt->key : "*";
  for (int i = ng - 1; i >= 0 && !opt->key[0]; i--)
    if (!strcmp(gates[i].channel, CMP_DEFAULT_KEY) || !strcmp(gates[i].channel, "theta_rad"))
      key = gates[i].channel; /* the first default gated channel present */
  snprintf(res->key, sizeof res->key, "%s", key);
  if (cmp_judge(res, gates, ng, &opt->cfg)) goto nomem;
  if (with_divergence && keep_series(ref, test, opt, &m, &g, res)) goto nomem;
  if (with_divergence && (st = cmp_divergence(ref, test, opt, &m, res, err))) goto cleanup;
  st = res->status;
  goto cleanup;
nomem:
  st = px_errorf(err, PX_ERUN, "compare: out of memory (or FFTW failed) comparing %s with %s",
                 ref->source, test->source);
cleanup:
  if (st != PX_OK && st != PX_FAIL) cmp_result_free(res);
  cmp_match_free(&m);
  cmp_grid_free(&g);
  free(gates);
  return st;
}

int cmp_compare(const cmp_table *ref, const cmp_table *test, const cmp_options *opt,
                cmp_result *res, px_err *err) {
  if (!res) return px_errorf(err, PX_EINPUT, "cmp_compare: no result");
  cmp_result_init(res);
  if (!ref || !test) return px_errorf(err, PX_EINPUT, "cmp_compare: no reference or test table");
  cmp_options dflt;
  if (!opt) {
    cmp_options_init(&dflt, NULL);
    opt = &dflt;
  }
  return cmp_compare_core(ref, test, opt, 1, res, err);
}

int cmp_compare_many(const cmp_table *ref, const cmp_table *const *tests, size_t ntest,
                     const cmp_options *opt, cmp_result *res, px_err *err) {
  int verdict = PX_OK;
  cmp_options dflt;
  if (!opt) {
    cmp_options_init(&dflt, NULL);
    opt = &dflt;
  }
  for (size_t i = 0; i < ntest; i++)
    cmp_result_init(&res[i]);
  for (size_t i = 0; i < ntest && ref; i++) /* every window before any work */
    if (tests[i] && ref->n && tests[i]->n && cmp_window_check(ref, tests[i], &opt->cfg, err))
      return PX_EINPUT;
  for (size_t i = 0; i < ntest; i++) {
    int st = cmp_compare(ref, tests[i], opt, &res[i], err);
    if (st == PX_FAIL) verdict = PX_FAIL;
    if (st != PX_OK && st != PX_FAIL) {
      for (size_t k = 0; k < ntest; k++)
        cmp_result_free(&res[k]);
      return st;
    }
  }
  return verdict;
}

/* ---------------------------------------------------------------- time units */

/* a ratio of spans or steps that looks like ms or us read as s (or the other way) */
static int unit_like(double r) {
  r = r >= 1 ? r : 1 / r;
  return (r >= CMP_UNIT_LO && r <= CMP_UNIT_HI) ||
         (r >= 1e3 * CMP_UNIT_LO && r <= 1e3 * CMP_UNIT_HI);
}

int cmp_check_time_units(const cmp_table *ref, const cmp_table *test, px_err *err) {
  if (!ref || !test || ref->n < 2 || test->n < 2) return PX_OK;
  double sr = ref->col[0][ref->n - 1] - ref->col[0][0];
  double stt = test->col[0][test->n - 1] - test->col[0][0];
  double dr = sr / (double)(ref->n - 1), dtt = stt / (double)(test->n - 1);
  double r = unit_like(sr / stt) ? sr / stt : unit_like(dr / dtt) ? dr / dtt : 0;
  if (r == 0) return PX_OK;
  double k = pow(10.0, round(log10(r))); /* what the test's time would be multiplied by */
  return px_errorf(err, PX_EINPUT,
                   "time columns look like different units: the reference %s spans %.6g s in "
                   "steps of %.6g s, the test %s spans %.6g s in steps of %.6g s (a factor of "
                   "%.4g, as ms or us read as s would give); accepted: the same unit, e.g. "
                   "--time-scale %g for a test in %s",
                   ref->source, sr, dr, test->source, stt, dtt, fmax(r, 1 / r), k,
                   k == 1e-3   ? "ms"
                   : k == 1e-6 ? "us"
                               : "another unit");
}
