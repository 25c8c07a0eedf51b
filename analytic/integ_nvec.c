/* Vector kernels for the integrators' 4-vectors x = (theta, phi, th', phi').
 *
 * The SUNDIALS 6.4.1 libraries of Debian 12 (libsundials-*6.4.1+dfsg1-3) are compiled without
 * optimization: every N_Vector operation of nvector_serial keeps its locals on the stack, and
 * at n = 4 the integrators spent about half their instructions in those loops (callgrind,
 * docs/performance.md). The serial vector's data layout stays as it is (NV_DATA_S, so
 * N_VGetArrayPointer, the dense matrix and the dense linear solver work unchanged); only the
 * operations table is pointed at the same arithmetic compiled with this project's flags. Each
 * kernel does what its nvector_serial namesake does, in the same order of operations and with
 * the same special cases of N_VLinearSum and N_VLinearCombination, so the results are the
 * same doubles. Clones copy the table, so setting it on the solver's first vector is enough.
 */
#include "integ_internal.h"

#include <nvector/nvector_serial.h>

#define LEN(v) NV_LENGTH_S(v)
#define DAT(v) NV_DATA_S(v)

static void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  sunindextype n = LEN(x);
  sunrealtype *xd = DAT(x), *yd = DAT(y), *zd = DAT(z);
  if (b == 1.0 && z == y) { /* y += a x */
    for (sunindextype i = 0; i < n; i++)
      yd[i] += a * xd[i];
    return;
  }
  if (a == 1.0 && z == x) { /* x += b y */
    for (sunindextype i = 0; i < n; i++)
      xd[i] += b * yd[i];
    return;
  }
  if (a == 1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; i++)
      zd[i] = xd[i] + yd[i];
    return;
  }
  if ((a == 1.0 && b == -1.0) || (a == -1.0 && b == 1.0)) {
    sunrealtype *p = a == 1.0 ? xd : yd, *m = a == 1.0 ? yd : xd; /* z = p - m */
    for (sunindextype i = 0; i < n; i++)
      zd[i] = p[i] - m[i];
    return;
  }
  if (a == 1.0 || b == 1.0) { /* z = c v1 + v2 */
    sunrealtype c = a == 1.0 ? b : a, *v1 = a == 1.0 ? yd : xd, *v2 = a == 1.0 ? xd : yd;
    for (sunindextype i = 0; i < n; i++)
      zd[i] = c * v1[i] + v2[i];
    return;
  }
  if (a == -1.0 || b == -1.0) { /* z = c v1 - v2 */
    sunrealtype c = a == -1.0 ? b : a, *v1 = a == -1.0 ? yd : xd, *v2 = a == -1.0 ? xd : yd;
    for (sunindextype i = 0; i < n; i++)
      zd[i] = c * v1[i] - v2[i];
    return;
  }
  if (a == b) {
    for (sunindextype i = 0; i < n; i++)
      zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (a == -b) {
    for (sunindextype i = 0; i < n; i++)
      zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  for (sunindextype i = 0; i < n; i++)
    zd[i] = a * xd[i] + b * yd[i];
}

static void vconst(sunrealtype c, N_Vector z) {
  for (sunindextype i = 0; i < LEN(z); i++)
    DAT(z)[i] = c;
}

static void prod(N_Vector x, N_Vector y, N_Vector z) {
  for (sunindextype i = 0; i < LEN(x); i++)
    DAT(z)[i] = DAT(x)[i] * DAT(y)[i];
}

static void vdiv(N_Vector x, N_Vector y, N_Vector z) {
  for (sunindextype i = 0; i < LEN(x); i++)
    DAT(z)[i] = DAT(x)[i] / DAT(y)[i];
}

static void scale(sunrealtype c, N_Vector x, N_Vector z) {
  sunindextype n = LEN(x);
  sunrealtype *xd = DAT(x), *zd = DAT(z);
  if (z == x) {
    for (sunindextype i = 0; i < n; i++)
      xd[i] *= c;
  } else if (c == 1.0) {
    for (sunindextype i = 0; i < n; i++)
      zd[i] = xd[i];
  } else if (c == -1.0) {
    for (sunindextype i = 0; i < n; i++)
      zd[i] = -xd[i];
  } else {
    for (sunindextype i = 0; i < n; i++)
      zd[i] = c * xd[i];
  }
}

static void vabs(N_Vector x, N_Vector z) {
  for (sunindextype i = 0; i < LEN(x); i++)
    DAT(z)[i] = fabs(DAT(x)[i]);
}

static void inv(N_Vector x, N_Vector z) {
  for (sunindextype i = 0; i < LEN(x); i++)
    DAT(z)[i] = 1.0 / DAT(x)[i];
}

static void add_const(N_Vector x, sunrealtype b, N_Vector z) {
  for (sunindextype i = 0; i < LEN(x); i++)
    DAT(z)[i] = DAT(x)[i] + b;
}

static sunrealtype dot(N_Vector x, N_Vector y) {
  sunrealtype s = 0.0;
  for (sunindextype i = 0; i < LEN(x); i++)
    s += DAT(x)[i] * DAT(y)[i];
  return s;
}

static sunrealtype max_norm(N_Vector x) {
  sunrealtype m = 0.0;
  for (sunindextype i = 0; i < LEN(x); i++)
    if (fabs(DAT(x)[i]) > m) m = fabs(DAT(x)[i]);
  return m;
}

static sunrealtype wsqr_sum(N_Vector x, N_Vector w) {
  sunrealtype s = 0.0;
  for (sunindextype i = 0; i < LEN(x); i++) {
    sunrealtype p = DAT(x)[i] * DAT(w)[i];
    s += p * p;
  }
  return s;
}

static sunrealtype wsqr_sum_mask(N_Vector x, N_Vector w, N_Vector id) {
  sunrealtype s = 0.0;
  for (sunindextype i = 0; i < LEN(x); i++)
    if (DAT(id)[i] > 0.0) {
      sunrealtype p = DAT(x)[i] * DAT(w)[i];
      s += p * p;
    }
  return s;
}

static sunrealtype wrms_norm(N_Vector x, N_Vector w) {
  return sqrt(wsqr_sum(x, w) / (sunrealtype)LEN(x));
}

static sunrealtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return sqrt(wsqr_sum_mask(x, w, id) / (sunrealtype)LEN(x));
}

