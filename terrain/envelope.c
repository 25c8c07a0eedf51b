/* Enveloping: a centred moving average of the profile over a base length B.
 *
 *   zbar(x) = (1/B) * integral of z(s) ds over [x - B/2, x + B/2]
 *
 * computed exactly for the piecewise-linear table (z held constant beyond its ends, as
 * terrain_height reads it). zbar is piecewise quadratic with breakpoints at x_i - B/2 and
 * x_i + B/2, so the new table holds zbar exactly at every x_i and every x_i +- B/2 inside
 * [x_0, x_n-1] (points closer than 1e-9 m merged). A sinusoid of wavelength lambda is scaled
 * by sin(pi B / lambda) / (pi B / lambda); the mean of a long profile is kept.
 */
#include "terrain.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* integral of (z - zm) from x_0 to q, with F[i] the integral up to x_i and *k a segment
 * cursor for monotone queries */
static double integral(const terrain *tr, const double *F, double zm, double q, size_t *k) {
  size_t n = tr->n;
  if (q <= tr->x[0]) return (q - tr->x[0]) * (tr->z[0] - zm);
  if (q >= tr->x[n - 1]) return F[n - 1] + (q - tr->x[n - 1]) * (tr->z[n - 1] - zm);
  size_t i = *k;
  while (i + 2 < n && tr->x[i + 1] <= q)
    i++;
  while (i > 0 && tr->x[i] > q)
    i--;
  *k = i;
  double h = q - tr->x[i];
  double zi = tr->z[i] - zm;
  double zq = zi + h * (tr->z[i + 1] - tr->z[i]) / (tr->x[i + 1] - tr->x[i]);
  return F[i] + 0.5 * h * (zi + zq);
}

int terrain_envelope(terrain *tr, double base_m, px_err *err) {
  if (!tr || tr->n < 2 || !tr->x || !tr->z)
    return px_errorf(err, PX_EINPUT, "terrain envelope: no table");
  if (!(base_m >= 0) || !isfinite(base_m))
    return px_errorf(err, PX_EINPUT, "terrain: envelope_m %g; accepted: a finite length >= 0 m",
                     base_m);
  if (base_m == 0) return PX_OK;

  size_t n = tr->n, m = 0;
  double *F = NULL, *q = NULL, *zq = NULL;
  int rc = PX_OK;
  if (n > ((size_t)-1) / (3 * sizeof(double))) {
    rc = px_errorf(err, PX_ERUN, "terrain envelope: table of %zu samples too large", n);
    goto cleanup;
  }
  F = malloc(n * sizeof *F);
  q = malloc(3 * n * sizeof *q);
  zq = malloc(3 * n * sizeof *zq);
  if (!F || !q || !zq) {
    rc = px_errorf(err, PX_ERUN, "terrain envelope: out of memory for %zu samples", 3 * n);
    goto cleanup;
  }

  /* the mean is taken out first so that F stays small and cancellation harmless */
  double zm = 0;
  for (size_t i = 0; i < n; i++)
    zm += tr->z[i];
  zm /= (double)n;
  F[0] = 0;
  for (size_t i = 1; i < n; i++)
    F[i] = F[i - 1] + 0.5 * (tr->x[i] - tr->x[i - 1]) * ((tr->z[i] - zm) + (tr->z[i - 1] - zm));

  /* merge x_i - h, x_i, x_i + h (each sorted) inside [x_0, x_n-1] */
  const double h = 0.5 * base_m, lo = tr->x[0], hi = tr->x[n - 1];
  size_t a = 0, b = 0, c = 0;
  for (;;) {
    double va = a < n ? tr->x[a] - h : INFINITY;
    double vb = b < n ? tr->x[b] : INFINITY;
    double vc = c < n ? tr->x[c] + h : INFINITY;
    double v = va < vb ? (va < vc ? va : vc) : (vb < vc ? vb : vc);
    if (v == INFINITY) break;
    if (v == va)
      a++;
    else if (v == vb)
      b++;
    else
      c++;
    if (v < lo || v > hi) continue;
    if (m && v - q[m - 1] < 1e-9 + 1e-15 * fabs(v)) {
      if (v == lo || v == hi || v == vb) q[m - 1] = v; /* keep the table's own points exact */
      continue;
    }
    q[m++] = v;
  }

  size_t k1 = 0, k2 = 0;
  for (size_t j = 0; j < m; j++) {
    double i1 = integral(tr, F, zm, q[j] - h, &k1);
    double i2 = integral(tr, F, zm, q[j] + h, &k2);
    zq[j] = zm + (i2 - i1) / base_m;
  }

  free(tr->x);
  free(tr->z);
  tr->x = q;
  tr->z = zq;
  tr->n = m;
  q = zq = NULL;
  size_t dl = strlen(tr->description);
  snprintf(tr->description + dl, sizeof tr->description - dl,
           "; enveloped by a centred moving average over %g m", base_m);

cleanup:
  free(F);
  free(q);
  free(zq);
  return rc;
}
