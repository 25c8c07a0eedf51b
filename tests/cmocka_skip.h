/* Skips that ctest sees: every cmocka test binary built by pitchx_test links tests/cmocka_skip.c
 * with `-Wl,--wrap=_skip,--wrap=_cmocka_run_group_tests`. A test that calls skip(), or a check
 * whose outside tool is missing (px_test_check_skipped), makes the binary exit 77 when nothing
 * failed, and pitchx_test sets SKIP_RETURN_CODE 77: ctest then lists the binary as "Not Run"
 * (skipped), never as a pass. A failure still exits with cmocka's failure count. */
#ifndef PITCHX_TESTS_CMOCKA_SKIP_H
#define PITCHX_TESTS_CMOCKA_SKIP_H

/* Counts one skipped check and prints a "[  SKIP    ]" line naming file:line and why. */
void px_test_check_skipped(const char *file, int line, const char *why);
/* 1 when PITCHX_CI=1: a check that would skip for a missing tool fails instead. */
int px_test_ci(void);

#endif
