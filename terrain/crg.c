/* OpenCRG files, the header: comment lines (* in column 1), inline comments (! to the end of
 * the line), blocks opened by $NAME and closed by a line $ (or the next $NAME), and the $$$$
 * line that ends the header. Blocks:
 *   $CT              free text, skipped
 *   $ROAD_CRG        KEY = value; REFERENCE_LINE_INCREMENT mandatory (enum crg_key)
 *   $KD_DEFINITION   #:FORMAT (LRFI, LDFI, KRBI, KDBI; KRBI when absent), U: virtual channels
 *                    (skipped), D: data channels in column order
 *   $ROAD_CRG_OPTS   BORDER_MODE_U / BORDER_MODE_V = 2 (keep last, what pitchx does) only
 *   $ROAD_CRG_MODS   refused unless empty (modifiers would change the data)
 * Names of blocks, keys and channels are read case-insensitively. Every refusal is one line
 * "FILE:LINE: what was read; accepted: what is".
 */
#include "crg_internal.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { SEC_NONE = 0, SEC_CT, SEC_ROAD, SEC_KD, SEC_OPTS, SEC_MODS };

static const char *const key_names[CRG_NKEYS] = {
    "REFERENCE_LINE_START_U",   "REFERENCE_LINE_END_U",   "REFERENCE_LINE_INCREMENT",
    "LONG_SECTION_V_RIGHT",     "LONG_SECTION_V_LEFT",    "LONG_SECTION_V_INCREMENT",
    "REFERENCE_LINE_START_PHI", "REFERENCE_LINE_END_PHI", "REFERENCE_LINE_START_S",
    "REFERENCE_LINE_END_S",     "REFERENCE_LINE_START_B", "REFERENCE_LINE_END_B"};

/* ---------------------------------------------------------------- text helpers */

static int eq_nocase(const char *a, size_t n, const char *b) {
  if (strlen(b) != n) return 0;
  for (size_t i = 0; i < n; i++)
    if (toupper((unsigned char)a[i]) != toupper((unsigned char)b[i])) return 0;
  return 1;
}

static int starts_nocase(const char *a, size_t n, const char *b) {
  size_t k = strlen(b);
  return n >= k && eq_nocase(a, k, b);
}

/* trims blanks at both ends of s[0..*n) */
static const char *trim(const char *s, size_t *n) {
  while (*n && (s[0] == ' ' || s[0] == '\t'))
    s++, (*n)--;
  while (*n && (s[*n - 1] == ' ' || s[*n - 1] == '\t'))
    (*n)--;
  return s;
}

/* s[0..n) shown in a message: printable, at most 60 bytes */
static const char *shown(const char *s, size_t n, char buf[128]) {
  size_t o = 0;
  for (size_t i = 0; i < n && o < 60; i++)
    buf[o++] = (s[i] >= 0x20 && s[i] < 0x7f) ? s[i] : '?';
  if (n > 60) memcpy(buf + o, "...", 3), o += 3;
  buf[o] = '\0';
  return buf;
}

/* a whole decimal number s[0..n) */
static int number(const char *s, size_t n, double *v) {
  char tmp[80];
  if (n == 0 || n >= sizeof tmp) return 0;
  memcpy(tmp, s, n);
  tmp[n] = '\0';
  for (size_t i = 0; i < n; i++)
    if (!strchr("0123456789+-.eE", tmp[i])) return 0;
  return px_parse_finite(tmp, v);
}

/* ---------------------------------------------------------------- blocks */

