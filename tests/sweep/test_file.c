/* The sweep file: what it accepts, and every refusal as one located line (status 2, the
 * file, the line, the key, what was read and what is accepted). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "sweep.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* level j of a factor as the cases write it (a range's levels are made on demand) */
static const char *level(const sweep_factor *f, int j) {
  static char buf[8][64];
  static int next;
  char *b = buf[next++ % 8];
  sweep_factor_level(f, j, b, 64);
  return b;
}

static int load(const char *text, long max_cases, sweep_spec *s, px_err *err) {
  memset(err, 0, sizeof *err);
  return sweep_load_buffer("s.ini", text, strlen(text), max_cases, s, err);
}

/* text is refused with status 2 and a message holding every one of the fragments */
static void refused(const char *text, long max_cases, const char *const *parts) {
  sweep_spec *s = malloc(sizeof *s);
  assert_non_null(s);
  px_err err;
  int rc = load(text, max_cases, s, &err);
  if (rc != PX_EINPUT) fail_msg("accepted: %s", text);
  assert_int_equal(err.code, PX_EINPUT);
  assert_null(strchr(err.msg, '\n'));
  for (int i = 0; parts[i]; i++)
    if (!strstr(err.msg, parts[i])) fail_msg("'%s' not in: %s", parts[i], err.msg);
  sweep_spec_free(s);
  free(s);
}

#define REFUSED(text, max, ...)                                                                    \
  do {                                                                                             \
    const char *const parts_[] = {__VA_ARGS__, NULL};                                              \
    refused(text, max, parts_);                                                                    \
  } while (0)

/* ---------------------------------------------------------------- accepted files */

static void test_grid_file(void **state) {
  (void)state;
  sweep_spec *s = malloc(sizeof *s);
  px_err err;
  int rc = load("# an envelope\n[sweep]\nbase = paper-knm\n"
                "terrain.speed_kmh = 5:5:60\n"
                "terrain.profile = apg, sine, bump  # three courses\n"
                "station.torsion_damping_Nms_per_rad = 500, 1000, 2000\n",
                0, s, &err);
  if (rc) fail_msg("%s", err.msg);
  assert_int_equal(s->design, SWEEP_GRID);
  assert_string_equal(s->base, "paper-knm");
  assert_int_equal(s->nfactors, 3);
  assert_int_equal(s->max_cases, 10000); /* the documented default (docs/sweep.md) */
  /* 5, 10, ..., 60 is 12 speeds; 12 x 3 x 3 cases */
  assert_int_equal(s->factors[0].nlevels, 12);
  assert_string_equal(level(&s->factors[0], 0), "5");
  assert_string_equal(level(&s->factors[0], 11), "60");
  assert_int_equal(s->factors[0].line, 4);
  assert_int_equal(s->factors[1].numeric, 0);
  assert_string_equal(level(&s->factors[1], 2), "bump");
  assert_int_equal(s->factors[2].numeric, 1);
  assert_int_equal(s->ncases, 12 * 3 * 3);
  sweep_spec_free(s);
  free(s);
}

/* 0.1 + 2 (0.1) is 0.30000000000000004 in binary: the range still ends at b, and prints
 * as written; a descending range counts down */
static void test_range_rounding(void **state) {
  (void)state;
  sweep_spec *s = malloc(sizeof *s);
  px_err err;
  int rc = load("[sweep]\nbase = paper-knm\nterrain.sine_amplitude_m = 0.1:0.1:0.3\n"
                "terrain.speed_kmh = 60:-7.5:30\n",
                0, s, &err);
  if (rc) fail_msg("%s", err.msg);
  assert_int_equal(s->factors[0].nlevels, 3);
  assert_string_equal(level(&s->factors[0], 1), "0.2");
  assert_string_equal(level(&s->factors[0], 2), "0.3");
  assert_int_equal(s->factors[1].nlevels, 5);
  assert_string_equal(level(&s->factors[1], 1), "52.5");
  assert_string_equal(level(&s->factors[1], 4), "30");
  sweep_spec_free(s);
  free(s);
}

