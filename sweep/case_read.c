/* Reading DIR/cases/ID.json back for the gathering step and for --resume. */
#include "exec_internal.h"
#include "run.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* the case file, opened without following a link or blocking on a FIFO, and only when it is
   a regular file of at most SWEEP_CASE_FILE_MAX bytes (PX_EINPUT otherwise: not a result) */
static int read_file(const char *dir, int id, const char *path, char **text, size_t *len,
                     px_err *err) {
  char name[64];
  snprintf(name, sizeof name, "%d.json", id);
  int fd = sweep_open_in(dir, "cases", name, O_RDONLY, 0);
  if (fd < 0) return px_errorf(err, PX_EINPUT, "%s: cannot open: %s", path, strerror(errno));
  struct stat st;
  char *buf = NULL;
  size_t n = 0, cap = (size_t)SWEEP_CASE_FILE_MAX + 1;
  int rc = PX_OK;
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    rc = px_errorf(err, PX_EINPUT, "%s: not a regular file", path);
    goto cleanup;
  }
  if (!(buf = malloc(cap + 1))) {
    rc = px_errorf(err, PX_ERUN, "%s: no memory", path);
    goto cleanup;
  }
  while (n < cap) {
    ssize_t k = read(fd, buf + n, cap - n);
    if (k < 0 && errno == EINTR) continue;
    if (k < 0) rc = px_errorf(err, PX_EINPUT, "%s: read error: %s", path, strerror(errno));
    if (k <= 0) break;
    n += (size_t)k;
  }
  if (!rc && n > (size_t)SWEEP_CASE_FILE_MAX)
    rc = px_errorf(err, PX_EINPUT, "%s: larger than %ld bytes; not a case file", path,
                   SWEEP_CASE_FILE_MAX);
cleanup:
  close(fd);
  if (rc) {
    free(buf);
    return rc;
  }
  buf[n] = '\0';
  *text = buf;
  *len = n;
  return PX_OK;
}

static int status_of(const char *s) {
  return strcmp(s, "pass") == 0 ? PX_OK : strcmp(s, "fail") == 0 ? PX_FAIL : PX_ERUN;
}

/* the criteria of a "criteria" array appended to the case's, each channel after prefix ("" for
 * the first pair's; "TEST_vs_REF:" for a further gated pair's) */
static int read_crit(const sweep_jv *arr, sweep_case *c, const char *prefix, const char *pair,
                     int gated) {
  if (!arr || arr->type != SJ_ARR) return -1;
  sweep_crit *all = realloc(c->crit, ((size_t)c->ncrit + (size_t)arr->n + 1) * sizeof *all);
  if (!all) return -1;
  c->crit = all;
  for (int i = 0; i < arr->n; i++) {
    const sweep_jv *k = &arr->items[i];
    sweep_crit *o = &c->crit[c->ncrit++];
    memset(o, 0, sizeof *o);
    snprintf(o->channel, sizeof o->channel, "%s%s", prefix, sweep_jv_str(k, "channel"));
    snprintf(o->name, sizeof o->name, "%s", sweep_jv_str(k, "name"));
    snprintf(o->unit, sizeof o->unit, "%s", sweep_jv_str(k, "unit"));
    o->measured = sweep_jv_num(k, "measured");
    o->tolerance = sweep_jv_num(k, "tolerance");
    o->margin = sweep_jv_num(k, "margin");
    o->pass = sweep_jv_num(k, "passed") == 1;
    o->gated = gated;
    snprintf(o->pair, sizeof o->pair, "%s", pair);
  }
  return 0;
}

/* with more than two models: every further pair's criteria, their channels prefixed
 * "TEST_vs_REF:"; a gated pair's (an engine against the reference) decide the case's verdict
 * too, a pair of engines' are information (gated 0) */
static int read_more_pairs(const sweep_jv *arr, sweep_case *c) {
  if (!arr) return 0;
  if (arr->type != SJ_ARR) return -1;
  for (int i = 0; i < arr->n; i++) {
    const sweep_jv *q = &arr->items[i];
    char pair[96], prefix[100];
    snprintf(pair, sizeof pair, "%.40s_vs_%.40s", sweep_jv_str(q, "test"),
             sweep_jv_str(q, "reference"));
    snprintf(prefix, sizeof prefix, "%s:", pair);
    if (read_crit(sweep_jv_get(q, "criteria"), c, prefix, pair, sweep_jv_num(q, "gated") == 1))
      return -1;
  }
  return 0;
}

/* the models after the first two: their steps and run times (stats NAME_steps, times NAME_s);
 * -1 when the case file has no "models" (an older pitchx, or a case that did not run) */
