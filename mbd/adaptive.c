/* The adaptive run ([mbd] step = adaptive, opt-in, docs/mbd.md): one trajectory of the engine
 * whose step is refined per output interval, landing on every output time t_k = k / output_hz.
 *
 * Centred: x+ = x + h v+, v+ = v + h a is the leapfrog with the velocities at the half steps.
 * Its only first-order term was the torsion damper reading the engine's rate, half a step
 * old; in this run the damper reads the rate at the step's start, v + h_p a_p / 2 (station.c),
 * the rows report that rate, and when the step size changes the bodies' velocities are moved
 * to half the new step (mbd__restagger), so the scheme stays centred through every change.
 *
 * ODE's step is symplectic Euler: v+ = v + h a_n, with a_n = (v+ - v) / h the acceleration the
 * engine applied from the state at t_n. The trapezoidal step would have used (a_n + a_n+1) / 2;
 * the two differ in the velocity by h |a_n+1 - a_n| / 2, the leading local error of the Euler
 * step (h^2 a' / 2). Per unit time that is
 *   e_n = max(|theta''_n+1 - theta''_n|, |phi''_n+1 - phi''_n|) / 2      (rad/s^2),
 * an error per unit step, held below [mbd] tol_rad_s2.
 *
 * Sub-stepping with rejection: each output interval [t_k, t_k+1) is taken in n equal steps
 * from its saved state (bodies' positions, quaternions, velocities: dWorldStep keeps no joint
 * state). e is the largest e_n over the consecutive pairs of steps in the interval's second
 * half: the first steps after a change of size carry a transient of ODE's velocity-level
 * joints (the constraint drift J v / h of the previous size), which no smaller step removes,
 * so they are left out. e > tol: the interval is restored and taken again with 2n steps (every
 * step counts, the discarded ones as "rejected"); e < 0.4 tol: the next interval halves n. n
 * runs from the smallest count whose step is at most step_s (at least 3) to the largest whose
 * step is at least min_step_s; at that end the interval is accepted whatever its error. The
 * world's ERP is set to erp (h / step_s)^2 before each step, so that the joints' position
 * correction erp e / h^2 is the same acceleration whatever the step. Every row comes from the
 * step that starts at its output time, with the row's accelerations the forward differences
 * over it, as in the fixed run (simulate.c). A fixed sequence of double operations: the run is
 * the same, byte for byte, every time.
 */
#include "mbd_internal.h"
#include "vehicle.h"

#include <math.h>
#include <string.h>

/* one step taken: its start, size, acceleration and (when it starts on the grid) its row */
typedef struct pend {
  double t, h;  /* start time and size */
  double hprop; /* the controller's proposal before the landing clip */
  long kn;      /* index of the next output time after t */
  long k;       /* row index when t is an output time, else -1 */
  double a[2];  /* theta'', phi'' applied over the step */
  double az;    /* the ride point's vertical acceleration over the step (when wanted) */
  double row[TR_NCOL];
  double F; /* bilateral tyre force at the start, for the summary */
} pend;

typedef struct actx {
  mbd_station *s;
  const cfg_config *c;
  double hz, hmin, hmax, tol, xp;
  px_err *err;
} actx;

/* the step from t with the proposal h: shortened to land on the output time tout when it would
 * pass it or end within half a step of it */
static double clip(double t, double h, double tout, int *lands) {
  double r = tout - t;
  *lands = 0;
  if (h >= r * (1 - 1e-6)) { /* the last step of an interval: lands exactly */
    *lands = 1;
    return r;
  }
  if (h > 0.5 * r) return 0.5 * r;
  return h;
}

