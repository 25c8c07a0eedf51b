/* OpenCRG files, the data: the layout the header gives, then the records.
 *
 *   LRFI / LDFI  text records of at most 80 characters: 8 fields of 10 / 4 fields of 20, each
 *                a decimal number or a placeholder starting with '*' (NaN); "long": every row
 *                of the grid starts a new record
 *   KRBI / KDBI  binary records of 80 bytes: 20 IEEE floats / 10 doubles, big-endian;
 *                "kernel": the values run on from record to record, the last record is
 *                padded with NaN
 * A row holds one value per D: channel, in the order of $KD_DEFINITION. Row i sits at
 * u_i = START_U + i INCREMENT, computed as (k0 + i) / N when INCREMENT = 1 / N for a whole N
 * (and START_U = k0 / N), so that a grid of 0.05 m gives the correctly rounded decimals 0.15,
 * 0.35, ... that a csv of the same road gives.
 */
#include "crg_internal.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- layout */

static int layout(const char *name, const crg_header *h, terrain_crg *g, size_t *nz, px_err *err) {
  const double *k = h->key;
  if (!h->given[CRG_INCREMENT] || !(k[CRG_INCREMENT] > 0))
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu: REFERENCE_LINE_INCREMENT %s; accepted: mandatory in $ROAD_CRG, a "
                     "number > 0 (m)",
                     name, h->given[CRG_INCREMENT] ? h->key_line[CRG_INCREMENT] : 1,
                     h->given[CRG_INCREMENT] ? "is not > 0" : "missing");
  if (h->given[CRG_START_PHI] && h->given[CRG_END_PHI] && k[CRG_START_PHI] != k[CRG_END_PHI])
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu: REFERENCE_LINE_END_PHI %.17g differs from START_PHI %.17g: the "
                     "reference line turns; accepted: a straight reference line for a single "
                     "track",
                     name, h->key_line[CRG_END_PHI], k[CRG_END_PHI], k[CRG_START_PHI]);
  for (int s = CRG_START_S; s <= CRG_END_S; s++)
    if (h->given[s] && k[s] != 0)
      return px_errorf(err, PX_EINPUT,
                       "%s:%zu: REFERENCE_LINE_%s_S %.17g: the reference line has a slope; "
                       "accepted: a level reference line (slope 0) for the pitch model",
                       name, h->key_line[s], s == CRG_START_S ? "START" : "END", k[s]);
  *nz = 0;
  double last = -INFINITY;
  for (size_t c = 0; c < h->nch; c++) {
    const crg_channel *ch = &h->ch[c];
    if (ch->kind != CRG_CH_Z) continue;
    double v = ch->v;
    if (ch->numbered) {
      if (!h->given[CRG_V_RIGHT] || !h->given[CRG_V_INCREMENT] || !(k[CRG_V_INCREMENT] > 0))
        return px_errorf(err, PX_EINPUT,
                         "%s:%zu: channel '%s' is numbered but LONG_SECTION_V_RIGHT and "
                         "LONG_SECTION_V_INCREMENT > 0 are not both given; accepted: both in "
                         "$ROAD_CRG, or D:long section at v = X,m",
                         name, ch->line, ch->name);
      v = k[CRG_V_RIGHT] + (ch->v - 1) * k[CRG_V_INCREMENT];
    }
    if (!(v > last))
      return px_errorf(err, PX_EINPUT,
                       "%s:%zu: channel '%s' at v = %.17g m is not left of the one before (v = "
                       "%.17g m); accepted: long sections in order of increasing v",
                       name, ch->line, ch->name, v, last);
    g->v[(*nz)++] = last = v;
  }
  if (*nz == 0)
    return px_errorf(err, PX_EINPUT,
                     "%s:1: no long section channel; accepted: at least one D:long section N,m "
                     "or D:long section at v = X,m in $KD_DEFINITION",
                     name);
  return PX_OK;
}

