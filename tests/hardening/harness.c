/* tests/hardening: running the built pitchx binary, and looking at what it left on disk. */
#define _GNU_SOURCE /* wait4 */
#include "harness.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <grp.h>
#include <ftw.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---------------------------------------------------------------- scratch */

static char scratch[4096];

static void scratch_remove(void) {
  if (scratch[0]) hx_remove_tree(scratch);
}

const char *hx_scratch(void) {
  if (!scratch[0]) {
    const char *base = getenv("TMPDIR");
    snprintf(scratch, sizeof scratch, "%s/pitchx-hx-XXXXXX", base && base[0] ? base : "/tmp");
    if (!mkdtemp(scratch)) {
      perror("mkdtemp");
      abort();
    }
    atexit(scratch_remove);
  }
  return scratch;
}

/* ---------------------------------------------------------------- arguments */

void hx_arg(hx_proc *p, const char *a) {
  size_t n = strlen(a) + 1;
  if (p->nargs == 0) p->nargs = 1;
  if (p->used + n > sizeof p->store || p->nargs >= 63) abort();
  memcpy(p->store + p->used, a, n);
  p->argv[p->nargs++] = p->store + p->used;
  p->argv[p->nargs] = NULL;
  p->used += n;
}

int hx_args(hx_proc *p, const char *args, const char *dir) {
  const char *s = args;
  int k = 0;
  while (*s) {
    while (*s == ' ')
      s++;
    if (!*s) break;
    const char *e = strchr(s, ' ');
    size_t len = e ? (size_t)(e - s) : strlen(s);
    char tok[4096], out[8192];
    snprintf(tok, sizeof tok, "%.*s", (int)len, s);
    /* substitute {T} */
    out[0] = '\0';
    for (const char *q = tok; *q;) {
      if (strncmp(q, "{T}", 3) == 0) {
        strncat(out, dir ? dir : "", sizeof out - strlen(out) - 1);
        q += 3;
      } else {
        size_t m = strlen(out);
        if (m + 1 < sizeof out) {
          out[m] = *q;
          out[m + 1] = '\0';
        }
        q++;
      }
    }
    hx_arg(p, out);
    k++;
    s += len;
  }
  return k;
}

/* ---------------------------------------------------------------- running */

int hx_start(hx_proc *p) {
  const char *sd = hx_scratch();
  static int serial;
  serial++;
  snprintf(p->outp, sizeof p->outp, "%s/stdout.%d", sd, serial);
  snprintf(p->errp, sizeof p->errp, "%s/stderr.%d", sd, serial);
  if (p->nargs == 0) p->nargs = 1;
  p->argv[0] = PITCHX_EXE;
  p->argv[p->nargs] = NULL;
  p->out[0] = p->err[0] = '\0';
  p->timed_out = p->exited = p->signaled = 0;
  p->t0 = now();
  fflush(NULL);
  p->pid = fork();
  if (p->pid < 0) return -1;
  if (p->pid == 0) {
    /* the child starts as from a shell: default dispositions, nothing blocked */
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, NULL);
    signal(SIGINT, p->ignore_sigint ? SIG_IGN : SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGHUP, SIG_DFL);
    signal(SIGPIPE, SIG_DFL);
    if (p->fsize_limit > 0) {
      struct rlimit rl = {(rlim_t)p->fsize_limit, (rlim_t)p->fsize_limit};
      if (setrlimit(RLIMIT_FSIZE, &rl) != 0) _exit(97);
      signal(SIGXFSZ, SIG_IGN); /* stays ignored across exec: write fails with EFBIG */
    }
    const char *op = p->stdout_path ? p->stdout_path : p->outp;
    int fo = open(op, O_WRONLY | O_CREAT | O_TRUNC, 0666);
    int fe = open(p->errp, O_WRONLY | O_CREAT | O_TRUNC, 0666);
    int fi = open("/dev/null", O_RDONLY);
    if (fo < 0 || fe < 0 || fi < 0) _exit(99);
    dup2(fi, 0);
    dup2(fo, 1);
    dup2(fe, 2);
    if (p->cwd && chdir(p->cwd) != 0) _exit(96);
    if (p->as_nobody) { /* the binary held by a path handle: its folders may be root's 0700 */
      int fx = open(PITCHX_EXE, O_PATH | O_CLOEXEC);
      if (fx < 0 || setgroups(0, NULL) != 0 || setgid(65534) != 0 || setuid(65534) != 0) _exit(95);
      fexecve(fx, (char *const *)p->argv, environ);
      _exit(98);
    }
    execv(PITCHX_EXE, (char *const *)p->argv);
    _exit(98);
  }
  return 0;
}

