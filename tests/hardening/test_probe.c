/* Output problems before the work (core/outcheck.c): a folder that exists, that access(W_OK)
 * calls writable (root on /sys), but where nothing can be created, is found by creating a
 * probe folder in it before the models run: exit 2, one usage line naming the path, the folder
 * and the system's reason, and nothing of the run (no solver statistics, no report line).
 * The place is chosen here by the same facts (exists, access says yes, mkdir fails); the test
 * skips when the platform offers none (not root, or /sys writable). */
#include "harness.h"

#include <errno.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

/* a folder where access(W_OK) says yes and mkdir fails, or NULL */
static const char *lying_folder(void) {
  static const char *const cand[] = {"/sys/kernel", "/sys/fs", "/sys", "/proc/sys/kernel", "/proc"};
  for (size_t i = 0; i < sizeof cand / sizeof cand[0]; i++) {
    char q[256];
    if (access(cand[i], W_OK | X_OK) != 0) continue;
    snprintf(q, sizeof q, "%s/pitchx-probe-%ld", cand[i], (long)getpid());
    if (mkdir(q, 0700) == 0) {
      rmdir(q);
      continue;
    }
    return cand[i];
  }
  return NULL;
}

static void refused_before_work(const char *cmd, const char *dir, const char *leaf) {
  hx_proc p;
  memset(&p, 0, sizeof p);
  char args[2048], path[300], last[8192];
  snprintf(path, sizeof path, "%s/%s", dir, leaf);
  snprintf(args, sizeof args, "%s --out %s", cmd, path);
  hx_args(&p, args, NULL);
  p.timeout_s = 60;
  hx_run(&p);
  int lines = hx_error_lines(&p, last, sizeof last);
  printf("%s\n  -> exit %d: %s\n", args, p.code, last);
  assert_int_equal(p.code, 2);
  assert_int_equal(lines, 1);
  assert_non_null(strstr(last, path));
  assert_non_null(strstr(last, "cannot create entries in"));
  assert_non_null(strstr(last, "accepted:"));
  assert_null(strstr(p.err, "reports in"));                /* the run's last line */
  assert_null(strstr(p.err, "steps"));                     /* solver statistics */
  assert_null(strstr(p.err, "cannot create a temporary")); /* the old, late message */
}

static void probe_finds_it(void **state) {
  (void)state;
  const char *dir = lying_folder();
  if (!dir) {
    printf("no folder where access(W_OK) passes and mkdir fails: skipped\n");
    skip();
  }
  refused_before_work("run paper-knm --set run.duration_s=5", dir, "pitchx-out");
  refused_before_work("simulate paper-knm --set run.duration_s=5", dir, "pitchx.csv");
  char a[512], cmd[1200];
  snprintf(a, sizeof a, "%s/probe-a.csv", hx_scratch());
  assert_int_equal(hx_write_str(a, "t_s,theta_rad\n0,0\n1,1\n2,0\n3,1\n4,0\n"), 0);
  snprintf(cmd, sizeof cmd, "compare %s %s", a, a);
  refused_before_work(cmd, dir, "pitchx-cmp");
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(probe_finds_it)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
