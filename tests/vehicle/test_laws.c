/* The constitutive laws of vehicle.h against values computed by hand: the paper-knm station's
 * tyre (kt = 8000 kN/m) and torsion bar (k = 10.05 kN m/rad, c = 1 kN m s/rad), at a
 * compression, a stretch and a contact just closed; and the energy is the force's potential. */
#include "vehicle.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#define KT 8.0e6   /* N/m */
#define KB 10.05e3 /* N m/rad */
#define CB 1.0e3   /* N m s/rad */

static void near(double got, double want) {
  double tol = 1e-12 * fmax(1.0, fabs(want));
  if (!(fabs(got - want) <= tol)) fail_msg("got %.17g, want %.17g", got, want);
}

static void tire_force_bilateral_and_unilateral(void **state) {
  (void)state;
  /* compressed 10 mm: 8e6 * 0.01 = 80 kN up, either law */
  near(vehicle_tire_force(KT, CFG_TIRE_BILATERAL, 0.01), 80000.0);
  near(vehicle_tire_force(KT, CFG_TIRE_UNILATERAL, 0.01), 80000.0);
  /* stretched 2 mm: the paper's bilateral spring pulls the wheel down with 16 kN; a unilateral
     tyre has lifted off */
  near(vehicle_tire_force(KT, CFG_TIRE_BILATERAL, -0.002), -16000.0);
  assert_true(vehicle_tire_force(KT, CFG_TIRE_UNILATERAL, -0.002) == 0.0);
  assert_true(vehicle_tire_force(KT, CFG_TIRE_UNILATERAL, 0.0) == 0.0);
  /* the external definitions of vehicle.c give the same */
  double (*f)(double, cfg_tire, double) = vehicle_tire_force;
  near(f(KT, CFG_TIRE_UNILATERAL, 0.025), 200000.0);
}

static void tire_stiffness_is_zero_only_while_lifted_off(void **state) {
  (void)state;
  near(vehicle_tire_stiffness(KT, CFG_TIRE_BILATERAL, -0.002), KT);
  near(vehicle_tire_stiffness(KT, CFG_TIRE_UNILATERAL, 0.01), KT);
  near(vehicle_tire_stiffness(KT, CFG_TIRE_UNILATERAL, 0.0), KT); /* contact just closed */
  assert_true(vehicle_tire_stiffness(KT, CFG_TIRE_UNILATERAL, -1e-9) == 0.0);
}

static void tire_energy_is_the_force_potential(void **state) {
  (void)state;
  /* 8e6 * 0.01^2 / 2 = 400 J; 8e6 * 0.002^2 / 2 = 16 J stretched (bilateral), 0 lifted off */
  near(vehicle_tire_energy(KT, CFG_TIRE_BILATERAL, 0.01), 400.0);
  near(vehicle_tire_energy(KT, CFG_TIRE_UNILATERAL, 0.01), 400.0);
  near(vehicle_tire_energy(KT, CFG_TIRE_BILATERAL, -0.002), 16.0);
  assert_true(vehicle_tire_energy(KT, CFG_TIRE_UNILATERAL, -0.002) == 0.0);
  /* dV/d(delta) = F by a central difference, both laws, on both sides of contact */
  const double d[] = {-0.003, 0.004};
  for (int law = 0; law < 2; law++) {
    for (int i = 0; i < 2; i++) {
      double h = 1e-7;
      double dv = (vehicle_tire_energy(KT, (cfg_tire)law, d[i] + h) -
                   vehicle_tire_energy(KT, (cfg_tire)law, d[i] - h)) /
                  (2.0 * h);
      double F = vehicle_tire_force(KT, (cfg_tire)law, d[i]);
      if (!(fabs(dv - F) <= 1e-5 * fmax(1.0, fabs(F))))
        fail_msg("law %d, delta %g: dV/ddelta %.9g, F %.9g", law, d[i], dv, F);
    }
  }
}

