/* Full disk and unwritable outputs: every case exits 3 with exactly one non-note line on
 * stderr that names the path and gives the system error, writes nothing on stdout (except the
 * stdout case), and leaves the scratch tree exactly as it was (no output, no DIR.tmp.PID, no
 * FILE.tmp.PID; an existing output directory untouched).
 *
 * The tests run as root in CI, where permission bits do not stop a write, so "the disk is
 * full" is made with RLIMIT_FSIZE in the child (SIGXFSZ ignored, so write() fails with EFBIG),
 * with /dev/full (ENOSPC) and with sysfs, where even root cannot create files. A chmod 0555
 * folder is tried only when the test does not run as root.
 */
#include "harness.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char T[4096];

typedef struct disk_case {
  const char *what;
  const char *args;
  long fsize;              /* RLIMIT_FSIZE, 0: none */
  const char *stdout_path; /* NULL: captured */
  const char *expect[4];
  int code; /* the exit status expected: 3, or 2 for a path that is wrong before any work */
} disk_case;

static const disk_case cases[] = {
    {"run, --out below a device (/dev/full/x)",
     "run paper-knm --set run.duration_s=1 --out /dev/full/x",
     0,
     NULL,
     {"'/dev/full/x'", "'/dev/full' exists and is not a folder"},
     2},
    {"run, file size limit 64 KiB (EFBIG)",
     "run paper-knm --set run.duration_s=1 --out r",
     65536,
     NULL,
     {"r/analytic.csv", "File too large"},
     3},
    {"run over an existing directory, 64 KiB limit",
     "run paper-knm --set run.duration_s=1 --out old",
     65536,
     NULL,
     {"old/analytic.csv", "File too large"},
     3},
    {"paper, file size limit 64 KiB",
     "paper --set run.duration_s=1 --out pp",
     65536,
     NULL,
     {"pp/paper/analytic.csv", "File too large"},
     3},
    {"simulate --out FILE, 64 KiB limit",
     "simulate paper-knm --set run.duration_s=1 --out s.csv",
     65536,
     NULL,
     {"s.csv", "File too large"},
     3},
    {"simulate --out FILE, 64 KiB limit, ode",
     "simulate paper-knm --model ode --set run.duration_s=1 --out s.csv",
     65536,
     NULL,
     {"s.csv", "File too large"},
     3},
    /* the JSON writer's message does not name its file (reports/json.c): only the error is
     * checked here */
    {"compare, file size limit 1 KiB",
     "compare A.csv A.csv --out c",
     1024,
     NULL,
     {"File too large"},
     3},
    {"terrain --out FILE, 4 KiB limit",
     "terrain paper-knm --set run.duration_s=1 --out t.csv",
     4096,
     NULL,
     {"t.csv", "File too large"},
     3},
    {"simulate > /dev/full",
     "simulate paper-knm --set run.duration_s=1",
     0,
     "/dev/full",
     {"stdout", "No space left on device"},
     3},
    {"simulate --out /dev/full",
     "simulate paper-knm --set run.duration_s=1 --out /dev/full",
     0,
     NULL,
     {"/dev/full", "No space left on device"},
     3},
    /* cli_out_commit (cli/args.c) reports a write error of stdio's buffer without its errno
     * ("write error"): only the path is checked here */
    {"terrain > /dev/full",
     "terrain paper-knm --set run.duration_s=1",
     0,
     "/dev/full",
     {"stdout", "cannot write"},
     3},
    {"simulate --out in sysfs",
     "simulate paper-knm --set run.duration_s=1 --out /sys/pitchx.csv",
     0,
     NULL,
     {"/sys/pitchx.csv", "cannot create"},
     2}, /* found by the probe before the run (core/outcheck.c) */
    {"run --out in sysfs",
     "run paper-knm --set run.duration_s=1 --out /sys/pitchx-run",
     0,
     NULL,
     {"/sys/pitchx-run", "cannot create"},
     2}, /* found by the probe before the run (core/outcheck.c) */
};

/* the snapshot without its first line, the scratch folder itself (". d ...") */
static const char *skip_root(const char *snap) {
  if (strncmp(snap, ". ", 2) != 0) return snap;
  const char *nl = strchr(snap, '\n');
  return nl ? nl + 1 : "";
}

