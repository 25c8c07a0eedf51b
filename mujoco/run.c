/* Settling and the run on the output grid.
 *
 * Settling, by MuJoCo's own means, with Y held at Y(0):
 *  1. kinetic dynamic relaxation: released from rebound at rest and stepped by the engine with
 *     all its forces; whenever the kinetic energy q'^T M q' / 2 (mj_mulM) falls from one step
 *     to the next it has passed a peak, the lowest potential along the path, and the velocities
 *     are zeroed there. T + V falls at each reset, so the station creeps into the minimum of V
 *     it falls towards from rebound (a stable equilibrium: the printed k swings the arm over
 *     to phi ~ 149 deg this way). It stops when one release cycle moves the angles by less
 *     than RELAX_TOL_RAD.
 *  2. Newton on qacc(q, q' = 0, Y0) = 0, MuJoCo's own forward dynamics, with a central-
 *     difference Jacobian J = d qacc / d q: q -= J^-1 qacc until a step moves less than
 *     NEWTON_TOL_RAD. The result must be stable (-J = M^-1 K with two positive eigenvalues, the
 *     squared undamped frequencies) and within NEWTON_MOVE_MAX_RAD of the relaxed state.
 *
 * The run: row k at t_k = k / output_hz holds the state at t_k and, from MuJoCo's forward pass
 * at that state and time (the first stage of the step that starts there), qacc and the ride
 * point's framelinacc: the continuous-time accelerations at t_k. With [mujoco] kinks = split
 * (the default) a step that would straddle a terrain kink is split there (grid_step), so RK4
 * keeps its order on the piecewise-linear profile. The last row takes a forward pass only, so
 * st->steps = (rows - 1) * steps per row + the kinks split at (st->restarts).
 */
#include "mujoco_internal.h"
#include "vehicle.h"

#include <math.h>
#include <string.h>

#define RELAX_MAX_S MUJOCO_SETTLE_MAX_S /* simulated time the relaxation may take, s */
#define RELAX_TOL_RAD 1e-7              /* a release cycle's travel that ends the relaxation */
#define NEWTON_TOL_RAD 1e-12            /* a Newton step this small ends the polish */
#define NEWTON_MAX_ITS 40               /* Newton iterations at most */
#define NEWTON_DQ_RAD 1e-6              /* the central differences' step */
#define NEWTON_MOVE_MAX_RAD 1e-3        /* Newton may not leave the relaxed state's neighbourhood */

typedef struct settle_arg {
  mujoco_equilibrium *eq;
  px_err *err;
} settle_arg;

static double kinetic(const mujoco_station *s) {
  mjtNum Mv[2] = {0, 0};
  mj_mulM(s->m, s->d, Mv, s->d->qvel);
  return 0.5 * (s->d->qvel[0] * Mv[0] + s->d->qvel[1] * Mv[1]);
}

/* qacc at q = (theta, phi), at rest, at the held Y */
static int qacc_at(mujoco_station *s, const double q[2], double a[2], px_err *err) {
  mjData *d = s->d;
  d->qpos[s->q_th] = q[0];
  d->qpos[s->q_ph] = q[1];
  d->qvel[s->v_th] = d->qvel[s->v_ph] = 0.0;
  int rc = mujoco__forward(s, err);
  a[0] = d->qacc[s->v_th];
  a[1] = d->qacc[s->v_ph];
  if (rc == PX_OK && !(isfinite(a[0]) && isfinite(a[1])))
    rc = mujoco__fail(s, err, "settling: the accelerations qacc are not finite");
  return rc;
}

