/* Strict CSV trace reader: a header naming the columns (time first), then rows of decimal
 * numbers. Every refusal names FILE:LINE:COLUMN, what was read and what is accepted.
 *
 * Foreign exports (cmp_parse_csv_opt): the delimiter is detected (comma, tab, semicolon, or
 * runs of blanks) as the one under which a line naming time first is followed by a row of as
 * many numbers; the lines before that header are metadata and skipped (or exactly skip_rows
 * of them when given); the time column is multiplied by time_scale. */
#include "compare_internal.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#define EXCERPT 40  /* bytes of the offending text quoted in a message */
#define NUM_MAX 400 /* bytes of one number field */

typedef cmp_csv_state parser;

/* the text of [s, s+len) made printable and short, for quoting in messages */
static const char *excerpt(const char *s, size_t len, char out[4 * EXCERPT + 8]) {
  size_t o = 0;
  for (size_t i = 0; i < len && i < EXCERPT; i++) {
    unsigned char c = (unsigned char)s[i];
    if (c >= 0x20 && c < 0x7f && c != '\'')
      out[o++] = (char)c;
    else
      o += (size_t)snprintf(out + o, 5, "\\x%02x", c);
  }
  if (len > EXCERPT) {
    memcpy(out + o, "...", 3);
    o += 3;
  }
  out[o] = 0;
  return out;
}

static int is_blank(char c) {
  return c == ' ' || c == '\t';
}

static void trim(const char **s, const char **e) {
  while (*s < *e && is_blank(**s))
    (*s)++;
  while (*e > *s && is_blank((*e)[-1]))
    (*e)--;
}

/* a decimal number: [+-] (digits [. digits] | . digits) [(e|E) [+-] digits] */
static int is_decimal(const char *s, const char *e) {
  if (s < e && (*s == '+' || *s == '-')) s++;
  size_t nd = 0;
  while (s < e && *s >= '0' && *s <= '9')
    s++, nd++;
  if (s < e && *s == '.') {
    s++;
    while (s < e && *s >= '0' && *s <= '9')
      s++, nd++;
  }
  if (nd == 0) return 0;
  if (s < e && (*s == 'e' || *s == 'E')) {
    s++;
    if (s < e && (*s == '+' || *s == '-')) s++;
    size_t ne = 0;
    while (s < e && *s >= '0' && *s <= '9')
      s++, ne++;
    if (ne == 0) return 0;
  }
  return s == e;
}

static int looks_nonfinite(const char *s, const char *e) {
  if (s < e && (*s == '+' || *s == '-')) s++;
  size_t len = (size_t)(e - s);
  return len >= 3 && (strncasecmp(s, "nan", 3) == 0 || strncasecmp(s, "inf", 3) == 0);
}

static int is_time_name(const char *n) {
  size_t len = strlen(n);
  return strcasecmp(n, "t") == 0 || strncasecmp(n, "time", 4) == 0 ||
         (len >= 2 && strcmp(n + len - 2, "_s") == 0) ||
         (len >= 3 && strcmp(n + len - 3, "_ms") == 0);
}

/* the end of the field that starts at fs; for ' ' a run of blanks ends it */
static const char *field_end(const parser *p, const char *fs, const char *le) {
  const char *fe = fs;
  if (p->delim == ' ') {
    while (fe < le && is_blank(*fe))
      fe++;
    while (fe < le && !is_blank(*fe))
      fe++;
    return fe;
  }
  while (fe < le && *fe != p->delim)
    fe++;
  return fe;
}

/* the start of the next field after the field end fe (at a delimiter or a blank run) */
static const char *field_next(const parser *p, const char *fe, const char *le) {
  if (p->delim != ' ') return fe + 1;
  while (fe < le && is_blank(*fe))
    fe++;
  return fe;
}

static size_t count_fields(const parser *p, const char *ls, const char *le) {
  size_t nf = 0;
  if (p->delim != ' ') {
    for (const char *c = ls; c < le; c++)
      nf += *c == p->delim;
    return nf + 1;
  }
  for (const char *c = ls; c < le;) {
    while (c < le && is_blank(*c))
      c++;
    if (c == le) break;
    nf++;
    while (c < le && !is_blank(*c))
      c++;
  }
  return nf;
}

