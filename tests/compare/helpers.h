/* Shared by the compare tests: a seeded PRNG and table builders. */
#ifndef PITCHX_TEST_COMPARE_HELPERS_H
#define PITCHX_TEST_COMPARE_HELPERS_H

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "compare.h"

/* xorshift64*, then Box-Muller: a reproducible standard normal */
typedef struct rng {
  uint64_t s;
  int has;
  double spare;
} rng;

static inline double rng_uniform(rng *r) {
  r->s ^= r->s >> 12;
  r->s ^= r->s << 25;
  r->s ^= r->s >> 27;
  return ((r->s * 0x2545F4914F6CDD1DULL) >> 11) * 0x1.0p-53;
}

static inline double rng_normal(rng *r) {
  if (r->has) {
    r->has = 0;
    return r->spare;
  }
  double u = rng_uniform(r), v = rng_uniform(r);
  if (u < 1e-300) u = 1e-300;
  double m = sqrt(-2.0 * log(u));
  r->spare = m * sin(2.0 * M_PI * v);
  r->has = 1;
  return m * cos(2.0 * M_PI * v);
}

/* a table "t_s" + names[0..nch-1] on the grid t_i = t0 + i dt, filled with zeros */
static inline void make_table(cmp_table *t, size_t n, double t0, double dt, int nch,
                              const char *const *names, const char *source) {
  const char *all[16];
  all[0] = "t_s";
  for (int j = 0; j < nch; j++)
    all[j + 1] = names[j];
  px_err e;
  if (cmp_table_alloc(t, (size_t)nch + 1, all, n, source, &e) != PX_OK) abort();
  for (size_t i = 0; i < n; i++)
    t->col[0][i] = t0 + dt * (double)i;
}

#endif
