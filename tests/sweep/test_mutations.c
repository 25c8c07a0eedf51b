/* Robustness: thousands of byte-mutated sweep files (a fixed PRNG stream, so the same files on
 * every run). Each is either accepted, with a plan that builds and stays within the case
 * limit, or refused with status 2 and one line that names the file. Never a crash, another
 * status or an empty message (ASan/valgrind runs catch what the asserts cannot). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "sweep.h"

#include <stdlib.h>
#include <string.h>

static const char SEED_FILE[] = "[sweep]\nbase = paper-knm\ndesign = grid\n"
                                "terrain.speed_kmh = 5:5:60\nterrain.profile = apg, sine\n"
                                "mbd.erp = 0.1, 0.2\nmax_cases = 500\n"
                                "[slurm]\ncpus_per_task = 2\ntime_limit = 10:00\n";
static const char ALPHABET[] = "0123456789.:,-=+[]#; \n\teEaglrhsmoixn_/";

static void test_mutations(void **state) {
  (void)state;
  px_rng g;
  px_rng_seed(&g, 2026);
  sweep_spec *s = malloc(sizeof *s);
  assert_non_null(s);
  char text[sizeof SEED_FILE + 8];
  int accepted = 0, refused = 0;
  for (int it = 0; it < 3000; it++) {
    memcpy(text, SEED_FILE, sizeof SEED_FILE);
    size_t len = sizeof SEED_FILE - 1;
    int edits = 1 + (int)px_rng_below(&g, 3);
    for (int e = 0; e < edits; e++) {
      size_t at = (size_t)px_rng_below(&g, len);
      text[at] = ALPHABET[px_rng_below(&g, sizeof ALPHABET - 1)];
    }
    px_err err = {0};
    int rc = sweep_load_buffer("s.ini", text, len, 0, s, &err);
    if (rc == PX_OK) {
      accepted++;
      assert_true(s->ncases >= 1 && s->ncases <= s->max_cases);
      sweep_plan p;
      if (sweep_plan_build(s, &p, &err)) fail_msg("plan: %s", err.msg);
      assert_int_equal(p.ncases, (int)s->ncases);
      sweep_plan_free(&p);
    } else {
      refused++;
      if (rc != PX_EINPUT) fail_msg("status %d for:\n%s", rc, text);
      assert_int_equal(err.code, PX_EINPUT);
      assert_true(strlen(err.msg) > 10);
      assert_null(strchr(err.msg, '\n'));
      if (strncmp(err.msg, "s.ini", 5) != 0) fail_msg("unlocated: %s", err.msg);
    }
    sweep_spec_free(s);
  }
  /* the mutations reach both sides (63 and 2937 with this stream) */
  assert_true(accepted > 30 && refused > 1000);
  free(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_mutations)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
