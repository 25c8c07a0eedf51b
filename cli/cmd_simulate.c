/* pitchx simulate: one model over the run, streamed as CSV in the shared 13-column schema
 * (trace_columns, trace.h).
 *
 * The model is any table of the registry (models.h), chosen by --model NAME: the terrain is
 * built, the model created from the config, settled by its own method and run from there;
 * every model writes rows at t_k = k / output_hz, row 0 the settled state at t = 0. The
 * choices, the help line and the "accepted:" list are the registry's.
 */
#include "run.h"
#include "args.h"
#include "commands.h"
#include "report.h"

#include <stdio.h>
#include <string.h>

/* "NAME (SUMMARY), ... or NAME (SUMMARY); default NAME" of the registry */
static char model_help[1024];
static cli_option options[] = {
    {"--model", "MODEL", model_help},
};

static void build_help(void) {
  size_t n = model_count(), used = 0;
  model_help[0] = '\0';
  for (size_t i = 0; i < n && used < sizeof model_help; i++) {
    const model_ops *m = model_at(i);
    int w = snprintf(model_help + used, sizeof model_help - used, "%s%s (%s)",
                     i == 0 ? "" : (i + 1 == n ? " or " : ", "), m->name, m->summary);
    if (w < 0) break;
    used += (size_t)w;
  }
  if (used < sizeof model_help)
    snprintf(model_help + used, sizeof model_help - used, "; default %s", model_at(0)->name);
}

static const cli_spec spec = {
    .name = "simulate",
    .operands = "CONFIG",
    .summary = "Settle and run one model over [run] duration_s and write its trace as CSV: "
               "t_s,terrain_m,theta_rad,phi_rad,theta_dot_rad_s,phi_dot_rad_s,"
               "theta_ddot_rad_s2,phi_ddot_rad_s2,x1_m,z1_m,tire_force_N,torsion_torque_Nm,"
               "az_m_s2 (13 columns; az_m_s2 the vertical acceleration of the [ride] point).",
    .min_operands = 1,
    .max_operands = 1,
    .out_metavar = "FILE",
    .out_help = "write the CSV atomically to FILE (default: stdout); rows are streamed, so "
                "long runs do not grow in memory",
    .options = options,
    .noptions = 1,
    .allow_long = 1,
    .details = "Solver statistics and the tyre lift-off summary go to stderr, never into the "
               "CSV.\n",
};

int cmd_simulate(int argc, char **argv) {
  cli_args a;
  px_err err = {0};
  build_help();
  int started = cli_start(&spec, argc, argv, &a);
  if (started >= 0) return started;
  const char *name = a.values[0] ? a.values[0] : model_at(0)->name;
  const model_ops *ops = model_find(name);
  if (!ops) {
    char list[512];
    px_errorf(&err, PX_EINPUT, "--model: read '%s'; accepted: %s", name,
              model_names(list, sizeof list, ", "));
    return cli_usage_fail(&spec, &err);
  }
  static cfg_config c;
  int rc = cli_load_config(&a, 0, &c);
  if (rc) return rc;
  const char *in[2];
  int nin = cli_config_inputs(&a, 0, &c, in);
  if (cli_check_out(&spec, a.out, 0, in, nin)) return PX_EINPUT;
  rc = run_guard_check_model(&c, ops, a.allow_long, &err);
  if (rc) return cli_fail(&err);
  terrain tr = {0};
  void *m = NULL;
  model_eq eq;
  report_csv_sink cs;
  memset(&cs, 0, sizeof cs);
  trace_sink sink;
  run_stats st;
  run_stats_init(&st);
  int open = 0;
  run_progress pr;
  rc = terrain_build(&c.terrain, c.run.duration_s, &tr, &err);
  if (!rc) rc = run_terrain_plausible(&c, &tr, &err);
  if (!rc) rc = ops->create(&c, &tr, &m, &err);
  if (!rc) rc = ops->settle(m, &eq, &err);
  if (!rc && eq.note[0]) px_eprintf("pitchx: warning: %s\n", eq.note);
  if (rc) goto cleanup;
  if (a.out && strcmp(a.out, "-") != 0)
    rc = report_csv_sink_open_for(&cs, a.out, &c.vehicle, &sink, &err);
  else
    rc = report_csv_sink_stream_for(&cs, stdout, "stdout", &c.vehicle, &sink, &err);
  if (rc) goto cleanup;
  open = 1;
  sink = run_progress_sink(&pr, sink, ops->name, c.run.duration_s);
  rc = ops->simulate(m, sink, &st, &err);
  if (rc && cs.err.code) err = cs.err; /* a write error stopped the run */
  if (!rc) {
    open = 0;
    rc = report_csv_sink_close(&cs, 1, &err);
  }
  if (!rc) run_print_stats(stderr, ops->name, &c, &st);
cleanup:
  if (open) {
    px_err ignore;
    report_csv_sink_close(&cs, 0, &ignore);
  }
  ops->free(m);
  terrain_free(&tr);
  return rc ? cli_fail(&err) : PX_OK;
}