static int road_key(const char *name, size_t line, const char *s, size_t n, crg_header *h, int opts,
                    px_err *err) {
  char b[128], c[128];
  const char *eq = memchr(s, '=', n);
  if (!eq)
    return px_errorf(err, PX_EINPUT, "%s:%zu: read '%s'; accepted: KEY = value", name, line,
                     shown(s, n, b));
  size_t nk = (size_t)(eq - s), nv = n - nk - 1;
  const char *k = trim(s, &nk), *v = trim(eq + 1, &nv);
  double val;
  if (!number(v, nv, &val))
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu: %s = '%s' is not a number; accepted: a finite "
                     "decimal number",
                     name, line, shown(k, nk, b), shown(v, nv, c));
  if (opts) {
    if ((eq_nocase(k, nk, "BORDER_MODE_U") || eq_nocase(k, nk, "BORDER_MODE_V")) && val == 2)
      return PX_OK;
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu: $ROAD_CRG_OPTS %s = %s is not supported; accepted: only "
                     "BORDER_MODE_U or BORDER_MODE_V = 2 (keep last, what pitchx does)",
                     name, line, shown(k, nk, b), shown(v, nv, c));
  }
  for (int i = 0; i < CRG_NKEYS; i++) {
    if (!eq_nocase(k, nk, key_names[i])) continue;
    if (h->given[i])
      return px_errorf(err, PX_EINPUT,
                       "%s:%zu: %s given twice (first at line %zu); accepted: "
                       "each key once",
                       name, line, key_names[i], h->key_line[i]);
    h->key[i] = val, h->given[i] = 1, h->key_line[i] = line;
  }
  return PX_OK; /* other keys (positions, WGS84, offsets) do not change a straight line */
}

/* "long section N,m", "long section at v = X,m", "reference line phi,rad", ... */
static int channel(const char *name, size_t line, const char *s, size_t n, crg_header *h,
                   px_err *err) {
  char b[128];
  if (h->nch == CRG_MAX_CHANNELS)
    return px_errorf(err, PX_EINPUT, "%s:%zu: more than %d D: channels; accepted: at most %d", name,
                     line, CRG_MAX_CHANNELS, CRG_MAX_CHANNELS);
  crg_channel c = {0};
  c.line = line;
  const char *comma = memchr(s, ',', n);
  size_t nn = comma ? (size_t)(comma - s) : n;
  const char *nm = trim(s, &nn);
  snprintf(c.name, sizeof c.name, "%s", shown(nm, nn, b));
  if (starts_nocase(nm, nn, "long section at v")) {
    size_t r = nn - 17;
    const char *q = trim(nm + 17, &r);
    if (!r || *q != '=') goto bad;
    r--, q++;
    q = trim(q, &r);
    if (!number(q, r, &c.v)) goto bad;
  } else if (starts_nocase(nm, nn, "long section")) {
    size_t r = nn - 12;
    const char *q = trim(nm + 12, &r);
    if (!number(q, r, &c.v) || c.v < 1 || c.v != floor(c.v)) goto bad;
    c.numbered = 1;
  } else if (eq_nocase(nm, nn, "reference line phi")) {
    c.kind = CRG_CH_PHI;
  } else if (eq_nocase(nm, nn, "reference line slope")) {
    c.kind = CRG_CH_SLOPE;
  } else if (eq_nocase(nm, nn, "reference line banking")) {
    c.kind = CRG_CH_BANK;
  } else {
    goto bad;
  }
  crg_channel *grown = realloc(h->ch, (h->nch + 1) * sizeof *grown);
  if (!grown) return px_errorf(err, PX_ERUN, "%s:%zu: out of memory", name, line);
  h->ch = grown;
  h->ch[h->nch++] = c;
  return PX_OK;
bad:
  return px_errorf(err, PX_EINPUT,
                   "%s:%zu: channel 'D:%s'; accepted: D:long section N,m (N = 1, 2, ...), "
                   "D:long section at v = X,m, D:reference line phi,rad, D:reference line "
                   "slope,m/m, D:reference line banking,m/m",
                   name, line, shown(s, n, b));
}

static int kd_line(const char *name, size_t line, const char *s, size_t n, crg_header *h,
                   px_err *err) {
  char b[128];
  if (n >= 2 && s[0] == '#' && s[1] == ':') {
    size_t r = n - 2;
    const char *f = trim(s + 2, &r);
    const char *ok[] = {"LRFI", "LDFI", "KRBI", "KDBI"};
    for (int i = 0; i < 4; i++)
      if (eq_nocase(f, r, ok[i])) {
        snprintf(h->format, sizeof h->format, "%s", ok[i]);
        return PX_OK;
      }
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu: data format '#:%s'; accepted: #:LRFI, #:LDFI, "
                     "#:KRBI, #:KDBI",
                     name, line, shown(f, r, b));
  }
  if (n >= 2 && (s[0] == 'U' || s[0] == 'u') && s[1] == ':') return PX_OK; /* virtual */
  if (n >= 2 && (s[0] == 'D' || s[0] == 'd') && s[1] == ':')
    return channel(name, line, s + 2, n - 2, h, err);
  return px_errorf(err, PX_EINPUT,
                   "%s:%zu: $KD_DEFINITION line '%s'; accepted: #:FORMAT, "
                   "U:... (virtual channel) or D:... (data channel)",
                   name, line, shown(s, n, b));
}

