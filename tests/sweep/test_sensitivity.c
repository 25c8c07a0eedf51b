/* Morris elementary effects and standardized regression coefficients on functions whose
 * answers are known in closed form or tabulated:
 *   - a linear function: EE_i = b_i (hi_i - lo_i) exactly, so mu = b (hi - lo),
 *     mu* = |b| (hi - lo), sigma = 0; SRC_i = b_i s_i / s_y and R^2 = 1 on any design;
 *   - the Ishigami function (Ishigami and Homma 1990) on [-pi, pi]^3, a = 7, b = 0.1, with
 *     its tabulated first-order index S1 = 0.3139 (Sobol' and Levitan 1999; Saltelli et al.
 *     2008, "Global Sensitivity Analysis. The Primer", Wiley, Section 2.x test cases);
 *   - the Sobol' g-function (Saltelli and Sobol' 1995) with a = (0, 1, 4.5, 9, 99, 99), whose
 *     expected mu* on a p = 4 grid follows from the definition (derived below); Campolongo,
 *     Cariboni and Saltelli (2007) use it to show that mu* ranks the factors as a_i does. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "sweep.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static sweep_spec *spec_of(const char *text) {
  sweep_spec *s = malloc(sizeof *s);
  assert_non_null(s);
  px_err err = {0};
  if (sweep_load_buffer("t.ini", text, strlen(text), 0, s, &err)) fail_msg("%s", err.msg);
  return s;
}

static void plan_of(const sweep_spec *s, sweep_plan *p) {
  px_err err = {0};
  if (sweep_plan_build(s, p, &err)) fail_msg("%s", err.msg);
}

static void drop(sweep_spec *s, sweep_plan *p, double *y) {
  sweep_plan_free(p);
  sweep_spec_free(s);
  free(s);
  free(y);
}

/* sample standard deviation, computed here on its own */
static double sd_of(const double *v, int n, int stride) {
  double m = 0, ss = 0;
  for (int i = 0; i < n; i++)
    m += v[i * stride];
  m /= n;
  for (int i = 0; i < n; i++)
    ss += (v[i * stride] - m) * (v[i * stride] - m);
  return sqrt(ss / (n - 1));
}

/* ---------------------------------------------------------------- linear */

#define LINEAR_FACTORS                                                                             \
  "terrain.speed_kmh = 10:10:60\nmbd.erp = 0:0.25:1\n"                                             \
  "station.torsion_damping_Nms_per_rad = 2000:-500:500\nterrain.start_m = -5:2.5:5\n"

static const double B[4] = {2.0, -5.0, 0.004, 0.0}; /* y = 3 + sum b_i x_i */
static const double RANGE[4] = {50, 1, 1500, 10};   /* hi - lo */

static double *linear_outputs(const sweep_plan *p) {
  double *y = malloc((size_t)p->ncases * sizeof *y);
  assert_non_null(y);
  for (int i = 0; i < p->ncases; i++) {
    y[i] = 3;
    for (int f = 0; f < 4; f++)
      y[i] += B[f] * sweep_plan_x(p, i, f);
  }
  return y;
}

