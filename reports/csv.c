/* CSV traces: the 13 columns of trace_columns (trace.h), one row per output sample, numbers
 * in %.17g (formatted by report_fmt_g17, fmt_double.c) so that a reader gets the exact doubles
 * back. Whole traces and streamed rows both
 * go through px_out, so a failed run never leaves half a file under the final name. */
#include "report.h"

#include <errno.h>
#include <math.h>
#include <string.h>

/* ---------------------------------------------------------------- rows */

/* the header: trace_columns, or the vehicle's own names (trace_column_name: the element's
 * column is strut_torque_Nm for a hydro-gas strut) when v is given */
static _Thread_local const cfg_vehicle
    *g_header_vehicle; /* set for one write by the _for functions */

static int put_header(FILE *f) {
  for (int j = 0; j < TR_NCOL; j++) {
    char name[64];
    const char *h = trace_columns[j];
    if (g_header_vehicle && trace_column_name(g_header_vehicle, j, name, sizeof name) == PX_OK)
      h = name;
    if (fputs(h, f) < 0 || fputc(j + 1 < TR_NCOL ? ',' : '\n', f) == EOF) return -1;
  }
  return 0;
}

/* %.17g (report_fmt_g17, the same bytes without printf), except that every NaN is spelled
 * "nan" (glibc prints "-nan" for a negative one); one fwrite per row. */
static int put_row(FILE *f, const double row[TR_NCOL]) {
  char line[TR_NCOL * 32];
  size_t n = 0;
  for (int j = 0; j < TR_NCOL; j++) {
    if (isnan(row[j])) {
      memcpy(line + n, "nan", 3);
      n += 3;
    } else {
      n += (size_t)report_fmt_g17(line + n, row[j]);
    }
    line[n++] = j + 1 < TR_NCOL ? ',' : '\n';
  }
  return fwrite(line, 1, n, f) == n ? 0 : -1;
}

/* px_out's own message may name the temporary only; make sure the final path is there. */
static int commit_error(const char *path, const px_err *inner, px_err *err) {
  if (strstr(inner->msg, path)) return px_errorf(err, PX_ERUN, "%s", inner->msg);
  return px_errorf(err, PX_ERUN, "%s: %s", path, inner->msg);
}

int report_write_trace_csv(const char *path, const trace *tr, px_err *err) {
  if (!path || !tr) return px_errorf(err, PX_EINPUT, "report_write_trace_csv: NULL path or trace");
  px_out out;
  px_err e = {0, ""};
  if (px_out_open(&out, path, &e) != PX_OK) return commit_error(path, &e, err);
  int status = PX_OK;
  if (put_header(out.f) < 0) goto write_failed;
  for (size_t i = 0; i < tr->n; i++) {
    double row[TR_NCOL];
    for (int j = 0; j < TR_NCOL; j++)
      row[j] = tr->col[j][i];
    if (put_row(out.f, row) < 0) goto write_failed;
  }
  if (px_out_commit(&out, &e) != PX_OK) status = commit_error(path, &e, err);
  return status;

write_failed:
  status = px_errorf(err, PX_ERUN, "%s: write failed: %s", path, px_write_strerror(errno));
  px_out_abort(&out);
  return status;
}

/* ---------------------------------------------------------------- streaming sink */

static int sink_row(void *user, const double row[TR_NCOL]) {
  report_csv_sink *s = user;
  if (s->err.code != PX_OK) return s->err.code;
  if (put_row(s->f, row) < 0)
    return px_errorf(&s->err, PX_ERUN, "%s: write failed after %zu rows: %s", s->name, s->rows,
                     px_write_strerror(errno));
  s->rows++;
  return PX_OK;
}

static int sink_start(report_csv_sink *s, trace_sink *sink, px_err *err) {
  if (put_header(s->f) < 0)
    px_errorf(&s->err, PX_ERUN, "%s: write failed: %s", s->name, px_write_strerror(errno));
  if (sink) {
    sink->fn = sink_row;
    sink->user = s;
  }
  if (s->err.code != PX_OK) {
    int status = px_errorf(err, s->err.code, "%s", s->err.msg);
    if (s->own) px_out_abort(&s->out);
    s->f = NULL;
    return status;
  }
  return PX_OK;
}

int report_csv_sink_open(report_csv_sink *s, const char *path, trace_sink *sink, px_err *err) {
  if (!s || !path) return px_errorf(err, PX_EINPUT, "report_csv_sink_open: NULL sink or path");
  memset(s, 0, sizeof *s);
  snprintf(s->name, sizeof s->name, "%s", path);
  px_err e = {0, ""};
  if (px_out_open(&s->out, path, &e) != PX_OK) return commit_error(path, &e, err);
  s->f = s->out.f;
  s->own = 1;
  return sink_start(s, sink, err);
}

int report_csv_sink_stream(report_csv_sink *s, FILE *f, const char *name, trace_sink *sink,
                           px_err *err) {
  if (!s || !f) return px_errorf(err, PX_EINPUT, "report_csv_sink_stream: NULL sink or stream");
  memset(s, 0, sizeof *s);
  snprintf(s->name, sizeof s->name, "%s", name ? name : "(stream)");
  s->f = f;
  return sink_start(s, sink, err);
}

int report_csv_sink_close(report_csv_sink *s, int commit, px_err *err) {
  if (!s || !s->f) return px_errorf(err, PX_EINPUT, "report_csv_sink_close: sink not open");
  int status = PX_OK;
  if (!commit || s->err.code != PX_OK) {
    if (s->own) px_out_abort(&s->out);
    if (s->err.code != PX_OK) status = px_errorf(err, s->err.code, "%s", s->err.msg);
  } else if (s->own) {
    px_err e = {0, ""};
    if (px_out_commit(&s->out, &e) != PX_OK) status = commit_error(s->name, &e, err);
  } else if (fflush(s->f) != 0 || ferror(s->f)) {
    status = px_errorf(err, PX_ERUN, "%s: write failed after %zu rows: %s", s->name, s->rows,
                       px_write_strerror(errno));
  }
  s->f = NULL;
  return status;
}

/* ---------------------------------------------------------------- the vehicle's names */

int report_write_trace_csv_for(const char *path, const trace *tr, const cfg_vehicle *v,
                               px_err *err) {
  g_header_vehicle = v;
  int rc = report_write_trace_csv(path, tr, err);
  g_header_vehicle = NULL;
  return rc;
}

int report_csv_sink_open_for(report_csv_sink *s, const char *path, const cfg_vehicle *v,
                             trace_sink *sink, px_err *err) {
  g_header_vehicle = v;
  int rc = report_csv_sink_open(s, path, sink, err);
  g_header_vehicle = NULL;
  return rc;
}

int report_csv_sink_stream_for(report_csv_sink *s, FILE *f, const char *name, const cfg_vehicle *v,
                               trace_sink *sink, px_err *err) {
  g_header_vehicle = v;
  int rc = report_csv_sink_stream(s, f, name, sink, err);
  g_header_vehicle = NULL;
  return rc;
}
