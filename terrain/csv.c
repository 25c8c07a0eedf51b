/* Reading a profile from csv: header x_m,z_m, rows "x,z", x strictly increasing.
 *
 * Strict by design: a profile drives both models, so a malformed file is refused with one
 * line "FILE:LINE:COLUMN: what was read; accepted: what is", never guessed at. Columns are
 * 1-based byte columns.
 */
#include "terrain.h"
#include "terrain_internal.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define HEADER "x_m,z_m"
#define NUMBER "a finite decimal number such as -0.0125 or 1.5e-3"

/* ---------------------------------------------------------------- helpers */

/* text as a person can read it in one line: non-printing bytes as \xNN, cut at 40 bytes */
static const char *shown(const char *s, size_t len, char buf[200]) {
  size_t o = 0;
  for (size_t i = 0; i < len && o + 8 < 200; i++) {
    if (i == 40) {
      memcpy(buf + o, "...", 3);
      o += 3;
      break;
    }
    unsigned char c = (unsigned char)s[i];
    if (c >= 0x20 && c < 0x7f && c != '\'')
      buf[o++] = (char)c;
    else
      o += (size_t)snprintf(buf + o, 200 - o, "\\x%02x", c);
  }
  buf[o] = '\0';
  return buf;
}

/* shortest of %.15g / %.17g that reads back as v */
static const char *num(double v, char buf[32]) {
  snprintf(buf, 32, "%.15g", v);
  if (strtod(buf, NULL) != v) snprintf(buf, 32, "%.17g", v);
  return buf;
}

/* length of the longest prefix of s that is [+-]? (d+ (. d*)? | . d+) ([eE][+-]? d+)? */
static size_t number_prefix(const char *s, size_t len) {
  size_t i = 0, digits = 0;
  if (i < len && (s[i] == '+' || s[i] == '-')) i++;
  while (i < len && isdigit((unsigned char)s[i]))
    i++, digits++;
  if (i < len && s[i] == '.') {
    size_t j = i + 1, frac = 0;
    while (j < len && isdigit((unsigned char)s[j]))
      j++, frac++;
    if (digits + frac == 0) return 0;
    i = j;
    digits += frac;
  }
  if (digits == 0) return 0;
  if (i < len && (s[i] == 'e' || s[i] == 'E')) {
    size_t j = i + 1;
    if (j < len && (s[j] == '+' || s[j] == '-')) j++;
    size_t e = 0;
    while (j < len && isdigit((unsigned char)s[j]))
      j++, e++;
    if (e) i = j;
  }
  return i;
}

static int starts_nocase(const char *s, size_t len, const char *w) {
  size_t k = strlen(w);
  if (len < k) return 0;
  for (size_t i = 0; i < k; i++)
    if (tolower((unsigned char)s[i]) != w[i]) return 0;
  return 1;
}

/* one field s[0..len) starting at column col of line; *out the value */
static int field(const char *name, size_t line, size_t col, const char *what, const char *s,
                 size_t len, double *out, px_err *err) {
  char b[200];
  size_t a = 0;
  while (a < len && (s[a] == ' ' || s[a] == '\t'))
    a++;
  while (len > a && (s[len - 1] == ' ' || s[len - 1] == '\t'))
    len--;
  s += a;
  len -= a;
  col += a;
  if (len == 0)
    return px_errorf(err, PX_EINPUT, "%s:%zu:%zu: empty %s field; accepted: " NUMBER, name, line,
                     col, what);
  size_t p = number_prefix(s, len);
  if (p == 0) {
    size_t sg = (s[0] == '+' || s[0] == '-') ? 1 : 0;
    if (starts_nocase(s + sg, len - sg, "nan") || starts_nocase(s + sg, len - sg, "inf"))
      return px_errorf(err, PX_EINPUT,
                       "%s:%zu:%zu: %s read '%s': NaN and Inf are not accepted; "
                       "accepted: " NUMBER,
                       name, line, col, what, shown(s, len, b));
    return px_errorf(err, PX_EINPUT, "%s:%zu:%zu: %s read '%s' is not a number; accepted: " NUMBER,
                     name, line, col, what, shown(s, len, b));
  }
  if (p < len)
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu:%zu: %s read '%s' has trailing garbage after the number; "
                     "accepted: " NUMBER,
                     name, line, col + p, what, shown(s, len, b));
  char tmp[TERRAIN_CSV_MAX_LINE + 1];
  memcpy(tmp, s, len);
  tmp[len] = '\0';
  double v = strtod(tmp, NULL);
  if (!isfinite(v))
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu:%zu: %s read '%s' is out of range (not finite); "
                     "accepted: " NUMBER,
                     name, line, col, what, shown(s, len, b));
  *out = v;
  return PX_OK;
}

/* ---------------------------------------------------------------- parser */