static void test_morris_linear(void **state) {
  (void)state;
  sweep_spec *s = spec_of("[sweep]\nbase = paper-knm\ndesign = morris\nr = 12\nlevels = 4\n"
                          "seed = 5\n" LINEAR_FACTORS);
  sweep_plan p;
  plan_of(s, &p);
  double *y = linear_outputs(&p);
  sweep_morris_effect e[4];
  px_err err = {0};
  assert_int_equal(sweep_morris(&p, y, e, &err), PX_OK);
  for (int f = 0; f < 4; f++) {
    double want = B[f] * RANGE[f], tol = 1e-9 * (fabs(want) + 1);
    assert_int_equal(e[f].nee, 12);
    assert_true(fabs(e[f].mu - want) <= tol);
    assert_true(fabs(e[f].mu_star - fabs(want)) <= tol);
    assert_true(e[f].sigma <= tol);
  }
  /* a failed case drops the effects it is part of, and only those */
  y[5] = NAN; /* trajectory 1, its first point: one effect */
  y[7] = NAN; /* an inner point: two effects */
  assert_int_equal(sweep_morris(&p, y, e, &err), PX_OK);
  int nee = 0;
  for (int f = 0; f < 4; f++) {
    nee += e[f].nee;
    assert_true(fabs(e[f].mu - B[f] * RANGE[f]) <= 1e-9 * (fabs(B[f] * RANGE[f]) + 1));
  }
  assert_int_equal(nee, 12 * 4 - 3);
  /* Morris measures need a Morris design */
  sweep_plan_free(&p);
  sweep_spec_free(s);
  free(s);
  s = spec_of("[sweep]\nbase = paper-knm\n" LINEAR_FACTORS);
  plan_of(s, &p);
  assert_int_equal(sweep_morris(&p, y, e, &err), PX_EINPUT);
  drop(s, &p, y);
}

/* on a grid the factors are uncorrelated: sum SRC^2 = R^2 = 1 */
static void check_src_linear(const char *text, int orthogonal) {
  sweep_spec *s = spec_of(text);
  sweep_plan p;
  plan_of(s, &p);
  double *y = linear_outputs(&p), src[4], r2;
  px_err err = {0};
  if (sweep_src(&p, y, src, &r2, &err)) fail_msg("%s", err.msg);
  assert_true(fabs(r2 - 1) < 1e-9);
  double sy = sd_of(y, p.ncases, 1), sum2 = 0;
  for (int f = 0; f < 4; f++) {
    double *xf = malloc((size_t)p.ncases * sizeof *xf);
    assert_non_null(xf);
    for (int i = 0; i < p.ncases; i++)
      xf[i] = sweep_plan_x(&p, i, f);
    double want = B[f] * sd_of(xf, p.ncases, 1) / sy;
    free(xf);
    assert_true(fabs(src[f] - want) < 1e-9);
    sum2 += src[f] * src[f];
  }
  if (orthogonal) assert_true(fabs(sum2 - 1) < 1e-9);
  drop(s, &p, y);
}

static void test_src_linear(void **state) {
  (void)state;
  check_src_linear("[sweep]\nbase = paper-knm\n" LINEAR_FACTORS, 1);
  check_src_linear("[sweep]\nbase = paper-knm\ndesign = lhs\nn = 200\n" LINEAR_FACTORS, 0);
}

static void test_src_refusals(void **state) {
  (void)state;
  sweep_spec *s = spec_of("[sweep]\nbase = paper-knm\nterrain.speed_kmh = 10:10:40\n"
                          "terrain.profile = apg, sine\n");
  sweep_plan p;
  plan_of(s, &p);
  double *y = malloc(8 * sizeof *y), src[2], r2;
  px_err err = {0};
  for (int i = 0; i < 8; i++)
    y[i] = 7 * sweep_plan_x(&p, i, 0) + (i % 2); /* the course adds 1 */
  assert_int_equal(sweep_src(&p, y, src, &r2, &err), PX_OK);
  assert_true(isnan(src[1])); /* words are not regressed on */
  assert_true(src[0] > 0.99 && r2 < 1);
  for (int i = 0; i < 8; i++)
    y[i] = 1;
  assert_int_equal(sweep_src(&p, y, src, &r2, &err), PX_EINPUT);
  assert_non_null(strstr(err.msg, "constant output"));
  drop(s, &p, y);
}

/* ---------------------------------------------------------------- Ishigami */

/* y = sin x1 + a sin^2 x2 + b x3^4 sin x1, x_i ~ U(-pi, pi). Regressed on x, only x1 has a
 * linear part: beta1 = E[x1 sin x1] (1 + b E[x3^4]) / Var x1, beta2 = beta3 = 0 (sin^2 and
 * x^4 are even). The x1 main effect is c sin x1 with variance c^2/2 = V1, and a line
 * captures corr(x, sin x)^2 = E[x sin x]^2 / (Var x Var sin x) = 1 / ((pi^2/3)(1/2)) = 6/pi^2
 * of it: SRC1^2 = S1 6/pi^2 = R^2, with the tabulated S1 = 0.3139. */