static int grow(parser *p) {
  size_t cap = p->cap ? p->cap + p->cap / 2 : (p->reserve > 1024 ? p->reserve : 1024);
  for (size_t j = 0; j < p->t->ncol; j++) {
    double *c = realloc(p->t->col[j], cap * sizeof *c);
    if (!c) return px_errorf(p->err, PX_ERUN, "%s: out of memory at %zu rows", p->name, p->t->n);
    p->t->col[j] = c;
  }
  p->cap = cap;
  return PX_OK;
}

/* the kept columns (time always; all when no keep flags) into the table, the others' names
 * into its dropped list; p->slot maps each field to its kept column or -1 */
static int keep_columns(parser *p) {
  cmp_table *t = p->t;
  size_t nk = 0, nd = 0;
  for (size_t j = 0; j < p->nf; j++) {
    int k = j == 0 || !p->keep || (j < p->nkeep && p->keep[j]);
    p->slot[j] = k ? (int)nk++ : -1;
    nd += !k;
  }
  t->name = calloc(nk, sizeof *t->name);
  t->col = calloc(nk, sizeof *t->col);
  t->dropped = nd ? calloc(nd, sizeof *t->dropped) : NULL;
  if (!t->name || !t->col || (nd && !t->dropped))
    return px_errorf(p->err, PX_ERUN, "%s: out of memory for %zu columns", p->name, p->nf);
  t->ncol = nk;
  for (size_t j = 0; j < p->nf; j++) {
    char *copy = strdup(p->names[j]);
    if (!copy) return px_errorf(p->err, PX_ERUN, "%s: out of memory", p->name);
    if (p->slot[j] >= 0)
      t->name[p->slot[j]] = copy;
    else
      t->dropped[t->ndropped++] = copy;
  }
  return PX_OK;
}

/* header: names separated by ',', blanks and one pair of double quotes stripped */
static int parse_header(parser *p, const char *ls, const char *le, size_t line) {
  char q[4 * EXCERPT + 8];
  if (p->delim == ' ') trim(&ls, &le);
  size_t nf = count_fields(p, ls, le);
  if (nf == 0) nf = 1;
  if (nf > CMP_MAX_COLS)
    return px_errorf(p->err, PX_EINPUT, "%s:%zu:1: header of %zu columns; accepted: at most %d",
                     p->name, line, nf, CMP_MAX_COLS);
  cmp_table hdr = {0}, *t = &hdr; /* every column's name; the table gets the kept ones */
  p->names = t->name = calloc(nf, sizeof *t->name);
  p->row = calloc(nf, sizeof *p->row);
  p->slot = calloc(nf, sizeof *p->slot);
  if (!t->name || !p->slot || !p->row)
    return px_errorf(p->err, PX_ERUN, "%s: out of memory for %zu columns", p->name, nf);
  p->nf = t->ncol = nf;
  const char *fs = ls;
  for (size_t j = 0; j < nf; j++) {
    const char *fe = field_end(p, fs, le);
    const char *s = fs, *e = fe;
    trim(&s, &e);
    size_t col = (size_t)(s - ls) + 1;
    if (j == 0 && is_decimal(s, e))
      return px_errorf(p->err, PX_EINPUT,
                       "%s:%zu:%zu: missing header: read the number '%s'; accepted: a first line "
                       "naming the columns, the first t, time or a name ending in _s",
                       p->name, line, col, excerpt(s, (size_t)(e - s), q));
    if (e - s >= 2 && *s == '"' && e[-1] == '"') s++, e--;
    size_t len = (size_t)(e - s);
    if (len == 0)
      return px_errorf(p->err, PX_EINPUT,
                       "%s:%zu:%zu: header column %zu has no name; accepted: "
                       "a non-empty name for every column",
                       p->name, line, col, j + 1);
    if (len >= CMP_NAME_MAX)
      return px_errorf(p->err, PX_EINPUT,
                       "%s:%zu:%zu: header name of %zu bytes '%s'; accepted: "
                       "at most %d",
                       p->name, line, col, len, excerpt(s, len, q), CMP_NAME_MAX - 1);
    for (const char *c = s; c < e; c++)
      if ((unsigned char)*c < 0x20 || *c == 0x7f || *c == '"')
        return px_errorf(p->err, PX_EINPUT,
                         "%s:%zu:%zu: header name '%s' has a control character "
                         "or quote; accepted: printable names",
                         p->name, line, (size_t)(c - ls) + 1, excerpt(s, len, q));
    t->name[j] = malloc(len + 1);
    if (!t->name[j]) return px_errorf(p->err, PX_ERUN, "%s: out of memory", p->name);
    memcpy(t->name[j], s, len);
    t->name[j][len] = 0;
    for (size_t i = 0; i < j; i++)
      if (strcmp(t->name[i], t->name[j]) == 0)
        return px_errorf(p->err, PX_EINPUT,
                         "%s:%zu:%zu: duplicate column name '%s' (also column "
                         "%zu); accepted: unique names",
                         p->name, line, col, t->name[j], i + 1);
    if (j == 0 && !is_time_name(t->name[0]))
      return px_errorf(p->err, PX_EINPUT,
                       "%s:%zu:%zu: first column '%s' is not time; accepted: "
                       "t, time (or a name starting with time) or a name ending in _s or _ms",
                       p->name, line, col, t->name[0]);
    fs = field_next(p, fe, le);
  }
  if (nf < 2)
    return px_errorf(p->err, PX_EINPUT,
                     "%s:%zu:1: header names only '%s'; accepted: time and "
                     "at least one more column",
                     p->name, line, t->name[0]);
  return keep_columns(p);
}

