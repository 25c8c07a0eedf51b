/* The built-in apg course equals the measured csv sample for sample, and its RMS is 35.3 mm. */
#include "terrain.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void same_as_file(const char *path) {
  cfg_config c;
  cfg_defaults(&c); /* apg at 20 km/h */
  terrain tr;
  px_err e = {0};
  assert_int_equal(terrain_build(&c.terrain, 54, &tr, &e), PX_OK);
  double *x, *z;
  size_t n;
  if (terrain_read_csv(path, &x, &z, &n, &e)) fail_msg("%s", e.msg);
  assert_int_equal(n, tr.n);
  for (size_t i = 0; i < n; i++) {
    if (x[i] != tr.x[i] || z[i] != tr.z[i])
      fail_msg("sample %zu: built in (%.17g, %.17g), %s (%.17g, %.17g)", i, tr.x[i], tr.z[i], path,
               x[i], z[i]);
  }
  free(x);
  free(z);
  terrain_free(&tr);
}

static void terrain_apg_equals_the_shared_csv(void **state) {
  (void)state;
  const char *path = PITCHX_SOURCE_DIR "/../shared/terrain/krc_rms_1p5in.csv";
  if (access(path, R_OK) != 0) skip();
  same_as_file(path);
}

static void terrain_apg_equals_the_shipped_csv(void **state) {
  (void)state;
  same_as_file(PITCHX_SOURCE_DIR "/terrain/data/krc_rms_1p5in.csv");
}

static void terrain_apg_course_figures(void **state) {
  (void)state;
  cfg_config c;
  cfg_defaults(&c);
  terrain tr;
  px_err e = {0};
  assert_int_equal(terrain_build(&c.terrain, 30, &tr, &e), PX_OK);
  assert_int_equal(tr.n, 6094);
  assert_true(tr.x[0] == 0 && tr.z[0] == 0);
  assert_true(fabs(tr.x[tr.n - 1] - 304.65) < 1e-12);
  double m = 0, s = 0;
  for (size_t i = 0; i < tr.n; i++)
    m += tr.z[i];
  m /= (double)tr.n;
  for (size_t i = 0; i < tr.n; i++)
    s += (tr.z[i] - m) * (tr.z[i] - m);
  double rms = sqrt(s / (double)tr.n);
  assert_true(fabs(rms - 0.0353) < 0.00005);
  for (size_t i = 1; i < tr.n; i++)
    assert_true(fabs(tr.x[i] - tr.x[i - 1] - 0.05) < 1e-9);
  assert_non_null(strstr(tr.description, "KRC"));
  assert_non_null(strstr(tr.description, "Project Chrono"));
  assert_non_null(strstr(tr.description, "BSD-3-Clause"));
  assert_non_null(strstr(tr.description, "re-referenced"));
  terrain_free(&tr);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(terrain_apg_equals_the_shared_csv),
      cmocka_unit_test(terrain_apg_equals_the_shipped_csv),
      cmocka_unit_test(terrain_apg_course_figures),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
