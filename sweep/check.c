/* After the last line of a sweep file: the [sweep] keys, every factor value against the base
 * config, and the number of cases against the limit. */
#include "reader_internal.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* a decimal integer in [lo, hi] */
static int integer(const char *t, long long lo, long long hi, long long *out) {
  unsigned long long v = 0;
  int neg = 0;
  if (px_parse_decimal(t, 0, &v, &neg) != PX_NUM_OK || v > (unsigned long long)hi ||
      (long long)v < lo)
    return 0;
  *out = (long long)v;
  return 1;
}

static int int_key(const sweep_reader *R, int k, long long lo, long long hi, long long def,
                   long long *out, px_err *err) {
  *out = def;
  if (!R->line[k]) return PX_OK;
  if (integer(R->text[k], lo, hi, out)) return PX_OK;
  char acc[96];
  snprintf(acc, sizeof acc, "an integer in [%lld, %lld]", lo, hi);
  return sweep_bad(R, R->line[k], sweep_keys[k], R->text[k], NULL, acc, err);
}

/* n only for lhs, r and levels only for morris, seed for either */
static int key_fits_design(const sweep_reader *R, int k, int ok, const char *which, px_err *err) {
  if (!R->line[k] || ok) return PX_OK;
  char acc[128];
  snprintf(acc, sizeof acc, "%s only with design = %s", sweep_keys[k], which);
  return sweep_bad(R, R->line[k], sweep_keys[k], R->text[k], NULL, acc, err);
}

static int read_keys(sweep_reader *R, px_err *err) {
  sweep_spec *s = R->s;
  s->design = SWEEP_GRID;
  if (R->line[SK_DESIGN]) {
    int d = -1;
    for (int i = 0; i < 3; i++)
      if (strcmp(R->text[SK_DESIGN], sweep_design_names[i]) == 0) d = i;
    if (d < 0)
      return sweep_bad(R, R->line[SK_DESIGN], "design", R->text[SK_DESIGN], NULL,
                       "one of grid, lhs, morris", err);
    s->design = (sweep_design)d;
  }
  int lhs = s->design == SWEEP_LHS, morris = s->design == SWEEP_MORRIS;
  if (key_fits_design(R, SK_N, lhs, "lhs", err) ||
      key_fits_design(R, SK_SEED, lhs || morris, "lhs or morris", err) ||
      key_fits_design(R, SK_R, morris, "morris", err) ||
      key_fits_design(R, SK_LEVELS, morris, "morris", err) ||
      key_fits_design(R, SK_CANDIDATES, morris, "morris", err))
    return PX_EINPUT;
  long long v;
  if (lhs && !R->line[SK_N])
    return px_errorf(err, PX_EINPUT,
                     "%s: [sweep] n: missing; accepted: n = the number of samples (an integer "
                     ">= 2), required with design = lhs",
                     R->name);
  if (int_key(R, SK_N, 2, 100000000, 0, &v, err)) return PX_EINPUT;
  s->n = (int)v;
  if (int_key(R, SK_SEED, 0, INT64_MAX, 1, &v, err)) return PX_EINPUT;
  s->seed = (uint64_t)v;
  if (int_key(R, SK_R, 2, 1000000, 10, &v, err)) return PX_EINPUT;
  s->r = (int)v;
  if (int_key(R, SK_LEVELS, 2, 1000, 4, &v, err)) return PX_EINPUT;
  if (v % 2)
    return sweep_bad(R, R->line[SK_LEVELS], "levels", R->text[SK_LEVELS], NULL,
                     "an even number of levels p in [2, 1000] (the step p/(2(p-1)) then "
                     "samples every level alike)",
                     err);
  s->levels = (int)v;
  if (int_key(R, SK_CANDIDATES, 2, 1000, s->r, &v, err)) return PX_EINPUT;
  if (v < s->r) {
    char acc[128];
    snprintf(acc, sizeof acc, "an integer in [r, 1000] = [%d, 1000] (r of them are kept)", s->r);
    return sweep_bad(R, R->line[SK_CANDIDATES], "candidates", R->text[SK_CANDIDATES], NULL, acc,
                     err);
  }
  s->candidates = (int)v;
  if (int_key(R, SK_MAX_CASES, 1, 1000000000, SWEEP_DEFAULT_MAX_CASES, &v, err)) return PX_EINPUT;
  s->max_cases = R->max_cases_override > 0 ? R->max_cases_override : (long)v;
  return PX_OK;
}

