/* cmp_compare: match columns, find the common window and grid, measure, judge.
 *
 * Matching: the test trace's column "theirs" is renamed "ours" for every map entry, then
 * multiplied by the scale entry of that name; channels are the reference's non-time columns
 * whose name the test trace then has. Window: [max(ref t first, test t first, start_s),
 * min(ref t last, test t last, end_s when > 0)], holding the reference's samples inside it.
 * Grid: the reference's; the test is linearly interpolated onto it unless it has the same
 * sample times (within 1e-6 of a step).
 */
#include "compare_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define GRID_TOL 1e-6    /* same sample time: within this fraction of the step */
#define UNIFORM_TOL 1e-4 /* uniform grid: every step within this fraction of the mean step */

/* ---------------------------------------------------------------- options */

void cmp_options_init(cmp_options *o, const cfg_compare *c) {
  memset(o, 0, sizeof *o);
  if (c) {
    o->cfg = *c;
  } else {
    cfg_config *d = malloc(sizeof *d);
    if (d) {
      cfg_defaults(d);
      o->cfg = d->compare;
      free(d);
    }
  }
}

/* splits "a=b" with blanks trimmed into two names of at most CMP_NAME_MAX - 1 bytes */
static int split_spec(const char *what, const char *spec, char *a, char *b, px_err *err) {
  const char *eq = spec ? strchr(spec, '=') : NULL;
  if (!eq)
    return px_errorf(err, PX_EINPUT, "%s '%s': no '='; accepted: ours=%s", what, spec ? spec : "",
                     strcmp(what, "map") == 0 ? "theirs" : "factor");
  const char *s[2] = {spec, eq + 1}, *e[2] = {eq, spec + strlen(spec)};
  char *out[2] = {a, b};
  for (int i = 0; i < 2; i++) {
    while (s[i] < e[i] && (*s[i] == ' ' || *s[i] == '\t'))
      s[i]++;
    while (e[i] > s[i] && (e[i][-1] == ' ' || e[i][-1] == '\t'))
      e[i]--;
    size_t len = (size_t)(e[i] - s[i]);
    if (len == 0 || len >= CMP_NAME_MAX)
      return px_errorf(err, PX_EINPUT, "%s '%s': %s side of %zu bytes; accepted: 1 to %d", what,
                       spec, i ? "right" : "left", len, CMP_NAME_MAX - 1);
    memcpy(out[i], s[i], len);
    out[i][len] = 0;
  }
  return PX_OK;
}

int cmp_options_add_map(cmp_options *o, const char *spec, px_err *err) {
  cmp_map m;
  int st = split_spec("map", spec, m.ours, m.theirs, err);
  if (st) return st;
  if (o->nmap >= CMP_MAX_MAP)
    return px_errorf(err, PX_EINPUT, "map '%s': more than %d entries", spec, CMP_MAX_MAP);
  for (int i = 0; i < o->nmap; i++)
    if (!strcmp(o->map[i].ours, m.ours) || !strcmp(o->map[i].theirs, m.theirs))
      return px_errorf(err, PX_EINPUT, "map '%s': repeats map '%s=%s'; accepted: each name once",
                       spec, o->map[i].ours, o->map[i].theirs);
  o->map[o->nmap++] = m;
  return PX_OK;
}

