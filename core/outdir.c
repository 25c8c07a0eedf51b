/* Output folders: the checks before any work, the manifest, and the atomic swap.
 *
 * The contract (docs/hardening.md, "Outputs"): pitchx replaces only what it wrote. A folder it
 * writes carries PX_MANIFEST; an existing folder is replaced only when it is empty or holds
 * nothing but the entries its manifest lists. An output never is, holds or lies inside an
 * input. The new folder is built under a short temporary name in the nearest existing folder
 * and renamed into place; parents are made only then, and removed again when that fails.
 */
#define _GNU_SOURCE /* mkdtemp, realpath */
#include "core.h"
#include "core_internal.h"

#include <dirent.h>
#include <fcntl.h>
#include <errno.h>
#include <ftw.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

/* ---------------------------------------------------------------- names */

static char invocation[4096] = "pitchx";

void px_set_invocation(int argc, char **argv) {
  size_t used = (size_t)snprintf(invocation, sizeof invocation, "pitchx");
  for (int i = 1; i < argc && used + 2 < sizeof invocation; i++) {
    char esc[1024];
    px_escape(argv[i], esc, sizeof esc);
    used += (size_t)snprintf(invocation + used, sizeof invocation - used, " %s", esc);
  }
}

const char *px__invocation(void) {
  return invocation;
}

mode_t px__umask(void) {
  static int known;
  static mode_t mask;
  if (!known) {
    mask = umask(022);
    umask(mask);
    known = 1;
  }
  return mask;
}

static const char *base_of(const char *path) {
  const char *s = strrchr(path, '/');
  return s ? s + 1 : path;
}

/* "DIR/NAME" or "NAME" when DIR is "." */
static void in_dir(char *buf, size_t n, const char *dir, const char *name) {
  if (strcmp(dir, ".") == 0)
    snprintf(buf, n, "%s", name);
  else
    snprintf(buf, n, "%s%s%s", dir, dir[strlen(dir) - 1] == '/' ? "" : "/", name);
}

void px__tmp_name(const char *path, char *buf, size_t n) {
  char dir[4096], name[64];
  px__parent(path, dir, sizeof dir);
  snprintf(name, sizeof name, ".pxt-%ld-XXXXXX", (long)getpid());
  in_dir(buf, n, dir, name);
}

static int remove_entry(const char *path, const struct stat *st, int type, struct FTW *ftw) {
  (void)st;
  (void)ftw;
  return type == FTW_DP ? rmdir(path) : unlink(path);
}