/* takes one step of the proposal hprop from the station's state at time t (next output kn) */
static int take(actx *x, pend *P, double t, long kn, long k, double hprop, int want_az) {
  mbd_station *s = x->s;
  int lands = 0;
  double tout = (double)kn / x->hz;
  double h = clip(t, hprop, tout, &lands);
  P->t = t;
  P->h = h;
  P->hprop = hprop;
  P->kn = kn;
  P->k = k;
  double c0[4], x1 = 0, z1 = 0, Y = 0, vz0 = 0;
  mbd_coords(s, c0);
  double eng[2] = {c0[2], c0[3]}; /* the engine's rates, half the previous step earlier */
  c0[2] += 0.5 * s->last_h * s->last_a[0];
  c0[3] += 0.5 * s->last_h * s->last_a[1];
  if (k >= 0) {
    mbd_wheel(s, &x1, &z1);
    size_t hint = s->hint;
    terrain_eval(s->tr, t, &Y, NULL, &hint);
  }
  if (k >= 0 || want_az) vz0 = mbd_point_vz(s, x->xp);
  /* the joints' position correction at the step's own size: ERP (h / step_s)^2 keeps its
     acceleration ERP e / h^2 the same whatever h (docs/mbd.md) */
  dWorldSetERP(s->world, s->e.erp * (h / x->hmax) * (h / x->hmax));
  int rc = mbd__step_h(s, t, h, x->err);
  if (rc != PX_OK) return rc;
  if (lands) s->t = tout;
  double rth = dJointGetHingeAngleRate(s->hinge_o), rph = dJointGetHingeAngleRate(s->hinge_p);
  P->a[0] = (rth - eng[0]) / h;
  P->a[1] = (rph - eng[1]) / h;
  if (k >= 0 || want_az) P->az = (mbd_point_vz(s, x->xp) - vz0) / h;
  if (k < 0) return PX_OK;
  const cfg_station *p = &s->v.station[0];
  double *row = P->row;
  row[TR_T] = t;
  row[TR_Y] = Y;
  row[TR_THETA] = c0[0];
  row[TR_PHI] = c0[1];
  row[TR_THETA_D] = c0[2];
  row[TR_PHI_D] = c0[3];
  row[TR_THETA_DD] = P->a[0];
  row[TR_PHI_DD] = P->a[1];
  row[TR_X1] = x1;
  row[TR_Z1] = z1;
  row[TR_FT] = vehicle_tire_force(p->kt, p->tire, Y - z1);
  row[TR_TQ] = s->strut ? s->strut_Q : vehicle_torsion_torque(p->k, p->ct, c0[1], c0[3]);
  row[TR_AZ] = P->az;
  P->F = vehicle_tire_force(p->kt, CFG_TIRE_BILATERAL, Y - z1);
  return PX_OK;
}

typedef struct arun {
  const cfg_config *c;
  trace_sink sink;
  run_stats *st;
  long nrows;
  px_err *err;
} arun;

static int emit(const arun *a, const pend *A) {
  if (a->st) tire_summary_add(&a->st->tire, A->F);
  if (!a->sink.fn) return PX_OK;
  int rc = a->sink.fn(a->sink.user, A->row);
  if (rc != 0)
    return px_errorf(a->err, rc, "mbd: the trace sink stopped the run at t = %g s%s%s",
                     A->row[TR_T], trace_sink_why()[0] ? ": " : "", trace_sink_why());
  return PX_OK;
}

/* The second step of a recoil corner's interval, from t_k + h, taken twice. The dampers read the
 * rate at a step's start as v + h a_p / 2 with the previous step's accelerations a_p (station.c,
 * strut.c), and the previous step here is the corner's, whose kick is the pulse's mean across
 * the corner: half the force before it, half after. So the rate is off by h/4 of the jump in
 * the accelerations and the step's damper force with it; the strut's damper is stiff enough
 * that this shifted a_1, and the row's 2 a_1 - a_2, by 0.29 rad/s^2 (0.5 %) at h = 1e-4 s (the
 * torsion damper's share is small). The first take gives the accelerations of the step itself,
 * right of the corner; the step is taken again from its saved state with those as a_p, so the
 * rate is second order again. */
static int retake(actx *x, pend *P, double t, long kn, double h, int want_az) {
  mbd_station *s = x->s;
  mbd_snap S;
  mbd__save(s, &S);
  int rc = take(x, P, t, kn, -1, h, want_az);
  if (rc != PX_OK) return rc;
  double la[2] = {s->last_a[0], s->last_a[1]}, lab[MBD_NBODY_MAX][6];
  memcpy(lab, s->last_ab, sizeof lab);
  mbd__restore(s, &S);
  s->last_a[0] = la[0];
  s->last_a[1] = la[1];
  memcpy(s->last_ab, lab, sizeof lab);
  return take(x, P, t, kn, -1, h, want_az);
}

/* one output interval [t_k, t_k+1) in n equal steps from the station's state at t_k; *e gets
 * the error estimate over the consecutive pairs of steps in the interval's second half (the
 * first steps after a change of size carry the joints' correction transient, docs/mbd.md);
 * the row of t_k into *R. When the step size changed at t_k (changed), the first step's
 * accelerations carry the previous size's constraint drift (J v / h_prev-scaled, an O(1)
 * error), so the row's accelerations are the linear extrapolation to t_k of the next two
 * steps' (2 a_1 - a_2), which are free of it. At a recoil corner (corner) the same, with the
 * second step taken twice (retake). */
