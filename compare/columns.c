/* cmp_check_columns: what a comparison would refuse about its columns, and the columns it
 * reads, from the two headers alone (before any row is read). The same matching and gate
 * resolution as cmp_compare (match.c, verdict.c), on tables that have names and no rows. */
#include "compare_internal.h"

#include <stdlib.h>
#include <string.h>

/* the state read at a divergence (divergence.c), kept when a trace has it */
static const char *const state_cols[] = {"theta_rad", "phi_rad", "tire_force_N"};

static void keep_state(const cmp_table *t, const cmp_options *o, int test_side,
                       unsigned char *keep) {
  for (size_t s = 0; s < sizeof state_cols / sizeof state_cols[0]; s++) {
    const char *col = state_cols[s];
    for (int i = 0; test_side && i < o->nmap; i++)
      if (!strcmp(o->map[i].ours, state_cols[s])) col = o->map[i].theirs;
    int j = cmp_table_find(t, col);
    if (j > 0) keep[j] = 1;
  }
}

/* t as seen from its header: a shallow copy whose source is "FILE:LINE" (the header's line)
 * when t was read from a file, so that every refusal below is located there */
static void at_header(const cmp_table *t, cmp_table *copy) {
  char where[32];
  *copy = *t;
  if (!t->hdr_line) return;
  int w = snprintf(where, sizeof where, ":%zu", t->hdr_line);
  size_t at = strlen(copy->source), room = sizeof copy->source - 1 - (size_t)w;
  memcpy(copy->source + (at < room ? at : room), where, (size_t)w + 1);
  copy->hdr_line = 0; /* the line is in the name now */
}

int cmp_check_columns(const cmp_table *ref_file, const cmp_table *test_file, const cmp_options *opt,
                      unsigned char *keep_ref, unsigned char *keep_test, px_err *err) {
  cmp_table ref_at, test_at, *ref = &ref_at, *test = &test_at;
  at_header(ref_file, &ref_at);
  at_header(test_file, &test_at);
  cmp_result res;
  cmp_match m = {0};
  cmp_gate *gates = NULL;
  cmp_options dflt;
  int ng = 0, st;
  if (!opt) cmp_options_init(&dflt, NULL), opt = &dflt;
  cmp_result_init(&res);
  snprintf(res.ref_source, sizeof res.ref_source, "%s", ref->source);
  snprintf(res.test_source, sizeof res.test_source, "%s", test->source);
  if ((st = cmp_match_columns(ref, test, opt, &res, &m, err))) goto cleanup;
  int cap = (int)m.nch * CMP_K_N + CMP_MAX_GATES;
  res.chan = calloc(m.nch ? m.nch : 1, sizeof *res.chan);
  gates = malloc((size_t)cap * sizeof *gates);
  if (!res.chan || !gates) {
    st = px_errorf(err, PX_ERUN, "compare: out of memory checking the columns of %s", test->source);
    goto cleanup;
  }
  res.nchan = m.nch;
  for (size_t c = 0; c < m.nch; c++)
    snprintf(res.chan[c].name, CMP_NAME_MAX, "%s", ref->name[m.rcol[c]]);
  if ((st = cmp_resolve_gates(ref, test, opt, &res, gates, cap, &ng, err))) goto cleanup;
  keep_ref[0] = keep_test[0] = 1;
  for (size_t c = 0; c < m.nch; c++)
    keep_ref[m.rcol[c]] = keep_test[m.tcol[c]] = 1;
  keep_state(ref, opt, 0, keep_ref);
  keep_state(test, opt, 1, keep_test);
cleanup:
  cmp_match_free(&m);
  cmp_result_free(&res);
  free(gates);
  return st;
}
