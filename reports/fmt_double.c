/* report_fmt_g17: the text of snprintf("%.17g", v), byte for byte, without printf.
 *
 * glibc formats a double through multi-precision arithmetic (__printf_fp, about 0.4 us a
 * number); the CSV traces hold about 1.5 million numbers per `pitchx paper`. Here
 *
 *   v = m 2^e  (m < 2^53 an integer),  k = floor(log10 |v|),  p = 16 - k,
 *   q = round-half-even(|v| 10^p)      (10^16 <= q < 10^17, the 17 significant digits)
 *
 * is computed exactly in 128-bit integers: for p >= 0, |v| 10^p = m 5^p 2^(e + p), a product
 * that fits in 128 bits for p <= 32 followed by an exact shift with the dropped bits deciding
 * the rounding; for p < 0, an exact division of m 2^e (< 2^128) by 10^-p. That covers
 * 1e-16 <= |v| < 2^127; outside it (and for NaN and infinities) the text comes from snprintf.
 * The digits are then laid out as %g does: exponent style when k < -4 or k >= 17, trailing
 * zeros removed. tests/reports (reports_fmt) compares it with snprintf on millions of doubles.
 */
#include "report.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

__extension__ typedef unsigned __int128 u128;

#define E16 10000000000000000ULL
#define E17 100000000000000000ULL

static u128 pow5(int p) {
  u128 r = 1;
  for (int i = 0; i < p; i++)
    r *= 5;
  return r;
}

static u128 pow10u(int p) {
  u128 r = 1;
  for (int i = 0; i < p; i++)
    r *= 10;
  return r;
}

/* floor(|v| 10^p) into *q and whether the rest is 0, below, at or above one half (0, 1, 2, 3);
 * 0 when it cannot be done exactly in 128 bits */
static int scaled(uint64_t m, int e, int p, uint64_t *q, int *rest) {
  if (p >= 0) {
    if (p > 32) return 0;
    u128 a = (u128)m * pow5(p); /* < 2^53 5^32 < 2^128 */
    int s = e + p;              /* |v| 10^p = a 2^s */
    if (s >= 0) {
      if (s > 127 || (a >> (127 - s)) != 0) return 0;
      a <<= s;
      if (a >> 64) return 0;
      *q = (uint64_t)a;
      *rest = 0;
      return 1;
    }
    int r = -s;
    if (r >= 128) return 0;
    u128 f = a >> r, low = a - (f << r), half = (u128)1 << (r - 1);
    if (f >> 64) return 0;
    *q = (uint64_t)f;
    *rest = low == 0 ? 0 : low < half ? 1 : low == half ? 2 : 3;
    return 1;
  }
  if (e < 0 || e > 74 || -p > 38) return 0; /* m 2^e < 2^127 */
  u128 a = (u128)m << e, d = pow10u(-p), f = a / d, low = a - f * d;
  if (f >> 64) return 0;
  *q = (uint64_t)f;
  *rest = low == 0 ? 0 : 2 * low < d ? 1 : 2 * low == d ? 2 : 3;
  return 1;
}

int report_fmt_g17(char *buf, double v) {
  if (!isfinite(v) || v == 0.0) return snprintf(buf, 32, "%.17g", v);
  double a = fabs(v);
  if (!(a >= 1e-16 && a < 1.7e38)) return snprintf(buf, 32, "%.17g", v);
  int e2;
  double fr = frexp(a, &e2); /* a = fr 2^e2, fr in [0.5, 1) */
  uint64_t m = (uint64_t)ldexp(fr, 53);
  int e = e2 - 53;
  int k = (int)floor(log10(a));
  uint64_t q = 0;
  int rest = 0, ok = 0;
  for (int tries = 0; tries < 3; tries++) {
    ok = scaled(m, e, 16 - k, &q, &rest);
    if (!ok) break;
    if (q >= E17)
      k++;
    else if (q < E16)
      k--;
    else
      break;
    ok = 0;
  }
  if (!ok) return snprintf(buf, 32, "%.17g", v);
  if (rest == 3 || (rest == 2 && (q & 1))) q++;
  if (q == E17) {
    q = E16;
    k++;
  }
  char dig[17];
  for (int i = 16; i >= 0; i--) {
    dig[i] = (char)('0' + q % 10);
    q /= 10;
  }
  int nd = 17;
  while (nd > 1 && dig[nd - 1] == '0')
    nd--;
  char *o = buf;
  if (signbit(v)) *o++ = '-';
  if (k < -4 || k >= 17) {
    *o++ = dig[0];
    if (nd > 1) {
      *o++ = '.';
      memcpy(o, dig + 1, (size_t)(nd - 1));
      o += nd - 1;
    }
    int x = k < 0 ? -k : k;
    *o++ = 'e';
    *o++ = k < 0 ? '-' : '+';
    if (x >= 100) *o++ = (char)('0' + x / 100);
    *o++ = (char)('0' + x / 10 % 10);
    *o++ = (char)('0' + x % 10);
  } else if (k >= 0) {
    memcpy(o, dig, (size_t)(k + 1));
    o += k + 1;
    if (nd > k + 1) {
      *o++ = '.';
      memcpy(o, dig + k + 1, (size_t)(nd - k - 1));
      o += nd - k - 1;
    }
  } else {
    *o++ = '0';
    *o++ = '.';
    for (int i = 0; i < -k - 1; i++)
      *o++ = '0';
    memcpy(o, dig, (size_t)nd);
    o += nd;
  }
  *o = '\0';
  return (int)(o - buf);
}

/* If some decimal D of p <= 15 significant digits reads back to a normal v, |v - D| is below
 * half a unit in v's last binary place (53 bits), far below half a unit in D's 15th digit, so
 * rounding v to 15 digits gives D (and %g drops the trailing zeros): the first of 15, 16, 17
 * that reads back is the shortest. Subnormals have fewer bits: every precision is tried
 * (px_fmt_shortest does both). */
int report_fmt_shortest(char *buf, double v) {
  static const px_shortest from15 = {.min_prec = 15};
  return px_fmt_shortest(buf, 32, v, &from15);
}