/* ---------------------------------------------------------------- the base config */

static int is_file_arg(const char *arg) {
  size_t n = strlen(arg);
  return strchr(arg, '/') != NULL || (n >= 4 && strcmp(arg + n - 4, ".ini") == 0);
}

static int read_base(sweep_reader *R, cfg_config *c, px_err *err) {
  sweep_spec *s = R->s;
  if (!R->line[SK_BASE])
    return px_errorf(err, PX_EINPUT,
                     "%s: [sweep] base: missing; accepted: base = a preset (paper, paper-knm) "
                     "or a config INI file, relative to the sweep file's folder",
                     R->name);
  const char *t = R->text[SK_BASE];
  const char *slash = strrchr(R->name, '/');
  if (is_file_arg(t) && t[0] != '/' && slash)
    snprintf(s->base, sizeof s->base, "%.*s/%s", (int)(slash - R->name), R->name, t);
  else
    snprintf(s->base, sizeof s->base, "%s", t);
  px_err e = {0};
  if (cfg_load(s->base, NULL, 0, c, &e) == PX_OK) return PX_OK;
  char acc[1100];
  snprintf(acc, sizeof acc, "a preset (paper, paper-knm) or a config INI file that loads: %s",
           e.msg);
  return sweep_bad(R, R->line[SK_BASE], "base", t, NULL, acc, err);
}

/* loads the base with key=value as its only --set; a refusal is the config reader's own
 * message, its "--set #1" replaced by the sweep file's line */
static int check_value(const sweep_reader *R, const sweep_factor *f, const char *value,
                       cfg_config *c, px_err *err) {
  char set[SWEEP_KEY_MAX + 4200];
  snprintf(set, sizeof set, "%s=%s", f->key, value);
  const char *sets[1] = {set};
  px_err e = {0};
  if (cfg_load(R->s->base, sets, 1, c, &e) == PX_OK) return PX_OK;
  if (strncmp(e.msg, "--set #1", 8) == 0)
    return px_errorf(err, PX_EINPUT, "%s:%d%s", R->name, f->line, e.msg + 8);
  char acc[1100];
  snprintf(acc, sizeof acc, "a value the base %s takes: %s", R->s->base, e.msg);
  return sweep_bad(R, f->line, f->key, value, NULL, acc, err);
}

/* ---------------------------------------------------------------- factors and the count */

static int parse_factor(sweep_reader *R, int fi, px_err *err) {
  sweep_spec *s = R->s;
  sweep_factor *f = &s->factors[fi];
  const char *text = R->raw[fi];
  char why[160];
  int rc = sweep_factor_parse(text, s->max_cases, f, why, sizeof why);
  if (rc == PX_ERUN) return px_errorf(err, PX_ERUN, "%s: out of memory", R->name);
  if (rc) return sweep_bad(R, f->line, f->key, text, why, SWEEP_RANGE_ACCEPTED, err);
  if (s->design == SWEEP_GRID) return PX_OK;
  const char *dn = sweep_design_names[s->design];
  char acc[200];
  if (!f->is_range) {
    snprintf(acc, sizeof acc,
             "a range a:step:b (design = %s samples ranges only; lists are for design = grid)", dn);
    return sweep_bad(R, f->line, f->key, text, NULL, acc, err);
  }
  if (f->lo == f->hi) {
    snprintf(acc, sizeof acc, "a range a:step:b with a != b (design = %s samples [a, b])", dn);
    return sweep_bad(R, f->line, f->key, text, NULL, acc, err);
  }
  if (f->lo > f->hi) { /* lhs and morris sample [min, max]; the step does not matter */
    double t = f->lo;
    f->lo = f->hi;
    f->hi = t;
  }
  return PX_OK;
}

/* lhs draws anywhere in [lo, hi]: a key that takes the bounds but not a value between them
 * (an integer key) is refused; the probe is a point that is no round number */
static int check_inside(const sweep_reader *R, const sweep_factor *f, cfg_config *c, px_err *err) {
  char t[40], set[SWEEP_KEY_MAX + 48];
  sweep_fmt_exact(f->lo + 0.3819660112501051 * (f->hi - f->lo), t, sizeof t);
  snprintf(set, sizeof set, "%s=%s", f->key, t);
  const char *sets[1] = {set};
  px_err e = {0};
  if (cfg_load(R->s->base, sets, 1, c, &e) == PX_OK) return PX_OK;
  char acc[1200];
  snprintf(acc, sizeof acc,
           "a key that takes every number in [a, b] (design = lhs draws between the levels; "
           "'%s' is refused: %s); use design = grid for it",
           t, e.msg);
  return sweep_bad(R, f->line, f->key, R->raw[f - R->s->factors], NULL, acc, err);
}

