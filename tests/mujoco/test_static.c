/* mujoco_static: the settled state and every column of a row, against docs/model.md.
 *
 * - The settlement (MuJoCo's own relaxation and Newton on qacc = 0) against KINSOL on the
 *   paper's equations, and independently against the static equations written here from
 *   docs/model.md: at q' = 0, F A - m1 g A - m g (L/2) cos theta = 0 and
 *   F Lt sin beta - m1 g Lt sin beta - k phi = 0, F = kt (Y0 - z1), z1 from eq. (3).
 * - A row at a state away from rest, with velocities: theta'', phi'' against M(q) q'' = f of
 *   docs/model.md (the centripetal terms b_x, b_z included), x1 and z1 against eq. (2) and (3),
 *   the tyre force, the bar's torque, and a_z of the ride point x_p of a hull hinged at O,
 *   x_p (theta'' cos theta - theta'^2 sin theta), at the station (x_p = L) and at 1.7 m.
 * Every expected value is computed here from the config's parameters, never from mujoco/. */
#include "mjref.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <string.h>

/* the static generalized forces of docs/model.md at q' = 0, N m */
static void static_forces(const cfg_vehicle *p, double th, double ph, double Y, double f[2]) {
  double be = p->station[0].alpha + ph + th;
  double A = p->station[0].Lt * sin(be) + p->station[0].L * cos(th) + p->station[0].d * sin(th);
  double z1 = p->station[0].Lt * cos(p->station[0].alpha) - p->station[0].Lt * cos(be) +
              p->station[0].d * (1 - cos(th)) + p->station[0].L * sin(th);
  double F = p->station[0].kt * (Y - z1);
  f[0] = F * A - p->station[0].m1 * p->g * A - p->hull.m * p->g * 0.5 * p->station[0].L * cos(th);
  f[1] = F * p->station[0].Lt * sin(be) - p->station[0].m1 * p->g * p->station[0].Lt * sin(be) -
         p->station[0].k * ph;
}

static void settle_case(const char *preset, double Y0, double theta_deg, double phi_deg) {
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset(preset, &c, &e), PX_OK);
  terrain tr;
  assert_int_equal(mjref_flat(Y0, &tr), PX_OK);
  mujoco_station *s = NULL;
  mujoco_equilibrium eq;
  assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_OK);
  int rc = mujoco_settle(s, &eq, &e);
  if (rc) fail_msg("%s", e.msg);
  analytic_equilibrium aeq;
  assert_int_equal(analytic_equilibrium_solve(&c.vehicle, Y0, &aeq, &e), PX_OK);
  printf("  %s: theta %.12f deg (KINSOL %.12f), phi %.12f deg (KINSOL %.12f); %ld relaxation "
         "steps, %ld resets, %d Newton its, residual %.3g N m, omega^2 %.6g %.6g 1/s^2\n",
         preset, eq.theta * 180 / M_PI, aeq.theta * 180 / M_PI, eq.phi * 180 / M_PI,
         aeq.phi * 180 / M_PI, eq.relax_steps, eq.resets, eq.newton_its, eq.residual_Nm,
         eq.omega2_lo_s2, eq.omega2_hi_s2);
  /* KINSOL stops at residual_rel <= 1e-10 and MuJoCo's Newton at steps below 1e-12 rad:
     both are far inside 1e-9 rad, where the two sets of equations would show a difference */
  assert_true(fabs(eq.theta - aeq.theta) < 1e-9);
  assert_true(fabs(eq.phi - aeq.phi) < 1e-9);
  /* the branch: the station's stable rest state, read off docs/model.md's figures */
  if (!isnan(theta_deg)) {
    assert_true(fabs(eq.theta * 180 / M_PI - theta_deg) < 5e-3);
    assert_true(fabs(eq.phi * 180 / M_PI - phi_deg) < 5e-3);
  }
  double f[2], scale = c.vehicle.hull.m * c.vehicle.g * 0.5 * c.vehicle.station[0].L +
                       c.vehicle.station[0].m1 * c.vehicle.g * c.vehicle.station[0].L;
  static_forces(&c.vehicle, eq.theta, eq.phi, Y0, f);
  printf("  static equations at the result: %.3g, %.3g N m (scale %.4g N m)\n", f[0], f[1], scale);
  assert_true(fabs(f[0]) < 1e-9 * scale && fabs(f[1]) < 1e-9 * scale);
  assert_true(eq.omega2_lo_s2 > 0 && eq.omega2_hi_s2 > eq.omega2_lo_s2);
  /* the station rests there at t = 0 */
  double x[4];
  mujoco_coords(s, x);
  assert_true(x[0] == eq.theta && x[1] == eq.phi && x[2] == 0 && x[3] == 0);
  assert_true(mujoco_time(s) == 0.0);
  mujoco_free(s);
  terrain_free(&tr);
}

static void settle_presets(void **st) {
  (void)st;
  settle_case("paper-knm", 0.0, -1.212441, 14.739756);
  settle_case("paper-knm", 0.02, NAN, NAN);          /* the ground held 2 cm up */
  settle_case("paper", 0.0, -11.868295, 149.438002); /* the printed k: the arm swung over */
}

