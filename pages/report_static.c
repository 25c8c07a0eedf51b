/* The JSON of `pitchx equilibrium` and `pitchx modes`: the settled pose and the modes. */
#include "pages_internal.h"

#include <math.h>

/* the equilibrium object (also in report.json) */
void run_json_equilibrium(report_json *j, const analytic_equilibrium *eq) {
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

void run_json_modes(report_json *j, const analytic_modes *md) {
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

int run_write_static_json(FILE *f, const cfg_config *c, const analytic_equilibrium *eq,
                          const analytic_modes *md, px_err *err) {
  report_json j;
  report_json_init(&j, f);
  report_json_begin_object(&j);
  report_json_kv_string(&j, "pitchx_version", px_version());
  report_json_kv_string(&j, "config", c->name);
  report_json_kv_string(&j, "source", c->source);
  report_json_key(&j, "equilibrium");
  run_json_equilibrium(&j, eq);
  if (md) {
    report_json_kv_bool(&j, "stable", md->stable);
    report_json_key(&j, "modes");
    run_json_modes(&j, md);
  }
  report_json_key(&j, "warnings");
  report_json_begin_array(&j);
  for (int i = 0; i < c->nwarnings; i++)
    report_json_string(&j, c->warnings[i]);
  report_json_end_array(&j);
  report_json_end_object(&j);
  return report_json_finish(&j, err);
}