static sunrealtype vmin(N_Vector x) {
  sunrealtype m = DAT(x)[0];
  for (sunindextype i = 1; i < LEN(x); i++)
    if (DAT(x)[i] < m) m = DAT(x)[i];
  return m;
}

static sunrealtype wl2_norm(N_Vector x, N_Vector w) {
  return sqrt(wsqr_sum(x, w));
}

static sunrealtype l1_norm(N_Vector x) {
  sunrealtype s = 0.0;
  for (sunindextype i = 0; i < LEN(x); i++)
    s += fabs(DAT(x)[i]);
  return s;
}

static void compare(sunrealtype c, N_Vector x, N_Vector z) {
  for (sunindextype i = 0; i < LEN(x); i++)
    DAT(z)[i] = fabs(DAT(x)[i]) >= c ? 1.0 : 0.0;
}

static sunbooleantype inv_test(N_Vector x, N_Vector z) {
  sunbooleantype ok = SUNTRUE;
  for (sunindextype i = 0; i < LEN(x); i++) {
    if (DAT(x)[i] == 0.0)
      ok = SUNFALSE;
    else
      DAT(z)[i] = 1.0 / DAT(x)[i];
  }
  return ok;
}

static sunbooleantype constr_mask(N_Vector c, N_Vector x, N_Vector m) {
  sunrealtype any = 0.0, *cd = DAT(c), *xd = DAT(x), *md = DAT(m);
  for (sunindextype i = 0; i < LEN(x); i++) {
    md[i] = 0.0;
    if (cd[i] == 0.0) continue;
    if ((fabs(cd[i]) > 1.5 && xd[i] * cd[i] <= 0.0) || (fabs(cd[i]) > 0.5 && xd[i] * cd[i] < 0.0))
      any = md[i] = 1.0;
  }
  return any == 1.0 ? SUNFALSE : SUNTRUE;
}

