/* The combined page of `pitchx paper`: both readings of the torsion stiffness side by side
 * with the paper's own figures, as report.md, junit.xml, report.json and report.html. */
#include "pages_internal.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

/* the paper's own figures: equations (MATLAB) against MSC.ADAMS, Section 5 */
static const double paper_peak[2] = {42.04, 42.23}, paper_rms[2] = {5.99, 6.01};

/* The page's opening paragraph, from what was run: speed, duration, course and each
 * reading's torsion stiffness (a --set applies to both readings, and may make them equal). */
static void paper_intro(const run_result *r[2], char *buf, size_t n) {
  const cfg_config *c0 = &r[0]->cfg, *c1 = &r[1]->cfg;
  int apg = c1->terrain.profile == CFG_PROF_APG;
  const model_ops *ref = r[1]->model[0].ops, *test = r[1]->model[1].ops;
  const char *lib = MODEL_OP2(ref, library) ? ref->library : ref->name;
  int size = snprintf(
      buf, n,
      "This page reproduces the validation of Devesh, Manigandan, Banerjee and Mailan, "
      "'Development of sprung mass non-linear mathematical model of pitch dynamics with trailing "
      "arm suspension': the paper's equations (1)-(4) integrated with %s (our %s model, the "
      "reference) against the same station in the %s model (%s; our stand-in for MSC.ADAMS, "
      "the test), at %.4g km/h for %.4g s on the %s profile%s. The comparable quantity is the "
      "model-to-model deviation, theirs (equations against ADAMS) beside ours (equations "
      "against %s). The paper prints the torsion stiffness as 10.05 Nm/rad, which cannot hold "
      "the station up; ",
      lib, ref->name, test->name, test->summary, c1->terrain.speed_kmh, c1->run.duration_s,
      cfg_profile_names[c1->terrain.profile],
      apg ? " (the paper's APG profile is not published, so our absolute figures are not "
            "theirs: the built-in apg course, the measured KRC 1.5-inch RMS course, is a "
            "stand-in)"
          : "",
      test->name);
  if (size < 0 || (size_t)size >= n) return;
  if (c0->vehicle.station[0].k == 10.05 && c1->vehicle.station[0].k == 10050.0)
    snprintf(buf + size, n - (size_t)size,
             "we run it as printed (paper) and as 10.05 kN m/rad (paper-knm, the gated "
             "reading).");
  else
    snprintf(buf + size, n - (size_t)size,
             "this page's readings were run at %.6g N m/rad (paper) and %.6g N m/rad "
             "(paper-knm, the gated reading), as the --set overrides gave them%s.",
             c0->vehicle.station[0].k, c1->vehicle.station[0].k,
             c0->vehicle.station[0].k == c1->vehicle.station[0].k
                 ? ", so the two readings are the same station"
                 : "");
}

typedef struct row_cells {
  char c[7][96];
} row_cells;

static size_t table_rows(const run_result *r[2], row_cells *rows) {
  size_t n = 0;
  for (int q = 0; q < 2; q++) {
    row_cells *p = &rows[n++];
    snprintf(p->c[0], 96, "the paper: MATLAB vs MSC.ADAMS");
    snprintf(p->c[1], 96, "%s",
             q == 0 ? "peak pitch acceleration |θ̈| (rad/s²)" : "RMS pitch acceleration θ̈ (rad/s²)");
    const double *v = q == 0 ? paper_peak : paper_rms;
    snprintf(p->c[2], 96, "%.2f", v[0]);
    snprintf(p->c[3], 96, "%.2f", v[1]);
    snprintf(p->c[4], 96, "%+.2f %%", 100 * (v[1] - v[0]) / v[0]);
    snprintf(p->c[5], 96, "%.2f %%", q == 0 ? 0.45 : 0.33);
    snprintf(p->c[6], 96, "published");
  }
  for (int k = 1; k >= 0; k--) {
    const run_result *x = r[k];
    for (size_t pi = 0; pi < x->npair; pi++) {
      const run_pair *pr = &x->pair[pi];
      const cmp_channel *h = NULL;
      for (size_t i = 0; i < pr->cmp.nchan && !h; i++)
        if (strcmp(pr->cmp.chan[i].name, "theta_ddot_rad_s2") == 0) h = &pr->cmp.chan[i];
      for (int q = 0; q < 2; q++) {
        row_cells *p = &rows[n++];
        snprintf(p->c[0], 96, "pitchx %s: %s vs %s%s", x->cfg.name, x->model[pr->ref].ops->name,
                 x->model[pr->test].ops->name, k == 0 || !pr->gated ? " (information)" : "");
        snprintf(p->c[1], 96, "%s",
                 q == 0 ? "peak pitch acceleration |θ̈| (rad/s²)"
                        : "RMS pitch acceleration θ̈ (rad/s²)");
        double a = h ? (q == 0 ? h->ref_peak_abs : h->ref_rms) : NAN;
        double o = h ? (q == 0 ? h->test_peak_abs : h->test_rms) : NAN;
        double d = h ? (q == 0 ? h->peak_rel : h->rms_rel) : NAN;
        snprintf(p->c[2], 96, "%.4f", a);
        snprintf(p->c[3], 96, "%.4f", o);
        snprintf(p->c[4], 96, "%+.4f %%", 100 * d);
        snprintf(p->c[5], 96, "%.2f %%",
                 100 * (q == 0 ? x->cfg.compare.peak_tol_rel : x->cfg.compare.rms_tol_rel));
        int pass = fabs(d) <= (q == 0 ? x->cfg.compare.peak_tol_rel : x->cfg.compare.rms_tol_rel);
        snprintf(p->c[6], 96, "%s", pass ? "pass" : "fail");
      }
    }
  }
  return n;
}

