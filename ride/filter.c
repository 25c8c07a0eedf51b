/* Continuous sections and their digital cascades.
 *
 * A section N(s)/D(s) (at most second order) becomes b(z)/a(z) by
 *   poles: z = e^{p T} for each root p of D (matched z-transform, exact in time);
 *   zeros: |b(e^{jwT})|^2 = B0 phi0 + B1 phi1 + B2 phi2, phi1 = sin^2(wT/2), phi0 = 1 - phi1,
 *          phi2 = 4 phi0 phi1, with B0 = (b0+b1+b2)^2, B1 = (b0-b1+b2)^2, B2 = -4 b0 b2; the
 *          three B are linear in |N/D|^2 |a|^2, so matching the continuous magnitude at three
 *          frequencies (0, the section's f and f_top = min(80 Hz, 0.4 fs)) fixes them, and
 *          b1 = (sqrt B0 - sqrt B1)/2, b0, b2 the roots of x^2 - (sqrt B0 + sqrt B1)/2 x - B2/4
 *          with |b0| >= |b2| (zeros inside the unit circle).
 * (M. Vicanek, "Matched second order digital filters", 2016, fits at 0, f and Nyquist; the
 * fit at f_top instead keeps the band 0.5..80 Hz within 0.01 % at 1 kHz, docs/ride.md.) When
 * the fit has no real factorization the section falls back to the bilinear transform
 * pre-warped at its own frequency, s = w_c / tan(w_c T / 2) (1 - z^-1) / (1 + z^-1).
 */
#include "ride.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---------------------------------------------------------------- continuous sections */

static ride_analog sec(double n2, double n1, double n0, double d2, double d1, double d0,
                       double f_hz) {
  ride_analog a = {{n2, n1, n0}, {d2, d1, d0}, f_hz};
  return a;
}

int ride_weighting_sections(ride_weighting w, ride_analog an[RIDE_MAX_SECTIONS]) {
  const double q = 1.0 / sqrt(2.0), tp = 2.0 * M_PI;
  double w1 = tp * 0.4, w2 = tp * 100.0, q4 = 0.63;
  double f34 = w == RIDE_WK ? 12.5 : 1.0, w3 = tp * f34, w4 = tp * f34;
  an[0] = sec(1, 0, 0, 1, w1 / q, w1 * w1, 0.4);                   /* Hh */
  an[1] = sec(0, 0, w2 * w2, 1, w2 / q, w2 * w2, 100.0);           /* Hl */
  an[2] = sec(0, w4 * w4 / w3, w4 * w4, 1, w4 / q4, w4 * w4, f34); /* Ht, times w4^2 */
  if (w != RIDE_WK) return 3;
  double w5 = tp * 2.37, w6 = tp * 3.35, q5 = 0.91, q6 = 0.91;
  an[3] = sec(1, w5 / q5, w5 * w5, 1, w6 / q6, w6 * w6, 3.35); /* Hs, times w6^2 / w5^2 */
  return 4;
}

static double complex analog_eval(const ride_analog *a, double f_hz) {
  double complex s = I * 2.0 * M_PI * f_hz;
  return (a->n[0] * s * s + a->n[1] * s + a->n[2]) / (a->d[0] * s * s + a->d[1] * s + a->d[2]);
}

double ride_analog_mag(const ride_analog *an, int n, double f_hz) {
  double m = 1.0;
  for (int i = 0; i < n; i++)
    m *= cabs(analog_eval(&an[i], f_hz));
  return m;
}

double ride_weighting_mag(ride_weighting w, double f_hz) {
  ride_analog an[RIDE_MAX_SECTIONS];
  int n = ride_weighting_sections(w, an);
  return ride_analog_mag(an, n, f_hz);
}

/* ---------------------------------------------------------------- discretization */

