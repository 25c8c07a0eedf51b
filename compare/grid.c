/* The common window and grid, the same whichever trace is named first.
 *
 * Window: [max(ref first, test first, start_s), min(ref last, test last, end_s when > 0)].
 * Grid: the coarser trace's own samples in the window (the reference's when the rates are
 * equal). The finer trace is low-passed and resampled onto it in one step, by a Hann-windowed
 * sinc at the coarser trace's Nyquist frequency fc = 1 / (2 dt_c):
 *   y(q) = sum_j x_j h(t_j - q) / sum_j h(t_j - q),
 *   h(tau) = sinc(2 fc tau) (1/2 + 1/2 cos(pi tau / T)) for |tau| < T = CMP_AA_HALF dt_c,
 * normalized so that a constant passes unchanged. A trace with the grid's own samples is
 * copied. When either trace is not uniformly sampled in the window, both are interpolated
 * linearly onto a uniform grid at the coarser mean step (no spectrum without uniform samples).
 */
#include "compare_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define GRID_TOL 1e-6    /* same sample time: within this fraction of the step */
#define UNIFORM_TOL 1e-4 /* uniform grid: every step within this fraction of the mean step */
#define CMP_AA_HALF 8.0  /* half-length of the anti-alias kernel, in coarse steps */

void cmp_grid_free(cmp_grid *g) {
  free(g->t);
  memset(g, 0, sizeof *g);
}

/* the indices [*a, *b) of t inside [t0 - eps, t1 + eps] */
static void span(const double *t, size_t n, double t0, double t1, double eps, size_t *a,
                 size_t *b) {
  size_t i = 0;
  while (i < n && t[i] < t0 - eps)
    i++;
  *a = i;
  while (i < n && t[i] <= t1 + eps)
    i++;
  *b = i;
}

static int is_uniform(const double *t, size_t a, size_t b, double dt) {
  for (size_t i = a + 1; i < b; i++)
    if (fabs(t[i] - t[i - 1] - dt) > UNIFORM_TOL * dt) return 0;
  return 1;
}

/* the grid as given samples of one trace, and how the other side reaches it */
static int grid_from(cmp_grid *g, const double *t, size_t a, size_t b) {
  g->n = b - a;
  g->t = malloc(g->n * sizeof *g->t);
  if (!g->t) return PX_ERUN;
  memcpy(g->t, t + a, g->n * sizeof *g->t);
  return PX_OK;
}

static int coincide(const double *t, size_t nt, size_t a, const cmp_grid *g) {
  if (a + g->n > nt) return 0;
  for (size_t i = 0; i < g->n; i++)
    if (fabs(t[a + i] - g->t[i]) > GRID_TOL * g->dt) return 0;
  return 1;
}

int cmp_window_check(const cmp_table *ref, const cmp_table *test, const cfg_compare *cfg,
                     px_err *err) {
  const cmp_table *tab[2] = {ref, test};
  double t0 = fmax(fmax(ref->col[0][0], test->col[0][0]), cfg->start_s);
  double t1 = fmin(ref->col[0][ref->n - 1], test->col[0][test->n - 1]);
  if (cfg->end_s > 0) t1 = fmin(t1, cfg->end_s);
  for (int s = 0; s < 2; s++) {
    const cmp_table *x = tab[s], *o = tab[1 - s];
    double dt = x->n > 1 ? (x->col[0][x->n - 1] - x->col[0][0]) / (double)(x->n - 1) : 0;
    size_t a, b;
    span(x->col[0], x->n, t0, t1, 1e-9 * dt, &a, &b);
    if (t1 > t0 && b - a >= CMP_MIN_WINDOW_SAMPLES) continue;
    return px_errorf(err, PX_EINPUT,
                     "%s: the window [%.9g, %.9g] s that both traces cover holds %zu of its "
                     "samples (it spans %.9g..%.9g s in %zu samples, the %s %.9g..%.9g s, "
                     "start_s %.9g, end_s %.9g); accepted: at least %d samples of each trace in "
                     "the window (check --time-scale, start_s and end_s)",
                     x->source, t0, t1, t1 > t0 ? b - a : 0, x->col[0][0], x->col[0][x->n - 1],
                     x->n, s ? "reference" : "test", o->col[0][0], o->col[0][o->n - 1],
                     cfg->start_s, cfg->end_s, CMP_MIN_WINDOW_SAMPLES);
  }
  return PX_OK;
}

