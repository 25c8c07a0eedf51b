/* pitchx equilibrium and pitchx modes: the static settlement and its linearization, as JSON.
 *
 *   equilibrium: f(q) = 0, f = generalized forces of eq. (1) and (4) with q' = q'' = 0,
 *                Y held at Y(0); the stable state a released station comes to rest in
 *   modes:       x' = A x about it, x = (theta, phi, theta', phi'); a complex pair gives
 *                fn = |lambda|/2pi, zeta = -Re/|lambda|, fd = Im/2pi; a real eigenvalue is an
 *                overdamped mode with tau = -1/lambda
 */
#include "run.h"
#include "args.h"
#include "commands.h"

static const cli_spec equilibrium_spec = {
    .name = "equilibrium",
    .operands = "CONFIG",
    .summary = "Solve the static equilibrium the station settles in from rebound (KINSOL) and "
               "print it as JSON: theta and phi in rad and deg, the residual, stability and "
               "warnings.",
    .min_operands = 1,
    .max_operands = 1,
    .out_metavar = "FILE",
    .out_help = "write the JSON atomically to FILE (default: stdout)",
    .details = "The equilibrium is solved for Y held at the terrain's value at t = 0. A Newton "
               "solve from rebound can land on an unstable equilibrium; the one reported is the "
               "stable one a released station comes to rest in, checked from the linearized "
               "state matrix.\n",
};

static const cli_spec modes_spec = {
    .name = "modes",
    .operands = "CONFIG",
    .summary = "Linearize about the static equilibrium and print the modes as JSON: natural "
               "frequency, damping ratio and damped frequency of each complex pair, the time "
               "constant of each real (overdamped) eigenvalue, and stability.",
    .min_operands = 1,
    .max_operands = 1,
    .out_metavar = "FILE",
    .out_help = "write the JSON atomically to FILE (default: stdout)",
};

/* both commands: parse, load, settle (and linearize), print one JSON object */
static int settle_json(const cli_spec *spec, int with_modes, int argc, char **argv) {
  cli_args a;
  px_err err = {0};
  int started = cli_start(spec, argc, argv, &a);
  if (started >= 0) return started;
  static cfg_config c;
  int rc = cli_load_config(&a, 0, &c);
  if (rc) return rc;
  const char *in[2];
  int nin = cli_config_inputs(&a, 0, &c, in);
  if (cli_check_out(spec, a.out, 0, in, nin)) return PX_EINPUT;
  terrain tr = {0};
  analytic_equilibrium eq;
  analytic_modes md;
  cli_out out = {0};
  rc = run_settle(&c, &tr, &eq, &err);
  if (!rc && with_modes) rc = analytic_modes_compute(&c.vehicle, &eq, &md, &err);
  if (rc) goto cleanup;
  if (eq.implausible) px_eprintf("pitchx: warning: %s\n", eq.note);
  rc = cli_out_open(&out, a.out, &err);
  if (rc) goto cleanup;
  rc = run_write_static_json(out.f, &c, &eq, with_modes ? &md : NULL, &err);
  if (!rc) rc = cli_out_commit(&out, &err);
cleanup:
  if (rc) cli_out_abort(&out);
  terrain_free(&tr);
  return rc ? cli_fail(&err) : PX_OK;
}

int cmd_equilibrium(int argc, char **argv) {
  return settle_json(&equilibrium_spec, 0, argc, argv);
}

int cmd_modes(int argc, char **argv) {
  return settle_json(&modes_spec, 1, argc, argv);
}
