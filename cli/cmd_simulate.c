/* pitchx simulate: one model over the run, streamed as CSV in the shared 13-column schema
 * (trace_columns, core.h).
 *
 * analytic: eq. (1)-(4) from the KINSOL settlement, integrated by [analytic] integrator;
 * ode:      the hinged rigid bodies in ODE, settled by their own relaxation, stepped at step_s.
 * Both write rows at t_k = k / output_hz, row 0 the settled state at t = 0.
 */
#include "run.h"
#include "args.h"
#include "commands.h"
#include "report.h"

#include <string.h>

static const cli_option options[] = {
    {"--model", "MODEL",
     "analytic (the paper's equations, SUNDIALS) or ode (rigid bodies in "
     "ODE); default analytic"},
};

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
  int started = cli_start(&spec, argc, argv, &a);
  if (started >= 0) return started;
  const char *model = a.values[0] ? a.values[0] : "analytic";
  int ode = strcmp(model, "ode") == 0;
  if (!ode && strcmp(model, "analytic") != 0) {
    px_errorf(&err, PX_EINPUT, "--model: read '%s'; accepted: analytic, ode", model);
    return cli_usage_fail(&spec, &err);
  }
  static cfg_config c;
  int rc = cli_load_config(&a, 0, &c);
  if (rc) return rc;
  const char *in[2];
  int nin = cli_config_inputs(&a, 0, &c, in);
  if (cli_check_out(&spec, a.out, 0, in, nin)) return PX_EINPUT;
  rc = run_guard_check(&c, ode ? RUN_GUARD_SIMULATE_ODE : RUN_GUARD_SIMULATE_ANALYTIC, a.allow_long,
                       &err);
  if (rc) return cli_fail(&err);
  terrain tr = {0};
  analytic_equilibrium eq;
  report_csv_sink cs;
  memset(&cs, 0, sizeof cs);
  trace_sink sink;
  run_stats st;
  run_stats_init(&st);
  int open = 0;
  run_progress pr;
  if (ode) {
    rc = terrain_build(&c.terrain, c.run.duration_s, &tr, &err);
  } else {
    rc = run_settle(&c, &tr, &eq, &err);
    if (!rc && eq.implausible) px_eprintf("pitchx: warning: %s\n", eq.note);
  }
  if (rc) goto cleanup;
  if (a.out && strcmp(a.out, "-") != 0)
    rc = report_csv_sink_open(&cs, a.out, &sink, &err);
  else
    rc = report_csv_sink_stream(&cs, stdout, "stdout", &sink, &err);
  if (rc) goto cleanup;
  open = 1;
  sink = run_progress_sink(&pr, sink, model, c.run.duration_s);
  if (ode) {
    mbd_equilibrium meq;
    rc = mbd_simulate(&c, &tr, sink, &st, &meq, &err);
  } else {
    double x0[4] = {eq.theta, eq.phi, 0.0, 0.0};
    rc = analytic_simulate(&c, &tr, x0, sink, &st, &err);
  }
  if (rc && cs.err.code) err = cs.err; /* a write error stopped the run */
  if (!rc) {
    open = 0;
    rc = report_csv_sink_close(&cs, 1, &err);
  }
  if (!rc) run_print_stats(stderr, model, &c, &st);
cleanup:
  if (open) {
    px_err ignore;
    report_csv_sink_close(&cs, 0, &ignore);
  }
  terrain_free(&tr);
  return rc ? cli_fail(&err) : PX_OK;
}
