/* The gathering step: every DIR/cases/ID.json in ascending case id into one table (so that
 * the summary depends only on the plan and the results, whatever ran the cases), the worst
 * case, and the criteria columns. */
#include "exec_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int col_find(const sweep_table *t, const sweep_crit *k) {
  for (int c = 0; c < t->ncol; c++)
    if (strcmp(t->col[c].channel, k->channel) == 0 && strcmp(t->col[c].name, k->name) == 0)
      return c;
  return -1;
}

/* the criteria columns: the union over the cases, in the order first seen */
static int table_columns(sweep_table *t, px_err *err) {
  int cap = 0;
  for (int i = 0; i < t->ncases; i++)
    cap += t->cases[i].ncrit;
  t->col = calloc((size_t)cap + 1, sizeof *t->col);
  if (!t->col) return px_errorf(err, PX_ERUN, "sweep: no memory");
  for (int i = 0; i < t->ncases; i++)
    for (int k = 0; k < t->cases[i].ncrit; k++)
      if (col_find(t, &t->cases[i].crit[k]) < 0) t->col[t->ncol++] = t->cases[i].crit[k];
  t->colidx = malloc(((size_t)t->ncases * (size_t)t->ncol + 1) * sizeof *t->colidx);
  if (!t->colidx) return px_errorf(err, PX_ERUN, "sweep: no memory");
  for (int i = 0; i < t->ncases; i++) {
    for (int c = 0; c < t->ncol; c++)
      t->colidx[i * t->ncol + c] = -1;
    for (int k = 0; k < t->cases[i].ncrit; k++)
      t->colidx[i * t->ncol + col_find(t, &t->cases[i].crit[k])] = k;
  }
  return PX_OK;
}

/* the completed case with the smallest margin over its gated criteria (the lowest id on a
 * tie) */
static void table_worst(sweep_table *t) {
  double best = INFINITY;
  t->worst = -1;
  for (int i = 0; i < t->ncases; i++) {
    const sweep_case *c = &t->cases[i];
    if (!c->present || (c->status != PX_OK && c->status != PX_FAIL)) continue;
    double m = INFINITY;
    for (int k = 0; k < c->ncrit; k++) /* the gated pairs' (a pair of engines informs) */
      if (c->crit[k].gated && c->crit[k].margin < m) m = c->crit[k].margin;
    if (m < best || t->worst < 0) best = m, t->worst = i;
  }
}

int sweep_table_gather(const sweep_spec *s, const sweep_plan *p, const char *dir, int det,
                       sweep_table *t, px_err *err) {
  memset(t, 0, sizeof *t);
  t->spec = s, t->plan = p, t->det = det, t->ncases = p->ncases;
  t->cases = calloc((size_t)p->ncases + 1, sizeof *t->cases);
  if (!t->cases) return px_errorf(err, PX_ERUN, "sweep: no memory");
  for (int i = 0; i < p->ncases; i++) {
    px_err e = {0};
    if (sweep_case_read(p, i, dir, &t->cases[i], &e) == PX_ERUN)
      return px_errorf(err, PX_ERUN, "%s", e.msg);
    if (t->cases[i].stale)
      return px_errorf(err, PX_EINPUT,
                       "%s; accepted: results of this sweep's configs only (run it with "
                       "--resume to re-run the stale cases, or without to start afresh)",
                       e.msg);
    t->cases[i].id = i;
    int st = t->cases[i].status;
    if (!t->cases[i].present) continue;
    if (st == PX_OK)
      t->npass++;
    else if (st == PX_FAIL)
      t->nfail++;
    else
      t->nerror++;
  }
  int rc = table_columns(t, err);
  if (rc) return rc;
  table_worst(t);
  return PX_OK;
}

void sweep_table_free(sweep_table *t) {
  for (int i = 0; t->cases && i < t->ncases; i++)
    sweep_case_free(&t->cases[i]);
  free(t->cases);
  free(t->col);
  free(t->colidx);
  memset(t, 0, sizeof *t);
}

void sweep_table_column(const sweep_table *t, int col, double *y) {
  for (int i = 0; i < t->ncases; i++) {
    int k = t->colidx[i * t->ncol + col];
    const sweep_case *c = &t->cases[i];
    int ok = c->present && (c->status == PX_OK || c->status == PX_FAIL) && k >= 0;
    y[i] = ok ? c->crit[k].measured : NAN;
  }
}
