/* ISO 8608 by inverse FFT: over an ensemble of seeds, the RMS is the analytic one and the
 * periodogram falls as n^-2; the FFT equals the sum of its sinusoids evaluated directly; the
 * period is longer than the road; the same seed gives the same bytes. */
#include "terrain.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SEEDS 20

static cfg_terrain iso(unsigned long seed, char cls) {
  cfg_config c;
  cfg_defaults(&c); /* class C, band [0.011, 2.83] cycles/m, dx 0.05 m */
  c.terrain.profile = CFG_PROF_ISO8608;
  c.terrain.speed_kmh = 36; /* 10 m/s: 25 s is 250 m */
  c.terrain.seed = seed;
  c.terrain.iso_class = cls;
  return c.terrain;
}

static void terrain_iso8608_class_constants(void **state) {
  (void)state;
  const char *cls = "ABCDEFGH";
  const double want[] = {16, 64, 256, 1024, 4096, 16384, 65536, 262144};
  for (int k = 0; k < 8; k++) {
    assert_true(fabs(terrain_iso8608_gd0(cls[k]) - want[k] * 1e-6) < 1e-18 * want[k]);
    assert_true(terrain_iso8608_gd0((char)(cls[k] + 32)) == terrain_iso8608_gd0(cls[k]));
  }
  assert_true(isnan(terrain_iso8608_gd0('I')));
  /* 4 / (0.011 cycles/m 0.05 m) = 7273 samples: 8192; then the table's own length */
  assert_int_equal(terrain_iso8608_period(0.011, 0.05, 100), 8192);
  assert_int_equal(terrain_iso8608_period(0.011, 0.05, 8193), 16384);
  assert_int_equal(terrain_iso8608_period(0.011, 0.05, 1200041), 2097152);
  assert_int_equal(terrain_iso8608_period(0.011, 0.05, ((size_t)1 << 25) + 1), 0);
  assert_int_equal(terrain_iso8608_period(1e-9, 0.05, 100), 0);
}

/* Welch-style periodogram (Hann, segments of M samples, half overlap) at bin k, accumulated */
#define M 1024
#define NB 32
static double w[M], cw[NB][M], sw[NB][M];
static void periodogram(const double *z, size_t n, const int *bins, int nb, double *acc,
                        int *segs) {
  static double wss = 0;
  if (wss == 0) {
    for (int j = 0; j < M; j++) {
      w[j] = 0.5 - 0.5 * cos(2 * M_PI * j / M);
      wss += w[j] * w[j];
    }
    for (int b = 0; b < nb; b++)
      for (int j = 0; j < M; j++) {
        int r = (int)(((long)bins[b] * j) % M); /* exact phase index */
        cw[b][j] = cos(2 * M_PI * r / M);
        sw[b][j] = sin(2 * M_PI * r / M);
      }
  }
  for (size_t s0 = 0; s0 + M <= n; s0 += M / 2) {
    double mean = 0, v[M];
    for (int j = 0; j < M; j++)
      mean += z[s0 + j] / M;
    for (int j = 0; j < M; j++)
      v[j] = (z[s0 + j] - mean) * w[j];
    for (int b = 0; b < nb; b++) {
      double re = 0, im = 0;
      for (int j = 0; j < M; j++) {
        re += v[j] * cw[b][j];
        im -= v[j] * sw[b][j];
      }
      acc[b] += (re * re + im * im) / wss;
    }
    (*segs)++;
  }
}

static void terrain_iso8608_ensemble_rms_and_slope(void **state) {
  (void)state;
  const double dx = 0.1, nmin = 0.011, nmax = 2.83, g0 = 256e-6, n0 = 0.1;
  int bins[NB], nb = 0;
  for (double k = 6; k <= 230; k *= 1.19)
    bins[nb++] = (int)lround(k);
  double acc[NB] = {0}, ms_sum = 0, sum_gdn = 0;
  int segs = 0;
  size_t m = 0;
  for (unsigned long seed = 1; seed <= SEEDS; seed++) {
    cfg_terrain t = iso(seed, 'C');
    t.iso_dx_m = dx; /* Nyquist 5 cycles/m, above the band; half the samples of the default */
    terrain tr;
    px_err e = {0};
    if (terrain_build(&t, 25, &tr, &e)) fail_msg("%s", e.msg);
    for (size_t i = 1; i < tr.n; i++)
      assert_true(fabs(tr.x[i] - tr.x[i - 1] - dx) < 1e-9);
    double ms = 0;
    for (size_t i = 0; i < tr.n; i++)
      ms += tr.z[i] * tr.z[i];
    ms_sum += ms / (double)tr.n;
    periodogram(tr.z, tr.n, bins, nb, acc, &segs);
    m = terrain_iso8608_period(nmin, dx, tr.n);
    terrain_free(&tr);
  }
  /* analytic mean square: the lines' sum, and the integral of the class's PSD over the band */
  double P = (double)m * dx, dn = 1 / P;
  size_t ncomp = 0;
  for (double k = ceil(nmin * P); k <= floor(nmax * P); k++, ncomp++)
    sum_gdn += g0 * pow(k / P / n0, -2) * dn;
  double integral = g0 * n0 * n0 * (1 / nmin - 1 / nmax);
  double rms = sqrt(ms_sum / SEEDS), rms_lines = sqrt(sum_gdn), rms_int = sqrt(integral);
  printf("# iso8608 C: ensemble RMS %.3f mm, lines %.3f mm, integral %.3f mm (%zu lines)\n",
         1e3 * rms, 1e3 * rms_lines, 1e3 * rms_int, ncomp);
  assert_true(fabs(rms / rms_lines - 1) < 0.03);
  assert_true(fabs(rms / rms_int - 1) < 0.03);

  /* log-log least squares of the averaged periodogram against n */
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int b = 0; b < nb; b++) {
    double lx = log(bins[b] / (M * dx)), ly = log(acc[b] / segs);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  double slope = (nb * sxy - sx * sy) / (nb * sxx - sx * sx);
  printf("# iso8608 C: periodogram slope %.4f over %d bins [%.3f, %.3f] cycles/m, %d segments\n",
         slope, nb, bins[0] / (M * dx), bins[nb - 1] / (M * dx), segs);
  assert_true(fabs(slope + 2) < 0.06);
}

