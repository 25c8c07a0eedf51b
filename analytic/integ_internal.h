/* Private to analytic/: the integrators' shared state and the fused right-hand side.
 *
 *   x = (theta, phi, th', phi'),  x' = (th', phi', q''),  M(q) q'' = f(q, q', Y(t))
 *
 * integ_accel is eq. (1) and (4) solved for q'' exactly as analytic_accel in model.c, but with
 * the kinematics computed once (two sin/cos pairs instead of about a dozen trigonometric calls),
 * because every integrator spends most of its time here. It is inline here for the integrators
 * and public as analytic_fused_accel (fused.c), which tests/analytic_integ checks against
 * analytic_accel at random states; model.c stays the readable reference, and rows,
 * energy and power are always computed by model.c, so the two are checked against each other
 * by every energy test.
 */
#ifndef PITCHX_ANALYTIC_INTEG_INTERNAL_H
#define PITCHX_ANALYTIC_INTEG_INTERNAL_H

#include "analytic.h"
#include "strut_internal.h"
#include "vehicle.h"

#include <math.h>
#include <sundials/sundials_nvector.h>

/* ---------------------------------------------------------------- fused right-hand side */

/* z1, eq. (3) (analytic_fused_z1 is this) */
static inline double integ_z1(const analytic_fused *p, const double x[2]) {
  double th = x[0], beta = p->alpha + x[1] + th;
  return p->z1c - p->Lt * cos(beta) - p->d * cos(th) + p->L * sin(th);
}

/* q'' of eq. (1) and (4) at state x and terrain height Y, with the generalized force Qth of
 * the external loads on theta (analytic_recoil_q; 0 without loads, and then not added). */
static inline void integ_accel_q(const analytic_fused *p, const double x[4], double Y, double Qth,
                                 double qdd[2]) {
  double th = x[0], thd = x[2], phd = x[3];
  double st = sin(th), ct = cos(th);
  double beta = p->alpha + x[1] + th, sb = sin(beta), cb = cos(beta);
  double A = p->Lt * sb + p->L * ct + p->d * st;  /* dz1/dtheta */
  double B = -p->L * st + p->d * ct + p->Lt * cb; /* dx1/dtheta */
  double bd = thd + phd, bd2 = bd * bd, w2 = thd * thd;
  double bx = -p->Lt * sb * bd2 - (p->d * st + p->L * ct) * w2;
  double bz = p->Lt * cb * bd2 + (p->d * ct - p->L * st) * w2;
  double z1 = p->z1c - p->Lt * cb - p->d * ct + p->L * st;
  double F =
      vehicle_tire_force(p->kt, p->unilateral ? CFG_TIRE_UNILATERAL : CFG_TIRE_BILATERAL, Y - z1);
  double m1Lt = p->m1 * p->Lt;
  double M00 = p->I + p->m1 * (A * A + B * B);
  double M01 = m1Lt * (A * sb + B * cb);
  double M11 = m1Lt * p->Lt;
  double f0 = -p->m1 * (bz * A + bx * B) + (F - p->m1g) * A - p->mgL2 * ct;
  if (Qth != 0.0) f0 += Qth;
  double f1 = p->strut
                  ? -m1Lt * (bz * sb + bx * cb) + (F - p->m1g) * p->Lt * sb +
                        strut_moment(&p->hg, p->alpha, p->l0, x[1], phd)
                  : -m1Lt * (bz * sb + bx * cb) + (F - p->m1g) * p->Lt * sb -
                        vehicle_torsion_spring(p->k, x[1]) - vehicle_torsion_damper(p->ct, phd);
  double det = M00 * M11 - M01 * M01;
  qdd[0] = (M11 * f0 - M01 * f1) / det;
  qdd[1] = (M00 * f1 - M01 * f0) / det;
}

/* q'' without loads (analytic_fused_accel is this). */
static inline void integ_accel(const analytic_fused *p, const double x[4], double Y,
                               double qdd[2]) {
  integ_accel_q(p, x, Y, 0.0, qdd);
}

/* Points the operations of the serial vector v (and of every clone made from it later) at the
 * kernels of integ_nvec.c, fused and vector-array operations included. */
void integ_nvec_fast(N_Vector v);

/* ---------------------------------------------------------------- one run */

typedef struct integ_run {
  const cfg_config *c;
  const terrain *tr;
  analytic_fused p;
  trace_sink sink;
  run_stats *st;
  analytic_sim_opts o;
  long N;    /* last output index: t_N = N / hz */
  double hz; /* output rate, Hz */
  size_t hint_row, hint_kink;
} integ_run;

/* Output time k: exactly k / hz. */
static inline double integ_tout(const integ_run *r, long k) {
  return (double)k / r->hz;
}

/* Kinks closer than this to a stop already taken are merged into it, s. */
#define INTEG_KINK_EPS_S 1e-9

/* The first stop after t + INTEG_KINK_EPS_S: a terrain kink (none when kinks are off) or a
 * corner of a recoil pulse (always: the pulse's force has corners and a drop, and its corners
 * lie on the output grid, cfg_check_recoil_run, so each is taken as its output time);
 * INFINITY when there is none. */
double integ_next_kink(integ_run *r, double t);

/* Emits the row for (t, x) through analytic_row and the sink, and counts the tyre force. */
int integ_emit(integ_run *r, double t, const double x[4]);

/* The two integration loops; x0 has been emitted as row 0 already. */
int integ_rk4(integ_run *r, const double x0[4], px_err *err);
int integ_sundials(integ_run *r, const double x0[4], px_err *err);

#endif
