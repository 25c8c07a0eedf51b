/* Welch PSD, peaks, one-third-octave bands and coherence against known answers. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>

#include "helpers.h"

#define FS 1000.0

/* white noise of variance s2 through a filter: its one-sided PSD is 2 s2 / fs |H(f)|^2 */
static void test_psd_shape(void **state) {
  (void)state;
  size_t n = 1 << 16, len = 256, nb = len / 2 + 1;
  double s2 = 4.0, a = 0.9;
  double *x = malloc(n * sizeof *x), *fir = malloc(n * sizeof *fir), *iir = malloc(n * sizeof *iir);
  double *p = malloc(nb * sizeof *p), *q = malloc(nb * sizeof *q);
  assert_true(x && fir && iir && p && q);
  rng r = {0x9E3779B97F4A7C15ULL, 0, 0};
  for (size_t i = 0; i < n; i++)
    x[i] = sqrt(s2) * rng_normal(&r);
  double yprev = 0;
  for (size_t i = 0; i < n; i++) {
    fir[i] = 0.5 * (x[i] + (i ? x[i - 1] : 0));  /* |H|^2 = cos^2(pi f / fs) */
    iir[i] = yprev = a * yprev + (1 - a) * x[i]; /* |H|^2 = (1-a)^2 / (1 - 2a cos w + a^2) */
  }
  size_t nseg = cmp_welch(fir, iir, n, FS, len, p, q, NULL);
  assert_int_equal(nseg, (n - len) / (len / 2) + 1);
  double worst_fir = 0, worst_iir = 0, mean_fir = 0, mean_iir = 0;
  size_t cnt = 0;
  for (size_t k = 1; k < nb - 1; k++) {
    double f = k * FS / len, w = 2 * M_PI * f / FS;
    if (f > 0.4 * FS) break;
    double hf = pow(cos(M_PI * f / FS), 2), hi = pow(1 - a, 2) / (1 - 2 * a * cos(w) + a * a);
    double rf = p[k] / (2 * s2 / FS * hf), ri = q[k] / (2 * s2 / FS * hi);
    worst_fir = fmax(worst_fir, fabs(rf - 1));
    worst_iir = fmax(worst_iir, fabs(ri - 1));
    mean_fir += rf;
    mean_iir += ri;
    cnt++;
  }
  mean_fir /= cnt;
  mean_iir /= cnt;
  printf("%zu segments: PSD / theory over %zu bins: FIR mean %.4f worst %.3f, first-order mean "
         "%.4f worst %.3f\n",
         nseg, cnt, mean_fir, worst_fir, mean_iir, worst_iir);
  /* one bin averages ~511 half-overlapped segments: about 5 % scatter */
  assert_true(fabs(mean_fir - 1) < 0.02 && fabs(mean_iir - 1) < 0.03);
  assert_true(worst_fir < 0.25 && worst_iir < 0.25);

  /* the integral of the PSD is the variance */
  double vf = 0, mf = 0;
  for (size_t i = 0; i < n; i++)
    mf += fir[i];
  mf /= n;
  for (size_t i = 0; i < n; i++)
    vf += (fir[i] - mf) * (fir[i] - mf);
  vf /= n;
  double integral = 0;
  for (size_t k = 0; k < nb; k++)
    integral += p[k] * FS / len;
  printf("PSD integral %.5f, sample variance %.5f (theory %.5f)\n", integral, vf, s2 / 2);
  /* statistical: the estimate scatters by about sqrt(2 / n) = 0.6 %, and the per-segment mean
   * takes 1/len of the variance; a wrong window normalization would be off by 33 % or more */
  assert_true(fabs(integral / vf - 1) < 0.02);

  /* exact: on one segment the integral is the w^2-weighted mean square (Parseval) */
  size_t one = cmp_welch(x, NULL, len, FS, len, p, NULL, NULL);
  assert_int_equal(one, 1);
  double m = 0, num = 0, den = 0;
  for (size_t i = 0; i < len; i++)
    m += x[i] / len;
  for (size_t i = 0; i < len; i++) {
    double w = 0.5 - 0.5 * cos(2 * M_PI * i / len);
    num += w * w * (x[i] - m) * (x[i] - m);
    den += w * w;
  }
  integral = 0;
  for (size_t k = 0; k < nb; k++)
    integral += p[k] * FS / len;
  assert_true(fabs(integral - num / den) < 1e-12 * num / den);
  free(x);
  free(fir);
  free(iir);
  free(p);
  free(q);
}