int px__remove_tree(const char *path) {
  struct stat st;
  if (lstat(path, &st) != 0) return errno == ENOENT ? 0 : -1;
  if (!S_ISDIR(st.st_mode)) return unlink(path);
  return nftw(path, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
}

/* ---------------------------------------------------------------- stale temporaries */

/* the pid at s ("123-..." for our names, "123" at the end for the old ones), 0 when none */
static long stale_pid(const char *s, int ours) {
  char *end;
  long pid = strtol(s, &end, 10);
  if (end == s || pid <= 0 || (ours ? *end != '-' : *end != '\0')) return 0;
  return pid;
}

void px__clean_stale(const char *tmp_like, const char *target) {
  char dir[4096], base[4096];
  px__parent(tmp_like, dir, sizeof dir);
  snprintf(base, sizeof base, "%s", target ? target : "");
  size_t bl = strlen(base);
  while (bl > 1 && base[bl - 1] == '/')
    base[--bl] = '\0';
  const char *b = base_of(base);
  bl = strlen(b);
  DIR *dp = opendir(dir);
  if (!dp) return;
  struct dirent *de;
  while ((de = readdir(dp))) {
    const char *nm = de->d_name;
    long pid = 0;
    if (strncmp(nm, ".pxl-", 5) == 0) {
      px__clean_stale_lock(dirfd(dp), nm);
      continue;
    }
    if (strncmp(nm, ".pxt-", 5) == 0 || strncmp(nm, ".pxo-", 5) == 0)
      pid = stale_pid(nm + 5, 1);
    else if (bl && strncmp(nm, b, bl) == 0 &&
             (strncmp(nm + bl, ".tmp.", 5) == 0 || strncmp(nm + bl, ".old.", 5) == 0))
      pid = stale_pid(nm + bl + 5, 0);
    if (pid <= 0 || pid == (long)getpid()) continue;
    if (kill((pid_t)pid, 0) == 0 || errno != ESRCH) continue; /* alive, or not ours to ask */
    char full[8192];
    in_dir(full, sizeof full, dir, nm);
    px__remove_tree(full);
  }
  closedir(dp);
}

/* ---------------------------------------------------------------- the manifest */

typedef int (*walk_fn)(void *ctx, const char *rel, int is_dir);

/* calls fn for every entry under root (not the manifest at the top), depth first */
static int walk(const char *root, const char *rel, int depth, walk_fn fn, void *ctx) {
  char dir[8192];
  if (rel[0])
    snprintf(dir, sizeof dir, "%s/%s", root, rel);
  else
    snprintf(dir, sizeof dir, "%s", root);
  DIR *dp = opendir(dir);
  if (!dp) return -1;
  int rc = 0;
  struct dirent *de;
  while (!rc && (de = readdir(dp))) {
    const char *nm = de->d_name;
    if (!strcmp(nm, ".") || !strcmp(nm, "..") || (!rel[0] && !strcmp(nm, PX_MANIFEST))) continue;
    char r[4096], full[8400];
    snprintf(r, sizeof r, "%s%s%s", rel, rel[0] ? "/" : "", nm);
    snprintf(full, sizeof full, "%s/%s", dir, nm);
    struct stat st;
    int is_dir = lstat(full, &st) == 0 && S_ISDIR(st.st_mode);
    rc = fn(ctx, r, is_dir);
    if (!rc && is_dir && depth < 32) rc = walk(root, r, depth + 1, fn, ctx);
  }
  closedir(dp);
  return rc;
}

typedef struct listing {
  char **name;
  size_t n, cap;
  const char *manifest; /* check mode: "\nentry: a\nentry: b/\n..." */
  char stranger[4096];  /* the first entry not in it */
} listing;

static int collect(void *ctx, const char *rel, int is_dir) {
  listing *l = ctx;
  char name[4200];
  snprintf(name, sizeof name, "%s%s", rel, is_dir ? "/" : "");
  if (l->manifest) {
    char line[4300];
    snprintf(line, sizeof line, "\nentry: %s\n", name);
    if (strstr(l->manifest, line)) return 0;
    snprintf(l->stranger, sizeof l->stranger, "%s", name);
    return 1;
  }
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 32;
    char **nn = realloc(l->name, cap * sizeof *nn);
    if (!nn) return -1;
    l->name = nn;
    l->cap = cap;
  }
  if (!(l->name[l->n] = strdup(name))) return -1;
  l->n++;
  return 0;
}

static int by_name(const void *a, const void *b) {
  return strcmp(*(char *const *)a, *(char *const *)b);
}

/* PX_MANIFEST at the top of tmp: the command, the version and every entry, sorted */
static int write_manifest(const char *tmp, px_err *err) {
  listing l = {0};
  char path[4400];
  px_out o;
  int rc = PX_OK;
  if (walk(tmp, "", 0, collect, &l) != 0) {
    rc = px_errorf(err, PX_ERUN, "%s: cannot list the new output: %s", tmp, strerror(errno));
    goto cleanup;
  }
  qsort(l.name, l.n, sizeof *l.name, by_name);
  snprintf(path, sizeof path, "%s/%s", tmp, PX_MANIFEST);
  if ((rc = px_out_open(&o, path, err))) goto cleanup;
  fprintf(o.f,
          "# pitchx output manifest: pitchx wrote this folder and replaces it only while it\n"
          "# holds nothing but the entries below\ncommand: %s\nversion: pitchx %s\n",
          invocation, px_version());
  for (size_t i = 0; i < l.n; i++)
    fprintf(o.f, "entry: %s\n", l.name[i]);
  rc = px_out_commit(&o, err);
cleanup:
  for (size_t i = 0; i < l.n; i++)
    free(l.name[i]);
  free(l.name);
  return rc;
}

/* the manifest of dir as "\n" + its text, NULL when it has none; a link, FIFO or device in
   its place is no manifest (opened without following or blocking), and only its first MiB is
   read */
