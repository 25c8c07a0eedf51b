/* Shared fixtures of the analytic_integ tests: the paper-knm station, its static equilibrium
 * (a small Newton solve of f(q, 0, Y0) = 0 of its own, independent of the equilibrium module),
 * piecewise-linear terrains built with terrain_from_samples, and a trace held in memory. */
#ifndef PITCHX_TEST_INTEG_COMMON_H
#define PITCHX_TEST_INTEG_COMMON_H

#include "analytic.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static inline cfg_config preset(cfg_integrator in, double rtol, double atol) {
  cfg_config c;
  px_err e = {0};
  if (cfg_preset("paper-knm", &c, &e) != PX_OK) {
    fprintf(stderr, "cfg_preset: %s\n", e.msg);
    abort();
  }
  c.analytic.integrator = in;
  c.analytic.rtol = rtol;
  c.analytic.atol = atol;
  return c;
}

/* static equilibrium: analytic_forces(q, 0, Y0) = 0 by Newton with a central-difference
 * Jacobian, from a guess near the paper-knm rest state */
static inline void equilibrium(const cfg_vehicle *s_in, double Y0, double q[2]) {
  cfg_vehicle bil = *s_in, *s = &bil;
  bil.station[0].tire =
      CFG_TIRE_BILATERAL; /* the rest state is in contact; the clip would stall Newton */
  double zero[2] = {0, 0};
  q[0] = -0.02;
  q[1] = 0.26;
  for (int it = 0; it < 50; it++) {
    double f[2], J[4], h = 1e-7;
    analytic_forces(s, q, zero, Y0, f);
    for (int j = 0; j < 2; j++) {
      double qp[2] = {q[0], q[1]}, qm[2] = {q[0], q[1]}, fp[2], fm[2];
      qp[j] += h;
      qm[j] -= h;
      analytic_forces(s, qp, zero, Y0, fp);
      analytic_forces(s, qm, zero, Y0, fm);
      J[0 * 2 + j] = (fp[0] - fm[0]) / (2 * h);
      J[1 * 2 + j] = (fp[1] - fm[1]) / (2 * h);
    }
    double det = J[0] * J[3] - J[1] * J[2];
    double d0 = (J[3] * f[0] - J[1] * f[1]) / det, d1 = (J[0] * f[1] - J[2] * f[0]) / det;
    q[0] -= d0;
    q[1] -= d1;
    if (fabs(d0) + fabs(d1) < 1e-15) break;
  }
  if (!(fabs(q[0]) < 0.1 && fabs(q[1]) < 1.0)) {
    fprintf(stderr, "equilibrium: Newton went to theta %g, phi %g\n", q[0], q[1]);
    abort();
  }
}

/* flat ground at height z0 */
static inline void flat_terrain(double z0, double v, terrain *tr) {
  double x[2] = {-1000.0, 1000.0}, z[2] = {z0, z0};
  px_err e = {0};
  if (terrain_from_samples(x, z, 2, v, 0.0, tr, &e)) abort();
}

/* a (1 - cos) bump of height h over [at, at + len], sampled every dx, flat elsewhere */
static inline void bump_terrain(double h, double at, double len, double dx, double v, terrain *tr) {
  size_t nb = (size_t)llround(len / dx), n = nb + 3;
  double *x = malloc(n * sizeof *x), *z = malloc(n * sizeof *z);
  x[0] = -10.0;
  z[0] = 0.0;
  for (size_t i = 0; i <= nb; i++) {
    double s = (double)i * dx;
    x[i + 1] = at + s;
    z[i + 1] = 0.5 * h * (1.0 - cos(2.0 * M_PI * s / len));
  }
  x[n - 1] = 1000.0;
  z[n - 1] = 0.0;
  px_err e = {0};
  if (terrain_from_samples(x, z, n, v, 0.0, tr, &e)) abort();
  free(x);
  free(z);
}

/* runs and returns the status; the trace is appended to tr */
static inline int run(const cfg_config *c, const terrain *ter, const double x0[4], trace *tr,
                      run_stats *st, const analytic_sim_opts *o, px_err *e) {
  trace_init(tr);
  return analytic_simulate_opts(c, ter, x0, trace_sink_memory(tr), st, o, e);
}

static inline double max_abs_diff(const trace *a, const trace *b, int col) {
  double m = 0;
  size_t n = a->n < b->n ? a->n : b->n;
  for (size_t i = 0; i < n; i++) {
    double d = fabs(a->col[col][i] - b->col[col][i]);
    if (d > m || isnan(d)) m = d;
  }
  return m;
}

#endif
