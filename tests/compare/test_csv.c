/* The CSV trace reader: what it accepts, and that every refusal names file, line, column,
 * what was read and what is accepted. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include "helpers.h"

/* parses text as "x.csv" and expects PX_EINPUT with every needle in the message */
static void refuse(const char *text, ...) {
  cmp_table t;
  px_err e = {0};
  int st = cmp_parse_csv(text, strlen(text), "x.csv", &t, &e);
  if (st != PX_EINPUT) print_error("accepted (%d): %s\n", st, text);
  assert_int_equal(st, PX_EINPUT);
  assert_int_equal(e.code, PX_EINPUT);
  assert_null(strchr(e.msg, '\n'));
  assert_int_equal(t.ncol, 0);
  va_list ap;
  va_start(ap, text);
  for (const char *needle; (needle = va_arg(ap, const char *));) {
    if (!strstr(e.msg, needle)) print_error("'%s' not in: %s\n", needle, e.msg);
    assert_non_null(strstr(e.msg, needle));
  }
  va_end(ap);
  cmp_table_free(&t);
}

static void test_accepts(void **state) {
  (void)state;
  const char *text = "# exported by a tool\n#\n \"t_s\" , theta_rad,\"tire_force_N\"\r\n"
                     "0, 1.5, -2e3\r\n0.001,+2.25 ,\t3.\r\n.002,-0.0,4E-1\n\n\n";
  cmp_table t;
  px_err e = {0};
  assert_int_equal(cmp_parse_csv(text, strlen(text), "ok.csv", &t, &e), PX_OK);
  assert_int_equal(t.ncol, 3);
  assert_int_equal(t.n, 3);
  assert_string_equal(t.name[0], "t_s");
  assert_string_equal(t.name[1], "theta_rad");
  assert_string_equal(t.name[2], "tire_force_N");
  assert_int_equal(cmp_table_find(&t, "tire_force_N"), 2);
  assert_int_equal(cmp_table_find(&t, "nope"), -1);
  double want[3][3] = {{0, 0.001, 0.002}, {1.5, 2.25, -0.0}, {-2e3, 3.0, 0.4}};
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++)
      assert_true(t.col[j][i] == want[j][i]);
  cmp_table_free(&t);

  /* "t" and "Time" name the time column too; no final newline */
  const char *t2 = "Time,a\n0,1\n1,2";
  assert_int_equal(cmp_parse_csv(t2, strlen(t2), "ok2.csv", &t, &e), PX_OK);
  assert_int_equal(t.n, 2);
  assert_true(t.col[1][1] == 2.0);
  cmp_table_free(&t);
}

/* parses text with opt and checks the table: ncol columns, the last row's values */
static void foreign(const char *text, const cmp_csv_options *opt, size_t ncol, const char *last,
                    double t_last, double v_last) {
  cmp_table t;
  px_err e = {0};
  int st = cmp_parse_csv_opt(text, strlen(text), "f.txt", opt, &t, &e);
  if (st) print_error("%s\n", e.msg);
  assert_int_equal(st, PX_OK);
  assert_int_equal(t.ncol, ncol);
  assert_int_equal(t.n, 2);
  assert_string_equal(t.name[ncol - 1], last);
  assert_true(fabs(t.col[0][1] - t_last) < 1e-15 && t.col[ncol - 1][1] == v_last);
  cmp_table_free(&t);
}

/* foreign exports: the delimiter detected, metadata lines before the header skipped, time
 * scaled */
static void test_foreign(void **state) {
  (void)state;
  const char *meta = "Model station\nexported 2026-12-15, units ms deg\nrun 3\n";
  char text[512];
  snprintf(text, sizeof text, "%sTime [ms]\tPITCH [deg]\tPITCH_ACC\n0\t1\t2\n2\t3\t4\n", meta);
  cmp_csv_options ms = {-1, 0.001, NULL, 0};
  foreign(text, &ms, 3, "PITCH_ACC", 0.002, 4);
  foreign("time;a_m;b_m\n0;1;2\n0.5;3;4.5\n", NULL, 3, "b_m", 0.5, 4.5);
  foreign("# c\n  t    x_m  y_m\n 0  1   2\n 0.25   3 -4\n", NULL, 3, "y_m", 0.25, -4);
  foreign("t_ms,x_m\n0,1\n4,2\n", &ms, 2, "x_m", 0.004, 2);
  /* skip_rows forces where the header is: here the first line looks like one */
  cmp_csv_options skip = {1, 1.0, NULL, 0};
  foreign("t,junk\nt_s,v_m\n0,1\n1,2\n", &skip, 2, "v_m", 1, 2);
  /* without it, a metadata line that is not a header is skipped anyway */
  foreign("solver: ode\nt_s,v_m\n0,1\n1,2\n", NULL, 2, "v_m", 1, 2);
  cmp_table t;
  px_err e = {0};
  cmp_csv_options bad = {-1, -1, NULL, 0};
  assert_int_equal(cmp_parse_csv_opt("t,a\n0,1\n1,2\n", 12, "f", &bad, &t, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "accepted: a finite number > 0"));
}