int cmp_options_add_scale(cmp_options *o, const char *spec, px_err *err) {
  cmp_scale s;
  char num[CMP_NAME_MAX], *end = NULL;
  int st = split_spec("scale", spec, s.ours, num, err);
  if (st) return st;
  s.factor = strtod(num, &end);
  if (*end || !isfinite(s.factor) || s.factor == 0)
    return px_errorf(err, PX_EINPUT, "scale '%s': factor '%s'; accepted: a finite nonzero number",
                     spec, num);
  if (o->nscale >= CMP_MAX_MAP)
    return px_errorf(err, PX_EINPUT, "scale '%s': more than %d entries", spec, CMP_MAX_MAP);
  for (int i = 0; i < o->nscale; i++)
    if (!strcmp(o->scale[i].ours, s.ours))
      return px_errorf(err, PX_EINPUT,
                       "scale '%s': repeats scale of '%s'; accepted: each name "
                       "once",
                       spec, s.ours);
  o->scale[o->nscale++] = s;
  return PX_OK;
}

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
  }
  free(r->chan);
  free(r->left);
  free(r->freq_Hz);
  free(r->band_centre_Hz);
  free(r->band_lo_Hz);
  free(r->band_hi_Hz);
  free(r->crit);
  memset(r, 0, sizeof *r);
}

/* ---------------------------------------------------------------- matching */

/* "a, b, c" of a table's names (truncated), for messages */
static const char *name_list(const cmp_table *t, char *buf, size_t cap) {
  size_t o = 0;
  buf[0] = 0;
  for (size_t j = 0; j < t->ncol && o + 8 < cap; j++) {
    int w = snprintf(buf + o, cap - o, "%s%s", j ? ", " : "", t->name[j]);
    if (w < 0 || (size_t)w >= cap - o) {
      snprintf(buf + (cap > 4 ? cap - 4 : 0), 4, "...");
      break;
    }
    o += (size_t)w;
  }
  return buf;
}

static int add_left(cmp_result *r, const char *name, int side) {
  cmp_left_out *l = realloc(r->left, (r->nleft + 1) * sizeof *l);
  if (!l) return PX_ERUN;
  r->left = l;
  snprintf(l[r->nleft].name, CMP_NAME_MAX, "%s", name);
  l[r->nleft].side = side;
  r->nleft++;
  return PX_OK;
}

static int add_crit(cmp_result *r, const char *name, const char *chan, double value, double tol,
                    int pass, const char *msg) {
  cmp_criterion *c = realloc(r->crit, (r->ncrit + 1) * sizeof *c);
  if (!c) return PX_ERUN;
  r->crit = c;
  c += r->ncrit++;
  memset(c, 0, sizeof *c);
  snprintf(c->name, sizeof c->name, "%s", name);
  snprintf(c->channel, sizeof c->channel, "%s", chan);
  c->value = value;
  c->tolerance = tol;
  c->pass = pass;
  snprintf(c->message, sizeof c->message, "%s", msg);
  return PX_OK;
}

/* peak and RMS criteria: |rel| <= tol, or the absolute difference is below the floor */
static int rel_criterion(cmp_result *r, const cmp_channel *c, const char *name, const char *what,
                         double ref, double test, double rel, double tol, double floor_abs) {
  int pass = fabs(rel) <= tol || fabs(test - ref) <= floor_abs;
  char msg[512];
  snprintf(msg, sizeof msg,
           "%s: %s test %.6g vs reference %.6g (%+.4g %%), tolerance %.4g %%%s: %s", c->name, what,
           test, ref, 100 * rel, 100 * tol,
           fabs(rel) > tol && pass ? " (difference below abs_floor)" : "", pass ? "pass" : "FAIL");
  return add_crit(r, name, c->name, rel, tol, pass, msg);
}

static int tube_criterion(cmp_result *r, const cmp_channel *c, double shift) {
  int pass = c->tube_points > 0 && c->tube_outside == 0;
  char msg[512];
  if (c->tube_outside)
    snprintf(msg, sizeof msg,
             "%s: %zu of %zu test points outside the tube (half-width %.4g in "
             "value, %.4g s in time); worst %.4g outside at t = %.6g s: %s",
             c->name, c->tube_outside, c->tube_points, c->tube_width, shift, c->tube_worst,
             c->t_tube_worst_s, pass ? "pass" : "FAIL");
  else
    snprintf(msg, sizeof msg,
             "%s: all %zu test points inside the tube (half-width %.4g in value, "
             "%.4g s in time): %s",
             c->name, c->tube_points, c->tube_width, shift, pass ? "pass" : "FAIL");
  return add_crit(r, "tube_inside_frac", c->name, c->tube_inside_frac, 1.0, pass, msg);
}