static void test_src_ishigami(void **state) {
  (void)state;
  sweep_spec *s = spec_of("[sweep]\nbase = paper-knm\ndesign = lhs\nn = 10000\nseed = 2\n"
                          "terrain.start_m = -3.141592653589793:1:3.141592653589793\n"
                          "terrain.bump_height_m = -3.141592653589793:1:3.141592653589793\n"
                          "terrain.step_height_m = -3.141592653589793:1:3.141592653589793\n");
  sweep_plan p;
  plan_of(s, &p);
  double *y = malloc((size_t)p.ncases * sizeof *y), src[3], r2;
  assert_non_null(y);
  for (int i = 0; i < p.ncases; i++) {
    const double *x = &p.x[i * 3];
    y[i] = sin(x[0]) + 7 * sin(x[1]) * sin(x[1]) + 0.1 * pow(x[2], 4) * sin(x[0]);
  }
  px_err err = {0};
  if (sweep_src(&p, y, src, &r2, &err)) fail_msg("%s", err.msg);
  const double S1 = 0.3139, want = sqrt(S1 * 6 / (M_PI * M_PI)); /* 0.4368 */
  /* sampling error of a 10 000-point LHS: about 1 / sqrt(n) = 0.01 */
  assert_true(fabs(src[0] - want) < 0.02);
  assert_true(fabs(src[1]) < 0.02 && fabs(src[2]) < 0.02);
  assert_true(fabs(r2 - want * want) < 0.02);
  drop(s, &p, y);
}

/* ---------------------------------------------------------------- g-function */

/* g(x) = prod_i g_i(x_i), g_i = (|4 x_i - 2| + a_i)/(1 + a_i) on [0, 1]. With p = 4,
 * D = 2/3 and base levels x* in {0, 1/3}: |4x - 2| is 2, 2/3, 2/3, 2 on the four levels, so
 * |g_i(x* + D) - g_i(x*)| = (4/3)/(1 + a_i) whatever x*, and the effect is that over D times
 * the product of the other factors. Each other factor sits at x*_j or x*_j + D with
 * probability 1/2 (its direction is drawn independently of the order), i.e. on each of the
 * four levels alike, independently, with mean g_j = (4/3 + a_j)/(1 + a_j). Hence
 *   E mu*_i = 2/(1 + a_i) prod_{j != i} (4/3 + a_j)/(1 + a_j),   E mu_i = 0
 * (the sign is that of x* = 1/3 against x* = 0, each half the time). */
static void test_morris_g_function(void **state) {
  (void)state;
  sweep_spec *s = spec_of("[sweep]\nbase = paper-knm\ndesign = morris\nr = 1400\nseed = 9\n"
                          "terrain.start_m = 0:0.5:1\nterrain.bump_height_m = 0:0.5:1\n"
                          "terrain.step_height_m = 0:0.5:1\nterrain.sine_amplitude_m = 0:0.5:1\n"
                          "compare.tube_rel = 0:0.5:1\nmbd.erp = 0:0.5:1\n");
  sweep_plan p;
  plan_of(s, &p);
  const double a[6] = {0, 1, 4.5, 9, 99, 99};
  double *y = malloc((size_t)p.ncases * sizeof *y);
  assert_non_null(y);
  for (int i = 0; i < p.ncases; i++) {
    y[i] = 1;
    for (int f = 0; f < 6; f++)
      y[i] *= (fabs(4 * p.x[i * 6 + f] - 2) + a[f]) / (1 + a[f]);
  }
  sweep_morris_effect e[6];
  px_err err = {0};
  assert_int_equal(sweep_morris(&p, y, e, &err), PX_OK);
  for (int f = 0; f < 6; f++) {
    double want = 2 / (1 + a[f]);
    for (int j = 0; j < 6; j++)
      if (j != f) want *= (4.0 / 3 + a[j]) / (1 + a[j]);
    /* r = 1400 effects whose spread is below their mean: a standard error under 3 % */
    if (fabs(e[f].mu_star - want) > 0.08 * want)
      fail_msg("factor %d: mu* %g, expected %g", f, e[f].mu_star, want);
    assert_true(fabs(e[f].mu) < 0.12 * want);
    assert_true(e[f].sigma > 0);
    if (f > 0 && a[f] > a[f - 1]) assert_true(e[f].mu_star < e[f - 1].mu_star);
  }
  drop(s, &p, y);
}

