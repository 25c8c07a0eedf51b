/* analytic_simulate: the station's response on the output grid t_k = k / output_hz.
 *
 *   x = (theta, phi, th', phi'),  x' = (th', phi', q''(q, q', Y(t)))   eq. (1) and (4)
 *
 * This file checks the inputs, emits the rows and dispatches to the SUNDIALS loop
 * (integ_sundials.c: CVODE BDF/Adams, ARKODE ERK/DIRK) or to the fixed-step RK4
 * (integ_rk4.c). Y(t) is piecewise linear, so Y' jumps at every terrain sample (a kink);
 * both loops stop there. With a unilateral tyre the force kt (Y - z1) is clipped at zero, and
 * the contact changes (roots of Y - z1) are located.
 */
#include "integ_internal.h"

#include <arkode/arkode_butcher_dirk.h>
#include <arkode/arkode_butcher_erk.h>
#include <math.h>
#include <string.h>

void analytic_sim_opts_default(analytic_sim_opts *o) {
  o->kink_stops = 1;
  o->stop_at_outputs = 0;
  o->max_num_steps = 100000000L;
  o->adams_newton = 0;
  o->dirk_table = ARKODE_ARK436L2SA_DIRK_6_3_4;
  o->erk_table = ARKODE_CASH_KARP_6_4_5;
  o->nvec_ops = 2;
  o->restart_step = 0;
  o->kink_reinit = 0;
}

/* the first corner of a recoil pulse after t + INTEG_KINK_EPS_S, on the output grid */
static double next_corner(const integ_run *r, double t) {
  const cfg_vehicle *v = &r->c->vehicle;
  double best = INFINITY;
  for (int i = 0; i < v->nload; i++) {
    if (v->load[i].kind != CFG_LOAD_RECOIL_PULSE) continue;
    double c = vehicle_recoil_next_corner(&v->load[i], t, INTEG_KINK_EPS_S);
    if (isfinite(c)) c = round(c * r->hz) / r->hz;
    if (c > t + INTEG_KINK_EPS_S && c < best) best = c;
  }
  return best;
}

static double next_terrain_kink(integ_run *r, double t);

double integ_next_kink(integ_run *r, double t) {
  double tk = next_terrain_kink(r, t);
  return r->c->vehicle.nload > 0 ? fmin(tk, next_corner(r, t)) : tk;
}

static double next_terrain_kink(integ_run *r, double t) {
  if (!r->o.kink_stops) return INFINITY;
  double tk = terrain_next_kink(r->tr, t, &r->hint_kink);
  while (tk <= t + INTEG_KINK_EPS_S)
    tk = terrain_next_kink(r->tr, tk, &r->hint_kink);
  /* a kink within rounding of an output time is taken to be at it: one stop, not two */
  if (isfinite(tk)) {
    double k = round(tk * r->hz), to = k / r->hz;
    if (fabs(to - tk) <= INTEG_KINK_EPS_S && to > t + INTEG_KINK_EPS_S) tk = to;
  }
  return tk;
}

int integ_emit(integ_run *r, double t, const double x[4]) {
  double Y, row[TR_NCOL];
  terrain_eval(r->tr, t, &Y, NULL, &r->hint_row);
  analytic_row(&r->c->vehicle, t, Y, x, row);
  /* a_z is linear in x_p: the [ride] point (at the station, x_p / L = 1 exactly) */
  row[TR_AZ] *= cfg_ride_point_x(r->c) / r->c->vehicle.station[0].L;
  /* the bilateral spring force, even when unilateral, so that lift-off shows */
  tire_summary_add(&r->st->tire, vehicle_tire_force(r->c->vehicle.station[0].kt, CFG_TIRE_BILATERAL,
                                                    Y - row[TR_Z1]));
  return r->sink.fn(r->sink.user, row);
}