static void torsion_bar_and_damper(void **state) {
  (void)state;
  /* phi = 0.5 rad, phi' = -0.2 rad/s: k phi = 5025 N m, c phi' = -200 N m,
     T = -(5025 - 200) = -4825 N m; V = 10050 * 0.25 / 2 = 1256.25 J */
  near(vehicle_torsion_spring(KB, 0.5), 5025.0);
  near(vehicle_torsion_damper(CB, -0.2), -200.0);
  near(vehicle_torsion_torque(KB, CB, 0.5, -0.2), -4825.0);
  near(vehicle_torsion_energy(KB, 0.5), 1256.25);
  /* the damper alone, at rebound: phi' = 1.5 rad/s gives -1500 N m */
  near(vehicle_torsion_torque(KB, CB, 0.0, 1.5), -1500.0);
  /* the bar alone: phi = -0.1 rad gives +1005 N m */
  near(vehicle_torsion_torque(KB, 0.0, -0.1, 3.0), 1005.0);
  /* dV/dphi = k phi = -T at rest */
  double h = 1e-6;
  double dv = (vehicle_torsion_energy(KB, 0.3 + h) - vehicle_torsion_energy(KB, 0.3 - h)) / (2 * h);
  if (!(fabs(dv + vehicle_torsion_torque(KB, CB, 0.3, 0.0)) <= 1e-6 * 3015.0))
    fail_msg("dV/dphi %.9g, -T %.9g", dv, -vehicle_torsion_torque(KB, CB, 0.3, 0.0));
}

/* paper-recoil's pulse: fire at 2 s, 5 ms rise to 200 kN, 40 ms in all */
static cfg_ext_load paper_recoil(void) {
  cfg_ext_load l = {0};
  l.kind = CFG_LOAD_RECOIL_PULSE;
  l.x_m = 1.5;
  l.z_m = 1.2;
  l.u.recoil.fire_time_s = 2.0;
  l.u.recoil.rise_s = 0.005;
  l.u.recoil.duration_s = 0.040;
  l.u.recoil.peak_force_N = 2e5;
  l.u.recoil.elevation_rad = 0.0;
  return l;
}

/* F_R by hand: 0 before 2 s; on the rise 2e5 (t - 2) / 0.005, so 40 kN at 2.001 s and 100 kN
 * at 2.0025 s; 200 kN held from 2.005 s to just before 2.04 s; 0 from 2.04 s */
static void recoil_force_by_hand(void **state) {
  (void)state;
  cfg_ext_load l = paper_recoil();
  assert_true(vehicle_recoil_force(&l, 0.0) == 0.0);
  assert_true(vehicle_recoil_force(&l, 1.999999) == 0.0);
  near(vehicle_recoil_force(&l, 2.0), 0.0);
  near(vehicle_recoil_force(&l, 2.001), 40000.0);
  near(vehicle_recoil_force(&l, 2.0025), 100000.0);
  near(vehicle_recoil_force(&l, 2.005), 200000.0);
  near(vehicle_recoil_force(&l, 2.02), 200000.0);
  near(vehicle_recoil_force(&l, 2.039999), 200000.0);
  assert_true(vehicle_recoil_force(&l, 2.04) == 0.0); /* right-continuous at the drop */
  assert_true(vehicle_recoil_force(&l, 5.0) == 0.0);
  /* within a step that ends on the drop the hold is seen at its end (the piece of the
     step's midpoint), and the rise's formula at a step's end on t1 gives the peak */
  near(vehicle_recoil_force_in(&l, 2.04, 2.0395), 200000.0);
  assert_true(vehicle_recoil_force_in(&l, 2.04, 2.0405) == 0.0);
  near(vehicle_recoil_force_in(&l, 2.005, 2.0045), 200000.0);
  assert_int_equal(vehicle_recoil_piece(&l, 1.0), 0);
  assert_int_equal(vehicle_recoil_piece(&l, 2.003), 1);
  assert_int_equal(vehicle_recoil_piece(&l, 2.03), 2);
  assert_int_equal(vehicle_recoil_piece(&l, 2.05), 3);
  /* the corners in turn, then none */
  near(vehicle_recoil_next_corner(&l, 0.0, 1e-9), 2.0);
  near(vehicle_recoil_next_corner(&l, 2.0, 1e-9), 2.005);
  near(vehicle_recoil_next_corner(&l, 2.005, 1e-9), 2.04);
  assert_true(isinf(vehicle_recoil_next_corner(&l, 2.04, 1e-9)));
}

