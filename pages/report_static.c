/* The JSON of `pitchx equilibrium` and `pitchx modes`: the settled pose and the modes, and the
 * pieces report.json shares with them (an engine's settlement record, the modes array). */
#include "pages_internal.h"

#include <math.h>

/* an engine's settlement: its own record's fields (eq_fields), else model_eq's generic ones */
void run_json_model_eq(report_json *j, const model_ops *ops, const model_eq *eq) {
  int (*fields)(const model_eq *, model_field *, int) = MODEL_OP2(ops, eq_fields);
  model_field f[MODEL_FIELD_MAX];
  int n = fields ? fields(eq, f, MODEL_FIELD_MAX) : 0;
  report_json_begin_object(j);
  for (int i = 0; i < n; i++)
    switch (f[i].kind) {
    case MODEL_FIELD_INT:
      report_json_kv_int(j, f[i].key, f[i].i);
      break;
    case MODEL_FIELD_BOOL:
      report_json_kv_bool(j, f[i].key, (int)f[i].i);
      break;
    case MODEL_FIELD_STRING:
      report_json_kv_string(j, f[i].key, f[i].s);
      break;
    default:
      report_json_kv_number(j, f[i].key, f[i].x);
    }
  if (n == 0) {
    report_json_kv_number(j, "theta_rad", eq->theta);
    report_json_kv_number(j, "theta_deg", eq->theta * 180 / M_PI);
    report_json_kv_number(j, "phi_rad", eq->phi);
    report_json_kv_number(j, "phi_deg", eq->phi * 180 / M_PI);
    report_json_kv_number(j, "residual", eq->residual);
    report_json_kv_string(j, "residual_unit", eq->residual_unit ? eq->residual_unit : "");
    report_json_kv_string(j, "note", eq->note);
  }
  report_json_end_object(j);
}

void run_json_modes(report_json *j, const model_modes *md) {
  report_json_begin_array(j);
  for (int i = 0; i < md->n; i++) {
    const model_mode *m = &md->mode[i];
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

int run_write_static_json(FILE *f, const cfg_config *c, const model_ops *m, const model_eq *eq,
                          const model_modes *md, px_err *err) {
  report_json j;
  report_json_init(&j, f);
  report_json_begin_object(&j);
  report_json_kv_string(&j, "pitchx_version", px_version());
  report_json_kv_string(&j, "config", c->name);
  report_json_kv_string(&j, "source", c->source);
  report_json_key(&j, "equilibrium");
  run_json_model_eq(&j, m, eq);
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