/* the header line: exactly HEADER */
static int check_header(const char *name, const char *s, size_t ll, px_err *err) {
  char b[200];
  if (ll == strlen(HEADER) && memcmp(s, HEADER, ll) == 0) return PX_OK;
  int numeric = ll && (isdigit((unsigned char)s[0]) || (s[0] && strchr("+-.", s[0])));
  return px_errorf(err, PX_EINPUT,
                   "%s:1:1: %s '%s'; accepted: exactly the header " HEADER " as line 1", name,
                   numeric ? "no header: line 1 reads" : "header reads", shown(s, ll, b));
}

/* one data row s[0..ll): exactly two numbers x_m,z_m */
static int parse_row(const char *name, size_t line, const char *s, size_t ll, double *xv,
                     double *zv, px_err *err) {
  char b[200];
  if (ll == 0)
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu:1: blank line; accepted: a row x_m,z_m of 2 "
                     "numbers (blank lines are not accepted)",
                     name, line);
  const char *c1 = memchr(s, ',', ll);
  if (!c1)
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu:1: too few fields: read 1 field '%s'; accepted: "
                     "2 fields x_m,z_m",
                     name, line, shown(s, ll, b));
  size_t f1 = (size_t)(c1 - s);
  const char *c2 = memchr(c1 + 1, ',', ll - f1 - 1);
  if (c2) {
    size_t k = 2;
    for (const char *q = c2; q; q = memchr(q + 1, ',', ll - (size_t)(q - s) - 1))
      k++;
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu:%zu: too many fields: read %zu fields in '%s'; "
                     "accepted: exactly 2 fields x_m,z_m",
                     name, line, (size_t)(c2 - s) + 1, k, shown(s, ll, b));
  }
  int rc = field(name, line, 1, "x_m", s, f1, xv, err);
  return rc ? rc : field(name, line, f1 + 2, "z_m", c1 + 1, ll - f1 - 1, zv, err);
}

/* the samples read so far */
typedef struct samples {
  double *xs, *zs;
  size_t rows, cap;
} samples;

/* appends (xv, zv) after checking that x increases */
static int append_sample(const char *name, size_t line, samples *sa, double xv, double zv,
                         px_err *err) {
  char n1[32], n2[32];
  if (sa->rows && !(xv > sa->xs[sa->rows - 1]))
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu:1: x_m %s is not greater than x_m %s on line %zu; "
                     "accepted: x strictly increasing",
                     name, line, num(xv, n1), num(sa->xs[sa->rows - 1], n2), line - 1);
  const char *fault = terrain_sample_fault(sa->rows ? sa->xs[sa->rows - 1] : 0,
                                           sa->rows ? sa->zs[sa->rows - 1] : 0, xv, zv, !sa->rows);
  if (fault)
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu:1: x_m %s, z_m %s: %s; accepted: heights within +-%g m whose steps "
                     "and slopes between rows are finite",
                     name, line, num(xv, n1), num(zv, n2), fault, TERRAIN_MAX_ABS_Z_M);
  if (sa->rows == sa->cap) {
    size_t nc = sa->cap ? 2 * sa->cap : 1024;
    double *nx = realloc(sa->xs, nc * sizeof *nx);
    if (nx) sa->xs = nx;
    double *nz = nx ? realloc(sa->zs, nc * sizeof *nz) : NULL;
    if (nz) sa->zs = nz;
    if (!nx || !nz)
      return px_errorf(err, PX_ERUN, "%s:%zu: out of memory for %zu samples", name, line, nc);
    sa->cap = nc;
  }
  sa->xs[sa->rows] = xv;
  sa->zs[sa->rows] = zv;
  sa->rows++;
  return PX_OK;
}

/* a profile needs one segment: at least 2 rows */
static int check_rows(const char *name, size_t rows, px_err *err) {
  if (rows == 0)
    return px_errorf(err, PX_EINPUT,
                     "%s:1:%zu: header only, no data rows; accepted: at least 2 rows "
                     "x,z after the header " HEADER,
                     name, strlen(HEADER) + 1);
  if (rows == 1)
    return px_errorf(err, PX_EINPUT,
                     "%s:2:1: a single data row; accepted: at least 2 rows (a profile "
                     "needs one segment)",
                     name);
  return PX_OK;
}

