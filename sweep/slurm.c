/* The [slurm] section of a sweep file, and the job-array batch script it makes. */
#include "reader_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const slurm_keys[5] = {"partition", "time_limit", "cpus_per_task",
                                          "max_parallel", "extra"};

static int all_in(const char *s, const char *set) {
  return s[0] && strspn(s, set) == strlen(s);
}

/* Slurm's time formats: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S (digits), or UNLIMITED */
static int slurm_time(const char *t) {
  if (strcmp(t, "UNLIMITED") == 0 || strcmp(t, "infinite") == 0) return 1;
  if (!all_in(t, "0123456789:-") || strlen(t) > 20) return 0;
  const char *dash = strchr(t, '-');
  if (dash && (dash == t || strchr(dash + 1, '-'))) return 0;
  const char *rest = dash ? dash + 1 : t;
  int colons = 0;
  for (const char *p = rest; *p; p++)
    colons += *p == ':';
  if (colons > 2 || strstr(rest, "::") || !rest[0] || rest[0] == ':' ||
      rest[strlen(rest) - 1] == ':')
    return 0;
  return 1;
}

static int small_int(const char *t, int lo, int hi, int *out) {
  unsigned long long mag = 0;
  int neg = 0;
  if (strlen(t) > 9 || px_parse_decimal(t, 0, &mag, &neg) != PX_NUM_OK) return 0;
  int v = (int)mag;
  if (v < lo || v > hi) return 0;
  *out = v;
  return 1;
}

static int bad(const sweep_reader *R, int line, const char *key, const char *text, const char *acc,
               px_err *err) {
  char shown[72];
  snprintf(shown, sizeof shown, "%s", text);
  return px_errorf(err, PX_EINPUT, "%s:%d: [slurm] %s: read '%s'; accepted: %s", R->name, line, key,
                   shown, acc);
}

/* whitespace-separated options, each "-..." without quotes or shell characters */
static int read_extra(sweep_reader *R, const char *value, int line, px_err *err) {
  sweep_slurm *sl = &R->s->slurm;
  const char *acc = "sbatch options separated by blanks, each starting with '-', without quotes, "
                    "'$', '`', a backslash or --array (set by pitchx), e.g. --mem=2G --qos=debug";
  const char *p = value;
  while (*p) {
    while (*p == ' ' || *p == '\t')
      p++;
    if (!*p) break;
    size_t len = strcspn(p, " \t");
    char tok[256];
    if (len >= sizeof tok || sl->nextra >= SWEEP_SLURM_MAX_EXTRA)
      return bad(R, line, "extra", value, acc, err);
    memcpy(tok, p, len);
    tok[len] = '\0';
    if (tok[0] != '-' || strpbrk(tok, "'\"$`\\") || strncmp(tok, "--array", 7) == 0 ||
        strncmp(tok, "-a", 2) == 0)
      return bad(R, line, "extra", value, acc, err);
    snprintf(sl->extra[sl->nextra++], sizeof sl->extra[0], "%s", tok);
    p += len;
  }
  return PX_OK;
}

