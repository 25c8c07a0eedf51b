/* mbd_adaptive: [mbd] step = adaptive (the default) is one deterministic engine run on the
 * output grid, with its statistics. 2 s of the measured 1.5-inch course (apg), paper-knm.
 *  - two runs give the same rows, byte for byte;
 *  - every row's time is k / output_hz exactly (the steps land on the grid);
 *  - the statistics: steps >= 2 per row, 0 <= rejected < steps, min_step_s <= smallest step
 *    <= largest step <= step_s, and the smallest step is a power-of-two fraction of the
 *    interval's first count (the intervals are refined by halving);
 *  - a tenth of the tolerance takes more steps and refines further;
 *  - the run stays within 1 % (RMS of theta'') of the analytic model. */
#include "ref.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>

typedef struct fixture {
  cfg_config c;
  terrain tr;
} fixture;

static int setup(void **state) {
  static fixture f;
  px_err e = {0};
  if (cfg_preset("paper-knm", &f.c, &e) != PX_OK) return -1;
  f.c.run.duration_s = 2.0;
  f.c.mbd.step = CFG_MBD_ADAPTIVE;
  f.c.mbd.step_s = 5e-5;
  f.c.mbd.tol_rad_s2 = 1.0;
  f.c.mbd.min_step_s = 1e-7;
  if (terrain_build(&f.c.terrain, 2.0, &f.tr, &e) != PX_OK) return -1;
  *state = &f;
  return 0;
}

static int teardown(void **state) {
  fixture *f = *state;
  terrain_free(&f->tr);
  return 0;
}

static void run(const cfg_config *c, const terrain *tr, trace *m, run_stats *st) {
  px_err e = {0};
  trace_init(m);
  assert_int_equal(mbd_simulate(c, tr, trace_sink_memory(m), st, NULL, &e), PX_OK);
  assert_int_equal(m->n, 2001);
}

static void deterministic_on_grid(void **state) {
  fixture *f = *state;
  trace a, b;
  run_stats sa, sb;
  run(&f->c, &f->tr, &a, &sa);
  run(&f->c, &f->tr, &b, &sb);
  for (int j = 0; j < TR_NCOL; j++)
    assert_memory_equal(a.col[j], b.col[j], a.n * sizeof(double));
  assert_int_equal(sa.steps, sb.steps);
  for (size_t k = 0; k < a.n; k++)
    assert_true(a.col[TR_T][k] == (double)k / 1000.0);
  trace_free(&a);
  trace_free(&b);
}

static void statistics(void **state) {
  fixture *f = *state;
  trace a, b;
  run_stats sa, sb;
  run(&f->c, &f->tr, &a, &sa);
  cfg_config c = f->c;
  c.mbd.tol_rad_s2 = 0.1;
  run(&c, &f->tr, &b, &sb);
  for (int i = 0; i < 2; i++) {
    const run_stats *s = i ? &sb : &sa;
    assert_true(s->steps >= 2 * 2001);
    assert_true(s->rejected >= 0 && s->rejected < s->steps);
    assert_true(s->step_min_s >= 1e-7 && s->step_min_s <= s->step_max_s);
    assert_true(s->step_max_s <= 5e-5 * (1 + 1e-12));
    /* 1 ms / (20 2^j) */
    double r = log2(1e-3 / 20.0 / s->step_min_s);
    assert_true(fabs(r - round(r)) < 1e-9);
  }
  assert_true(sb.steps > sa.steps);
  assert_true(sb.step_min_s < sa.step_min_s);
  trace_free(&a);
  trace_free(&b);
}

static void near_analytic(void **state) {
  fixture *f = *state;
  analytic_equilibrium aeq;
  px_err e = {0};
  assert_int_equal(analytic_equilibrium_solve(&f->c.vehicle, 0.0, &aeq, &e), PX_OK);
  double x0[4] = {aeq.theta, aeq.phi, 0, 0};
  trace ref, m;
  trace_init(&ref);
  assert_int_equal(ref_analytic(&f->c, &f->tr, x0, &ref), PX_OK);
  run_stats st;
  run(&f->c, &f->tr, &m, &st);
  double pm, rm, pa, ra;
  ref_peak_rms(m.col[TR_THETA_DD], 0, m.n, &pm, &rm);
  ref_peak_rms(ref.col[TR_THETA_DD], 0, ref.n, &pa, &ra);
  assert_true(fabs(rm / ra - 1) < 0.01);
  trace_free(&ref);
  trace_free(&m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(deterministic_on_grid),
      cmocka_unit_test(statistics),
      cmocka_unit_test(near_analytic),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
