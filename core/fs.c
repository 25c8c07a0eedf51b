/* Paths: joining, creating the parents of an output directory, ending a report file. */
#include "core.h"
#include "core_internal.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>

void px__parent(const char *path, char *buf, size_t n) {
  snprintf(buf, n, "%s", path);
  size_t len = strlen(buf);
  while (len > 1 && buf[len - 1] == '/')
    buf[--len] = '\0';
  char *slash = strrchr(buf, '/');
  if (!slash) {
    snprintf(buf, n, ".");
    return;
  }
  while (slash > buf && slash[-1] == '/')
    slash--;
  slash[slash == buf] = '\0'; /* "/x" has the parent "/" */
}

int px__mkdir_parents(const char *path, char *made, size_t nmade, px_err *err) {
  char buf[4096];
  if (made) made[0] = '\0';
  if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
    return px_errorf(err, PX_EINPUT, "output directory '%s' is too long", path);
  char *slash = strrchr(buf, '/');
  if (!slash || slash == buf) return PX_OK;
  *slash = '\0';
  for (char *p = buf + 1;; p++) {
    if (*p == '/' || *p == '\0') {
      char keep = *p;
      *p = '\0';
      struct stat sb;
      if (stat(buf, &sb) != 0) {
        if (mkdir(buf, 0777) != 0 && errno != EEXIST)
          return px_errorf(err, PX_ERUN, "cannot create output folder '%s': %s", buf,
                           strerror(errno));
        if (made && !made[0]) snprintf(made, nmade, "%s", buf);
      } else if (!S_ISDIR(sb.st_mode)) {
        return px_errorf(err, PX_EINPUT,
                         "output path '%s': '%s' exists and is not a folder; accepted: a path "
                         "whose parents are folders",
                         path, buf);
      }
      *p = keep;
      if (keep == '\0') break;
    }
  }
  return PX_OK;
}

/* mkdir -p of the parent folders of path (not path itself, which px_outdir creates) */
int px_mkdir_parents(const char *path, px_err *err) {
  return px__mkdir_parents(path, NULL, 0, err);
}

/* Ends a report file: commits it when rc is PX_OK; otherwise removes the temporary and makes
 * sure the message names the file (a writer's own message knows only the stream), preferring
 * the system's reason that px_out remembered for a failed write. */
int px_out_finish(px_out *o, int rc, px_err *err) {
  if (rc == PX_OK) return px_out_commit(o, err);
  char path[4096];
  snprintf(path, sizeof path, "%s", o->path);
  px_err io = {0};
  if (rc == PX_ERUN && px_out_commit(o, &io) != PX_OK) {
    *err = io; /* names the path and the errno text; the temporary is gone */
    return rc;
  }
  if (rc == PX_ERUN)
    remove(path); /* commit went through after all: do not leave it */
  else
    px_out_abort(o);
  if (!strstr(err->msg, path)) {
    char msg[sizeof err->msg];
    snprintf(msg, sizeof msg, "%s: %s", path, err->msg);
    snprintf(err->msg, sizeof err->msg, "%s", msg);
  }
  return rc;
}

int px_path_join(char *buf, size_t n, const char *dir, const char *name, px_err *err) {
  int w = snprintf(buf, n, "%s/%s", dir, name);
  if (w < 0 || (size_t)w >= n)
    return px_errorf(err, PX_EINPUT, "output path '%s/%s' is too long (limit %zu bytes)", dir, name,
                     n - 1);
  return PX_OK;
}

const char *px_write_strerror(int e) {
  static _Thread_local char buf[256];
  struct rlimit rl;
  if (e == EFBIG && getrlimit(RLIMIT_FSIZE, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
    snprintf(buf, sizeof buf, "%s: the file size limit (ulimit -f) is %llu bytes", strerror(e),
             (unsigned long long)rl.rlim_cur);
    return buf;
  }
  snprintf(buf, sizeof buf, "%s", strerror(e));
  return buf;
}
