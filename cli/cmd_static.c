/* pitchx equilibrium and pitchx modes: the static settlement and its linearization, as JSON.
 *
 *   equilibrium: f(q) = 0, f = generalized forces of eq. (1) and (4) with q' = q'' = 0,
 *                Y held at Y(0); the stable state a released station comes to rest in
 *   modes:       x' = A x about it, x = (theta, phi, theta', phi'); a complex pair gives
 *                fn = |lambda|/2pi, zeta = -Re/|lambda|, fd = Im/2pi; a real eigenvalue is an
 *                overdamped mode with tau = -1/lambda
 */
#include "app.h"
#include "app_report.h"
#include "args.h"
#include "commands.h"
#include "report.h"

#include <math.h>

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

/* the equilibrium object shared with `pitchx modes` */
void app_json_equilibrium(report_json *j, const analytic_equilibrium *eq) {
  report_json_begin_object(j);
  report_json_kv_number(j, "Y0_m", eq->Y0);
  report_json_kv_number(j, "theta_rad", eq->theta);
  report_json_kv_number(j, "theta_deg", eq->theta * 180.0 / M_PI);
  report_json_kv_number(j, "phi_rad", eq->phi);
  report_json_kv_number(j, "phi_deg", eq->phi * 180.0 / M_PI);
  report_json_kv_number(j, "residual_Nm", eq->residual_Nm);
  report_json_kv_number(j, "residual_rel", eq->residual_rel);
  report_json_kv_int(j, "iterations", eq->iterations);
  report_json_kv_bool(j, "stable", eq->stable);
  report_json_kv_bool(j, "implausible", eq->implausible);
  report_json_kv_string(j, "note", eq->note);
  report_json_end_object(j);
}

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

void app_json_modes(report_json *j, const analytic_modes *md) {
  report_json_begin_array(j);
  for (int i = 0; i < md->n; i++) {
    const analytic_mode *m = &md->mode[i];
    report_json_begin_object(j);
    report_json_kv_bool(j, "oscillatory", m->oscillatory);
    report_json_kv_number(j, "fn_hz", m->fn_hz);
    report_json_kv_number(j, "zeta", m->zeta);
    report_json_kv_number(j, "fd_hz", m->oscillatory ? m->fd_hz : NAN);
    /* decay time constant 1/(zeta omega_n) = -1/Re(lambda), for pairs and real roots alike */
    report_json_kv_number(j, "tau_s", m->re < 0 ? -1.0 / m->re : NAN);
    report_json_kv_number(j, "eigenvalue_re_per_s", m->re);
    report_json_kv_number(j, "eigenvalue_im_rad_per_s", m->im);
    report_json_kv_number(j, "shape_theta", m->shape[0]);
    report_json_kv_number(j, "shape_phi", m->shape[1]);
    report_json_end_object(j);
  }
  report_json_end_array(j);
}

/* both commands: parse, load, settle (and linearize), print one JSON object */
static int settle_json(const cli_spec *spec, int with_modes, int argc, char **argv) {
  cli_args a;
  px_err err = {0};
  int started = cli_start(spec, argc, argv, &a);
  if (started >= 0) return started;
  static cfg_config c;
  int rc = cli_load_config(&a, 0, &c);
  if (rc) return rc;
  terrain tr = {0};
  analytic_equilibrium eq;
  analytic_modes md;
  cli_out out = {0};
  rc = app_settle(&c, &tr, &eq, &err);
  if (!rc && with_modes) rc = analytic_modes_compute(&c.station, &eq, &md, &err);
  if (rc) goto cleanup;
  if (eq.implausible) fprintf(stderr, "pitchx: warning: %s\n", eq.note);
  rc = cli_out_open(&out, a.out, &err);
  if (rc) goto cleanup;
  report_json j;
  report_json_init(&j, out.f);
  report_json_begin_object(&j);
  report_json_kv_string(&j, "pitchx_version", px_version());
  report_json_kv_string(&j, "config", c.name);
  report_json_kv_string(&j, "source", c.source);
  report_json_key(&j, "equilibrium");
  app_json_equilibrium(&j, &eq);
  if (with_modes) {
    report_json_kv_bool(&j, "stable", md.stable);
    report_json_key(&j, "modes");
    app_json_modes(&j, &md);
  }
  report_json_key(&j, "warnings");
  report_json_begin_array(&j);
  for (int i = 0; i < c.nwarnings; i++)
    report_json_string(&j, c.warnings[i]);
  report_json_end_array(&j);
  report_json_end_object(&j);
  rc = report_json_finish(&j, &err);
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