static void test_lhs_and_morris_keys(void **state) {
  (void)state;
  sweep_spec *s = malloc(sizeof *s);
  px_err err;
  int rc = load("[sweep]\nbase = paper-knm\ndesign = lhs\nn = 40\nseed = 7\n"
                "terrain.speed_kmh = 5:5:60\n",
                0, s, &err);
  if (rc) fail_msg("%s", err.msg);
  assert_int_equal(s->design, SWEEP_LHS);
  assert_int_equal(s->ncases, 40);
  assert_true(s->seed == 7);
  sweep_spec_free(s);
  rc = load("[sweep]\nbase = paper-knm\ndesign = morris\nr = 6\nlevels = 6\n"
            "terrain.speed_kmh = 60:-5:5\nstation.torsion_damping_Nms_per_rad = 500:500:2000\n",
            0, s, &err);
  if (rc) fail_msg("%s", err.msg);
  assert_int_equal(s->ncases, 6 * 3); /* r (k + 1) */
  assert_int_equal(s->levels, 6);
  /* sampled over [min, max] */
  assert_true(s->factors[0].lo == 5 && s->factors[0].hi == 60);
  sweep_spec_free(s);
  free(s);
}

/* a relative base path is read against the sweep file's folder */
static void test_base_file_relative(void **state) {
  (void)state;
  char dir[] = "/tmp/pitchx-sweep-XXXXXX";
  assert_non_null(mkdtemp(dir));
  char base[256], sw[256];
  snprintf(base, sizeof base, "%s/station.ini", dir);
  snprintf(sw, sizeof sw, "%s/env.sweep", dir);
  FILE *f = fopen(base, "w");
  assert_non_null(f);
  fputs("[station]\nsprung_mass_kg = 2000\nunsprung_mass_kg = 250\n"
        "tire_stiffness_N_per_m = 8e6\ntorsion_stiffness_Nm_per_rad = 10050\n"
        "torsion_damping_Nms_per_rad = 1000\nhinge_to_station_m = 3\narm_length_m = 0.35\n"
        "rebound_angle_deg = 42\npivot_drop_m = 0.25\n",
        f);
  fclose(f);
  f = fopen(sw, "w");
  assert_non_null(f);
  fputs("[sweep]\nbase = station.ini\nterrain.speed_kmh = 10, 20\n", f);
  fclose(f);
  sweep_spec *s = malloc(sizeof *s);
  px_err err = {0};
  int rc = sweep_load(sw, 0, s, &err);
  if (rc) fail_msg("%s", err.msg);
  assert_string_equal(s->base, base);
  sweep_spec_free(s);
  free(s);
  unlink(base);
  unlink(sw);
  rmdir(dir);
}

/* ---------------------------------------------------------------- the "Done when" refusals */

static void test_unknown_keys(void **state) {
  (void)state;
  REFUSED("[sweep]\nbase = paper-knm\ndesing = grid\nterrain.speed_kmh = 5, 10\n", 0,
          "s.ini:3: [sweep] desing: unknown key;", "did you mean 'design'?",
          "accepted in [sweep]: base, design");
  /* a config key without its section */
  REFUSED("[sweep]\nbase = paper-knm\nspeed_kmh = 5, 10\n", 0,
          "s.ini:3: [sweep] speed_kmh: unknown key; did you mean the factor "
          "'terrain.speed_kmh'?");
  /* a factor that is no config key: the config reader's message, at the sweep line */
  REFUSED("[sweep]\nbase = paper-knm\nterrain.sped_kmh = 5, 10\n", 0,
          "s.ini:3: [terrain] sped_kmh: unknown key;", "did you mean 'speed_kmh'?",
          "accepted in [terrain]:");
  REFUSED("[sweep]\nbase = paper-knm\nterain.speed_kmh = 5, 10\n", 0,
          "s.ini:3: unknown section [terain];", "did you mean [terrain]?");
  REFUSED("[swep]\nbase = paper-knm\n", 0, "s.ini:1:1: unknown section [swep];",
          "did you mean [sweep]?", "accepted: [sweep]");
}

