/* Running the cases: a pool of o->jobs worker processes, one forked per case, so that a case
 * that crashes, is killed or blows up is written as that case's error and the others go on.
 * Progress on stderr: a line per finished case, or one updating line on a terminal. */
#include "exec_internal.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

/* ---------------------------------------------------------------- one worker */

static pid_t worker_start(const sweep_spec *s, const sweep_plan *p, const sweep_exec_opts *o,
                          int id, px_err *err) {
  fflush(stdout);
  fflush(stderr);
  pid_t pid = px_signals_fork();
  if (pid < 0) {
    px_errorf(err, PX_ERUN, "sweep: case %d: cannot fork a worker: %s", id, strerror(errno));
    return -1;
  }
  if (pid == 0) {
    /* past a file size limit a write fails (EFBIG) and the case says so, instead of the
       process dying half way through a report that was optional (the worst so far) */
    signal(SIGXFSZ, SIG_IGN);
    px_err e = {0};
    int rc = sweep_case_run(p, s->base, id, o, o->keep_runs, &e);
    static char plain[sizeof e.msg], shown[4 * sizeof e.msg + 1];
    if (e.code)
      px_eprintf("pitchx: case %d: %s\n", id,
                 px_escape(px_outdir_unmask(e.msg, plain, sizeof plain), shown, sizeof shown));
    fflush(stderr);
    _exit(rc);
  }
  return pid;
}

/* After the worker of case id ended with wait status ws: its status, writing the case's
 * error file when the worker could not (killed, crashed, or its write failed). */
static int worker_end(const sweep_plan *p, const sweep_exec_opts *o, int id, int ws) {
  int code = WIFEXITED(ws) ? WEXITSTATUS(ws) : -1;
  if (o->report_only) return code >= PX_OK && code <= PX_ERUN ? code : PX_ERUN; /* no result */
  if (code >= PX_OK && code <= PX_ERUN && sweep_case_done(p, o->dir, id)) return code;
  char msg[256];
  if (WIFSIGNALED(ws))
    snprintf(msg, sizeof msg, "the case's process was killed by signal %d (%s)", WTERMSIG(ws),
             strsignal(WTERMSIG(ws)));
  else
    snprintf(msg, sizeof msg, "the case's process ended with exit status %d without its result",
             code);
  px_err e = {0};
  char shown[4 * sizeof e.msg + 1];
  if (sweep_case_write_error(p, id, o->dir, PX_ERUN, msg, &e))
    px_eprintf("pitchx: case %d: %s\n", id, px_escape(e.msg, shown, sizeof shown));
  return PX_ERUN;
}

/* ---------------------------------------------------------------- progress */

typedef struct progress {
  int done, total, mode;
  double t0;
} progress;

static void progress_case(progress *g, const sweep_plan *p, int id, int status) {
  g->done++;
  if (!g->mode) return;
  double el = px_now() - g->t0;
  double left = g->done ? el / g->done * (g->total - g->done) : 0;
  char name[512];
  sweep_case_name(p, id, name, sizeof name);
  if (g->mode == 2)
    px_eprintf("\r\033[Kpitchx sweep: %d of %d, last %s %s, %.1f s, ~%.0f s left", g->done,
               g->total, sweep_status_name(status), name, el, left);
  else
    px_eprintf("pitchx sweep: case %d of %d (id %d: %s): %s, %.1f s elapsed, ~%.0f s left\n",
               g->done, g->total, id, name, sweep_status_name(status), el, left);
  if (g->mode == 2 && g->done == g->total) px_eprintf("\n");
  fflush(stderr);
}

/* ---------------------------------------------------------------- the pool */

/* The next id this process runs, from position *at on: the shard's (or every) id, less the
 * complete ones on --resume; -1 after the last. Made as it goes, so that the memory does not
 * grow with the number of cases. */
static int todo_next(const sweep_plan *p, const sweep_exec_opts *o, long *at) {
  for (;;) {
    long id = o->shard_n ? o->shard_i + *at * (long)o->shard_n : *at;
    if (id >= p->ncases) return -1;
    (*at)++;
    if (!o->resume || !sweep_case_done(p, o->dir, (int)id)) return (int)id;
  }
}

