/* Private to sweep/: number formatting and the factor-value parser. */
#ifndef PITCHX_SWEEP_INTERNAL_H
#define PITCHX_SWEEP_INTERNAL_H

#include "sweep.h"

/* ---------------------------------------------------------------- values */

/* v as the shortest decimal that reads back to exactly v (up to 17 digits), without an
 * exponent for 1e-4 <= |v| < 1e16. */
void sweep_fmt_exact(double v, char *buf, size_t n);

/* Parses a factor's value text into f (list or range; levels allocated). For a range, the
 * levels are a + i step, i = 0 .. floor((b - a)/step + 1e-9), printed %.15g, the last one b
 * when within 1e-9 step of it. max_levels bounds the expansion. PX_EINPUT with why filled
 * ("empty value", "zero step", ...) and acc the accepted text; PX_ERUN without memory. */
int sweep_factor_parse(const char *text, long max_levels, sweep_factor *f, char *why, size_t nwhy);
void sweep_factor_free(sweep_factor *f);

/* Level j of p over [lo, hi] (Morris): lo + j (hi - lo)/(p - 1), printed %.15g (the last
 * level exactly hi). */
void sweep_morris_level(double lo, double hi, int p, int j, char *buf, size_t n);

#define SWEEP_RANGE_ACCEPTED                                                                       \
  "a comma-separated list of values, or a range a:step:b of finite numbers with a nonzero "        \
  "step that moves from a towards b"

#endif
