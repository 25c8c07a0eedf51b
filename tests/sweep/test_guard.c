/* The sweep's guard and digest: a grid's cases made from their index (the memory of a plan of
 * 1e7 cases, and of a range of 1e9 levels, does not grow with the count), the bound from the
 * count alone, FNV-1a 64 against its published vectors, and the digest of a case's config
 * moving with every input that makes the result. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "sweep.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

static sweep_spec *spec_of(const char *text, long max_cases) {
  sweep_spec *s = malloc(sizeof *s);
  assert_non_null(s);
  px_err err = {0};
  if (sweep_load_buffer("g.ini", text, strlen(text), max_cases, s, &err)) fail_msg("%s", err.msg);
  return s;
}

static void drop(sweep_spec *s, sweep_plan *p) {
  if (p) sweep_plan_free(p);
  sweep_spec_free(s);
  free(s);
}

/* the peak resident set of this process, bytes */
static double peak_B(void) {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return 1024.0 * (double)ru.ru_maxrss;
}

#define E7_GRID                                                                                    \
  "[sweep]\nbase = paper-knm\nterrain.speed_kmh = 1:1:10000\nmbd.erp = 0:0.001:0.999\n"

/* 1e7 cases: the plan used to hold every override as text (1.6 GB) */
static void test_grid_on_demand(void **state) {
  (void)state;
  double before = peak_B();
  sweep_spec *s = spec_of(E7_GRID, 10000000);
  sweep_plan p;
  px_err err = {0};
  if (sweep_plan_build(s, &p, &err)) fail_msg("%s", err.msg);
  assert_int_equal(p.ncases, 10000000);
  /* case i: speed 1 + i / 1000 km/h, erp (i mod 1000) / 1000 */
  const int ids[4] = {0, 1001, 5432109, 9999999};
  const char *want[4][2] = {{"terrain.speed_kmh=1", "mbd.erp=0"},
                            {"terrain.speed_kmh=2", "mbd.erp=0.001"},
                            {"terrain.speed_kmh=5433", "mbd.erp=0.109"},
                            {"terrain.speed_kmh=10000", "mbd.erp=0.999"}};
  for (int k = 0; k < 4; k++) {
    const char *const *sets = sweep_case_sets(&p, ids[k]);
    assert_string_equal(sets[0], want[k][0]);
    assert_string_equal(sets[1], want[k][1]);
  }
  double grown = peak_B() - before;
  if (grown > 30e6) fail_msg("a plan of 1e7 cases grew the peak RSS by %.0f MB", grown / 1e6);
  drop(s, &p);
}

/* one range of 1e9 levels: no level table either, and the bound refuses it from the count */
static void test_range_on_demand(void **state) {
  (void)state;
  double before = peak_B();
  sweep_spec *s =
      spec_of("[sweep]\nbase = paper-knm\nterrain.speed_kmh = 1:0.00001:10000.99999\n", 1000000000);
  assert_int_equal(s->ncases, 1000000000);
  char t[64];
  sweep_factor_level(&s->factors[0], 999999999, t, sizeof t);
  assert_string_equal(t, "10000.99999");
  sweep_factor_level(&s->factors[0], 123456789, t, sizeof t);
  assert_string_equal(t, "1235.56789");
  sweep_estimate e;
  px_err err = {0};
  assert_int_equal(sweep_guard_spec(s, NULL, 0, 1, 0, &e, &err), PX_EINPUT);
  assert_non_null(strstr(err.msg, "1000000000 cases would take at least"));
  /* each case at its least: 1e9 x 8192 B of gathered cases */
  assert_true(e.memory_B >= 8.0e12);
  double grown = peak_B() - before;
  if (grown > 30e6) fail_msg("a range of 1e9 levels grew the peak RSS by %.0f MB", grown / 1e6);
  /* --allow-long lets the count pass */
  assert_int_equal(sweep_guard_spec(s, NULL, 0, 1, 1, &e, &err), PX_OK);
  drop(s, NULL);
}

