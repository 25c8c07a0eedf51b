/* The strict INI tokenizer: one pass over a memory buffer, every rejection with its line.
 *
 *   file    = { line } ;  line = blank | comment | "[" name "]" [comment] | key "=" value
 *   comment = ("#" | ";") ... on its own line; after a value, " #" or " ;" (blank before it)
 *
 * It is ours rather than libinih because Debian's inih reports no line numbers, stops at 200
 * characters per line and reads indented lines as continuations of the previous value.
 */
#include "ini_internal.h"

#include <string.h>

static int is_blank(char ch) {
  return ch == ' ' || ch == '\t';
}

/* Trims [*b, *e) of blanks on both sides. */
static void trim(const char **b, const char **e) {
  while (*b < *e && is_blank(**b))
    (*b)++;
  while (*e > *b && is_blank((*e)[-1]))
    (*e)--;
}

int cfg_ini_parse(const char *name, const char *data, size_t len, const cfg_ini_handler *h,
                  int *npairs, px_err *err) {
  if (!name) name = "(config)";
  if (npairs) *npairs = 0;
  if (!data && len) return px_errorf(err, PX_EINPUT, "%s: no data", name);
  size_t pos = 0;
  /* a UTF-8 byte order mark is harmless: skip it */
  if (len >= 3 && memcmp(data, "\xEF\xBB\xBF", 3) == 0) pos = 3;
  char key[CFG_INI_MAX_NAME + 1];
  char value[CFG_INI_MAX_LINE + 1];
  int line = 0;
  while (pos < len) {
    line++;
    size_t start = pos, end = pos;
    while (end < len && data[end] != '\n')
      end++;
    pos = end < len ? end + 1 : end;
    size_t n = end - start;
    if (n > 0 && data[start + n - 1] == '\r') n--;
    if (n > CFG_INI_MAX_LINE)
      return px_errorf(err, PX_EINPUT,
                       "%s:%d: line is %zu bytes long; accepted: lines of at most %d bytes", name,
                       line, n, CFG_INI_MAX_LINE);
    for (size_t i = 0; i < n; i++) {
      unsigned char ch = (unsigned char)data[start + i];
      if (ch == 0)
        return px_errorf(err, PX_EINPUT,
                         "%s:%d:%zu: NUL byte, this looks like a binary file; accepted: a text "
                         "INI file",
                         name, line, i + 1);
      if ((ch < 0x20 && ch != '\t') || ch == 0x7f)
        return px_errorf(err, PX_EINPUT,
                         "%s:%d:%zu: control byte 0x%02x; accepted: printable text, tabs and "
                         "line ends",
                         name, line, i + 1, ch);
    }
    const char *b = data + start, *e = data + start + n;
    trim(&b, &e);
    if (b == e || *b == '#' || *b == ';') continue;
    int col = (int)(b - (data + start)) + 1;

    if (*b == '[') {
      const char *close = memchr(b, ']', (size_t)(e - b));
      if (!close)
        return px_errorf(err, PX_EINPUT,
                         "%s:%d:%d: section header without ']'; accepted: [section]", name, line,
                         col);
      const char *rest = close + 1;
      while (rest < e && is_blank(*rest))
        rest++;
      if (rest < e && *rest != '#' && *rest != ';')
        return px_errorf(err, PX_EINPUT,
                         "%s:%d:%d: text after the section header; accepted: [section], "
                         "optionally followed by a # or ; comment",
                         name, line, (int)(rest - (data + start)) + 1);
      const char *nb = b + 1, *ne = close;
      trim(&nb, &ne);
      if (nb == ne)
        return px_errorf(err, PX_EINPUT, "%s:%d:%d: empty section name; accepted: [section]", name,
                         line, col);
      if ((size_t)(ne - nb) > CFG_INI_MAX_NAME)
        return px_errorf(err, PX_EINPUT,
                         "%s:%d:%d: section name is %zu bytes long; accepted: at most %d", name,
                         line, col, (size_t)(ne - nb), CFG_INI_MAX_NAME);
      memcpy(key, nb, (size_t)(ne - nb));
      key[ne - nb] = '\0';
      if (h && h->section) {
        int rc = h->section(h->user, key, line, col, err);
        if (rc) return rc;
      }
      continue;
    }

    const char *eq = memchr(b, '=', (size_t)(e - b));
    if (!eq)
      return px_errorf(err, PX_EINPUT,
                       "%s:%d:%d: line has no '='; accepted: key = value, [section], a # or ; "
                       "comment, or a blank line",
                       name, line, col);
    const char *kb = b, *ke = eq;
    trim(&kb, &ke);
    if (kb == ke)
      return px_errorf(err, PX_EINPUT, "%s:%d:%d: empty key before '='; accepted: key = value",
                       name, line, col);
    if ((size_t)(ke - kb) > CFG_INI_MAX_NAME)
      return px_errorf(err, PX_EINPUT, "%s:%d:%d: key is %zu bytes long; accepted: at most %d",
                       name, line, col, (size_t)(ke - kb), CFG_INI_MAX_NAME);
    memcpy(key, kb, (size_t)(ke - kb));
    key[ke - kb] = '\0';
    /* value: up to a comment that follows a blank */
    const char *vb = eq + 1, *ve = e;
    for (const char *p = vb; p < e; p++) {
      if ((*p == '#' || *p == ';') && p > vb && is_blank(p[-1])) {
        ve = p;
        break;
      }
    }
    trim(&vb, &ve);
    memcpy(value, vb, (size_t)(ve - vb));
    value[ve - vb] = '\0';
    if (npairs) (*npairs)++;
    if (h && h->pair) {
      int rc = h->pair(h->user, key, value, line, err);
      if (rc) return rc;
    }
  }
  return PX_OK;
}
