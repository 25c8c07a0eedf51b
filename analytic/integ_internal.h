/* Private to analytic/: the integrators' shared state and the fused right-hand side.
 *
 *   x = (theta, phi, th', phi'),  x' = (th', phi', q''),  M(q) q'' = f(q, q', Y(t))
 *
 * integ_accel is eq. (1) and (4) solved for q'' exactly as analytic_accel in model.c, but with
 * the kinematics computed once (two sin/cos pairs instead of about a dozen trigonometric calls),
 * because every integrator spends most of its time here. tests/analytic_integ checks it
 * against analytic_accel at random states; model.c stays the readable reference, and rows,
 * energy and power are always computed by model.c, so the two are checked against each other
 * by every energy test.
 */
#ifndef PITCHX_ANALYTIC_INTEG_INTERNAL_H
#define PITCHX_ANALYTIC_INTEG_INTERNAL_H

#include "analytic.h"

#include <math.h>
#include <sundials/sundials_nvector.h>

/* Options the public analytic_simulate fixes at their defaults; the bench and the tests vary
 * them to measure what each costs and saves. */
typedef struct analytic_sim_opts {
  int kink_stops;      /* 1 (default): stop (and reinit) at every terrain kink; 0: step over */
  int stop_at_outputs; /* 0 (default): dense output within the last step; 1: a stop time at
                          every output time as well */
  long max_num_steps;  /* SUNDIALS steps allowed between two stops (default 1e8) */
  int adams_newton;    /* cvode-adams: 0 (default) fixed-point iteration; 1 dense Newton */
  int dirk_table;      /* arkode-dirk Butcher table, an ARKODE_DIRKTableID
                          (default ARKODE_ARK436L2SA_DIRK_6_3_4) */
  int erk_table;       /* arkode-erk Butcher table, an ARKODE_ERKTableID
                          (default ARKODE_CASH_KARP_6_4_5) */
  int nvec_ops;        /* vector kernels: 0 nvector_serial as installed; 1 the same with its
                          fused operations (N_VEnableFusedOps_Serial); 2 (default) the
                          kernels of integ_nvec.c (serial layout, optimized build) */
  int restart_step;    /* first step after a ReInit: 0 (default) the solver estimates it; 1 the
                          last step taken (GetLastStep); 2 the step planned next
                          (GetCurrentStep); 3 the step planned at the last output, before a
                          stop time cut one short. CVODE restarts at order 1, where 1 to 3
                          cost it error-test failures (docs/performance.md) */
  int kink_reinit;     /* one-step methods (arkode-erk, arkode-dirk) at a kink stop: 1 ReInit
                          there; 0 (default) go on without one. The right-hand side is
                          continuous across a kink (Y is; only Y' jumps), so the stop alone
                          keeps every step on one side of it. CVODE always reinitializes. */
} analytic_sim_opts;

void analytic_sim_opts_default(analytic_sim_opts *o);

/* analytic_simulate with explicit options (o may be NULL for the defaults). */
int analytic_simulate_opts(const cfg_config *c, const terrain *tr, const double x0[4],
                           trace_sink sink, run_stats *st, const analytic_sim_opts *o, px_err *err);

/* ---------------------------------------------------------------- fused right-hand side */

typedef struct integ_station {
  double I, m1, kt, k, ct, L, Lt, alpha, d;
  double m1g, mgL2; /* m1 g, m g L/2 */
  double z1c;       /* Lt cos(alpha) + d: the constant part of z1, eq. (3) */
  int unilateral;
} integ_station;

static inline void integ_station_init(integ_station *p, const cfg_station *s) {
  p->I = s->I;
  p->m1 = s->m1;
  p->kt = s->kt;
  p->k = s->k;
  p->ct = s->ct;
  p->L = s->L;
  p->Lt = s->Lt;
  p->alpha = s->alpha;
  p->d = s->d;
  p->m1g = s->m1 * s->g;
  p->mgL2 = s->m * s->g * 0.5 * s->L;
  p->z1c = s->Lt * cos(s->alpha) + s->d;
  p->unilateral = s->tire == CFG_TIRE_UNILATERAL;
}

/* z1, eq. (3) */
static inline double integ_z1(const integ_station *p, const double x[2]) {
  double th = x[0], beta = p->alpha + x[1] + th;
  return p->z1c - p->Lt * cos(beta) - p->d * cos(th) + p->L * sin(th);
}

/* q'' of eq. (1) and (4) at state x and terrain height Y. */
static inline void integ_accel(const integ_station *p, const double x[4], double Y, double qdd[2]) {
  double th = x[0], thd = x[2], phd = x[3];
  double st = sin(th), ct = cos(th);
  double beta = p->alpha + x[1] + th, sb = sin(beta), cb = cos(beta);
  double A = p->Lt * sb + p->L * ct + p->d * st;  /* dz1/dtheta */
  double B = -p->L * st + p->d * ct + p->Lt * cb; /* dx1/dtheta */
  double bd = thd + phd, bd2 = bd * bd, w2 = thd * thd;
  double bx = -p->Lt * sb * bd2 - (p->d * st + p->L * ct) * w2;
  double bz = p->Lt * cb * bd2 + (p->d * ct - p->L * st) * w2;
  double z1 = p->z1c - p->Lt * cb - p->d * ct + p->L * st;
  double F = p->kt * (Y - z1);
  if (p->unilateral && F < 0.0) F = 0.0;
  double m1Lt = p->m1 * p->Lt;
  double M00 = p->I + p->m1 * (A * A + B * B);
  double M01 = m1Lt * (A * sb + B * cb);
  double M11 = m1Lt * p->Lt;
  double f0 = -p->m1 * (bz * A + bx * B) + (F - p->m1g) * A - p->mgL2 * ct;
  double f1 = -m1Lt * (bz * sb + bx * cb) + (F - p->m1g) * p->Lt * sb - p->k * x[1] - p->ct * phd;
  double det = M00 * M11 - M01 * M01;
  qdd[0] = (M11 * f0 - M01 * f1) / det;
  qdd[1] = (M00 * f1 - M01 * f0) / det;
}

/* Points the operations of the serial vector v (and of every clone made from it later) at the
 * kernels of integ_nvec.c, fused and vector-array operations included. */
void integ_nvec_fast(N_Vector v);

/* ---------------------------------------------------------------- one run */

typedef struct integ_run {
  const cfg_config *c;
  const terrain *tr;
  integ_station p;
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

/* The first kink after t + INTEG_KINK_EPS_S (INFINITY when there is none or kinks are off). */
double integ_next_kink(integ_run *r, double t);

/* Emits the row for (t, x) through analytic_row and the sink, and counts the tyre force. */
int integ_emit(integ_run *r, double t, const double x[4]);

/* The two integration loops; x0 has been emitted as row 0 already. */
int integ_rk4(integ_run *r, const double x0[4], px_err *err);
int integ_sundials(integ_run *r, const double x0[4], px_err *err);

#endif