static char *read_manifest(const char *dir) {
  char path[4400];
  snprintf(path, sizeof path, "%s/%s", dir, PX_MANIFEST);
  int fd = open(path, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  struct stat st;
  if (fd < 0) return NULL;
  size_t cap = 1 << 20, n = 0;
  char *buf = fstat(fd, &st) == 0 && S_ISREG(st.st_mode) ? malloc(cap + 2) : NULL;
  while (buf && n < cap) {
    ssize_t k = read(fd, buf + 1 + n, cap - n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) break;
    n += (size_t)k;
  }
  close(fd);
  if (!buf) return NULL;
  buf[0] = '\n';
  buf[n + 1] = '\0';
  return buf;
}

int px__is_empty_dir(const char *path) {
  DIR *dp = opendir(path);
  if (!dp) return 0;
  struct dirent *de;
  int empty = 1;
  while (empty && (de = readdir(dp)))
    if (strcmp(de->d_name, ".") && strcmp(de->d_name, "..")) empty = 0;
  closedir(dp);
  return empty;
}

/* PX_OK when dir is empty or holds only what its manifest lists; else PX_EINPUT saying why */
int px__dir_is_ours(const char *dir, px_err *err) {
  if (px__is_empty_dir(dir)) return PX_OK;
  listing l = {0};
  char *m = read_manifest(dir);
  if (!m)
    return px_errorf(err, PX_EINPUT,
                     "output folder '%s' exists, is not empty and holds no %s, so pitchx did not "
                     "write it and will not replace it; accepted: a new or empty folder, or one "
                     "pitchx wrote (choose another --out, or move the folder away yourself)",
                     dir, PX_MANIFEST);
  if (strstr(m, "\ncommand: pitchx sweep") && strstr(m, "\nentry: cases/\n")) {
    free(m);
    return px_errorf(err, PX_EINPUT,
                     "output folder '%s' holds a sweep's results (its %s says 'pitchx sweep' "
                     "wrote it), which only 'pitchx sweep' writes into; accepted: a new or empty "
                     "folder, or one this command wrote (choose another --out, or remove the "
                     "sweep's folder yourself)",
                     dir, PX_MANIFEST);
  }
  l.manifest = m;
  int w = walk(dir, "", 0, collect, &l);
  free(m);
  if (w > 0)
    return px_errorf(err, PX_EINPUT,
                     "output folder '%s' holds '%s', which pitchx did not write (it is not in "
                     "%s); accepted: a folder with pitchx's files only (move '%s' away, or choose "
                     "another --out)",
                     dir, l.stranger, PX_MANIFEST, l.stranger);
  if (w < 0)
    return px_errorf(err, PX_EINPUT, "output folder '%s': cannot list it: %s", dir,
                     strerror(errno));
  return PX_OK;
}

int px_outdir_remove(const char *path, px_err *err) {
  struct stat st;
  if (lstat(path, &st) != 0 && errno == ENOENT) return PX_OK;
  int rc = px__dir_is_ours(path, err);
  if (rc) return rc;
  if (px__remove_tree(path) != 0)
    return px_errorf(err, PX_ERUN, "cannot remove '%s': %s", path, strerror(errno));
  return PX_OK;
}

/* ---------------------------------------------------------------- what a message shows */

/* the temporary folders of this process and their final paths, for px_outdir_unmask; kept
   after the commit or abort, since a message may be printed later */
#define NMAPS 8
static struct {
  char tmp[4200];
  char path[4096];
} maps[NMAPS];
static int nmaps;

static void remember(const char *tmp, const char *path) {
  int i = nmaps++ % NMAPS;
  snprintf(maps[i].tmp, sizeof maps[i].tmp, "%s", tmp);
  snprintf(maps[i].path, sizeof maps[i].path, "%s", path);
}

const char *px_outdir_unmask(const char *msg, char *buf, size_t n) {
  size_t o = 0;
  const char *p = msg ? msg : "";
  while (*p && o + 1 < n) {
    int hit = -1;
    for (int i = 0; i < NMAPS && i < nmaps && hit < 0; i++)
      if (maps[i].tmp[0] && !strncmp(p, maps[i].tmp, strlen(maps[i].tmp))) hit = i;
    if (hit < 0) {
      buf[o++] = *p++;
      continue;
    }
    o += (size_t)snprintf(buf + o, n - o, "%s", maps[hit].path);
    if (o >= n) o = n - 1;
    p += strlen(maps[hit].tmp);
  }
  buf[o] = '\0';
  return buf;
}

/* ---------------------------------------------------------------- begin, commit, abort */

static void sync_dir(const char *path) {
  int fd = open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    fsync(fd);
    close(fd);
  }
}

int px_outdir_begin(px_outdir *d, const char *path, px_err *err) {
  if (!d) return px_errorf(err, PX_ERUN, "px_outdir_begin: no handle");
  memset(d, 0, sizeof *d);
  if (!path || !path[0]) return px_errorf(err, PX_EINPUT, "output directory: empty path");
  size_t n = strlen(path);
  while (n > 1 && path[n - 1] == '/')
    n--; /* "out/" names the directory out */
  if (n >= sizeof d->path)
    return px_errorf(err, PX_EINPUT, "%.200s...: output path too long", path);
  memcpy(d->path, path, n);
  d->path[n] = '\0';
  char anc[4096];
  int rc = px_out_check(d->path, 1, NULL, 0, err);
  if (!rc) rc = px__nearest_folder(d->path, anc, sizeof anc, err);
  if (rc) return rc;
  char name[64];
  snprintf(name, sizeof name, ".pxt-%ld-XXXXXX", (long)getpid());
  in_dir(d->tmp, sizeof d->tmp, anc, name);
  px__clean_stale(d->tmp, d->path);
  sigset_t old;
  px__hold_signals(&old);
  int ok = mkdtemp(d->tmp) != NULL;
  int e = errno;
  if (ok) {
    px_signals_register_tmp(d->tmp);
    chmod(d->tmp, 0777 & ~px__umask());
  }
  px__release_signals(&old);
  if (!ok) {
    d->tmp[0] = '\0';
    return px_errorf(err, PX_ERUN, "%s: cannot create a temporary folder in '%s': %s", d->path, anc,
                     strerror(e));
  }
  remember(d->tmp, d->path);
  return PX_OK;
}

