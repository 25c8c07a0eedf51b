/* pitchx compare: any two traces, the first the reference, in time and frequency, against
 * tolerances, with a verdict and reports. Relative differences are (test - ref)/|ref|; a
 * positive lag means the test lags. */
#include "pages.h"
#include "args.h"
#include "commands.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum {
  O_MAP,
  O_SCALE,
  O_FROM,
  O_TO,
  O_PEAK,
  O_RMS,
  O_TABS,
  O_TREL,
  O_TSHIFT,
  O_FLOOR,
  O_SEG,
  O_KEY,
  O_CONFIG,
  O_DET,
  O_GATE,
  O_TSCALE,
  O_SKIP,
  O_N
};

static const cli_option options[O_N] = {
    {"--map", "OURS=THEIRS", "compare the test trace's column THEIRS as OURS (repeatable)"},
    {"--scale", "OURS=FACTOR",
     "multiply the test column OURS (after --map) by FACTOR, e.g. "
     "degrees to radians (repeatable)"},
    {"--from", "S", "window start, s ([compare] start_s)"},
    {"--to", "S", "window end, s ([compare] end_s; default the end of the common window)"},
    {"--peak-tol", "REL", "relative tolerance on peak |x| (default 0.0045, the paper's 0.45 %)"},
    {"--rms-tol", "REL", "relative tolerance on RMS (default 0.0033, the paper's 0.33 %)"},
    {"--tube-abs", "X",
     "tube half-width, absolute part, in the channel's unit (default 0: 5 % of the "
     "reference's standard deviation)"},
    {"--tube-rel", "REL", "tube half-width, part relative to |reference| (default 0.02)"},
    {"--tube-shift", "S", "tube half-width in time, s (default 0.002)"},
    {"--floor", "X", "absolute floor below which a difference is noise (default 1e-9)"},
    {"--segment", "S", "Welch segment length, s (default 4)"},
    {"--key", "CHANNEL",
     "the one channel the six default criteria (peak, rms, nrmse, corr, tube, band) apply to, "
     "instead of the default pair theta_ddot_rad_s2 and theta_rad (each that the traces have; "
     "every channel when they have neither); '*' every channel"},
    {"--config", "CONFIG", "take the [compare] section (and nothing else) from CONFIG"},
    {"--deterministic", NULL, "write run times and timestamps as zero"},
    {"--gate", "CHANNEL:CRITERION=TOL",
     "gate CHANNEL on CRITERION (peak, rms, nrmse, corr, tube, band) with TOL (repeatable; "
     "also [compare] gate)"},
    {"--time-scale", "FACTOR", "multiply the test traces' time column by FACTOR (0.001 for ms)"},
    {"--skip-rows", "N", "skip exactly N lines before the header (default: detect metadata)"},
};

_Static_assert(CLI_MAX_OPERANDS == 16, "operand_limit below says 15 tests");
static const cli_spec spec = {
    .name = "compare",
    .operands = "REFERENCE.csv TEST.csv [TEST.csv...]",
    .summary = "Compare two traces (the first the reference) whose first column is time in "
               "seconds, channel by channel by header name: peak, RMS, errors, correlation, lag, "
               "Welch PSD peaks, one-third-octave bands, coherence and a tolerance tube, with a "
               "verdict. Writes report.json, junit.xml, report.md and report.html.",
    .min_operands = 2,
    .max_operands = CLI_MAX_OPERANDS,
    .operand_limit = "the reference and at most 15 tests",
    .out_metavar = "DIR",
    .out_help = "output directory (default out/compare): new, empty, or one pitchx wrote; "
                "replaced as a whole; never one that holds a compared trace",
    .options = options,
    .noptions = O_N,
    .repeatable = "--map --scale --gate",
    .details = "Only the common columns and the common time window are compared, at the coarser "
               "of the two rates (the finer trace low-passed first); the report lists what was "
               "left out. With several tests, each is compared with the reference and its "
               "reports go to DIR/test-K/ (K = 1, 2, ...).\n",
    .verifies = "a criterion failed",
    .allow_long = 1,
};

static int number(const char *opt, const char *s, double *v, px_err *err) {
  double x = 0;
  if (px_parse_number(s, &x, NULL) != PX_NUM_OK)
    return px_errorf(err, PX_EINPUT, "%s: read '%s'; accepted: a finite number", opt, s);
  if (x < 0) return px_errorf(err, PX_EINPUT, "%s: read '%s'; accepted: a number >= 0", opt, s);
  *v = x;
  return PX_OK;
}

