/* Classic fixed-step fourth-order Runge-Kutta for x' = (th', phi', q''(q, q', Y(t))).
 *
 *   k1 = f(t, x), k2 = f(t + h/2, x + h/2 k1), k3 = f(t + h/2, x + h/2 k2),
 *   k4 = f(t + h, x + h k3),  x(t + h) = x + h/6 (k1 + 2 k2 + 2 k3 + k4)
 *
 * The step is h = (1/output_hz) / ceil((1/output_hz) / max_step_s), so that a whole number of
 * steps spans each output interval and every output time is hit exactly (t_k = k / output_hz
 * is recomputed for each interval, so no rounding accumulates). A step that would cross a
 * terrain kink is split at it, so that Y is linear within every step (RK4 keeps its order).
 * Unilateral tyre: when Y - z1 changes sign over a step, the contact change is located by
 * regula falsi (Illinois) on the step length, and the step is split there.
 */
#include "integ_internal.h"

#include <math.h>

typedef struct rk4_ctx {
  const analytic_fused *p;
  const terrain *tr;
  size_t hint;
  long nrhs;
  const cfg_vehicle *v; /* its recoil loads; NULL when it has none */
  double t_piece;       /* the midpoint of the step being taken: the loads' piece */
} rk4_ctx;

static inline void rhs(rk4_ctx *k, double t, const double x[4], double xd[4]) {
  double Y;
  terrain_eval(k->tr, t, &Y, NULL, &k->hint);
  xd[0] = x[2];
  xd[1] = x[3];
  if (k->v)
    integ_accel_q(k->p, x, Y, analytic_recoil_q(k->v, t, k->t_piece, x[0]), xd + 2);
  else
    integ_accel(k->p, x, Y, xd + 2);
  k->nrhs++;
}

static void rk4_step(rk4_ctx *k, double t, double h, const double x[4], const double k1[4],
                     double out[4]) {
  double xs[4], k2[4], k3[4], k4[4], h2 = 0.5 * h;
  for (int i = 0; i < 4; i++)
    xs[i] = x[i] + h2 * k1[i];
  rhs(k, t + h2, xs, k2);
  for (int i = 0; i < 4; i++)
    xs[i] = x[i] + h2 * k2[i];
  rhs(k, t + h2, xs, k3);
  for (int i = 0; i < 4; i++)
    xs[i] = x[i] + h * k3[i];
  rhs(k, t + h, xs, k4);
  double h6 = h / 6.0;
  for (int i = 0; i < 4; i++)
    out[i] = x[i] + h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}

/* contact gap function g = Y - z1 (> 0: the tyre is compressed) */
static double gap(rk4_ctx *k, double t, const double x[4]) {
  double Y;
  terrain_eval(k->tr, t, &Y, NULL, &k->hint);
  return Y - integ_z1(k->p, x);
}

/* Locates the sign change of g on (0, h] by Illinois regula falsi; returns the step length
 * just past the root (g there has g1's sign) and the state there in xr. */
static double locate_root(rk4_ctx *k, double t, const double x[4], const double k1[4], double h,
                          double g0, double g1, const double x1[4], double xr[4]) {
  double lo = 0.0, hi = h, glo = g0, ghi = g1;
  for (int i = 0; i < 4; i++)
    xr[i] = x1[i];
  int side = 0;
  for (int it = 0; it < 60 && hi - lo > 1e-13 * (1.0 + t); it++) {
    double s = hi - ghi * (hi - lo) / (ghi - glo);
    if (!(s > lo && s < hi)) s = 0.5 * (lo + hi);
    double xs[4];
    rk4_step(k, t, s, x, k1, xs);
    double gs = gap(k, t + s, xs);
    if ((gs > 0) == (g0 > 0)) {
      lo = s;
      glo = gs;
      if (side == -1) ghi *= 0.5;
      side = -1;
    } else {
      hi = s;
      ghi = gs;
      for (int i = 0; i < 4; i++)
        xr[i] = xs[i];
      if (side == 1) glo *= 0.5;
      side = 1;
    }
  }
  return hi;
}

static int nonfinite(const double x[4]) {
  return !(isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]) && isfinite(x[3]));
}

int integ_rk4(integ_run *r, const double x0[4], px_err *err) {
  rk4_ctx k = {&r->p, r->tr, 0, 0, r->c->vehicle.nload > 0 ? &r->c->vehicle : NULL, 0.0};
  double dt_out = 1.0 / r->hz;
  long nsub = (long)ceil(dt_out / r->c->analytic.max_step_s - 1e-9);
  if (nsub < 1) nsub = 1;
  double h = dt_out / (double)nsub;
  double x[4] = {x0[0], x0[1], x0[2], x0[3]}, k1[4], xn[4];
  double kink = integ_next_kink(r, 0.0);
  int unilateral = r->p.unilateral;
  long steps = 0, roots = 0, splits = 0;
  int rc = PX_OK;
  double t = 0.0;

  for (long n = 1; n <= r->N; n++) {
    double ta = integ_tout(r, n - 1), tb = integ_tout(r, n);
    for (long j = 0; j < nsub; j++) {
      double t1 = j + 1 == nsub ? tb : ta + (double)(j + 1) * h;
      t = j == 0 ? ta : ta + (double)j * h;
      while (t < t1) {
        double te = t1;
        if (kink < t1 - INTEG_KINK_EPS_S) {
          te = kink;
          splits++;
        }
        k.t_piece = 0.5 * (t + te); /* the step lies within one piece of each pulse */
        rhs(&k, t, x, k1);
        rk4_step(&k, t, te - t, x, k1, xn);
        if (unilateral) {
          double g0 = gap(&k, t, x), g1 = gap(&k, te, xn);
          if ((g0 > 0) != (g1 > 0)) {
            double s = locate_root(&k, t, x, k1, te - t, g0, g1, xn, xn);
            te = t + s;
            roots++;
          }
        }
        for (int i = 0; i < 4; i++)
          x[i] = xn[i];
        steps++;
        if (nonfinite(x)) {
          rc = px_errorf(err, PX_ERUN,
                         "analytic: rk4 state went non-finite at t = %.9g s: theta = %g, phi = "
                         "%g; hint: a parameter may be NaN or the step %g s too large for the "
                         "wheel-hop mode (lower [analytic] max_step_s)",
                         te, x[0], x[1], h);
          goto cleanup;
        }
        if (te >= kink - INTEG_KINK_EPS_S) kink = integ_next_kink(r, te);
        t = te;
      }
    }
    rc = integ_emit(r, tb, x);
    if (rc) {
      px_errorf(err, rc, "analytic: the trace sink stopped the run at t = %.9g s (status %d%s%s)",
                tb, rc, trace_sink_why()[0] ? ": " : "", trace_sink_why());
      goto cleanup;
    }
  }

cleanup:
  r->st->steps = steps;
  r->st->rhs_evals = k.nrhs;
  r->st->jac_evals = 0;
  r->st->err_fails = 0;
  r->st->conv_fails = 0;
  r->st->root_events = roots;
  r->st->restarts = splits;
  return rc;
}