static int read_models(const sweep_jv *v, sweep_case *c, char *first_pair, size_t n) {
  const sweep_jv *ms = sweep_jv_get(v, "models");
  const sweep_jv *st = sweep_jv_get(v, "stats"), *tm = sweep_jv_get(v, "times");
  snprintf(first_pair, n, "ode_vs_analytic");
  if (!ms || ms->type != SJ_ARR) return -1;
  if (ms->n >= 2 && ms->items[0].type == SJ_STR && ms->items[1].type == SJ_STR)
    snprintf(first_pair, n, "%.40s_vs_%.40s", ms->items[1].str, ms->items[0].str);
  for (int m = 2; m < ms->n && c->nextra < SWEEP_EXTRA_MAX; m++) {
    if (ms->items[m].type != SJ_STR) return -1;
    int k = c->nextra++;
    char key[96];
    snprintf(c->extra_name[k], sizeof c->extra_name[k], "%s", ms->items[m].str);
    snprintf(key, sizeof key, "%.40s_steps", ms->items[m].str);
    c->extra_steps[k] = sweep_jv_num(st, key);
    snprintf(key, sizeof key, "%.40s_s", ms->items[m].str);
    c->extra_time_s[k] = sweep_jv_num(tm, key);
  }
  return 0;
}

/* 1 when the file's sets are the plan's for case id */
static int same_case(const sweep_plan *p, int id, const sweep_jv *v) {
  const sweep_jv *sets = sweep_jv_get(v, "sets");
  if (sweep_jv_num(v, "id") != id || !sets || sets->type != SJ_ARR || sets->n != p->nfactors)
    return 0;
  const char *const *cs = sweep_case_sets(p, id);
  for (int f = 0; f < p->nfactors; f++)
    if (sets->items[f].type != SJ_STR || strcmp(sets->items[f].str, cs[f]) != 0) return 0;
  return 1;
}

static int fill(const sweep_plan *p, int id, const char *path, const sweep_jv *v, sweep_case *c,
                px_err *err) {
  if (!same_case(p, id, v))
    return px_errorf(err, PX_EINPUT, "%s: the result of another sweep's case", path);
  uint64_t want = 0;
  char hex[24];
  if (sweep_case_digest(p, id, &want, err)) return PX_EINPUT;
  snprintf(hex, sizeof hex, "%016llx", (unsigned long long)want);
  const char *had = sweep_jv_str(v, "config_digest");
  if (strcmp(had, hex) != 0) {
    c->stale = 1;
    char shown[40];
    px_shorten(shown, sizeof shown, had[0] ? had : "none");
    return px_errorf(err, PX_EINPUT,
                     "%s: made from another config (config_digest %s; case %d of this sweep "
                     "makes %s: the base config, its terrain file, a --set or the pitchx version "
                     "changed since)",
                     path, shown, id, hex);
  }
  c->status = status_of(sweep_jv_str(v, "status"));
  double es = sweep_jv_num(v, "exit_status");
  if (c->status == PX_ERUN && es == PX_EINPUT) c->status = PX_EINPUT;
  snprintf(c->message, sizeof c->message, "%s", sweep_jv_str(v, "message"));
  char first_pair[96];
  int has_models = read_models(v, c, first_pair, sizeof first_pair) == 0;
  if (!has_models && (c->status == PX_OK || c->status == PX_FAIL) && model_count() > 2) {
    c->stale = 1; /* made before the case files kept every model's statistics and pairs */
    return px_errorf(err, PX_EINPUT,
                     "%s: made by an older pitchx (no \"models\": its statistics and times "
                     "are the reference's and the first engine's only)",
                     path);
  }
  if (read_crit(sweep_jv_get(v, "criteria"), c, "", first_pair, 1))
    return px_errorf(err, PX_EINPUT, "%s: no criteria list", path);
  if (read_more_pairs(sweep_jv_get(v, "more_pairs"), c))
    return px_errorf(err, PX_EINPUT, "%s: more_pairs: not a list of pairs with criteria", path);
  const sweep_jv *st = sweep_jv_get(v, "stats"), *tm = sweep_jv_get(v, "times");
  for (int i = 0; i < SWEEP_NSTAT; i++)
    c->stat[i] = sweep_jv_num(st, sweep_stat_names[i]);
  for (int i = 0; i < SWEEP_NTIME; i++)
    c->time_s[i] = sweep_jv_num(tm, sweep_time_names[i]);
  c->has_run = sweep_jv_num(v, "run_report") == 1;
  c->present = 1;
  return PX_OK;
}

int sweep_case_read(const sweep_plan *p, int id, const char *dir, sweep_case *c, px_err *err) {
  memset(c, 0, sizeof *c);
  c->id = id;
  char folder[4200], name[64], path[4400];
  snprintf(name, sizeof name, "%d.json", id);
  if (px_path_join(folder, sizeof folder, dir, "cases", err) ||
      px_path_join(path, sizeof path, folder, name, err))
    return PX_EINPUT;
  char *text = NULL;
  size_t len = 0;
  int rc = read_file(dir, id, path, &text, &len, err);
  if (rc) return rc;
  sweep_jv v;
  rc = sweep_jv_parse(path, text, len, &v, err);
  free(text);
  if (rc) return rc;
  rc = fill(p, id, path, &v, c, err);
  sweep_jv_free(&v);
  if (rc) sweep_case_free(c);
  return rc;
}

void sweep_case_free(sweep_case *c) {
  free(c->crit);
  c->crit = NULL;
  c->ncrit = 0;
  c->present = 0;
}

int sweep_case_done(const sweep_plan *p, const char *dir, int id) {
  sweep_case c;
  px_err e = {0};
  int ok = sweep_case_read(p, id, dir, &c, &e) == PX_OK;
  sweep_case_free(&c);
  return ok;
}
