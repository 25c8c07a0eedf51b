/* The numbers of a figure's axes: the drawn range of a data range (padded, a degenerate or
 * near-zero range widened to a readable one) and the tick labels (at least three on any axis,
 * a log axis spanning less than a decade included, each label distinct from its neighbours). */
#include "report.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---------------------------------------------------------------- the range */

void report_axis_range(double *lo, double *hi, int logscale, double frac) {
  double a = *lo, b = *hi;
  if (!isfinite(a) || !isfinite(b)) a = b = 0;
  if (b < a) {
    double t = a;
    a = b, b = t;
  }
  double mag = fmax(fabs(a), fabs(b));
  /* values that are all below 1e-200 in magnitude (a Morris effect of 0 kept as 1e-300, a
   * subnormal) are zero to a reader: drawn as [-1, 1] around 0 */
  if (!logscale && mag < 1e-200) a = b = 0, mag = 0;
  /* a range below 1e-9 of its values (a coherence of 1 to 12 digits) is a single value: its
   * tick step would vanish next to it (x + step == x) */
  if (b - a <= 1e-9 * mag) b = a;
  if (b <= a) {
    double w = logscale ? 0.5 : (fabs(a) > 0 ? 0.1 * fabs(a) : 1.0);
    *lo = a - w, *hi = a + w;
    return;
  }
  double d = frac * (b - a);
  *lo = a - d, *hi = b + d;
}

/* ---------------------------------------------------------------- the labels */

/* v as a tick number of an axis whose largest |value| is mag: the decimals the step needs, or
 * e-notation for the whole axis when mag is past 1e7 or below 1e-3 or the step under 1e-8
 * (one notation per axis: 5e-04 beside 0.0010 reads badly); "0" for zero */
static void fmt_tick(char *out, size_t n, double v, double step, double mag) {
  if (fabs(v) < 1e-9 * step) v = 0;
  int e_step = (int)floor(log10(step) + 1e-9);
  if (v == 0) {
    snprintf(out, n, "0");
  } else if (mag >= 1e7 || mag < 1e-3 || e_step < -8) {
    int digits = (int)floor(log10(mag) + 1e-9) - e_step; /* the same for every tick */
    snprintf(out, n, "%.*e", digits < 0 ? 0 : digits > 12 ? 12 : digits, v);
  } else {
    int dec = e_step < 0 ? -e_step : 0;
    snprintf(out, n, "%.*f", dec > 15 ? 15 : dec, v);
  }
}

/* the multiples of a 1-2-5 step in [lo, hi]: the coarsest step with at most 7, or 3 and more */
static int linear_ticks(double lo, double hi, report_tick *t, int max, int logpos) {
  double span = hi - lo;
  if (!(span > 0) || !isfinite(span)) return 0;
  double base = pow(10, floor(log10(span / 10)));
  static const double mult[] = {1, 2, 5, 10, 20, 50, 100, 200, 500};
  double step = base * mult[0], prev = step;
  int n = 0;
  for (size_t k = 0; k < sizeof mult / sizeof mult[0]; k++) {
    step = base * mult[k];
    n = (int)(floor(hi / step + 1e-9) - ceil(lo / step - 1e-9)) + 1;
    if (n <= 7) break;
    prev = step;
  }
  if (n < 3) step = prev;
  int m = 0;
  for (double i = ceil(lo / step - 1e-9); i <= floor(hi / step + 1e-9) && m < max; i++) {
    double v = i * step;
    t[m].v = v;
    t[m].pos = logpos ? log10(v) : v;
    fmt_tick(t[m].text, sizeof t[m].text, v, step, fmax(fabs(lo), fabs(hi)));
    m++;
  }
  return m;
}

