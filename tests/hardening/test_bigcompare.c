/* Big compares (compare/csvfile.c, cli/cmd_compare.c): the headers are read first, so a
 * missing gated column is refused before any row is read; the rows are estimated from the file
 * size and its first row, and more than CMP_ROWS_MAX (1e7) is refused unless --allow-long.
 * The files are a valid header and rows followed by a sparse tail (truncate: no disk used).
 * Not timed: the oracle is which message comes. A reader that parsed the rows first would
 * meet the tail (NUL bytes on line 4) and say so; the header-first one names the column. */
#include "harness.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

static char T[4096];

static hx_proc *run(const char *args) {
  return hx_run_in(args, T, 60);
}

/* a header and two rows, then a sparse tail to size bytes */
static void sparse(const char *name, const char *head, off_t size) {
  char path[4200];
  snprintf(path, sizeof path, "%s/%s", T, name);
  assert_int_equal(hx_write_str(path, head), 0);
  assert_int_equal(truncate(path, size), 0);
}

static void ref_trace(void) {
  char path[4200], text[4096];
  size_t o = (size_t)snprintf(text, sizeof text, "t_s,theta_ddot_rad_s2,theta_rad\n");
  for (int i = 0; i < 100; i++)
    o += (size_t)snprintf(text + o, sizeof text - o, "%g,%g,%g\n", 0.001 * i, (double)(i % 7),
                          0.01 * (i % 5));
  snprintf(path, sizeof path, "%s/ref.csv", T);
  assert_int_equal(hx_write_str(path, text), 0);
}

static void missing_column_before_rows(void **state) {
  (void)state;
  sparse("miss.csv", "t_s,theta_rad\n0,0\n0.001,0\n", 64 << 20);
  hx_proc *p = run("compare ref.csv miss.csv --out o1");
  char last[8192];
  int lines = hx_error_lines(p, last, sizeof last);
  printf("-> exit %d: %s\n", p->code, last);
  assert_int_equal(p->code, 2);
  assert_int_equal(lines, 1);
  assert_non_null(strstr(last, "'theta_ddot_rad_s2'"));
  assert_non_null(strstr(last, "miss.csv"));
  assert_non_null(strstr(last, "its columns: t_s, theta_rad"));
  assert_null(strstr(last, "miss.csv:4")); /* not the tail's parse error */
  char o1[4200];
  snprintf(o1, sizeof o1, "%s/o1", T);
  assert_false(hx_exists(o1));
}

static void too_many_rows_refused(void **state) {
  (void)state;
  /* 300 MiB over rows of 8 bytes on average: 3.9e7 rows estimated */
  sparse("long.csv", "t_s,theta_ddot_rad_s2,theta_rad\n0,0,0\n0.001,0,0\n", 300 << 20);
  hx_proc *p = run("compare ref.csv long.csv --out o2");
  char last[8192];
  hx_error_lines(p, last, sizeof last);
  printf("-> exit %d: %s\n", p->code, last);
  assert_int_equal(p->code, 2);
  assert_non_null(strstr(last, "long.csv: about 3.93e+07 data rows"));
  assert_non_null(strstr(last, "above the limit of 1e+07 rows"));
  assert_non_null(strstr(last, "--allow-long"));
  /* --allow-long passes the estimate: the rows are read, and the tail is what stops them */
  p = run("compare ref.csv long.csv --allow-long --out o3");
  hx_error_lines(p, last, sizeof last);
  printf("-> exit %d: %s\n", p->code, last);
  assert_int_equal(p->code, 2);
  assert_null(strstr(last, "data rows"));
  assert_non_null(strstr(last, "long.csv:4:1: line of"));
  /* the reference is estimated too, and --allow-long is compare's, in its --help */
  p = run("compare long.csv ref.csv --out o4");
  hx_error_lines(p, last, sizeof last);
  assert_non_null(strstr(last, "long.csv: about 3.93e+07 data rows"));
  p = run("compare --help");
  assert_non_null(strstr(p->out, "--allow-long"));
}

static int setup(void **state) {
  (void)state;
  snprintf(T, sizeof T, "%s/bigcompare", hx_scratch());
  if (mkdir(T, 0777)) return -1;
  ref_trace();
  return 0;
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(missing_column_before_rows),
      cmocka_unit_test(too_many_rows_refused),
  };
  return cmocka_run_group_tests(tests, setup, NULL);
}
