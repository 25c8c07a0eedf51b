/* sweep.csv (one row per case, in ascending case id) and junit.xml (one test case per case,
 * named by its swept values). */
#include "exec_internal.h"
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- sweep.csv */

static void csv_text(FILE *f, const char *s) {
  if (!strpbrk(s, ",\"\n\r")) {
    fputs(s, f);
    return;
  }
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"') fputc('"', f);
    fputc(*s == '\n' || *s == '\r' ? ' ' : *s, f);
  }
  fputc('"', f);
}

static void csv_num(FILE *f, double v) {
  char b[40];
  if (!isfinite(v)) return; /* an empty cell: not measured */
  report_fmt_g17(b, v);
  fputs(b, f);
}

/* the models after the first two, the union over the cases in first-seen order: their
 * columns NAME_steps and t_NAME_s follow t_case_s */
static int extra_models(const sweep_table *t, const char *names[SWEEP_EXTRA_MAX]) {
  int n = 0;
  for (int i = 0; i < t->ncases; i++)
    for (int m = 0; m < t->cases[i].nextra; m++) {
      int k = 0;
      while (k < n && strcmp(names[k], t->cases[i].extra_name[m]) != 0)
        k++;
      if (k == n && n < SWEEP_EXTRA_MAX) names[n++] = t->cases[i].extra_name[m];
    }
  return n;
}

static void csv_header(FILE *f, const sweep_table *t) {
  fputs("case_id", f);
  for (int k = 0; k < t->plan->nfactors; k++)
    fprintf(f, ",%s", t->plan->keys[k]);
  for (int c = 0; c < t->ncol; c++)
    fprintf(f, ",%s.%s,%s.%s_pass", t->col[c].channel, t->col[c].name, t->col[c].channel,
            t->col[c].name);
  fputs(",status,exit_status", f);
  for (int k = 0; k < SWEEP_NSTAT; k++)
    fprintf(f, ",%s", sweep_stat_names[k]);
  for (int k = 0; k < SWEEP_NTIME; k++)
    fprintf(f, ",t_%s", sweep_time_names[k]);
  const char *extra[SWEEP_EXTRA_MAX];
  int nx = extra_models(t, extra);
  for (int k = 0; k < nx; k++)
    fprintf(f, ",%s_steps,t_%s_s", extra[k], extra[k]);
  fputs(",message\n", f);
}

static void csv_row(FILE *f, const sweep_table *t, int i) {
  const sweep_case *c = &t->cases[i];
  const char *const *sets = sweep_case_sets(t->plan, i);
  fprintf(f, "%d", i);
  for (int k = 0; k < t->plan->nfactors; k++) {
    fputc(',', f);
    csv_text(f, strchr(sets[k], '=') + 1);
  }
  for (int col = 0; col < t->ncol; col++) {
    int k = t->colidx[i * t->ncol + col];
    fputc(',', f);
    if (k >= 0) csv_num(f, c->crit[k].measured);
    fprintf(f, ",%s", k < 0 ? "" : c->crit[k].pass ? "pass" : "fail");
  }
  fprintf(f, ",%s,", c->present ? sweep_status_name(c->status) : "missing");
  if (c->present) fprintf(f, "%d", c->status);
  for (int k = 0; k < SWEEP_NSTAT; k++) {
    fputc(',', f);
    if (c->present && c->stat[k] >= 0) csv_num(f, c->stat[k]);
  }
  for (int k = 0; k < SWEEP_NTIME; k++) {
    fputc(',', f);
    if (c->present) csv_num(f, t->det ? 0.0 : c->time_s[k]);
  }
  const char *extra[SWEEP_EXTRA_MAX];
  int nx = extra_models(t, extra);
  for (int k = 0; k < nx; k++) {
    int m = 0;
    while (m < c->nextra && strcmp(c->extra_name[m], extra[k]) != 0)
      m++;
    int have = c->present && m < c->nextra;
    fputc(',', f);
    if (have && c->extra_steps[m] >= 0) csv_num(f, c->extra_steps[m]);
    fputc(',', f);
    if (have) csv_num(f, t->det ? 0.0 : c->extra_time_s[m]);
  }
  fputc(',', f);
  csv_text(f, c->message);
  fputc('\n', f);
}

int sweep_write_csv(const sweep_table *t, const char *path, px_err *err) {
  px_out o;
  int rc = px_out_open(&o, path, err);
  if (rc) return rc;
  csv_header(o.f, t);
  for (int i = 0; i < t->ncases; i++)
    csv_row(o.f, t, i);
  return px_out_finish(&o, PX_OK, err);
}

/* ---------------------------------------------------------------- junit.xml */

int sweep_write_junit(const sweep_table *t, const char *path, px_err *err) {
  report_case *cases = calloc((size_t)t->ncases + 1, sizeof *cases);
  char(*store)[1024] = calloc((size_t)t->ncases * 2 + 1, sizeof *store);
  char classname[512];
  int rc = PX_OK;
  if (!cases || !store) {
    rc = px_errorf(err, PX_ERUN, "sweep: no memory");
    goto cleanup;
  }
  snprintf(classname, sizeof classname, "pitchx.sweep");
  for (int i = 0; i < t->ncases; i++) {
    const sweep_case *c = &t->cases[i];
    sweep_case_name(t->plan, i, store[2 * i], sizeof store[0]);
    /* measured and tolerance: the case's criterion with the smallest margin */
    int w = -1;
    for (int k = 0; k < c->ncrit; k++)
      if (c->crit[k].gated && (w < 0 || c->crit[k].margin < c->crit[w].margin)) w = k;
    if (!c->present)
      snprintf(store[2 * i + 1], sizeof store[0], "missing: the case has no result");
    else if (c->status == PX_OK || c->status == PX_FAIL)
      snprintf(store[2 * i + 1], sizeof store[0], "%s; smallest margin %s.%s %.3gx%s%s",
               sweep_status_name(c->status), w >= 0 ? c->crit[w].channel : "",
               w >= 0 ? c->crit[w].name : "", w >= 0 ? c->crit[w].margin : NAN,
               c->message[0] ? ": " : "", c->message);
    else
      snprintf(store[2 * i + 1], sizeof store[0], "error: %s", c->message);
    cases[i] = (report_case){classname,
                             store[2 * i],
                             c->present && c->status == PX_OK,
                             w >= 0 ? c->crit[w].measured : NAN,
                             w >= 0 ? c->crit[w].tolerance : NAN,
                             w >= 0 ? c->crit[w].unit : "1",
                             store[2 * i + 1],
                             t->det || !c->present ? 0 : c->time_s[SWEEP_NTIME - 1],
                             0,
                             !c->present || (c->status != PX_OK && c->status != PX_FAIL),
                             NULL};
  }
  px_out o;
  if ((rc = px_out_open(&o, path, err))) goto cleanup;
  report_kv props[] = {{"sweep", t->spec->name},
                       {"base", t->spec->base},
                       {"design", sweep_design_names[t->spec->design]}};
  report_suite s = {"sweep", cases, (size_t)t->ncases, props, 3};
  rc = report_junit_write_suites(o.f, "pitchx", &s, 1, t->det ? 0 : time(NULL), t->det, err);
  rc = px_out_finish(&o, rc, err);
cleanup:
  free(cases);
  free(store);
  return rc;
}
