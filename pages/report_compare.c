/* The reports of `pitchx compare`: two traces read from files, compared. */
#include "pages_internal.h"

#include <math.h>
#include <stdlib.h>
#include <time.h>

static const char *const hdr[8] = {"channel", "peak ref", "peak test", "peak diff",
                                   "RMS ref", "RMS test", "RMS diff",  "correlation"};

static int write_json(const cmp_result *res, const char *dir, int det, px_err *err) {
  px_out o;
  report_json j;
  int rc = run_json_open(&o, &j, dir, err);
  if (rc) return rc;
  report_json_kv_string(&j, "schema_version", "pitchx-report/2");
  report_json_kv_string(&j, "pitchx_version", px_version());
  report_json_kv_bool(&j, "deterministic", det);
  report_json_kv_string(&j, "command", "compare");
  run_json_outcome(&j, res->status);
  report_json_kv_string(&j, "reference", res->ref_source);
  report_json_kv_string(&j, "test", res->test_source);
  report_json_key(&j, "comparison");
  run_json_comparison(&j, res);
  report_json_end_object(&j);
  return px_out_finish(&o, report_json_finish(&j, err), err);
}

/* one case per criterion */
static int write_junit(const cmp_result *res, const char *dir, int det, px_err *err) {
  report_case cases[256];
  static run_case_text text[256];
  size_t n = run_junit_cmp_cases(res, "pitchx.compare", cases, 256, text, 0, 0);
  px_out o;
  int rc = run_out_open(&o, dir, "junit.xml", err);
  if (rc) return rc;
  rc = report_junit_write(o.f, "pitchx compare", cases, n, det ? 0 : time(NULL), det, err);
  return px_out_finish(&o, rc, err);
}

/* one row per channel: cell[8 i + c] */
static void channel_cells(const cmp_result *res, char (*cell)[64], const char **cp) {
  size_t nc = res->nchan;
  for (size_t i = 0; i < nc; i++) {
    const cmp_channel *h = &res->chan[i];
    snprintf(cell[8 * i], 64, "%s", h->name);
    snprintf(cell[8 * i + 1], 64, "%.6g", h->ref_peak_abs);
    snprintf(cell[8 * i + 2], 64, "%.6g", h->test_peak_abs);
    snprintf(cell[8 * i + 3], 64, "%+.4f %%", 100 * h->peak_rel);
    snprintf(cell[8 * i + 4], 64, "%.6g", h->ref_rms);
    snprintf(cell[8 * i + 5], 64, "%.6g", h->test_rms);
    snprintf(cell[8 * i + 6], 64, "%+.4f %%", 100 * h->rms_rel);
    char tol[64]; /* the digits that tell it from the default minimum, never "1" below 1 */
    run_corr_digits(h->corr, CMP_DEFAULT_CORR, cell[8 * i + 7], tol, sizeof tol);
    for (int c = 0; c < 8; c++)
      cp[8 * i + c] = cell[8 * i + c];
  }
}

static int write_md(const cmp_result *res, const char *dir, const char *const *cp, px_err *err) {
  size_t nc = res->nchan;
  px_out o;
  int rc = run_out_open(&o, dir, "report.md", err);
  if (rc) return rc;
  fprintf(o.f, "## pitchx compare: %s\n\nreference `%s`, test `%s`, window %.6g to %.6g s%s\n\n",
          res->status == PX_OK ? "PASS" : "FAIL", res->ref_source, res->test_source, res->t0_s,
          res->t1_s, res->resampled ? " (resampled onto the coarser grid)" : "");
  if ((rc = report_md_table(o.f, 8, hdr, cp, nc, err))) return px_out_finish(&o, rc, err);
  fputc('\n', o.f);
  run_criteria_table ct;
  if (!run_criteria_cells(res, &ct))
    return px_out_finish(&o, px_errorf(err, PX_ERUN, "report: out of memory"), err);
  rc = report_md_table(o.f, RUN_CRIT_COLS, run_criteria_header, ct.cells, res->ncrit, err);
  run_criteria_free(&ct);
  if (rc) return px_out_finish(&o, rc, err);
  run_md_verdict(o.f, res, "");
  char words[2048];
  if (run_divergence_sentence(res, "reference", "test", words, sizeof words))
    fprintf(o.f, "\n%s\n", words);
  return px_out_commit(&o, err);
}