/* ---------------------------------------------------------------- records */

typedef struct values {
  double *a;
  size_t n, cap;
} values;

static int push(values *vs, double v) {
  if (vs->n == vs->cap) {
    size_t nc = vs->cap ? 2 * vs->cap : 4096;
    double *p = realloc(vs->a, nc * sizeof *p);
    if (!p) return PX_ERUN;
    vs->a = p, vs->cap = nc;
  }
  vs->a[vs->n++] = v;
  return PX_OK;
}

static int text_field(const char *s, size_t n, double *v) {
  char tmp[32];
  while (n && s[0] == ' ')
    s++, n--;
  while (n && s[n - 1] == ' ')
    n--;
  if (n && s[0] == '*') {
    *v = NAN;
    return 1;
  }
  if (!n || n >= sizeof tmp) return 0;
  memcpy(tmp, s, n);
  tmp[n] = '\0';
  for (size_t i = 0; i < n; i++)
    if (!strchr("0123456789+-.eE", tmp[i])) return 0;
  return px_parse_finite(tmp, v);
}

/* long text records: each row of nch values starts a new record */
static int text_data(const char *name, const char *d, size_t len, const crg_header *h, values *vs,
                     px_err *err) {
  int dbl = h->format[1] == 'D';
  size_t w = dbl ? 20 : 10, per = 80 / w, pos = h->data_pos, line = h->data_line - 1, col = 0;
  while (pos < len) {
    line++;
    const char *s = d + pos, *nl = memchr(s, '\n', len - pos);
    size_t n = nl ? (size_t)(nl - s) : len - pos;
    pos += n + (nl ? 1 : 0);
    if (n && s[n - 1] == '\r') n--;
    if (n == 0 && col == 0) {
      for (size_t q = pos; q < len; q++)
        if (d[q] != '\n' && d[q] != '\r')
          return px_errorf(err, PX_EINPUT,
                           "%s:%zu: blank record inside the data; accepted: "
                           "records of %zu fields of %zu characters",
                           name, line, per, w);
      break;
    }
    size_t want = h->nch - col < per ? h->nch - col : per;
    if (n > 80 || n < want * w)
      return px_errorf(err, PX_EINPUT,
                       "%s:%zu: record of %zu characters; accepted: %zu fields of %zu characters "
                       "(%s, %zu channels: %zu values in this record), at most 80",
                       name, line, n, want, w, h->format, h->nch, want);
    for (size_t f = 0; f < want; f++) {
      double v;
      if (!text_field(s + f * w, w, &v))
        return px_errorf(err, PX_EINPUT,
                         "%s:%zu:%zu: field '%.*s' is not a number; accepted: a decimal number "
                         "in %zu characters, or a placeholder starting with * (missing)",
                         name, line, f * w + 1, (int)w, s + f * w, w);
      if (push(vs, v)) return px_errorf(err, PX_ERUN, "%s:%zu: out of memory", name, line);
    }
    col = (col + want) % h->nch;
  }
  if (col)
    return px_errorf(err, PX_EINPUT,
                     "%s:%zu: the data ends inside a row (%zu of %zu values); "
                     "accepted: whole rows",
                     name, line, col, h->nch);
  return PX_OK;
}

static double be_value(const unsigned char *p, int dbl) {
  if (dbl) {
    uint64_t u = 0;
    for (int i = 0; i < 8; i++)
      u = u << 8 | p[i];
    double v;
    memcpy(&v, &u, sizeof v);
    return v;
  }
  uint32_t u = 0;
  for (int i = 0; i < 4; i++)
    u = u << 8 | p[i];
  float f;
  memcpy(&f, &u, sizeof f);
  return (double)f;
}