int cmp_grid_build(const cmp_table *ref, const cmp_table *test, const cfg_compare *cfg,
                   cmp_result *res, cmp_grid *g, px_err *err) {
  const cmp_table *tab[2] = {ref, test};
  const double *tr = ref->col[0], *tt = test->col[0];
  memset(g, 0, sizeof *g);
  double t0 = fmax(fmax(tr[0], tt[0]), cfg->start_s);
  double t1 = fmin(tr[ref->n - 1], tt[test->n - 1]);
  if (cfg->end_s > 0) t1 = fmin(t1, cfg->end_s);
  res->ref_dt_s = (tr[ref->n - 1] - tr[0]) / (double)(ref->n - 1);
  res->test_dt_s = (tt[test->n - 1] - tt[0]) / (double)(test->n - 1);
  double eps = 1e-9 * fmin(res->ref_dt_s, res->test_dt_s);
  size_t a[2], b[2];
  double dt[2];
  int uni[2];
  for (int s = 0; s < 2; s++) {
    span(tab[s]->col[0], tab[s]->n, t0, t1, eps, &a[s], &b[s]);
    size_t m = b[s] - a[s];
    dt[s] = m >= 2 ? (tab[s]->col[0][b[s] - 1] - tab[s]->col[0][a[s]]) / (double)(m - 1) : 0;
    uni[s] = m >= 2 && is_uniform(tab[s]->col[0], a[s], b[s], dt[s]);
  }
  int coarse = dt[1] > dt[0] * (1 + GRID_TOL) ? 1 : 0; /* ties: the reference's grid */
  size_t nc = b[coarse] - a[coarse];
  if (!(t1 > t0) || nc < 4) {
    return px_errorf(err, PX_EINPUT,
                     "window [%.9g, %.9g] s holds %zu samples of the coarser trace: reference "
                     "%.9g..%.9g s, test %.9g..%.9g s, start_s %.9g, end_s %.9g; accepted: a "
                     "window with at least 4",
                     t0, t1, nc, tr[0], tr[ref->n - 1], tt[0], tt[test->n - 1], cfg->start_s,
                     cfg->end_s);
  }
  if (cmp_window_check(ref, test, cfg, err)) return PX_EINPUT;
  res->t0_s = t0;
  res->t1_s = t1;
  if (uni[0] && uni[1]) {
    int fine = 1 - coarse;
    g->dt = dt[coarse];
    if (grid_from(g, tab[coarse]->col[0], a[coarse], b[coarse])) return PX_ERUN;
    g->how[coarse] = CMP_SRC_COPY;
    g->at[coarse] = a[coarse];
    if (coincide(tab[fine]->col[0], tab[fine]->n, a[fine], g)) {
      g->how[fine] = CMP_SRC_COPY;
      g->at[fine] = a[fine];
      res->resampled = CMP_RESAMPLE_NONE;
    } else {
      g->how[fine] = CMP_SRC_LOWPASS;
      g->fc_Hz = 0.5 / g->dt;
      res->resampled = fine == 1 ? CMP_RESAMPLE_TEST : CMP_RESAMPLE_REF;
      /* only where the kernel has the finer trace on both sides */
      const double *tf = tab[fine]->col[0];
      double T = CMP_AA_HALF * g->dt, lo = tf[0] + T, hi = tf[tab[fine]->n - 1] - T;
      size_t i0 = 0, i1 = g->n;
      while (i0 < g->n && g->t[i0] < lo - eps)
        i0++;
      while (i1 > i0 && g->t[i1 - 1] > hi + eps)
        i1--;
      if (i1 - i0 < 4)
        return px_errorf(err, PX_EINPUT,
                         "window [%.9g, %.9g] s: fewer than 4 samples of the coarser trace lie "
                         "%.3g s inside the finer one's span, as its anti-alias filter needs; "
                         "accepted: traces that overlap by more",
                         t0, t1, T);
      memmove(g->t, g->t + i0, (i1 - i0) * sizeof *g->t);
      g->n = i1 - i0;
      g->at[coarse] += i0;
      res->t0_s = fmax(t0, g->t[0]);
      res->t1_s = fmin(t1, g->t[g->n - 1]);
    }
  } else {
    g->dt = fmax(dt[0], dt[1]);
    g->n = (size_t)floor((t1 - t0) / g->dt + 1e-9) + 1;
    g->t = malloc(g->n * sizeof *g->t);
    if (!g->t) return PX_ERUN;
    for (size_t i = 0; i < g->n; i++)
      g->t[i] = t0 + g->dt * (double)i;
    g->how[0] = g->how[1] = CMP_SRC_LINEAR;
    res->resampled = CMP_RESAMPLE_BOTH;
  }
  res->n = g->n;
  res->dt_s = g->dt;
  res->aa_cutoff_Hz = g->fc_Hz;
  return PX_OK;
}

/* the windowed-sinc low-pass of (t, y) evaluated at each grid time */
static void lowpass(const cmp_grid *g, const double *t, const double *y, size_t n, double *out) {
  double T = CMP_AA_HALF * g->dt, w2 = 2.0 * g->fc_Hz;
  size_t lo = 0;
  for (size_t i = 0; i < g->n; i++) {
    double q = g->t[i], s = 0, sw = 0;
    while (lo + 1 < n && t[lo] <= q - T)
      lo++;
    for (size_t j = lo; j < n && t[j] < q + T; j++) {
      double tau = t[j] - q;
      if (tau <= -T) continue;
      double x = w2 * tau;
      double h =
          (fabs(x) < 1e-12 ? 1.0 : sin(M_PI * x) / (M_PI * x)) * (0.5 + 0.5 * cos(M_PI * tau / T));
      s += h * y[j];
      sw += h;
    }
    out[i] = sw != 0 ? s / sw : y[lo];
  }
}

static void linear(const cmp_grid *g, const double *t, const double *y, size_t n, double *out) {
  size_t k = 0;
  for (size_t i = 0; i < g->n; i++) {
    double q = g->t[i];
    while (k + 2 < n && t[k + 1] <= q)
      k++;
    double s = (q - t[k]) / (t[k + 1] - t[k]);
    out[i] = y[k] + fmin(fmax(s, 0), 1) * (y[k + 1] - y[k]);
  }
}

void cmp_grid_sample(const cmp_grid *g, const cmp_table *tab, int side, int j, double scale,
                     double *out) {
  const double *t = tab->col[0], *y = tab->col[j];
  if (g->how[side] == CMP_SRC_COPY)
    memcpy(out, y + g->at[side], g->n * sizeof *out);
  else if (g->how[side] == CMP_SRC_LOWPASS)
    lowpass(g, t, y, tab->n, out);
  else
    linear(g, t, y, tab->n, out);
  if (scale != 1.0)
    for (size_t i = 0; i < g->n; i++)
      out[i] *= scale;
}
