/* mbd_tolerance: what the adaptive, centred step converges to, and how (docs/mbd.md, "Adaptive
 * step", "Tolerance and the floor"). Paper-knm; a 50 mm bump (3 s) and krc-1in at 25 km/h over
 * 32 m from x = 268 m (4.6 s, the envelope test's window: the 7 to 8 cm steps that set off the
 * wheel hop). The reference of each is the ODE model itself at a uniform centred step of
 * 5e-6 s (tol_rad_s2 1e9: no refinement), not the analytic model:
 *  - on the bump the uniform centred step is second order against it: halving 1e-4 -> 5e-5 ->
 *    2.5e-5 s divides the RMS theta'' difference by 2^p, p in [1.6, 2.4] (measured 3.6, 4.0
 *    against a 2.5e-6 s reference);
 *  - on krc-1in, halving the tolerance 40 -> 20 -> 10 -> 5 rad/s^2 (the default 10) divides
 *    the difference by 1.5 to 2.8 each time (measured 2.37, 1.69, 2.0: halving the tolerance
 *    halves the deviation: the estimate e ~ h |delta a| is h^2 for the centred step, whose
 *    error is h^2 too);
 *  - the floor against the analytic model there is a model difference, not step error: the
 *    centred limit (1e-5 s, within 2 % of the 5e-6 s reference's deviation) deviates from the
 *    analytic model (cvode-bdf, rtol 1e-11) by 0.125 rad/s^2 RMS, and halving the arm's rotary
 *    inertia (1e-3 kg m^2, which the analytic model's point-mass wheel lacks) halves it (ratio
 *    in [1.8, 2.2], measured 2.02).
 * Seen failing: with the damper reading the stored (half-step-old) rate all three fail (the
 * bump's ratios 2.12, 2.25: first order; krc-1in 6.3 to 8.3 rad/s^2, not falling; the floor
 * ratio 0.88). */
#include "ref.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <cmocka.h>

typedef struct fixture {
  cfg_config c;
  terrain tr;
  trace ref; /* the ODE model at a uniform centred 5e-6 s */
} fixture;

static fixture bump, krc;

/* the ODE model of c at step_s h, tolerance tol (1e9: uniform) and arm inertia j into m */
static void ode(const fixture *f, double h, double tol, double j, trace *m) {
  cfg_config c = f->c;
  c.mbd.step = CFG_MBD_ADAPTIVE;
  c.mbd.step_s = h;
  c.mbd.tol_rad_s2 = tol;
  c.mbd.arm_inertia_kgm2 = j;
  px_err e = {0};
  trace_init(m);
  assert_int_equal(mbd_simulate(&c, &f->tr, trace_sink_memory(m), NULL, NULL, &e), PX_OK);
}

static int make(fixture *f, const char *const *sets, int nsets) {
  px_err e = {0};
  if (cfg_load("paper-knm", sets, nsets, &f->c, &e) != PX_OK) {
    fprintf(stderr, "%s\n", e.msg);
    return -1;
  }
  if (terrain_build(&f->c.terrain, f->c.run.duration_s, &f->tr, &e) != PX_OK) return -1;
  ode(f, 5e-6, 1e9, f->c.mbd.arm_inertia_kgm2, &f->ref);
  return 0;
}

static int setup(void **state) {
  (void)state;
  const char *b[] = {"terrain.profile=bump", "run.duration_s=3"};
  const char *k[] = {"terrain.profile=krc-1in", "terrain.speed_kmh=25", "terrain.start_m=268",
                     "run.distance_m=32"};
  return make(&bump, b, 2) || make(&krc, k, 4) ? -1 : 0;
}

static int teardown(void **state) {
  (void)state;
  fixture *fs[2] = {&bump, &krc};
  for (int i = 0; i < 2; i++) {
    trace_free(&fs[i]->ref);
    terrain_free(&fs[i]->tr);
  }
  return 0;
}

/* RMS theta'' difference of the ODE model at (h, tol) from f's reference */
static double dev(const fixture *f, double h, double tol) {
  trace m;
  ode(f, h, tol, f->c.mbd.arm_inertia_kgm2, &m);
  assert_int_equal(m.n, f->ref.n);
  double d = ref_rms_diff(m.col[TR_THETA_DD], f->ref.col[TR_THETA_DD], 0, m.n);
  trace_free(&m);
  return d;
}

static void bump_centred_second_order(void **state) {
  (void)state;
  double d[3];
  for (int i = 0; i < 3; i++)
    d[i] = dev(&bump, 1e-4 / (double)(1 << i), 1e9);
  printf("  bump, uniform centred 1e-4, 5e-5, 2.5e-5 s: %.3g %.3g %.3g rad/s^2 (ratios %.2f "
         "%.2f)\n",
         d[0], d[1], d[2], d[0] / d[1], d[1] / d[2]);
  for (int i = 0; i < 2; i++)
    assert_true(d[i] / d[i + 1] > pow(2, 1.6) && d[i] / d[i + 1] < pow(2, 2.4));
}

static void krc_tolerance_halving(void **state) {
  (void)state;
  const double tol[4] = {40, 20, 10, 5};
  double d[4];
  for (int i = 0; i < 4; i++)
    d[i] = dev(&krc, 1e-4, tol[i]);
  printf("  krc-1in 25 km/h, tol 40, 20, 10, 5: %.3g %.3g %.3g %.3g rad/s^2\n", d[0], d[1], d[2],
         d[3]);
  for (int i = 0; i < 3; i++)
    assert_true(d[i] / d[i + 1] > 1.5 && d[i] / d[i + 1] < 2.8);
}

static void krc_floor_is_arm_inertia(void **state) {
  (void)state;
  cfg_config c = krc.c;
  c.analytic.integrator = CFG_INT_CVODE_BDF;
  c.analytic.rtol = 1e-11;
  c.analytic.atol = 1e-13;
  double j = krc.c.mbd.arm_inertia_kgm2;
  trace a, m1, m2;
  ode(&krc, 1e-5, 1e9, j, &m1);
  ode(&krc, 1e-5, 1e9, 0.5 * j, &m2);
  /* the analytic model from its own rest state on the course's height at the start */
  analytic_equilibrium aeq;
  px_err e = {0};
  assert_int_equal(analytic_equilibrium_solve(&c.vehicle, m1.col[TR_Y][0], &aeq, &e), PX_OK);
  double x0[4] = {aeq.theta, aeq.phi, 0, 0};
  trace_init(&a);
  assert_int_equal(ref_analytic(&c, &krc.tr, x0, &a), PX_OK);
  assert_int_equal(a.n, m1.n);
  double d1 = ref_rms_diff(m1.col[TR_THETA_DD], a.col[TR_THETA_DD], 0, a.n);
  double d2 = ref_rms_diff(m2.col[TR_THETA_DD], a.col[TR_THETA_DD], 0, a.n);
  double conv = ref_rms_diff(m1.col[TR_THETA_DD], krc.ref.col[TR_THETA_DD], 0, a.n);
  printf("  krc-1in against the analytic model: %.4g rad/s^2 at J, %.4g at J/2 (ratio %.3f); "
         "1e-5 s against 5e-6 s %.3g\n",
         d1, d2, d1 / d2, conv);
  assert_true(conv < 0.02 * d1);
  assert_true(d1 / d2 > 1.8 && d1 / d2 < 2.2);
  trace_free(&a);
  trace_free(&m1);
  trace_free(&m2);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(bump_centred_second_order),
      cmocka_unit_test(krc_tolerance_halving),
      cmocka_unit_test(krc_floor_is_arm_inertia),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