/* kernel binary records: the values run on, the last record padded with NaN */
static int binary_data(const char *name, const char *d, size_t len, const crg_header *h, values *vs,
                       size_t rows, px_err *err) {
  int dbl = h->format[1] == 'D';
  size_t w = dbl ? 8 : 4, bytes = len - h->data_pos;
  if (bytes % 80)
    return px_errorf(err, PX_EINPUT,
                     "%s: byte %zu: %zu bytes of binary data; accepted: whole records of 80 "
                     "bytes (%s)",
                     name, len - bytes % 80, bytes, h->format);
  size_t nv = bytes / w, need = rows ? rows * h->nch : nv / h->nch * h->nch;
  if (nv < need || nv - need >= 80 / w + h->nch * (rows == 0))
    return px_errorf(err, PX_EINPUT,
                     "%s: byte %zu: %zu values of %zu bytes for %zu rows of %zu channels; "
                     "accepted: the rows REFERENCE_LINE_START_U .. END_U give, padded with NaN "
                     "to a whole record",
                     name, h->data_pos, nv, w, need / h->nch, h->nch);
  const unsigned char *p = (const unsigned char *)d + h->data_pos;
  for (size_t i = 0; i < nv; i++) {
    double v = be_value(p + i * w, dbl);
    if (i >= need && !isnan(v))
      return px_errorf(err, PX_EINPUT,
                       "%s: byte %zu: value %.9g after the last row; accepted: NaN padding "
                       "only",
                       name, h->data_pos + i * w, v);
    if (i < need && push(vs, v)) return px_errorf(err, PX_ERUN, "%s: out of memory", name);
  }
  return PX_OK;
}

/* ---------------------------------------------------------------- the grid */

static double u_at(const crg_header *h, size_t i) {
  double u0 = h->given[CRG_START_U] ? h->key[CRG_START_U] : 0, du = h->key[CRG_INCREMENT];
  double N = round(1 / du), k0 = round(u0 * N);
  if (N >= 1 && N <= 1e6 && fabs(N * du - 1) < 1e-12 && fabs(u0 * N - k0) < 1e-9)
    return (k0 + (double)i) / N;
  return u0 + (double)i * du;
}

/* reference line channels: phi constant, slope zero, banking kept */
static int ref_channels(const char *name, const crg_header *h, const values *vs, terrain_crg *g,
                        px_err *err) {
  for (size_t c = 0; c < h->nch; c++) {
    const crg_channel *ch = &h->ch[c];
    if (ch->kind == CRG_CH_Z) continue;
    double first = vs->a[c];
    for (size_t i = 0; i < g->nu; i++) {
      double v = vs->a[i * h->nch + c];
      int bad = isnan(v) || (ch->kind == CRG_CH_PHI && fabs(v - first) > 1e-12) ||
                (ch->kind == CRG_CH_SLOPE && fabs(v) > 1e-12);
      if (bad)
        return px_errorf(err, PX_EINPUT,
                         "%s:%zu: channel '%s' reads %.9g at u = %.9g m (row %zu): %s; accepted: "
                         "%s",
                         name, ch->line, ch->name, v, g->u[i], i + 1,
                         isnan(v)                 ? "missing"
                         : ch->kind == CRG_CH_PHI ? "the reference line turns"
                                                  : "the reference line "
                                                    "has a slope",
                         ch->kind == CRG_CH_PHI ? "a straight reference line (constant phi) for "
                                                  "a single track"
                         : ch->kind == CRG_CH_SLOPE ? "a level reference line (slope 0)"
                                                    : "a banking value in every row");
      if (ch->kind == CRG_CH_BANK) g->bank[i] = v;
    }
  }
  return PX_OK;
}

