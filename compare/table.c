/* The generic trace table: named columns of doubles plus a count, time first. */
#include "compare.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void cmp_table_init(cmp_table *t) {
  memset(t, 0, sizeof *t);
}

void cmp_table_free(cmp_table *t) {
  if (!t) return;
  for (size_t j = 0; j < t->ncol; j++) {
    if (t->name) free(t->name[j]);
    if (t->col) free(t->col[j]);
  }
  for (size_t j = 0; t->dropped && j < t->ndropped; j++)
    free(t->dropped[j]);
  free(t->dropped);
  free(t->name);
  free(t->col);
  memset(t, 0, sizeof *t);
}

int cmp_table_find(const cmp_table *t, const char *name) {
  if (!t || !name) return -1;
  for (size_t j = 0; j < t->ncol; j++)
    if (strcmp(t->name[j], name) == 0) return (int)j;
  return -1;
}

int cmp_table_alloc(cmp_table *t, size_t ncol, const char *const *names, size_t n,
                    const char *source, px_err *err) {
  if (!t) return px_errorf(err, PX_EINPUT, "cmp_table_alloc: no table");
  cmp_table_init(t);
  snprintf(t->source, sizeof t->source, "%s", source ? source : "table");
  if (ncol < 2 || ncol > CMP_MAX_COLS || !names)
    return px_errorf(err, PX_EINPUT, "%s: %zu columns; accepted: 2 to %d, time first", t->source,
                     ncol, CMP_MAX_COLS);
  for (size_t j = 0; j < ncol; j++) {
    size_t len = names[j] ? strlen(names[j]) : 0;
    if (len == 0 || len >= CMP_NAME_MAX)
      return px_errorf(err, PX_EINPUT, "%s: column %zu name of %zu bytes; accepted: 1 to %d",
                       t->source, j + 1, len, CMP_NAME_MAX - 1);
    for (size_t i = 0; i < j; i++)
      if (strcmp(names[i], names[j]) == 0)
        return px_errorf(err, PX_EINPUT,
                         "%s: column %zu '%s' repeats column %zu; accepted: unique names",
                         t->source, j + 1, names[j], i + 1);
  }
  t->name = calloc(ncol, sizeof *t->name);
  t->col = calloc(ncol, sizeof *t->col);
  if (!t->name || !t->col) goto nomem;
  t->ncol = ncol;
  for (size_t j = 0; j < ncol; j++) {
    t->name[j] = strdup(names[j]);
    t->col[j] = calloc(n ? n : 1, sizeof **t->col);
    if (!t->name[j] || !t->col[j]) goto nomem;
  }
  t->n = n;
  return PX_OK;
nomem:
  cmp_table_free(t);
  return px_errorf(err, PX_ERUN, "%s: out of memory for %zu x %zu values",
                   source ? source : "table", n, ncol);
}

int cmp_table_check(const cmp_table *t, px_err *err) {
  if (!t || !t->col || !t->name) return px_errorf(err, PX_EINPUT, "table: empty");
  if (t->ncol < 2)
    return px_errorf(err, PX_EINPUT, "%s: %zu columns; accepted: time and at least one channel",
                     t->source, t->ncol);
  if (t->n < 2)
    return px_errorf(err, PX_EINPUT, "%s: %zu rows; accepted: at least 2", t->source, t->n);
  for (size_t j = 0; j < t->ncol; j++)
    for (size_t i = 0; i < t->n; i++)
      if (!isfinite(t->col[j][i]))
        return px_errorf(err, PX_EINPUT, "%s: row %zu column '%s' is %g; accepted: finite values",
                         t->source, i + 1, t->name[j], t->col[j][i]);
  for (size_t i = 1; i < t->n; i++)
    if (!(t->col[0][i] > t->col[0][i - 1]))
      return px_errorf(err, PX_EINPUT,
                       "%s: row %zu: time %.17g s after %.17g s; accepted: strictly increasing",
                       t->source, i + 1, t->col[0][i], t->col[0][i - 1]);
  return PX_OK;
}

int cmp_table_from_trace(const trace *tr, const char *source, cmp_table *t, px_err *err) {
  if (!tr || !t) return px_errorf(err, PX_EINPUT, "cmp_table_from_trace: no trace or table");
  int st = cmp_table_alloc(t, TR_NCOL, trace_columns, tr->n, source ? source : "trace", err);
  if (st) return st;
  for (int j = 0; j < TR_NCOL; j++)
    if (tr->n) memcpy(t->col[j], tr->col[j], tr->n * sizeof(double));
  st = cmp_table_check(t, err);
  if (st) cmp_table_free(t);
  return st;
}