/* --map, --scale and --gate repeat: every occurrence, in order */
static int collect_repeated(int argc, char **argv, cmp_options *o, px_err *err) {
  static const char *const names[3] = {"--map", "--scale", "--gate"};
  for (int i = 1; i < argc; i++) {
    const char *v = NULL;
    int which = -1;
    for (int k = 0; k < 3 && which < 0; k++) {
      size_t len = strlen(names[k]);
      if (!strcmp(argv[i], names[k]) && i + 1 < argc)
        which = k, v = argv[++i];
      else if (!strncmp(argv[i], names[k], len) && argv[i][len] == '=')
        which = k, v = argv[i] + len + 1;
    }
    if (which < 0) continue;
    int rc = which == 0   ? cmp_options_add_map(o, v, err)
             : which == 1 ? cmp_options_add_scale(o, v, err)
                          : cmp_options_add_gate(o, v, err);
    if (rc) return rc;
  }
  return PX_OK;
}

/* the stderr lines of one comparison */
static void print_result(const char *raw, const cmp_result *res) {
  char path[4 * 4096 + 1];
  px_escape(raw, path, sizeof path);
  for (size_t i = 0; i < res->nleft; i++)
    px_eprintf("pitchx: %s: left out: %s (only in the %s)\n", path, res->left[i].name,
               res->left[i].side == CMP_SIDE_REF ? "reference" : "test");
  if (res->resampled)
    px_eprintf(
        "pitchx: %s: note: %s, at %.6g Hz\n", path,
        res->resampled == CMP_RESAMPLE_BOTH   ? "a grid is not uniform: both interpolated linearly"
        : res->resampled == CMP_RESAMPLE_TEST ? "the test was low-passed onto the reference's grid"
                                              : "the reference was low-passed onto the test's grid",
        1 / res->dt_s);
  for (size_t i = 0; i < res->ncrit; i++)
    px_eprintf("pitchx: %s\n", res->crit[i].message);
  for (size_t i = 0; i < res->nchan; i++) {
    const cmp_channel *h = &res->chan[i];
    if (!h->criteria || !isfinite(h->t_diverge_s)) continue;
    px_eprintf("pitchx: %s: %s leaves its tube first at t = %.6g s (theta %.4g / %.4g rad, phi "
               "%.4g / %.4g rad, reference / test); before it: %s\n",
               path, h->name, h->t_diverge_s, h->div_ref_theta, h->div_test_theta, h->div_ref_phi,
               h->div_test_phi,
               h->before_status == PX_OK     ? "every gate passes"
               : h->before_status == PX_FAIL ? "a gate fails too"
                                             : "not judged");
  }
  px_eprintf("pitchx: compare %s: %s\n", path, res->status == PX_OK ? "PASS" : "FAIL");
}

/* reads every test trace (refusing a unit mistake) and compares each with the reference */
/* a trace whose estimated rows exceed CMP_ROWS_MAX is refused unless --allow-long */
static int rows_fit(const char *path, double est, int allow_long, px_err *err) {
  if (est <= CMP_ROWS_MAX || allow_long) return PX_OK;
  return px_errorf(err, PX_EINPUT,
                   "%s: about %.3g data rows (its size over its first rows' mean bytes), above the "
                   "limit of %.3g rows a compare reads; to proceed: compare an excerpt of "
                   "the traces (fewer rows), or give --allow-long (docs/compare.md, big "
                   "compares)",
                   path, est, CMP_ROWS_MAX);
}

/* Before any row is read: every header, the columns each comparison needs (a missing gated
 * column is refused here), the rows each file would hold; keep_ref / keep[k] get the columns
 * to read */
