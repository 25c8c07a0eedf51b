/* CSV traces: the exact header, doubles read back bit for bit, atomic files (nothing under the
 * final name before commit, nothing at all after a failure), and write errors (full disk,
 * file-size limit) reported as PX_ERUN with the path and the system's reason. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <errno.h>
#include <float.h>
#include <glob.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "helpers.h"
#include "report.h"

static const double special[] = {0.1,       -0.0,    1e-310,  DBL_MAX, NAN,
                                 -INFINITY, 1.0 / 3, -2.5e-7, 1e22,    42};
#define NSPECIAL (sizeof special / sizeof special[0])

static void fill(trace *tr, size_t rows) {
  trace_init(tr);
  for (size_t i = 0; i < rows; i++) {
    double row[TR_NCOL];
    for (int j = 0; j < TR_NCOL; j++)
      row[j] = j == 0 ? (double)i * 1e-3 : special[(i + (size_t)j) % NSPECIAL] * (1 + (double)j);
    assert_int_equal(trace_append(tr, row), PX_OK);
  }
}

static int same_double(double a, double b) {
  if (isnan(a)) return isnan(b);
  return a == b && signbit(a) == signbit(b);
}

static void test_roundtrip(void **state) {
  (void)state;
  char dir[4096], path[4200];
  assert_int_equal(th_tmpdir(dir), 0);
  snprintf(path, sizeof path, "%s/trace.csv", dir);
  trace tr;
  fill(&tr, 50);
  px_err e = {0, ""};
  assert_int_equal(report_write_trace_csv(path, &tr, &e), PX_OK);
  assert_int_equal(th_count_entries(dir), 1); /* no temporary left */

  char *text = th_slurp(path, NULL);
  assert_non_null(text);
  char header[1024] = "";
  for (int j = 0; j < TR_NCOL; j++) {
    strcat(header, trace_columns[j]);
    strcat(header, j + 1 < TR_NCOL ? "," : "\n");
  }
  assert_true(strncmp(text, header, strlen(header)) == 0);
  assert_non_null(strstr(text, "theta_ddot_rad_s2")); /* units in the header */
  char *p = text + strlen(header);
  for (size_t i = 0; i < tr.n; i++) {
    for (int j = 0; j < TR_NCOL; j++) {
      char *end;
      double v = strtod(p, &end);
      assert_true(end > p);
      assert_true(same_double(v, tr.col[j][i]));
      assert_int_equal(*end, j + 1 < TR_NCOL ? ',' : '\n');
      p = end + 1;
    }
  }
  assert_int_equal(*p, '\0');
  free(text);
  trace_free(&tr);
  th_rmtree(dir);
}

static int dev_full_leftovers(void) {
  glob_t g;
  int n = glob("/dev/full.tmp.*", 0, NULL, &g) == 0 ? (int)g.gl_pathc : 0;
  globfree(&g);
  return n;
}

static void test_dev_full(void **state) {
  (void)state;
  if (access("/dev/full", W_OK) != 0) skip();
  trace tr;
  fill(&tr, 200);
  px_err e = {0, ""};
  assert_int_equal(report_write_trace_csv("/dev/full", &tr, &e), PX_ERUN);
  assert_non_null(strstr(e.msg, "/dev/full"));
  assert_non_null(strstr(e.msg, strerror(ENOSPC)));
  assert_int_equal(dev_full_leftovers(), 0);

  /* streaming to a FILE*: the sink stops the run, close reports it */
  FILE *f = fopen("/dev/full", "w");
  assert_non_null(f);
  report_csv_sink s;
  trace_sink sink;
  assert_int_equal(report_csv_sink_stream(&s, f, "/dev/full", &sink, &e), PX_OK);
  int rc = PX_OK;
  size_t i;
  for (i = 0; i < tr.n && rc == PX_OK; i++) {
    double row[TR_NCOL];
    for (int j = 0; j < TR_NCOL; j++)
      row[j] = tr.col[j][i];
    rc = sink.fn(sink.user, row);
  }
  assert_int_equal(rc, PX_ERUN);
  assert_true(i < tr.n); /* stopped early, not at the end */
  assert_int_equal(report_csv_sink_close(&s, 1, &e), PX_ERUN);
  assert_non_null(strstr(e.msg, "/dev/full"));
  assert_non_null(strstr(e.msg, strerror(ENOSPC)));
  fclose(f);

  /* the sink on the path */
  assert_int_equal(report_csv_sink_open(&s, "/dev/full", &sink, &e), PX_OK);
  for (i = 0; i < tr.n; i++) {
    double row[TR_NCOL];
    for (int j = 0; j < TR_NCOL; j++)
      row[j] = tr.col[j][i];
    if (sink.fn(sink.user, row) != PX_OK) break;
  }
  assert_int_equal(report_csv_sink_close(&s, 1, &e), PX_ERUN);
  assert_non_null(strstr(e.msg, "/dev/full"));
  assert_int_equal(dev_full_leftovers(), 0);
  trace_free(&tr);
}

