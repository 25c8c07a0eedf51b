/* The settlement's cost does not grow with the tyre stiffness, and it keeps its branch.
 *
 * Oracles, none of them the solver's own figures:
 *  - the static residual f(q) = 0 of eq. (1) and (4), evaluated here, at the rounding floor of
 *    a tyre force kt (Y - z1) (eps kt times the station's lengths, times its lever);
 *  - the rigid-tyre limit: as kt grows the rest state converges (kt = 1e12 and 1e14 agree to
 *    1e-8 rad), on the same branch as the soft tyre (paper-knm: phi near +14.7 deg; the
 *    printed k: the arm swung over to +149 deg, never the saddle near -44 deg);
 *  - the cost: a fixed-step RK4 release needs about settle_s * sqrt(kt/m1) / 0.5 steps; the
 *    release (RK4 while that step is >= 1e-4 s, BDF below) takes fewer than 20000 whatever
 *    kt, and no more at 1e14 than 4 times as many as at 1e8;
 *  - the absurd stations (kt = 1e15 N/m, m1 = 1e-12 kg, m = 1e-12 kg, Lt = 1e6 m,
 *    L = 1e-9 m) end with a result that passes the residual oracle or with PX_ERUN and one
 *    "equilibrium: " message; ctest's timeout catches a hang (the old release ran for hours).
 */
#include "analytic.h"
#include "config.h"

#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

static cfg_config cfg;

static int load3(const char *preset, const char *set1, const char *set2, const char *set3) {
  px_err err = {0};
  const char *sets[3] = {set1, set2, set3};
  int rc = cfg_load(preset, sets, set3 ? 3 : set2 ? 2 : set1 ? 1 : 0, &cfg, &err);
  if (rc) fprintf(stderr, "load %s %s: %s\n", preset, set1 ? set1 : "", err.msg);
  return rc;
}

static int load2(const char *preset, const char *set1, const char *set2) {
  return load3(preset, set1, set2, NULL);
}

static int load(const char *preset, const char *set1) {
  return load2(preset, set1, NULL);
}

/* max |f| at rest over its rounding floor plus the solver's relative acceptance */
static double residual_ratio(const cfg_vehicle *s, const analytic_equilibrium *eq) {
  double q[2] = {eq->theta, eq->phi}, zero[2] = {0, 0}, f[2];
  analytic_forces(s, q, zero, eq->Y0, f);
  double arm = s->station[0].L + s->station[0].Lt + s->station[0].d;
  double ref = s->hull.m * s->g * 0.5 * s->station[0].L + s->station[0].m1 * s->g * s->station[0].L;
  double floor = 1e-9 * ref + 64.0 * DBL_EPSILON * s->station[0].kt * arm * arm;
  return fmax(fabs(f[0]), fabs(f[1])) / floor;
}

/* kt is set by hand past cfg_load: the solver is tested beyond the key table's 1e11 N/m */
static void one(const char *preset, double kt, analytic_equilibrium *eq) {
  assert_int_equal(load(preset, NULL), 0);
  cfg.vehicle.station[0].kt = kt;
  px_err err = {0};
  int rc = analytic_equilibrium_solve(&cfg.vehicle, 0.0, eq, &err);
  if (rc) fprintf(stderr, "%s kt %g: %s\n", preset, kt, err.msg);
  assert_int_equal(rc, PX_OK);
  double old_steps = eq->settle_s * sqrt(kt / cfg.vehicle.station[0].m1) / 0.5;
  printf("%-9s kt %8.0e: theta %+.10f deg, phi %+.10f deg, residual/floor %.2g, release "
         "steps %ld (RK4 at the old stable step: %.3g)\n",
         preset, kt, eq->theta * 180 / M_PI, eq->phi * 180 / M_PI, residual_ratio(&cfg.vehicle, eq),
         eq->release_steps, old_steps);
  assert_true(residual_ratio(&cfg.vehicle, eq) < 1.0);
  assert_true(eq->stable);
  assert_true(eq->release_steps > 0 && eq->release_steps < 20000);
}