static int plan(const cli_args *a, const cmp_csv_options *rco, const cmp_csv_options *co,
                const cmp_options *o, unsigned char *keep_ref, unsigned char (*keep)[CMP_MAX_COLS],
                px_err *err) {
  cmp_table rh, th;
  double est = 0;
  cmp_table_init(&rh);
  cmp_table_init(&th);
  int rc = cmp_read_csv_head(a->operands[0], rco, &rh, &est, err);
  if (!rc) rc = rows_fit(a->operands[0], est, a->allow_long, err);
  for (int k = 1; !rc && k < a->noperands; k++) {
    cmp_table_free(&th);
    rc = cmp_read_csv_head(a->operands[k], co, &th, &est, err);
    if (!rc) rc = cmp_check_columns(&rh, &th, o, keep_ref, keep[k - 1], err);
    if (!rc) rc = rows_fit(a->operands[k], est, a->allow_long, err);
  }
  cmp_table_free(&rh);
  cmp_table_free(&th);
  return rc;
}

static int compare_all(const cmp_table *ref, char **paths, int ntest, const cmp_csv_options *co,
                       const cmp_options *o, cmp_table *tests, cmp_result *res, px_err *err) {
  const cmp_table *tp[CLI_MAX_OPERANDS];
  for (int k = 0; k < ntest; k++) {
    int rc = cmp_read_csv_opt(paths[k], &co[k], &tests[k], err);
    if (!rc) rc = cmp_check_time_units(ref, &tests[k], err);
    if (rc) return rc;
    tp[k] = &tests[k];
  }
  return cmp_compare_many(ref, tp, (size_t)ntest, o, res, err);
}

/* an explicit --segment longer than a compared window is refused, not shortened */
static int segment_fits(const char *given, double seg_s, const cmp_result *res, int ntest,
                        px_err *err) {
  for (int k = 0; given && k < ntest; k++) {
    double window_s = (double)res[k].n * res[k].dt_s;
    if (seg_s > window_s)
      return px_errorf(err, PX_EINPUT,
                       "--segment: read '%s'; accepted: a number > 0 (s) of at most the compared "
                       "window, %.6g s",
                       given, window_s);
  }
  return PX_OK;
}

/* the reports of every comparison into the output folder (DIR/test-K/ when several) */
static int write_all(char **paths, int ntest, const cmp_result *res, const char *dir, int det,
                     px_err *err) {
  px_outdir od;
  int rc = px_outdir_begin(&od, dir, err);
  if (rc) return rc;
  for (int k = 0; k < ntest && !rc; k++) {
    char sub[4400];
    const char *into = od.tmp;
    if (ntest > 1) {
      snprintf(sub, sizeof sub, "%s/test-%d/x", od.tmp, k + 1); /* creates test-K */
      if ((rc = px_mkdir_parents(sub, err))) break;
      sub[strlen(sub) - 2] = '\0';
      into = sub;
    }
    rc = run_write_compare(&res[k], into, det, err);
    if (!rc) print_result(paths[k], &res[k]);
  }
  if (!rc && ntest > 1) /* the summary page, linking each test's own */
    rc = run_write_compare_summary(res, (const char *const *)paths, ntest, od.tmp, err);
  if (rc) {
    px_outdir_abort(&od);
    return rc;
  }
  return px_outdir_commit(&od, err);
}