/* the closed-form impulse, by hand and against a numerical quadrature of the law:
 * 2e5 (0.040 - 0.0025) = 7500 N s; composite Simpson on each piece between the corners (the
 * law is a polynomial of degree <= 1 on each, so the quadrature is exact to rounding), and a
 * plain midpoint sum over 1 us cells across the whole pulse (its corners on cell edges) */
static void recoil_impulse_is_the_integral(void **state) {
  (void)state;
  cfg_ext_load l = paper_recoil();
  near(vehicle_recoil_impulse(&l), 7500.0);
  const double edge[] = {1.9, 2.0, 2.005, 2.04, 2.1};
  double simpson = 0.0;
  for (int p = 0; p < 4; p++) {
    int n = 100;
    double a = edge[p], b = edge[p + 1], h = (b - a) / n, s = 0.0;
    for (int i = 0; i <= n; i++) {
      double t = a + i * h, w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      s += w * vehicle_recoil_force_in(&l, t, 0.5 * (a + b));
    }
    simpson += s * h / 3.0;
  }
  if (!(fabs(simpson - 7500.0) <= 1e-9 * 7500.0)) fail_msg("Simpson %.17g, want 7500", simpson);
  double mid = 0.0;
  for (long i = 0; i < 200000; i++) { /* 1.9 s to 2.1 s in 1 us cells */
    double t = 1.9 + (i + 0.5) * 1e-6;
    mid += vehicle_recoil_force(&l, t) * 1e-6;
  }
  if (!(fabs(mid - 7500.0) <= 1e-6 * 7500.0)) fail_msg("midpoint %.17g, want 7500", mid);
  /* the impulse up to t, G(t), by hand: 2e5 0.003^2 / (2 0.005) = 180 N s at 2.003 s (on the
     rise), 2e5 (0.0025 + 0.015) = 3500 N s at 2.02 s (the hold), 7500 N s from 2.04 s; and a
     window across a corner against the midpoint sum above's own cells */
  near(vehicle_recoil_impulse_to(&l, 1.9), 0.0);
  near(vehicle_recoil_impulse_to(&l, 2.003), 180.0);
  near(vehicle_recoil_impulse_to(&l, 2.02), 3500.0);
  near(vehicle_recoil_impulse_to(&l, 2.04), 7500.0);
  near(vehicle_recoil_impulse_to(&l, 9.0), 7500.0);
  double win = 0.0;
  for (long i = 0; i < 40000; i++) /* 2.001 s to 2.041 s */
    win += vehicle_recoil_force(&l, 2.001 + (i + 0.5) * 1e-6) * 1e-6;
  double G = vehicle_recoil_impulse_to(&l, 2.041) - vehicle_recoil_impulse_to(&l, 2.001);
  if (!(fabs(G - win) <= 1e-6 * G)) fail_msg("G window %.17g, midpoint sum %.17g", G, win);
  /* another shape: a triangle-free ramp-then-drop (rise = duration): peak duration / 2 */
  l.u.recoil.rise_s = l.u.recoil.duration_s = 0.01;
  l.u.recoil.peak_force_N = 1e6;
  near(vehicle_recoil_impulse(&l), 5000.0);
}

/* issue 22's unit (paper-hsu), typed here: A = 1.9635e-3 m^2, V0 = 3e-4 m^3, p0 = 2.5 MPa,
 * n = 1.4, p_atm = 101325 Pa, c_lin = 4000 N s/m, K = 5e4 / 1.5e5 N s^2/m^2 */
static cfg_hydrogas hsu(void) {
  cfg_hydrogas g = {0};
  g.A = 1.9635e-3;
  g.V0 = 3.0e-4;
  g.p0 = 2.5e6;
  g.n = 1.4;
  g.patm = 101325.0;
  g.c_lin = 4000.0;
  g.K_comp = 5e4;
  g.K_reb = 1.5e5;
  return g;
}