extern char **environ;

static void slurp_into(const char *path, char *buf, size_t n) {
  buf[0] = '\0';
  FILE *f = fopen(path, "rb");
  if (!f) return;
  size_t k = fread(buf, 1, n - 1, f);
  buf[k] = '\0';
  fclose(f);
}

static void finish(hx_proc *p) {
  p->wall_s = now() - p->t0;
  p->exited = WIFEXITED(p->status);
  p->code = p->exited ? WEXITSTATUS(p->status) : -1;
  p->signaled = WIFSIGNALED(p->status);
  p->sig = p->signaled ? WTERMSIG(p->status) : 0;
  if (!p->stdout_path) slurp_into(p->outp, p->out, sizeof p->out);
  slurp_into(p->errp, p->err, sizeof p->err);
  unlink(p->outp);
  unlink(p->errp);
}

int hx_poll(hx_proc *p) {
  pid_t r = wait4(p->pid, &p->status, WNOHANG, &p->ru);
  if (r == p->pid) {
    finish(p);
    return 1;
  }
  if (r < 0 && errno != EINTR) {
    p->status = 0;
    finish(p);
    return 1;
  }
  double lim = p->timeout_s > 0 ? p->timeout_s : 120;
  if (now() - p->t0 > lim) {
    kill(p->pid, SIGKILL);
    p->timed_out = 1;
    while (wait4(p->pid, &p->status, 0, &p->ru) < 0 && errno == EINTR) {
    }
    finish(p);
    return 1;
  }
  return 0;
}

int hx_wait(hx_proc *p) {
  while (!hx_poll(p)) {
    struct timespec ts = {0, 2000000};
    nanosleep(&ts, NULL);
  }
  return 0;
}

int hx_run(hx_proc *p) {
  if (hx_start(p) != 0) return -1;
  return hx_wait(p);
}

hx_proc *hx_run_in(const char *args, const char *dir, double timeout_s) {
  static hx_proc p;
  memset(&p, 0, sizeof p);
  hx_args(&p, args, dir);
  p.cwd = dir;
  p.timeout_s = timeout_s;
  hx_run(&p);
  return &p;
}

/* ---------------------------------------------------------------- processes */

typedef struct kid {
  pid_t pid;
  unsigned long long start; /* field 22, clock ticks since boot */
} kid;

/* ppid and start time from /proc/PID/stat; 0, or -1 when it cannot be read */
static int read_stat(const char *pid, pid_t *ppid, unsigned long long *start) {
  char path[300], buf[1024];
  snprintf(path, sizeof path, "/proc/%s/stat", pid);
  int fd = open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return -1;
  ssize_t n = read(fd, buf, sizeof buf - 1);
  close(fd);
  if (n <= 0) return -1;
  buf[n] = '\0';
  char *s = strrchr(buf, ')'); /* the command name may hold spaces and parentheses */
  long pp = 0;
  /* after ") ": state (3), ppid (4), then fields 5..21, start time (22) */
  if (!s || sscanf(s + 1,
                   " %*c %ld %*s %*s %*s %*s %*s %*s %*s %*s %*s %*s %*s %*s %*s %*s %*s "
                   "%*s %*s %llu",
                   &pp, start) != 2)
    return -1;
  *ppid = (pid_t)pp;
  return 0;
}

static int kid_older(const void *a, const void *b) {
  const kid *x = a, *y = b;
  if (x->start != y->start) return x->start < y->start ? -1 : 1;
  return (x->pid > y->pid) - (x->pid < y->pid);
}

int hx_children(pid_t pid, pid_t *out, int max) {
  kid k[64];
  int n = 0;
  DIR *d = opendir("/proc");
  if (!d) return 0;
  struct dirent *e;
  while ((e = readdir(d)) && n < 64) {
    if (e->d_name[0] < '1' || e->d_name[0] > '9') continue;
    pid_t pp;
    unsigned long long st;
    if (read_stat(e->d_name, &pp, &st) == 0 && pp == pid)
      k[n++] = (kid){(pid_t)atol(e->d_name), st};
  }
  closedir(d);
  qsort(k, (size_t)n, sizeof *k, kid_older);
  for (int i = 0; i < n && i < max; i++)
    out[i] = k[i].pid;
  return n < max ? n : max;
}

