/* What a sweep's results folder may hold, checked before any work (docs/hardening.md, "Output
 * folders of sweep and ride"): every entry pitchx reads, writes, renames or removes there is
 * its own kind, looked at without following a link (lstat, fstatat AT_SYMLINK_NOFOLLOW), so
 * that a link put in the place of cases/, runs/ or a case file never leads a write, a rename
 * or a removal outside the folder, and a FIFO or device never blocks a read. */
#define _GNU_SOURCE
#include "exec_internal.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *kind(mode_t m) {
  return S_ISLNK(m)                 ? "a symbolic link"
         : S_ISFIFO(m)              ? "a FIFO"
         : S_ISCHR(m) || S_ISBLK(m) ? "a device"
         : S_ISSOCK(m)              ? "a socket"
         : S_ISDIR(m)               ? "a folder"
                                    : "a file";
}

static int refuse(const char *dir, const char *path, mode_t m, int want_dir, px_err *err) {
  return px_errorf(err, PX_EINPUT,
                   "output folder '%s': '%s' is %s where pitchx keeps its own %s; pitchx "
                   "follows no link and opens no FIFO or device inside its output folder; "
                   "accepted: %s or nothing there (remove '%s' yourself, or choose another --out)",
                   dir, path, kind(m), want_dir ? "folder" : "file",
                   want_dir ? "a folder" : "a regular file", path);
}

/* rel under dir: absent, or the kind wanted (a regular file of at most max bytes, max 0: any) */
static int entry_ok(int at, const char *dir, const char *shown, const char *rel, int want_dir,
                    long max, px_err *err) {
  struct stat st;
  if (fstatat(at, rel, &st, AT_SYMLINK_NOFOLLOW) != 0)
    return errno == ENOENT
               ? PX_OK
               : px_errorf(err, PX_EINPUT, "output folder '%s': cannot look at '%s': %s", dir,
                           shown, strerror(errno));
  if (want_dir ? !S_ISDIR(st.st_mode) : !S_ISREG(st.st_mode))
    return refuse(dir, shown, st.st_mode, want_dir, err);
  /* a file pitchx writes in place (not by a rename) must not be a second name (a hard link)
     of a file outside: the worst margin and the lock */
  size_t nr = strlen(rel), nw = strlen(".worst-margin");
  int in_place =
      (nr >= nw && !strcmp(rel + nr - nw, ".worst-margin")) || !strcmp(rel, SWEEP_LOCK_FILE);
  if (!want_dir && in_place && st.st_nlink != 1)
    return px_errorf(err, PX_EINPUT,
                     "output folder '%s': '%s' has %ld names (hard links): pitchx writes it in "
                     "place and would change the other names' file too; accepted: a file of "
                     "one name or nothing there (remove '%s' yourself, or choose another --out)",
                     dir, shown, (long)st.st_nlink, shown);
  if (!want_dir && max > 0 && st.st_size > max)
    return px_errorf(err, PX_EINPUT,
                     "output folder '%s': '%s' holds %lld bytes, more than any case file pitchx "
                     "writes; accepted: at most %ld bytes (remove it yourself, or choose another "
                     "--out)",
                     dir, shown, (long long)st.st_size, max);
  return PX_OK;
}

static int digits(const char *s, const char *tail) {
  size_t n = strspn(s, "0123456789");
  return n > 0 && strcmp(s + n, tail) == 0;
}

/* every entry of sub/ whose name pitchx uses: case files, the worst margin, run folders */
static int sub_ok(int top, const char *dir, const char *sub, px_err *err) {
  int fd = openat(top, sub, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return PX_OK; /* absent: entry_ok has said what it is otherwise */
  DIR *d = fdopendir(fd);
  if (!d) {
    close(fd);
    return PX_OK;
  }
  int rc = PX_OK;
  char shown[8400];
  for (struct dirent *e; !rc && (e = readdir(d));) {
    const char *nm = e->d_name;
    int isrun = !strcmp(sub, "runs") && digits(nm, "");
    int iscase = !strcmp(sub, "cases") && (digits(nm, ".json") || !strcmp(nm, ".worst-margin"));
    if (!isrun && !iscase) continue;
    snprintf(shown, sizeof shown, "%s/%s/%s", dir, sub, nm);
    rc = entry_ok(dirfd(d), dir, shown, nm, isrun, SWEEP_CASE_FILE_MAX, err);
    for (int k = 0; isrun && !rc && k < 2; k++) {
      static const char *const inner[2] = {PX_MANIFEST, "report.html"};
      char rel[4200];
      snprintf(rel, sizeof rel, "%s/%s", nm, inner[k]);
      snprintf(shown, sizeof shown, "%s/%s/%s", dir, sub, rel);
      rc = entry_ok(dirfd(d), dir, shown, rel, 0, 0, err);
    }
  }
  closedir(d);
  return rc;
}

int sweep_dir_check(const char *dir, px_err *err) {
  int top = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC); /* --out itself as the user named it */
  if (top < 0) return PX_OK;                               /* new: nothing to look at */
  static const char *const files[] = {PX_MANIFEST, SWEEP_LOCK_FILE, "sweep.csv",   "sweep.json",
                                      "junit.xml", "sweep.html",    "slurm/job.sh"};
  static const char *const dirs[] = {"cases", "runs", "slurm"};
  char shown[8400];
  int rc = PX_OK;
  for (size_t i = 0; !rc && i < sizeof dirs / sizeof dirs[0]; i++) {
    snprintf(shown, sizeof shown, "%s/%s", dir, dirs[i]);
    rc = entry_ok(top, dir, shown, dirs[i], 1, 0, err);
  }
  for (size_t i = 0; !rc && i < sizeof files / sizeof files[0]; i++) {
    snprintf(shown, sizeof shown, "%s/%s", dir, files[i]);
    rc = entry_ok(top, dir, shown, files[i], 0, 0, err);
  }
  if (!rc) rc = sub_ok(top, dir, "cases", err);
  if (!rc) rc = sub_ok(top, dir, "runs", err);
  close(top);
  return rc;
}

int sweep_own_folder(const char *dir, const char *sub, px_err *err) {
  char path[4400];
  struct stat st;
  snprintf(path, sizeof path, "%s/%s", dir, sub);
  if (lstat(path, &st) != 0 || S_ISDIR(st.st_mode)) return PX_OK; /* absent: made as a folder */
  return px_errorf(err, PX_ERUN,
                   "%s: became %s while the sweep ran; nothing was written through it (put the "
                   "folder back and run the sweep again with --resume)",
                   path, kind(st.st_mode));
}

int sweep_open_in(const char *dir, const char *sub, const char *name, int flags, mode_t mode) {
  char path[4400];
  snprintf(path, sizeof path, "%s/%s", dir, sub);
  int at = open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (at < 0) return -1;
  int fd = openat(at, name, flags | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, mode);
  int e = errno;
  close(at);
  errno = e;
  return fd;
}
