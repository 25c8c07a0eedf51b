/* Test-local helpers for tests/analytic_model: presets, a deterministic random stream and a
 * fixed-step RK4 that is independent of analytic/ (only the right-hand side comes from it). */
#ifndef PITCHX_AMT_H
#define PITCHX_AMT_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analytic.h"

static inline cfg_vehicle amt_preset(const char *name) {
  cfg_config c;
  px_err e = {0, ""};
  int st = cfg_preset(name, &c, &e);
  if (st != PX_OK) fail_msg("cfg_preset(%s): %s", name, e.msg);
  return c.vehicle;
}

/* xorshift64*, uniform in [lo, hi) */
static inline double amt_uniform(uint64_t *st, double lo, double hi) {
  *st ^= *st >> 12;
  *st ^= *st << 25;
  *st ^= *st >> 27;
  uint64_t r = *st * 2685821657736338717ULL;
  return lo + (hi - lo) * (double)(r >> 11) / 9007199254740992.0;
}

typedef void (*amt_rhs)(void *user, double t, const double x[4], double dx[4]);

/* One classical RK4 step of x' = rhs(t, x). */
static inline void amt_rk4(amt_rhs f, void *user, double t, double h, double x[4]) {
  double k1[4], k2[4], k3[4], k4[4], y[4];
  f(user, t, x, k1);
  for (int i = 0; i < 4; i++)
    y[i] = x[i] + 0.5 * h * k1[i];
  f(user, t + 0.5 * h, y, k2);
  for (int i = 0; i < 4; i++)
    y[i] = x[i] + 0.5 * h * k2[i];
  f(user, t + 0.5 * h, y, k3);
  for (int i = 0; i < 4; i++)
    y[i] = x[i] + h * k3[i];
  f(user, t + h, y, k4);
  for (int i = 0; i < 4; i++)
    x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

static inline double amt_force_ref(const cfg_vehicle *s) {
  return s->hull.m * s->g * 0.5 * s->station[0].L + s->station[0].m1 * s->g * s->station[0].L;
}

#endif
