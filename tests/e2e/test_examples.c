/* The shipped examples load and settle as the README says: each INI in examples/ gives a
 * stable equilibrium, and the file written out like the preset gives the preset's numbers. */
#include "e2e.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

static void examples_settle(void **state) {
  (void)state;
  const char *names[] = {"paper-knm.ini", "measured-course.ini", "iso8608-class-d.ini"};
  char dir[4096];
  assert_int_equal(th_tmpdir(dir), 0);
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
    char args[8192], out[4400];
    snprintf(out, sizeof out, "%s/%zu.json", dir, i);
    snprintf(args, sizeof args, "equilibrium '%s/examples/%s' --out '%s'", PITCHX_SOURCE_DIR,
             names[i], out);
    assert_int_equal(e2e_pitchx(args, NULL, NULL), 0);
    int v = e2e_json_true(out, "r['equilibrium']['stable'] and "
                               "-3 < r['equilibrium']['theta_deg'] < 1 and "
                               "10 < r['equilibrium']['phi_deg'] < 20");
    E2E_EXPECT(v, 0);
  }
  /* the example written like the preset settles exactly where the preset does */
  char a[8192], pa[4400], pb[4400];
  snprintf(pa, sizeof pa, "%s/preset.json", dir);
  snprintf(pb, sizeof pb, "%s/file.json", dir);
  snprintf(a, sizeof a, "equilibrium paper-knm --out '%s'", pa);
  assert_int_equal(e2e_pitchx(a, NULL, NULL), 0);
  snprintf(a, sizeof a, "equilibrium '%s/examples/paper-knm.ini' --out '%s'", PITCHX_SOURCE_DIR,
           pb);
  assert_int_equal(e2e_pitchx(a, NULL, NULL), 0);
  char *x = th_slurp(pa, NULL), *y = th_slurp(pb, NULL);
  assert_non_null(x);
  assert_non_null(y);
  /* the equilibrium object, up to the warnings (the file states I, the preset assumes it) */
  char *ex = strstr(x, "\"equilibrium\""), *ey = strstr(y, "\"equilibrium\"");
  assert_non_null(ex);
  assert_non_null(ey);
  char *wx = strstr(ex, "\"warnings\""), *wy = strstr(ey, "\"warnings\"");
  assert_non_null(wx);
  assert_non_null(wy);
  *wx = *wy = '\0';
  assert_string_equal(ex, ey);
  free(x);
  free(y);
  th_rmtree(dir);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(examples_settle)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
