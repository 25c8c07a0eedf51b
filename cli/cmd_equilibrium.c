/* pitchx equilibrium: the static settlement under gravity with Y held at Y(0), as JSON.
 *
 *   f(q) = 0,  f = generalized forces of eq. (1) and (4) with q' = q'' = 0
 */
#include "app.h"
#include "args.h"
#include "commands.h"
#include "report.h"

#include <math.h>

static const cli_spec spec = {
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

static void write_strings(report_json *j, const char *key, const cfg_config *c) {
  report_json_key(j, key);
  report_json_begin_array(j);
  for (int i = 0; i < c->nwarnings; i++) report_json_string(j, c->warnings[i]);
  report_json_end_array(j);
}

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

int cmd_equilibrium(int argc, char **argv) {
  cli_args a;
  px_err err = {0};
  if (cli_parse(&spec, argc, argv, &a, &err)) return cli_usage_fail(&spec, &err);
  if (a.help) {
    cli_usage(&spec, stdout);
    return fflush(stdout) == 0 ? PX_OK : PX_ERUN;
  }
  static cfg_config c;
  int rc = cli_load_config(&a, 0, &c);
  if (rc) return rc;
  terrain tr = {0};
  analytic_equilibrium eq;
  cli_out out = {0};
  rc = app_settle(&c, &tr, &eq, &err);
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
  write_strings(&j, "warnings", &c);
  report_json_end_object(&j);
  rc = report_json_finish(&j, &err);
  if (!rc) rc = cli_out_commit(&out, &err);
cleanup:
  if (rc) cli_out_abort(&out);
  terrain_free(&tr);
  return rc ? cli_fail(&err) : PX_OK;
}
