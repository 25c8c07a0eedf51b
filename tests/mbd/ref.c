/* Shared helpers of the mbd tests (see ref.h). */
#include "ref.h"

#include <math.h>
#include <stdlib.h>

int ref_analytic(const cfg_config *c, const terrain *ter, const double x0[4], trace *tr) {
  px_err e = {0};
  run_stats st;
  return analytic_simulate(c, ter, x0, trace_sink_memory(tr), &st, &e);
}

void ref_peak_rms(const double *x, size_t i0, size_t n, double *peak, double *rms) {
  double pk = 0, ss = 0;
  for (size_t i = i0; i < n; i++) {
    pk = fmax(pk, fabs(x[i]));
    ss += x[i] * x[i];
  }
  *peak = pk;
  *rms = n > i0 ? sqrt(ss / (double)(n - i0)) : 0.0;
}

double ref_rms_diff(const double *a, const double *b, size_t i0, size_t n) {
  double ss = 0;
  for (size_t i = i0; i < n; i++)
    ss += (a[i] - b[i]) * (a[i] - b[i]);
  return n > i0 ? sqrt(ss / (double)(n - i0)) : 0.0;
}

int ref_flat(double y, terrain *tr) {
  double x[2] = {-1e3, 1e4}, z[2] = {y, y};
  px_err e = {0};
  return terrain_from_samples(x, z, 2, 20.0 / 3.6, 0.0, tr, &e);
}

static double dft_mag(const double *x, size_t n, double fs, double mean, double f) {
  double re = 0, im = 0, w = 2 * M_PI * f / fs;
  for (size_t i = 0; i < n; i++) {
    double hann = 0.5 - 0.5 * cos(2 * M_PI * (double)i / (double)(n - 1));
    double v = (x[i] - mean) * hann;
    re += v * cos(w * (double)i);
    im -= v * sin(w * (double)i);
  }
  return sqrt(re * re + im * im);
}

double ref_peak_freq(const double *x, size_t n, double fs, double f_lo, double f_hi) {
  double mean = 0;
  for (size_t i = 0; i < n; i++)
    mean += x[i];
  mean /= (double)n;
  double df = 0.05 * fs / (double)n, best = f_lo, bm = -1;
  for (double f = f_lo; f <= f_hi; f += df) {
    double m = dft_mag(x, n, fs, mean, f);
    if (m > bm) {
      bm = m;
      best = f;
    }
  }
  double a = dft_mag(x, n, fs, mean, best - df), c = dft_mag(x, n, fs, mean, best + df);
  double den = a - 2 * bm + c;
  return den < 0 ? best + 0.5 * df * (a - c) / den : best;
}

int ref_course(const cfg_config *c, double duration_s, terrain *tr) {
  px_err e = {0};
  return terrain_build(&c->terrain, duration_s, tr, &e);
}
