/* The designs: grid order, Latin hypercube strata, Morris trajectories, and the PRNG behind
 * them pinned to its published reference values. */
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
  if (sweep_load_buffer("d.ini", text, strlen(text), 0, s, &err)) fail_msg("%s", err.msg);
  return s;
}

static void plan_of(const sweep_spec *s, sweep_plan *p) {
  px_err err = {0};
  if (sweep_plan_build(s, p, &err)) fail_msg("%s", err.msg);
}

static void drop(sweep_spec *s, sweep_plan *p) {
  sweep_plan_free(p);
  sweep_spec_free(s);
  free(s);
}

/* ---------------------------------------------------------------- PRNG */

/* splitmix64 from state 0 (Vigna's splitmix64.c); xoshiro256** from state {1, 2, 3, 4}:
 * rotl(2 * 5, 7) * 9 = 11520, then s[1] = 2 ^ (3 ^ 1) = 0 gives 0 */
static void test_rng_reference(void **state) {
  (void)state;
  uint64_t st = 0;
  assert_true(px_splitmix64(&st) == 0xe220a8397b1dcdafULL);
  assert_true(px_splitmix64(&st) == 0x6e789e6aa1b965f4ULL);
  assert_true(px_splitmix64(&st) == 0x06c45d188009454fULL);
  px_rng g = {{1, 2, 3, 4}};
  assert_true(px_rng_next(&g) == 11520);
  assert_true(px_rng_next(&g) == 0);
  /* the next four, where the rotl(s[3], 45) of the state transition first shows (the
   * reference xoshiro256starstar.c transcribed into Python, independently of rng.c) */
  assert_true(px_rng_next(&g) == 0x5a007080ULL);
  assert_true(px_rng_next(&g) == 0x10e0000000009d80ULL);
  assert_true(px_rng_next(&g) == 0x10e0b61ce1009d80ULL);
  assert_true(px_rng_next(&g) == 0x0870021ce143ad00ULL);
  px_rng_seed(&g, 42);
  for (int i = 0; i < 10000; i++) {
    double u = px_rng_unit(&g);
    assert_true(u >= 0 && u < 1);
    assert_true(px_rng_below(&g, 7) < 7);
  }
  /* a permutation holds every index once */
  int a[97], seen[97] = {0};
  px_rng_permute(&g, a, 97);
  for (int i = 0; i < 97; i++)
    seen[a[i]]++;
  for (int i = 0; i < 97; i++)
    assert_int_equal(seen[i], 1);
}

/* significant digits of a decimal text (mantissa only; leading and trailing zeros dropped) */
static int sig_digits(const char *t) {
  int first = -1, last = -1, i = 0;
  for (const char *c = t; *c && *c != 'e'; c++) {
    if (*c < '0' || *c > '9') continue;
    if (*c != '0' && first < 0) first = i;
    if (*c != '0') last = i;
    i++;
  }
  return first < 0 ? 1 : last - first + 1;
}

/* An lhs plan redrawn from its documented formula with the public PRNG: case i, factor f is
 * lo + (perm_f[i] + u)/n (hi - lo), perm_f and u drawn in factor order from the sweep's seed.
 * Each override's text is then the shortest decimal that reads back to exactly that double,
 * with no exponent for 1e-4 <= |v| < 1e16 (an integer key refuses "1e+01"), whatever the
 * magnitude: tiny (cfm), ordinary, negative and nearly 1e16. */