static int parse_row(parser *p, const char *ls, const char *le, size_t line) {
  char q[4 * EXCERPT + 8], num[NUM_MAX + 1];
  cmp_table *t = p->t;
  if (p->delim == ' ') trim(&ls, &le);
  const char *fs = ls;
  size_t j = 0;
  for (;;) {
    const char *fe = field_end(p, fs, le);
    if (j == p->nf)
      return px_errorf(p->err, PX_EINPUT,
                       "%s:%zu:%zu: more than the header's %zu fields; "
                       "accepted: exactly %zu fields per row",
                       p->name, line, (size_t)(fs - ls) + 1, p->nf, p->nf);
    const char *s = fs, *e = fe;
    trim(&s, &e);
    size_t col = (size_t)(s - ls) + 1, len = (size_t)(e - s);
    if (len == 0)
      return px_errorf(p->err, PX_EINPUT,
                       "%s:%zu:%zu: empty field for '%s'; accepted: a "
                       "decimal number",
                       p->name, line, col, p->names[j]);
    if (looks_nonfinite(s, e))
      return px_errorf(p->err, PX_EINPUT,
                       "%s:%zu:%zu: '%s' for '%s'; accepted: finite decimal "
                       "numbers (no NaN or Inf)",
                       p->name, line, col, excerpt(s, len, q), p->names[j]);
    if (len > NUM_MAX || !is_decimal(s, e))
      return px_errorf(p->err, PX_EINPUT,
                       "%s:%zu:%zu: '%s' for '%s' is not a number; accepted: "
                       "a decimal number like -1.5e-3 with nothing after it",
                       p->name, line, col, excerpt(s, len, q), p->names[j]);
    memcpy(num, s, len);
    num[len] = 0;
    errno = 0;
    double v = strtod(num, NULL);
    if (!isfinite(v))
      return px_errorf(p->err, PX_EINPUT,
                       "%s:%zu:%zu: '%s' for '%s' overflows a double; "
                       "accepted: finite numbers, |x| < 1.8e308",
                       p->name, line, col, excerpt(s, len, q), p->names[j]);
    p->row[j++] = v;
    if (fe == le) break;
    fs = field_next(p, fe, le);
  }
  if (j < p->nf)
    return px_errorf(p->err, PX_EINPUT,
                     "%s:%zu:%zu: %zu field(s); accepted: exactly the header's "
                     "%zu (%s ... %s)",
                     p->name, line, (size_t)(le - ls) + 1, j, p->nf, p->names[0],
                     p->names[p->nf - 1]);
  if (t->n > 0 && !(p->row[0] > t->col[0][t->n - 1]))
    return px_errorf(p->err, PX_EINPUT,
                     "%s:%zu:1: time %.17g s after %.17g s on the row "
                     "before; accepted: strictly increasing time",
                     p->name, line, p->row[0], t->col[0][t->n - 1]);
  if (t->n == p->cap && grow(p)) return PX_ERUN;
  for (j = 0; j < p->nf; j++)
    if (p->slot[j] >= 0) t->col[p->slot[j]][t->n] = p->row[j];
  t->n++;
  return PX_OK;
}

