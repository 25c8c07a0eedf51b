/* The tube test and the criteria of the verdict.
 *
 * Tube (after funnel / csv-compare): a test point (t, x) is inside when
 *   min_{[t-s, t+s]} ref - w <= x <= max_{[t-s, t+s]} ref + w,
 *   w = max(tube_abs, tube_rel * (max ref - min ref over the window), abs_floor), s = tube_shift_s,
 * with the reference taken as its linear interpolant over its own time span.
 */
#include "compare_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* linear interpolation of column y at time q, clamped to the table's span. *hint is the
 * segment found last time: the tube's queries move forward, so the segment is usually it or
 * one of the next few, and the binary search is only the fallback. Either way the segment is
 * the one with t[lo] <= q < t[lo + 1], so the value is the same. */
static double interp(const double *t, const double *y, size_t n, double q, size_t *hint) {
  if (q <= t[0]) return y[0];
  if (q >= t[n - 1]) return y[n - 1];
  size_t lo = *hint, hi;
  if (lo + 1 < n && t[lo] <= q) {
    for (int k = 0; k < 8 && lo + 2 < n && t[lo + 1] <= q; k++)
      lo++;
  }
  if (!(lo + 1 < n && t[lo] <= q && q < t[lo + 1])) {
    lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      size_t mid = lo + (hi - lo) / 2;
      if (t[mid] <= q)
        lo = mid;
      else
        hi = mid;
    }
  }
  hi = lo + 1;
  *hint = lo;
  return y[lo] + (y[hi] - y[lo]) * (q - t[lo]) / (t[hi] - t[lo]);
}

int cmp_tube(const cmp_table *ref, int jr, const cmp_table *test, int jt, double scale, double t0,
             double t1, const cfg_compare *cfg, cmp_channel *c) {
  const double *tr = ref->col[0], *yr = ref->col[jr], *ts = test->col[0], *ys = test->col[jt];
  size_t nr = ref->n, ns = test->n;
  double eps = 1e-9 * (t1 - t0);
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < nr; i++)
    if (tr[i] >= t0 - eps && tr[i] <= t1 + eps) lo = fmin(lo, yr[i]), hi = fmax(hi, yr[i]);
  double w = fmax(fmax(cfg->tube_abs, cfg->tube_rel * (hi - lo)), cfg->abs_floor);
  double sh = cfg->tube_shift_s > 0 ? cfg->tube_shift_s : 0;
  c->tube_width = w;
  c->tube_points = c->tube_outside = 0;
  c->tube_worst = 0;
  c->t_tube_worst_s = NAN;

  /* monotone deques of reference indices strictly inside (a, b): max front, min front */
  size_t *dmax = malloc(nr * sizeof *dmax), *dmin = malloc(nr * sizeof *dmin);
  if (!dmax || !dmin) {
    free(dmax);
    free(dmin);
    return PX_ERUN;
  }
  size_t hmax = 0, tmax = 0, hmin = 0, tmin = 0, next = 0, ha = 0, hb = 0;
  for (size_t i = 0; i < ns; i++) {
    if (ts[i] < t0 - eps || ts[i] > t1 + eps) continue;
    double x = scale * ys[i];
    double a = fmax(ts[i] - sh, tr[0]), b = fmin(ts[i] + sh, tr[nr - 1]);
    double ya = interp(tr, yr, nr, a, &ha), yb = sh > 0 ? interp(tr, yr, nr, b, &hb) : ya;
    double rmin = fmin(ya, yb), rmax = fmax(ya, yb);
    if (sh > 0) {
      while (next < nr && tr[next] < b) {
        while (tmax > hmax && yr[dmax[tmax - 1]] <= yr[next])
          tmax--;
        dmax[tmax++] = next;
        while (tmin > hmin && yr[dmin[tmin - 1]] >= yr[next])
          tmin--;
        dmin[tmin++] = next;
        next++;
      }
      while (hmax < tmax && tr[dmax[hmax]] <= a)
        hmax++;
      while (hmin < tmin && tr[dmin[hmin]] <= a)
        hmin++;
      if (hmax < tmax) rmax = fmax(rmax, yr[dmax[hmax]]);
      if (hmin < tmin) rmin = fmin(rmin, yr[dmin[hmin]]);
    }
    double out = fmax(rmin - w - x, x - rmax - w);
    c->tube_points++;
    if (out > 0) {
      c->tube_outside++;
      if (out > c->tube_worst) c->tube_worst = out, c->t_tube_worst_s = ts[i];
    }
  }
  free(dmax);
  free(dmin);
  c->tube_inside_frac =
      c->tube_points ? 1.0 - (double)c->tube_outside / (double)c->tube_points : NAN;
  return PX_OK;
}
