/* The csv reader: a good file reads back exactly; every rejection names file, line, column
 * and what is accepted. */
#include "terrain.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[256];

static int setup(void **state) {
  (void)state;
  snprintf(dir, sizeof dir, "/tmp/pitchx-terrain-csv-XXXXXX");
  return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  char cmd[300];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  return system(cmd) == 0 ? 0 : -1;
}

static const char *put(const char *name, const char *text, size_t len) {
  static char path[512];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "wb");
  assert_non_null(f);
  assert_int_equal(fwrite(text, 1, len, f), len);
  assert_int_equal(fclose(f), 0);
  return path;
}

/* reading text from a file must fail with PX_EINPUT and a message holding every needle */
static void refused(const char *name, const char *text, const char *const *needles) {
  const char *path = put(name, text, strlen(text));
  double *x = (double *)1, *z = (double *)1;
  size_t n = 7;
  px_err e = {0};
  assert_int_equal(terrain_read_csv(path, &x, &z, &n, &e), PX_EINPUT);
  assert_null(x);
  assert_null(z);
  assert_int_equal(n, 0);
  assert_null(strchr(e.msg, '\n'));
  assert_true(strncmp(e.msg, path, strlen(path)) == 0);
  for (; *needles; needles++)
    if (!strstr(e.msg, *needles)) fail_msg("'%s' not in: %s", *needles, e.msg);
}
#define REFUSED(name, text, ...) refused(name, text, (const char *const[]){__VA_ARGS__, NULL})

static void terrain_csv_good_file_reads_back_exactly(void **state) {
  (void)state;
  /* BOM, CRLF, spaces around fields, no final newline */
  const char *text = "\xef\xbb\xbfx_m,z_m\r\n0,0\r\n0.05, -3.47e-3\r\n0.1 ,0.006022\r\n"
                     "1.2E+1,\t-0.125\r\n12.5,1";
  const double wx[] = {0, 0.05, 0.1, 12.0, 12.5}, wz[] = {0, -3.47e-3, 0.006022, -0.125, 1};
  const char *path = put("good.csv", text, strlen(text));
  double *x, *z;
  size_t n;
  px_err e = {0};
  assert_int_equal(terrain_read_csv(path, &x, &z, &n, &e), PX_OK);
  assert_int_equal(n, 5);
  for (size_t i = 0; i < n; i++) {
    assert_true(x[i] == wx[i]);
    assert_true(z[i] == wz[i]);
  }
  free(x);
  free(z);
  /* LF with a final newline, through the in-memory entry */
  const char *t2 = "x_m,z_m\n-1,2\n3,4\n";
  assert_int_equal(terrain_parse_csv_buffer("mem", t2, strlen(t2), &x, &z, &n, &e), PX_OK);
  assert_int_equal(n, 2);
  assert_true(x[0] == -1 && z[0] == 2 && x[1] == 3 && z[1] == 4);
  free(x);
  free(z);
}