static int open_block(const char *name, size_t line, const char *s, size_t n, int *sec,
                      px_err *err) {
  char b[128];
  static const char *const names[] = {"CT", "ROAD_CRG", "KD_DEFINITION", "ROAD_CRG_OPTS",
                                      "ROAD_CRG_MODS"};
  for (int i = 0; i < 5; i++)
    if (eq_nocase(s, n, names[i])) {
      *sec = SEC_CT + i;
      return PX_OK;
    }
  return px_errorf(err, PX_EINPUT,
                   "%s:%zu: block '$%s'; accepted: $CT, $ROAD_CRG, "
                   "$KD_DEFINITION, $ROAD_CRG_OPTS, $ROAD_CRG_MODS, $ (end of block), $$$$ (end "
                   "of header)",
                   name, line, shown(s, n, b));
}

/* ---------------------------------------------------------------- header */

static int one_line(const char *name, size_t line, const char *s, size_t n, int *sec, crg_header *h,
                    px_err *err) {
  char b[128];
  if (n && s[0] == '*') return PX_OK; /* comment line */
  if (*sec == SEC_CT && !(n && s[0] == '$')) return PX_OK;
  const char *bang = memchr(s, '!', n);
  if (bang) n = (size_t)(bang - s);
  s = trim(s, &n);
  if (!n) return PX_OK;
  if (s[0] == '$') {
    size_t r = n - 1;
    const char *nm = trim(s + 1, &r);
    if (!r) {
      *sec = SEC_NONE;
      return PX_OK;
    }
    return open_block(name, line, nm, r, sec, err);
  }
  switch (*sec) {
  case SEC_ROAD:
    return road_key(name, line, s, n, h, 0, err);
  case SEC_OPTS:
    return road_key(name, line, s, n, h, 1, err);
  case SEC_KD:
    return kd_line(name, line, s, n, h, err);
  case SEC_MODS:
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu: $ROAD_CRG_MODS '%s': modifiers are not supported; "
                     "accepted: no $ROAD_CRG_MODS block, or an empty one",
                     name, line, shown(s, n, b));
  default:
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu: '%s' outside any block; accepted: a comment (* in "
                     "column 1), $BLOCK, or the $$$$ line",
                     name, line, shown(s, n, b));
  }
}

int crg_parse_header(const char *name, const char *d, size_t len, crg_header *h, px_err *err) {
  int sec = SEC_NONE, rc;
  size_t pos = 0, line = 0;
  while (pos < len) {
    line++;
    const char *s = d + pos, *nl = memchr(s, '\n', len - pos);
    size_t n = nl ? (size_t)(nl - s) : len - pos;
    pos += n + (nl ? 1 : 0);
    if (n && s[n - 1] == '\r') n--;
    if (n > 4096)
      return px_errorf(err, PX_EINPUT, "%s:%zu: header line of %zu bytes; accepted: at most 4096",
                       name, line, n);
    if (n >= 2 && s[0] == '$' && s[1] == '$') {
      h->data_line = line + 1;
      h->data_pos = pos;
      return PX_OK;
    }
    if (memchr(s, '\0', n))
      return px_errorf(err, PX_EINPUT, "%s:%zu: a NUL byte in the header; accepted: text lines",
                       name, line);
    if ((rc = one_line(name, line, s, n, &sec, h, err))) return rc;
  }
  return px_errorf(err, PX_EINPUT,
                   "%s:%zu: no $$$$ line ending the header; accepted: an OpenCRG "
                   "file ($ROAD_CRG, $KD_DEFINITION, then a line of $ before the data)",
                   name, line ? line : 1);
}