/* A regular file that hits RLIMIT_FSIZE (EFBIG), in a child so the limit stays there.
 * Exit status: 0 when every check held, else the number of the failed check. */
static int child_fsize(const char *dir, int streaming) {
  struct rlimit rl = {64 * 1024, 64 * 1024};
  signal(SIGXFSZ, SIG_IGN);
  if (setrlimit(RLIMIT_FSIZE, &rl) != 0) return 10;
  char path[4200];
  snprintf(path, sizeof path, "%s/big.csv", dir);
  trace tr;
  trace_init(&tr);
  for (size_t i = 0; i < 5000; i++) {
    double row[TR_NCOL];
    for (int j = 0; j < TR_NCOL; j++)
      row[j] = 1.0 / 3 + (double)i + j;
    if (trace_append(&tr, row) != PX_OK) return 11;
  }
  px_err e = {0, ""};
  int rc;
  if (!streaming) {
    rc = report_write_trace_csv(path, &tr, &e);
  } else {
    report_csv_sink s;
    trace_sink sink;
    if (report_csv_sink_open(&s, path, &sink, &e) != PX_OK) return 12;
    for (size_t i = 0; i < tr.n; i++) {
      double row[TR_NCOL];
      for (int j = 0; j < TR_NCOL; j++)
        row[j] = tr.col[j][i];
      if (sink.fn(sink.user, row) != PX_OK) break;
      if (i == 10 && access(path, F_OK) == 0) return 13; /* visible before commit */
    }
    rc = report_csv_sink_close(&s, 1, &e);
  }
  trace_free(&tr);
  if (rc != PX_ERUN) return 1;
  if (!strstr(e.msg, path)) return 2;
  if (!strstr(e.msg, strerror(EFBIG))) return 3;
  return 0;
}

static void fsize_case(int streaming) {
  char dir[4096];
  assert_int_equal(th_tmpdir(dir), 0);
  fflush(NULL);
  pid_t pid = fork();
  assert_true(pid >= 0);
  if (pid == 0) _exit(child_fsize(dir, streaming));
  int st = 0;
  assert_int_equal(waitpid(pid, &st, 0), pid);
  assert_true(WIFEXITED(st));
  if (WEXITSTATUS(st)) print_error("child check %d failed\n", WEXITSTATUS(st));
  assert_int_equal(WEXITSTATUS(st), 0);
  assert_int_equal(th_count_entries(dir), 0); /* neither the file nor its temporary */
  th_rmtree(dir);
}

static void test_file_too_large(void **state) {
  (void)state;
  fsize_case(0);
}

static void test_file_too_large_streaming(void **state) {
  (void)state;
  fsize_case(1);
}

/* streaming and whole-trace writing give the same bytes; abort leaves nothing */
static void test_sink_commit_abort(void **state) {
  (void)state;
  char dir[4096], a[4200], b[4200];
  assert_int_equal(th_tmpdir(dir), 0);
  snprintf(a, sizeof a, "%s/whole.csv", dir);
  snprintf(b, sizeof b, "%s/stream.csv", dir);
  trace tr;
  fill(&tr, 300);
  px_err e = {0, ""};
  assert_int_equal(report_write_trace_csv(a, &tr, &e), PX_OK);
  report_csv_sink s;
  trace_sink sink;
  for (int pass = 0; pass < 2; pass++) {
    assert_int_equal(report_csv_sink_open(&s, b, &sink, &e), PX_OK);
    for (size_t i = 0; i < tr.n; i++) {
      double row[TR_NCOL];
      for (int j = 0; j < TR_NCOL; j++)
        row[j] = tr.col[j][i];
      assert_int_equal(sink.fn(sink.user, row), PX_OK);
    }
    assert_int_equal(access(b, F_OK), -1); /* not under its name before commit */
    if (pass == 0) {
      assert_int_equal(report_csv_sink_close(&s, 0, &e), PX_OK);
      assert_int_equal(th_count_entries(dir), 1); /* only whole.csv */
    } else {
      assert_int_equal(report_csv_sink_close(&s, 1, &e), PX_OK);
      assert_int_equal(s.rows, tr.n);
    }
  }
  size_t la, lb;
  char *ta = th_slurp(a, &la), *tb = th_slurp(b, &lb);
  assert_non_null(ta);
  assert_non_null(tb);
  assert_int_equal(la, lb);
  assert_memory_equal(ta, tb, la);
  free(ta), free(tb);
  assert_int_equal(th_count_entries(dir), 2);
  /* a directory in the way */
  assert_int_equal(report_write_trace_csv(dir, &tr, &e), PX_ERUN);
  assert_non_null(strstr(e.msg, dir));
  trace_free(&tr);
  th_rmtree(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_roundtrip),         cmocka_unit_test(test_dev_full),
      cmocka_unit_test(test_file_too_large),    cmocka_unit_test(test_file_too_large_streaming),
      cmocka_unit_test(test_sink_commit_abort),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
