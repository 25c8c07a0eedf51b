/* `pitchx paper`'s pipeline: both readings of the torsion stiffness through both models at
 * once, each reading's folder and the combined page written into one output folder.
 *
 * Both engine processes start first, then both analytic runs; each reading is compared as
 * soon as its engine process has ended. The first reading's folder is written here and the
 * second's by a forked writer (run/child.c) beside the combined report; what they write is
 * pages/'s (run_write_reading, run_write_paper). */
#include "run.h"

#include <signal.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>

static const char *const names[2] = {"paper", "paper-knm"};

/* One reading's folder (dir/name) written in a forked process beside the parent, which goes on
 * with the combined report: the two are independent, and the machine has a second core. The
 * child's status and error come back through a shared page. */
typedef struct reading_job {
  const run_result *r;
  const char *dir, *name;
  int det;
} reading_job;

static int reading_child(void *shared, void *user) {
  const reading_job *job = user;
  return run_write_reading(job->r, job->dir, job->name, job->det, shared);
}

/* starts the writer of r's folder, or writes it here when no process can be started */
static int writer_start(run_child *w, const run_result *r, const char *dir, const char *name,
                        int det, px_err *err) {
  reading_job job = {r, dir, name, det};
  px_err why;
  if (run_child_start(w, "paper: the report writer", sizeof(px_err), reading_child, &job, &why))
    return run_write_reading(r, dir, name, det, err);
  return PX_OK;
}

static int writer_wait(run_child *w, px_err *err) {
  if (w->pid <= 0) return PX_OK;
  int status = 0;
  int rc = run_child_wait(w, "paper: the report writer", NULL, &status, err);
  const px_err *werr = w->shared;
  if (!rc && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
    rc = werr->code ? px_errorf(err, werr->code, "%s", werr->msg)
                    : px_errorf(err, PX_ERUN,
                                "paper: the report writer process ended with status %d", status);
  run_child_release(w);
  return rc;
}

int run_paper(const cfg_config c[2], const char *dir, int det, run_result r[2], int verdict[2],
              run_paper_times *t, px_err *err) {
  int rc;
  double t0 = px_now();
  memset(r, 0, 2 * sizeof *r);
  memset(t, 0, sizeof *t);
  verdict[0] = verdict[1] = PX_ERUN;
  px_outdir od;
  int od_open = 0;
  run_child w = {-1, NULL, 0};
  int write_failed = 0; /* a report could not be written: no failure report then either */
  if ((rc = run_begin(&c[0], &r[0], err))) goto cleanup;
  if ((rc = run_begin(&c[1], &r[1], err))) goto cleanup;
  /* both analytic runs while the engine processes run beside them */
  for (int k = 0; k < 2; k++)
    if ((rc = run_reference(&r[k], err))) goto cleanup;
  if ((rc = px_outdir_begin(&od, dir, err))) goto cleanup;
  od_open = 1;
  /* each reading is compared as soon as its engine process has ended, so the first one's
     comparison runs beside the other's engine; paper's folder is then written here and
     paper-knm's by a second process (beside paper's folder or the combined report). The
     order of the files written here is fixed, and an error here wins over the writer's, so a
     failing disk is always reported on the same file. */
  int done[2] = {0, 0};
  for (int n = 0; n < 2; n++) {
    int k = -1;
    double tw = px_now();
    while (k < 0) {
      for (int j = 0; j < 2 && k < 0; j++)
        if (!done[j] && (n == 1 || run_engines_done(&r[j]))) k = j;
      if (k < 0) nanosleep(&(struct timespec){0, 1000000}, NULL);
    }
    t->wait_s += px_now() - tw;
    done[k] = 1;
    verdict[k] = run_finish(&r[k], err);
    if (verdict[k] != PX_OK && verdict[k] != PX_FAIL) {
      rc = verdict[k];
      goto cleanup;
    }
    double t1 = px_now();
    if (k == 0)
      rc = run_write_reading(&r[0], od.tmp, names[0], det, err);
    else
      rc = writer_start(&w, &r[1], od.tmp, names[1], det, err);
    t->write_s[k] = px_now() - t1;
    if (rc) {
      write_failed = 1;
      goto cleanup;
    }
  }
  t->models_s = px_now() - t0;
  const run_result *rp[2] = {&r[0], &r[1]};
  double t2 = px_now();
  rc = run_write_paper(rp[0], rp[1], od.tmp, det, err);
  t->combined_s = px_now() - t2;
  {
    px_err werr = {0};
    int wrc = writer_wait(&w, &werr);
    if (!rc && wrc) {
      rc = wrc;
      *err = werr;
    }
  }
  if (rc || (rc = px_outdir_commit(&od, err))) {
    write_failed = 1;
    goto cleanup;
  }
  od_open = 0;
  rc = verdict[1];
cleanup:
  if (w.pid > 0) {
    px_err ignore;
    kill(w.pid, SIGKILL);
    writer_wait(&w, &ignore);
  }
  if (od_open) {
    px_outdir_abort(&od);
    od_open = 0;
  }
  if (rc == PX_ERUN && !write_failed) {
    px_err werr = {0};
    char fdir[4096]; /* beside an earlier complete output, which is kept */
    if (!px_outdir_failure_path(dir, fdir, sizeof fdir, &werr) &&
        !px_outdir_begin(&od, fdir, &werr)) {
      if (run_write_failure(od.tmp, "paper", "paper", "presets paper and paper-knm", err, det,
                            &werr) ||
          px_outdir_commit(&od, &werr))
        px_outdir_abort(&od);
      else
        t->failure_reported = 1;
    }
  }
  return rc;
}
