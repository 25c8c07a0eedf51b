/* pitchx study: the solver-difference study (study/) as a command: runs study_run and writes
 * DIR/study.csv, study.json and study.html (study_write), the directory as a whole
 * atomically, and the summary on stdout. */
#include "run.h"
#include "args.h"
#include "commands.h"
#include "study.h"

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static const cli_option options[] = {
    {"--deterministic", NULL,
     "write every wall time as 0 so that the files are byte-identical "
     "across runs"},
};

static const cli_spec spec = {
    .name = "study",
    .operands = "CONFIG",
    .summary = "Solver-difference study: every integrator over a tolerance or step ladder "
               "against a cvode-bdf rtol 1e-12 reference; fitted orders; the split of each "
               "engine's deviation into numerical error and model difference.",
    .min_operands = 1,
    .max_operands = 1,
    .out_metavar = "DIR",
    .out_help = "write study.csv, study.json and study.html into DIR, atomically as a whole "
                "(default: out/study/<config name>); new, empty, or one pitchx wrote",
    .options = options,
    .noptions = 1,
    .allow_long = 1,
    .details =
        "CONFIG is a preset (paper, paper-knm) or an INI file. Runs: the reference "
        "(cvode-bdf rtol 1e-12, atol 1e-14) and its check (arkode-erk at the same "
        "tolerance); cvode-bdf, cvode-adams, arkode-erk, arkode-dirk at rtol 1e-3 .. "
        "1e-10 (atol = rtol/100); rk4 at 1e-3/2^k s; every engine (ode, mujoco) from "
        "the coarsest stable step 1e-3/2^k s, halving, and at its own step (in an "
        "adaptive mode its tolerance, halved from 4x the config's, and then its fixed "
        "step's ladder, which splits the adaptive run's deviation), with its arm "
        "inertia / 1000; dWorldQuickStep at step_s with 10 and 20 iterations. Orders are fitted "
        "over the finest rungs whose "
        "local orders agree within 15 % (the asymptotic range), and the split "
        "extrapolates with that order; a ladder with no such range gets no order and "
        "no split. docs/study.md has the details.\n",
};

/* ---------------------------------------------------------------- command */

static void progress(void *user, int i, const char *label) {
  double *t0 = user;
  px_eprintf("\rpitchx study: [%2d] %-40s %6.1f s", i + 1, label, px_now() - *t0);
  fflush(stderr);
}

int cmd_study(int argc, char **argv) {
  cli_args a;
  px_err err = {0};
  int started = cli_start(&spec, argc, argv, &a);
  if (started >= 0) return started;
  int deterministic = a.values[0] != NULL;
  static cfg_config c;
  int rc = cli_load_config(&a, 0, &c);
  if (rc) return rc;
  if ((rc = run_guard_check(&c, RUN_GUARD_STUDY, a.allow_long, &err))) return cli_fail(&err);
  study_result *r = calloc(1, sizeof *r);
  if (!r) return cli_fail(&(px_err){PX_ERUN, "study: no memory"});
  char dir[4096];
  px_outdir d;
  int begun = 0;
  if (a.out)
    snprintf(dir, sizeof dir, "%s", a.out);
  else
    snprintf(dir, sizeof dir, "out/study/%s", c.name);
  const char *in[2];
  int nin = cli_config_inputs(&a, 0, &c, in);
  if (cli_check_out(&spec, dir, 1, in, nin)) {
    free(r);
    return PX_EINPUT;
  }

  int tty = isatty(STDERR_FILENO);
  double t0 = px_now();
  study_plan plan;
  study_plan_default(&plan);
  rc = study_run(&c, &plan, tty ? progress : NULL, &t0, r, &err);
  if (tty) px_eprintf("\r%70s\r", "");
  if (rc) goto cleanup;
  if (deterministic) {
    for (size_t i = 0; i < r->nrows; i++)
      r->rows[i].wall_s = 0;
    r->wall_s = 0;
  }

  rc = px_outdir_begin(&d, dir, &err);
  if (rc) goto cleanup;
  begun = 1;
  if ((rc = study_write(r, &c, d.tmp, &err))) goto cleanup;
  rc = px_outdir_commit(&d, &err);
  begun = 0;
  if (rc) goto cleanup;
  study_print_summary(r, stdout);
  printf("wrote %s/study.csv, study.json, study.html\n", cli_show(dir));
  if (fflush(stdout) != 0) rc = px_errorf(&err, PX_ERUN, "stdout: write failed");

cleanup:
  if (begun) px_outdir_abort(&d);
  free(r);
  return rc ? cli_fail(&err) : PX_OK;
}
