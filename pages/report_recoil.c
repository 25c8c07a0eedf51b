/* The firing part of a run's reports, for a config with a recoil pulse ([recoil], issue 22
 * section 2): each model's peak pitch after the shot, the largest |theta - theta(t_fire)| over
 * t >= fire_time_s, signed, with its time; report.json's "recoil" object and a stderr line per
 * model. Nothing is written without a recoil load. */
#include "pages_internal.h"

#include <math.h>

/* the first recoil load of c, or NULL */
static const cfg_ext_load *recoil_of(const cfg_config *c) {
  for (int i = 0; i < c->vehicle.nload; i++)
    if (c->vehicle.load[i].kind == CFG_LOAD_RECOIL_PULSE) return &c->vehicle.load[i];
  return NULL;
}

typedef struct peak {
  double theta0;  /* theta at the shot, rad */
  double peak;    /* the signed largest theta - theta0 after it, rad */
  double at_s;    /* when, s */
  double theta_s; /* theta there, rad */
} peak;

/* the peak pitch of trace tr after t_fire; 0 when the trace has no row at or after it */
static int peak_after(const trace *tr, double t_fire, peak *p) {
  size_t k0 = 0;
  while (k0 < tr->n && tr->col[TR_T][k0] < t_fire - 1e-9)
    k0++;
  if (k0 >= tr->n) return 0;
  p->theta0 = tr->col[TR_THETA][k0];
  p->peak = 0.0;
  p->at_s = tr->col[TR_T][k0];
  p->theta_s = p->theta0;
  for (size_t k = k0; k < tr->n; k++) {
    double d = tr->col[TR_THETA][k] - p->theta0;
    if (fabs(d) > fabs(p->peak)) {
      p->peak = d;
      p->at_s = tr->col[TR_T][k];
      p->theta_s = tr->col[TR_THETA][k];
    }
  }
  return 1;
}

void run_json_recoil(report_json *j, const run_result *r) {
  const cfg_ext_load *l = recoil_of(&r->cfg);
  if (!l) return;
  report_json_key(j, "recoil");
  report_json_begin_object(j);
  report_json_kv_number(j, "fire_time_s", l->u.recoil.fire_time_s);
  report_json_kv_number(j, "rise_s", l->u.recoil.rise_s);
  report_json_kv_number(j, "duration_s", l->u.recoil.duration_s);
  report_json_kv_number(j, "peak_force_N", l->u.recoil.peak_force_N);
  report_json_kv_number(j, "trunnion_x_m", l->x_m);
  report_json_kv_number(j, "trunnion_z_m", l->z_m);
  report_json_kv_number(j, "elevation_deg", l->u.recoil.elevation_rad * 180.0 / M_PI);
  for (size_t k = 0; k < r->nmodel; k++) {
    peak p;
    if (!peak_after(&r->model[k].out, l->u.recoil.fire_time_s, &p)) continue;
    report_json_key(j, r->model[k].ops->name);
    report_json_begin_object(j);
    report_json_kv_number(j, "theta_at_fire_rad", p.theta0);
    report_json_kv_number(j, "peak_pitch_after_fire_rad", p.peak);
    report_json_kv_number(j, "peak_pitch_after_fire_deg", p.peak * 180.0 / M_PI);
    report_json_kv_number(j, "peak_pitch_at_s", p.at_s);
    report_json_kv_number(j, "theta_at_peak_rad", p.theta_s);
    report_json_end_object(j);
  }
  report_json_end_object(j);
}

void run_print_recoil(const run_result *r) {
  const cfg_ext_load *l = recoil_of(&r->cfg);
  if (!l) return;
  for (size_t k = 0; k < r->nmodel; k++) {
    peak p;
    if (!peak_after(&r->model[k].out, l->u.recoil.fire_time_s, &p)) continue;
    px_eprintf("pitchx: recoil: %s: peak pitch after firing at %.6g s: %+.6g rad (%+.4g deg) "
               "from theta = %.6g rad at the shot, at t = %.6g s\n",
               r->model[k].ops->name, l->u.recoil.fire_time_s, p.peak, p.peak * 180.0 / M_PI,
               p.theta0, p.at_s);
  }
}