static void stiff_tyre_branch(void **state, const char *preset, double lo_deg, double hi_deg) {
  (void)state;
  static const double kts[] = {1e6, 1e8, 1e10, 1e12, 1e13, 1e14};
  analytic_equilibrium eq[6];
  for (int i = 0; i < 6; i++) {
    one(preset, kts[i], &eq[i]);
    double phi_deg = eq[i].phi * 180 / M_PI;
    assert_true(phi_deg > lo_deg && phi_deg < hi_deg);
  }
  /* the rigid-tyre limit: converged, and on the soft tyre's branch */
  assert_true(fabs(eq[5].phi - eq[3].phi) < 1e-8 && fabs(eq[5].theta - eq[3].theta) < 1e-8);
  /* the cost does not grow with kt (sqrt(kt/m1) grows 1000-fold from 1e8 to 1e14) */
  assert_true(eq[5].release_steps <= 4 * eq[1].release_steps);
}

static void knm_stiff_tyre(void **state) {
  stiff_tyre_branch(state, "paper-knm", 10.0, 20.0);
}

/* the printed k: the arm swings over to +149 deg; the saddle near -44 deg is never returned */
static void printed_stiff_tyre(void **state) {
  stiff_tyre_branch(state, "paper", 140.0, 160.0);
}

/* stations far outside the key table (which refuses them at load, tests/hardening/
 * test_guard.c), set by hand: the solver still ends each with a rest state or one line */
static void absurd_stations(void **state) {
  (void)state;
  static const struct {
    const char *what;
    double *field, value;
  } sets[] = {
      {"kt = 1e15 N/m", &cfg.vehicle.station[0].kt, 1e15},
      {"m1 = 1e-12 kg", &cfg.vehicle.station[0].m1, 1e-12},
      {"m = 1e-12 kg", &cfg.vehicle.hull.m, 1e-12},
      {"Lt = 1e6 m", &cfg.vehicle.station[0].Lt, 1e6},
      {"L = 1e-9 m", &cfg.vehicle.station[0].L, 1e-9},
      {"kt = 1e11 N/m", &cfg.vehicle.station[0].kt, 1e11},
  };
  for (size_t i = 0; i < sizeof sets / sizeof *sets; i++) {
    assert_int_equal(load("paper-knm", NULL), 0);
    *sets[i].field = sets[i].value;
    analytic_equilibrium eq;
    px_err err = {0};
    int rc = analytic_equilibrium_solve(&cfg.vehicle, 0.0, &eq, &err);
    printf("%-38s -> %s\n", sets[i].what, rc ? err.msg : "a stable rest state");
    if (rc == PX_OK) {
      assert_true(residual_ratio(&cfg.vehicle, &eq) < 1.0);
      assert_true(eq.stable);
    } else {
      assert_int_equal(rc, PX_ERUN);
      assert_non_null(strstr(err.msg, "equilibrium: "));
      assert_null(strchr(err.msg, '\n'));
    }
  }
  /* kt = 1e11 (the key table's largest) used to fail "did not come to rest within 2000 s" at
   * speeds of 1e-11 rad/s; it loads with a [mujoco] step_s MuJoCo's rk4 holds on that hop and
   * an ODE step_s below its bound (the defaults 1 ms and 1e-4 s are refused at load,
   * docs/config.md "Steps the station can run at") */
  assert_int_equal(load3("paper-knm", "station.tire_stiffness_N_per_m=1e11", "mujoco.step_s=5e-5",
                         "mbd.step_s=5e-5"),
                   0);
  analytic_equilibrium eq;
  assert_int_equal(analytic_equilibrium_solve(&cfg.vehicle, 0.0, &eq, NULL), PX_OK);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(knm_stiff_tyre),
      cmocka_unit_test(printed_stiff_tyre),
      cmocka_unit_test(absurd_stations),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
