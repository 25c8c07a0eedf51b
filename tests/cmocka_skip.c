/* See cmocka_skip.h: skip() and a missing tool make a cmocka binary exit 77 (ctest: skipped). */
#include "cmocka_skip.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

/* the test binary's exit status when nothing failed but something was skipped */
enum { SKIP_STATUS = 77 };

static int skipped;

void __real__skip(const char *const file, const int line);
void __wrap__skip(const char *const file, const int line);
int __real__cmocka_run_group_tests(const char *group_name, const struct CMUnitTest *const tests,
                                   const size_t num_tests, CMFixtureFunction group_setup,
                                   CMFixtureFunction group_teardown);
int __wrap__cmocka_run_group_tests(const char *group_name, const struct CMUnitTest *const tests,
                                   const size_t num_tests, CMFixtureFunction group_setup,
                                   CMFixtureFunction group_teardown);

void __wrap__skip(const char *const file, const int line) {
  skipped++;
  __real__skip(file, line);
}

int __wrap__cmocka_run_group_tests(const char *group_name, const struct CMUnitTest *const tests,
                                   const size_t num_tests, CMFixtureFunction group_setup,
                                   CMFixtureFunction group_teardown) {
  int rc =
      __real__cmocka_run_group_tests(group_name, tests, num_tests, group_setup, group_teardown);
  if (rc == 0 && skipped > 0) {
    printf("%d check(s) skipped: exit %d, which ctest counts as skipped, not passed\n", skipped,
           SKIP_STATUS);
    fflush(stdout);
    return SKIP_STATUS;
  }
  return rc;
}

int px_test_ci(void) {
  const char *ci = getenv("PITCHX_CI");
  return ci && strcmp(ci, "1") == 0;
}

void px_test_check_skipped(const char *file, int line, const char *why) {
  skipped++;
  printf("[  SKIP    ] %s:%d: %s\n", file, line, why);
  fflush(stdout);
}
