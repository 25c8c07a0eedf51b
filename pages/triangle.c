/* The triangle of a run (issue 20; docs/reports.md "The triangle"): which model stands apart,
 * from every pair of a run of three or more models, for every report format. With two models
 * there is no triangle (two models cannot say which one is off) and nothing here is written. */
#include "pages.h"
#include "pages_internal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const char *const run_triangle_kinds[6] = {"agree", "differ", "apart", "between", "mixed", "none"};

/* the smallest margin of c's criteria (NaN: none; infinite when nothing limits any) */
static double smallest_margin(const cmp_result *c) {
  double m = NAN;
  for (size_t i = 0; i < c->ncrit; i++) {
    double v = c->crit[i].margin;
    if (!isnan(v) && (isnan(m) || v < m)) m = v;
  }
  return m;
}

int run_triangle_of(const run_result *r, run_triangle *t) {
  memset(t, 0, sizeof *t);
  if (r->nmodel <= 2 || r->nmodel > CMP_TRIANGLE_MAX) return 0;
  const char *names[CMP_TRIANGLE_MAX];
  for (size_t k = 0; k < r->nmodel; k++)
    names[k] = r->model[k].ops->name;
  size_t want = r->nmodel * (r->nmodel - 1) / 2;
  if (r->npair != want) return 0;
  unsigned char seen[RUN_PAIR_MAX] = {0};
  for (size_t p = 0; p < r->npair; p++) {
    const run_pair *q = &r->pair[p];
    if (q->ref >= q->test || q->test >= r->nmodel) return 0;
    size_t i = cmp_pair_index(r->nmodel, q->ref, q->test);
    if (seen[i]++) return 0;
    const cmp_channel *h = NULL;
    for (size_t c = 0; c < q->cmp.nchan && !h; c++)
      if (strcmp(q->cmp.chan[c].name, CMP_DEFAULT_KEY) == 0) h = &q->cmp.chan[c];
    t->pair[i].pass = q->cmp.status == PX_OK;
    t->pair[i].dev = h ? h->nrmse : NAN;
    t->margin[i] = smallest_margin(&q->cmp);
    t->run_pair[i] = p;
  }
  t->npair = want;
  px_err err = {0};
  return cmp_triangle_verdict(r->nmodel, names, t->pair, &t->t, &err) == PX_OK;
}

/* ---------------------------------------------------------------- report.json */

void run_json_triangle(report_json *j, const run_result *r, const run_triangle *t) {
  report_json_key(j, "triangle");
  report_json_begin_object(j);
  report_json_kv_string(j, "sentence", t->t.sentence);
  report_json_kv_string(j, "kind", run_triangle_kinds[t->t.kind]);
  report_json_key(j, "apart"); /* the model that stands apart, or null */
  if (t->t.kind == CMP_TRI_APART)
    report_json_string(j, r->model[t->t.model].ops->name);
  else
    report_json_null(j);
  report_json_key(j, "between"); /* three models, two pairs agree: the one in both */
  if (t->t.kind == CMP_TRI_BETWEEN)
    report_json_string(j, r->model[t->t.model].ops->name);
  else
    report_json_null(j);
  report_json_kv_string(j, "deviation", CMP_DEFAULT_KEY " nrmse");
  report_json_key(j, "pairs");
  report_json_begin_array(j);
  for (size_t i = 0; i < t->npair; i++) {
    const run_pair *q = &r->pair[t->run_pair[i]];
    report_json_begin_object(j);
    report_json_kv_string(j, "reference", r->model[q->ref].ops->name);
    report_json_kv_string(j, "test", r->model[q->test].ops->name);
    report_json_kv_bool(j, "gated", q->gated);
    report_json_kv_bool(j, "agree", t->pair[i].pass);
    report_json_kv_number(j, "deviation", t->pair[i].dev);
    report_json_kv_number(j, "smallest_margin", t->margin[i]);
    report_json_end_object(j);
  }
  report_json_end_array(j);
  report_json_end_object(j);
}

/* ---------------------------------------------------------------- report.md and report.html */

const char *const run_triangle_header[RUN_TRI_COLS] = {
    "pair (test vs reference)", "role", "NRMSE of θ̈ (%)", "smallest margin (tolerance / measured)",
    "verdict"};

size_t run_triangle_rows(const run_result *r, const run_triangle *t, run_triangle_cells *c) {
  for (size_t i = 0; i < t->npair; i++) {
    const run_pair *q = &r->pair[t->run_pair[i]];
    char(*row)[64] = c->text[i];
    snprintf(row[0], 64, "%s vs %s", r->model[q->test].ops->name, r->model[q->ref].ops->name);
    snprintf(row[1], 64, "%s", q->gated ? "gated" : "information");
    if (isfinite(t->pair[i].dev))
      snprintf(row[2], 64, "%.4f", 100 * t->pair[i].dev);
    else
      snprintf(row[2], 64, "n/a");
    if (isfinite(t->margin[i]))
      snprintf(row[3], 64, "%.3g", t->margin[i]);
    else
      snprintf(row[3], 64, "%s", isnan(t->margin[i]) ? "n/a" : "unlimited");
    snprintf(row[4], 64, "%s", t->pair[i].pass ? "pass" : "fail");
    for (int k = 0; k < RUN_TRI_COLS; k++)
      c->cells[RUN_TRI_COLS * i + k] = row[k];
  }
  return t->npair;
}

int run_md_triangle(FILE *f, const run_result *r, px_err *err) {
  run_triangle t;
  if (!run_triangle_of(r, &t)) return PX_OK;
  run_triangle_cells c;
  size_t n = run_triangle_rows(r, &t, &c);
  fprintf(f, "### The triangle: which model stands apart\n\nTriangle: %s.\n\n", t.t.sentence);
  int rc = report_md_table(f, RUN_TRI_COLS, run_triangle_header, c.cells, n, err);
  if (!rc) fputc('\n', f);
  return rc;
}

void run_html_triangle(report_html *h, const run_result *r) {
  run_triangle t;
  if (!run_triangle_of(r, &t)) return;
  run_triangle_cells c;
  size_t n = run_triangle_rows(r, &t, &c);
  char buf[1100];
  snprintf(buf, sizeof buf, "Triangle: %s.", t.t.sentence);
  report_html_paragraph(h, buf);
  report_html_table(h,
                    "The triangle: every pair's NRMSE of θ̈, smallest criterion margin and "
                    "verdict (a pair agrees when it passes every criterion)",
                    RUN_TRI_COLS, run_triangle_header, c.cells, n);
}

/* ---------------------------------------------------------------- junit.xml */

size_t run_junit_triangle_props(const run_result *r, run_triangle *t, report_kv *props) {
  if (!run_triangle_of(r, t)) return 0;
  props[0] = (report_kv){"triangle", t->t.sentence};
  props[1] = (report_kv){"triangle_kind", run_triangle_kinds[t->t.kind]};
  props[2] = (report_kv){"triangle_apart",
                         t->t.kind == CMP_TRI_APART ? r->model[t->t.model].ops->name : "none"};
  return RUN_JUNIT_TRIPROPS;
}