/* denominator 1 + a1 z^-1 + a2 z^-2 from the roots of D mapped by z = e^{pT} */
static void matched_poles(const ride_analog *s, double T, double a[3]) {
  const double *d = s->d;
  a[0] = 1.0;
  if (d[0] == 0.0) { /* first order: one root -d0/d1 */
    a[1] = -exp(-d[2] / d[1] * T);
    a[2] = 0.0;
    return;
  }
  double disc = d[1] * d[1] - 4.0 * d[0] * d[2], sig = -d[1] / (2.0 * d[0]);
  if (disc < 0.0) {
    double wd = sqrt(-disc) / (2.0 * d[0]);
    a[1] = -2.0 * exp(sig * T) * cos(wd * T);
    a[2] = exp(2.0 * sig * T);
  } else {
    double r = sqrt(disc) / (2.0 * d[0]);
    a[1] = -(exp((sig + r) * T) + exp((sig - r) * T));
    a[2] = exp(2.0 * sig * T);
  }
}

static void phis(double f_hz, double T, double p[3]) {
  double s = sin(M_PI * f_hz * T);
  p[1] = s * s;
  p[0] = 1.0 - p[1];
  p[2] = 4.0 * p[0] * p[1];
}

/* the numerator fitted to |N/D| at 0, fa and fb; 0 when it has a real factorization */
static int matched_zeros(const ride_analog *s, double T, const double a[3], double fa, double fb,
                         double b[3]) {
  double A[3] = {(a[0] + a[1] + a[2]) * (a[0] + a[1] + a[2]),
                 (a[0] - a[1] + a[2]) * (a[0] - a[1] + a[2]), -4.0 * a[0] * a[2]};
  double f[2] = {fa, fb}, M[2][2], r[2];
  double h0 = ride_analog_mag(s, 1, 0.0), B0 = h0 * h0 * A[0];
  for (int k = 0; k < 2; k++) {
    double p[3], h = ride_analog_mag(s, 1, f[k]);
    phis(f[k], T, p);
    M[k][0] = p[1];
    M[k][1] = p[2];
    r[k] = h * h * (A[0] * p[0] + A[1] * p[1] + A[2] * p[2]) - B0 * p[0];
  }
  double det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
  if (!(fabs(det) > 0.0)) return 1;
  double B1 = (r[0] * M[1][1] - r[1] * M[0][1]) / det;
  double B2 = (M[0][0] * r[1] - M[1][0] * r[0]) / det;
  double s0 = sqrt(fmax(B0, 0.0)), s1 = sqrt(fmax(B1, 0.0));
  double W = 0.5 * (s0 + s1), dd = W * W + B2, tol = 1e-12 * (W * W + fabs(B2));
  if (B1 < -tol || dd < -tol || !isfinite(dd)) return 1;
  b[0] = 0.5 * (W + sqrt(fmax(dd, 0.0)));
  b[1] = 0.5 * (s0 - s1);
  b[2] = W - b[0];
  return 0;
}

/* bilinear transform pre-warped at the section's own frequency */
static void bilinear(const ride_analog *s, double T, double b[3], double a[3]) {
  double wc = 2.0 * M_PI * s->f_hz, K = wc / tan(0.5 * wc * T), K2 = K * K;
  const double *n = s->n, *d = s->d;
  double nb[3] = {n[0] * K2 + n[1] * K + n[2], 2.0 * (n[2] - n[0] * K2),
                  n[0] * K2 - n[1] * K + n[2]};
  double da[3] = {d[0] * K2 + d[1] * K + d[2], 2.0 * (d[2] - d[0] * K2),
                  d[0] * K2 - d[1] * K + d[2]};
  for (int i = 0; i < 3; i++)
    b[i] = nb[i] / da[0], a[i] = da[i] / da[0];
}