/* the total of cases that pass one by one: 10 000 cases of 600 s, about 14.5 s each */
static void test_total(void **state) {
  (void)state;
  sweep_spec *s =
      spec_of("[sweep]\nbase = paper-knm\nterrain.speed_kmh = 1:1:100\nmbd.erp = 0:0.01:0.99\n", 0);
  sweep_plan p;
  px_err err = {0};
  if (sweep_plan_build(s, &p, &err)) fail_msg("%s", err.msg);
  const char *sets[1] = {"run.duration_s=600"};
  sweep_plan_user_sets(&p, sets, 1);
  sweep_estimate e;
  assert_int_equal(sweep_guard_spec(s, sets, 1, 4, 0, &e, &err), PX_OK);
  assert_int_equal(sweep_guard_cases(s, &p, 4, 0, 0, &e, &err), PX_EINPUT);
  assert_non_null(strstr(err.msg, "seconds of case time"));
  /* (30 s settling bound, docs/config.md, + 600 s) / 1e-4 s ODE steps (the default largest
     step) x 2.3 us (the ODE model is the slower), + 0.05 s a case, 10 000 times */
  double want = 1e4 * ((30.0 + 600.0) / 1e-4 * 2.3e-6 + 0.05);
  if (!(fabs(e.case_s - want) <= 1e-9 * want))
    fail_msg("case time %g s, expected about %g s", e.case_s, want);
  assert_int_equal(sweep_guard_cases(s, &p, 4, 0, 1, &e, &err), PX_OK);
  drop(s, &p);
}

/* http://www.isthe.com/chongo/tech/comp/fnv/ test vectors, FNV-1a 64 */
static void test_fnv(void **state) {
  (void)state;
  assert_true(sweep_fnv1a64("", 0) == 0xcbf29ce484222325ULL);
  assert_true(sweep_fnv1a64("a", 1) == 0xaf63dc4c8601ec8cULL);
  assert_true(sweep_fnv1a64("foobar", 6) == 0x85944171f73967e8ULL);
}

static uint64_t digest_of(const sweep_plan *p, int id) {
  uint64_t d = 0;
  px_err err = {0};
  if (sweep_case_digest(p, id, &d, &err)) fail_msg("%s", err.msg);
  return d;
}

/* the digest moves with the factor's value, a user --set and the terrain file's bytes, and
 * with nothing else */
static void test_digest(void **state) {
  (void)state;
  char dir[] = "/tmp/pitchx-digest.XXXXXX", csv[64], ini[64], rm[128];
  assert_non_null(mkdtemp(dir));
  snprintf(csv, sizeof csv, "%s/road.csv", dir);
  FILE *f = fopen(csv, "w");
  assert_non_null(f);
  fputs("x_m,z_m\n0,0\n100,0.01\n200,0\n", f);
  fclose(f);
  snprintf(ini, sizeof ini, "%s/base.ini", dir);
  f = fopen(ini, "w");
  assert_non_null(f);
  fprintf(f,
          "[station]\nsprung_mass_kg = 2000\nunsprung_mass_kg = 250\n"
          "tire_stiffness_N_per_m = 8000e3\ntorsion_stiffness_Nm_per_rad = 10.05e3\n"
          "torsion_damping_Nms_per_rad = 1000\nhinge_to_station_m = 3\narm_length_m = 0.35\n"
          "rebound_angle_deg = 42\npivot_drop_m = 0.25\n[terrain]\nprofile = csv\nfile = %s\n",
          csv);
  fclose(f);
  char text[512];
  snprintf(text, sizeof text, "[sweep]\nbase = %s\nterrain.speed_kmh = 10, 20\n", ini);
  sweep_spec *s = spec_of(text, 0);
  sweep_plan p;
  px_err err = {0};
  if (sweep_plan_build(s, &p, &err)) fail_msg("%s", err.msg);
  uint64_t d0 = digest_of(&p, 0), d1 = digest_of(&p, 1);
  assert_true(d0 != d1);
  assert_true(digest_of(&p, 0) == d0); /* the same config, the same digest */
  const char *sets[1] = {"compare.peak_tol_rel=0.004"};
  sweep_plan_user_sets(&p, sets, 1);
  uint64_t d0s = digest_of(&p, 0);
  assert_true(d0s != d0);
  sweep_plan_user_sets(&p, NULL, 0);
  assert_true(digest_of(&p, 0) == d0);
  f = fopen(csv, "w"); /* the same length, another height */
  assert_non_null(f);
  fputs("x_m,z_m\n0,0\n100,0.02\n200,0\n", f);
  fclose(f);
  assert_true(digest_of(&p, 0) != d0);
  drop(s, &p);
  snprintf(rm, sizeof rm, "rm -rf '%s'", dir);
  assert_int_equal(system(rm), 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_grid_on_demand), cmocka_unit_test(test_range_on_demand),
      cmocka_unit_test(test_total),          cmocka_unit_test(test_fnv),
      cmocka_unit_test(test_digest),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
