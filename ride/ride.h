/* pitchx ride: ride metrics of one uniformly sampled trace (docs/ride.md).
 *
 * ISO 2631-1:1997 frequency weightings, each the standard's continuous cascade
 *   W(s) = Hh(s) Hl(s) Ht(s) Hs(s)
 *   Hh = s^2 / (s^2 + w1 s / Q1 + w1^2)               band-limiting high-pass, Q1 = 1/sqrt(2)
 *   Hl = w2^2 / (s^2 + w2 s / Q2 + w2^2)              band-limiting low-pass,  Q2 = 1/sqrt(2)
 *   Ht = (1 + s / w3) / (1 + s / (Q4 w4) + s^2 / w4^2)  acceleration-velocity transition
 *   Hs = (w5/w6)^2 (1 + s/(Q5 w5) + s^2/w5^2) / (1 + s/(Q6 w6) + s^2/w6^2)  upward step
 *   Wk (vertical): f1 0.4, f2 100, f3 = f4 12.5 Hz, Q4 0.63, f5 2.37 Q5 0.91, f6 3.35 Q6 0.91
 *   We (rotational): f1 0.4, f2 100, f3 = f4 1 Hz, Q4 0.63, no upward step
 * each section discretized with its poles mapped exactly (z = e^{pT}) and its numerator fitted
 * to the continuous magnitude at three frequencies (0, the section's own frequency and
 * min(80 Hz, 0.4 fs)); at 1 kHz the cascade is within 0.01 % of |W(j 2 pi f)| from 0.5 to
 * 80 Hz (tests/ride, docs/ride.md); its phase is the continuous phase plus a pure advance of
 * about one sample (1.11 ms at 1 kHz), which no metric here depends on.
 *
 * Metrics over t >= start_s of a signal filtered from its first sample:
 *   rms = sqrt(1/T int a^2 dt), VDV = (int a^4 dt)^(1/4), MTVV = max over t0 of the 1 s
 *   running RMS sqrt(int_{t0-1}^{t0} a^2 dt / 1 s), crest = max |a| / rms (ISO 2631-1 6.2.2:
 *   above 9 the basic RMS method is not sufficient; use MTVV and VDV, 6.3).
 *   Absorbed power (Pradko-Lee, NRMM, Project Chrono): P = mean(y^2) W, y = H applied to a_z in
 *   ft/s^2, H(s) = 14.5 s (s + 44) / ((s + 63)(s^2 + 24 s + 750)).
 *   Legacy NRMM shock: max |a_z| after a 4-pole Butterworth low-pass at 30 Hz, against 2.5 g.
 *
 * Units are SI, angles in radians. Functions return RIDE_OK, RIDE_EINPUT (bad arguments; a
 * message in `why`) or RIDE_ERUN (no memory): the same values as core.h's PX_OK, PX_EINPUT,
 * PX_ERUN, so a caller can pass them on.
 */
#ifndef PITCHX_RIDE_H
#define PITCHX_RIDE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- constants */

enum { RIDE_OK = 0, RIDE_EINPUT = 2, RIDE_ERUN = 3 };

#define RIDE_DEFAULT_START_S 3.0  /* filter transient below 0.5 % by then (docs/ride.md) */
#define RIDE_MIN_RATE_HZ 250.0    /* lowest sample rate accepted */
#define RIDE_K_PITCH_M_RAD 0.4    /* ISO 2631-1 8.2.2.1, seat surface, pitch (ry) */
#define RIDE_CREST_LIMIT 9.0      /* ISO 2631-1 6.2.2 */
#define RIDE_MTVV_RATIO_LIMIT 1.5 /* ISO 2631-1 6.3.3, eq. (6) */
#define RIDE_VDV_RATIO_LIMIT 1.75 /* ISO 2631-1 6.3.3, eq. (7) */
#define RIDE_ABSORBED_LIMIT_W 6.0 /* the NRMM ride limit */
#define RIDE_SHOCK_LP_HZ 30.0     /* legacy NRMM shock low-pass */
#define RIDE_SHOCK_LIMIT_G 2.5    /* legacy NRMM shock limit */
#define RIDE_G_M_S2 9.80665       /* standard gravity, for g units */
#define RIDE_FT_PER_M 3.280839895 /* 1 / 0.3048 */
/* ISO 2631-1:1997 Annex C.3: 50 % of alert, fit persons just detect a Wk-weighted vibration of
 * this peak magnitude (the interquartile range about 0.01 to 0.02 m/s^2) */
#define RIDE_PERCEPTION_PEAK_M_S2 0.015
#define RIDE_MAX_SECTIONS 4
#define RIDE_WHY_MAX 200

/* ---------------------------------------------------------------- filters (filter.c) */

typedef enum ride_weighting { RIDE_WK = 0, RIDE_WE = 1 } ride_weighting;

/* One continuous section N(s)/D(s), coefficients of s^2, s, 1; f_hz its own frequency. */
typedef struct ride_analog {
  double n[3], d[3], f_hz;
} ride_analog;

/* A cascade of digital biquads b0 + b1 z^-1 + b2 z^-2 over 1 + a1 z^-1 + a2 z^-2, with the
 * continuous sections it was designed from (for docs and checks). */
typedef struct ride_filter {
  int ns;
  double fs_hz;
  ride_analog an[RIDE_MAX_SECTIONS];
  double b[RIDE_MAX_SECTIONS][3], a[RIDE_MAX_SECTIONS][3];
  int bilinear[RIDE_MAX_SECTIONS]; /* 1 where the fit fell back to pre-warped bilinear */
} ride_filter;