static int interval(actx *x, long k, long n, int changed, int corner, pend *R, double *e) {
  mbd_station *s = x->s;
  double tk = (double)k / x->hz, h = (1.0 / x->hz) / (double)n, aprev[2] = {0, 0};
  double a1[3] = {0, 0, 0};
  *e = 0.0;
  for (long j = 0; j < n; j++) {
    pend P;
    double t = tk + (double)j * h;
    int want = changed && (j == 1 || j == 2);
    int rc = corner && j == 1 ? retake(x, &P, t, k + 1, h, want)
                              : take(x, j == 0 ? R : &P, t, k + 1, j == 0 ? k : -1, h, want);
    if (rc != PX_OK) return rc;
    const double *a = j == 0 ? R->a : P.a;
    if (j >= 2 && 2 * j >= n)
      *e = fmax(*e, 0.5 * fmax(fabs(a[0] - aprev[0]), fabs(a[1] - aprev[1])));
    aprev[0] = a[0];
    aprev[1] = a[1];
    if (want && j == 1) {
      a1[0] = P.a[0];
      a1[1] = P.a[1];
      a1[2] = P.az;
    } else if (want && j == 2) {
      R->row[TR_THETA_DD] = 2.0 * a1[0] - P.a[0];
      R->row[TR_PHI_DD] = 2.0 * a1[1] - P.a[1];
      R->row[TR_AZ] = 2.0 * a1[2] - P.az;
    }
  }
  s->t = (double)(k + 1) / x->hz;
  return PX_OK;
}

/* 1 when the output time k / hz is a corner of a recoil pulse of the station (to 1e-6 of an
 * output interval: the corners lie on the output grid, cfg_check_recoil_run). The first step
 * from a corner kicks with the pulse's mean over [t - h/2, t + h/2], across the corner
 * (station.c, add_recoil), so the row there takes its accelerations from the next two steps,
 * as after a change of size: their extrapolation to t_k, the right limit of the pulse */
static int at_corner(const mbd_station *s, long k, double hz) {
  for (int i = 0; i < s->v.nload; i++) {
    const cfg_ext_load *l = &s->v.load[i];
    if (l->kind != CFG_LOAD_RECOIL_PULSE) continue;
    double t0 = l->u.recoil.fire_time_s;
    const double c[3] = {t0, t0 + l->u.recoil.rise_s, t0 + l->u.recoil.duration_s};
    for (int j = 0; j < 3; j++)
      if (fabs(c[j] * hz - (double)k) <= 1e-6) return 1;
  }
  return 0;
}

static int adaptive_fn(mbd_station *s, void *argp) {
  arun *a = argp;
  actx x = {s,
            a->c,
            a->c->run.output_hz,
            s->e.min_step_s,
            s->e.step_s,
            s->e.tol_rad_s2,
            mbd_point_x(s, a->c),
            a->err};
  double T = 1.0 / x.hz;
  long nbase = (long)ceil(T / x.hmax * (1 - 1e-12)), nmax = (long)floor(T / x.hmin * (1 + 1e-12));
  if (nbase < 3) nbase = 3;
  if (nmax < nbase) nmax = nbase;
  long rejected = 0, n = nbase, nlast = nbase;
  double hlo = INFINITY, hhi = 0.0;
  s->var_time = 1;
  s->t = 0.0;
  s->centred = 1;
  s->last_a[0] = s->last_a[1] = s->last_h = 0.0; /* from rest */
  memset(s->last_ab, 0, sizeof s->last_ab);
  int rc = PX_OK;
  for (long k = 0; k < a->nrows && rc == PX_OK; k++) {
    mbd_snap S;
    mbd__save(s, &S);
    pend R;
    double e = 0.0;
    long n0 = s->n;
    for (;;) {
      int corner = s->v.nload > 0 && at_corner(s, k, x.hz);
      rc = interval(&x, k, n, (k > 0 && n != nlast) || corner, corner, &R, &e);
      if (rc != PX_OK || e <= x.tol || 2 * n > nmax) break;
      rejected += s->n - n0;
      n0 = s->n;
      mbd__restore(s, &S);
      n *= 2;
    }
    if (rc != PX_OK) break;
    double h = T / (double)n;
    hlo = fmin(hlo, h);
    hhi = fmax(hhi, h);
    nlast = n;
    rc = emit(a, &R);
    if (e < 0.4 * x.tol && n / 2 >= nbase) n /= 2;
  }
  if (a->st) {
    a->st->rejected = rejected;
    a->st->step_min_s = hlo;
    a->st->step_max_s = hhi;
  }
  return rc;
}

int mbd__run_adaptive(mbd_station *s, const cfg_config *c, trace_sink sink, run_stats *st,
                      long nrows, px_err *err) {
  arun a = {c, sink, st, nrows, err};
  return mbd__guard(s, adaptive_fn, &a, err);
}