static void test_lhs_values_exact(void **state) {
  (void)state;
  enum { N = 40, F = 4 };
  sweep_spec *s = spec_of("[sweep]\nbase = paper-knm\ndesign = lhs\nn = 40\nseed = 11\n"
                          "terrain.speed_kmh = 5:1:60\nmbd.cfm = 1e-10:1e-10:1e-8\n"
                          "terrain.start_m = 1e15:1e14:9e15\n"
                          "terrain.bump_height_m = -0.3:0.001:-0.0001\n");
  sweep_plan p;
  plan_of(s, &p);
  assert_int_equal(p.ncases, N);
  const double lo[F] = {5, 1e-10, 1e15, -0.3}, hi[F] = {60, 1e-8, 9e15, -0.0001};
  px_rng g;
  px_rng_seed(&g, 11);
  int perm[N], plain = 0, expo = 0;
  for (int f = 0; f < F; f++) {
    px_rng_permute(&g, perm, N);
    for (int i = 0; i < N; i++) {
      double v = lo[f] + (perm[i] + px_rng_unit(&g)) / N * (hi[f] - lo[f]);
      const char *text = strchr(sweep_case_sets(&p, i)[f], '=') + 1;
      if (strtod(text, NULL) != v) fail_msg("case %d factor %d: '%s', drawn %.17g", i, f, text, v);
      char shorter[40];
      snprintf(shorter, sizeof shorter, "%.*g", sig_digits(text) - 1, v);
      if (sig_digits(text) > 1 && strtod(shorter, NULL) == v)
        fail_msg("case %d factor %d: '%s' is longer than '%s'", i, f, text, shorter);
      if (fabs(v) >= 1e-4 && fabs(v) < 1e16) {
        if (strchr(text, 'e')) fail_msg("case %d factor %d: '%s' has an exponent", i, f, text);
        plain++;
      } else {
        expo++;
      }
    }
  }
  assert_int_equal(plain, 3 * N);
  assert_int_equal(expo, N);
  drop(s, &p);
}

/* ---------------------------------------------------------------- grid */

static void test_grid_order(void **state) {
  (void)state;
  sweep_spec *s = spec_of("[sweep]\nbase = paper-knm\nterrain.speed_kmh = 10:10:20\n"
                          "terrain.profile = apg, sine, bump\n");
  sweep_plan p;
  plan_of(s, &p);
  assert_int_equal(p.ncases, 6);
  /* nested loops in file order: the first factor slowest */
  const char *want[6][2] = {{"10", "apg"}, {"10", "sine"}, {"10", "bump"},
                            {"20", "apg"}, {"20", "sine"}, {"20", "bump"}};
  for (int i = 0; i < 6; i++) {
    const char *const *sets = sweep_case_sets(&p, i);
    char a[64], b[64];
    snprintf(a, sizeof a, "terrain.speed_kmh=%s", want[i][0]);
    snprintf(b, sizeof b, "terrain.profile=%s", want[i][1]);
    assert_string_equal(sets[0], a);
    assert_string_equal(sets[1], b);
    assert_true(sweep_plan_x(&p, i, 0) == atof(want[i][0]));
    assert_true(isnan(sweep_plan_x(&p, i, 1)));
  }
  assert_null(sweep_case_sets(&p, 6));
  /* every case's overrides load on the base */
  for (int i = 0; i < 6; i++) {
    cfg_config *c = malloc(sizeof *c);
    px_err err = {0};
    if (cfg_load(s->base, sweep_case_sets(&p, i), p.nfactors, c, &err)) fail_msg("%s", err.msg);
    assert_true(c->terrain.speed_kmh == (i < 3 ? 10 : 20));
    free(c);
  }
  drop(s, &p);
}

/* 4 x 3 x 5: every combination exactly once */
static void test_grid_complete(void **state) {
  (void)state;
  sweep_spec *s = spec_of("[sweep]\nbase = paper-knm\nterrain.speed_kmh = 5:5:20\n"
                          "station.torsion_damping_Nms_per_rad = 500, 1000, 2000\n"
                          "mbd.erp = 0:0.25:1\n");
  sweep_plan p;
  plan_of(s, &p);
  assert_int_equal(p.ncases, 60);
  int seen[4][3][5] = {{{0}}};
  for (int i = 0; i < 60; i++) {
    double x[3] = {sweep_plan_x(&p, i, 0), sweep_plan_x(&p, i, 1), sweep_plan_x(&p, i, 2)};
    int a = (int)lround(x[0] / 5) - 1, b = x[1] == 500 ? 0 : x[1] == 1000 ? 1 : 2;
    int c = (int)lround(x[2] * 4);
    seen[a][b][c]++;
  }
  for (int a = 0; a < 4; a++)
    for (int b = 0; b < 3; b++)
      for (int c = 0; c < 5; c++)
        assert_int_equal(seen[a][b][c], 1);
  drop(s, &p);
}