/* per gated channel: the traces overlaid, the difference in its tube (window and divergence
 * marked), and the Welch PSD on log axes up to the Nyquist frequency of the coarser trace;
 * figure ids px-compare-figN, numbered in channel order */
static int compare_figures(report_html *h, const cmp_result *res, px_err *err) {
  int fig = 0;
  for (size_t i = 0; i < res->nchan; i++) {
    const cmp_channel *c = &res->chan[i];
    if (!c->criteria || !c->ref_y || !res->t_s) continue;
    char title[3][300], cap[3][1200], note[512];
    const char *u = run_unit_of(c->name);
    snprintf(title[0], sizeof title[0], "%s: reference and test overlaid", c->name);
    snprintf(title[1], sizeof title[1], "%s: test - reference, in its tube", c->name);
    snprintf(title[2], sizeof title[2], "%s: Welch PSD, %.3g s Hann segments", c->name,
             res->welch_seg_s);
    run_fig_spec s = {"compare", fig, title[0], c->name, "reference", "test", "test - reference"};
    char *svg[3] = {run_fig_overlay(res, c, &s, err), NULL, NULL};
    s.fig = fig + 1, s.title = title[1];
    svg[1] = run_fig_difference(res, c, &s, note, sizeof note, err);
    double flim = run_psd_limit(res, NAN);
    s.fig = fig + 2, s.title = title[2];
    if (res->npsd > 1) svg[2] = run_fig_psd(res, c, &s, flim, NULL, 0, err);
    snprintf(cap[0], sizeof cap[0],
             "%s of the reference (%s, wide) and the test (%s, thin on top) on the compared "
             "grid, in %s.",
             c->name, res->ref_source, res->test_source, *u ? u : "the column's unit");
    snprintf(cap[1], sizeof cap[1], "Difference test - reference of %s. %s", c->name, note);
    snprintf(cap[2], sizeof cap[2],
             "Welch PSD of %s, both traces, on logarithmic axes up to %.4g Hz, the Nyquist "
             "frequency of the coarser trace.",
             c->name, flim);
    for (int k = 0; k < 3; k++) {
      if (svg[k]) report_html_figure(h, svg[k], cap[k]);
      free(svg[k]);
    }
    /* a figure with nothing to draw (a constant channel's PSD on a log axis) is left out */
    if (err->code == PX_ERUN) return PX_ERUN;
    err->code = PX_OK, err->msg[0] = '\0';
    fig += 3;
  }
  return PX_OK;
}

/* the table, the criteria, and the figures of each gated channel */
static int write_html(const cmp_result *res, const char *dir, const char *const *cp, px_err *err) {
  size_t nc = res->nchan;
  px_out o;
  report_html h;
  int rc = run_html_open(&o, &h, dir, "pitchx compare", err);
  if (rc) return rc;
  char line[2048];
  run_failing_words(res, line, sizeof line);
  report_html_verdict(&h, res->status == PX_OK, line);
  snprintf(line, sizeof line,
           "Reference %s, test %s, window %.6g to %.6g s, %zu samples%s. "
           "pitchx %s.",
           res->ref_source, res->test_source, res->t0_s, res->t1_s, res->n,
           res->resampled ? ", resampled onto the coarser grid" : "", px_version());
  report_html_paragraph(&h, line);
  for (size_t i = 0; i < res->nleft; i++) {
    snprintf(line, sizeof line, "Left out: %s (only in the %s).", res->left[i].name,
             res->left[i].side == CMP_SIDE_REF ? "reference" : "test");
    report_html_paragraph(&h, line);
  }
  report_html_table(&h, "Channels", 8, hdr, cp, nc);
  run_criteria_table ct;
  if (run_criteria_cells(res, &ct))
    report_html_table(&h, "Criteria", RUN_CRIT_COLS, run_criteria_header, ct.cells, res->ncrit);
  run_criteria_free(&ct);
  run_html_verdict_list(&h, res, "");
  if (run_divergence_sentence(res, "reference", "test", line, sizeof line))
    report_html_paragraph(&h, line);
  if ((rc = compare_figures(&h, res, err))) {
    px_out_abort(&o);
    return rc;
  }
  return px_out_finish(&o, report_html_end(&h, err), err);
}