/* the line [*ls, *le) starting at pos (CR dropped); the position after it */
static size_t next_line(const char *data, size_t len, size_t pos, const char **ls,
                        const char **le) {
  *ls = data + pos;
  const char *nl = memchr(*ls, '\n', len - pos);
  *le = nl ? nl : data + len;
  size_t after = (size_t)(*le - data) + (nl ? 1 : 0);
  if (*le > *ls && (*le)[-1] == '\r') (*le)--;
  return after;
}

static int is_content(const char *ls, const char *le) {
  trim(&ls, &le);
  return ls < le && *ls != '#';
}

/* the first field of a line under p's delimiter, trimmed and unquoted */
static void first_field(const parser *p, const char *ls, const char *le, const char **s,
                        const char **e) {
  trim(&ls, &le);
  *s = ls;
  *e = field_end(p, ls, le);
  trim(s, e);
  if (*e - *s >= 2 && **s == '"' && (*e)[-1] == '"') (*s)++, (*e)--;
}

/* Finds the header: the first content line (after skip lines when skip >= 0) that, under one
 * of the delimiters, names time first in 2 or more fields and is followed by a row of as many
 * fields starting with a number. *hline 0: none found (the first content line is the header,
 * comma-separated, and the strict parser says what is wrong with it). */
static void detect(const char *data, size_t len, long skip, parser *p, size_t *hline) {
  static const char delims[] = {',', '\t', ';', ' '};
  size_t pos = 0, line = 0, first = 0;
  *hline = 0;
  p->delim = ',';
  while (pos < len && line < 1000) {
    const char *ls, *le, *ns, *ne;
    pos = next_line(data, len, pos, &ls, &le);
    line++;
    if ((skip >= 0 && line <= (size_t)skip) || !is_content(ls, le)) continue;
    if (!first) first = line;
    size_t np = pos;
    do
      np = next_line(data, len, np, &ns, &ne);
    while (np < len && !is_content(ns, ne));
    for (size_t d = 0; d < sizeof delims && is_content(ns, ne); d++) {
      parser q = *p;
      q.delim = delims[d];
      char name[CMP_NAME_MAX];
      const char *s, *e;
      size_t nf = count_fields(&q, ls, le);
      first_field(&q, ls, le, &s, &e);
      if (nf < 2 || e - s <= 0 || e - s >= CMP_NAME_MAX || is_decimal(s, e)) continue;
      memcpy(name, s, (size_t)(e - s));
      name[e - s] = 0;
      if (!is_time_name(name) || count_fields(&q, ns, ne) != nf) continue;
      first_field(&q, ns, ne, &s, &e);
      if (!is_decimal(s, e)) continue;
      p->delim = delims[d];
      *hline = line;
      return;
    }
    if (skip >= 0) break;
  }
  *hline = first;
}

/* ---------------------------------------------------------------- the line-by-line parser */

int cmp__csv_begin(cmp_csv_state *p, const char *name, const cmp_csv_options *opt, cmp_table *t,
                   px_err *err) {
  memset(p, 0, sizeof *p);
  if (!t) return px_errorf(err, PX_EINPUT, "cmp_parse_csv: no table");
  cmp_table_init(t);
  p->name = name ? name : "<memory>";
  snprintf(t->source, sizeof t->source, "%s", p->name);
  p->delim = ',';
  p->t = t;
  p->err = err;
  p->skip = opt ? opt->skip_rows : -1;
  p->tscale = opt && opt->time_scale != 0 ? opt->time_scale : 1.0;
  p->keep = opt ? opt->keep : NULL;
  p->nkeep = opt ? opt->nkeep : 0;
  if (!(p->tscale > 0) || !isfinite(p->tscale))
    return px_errorf(err, PX_EINPUT, "%s: time scale %g; accepted: a finite number > 0", p->name,
                     p->tscale);
  return PX_OK;
}

