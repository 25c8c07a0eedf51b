/* Ride metrics of a weighted signal (ISO 2631-1:1997 6.1, 6.2, 6.3; Pradko-Lee; NRMM).
 *
 *   rms   = sqrt(1/N sum a_i^2)                          eq. (1)
 *   VDV   = (sum a_i^4 dt)^(1/4)                         eq. (5), rectangle rule
 *   a(t0) = sqrt(1/tau sum_{t0 - tau < t_i <= t0} a_i^2 dt), tau = 1 s; MTVV = max a(t0)
 *                                                        eq. (2), (4), linear integration
 *   crest = max |a_i| / rms                              6.2.1
 *   P     = 1/N sum y_i^2, y = H(a_z in ft/s^2)          absorbed power, W
 */
#include "ride.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- primitives */

double ride_rms(const double *x, size_t n) {
  if (n == 0) return NAN;
  double s = 0.0;
  for (size_t i = 0; i < n; i++)
    s += x[i] * x[i];
  return sqrt(s / (double)n);
}

double ride_peak(const double *x, size_t n) {
  double p = 0.0;
  for (size_t i = 0; i < n; i++)
    p = fmax(p, fabs(x[i]));
  return n ? p : NAN;
}

double ride_vdv(const double *x, size_t n, double dt_s) {
  double s = 0.0;
  for (size_t i = 0; i < n; i++) {
    double q = x[i] * x[i];
    s += q * q;
  }
  return n ? pow(s * dt_s, 0.25) : NAN;
}

double ride_mtvv(const double *x, size_t n, double dt_s, double window_s) {
  size_t w = (size_t)llround(window_s / dt_s);
  if (w < 1 || w > n) return NAN;
  double s = 0.0, best = 0.0;
  for (size_t i = 0; i < w; i++)
    s += x[i] * x[i];
  best = s;
  for (size_t i = w; i < n; i++) { /* slide by one: add x[i], drop x[i - w] */
    s += x[i] * x[i] - x[i - w] * x[i - w];
    best = fmax(best, s);
  }
  return sqrt(fmax(best, 0.0) / (double)w);
}

double ride_crest(const double *x, size_t n) {
  double r = ride_rms(x, n);
  return r > 0.0 ? ride_peak(x, n) / r : NAN;
}

/* ---------------------------------------------------------------- one weighted channel */

static void axis_metrics(const double *aw, size_t n, double dt, ride_axis *a) {
  double T = (double)n * dt;
  a->rms = ride_rms(aw, n);
  a->vdv = ride_vdv(aw, n, dt);
  a->mtvv = ride_mtvv(aw, n, dt, 1.0);
  a->peak = ride_peak(aw, n);
  a->crest = ride_crest(aw, n);
  a->mtvv_ratio = a->rms > 0.0 ? a->mtvv / a->rms : NAN;
  a->vdv_ratio = a->rms > 0.0 ? a->vdv / (a->rms * pow(T, 0.25)) : NAN;
  a->crest_above_9 = a->crest > RIDE_CREST_LIMIT;
}

static void axis_nan(ride_axis *a) {
  a->rms = a->vdv = a->mtvv = a->peak = a->crest = a->mtvv_ratio = a->vdv_ratio = NAN;
  a->crest_above_9 = 0;
}

static int check_input(const double *az, size_t n, double dt, double start_s, const double *th,
                       char *why, size_t whylen) {
  if (!az || !(dt > 0.0) || !isfinite(dt) || !(1.0 / dt >= RIDE_MIN_RATE_HZ)) {
    snprintf(why, whylen, "ride: time step %g s; accepted: 0 < dt <= %g s", dt,
             1.0 / RIDE_MIN_RATE_HZ);
    return RIDE_EINPUT;
  }
  if (!(start_s >= 0.0) || !((double)n * dt - start_s >= 1.0)) {
    snprintf(why, whylen,
             "ride: start_s %g s on a %g s trace; accepted: 0 <= start_s <= duration - 1 s",
             start_s, (double)n * dt);
    return RIDE_EINPUT;
  }
  for (size_t i = 0; i < n; i++)
    if (!isfinite(az[i]) || (th && !isfinite(th[i]))) {
      snprintf(why, whylen, "ride: sample %zu is not finite; accepted: finite values", i);
      return RIDE_EINPUT;
    }
  return RIDE_OK;
}

/* ---------------------------------------------------------------- everything */