static int todo_count(const sweep_plan *p, const sweep_exec_opts *o) {
  long at = 0;
  int n = 0;
  while (todo_next(p, o, &at) >= 0)
    n++;
  return n;
}

static int pool_wait(const sweep_plan *p, const sweep_exec_opts *o, pid_t *pids, int *slot_id,
                     int jobs, progress *g) {
  int ws;
  pid_t pid = waitpid(-1, &ws, 0);
  if (pid < 0) return errno == EINTR ? 0 : -1;
  for (int k = 0; k < jobs; k++)
    if (pids[k] == pid) {
      px_signals_unregister_child(pid);
      pids[k] = 0;
      progress_case(g, p, slot_id[k], worker_end(p, o, slot_id[k], ws));
      return 1;
    }
  return 0; /* not one of ours */
}

int sweep_exec(const sweep_spec *s, const sweep_plan *p, const sweep_exec_opts *o, px_err *err) {
  int jobs = o->jobs < 1 ? 1 : o->jobs;
  pid_t *pids = calloc((size_t)jobs, sizeof *pids);
  int *slot_id = calloc((size_t)jobs, sizeof *slot_id);
  int rc = PX_OK;
  if (!pids || !slot_id) {
    rc = px_errorf(err, PX_ERUN, "sweep: no memory for %d workers", jobs);
    goto cleanup;
  }
  long at = 0;
  int n = todo_count(p, o), next = todo_next(p, o, &at), active = 0;
  progress g = {0, n, o->progress, px_now()};
  while (next >= 0 || active > 0) {
    for (int k = 0; k < jobs && next >= 0 && rc == PX_OK; k++) {
      if (pids[k]) continue;
      pid_t pid = worker_start(s, p, o, next, err);
      if (pid < 0) {
        rc = PX_ERUN;
        break;
      }
      pids[k] = pid, slot_id[k] = next, active++;
      next = todo_next(p, o, &at);
    }
    if (active == 0) break;
    int got = pool_wait(p, o, pids, slot_id, jobs, &g);
    if (got < 0) {
      rc = px_errorf(err, PX_ERUN, "sweep: lost the workers: %s", strerror(errno));
      break;
    }
    active -= got;
  }
cleanup:
  free(pids);
  free(slot_id);
  return rc;
}

pid_t sweep_exec_start(const sweep_spec *s, const sweep_plan *p, const sweep_exec_opts *o, int id) {
  px_err e = {0};
  pid_t pid = worker_start(s, p, o, id, &e);
  if (pid < 0) sweep_case_write_error(p, id, o->dir, PX_ERUN, e.msg, &e);
  return pid;
}

int sweep_exec_reap(const sweep_plan *p, const sweep_exec_opts *o, int id, pid_t pid, int ws) {
  px_signals_unregister_child(pid);
  return worker_end(p, o, id, ws);
}

int sweep_exec_case(const sweep_spec *s, const sweep_plan *p, const sweep_exec_opts *o, int id) {
  pid_t pid = sweep_exec_start(s, p, o, id);
  if (pid < 0) return PX_ERUN;
  int ws = 0;
  while (waitpid(pid, &ws, 0) < 0 && errno == EINTR)
    ;
  return sweep_exec_reap(p, o, id, pid, ws);
}

void sweep_clear_cases(const char *dir) {
  char folder[4200];
  snprintf(folder, sizeof folder, "%s/cases", dir);
  /* cases/ itself is not followed when it is a link (sweep_dir_check refuses that first), and
     an entry is removed with unlinkat, which never follows one either */
  int fd = open(folder, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  unlinkat(fd, ".worst-margin", 0);
  DIR *d = fdopendir(fd);
  if (!d) {
    close(fd);
    return;
  }
  struct dirent *e;
  while ((e = readdir(d)))
    if (e->d_name[0] >= '0' && e->d_name[0] <= '9' && strstr(e->d_name, ".json"))
      unlinkat(dirfd(d), e->d_name, 0);
  closedir(d);
}