static sunrealtype min_quotient(N_Vector num, N_Vector den) {
  sunrealtype m = SUN_BIG_REAL;
  int first = 1;
  for (sunindextype i = 0; i < LEN(num); i++) {
    if (DAT(den)[i] == 0.0) continue;
    sunrealtype q = DAT(num)[i] / DAT(den)[i];
    if (first || q < m) m = q;
    first = 0;
  }
  return m;
}

/* ---------------------------------------------------------------- fused operations */

static int linear_combination(int nv, sunrealtype *c, N_Vector *X, N_Vector z) {
  if (nv < 1) return -1;
  if (nv == 1) {
    scale(c[0], X[0], z);
    return 0;
  }
  if (nv == 2) {
    linear_sum(c[0], X[0], c[1], X[1], z);
    return 0;
  }
  sunindextype n = LEN(z);
  sunrealtype *zd = DAT(z);
  int alias = 0;
  for (int i = 1; i < nv; i++)
    alias |= X[i] == z;
  if (n == 4 && !alias) { /* the integrators' case, in registers; same sums in the same order */
    const sunrealtype *x0 = DAT(X[0]);
    sunrealtype a0, a1, a2, a3;
    if (X[0] == z && c[0] == 1.0) {
      a0 = x0[0], a1 = x0[1], a2 = x0[2], a3 = x0[3];
    } else {
      a0 = c[0] * x0[0], a1 = c[0] * x0[1], a2 = c[0] * x0[2], a3 = c[0] * x0[3];
    }
    for (int i = 1; i < nv; i++) {
      const sunrealtype *xd = DAT(X[i]), ci = c[i];
      a0 += ci * xd[0];
      a1 += ci * xd[1];
      a2 += ci * xd[2];
      a3 += ci * xd[3];
    }
    zd[0] = a0, zd[1] = a1, zd[2] = a2, zd[3] = a3;
    return 0;
  }
  if (X[0] == z) {
    if (c[0] != 1.0)
      for (sunindextype j = 0; j < n; j++)
        zd[j] *= c[0];
  } else {
    sunrealtype *xd = DAT(X[0]);
    for (sunindextype j = 0; j < n; j++)
      zd[j] = c[0] * xd[j];
  }
  for (int i = 1; i < nv; i++) {
    sunrealtype *xd = DAT(X[i]);
    for (sunindextype j = 0; j < n; j++)
      zd[j] += c[i] * xd[j];
  }
  return 0;
}

static int scale_add_multi(int nv, sunrealtype *a, N_Vector x, N_Vector *Y, N_Vector *Z) {
  if (nv < 1) return -1;
  if (nv == 1) {
    linear_sum(a[0], x, 1.0, Y[0], Z[0]);
    return 0;
  }
  sunindextype n = LEN(x);
  sunrealtype *xd = DAT(x);
  for (int i = 0; i < nv; i++) {
    sunrealtype *yd = DAT(Y[i]), *zd = DAT(Z[i]);
    if (Y == Z)
      for (sunindextype j = 0; j < n; j++)
        yd[j] += a[i] * xd[j];
    else
      for (sunindextype j = 0; j < n; j++)
        zd[j] = a[i] * xd[j] + yd[j];
  }
  return 0;
}

static int dot_multi(int nv, N_Vector x, N_Vector *Y, sunrealtype *d) {
  if (nv < 1) return -1;
  for (int i = 0; i < nv; i++)
    d[i] = dot(x, Y[i]);
  return 0;
}

/* ---------------------------------------------------------------- vector arrays */