int terrain_parse_csv_buffer(const char *name, const char *data, size_t len, double **x, double **z,
                             size_t *n, px_err *err) {
  if (!x || !z || !n) return px_errorf(err, PX_EINPUT, "terrain csv: no output arrays given");
  *x = *z = NULL;
  *n = 0;
  if (!name) name = "<buffer>";
  if (!data && len) return px_errorf(err, PX_EINPUT, "%s: no data", name);
  if (len > TERRAIN_CSV_MAX_BYTES)
    return px_errorf(err, PX_EINPUT, "%s: %zu bytes; accepted: at most %llu bytes (256 MiB)", name,
                     len, TERRAIN_CSV_MAX_BYTES);

  int rc = PX_OK;
  samples sa = {NULL, NULL, 0, 0};
  size_t pos = 0, line = 0;

  if (len >= 3 && memcmp(data, "\xef\xbb\xbf", 3) == 0) pos = 3; /* UTF-8 byte-order mark */
  if (pos == len) {
    rc = px_errorf(err, PX_EINPUT,
                   "%s:1:1: empty file; accepted: the header " HEADER " then at least 2 rows x,z",
                   name);
    goto cleanup;
  }

  while (pos < len) {
    line++;
    const char *s = data + pos;
    const char *nl = memchr(s, '\n', len - pos);
    size_t ll = nl ? (size_t)(nl - s) : len - pos;
    pos += ll + (nl ? 1 : 0);
    if (ll && s[ll - 1] == '\r') ll--;
    if (ll > TERRAIN_CSV_MAX_LINE) {
      rc = px_errorf(err, PX_EINPUT,
                     "%s:%zu:%d: line of %zu bytes; accepted: lines of at most %d "
                     "bytes",
                     name, line, TERRAIN_CSV_MAX_LINE + 1, ll, TERRAIN_CSV_MAX_LINE);
      goto cleanup;
    }
    if (line == 1) {
      if ((rc = check_header(name, s, ll, err))) goto cleanup;
      continue;
    }
    double xv, zv;
    if ((rc = parse_row(name, line, s, ll, &xv, &zv, err)) ||
        (rc = append_sample(name, line, &sa, xv, zv, err)))
      goto cleanup;
  }
  if ((rc = check_rows(name, sa.rows, err))) goto cleanup;
  *x = sa.xs;
  *z = sa.zs;
  *n = sa.rows;
  sa.xs = sa.zs = NULL;

cleanup:
  free(sa.xs);
  free(sa.zs);
  return rc;
}

/* ---------------------------------------------------------------- file */

int terrain_read_csv(const char *path, double **x, double **z, size_t *n, px_err *err) {
  if (!x || !z || !n) return px_errorf(err, PX_EINPUT, "terrain csv: no output arrays given");
  *x = *z = NULL;
  *n = 0;
  if (!path || !*path)
    return px_errorf(err, PX_EINPUT,
                     "terrain csv: no file given; accepted: [terrain] file = a "
                     "path to a csv with header " HEADER);
  int rc = PX_OK, fd = -1;
  char *buf = NULL;
  struct stat st;
  if (stat(path, &st) != 0)
    return px_errorf(err, PX_EINPUT, "%s: cannot open: %s; accepted: a readable x_m,z_m CSV file",
                     path, strerror(errno));
  if (S_ISDIR(st.st_mode))
    return px_errorf(err, PX_EINPUT, "%s: is a directory; accepted: a csv file with header " HEADER,
                     path);
  if (!S_ISREG(st.st_mode))
    return px_errorf(err, PX_EINPUT,
                     "%s: not a regular file; accepted: a csv file with header " HEADER, path);
  if ((unsigned long long)st.st_size > TERRAIN_CSV_MAX_BYTES)
    return px_errorf(err, PX_EINPUT, "%s: %lld bytes; accepted: at most %llu bytes (256 MiB)", path,
                     (long long)st.st_size, TERRAIN_CSV_MAX_BYTES);

  fd = open(path, O_RDONLY | O_NONBLOCK);
  if (fd < 0)
    return px_errorf(err, PX_EINPUT, "%s: cannot open: %s; accepted: a readable x_m,z_m CSV file",
                     path, strerror(errno));
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    rc = px_errorf(err, PX_EINPUT,
                   "%s: not a regular file; accepted: a csv file with header " HEADER, path);
    goto cleanup;
  }
  /* read to the end (the file may have changed since stat), never past the limit */
  size_t cap = (size_t)st.st_size + 1, len = 0;
  if (cap > TERRAIN_CSV_MAX_BYTES + 1) cap = TERRAIN_CSV_MAX_BYTES + 1;
  if (!(buf = malloc(cap))) {
    rc = px_errorf(err, PX_ERUN, "%s: out of memory for %zu bytes", path, cap);
    goto cleanup;
  }
  for (;;) {
    if (len == cap) {
      if (cap > TERRAIN_CSV_MAX_BYTES) {
        rc = px_errorf(err, PX_EINPUT,
                       "%s: more than %llu bytes; accepted: at most %llu bytes "
                       "(256 MiB)",
                       path, TERRAIN_CSV_MAX_BYTES, TERRAIN_CSV_MAX_BYTES);
        goto cleanup;
      }
      size_t nc = cap * 2 > TERRAIN_CSV_MAX_BYTES + 1 ? TERRAIN_CSV_MAX_BYTES + 1 : cap * 2;
      char *nb = realloc(buf, nc);
      if (!nb) {
        rc = px_errorf(err, PX_ERUN, "%s: out of memory for %zu bytes", path, nc);
        goto cleanup;
      }
      buf = nb;
      cap = nc;
    }
    ssize_t r = read(fd, buf + len, cap - len);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      rc = px_errorf(err, PX_EINPUT, "%s: cannot read: %s", path, strerror(errno));
      goto cleanup;
    }
    if (r == 0) break;
    len += (size_t)r;
  }
  rc = terrain_parse_csv_buffer(path, buf, len, x, z, n, err);

cleanup:
  if (fd >= 0) close(fd);
  free(buf);
  return rc;
}