/* With more than two models: a column per engine beside the paper's MATLAB and ADAMS
 * figures (the first engine's under ADAMS), a deviation column per engine, then tolerance and
 * verdict (every engine's peak or RMS within it); rows: the paper's two, then two per reading
 * from each engine's pair with the reference. The engine pairs are in the lines below the
 * table and in the triangle. */
#define WIDE_MAX (2 * RUN_MODEL_MAX + 3)
typedef struct wide_cells {
  char c[WIDE_MAX][96];
} wide_cells;
typedef struct wide_head {
  char text[WIDE_MAX][96];
  const char *head[WIDE_MAX];
  size_t ncol;
} wide_head;

/* the pair of engine m against the reference in x, NULL when none */
static const run_pair *ref_pair(const run_result *x, size_t m) {
  for (size_t p = 0; p < x->npair; p++)
    if (x->pair[p].ref == 0 && x->pair[p].test == m) return &x->pair[p];
  return NULL;
}

static void wide_header(const run_result *x, wide_head *h) {
  size_t n = x->nmodel, c = 0;
  snprintf(h->text[c++], 96, "reading");
  snprintf(h->text[c++], 96, "quantity");
  snprintf(h->text[c++], 96, "equations (MATLAB / %s)", x->model[0].ops->name);
  snprintf(h->text[c++], 96, "MBD (ADAMS / %s)", x->model[1].ops->name);
  for (size_t m = 2; m < n; m++)
    snprintf(h->text[c++], 96, "%s", x->model[m].ops->name);
  snprintf(h->text[c++], 96, "deviation (ADAMS / %s)", x->model[1].ops->name);
  for (size_t m = 2; m < n; m++)
    snprintf(h->text[c++], 96, "deviation (%s)", x->model[m].ops->name);
  snprintf(h->text[c++], 96, "tolerance");
  snprintf(h->text[c++], 96, "verdict");
  h->ncol = c;
  for (size_t i = 0; i < c; i++)
    h->head[i] = h->text[i];
}