static void test_refusals(void **state) {
  (void)state;
  const char *acc = "accepted";
  refuse("", "x.csv: empty file", acc, NULL);
  refuse("# only a comment\n\n", "x.csv:2:1: no header", acc, NULL);
  refuse("0,1\n1,2\n", "x.csv:1:1: missing header", "'0'", "t, time or a name ending in _s", NULL);
  refuse("x_m,a\n0,1\n1,2\n", "x.csv:1:1: first column 'x_m' is not time",
         "accepted: t, time (or a name starting with time) or a name ending in _s or _ms", NULL);
  refuse("t_s,a,a\n0,1,2\n1,2,3\n", "x.csv:1:7: duplicate column name 'a'",
         "accepted: unique names", NULL);
  refuse("t_s,,b\n", "x.csv:1:5: header column 2 has no name", acc, NULL);
  refuse("t_s\n0\n1\n", "x.csv:1:1: header names only 't_s'", acc, NULL);
  refuse("t_s,a,b\n0,1,2\n1,2\n", "x.csv:3:4: 2 field(s)", "accepted: exactly the header's 3",
         NULL);
  refuse("t_s,a,b\n0,1,2\n1,2,3,4\n", "x.csv:3:7: more than the header's 3 fields", acc, NULL);
  refuse("t_s,a,b\n0,1.5x,2\n", "x.csv:2:3: '1.5x' for 'a' is not a number",
         "accepted: a decimal number", NULL);
  refuse("t_s,a\n0,0x10\n", "x.csv:2:3: '0x10'", "not a number", NULL);
  refuse("t_s,a\n0,1 2\n", "x.csv:2:3: '1 2'", NULL);
  refuse("t_s,a\n0,\n", "x.csv:2:3: empty field for 'a'", acc, NULL);
  refuse("t_s,a\n0,1\n1,nan\n", "x.csv:3:3: 'nan' for 'a'", "no NaN or Inf", NULL);
  refuse("t_s,a\n0,1\n1,-Inf\n", "x.csv:3:3: '-Inf'", "no NaN or Inf", NULL);
  refuse("t_s,a\n0,1\n1,1e999\n", "x.csv:3:3: '1e999'", "overflows", NULL);
  refuse("t_s,a\n0,1\n0.5,2\n0.5,3\n", "x.csv:4:1: time 0.5 s after 0.5 s",
         "accepted: strictly increasing time", NULL);
  refuse("t_s,a\n0,1\n0.5,2\n0.25,3\n", "x.csv:4:1: time 0.25 s after 0.5 s", "strictly", NULL);
  refuse("t_s,a\n0,1\n", "x.csv:2:1: 1 data row", "accepted: at least 2 rows", NULL);
  refuse("t_s,a\n", "0 data rows", "at least 2", NULL);
  refuse("t_s,a\n0,1\n\n1,2\n", "x.csv:3:1: empty line inside the data", acc, NULL);
  refuse("t_s,a\n0,\x01\n", "x.csv:2:3: '\\x01'", NULL);
  refuse("t_\x01s,a\n0,1\n", "x.csv:1:3:", "control character", NULL);

  /* a line over CMP_LINE_MAX */
  size_t big = CMP_LINE_MAX + 1;
  char *text = malloc(big + 32);
  assert_non_null(text);
  strcpy(text, "t_s,a\n");
  memset(text + 6, '1', big);
  text[6 + big] = 0;
  char want[64];
  snprintf(want, sizeof want, "x.csv:2:1: line of %zu bytes", big);
  refuse(text, want, "accepted: at most 1048576 bytes", NULL);
  free(text);
}

static char tmpdir[64];

static int setup_dir(void **state) {
  (void)state;
  strcpy(tmpdir, "/tmp/pitchx-compare-XXXXXX");
  return mkdtemp(tmpdir) ? 0 : -1;
}

static int teardown_dir(void **state) {
  (void)state;
  char p[128];
  const char *names[] = {"ok.csv", "sparse.csv", "sub"};
  for (int i = 0; i < 3; i++) {
    snprintf(p, sizeof p, "%s/%s", tmpdir, names[i]);
    remove(p);
  }
  return rmdir(tmpdir);
}