static int check_inputs(const cfg_config *c, const terrain *tr, const double x0[4], trace_sink sink,
                        px_err *err) {
  if (!c || !tr || !x0 || !sink.fn)
    return px_errorf(err, PX_EINPUT, "analytic_simulate: %s is NULL",
                     !c    ? "config"
                     : !tr ? "terrain"
                     : !x0 ? "x0"
                           : "sink.fn");
  int rc = cfg_check_vehicle_shape("analytic", &c->vehicle, err); /* one station */
  /* the integrators hold the paper's 2 degrees of freedom: a recoil pulse, no crane payload yet */
  if (rc == PX_OK) rc = cfg_check_vehicle_loads("analytic", &c->vehicle, CFG_LOADS_RECOIL, err);
  if (rc == PX_OK) rc = cfg_check_loads_run("analytic", &c->vehicle, &c->run, err);
  if (rc != PX_OK) return rc;
  const cfg_run *run = &c->run;
  const cfg_analytic *a = &c->analytic;
  if (!(run->duration_s > 0) || !isfinite(run->duration_s))
    return px_errorf(err, PX_EINPUT, "analytic: [run] duration_s = %g; accepted: finite, > 0",
                     run->duration_s);
  if (!(run->output_hz > 0) || !isfinite(run->output_hz))
    return px_errorf(err, PX_EINPUT, "analytic: [run] output_hz = %g; accepted: finite, > 0",
                     run->output_hz);
  if (llround(run->duration_s * run->output_hz) < 1)
    return px_errorf(err, PX_EINPUT,
                     "analytic: [run] duration_s * output_hz = %g rounds to no output step",
                     run->duration_s * run->output_hz);
  if ((int)a->integrator < 0 || a->integrator >= CFG_INT_COUNT)
    return px_errorf(err, PX_EINPUT, "analytic: [analytic] integrator %d unknown",
                     (int)a->integrator);
  if (!(a->rtol > 0 && a->rtol < 1))
    return px_errorf(err, PX_EINPUT, "analytic: [analytic] rtol = %g; accepted: in (0, 1)",
                     a->rtol);
  if (!(a->atol > 0) || !isfinite(a->atol))
    return px_errorf(err, PX_EINPUT, "analytic: [analytic] atol = %g; accepted: finite, > 0",
                     a->atol);
  if (!(a->max_step_s > 0) || !isfinite(a->max_step_s))
    return px_errorf(err, PX_EINPUT, "analytic: [analytic] max_step_s = %g; accepted: finite, > 0",
                     a->max_step_s);
  return PX_OK;
}

int analytic_simulate_opts(const cfg_config *c, const terrain *tr, const double x0[4],
                           trace_sink sink, run_stats *st, const analytic_sim_opts *o,
                           px_err *err) {
  run_stats local;
  if (!st) st = &local;
  run_stats_init(st);
  int rc = check_inputs(c, tr, x0, sink, err);
  if (rc) return rc;
  double t0 = px_now();

  integ_run r;
  memset(&r, 0, sizeof r);
  r.c = c;
  r.tr = tr;
  analytic_fused_init(&r.p, &c->vehicle);
  r.sink = sink;
  r.st = st;
  if (o)
    r.o = *o;
  else
    analytic_sim_opts_default(&r.o);
  r.hz = c->run.output_hz;
  r.N = llround(c->run.duration_s * c->run.output_hz);
  st->steps = st->rhs_evals = st->jac_evals = st->err_fails = st->conv_fails = 0;
  st->root_events = st->restarts = 0;

  for (int i = 0; i < 4; i++)
    if (!isfinite(x0[i]))
      return px_errorf(err, PX_EINPUT, "analytic: x0[%d] = %g; accepted: finite", i, x0[i]);
  rc = integ_emit(&r, 0.0, x0);
  if (rc) {
    px_errorf(err, rc, "analytic: the trace sink refused the row at t = 0 s (status %d)", rc);
    goto cleanup;
  }
  if (c->analytic.integrator == CFG_INT_RK4)
    rc = integ_rk4(&r, x0, err);
  else
    rc = integ_sundials(&r, x0, err);

cleanup:
  st->wall_s = px_now() - t0;
  return rc;
}

int analytic_simulate(const cfg_config *c, const terrain *tr, const double x0[4], trace_sink sink,
                      run_stats *st, px_err *err) {
  return analytic_simulate_opts(c, tr, x0, sink, st, NULL, err);
}
