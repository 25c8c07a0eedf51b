/* mujoco_dynamic: MuJoCo at its defaults against the analytic model, through the compare
 * module's default gates (the verdict pitchx run gives): the paper's point (paper-knm, 30 s
 * over the built-in 1.5-inch course at 20 km/h), the KRC 1-inch course at 25 km/h whole (the
 * case where ODE needs 6.25e-6 s steps), a 50 mm bump, and the printed reading at 2.5e-4 s. The default step_s is the largest
 * that passes each of them with a margin of at least 2 on every criterion (docs/mujoco.md), the
 * ride gates of pitchx run included (ISO 2631-1 metrics of a_z and theta'', ride/). */
#include "mjref.h"
#include "ride.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <string.h>

/* The ride gates pitchx run adds ([ride] tolerances on |mujoco - analytic| / |analytic|, and the
 * same 6 W and 2.5 g verdicts): the smallest margin over them */
static double ride_margin(const cfg_config *c, const trace *a, const trace *m) {
  ride_metrics ra, rm;
  char why[256];
  double dt = 1.0 / c->run.output_hz;
  if (ride_compute(a->col[TR_AZ], a->col[TR_THETA_DD], a->n, dt, c->ride.start_s, &ra, why,
                   sizeof why))
    fail_msg("ride (analytic): %s", why);
  if (ride_compute(m->col[TR_AZ], m->col[TR_THETA_DD], m->n, dt, c->ride.start_s, &rm, why,
                   sizeof why))
    fail_msg("ride (mujoco): %s", why);
  const cfg_ride *r = &c->ride;
  const double ref[6] = {ra.wk.rms,  ra.we.rms,     ra.wk.vdv,
                         ra.wk.mtvv, ra.absorbed_w, ra.shock_peak_m_s2};
  const double got[6] = {rm.wk.rms,  rm.we.rms,     rm.wk.vdv,
                         rm.wk.mtvv, rm.absorbed_w, rm.shock_peak_m_s2};
  const double tol[6] = {r->wk_rms_tol_rel, r->we_rms_tol_rel,   r->vdv_tol_rel,
                         r->mtvv_tol_rel,   r->absorbed_tol_rel, r->shock_tol_rel};
  double mm = INFINITY;
  for (int i = 0; i < 6; i++) {
    double rel = fabs(got[i] - ref[i]) / fabs(ref[i]);
    if (tol[i] > 0) mm = fmin(mm, rel > 0 ? tol[i] / rel : INFINITY);
  }
  assert_int_equal(ra.absorbed_above_limit, rm.absorbed_above_limit);
  assert_int_equal(ra.shock_above_limit, rm.shock_above_limit);
  printf("    ride: Wk RMS %.6g / %.6g m/s^2, MTVV %.6g / %.6g, shock %.6g / %.6g (analytic / "
         "mujoco); smallest ride margin %.3g\n",
         ra.wk.rms, rm.wk.rms, ra.wk.mtvv, rm.wk.mtvv, ra.shock_peak_m_s2, rm.shock_peak_m_s2, mm);
  return mm;
}

static void agree(const char *what, cfg_config *c, double min_margin) {
  px_err e = {0};
  terrain tr;
  assert_int_equal(terrain_resolve_run(c, &e), PX_OK); /* the whole course when asked */
  assert_int_equal(terrain_build(&c->terrain, c->run.duration_s, &tr, &e), PX_OK);
  trace a, m;
  trace_init(&a);
  trace_init(&m);
  if (mjref_analytic(c, &tr, &a, &e)) fail_msg("analytic: %s", e.msg);
  run_stats st;
  if (mjref_mujoco(c, &tr, &m, NULL, &st, &e)) fail_msg("mujoco: %s", e.msg);
  cmp_result r;
  int rc = mjref_compare(c, &a, &m, &r);
  const char *which = "";
  double mm = mjref_min_margin(&r, &which);
  printf("  %s: %zu rows, %ld steps; theta'' NRMSE %.4g %%; smallest margin %.3g: %s\n", what, m.n,
         st.steps, 100 * mjref_nrmse(&r, "theta_ddot_rad_s2"), mm, which);
  assert_int_equal(rc, PX_OK);
  assert_true(mm >= min_margin);
  if (m.n * 1.0 / c->run.output_hz > c->ride.start_s + 1.0) {
    assert_true(ride_margin(c, &a, &m) >= min_margin);
  }
  cmp_result_free(&r);
  trace_free(&a);
  trace_free(&m);
  terrain_free(&tr);
}

static void paper_point(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  agree("paper-knm 30 s", &c, 2.0);
}

static void krc_1in(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  const char *sets[] = {"terrain.profile=krc-1in", "terrain.speed_kmh=25", "run.distance_m=0"};
  assert_int_equal(cfg_load("paper-knm", sets, 3, &c, &e), PX_OK);
  assert_true(c.run.whole_course);
  agree("krc-1in 25 km/h whole course", &c, 2.0);
}

static void bump(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  const char *sets[] = {"terrain.profile=bump", "run.duration_s=3"};
  assert_int_equal(cfg_load("paper-knm", sets, 2, &c, &e), PX_OK);
  agree("bump 50 mm, 3 s", &c, 2.0);
}

/* The printed reading (k = 10.05 N m/rad, the arm swung over past the horizontal): at its
 * default 1 ms MuJoCo leaves the analytic tube at 29.913 s (the ODE model at 29.891 s); at
 * 2.5e-4 s the two agree over the whole 30 s, so a triangle can say the ODE model parts first
 * (docs/mujoco.md). */
static void printed_reading(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  const char *sets[] = {"mujoco.step_s=2.5e-4"};
  assert_int_equal(cfg_load("paper", sets, 1, &c, &e), PX_OK);
  agree("paper (printed k) 30 s at 2.5e-4 s", &c, 2.0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(paper_point),
      cmocka_unit_test(krc_1in),
      cmocka_unit_test(bump),
      cmocka_unit_test(printed_reading),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