static size_t wide_rows(const run_result *r[2], wide_cells *rows) {
  size_t n = 0, nm = r[1]->nmodel;
  for (int q = 0; q < 2; q++) {
    wide_cells *p = &rows[n++];
    size_t c = 0;
    const double *v = q == 0 ? paper_peak : paper_rms;
    snprintf(p->c[c++], 96, "the paper: MATLAB vs MSC.ADAMS");
    snprintf(p->c[c++], 96, "%s",
             q == 0 ? "peak pitch acceleration |θ̈| (rad/s²)" : "RMS pitch acceleration θ̈ (rad/s²)");
    snprintf(p->c[c++], 96, "%.2f", v[0]);
    snprintf(p->c[c++], 96, "%.2f", v[1]);
    for (size_t m = 2; m < nm; m++)
      snprintf(p->c[c++], 96, "-");
    snprintf(p->c[c++], 96, "%+.2f %%", 100 * (v[1] - v[0]) / v[0]);
    for (size_t m = 2; m < nm; m++)
      snprintf(p->c[c++], 96, "-");
    snprintf(p->c[c++], 96, "%.2f %%", q == 0 ? 0.45 : 0.33);
    snprintf(p->c[c++], 96, "published");
  }
  for (int k = 1; k >= 0; k--) {
    const run_result *x = r[k];
    double tol[2] = {x->cfg.compare.peak_tol_rel, x->cfg.compare.rms_tol_rel};
    for (int q = 0; q < 2; q++) {
      wide_cells *p = &rows[n++];
      size_t c = 0;
      double val[RUN_MODEL_MAX], dev[RUN_MODEL_MAX];
      int pass = 1;
      for (size_t m = 0; m < nm; m++)
        val[m] = dev[m] = NAN;
      for (size_t m = 1; m < nm; m++) {
        const run_pair *pr = ref_pair(x, m);
        const cmp_channel *h = NULL;
        for (size_t i = 0; pr && i < pr->cmp.nchan && !h; i++)
          if (strcmp(pr->cmp.chan[i].name, "theta_ddot_rad_s2") == 0) h = &pr->cmp.chan[i];
        if (h && m == 1) val[0] = q == 0 ? h->ref_peak_abs : h->ref_rms;
        if (h) val[m] = q == 0 ? h->test_peak_abs : h->test_rms;
        if (h) dev[m] = q == 0 ? h->peak_rel : h->rms_rel;
        pass = pass && fabs(dev[m]) <= tol[q];
      }
      snprintf(p->c[c++], 96, "pitchx %s%s", x->cfg.name, k == 0 ? " (information)" : " (gated)");
      snprintf(p->c[c++], 96, "%s",
               q == 0 ? "peak pitch acceleration |θ̈| (rad/s²)"
                      : "RMS pitch acceleration θ̈ (rad/s²)");
      for (size_t m = 0; m < nm; m++)
        snprintf(p->c[c++], 96, "%.4f", val[m]);
      for (size_t m = 1; m < nm; m++)
        snprintf(p->c[c++], 96, "%+.4f %%", 100 * dev[m]);
      snprintf(p->c[c++], 96, "%.2f %%", 100 * tol[q]);
      snprintf(p->c[c++], 96, "%s", pass ? "pass" : "fail");
    }
  }
  return n;
}

/* the seven columns of the two-model table, its two models named by their tables */
static void narrow_header(const run_result *x, wide_head *h) {
  static const char *const fixed[7] = {"reading",   "quantity",  NULL,     NULL,
                                       "deviation", "tolerance", "verdict"};
  for (int c = 0; c < 7; c++)
    snprintf(h->text[c], 96, "%s", fixed[c] ? fixed[c] : "");
  snprintf(h->text[2], 96, "equations (MATLAB / %s)", x->model[0].ops->name);
  snprintf(h->text[3], 96, "MBD (ADAMS / %s)", x->model[1].ops->name);
  for (int c = 0; c < 7; c++)
    h->head[c] = h->text[c];
  h->ncol = 7;
}

/* report.md: the table of the paper's figures beside ours */
static int write_md(const run_result *r[2], const char *dir, size_t ncol, const char *const *head,
                    const char *const *cells, size_t nrows, px_err *err) {
  px_out o;
  int rc = run_out_open(&o, dir, "report.md", err);
  if (rc) return rc;
  char intro[2048];
  paper_intro(r, intro, sizeof intro);
  fprintf(o.f, "## pitchx paper: %s\n\n%s\n\n", r[1]->verdict == PX_OK ? "PASS" : "FAIL", intro);
  rc = report_md_table(o.f, ncol, head, cells, nrows, err);
  if (rc) return px_out_finish(&o, rc, err);
  for (int k = 1; k >= 0; k--) {
    char words[2048];
    for (size_t p = 0; p < r[k]->npair; p++) {
      const run_pair *q = &r[k]->pair[p];
      const char *rn = r[k]->model[q->ref].ops->name, *tn = r[k]->model[q->test].ops->name;
      char who[160] = ""; /* two models: the pair as before; more: every pair named alike */
      if (r[k]->nmodel > 2)
        snprintf(who, sizeof who, " %s vs %s (%s)", tn, rn,
                 k && q->gated ? "gated" : "information");
      run_failing_words(&q->cmp, words, sizeof words);
      fprintf(o.f, "\n- %s%s%s: %s.", r[k]->cfg.name, k ? "" : " (information)", who, words);
      if (run_divergence_sentence(&q->cmp, rn, tn, words, sizeof words)) fprintf(o.f, " %s", words);
    }
    run_triangle t;
    if (r[k]->nmodel > 2 && run_triangle_of(r[k], &t))
      fprintf(o.f, "\n- %s%s triangle: %s.", r[k]->cfg.name, k ? "" : " (information)",
              t.t.sentence);
  }
  fputc('\n', o.f);
  char ver[512];
  fprintf(o.f, "\npitchx %s, %s. Per reading: `paper/`, `paper-knm/`.\n", px_version(),
          run_versions_words(ver, sizeof ver));
  return px_out_commit(&o, err);
}

