/* The sweep file: the config's strict INI reader with a [sweep] section of its own keys and
 * one line per factor (a config key "section.key" with a list or a range). */
#include "reader_internal.h"

#include <stdlib.h>
#include <string.h>

const char *const sweep_design_names[3] = {"grid", "lhs", "morris"};
const char *const sweep_keys[SK_COUNT] = {"base", "design", "n",          "seed",
                                          "r",    "levels", "candidates", "max_cases"};

int sweep_bad(const sweep_reader *R, int line, const char *key, const char *text, const char *why,
              const char *acc, px_err *err) {
  char shown[72];
  px_shorten(shown, sizeof shown, text);
  return px_errorf(err, PX_EINPUT, "%s:%d: [sweep] %s: read '%s'%s%s%s; accepted: %s", R->name,
                   line, key, shown, why && why[0] ? " (" : "", why ? why : "",
                   why && why[0] ? ")" : "", acc);
}

static int close_enough(const char *typed, const char *known, int d) {
  size_t n = strlen(typed) > strlen(known) ? strlen(typed) : strlen(known);
  int limit = (int)(n / 3) > 2 ? (int)(n / 3) : 2;
  return d <= limit;
}

/* ---------------------------------------------------------------- headers and lines */

static int on_section(void *user, const char *name, int line, int col, px_err *err) {
  sweep_reader *R = user;
  const char *known[2] = {"sweep", "slurm"};
  for (int i = 0; i < 2; i++) {
    if (strcmp(name, known[i]) == 0) {
      R->section = i + 1;
      return PX_OK;
    }
  }
  char shown[72], hint[64] = "";
  px_shorten(shown, sizeof shown, name);
  int best = cfg_edit_distance(name, "sweep") <= cfg_edit_distance(name, "slurm") ? 0 : 1;
  if (close_enough(name, known[best], cfg_edit_distance(name, known[best])))
    snprintf(hint, sizeof hint, " did you mean [%s]?", known[best]);
  return px_errorf(err, PX_EINPUT, "%s:%d:%d: unknown section [%s];%s accepted: [sweep], [slurm]",
                   R->name, line, col, shown, hint);
}

/* a config key named like the typed one, found through cfg_visit (the key table's order) */
typedef struct named {
  const char *key;
  char full[SWEEP_KEY_MAX];
} named;

static void find_named(void *user, const char *section, const char *key, const char *value,
                       int is_default) {
  (void)value, (void)is_default;
  named *n = user;
  if (!n->full[0] && strcmp(key, n->key) == 0)
    snprintf(n->full, sizeof n->full, "%s.%s", section, key);
}

static int unknown_key(const sweep_reader *R, const char *key, int line, px_err *err) {
  int best = 0, bestd = 1 << 20;
  for (int k = 0; k < SK_COUNT; k++) {
    int d = cfg_edit_distance(key, sweep_keys[k]);
    if (d < bestd) best = k, bestd = d;
  }
  char shown[72], hint[300] = "";
  px_shorten(shown, sizeof shown, key);
  named n = {key, ""};
  cfg_config *c = malloc(sizeof *c);
  if (c) {
    cfg_defaults(c);
    cfg_visit(c, find_named, &n);
    free(c);
  }
  if (n.full[0])
    snprintf(hint, sizeof hint, " did you mean the factor '%s'?", n.full);
  else if (close_enough(key, sweep_keys[best], bestd))
    snprintf(hint, sizeof hint, " did you mean '%s'?", sweep_keys[best]);
  return px_errorf(err, PX_EINPUT,
                   "%s:%d: [sweep] %s: unknown key;%s accepted in [sweep]: base, design, n, seed, "
                   "r, levels, candidates, max_cases, or a config key section.key with a list or a "
                   "range a:step:b",
                   R->name, line, shown, hint);
}

