/* The writer lock of an output folder (docs/hardening.md, "Output folders of sweep and
 * ride"): an open-file-description lock (fcntl F_OFD_SETLK, Linux >= 3.15) on byte 0 of a
 * lock file, exclusive for a writer, shared for the shards of one sweep (same key). Byte 1 is
 * a short mutex held while a taker looks at the holders and writes its record, so that the
 * first shard's record and the check of the key are one step. The kernel drops the locks when
 * the last descriptor closes, kill -9 included, so a lock is never stale; the record only
 * names the holder.
 */
#define _GNU_SOURCE /* F_OFD_SETLK, realpath */
#include "core.h"
#include "core_internal.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define NOT_REGULAR (-2) /* open_lock: the path is no regular file */

static int ofd(int fd, int cmd, short type, off_t start) {
  struct flock fl = {0};
  fl.l_type = type;
  fl.l_whence = SEEK_SET;
  fl.l_start = start;
  fl.l_len = 1;
  int rc;
  while ((rc = fcntl(fd, cmd, &fl)) != 0 && errno == EINTR)
    ;
  if (rc == 0 && cmd == F_OFD_GETLK) return fl.l_type == F_UNLCK ? 0 : 1;
  return rc;
}

/* the holder's record: "pid N\nhost H\nkey K\ncommand C\n" */
static void read_record(int fd, char *pid, size_t np, char *key, size_t nk, char *cmd, size_t nc) {
  char text[2048];
  ssize_t n = pread(fd, text, sizeof text - 1, 0);
  text[n > 0 ? n : 0] = '\0';
  snprintf(pid, np, "?");
  key[0] = cmd[0] = '\0';
  for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
    if (!strncmp(line, "pid ", 4)) snprintf(pid, np, "%.40s", line + 4);
    if (!strncmp(line, "host ", 5) && strlen(pid) + 6 < np)
      snprintf(pid + strlen(pid), np - strlen(pid), " on %.60s", line + 5);
    if (!strncmp(line, "key ", 4)) snprintf(key, nk, "%s", line + 4);
    if (!strncmp(line, "command ", 8)) px_shorten(cmd, nc, line + 8);
  }
}

static void write_record(int fd, const char *key) {
  char host[256] = "", text[4096 + 512];
  gethostname(host, sizeof host - 1);
  int n = snprintf(text, sizeof text, "pid %ld\nhost %s\nkey %s\ncommand %s\n", (long)getpid(),
                   host, key ? key : "-", px__invocation());
  if (n >= (int)sizeof text) n = (int)sizeof text - 1;
  if (ftruncate(fd, 0) != 0 || pwrite(fd, text, (size_t)n, 0) != n) return; /* only a name */
}

static int refuse(const char *folder, const char *why, int fd, px_err *err) {
  char pid[160], key[80], cmd[200];
  read_record(fd, pid, sizeof pid, key, sizeof key, cmd, sizeof cmd);
  return px_errorf(err, PX_EINPUT,
                   "output folder '%s' is being written by pid %s ('%s')%s; accepted: one "
                   "writer at a time (wait until it ends, or choose another --out)",
                   folder, pid, cmd, why);
}

/* the lock file itself: a regular file, opened without following a link or blocking */
static int open_lock(const char *folder, const char *path, px_err *err) {
  int fd = open(path, O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0666 & ~px__umask());
  struct stat st;
  /* written in place: a second name of another file (a hard link) would be overwritten */
  if (fd >= 0 && fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_nlink == 1) return fd;
  int e = fd >= 0 ? NOT_REGULAR : errno;
  if (fd >= 0) close(fd);
  if (e == ELOOP || e == NOT_REGULAR)
    px_errorf(err, PX_EINPUT,
              "output folder '%s': its lock file '%s' is %s; pitchx follows no link and opens "
              "no device or FIFO there; accepted: a regular file without other names (hard "
              "links) or none (remove '%s' yourself)",
              folder, path, e == ELOOP ? "a symbolic link" : "not a regular file of one name",
              path);
  else
    px_errorf(err, e == EACCES || e == EROFS ? PX_EINPUT : PX_ERUN,
              "output folder '%s': cannot create its lock file '%s': %s", folder, path,
              strerror(e));
  return -1;
}

