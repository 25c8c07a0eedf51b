/* The sweep's cost guard and the resume digest.
 *
 * Before any case runs (and before anything is written): the user's --set lines on the base
 * alone; a bound on the whole sweep from the number of cases only (so a grid of 1e9 cases is
 * refused at once, without making one case); then every case's resolved config through the
 * run's own guard (run_guard_check, as `pitchx run` would check it), its estimate added up, and
 * the sums against the sweep's limits (docs/sweep.md, "The cost guard").
 *
 * The digest of a case: FNV-1a 64 over a canonical text of what made its result: the pitchx
 * version, every key of the resolved config (cfg_visit: after the base, the case's factor
 * values and the user's --set lines, "section.key=value\n" in table order) and the bytes of
 * the terrain file a csv or crg profile reads. */
#include "exec_internal.h"
#include "run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* ---------------------------------------------------------------- FNV-1a 64 */

uint64_t sweep_fnv1a64(const void *data, size_t n) {
  return px_fnv1a64(PX_FNV1A64_OFFSET, data, n);
}

static void visit_key(void *user, const char *section, const char *key, const char *value,
                      int is_default) {
  (void)is_default; /* a default set explicitly is the same config */
  uint64_t *h = user;
  *h = px_fnv1a64(*h, section, strlen(section));
  *h = px_fnv1a64(*h, ".", 1);
  *h = px_fnv1a64(*h, key, strlen(key));
  *h = px_fnv1a64(*h, "=", 1);
  *h = px_fnv1a64(*h, value, strlen(value));
  *h = px_fnv1a64(*h, "\n", 1);
}

/* the terrain file's bytes, hashed once per (path, size, mtime, inode) */
static uint64_t file_digest(const char *path, uint64_t h) {
  static char last[4096];
  static struct stat last_st;
  static uint64_t last_h;
  struct stat st;
  if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) return px_fnv1a64(h, "(unreadable)", 12);
  if (!strcmp(last, path) && st.st_size == last_st.st_size && st.st_ino == last_st.st_ino &&
      st.st_mtim.tv_sec == last_st.st_mtim.tv_sec && st.st_mtim.tv_nsec == last_st.st_mtim.tv_nsec)
    return px_fnv1a64(h, &last_h, sizeof last_h);
  uint64_t f = PX_FNV1A64_OFFSET;
  FILE *in = fopen(path, "rb");
  char buf[65536];
  for (size_t got; in && (got = fread(buf, 1, sizeof buf, in)) > 0;)
    f = px_fnv1a64(f, buf, got);
  if (in) fclose(in);
  snprintf(last, sizeof last, "%s", path);
  last_st = st, last_h = f;
  return px_fnv1a64(h, &f, sizeof f);
}

uint64_t sweep_config_digest(const cfg_config *c) {
  uint64_t h = PX_FNV1A64_OFFSET;
  const char *v = px_version();
  h = px_fnv1a64(h, "pitchx ", 7);
  h = px_fnv1a64(h, v, strlen(v));
  h = px_fnv1a64(h, "\n", 1);
  cfg_visit(c, visit_key, &h);
  if ((c->terrain.profile == CFG_PROF_CSV || c->terrain.profile == CFG_PROF_CRG) &&
      c->terrain.file[0])
    h = file_digest(c->terrain.file, h);
  return h;
}

/* ---------------------------------------------------------------- a case's config */

/* "--set #N..." of cfg_load, where the case's nf overrides come first: the factor's key, or
 * the user's own --set number */
static void relabel(const sweep_plan *p, const char *msg, char *out, size_t n) {
  int k = 0, used = 0;
  if (sscanf(msg, "--set #%d%n", &k, &used) == 1 && k >= 1 && used > 0) {
    if (k <= p->nfactors)
      snprintf(out, n, "the value of factor %s%s", p->keys[k - 1], msg + used);
    else
      snprintf(out, n, "--set #%d%s", k - p->nfactors, msg + used);
    return;
  }
  snprintf(out, n, "%s", msg);
}

