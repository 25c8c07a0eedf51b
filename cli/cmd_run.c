/* pitchx run: every registered model on the same terrain samples, every pair compared, with
 * every report. The models are named from their tables, never here. */
#include "run.h"
#include "args.h"
#include "commands.h"

static const cli_option options[] = {
    {"--deterministic", NULL,
     "write every run time and timestamp as zero, so that two runs "
     "give byte-identical JSON, CSV and JUnit files"},
};

static const cli_spec spec = {
    .name = "run",
    .operands = "CONFIG",
    .summary = "Settle and run every registered model (the reference and each engine) on the "
               "same terrain, compare every pair in time and frequency against [compare] "
               "tolerances, and write NAME.csv for each model, terrain.csv, report.json, "
               "junit.xml, report.md and report.html; with three or more models the reports "
               "say which model stands apart.",
    .min_operands = 1,
    .max_operands = 1,
    .out_metavar = "DIR",
    .out_help = "output directory (default out/run/<config name>): new, empty, or one pitchx "
                "wrote (.pitchx-manifest); replaced as a whole once every file in it is "
                "complete; a failed run keeps it and reports in DIR.error/",
    .options = options,
    .noptions = 1,
    .allow_long = 1,
    .verifies = "a criterion failed",
};

int cmd_run(int argc, char **argv) {
  cli_args a;
  px_err err = {0};
  int started = cli_start(&spec, argc, argv, &a);
  if (started >= 0) return started;
  int det = a.values[0] != NULL;
  static cfg_config c;
  int rc = cli_load_config(&a, 0, &c);
  if (rc) return rc;
  if ((rc = run_guard_check(&c, RUN_GUARD_RUN, a.allow_long, &err))) return cli_fail(&err);
  char dir[4096];
  if (a.out)
    snprintf(dir, sizeof dir, "%s", a.out);
  else
    snprintf(dir, sizeof dir, "out/run/%s", c.name);
  const char *in[2];
  int nin = cli_config_inputs(&a, 0, &c, in);
  /* a bad --out is said before the run, not after it */
  if (cli_check_out(&spec, dir, 1, in, nin)) return PX_EINPUT;
  static run_result r;
  px_outdir od;
  int od_open = 0;
  double t0 = px_now();
  rc = run_both(&c, &r, &err);
  if (rc == PX_ERUN) {
    /* a report that says the run failed: never a half run read as a pass */
    cli_report_failure(dir, "run", c.name, c.source, det, &err);
    goto cleanup;
  }
  if (rc != PX_OK && rc != PX_FAIL) goto cleanup;
  int verdict = rc;
  if ((rc = px_outdir_begin(&od, dir, &err))) goto cleanup;
  od_open = 1;
  double tr0 = px_now();
  if ((rc = run_write_reports(&r, od.tmp, det, &err))) goto cleanup;
  if ((rc = px_outdir_commit(&od, &err))) goto cleanup;
  od_open = 0;
  r.t_report_s = px_now() - tr0;
  for (size_t k = 0; k < r.nmodel; k++)
    run_print_stats(stderr, r.model[k].ops->name, &c, &r.model[k].st);
  run_print_ride(stderr, &r);
  run_print_recoil(&r);
  char words[2048];
  for (size_t p = 0; p < r.npair; p++) { /* every pair named alike: TEST vs REF (role) */
    const run_pair *q = &r.pair[p];
    const char *rn = r.model[q->ref].ops->name, *tn = r.model[q->test].ops->name;
    char who[160];
    snprintf(who, sizeof who, "%s vs %s (%s)", tn, rn, q->gated ? "gated" : "information");
    for (size_t i = 0; i < q->cmp.ncrit; i++)
      px_eprintf("pitchx: %s: %s: %s\n", c.name, who, q->cmp.crit[i].message);
    if (run_divergence_sentence(&q->cmp, rn, tn, words, sizeof words))
      px_eprintf("pitchx: %s: %s: %s\n", c.name, who, words);
    run_verdict_words(&q->cmp, words, sizeof words);
    px_eprintf("pitchx: %s: %s: %s, %s\n", c.name, who, q->cmp.status == PX_OK ? "PASS" : "FAIL",
               words);
  }
  run_triangle tri; /* three models or more: which stands apart */
  if (run_triangle_of(&r, &tri)) px_eprintf("pitchx: %s: triangle: %s\n", c.name, tri.t.sentence);
  px_eprintf("pitchx: %s: %s; reports in %s/ (%.2f s)\n", c.name,
             verdict == PX_OK ? "PASS" : "FAIL", cli_show(dir), px_now() - t0);
  rc = verdict;
cleanup:
  if (od_open) px_outdir_abort(&od);
  run_free(&r);
  if (rc != PX_OK && rc != PX_FAIL) return cli_fail(&err);
  return rc;
}