static int linear_sum_array(int nv, sunrealtype a, N_Vector *X, sunrealtype b, N_Vector *Y,
                            N_Vector *Z) {
  if (nv < 1) return -1;
  for (int i = 0; i < nv; i++)
    linear_sum(a, X[i], b, Y[i], Z[i]);
  return 0;
}

static int scale_array(int nv, sunrealtype *c, N_Vector *X, N_Vector *Z) {
  if (nv < 1) return -1;
  for (int i = 0; i < nv; i++) {
    sunrealtype *xd = DAT(X[i]), *zd = DAT(Z[i]);
    for (sunindextype j = 0; j < LEN(X[i]); j++)
      zd[j] = c[i] * xd[j];
  }
  return 0;
}

static int const_array(int nv, sunrealtype c, N_Vector *Z) {
  if (nv < 1) return -1;
  for (int i = 0; i < nv; i++)
    vconst(c, Z[i]);
  return 0;
}

static int wrms_norm_array(int nv, N_Vector *X, N_Vector *W, sunrealtype *nrm) {
  if (nv < 1) return -1;
  for (int i = 0; i < nv; i++)
    nrm[i] = wrms_norm(X[i], W[i]);
  return 0;
}

static int wrms_norm_mask_array(int nv, N_Vector *X, N_Vector *W, N_Vector id, sunrealtype *nrm) {
  if (nv < 1) return -1;
  for (int i = 0; i < nv; i++)
    nrm[i] = wrms_norm_mask(X[i], W[i], id);
  return 0;
}

/* Z[j][i] = a[j] X[i] + Y[j][i] */
static int scale_add_multi_array(int nv, int ns, sunrealtype *a, N_Vector *X, N_Vector **Y,
                                 N_Vector **Z) {
  if (nv < 1 || ns < 1) return -1;
  for (int i = 0; i < nv; i++)
    for (int j = 0; j < ns; j++)
      linear_sum(a[j], X[i], 1.0, Y[j][i], Z[j][i]);
  return 0;
}

/* Z[i] = sum_j c[j] X[j][i] */
static int linear_combination_array(int nv, int ns, sunrealtype *c, N_Vector **X, N_Vector *Z) {
  if (nv < 1 || ns < 1) return -1;
  N_Vector col[64];
  if (ns > 64) return -1;
  for (int i = 0; i < nv; i++) {
    for (int j = 0; j < ns; j++)
      col[j] = X[j][i];
    linear_combination(ns, c, col, Z[i]);
  }
  return 0;
}

void integ_nvec_fast(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = vconst;
  o->nvprod = prod;
  o->nvdiv = vdiv;
  o->nvscale = scale;
  o->nvabs = vabs;
  o->nvinv = inv;
  o->nvaddconst = add_const;
  o->nvdotprod = dot;
  o->nvmaxnorm = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwrmsnormmask = wrms_norm_mask;
  o->nvmin = vmin;
  o->nvwl2norm = wl2_norm;
  o->nvl1norm = l1_norm;
  o->nvcompare = compare;
  o->nvinvtest = inv_test;
  o->nvconstrmask = constr_mask;
  o->nvminquotient = min_quotient;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
  o->nvdotprodmulti = dot_multi;
  o->nvlinearsumvectorarray = linear_sum_array;
  o->nvscalevectorarray = scale_array;
  o->nvconstvectorarray = const_array;
  o->nvwrmsnormvectorarray = wrms_norm_array;
  o->nvwrmsnormmaskvectorarray = wrms_norm_mask_array;
  o->nvscaleaddmultivectorarray = scale_add_multi_array;
  o->nvlinearcombinationvectorarray = linear_combination_array;
  o->nvdotprodlocal = dot;
  o->nvmaxnormlocal = max_norm;
  o->nvminlocal = vmin;
  o->nvl1normlocal = l1_norm;
  o->nvinvtestlocal = inv_test;
  o->nvconstrmasklocal = constr_mask;
  o->nvminquotientlocal = min_quotient;
  o->nvwsqrsumlocal = wsqr_sum;
  o->nvwsqrsummasklocal = wsqr_sum_mask;
}
