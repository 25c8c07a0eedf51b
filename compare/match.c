/* Matching: the test trace's column "theirs" is renamed "ours" for every map entry, then
 * multiplied by the scale entry of that name; channels are the reference's non-time columns
 * whose name the test trace then has, in the reference's order. */
#include "compare_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* "a, b, c" of a table's names (truncated), for messages */
const char *cmp_name_list(const cmp_table *t, char *buf, size_t cap) {
  size_t o = 0;
  buf[0] = 0;
  for (size_t j = 0; j < t->ncol && o + 8 < cap; j++) {
    int w = snprintf(buf + o, cap - o, "%s%s", j ? ", " : "", t->name[j]);
    if (w < 0 || (size_t)w >= cap - o) {
      snprintf(buf + (cap > 4 ? cap - 4 : 0), 4, "...");
      break;
    }
    o += (size_t)w;
  }
  return buf;
}

static int add_left(cmp_result *r, const char *name, int side) {
  cmp_left_out *l = realloc(r->left, (r->nleft + 1) * sizeof *l);
  if (!l) return PX_ERUN;
  r->left = l;
  snprintf(l[r->nleft].name, CMP_NAME_MAX, "%s", name);
  l[r->nleft].side = side;
  r->nleft++;
  return PX_OK;
}

void cmp_match_free(cmp_match *m) {
  free(m->rcol);
  free(m->tcol);
  free(m->tscale);
  free(m->tname);
  memset(m, 0, sizeof *m);
}

static int apply_map(const cmp_table *ref, const cmp_table *test, const cmp_map *m,
                     const char **tname, px_err *err) {
  char lb[1024];
  int jt = cmp_table_find(test, m->theirs), jr = cmp_table_find(ref, m->ours);
  if (jt < 0)
    return px_errorf(err, PX_EINPUT,
                     "map '%s=%s': the test trace %s has no column '%s'; accepted (its columns): "
                     "%s",
                     m->ours, m->theirs, test->source, m->theirs, cmp_name_list(test, lb, 900));
  if (jr < 0)
    return px_errorf(err, PX_EINPUT,
                     "map '%s=%s': the reference %s has no column '%s'; accepted (its columns): "
                     "%s",
                     m->ours, m->theirs, ref->source, m->ours, cmp_name_list(ref, lb, 900));
  if (jt == 0 || jr == 0)
    return px_errorf(err, PX_EINPUT,
                     "map '%s=%s': time columns are matched by position; accepted: maps of "
                     "channels only (scale time with --time-scale)",
                     m->ours, m->theirs);
  int clash = cmp_table_find(test, m->ours);
  if (clash > 0 && clash != jt)
    return px_errorf(err, PX_EINPUT,
                     "map '%s=%s': the test trace %s already has a column '%s'; accepted: a map "
                     "onto a name the test trace does not use",
                     m->ours, m->theirs, test->source, m->ours);
  tname[jt] = m->ours;
  return PX_OK;
}

static int apply_scale(const cmp_table *test, const cmp_scale *s, const char **tname,
                       double *tscale, px_err *err) {
  char lb[1024];
  size_t j = 1;
  while (j < test->ncol && strcmp(tname[j], s->ours))
    j++;
  if (j < test->ncol) {
    tscale[j] = s->factor;
    return PX_OK;
  }
  /* the list names exactly what --scale accepts: the channels after mapping (not time) */
  size_t o = 0;
  lb[0] = 0;
  for (size_t k = 1; k < test->ncol && o + 8 < 900; k++) {
    int w = snprintf(lb + o, 900 - o, "%s%s", k > 1 ? ", " : "", tname[k]);
    if (w < 0 || (size_t)w >= 900 - o) break;
    o += (size_t)w;
  }
  if (j == test->ncol && cmp_table_find(test, s->ours) == 0)
    return px_errorf(err, PX_EINPUT,
                     "scale '%s=%g': '%s' is the time column of %s; accepted: --time-scale %g "
                     "for time, or one of its channels: %s",
                     s->ours, s->factor, s->ours, test->source, s->factor, lb);
  return px_errorf(err, PX_EINPUT,
                   "scale '%s=%g': the test trace %s has no channel '%s' after mapping; "
                   "accepted (its channels after mapping): %s",
                   s->ours, s->factor, test->source, s->ours, lb);
}

int cmp_match_columns(const cmp_table *ref, const cmp_table *test, const cmp_options *o,
                      cmp_result *res, cmp_match *m, px_err *err) {
  char lb[1024], lb2[1024];
  int st = PX_OK;
  int *used = NULL;
  memset(m, 0, sizeof *m);
  m->tname = calloc(test->ncol, sizeof *m->tname);
  m->tscale = malloc(test->ncol * sizeof *m->tscale);
  m->rcol = malloc(ref->ncol * sizeof *m->rcol);
  m->tcol = malloc(ref->ncol * sizeof *m->tcol);
  used = calloc(test->ncol, sizeof *used);
  if (!m->tname || !m->tscale || !m->rcol || !m->tcol || !used) goto nomem;
  for (size_t j = 0; j < test->ncol; j++)
    m->tname[j] = test->name[j], m->tscale[j] = 1.0;
  for (int i = 0; i < o->nmap && !st; i++)
    st = apply_map(ref, test, &o->map[i], m->tname, err);
  for (int i = 0; i < o->nscale && !st; i++)
    st = apply_scale(test, &o->scale[i], m->tname, m->tscale, err);
  if (st) goto cleanup;
  for (size_t jr = 1; jr < ref->ncol; jr++) {
    size_t jt = 1;
    while (jt < test->ncol && strcmp(m->tname[jt], ref->name[jr]))
      jt++;
    if (jt < test->ncol) {
      m->rcol[m->nch] = (int)jr;
      m->tcol[m->nch++] = (int)jt;
      used[jt] = 1;
    } else if (add_left(res, ref->name[jr], CMP_SIDE_REF)) {
      goto nomem;
    }
  }
  for (size_t j = 0; j < ref->ndropped; j++) /* not kept by the reader: not compared */
    if (add_left(res, ref->dropped[j], CMP_SIDE_REF)) goto nomem;
  for (size_t jt = 1; jt < test->ncol; jt++)
    if (!used[jt] && add_left(res, test->name[jt], CMP_SIDE_TEST)) goto nomem;
  for (size_t j = 0; j < test->ndropped; j++)
    if (add_left(res, test->dropped[j], CMP_SIDE_TEST)) goto nomem;
  if (m->nch == 0)
    st = px_errorf(err, PX_EINPUT,
                   "no column of the test trace %s (%s) matches the reference %s (%s); "
                   "accepted: equal names, or a map ours=theirs",
                   test->source, cmp_name_list(test, lb, 480), ref->source,
                   cmp_name_list(ref, lb2, 480));
  goto cleanup;
nomem:
  st = px_errorf(err, PX_ERUN, "compare: out of memory matching %s with %s", ref->source,
                 test->source);
cleanup:
  free(used);
  if (st) cmp_match_free(m);
  return st;
}
