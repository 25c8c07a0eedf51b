/* A run: build, settle, then step on the output grid t_k = k / output_hz.
 *
 * Row k holds the state (x_k, v_k) at t_k read from the hinges and bodies, and the
 * accelerations
 *   theta''_k = (theta'(t_k + h) - theta'(t_k)) / h,  phi''_k likewise,
 * the forward difference over the step that starts at t_k. With ODE's symplectic Euler
 * (v+ = v + h a(x_k, v_k, t_k)) that difference is exactly the acceleration the engine applied
 * from the state at t_k: it belongs to t_k, and to the row's other columns. The last row takes
 * one extra step for it. The [ride] point's vertical acceleration is the same forward
 * difference of the hull body's point velocity read from ODE (mbd_point_vz):
 *   a_z,k = (v_z,p(t_k + h) - v_z,p(t_k)) / h.
 */
#include "mbd_internal.h"
#include "vehicle.h"

#include <math.h>
#include <string.h>

typedef struct run_arg {
  const cfg_config *c;
  trace_sink sink;
  run_stats *st;
  long nper, nrows;
  px_err *err;
} run_arg;

static int run_fn(mbd_station *s, void *argp) {
  run_arg *a = argp;
  const cfg_station *p = &s->v.station[0];
  double h = s->e.step_s, hz = a->c->run.output_hz;
  size_t hint = 0;
  double xp = mbd_point_x(s, a->c);
  for (long k = 0; k < a->nrows; k++) {
    double x[4], x1, z1, Y, row[TR_NCOL];
    double t = (double)k / hz;
    mbd_coords(s, x);
    mbd_wheel(s, &x1, &z1);
    terrain_eval(s->tr, t, &Y, NULL, &hint);
    double vz0 = mbd_point_vz(s, xp);
    int rc = mbd__step(s, a->err);
    if (rc != PX_OK) return rc;
    double rate_th = dJointGetHingeAngleRate(s->hinge_o);
    double rate_ph = dJointGetHingeAngleRate(s->hinge_p);
    double F = vehicle_tire_force(p->kt, CFG_TIRE_BILATERAL, Y - z1); /* for the summary */
    row[TR_T] = t;
    row[TR_Y] = Y;
    row[TR_THETA] = x[0];
    row[TR_PHI] = x[1];
    row[TR_THETA_D] = x[2];
    row[TR_PHI_D] = x[3];
    row[TR_THETA_DD] = (rate_th - x[2]) / h;
    row[TR_PHI_DD] = (rate_ph - x[3]) / h;
    row[TR_X1] = x1;
    row[TR_Z1] = z1;
    row[TR_FT] = vehicle_tire_force(p->kt, p->tire, Y - z1);
    row[TR_TQ] = s->strut ? s->strut_Q : vehicle_torsion_torque(p->k, p->ct, x[1], x[3]);
    row[TR_AZ] = (mbd_point_vz(s, xp) - vz0) / h;
    if (a->st) tire_summary_add(&a->st->tire, F);
    if (a->sink.fn) {
      rc = a->sink.fn(a->sink.user, row);
      if (rc != 0)
        return px_errorf(a->err, rc, "mbd: the trace sink stopped the run at t = %g s%s%s", t,
                         trace_sink_why()[0] ? ": " : "", trace_sink_why());
    }
    if (k + 1 == a->nrows) break;
    for (long j = 1; j < a->nper; j++) {
      rc = mbd__step(s, a->err);
      if (rc != PX_OK) return rc;
    }
  }
  return PX_OK;
}

/* the output grid: steps per output interval and rows, PX_EINPUT when step_s does not divide
 * the output interval */
static int grid(const cfg_config *c, long *nper, long *nrows, px_err *err) {
  double hz = c->run.output_hz, dur = c->run.duration_s, h = c->mbd.step_s;
  int rc = cfg_check_number("mbd", "run", "output_hz", hz, err);
  if (rc == PX_OK) rc = cfg_check_number("mbd", "mbd", "step_s", h, err);
  if (rc != PX_OK) return rc;
  if (!(isfinite(dur) && dur > 0)) /* a derived length may pass the key's 1e6 s */
    return px_errorf(err, PX_EINPUT, "mbd: [run] duration_s: read %.17g; accepted: > 0", dur);
  *nrows = (long)floor(dur * hz + 1e-9) + 1;
  if (c->mbd.step == CFG_MBD_ADAPTIVE) { /* lands on every output time by itself */
    *nper = 0;
    if (!(c->mbd.min_step_s > 0 && c->mbd.min_step_s <= h && c->mbd.tol_rad_s2 > 0))
      return px_errorf(err, PX_EINPUT,
                       "mbd: [mbd] min_step_s: read %.17g with step_s = %.17g s and tol_rad_s2 "
                       "= %.17g; accepted: 0 < min_step_s <= step_s, tol_rad_s2 > 0",
                       c->mbd.min_step_s, h, c->mbd.tol_rad_s2);
    return PX_OK;
  }
  *nper = cfg_steps_per_output(hz, h);
  if (*nper < 1) {
    double r = round((1.0 / hz) / h);
    return px_errorf(err, PX_EINPUT,
                     "mbd: [mbd] step_s: read %.17g; accepted: a whole fraction of the output "
                     "interval 1/output_hz = %.17g s (for example %.17g)",
                     h, 1.0 / hz, 1.0 / (hz * (r < 1 ? 1 : r)));
  }
  return PX_OK;
}

int mbd_check_run(const cfg_config *c, px_err *err) {
  long nper = 0, nrows = 0;
  return grid(c, &nper, &nrows, err);
}

int mbd_run(mbd_station *s, const cfg_config *c, trace_sink sink, run_stats *st, px_err *err) {
  long nper = 0, nrows = 0;
  int rc = grid(c, &nper, &nrows, err);
  if (rc != PX_OK) return rc;
  long n0 = s->n;
  run_arg a = {c, sink, st, nper, nrows, err};
  if (c->mbd.step == CFG_MBD_ADAPTIVE)
    rc = mbd__run_adaptive(s, c, sink, st, nrows, err);
  else
    rc = mbd__guard(s, run_fn, &a, err);
  if (st) st->steps = s->n - n0;
  return rc;
}

int mbd_simulate(const cfg_config *c, const terrain *tr, trace_sink sink, run_stats *st,
                 mbd_equilibrium *eq_out, px_err *err) {
  double w0 = px_now();
  mbd_station *s = NULL;
  mbd_equilibrium eq;
  memset(&eq, 0, sizeof eq);
  int rc = PX_OK;
  if (!c || !tr) return px_errorf(err, PX_EINPUT, "mbd_simulate: config or terrain is NULL");
  if (st) {
    run_stats_init(st);
    st->rhs_evals = st->jac_evals = st->err_fails = st->conv_fails = -1;
    st->root_events = st->restarts = -1;
  }
  long nper = 0, nrows = 0;
  rc = grid(c, &nper, &nrows, err);
  if (rc != PX_OK) return rc;
  rc = mbd_create(c, tr, &s, err);
  if (rc != PX_OK) goto cleanup;
  rc = mbd_settle(s, &eq, err);
  if (rc != PX_OK) goto cleanup;
  rc = mbd_run(s, c, sink, st, err);

cleanup:
  if (eq_out) *eq_out = eq;
  if (st) {
    st->settle_s = eq.settle_s;
    st->wall_s = px_now() - w0;
  }
  mbd_free(s);
  return rc;
}