/* ---------------------------------------------------------------- Latin hypercube */

static void test_lhs_strata(void **state) {
  (void)state;
  const char *text = "[sweep]\nbase = paper-knm\ndesign = lhs\nn = 50\nseed = 3\n"
                     "terrain.speed_kmh = 5:1:60\nmbd.erp = 1:-0.5:0\n"
                     "station.torsion_damping_Nms_per_rad = 500:100:2000\n";
  sweep_spec *s = spec_of(text);
  sweep_plan p;
  plan_of(s, &p);
  assert_int_equal(p.ncases, 50);
  const double lo[3] = {5, 0, 500}, hi[3] = {60, 1, 2000};
  for (int f = 0; f < 3; f++) {
    int hits[50] = {0};
    for (int i = 0; i < 50; i++) {
      double v = p.x[i * 3 + f];
      assert_true(v >= lo[f] && v <= hi[f]);
      int k = (int)floor((v - lo[f]) / (hi[f] - lo[f]) * 50);
      hits[k < 50 ? k : 49]++;
      /* the override text reads back to exactly the number */
      const char *eq = strchr(sweep_case_sets(&p, i)[f], '=');
      assert_true(strtod(eq + 1, NULL) == v);
    }
    for (int k = 0; k < 50; k++)
      assert_int_equal(hits[k], 1);
  }
  /* the same seed gives the same cases, another seed others */
  sweep_spec *s2 = spec_of(text);
  sweep_plan p2;
  plan_of(s2, &p2);
  for (int i = 0; i < 150; i++) {
    char a[128];
    snprintf(a, sizeof a, "%s", sweep_case_sets(&p, i / 3)[i % 3]);
    assert_string_equal(a, sweep_case_sets(&p2, i / 3)[i % 3]);
  }
  drop(s2, &p2);
  s2 = spec_of("[sweep]\nbase = paper-knm\ndesign = lhs\nn = 50\nseed = 4\n"
               "terrain.speed_kmh = 5:1:60\nmbd.erp = 1:-0.5:0\n"
               "station.torsion_damping_Nms_per_rad = 500:100:2000\n");
  plan_of(s2, &p2);
  int same = 0;
  for (int i = 0; i < 150; i++) {
    char a[128];
    snprintf(a, sizeof a, "%s", sweep_case_sets(&p, i / 3)[i % 3]);
    same += strcmp(a, sweep_case_sets(&p2, i / 3)[i % 3]) == 0;
  }
  assert_true(same < 10);
  drop(s2, &p2);
  drop(s, &p);
}

/* ---------------------------------------------------------------- Morris */

/* r trajectories of k + 1 points on the p-level grid; one factor moves per step, by
 * D = p/(2(p-1)), and each factor once per trajectory (Morris 1991, Section 3) */
