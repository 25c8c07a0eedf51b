/* A streaming, pretty-printed JSON writer (RFC 8259). Deterministic: the bytes depend only
 * on the calls. Numbers are the shortest decimal that reads back to the same double
 * (report_fmt_shortest); non-finite values, which JSON cannot hold, are written as null and
 * counted. */
#include "report.h"
#include "report_internal.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <string.h>

static void misuse(report_json *j, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void misuse(report_json *j, const char *fmt, ...) {
  if (j->misuse[0]) return; /* keep the first */
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(j->misuse, sizeof j->misuse, fmt, ap);
  va_end(ap);
}

static void indent(report_json *j) {
  fputc('\n', j->f);
  for (int i = 0; i < j->depth; i++)
    fputs("  ", j->f);
}

/* Everything that comes before a value: a separator and indentation inside arrays, nothing
 * after a key. Returns 0 when a value is not allowed here. */
static int before_value(report_json *j) {
  if (j->done) {
    misuse(j, "value after the end of the document");
    return 0;
  }
  if (j->depth == 0) return 1;
  if (j->kind[j->depth - 1] == 'o') {
    if (!j->want_value) {
      misuse(j, "value without a key inside an object");
      return 0;
    }
    j->want_value = 0;
    return 1;
  }
  if (j->count[j->depth - 1]++) fputc(',', j->f);
  indent(j);
  return 1;
}

static void after_value(report_json *j) {
  if (j->depth == 0) j->done = 1;
}

void report_json_init(report_json *j, FILE *f) {
  memset(j, 0, sizeof *j);
  j->f = f;
}

static void begin(report_json *j, char kind) {
  if (!before_value(j)) return;
  if (j->depth >= REPORT_JSON_MAX_DEPTH) {
    misuse(j, "nesting deeper than %d", REPORT_JSON_MAX_DEPTH);
    return;
  }
  fputc(kind == 'o' ? '{' : '[', j->f);
  j->kind[j->depth] = kind;
  j->count[j->depth] = 0;
  j->depth++;
}

static void end(report_json *j, char kind) {
  if (j->depth == 0 || j->kind[j->depth - 1] != kind || j->want_value) {
    misuse(j, "unbalanced end of %s", kind == 'o' ? "object" : "array");
    return;
  }
  int n = j->count[--j->depth];
  if (n) indent(j);
  fputc(kind == 'o' ? '}' : ']', j->f);
  after_value(j);
}

void report_json_begin_object(report_json *j) {
  begin(j, 'o');
}
void report_json_end_object(report_json *j) {
  end(j, 'o');
}
void report_json_begin_array(report_json *j) {
  begin(j, 'a');
}
void report_json_end_array(report_json *j) {
  end(j, 'a');
}

static void put_string(FILE *f, const char *s) {
  static const char hex[] = "0123456789abcdef";
  const unsigned char *p = (const unsigned char *)s;
  fputc('"', f);
  while (*p) {
    unsigned c = *p, cp;
    if (c == '"' || c == '\\') {
      fputc('\\', f), fputc((int)c, f), p++;
    } else if (c < 0x20) {
      switch (c) {
      case '\b':
        fputs("\\b", f);
        break;
      case '\f':
        fputs("\\f", f);
        break;
      case '\n':
        fputs("\\n", f);
        break;
      case '\r':
        fputs("\\r", f);
        break;
      case '\t':
        fputs("\\t", f);
        break;
      default:
        fprintf(f, "\\u00%c%c", hex[c >> 4], hex[c & 15]);
      }
      p++;
    } else if (c < 0x80) {
      fputc((int)c, f), p++;
    } else {
      int n = report_utf8_len(p, &cp);
      if (n == 0) {
        fputs("\\ufffd", f); /* one replacement per invalid byte */
        p++;
      } else {
        fwrite(p, 1, (size_t)n, f);
        p += n;
      }
    }
  }
  fputc('"', f);
}

void report_json_key(report_json *j, const char *key) {
  if (j->depth == 0 || j->kind[j->depth - 1] != 'o' || j->want_value) {
    misuse(j, "key \"%.60s\" outside an object or after another key", key ? key : "(null)");
    return;
  }
  if (!key) {
    misuse(j, "NULL key");
    return;
  }
  if (j->count[j->depth - 1]++) fputc(',', j->f);
  indent(j);
  put_string(j->f, key);
  fputs(": ", j->f);
  j->want_value = 1;
}

void report_json_string(report_json *j, const char *s) {
  if (!before_value(j)) return;
  if (s)
    put_string(j->f, s);
  else
    fputs("null", j->f);
  after_value(j);
}

void report_json_number(report_json *j, double v) {
  if (!before_value(j)) return;
  if (isfinite(v)) {
    char buf[40];
    /* "-0" would read back as the integer 0 in most parsers: keep the sign */
    if (v == 0 && signbit(v))
      snprintf(buf, sizeof buf, "-0.0");
    else
      report_fmt_shortest(buf, v); /* 0.35, not 0.34999999999999998; reads back exactly */
    fputs(buf, j->f);
  } else {
    fputs("null", j->f);
    j->nonfinite++;
  }
  after_value(j);
}

void report_json_int(report_json *j, long long v) {
  if (!before_value(j)) return;
  fprintf(j->f, "%lld", v);
  after_value(j);
}

void report_json_bool(report_json *j, int b) {
  if (!before_value(j)) return;
  fputs(b ? "true" : "false", j->f);
  after_value(j);
}

void report_json_null(report_json *j) {
  if (!before_value(j)) return;
  fputs("null", j->f);
  after_value(j);
}

void report_json_kv_string(report_json *j, const char *key, const char *s) {
  report_json_key(j, key);
  report_json_string(j, s);
}

void report_json_kv_number(report_json *j, const char *key, double v) {
  report_json_key(j, key);
  report_json_number(j, v);
  if (!isfinite(v) && key) {
    char k2[256];
    snprintf(k2, sizeof k2, "%s_nonfinite", key);
    report_json_key(j, k2);
    report_json_string(j, isnan(v) ? "nan" : v > 0 ? "inf" : "-inf");
  }
}

void report_json_kv_int(report_json *j, const char *key, long long v) {
  report_json_key(j, key);
  report_json_int(j, v);
}

void report_json_kv_bool(report_json *j, const char *key, int b) {
  report_json_key(j, key);
  report_json_bool(j, b);
}

int report_json_finish(report_json *j, px_err *err) {
  if (!j || !j->f) return px_errorf(err, PX_EINPUT, "report_json_finish: no stream");
  if (j->misuse[0]) return px_errorf(err, PX_EINPUT, "JSON writer misuse: %s", j->misuse);
  if (!j->done)
    return px_errorf(err, PX_EINPUT, "JSON document unfinished: %d container(s) still open",
                     j->depth);
  fputc('\n', j->f);
  if (fflush(j->f) != 0 || ferror(j->f))
    return px_errorf(err, PX_ERUN, "JSON write failed: %s", px_write_strerror(errno));
  return PX_OK;
}