static int relax(mujoco_station *s, mujoco_equilibrium *eq, px_err *err) {
  double h = s->e.step_s, last_move = INFINITY;
  long max_steps = (long)ceil(RELAX_MAX_S / h), n;
  double ke_prev = 0.0, th_rel = 0.0, ph_rel = 0.0, x[4];
  long cycle_len = 0;
  int converged = 0;
  for (n = 0; n < max_steps && !converged; n++) {
    int rc = mujoco__step(s, NULL, err);
    if (rc != PX_OK) return rc;
    double ke = kinetic(s);
    cycle_len++;
    if (ke >= ke_prev) {
      ke_prev = ke;
      continue;
    }
    s->d->qvel[s->v_th] = s->d->qvel[s->v_ph] = 0.0;
    eq->resets++;
    mujoco_coords(s, x);
    double move = fmax(fabs(x[0] - th_rel), fabs(x[1] - ph_rel));
    if (cycle_len >= 2 && move < RELAX_TOL_RAD) converged = 1;
    last_move = move;
    th_rel = x[0];
    ph_rel = x[1];
    ke_prev = 0.0;
    cycle_len = 0;
  }
  eq->relax_steps = n;
  eq->settle_s = (double)n * h;
  if (!converged) {
    mujoco_coords(s, x);
    return px_errorf(err, PX_ERUN,
                     "mujoco: settling did not come to rest in %g s simulated (%ld steps, %ld "
                     "resets; theta = %.6g rad, phi = %.6g rad, last cycle's travel %.3g rad, "
                     "accepted below %.3g rad): check the station's parameters or reduce "
                     "[mujoco] step_s (now %g s)",
                     RELAX_MAX_S, n, eq->resets, x[0], x[1], last_move, RELAX_TOL_RAD, h);
  }
  return PX_OK;
}

/* Newton from q (in place); J gets d qacc / d q at the result */
static int newton(mujoco_station *s, double q[2], double J[2][2], mujoco_equilibrium *eq,
                  px_err *err) {
  double a[2], step = INFINITY;
  int it;
  for (it = 0; it < NEWTON_MAX_ITS; it++) {
    for (int j = 0; j < 2; j++) {
      double qp[2] = {q[0], q[1]}, qm[2] = {q[0], q[1]}, ap[2], am[2];
      qp[j] += NEWTON_DQ_RAD;
      qm[j] -= NEWTON_DQ_RAD;
      int rc = qacc_at(s, qp, ap, err);
      if (rc == PX_OK) rc = qacc_at(s, qm, am, err);
      if (rc != PX_OK) return rc;
      J[0][j] = (ap[0] - am[0]) / (2 * NEWTON_DQ_RAD);
      J[1][j] = (ap[1] - am[1]) / (2 * NEWTON_DQ_RAD);
    }
    int rc = qacc_at(s, q, a, err);
    if (rc != PX_OK) return rc;
    double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    if (!(fabs(det) > 0) || !isfinite(det))
      return mujoco__fail(s, err, "settling: the Jacobian of qacc is singular");
    double d0 = -(J[1][1] * a[0] - J[0][1] * a[1]) / det;
    double d1 = -(-J[1][0] * a[0] + J[0][0] * a[1]) / det;
    q[0] += d0;
    q[1] += d1;
    step = fmax(fabs(d0), fabs(d1));
    if (step < NEWTON_TOL_RAD) break;
  }
  eq->newton_its = it + (it < NEWTON_MAX_ITS);
  if (!(step < NEWTON_TOL_RAD))
    return px_errorf(err, PX_ERUN,
                     "mujoco: settling: Newton on qacc = 0 did not converge in %d iterations "
                     "(last step %.3g rad; accepted below %.3g rad) at theta = %.9g rad, phi = "
                     "%.9g rad",
                     NEWTON_MAX_ITS, step, NEWTON_TOL_RAD, q[0], q[1]);
  return PX_OK;
}