int crg_parse_data(const char *name, const char *d, size_t len, const crg_header *h, terrain_crg *g,
                   px_err *err) {
  values vs = {0};
  size_t nz = 0, rows = 0;
  int rc = PX_OK, bin = h->format[0] == 'K';
  snprintf(g->format, sizeof g->format, "%s", h->format);
  g->v = malloc((h->nch ? h->nch : 1) * sizeof *g->v);
  if (!g->v) return px_errorf(err, PX_ERUN, "%s: out of memory", name);
  if ((rc = layout(name, h, g, &nz, err))) goto cleanup;
  if (h->given[CRG_END_U]) {
    double u0 = h->given[CRG_START_U] ? h->key[CRG_START_U] : 0;
    double r = (h->key[CRG_END_U] - u0) / h->key[CRG_INCREMENT];
    if (!(r >= 1 && r < 1e9 && fabs(r - round(r)) < 1e-6)) {
      rc = px_errorf(err, PX_EINPUT,
                     "%s:%zu: REFERENCE_LINE_END_U %.17g is not START_U plus a whole number >= 1 "
                     "of INCREMENT %.17g; accepted: END_U = START_U + k INCREMENT",
                     name, h->key_line[CRG_END_U], h->key[CRG_END_U], h->key[CRG_INCREMENT]);
      goto cleanup;
    }
    rows = (size_t)round(r) + 1;
  }
  rc = bin ? binary_data(name, d, len, h, &vs, rows, err) : text_data(name, d, len, h, &vs, err);
  if (rc) goto cleanup;
  g->nu = vs.n / h->nch;
  if (rows && g->nu != rows) {
    rc = px_errorf(err, PX_EINPUT,
                   "%s:%zu: %zu rows of data where START_U .. END_U give %zu; accepted: as many",
                   name, h->data_line, g->nu, rows);
    goto cleanup;
  }
  if (g->nu < 2) {
    rc = px_errorf(err, PX_EINPUT, "%s:%zu: %zu rows of data; accepted: at least 2", name,
                   h->data_line, g->nu);
    goto cleanup;
  }
  g->nv = nz;
  g->u = malloc(g->nu * sizeof *g->u);
  g->z = malloc(g->nu * nz * sizeof *g->z);
  g->bank = malloc(g->nu * sizeof *g->bank);
  if (!g->u || !g->z || !g->bank) {
    rc = px_errorf(err, PX_ERUN, "%s: out of memory for %zu rows", name, g->nu);
    goto cleanup;
  }
  int has_bank = h->given[CRG_START_B] || h->given[CRG_END_B];
  double b0 = h->given[CRG_START_B] ? h->key[CRG_START_B] : 0;
  double b1 = h->given[CRG_END_B] ? h->key[CRG_END_B] : b0;
  for (size_t i = 0; i < g->nu; i++) {
    g->u[i] = u_at(h, i);
    g->bank[i] = b0 + (b1 - b0) * (double)i / (double)(g->nu - 1);
    for (size_t c = 0, j = 0; c < h->nch; c++)
      if (h->ch[c].kind == CRG_CH_Z) g->z[i * nz + j++] = vs.a[i * h->nch + c];
  }
  for (size_t i = 1; i < g->nu; i++)
    if (!(isfinite(g->u[i]) && g->u[i] > g->u[i - 1])) {
      /* a START_U so large that INCREMENT is lost in its rounding */
      rc = px_errorf(err, PX_EINPUT,
                     "%s:%zu: REFERENCE_LINE_START_U %.17g with INCREMENT %.17g gives row %zu at "
                     "u = %.17g, not past row %zu; accepted: START_U and INCREMENT whose rows "
                     "increase (|START_U| well below INCREMENT / 1e-16)",
                     name, h->key_line[CRG_START_U], h->key[CRG_START_U], h->key[CRG_INCREMENT],
                     i + 1, g->u[i], i);
      goto cleanup;
    }
  for (size_t c = 0; c < h->nch; c++)
    has_bank |= h->ch[c].kind == CRG_CH_BANK;
  rc = ref_channels(name, h, &vs, g, err);
  if (!rc && !has_bank) {
    free(g->bank);
    g->bank = NULL;
  }
cleanup:
  free(vs.a);
  return rc;
}