static void terrain_iso8608_same_seed_same_bytes_other_seed_differs(void **state) {
  (void)state;
  cfg_terrain t = iso(7, 'C');
  terrain a, b, c, d;
  px_err e = {0};
  assert_int_equal(terrain_build(&t, 8, &a, &e), PX_OK);
  assert_int_equal(terrain_build(&t, 8, &b, &e), PX_OK);
  assert_int_equal(a.n, b.n);
  assert_memory_equal(a.x, b.x, a.n * sizeof *a.x);
  assert_memory_equal(a.z, b.z, a.n * sizeof *a.z);
  t.seed = 8;
  assert_int_equal(terrain_build(&t, 8, &c, &e), PX_OK);
  size_t same = 0;
  for (size_t i = 0; i < a.n; i++)
    same += a.z[i] == c.z[i];
  assert_true(same < a.n / 100);
  /* class D has twice the amplitudes of class C (G_d x 4), same phases */
  t = iso(7, 'D');
  assert_int_equal(terrain_build(&t, 8, &d, &e), PX_OK);
  for (size_t i = 0; i < a.n; i++)
    assert_true(fabs(d.z[i] - 2 * a.z[i]) <= 1e-15 * fabs(d.z[i]));
  assert_non_null(strstr(a.description, "class C"));
  assert_non_null(strstr(a.description, "seed 7"));
  /* the profile depends on x, not on where the run starts */
  t = iso(7, 'C');
  t.start_m = 30;
  terrain s;
  assert_int_equal(terrain_build(&t, 4, &s, &e), PX_OK);
  for (size_t i = 0; i < s.n; i += 97)
    assert_true(fabs(terrain_height(&s, s.x[i]) - terrain_height(&a, s.x[i])) < 1e-12);
  terrain_free(&a);
  terrain_free(&b);
  terrain_free(&c);
  terrain_free(&d);
  terrain_free(&s);
}

/* the FFT's samples against sum_k a_k sin(2 pi n_k x + phi_k) summed directly, at samples
 * spread over a 30 km road (beyond where the old sum of 65536 lines repeated) */
static void terrain_iso8608_fft_equals_the_sum_of_its_lines(void **state) {
  (void)state;
  cfg_terrain t = iso(3, 'D');
  t.start_m = -50;
  terrain tr;
  px_err e = {0};
  if (terrain_build(&t, 3000, &tr, &e)) fail_msg("%s", e.msg); /* 30 km at 36 km/h */
  size_t m = terrain_iso8608_period(t.iso_n_min_cpm, t.iso_dx_m, tr.n);
  assert_true((double)m * t.iso_dx_m > tr.x[tr.n - 1] - tr.x[0]); /* no repeat in the road */
  terrain_iso_line *L;
  size_t nl;
  assert_int_equal(terrain_iso8608_lines(&t, m, t.iso_dx_m, &L, &nl, &e), PX_OK);
  double ms = 0;
  for (size_t i = 0; i < nl; i++)
    ms += 0.5 * L[i].a_m * L[i].a_m;
  double worst = 0;
  for (size_t j = 0; j < tr.n; j += tr.n / 23) {
    double s = 0; /* the phase 2 pi k r / M from the exact integer r = (x / dx) mod M */
    long long q = llround(tr.x[j] / t.iso_dx_m), mm = (long long)m, r = ((q % mm) + mm) % mm;
    for (size_t i = 0; i < nl; i++) {
      long long kr = (long long)((unsigned long long)L[i].k * (unsigned long long)r % m);
      s += L[i].a_m * sin(2 * M_PI * (double)kr / (double)mm + L[i].phi_rad);
    }
    double d = fabs(tr.z[j] - s);
    if (d > worst) worst = d;
  }
  printf("# iso8608 D: FFT against %zu lines summed directly: worst %.3g m (RMS %.3g m)\n", nl,
         worst, sqrt(ms));
  assert_true(worst < 1e-12 * sqrt(ms) * sqrt((double)nl));
  free(L);
  terrain_free(&tr);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(terrain_iso8608_class_constants),
      cmocka_unit_test(terrain_iso8608_ensemble_rms_and_slope),
      cmocka_unit_test(terrain_iso8608_same_seed_same_bytes_other_seed_differs),
      cmocka_unit_test(terrain_iso8608_fft_equals_the_sum_of_its_lines),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
