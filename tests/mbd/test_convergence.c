/* mbd_convergence: at [mbd] step = fixed the deviation from the analytic model falls at first
 * order (ODE's symplectic Euler) as the step is halved twice, and halving the arm's small rotary inertia
 * changes peak and RMS pitch acceleration far less than the agreement claimed. 5 s of the
 * measured 1.5-inch course (apg), paper-knm. */
#include "ref.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

typedef struct fixture {
  cfg_config c;
  terrain tr;
  trace ref;
} fixture;

static int setup(void **state) {
  static fixture f;
  px_err e = {0};
  if (cfg_preset("paper-knm", &f.c, &e) != PX_OK) return -1;
  f.c.run.duration_s = 5.0;
  if (terrain_build(&f.c.terrain, 5.0, &f.tr, &e) != PX_OK) return -1;
  analytic_equilibrium aeq;
  if (analytic_equilibrium_solve(&f.c.vehicle, 0.0, &aeq, &e) != PX_OK) return -1;
  double x0[4] = {aeq.theta, aeq.phi, 0, 0};
  trace_init(&f.ref);
  if (ref_analytic(&f.c, &f.tr, x0, &f.ref) != PX_OK) return -1;
  *state = &f;
  return 0;
}

static int teardown(void **state) {
  fixture *f = *state;
  trace_free(&f->ref);
  terrain_free(&f->tr);
  return 0;
}

static void run(const fixture *f, cfg_mbd_step mode, double step, double arm_inertia, trace *m) {
  cfg_config c = f->c;
  c.mbd.step = mode;
  c.mbd.step_s = step;
  c.mbd.arm_inertia_kgm2 = arm_inertia;
  px_err e = {0};
  trace_init(m);
  assert_int_equal(mbd_simulate(&c, &f->tr, trace_sink_memory(m), NULL, NULL, &e), PX_OK);
  assert_int_equal(m->n, f->ref.n);
}

static void first_order(void **state) {
  fixture *f = *state;
  double dev[3];
  for (int i = 0; i < 3; i++) {
    trace m;
    double h = 1e-4 / (double)(1 << i);
    run(f, CFG_MBD_FIXED, h, f->c.mbd.arm_inertia_kgm2, &m);
    dev[i] = ref_rms_diff(m.col[TR_THETA_DD], f->ref.col[TR_THETA_DD], 0, m.n);
    double pm, rm, pa, ra;
    ref_peak_rms(m.col[TR_THETA_DD], 0, m.n, &pm, &rm);
    ref_peak_rms(f->ref.col[TR_THETA_DD], 0, m.n, &pa, &ra);
    printf("  step %.3g s: RMS of theta'' - analytic %.5f rad/s^2; peak %+.4f %%, RMS %+.4f %%\n",
           h, dev[i], 100 * (pm - pa) / pa, 100 * (rm - ra) / ra);
    trace_free(&m);
  }
  double r1 = dev[0] / dev[1], r2 = dev[1] / dev[2];
  printf("  ratios per halving %.3f, %.3f (first order: 2)\n", r1, r2);
  assert_true(r1 > 1.7 && r1 < 2.4);
  assert_true(r2 > 1.7 && r2 < 2.4);
}

static void arm_inertia(void **state) {
  fixture *f = *state;
  trace a, b;
  double i0 = f->c.mbd.arm_inertia_kgm2;
  run(f, f->c.mbd.step, f->c.mbd.step_s, i0, &a); /* at the default step */
  run(f, f->c.mbd.step, f->c.mbd.step_s, 0.5 * i0, &b);
  double pa, ra, pb, rb;
  ref_peak_rms(a.col[TR_THETA_DD], 0, a.n, &pa, &ra);
  ref_peak_rms(b.col[TR_THETA_DD], 0, b.n, &pb, &rb);
  printf("  arm inertia %g -> %g kg m^2: peak theta'' %+.2e %%, RMS %+.2e %%\n", i0, 0.5 * i0,
         100 * (pb - pa) / pa, 100 * (rb - ra) / ra);
  /* a tenth of the claimed agreement (0.45 % peak, 0.33 % RMS) */
  assert_true(fabs(pb - pa) < 0.00045 * pa);
  assert_true(fabs(rb - ra) < 0.00033 * ra);
  trace_free(&a);
  trace_free(&b);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(first_order),
      cmocka_unit_test(arm_inertia),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
