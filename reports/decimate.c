/* Min/max decimation for plotting. A polyline through n >> columns points draws, in each
 * pixel column, a vertical stroke from the column's smallest to its largest y; keeping just
 * those two points per column draws the same picture with at most 2 points per column, and
 * no peak can vanish (unlike taking every k-th point). */
#include "report.h"

#include <math.h>

size_t report_decimate_minmax(const double *x, const double *y, size_t n, double x0, double x1,
                              size_t columns, double *xo, double *yo) {
  if (!x || !y || !xo || !yo || columns == 0 || !(x1 > x0)) return 0;
  size_t m = 0;
  long bin = -1;
  size_t imin = 0, imax = 0;
  int have = 0;
  double width = (x1 - x0) / (double)columns;
  for (size_t i = 0; i <= n; i++) {
    long b = -1;
    int take = 0;
    if (i < n && isfinite(x[i]) && isfinite(y[i]) && x[i] >= x0 && x[i] <= x1) {
      b = (long)((x[i] - x0) / width);
      if (b >= (long)columns) b = (long)columns - 1; /* x == x1 belongs to the last bin */
      take = 1;
    }
    /* flush the open bin when a point of another bin arrives, or at the end */
    if (have && ((take && b != bin) || i == n)) {
      size_t a = imin < imax ? imin : imax, c = imin < imax ? imax : imin;
      if (m + 1 + (c != a) > 2 * columns) break; /* x went backwards: never overrun */
      xo[m] = x[a], yo[m] = y[a], m++;
      if (c != a) xo[m] = x[c], yo[m] = y[c], m++;
      have = 0;
    }
    if (!take) continue;
    if (!have) {
      bin = b, imin = imax = i, have = 1;
    } else {
      if (y[i] < y[imin]) imin = i;
      if (y[i] > y[imax]) imax = i;
    }
  }
  return m;
}
