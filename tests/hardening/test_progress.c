/* Progress on stderr (run/guard.c, docs/hardening.md): a run the guard estimates at 10 s or
 * more prints a line every 5 s; PITCHX_PROGRESS_EVERY_S shortens the interval (and switches
 * progress on whatever the estimate) so that a run of a second shows the same lines. Checked
 * from the lines' own numbers, never from how fast the machine is:
 *  - each line names the model, a percentage in [0, 100], t of the duration, the seconds so
 *    far and an estimate of the seconds left;
 *  - within a model the percentage and the time so far never decrease;
 *  - stderr is a file (not a terminal): whole lines, no carriage-return updates;
 *  - without the knob a run estimated under 10 s prints none; a bad knob gets one warning. */
#include "harness.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cmocka.h>

static char T[4096];

static hx_proc *run(const char *args) {
  return hx_run_in(args, T, 100);
}

static int count(const char *text, const char *needle) {
  int n = 0;
  for (const char *s = strstr(text, needle); s; s = strstr(s + 1, needle))
    n++;
  return n;
}

/* every progress line well formed, monotone per model; returns their number */
static int check_lines(const char *err, double duration_s) {
  int n = 0;
  char names[16][32]; /* every model `pitchx --help` lists runs and may report progress */
  int nm = hx_models(names, 16);
  assert_true(nm >= 2);
  double last_pct[16], last_spent[16];
  for (int k = 0; k < 16; k++)
    last_pct[k] = last_spent[k] = -1;
  for (const char *s = strstr(err, "pitchx: progress: "); s;
       s = strstr(s + 1, "pitchx: progress: ")) {
    char model[32] = "", tail[128] = "";
    double pct = -1, t = -1, of = -1, spent = -1, left = -1;
    int got = sscanf(s, "pitchx: progress: %31s %lf %% (t = %lf of %lf s), %lf s so far%127[^\n]",
                     model, &pct, &t, &of, &spent, tail);
    printf("  %.*s\n", (int)strcspn(s, "\n"), s);
    assert_true(got == 6 || (got == 5 && pct == 0)); /* no estimate before any progress */
    int m = 0;
    while (m < nm && strcmp(model, names[m]) != 0)
      m++;
    if (m == nm) fail_msg("progress line of '%s', not a registered model", model);
    assert_true(pct >= 0 && pct <= 100);
    assert_true(t >= 0 && t <= of);
    assert_float_equal(of, duration_s, 1e-9);
    assert_float_equal(pct, 100 * t / of, 0.06);
    assert_true(spent >= 0);
    if (pct > 0) { /* the estimate: spent (1 - f) / f, to the printed rounding: f from t (6
                      digits), spent and left printed to the second */
      assert_int_equal(sscanf(tail, ", about %lf s left", &left), 1);
      double f = t / of, lo = (spent - 0.5) * (1 - f) / f - 0.5, hi = (spent + 0.5) * (1 - f) / f;
      if (!(left >= 0 && left >= lo * (1 - 1e-5) && left <= (hi + 0.5) * (1 + 1e-5)))
        fail_msg("estimate %g s left, accepted [%g, %g] from %g s spent at f = %g", left, lo,
                 hi + 0.5, spent, f);
    }
    assert_true(pct >= last_pct[m] && spent >= last_spent[m]);
    last_pct[m] = pct, last_spent[m] = spent;
    n++;
  }
  return n;
}

static void lines_with_the_knob(void **state) {
  (void)state;
  setenv("PITCHX_PROGRESS_EVERY_S", "0.05", 1);
  hx_proc *p = run("run paper-knm --out {T}/knob");
  unsetenv("PITCHX_PROGRESS_EVERY_S");
  assert_int_equal(p->code, 0);
  int n = check_lines(p->err, 30.0);
  printf("%d progress lines\n", n);
  assert_true(n >= 1);
  assert_null(strchr(p->err, '\r')); /* a file gets lines, never \r updates */
}

static void none_without_the_knob(void **state) {
  (void)state;
  unsetenv("PITCHX_PROGRESS_EVERY_S");
  hx_proc *p = run("run paper-knm --set run.duration_s=5 --out {T}/plain");
  assert_int_equal(p->code, 0);
  assert_int_equal(count(p->err, "pitchx: progress:"), 0);
}

static void bad_knob_warns(void **state) {
  (void)state;
  setenv("PITCHX_PROGRESS_EVERY_S", "fast", 1);
  hx_proc *p = run("run paper-knm --set run.duration_s=5 --out {T}/bad");
  unsetenv("PITCHX_PROGRESS_EVERY_S");
  assert_int_equal(p->code, 0);
  assert_int_equal(count(p->err, "PITCHX_PROGRESS_EVERY_S: 'fast' ignored; accepted:"), 1);
  assert_int_equal(count(p->err, "pitchx: progress:"), 0);
}

static int setup(void **state) {
  (void)state;
  snprintf(T, sizeof T, "%s/progress", hx_scratch());
  return mkdir(T, 0777);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(lines_with_the_knob),
      cmocka_unit_test(none_without_the_knob),
      cmocka_unit_test(bad_knob_warns),
  };
  return cmocka_run_group_tests(tests, setup, NULL);
}
