/* ISO 8608 road profile by inverse FFT: a sum of sinusoids on the lines of a period P.
 *
 *   G_d(n) = G_d(n0) (n / n0)^-2,  n0 = 0.1 cycles/m,  G_d(n0) = 16e-6 m^3 x 4^(class - A)
 *   z(x)   = sum_k a_k sin(2 pi n_k x + phi_k),  n_k = k / P,  a_k = sqrt(2 G_d(n_k) / P)
 *            over the lines k = k_lo .. k_hi with n_min <= k / P <= n_max
 *
 * so that the mean square is sum_k a_k^2 / 2 = sum_k G_d(n_k) dn, dn = 1 / P, the midpoint
 * rule for the PSD's integral over the band. P = M dx with M a power of two (the FFT size) at
 * least the table's sample count, so the road never repeats within a run, and at least
 * 4 / (n_min dx), so that dn <= n_min / 4 resolves the band's steep low end. On the grid
 * x_j = m dx, m taken mod M,
 *
 *   z(m dx) = sum_k a_k sin(2 pi k m / M + phi_k) = Re sum_k X_k e^(2 pi i k m / M) (x 2),
 *   X_k = (a_k / 2) e^(i (phi_k - pi/2)),
 *
 * which is one complex-to-real inverse DFT of size M (FFTW, FFTW_ESTIMATE: the same plan and
 * the same bytes on every call): O(M log M) instead of the O(n N) of summing the lines. The
 * phases phi_k are uniform on [0, 2 pi) from xoshiro256** seeded by splitmix64(seed), drawn in
 * order k = k_lo .. k_hi.
 */
#include "terrain_internal.h"

#include <fftw3.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

/* ---------------------------------------------------------------- spectrum */

double terrain_iso8608_gd0(char cls) {
  if (cls >= 'a' && cls <= 'h') cls = (char)(cls - 'a' + 'A');
  if (cls < 'A' || cls > 'H') return NAN;
  return 16e-6 * ldexp(1.0, 2 * (cls - 'A'));
}

size_t terrain_iso8608_period(double n_min, double dx, size_t n) {
  double want = 4.0 / (n_min * dx);
  if (!(want <= (double)TERRAIN_MAX_SAMPLES) || n > TERRAIN_MAX_SAMPLES) return 0;
  size_t m = 1;
  while (m < n || (double)m < want)
    m <<= 1;
  return m;
}

int terrain_iso8608_lines(const cfg_terrain *cfg, size_t m, double dx, terrain_iso_line **out,
                          size_t *nl, px_err *err) {
  double P = (double)m * dx, g0 = terrain_iso8608_gd0(cfg->iso_class), n0 = 0.1;
  double klo = ceil(cfg->iso_n_min_cpm * P), khi = floor(cfg->iso_n_max_cpm * P);
  *out = NULL;
  *nl = 0;
  if (!(khi >= klo) || !(khi < 0.5 * (double)m))
    return px_errorf(err, PX_EINPUT,
                     "terrain iso8608: no line k / %g m in [%g, %g] cycles/m below the Nyquist "
                     "frequency; accepted: a wider band",
                     P, cfg->iso_n_min_cpm, cfg->iso_n_max_cpm);
  size_t n = (size_t)(khi - klo) + 1;
  terrain_iso_line *L = malloc(n * sizeof *L);
  if (!L) return px_errorf(err, PX_ERUN, "terrain iso8608: out of memory for %zu lines", n);
  px_rng g; /* core.h: xoshiro256** seeded by four splitmix64 outputs from the seed */
  px_rng_seed(&g, (uint64_t)cfg->seed);
  for (size_t i = 0; i < n; i++) {
    double k = klo + (double)i, nk = k / P;
    L[i].k = (size_t)k;
    L[i].n_cpm = nk;
    L[i].a_m = sqrt(2.0 * g0 * (n0 / nk) * (n0 / nk) / P);
    L[i].phi_rad = px_rng_unit(&g) * 2.0 * M_PI;
  }
  *out = L;
  *nl = n;
  return PX_OK;
}

/* ---------------------------------------------------------------- synthesis */

int terrain_iso8608_fill(const cfg_terrain *cfg, size_t m, long long k0, double dx, double *x,
                         double *z, size_t n, double *ms, size_t *nlines, px_err *err) {
  terrain_iso_line *L = NULL;
  size_t nl = 0;
  double *y = NULL;
  fftw_complex *X = NULL;
  int rc = terrain_iso8608_lines(cfg, m, dx, &L, &nl, err);
  if (rc) goto cleanup;
  y = fftw_malloc(m * sizeof *y);
  X = fftw_malloc((m / 2 + 1) * sizeof *X);
  if (!y || !X) {
    rc = px_errorf(err, PX_ERUN, "terrain iso8608: out of memory for an FFT of %zu points", m);
    goto cleanup;
  }
  /* the plan first: FFTW_ESTIMATE leaves the arrays alone while planning */
  fftw_plan plan = fftw_plan_dft_c2r_1d((int)m, X, y, FFTW_ESTIMATE);
  if (!plan) {
    rc = px_errorf(err, PX_ERUN, "terrain iso8608: no FFTW plan for %zu points", m);
    goto cleanup;
  }
  for (size_t k = 0; k <= m / 2; k++)
    X[k][0] = X[k][1] = 0.0;
  *ms = 0;
  for (size_t i = 0; i < nl; i++) {
    X[L[i].k][0] = 0.5 * L[i].a_m * sin(L[i].phi_rad);  /* (a/2) cos(phi - pi/2) */
    X[L[i].k][1] = -0.5 * L[i].a_m * cos(L[i].phi_rad); /* (a/2) sin(phi - pi/2) */
    *ms += 0.5 * L[i].a_m * L[i].a_m;
  }
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  long long M = (long long)m, r = ((k0 % M) + M) % M; /* y index of sample j, mod M */
  for (size_t j = 0; j < n; j++, r = r + 1 == M ? 0 : r + 1) {
    x[j] = (double)(k0 + (long long)j) * dx;
    z[j] = y[r];
  }
  *nlines = nl;

cleanup:
  free(L);
  fftw_free(y);
  fftw_free(X);
  return rc;
}
