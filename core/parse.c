/* The strict reading of a number and the shortest text that reads back (core.h). */
#include "core.h"

#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum px_num_status px_parse_number(const char *s, double *v, const char **rest) {
  if (rest) *rest = s;
  if (!s[0]) return PX_NUM_EMPTY;
  char *end = NULL;
  errno = 0;
  double x = strtod(s, &end);
  if (rest) *rest = end;
  if (end == s) return PX_NUM_NONE;
  if (*end) return PX_NUM_TRAILING;
  if (!isfinite(x)) return errno == ERANGE ? PX_NUM_OVERFLOW : PX_NUM_NONFINITE;
  *v = x;
  return errno == ERANGE ? PX_NUM_UNDERFLOW : PX_NUM_OK;
}

int px_parse_finite(const char *s, double *v) {
  enum px_num_status st = px_parse_number(s, v, NULL);
  return st == PX_NUM_OK || st == PX_NUM_UNDERFLOW;
}

enum px_num_status px_parse_decimal(const char *s, int sign_ok, unsigned long long *mag,
                                    int *negative) {
  if (!s[0]) return PX_NUM_EMPTY;
  int neg = s[0] == '-';
  const char *p = sign_ok && (s[0] == '-' || s[0] == '+') ? s + 1 : s;
  if (!*p) return PX_NUM_NONE;
  unsigned long long v = 0;
  int over = 0;
  for (; *p; p++) {
    if (*p < '0' || *p > '9') return PX_NUM_NONE;
    unsigned d = (unsigned)(*p - '0');
    if (v > (ULLONG_MAX - d) / 10) over = 1;
    v = v * 10 + d;
  }
  if (over) return PX_NUM_OVERFLOW;
  *mag = v;
  *negative = neg;
  return PX_NUM_OK;
}

int px_fmt_shortest(char *buf, size_t n, double v, const px_shortest *rule) {
  if (!isfinite(v)) return snprintf(buf, n, "%.17g", v);
  int from = rule && rule->min_prec > 1 && !(fabs(v) < DBL_MIN) ? rule->min_prec : 1;
  int plain = rule && rule->plain && fabs(v) >= 1e-4 && fabs(v) < 1e16;
  for (int p = from; p <= 17; p++) {
    int len = snprintf(buf, n, "%.*g", p, v);
    double r = strtod(buf, NULL);
    int same = rule && rule->back ? rule->back(r) == rule->back_to : r == v;
    if (same && (!plain || !strchr(buf, 'e'))) return len;
  }
  return snprintf(buf, n, "%.17g", v);
}