/* m 10^d as text: plain when short (0.002, 500), m×10^d otherwise; a decade alone 10^d */
static void fmt_log(char *out, size_t n, int m, int d, int decades_only) {
  if (decades_only || (m == 1 && (d < -3 || d > 4))) {
    snprintf(out, n, "10^%d", d);
  } else if (d >= -3 && d <= 4) {
    double v = m * pow(10, d);
    snprintf(out, n, "%.*f", d < 0 ? -d : 0, v);
  } else {
    snprintf(out, n,
             "%d\xc3\x97"
             "10^%d",
             m, d);
  }
}

int report_axis_ticks(double lo, double hi, int logscale, report_tick *t, int max) {
  if (!(lo < hi) || !isfinite(lo) || !isfinite(hi) || max < 1) return 0;
  if (!logscale) return linear_ticks(lo, hi, t, max, 0);
  if (!(lo > 0)) return 0;
  double a = log10(lo), b = log10(hi);
  int d0 = (int)ceil(a - 1e-9), d1 = (int)floor(b + 1e-9), m = 0;
  if (d1 - d0 + 1 >= 3) { /* whole decades, every k-th past 6 of them */
    int k = (int)ceil((b - a) / 6);
    for (int d = d0; d <= d1 && m < max; d++) {
      if (((d % k) + k) % k != 0) continue;
      t[m].v = pow(10, d), t[m].pos = d;
      fmt_log(t[m].text, sizeof t[m].text, 1, d, 1);
      m++;
    }
    if (m >= 3) return m;
  }
  /* less than three decades: 1, 2, 5 in each decade, then 1, 2, 3, 5, then 1 .. 9 */
  static const int sets[3][9] = {{1, 2, 5}, {1, 2, 3, 5}, {1, 2, 3, 4, 5, 6, 7, 8, 9}};
  static const int nset[3] = {3, 4, 9};
  for (int s = 0; s < 3; s++) {
    m = 0;
    for (int d = (int)floor(a) - 1; d <= (int)ceil(b) && m < max; d++)
      for (int i = 0; i < nset[s] && m < max; i++) {
        double v = sets[s][i] * pow(10, d), p = log10(v);
        if (p < a - 1e-9 || p > b + 1e-9) continue;
        t[m].v = v, t[m].pos = p;
        fmt_log(t[m].text, sizeof t[m].text, sets[s][i], d, 0);
        m++;
      }
    if (m >= 3) return m;
  }
  /* under a factor of about 1.5: linear ticks placed on the log axis */
  return linear_ticks(lo, hi, t, max, 1);
}

/* a tick's rank for thinning: on a log axis the decades first, then 5, 2, 3 and the rest of
 * each decade; on a linear axis every tick alike (0) */
static int tick_rank(const report_tick *t, int logscale) {
  if (!logscale || !(t->v > 0)) return 0;
  double m = t->v / pow(10, floor(log10(t->v) + 1e-9));
  int k = (int)lround(m);
  return k == 1 ? 0 : k == 5 ? 1 : k == 2 ? 2 : k == 3 ? 3 : 4;
}

int report_axis_thin(report_tick *t, int n, int logscale, double lo, double hi, double len_px,
                     double gap_px) {
  if (n <= 3 || !(hi > lo) || !(len_px > 0)) return n;
  int keep[REPORT_AXIS_MAX_TICKS] = {0};
  if (n > REPORT_AXIS_MAX_TICKS) n = REPORT_AXIS_MAX_TICKS;
  for (int rank = 0; rank <= 4; rank++) /* the higher ranks claim their room first */
    for (int i = 0; i < n; i++) {
      if (keep[i] || tick_rank(&t[i], logscale) != rank) continue;
      double x = (t[i].pos - lo) / (hi - lo) * len_px;
      int clear = 1;
      for (int j = 0; j < n && clear; j++)
        if (keep[j] && fabs((t[j].pos - lo) / (hi - lo) * len_px - x) < gap_px) clear = 0;
      keep[i] = clear;
    }
  int m = 0;
  for (int i = 0; i < n; i++)
    if (keep[i]) t[m++] = t[i];
  return m;
}