static int add_factor(sweep_reader *R, const char *key, const char *value, int line, px_err *err) {
  sweep_spec *s = R->s;
  for (int f = 0; f < s->nfactors; f++) {
    if (strcmp(s->factors[f].key, key) == 0) {
      char acc[96];
      snprintf(acc, sizeof acc, "each key once, it was already given at line %d",
               s->factors[f].line);
      return sweep_bad(R, line, key, value, NULL, acc, err);
    }
  }
  if (s->nfactors >= SWEEP_MAX_FACTORS || strlen(key) >= SWEEP_KEY_MAX) {
    char acc[96];
    snprintf(acc, sizeof acc, "at most %d factors", SWEEP_MAX_FACTORS);
    return sweep_bad(R, line, key, value, NULL, acc, err);
  }
  sweep_factor *f = &s->factors[s->nfactors];
  snprintf(f->key, sizeof f->key, "%s", key);
  f->line = line;
  R->raw[s->nfactors] = malloc(strlen(value) + 1);
  if (!R->raw[s->nfactors]) return px_errorf(err, PX_ERUN, "%s: out of memory", R->name);
  strcpy(R->raw[s->nfactors], value);
  s->nfactors++;
  return PX_OK;
}

static int on_pair(void *user, const char *key, const char *value, int line, px_err *err) {
  sweep_reader *R = user;
  if (!R->section) {
    char shown[72];
    px_shorten(shown, sizeof shown, key);
    return px_errorf(err, PX_EINPUT,
                     "%s:%d: %s: key before the [sweep] header; accepted: a [sweep] line first",
                     R->name, line, shown);
  }
  if (R->section == 2) return sweep_slurm_pair(R, key, value, line, err);
  if (strchr(key, '.')) return add_factor(R, key, value, line, err);
  for (int k = 0; k < SK_COUNT; k++) {
    if (strcmp(key, sweep_keys[k]) != 0) continue;
    if (R->line[k]) {
      char acc[96];
      snprintf(acc, sizeof acc, "each key once, it was already given at line %d", R->line[k]);
      return sweep_bad(R, line, key, value, NULL, acc, err);
    }
    R->line[k] = line;
    snprintf(R->text[k], sizeof R->text[k], "%s", value);
    return PX_OK;
  }
  return unknown_key(R, key, line, err);
}

/* ---------------------------------------------------------------- entry points */

void sweep_spec_free(sweep_spec *s) {
  if (!s) return;
  for (int f = 0; f < SWEEP_MAX_FACTORS; f++)
    sweep_factor_free(&s->factors[f]);
  s->nfactors = 0;
}

int sweep_load_buffer(const char *name, const char *data, size_t len, long max_cases_override,
                      sweep_spec *s, px_err *err) {
  if (!s) return px_errorf(err, PX_EINPUT, "sweep_load: no spec to fill");
  memset(s, 0, sizeof *s);
  if (!name) name = "(sweep)";
  snprintf(s->name, sizeof s->name, "%s", name);
  if (len > CFG_FILE_MAX)
    return px_errorf(err, PX_EINPUT, "%s: %zu bytes; accepted: a file of at most %d bytes (1 MiB)",
                     name, len, CFG_FILE_MAX);
  sweep_reader *R = calloc(1, sizeof *R);
  if (!R) return px_errorf(err, PX_ERUN, "%s: out of memory", name);
  R->s = s;
  R->name = name;
  R->max_cases_override = max_cases_override;
  s->slurm.cpus_per_task = 1;
  cfg_ini_handler h = {on_section, on_pair, R};
  int rc = cfg_ini_parse(name, data, len, &h, NULL, err);
  if (rc) goto cleanup;
  rc = sweep_finish(R, err);
cleanup:
  for (int f = 0; f < SWEEP_MAX_FACTORS; f++)
    free(R->raw[f]);
  free(R);
  return rc;
}

int sweep_load(const char *path, long max_cases_override, sweep_spec *s, px_err *err) {
  if (!s) return px_errorf(err, PX_EINPUT, "sweep_load: no spec to fill");
  memset(s, 0, sizeof *s);
  if (!path || !path[0])
    return px_errorf(err, PX_EINPUT, "sweep: empty argument; accepted: a sweep file path");
  char *buf = NULL;
  size_t len = 0;
  int rc = cfg_ini_read_file(path, &buf, &len, err);
  if (rc) return rc;
  rc = sweep_load_buffer(path, buf, len, max_cases_override, s, err);
  free(buf);
  return rc;
}
