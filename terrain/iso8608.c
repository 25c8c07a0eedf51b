/* ISO 8608 road profile by the sum of sinusoids.
 *
 *   G_d(n) = G_d(n0) (n / n0)^-2,  n0 = 0.1 cycles/m,  G_d(n0) = 16e-6 m^3 x 4^(class - A)
 *   z(x)   = sum_i a_i sin(2 pi n_i x + phi_i),  a_i = sqrt(2 G_d(n_i) dn)
 *   n_i    = n_min + (i + 1/2) dn,  dn = (n_max - n_min) / N,  i = 0 .. N-1
 *
 * so that the mean square is sum_i a_i^2 / 2 = sum_i G_d(n_i) dn, the midpoint rule for the
 * integral of the one-sided displacement PSD over the band. The phases phi_i are uniform on
 * [0, 2 pi) from xoshiro256** seeded by splitmix64(seed), drawn in order i = 0 .. N-1, so the
 * same seed gives the same phases on every platform.
 */
#include "terrain_internal.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

/* ---------------------------------------------------------------- prng */

static uint64_t splitmix64(uint64_t *s) {
  uint64_t z = (*s += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

static uint64_t rotl(uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

/* xoshiro256** 1.0 (Blackman and Vigna) */
static uint64_t xoshiro(uint64_t s[4]) {
  uint64_t r = rotl(s[1] * 5, 7) * 9;
  uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return r;
}

/* ---------------------------------------------------------------- spectrum */

double terrain_iso8608_gd0(char cls) {
  if (cls >= 'a' && cls <= 'h') cls = (char)(cls - 'a' + 'A');
  if (cls < 'A' || cls > 'H') return NAN;
  return 16e-6 * ldexp(1.0, 2 * (cls - 'A'));
}

size_t terrain_iso8608_components(double n_min, double n_max, double length_m) {
  double want = ceil((n_max - n_min) * length_m);
  if (!(want > 1000.0)) return 1000;
  if (want > 65536.0) return 65536;
  return (size_t)want;
}

/* ---------------------------------------------------------------- synthesis */

/* Exact sin/cos restart every BLOCK samples; between, the phasor is rotated by the
 * per-sample angle (4 multiplies instead of a sin), which keeps the rounding drift near
 * 1e-14 of the amplitude. */
#define BLOCK 256

int terrain_iso8608_fill(const cfg_terrain *cfg, size_t ncomp, long long k0, double dx, double *x,
                         double *z, size_t n, px_err *err) {
  double *ph = malloc(ncomp * sizeof *ph);
  if (!ph) return px_errorf(err, PX_ERUN, "terrain iso8608: out of memory for %zu phases", ncomp);

  uint64_t sm = (uint64_t)cfg->seed, st[4];
  for (int k = 0; k < 4; k++)
    st[k] = splitmix64(&sm);
  for (size_t i = 0; i < ncomp; i++)
    ph[i] = (double)(xoshiro(st) >> 11) * 0x1.0p-53 * 2.0 * M_PI;

  for (size_t j = 0; j < n; j++) {
    x[j] = (double)(k0 + (long long)j) * dx;
    z[j] = 0.0;
  }

  /* four components at a time: independent phasor chains, so the rotations overlap */
  const double n0 = 0.1, g0 = terrain_iso8608_gd0(cfg->iso_class);
  const double dn = (cfg->iso_n_max_cpm - cfg->iso_n_min_cpm) / (double)ncomp;
  for (size_t i0 = 0; i0 < ncomp; i0 += 4) {
    double a[4] = {0, 0, 0, 0}, w[4] = {0, 0, 0, 0}, p[4] = {0, 0, 0, 0};
    double cr[4], sr[4];
    for (size_t q = 0; q < 4 && i0 + q < ncomp; q++) {
      double ni = cfg->iso_n_min_cpm + ((double)(i0 + q) + 0.5) * dn;
      double gd = g0 * (n0 / ni) * (n0 / ni);
      a[q] = sqrt(2.0 * gd * dn);
      w[q] = 2.0 * M_PI * ni;
      p[q] = ph[i0 + q];
    }
    for (int q = 0; q < 4; q++)
      cr[q] = cos(w[q] * dx), sr[q] = sin(w[q] * dx);
    for (size_t j0 = 0; j0 < n; j0 += BLOCK) {
      double c[4], s[4];
      for (int q = 0; q < 4; q++) {
        double th = w[q] * x[j0] + p[q];
        c[q] = cos(th);
        s[q] = sin(th);
      }
      size_t j1 = j0 + BLOCK < n ? j0 + BLOCK : n;
      for (size_t j = j0; j < j1; j++) {
        z[j] += (a[0] * s[0] + a[1] * s[1]) + (a[2] * s[2] + a[3] * s[3]);
        for (int q = 0; q < 4; q++) {
          double cn = c[q] * cr[q] - s[q] * sr[q];
          s[q] = s[q] * cr[q] + c[q] * sr[q];
          c[q] = cn;
        }
      }
    }
  }
  free(ph);
  return PX_OK;
}
