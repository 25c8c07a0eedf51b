/* The ride point's acceleration in the two models' traces, each against the hinged-hull
 * kinematics written out here (point_az):
 *   a_z = x_p (theta_ddot cos(theta) - theta_dot^2 sin(theta)).
 * ode: the az_m_s2 column is the forward difference of the hull body's point velocity read
 * from ODE (mbd/simulate.c), a different computation from the same motion: it must match the
 * formula applied to the engine's own theta columns to O(h), h = 5e-5 s. analytic: the column
 * at a [ride] point_x_m other than L (scaled in integ_emit) against the formula at that point.
 * And a run's ride metrics: both models evaluated, within the default gates on paper-knm. */
#include "analytic.h"
#include "mbd.h"
#include "ride.h"
#include "run.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

static cfg_config c;
static run_result r;

/* z_p = x_p sin(theta), so z_p'' = x_p (theta'' cos(theta) - theta'^2 sin(theta)) */
static double point_az(double x_p, double th, double thd, double thdd) {
  return x_p * thdd * cos(th) - x_p * thd * thd * sin(th);
}

/* RMS of (column - formula at x_p) over RMS of the formula, from row 1 on */
static double rel_err(const trace *t, double x_p) {
  double se = 0, sr = 0;
  for (size_t i = 1; i < t->n; i++) {
    double f = point_az(x_p, t->col[TR_THETA][i], t->col[TR_THETA_D][i], t->col[TR_THETA_DD][i]);
    se += (t->col[TR_AZ][i] - f) * (t->col[TR_AZ][i] - f);
    sr += f * f;
  }
  return sqrt(se / sr);
}

static void point_acceleration_both_models(void **state) {
  (void)state;
  px_err e = {0};
  const char *sets[] = {"run.duration_s=4", "ride.point_x_m=2"};
  assert_int_equal(cfg_load("paper-knm", sets, 2, &c, &e), PX_OK);
  int st = run_both(&c, &r, &e);
  assert_true(st == PX_OK || st == PX_FAIL);
  double ea = rel_err(&r.model[0].out, 2.0), eo = rel_err(&r.model[1].out, 2.0);
  print_message("a_z against the formula at x = 2 m: analytic %.3g, ode %.3g (relative RMS)\n", ea,
                eo);
  assert_true(ea < 1e-12);
  assert_true(eo < 1e-5); /* measured 3.0e-7: O(h) of the forward difference */
  /* and not a copy: the ode column is not the formula to rounding */
  assert_true(eo > 1e-12);
  /* 4 s with start_s 3 leaves 1 s: evaluated */
  assert_true(r.ride.evaluated);
  assert_true(fabs(r.ride.point_x_m - 2.0) < 1e-15);
  run_free(&r);
}

static void ride_metrics_within_default_gates(void **state) {
  (void)state;
  px_err e = {0};
  const char *sets[] = {"run.duration_s=8"};
  assert_int_equal(cfg_load("paper-knm", sets, 1, &c, &e), PX_OK);
  assert_int_equal(run_both(&c, &r, &e), PX_OK);
  assert_true(r.ride.evaluated && r.ride.same_verdict);
  print_message(
      "paper-knm 8 s: Wk RMS %+.4f %%, We RMS %+.4f %%, VDV %+.4f %%, MTVV %+.4f %%, "
      "P %+.4f %%, shock %+.4f %%\n",
      100 * r.pair[0].ride_dev_rel[RUN_RIDE_WK_RMS], 100 * r.pair[0].ride_dev_rel[RUN_RIDE_WE_RMS],
      100 * r.pair[0].ride_dev_rel[RUN_RIDE_VDV], 100 * r.pair[0].ride_dev_rel[RUN_RIDE_MTVV],
      100 * r.pair[0].ride_dev_rel[RUN_RIDE_ABSORBED],
      100 * r.pair[0].ride_dev_rel[RUN_RIDE_SHOCK]);
  int nride = 0;
  for (size_t i = 0; i < r.pair[0].cmp.ncrit; i++)
    if (!strncmp(r.pair[0].cmp.crit[i].name, "ride_", 5)) {
      nride++;
      assert_true(r.pair[0].cmp.crit[i].pass);
    }
  assert_int_equal(nride, 7);
  /* a gate tighter than the measured deviation fails the run's verdict */
  run_free(&r);
  const char *tight[] = {"run.duration_s=8", "ride.absorbed_power_tol_rel=1e-6"};
  assert_int_equal(cfg_load("paper-knm", tight, 2, &c, &e), PX_OK);
  assert_int_equal(run_both(&c, &r, &e), PX_FAIL);
  run_free(&r);
}

/* the criterion `name` of pair 0 among those from index `from` on (NULL: none) */
static const cmp_criterion *ride_crit(const run_result *rr, size_t from, const char *name) {
  for (size_t i = from; i < rr->pair[0].cmp.ncrit; i++)
    if (!strcmp(rr->pair[0].cmp.crit[i].name, name)) return &rr->pair[0].cmp.crit[i];
  return NULL;
}

/* |H(j 2 pi f)| of Pradko-Lee, H(s) = 14.5 s (s + 44) / ((s + 63)(s^2 + 24 s + 750)), written
 * here from the formula (docs/ride.md), W^(1/2) per ft/s^2 */
static double pradko_mag(double f) {
  double w = 2 * M_PI * f;
  double num = 14.5 * w * hypot(w, 44.0);
  double den = hypot(w, 63.0) * hypot(750.0 - w * w, 24.0 * w);
  return num / den;
}

