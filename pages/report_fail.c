/* The report of a run that could not complete: it says so, and never passes. */
#include "pages.h"
#include "pages_internal.h"
#include "report.h"

#include <math.h>
#include <string.h>

/* report.json: the preamble every report.json carries (run_json_header), status "error", the
 * config's name and source, the error and no verdict */
static int json(const char *dir, const char *command, const char *name, const char *source,
                const px_err *why, int det, px_err *err) {
  px_out o;
  report_json j;
  int rc = run_json_open(&o, &j, dir, err);
  if (rc) return rc;
  run_json_header(&j, command, det);
  report_json_kv_string(&j, "status", "error");
  run_json_config_ref(&j, name, source);
  report_json_key(&j, "error");
  report_json_begin_object(&j);
  report_json_kv_int(&j, "exit_status", why->code);
  report_json_kv_string(&j, "message", why->msg);
  report_json_end_object(&j);
  report_json_kv_string(&j, "verdict", "error");
  report_json_end_object(&j);
  rc = report_json_finish(&j, err);
  return px_out_finish(&o, rc, err);
}

int run_write_failure(const char *dir, const char *command, const char *name, const char *source,
                      const px_err *why, int det, px_err *err) {
  int rc;
  px_out o;
  if ((rc = json(dir, command, name, source, why, det, err))) return rc;

  /* junit.xml as a run's: document "pitchx", one suite named after the config, with the
     properties of a run's suite; an <error> with the real reason, counted in errors, never a
     tolerance failure */
  if ((rc = run_out_open(&o, dir, "junit.xml", err))) return rc;
  char cls[300];
  snprintf(cls, sizeof cls, "pitchx.%s", name);
  report_case c = {cls, "run_completed", 0, NAN, NAN, NULL, why->msg, 0.0, 0, 1, why->msg};
  report_kv props[RUN_JUNIT_MAXPROPS];
  size_t np = run_junit_props(props, name, source);
  report_suite s = {name, &c, 1, props, np};
  rc = report_junit_write_suites(o.f, "pitchx", &s, 1, det ? 0 : time(NULL), det, err);
  if ((rc = px_out_finish(&o, rc, err))) return rc;

  /* report.md: the heading, the reason, and a run's provenance line */
  char ver[512];
  if ((rc = run_out_open(&o, dir, "report.md", err))) return rc;
  fprintf(o.f,
          "## pitchx %s `%s`: ERROR, the run could not complete\n\n%s\n\npitchx %s, %s; config "
          "`%s`.\n\nNo verdict: nothing was compared.\n",
          command, name, why->msg, px_version(), run_versions_words(ver, sizeof ver), source);
  return px_out_commit(&o, err);
}