static void hydrogas_gas_force_polytropic(void **state) {
  (void)state;
  cfg_hydrogas g = hsu();
  /* at full rebound: A (p0 - p_atm) = 1.9635e-3 * (2.5e6 - 101325) = 4709.698... N */
  near(vehicle_hydrogas_gas_force(&g, 0.0), 1.9635e-3 * 2398675.0);
  near(vehicle_hydrogas_gas_force(&g, 0.0), 4709.7983625);
  /* 50 mm in: V = 3e-4 - 1.9635e-3 * 0.05 = 2.01825e-4 m^3, p = 2.5e6 (3e-4 / 2.01825e-4)^1.4 */
  double p = 2.5e6 * pow(3.0e-4 / 2.01825e-4, 1.4);
  near(vehicle_hydrogas_gas_force(&g, 0.05), 1.9635e-3 * (p - 101325.0));
  /* its stiffness n p A^2 / V */
  near(vehicle_hydrogas_gas_stiffness(&g, 0.05), 1.4 * p * 1.9635e-3 * 1.9635e-3 / 2.01825e-4);
  /* isothermal (n = 1), 0.1 L left of 0.3 L: p = 3 p0 = 7.5 MPa */
  g.n = 1.0;
  near(vehicle_hydrogas_gas_force(&g, 2.0e-4 / 1.9635e-3), 1.9635e-3 * (7.5e6 - 101325.0));
}

static void hydrogas_damper_asymmetric(void **state) {
  (void)state;
  cfg_hydrogas g = hsu();
  /* shortening at 0.2 m/s: -(4000 (-0.2) + 5e4 (-0.2) 0.2) = 800 + 2000 = 2800 N (apart) */
  near(vehicle_hydrogas_damper_force(&g, -0.2), 2800.0);
  /* lengthening at 0.2 m/s: -(800 + 1.5e5 0.04) = -6800 N (the check valve closed) */
  near(vehicle_hydrogas_damper_force(&g, 0.2), -6800.0);
  assert_true(vehicle_hydrogas_damper_force(&g, 0.0) == 0.0);
  /* the strut: gas plus damper */
  near(vehicle_hydrogas_force(&g, 0.0, 0.2), 4709.7983625 - 6800.0);
}

static void hydrogas_energy_is_the_gas_potential(void **state) {
  (void)state;
  cfg_hydrogas g = hsu();
  assert_true(vehicle_hydrogas_energy(&g, 0.0) == 0.0);
  /* 50 mm in: p0 V0^n / (n - 1) (V^(1-n) - V0^(1-n)) - p_atm A x */
  double e = 2.5e6 * pow(3.0e-4, 1.4) / 0.4 * (pow(2.01825e-4, -0.4) - pow(3.0e-4, -0.4)) -
             101325.0 * 1.9635e-3 * 0.05;
  near(vehicle_hydrogas_energy(&g, 0.05), e);
  /* dE/dx = F_gas: a central difference at 80 mm, to 1e-7 relative */
  double h = 1e-6,
         de = (vehicle_hydrogas_energy(&g, 0.08 + h) - vehicle_hydrogas_energy(&g, 0.08 - h)) /
              (2 * h);
  double f = vehicle_hydrogas_gas_force(&g, 0.08);
  if (!(fabs(de - f) <= 1e-7 * f)) fail_msg("dE/dx %.17g, F_gas %.17g", de, f);
  /* isothermal: p0 V0 ln(V0 / V) - p_atm A x, 0.1 L left of 0.3 L */
  g.n = 1.0;
  double x = 2.0e-4 / 1.9635e-3;
  near(vehicle_hydrogas_energy(&g, x), 2.5e6 * 3.0e-4 * log(3.0) - 101325.0 * 2.0e-4);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(tire_force_bilateral_and_unilateral),
      cmocka_unit_test(tire_stiffness_is_zero_only_while_lifted_off),
      cmocka_unit_test(tire_energy_is_the_force_potential),
      cmocka_unit_test(torsion_bar_and_damper),
      cmocka_unit_test(recoil_force_by_hand),
      cmocka_unit_test(recoil_impulse_is_the_integral),
      cmocka_unit_test(hydrogas_gas_force_polytropic),
      cmocka_unit_test(hydrogas_damper_asymmetric),
      cmocka_unit_test(hydrogas_energy_is_the_gas_potential),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