static int check(const disk_case *c, int idx) {
  static hx_proc p;
  memset(&p, 0, sizeof p);
  hx_args(&p, c->args, T);
  p.cwd = T;
  p.fsize_limit = c->fsize;
  p.stdout_path = c->stdout_path;
  p.timeout_s = 60;
  char *before = hx_snapshot(T);
  hx_run(&p);
  char *after = hx_snapshot(T);
  char last[4096];
  int n = hx_error_lines(&p, last, sizeof last);
  int bad = 0;
  printf("[%2d] %-48s exit %d (%.2f s): %s\n", idx, c->what, p.code, p.wall_s, last);
#define FAIL(...)                                                                                  \
  do {                                                                                             \
    printf("     FAIL: " __VA_ARGS__);                                                             \
    printf("\n");                                                                                  \
    bad = 1;                                                                                       \
  } while (0)
  if (!p.exited) FAIL("killed by signal %d", p.sig);
  if (p.code != c->code) FAIL("exit status %d, expected %d", p.code, c->code);
  if (strstr(last, ".pxt-")) FAIL("the message names a temporary, not the final path");
  if (n != 1) FAIL("%d non-note lines on stderr: '%s'", n, p.err);
  if (!c->stdout_path && p.out[0]) FAIL("stdout not empty");
  for (int k = 0; k < 4 && c->expect[k]; k++)
    if (!strstr(last, c->expect[k])) FAIL("'%s' missing from the error line", c->expect[k]);
  /* the scratch folder's own mtime moves when a temporary is made and removed in it; every
   * entry below it must be as it was */
  if (hx_snapshot_diff(skip_root(before), skip_root(after)))
    FAIL("the scratch tree changed (lines above)");
  free(before);
  free(after);
  return bad;
}

static void full_and_unwritable(void **state) {
  (void)state;
  int n = (int)(sizeof cases / sizeof cases[0]), failed = 0;
  /* sysfs refuses new files to root too; where it does not, its cases cannot be made here */
  int sysfs = access("/sys", F_OK) == 0 && mkdir("/sys/pitchx-probe", 0777) != 0;
  if (!sysfs) rmdir("/sys/pitchx-probe");
  for (int i = 0; i < n; i++) {
    if (!sysfs && strstr(cases[i].args, "/sys/")) {
      printf("[%2d] %-48s skipped: /sys accepts new entries here\n", i + 1, cases[i].what);
      continue;
    }
    failed += check(&cases[i], i + 1);
  }
  printf("%d cases, %d failed\n", n, failed);
  assert_int_equal(failed, 0);
}

/* a folder without write permission: permission bits do not stop root, so as root (CI) the
   binary runs as uid 65534 */
static void unwritable_folder(void **state) {
  (void)state;
  char ro[4400];
  snprintf(ro, sizeof ro, "%s/ro", T);
  assert_int_equal(mkdir(ro, 0555), 0);
  assert_int_equal(chmod(ro, 0555), 0); /* whatever the umask */
  assert_int_equal(chmod(T, 0755), 0);  /* the working folder: searchable for 65534 */
  static hx_proc p;
  memset(&p, 0, sizeof p);
  p.as_nobody = geteuid() == 0;
  hx_args(&p, "run paper-knm --set run.duration_s=1 --out ro/new", T);
  p.cwd = T;
  char *before = hx_snapshot(T);
  hx_run(&p);
  char *after = hx_snapshot(T);
  char last[4096];
  assert_int_equal(hx_error_lines(&p, last, sizeof last), 1);
  printf("exit %d: %s\n", p.code, last);
  assert_int_equal(p.code, 2); /* found before any work */
  assert_non_null(strstr(last, "ro/new"));
  assert_non_null(strstr(last, "Permission denied"));
  assert_int_equal(hx_snapshot_diff(skip_root(before), skip_root(after)), 0);
  free(before);
  free(after);
  rmdir(ro);
}

static int setup(void **state) {
  (void)state;
  snprintf(T, sizeof T, "%s/disk", hx_scratch());
  if (mkdir(T, 0777) != 0) return -1;
  char p[4400];
  snprintf(p, sizeof p, "%s/A.csv", T);
  /* a trace long enough for the reports to pass 1 KiB */
  FILE *f = fopen(p, "w");
  if (!f) return -1;
  fprintf(f, "t_s,a,b\n");
  for (int i = 0; i < 400; i++)
    fprintf(f, "%g,%g,%g\n", i * 0.01, (double)(i % 17), i * 0.5);
  fclose(f);
  snprintf(p, sizeof p, "%s/old", T);
  if (mkdir(p, 0777) != 0) return -1;
  snprintf(p, sizeof p, "%s/old/.pitchx-manifest", T); /* an earlier run of pitchx */
  if (hx_write_str(p, "command: pitchx run\nentry: marker.txt\n")) return -1;
  snprintf(p, sizeof p, "%s/old/marker.txt", T);
  return hx_write_str(p, "an earlier run\n");
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(full_and_unwritable),
                                     cmocka_unit_test(unwritable_folder)};
  return cmocka_run_group_tests(tests, setup, NULL);
}
