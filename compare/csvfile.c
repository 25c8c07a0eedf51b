/* Reading a CSV trace file: checked by stat first (a directory, a FIFO, a file over
 * CMP_FILE_MAX), the header found in its first CMP_HEAD_MAX bytes, then the rows streamed
 * line by line through a buffer of about two lines' maximum (never the whole file in memory),
 * into columns sized from the file size's estimate of the rows. */
#include "compare_internal.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define CHUNK (1u << 20) /* bytes read at a time */

/* stat's refusals and the open file, or PX_EINPUT */
static int open_trace(const char *path, struct stat *sb, FILE **f, px_err *err) {
  *f = NULL;
  if (!path || !*path)
    return px_errorf(err, PX_EINPUT, "cmp_read_csv: an empty path; accepted: a CSV file's path");
  if (stat(path, sb) != 0)
    return px_errorf(err, PX_EINPUT, "%s: cannot open: %s; accepted: a readable CSV file", path,
                     strerror(errno));
  if (S_ISDIR(sb->st_mode))
    return px_errorf(err, PX_EINPUT, "%s: is a directory; accepted: a CSV file", path);
  if (!S_ISREG(sb->st_mode)) /* a FIFO with no writer would block open() for ever */
    return px_errorf(err, PX_EINPUT,
                     "%s: is not a regular file (a FIFO, socket or device); accepted: a CSV file",
                     path);
  if ((unsigned long long)sb->st_size > CMP_FILE_MAX)
    return px_errorf(err, PX_EINPUT, "%s: %lld bytes; accepted: at most %llu bytes (%llu MiB)",
                     path, (long long)sb->st_size, CMP_FILE_MAX, CMP_FILE_MAX >> 20);
  if (!(*f = fopen(path, "rb")))
    return px_errorf(err, PX_EINPUT, "%s: cannot open: %s; accepted: a readable CSV file", path,
                     strerror(errno));
  return PX_OK;
}

/* the first CMP_HEAD_MAX bytes (fewer for a smaller file) into *buf, *len; then rewound */
static int read_head(FILE *f, const char *path, char **buf, size_t *len, px_err *err) {
  *len = 0;
  if (!(*buf = malloc(CMP_HEAD_MAX)))
    return px_errorf(err, PX_ERUN, "%s: out of memory reading its header", path);
  *len = fread(*buf, 1, CMP_HEAD_MAX, f);
  if (ferror(f))
    return px_errorf(err, PX_EINPUT, "%s: read error: %s; accepted: a readable CSV file", path,
                     strerror(errno));
  rewind(f);
  return PX_OK;
}

#define HEAD_ROWS 1000 /* rows of the head that the estimate averages */

/* the head's lines fed to p until the header and up to HEAD_ROWS rows are read; the last, maybe
 * partial, line of a head shorter than the file is not fed. *est: the rows the file would hold,
 * (its size - the first row's offset) over the mean bytes of those rows (0: no row) */
static int feed_head(cmp_csv_state *p, const char *buf, size_t len, int whole, double size,
                     double *est) {
  size_t pos = 0, row_at = 0, rows = 0, bytes = 0;
  int st = PX_OK;
  *est = 0;
  while (!st && pos < len && rows < HEAD_ROWS) {
    const char *ls = buf + pos, *nl = memchr(ls, '\n', len - pos);
    if (!nl && !whole) break;
    const char *le = nl ? nl : buf + len;
    size_t at = pos, n0 = p->t->n;
    pos = (size_t)(le - buf) + (nl ? 1 : 0);
    st = cmp__csv_line(p, ls, le);
    if (!st && p->t->n > n0) {
      if (!rows++) row_at = at;
      bytes += pos - at;
    }
  }
  if (rows) *est = (size - (double)row_at) / ((double)bytes / (double)rows);
  return st;
}

