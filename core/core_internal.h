/* core/: what atomic.c, outdir.c and fs.c share, private to the folder. */
#ifndef PITCHX_CORE_INTERNAL_H
#define PITCHX_CORE_INTERNAL_H

#include <signal.h>
#include <stddef.h>
#include <sys/types.h>

/* SIGINT, SIGTERM and SIGHUP held (and the old mask restored) around a temporary's creation,
 * registration and renames */
void px__hold_signals(sigset_t *old);
void px__release_signals(const sigset_t *old);

/* "DIR/.pxt-PID-XXXXXX" for a file path in DIR (no "DIR/" when DIR is "."), for mkstemp */
void px__tmp_name(const char *path, char *buf, size_t n);
/* removes the .pxt-PID-*, .pxo-PID-* entries of the folder of tmp_like, and target's own
 * TARGET.tmp.PID / TARGET.old.PID, whose process is gone (kill(pid, 0) fails with ESRCH) */
void px__clean_stale(const char *tmp_like, const char *target);
/* rm -r without following links; 0, or -1 with errno */
int px__remove_tree(const char *path);
/* the process's umask, read once */
mode_t px__umask(void);
/* the parent folder of path ("." when it has none); trailing slashes ignored */
void px__parent(const char *path, char *buf, size_t n);
/* mkdir -p of path's parents; made (size n) receives the topmost folder this call created, ""
 * when none */
int px__mkdir_parents(const char *path, char *made, size_t n, struct px_err *err);

/* PX_OK when dir is empty or holds only what its manifest lists; else PX_EINPUT saying why */
int px__dir_is_ours(const char *dir, struct px_err *err);
int px__is_empty_dir(const char *path);
/* the nearest existing folder above path (its parent, or further up when that does not
 * exist yet); PX_EINPUT when one on the way is not a folder */
int px__nearest_folder(const char *path, char *anc, size_t n, struct px_err *err);

/* removes the lock file name in dirfd when nobody holds it (core/lock.c) */
void px__clean_stale_lock(int dirfd, const char *name);
/* the command line as px_set_invocation recorded it */
const char *px__invocation(void);

#endif
