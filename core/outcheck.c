/* What can be known about an output path before any work: px_out_check, and where the report
 * of a failed run goes (px_outdir_failure_path). Every refusal is a usage error (PX_EINPUT)
 * that names the path and says how to proceed. */
#define _GNU_SOURCE /* realpath */
#include "core.h"
#include "core_internal.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

int px__nearest_folder(const char *path, char *anc, size_t n, px_err *err) {
  char q[4096];
  px__parent(path, q, sizeof q);
  for (int i = 0; i < 4096; i++) {
    struct stat st;
    if (stat(q, &st) == 0) {
      if (S_ISDIR(st.st_mode)) {
        snprintf(anc, n, "%s", q);
        return PX_OK;
      }
      return px_errorf(err, PX_EINPUT,
                       "output path '%s': '%s' exists and is not a folder; accepted: a path "
                       "whose parents are folders",
                       path, q);
    }
    if (errno != ENOENT && errno != ENOTDIR)
      return px_errorf(err, PX_EINPUT, "output path '%s': cannot look at '%s': %s", path, q,
                       strerror(errno));
    if (!strcmp(q, ".") || !strcmp(q, "/")) break;
    char up[4096];
    px__parent(q, up, sizeof up);
    snprintf(q, sizeof q, "%s", up);
  }
  return px_errorf(err, PX_EINPUT, "output path '%s': no existing folder above it", path);
}

/* a is b, or lies under b */
static int within(const char *a, const char *b) {
  size_t n = strlen(b);
  if (strncmp(a, b, n) != 0) return 0;
  return a[n] == '\0' || a[n] == '/' || (n == 1 && b[0] == '/');
}

/* the part of path below anc, and a refusal of "." or ".." in it */
static int new_part(const char *path, const char *anc, const char **rest, px_err *err) {
  const char *r = path;
  if (strcmp(anc, ".") != 0 || strncmp(path, "./", 2) == 0) r = path + strlen(anc);
  while (*r == '/')
    r++;
  *rest = r;
  for (const char *c = r; *c;) {
    size_t len = strcspn(c, "/");
    if ((len == 1 && c[0] == '.') || (len == 2 && c[0] == '.' && c[1] == '.'))
      return px_errorf(err, PX_EINPUT,
                       "output path '%s': '.' or '..' in the part still to be created; "
                       "accepted: a plain path (for example 'out/run')",
                       path);
    c += len;
    while (*c == '/')
      c++;
  }
  return PX_OK;
}

/* every component of p within the file system's name limit (pathconf of the nearest folder,
 * NAME_MAX when it does not say), the last, when it is an existing folder (whose failure
 * report goes beside it, px_outdir_failure_path), with room for ".error": a longer name was
 * refused by rename only after the work */
static int names_fit(const char *path, const char *p, const char *anc, int beside, px_err *err) {
  long lim = pathconf(anc, _PC_NAME_MAX);
  if (lim <= 0) lim = NAME_MAX;
  for (const char *c = p; *c;) {
    size_t len = strcspn(c, "/");
    int last = c[len] == '\0';
    size_t room = last && beside ? strlen(".error") : 0;
    if (len > (size_t)lim - room)
      return px_errorf(err, PX_EINPUT,
                       "output path '%.200s...': the component '%.40s...' is %zu bytes; "
                       "accepted: components of at most %ld bytes (this file system's name "
                       "limit)%s",
                       path, c, len, lim,
                       room ? ", less 6 for the existing folder's failure report '.error'" : "");
    c += len;
    while (*c == '/')
      c++;
  }
  return PX_OK;
}

const char *px_kind_name(mode_t mode) {
  return S_ISREG(mode)    ? "a file"
         : S_ISDIR(mode)  ? "a folder"
         : S_ISFIFO(mode) ? "a FIFO (named pipe)"
         : S_ISLNK(mode)  ? "a symbolic link"
         : S_ISSOCK(mode) ? "a socket"
         : S_ISCHR(mode)  ? "a character device"
         : S_ISBLK(mode)  ? "a block device"
                          : "not a file or a folder";
}

int px_out_names_fit(const char *path, px_err *err) {
  char p[4096], anc[4096];
  if (snprintf(p, sizeof p, "%s", path) >= (int)sizeof p)
    return px_errorf(err, PX_EINPUT, "output path '%.200s...' is longer than %zu bytes", path,
                     sizeof p - 1);
  int rc = px__nearest_folder(p, anc, sizeof anc, err);
  return rc ? rc : names_fit(path, p, anc, 0, err);
}

/* the folder that receives the output can take new entries */
/* access(W_OK) says yes for root on /sys and alike, where mkdir still fails: create (and
 * remove) a temporary folder in anc, named as px_outdir's are (so a stale one is cleaned),
 * with signals held in between, and give anc back its times (a refused command leaves the
 * tree as it was, its folders' times included). 0, or -1 with errno set. */
