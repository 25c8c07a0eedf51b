/* End-to-end helpers: run pitchx, validate its reports with outside tools. */
#ifndef PITCHX_TESTS_E2E_H
#define PITCHX_TESTS_E2E_H

#include "helpers.h"

/* A fresh scratch folder for a test group: e2e_setup makes it, e2e_teardown removes it. */
extern char e2e_dir[4096];
int e2e_setup(void **state);
int e2e_teardown(void **state);

/* Runs PITCHX_EXE with args (a shell fragment); stdout to out, stderr to err (may be NULL).
 * Returns the exit status. */
int e2e_pitchx(const char *args, const char *out, const char *err);
/* Validates dir/name against reports/schema/report.schema.json; 0 ok, 1 invalid (message
 * printed), -1 when python3 or jsonschema is missing. */
int e2e_schema(const char *json_path);
/* xmllint against reports/junit/jenkins-junit.xsd; 0 ok, 1 invalid, -1 xmllint missing. */
int e2e_junit(const char *xml_path);
/* Number of <svg elements with at least one drawn path in the DOM headless chromium renders
 * from html_path; -1 when chromium is missing or failed. */
int e2e_rendered_plots(const char *html_path);
/* tests/e2e/figures.py with args (a shell fragment: MODE REPORT.html ...): 0 when the check
 * of the figures holds, 1 when not, -1 when python3 is missing */
int e2e_figures(const char *args);
/* python3 expression evaluated with `r` = json.load(path); returns its exit status (0 when
 * the expression is true), -1 when python3 is missing. */
int e2e_json_true(const char *json_path, const char *expr);
/* The verdict of one outside check v (e2e_schema, e2e_junit, e2e_json_true, e2e_figures,
 * e2e_rendered_plots, th_junitparser_counts): v must equal want. v < 0 means the check's tool
 * (python3, jsonschema, junitparser, xmllint, chromium) is missing: under PITCHX_CI=1 that is a
 * failure; otherwise the check is counted as skipped and the binary exits 77 (ctest: skipped,
 * not passed; see tests/cmocka_skip.h). */
#define E2E_EXPECT(v, want)                                                                        \
  do {                                                                                             \
    int e2e_v_ = (v);                                                                              \
    if (e2e_v_ < 0)                                                                                \
      e2e_tool_missing(__FILE__, __LINE__);                                                        \
    else                                                                                           \
      assert_int_equal(e2e_v_, (want));                                                            \
  } while (0)
void e2e_tool_missing(const char *file, int line);
/* The registered models as `pitchx --help` lists them on its simulate line ("run one model (a,
 * b or c) ..."), at most max into names; returns their number. The expected set of a run, read
 * from the binary's usage text rather than from the report code under test. */
int e2e_models(char names[][32], int max);
/* 1 when path exists */
int e2e_exists(const char *path);

#endif