static void test_files(void **state) {
  (void)state;
  char p[128];
  cmp_table t;
  px_err e = {0};
  snprintf(p, sizeof p, "%s/missing.csv", tmpdir);
  assert_int_equal(cmp_read_csv(p, &t, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, p));
  assert_non_null(strstr(e.msg, "cannot open"));

  snprintf(p, sizeof p, "%s/sub", tmpdir);
  assert_int_equal(mkdir(p, 0700), 0);
  assert_int_equal(cmp_read_csv(p, &t, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "is a directory"));

  snprintf(p, sizeof p, "%s/ok.csv", tmpdir);
  FILE *f = fopen(p, "w");
  assert_non_null(f);
  fputs("t_s,a\n0,1\n1,2\n2,x\n", f);
  fclose(f);
  assert_int_equal(cmp_read_csv(p, &t, &e), PX_EINPUT);
  char want[160];
  snprintf(want, sizeof want, "%s:4:3: 'x' for 'a'", p);
  assert_non_null(strstr(e.msg, want));
  f = fopen(p, "w");
  fputs("t_s,a\n0,1\n1,2\n", f);
  fclose(f);
  assert_int_equal(cmp_read_csv(p, &t, &e), PX_OK);
  assert_int_equal(t.n, 2);
  assert_string_equal(t.source, p);
  cmp_table_free(&t);

  /* a 2 GB sparse file is refused by its size, without reading it */
  snprintf(p, sizeof p, "%s/sparse.csv", tmpdir);
  f = fopen(p, "w");
  assert_non_null(f);
  fclose(f);
  if (truncate(p, 2000000000LL) != 0) skip();
  assert_int_equal(cmp_read_csv(p, &t, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "2000000000 bytes; accepted: at most"));
}

static void test_from_trace(void **state) {
  (void)state;
  trace tr;
  trace_init(&tr);
  double row[TR_NCOL];
  for (int i = 0; i < 5; i++) {
    for (int j = 0; j < TR_NCOL; j++)
      row[j] = 0.001 * i + j;
    row[TR_T] = 0.001 * i;
    assert_int_equal(trace_append(&tr, row), PX_OK);
  }
  cmp_table t;
  px_err e = {0};
  assert_int_equal(cmp_table_from_trace(&tr, "analytic", &t, &e), PX_OK);
  assert_int_equal(t.ncol, TR_NCOL);
  assert_int_equal(t.n, 5);
  assert_string_equal(t.name[TR_THETA_DD], "theta_ddot_rad_s2");
  assert_true(t.col[TR_FT][3] == 0.003 + TR_FT);
  cmp_table_free(&t);
  tr.col[TR_T][3] = tr.col[TR_T][2];
  assert_int_equal(cmp_table_from_trace(&tr, "analytic", &t, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "analytic: row 4: time"));
  assert_non_null(strstr(e.msg, "strictly increasing"));
  tr.col[TR_T][3] = 0.003;
  tr.col[TR_PHI][1] = NAN;
  assert_int_equal(cmp_table_from_trace(&tr, "analytic", &t, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "row 2 column 'phi_rad'"));
  trace_free(&tr);
}

/* the fuzzer's corpus, crash inputs included: never a crash, always a clean status */
static void test_corpus(void **state) {
  (void)state;
  const char *dir = PITCHX_SOURCE_DIR "/tests/fuzz/corpus/trace";
  DIR *d = opendir(dir);
  if (!d) skip();
  int nfiles = 0;
  for (struct dirent *de; (de = readdir(d));) {
    if (de->d_name[0] == '.') continue;
    char p[4096];
    snprintf(p, sizeof p, "%s/%s", dir, de->d_name);
    cmp_table t;
    px_err e = {0};
    int st = cmp_read_csv(p, &t, &e);
    assert_true(st == PX_OK || st == PX_EINPUT);
    if (st == PX_EINPUT) assert_non_null(strstr(e.msg, de->d_name));
    if (st == PX_OK) assert_true(t.n >= 2 && t.ncol >= 2);
    cmp_table_free(&t);
    nfiles++;
  }
  closedir(d);
  assert_true(nfiles > 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_accepts),
      cmocka_unit_test(test_refusals),
      cmocka_unit_test(test_foreign),
      cmocka_unit_test_setup_teardown(test_files, setup_dir, teardown_dir),
      cmocka_unit_test(test_from_trace),
      cmocka_unit_test(test_corpus),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