/* one attempt: 1 when the file at path was replaced meanwhile (try again) */
static int attempt(px_lock *l, const char *folder, const char *key, px_err *err) {
  int fd = open_lock(folder, l->path, err);
  if (fd < 0) return -1;
  if (ofd(fd, F_OFD_SETLKW, F_WRLCK, 1) != 0) {
    px_errorf(err, PX_ERUN, "%s: cannot lock: %s", l->path, strerror(errno));
    close(fd);
    return -1;
  }
  if (ofd(fd, F_OFD_SETLK, key ? F_RDLCK : F_WRLCK, 0) != 0) {
    if (errno != EAGAIN && errno != EACCES)
      px_errorf(err, PX_ERUN, "%s: cannot lock: %s", l->path, strerror(errno));
    else
      refuse(folder, "", fd, err);
    close(fd);
    return -1;
  }
  struct stat a, b;
  if (fstat(fd, &a) != 0 || a.st_nlink == 0 || lstat(l->path, &b) != 0 || a.st_ino != b.st_ino ||
      a.st_dev != b.st_dev) {
    close(fd); /* removed by its last holder between our open and our lock */
    return 1;
  }
  if (key && ofd(fd, F_OFD_GETLK, F_WRLCK, 0) == 1) {
    char pid[160], k[80], cmd[200];
    read_record(fd, pid, sizeof pid, k, sizeof k, cmd, sizeof cmd);
    if (strcmp(k, key) != 0) {
      refuse(folder, ", the shards of another sweep (a different sweep file or --set)", fd, err);
      close(fd);
      return -1;
    }
  } else {
    write_record(fd, key);
  }
  ofd(fd, F_OFD_SETLK, F_UNLCK, 1);
  l->fd = fd;
  return 0;
}

/* the times of the folder that holds a lock file to be removed again, so that a command
   refused after taking it leaves that folder's times as they were (as px_out_check's probe) */
static void note_times(px_lock *l, int after) {
  struct stat st;
  if (stat(l->dir, &st) != 0) return;
  if (after) {
    l->t_made = st.st_mtim;
    return;
  }
  l->t_was[0] = st.st_atim;
  l->t_was[1] = st.st_mtim;
}

int px_lock_take(px_lock *l, const char *folder, const char *path, const char *key, int remove,
                 px_err *err) {
  memset(l, 0, sizeof *l);
  l->fd = -1;
  px__parent(path, l->dir, sizeof l->dir);
  if (remove) note_times(l, 0);
  if (snprintf(l->path, sizeof l->path, "%s", path) >= (int)sizeof l->path)
    return px_errorf(err, PX_EINPUT, "output folder '%.200s...': path too long", folder);
  for (int i = 0; i < 16; i++) {
    int rc = attempt(l, folder, key, err);
    if (rc < 0) return err->code ? err->code : PX_ERUN;
    if (rc == 0) {
      l->owner = getpid();
      l->remove = remove;
      if (remove) {
        px_signals_register_tmp(l->path);
        note_times(l, 1);
      }
      return PX_OK;
    }
  }
  return px_errorf(err, PX_ERUN, "%s: the lock file keeps being replaced", path);
}

void px_lock_release(px_lock *l) {
  if (!l || l->fd < 0) return;
  if (l->owner == getpid() && l->remove) {
    struct stat st;
    int untouched = stat(l->dir, &st) == 0 && st.st_mtim.tv_sec == l->t_made.tv_sec &&
                    st.st_mtim.tv_nsec == l->t_made.tv_nsec;
    unlink(l->path); /* before the close: a taker that opened it sees nlink 0 and retries */
    px_signals_unregister_tmp(l->path);
    if (untouched) utimensat(AT_FDCWD, l->dir, l->t_was, 0); /* nothing else came or went */
  }
  close(l->fd);
  l->fd = -1;
}

/* ---------------------------------------------------------------- the lock beside a folder */

static px_lock beside;

static void release_beside(void) {
  px_lock_release(&beside);
}

int px_outdir_lock(const char *path, px_err *err) {
  char p[4096], anc[4096], real[PATH_MAX], canon[PATH_MAX + 4200], name[4200];
  if (beside.fd >= 0 && beside.owner == getpid()) return PX_OK; /* one output folder a process */
  snprintf(p, sizeof p, "%s", path);
  size_t n = strlen(p);
  while (n > 1 && p[n - 1] == '/')
    p[--n] = '\0';
  int rc = px__nearest_folder(p, anc, sizeof anc, err);
  if (rc) return rc;
  const char *rest = p;
  if (strcmp(anc, ".") != 0 && !strncmp(p, anc, strlen(anc))) rest = p + strlen(anc);
  while (*rest == '/' || (rest[0] == '.' && rest[1] == '/'))
    rest += rest[0] == '/' ? 1 : 2;
  if (!realpath(anc, real)) snprintf(real, sizeof real, "%s", anc);
  snprintf(canon, sizeof canon, "%s/%s", real, rest);
  uint64_t h = px_fnv1a64(PX_FNV1A64_OFFSET, canon, strlen(canon));
  snprintf(name, sizeof name, "%s%s.pxl-%016llx", anc, anc[strlen(anc) - 1] == '/' ? "" : "/",
           (unsigned long long)h);
  static int registered;
  if (!registered && atexit(release_beside) == 0) registered = 1;
  return px_lock_take(&beside, path, name, NULL, 1, err);
}

/* a .pxl- lock file that nobody holds is a leftover of a process killed with SIGKILL */
void px__clean_stale_lock(int dirfd, const char *name) {
  int fd = openat(dirfd, name, O_RDWR | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  struct stat st;
  if (fd < 0) return;
  if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && ofd(fd, F_OFD_SETLK, F_WRLCK, 1) == 0 &&
      ofd(fd, F_OFD_SETLK, F_WRLCK, 0) == 0)
    unlinkat(dirfd, name, 0);
  close(fd);
}