int hx_catches_interrupts(pid_t pid) {
  char path[64];
  snprintf(path, sizeof path, "/proc/%ld/status", (long)pid);
  FILE *f = fopen(path, "r");
  if (!f) return 0;
  char line[256];
  unsigned long long mask = 0;
  int found = 0;
  while (!found && fgets(line, sizeof line, f))
    found = sscanf(line, "SigCgt: %llx", &mask) == 1;
  fclose(f);
  unsigned long long want =
      (1ULL << (SIGINT - 1)) | (1ULL << (SIGTERM - 1)) | (1ULL << (SIGHUP - 1));
  return found && (mask & want) == want;
}

int hx_wait_handlers(hx_proc *p) {
  while (!hx_poll(p)) {
    if (hx_catches_interrupts(p->pid)) return 1;
    struct timespec ts = {0, 200000};
    nanosleep(&ts, NULL);
  }
  return 0;
}

/* ---------------------------------------------------------------- stderr */

int hx_error_lines(const hx_proc *p, char *last, size_t n) {
  static const char note[] = "pitchx: note: ", warning[] = "pitchx: warning: ";
  int count = 0, note_after = 0;
  if (n) last[0] = '\0';
  for (const char *s = p->err; *s;) {
    const char *e = strchr(s, '\n');
    size_t len = e ? (size_t)(e - s) : strlen(s);
    if (strncmp(s, note, sizeof note - 1) == 0 || strncmp(s, warning, sizeof warning - 1) == 0) {
      if (count) note_after = 1;
    } else {
      count++;
      if (n) snprintf(last, n, "%.*s", (int)len, s);
    }
    s += len + (e ? 1 : 0);
  }
  return note_after ? -1 : count;
}

/* ---------------------------------------------------------------- the tree */

typedef struct lines {
  char *buf;
  size_t len, cap;
  size_t root_len;
} lines;
static lines walk;

static int add_entry(const char *path, const struct stat *st, int type, struct FTW *ftw) {
  (void)type;
  (void)ftw;
  char line[4400];
  const char *rel = path + walk.root_len;
  char t = S_ISDIR(st->st_mode)   ? 'd'
           : S_ISREG(st->st_mode) ? 'f'
           : S_ISLNK(st->st_mode) ? 'l'
                                  : 'o';
  long long ns = (long long)st->st_mtim.tv_sec * 1000000000LL + st->st_mtim.tv_nsec;
  int k = snprintf(line, sizeof line, "%s %c %lld %lld\n", rel[0] ? rel : ".", t,
                   (long long)st->st_size, ns);
  if (k < 0) return 0;
  if (walk.len + (size_t)k + 1 > walk.cap) {
    walk.cap = 2 * walk.cap + (size_t)k + 4096;
    walk.buf = realloc(walk.buf, walk.cap);
    if (!walk.buf) abort();
  }
  memcpy(walk.buf + walk.len, line, (size_t)k + 1);
  walk.len += (size_t)k;
  return 0;
}

static int cmp_str(const void *a, const void *b) {
  return strcmp(*(const char *const *)a, *(const char *const *)b);
}

char *hx_snapshot(const char *dir) {
  walk.cap = 4096;
  walk.buf = malloc(walk.cap);
  if (!walk.buf) abort();
  walk.buf[0] = '\0';
  walk.len = 0;
  walk.root_len = strlen(dir);
  nftw(dir, add_entry, 16, FTW_PHYS);
  /* sort the lines */
  size_t nl = 0;
  for (size_t i = 0; i < walk.len; i++)
    nl += walk.buf[i] == '\n';
  char **v = calloc(nl + 1, sizeof *v);
  char *copy = strdup(walk.buf);
  size_t k = 0;
  for (char *s = strtok(copy, "\n"); s && k < nl; s = strtok(NULL, "\n"))
    v[k++] = s;
  qsort(v, k, sizeof *v, cmp_str);
  char *out = malloc(walk.len + 2);
  out[0] = '\0';
  size_t at = 0;
  for (size_t i = 0; i < k; i++) {
    size_t m = strlen(v[i]);
    memcpy(out + at, v[i], m);
    out[at + m] = '\n';
    at += m + 1;
  }
  out[at] = '\0';
  free(v);
  free(copy);
  free(walk.buf);
  walk.buf = NULL;
  return out;
}

static int has_line(const char *text, const char *line, size_t len) {
  for (const char *s = text; *s;) {
    const char *e = strchr(s, '\n');
    size_t l = e ? (size_t)(e - s) : strlen(s);
    if (l == len && memcmp(s, line, len) == 0) return 1;
    s += l + (e ? 1 : 0);
  }
  return 0;
}