int sweep_case_config(const sweep_plan *p, int id, cfg_config *c, px_err *err) {
  const char *sets[SWEEP_MAX_FACTORS + 256];
  int n = 0;
  const char *const *cs = sweep_case_sets(p, id);
  if (!cs) return px_errorf(err, PX_EINPUT, "sweep: case %d: not in the plan", id);
  for (int f = 0; f < p->nfactors; f++)
    sets[n++] = cs[f];
  for (int i = 0; i < p->nuser_sets && n < (int)(sizeof sets / sizeof sets[0]); i++)
    sets[n++] = p->user_sets[i];
  px_err e = {0};
  if (cfg_load(p->base, sets, n, c, &e) == PX_OK) return PX_OK;
  static char why[sizeof e.msg];
  relabel(p, e.msg, why, sizeof why);
  return px_errorf(err, e.code, "%s", why);
}

int sweep_case_digest(const sweep_plan *p, int id, uint64_t *digest, px_err *err) {
  cfg_config *c = malloc(sizeof *c);
  if (!c) return px_errorf(err, PX_ERUN, "sweep: no memory");
  int rc = sweep_case_config(p, id, c, err);
  if (!rc) *digest = sweep_config_digest(c);
  free(c);
  return rc;
}

/* ---------------------------------------------------------------- the guard */

static void human_bytes(double b, char *buf, size_t n) {
  snprintf(buf, n, b >= 1e9 ? "%.3g GB" : "%.3g MB", b >= 1e9 ? b / 1e9 : b / 1e6);
}

static void human_time(double s, char *buf, size_t n) {
  if (s >= 86400.0 * 365)
    snprintf(buf, n, "%.2g years", s / (86400.0 * 365));
  else if (s >= 3600.0)
    snprintf(buf, n, "%.3g h", s / 3600.0);
  else
    snprintf(buf, n, "%.3g s", s);
}

/* the sums against the limits; bound: from the count alone (every case at its least cost) */
static int check_totals(const sweep_spec *s, const sweep_estimate *e, int bound, int allow_long,
                        px_err *err) {
  const char *what = NULL;
  double value = 0, limit = 0;
  int jobs = 0; /* the memory of the cases running at once is what went over */
  if (!(e->memory_B <= SWEEP_GUARD_MAX_MEMORY_B)) {
    what = "bytes held in memory (the plan, the gathered cases and the largest case per job)";
    jobs = !bound &&
           e->memory_B - fmin(e->jobs, e->cases) * e->case_max_memory_B <= SWEEP_GUARD_MAX_MEMORY_B;
    value = e->memory_B, limit = SWEEP_GUARD_MAX_MEMORY_B;
  } else if (!(e->case_s <= SWEEP_GUARD_MAX_CASE_S)) {
    what = "seconds of case time (every case's estimate, added up)";
    value = e->case_s, limit = SWEEP_GUARD_MAX_CASE_S;
  } else if (!(e->output_B <= SWEEP_GUARD_MAX_OUTPUT_B)) {
    what = "bytes written (the case files, and the kept run reports)";
    value = e->output_B, limit = SWEEP_GUARD_MAX_OUTPUT_B;
  }
  if (!what || allow_long) return PX_OK;
  char mem[32], out[32], cs[32], wall[32];
  human_bytes(e->memory_B, mem, sizeof mem);
  human_bytes(e->output_B, out, sizeof out);
  human_time(e->case_s, cs, sizeof cs);
  human_time(e->wall_s, wall, sizeof wall);
  return px_errorf(err, PX_EINPUT,
                   "%s: the sweep's %.0f cases would take %s%.3g %s, above the limit of %.3g "
                   "(estimates%s: %s of case time, about %s at --jobs %d, %s in memory, %s "
                   "written); to proceed: fewer cases (fewer levels, n, r or a lower "
                   "--max-cases)%s, or give --allow-long (docs/sweep.md, the cost guard)",
                   s->name, e->cases, bound ? "at least " : "an estimated ", value, what, limit,
                   bound ? ", each case at its least" : "", cs, wall, e->jobs, mem, out,
                   bound  ? ""
                   : jobs ? ", shorter ones or a lower --jobs (each job holds a case's run)"
                          : " or shorter ones");
}

