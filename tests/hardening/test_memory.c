/* Limits: `pitchx simulate --out FILE` streams its rows, so its peak resident memory does not
 * grow with the run. Measured as the child's own ru_maxrss (wait4), at two durations: the
 * growth between them must stay under 4 MiB, while holding the extra rows in memory (12
 * doubles a row) would take 17.3 MB (analytic, 180 000 rows) or 9.6 MB (ode, 100 000 rows).
 * Comparing two runs of the same binary, not one run against a fixed figure, keeps the bound
 * independent of the baseline (libraries, sanitizer shadow memory).
 *
 * The control: `pitchx run`, which keeps both traces in memory to compare them, must grow by
 * more than the in-memory size of its extra rows over the same kind of step; this shows that
 * the measurement sees a growing process. Nothing here depends on time.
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

static char T[4096];

#define ROW_BYTES (12.0 * sizeof(double))

/* peak RSS in bytes of one run; status must be one of ok0, ok1 */
static double peak_rss(const char *args, double duration_s, int ok1) {
  static hx_proc p;
  memset(&p, 0, sizeof p);
  char a[1024];
  snprintf(a, sizeof a, "%s --set run.duration_s=%g", args, duration_s);
  hx_args(&p, a, T);
  p.cwd = T;
  p.timeout_s = 300;
  hx_run(&p);
  if (!(p.code == 0 || (ok1 && p.code == 1))) print_error("%s: exit %d\n%s", a, p.code, p.err);
  assert_true(p.code == 0 || (ok1 && p.code == 1));
  double rss = 1024.0 * (double)p.ru.ru_maxrss; /* Linux: kilobytes */
  printf("  %-110s peak RSS %7.1f MB (%.2f s)\n", a, rss / 1e6, p.wall_s);
  return rss;
}

static void streamed(const char *what, const char *args, double d0, double d1, double hz) {
  double r0 = peak_rss(args, d0, 0), r1 = peak_rss(args, d1, 0);
  double in_memory = (d1 - d0) * hz * ROW_BYTES;
  double growth = r1 - r0;
  printf("%s: %g s -> %g s: RSS grows %.2f MB; the extra rows in memory: %.1f MB\n", what, d0, d1,
         growth / 1e6, in_memory / 1e6);
  assert_true(in_memory > 9e6);
  assert_true(growth < 4.0 * 1024 * 1024);
}

static void simulate_analytic(void **state) {
  (void)state;
  /* flat road and a long max step: the integrator does little, the rows are the work */
  streamed("simulate analytic (flat)",
           "simulate paper-knm --set terrain.profile=flat --set analytic.max_step_s=1 --out s.csv",
           20, 200, 1000);
}

static void simulate_ode(void **state) {
  (void)state;
  streamed("simulate ode (sine)",
           "simulate paper-knm --model ode --set mbd.step_s=1e-3 --set terrain.profile=sine "
           "--out s.csv",
           20, 120, 1000);
}

static void control_run_in_memory(void **state) {
  (void)state;
  const char *args = "run paper-knm --set terrain.profile=flat --set analytic.max_step_s=1 "
                     "--set mbd.step_s=1e-3 --out r";
  double r0 = peak_rss(args, 10, 1), r1 = peak_rss(args, 60, 1);
  double one_trace = 50 * 1000 * ROW_BYTES;
  printf("control, run (two traces in memory): 10 s -> 60 s: RSS grows %.1f MB; one trace of "
         "the extra rows: %.1f MB\n",
         (r1 - r0) / 1e6, one_trace / 1e6);
  assert_true(r1 - r0 > one_trace);
}

static int setup(void **state) {
  (void)state;
  snprintf(T, sizeof T, "%s/mem", hx_scratch());
  return mkdir(T, 0777);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(simulate_analytic),
                                     cmocka_unit_test(simulate_ode),
                                     cmocka_unit_test(control_run_in_memory)};
  return cmocka_run_group_tests(tests, setup, NULL);
}