/* the values a factor can take: grid and lhs its levels or bounds, morris its p levels */
static int check_factor(sweep_reader *R, const sweep_factor *f, cfg_config *c, px_err *err) {
  const sweep_spec *s = R->s;
  char t[40];
  if (s->design == SWEEP_GRID) {
    /* a range's levels are monotone, so the first and last 128 hold every bound a key has
       (and the integer steps); a range of 1e9 levels is not loaded 1e9 times here (every
       case is checked again by the sweep's guard, sweep_guard_cases) */
    for (int j = 0; j < f->nlevels; j++) {
      if (f->is_range && j == 128 && f->nlevels > 256) j = f->nlevels - 128;
      sweep_factor_level(f, j, t, sizeof t);
      if (check_value(R, f, f->is_range ? t : f->levels[j], c, err)) return PX_EINPUT;
    }
  } else if (s->design == SWEEP_LHS) {
    sweep_fmt_exact(f->lo, t, sizeof t);
    if (check_value(R, f, t, c, err)) return PX_EINPUT;
    sweep_fmt_exact(f->hi, t, sizeof t);
    if (check_value(R, f, t, c, err)) return PX_EINPUT;
    if (check_inside(R, f, c, err)) return PX_EINPUT;
  } else {
    for (int j = 0; j < s->levels; j++) {
      sweep_morris_level(f->lo, f->hi, s->levels, j, t, sizeof t);
      if (check_value(R, f, t, c, err)) return PX_EINPUT;
    }
  }
  return PX_OK;
}

/* grid: located at the factor whose levels take the product past the limit; lhs at n;
 * morris at r (or design) */
static int check_count(sweep_reader *R, px_err *err) {
  sweep_spec *s = R->s;
  double count = 1;
  int line = 0;
  const char *key = "", *text = "";
  if (s->design == SWEEP_GRID) {
    for (int f = 0; f < s->nfactors; f++) {
      int over = count <= (double)s->max_cases;
      count *= s->factors[f].nlevels;
      if (over && count > (double)s->max_cases)
        line = s->factors[f].line, key = s->factors[f].key, text = R->raw[f];
    }
  } else if (s->design == SWEEP_LHS) {
    count = s->n;
    line = R->line[SK_N], key = "n", text = R->text[SK_N];
  } else {
    count = (double)s->r * (s->nfactors + 1);
    int k = R->line[SK_R] ? SK_R : SK_DESIGN;
    line = R->line[k], key = sweep_keys[k], text = R->text[k];
  }
  if (count <= (double)s->max_cases) {
    s->ncases = (long)count;
    return PX_OK;
  }
  char acc[300];
  snprintf(acc, sizeof acc,
           "a design of at most max_cases = %ld cases (this one makes %.0f); raise max_cases "
           "in [sweep] or pass --max-cases",
           s->max_cases, count);
  return sweep_bad(R, line, key, text, NULL, acc, err);
}

int sweep_finish(sweep_reader *R, px_err *err) {
  sweep_spec *s = R->s;
  cfg_config *c = NULL;
  int rc = read_keys(R, err);
  if (rc) goto cleanup;
  if (s->nfactors == 0) {
    rc = px_errorf(err, PX_EINPUT,
                   "%s: no factors; accepted: a [sweep] section with at least one config key "
                   "section.key = a list or a range a:step:b",
                   R->name);
    goto cleanup;
  }
  for (int f = 0; f < s->nfactors; f++)
    if ((rc = parse_factor(R, f, err))) goto cleanup;
  if ((rc = check_count(R, err))) goto cleanup;
  c = malloc(sizeof *c);
  if (!c) {
    rc = px_errorf(err, PX_ERUN, "%s: out of memory", R->name);
    goto cleanup;
  }
  if ((rc = read_base(R, c, err))) goto cleanup;
  for (int f = 0; f < s->nfactors; f++)
    if ((rc = check_factor(R, &s->factors[f], c, err))) goto cleanup;
cleanup:
  free(c);
  return rc;
}