static int diff_one(const char *a, const char *b, const char *sign) {
  int n = 0;
  for (const char *s = a; *s;) {
    const char *e = strchr(s, '\n');
    size_t l = e ? (size_t)(e - s) : strlen(s);
    if (!has_line(b, s, l)) {
      printf("    %s %.*s\n", sign, (int)l, s);
      n++;
    }
    s += l + (e ? 1 : 0);
  }
  return n;
}

int hx_snapshot_diff(const char *before, const char *after) {
  return diff_one(before, after, "-") + diff_one(after, before, "+");
}

static char *left_buf;
static size_t left_n, left_len;
static int left_count;

static int add_leftover(const char *path, const struct stat *st, int type, struct FTW *ftw) {
  (void)st;
  (void)type;
  const char *base = path + ftw->base;
  if (strstr(base, ".tmp.") || strstr(base, ".old.") || !strncmp(base, ".pxt-", 5) ||
      !strncmp(base, ".pxo-", 5)) {
    left_count++;
    int k = snprintf(left_buf + left_len, left_n - left_len, "%s\n", path);
    if (k > 0 && (size_t)k < left_n - left_len) left_len += (size_t)k;
  }
  return 0;
}

int hx_leftovers(const char *dir, char *buf, size_t n) {
  left_buf = buf;
  left_n = n;
  left_len = 0;
  left_count = 0;
  if (n) buf[0] = '\0';
  nftw(dir, add_leftover, 16, FTW_PHYS);
  return left_count;
}

/* ---------------------------------------------------------------- files */

static int rm_entry(const char *path, const struct stat *st, int type, struct FTW *ftw) {
  (void)st;
  (void)ftw;
  if (type == FTW_DP)
    rmdir(path);
  else
    unlink(path);
  return 0;
}

void hx_remove_tree(const char *path) {
  nftw(path, rm_entry, 16, FTW_DEPTH | FTW_PHYS);
}

int hx_write(const char *path, const void *data, size_t len) {
  FILE *f = fopen(path, "wb");
  if (!f) return -1;
  size_t k = len ? fwrite(data, 1, len, f) : 0;
  int rc = fclose(f);
  return k == len && rc == 0 ? 0 : -1;
}

int hx_write_str(const char *path, const char *text) {
  return hx_write(path, text, strlen(text));
}

int hx_exists(const char *path) {
  struct stat st;
  return lstat(path, &st) == 0;
}

char *hx_slurp(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = 65536, n = 0;
  char *b = malloc(cap + 1);
  size_t k;
  while (b && (k = fread(b + n, 1, cap - n, f)) > 0) {
    n += k;
    if (n == cap) {
      cap *= 2;
      char *nb = realloc(b, cap + 1);
      if (!nb) {
        free(b);
        b = NULL;
      } else {
        b = nb;
      }
    }
  }
  fclose(f);
  if (!b) return NULL;
  b[n] = '\0';
  if (len) *len = n;
  return b;
}

int hx_find_tmp(const char *dir, pid_t pid, char *out, size_t n) {
  char prefix[64];
  snprintf(prefix, sizeof prefix, ".pxt-%ld-", (long)pid);
  DIR *d = opendir(dir);
  if (!d) return 0;
  struct dirent *e;
  int found = 0;
  while (!found && (e = readdir(d)))
    if (!strncmp(e->d_name, prefix, strlen(prefix))) {
      snprintf(out, n, "%s/%s", dir, e->d_name);
      found = 1;
    }
  closedir(d);
  return found;
}

/* the registered models as `pitchx --help` lists them on its simulate line ("run one model (a,
 * b or c) ..."): the expected set of a run, read from the binary's usage text, not from the
 * report or guard code under test */
int hx_models(char names[][32], int max) {
  static hx_proc p; /* its own: a caller may still hold hx_run_in's result */
  memset(&p, 0, sizeof p);
  hx_args(&p, "--help", NULL);
  p.timeout_s = 30;
  hx_run(&p);
  const char *s = strstr(p.out, "run one model (");
  if (!s) return 0;
  s += strlen("run one model (");
  int n = 0;
  while (*s && *s != ')' && n < max) {
    size_t k = strcspn(s, ",) ");
    if (k > 0 && k < 32 && strncmp(s, "or", k) != 0) {
      memcpy(names[n], s, k);
      names[n++][k] = '\0';
    }
    s += k;
    while (*s == ',' || *s == ' ')
      s++;
  }
  return n;
}