static int probe(const char *anc) {
  char q[4200];
  snprintf(q, sizeof q, "%s%s.pxt-%ld-XXXXXX", anc, anc[strlen(anc) - 1] == '/' ? "" : "/",
           (long)getpid());
  struct stat st;
  int timed = stat(anc, &st) == 0;
  sigset_t old;
  px__hold_signals(&old);
  int ok = mkdtemp(q) != NULL, e = errno;
  if (ok && rmdir(q) == 0 && timed) {
    struct timespec ts[2] = {st.st_atim, st.st_mtim};
    utimensat(AT_FDCWD, anc, ts, 0);
  }
  px__release_signals(&old);
  errno = e;
  return ok ? 0 : -1;
}

static int writable(const char *path, const char *anc, px_err *err) {
  struct statvfs v;
  if (statvfs(anc, &v) == 0 && (v.f_flag & ST_RDONLY))
    return px_errorf(err, PX_EINPUT,
                     "output path '%s': '%s' is on a read-only file system; accepted: a path "
                     "on a writable file system",
                     path, anc);
  if (access(anc, W_OK | X_OK) != 0 || probe(anc) != 0)
    return px_errorf(err, PX_EINPUT,
                     "output path '%s': cannot create entries in '%s': %s; accepted: a folder "
                     "you may write",
                     path, anc, strerror(errno));
  return PX_OK;
}

/* the output against every input, by their canonical paths */
static int apart(const char *path, const char *anc, const char *rest, int exists,
                 const char *const *inputs, int ninputs, px_err *err) {
  char out[PATH_MAX + 4096], a[PATH_MAX], in[PATH_MAX];
  if (exists && realpath(path, a))
    snprintf(out, sizeof out, "%s", a);
  else if (realpath(anc, a))
    snprintf(out, sizeof out, "%s%s%s", a, strcmp(a, "/") ? "/" : "", rest);
  else
    return PX_OK;
  for (int i = 0; i < ninputs; i++) {
    if (!inputs[i] || !inputs[i][0] || !realpath(inputs[i], in)) continue;
    const char *how = !strcmp(in, out)  ? "is"
                      : within(in, out) ? "contains"
                      : within(out, in) ? "lies inside"
                                        : NULL;
    if (how)
      return px_errorf(err, PX_EINPUT,
                       "output path '%s' %s the input '%s', which the output would replace; "
                       "accepted: an output that neither is, holds nor lies inside an input",
                       path, how, inputs[i]);
  }
  return PX_OK;
}

int px_out_check(const char *path, int is_dir, const char *const *inputs, int ninputs,
                 px_err *err) {
  if (!path || !path[0]) return px_errorf(err, PX_EINPUT, "output path: empty; accepted: a path");
  char p[4096];
  if (snprintf(p, sizeof p, "%s", path) >= (int)sizeof p)
    return px_errorf(err, PX_EINPUT,
                     "output path '%.200s...' is too long; accepted: at most %zu "
                     "bytes",
                     path, sizeof p - 1);
  size_t n = strlen(p);
  while (n > 1 && p[n - 1] == '/')
    p[--n] = '\0';
  const char *b = strrchr(p, '/') ? strrchr(p, '/') + 1 : p;
  if (!strcmp(b, ".") || !strcmp(b, "..") || !strcmp(p, "/"))
    return px_errorf(err, PX_EINPUT,
                     "output path '%s' does not name a new entry; accepted: a path that ends in "
                     "the output's own name (for example 'o', not 'o/.')",
                     path);
  struct stat st;
  int exists = stat(p, &st) == 0, rc;
  if (exists && is_dir && !S_ISDIR(st.st_mode))
    return px_errorf(err, PX_EINPUT,
                     "output path '%s' is %s; accepted: a folder (new, "
                     "empty, or one pitchx wrote)",
                     path, px_kind_name(st.st_mode));
  struct stat ls;
  if (exists && is_dir && lstat(p, &ls) == 0 && S_ISLNK(ls.st_mode))
    return px_errorf(err, PX_EINPUT,
                     "output path '%s' is a symbolic link; pitchx swaps a whole new folder in by "
                     "renaming it, which would replace the link, not the folder it names; "
                     "accepted: the folder's own path, or a new name",
                     path);
  if (exists && !is_dir && S_ISDIR(st.st_mode))
    return px_errorf(err, PX_EINPUT, "output path '%s' is a folder; accepted: a file path", path);
  char anc[4096];
  const char *rest;
  if ((rc = px__nearest_folder(p, anc, sizeof anc, err))) return rc;
  if ((rc = new_part(p, anc, &rest, err))) return rc;
  if ((rc = names_fit(path, p, anc, exists && is_dir, err))) return rc;
  if ((rc = apart(p, anc, rest, exists, inputs, ninputs, err))) return rc;
  if (exists && is_dir && (rc = px__dir_is_ours(p, err))) return rc;
  int in_place = exists && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode); /* a device, a FIFO */
  return in_place ? PX_OK : writable(path, anc, err);
}

int px_outdir_failure_path(const char *path, char *buf, size_t n, px_err *err) {
  struct stat st;
  int keep = stat(path, &st) == 0 && S_ISDIR(st.st_mode) && !px__is_empty_dir(path);
  size_t len = strlen(path);
  while (len > 1 && path[len - 1] == '/')
    len--;
  if ((size_t)snprintf(buf, n, "%.*s%s", (int)len, path, keep ? ".error" : "") >= n)
    return px_errorf(err, PX_EINPUT, "output path '%.200s...' is too long", path);
  return PX_OK;
}