int cmd_compare(int argc, char **argv) {
  cli_args a;
  px_err err = {0};
  int started = cli_start(&spec, argc, argv, &a);
  if (started >= 0) return started;
  static cfg_config c;
  cmp_options o;
  int rc;
  if (a.values[O_CONFIG]) {
    cli_args ca = a;
    ca.operands[0] = a.values[O_CONFIG];
    if ((rc = cli_load_config(&ca, 0, &c))) return rc;
  } else {
    cfg_defaults(&c);
    if (a.nsets) {
      px_errorf(&err, PX_EINPUT,
                "--set needs --config here: the [compare] keys come from a "
                "config; accepted: --config CONFIG --set compare.KEY=VALUE, or "
                "the --from/--to/--*-tol options");
      return cli_usage_fail(&spec, &err);
    }
  }
  cmp_options_init(&o, &c.compare);
  if ((rc = collect_repeated(argc, argv, &o, &err))) return cli_usage_fail(&spec, &err);
  struct {
    int opt;
    double *dst;
  } nums[] = {{O_FROM, &o.cfg.start_s},        {O_TO, &o.cfg.end_s},
              {O_PEAK, &o.cfg.peak_tol_rel},   {O_RMS, &o.cfg.rms_tol_rel},
              {O_TABS, &o.cfg.tube_abs},       {O_TREL, &o.cfg.tube_rel},
              {O_TSHIFT, &o.cfg.tube_shift_s}, {O_FLOOR, &o.cfg.abs_floor},
              {O_SEG, &o.cfg.welch_segment_s}};
  for (size_t i = 0; i < sizeof nums / sizeof nums[0]; i++)
    if (a.values[nums[i].opt] &&
        number(options[nums[i].opt].name, a.values[nums[i].opt], nums[i].dst, &err))
      return cli_usage_fail(&spec, &err);
  if (o.cfg.welch_segment_s <= 0) {
    px_errorf(&err, PX_EINPUT, "--segment: read '%s'; accepted: a number > 0 (s)", a.values[O_SEG]);
    return cli_usage_fail(&spec, &err);
  }
  if (a.values[O_KEY]) snprintf(o.key, sizeof o.key, "%s", a.values[O_KEY]);
  int det = a.values[O_DET] != NULL;
  const char *dir = a.out ? a.out : "out/compare";

  cmp_csv_options co = {-1, 1.0, NULL, 0};
  if (a.values[O_TSCALE] &&
      (number("--time-scale", a.values[O_TSCALE], &co.time_scale, &err) || !(co.time_scale > 0))) {
    px_errorf(&err, PX_EINPUT, "--time-scale: read '%s'; accepted: a number > 0",
              a.values[O_TSCALE]);
    return cli_usage_fail(&spec, &err);
  }
  double skip = -1;
  if (a.values[O_SKIP] &&
      (number("--skip-rows", a.values[O_SKIP], &skip, &err) || skip != floor(skip) || skip > 1e6)) {
    px_errorf(&err, PX_EINPUT, "--skip-rows: read '%s'; accepted: an integer 0 to 1000000",
              a.values[O_SKIP]);
    return cli_usage_fail(&spec, &err);
  }
  cmp_csv_options rco = {(long)skip, 1.0, NULL, 0};
  co.skip_rows = (long)skip;

  const char *in[CLI_MAX_OPERANDS + 1];
  for (int k = 0; k < a.noperands; k++)
    in[k] = a.operands[k];
  in[a.noperands] = a.values[O_CONFIG];
  if (cli_check_out(&spec, dir, 1, in, a.noperands + 1)) return PX_EINPUT;
  int ntest = a.noperands - 1;
  cmp_table ref, tests[CLI_MAX_OPERANDS];
  cmp_result res[CLI_MAX_OPERANDS];
  cmp_table_init(&ref);
  for (int k = 0; k < ntest; k++)
    cmp_table_init(&tests[k]), cmp_result_init(&res[k]);
  int verdict = PX_FAIL;
  static unsigned char keep_ref[CMP_MAX_COLS], keep[CLI_MAX_OPERANDS][CMP_MAX_COLS];
  cmp_csv_options cos[CLI_MAX_OPERANDS];
  memset(keep_ref, 0, sizeof keep_ref);
  memset(keep, 0, sizeof keep);
  if ((rc = plan(&a, &rco, &co, &o, keep_ref, keep, &err))) goto cleanup;
  rco.keep = keep_ref, rco.nkeep = CMP_MAX_COLS; /* only what is compared is held */
  for (int k = 0; k < ntest; k++)
    cos[k] = co, cos[k].keep = keep[k], cos[k].nkeep = CMP_MAX_COLS;
  if ((rc = cmp_read_csv_opt(a.operands[0], &rco, &ref, &err))) goto cleanup;
  rc = compare_all(&ref, (char **)a.operands + 1, ntest, cos, &o, tests, res, &err);
  if (rc != PX_OK && rc != PX_FAIL) goto cleanup;
  verdict = rc;
  if ((rc = segment_fits(a.values[O_SEG], o.cfg.welch_segment_s, res, ntest, &err))) goto cleanup;
  if ((rc = write_all((char **)a.operands + 1, ntest, res, dir, det, &err))) goto cleanup;
  px_eprintf("pitchx: compare: %s; reports in %s/\n", verdict == PX_OK ? "PASS" : "FAIL",
             cli_show(dir));
  rc = verdict;
cleanup:
  cmp_table_free(&ref);
  for (int k = 0; k < ntest; k++)
    cmp_table_free(&tests[k]), cmp_result_free(&res[k]);
  if (rc != PX_OK && rc != PX_FAIL) return cli_fail(&err);
  return rc;
}