/* sigma is the sample standard deviation (n - 1) of each factor's elementary effects, which
 * are recomputed here from the plan itself: along each trajectory the row pair whose unit
 * coordinates u differ in one factor f gives EE_f = (y_{i+1} - y_i) / (u_{i+1,f} - u_{i,f}).
 * r = 5 trajectories: sigma over n - 1 = 4 and over n = 5 differ by sqrt(5/4), 12 %. */
static void test_morris_sigma_from_the_plan(void **state) {
  (void)state;
  sweep_spec *s = spec_of("[sweep]\nbase = paper-knm\ndesign = morris\nr = 5\nseed = 3\n"
                          "terrain.start_m = 0:0.5:1\nterrain.bump_height_m = 0:0.5:1\n"
                          "terrain.step_height_m = 0:0.5:1\n");
  sweep_plan p;
  plan_of(s, &p);
  const int k = 3;
  assert_int_equal(p.nfactors, k);
  assert_int_equal(p.ncases, 5 * (k + 1));
  double *y = malloc((size_t)p.ncases * sizeof *y);
  assert_non_null(y);
  for (int i = 0; i < p.ncases; i++) { /* nonlinear, with interactions: effects that vary */
    const double *x = p.x + (size_t)i * k;
    y[i] = x[0] * x[0] + 3 * x[0] * x[1] + sin(2 * x[2]) * (1 + x[1]);
  }
  double ee[3][5];
  int nee[3] = {0, 0, 0};
  for (int t = 0; t < 5; t++)
    for (int m = 0; m < k; m++) {
      int i = t * (k + 1) + m, f = -1, nmoved = 0;
      for (int j = 0; j < k; j++)
        if (p.u[(size_t)(i + 1) * k + j] != p.u[(size_t)i * k + j]) f = j, nmoved++;
      assert_int_equal(nmoved, 1);
      ee[f][nee[f]++] = (y[i + 1] - y[i]) / (p.u[(size_t)(i + 1) * k + f] - p.u[(size_t)i * k + f]);
    }
  sweep_morris_effect e[3];
  px_err err = {0};
  assert_int_equal(sweep_morris(&p, y, e, &err), PX_OK);
  for (int f = 0; f < k; f++) {
    assert_int_equal(e[f].nee, 5);
    assert_int_equal(nee[f], 5);
    double mu = 0, mus = 0;
    for (int j = 0; j < 5; j++)
      mu += ee[f][j] / 5, mus += fabs(ee[f][j]) / 5;
    double sd = sd_of(ee[f], 5, 1);
    print_message("factor %d: sigma %.12g, sample SD of the plan's effects %.12g (over n: %.12g)\n",
                  f, e[f].sigma, sd, sd * sqrt(4.0 / 5.0));
    assert_true(sd > 1e-3);
    assert_true(fabs(e[f].sigma - sd) <= 1e-12 * sd);
    assert_true(fabs(e[f].mu - mu) <= 1e-12 * (fabs(mu) + sd));
    assert_true(fabs(e[f].mu_star - mus) <= 1e-12 * mus);
  }
  drop(s, &p, y);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_morris_linear),     cmocka_unit_test(test_src_linear),
      cmocka_unit_test(test_src_refusals),      cmocka_unit_test(test_src_ishigami),
      cmocka_unit_test(test_morris_g_function), cmocka_unit_test(test_morris_sigma_from_the_plan),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
