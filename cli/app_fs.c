/* Creating the parents of an output directory. */
#include "app.h"

#include <errno.h>
#include <string.h>
#include <sys/stat.h>

/* mkdir -p of the parent folders of path (not path itself, which px_outdir creates) */
int app_mkdir_parents(const char *path, px_err *err) {
  char buf[4096];
  if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
    return px_errorf(err, PX_EINPUT, "output directory '%s' is too long", path);
  char *slash = strrchr(buf, '/');
  if (!slash || slash == buf) return PX_OK;
  *slash = '\0';
  for (char *p = buf + 1; ; p++) {
    if (*p == '/' || *p == '\0') {
      char keep = *p;
      *p = '\0';
      struct stat sb;
      if (stat(buf, &sb) != 0) {
        if (mkdir(buf, 0777) != 0 && errno != EEXIST)
          return px_errorf(err, PX_ERUN, "cannot create output folder '%s': %s", buf,
                           strerror(errno));
      } else if (!S_ISDIR(sb.st_mode)) {
        /* an I/O failure like px_outdir_begin's, not bad input: exit status 3 */
        return px_errorf(err, PX_ERUN, "output path '%s': '%s' exists and is not a folder: %s",
                         path, buf, strerror(ENOTDIR));
      }
      *p = keep;
      if (keep == '\0') break;
    }
  }
  return PX_OK;
}
