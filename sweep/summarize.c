/* sweep_gather: the gathering step of every way to run a sweep. Refuses missing cases unless
 * partial, keeps the worst case's full run report (re-running it when it was not kept: a case
 * is deterministic), writes sweep.csv, sweep.json, junit.xml and sweep.html. */
#include "exec_internal.h"

#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static int missing_check(const sweep_table *t, int partial, int *nmissing, px_err *err) {
  unsigned char *have = calloc((size_t)t->ncases + 1, 1);
  if (!have) return px_errorf(err, PX_ERUN, "sweep: no memory");
  for (int i = 0; i < t->ncases; i++)
    have[i] = (unsigned char)t->cases[i].present;
  char list[512];
  int n = sweep_missing(have, t->ncases, list, sizeof list);
  free(have);
  if (nmissing) *nmissing = n;
  if (n && !partial)
    return px_errorf(err, PX_EINPUT,
                     "%s: %d of %d cases have no result (case ids %s); run them with --resume, "
                     "or summarize without them with --partial",
                     t->spec->name, n, t->ncases, list);
  return PX_OK;
}

/* DIR/runs/ID/report.html is a regular file (a report kept as the case ran, ahead of time by
   sweep/worst.c, or by the re-run); a link there is not the case's report */
static int run_kept(const char *dir, int id) {
  char path[4400];
  struct stat st;
  snprintf(path, sizeof path, "%s/runs/%d/report.html", dir, id);
  return lstat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* the worst case's full report under DIR/runs/ID/: kept as it ran (--keep-runs, a failed
 * case, or ahead of time as the worst so far), else re-run (a case is deterministic) into
 * its report only, so that a re-run that cannot write never touches the case's result; the
 * reports kept ahead of time for passing cases that turned out not to be the worst are
 * removed. Returns 1 when the worst case's report is there at the end. */
static int keep_worst(const sweep_spec *s, const sweep_plan *p, const sweep_exec_opts *o,
                      const sweep_table *t) {
  px_err own = {0};
  if (sweep_own_folder(o->dir, "runs", &own)) { /* a link made meanwhile: nothing through it */
    px_eprintf("pitchx: %s\n", own.msg);
    return 0;
  }
  for (int i = 0; i < t->ncases; i++) {
    const sweep_case *c = &t->cases[i];
    if (i == t->worst || !c->present || c->status != PX_OK || c->has_run) continue;
    char path[4400];
    px_err e = {0};
    snprintf(path, sizeof path, "%s/runs/%d", o->dir, i);
    if (px_outdir_remove(path, &e)) px_eprintf("pitchx: note: %s\n", e.msg);
  }
  if (t->worst < 0) return 0;
  if (run_kept(o->dir, t->worst)) return 1;
  sweep_exec_opts k = *o;
  k.keep_runs = 1;
  k.report_only = 1;
  sweep_exec_case(s, p, &k, t->worst);
  return run_kept(o->dir, t->worst);
}
static int write_all(const sweep_table *t, const char *dir, const char *axes, px_err *err) {
  static const char *const names[4] = {"sweep.csv", "sweep.json", "junit.xml", "sweep.html"};
  for (int k = 0; k < 4; k++) {
    char path[4400];
    int rc = px_path_join(path, sizeof path, dir, names[k], err);
    if (!rc) {
      if (k == 0) rc = sweep_write_csv(t, path, err);
      if (k == 1) rc = sweep_write_json(t, path, err);
      if (k == 2) rc = sweep_write_junit(t, path, err);
      if (k == 3) rc = sweep_write_html(t, path, axes, err);
    }
    if (rc) return rc;
  }
  return PX_OK;
}

int sweep_gather(const sweep_spec *s, const sweep_plan *p, const sweep_exec_opts *o, int partial,
                 const char *axes, int *nmissing, px_err *err) {
  sweep_table t;
  int rc = sweep_table_gather(s, p, o->dir, o->deterministic, &t, err);
  if (rc == PX_OK) rc = missing_check(&t, partial, nmissing, err);
  if (rc == PX_OK) {
    keep_worst(s, p, o, &t);
    /* the summary from the case files as they are after the last write (the worst case's
       re-run included), read once */
    sweep_table_free(&t);
    rc = sweep_table_gather(s, p, o->dir, o->deterministic, &t, err);
  }
  if (rc == PX_OK) {
    t.worst_report = t.worst >= 0 && run_kept(o->dir, t.worst);
    if (t.worst >= 0 && t.worst_report) t.cases[t.worst].has_run = 1;
    rc = write_all(&t, o->dir, axes, err);
  }
  if (rc == PX_OK) {
    int missing = t.ncases - t.npass - t.nfail - t.nerror;
    rc = t.nerror || missing ? PX_ERUN : t.nfail ? PX_FAIL : PX_OK;
    if (rc == PX_ERUN)
      px_errorf(err, PX_ERUN, "%d of %d cases could not complete%s", t.nerror + missing, t.ncases,
                missing ? " or are missing" : "");
    else if (t.worst >= 0 && !t.worst_report)
      rc = px_errorf(err, PX_ERUN,
                     "%s/runs/%d/report.html: the worst case's full run report could not be "
                     "written (see the case's message above); sweep.json names no report",
                     o->dir, t.worst);
  }
  sweep_table_free(&t);
  return rc;
}
