/* Sensitivity measures over a plan's outputs: Morris elementary effects and standardized
 * regression coefficients. */
#include "sweep_internal.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- Morris */

/* Welford's running mean and sum of squared deviations of EE, and the mean of |EE| */
typedef struct ee_acc {
  double mean, m2, abs_sum;
  int n;
} ee_acc;

static void ee_add(ee_acc *a, double ee) {
  a->n++;
  double d = ee - a->mean;
  a->mean += d / a->n;
  a->m2 += d * (ee - a->mean);
  a->abs_sum += fabs(ee);
}

/* The factor that moves between rows i and i + 1 of a trajectory (-1 if not exactly one). */
static int moved(const sweep_plan *p, int i) {
  int k = p->nfactors, which = -1;
  for (int f = 0; f < k; f++) {
    if (p->u[(size_t)(i + 1) * k + f] == p->u[(size_t)i * k + f]) continue;
    if (which >= 0) return -1;
    which = f;
  }
  return which;
}

int sweep_morris(const sweep_plan *p, const double *y, sweep_morris_effect *out, px_err *err) {
  if (!p || p->design != SWEEP_MORRIS || !p->u || !y || !out)
    return px_errorf(err, PX_EINPUT, "sweep_morris: the plan is not a Morris design");
  int k = p->nfactors;
  ee_acc *acc = calloc((size_t)k, sizeof *acc);
  if (!acc) return px_errorf(err, PX_ERUN, "sweep_morris: out of memory");
  for (int t = 0; t < p->r; t++) {
    for (int m = 0; m < k; m++) {
      int i = t * (k + 1) + m, f = moved(p, i);
      if (f < 0 || !isfinite(y[i]) || !isfinite(y[i + 1])) continue;
      double du = p->u[(size_t)(i + 1) * k + f] - p->u[(size_t)i * k + f];
      ee_add(&acc[f], (y[i + 1] - y[i]) / du);
    }
  }
  for (int f = 0; f < k; f++) {
    const ee_acc *a = &acc[f];
    out[f].nee = a->n;
    out[f].mu = a->n ? a->mean : NAN;
    out[f].mu_star = a->n ? a->abs_sum / a->n : NAN;
    out[f].sigma = a->n > 1 ? sqrt(a->m2 / (a->n - 1)) : NAN;
  }
  free(acc);
  return PX_OK;
}

/* ---------------------------------------------------------------- SRC */

/* mean and sample standard deviation of column f over the rows in use */
static void column_stats(const sweep_plan *p, const double *y, int f, double *mean, double *sd) {
  double s = 0, ss = 0;
  int n = 0; /* two passes: the mean, then the squared deviations from it */
  for (int i = 0; i < p->ncases; i++) {
    if (!isfinite(y[i])) continue;
    double v = f < 0 ? y[i] : sweep_plan_x(p, i, f);
    n++;
    s += v;
  }
  *mean = n ? s / n : NAN;
  for (int i = 0; i < p->ncases; i++) {
    if (!isfinite(y[i])) continue;
    double v = f < 0 ? y[i] : sweep_plan_x(p, i, f);
    ss += (v - *mean) * (v - *mean);
  }
  *sd = n > 1 ? sqrt(ss / (n - 1)) : NAN;
}

/* a factor enters the fit when it is a finite number in every row in use and not constant */
static int usable(const sweep_plan *p, const double *y, int f) {
  for (int i = 0; i < p->ncases; i++)
    if (isfinite(y[i]) && !isfinite(sweep_plan_x(p, i, f))) return 0;
  double mean, sd;
  column_stats(p, y, f, &mean, &sd);
  return sd > 0;
}

int sweep_src(const sweep_plan *p, const double *y, double *src, double *r2, px_err *err) {
  if (!p || !y || !src || !r2) return px_errorf(err, PX_EINPUT, "sweep_src: no plan or outputs");
  int k = p->nfactors, m = 0, nc = 1, rc = PX_OK;
  int *col = malloc((size_t)k * sizeof *col);
  double *A = NULL, *b = NULL;
  if (!col) return px_errorf(err, PX_ERUN, "sweep_src: out of memory");
  for (int f = 0; f < k; f++) {
    src[f] = NAN;
    col[f] = usable(p, y, f) ? nc++ : -1;
  }
  *r2 = NAN;
  for (int i = 0; i < p->ncases; i++)
    m += isfinite(y[i]) != 0;
  double ymean, ysd;
  column_stats(p, y, -1, &ymean, &ysd);
  if (m <= nc || !(ysd > 0)) {
    rc = px_errorf(err, PX_EINPUT,
                   "sweep_src: %d cases with an output for %d coefficients%s; accepted: more "
                   "cases than coefficients and an output that varies",
                   m, nc, ysd > 0 ? "" : " and a constant output");
    goto cleanup;
  }
  A = malloc((size_t)m * nc * sizeof *A);
  b = malloc((size_t)m * sizeof *b);
  if (!A || !b) {
    rc = px_errorf(err, PX_ERUN, "sweep_src: out of memory");
    goto cleanup;
  }
  /* column-major: column 0 the intercept, column col[f] the factor's values */
  for (int i = 0, row = 0; i < p->ncases; i++) {
    if (!isfinite(y[i])) continue;
    A[row] = 1.0;
    for (int f = 0; f < k; f++)
      if (col[f] > 0) A[(size_t)col[f] * m + row] = sweep_plan_x(p, i, f);
    b[row++] = y[i];
  }
  lapack_int info = LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', m, nc, 1, A, m, b, m);
  if (info != 0) {
    rc = px_errorf(err, PX_EINPUT,
                   "sweep_src: least squares failed (dgels info %d): the swept factors are "
                   "collinear; accepted: factors that vary independently",
                   (int)info);
    goto cleanup;
  }
  /* b[0..nc) are the coefficients; SS_res from the fit, against the data */
  double ss_res = 0, ss_tot = 0;
  for (int i = 0; i < p->ncases; i++) {
    if (!isfinite(y[i])) continue;
    double fit = b[0];
    for (int f = 0; f < k; f++)
      if (col[f] > 0) fit += b[col[f]] * sweep_plan_x(p, i, f);
    ss_res += (y[i] - fit) * (y[i] - fit);
    ss_tot += (y[i] - ymean) * (y[i] - ymean);
  }
  *r2 = 1.0 - ss_res / ss_tot;
  for (int f = 0; f < k; f++) {
    if (col[f] < 0) continue;
    double mean, sd;
    column_stats(p, y, f, &mean, &sd);
    src[f] = b[col[f]] * sd / ysd;
  }
cleanup:
  free(col);
  free(A);
  free(b);
  return rc;
}