static void test_bad_ranges(void **state) {
  (void)state;
  REFUSED("[sweep]\nbase = paper-knm\nterrain.speed_kmh = 60:5:5\n", 0,
          "s.ini:3: [sweep] terrain.speed_kmh: read '60:5:5' (empty range",
          "accepted: ", "a range a:step:b");
  REFUSED("[sweep]\nbase = paper-knm\n\nterrain.speed_kmh = 5:0:60\n", 0,
          "s.ini:4: [sweep] terrain.speed_kmh: read '5:0:60' (zero step)", "accepted: ");
  REFUSED("[sweep]\nbase = paper-knm\nterrain.speed_kmh = 5:-5:60\n", 0,
          "s.ini:3: [sweep] terrain.speed_kmh: read '5:-5:60' (empty range: the step -5 moves "
          "away");
  REFUSED("[sweep]\nbase = paper-knm\nterrain.speed_kmh =\n", 0,
          "s.ini:3: [sweep] terrain.speed_kmh: read '' (empty value)");
  REFUSED("[sweep]\nbase = paper-knm\nterrain.speed_kmh = 5:5\n", 0,
          "s.ini:3: [sweep] terrain.speed_kmh: read '5:5' (not a range of three");
  REFUSED("[sweep]\nbase = paper-knm\nterrain.speed_kmh = 5, , 10\n", 0, "(empty item 2");
  REFUSED("[sweep]\nbase = paper-knm\nterrain.speed_kmh = 5, 10, 5\n", 0, "listed twice");
}

static void test_design_needs_ranges(void **state) {
  (void)state;
  REFUSED("[sweep]\nbase = paper-knm\ndesign = lhs\nn = 10\nterrain.speed_kmh = 5:5:60\n"
          "terrain.profile = apg, sine\n",
          0, "s.ini:6: [sweep] terrain.profile: read 'apg, sine'; accepted: a range a:step:b",
          "design = lhs samples ranges only");
  REFUSED("[sweep]\nbase = paper-knm\ndesign = morris\nterrain.speed_kmh = 5, 10, 20\n", 0,
          "s.ini:4: [sweep] terrain.speed_kmh: read '5, 10, 20'; accepted: a range",
          "design = morris");
  REFUSED("[sweep]\nbase = paper-knm\ndesign = morris\nterrain.speed_kmh = 5:5:5\n", 0,
          "s.ini:4:", "a != b");
}

static void test_case_limit(void **state) {
  (void)state;
  const char *big = "[sweep]\nbase = paper-knm\nterrain.speed_kmh = 1:1:200\n"
                    "station.torsion_damping_Nms_per_rad = 10:10:1000\n";
  /* 200 x 100: past the default at the second factor */
  REFUSED(big, 0,
          "s.ini:4: [sweep] station.torsion_damping_Nms_per_rad: read '10:10:1000'; accepted: "
          "a design of at most max_cases = 10000 cases (this one makes 20000)",
          "--max-cases");
  /* --max-cases lifts it, and so does max_cases in the file */
  sweep_spec *s = malloc(sizeof *s);
  px_err err;
  int rc = load(big, 20000, s, &err);
  if (rc) fail_msg("%s", err.msg);
  assert_int_equal(s->ncases, 20000);
  sweep_spec_free(s);
  REFUSED("[sweep]\nbase = paper-knm\nmax_cases = 100\ndesign = lhs\nn = 101\n"
          "terrain.speed_kmh = 5:5:60\n",
          0, "s.ini:5: [sweep] n: read '101'; accepted: a design of at most max_cases = 100");
  REFUSED("[sweep]\nbase = paper-knm\nmax_cases = 19\ndesign = morris\nr = 10\n"
          "terrain.speed_kmh = 5:5:60\n",
          0, "s.ini:5: [sweep] r: read '10'", "(this one makes 20)", "max_cases = 19 ");
  free(s);
}

/* ---------------------------------------------------------------- the other refusals */