/* docs/model.md's M(q) q'' = f(q, q', Y) solved by Cramer's rule */
static void model_accel(const cfg_vehicle *p, const double x[4], double Y, double qdd[2],
                        double *z1o, double *x1o) {
  double th = x[0], ph = x[1], thd = x[2], phd = x[3], be = p->station[0].alpha + ph + th,
         bed = thd + phd;
  double A = p->station[0].Lt * sin(be) + p->station[0].L * cos(th) + p->station[0].d * sin(th);
  double B = p->station[0].Lt * cos(be) - p->station[0].L * sin(th) + p->station[0].d * cos(th);
  double bx = -p->station[0].Lt * sin(be) * bed * bed -
              (p->station[0].d * sin(th) + p->station[0].L * cos(th)) * thd * thd;
  double bz = p->station[0].Lt * cos(be) * bed * bed +
              (p->station[0].d * cos(th) - p->station[0].L * sin(th)) * thd * thd;
  double z1 = p->station[0].Lt * cos(p->station[0].alpha) - p->station[0].Lt * cos(be) +
              p->station[0].d * (1 - cos(th)) + p->station[0].L * sin(th);
  double x1 = p->station[0].Lt * sin(be) - p->station[0].Lt * sin(p->station[0].alpha) +
              p->station[0].d * sin(th) - p->station[0].L * (1 - cos(th));
  double F = p->station[0].kt * (Y - z1);
  double M11 = p->hull.I + p->station[0].m1 * (A * A + B * B);
  double M12 = p->station[0].m1 * p->station[0].Lt * (A * sin(be) + B * cos(be)),
         M22 = p->station[0].m1 * p->station[0].Lt * p->station[0].Lt;
  double f1 = -p->station[0].m1 * (bz * A + bx * B) + F * A - p->station[0].m1 * p->g * A -
              p->hull.m * p->g * 0.5 * p->station[0].L * cos(th);
  double f2 = -p->station[0].m1 * p->station[0].Lt * (bz * sin(be) + bx * cos(be)) +
              F * p->station[0].Lt * sin(be) -
              p->station[0].m1 * p->g * p->station[0].Lt * sin(be) - p->station[0].k * ph -
              p->station[0].ct * phd;
  double det = M11 * M22 - M12 * M12;
  qdd[0] = (f1 * M22 - M12 * f2) / det;
  qdd[1] = (M11 * f2 - M12 * f1) / det;
  *z1o = z1;
  *x1o = x1;
}

static int keep_first(void *user, const double row[TR_NCOL]) {
  double *r = user;
  if (isnan(r[0])) memcpy(r, row, TR_NCOL * sizeof *row);
  return 0;
}

static void row_columns(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  c.run.duration_s = 0.002;
  const cfg_vehicle *p = &c.vehicle;
  terrain tr;
  double Y = 0.013;
  assert_int_equal(mjref_flat(Y, &tr), PX_OK);
  const double states[4][4] = {{0.05, -0.3, 0.4, -7.0},
                               {-0.02, 0.2, -1.1, 12.0},
                               {-0.2, 2.6, 0.3, 3.0},
                               {0.05, -0.3, 0.4, -7.0}};
  for (int k = 0; k < 4; k++) {
    c.ride.point_x_m = k == 3 ? 1.7 : 0.0; /* the last: a ride point 1.7 m from O, not L */
    double xp = k == 3 ? 1.7 : p->station[0].L;
    mujoco_station *s = NULL;
    assert_int_equal(mujoco_create(&c, &tr, &s, &e), PX_OK);
    assert_int_equal(mujoco_set_state(s, 0.0, states[k], &e), PX_OK);
    double row[TR_NCOL];
    row[0] = NAN;
    trace_sink sink = {keep_first, row};
    assert_int_equal(mujoco_run(s, &c, sink, NULL, &e), PX_OK);
    double qdd[2], z1, x1;
    model_accel(p, states[k], Y, qdd, &z1, &x1);
    double az = xp * (qdd[0] * cos(states[k][0]) - states[k][2] * states[k][2] * sin(states[k][0]));
    printf("  state %d: theta'' %.12g (model.md %.12g), phi'' %.12g (%.12g), a_z %.12g (%.12g)\n",
           k, row[TR_THETA_DD], qdd[0], row[TR_PHI_DD], qdd[1], row[TR_AZ], az);
    for (int i = 0; i < 4; i++)
      assert_true(row[TR_THETA + i] == states[k][i]);
    assert_true(row[TR_T] == 0.0 && row[TR_Y] == Y);
    /* the arm's 1e-15 kg m^2 against m1 Lt^2 = 30.6 kg m^2 is below rounding */
    assert_true(fabs(row[TR_THETA_DD] - qdd[0]) < 1e-9 * (1 + fabs(qdd[0])));
    assert_true(fabs(row[TR_PHI_DD] - qdd[1]) < 1e-9 * (1 + fabs(qdd[1])));
    assert_true(fabs(row[TR_Z1] - z1) < 1e-12 && fabs(row[TR_X1] - x1) < 1e-12);
    assert_true(fabs(row[TR_FT] - p->station[0].kt * (Y - z1)) < 1e-5);
    assert_true(
        fabs(row[TR_TQ] + p->station[0].k * states[k][1] + p->station[0].ct * states[k][3]) < 1e-9);
    assert_true(fabs(row[TR_AZ] - az) < 1e-9 * (1 + fabs(az)));
    mujoco_free(s);
  }
  terrain_free(&tr);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(settle_presets),
      cmocka_unit_test(row_columns),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