/* The continuous sections of a weighting (4 for Wk, 3 for We), and |W(j 2 pi f)| from them. */
int ride_weighting_sections(ride_weighting w, ride_analog an[RIDE_MAX_SECTIONS]);
double ride_weighting_mag(ride_weighting w, double f_hz);

/* |N(j w)/D(j w)| of one section and the product over n sections */
double ride_analog_mag(const ride_analog *an, int n, double f_hz);

/* Designs the digital cascade of the given sections at fs_hz (>= RIDE_MIN_RATE_HZ). */
int ride_filter_design(ride_filter *f, const ride_analog *an, int n, double fs_hz, char *why,
                       size_t whylen);
int ride_weighting_filter(ride_filter *f, ride_weighting w, double fs_hz, char *why, size_t whylen);
/* Pradko-Lee absorbed-power filter H(s) on ft/s^2 (two sections) */
int ride_absorbed_filter(ride_filter *f, double fs_hz, char *why, size_t whylen);
/* |H(j 2 pi f)| of the continuous Pradko-Lee filter, W^(1/2) per ft/s^2 */
double ride_absorbed_mag(double f_hz);
/* 4-pole Butterworth low-pass at fc_hz (two sections) */
int ride_lowpass4_filter(ride_filter *f, double fc_hz, double fs_hz, char *why, size_t whylen);

/* y = filter(x), n samples, from rest (zero state). x and y may be the same array. */
void ride_filter_apply(const ride_filter *f, const double *x, double *y, size_t n);

/* |H(e^{j 2 pi f / fs})| of the digital cascade */
double ride_filter_mag(const ride_filter *f, double f_hz);

/* ---------------------------------------------------------------- metrics (metrics.c) */

/* Primitives on n samples at step dt_s (rectangle rule). */
double ride_rms(const double *x, size_t n);
double ride_peak(const double *x, size_t n); /* max |x| */
double ride_vdv(const double *x, size_t n, double dt_s);
/* maximum running RMS over windows of round(window_s / dt_s) samples lying wholly in x;
 * NaN when x is shorter than one window */
double ride_mtvv(const double *x, size_t n, double dt_s, double window_s);
double ride_crest(const double *x, size_t n); /* peak / rms; NaN for an all-zero x */

/* Metrics of one weighted channel over the evaluated span. */
typedef struct ride_axis {
  double rms;        /* weighted RMS: m/s^2 (Wk), rad/s^2 (We) */
  double vdv;        /* m/s^1.75 (Wk), rad/s^1.75 (We) */
  double mtvv;       /* max 1 s running RMS, like rms */
  double peak;       /* max |a_w|, like rms */
  double crest;      /* peak / rms, 1 */
  double mtvv_ratio; /* MTVV / rms, 1 (ISO 2631-1 eq. (6), limit 1.5) */
  double vdv_ratio;  /* VDV / (rms T^(1/4)), 1 (eq. (7), limit 1.75) */
  int crest_above_9; /* the basic method is not sufficient (6.2.2): report MTVV and VDV */
} ride_axis;

typedef struct ride_metrics {
  double start_s, duration_s; /* evaluated span: t_i >= start_s, T = count * dt */
  size_t first, count;        /* the samples it covers */
  ride_axis wk;               /* Wk on the vertical acceleration at the point */
  ride_axis we;               /* We on pitch acceleration, rad/s^2; NaN without theta_ddot */
  double we_equiv_m_s2;       /* RIDE_K_PITCH_M_RAD * we.rms, m/s^2 (the term of eq. (10)) */
  double absorbed_w;          /* Pradko-Lee absorbed power, W */
  int absorbed_above_limit;   /* absorbed_w >= RIDE_ABSORBED_LIMIT_W */
  double shock_peak_m_s2;     /* max |a_z| after the 30 Hz low-pass, m/s^2 */
  double shock_peak_g;        /* the same in g */
  int shock_above_limit;      /* shock_peak_g >= RIDE_SHOCK_LIMIT_G */
} ride_metrics;

/* All metrics of a trace sampled at dt_s from t = 0: az_m_s2 the vertical acceleration at the
 * point, theta_ddot_rad_s2 the pitch acceleration (or NULL). Filters run from the first sample;
 * metrics use t >= start_s, which must leave at least one second. */
int ride_compute(const double *az_m_s2, const double *theta_ddot_rad_s2, size_t n, double dt_s,
                 double start_s, ride_metrics *m, char *why, size_t whylen);

/* The metrics of the sinusoid a person just perceives (docs/ride.md, "The absolute floor of the
 * ride gates"): a(t) = A sin(2 pi f t), A = RIDE_PERCEPTION_PEAK_M_S2 after the weighting, over
 * duration_s, at the point and, divided by RIDE_K_PITCH_M_RAD, as the pitch acceleration:
 *   wk.rms = wk.mtvv = A / sqrt(2), wk.vdv = A (3 T / 8)^(1/4), wk.peak = A, crest sqrt(2);
 *   we.* the same over RIDE_K_PITCH_M_RAD (rad/s^2), we_equiv_m_s2 = A / sqrt(2);
 *   absorbed_w = max_f |H(j 2 pi f)|^2 (A in ft/s^2)^2 / 2 (f the filter's most sensitive
 *   frequency, 0.1 to 100 Hz); shock_peak_m_s2 = A (the 30 Hz low-pass passes it whole).
 * The values a ride gate's absolute floor is a fraction of. */
void ride_perception_metrics(double duration_s, ride_metrics *m);

#ifdef __cplusplus
}
#endif

#endif
