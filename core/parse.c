/* The strict reading of a number (core.h). */
#include "core.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>

int px_parse_finite(const char *s, double *v) {
  char *end = NULL;
  errno = 0;
  double x = strtod(s, &end);
  if (end == s || *end || !isfinite(x)) return 0;
  *v = x;
  return 1;
}