static int settle_fn(mujoco_station *s, void *argp) {
  settle_arg *sa = argp;
  mujoco_equilibrium *eq = sa->eq;
  px_err *err = sa->err;
  size_t hint = 0;
  terrain_eval(s->tr, 0.0, &s->y0, NULL, &hint);
  s->hold_y = 1;
  mj_resetData(s->m, s->d); /* rebound, at rest, t = 0 */
  s->t0 = 0.0;
  s->n = 0;
  int rc = relax(s, eq, err);
  double x[4], q[2], J[2][2];
  mujoco_coords(s, x);
  q[0] = x[0];
  q[1] = x[1];
  s->n = 0; /* Newton evaluates at t = 0 */
  if (rc == PX_OK) rc = newton(s, q, J, eq, err);
  if (rc != PX_OK) return rc;
  eq->newton_move_rad = fmax(fabs(q[0] - x[0]), fabs(q[1] - x[1]));
  double a[2];
  rc = qacc_at(s, q, a, err);
  if (rc != PX_OK) return rc;
  mjtNum f[2];
  mj_mulM(s->m, s->d, f, s->d->qacc);
  eq->theta = q[0];
  eq->phi = q[1];
  eq->Y0 = s->y0;
  eq->residual_Nm = fmax(fabs(f[0]), fabs(f[1]));
  eq->residual_rad_s2 = fmax(fabs(a[0]), fabs(a[1]));
  /* -J = M^-1 K: its eigenvalues are the squared undamped frequencies */
  double tr = -(J[0][0] + J[1][1]), det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
  double disc = sqrt(fmax(0.0, 0.25 * tr * tr - det));
  eq->omega2_lo_s2 = 0.5 * tr - disc;
  eq->omega2_hi_s2 = 0.5 * tr + disc;
  if (!(eq->omega2_lo_s2 > 0))
    return px_errorf(err, PX_ERUN,
                     "mujoco: settling ended at theta = %.9g rad, phi = %.9g rad, which is not a "
                     "stable equilibrium (eigenvalues of -d qacc/d q: %.6g and %.6g 1/s^2)",
                     q[0], q[1], eq->omega2_lo_s2, eq->omega2_hi_s2);
  if (!(eq->newton_move_rad < NEWTON_MOVE_MAX_RAD))
    return px_errorf(err, PX_ERUN,
                     "mujoco: settling: Newton moved %.3g rad from the relaxed state (accepted "
                     "below %.3g rad): theta = %.9g rad, phi = %.9g rad",
                     eq->newton_move_rad, NEWTON_MOVE_MAX_RAD, q[0], q[1]);
  return PX_OK;
}

int mujoco_settle(mujoco_station *s, mujoco_equilibrium *eq, px_err *err) {
  if (!s) return px_errorf(err, PX_EINPUT, "mujoco_settle: station is NULL");
  mujoco_equilibrium local;
  if (!eq) eq = &local;
  memset(eq, 0, sizeof *eq);
  settle_arg a = {eq, err};
  int rc = mujoco__guard(s, settle_fn, &a, err);
  s->hold_y = 0;
  if (rc == PX_OK) {
    double x[4] = {eq->theta, eq->phi, 0.0, 0.0};
    rc = mujoco_set_state(s, 0.0, x, err);
  }
  return rc;
}

/* ---------------------------------------------------------------- the run */

typedef struct run_arg {
  const cfg_config *c;
  trace_sink sink;
  run_stats *st;
  long nper, nrows;
  int split;    /* 1: no engine step straddles a terrain kink ([mujoco] kinks = split) */
  double kink;  /* the next terrain kink at or after the current time, s (INFINITY: none) */
  size_t khint; /* terrain segment cache of the kink search */
  long steps;   /* engine steps taken, the split ones counted each */
  long splits;  /* kinks a step of step_s was split at */
  px_err *err;
} run_arg;

static int emit(run_arg *a, const double row[TR_NCOL]) {
  if (a->st)
    tire_summary_add(&a->st->tire, vehicle_tire_force(a->c->vehicle.station[0].kt,
                                                      CFG_TIRE_BILATERAL, row[TR_Y] - row[TR_Z1]));
  if (!a->sink.fn) return PX_OK;
  int rc = a->sink.fn(a->sink.user, row);
  if (rc != 0)
    return px_errorf(a->err, rc, "mujoco: the trace sink stopped the run at t = %g s%s%s",
                     row[TR_T], trace_sink_why()[0] ? ": " : "", trace_sink_why());
  return PX_OK;
}

/* One step of [mujoco] step_s from t = t0 + n step_s to t0 + (n + 1) step_s. With kinks = split
 * it is taken in pieces that end at every terrain kink inside it (Y(t) is piecewise linear, its
 * slope jumps at each sample): RK4's stages then see a Y that is linear within each engine
 * step, as the analytic model's integrators do (they stop at every kink), and RK4 keeps its
 * fourth order. A kink within KINK_EPS_S of either end is no split (the piece would be
 * rounding). row, when not NULL, gets the row of t from the first piece's forward pass. */