static void terrain_csv_every_rejection_names_where_and_what(void **state) {
  (void)state;
  REFUSED("empty.csv", "", ":1:1: empty file", "x_m,z_m");
  REFUSED("hdr.csv", "x,z\n0,0\n1,1\n", ":1:1: header reads 'x,z'", "exactly the header x_m,z_m");
  REFUSED("hdr3.csv", "x_m,z_m,y_m\n0,0\n1,1\n", ":1:1:", "'x_m,z_m,y_m'", "x_m,z_m as line 1");
  REFUSED("nohdr.csv", "0,0\n1,1\n", ":1:1: no header", "'0,0'", "x_m,z_m");
  REFUSED("few.csv", "x_m,z_m\n0,0\n1\n", ":3:1: too few fields", "'1'", "2 fields x_m,z_m");
  REFUSED("many.csv", "x_m,z_m\n0,0,0\n1,1\n", ":2:4: too many fields", "read 3 fields",
          "exactly 2 fields");
  REFUSED("garb.csv", "x_m,z_m\n0,0\n1.5abc,0\n", ":3:4:", "'1.5abc'", "trailing garbage",
          "accepted: a finite decimal number");
  REFUSED("garbz.csv", "x_m,z_m\n0,0\n1,2m\n", ":3:4:", "z_m read '2m'", "trailing garbage");
  REFUSED("hex.csv", "x_m,z_m\n0,0\n0x10,0\n", ":3:2:", "'0x10'", "trailing garbage");
  REFUSED("word.csv", "x_m,z_m\n0,0\nabc,0\n", ":3:1:", "'abc' is not a number");
  REFUSED("nan.csv", "x_m,z_m\n0,nan\n1,0\n", ":2:3:", "z_m read 'nan'", "NaN and Inf");
  REFUSED("inf.csv", "x_m,z_m\n0,0\n-Inf,1\n", ":3:1:", "'-Inf'", "NaN and Inf");
  REFUSED("big.csv", "x_m,z_m\n0,0\n1e999,1\n", ":3:1:", "'1e999'", "out of range");
  REFUSED("emptyf.csv", "x_m,z_m\n0,\n1,0\n", ":2:3: empty z_m field");
  REFUSED("dup.csv", "x_m,z_m\n0,0\n1,0\n1,2\n", ":4:1: x_m 1 is not greater than x_m 1 on line 3",
          "strictly increasing");
  REFUSED("dec.csv", "x_m,z_m\n0,0\n0.5,0\n0.25,2\n", ":4:1: x_m 0.25 is not greater than x_m 0.5");
  REFUSED("one.csv", "x_m,z_m\n0,0\n", ":2:1: a single data row", "at least 2 rows");
  REFUSED("hdronly.csv", "x_m,z_m\n", ":1:8: header only", "at least 2 rows");
  REFUSED("blank.csv", "x_m,z_m\n0,0\n\n1,1\n", ":3:1: blank line");
  REFUSED("blankend.csv", "x_m,z_m\n0,0\n1,1\n\n", ":4:1: blank line");
  REFUSED("cr.csv", "x_m,z_m\n0,0\n1\r2,1\n", ":3:2:", "trailing garbage");

  /* a line longer than the limit */
  static char longl[8000];
  strcpy(longl, "x_m,z_m\n0,0\n1,");
  memset(longl + strlen(longl), '0', 5000);
  strcat(longl, "\n");
  REFUSED("long.csv", longl, ":3:4097: line of 5002 bytes", "at most 4096 bytes");
}

static void terrain_csv_file_level_rejections(void **state) {
  (void)state;
  double *x, *z;
  size_t n;
  px_err e = {0};
  char path[512];
  snprintf(path, sizeof path, "%s/missing.csv", dir);
  assert_int_equal(terrain_read_csv(path, &x, &z, &n, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, path));
  assert_non_null(strstr(e.msg, "cannot open: No such file or directory"));

  assert_int_equal(terrain_read_csv(dir, &x, &z, &n, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "is a directory"));
  assert_non_null(strstr(e.msg, "x_m,z_m"));

  assert_int_equal(terrain_read_csv("", &x, &z, &n, &e), PX_EINPUT);

  /* a 2 GiB sparse file is refused from its size, without reading it */
  snprintf(path, sizeof path, "%s/sparse.csv", dir);
  int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  assert_true(fd >= 0);
  assert_int_equal(ftruncate(fd, (off_t)2 << 30), 0);
  close(fd);
  assert_int_equal(terrain_read_csv(path, &x, &z, &n, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "2147483648 bytes"));
  assert_non_null(strstr(e.msg, "at most 268435456 bytes (256 MiB)"));
  unlink(path);
}

static void terrain_csv_profile_shorter_than_the_run(void **state) {
  (void)state;
  const char *path = put("short.csv", "x_m,z_m\n0,0\n5,0.01\n10,0\n", 24);
  cfg_config c;
  cfg_defaults(&c);
  c.terrain.profile = CFG_PROF_CSV;
  c.terrain.speed_kmh = 36; /* 10 m/s */
  snprintf(c.terrain.file, sizeof c.terrain.file, "%s", path);
  terrain tr;
  px_err e = {0};
  assert_int_equal(terrain_build(&c.terrain, 5, &tr, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, path));
  assert_non_null(strstr(e.msg, ":4:1:"));
  assert_non_null(strstr(e.msg, "covers 10 m"));
  assert_non_null(strstr(e.msg, "needs 50 m"));
  assert_non_null(strstr(e.msg, "1.000 s"));
  assert_null(tr.x);
  /* and a run it covers */
  assert_int_equal(terrain_build(&c.terrain, 1, &tr, &e), PX_OK);
  assert_int_equal(tr.n, 3);
  assert_true(tr.z[1] == 0.01);
  assert_non_null(strstr(tr.description, "csv"));
  terrain_free(&tr);
  /* a profile that starts after start_m */
  c.terrain.start_m = -1;
  assert_int_equal(terrain_build(&c.terrain, 0.5, &tr, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "start_m"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(terrain_csv_good_file_reads_back_exactly),
      cmocka_unit_test(terrain_csv_every_rejection_names_where_and_what),
      cmocka_unit_test(terrain_csv_file_level_rejections),
      cmocka_unit_test(terrain_csv_profile_shorter_than_the_run),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
