/* The worst case so far, shared by every process that runs cases of one sweep (the --jobs
 * pool, Slurm array tasks on a shared folder, MPI ranks): DIR/cases/.worst-margin holds the
 * smallest margin of the passing cases finished so far, as a decimal number, read and written
 * under an exclusive flock(2).
 *
 * A passing case whose margin is at or below it keeps its full run report at once, so the
 * gathering step finds the worst case's report already written and re-runs nothing (a serial
 * tail of one whole case at the end of every sweep); the reports it superseded are removed
 * when the sweep is gathered. With the cases in random order about ln N + 0.6 of N are kept on
 * the way. Any failure here only means the gathering re-runs the worst case, as before. */
#include "exec_internal.h"

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

int sweep_worst_claim(const char *dir, double margin) {
  char text[64] = "";
  /* no link followed, no FIFO waited on: anything but a regular file is not ours to write */
  int fd = sweep_open_in(dir, "cases", ".worst-margin", O_RDWR | O_CREAT, 0666);
  if (fd < 0) return 0;
  int claim = 0;
  struct stat st;
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_nlink != 1) goto cleanup;
  if (flock(fd, LOCK_EX) != 0) goto cleanup;
  ssize_t n = pread(fd, text, sizeof text - 1, 0);
  char *end;
  double best = n > 0 ? strtod(text, &end) : 0;
  claim = n <= 0 || end == text || margin <= best;
  if (claim) {
    int l = snprintf(text, sizeof text, "%.17g\n", margin);
    if (ftruncate(fd, 0) != 0 || pwrite(fd, text, (size_t)l, 0) != l) claim = 0;
  }
cleanup:
  close(fd); /* releases the lock */
  return claim;
}