#define KINK_EPS_S 1e-9
static int grid_step(mujoco_station *s, run_arg *a, double row[TR_NCOL]) {
  double h = s->e.step_s, t = s->t0 + (double)s->n * h, te = s->t0 + (double)(s->n + 1) * h;
  double tc = t;
  int rc = PX_OK;
  while (a->split && a->kink < te - KINK_EPS_S && rc == PX_OK) {
    if (a->kink > tc + KINK_EPS_S) {
      rc = mujoco__step_span(s, tc, a->kink - tc, row, a->err);
      row = NULL;
      a->steps++;
      a->splits++;
      tc = a->kink;
    }
    a->kink = terrain_next_kink(s->tr, a->kink, &a->khint);
  }
  if (rc == PX_OK) {
    /* unsplit, the step is step_s itself (te - t would round differently) */
    rc = mujoco__step_span(s, tc, tc == t ? h : te - tc, row, a->err);
    a->steps++;
  }
  if (rc != PX_OK) return rc;
  s->n++;
  s->d->time = te;
  if (a->split && a->kink <= te + KINK_EPS_S) a->kink = terrain_next_kink(s->tr, te, &a->khint);
  return PX_OK;
}

static int run_fn(mujoco_station *s, void *argp) {
  run_arg *a = argp;
  a->kink = a->split ? terrain_next_kink(s->tr, mujoco_time(s), &a->khint) : INFINITY;
  for (long k = 0; k < a->nrows; k++) {
    double row[TR_NCOL];
    int rc;
    if (k + 1 < a->nrows) {
      rc = grid_step(s, a, row);
    } else { /* the last row: the forward pass of its state, no step after it */
      double x[4];
      mujoco_coords(s, x);
      rc = mujoco__forward(s, a->err);
      if (rc == PX_OK) mujoco__row(s, mujoco_time(s), x, row);
    }
    if (rc != PX_OK) return rc;
    row[TR_T] = (double)k / a->c->run.output_hz;
    rc = emit(a, row);
    if (rc != PX_OK) return rc;
    if (k + 1 == a->nrows) break;
    for (long j = 1; j < a->nper; j++) {
      rc = grid_step(s, a, NULL);
      if (rc != PX_OK) return rc;
    }
  }
  return PX_OK;
}

/* the output grid: steps per output interval and rows */
static int grid(const cfg_config *c, long *nper, long *nrows, px_err *err) {
  double hz = c->run.output_hz, dur = c->run.duration_s, h = c->mujoco.step_s;
  int rc = cfg_check_number("mujoco", "run", "output_hz", hz, err);
  if (rc == PX_OK) rc = cfg_check_number("mujoco", "mujoco", "step_s", h, err);
  if (rc != PX_OK) return rc;
  if (!(isfinite(dur) && dur > 0))
    return px_errorf(err, PX_EINPUT, "mujoco: [run] duration_s: read %.17g; accepted: > 0", dur);
  if (!(c->mujoco.kinks == CFG_MJ_KINKS_SPLIT || c->mujoco.kinks == CFG_MJ_KINKS_STRADDLE))
    return px_errorf(err, PX_EINPUT, "mujoco: [mujoco] kinks: read %d; accepted: split, straddle",
                     (int)c->mujoco.kinks);
  *nper = cfg_steps_per_output(hz, h);
  if (*nper < 1) {
    double r = round((1.0 / hz) / h);
    return px_errorf(err, PX_EINPUT,
                     "mujoco: [mujoco] step_s: read %.17g with [run] output_hz = %.17g; "
                     "accepted: a whole fraction of the output interval 1/output_hz = %.17g s "
                     "(for example %.17g)",
                     h, hz, 1.0 / hz, 1.0 / (hz * (r < 1 ? 1 : r)));
  }
  *nrows = (long)floor(dur * hz + 1e-9) + 1;
  return PX_OK;
}

int mujoco_check_run(const cfg_config *c, px_err *err) {
  long nper = 0, nrows = 0;
  return grid(c, &nper, &nrows, err);
}

int mujoco_run(mujoco_station *s, const cfg_config *c, trace_sink sink, run_stats *st,
               px_err *err) {
  if (!s || !c) return px_errorf(err, PX_EINPUT, "mujoco_run: station or config is NULL");
  long nper = 0, nrows = 0;
  int rc = grid(c, &nper, &nrows, err);
  if (rc != PX_OK) return rc;
  run_arg a = {c, sink, st, nper, nrows, s->e.kinks == CFG_MJ_KINKS_SPLIT, INFINITY, 0, 0, 0, err};
  rc = mujoco__guard(s, run_fn, &a, err);
  if (st) {
    st->steps = a.steps;
    st->restarts = a.split ? a.splits : -1; /* as the analytic model's stops at kinks */
  }
  return rc;
}