/* rmdir of the parents of path up to and including made (the topmost one a commit created) */
static void unmake_parents(const char *path, const char *made) {
  char q[4096];
  px__parent(path, q, sizeof q);
  for (int i = 0; i < 256 && made[0]; i++) {
    rmdir(q);
    if (!strcmp(q, made) || !strcmp(q, ".") || !strcmp(q, "/")) break;
    char up[4096];
    px__parent(q, up, sizeof up);
    snprintf(q, sizeof q, "%s", up);
  }
}

/* moves an old DIR (pitchx's own, checked again) aside to .pxo-PID-XXXXXX beside it */
static int move_old_aside(const px_outdir *d, char *old, size_t n, px_err *err) {
  struct stat st;
  if (lstat(d->path, &st) != 0) return PX_OK;
  if (!S_ISDIR(st.st_mode))
    return px_errorf(err, PX_EINPUT, "%s: exists and is not a folder; it was not replaced",
                     d->path);
  px_err why = {0};
  if (px__dir_is_ours(d->path, &why))
    return px_errorf(err, PX_EINPUT,
                     "%s (seen when the new output was complete; it was not "
                     "written)",
                     why.msg);
  char par[4096], name[64];
  px__parent(d->path, par, sizeof par);
  snprintf(name, sizeof name, ".pxo-%ld-XXXXXX", (long)getpid());
  in_dir(old, n, par, name);
  if (!mkdtemp(old) || rename(d->path, old) != 0) {
    int e = errno;
    rmdir(old);
    old[0] = '\0';
    return px_errorf(err, PX_ERUN, "%s: cannot move the old directory aside: %s", d->path,
                     strerror(e));
  }
  return PX_OK;
}

/* a DIR.error of an earlier failure, pitchx's own, is stale once DIR is complete */
static void remove_stale_error(const char *path) {
  size_t n = strlen(path);
  char e[4200];
  if (n > 6 && !strcmp(path + n - 6, ".error")) return;
  snprintf(e, sizeof e, "%s.error", path);
  char *m = read_manifest(e);
  px_err ignore;
  if (m && !px__dir_is_ours(e, &ignore)) px__remove_tree(e);
  free(m);
}

int px_outdir_commit(px_outdir *d, px_err *err) {
  if (!d || !d->tmp[0]) return px_errorf(err, PX_ERUN, "px_outdir_commit: nothing begun");
  char old[4200] = "", made[4096] = "";
  int rc = write_manifest(d->tmp, err);
  if (rc) {
    px_outdir_abort(d);
    return rc;
  }
  sync_dir(d->tmp);
  /* no interrupt between moving the old directory aside and removing it */
  sigset_t mask;
  px__hold_signals(&mask);
  rc = move_old_aside(d, old, sizeof old, err);
  if (!rc && !old[0]) rc = px__mkdir_parents(d->path, made, sizeof made, err);
  if (!rc && rename(d->tmp, d->path) != 0) {
    int e = errno;
    if (old[0]) rename(old, d->path);
    old[0] = '\0';
    rc = px_errorf(err, PX_ERUN, "%s: cannot rename the new directory into place: %s", d->path,
                   strerror(e));
  }
  if (rc) {
    unmake_parents(d->path, made);
    px_outdir_abort(d);
    px__release_signals(&mask);
    return rc;
  }
  px_signals_unregister_tmp(d->tmp);
  d->tmp[0] = '\0';
  if (old[0] && px__remove_tree(old) != 0)
    rc = px_errorf(err, PX_ERUN,
                   "%s: new directory in place, but the old one (%s) could not be removed: %s",
                   d->path, old, strerror(errno));
  remove_stale_error(d->path);
  px__release_signals(&mask);
  return rc;
}

void px_outdir_abort(px_outdir *d) {
  if (!d || !d->tmp[0]) return;
  px__remove_tree(d->tmp);
  px_signals_unregister_tmp(d->tmp);
  d->tmp[0] = '\0';
}
