/* A function run in a forked child process with memory shared with the parent: each engine
 * of a run (run/pipeline.c), and the report writer of `pitchx paper`'s second reading.
 * An abort or exit inside the child cannot take the harness down, and the child runs beside
 * the parent on the second core. */
#include "run.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

int run_child_start(run_child *ch, const char *what, size_t bytes, run_child_fn fn, void *user,
                    px_err *err) {
  ch->pid = -1;
  ch->bytes = bytes;
  ch->shared = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (ch->shared == MAP_FAILED) { /* else zero-filled, as anonymous memory is */
    ch->shared = NULL;
    return px_errorf(err, PX_ERUN, "%s: cannot map %zu bytes of shared memory: %s", what, bytes,
                     strerror(errno));
  }
  fflush(NULL);
  ch->pid = px_signals_fork(); /* registered before any interrupt can see the fork, and dies
                                 with this process */
  if (ch->pid < 0) {
    int e = errno;
    run_child_release(ch);
    return px_errorf(err, PX_ERUN, "%s: cannot fork the process: %s", what, strerror(e));
  }
  if (ch->pid == 0) _exit(fn(ch->shared, user));
  return PX_OK;
}

int run_child_wait(run_child *ch, const char *what, const int *reaped_status, int *status,
                   px_err *err) {
  int rc = PX_OK;
  if (ch->pid <= 0) return PX_OK;
  if (reaped_status)
    *status = *reaped_status;
  else
    while (waitpid(ch->pid, status, 0) < 0)
      if (errno != EINTR) {
        rc = px_errorf(err, PX_ERUN, "%s: lost the process: %s", what, strerror(errno));
        break;
      }
  px_signals_unregister_child(ch->pid); /* reaped, or lost */
  ch->pid = -1;
  return rc;
}

void run_child_release(run_child *ch) {
  if (ch->shared) munmap(ch->shared, ch->bytes);
  ch->shared = NULL;
}

const char *run_child_signal_hint(int sig) {
  switch (sig) {
  case SIGKILL:
    return "SIGKILL comes from outside: most often the kernel's out-of-memory killer (see "
           "dmesg) or a job limit; hint: shorten run.duration_s or lower run.output_hz (the "
           "trace is held in memory), or raise the memory limit";
  case SIGXCPU:
    return "the CPU-time limit (ulimit -t, a batch system) was reached; hint: raise the limit, "
           "or shorten run.duration_s or lengthen the engine's step_s";
  case SIGXFSZ:
    return "the file-size limit (ulimit -f) was reached; hint: raise it";
  case SIGSEGV:
  case SIGBUS:
  case SIGFPE:
  case SIGABRT:
  case SIGILL:
    return "the engine crashed; hint: reduce its step_s, or try its other integrator or "
           "stepper";
  default:
    return "sent from outside the engine (a user or the system); hint: run it again";
  }
}