/* junit.xml: paper-knm gated; the printed reading as information: every case <skipped>, its
 * real verdict in the sentence, so no consumer counts it as passed */
static int write_junit(const run_result *r[2], const char *dir, int det, px_err *err) {
  run_case_text *text[2] = {NULL, NULL};
  report_case *cases[2] = {NULL, NULL};
  size_t nc[2] = {0, 0};
  int rc = PX_OK;
  for (int k = 0; k < 2 && !rc; k++) {
    size_t max = RUN_JUNIT_PAIR_CASES * (r[k]->npair ? r[k]->npair : 1);
    text[k] = calloc(max, sizeof *text[k]);
    cases[k] = calloc(max, sizeof *cases[k]);
    if (!text[k] || !cases[k])
      rc = px_errorf(err, PX_ERUN, "report: out of memory");
    else
      nc[k] = run_junit_cases(r[k], cases[k], max, text[k], k == 0, det);
  }
  report_kv all[2][RUN_JUNIT_MAXPROPS + RUN_JUNIT_TRIPROPS];
  size_t np[2];
  run_triangle tri[2];
  for (int k = 0; k < 2; k++) { /* config and source are the readings' own */
    np[k] = run_junit_props(all[k], "", "");
    if (r[k]->nmodel > 2) np[k] += run_junit_triangle_props(r[k], &tri[k], all[k] + np[k]);
  }
  report_suite suites[2] = {{"paper-knm", cases[1], nc[1], all[1] + 2, np[1] - 2},
                            {"paper (information)", cases[0], nc[0], all[0] + 2, np[0] - 2}};
  px_out o;
  if (!rc && !(rc = run_out_open(&o, dir, "junit.xml", err))) {
    rc = report_junit_write_suites(o.f, "pitchx paper", suites, 2, det ? 0 : time(NULL), det, err);
    rc = px_out_finish(&o, rc, err);
  }
  for (int k = 0; k < 2; k++) {
    free(text[k]);
    free(cases[k]);
  }
  return rc;
}

/* report.json: paper-knm's report, plus both readings' comparisons */
static int write_json(const run_result *r[2], const char *dir, int det, px_err *err) {
  px_out o;
  report_json j;
  int rc = run_json_open(&o, &j, dir, err);
  if (rc) return rc;
  run_json_header(&j, "paper", det);
  run_json_outcome(&j, r[1]->verdict); /* the gated reading's */
  run_json_run_members(&j, r[1], det);
  report_json_key(&j, "readings");
  report_json_begin_array(&j);
  for (int k = 1; k >= 0; k--) {
    report_json_begin_object(&j);
    report_json_kv_string(&j, "name", r[k]->cfg.name);
    report_json_kv_bool(&j, "gated", k == 1);
    report_json_kv_string(&j, "verdict", r[k]->pair[0].cmp.status == PX_OK ? "pass" : "fail");
    report_json_key(&j, "comparison");
    run_json_comparison(&j, &r[k]->pair[0].cmp);
    if (r[k]->nmodel > 2) run_json_more_comparisons(&j, r[k]);
    run_triangle t;
    if (r[k]->nmodel > 2 && run_triangle_of(r[k], &t)) run_json_triangle(&j, r[k], &t);
    report_json_end_object(&j);
  }
  report_json_end_array(&j);
  report_json_key(&j, "paper_figures");
  report_json_begin_object(&j);
  report_json_kv_number(&j, "peak_theta_ddot_equations_rad_s2", paper_peak[0]);
  report_json_kv_number(&j, "peak_theta_ddot_adams_rad_s2", paper_peak[1]);
  report_json_kv_number(&j, "rms_theta_ddot_equations_rad_s2", paper_rms[0]);
  report_json_kv_number(&j, "rms_theta_ddot_adams_rad_s2", paper_rms[1]);
  report_json_end_object(&j);
  report_json_end_object(&j);
  rc = report_json_finish(&j, err);
  return px_out_finish(&o, rc, err);
}