int run_write_compare(const cmp_result *res, const char *dir, int det, px_err *err) {
  int rc = write_json(res, dir, det, err);
  if (!rc) rc = write_junit(res, dir, det, err);
  if (rc) return rc;
  size_t nc = res->nchan;
  char(*cell)[64] = calloc(nc * 8 + 1, 64);
  const char **cp = calloc(nc * 8 + 1, sizeof *cp);
  if (!cell || !cp) {
    rc = px_errorf(err, PX_ERUN, "report: out of memory");
    goto cleanup;
  }
  channel_cells(res, cell, cp);
  rc = write_md(res, dir, cp, err);
  if (!rc) rc = write_html(res, dir, cp, err);
cleanup:
  free(cell);
  free(cp);
  return rc;
}

/* ---------------------------------------------------------------- several tests */

/* one row of the summary: the test, its trace, the verdict, its failing criteria (in words),
 * the smallest margin, and a link to its own page */
static void summary_row(FILE *f, int k, const char *path, const cmp_result *res) {
  char buf[4096], words[2048];
  double least = INFINITY;
  for (size_t i = 0; i < res->ncrit; i++)
    if (isfinite(res->crit[i].margin)) least = fmin(least, res->crit[i].margin);
  run_failing_words(res, words, sizeof words);
  fprintf(f, "<tr><td class=\"num\">%d</td><td>%s</td>", k + 1,
          report_html_escape(path, buf, sizeof buf));
  fprintf(f, "<td class=\"%s\">%s</td>", res->status == PX_OK ? "pass" : "fail",
          res->status == PX_OK ? "pass" : "fail");
  fprintf(f, "<td>%s</td>", report_html_escape(words, buf, sizeof buf));
  if (isfinite(least))
    fprintf(f, "<td class=\"num\">%.3g</td>", least);
  else
    fputs("<td>no limit</td>", f);
  fprintf(f, "<td><a href=\"test-%d/report.html\">test-%d/report.html</a></td></tr>\n", k + 1,
          k + 1);
}

int run_write_compare_summary(const cmp_result *res, const char *const *paths, int ntest,
                              const char *dir, px_err *err) {
  px_out o;
  report_html h;
  int rc = run_html_open(&o, &h, dir, "pitchx compare: every test against the reference", err);
  if (rc) return rc;
  int fail = 0;
  for (int k = 0; k < ntest; k++)
    fail += res[k].status != PX_OK;
  char line[4600];
  if (fail)
    snprintf(line, sizeof line, "%d of %d tests fail against the reference", fail, ntest);
  else
    snprintf(line, sizeof line, "all %d tests pass against the reference", ntest);
  report_html_verdict(&h, !fail, line);
  snprintf(line, sizeof line,
           "Reference %s; each test compared with it on its own common grid, window %.6g to "
           "%.6g s (the first test's). Each row links to that test's page (its criteria, "
           "figures and report.json in test-K/). pitchx %s.",
           res[0].ref_source, res[0].t0_s, res[0].t1_s, px_version());
  report_html_paragraph(&h, line);
  fputs("<div class=\"table\"><table>\n<caption>The tests</caption>\n<thead><tr><th "
        "scope=\"col\">test</th><th scope=\"col\">trace</th><th scope=\"col\">verdict</th><th "
        "scope=\"col\">criteria</th><th scope=\"col\">smallest margin (≥ 1 passes)</th><th "
        "scope=\"col\">its page</th></tr></thead>\n<tbody>\n",
        h.f);
  for (int k = 0; k < ntest; k++)
    summary_row(h.f, k, paths[k], &res[k]);
  fputs("</tbody>\n</table></div>\n", h.f);
  return px_out_finish(&o, report_html_end(&h, err), err);
}