int cmp_read_csv_head(const char *path, const cmp_csv_options *opt, cmp_table *t, double *est_rows,
                      px_err *err) {
  struct stat sb;
  FILE *f = NULL;
  char *buf = NULL;
  size_t len = 0;
  cmp_csv_state p;
  *est_rows = 0;
  int st = cmp__csv_begin(&p, path, opt, t, err);
  if (st) return t ? cmp__csv_end(&p, st, 1) : st;
  p.keep = NULL; /* every name */
  p.header_only = 1;
  if ((st = open_trace(path, &sb, &f, err))) goto cleanup;
  if ((st = read_head(f, path, &buf, &len, err))) goto cleanup;
  int whole = (off_t)len >= sb.st_size;
  cmp__csv_detect(&p, buf, len);
  st = feed_head(&p, buf, len, whole, (double)sb.st_size, est_rows);
  p.t->n = 0; /* the head's rows were parsed to be checked, never kept */
  if (!st && !p.header && !whole)
    st = px_errorf(err, PX_EINPUT,
                   "%s:%zu:1: no header in its first %u bytes, only comments, empty or skipped "
                   "lines (%zu); accepted: a header line naming the columns near the top",
                   path, p.line + 1, CMP_HEAD_MAX, p.line);
cleanup:
  if (f) fclose(f);
  free(buf);
  st = cmp__csv_end(&p, st, st ? 1 : len);
  for (size_t j = 0; !st && t->col && j < t->ncol; j++)
    free(t->col[j]), t->col[j] = NULL;
  return st;
}

/* the rows streamed from f into p, through a buffer of CMP_LINE_MAX + CHUNK bytes */
static int stream(cmp_csv_state *p, FILE *f, const char *path, size_t *total, px_err *err) {
  size_t cap = (size_t)CMP_LINE_MAX + CHUNK + 2, len = 0, pos = 0;
  char *buf = malloc(cap);
  int st = PX_OK, eof = 0;
  *total = 0;
  if (!buf) return px_errorf(err, PX_ERUN, "%s: out of memory for its read buffer", path);
  while (!st) {
    char *nl = memchr(buf + pos, '\n', len - pos);
    if (nl) {
      st = cmp__csv_line(p, buf + pos, nl);
      pos = (size_t)(nl - buf) + 1;
      continue;
    }
    if (eof || len - pos > (size_t)CMP_LINE_MAX) { /* the last line, or one too long */
      if (len > pos) st = cmp__csv_line(p, buf + pos, buf + len);
      break;
    }
    memmove(buf, buf + pos, len - pos);
    len -= pos, pos = 0;
    size_t got = fread(buf + len, 1, cap - len, f);
    len += got, *total += got;
    if (ferror(f))
      st = px_errorf(err, PX_EINPUT, "%s: read error: %s; accepted: a readable CSV file", path,
                     strerror(errno));
    else if (*total > CMP_FILE_MAX)
      st = px_errorf(err, PX_EINPUT, "%s: more than %llu bytes; accepted: at most %llu MiB", path,
                     CMP_FILE_MAX, CMP_FILE_MAX >> 20);
    eof = got == 0;
  }
  free(buf);
  return st;
}

int cmp_read_csv(const char *path, cmp_table *t, px_err *err) {
  return cmp_read_csv_opt(path, NULL, t, err);
}

int cmp_read_csv_opt(const char *path, const cmp_csv_options *opt, cmp_table *t, px_err *err) {
  if (!t) return px_errorf(err, PX_EINPUT, "cmp_read_csv: no table");
  struct stat sb;
  FILE *f = NULL;
  char *head = NULL;
  size_t len = 0, total = 0;
  cmp_csv_state p;
  int st = cmp__csv_begin(&p, path, opt, t, err);
  if (st) return cmp__csv_end(&p, st, 1);
  if ((st = open_trace(path, &sb, &f, err))) goto cleanup;
  if ((st = read_head(f, path, &head, &len, err))) goto cleanup;
  cmp__csv_detect(&p, head, len);
  { /* the rows to reserve: the head's estimate plus 1/16 */
    cmp_csv_state q = p;
    cmp_table scratch;
    double est = 0;
    q.t = &scratch, q.header_only = 1, q.keep = NULL;
    cmp_table_init(&scratch);
    px_err ignore;
    q.err = &ignore;
    if (!feed_head(&q, head, len, (off_t)len >= sb.st_size, (double)sb.st_size, &est) && est > 0 &&
        est < 1e9)
      p.reserve = (size_t)(est * 1.0625) + 16;
    cmp__csv_end(&q, 1, 1);
    cmp_table_free(&scratch);
  }
  free(head), head = NULL;
  st = stream(&p, f, path, &total, err);
cleanup:
  if (f) fclose(f);
  free(head);
  return cmp__csv_end(&p, st, st ? 1 : total);
}