static void test_morris_trajectories(void **state) {
  (void)state;
  sweep_spec *s = spec_of("[sweep]\nbase = paper-knm\ndesign = morris\nr = 30\nlevels = 6\n"
                          "seed = 11\nterrain.speed_kmh = 10:10:60\nmbd.erp = 0:0.1:1\n"
                          "station.torsion_damping_Nms_per_rad = 500:100:2000\n"
                          "terrain.start_m = -5:1:5\n");
  sweep_plan p;
  plan_of(s, &p);
  const int k = 4, P = 6;
  const double delta = P / (2.0 * (P - 1));
  assert_int_equal(p.ncases, 30 * (k + 1));
  const double lo[4] = {10, 0, 500, -5}, hi[4] = {60, 1, 2000, 5};
  int up = 0, down = 0;
  for (int t = 0; t < 30; t++) {
    int moves[4] = {0};
    for (int m = 0; m <= k; m++) {
      int i = t * (k + 1) + m;
      for (int f = 0; f < k; f++) {
        double u = p.u[i * k + f], j = u * (P - 1);
        assert_true(fabs(j - round(j)) < 1e-12 && u >= 0 && u <= 1);
        assert_true(fabs(p.x[i * k + f] - (lo[f] + u * (hi[f] - lo[f]))) <=
                    1e-12 * (fabs(lo[f]) + fabs(hi[f])));
      }
      if (m == k) continue;
      int changed = 0;
      for (int f = 0; f < k; f++) {
        double du = p.u[(i + 1) * k + f] - p.u[i * k + f];
        if (du == 0) continue;
        changed++;
        moves[f]++;
        assert_true(fabs(fabs(du) - delta) < 1e-12);
        up += du > 0, down += du < 0;
      }
      assert_int_equal(changed, 1);
    }
    for (int f = 0; f < k; f++)
      assert_int_equal(moves[f], 1);
  }
  /* both directions occur (D* is random) */
  assert_true(up > 20 && down > 20);
  drop(s, &p);
}

/* spread of a set of trajectories (Campolongo et al. 2007): sum over pairs of the squared
 * sum of point-to-point distances; traj[t] is the index of its first case */
static double spread(const sweep_plan *p, const int *traj, int n) {
  int k = p->nfactors;
  double total = 0;
  for (int a = 0; a < n; a++)
    for (int b = a + 1; b < n; b++) {
      double d = 0;
      for (int i = 0; i <= k; i++)
        for (int j = 0; j <= k; j++) {
          double e = 0;
          for (int z = 0; z < k; z++) {
            double du = p->u[(traj[a] + i) * k + z] - p->u[(traj[b] + j) * k + z];
            e += du * du;
          }
          d += sqrt(e);
        }
      total += d * d;
    }
  return total;
}

/* candidates = 60, r = 10: the kept trajectories are 10 of the 60 that r = 60 draws from the
 * same seed, in their order, and spread at least as far as the first 10 of them */
static void test_morris_candidates(void **state) {
  (void)state;
  const char *factors = "terrain.speed_kmh = 10:10:60\nmbd.erp = 0:0.1:1\n"
                        "terrain.start_m = -5:1:5\n";
  char text[512];
  snprintf(text, sizeof text,
           "[sweep]\nbase = paper-knm\ndesign = morris\nr = 10\ncandidates = 60\n%s", factors);
  sweep_spec *s = spec_of(text);
  snprintf(text, sizeof text, "[sweep]\nbase = paper-knm\ndesign = morris\nr = 60\n%s", factors);
  sweep_spec *all = spec_of(text);
  sweep_plan p, q;
  plan_of(s, &p);
  plan_of(all, &q);
  assert_int_equal(p.ncases, 10 * 4);
  int kept[10], first[10], at = 0;
  for (int t = 0; t < 10; t++) {
    first[t] = t * 4;
    kept[t] = t * 4;
    /* find trajectory t of p among q's, after the previous match */
    int found = -1;
    for (; at < 60 && found < 0; at++) {
      int same = 1;
      for (int i = 0; i < 4 * 3 && same; i++)
        same = p.u[t * 12 + i] == q.u[at * 12 + i];
      if (same) found = at;
    }
    if (found < 0) fail_msg("kept trajectory %d is not a candidate (in order)", t);
  }
  double sel = spread(&p, kept, 10), plain = spread(&q, first, 10);
  assert_true(sel > plain);
  drop(all, &q);
  drop(s, &p);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_rng_reference),     cmocka_unit_test(test_lhs_values_exact),
      cmocka_unit_test(test_grid_order),        cmocka_unit_test(test_grid_complete),
      cmocka_unit_test(test_lhs_strata),        cmocka_unit_test(test_morris_trajectories),
      cmocka_unit_test(test_morris_candidates),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