/* report.html: the table, then each reading's page section with its figures */
static int write_html(const run_result *r[2], const char *dir, size_t ncol, const char *const *head,
                      const char *const *cells, size_t nrows, px_err *err) {
  px_out o;
  report_html h;
  int rc = run_html_open(&o, &h, dir, "pitchx paper: the validation reproduced", err);
  if (rc) return rc;
  char words[2048], banner[2200];
  run_failing_words(&r[1]->pair[0].cmp, words, sizeof words);
  snprintf(banner, sizeof banner, "paper-knm (gated): %s%s", words,
           r[1]->verdict == PX_OK ? ", the paper's peak and RMS agreement among them" : "");
  report_html_verdict(&h, r[1]->verdict == PX_OK, banner);
  char intro[2048];
  paper_intro(r, intro, sizeof intro);
  report_html_paragraph(&h, intro);
  report_html_table(&h, "The paper's figures beside ours", ncol, head, cells, nrows);
  for (int k = 1; k >= 0; k--) { /* three models or more: each reading's triangle */
    run_triangle t;
    if (r[k]->nmodel <= 2 || !run_triangle_of(r[k], &t)) continue;
    snprintf(banner, sizeof banner, "%s%s triangle: %s.", r[k]->cfg.name, k ? "" : " (information)",
             t.t.sentence);
    report_html_paragraph(&h, banner);
  }
  char ver[512];
  char libs[400];
  snprintf(ver, sizeof ver, "pitchx %s, %s.", px_version(), run_versions_words(libs, sizeof libs));
  report_html_paragraph(&h, ver);
  for (int k = 1; k >= 0; k--) {
    run_figs figs;
    char head[256];
    snprintf(head, sizeof head, "%s: k = %.6g N m/rad%s", r[k]->cfg.name,
             r[k]->cfg.vehicle.station[0].k,
             k == 0 ? (r[k]->cfg.vehicle.station[0].k == 10.05 ? " as printed (information)"
                                                               : " (information)")
                    : " (gated)");
    report_html_heading(&h, 2, head);
    if ((rc = run_figures(r[k], &figs, err))) {
      px_out_abort(&o);
      return rc;
    }
    run_html_reading(&h, r[k], &figs, 3);
    run_figs_free(&figs);
  }
  rc = report_html_end(&h, err);
  return px_out_finish(&o, rc, err);
}

int run_write_paper(const run_result *printed, const run_result *knm, const char *dir, int det,
                    px_err *err) {
  const run_result *r[2] = {printed, knm};
  int wide = knm->nmodel > 2 && printed->nmodel == knm->nmodel; /* a column per engine */
  size_t maxrows = wide ? 6 : 2 + 2 * (printed->npair + knm->npair);
  size_t ncol = 7;
  row_cells *rows = wide ? NULL : calloc(maxrows, sizeof *rows);
  wide_cells *wrows = wide ? calloc(maxrows, sizeof *wrows) : NULL;
  const char **cells = calloc(maxrows * WIDE_MAX, sizeof *cells);
  static wide_head wh;
  if ((!rows && !wrows) || !cells) {
    free(rows);
    free(wrows);
    free(cells);
    return px_errorf(err, PX_ERUN, "paper: out of memory for the table");
  }
  const char *const *head = wh.head;
  size_t nrows;
  if (wide) {
    wide_header(knm, &wh);
    ncol = wh.ncol;
    head = wh.head;
    nrows = wide_rows(r, wrows);
    for (size_t i = 0; i < nrows; i++)
      for (size_t k = 0; k < ncol; k++)
        cells[i * ncol + k] = wrows[i].c[k];
  } else {
    narrow_header(knm, &wh);
    nrows = table_rows(r, rows);
    for (size_t i = 0; i < nrows; i++)
      for (int k = 0; k < 7; k++)
        cells[i * 7 + k] = rows[i].c[k];
  }
  int rc = write_md(r, dir, ncol, head, cells, nrows, err);
  if (!rc) rc = write_junit(r, dir, det, err);
  if (!rc) rc = write_json(r, dir, det, err);
  if (!rc) rc = write_html(r, dir, ncol, head, cells, nrows, err);
  free(rows);
  free(wrows);
  free(cells);
  return rc;
}
/* ---------------------------------------------------------------- a reading's folder */

static int reading_dir(const char *dir, const char *name, char *sub, size_t n, px_err *err) {
  int rc = px_path_join(sub, n, dir, name, err);
  if (rc) return rc;
  if (mkdir(sub, 0777) != 0)
    return px_errorf(err, PX_ERUN, "cannot create '%s': %s", sub, strerror(errno));
  return PX_OK;
}

int run_write_reading(const run_result *r, const char *dir, const char *name, int det,
                      px_err *err) {
  char sub[4400];
  int rc = reading_dir(dir, name, sub, sizeof sub, err);
  return rc ? rc : run_write_reports(r, sub, det, err);
}