int sweep_slurm_pair(sweep_reader *R, const char *key, const char *value, int line, px_err *err) {
  sweep_slurm *sl = &R->s->slurm;
  int k = -1;
  for (int i = 0; i < 5; i++)
    if (strcmp(key, slurm_keys[i]) == 0) k = i;
  if (k < 0) {
    int best = 0, bestd = 1 << 20;
    for (int i = 0; i < 5; i++) {
      int d = cfg_edit_distance(key, slurm_keys[i]);
      if (d < bestd) best = i, bestd = d;
    }
    char hint[64] = "";
    if (bestd <= 3) snprintf(hint, sizeof hint, " did you mean '%s'?", slurm_keys[best]);
    return px_errorf(err, PX_EINPUT,
                     "%s:%d: [slurm] %.60s: unknown key;%s accepted in [slurm]: partition, "
                     "time_limit, cpus_per_task, max_parallel, extra",
                     R->name, line, key, hint);
  }
  if (R->slurm_line[k]) {
    char acc[96];
    snprintf(acc, sizeof acc, "each key once, it was already given at line %d", R->slurm_line[k]);
    return bad(R, line, key, value, acc, err);
  }
  R->slurm_line[k] = line;
  switch (k) {
  case 0:
    if (strlen(value) >= sizeof sl->partition ||
        !all_in(value, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.,-"))
      return bad(R, line, key, value,
                 "a partition name (letters, digits, '_', '.', '-'), or a comma-separated list",
                 err);
    snprintf(sl->partition, sizeof sl->partition, "%s", value);
    return PX_OK;
  case 1:
    if (!slurm_time(value))
      return bad(R, line, key, value,
                 "a Slurm time limit: minutes, M:S, H:M:S, D-H, D-H:M, D-H:M:S or UNLIMITED", err);
    snprintf(sl->time_limit, sizeof sl->time_limit, "%s", value);
    return PX_OK;
  case 2:
    if (!small_int(value, 1, 4096, &sl->cpus_per_task))
      return bad(R, line, key, value, "an integer in [1, 4096]", err);
    return PX_OK;
  case 3:
    if (!small_int(value, 1, 1000000, &sl->max_parallel))
      return bad(R, line, key, value, "an integer in [1, 1000000] (array tasks at once)", err);
    return PX_OK;
  default:
    return read_extra(R, value, line, err);
  }
}

/* ---------------------------------------------------------------- the batch script */

typedef struct sbuf {
  char *p;
  size_t n, used;
  int full;
} sbuf;

static void put(sbuf *b, const char *fmt, const char *s) {
  int w = snprintf(b->p + b->used, b->n - b->used, fmt, s);
  if (w < 0 || (size_t)w >= b->n - b->used)
    b->full = 1;
  else
    b->used += (size_t)w;
}

/* 'text' for sh: a ' becomes '\'' */
static void put_quoted(sbuf *b, const char *text) {
  put(b, "%s", " '");
  for (const char *c = text; *c && !b->full; c++) {
    char one[2] = {*c, 0};
    put(b, "%s", *c == '\'' ? "'\\''" : one);
  }
  put(b, "%s", "'");
}

int sweep_slurm_script(const sweep_slurm *sl, int nshards, const char *const *argv, int argc,
                       const char *log_dir, char *buf, size_t n, px_err *err) {
  if (!sl || nshards < 1 || !argv || argc < 1 || !buf || n < 2)
    return px_errorf(err, PX_EINPUT, "sweep_slurm_script: no shards or no command");
  if (log_dir && (!log_dir[0] || strpbrk(log_dir, " \t\n'\"%\\")))
    return px_errorf(err, PX_EINPUT,
                     "--slurm: results folder '%.200s' cannot be an #SBATCH --output path; "
                     "accepted: a path without blanks, quotes, '%%' or '\\'",
                     log_dir);
  sbuf b = {buf, n, 0, 0};
  buf[0] = '\0';
  char t[64];
  put(&b, "%s", "#!/bin/sh\n#SBATCH --job-name=pitchx-sweep\n");
  snprintf(t, sizeof t, "0-%d", nshards - 1);
  put(&b, "#SBATCH --array=%s", t);
  if (sl->max_parallel > 0) {
    snprintf(t, sizeof t, "%%%d", sl->max_parallel);
    put(&b, "%s", t);
  }
  snprintf(t, sizeof t, "%d", sl->cpus_per_task > 0 ? sl->cpus_per_task : 1);
  put(&b, "\n#SBATCH --cpus-per-task=%s\n", t);
  if (sl->partition[0]) put(&b, "#SBATCH --partition=%s\n", sl->partition);
  if (sl->time_limit[0]) put(&b, "#SBATCH --time=%s\n", sl->time_limit);
  if (log_dir) {
    put(&b, "#SBATCH --output=%s", log_dir);
    put(&b, "%s", "/%A_%a.out\n");
  }
  for (int i = 0; i < sl->nextra; i++)
    put(&b, "#SBATCH %s\n", sl->extra[i]);
  put(&b, "%s", "exec");
  for (int i = 0; i < argc; i++)
    put_quoted(&b, argv[i]);
  snprintf(t, sizeof t, "%d", nshards);
  put(&b, " --shard \"$SLURM_ARRAY_TASK_ID/%s\"\n", t);
  if (b.full)
    return px_errorf(err, PX_EINPUT, "sweep_slurm_script: the script needs more than %zu bytes", n);
  return PX_OK;
}