int ride_filter_design(ride_filter *f, const ride_analog *an, int n, double fs_hz, char *why,
                       size_t whylen) {
  if (!(fs_hz >= RIDE_MIN_RATE_HZ) || !isfinite(fs_hz) || n < 1 || n > RIDE_MAX_SECTIONS) {
    snprintf(why, whylen, "ride filter: sample rate %g Hz, %d sections; accepted: >= %g Hz, 1..%d",
             fs_hz, n, RIDE_MIN_RATE_HZ, RIDE_MAX_SECTIONS);
    return RIDE_EINPUT;
  }
  memset(f, 0, sizeof *f);
  f->ns = n;
  f->fs_hz = fs_hz;
  double T = 1.0 / fs_hz, ftop = fmin(80.0, 0.4 * fs_hz);
  for (int i = 0; i < n; i++) {
    f->an[i] = an[i];
    double fa = an[i].f_hz, fb = fabs(fa - ftop) > 0.05 * ftop ? ftop : 0.5 * fa;
    matched_poles(&an[i], T, f->a[i]);
    f->bilinear[i] = fa >= 0.45 * fs_hz || matched_zeros(&an[i], T, f->a[i], fa, fb, f->b[i]);
    if (f->bilinear[i]) bilinear(&an[i], T, f->b[i], f->a[i]);
  }
  return RIDE_OK;
}

int ride_weighting_filter(ride_filter *f, ride_weighting w, double fs_hz, char *why,
                          size_t whylen) {
  ride_analog an[RIDE_MAX_SECTIONS];
  int n = ride_weighting_sections(w, an);
  return ride_filter_design(f, an, n, fs_hz, why, whylen);
}

/* H(s) = 14.5 s (s + 44) / ((s + 63)(s^2 + 24 s + 750)) as s/(s+63) and
 * 14.5 (s + 44)/(s^2 + 24 s + 750) */
static void absorbed_sections(ride_analog an[2]) {
  an[0] = sec(0, 1, 0, 0, 1, 63, 63.0 / (2.0 * M_PI));
  an[1] = sec(0, 14.5, 14.5 * 44.0, 1, 24, 750, sqrt(750.0) / (2.0 * M_PI));
}

int ride_absorbed_filter(ride_filter *f, double fs_hz, char *why, size_t whylen) {
  ride_analog an[2];
  absorbed_sections(an);
  return ride_filter_design(f, an, 2, fs_hz, why, whylen);
}

double ride_absorbed_mag(double f_hz) {
  ride_analog an[2];
  absorbed_sections(an);
  return ride_analog_mag(an, 2, f_hz);
}

/* Butterworth, 4 poles: two sections w^2 / (s^2 + w s / Q + w^2), Q = 1 / (2 cos(k pi / 8)),
 * k = 1, 3 */
int ride_lowpass4_filter(ride_filter *f, double fc_hz, double fs_hz, char *why, size_t whylen) {
  double w = 2.0 * M_PI * fc_hz;
  if (!(fc_hz > 0.0) || !(fc_hz < 0.4 * fs_hz)) {
    snprintf(why, whylen, "ride low-pass: corner %g Hz at %g Hz; accepted: 0 < fc < 0.4 fs", fc_hz,
             fs_hz);
    return RIDE_EINPUT;
  }
  ride_analog an[2];
  for (int k = 0; k < 2; k++) {
    double q = 1.0 / (2.0 * cos((2 * k + 1) * M_PI / 8.0));
    an[k] = sec(0, 0, w * w, 1, w / q, w * w, fc_hz);
  }
  return ride_filter_design(f, an, 2, fs_hz, why, whylen);
}

/* ---------------------------------------------------------------- running and response */

void ride_filter_apply(const ride_filter *f, const double *x, double *y, size_t n) {
  double s1[RIDE_MAX_SECTIONS] = {0}, s2[RIDE_MAX_SECTIONS] = {0};
  for (size_t i = 0; i < n; i++) {
    double v = x[i];
    for (int k = 0; k < f->ns; k++) { /* transposed direct form II */
      const double *b = f->b[k], *a = f->a[k];
      double out = b[0] * v + s1[k];
      s1[k] = b[1] * v - a[1] * out + s2[k];
      s2[k] = b[2] * v - a[2] * out;
      v = out;
    }
    y[i] = v;
  }
}

double ride_filter_mag(const ride_filter *f, double f_hz) {
  double complex zi = cexp(-I * 2.0 * M_PI * f_hz / f->fs_hz), h = 1.0;
  for (int k = 0; k < f->ns; k++) {
    const double *b = f->b[k], *a = f->a[k];
    h *= (b[0] + zi * (b[1] + zi * b[2])) / (a[0] + zi * (a[1] + zi * a[2]));
  }
  return cabs(h);
}
