/* A factor's value text: a comma-separated list, or a numeric range a:step:b. */
#include "sweep_internal.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* without an exponent where %g can do so (1e-4 <= |v| < 1e16): "10", not "1e+01" */
void sweep_fmt_exact(double v, char *buf, size_t n) {
  static const px_shortest plain = {.min_prec = 1, .plain = 1};
  px_fmt_shortest(buf, n, v, &plain);
}

/* strtod over the whole of [b, e) after trimming blanks; finite only */
static int number(const char *b, const char *e, double *out) {
  while (b < e && (*b == ' ' || *b == '\t'))
    b++;
  while (e > b && (e[-1] == ' ' || e[-1] == '\t'))
    e--;
  if (b == e || e - b > 63) return 0;
  char t[64];
  memcpy(t, b, (size_t)(e - b));
  t[e - b] = '\0';
  return px_parse_finite(t, out);
}

static char *dup_range(const char *b, const char *e) {
  while (b < e && (*b == ' ' || *b == '\t'))
    b++;
  while (e > b && (e[-1] == ' ' || e[-1] == '\t'))
    e--;
  char *s = malloc((size_t)(e - b) + 1);
  if (!s) return NULL;
  memcpy(s, b, (size_t)(e - b));
  s[e - b] = '\0';
  return s;
}

void sweep_factor_free(sweep_factor *f) {
  for (int i = 0; f->levels && i < f->nlevels; i++)
    free(f->levels[i]);
  free(f->levels);
  f->levels = NULL;
  f->nlevels = 0;
}

/* ---------------------------------------------------------------- a:step:b */

static int parse_range(const char *text, long max_levels, sweep_factor *f, char *why, size_t nwhy) {
  const char *c1 = strchr(text, ':'), *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
  double a, step, b;
  if (!c2 || strchr(c2 + 1, ':') || !number(text, c1, &a) || !number(c1 + 1, c2, &step) ||
      !number(c2 + 1, text + strlen(text), &b)) {
    snprintf(why, nwhy, "not a range of three finite numbers a:step:b");
    return PX_EINPUT;
  }
  if (step == 0) {
    snprintf(why, nwhy, "zero step");
    return PX_EINPUT;
  }
  double span = (b - a) / step;
  if (span < -1e-9) {
    snprintf(why, nwhy, "empty range: the step %g moves away from %g towards %g", step, a, b);
    return PX_EINPUT;
  }
  double count = floor(span + 1e-9) + 1;
  if (!(count <= (double)max_levels)) {
    snprintf(why, nwhy, "%.0f values, more than the case limit %ld", count, max_levels);
    return PX_EINPUT;
  }
  f->is_range = 1;
  f->lo = a, f->step = step, f->hi = b;
  f->from = a, f->to = b;
  f->numeric = 1;
  f->nlevels = (int)count; /* the levels are made on demand (sweep_factor_level) */
  return PX_OK;
}

void sweep_factor_level(const sweep_factor *f, int j, char *buf, size_t n) {
  if (!f->is_range) {
    snprintf(buf, n, "%s", j >= 0 && j < f->nlevels && f->levels ? f->levels[j] : "");
    return;
  }
  double v = f->from + j * f->step, b = f->to;
  if (fabs(v - b) <= 1e-9 * fabs(f->step)) v = b;
  snprintf(buf, n, "%.15g", v);
}

/* ---------------------------------------------------------------- v1, v2, ... */

static int parse_list(const char *text, long max_levels, sweep_factor *f, char *why, size_t nwhy) {
  int n = 1;
  for (const char *p = text; *p; p++)
    n += *p == ',';
  if (n > max_levels) {
    snprintf(why, nwhy, "%d values, more than the case limit %ld", n, max_levels);
    return PX_EINPUT;
  }
  f->levels = calloc((size_t)n, sizeof *f->levels);
  if (!f->levels) return PX_ERUN;
  f->numeric = 1;
  const char *b = text;
  for (int i = 0; i < n; i++) {
    const char *e = strchr(b, ',');
    if (!e) e = b + strlen(b);
    char *item = dup_range(b, e);
    if (!item) return PX_ERUN;
    f->levels[i] = item;
    f->nlevels = i + 1;
    if (!item[0]) {
      snprintf(why, nwhy, "empty item %d of the list", i + 1);
      return PX_EINPUT;
    }
    for (int j = 0; j < i; j++) {
      if (strcmp(f->levels[j], item) == 0) {
        snprintf(why, nwhy, "'%.40s' is listed twice", item);
        return PX_EINPUT;
      }
    }
    double v;
    if (!number(item, item + strlen(item), &v)) f->numeric = 0;
    b = e + 1;
  }
  f->is_range = 0;
  f->lo = f->step = f->hi = NAN;
  return PX_OK;
}

int sweep_factor_parse(const char *text, long max_levels, sweep_factor *f, char *why, size_t nwhy) {
  why[0] = '\0';
  if (!text[0]) {
    snprintf(why, nwhy, "empty value");
    return PX_EINPUT;
  }
  if (strchr(text, ':') && !strchr(text, ',')) return parse_range(text, max_levels, f, why, nwhy);
  return parse_list(text, max_levels, f, why, nwhy);
}