/* white noise through cmp_compare: the segment choice, the PSD integral, coherence */
static void test_noise_compare(void **state) {
  (void)state;
  const char *nm[] = {"y_m"};
  size_t n = 40001;
  cmp_table a, b;
  make_table(&a, n, 0, 1 / FS, 1, nm, "a");
  make_table(&b, n, 0, 1 / FS, 1, nm, "b");
  rng r = {12345, 0, 0};
  for (size_t i = 0; i < n; i++)
    a.col[1][i] = 0.5 + 3 * rng_normal(&r);
  for (size_t i = 0; i < n; i++)
    b.col[1][i] = 0.5 + 3 * rng_normal(&r);
  cmp_options o;
  cmp_options_init(&o, NULL);
  o.cfg.welch_segment_s = 0.3; /* 300 samples: rounded to 256 */
  cmp_result res;
  px_err e = {0};
  cmp_compare(&a, &b, &o, &res, &e);
  assert_int_equal(res.welch_len, 256);
  assert_int_equal(res.npsd, 129);
  assert_true(fabs(res.df_Hz - FS / 256) < 1e-9);
  assert_true(fabs(res.welch_seg_s - 0.256) < 1e-12);
  assert_int_equal(res.welch_nseg, (n - 256) / 128 + 1);
  assert_true(res.freq_Hz[128] == 500.0);
  const cmp_channel *c = &res.chan[0];
  double var = pow(c->ref_rms, 2) - pow(c->ref_mean, 2);
  printf("noise: PSD integral %.4f, variance %.4f; coherence of independent noises: weighted "
         "%.4f (1/nseg %.4f)\n",
         c->ref_psd_var, var, c->coherence_weighted, 1.0 / res.welch_nseg);
  assert_true(fabs(c->ref_psd_var / var - 1) < 0.02);
  assert_true(fabs(c->test_psd_var / 9 - 1) < 0.03);
  assert_true(c->coherence_weighted < 5.0 / res.welch_nseg);
  double cmax = 0;
  for (size_t k = 1; k < res.npsd; k++)
    cmax = fmax(cmax, c->coherence[k]);
  assert_true(cmax < 0.05);
  assert_true(fabs(c->corr) < 0.03);
  cmp_result_free(&res);

  /* identical: coherence 1 at every bin */
  cmp_compare(&a, &a, &o, &res, &e);
  c = &res.chan[0];
  for (size_t k = 0; k < res.npsd; k++)
    assert_true(fabs(c->coherence[k] - 1) < 1e-9);
  assert_true(fabs(c->coherence_weighted - 1) < 1e-9);
  for (size_t k = 0; k < res.npsd; k++)
    assert_true(c->ref_psd[k] == c->test_psd[k]);
  cmp_result_free(&res);
  cmp_table_free(&a);
  cmp_table_free(&b);
}

/* a pure sine: one peak at its frequency, all its RMS in its one-third-octave band */
static void test_sine(void **state) {
  (void)state;
  const char *nm[] = {"theta_ddot_rad_s2"};
  double f0 = pow(10, 13 / 10.0), amp = 3; /* 19.95 Hz, the centre of band 13 */
  size_t n = 30001;
  cmp_table a, b;
  make_table(&a, n, 0, 1 / FS, 1, nm, "a");
  make_table(&b, n, 0, 1 / FS, 1, nm, "b");
  for (size_t i = 0; i < n; i++) {
    double t = a.col[0][i];
    a.col[1][i] = amp * sin(2 * M_PI * f0 * t);
    b.col[1][i] = amp * sin(2 * M_PI * f0 * 1.01 * t) + 0.8 * sin(2 * M_PI * 3.1 * t);
  }
  cmp_result res;
  px_err e = {0};
  cmp_compare(&a, &b, NULL, &res, &e); /* welch_segment_s 4: 4000 samples, rounded to 4096 */
  assert_int_equal(res.welch_len, 4096);
  const cmp_channel *c = &res.chan[0];
  printf("sine %.4f Hz: peak %.4f Hz (df %.4f Hz), %d peaks; test peaks %.4f %.4f, match rel "
         "%.5f\n",
         f0, c->ref_peak_Hz[0], res.df_Hz, c->nref_peaks, c->test_peak_Hz[0], c->test_peak_Hz[1],
         c->peak_freq_rel[0]);
  assert_int_equal(c->nref_peaks, 1);
  assert_true(fabs(c->ref_peak_Hz[0] - f0) < 0.05 * res.df_Hz);
  assert_int_equal(c->ntest_peaks, 2);
  assert_true(fabs(c->peak_match_Hz[0] - 1.01 * f0) < 0.05 * res.df_Hz);
  assert_true(fabs(c->peak_freq_rel[0] - 0.01) < 0.002);
  assert_true(isnan(c->peak_freq_rel[1]));

  /* bands */
  size_t hit = res.nband;
  for (size_t k = 0; k < res.nband; k++)
    if (fabs(res.band_centre_Hz[k] - f0) < 1e-9) hit = k;
  assert_true(hit < res.nband);
  assert_true(fabs(res.band_lo_Hz[hit] - f0 * pow(10, -0.05)) < 1e-9);
  assert_true(fabs(res.band_hi_Hz[hit] - f0 * pow(10, 0.05)) < 1e-9);
  double rms = amp / sqrt(2), rest = 0;
  for (size_t k = 0; k < res.nband; k++)
    if (k != hit) rest += pow(c->ref_band_rms[k], 2);
  /* Hann leakage puts a few 1e-6 of the power outside the band */
  printf("band %.2f Hz: RMS %.5f (sine %.5f), all other bands together %.2e\n",
         res.band_centre_Hz[hit], c->ref_band_rms[hit], rms, sqrt(rest));
  assert_true(fabs(c->ref_band_rms[hit] / rms - 1) < 0.01);
  assert_true(rest < 1e-5 * rms * rms);
  /* the test's 3.1 Hz sine sits in the 3.16 Hz band, where the reference has nothing */
  assert_true(res.band_centre_Hz[0] <= res.df_Hz * pow(10, 0.05));
  assert_true(res.band_centre_Hz[res.nband - 1] <= FS / 2 * pow(10, 0.05));
  cmp_result_free(&res);
  cmp_table_free(&a);
  cmp_table_free(&b);
}