static void test_values_checked_against_base(void **state) {
  (void)state;
  REFUSED("[sweep]\nbase = paper-knm\nterrain.speed_kmh = 10, -5\n", 0,
          "s.ini:3: [terrain] speed_kmh: read '-5'; accepted: a finite number > 0 (km/h)");
  REFUSED("[sweep]\nbase = paper-knm\nterrain.profile = apg, krc-5in\n", 0,
          "s.ini:3: [terrain] profile: read 'krc-5in'; accepted: one of apg, iso8608");
  /* lhs checks the bounds of [a, b], morris its p levels */
  REFUSED("[sweep]\nbase = paper-knm\ndesign = lhs\nn = 4\nmbd.erp = 0:0.5:1.5\n", 0,
          "s.ini:5: [mbd] erp: read '1.5'; accepted: a finite number in [0, 1]");
  /* lhs draws between the levels: an integer key cannot take that */
  REFUSED("[sweep]\nbase = paper-knm\ndesign = lhs\nn = 4\nmbd.quick_iterations = 10:10:100\n", 0,
          "s.ini:5: [sweep] mbd.quick_iterations: read '10:10:100'; accepted: a key that takes "
          "every number in [a, b]",
          "not a decimal integer", "use design = grid");
}

static void test_sweep_keys(void **state) {
  (void)state;
  REFUSED("[sweep]\nterrain.speed_kmh = 5, 10\n", 0, "s.ini: [sweep] base: missing");
  REFUSED("[sweep]\nbase = papr\nterrain.speed_kmh = 5, 10\n", 0,
          "s.ini:2: [sweep] base: read 'papr'; accepted: a preset", "no such preset");
  REFUSED("[sweep]\nbase = paper-knm\n", 0, "s.ini: no factors");
  REFUSED("[sweep]\nbase = paper-knm\ndesign = sobol\nterrain.speed_kmh = 5, 10\n", 0,
          "s.ini:3: [sweep] design: read 'sobol'; accepted: one of grid, lhs, morris");
  REFUSED("[sweep]\nbase = paper-knm\nn = 10\nterrain.speed_kmh = 5, 10\n", 0,
          "s.ini:3: [sweep] n: read '10'; accepted: n only with design = lhs");
  REFUSED("[sweep]\nbase = paper-knm\ndesign = lhs\nterrain.speed_kmh = 5:5:10\n", 0,
          "s.ini: [sweep] n: missing");
  REFUSED("[sweep]\nbase = paper-knm\ndesign = morris\nr = 20\ncandidates = 10\n"
          "terrain.speed_kmh = 5:5:10\n",
          0,
          "s.ini:5: [sweep] candidates: read '10'; accepted: an integer in [r, 1000] = [20, 1000]");
  REFUSED("[sweep]\nbase = paper-knm\ncandidates = 10\nterrain.speed_kmh = 5, 10\n", 0,
          "s.ini:3: [sweep] candidates: read '10'; accepted: candidates only with design = morris");
  REFUSED("[sweep]\nbase = paper-knm\ndesign = morris\nlevels = 5\nterrain.speed_kmh = 5:5:10\n", 0,
          "s.ini:4: [sweep] levels: read '5'; accepted: an even number");
  REFUSED("[sweep]\nbase = paper-knm\ndesign = lhs\nn = ten\nterrain.speed_kmh = 5:5:10\n", 0,
          "s.ini:4: [sweep] n: read 'ten'; accepted: an integer in [2, ");
  REFUSED("[sweep]\nbase = paper-knm\nterrain.speed_kmh = 5\nterrain.speed_kmh = 6\n", 0,
          "s.ini:4: [sweep] terrain.speed_kmh: read '6'; accepted: each key once, it was "
          "already given at line 3");
  REFUSED("base = paper-knm\n[sweep]\n", 0, "s.ini:1: base: key before the [sweep] header");
  /* the tokenizer's own refusals come through unchanged */
  REFUSED("[sweep]\nbase paper-knm\n", 0, "s.ini:2:1: line has no '='");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_grid_file),
      cmocka_unit_test(test_range_rounding),
      cmocka_unit_test(test_lhs_and_morris_keys),
      cmocka_unit_test(test_base_file_relative),
      cmocka_unit_test(test_unknown_keys),
      cmocka_unit_test(test_bad_ranges),
      cmocka_unit_test(test_design_needs_ranges),
      cmocka_unit_test(test_case_limit),
      cmocka_unit_test(test_values_checked_against_base),
      cmocka_unit_test(test_sweep_keys),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
