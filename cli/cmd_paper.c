/* pitchx paper: the paper's validation reproduced in one command.
 *
 * Section 5's station at 20 km/h for 30 s over the built-in apg course, read twice: `paper`
 * (k = 10.05 N m/rad as printed) and `paper-knm` (10.05 kN m/rad). Every model, both readings,
 * one combined report. The exit status is paper-knm's verdict; the printed reading's is shown
 * as information (its nearly undamped 14.5 Hz arm mode is a much harder case for a first-order
 * engine).
 */
#include "run.h"
#include "args.h"
#include "commands.h"

#include <string.h>

static const cli_option options[] = {
    {"--deterministic", NULL,
     "write every run time and timestamp as zero (byte-identical "
     "JSON, CSV and JUnit files)"},
};

static const cli_spec spec = {
    .name = "paper",
    .operands = "",
    .summary = "Reproduce the paper's validation: both readings of its torsion stiffness "
               "(paper: 10.05 N m/rad as printed; paper-knm: 10.05 kN m/rad), every registered "
               "model, every pair compared, with the paper's figures beside ours and, with three "
               "or more models, which model stands apart.",
    .min_operands = 0,
    .max_operands = 0,
    .out_metavar = "DIR",
    .out_help = "output directory (default out/paper-validation): DIR/paper/, DIR/paper-knm/ "
                "and the combined report.html, report.md, report.json and junit.xml; new, "
                "empty, or one pitchx wrote; a failed run keeps it and reports in DIR.error/",
    .options = options,
    .noptions = 1,
    .details = "--set overrides apply to both readings.\n",
    .allow_long = 1,
    .verifies = "paper-knm fails a criterion (the printed reading is information only)",
};

/* the verdicts beside the paper's figures, and where the time went; every pair named alike,
 * "TEST vs REF (gated|information)", the names from the models' tables */
static void print_pairs(const run_result *x, const char *name, int gated) {
  char words[2048];
  for (size_t p = 0; p < x->npair; p++) {
    const run_pair *q = &x->pair[p];
    const char *rn = x->model[q->ref].ops->name, *tn = x->model[q->test].ops->name;
    char who[160];
    snprintf(who, sizeof who, "%s vs %s (%s)", tn, rn, gated && q->gated ? "gated" : "information");
    const cmp_channel *h = NULL;
    for (size_t i = 0; i < q->cmp.nchan && !h; i++)
      if (!strcmp(q->cmp.chan[i].name, "theta_ddot_rad_s2")) h = &q->cmp.chan[i];
    if (h)
      px_eprintf("pitchx: %-9s %s: peak %.4f vs %.4f rad/s^2 (%+.4f %%), RMS %.4f vs %.4f "
                 "rad/s^2 (%+.4f %%)\n",
                 name, who, h->test_peak_abs, h->ref_peak_abs, 100 * h->peak_rel, h->test_rms,
                 h->ref_rms, 100 * h->rms_rel);
    /* the verdict is every criterion's, not only peak and RMS */
    run_verdict_words(&q->cmp, words, sizeof words);
    px_eprintf("pitchx: %-9s %s: %s, %s\n", name, who, q->cmp.status == PX_OK ? "PASS" : "FAIL",
               words);
    if (run_divergence_sentence(&q->cmp, rn, tn, words, sizeof words))
      px_eprintf("pitchx: %-9s %s: %s\n", name, who, words);
  }
}