/* The band criterion counts the bands within 30 dB of the strongest (docs/compare.md, "Band
 * levels"): a 19.95 Hz tone (band 13, amplitude 3) and a weak 100 Hz tone (band 20) L dB below
 * it, the weak tone 2 dB stronger in the test trace. At L = 29.4 dB the weak band holds energy:
 * two bands, band_max_dB = 2 at 100 Hz. At L = 30.6 dB it does not: one band, and the criterion
 * sees no difference. (Hann leakage is below -50 dB, so the measured levels are L.) A floor moved
 * by 2 % either way changes one of the two. */
static void test_band_floor(void **state) {
  (void)state;
  const char *nm[] = {"theta_ddot_rad_s2"};
  const double f0 = pow(10, 13 / 10.0), f1 = 100.0, amp = 3;
  static const double L[2] = {29.4, 30.6};
  size_t n = 30001;
  for (int q = 0; q < 2; q++) {
    cmp_table a, b;
    make_table(&a, n, 0, 1 / FS, 1, nm, "a");
    make_table(&b, n, 0, 1 / FS, 1, nm, "b");
    double weak = amp * pow(10, -L[q] / 20);
    for (size_t i = 0; i < n; i++) {
      double t = a.col[0][i];
      a.col[1][i] = amp * sin(2 * M_PI * f0 * t) + weak * sin(2 * M_PI * f1 * t);
      b.col[1][i] = amp * sin(2 * M_PI * f0 * t) + weak * pow(10, 0.1) * sin(2 * M_PI * f1 * t);
    }
    cmp_result res;
    px_err e = {0};
    cmp_compare(&a, &b, NULL, &res, &e);
    const cmp_channel *c = &res.chan[0];
    size_t k0 = res.nband, k1 = res.nband;
    for (size_t k = 0; k < res.nband; k++) {
      if (fabs(res.band_centre_Hz[k] - f0) < 1e-9) k0 = k;
      if (fabs(res.band_centre_Hz[k] - f1) < 1e-9) k1 = k;
    }
    assert_true(k0 < res.nband && k1 < res.nband);
    double level = 20 * log10(c->ref_band_rms[k0] / c->ref_band_rms[k1]);
    print_message("weak tone %.1f dB down (measured %.3f dB): %zu bands hold energy, band level "
                  "%.4f dB at %.2f Hz\n",
                  L[q], level, c->band_energy, c->band_max_dB, c->band_worst_Hz);
    assert_true(fabs(level - L[q]) < 0.1);
    if (q == 0) {
      assert_int_equal(c->band_energy, 2);
      assert_true(fabs(c->band_max_dB - 2.0) < 0.05);
      assert_true(fabs(c->band_worst_Hz - f1) < 1e-9);
    } else {
      assert_int_equal(c->band_energy, 1);
      assert_true(c->band_max_dB < 0.05);
    }
    cmp_result_free(&res);
    cmp_table_free(&a);
    cmp_table_free(&b);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_psd_shape),
      cmocka_unit_test(test_band_floor),
      cmocka_unit_test(test_noise_compare),
      cmocka_unit_test(test_sine),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