/* a --set of a key that is a factor replaces the factor's value in every case: said once */
static void set_is_factor(const sweep_spec *s, const char *set, int i) {
  const char *eq = strchr(set, '=');
  if (!eq) return;
  size_t n = (size_t)(eq - set);
  while (n && (set[n - 1] == ' ' || set[n - 1] == '\t'))
    n--;
  while (n && (*set == ' ' || *set == '\t'))
    set++, n--;
  char name[4 * sizeof s->name + 1], value[256], shown[4 * sizeof value + 1];
  for (int f = 0; f < s->nfactors; f++)
    if (strlen(s->factors[f].key) == n && !strncmp(s->factors[f].key, set, n)) {
      px_shorten(value, sizeof value, eq + 1);
      px_eprintf("pitchx sweep: note: --set #%d: %s is a factor of the sweep (%s:%d); the --set "
                 "applies after the case's value, so every case takes '%s'\n",
                 i + 1, s->factors[f].key, px_escape(s->name, name, sizeof name),
                 s->factors[f].line, px_escape(value, shown, sizeof shown));
    }
}

int sweep_guard_spec(const sweep_spec *s, const char *const *sets, int nsets, int jobs,
                     int allow_long, sweep_estimate *e, px_err *err) {
  memset(e, 0, sizeof *e);
  e->jobs = jobs < 1 ? 1 : jobs;
  e->worst_id = -1;
  cfg_config *c = malloc(sizeof *c);
  if (!c) return px_errorf(err, PX_ERUN, "sweep: no memory");
  /* the user's --set lines as `pitchx run` reads them: on the base, numbered as given */
  int rc = nsets > 0 ? cfg_load(s->base, sets, nsets, c, err) : PX_OK;
  free(c);
  if (rc) return rc;
  for (int i = 0; i < nsets; i++)
    set_is_factor(s, sets[i], i);
  e->cases = (double)s->ncases;
  e->case_s = e->cases * SWEEP_CASE_MIN_S;
  e->wall_s = e->case_s / e->jobs;
  e->memory_B = sweep_plan_memory_B(s) + e->cases * SWEEP_CASE_TABLE_B;
  e->output_B = e->cases * SWEEP_CASE_FILE_B;
  return check_totals(s, e, 1, allow_long, err);
}

int sweep_guard_cases(const sweep_spec *s, const sweep_plan *p, int jobs, int keep_runs,
                      int allow_long, sweep_estimate *e, px_err *err) {
  memset(e, 0, sizeof *e);
  e->jobs = jobs < 1 ? 1 : jobs;
  e->worst_id = -1;
  e->cases = p->ncases;
  cfg_config *c = malloc(sizeof *c);
  if (!c) return px_errorf(err, PX_ERUN, "sweep: no memory");
  int rc = PX_OK;
  double largest_out = 0;
  for (int id = 0; id < p->ncases && !rc; id++) {
    px_err why = {0};
    rc = sweep_case_config(p, id, c, &why);
    if (!rc) rc = terrain_resolve_run(c, &why); /* a whole course by default, as a case runs */
    if (!rc) rc = run_guard_check(c, RUN_GUARD_RUN, allow_long, &why);
    if (rc) {
      char name[1024];
      sweep_case_name(p, id, name, sizeof name);
      rc = px_errorf(err, rc, "%s: case %d (%s): %s", s->name, id, name, why.msg);
      break;
    }
    run_estimate r;
    run_guard_estimate(c, RUN_GUARD_RUN, &r);
    double t = r.wall_s + SWEEP_CASE_MIN_S;
    e->case_s += t;
    if (t > e->case_max_s) e->case_max_s = t, e->worst_id = id;
    if (r.memory_B > e->case_max_memory_B) e->case_max_memory_B = r.memory_B;
    e->output_B += SWEEP_CASE_FILE_B + (keep_runs ? r.output_B : 0);
    if (r.output_B > largest_out) largest_out = r.output_B;
  }
  free(c);
  run_progress_enable(0); /* the guard's estimate of one case turns no progress on for all */
  if (rc) return rc;
  if (!keep_runs) e->output_B += largest_out; /* the worst case's report */
  e->wall_s = e->case_s / e->jobs;
  e->memory_B = sweep_plan_memory_B(s) + e->cases * SWEEP_CASE_TABLE_B +
                fmin(e->jobs, e->cases) * e->case_max_memory_B;
  return check_totals(s, e, 0, allow_long, err);
}