static void print_summary(const run_result r[2], const int verdict[2], const run_paper_times *t,
                          double total, const char *dir) {
  static const char *names[2] = {"paper", "paper-knm"};
  for (int k = 1; k >= 0; k--) {
    print_pairs(&r[k], names[k], k == 1);
    run_triangle tri; /* three models or more: which stands apart */
    if (run_triangle_of(&r[k], &tri))
      px_eprintf("pitchx: %-9s triangle: %s\n", names[k], tri.t.sentence);
    px_eprintf("pitchx: %-9s verdict (%s): %s\n", names[k], k ? "gated" : "information",
               verdict[k] == PX_OK ? "PASS" : "FAIL");
  }
  px_eprintf("pitchx: the paper (MATLAB vs ADAMS): peak 42.04 vs 42.23 rad/s^2 (+0.45 %%), "
             "RMS 5.99 vs 6.01 rad/s^2 (+0.33 %%)\n");
  char eng[1024] = ""; /* each engine's processes, by its table's name */
  size_t u = 0;
  for (size_t m = 1; m < r[0].nmodel && m < r[1].nmodel && u < sizeof eng; m++)
    u += (size_t)snprintf(eng + u, sizeof eng - u, "%s%s %.2f s and %.2f s", m > 1 ? ", " : "",
                          r[0].model[m].ops->name, r[0].model[m].t_run_s, r[1].model[m].t_run_s);
  px_eprintf("pitchx: time %.2f s: settle %.3f s, %s %.3f s, engine processes: %s (%.2f s waited "
             "for), compare %.3f s, reading reports %.3f s and %.3f s, combined report %.3f s, "
             "total after the models %.3f s; reports in %s/\n",
             total, r[0].t_settle_s + r[1].t_settle_s, r[0].model[0].ops->name,
             r[0].model[0].t_run_s + r[1].model[0].t_run_s, eng, t->wait_s,
             r[0].t_compare_s + r[1].t_compare_s, t->write_s[0], t->write_s[1], t->combined_s,
             total - t->models_s, dir);
}

int cmd_paper(int argc, char **argv) {
  cli_args a;
  px_err err = {0};
  int started = cli_start(&spec, argc, argv, &a);
  if (started >= 0) return started;
  int det = a.values[0] != NULL;
  const char *dir = a.out ? a.out : "out/paper-validation";
  static cfg_config c[2];
  static run_result r[2];
  static const char *names[2] = {"paper", "paper-knm"};
  int rc0 = 0;
  for (int k = 0; k < 2; k++) {
    px_err e = {0};
    int rc = cfg_load(names[k], a.sets, a.nsets, &c[k], &e);
    if (rc) return cli_fail(&e);
  }
  const char *in[2];
  int nin = cli_config_inputs(&a, -1, &c[1], in);
  if (cli_check_out(&spec, dir, 1, in, nin)) return PX_EINPUT;
  char fdir[4096]; /* chosen before the run: a failure does not touch dir */
  if (px_outdir_failure_path(dir, fdir, sizeof fdir, &err)) return cli_usage_fail(&spec, &err);
  for (int k = 0; k < 2; k++)
    if ((rc0 = run_guard_check(&c[k], RUN_GUARD_PAPER, a.allow_long, &err))) return cli_fail(&err);
  for (int i = 0; i < c[1].nwarnings; i++)
    px_eprintf("pitchx: note: %s\n", c[1].warnings[i]);
  px_eprintf("pitchx: note: paper: %s\n", c[0].warnings[c[0].nwarnings - 1]);
  static int verdict[2];
  run_paper_times t;
  double t0 = px_now();
  int rc = run_paper(c, dir, det, r, verdict, &t, &err);
  if (rc == PX_OK || rc == PX_FAIL) print_summary(r, verdict, &t, px_now() - t0, cli_show(dir));
  if (t.failure_reported) {
    static char cause[sizeof err.msg];
    snprintf(cause, sizeof cause, "%s", err.msg);
    px_errorf(&err, err.code, "%s; the failure is reported in %s/%s%s%s", cause, fdir,
              strcmp(fdir, dir) ? " (the earlier output in " : "", strcmp(fdir, dir) ? dir : "",
              strcmp(fdir, dir) ? "/ is kept)" : "");
  }
  for (int k = 0; k < 2; k++)
    run_free(&r[k]);
  if (rc != PX_OK && rc != PX_FAIL) return cli_fail(&err);
  return rc;
}
