/* Atomic output files: write under a short temporary name in the same folder
 * (.pxt-PID-XXXXXX, by mkstemp), flush, fsync, check, rename into place.
 *
 * The stream behind px_out.f is a fopencookie writer over a file descriptor, so the errno of
 * the first failed write (ENOSPC, EFBIG, EIO) is kept until commit reports it; stdio alone
 * would only say that some write failed.
 */
#define _GNU_SOURCE /* fopencookie */
#include "core.h"
#include "core_internal.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---------------------------------------------------------------- interrupts */

/* Creating or renaming a temporary and (un)registering it for removal on an interrupt
 * (core/signals.c) happen with SIGINT, SIGTERM and SIGHUP blocked, so an interrupt never
 * falls between the two, nor between the renames of px_outdir_commit. */
static void tmp_register(const char *path) {
  px_signals_register_tmp(path);
}

static void tmp_unregister(const char *path) {
  px_signals_unregister_tmp(path);
}

void px__hold_signals(sigset_t *old) {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGINT);
  sigaddset(&s, SIGTERM);
  sigaddset(&s, SIGHUP);
  sigprocmask(SIG_BLOCK, &s, old);
}

void px__release_signals(const sigset_t *old) {
  sigprocmask(SIG_SETMASK, old, NULL);
}

/* ---------------------------------------------------------------- files */

typedef struct writer {
  int fd;
  int err; /* errno of the first failed write, 0 when none */
} writer;

static ssize_t writer_write(void *cookie, const char *buf, size_t n) {
  writer *w = cookie;
  size_t done = 0;
  while (done < n) {
    ssize_t k = write(w->fd, buf + done, n - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) {
      if (!w->err) w->err = k < 0 ? errno : EIO;
      return -1;
    }
    done += (size_t)k;
  }
  return (ssize_t)n;
}

static int writer_close(void *cookie) {
  writer *w = cookie;
  int rc = w->fd >= 0 ? close(w->fd) : 0;
  if (rc != 0 && !w->err) w->err = errno;
  w->fd = -1;
  return rc;
}

int px_out_open(px_out *o, const char *path, px_err *err) {
  if (!o) return px_errorf(err, PX_ERUN, "px_out_open: no handle");
  memset(o, 0, sizeof *o);
  if (!path || !path[0]) return px_errorf(err, PX_ERUN, "output: empty path");
  if (strlen(path) >= sizeof o->path)
    return px_errorf(err, PX_ERUN, "%.200s...: output path too long", path);
  snprintf(o->path, sizeof o->path, "%s", path);

  struct stat st;
  int direct = stat(path, &st) == 0 && !S_ISREG(st.st_mode);
  if (direct && S_ISDIR(st.st_mode))
    return px_errorf(err, PX_ERUN, "%s: is a directory; accepted: a file path", path);
  int fd;
  if (direct) {
    /* a device or FIFO cannot be renamed over: write to it in place */
    fd = open(path, O_WRONLY | O_CLOEXEC);
  } else {
    px__tmp_name(path, o->tmp, sizeof o->tmp);
    px__clean_stale(o->tmp, path);
    sigset_t old;
    px__hold_signals(&old);
    fd = mkostemp(o->tmp, O_CLOEXEC);
    int e = errno;
    if (fd >= 0) {
      tmp_register(o->tmp);
      fchmod(fd, 0666 & ~px__umask());
    }
    px__release_signals(&old);
    errno = e;
  }
  if (fd < 0) {
    int e = errno;
    o->tmp[0] = '\0';
    return px_errorf(err, PX_ERUN, "%s: cannot create: %s", path, strerror(e));
  }
  writer *w = malloc(sizeof *w);
  cookie_io_functions_t io = {NULL, writer_write, NULL, writer_close};
  FILE *f = w ? fopencookie(w, "w", io) : NULL;
  if (!f) {
    int e = errno;
    close(fd);
    free(w);
    if (o->tmp[0]) {
      unlink(o->tmp);
      tmp_unregister(o->tmp);
    }
    return px_errorf(err, PX_ERUN, "%s: cannot open a stream: %s", path, strerror(e));
  }
  w->fd = fd;
  w->err = 0;
  o->f = f;
  o->priv = w;
  return PX_OK;
}

int px_out_commit(px_out *o, px_err *err) {
  if (!o || !o->f) return px_errorf(err, PX_ERUN, "px_out_commit: output not open");
  writer *w = o->priv;
  int rc = PX_OK, e = 0;
  if (fflush(o->f) != 0 || ferror(o->f)) e = w->err ? w->err : EIO;
  /* fsync makes the data durable before the rename publishes it; devices need not support
   * it */
  if (!e && o->tmp[0] && fsync(w->fd) != 0) e = errno;
  if (fclose(o->f) != 0 && !e) e = w->err ? w->err : EIO;
  o->f = NULL;
  free(w);
  o->priv = NULL;
  if (e) {
    rc = px_errorf(err, PX_ERUN, "%s: cannot write: %s", o->path, px_write_strerror(e));
    if (o->tmp[0]) {
      unlink(o->tmp);
      tmp_unregister(o->tmp);
    }
    return rc;
  }
  if (!o->tmp[0]) return PX_OK;
  sigset_t old;
  px__hold_signals(&old);
  if (rename(o->tmp, o->path) != 0) {
    e = errno;
    unlink(o->tmp);
  }
  tmp_unregister(o->tmp);
  px__release_signals(&old);
  if (e)
    return px_errorf(err, PX_ERUN, "%s: cannot rename the finished file into place: %s", o->path,
                     strerror(e));
  return PX_OK;
}

void px_out_abort(px_out *o) {
  if (!o) return;
  if (o->f) fclose(o->f);
  o->f = NULL;
  free(o->priv);
  o->priv = NULL;
  if (o->tmp[0]) {
    unlink(o->tmp);
    tmp_unregister(o->tmp);
  }
}