/* A bump at 2 m (0.36 s at 20 km/h) has died away long before the ride span t >= 3 s: both
 * models' ride metrics are numerically zero there (absorbed power about 1e-24 and 1e-20 W), and
 * their relative difference (+1.7e6 % on 60 s, +7.2e4 % on 10 s) failed the run before the
 * floor. Each gate's floor is its tolerance times the metric of the sinusoid a person just
 * perceives (ISO 2631-1 Annex C.3: 0.015 m/s^2 peak), computed here from that number alone. */
static void calm_tail_passes_by_the_floor(void **state) {
  (void)state;
  px_err e = {0};
  const char *sets[] = {"terrain.profile=bump", "run.duration_s=12"};
  assert_int_equal(cfg_load("paper-knm", sets, 2, &c, &e), PX_OK);
  assert_int_equal(run_both(&c, &r, &e), PX_OK);
  assert_true(r.ride.evaluated);
  const cmp_criterion *p = ride_crit(&r, 0, "ride_absorbed_power_w_rel");
  const cmp_criterion *s = ride_crit(&r, 0, "ride_shock_peak_g_rel");
  assert_non_null(p);
  assert_non_null(s);
  print_message(
      "calm tail: absorbed power %+.3g %% (floor %.3g W), shock %+.3g %% (floor %.3g g)\n",
      100 * p->value, p->abs_floor, 100 * s->value, s->abs_floor);
  /* the relative deviations are far outside their tolerances: the floor passes them */
  assert_true(fabs(p->value) > 10 * p->tolerance && p->pass);
  assert_true(fabs(s->value) > 10 * s->tolerance && s->pass);
  /* the floors from the perception sinusoid, independently */
  double hmax = 0;
  for (double f = 0.1; f < 100; f *= 1.0001)
    hmax = fmax(hmax, pradko_mag(f));
  double a_ft = 0.015 / 0.3048, p_seen = 0.5 * hmax * hmax * a_ft * a_ft;
  assert_true(fabs(p->abs_floor / (0.0066 * p_seen) - 1) < 1e-4);
  assert_true(fabs(s->abs_floor / (0.0045 * 0.015 / 9.80665) - 1) < 1e-12);
  const cmp_criterion *w = ride_crit(&r, 0, "ride_awz_rms_m_s2_rel");
  assert_true(fabs(w->abs_floor / (0.0033 * 0.015 / sqrt(2.0)) - 1) < 1e-12);
  const cmp_criterion *v = ride_crit(&r, 0, "ride_vdv_z_m_s175_rel");
  double T = r.ride.m[0].duration_s; /* 9 s: t >= 3 s of 12 s */
  assert_true(fabs(T - 9.0) < 2e-3);
  assert_true(fabs(v->abs_floor / (0.0033 * 0.015 * pow(3 * T / 8, 0.25)) - 1) < 1e-12);
  run_free(&r);
}

/* A model off by 5 % in torsion damping is a real ride difference: its ride gates fail though
 * the floor is there. The paper-knm run of the base damping gets, in its ode slot, the analytic
 * trace of a run with 1.05 x ct, and its ride gates are evaluated again: on the APG course and
 * over the bump itself (ride span from t = 0), a ride a person feels. */
static void damping_off_by_5_percent_fails(void **state) {
  (void)state;
  static cfg_config cb;
  static run_result rb;
  const char *cases[][4] = {{"run.duration_s=8", NULL, NULL, NULL},
                            {"terrain.profile=bump", "run.duration_s=4", "ride.start_s=0", NULL}};
  for (int k = 0; k < 2; k++) {
    px_err e = {0};
    const char *sets[4];
    int n = 0;
    while (n < 3 && cases[k][n])
      sets[n] = cases[k][n], n++;
    assert_int_equal(cfg_load("paper-knm", sets, (size_t)n, &c, &e), PX_OK);
    char more[96];
    snprintf(more, sizeof more, "station.torsion_damping_Nms_per_rad=%.17g",
             1.05 * c.vehicle.station[0].ct);
    sets[n] = more;
    assert_int_equal(cfg_load("paper-knm", sets, (size_t)n + 1, &cb, &e), PX_OK);
    assert_true(run_both(&c, &r, &e) == PX_OK);
    int st = run_both(&cb, &rb, &e);
    assert_true(st == PX_OK || st == PX_FAIL);
    trace tmp = r.model[1].out; /* the 5 %-damped analytic model as the ode's trace */
    r.model[1].out = rb.model[0].out;
    rb.model[0].out = tmp;
    size_t from = r.pair[0].cmp.ncrit;
    assert_int_equal(run_ride_evaluate(&r, &e), PX_OK);
    /* the floor decides nothing here: every gate passes exactly when its relative rule does,
       and the Wk RMS gate fails */
    int nfail = 0;
    for (size_t i = from; i < r.pair[0].cmp.ncrit; i++) {
      const cmp_criterion *q = &r.pair[0].cmp.crit[i];
      if (!strcmp(q->name, "ride_same_verdict")) continue;
      print_message("%s, 5 %% more damping: %s %+.3f %% (tolerance %.2f %%, floor %.3g %s): %s\n",
                    k ? "bump" : "APG", q->name, 100 * q->value, 100 * q->tolerance, q->abs_floor,
                    q->abs_floor_unit, q->pass ? "pass" : "FAIL");
      assert_int_equal(q->pass, fabs(q->value) <= q->tolerance);
      nfail += !q->pass;
    }
    assert_false(ride_crit(&r, from, "ride_awz_rms_m_s2_rel")->pass);
    assert_true(nfail >= 1);
    assert_int_equal(r.verdict, PX_FAIL);
    run_free(&r);
    run_free(&rb);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(point_acceleration_both_models),
      cmocka_unit_test(ride_metrics_within_default_gates),
      cmocka_unit_test(calm_tail_passes_by_the_floor),
      cmocka_unit_test(damping_off_by_5_percent_fails),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
