/* Static settlement by kinetic dynamic relaxation, with Y held at Y(0).
 *
 * The station is released from rest and stepped by the engine with all its forces (gravity,
 * torsion bar with its damper, tyre). Whenever the kinetic energy of the bodies
 *   T = sum (m |v|^2 + w . I w) / 2
 * falls from one step to the next, it has passed a peak, which is where the potential energy
 * is lowest along the path: every velocity is zeroed there and the release repeats. T + V
 * falls at each reset, so the station creeps to a minimum of V (a stable equilibrium) without
 * any damping constant to tune; the arm of the printed k = 10.05 N m/rad swings past the
 * horizontal to phi ~ 149 deg this way.
 *
 * Converged when one whole release cycle (from rest to the next peak, at least two steps)
 * moves theta and phi by less than settle_tol_rad. A cycle runs from a turning point to about
 * the minimum along the path, so its travel estimates the remaining distance to equilibrium
 * in radians whatever the step ("the change per step" of the brief, summed over the cycle so
 * that the tolerance does not scale with step_s). Then a probe step released from rest
 * measures the residual acceleration, and the station is put back at rest at t = 0.
 */
#include "mbd_internal.h"

#include <math.h>
#include <string.h>

typedef struct settle_arg {
  mbd_equilibrium *eq;
  px_err *err;
} settle_arg;

static int settle_fn(mbd_station *s, void *argp) {
  settle_arg *a = argp;
  mbd_equilibrium *eq = a->eq;
  double h = s->e.step_s;
  double tol = s->e.settle_tol_rad, last_move = INFINITY;
  long max_steps = (long)ceil(s->e.settle_max_s / h);

  s->hold_y = 1;
  s->hint = 0;
  terrain_eval(s->tr, s->t0, &s->y0, NULL, &s->hint);
  mbd__zero_velocities(s);
  double ke_prev = 0.0;
  double th_rel = s->theta, ph_rel = s->phi; /* pose at the last release */
  double ps_rel = s->psi;                    /* and the payload's cable, when there is one */
  long cycle_len = 0, n = 0;
  int converged = 0;
  for (n = 0; n < max_steps && !converged; n++) {
    int rc = mbd__step(s, a->err);
    if (rc != PX_OK) return rc;
    double ke = mbd__kinetic(s);
    cycle_len++;
    if (ke >= ke_prev) {
      ke_prev = ke;
      continue;
    }
    /* a kinetic-energy peak: measure the cycle's travel, then release again from rest */
    mbd__zero_velocities(s);
    eq->resets++;
    double move = fmax(fabs(s->theta - th_rel), fabs(s->phi - ph_rel));
    if (s->load) move = fmax(move, fabs(s->psi - ps_rel));
    ps_rel = s->psi;
    if (cycle_len >= 2 && move < tol) converged = 1;
    last_move = move;
    th_rel = s->theta;
    ph_rel = s->phi;
    ke_prev = 0.0;
    cycle_len = 0;
  }
  eq->steps = n;
  eq->settle_s = (double)n * h;
  if (!converged) {
    double x[4];
    mbd_coords(s, x);
    return px_errorf(a->err, PX_ERUN,
                     "mbd: settling did not converge in settle_max_s = %g s (%ld steps, %ld "
                     "resets; theta = %.6g rad, phi = %.6g rad, last cycle's travel "
                     "%.3g rad, accepted below %.3g rad): raise settle_max_s or "
                     "settle_tol_rad",
                     s->e.settle_max_s, n, eq->resets, x[0], x[1], last_move, tol);
  }

  /* probe: one step released from rest, then back to the settled pose */
  mbd__zero_velocities(s);
  dVector3 p[MBD_NBODY_MAX];
  dQuaternion q[MBD_NBODY_MAX];
  dBodyID b[MBD_NBODY_MAX];
  int nb = mbd__body_ids(s, b);
  for (int i = 0; i < nb; i++) {
    memcpy(p[i], dBodyGetPosition(b[i]), sizeof p[i]);
    memcpy(q[i], dBodyGetQuaternion(b[i]), sizeof q[i]);
  }
  double th = s->theta, ph = s->phi, rth = s->raw_theta, rph = s->raw_phi;
  double ps = s->psi, rps = s->raw_psi;
  long n0 = s->n;
  int rc = mbd__step(s, a->err);
  if (rc != PX_OK) return rc;
  double x[4];
  mbd_coords(s, x);
  eq->residual_rad = fmax(fabs(s->theta - th), fabs(s->phi - ph));
  eq->residual_rad_s2 = fmax(fabs(x[2]), fabs(x[3])) / h;
  for (int i = 0; i < nb; i++) {
    dBodySetPosition(b[i], p[i][0], p[i][1], p[i][2]);
    dBodySetQuaternion(b[i], q[i]);
  }
  mbd__zero_velocities(s);
  s->theta = th;
  s->phi = ph;
  s->raw_theta = rth;
  s->raw_phi = rph;
  s->psi = ps;
  s->raw_psi = rps;
  s->n = n0;

  eq->theta = th;
  eq->phi = ph;
  eq->Y0 = s->y0;
  s->hold_y = 0;
  s->t0 = 0.0;
  s->n = 0;
  s->hint = 0;
  return PX_OK;
}

int mbd_settle(mbd_station *s, mbd_equilibrium *eq, px_err *err) {
  if (!s) return px_errorf(err, PX_EINPUT, "mbd_settle: station is NULL");
  mbd_equilibrium local;
  if (!eq) eq = &local;
  memset(eq, 0, sizeof *eq);
  settle_arg a = {eq, err};
  int rc = mbd__guard(s, settle_fn, &a, err);
  s->hold_y = 0;
  return rc;
}