void cmp__csv_detect(cmp_csv_state *p, const char *data, size_t len) {
  if (len > 0) detect(data, len, p->skip, p, &p->hline);
}

int cmp__csv_line(cmp_csv_state *p, const char *ls, const char *le) {
  size_t line = ++p->line;
  if ((size_t)(le - ls) > CMP_LINE_MAX)
    return px_errorf(p->err, PX_EINPUT, "%s:%zu:1: line of %zu bytes; accepted: at most %d bytes",
                     p->name, line, (size_t)(le - ls), CMP_LINE_MAX);
  if (le > ls && le[-1] == '\r') le--;
  const char *s = ls, *e = le;
  trim(&s, &e);
  if (!p->header) {
    if (s == e || *s == '#' || (p->hline && line < p->hline) ||
        (p->skip >= 0 && line <= (size_t)p->skip))
      return PX_OK;
    int st = parse_header(p, ls, le, line);
    if (!st) p->header = 1, p->t->hdr_line = line;
    return st;
  }
  if (s == e) {
    if (!p->blank_line) p->blank_line = line;
    return PX_OK;
  }
  if (p->blank_line)
    return px_errorf(p->err, PX_EINPUT,
                     "%s:%zu:1: empty line inside the data (row follows on line "
                     "%zu); accepted: empty lines only at the end",
                     p->name, p->blank_line, line);
  return parse_row(p, ls, le, line);
}

int cmp__csv_end(cmp_csv_state *p, int st, size_t len) {
  const char *accept_rows = "accepted: a header line naming the columns, then at least 2 rows";
  cmp_table *t = p->t;
  if (st) goto cleanup;
  if (len == 0) {
    st = px_errorf(p->err, PX_EINPUT, "%s: empty file; %s", p->name, accept_rows);
  } else if (!p->header) {
    st = px_errorf(p->err, PX_EINPUT, "%s:%zu:1: no header, only comments or empty lines; %s",
                   p->name, p->line, accept_rows);
  } else if (!p->header_only && t->n < 2) {
    st = px_errorf(p->err, PX_EINPUT, "%s:%zu:1: %zu data row%s; accepted: at least 2 rows",
                   p->name, p->line, t->n, t->n == 1 ? "" : "s");
  }
  for (size_t i = 0; !st && p->tscale != 1.0 && i < t->n; i++)
    t->col[0][i] *= p->tscale;
  for (size_t j = 0; !st && p->cap > t->n + t->n / 8 + 16 && j < t->ncol; j++) {
    double *c = realloc(t->col[j], (t->n ? t->n : 1) * sizeof *c); /* give the slack back */
    if (c) t->col[j] = c;
  }
cleanup:
  for (size_t j = 0; p->names && j < p->nf; j++)
    free(p->names[j]);
  free(p->names);
  free(p->slot);
  free(p->row);
  p->names = NULL, p->slot = NULL, p->row = NULL;
  if (st && t) {
    char src[sizeof t->source];
    snprintf(src, sizeof src, "%s", p->name);
    cmp_table_free(t);
    snprintf(t->source, sizeof t->source, "%s", src);
  }
  return st;
}

int cmp_parse_csv(const char *data, size_t len, const char *name, cmp_table *t, px_err *err) {
  return cmp_parse_csv_opt(data, len, name, NULL, t, err);
}

int cmp_parse_csv_opt(const char *data, size_t len, const char *name, const cmp_csv_options *opt,
                      cmp_table *t, px_err *err) {
  cmp_csv_state p;
  int st = cmp__csv_begin(&p, name, opt, t, err);
  if (st) return t ? cmp__csv_end(&p, st, len) : st;
  if (!data) len = 0;
  cmp__csv_detect(&p, data, len);
  size_t pos = 0;
  while (!st && pos < len) {
    const char *ls = data + pos;
    const char *nl = memchr(ls, '\n', len - pos);
    const char *le = nl ? nl : data + len;
    pos = (size_t)(le - data) + (nl ? 1 : 0);
    st = cmp__csv_line(&p, ls, le);
  }
  return cmp__csv_end(&p, st, len);
}