/* ---------------------------------------------------------------- compare */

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
  const cfg_compare *cfg = &opt->cfg;
  int st = PX_OK;
  char lb[1024], lb2[1024];
  const char **tname = NULL; /* test column names after mapping */
  double *tscale = NULL, *grid = NULL, *rbuf = NULL, *sbuf = NULL;
  int *tcol = NULL, *rcol = NULL;

  if ((st = cmp_table_check(ref, err)) || (st = cmp_table_check(test, err))) goto cleanup;
  snprintf(res->ref_source, sizeof res->ref_source, "%s", ref->source);
  snprintf(res->test_source, sizeof res->test_source, "%s", test->source);

  /* map and scale */
  tname = calloc(test->ncol, sizeof *tname);
  tscale = malloc(test->ncol * sizeof *tscale);
  if (!tname || !tscale) goto nomem;
  for (size_t j = 0; j < test->ncol; j++)
    tname[j] = test->name[j], tscale[j] = 1.0;
  for (int i = 0; i < opt->nmap; i++) {
    const cmp_map *m = &opt->map[i];
    int jt = cmp_table_find(test, m->theirs), jr = cmp_table_find(ref, m->ours);
    if (jt < 0) {
      st = px_errorf(err, PX_EINPUT,
                     "map '%s=%s': the test trace %s has no column '%s'; accepted (its columns): "
                     "%s",
                     m->ours, m->theirs, test->source, m->theirs, name_list(test, lb, 900));
      goto cleanup;
    }
    if (jr < 0) {
      st = px_errorf(err, PX_EINPUT,
                     "map '%s=%s': the reference %s has no column '%s'; accepted (its columns): "
                     "%s",
                     m->ours, m->theirs, ref->source, m->ours, name_list(ref, lb, 900));
      goto cleanup;
    }
    if (jt == 0 || jr == 0) {
      st = px_errorf(err, PX_EINPUT,
                     "map '%s=%s': time columns are matched by position; "
                     "accepted: maps of channels only",
                     m->ours, m->theirs);
      goto cleanup;
    }
    int clash = cmp_table_find(test, m->ours);
    if (clash > 0 && clash != jt) {
      st = px_errorf(err, PX_EINPUT,
                     "map '%s=%s': the test trace %s already has a column '%s'; "
                     "accepted: a map onto a name the test trace does not use",
                     m->ours, m->theirs, test->source, m->ours);
      goto cleanup;
    }
    tname[jt] = m->ours;
  }
  for (int i = 0; i < opt->nscale; i++) {
    const cmp_scale *s = &opt->scale[i];
    size_t j = 1;
    while (j < test->ncol && strcmp(tname[j], s->ours))
      j++;
    if (j == test->ncol) {
      st = px_errorf(err, PX_EINPUT,
                     "scale '%s=%g': the test trace %s has no channel '%s' after "
                     "mapping; accepted (its columns): %s",
                     s->ours, s->factor, test->source, s->ours, name_list(test, lb, 900));
      goto cleanup;
    }
    tscale[j] = s->factor;
  }

  /* common channels, in the reference's order, and what is left out */
  rcol = malloc(ref->ncol * sizeof *rcol);
  tcol = malloc(ref->ncol * sizeof *tcol);
  int *used = calloc(test->ncol, sizeof *used);
  if (!rcol || !tcol || !used) {
    free(used);
    goto nomem;
  }
  size_t nch = 0;
  for (size_t jr = 1; jr < ref->ncol; jr++) {
    size_t jt = 1;
    while (jt < test->ncol && strcmp(tname[jt], ref->name[jr]))
      jt++;
    if (jt < test->ncol) {
      rcol[nch] = (int)jr;
      tcol[nch++] = (int)jt;
      used[jt] = 1;
    } else if (add_left(res, ref->name[jr], CMP_SIDE_REF)) {
      free(used);
      goto nomem;
    }
  }
  for (size_t jt = 1; jt < test->ncol; jt++)
    if (!used[jt] && add_left(res, test->name[jt], CMP_SIDE_TEST)) {
      free(used);
      goto nomem;
    }
  free(used);
  if (nch == 0) {
    st = px_errorf(err, PX_EINPUT,
                   "no column of the test trace %s (%s) matches the reference %s "
                   "(%s); accepted: equal names, or a map ours=theirs",
                   test->source, name_list(test, lb, 480), ref->source, name_list(ref, lb2, 480));
    goto cleanup;
  }

  /* window */
  const double *tr = ref->col[0], *tt = test->col[0];
  double t0 = fmax(tr[0], tt[0]), t1 = fmin(tr[ref->n - 1], tt[test->n - 1]);
  t0 = fmax(t0, cfg->start_s);
  if (cfg->end_s > 0) t1 = fmin(t1, cfg->end_s);
  double eps = 1e-9 * (tr[ref->n - 1] - tr[0]) / (double)(ref->n - 1);
  size_t i0 = 0, i1;
  while (i0 < ref->n && tr[i0] < t0 - eps)
    i0++;
  i1 = i0;
  while (i1 < ref->n && tr[i1] <= t1 + eps)
    i1++;
  size_t n = i1 - i0;
  if (!(t1 > t0) || n < 4) {
    st = px_errorf(err, PX_EINPUT,
                   "window [%.9g, %.9g] s holds %zu reference samples: reference "
                   "%.9g..%.9g s, test %.9g..%.9g s, start_s %.9g, end_s %.9g; accepted: a "
                   "window with at least 4",
                   t0, t1, n, tr[0], tr[ref->n - 1], tt[0], tt[test->n - 1], cfg->start_s,
                   cfg->end_s);
    goto cleanup;
  }
  res->t0_s = t0;
  res->t1_s = t1;
  res->n = n;
  res->nchan = nch;

  /* grid: the reference's, made uniform when it is not */
  double dt = (tr[i1 - 1] - tr[i0]) / (double)(n - 1);
  grid = malloc(n * sizeof *grid);
  rbuf = malloc(n * sizeof *rbuf);
  sbuf = malloc(n * sizeof *sbuf);
  if (!grid || !rbuf || !sbuf) goto nomem;
  int uniform = 1;
  for (size_t i = i0 + 1; i < i1 && uniform; i++)
    if (fabs(tr[i] - tr[i - 1] - dt) > UNIFORM_TOL * dt) uniform = 0;
  for (size_t i = 0; i < n; i++)
    grid[i] = uniform ? tr[i0 + i] : tr[i0] + dt * (double)i;
  if (!uniform) grid[n - 1] = tr[i1 - 1];
  size_t j0 = 0;
  while (j0 < test->n && tt[j0] < grid[0] - GRID_TOL * dt)
    j0++;
  int same = uniform && j0 + n <= test->n;
  for (size_t i = 0; i < n && same; i++)
    if (fabs(tt[j0 + i] - grid[i]) > GRID_TOL * dt) same = 0;
  res->resampled = !uniform ? CMP_RESAMPLE_BOTH : same ? CMP_RESAMPLE_NONE : CMP_RESAMPLE_TEST;
  res->dt_s = dt;
  size_t maxlag = opt->max_lag_s > 0 ? (size_t)llround(opt->max_lag_s / dt) : n / 4;
  if (maxlag > n / 2) maxlag = n / 2;
  res->max_lag_s = (double)maxlag * dt;

  if ((st = cmp_spectral_grid(res, cfg->welch_segment_s))) goto nomem;
  res->chan = calloc(nch, sizeof *res->chan);
  if (!res->chan) goto nomem;

  /* criteria channels */
  const char *key = opt->key;
  if (!key[0]) {
    key = "*";
    for (size_t c = 0; c < nch; c++)
      if (!strcmp(ref->name[rcol[c]], CMP_DEFAULT_KEY)) key = CMP_DEFAULT_KEY;
  } else if (strcmp(key, "*") != 0) {
    size_t c = 0;
    while (c < nch && strcmp(ref->name[rcol[c]], key))
      c++;
    if (c == nch) {
      st = px_errorf(err, PX_EINPUT,
                     "key channel '%s' is not among the compared channels of %s "
                     "and %s; accepted: a common column or *",
                     key, ref->source, test->source);
      goto cleanup;
    }
  }
  snprintf(res->key, sizeof res->key, "%s", key);

  for (size_t c = 0; c < nch; c++) {
    cmp_channel *ch = &res->chan[c];
    int jr = rcol[c], jt = tcol[c];
    snprintf(ch->name, sizeof ch->name, "%s", ref->name[jr]);
    snprintf(ch->test_name, sizeof ch->test_name, "%s", test->name[jt]);
    ch->scale = tscale[jt];
    ch->criteria = !strcmp(key, "*") || !strcmp(key, ch->name);
    /* both on the grid */
    const double *yr = ref->col[jr], *yt = test->col[jt];
    size_t kr = 0, kt = 0;
    for (size_t i = 0; i < n; i++) {
      double q = grid[i];
      if (uniform) {
        rbuf[i] = yr[i0 + i];
      } else {
        while (kr + 2 < ref->n && tr[kr + 1] <= q)
          kr++;
        double s = (q - tr[kr]) / (tr[kr + 1] - tr[kr]);
        rbuf[i] = yr[kr] + fmin(fmax(s, 0), 1) * (yr[kr + 1] - yr[kr]);
      }
      if (same) {
        sbuf[i] = yt[j0 + i];
      } else {
        while (kt + 2 < test->n && tt[kt + 1] <= q)
          kt++;
        double s = (q - tt[kt]) / (tt[kt + 1] - tt[kt]);
        sbuf[i] = yt[kt] + fmin(fmax(s, 0), 1) * (yt[kt + 1] - yt[kt]);
      }
      sbuf[i] *= ch->scale;
    }
    if ((st = cmp_time_metrics(grid, rbuf, sbuf, n, dt, maxlag, ch))) goto nomem;
    if ((st = cmp_spectral_metrics(rbuf, sbuf, res, ch))) goto nomem;
    if ((st = cmp_tube(ref, jr, test, jt, ch->scale, t0, t1, cfg, ch))) goto nomem;
  }

  /* verdict */
  for (size_t c = 0; c < nch; c++) {
    const cmp_channel *ch = &res->chan[c];
    if (!ch->criteria) continue;
    if (rel_criterion(res, ch, "peak_abs_rel", "peak |x|", ch->ref_peak_abs, ch->test_peak_abs,
                      ch->peak_rel, cfg->peak_tol_rel, cfg->abs_floor) ||
        rel_criterion(res, ch, "rms_rel", "RMS", ch->ref_rms, ch->test_rms, ch->rms_rel,
                      cfg->rms_tol_rel, cfg->abs_floor) ||
        tube_criterion(res, ch, cfg->tube_shift_s))
      goto nomem;
  }
  res->status = PX_OK;
  for (size_t i = 0; i < res->ncrit; i++)
    if (!res->crit[i].pass) res->status = PX_FAIL;
  st = res->status;
  goto cleanup;

nomem:
  st = px_errorf(err, PX_ERUN, "compare: out of memory (or FFTW failed) comparing %s with %s",
                 ref->source, test->source);
cleanup:
  if (st != PX_OK && st != PX_FAIL) cmp_result_free(res);
  free(tname);
  free(tscale);
  free(grid);
  free(rbuf);
  free(sbuf);
  free(rcol);
  free(tcol);
  return st;
}
