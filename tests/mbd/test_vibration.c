/* mbd_vibration: free vibration about the settled state against the analytic linear modes
 * (analytic_modes_compute). Undamped (ct = 0): the spectral peaks of theta and phi sit at the
 * pitch and wheel-hop natural frequencies within 1 %. Damped (ct = 1000 N m s/rad): the
 * wheel hop's envelope decays at -Re(lambda) within 3 %; the pitch mode at 10.05 kN m/rad is
 * damped so heavily (zeta ~ 0.75) that it shows no peak. */
#include "ref.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <cmocka.h>

/* settles c, releases from (theta + dth, phi + dph) at rest, records theta, phi, phi'' at
 * 1 kHz for n rows */
static void release(const cfg_config *c, double dth, double dph, size_t n, double *th, double *ph,
                    double *phdd, analytic_modes *md) {
  terrain tr;
  assert_int_equal(ref_flat(0.0, &tr), PX_OK);
  px_err e = {0};
  mbd_station *s = NULL;
  mbd_equilibrium eq;
  analytic_equilibrium aeq;
  assert_int_equal(mbd_create(c, &tr, &s, &e), PX_OK);
  assert_int_equal(mbd_settle(s, &eq, &e), PX_OK);
  assert_int_equal(analytic_equilibrium_solve(&c->vehicle, 0.0, &aeq, &e), PX_OK);
  assert_int_equal(analytic_modes_compute(&c->vehicle, &aeq, md, &e), PX_OK);
  double x0[4] = {eq.theta + dth, eq.phi + dph, 0, 0}, h = c->mbd.step_s;
  assert_int_equal(mbd_set_state(s, 0.0, x0, &e), PX_OK);
  long per = lround(1e-3 / h);
  for (size_t k = 0; k < n; k++) {
    double x[4], x2[4];
    mbd_coords(s, x);
    assert_int_equal(mbd_step(s, &e), PX_OK);
    mbd_coords(s, x2);
    th[k] = x[0];
    ph[k] = x[1];
    phdd[k] = (x2[3] - x[3]) / h;
    for (long j = 1; j < per; j++)
      assert_int_equal(mbd_step(s, &e), PX_OK);
  }
  mbd_free(s);
  terrain_free(&tr);
}

static void undamped_peaks(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  c.vehicle.station[0].ct = 0.0;
  size_t n = 8000; /* 8 s at 1 kHz */
  double *th = malloc(n * sizeof *th), *ph = malloc(n * sizeof *ph), *dd = malloc(n * sizeof *dd);
  analytic_modes md;
  release(&c, 1e-3, 1e-3, n, th, ph, dd, &md);
  assert_int_equal(md.n, 2);
  double f_pitch = md.mode[0].fn_hz, f_hop = md.mode[1].fn_hz;
  double fp = ref_peak_freq(th, n, 1000.0, 0.5 * f_pitch, 1.5 * f_pitch);
  double fh = ref_peak_freq(ph, n, 1000.0, 0.7 * f_hop, 1.3 * f_hop);
  printf("  pitch %.4f Hz (analytic %.4f, %+.3f %%), wheel hop %.4f Hz (analytic %.4f, %+.3f "
         "%%)\n",
         fp, f_pitch, 100 * (fp - f_pitch) / f_pitch, fh, f_hop, 100 * (fh - f_hop) / f_hop);
  assert_true(fabs(fp - f_pitch) < 0.01 * f_pitch);
  assert_true(fabs(fh - f_hop) < 0.01 * f_hop);
  free(th);
  free(ph);
  free(dd);
}

static void damped_hop_decay(void **st) {
  (void)st;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  size_t n = 300;
  double th[300], ph[300], dd[300];
  analytic_modes md;
  release(&c, 0.0, 2e-3, n, th, ph, dd, &md);
  const analytic_mode *hop = &md.mode[1], *pitch = &md.mode[0];
  printf("  analytic: pitch %.3f Hz zeta %.3f, hop %.3f Hz zeta %.4f sigma %.3f 1/s\n",
         pitch->fn_hz, pitch->zeta, hop->fn_hz, hop->zeta, -hop->re);
  assert_true(pitch->zeta > 0.7);
  /* the hop dominates phi'' (omega^2 weighs it 130 times the pitch): fit log of the peaks of
   * |phi''| between 20 and 250 ms */
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int np = 0;
  for (size_t k = 20; k + 1 < 250; k++) {
    double a = fabs(dd[k - 1]), b = fabs(dd[k]), cc = fabs(dd[k + 1]);
    if (b > a && b >= cc) {
      double t = 1e-3 * (double)k, y = log(b);
      sx += t;
      sy += y;
      sxx += t * t;
      sxy += t * y;
      np++;
    }
  }
  double slope = (np * sxy - sx * sy) / (np * sxx - sx * sx);
  printf("  mbd: %d peaks of |phi''|, decay %.3f 1/s (%+.2f %%)\n", np, -slope,
         100 * (-slope + hop->re) / -hop->re);
  assert_true(np > 8);
  assert_true(fabs(-slope + hop->re) < 0.03 * -hop->re);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(undamped_peaks),
      cmocka_unit_test(damped_hop_decay),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