int ride_compute(const double *az_m_s2, const double *theta_ddot_rad_s2, size_t n, double dt_s,
                 double start_s, ride_metrics *m, char *why, size_t whylen) {
  int st = check_input(az_m_s2, n, dt_s, start_s, theta_ddot_rad_s2, why, whylen);
  double *y = NULL;
  if (st != RIDE_OK) goto cleanup;
  memset(m, 0, sizeof *m);
  double fs = 1.0 / dt_s;
  m->first = (size_t)ceil(start_s / dt_s - 1e-9);
  m->count = n - m->first;
  m->start_s = (double)m->first * dt_s;
  m->duration_s = (double)m->count * dt_s;
  if (!(y = malloc(n * sizeof *y))) {
    snprintf(why, whylen, "ride: no memory for %zu samples", n);
    st = RIDE_ERUN;
    goto cleanup;
  }
  ride_filter f;
  const double *ys = y + m->first;
  if ((st = ride_weighting_filter(&f, RIDE_WK, fs, why, whylen)) != RIDE_OK) goto cleanup;
  ride_filter_apply(&f, az_m_s2, y, n);
  axis_metrics(ys, m->count, dt_s, &m->wk);

  axis_nan(&m->we);
  m->we_equiv_m_s2 = NAN;
  if (theta_ddot_rad_s2) {
    if ((st = ride_weighting_filter(&f, RIDE_WE, fs, why, whylen)) != RIDE_OK) goto cleanup;
    ride_filter_apply(&f, theta_ddot_rad_s2, y, n);
    axis_metrics(ys, m->count, dt_s, &m->we);
    m->we_equiv_m_s2 = RIDE_K_PITCH_M_RAD * m->we.rms;
  }

  if ((st = ride_absorbed_filter(&f, fs, why, whylen)) != RIDE_OK) goto cleanup;
  for (size_t i = 0; i < n; i++)
    y[i] = az_m_s2[i] * RIDE_FT_PER_M;
  ride_filter_apply(&f, y, y, n);
  double r = ride_rms(ys, m->count);
  m->absorbed_w = r * r;
  m->absorbed_above_limit = m->absorbed_w >= RIDE_ABSORBED_LIMIT_W;

  if ((st = ride_lowpass4_filter(&f, RIDE_SHOCK_LP_HZ, fs, why, whylen)) != RIDE_OK) goto cleanup;
  ride_filter_apply(&f, az_m_s2, y, n);
  m->shock_peak_m_s2 = ride_peak(ys, m->count);
  m->shock_peak_g = m->shock_peak_m_s2 / RIDE_G_M_S2;
  m->shock_above_limit = m->shock_peak_g >= RIDE_SHOCK_LIMIT_G;

cleanup:
  free(y);
  return st;
}

/* ---------------------------------------------------------------- the perception level */

/* max over f of |H|, on a logarithmic grid of 4001 points from 0.1 to 100 Hz (ratio 1.0017
 * a point: |H|^2 within 1e-5 of its peak) */
static double absorbed_peak_mag(void) {
  double best = 0.0;
  for (int i = 0; i <= 4000; i++)
    best = fmax(best, ride_absorbed_mag(0.1 * pow(1000.0, i / 4000.0)));
  return best;
}

void ride_perception_metrics(double duration_s, ride_metrics *m) {
  const double A = RIDE_PERCEPTION_PEAK_M_S2, k = RIDE_K_PITCH_M_RAD;
  memset(m, 0, sizeof *m);
  m->duration_s = duration_s;
  ride_axis *ax[2] = {&m->wk, &m->we};
  for (int i = 0; i < 2; i++) {
    double a = i ? A / k : A;
    ax[i]->rms = ax[i]->mtvv = a / sqrt(2.0);
    ax[i]->vdv = a * pow(3.0 * duration_s / 8.0, 0.25);
    ax[i]->peak = a;
    ax[i]->crest = sqrt(2.0);
    ax[i]->mtvv_ratio = 1.0;
    ax[i]->vdv_ratio = pow(1.5, 0.25);
  }
  m->we_equiv_m_s2 = A / sqrt(2.0);
  double h = absorbed_peak_mag() * A * RIDE_FT_PER_M;
  m->absorbed_w = 0.5 * h * h;
  m->shock_peak_m_s2 = A;
  m->shock_peak_g = A / RIDE_G_M_S2;
}
