/* libFuzzer target for the strict INI reader (cfg_load_buffer).
 *
 * Input: INI text; after a line "%%" the rest is one --set override per line. Checked on
 * every input: the status is PX_OK or PX_EINPUT, an error is one non-empty line, and an
 * accepted config is valid (finite numbers in range, I above the parallel-axis bound) and
 * visits every key. The regression test tests/config/test_fuzz_regress.c replays the corpus
 * and every crash input through this same function.
 */
#include "config.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define CHECK(cond)                                                                                \
  do {                                                                                             \
    if (!(cond)) abort();                                                                          \
  } while (0)

static void count_key(void *user, const char *section, const char *key, const char *value,
                      int is_default) {
  (void)value;
  (void)is_default;
  CHECK(section && section[0] && key && key[0]);
  (*(int *)user)++;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static cfg_config c;
  static char copy[1 << 16];
  if (size >= sizeof copy) return 0;
  memcpy(copy, data, size);
  copy[size] = '\0';
  size_t ini_len = size;
  const char *sets[16];
  int nsets = 0;
  char *sep = NULL;
  for (size_t i = 0; i + 3 <= size; i++) {
    if ((i == 0 || copy[i - 1] == '\n') && memcmp(copy + i, "%%\n", 3) == 0) {
      sep = copy + i;
      break;
    }
  }
  if (sep) {
    ini_len = (size_t)(sep - copy);
    char *p = sep + 3;
    while (*p && nsets < 16) {
      char *nl = strchr(p, '\n');
      if (nl) *nl = '\0';
      sets[nsets++] = p;
      if (!nl) break;
      p = nl + 1;
    }
  }
  px_err e = {0};
  int rc = cfg_load_buffer("fuzz/case.ini", copy, ini_len, sets, nsets, &c, &e);
  CHECK(rc == PX_OK || rc == PX_EINPUT);
  if (rc) {
    CHECK(e.code == rc);
    CHECK(e.msg[0] != '\0');
    CHECK(strchr(e.msg, '\n') == NULL);
    return 0;
  }
  const cfg_vehicle *s = &c.vehicle;
  CHECK(isfinite(s->hull.m) && s->hull.m > 0 && isfinite(s->station[0].L) && s->station[0].L > 0);
  CHECK(isfinite(s->hull.I) &&
        s->hull.I > s->hull.m * (s->station[0].L / 2) * (s->station[0].L / 2));
  CHECK(s->station[0].alpha > 0 && s->station[0].alpha < M_PI / 2);
  CHECK(c.run.duration_s > 0 && c.run.output_hz > 0);
  CHECK(c.terrain.iso_n_max_cpm > c.terrain.iso_n_min_cpm);
  CHECK(c.terrain.iso_class >= 'A' && c.terrain.iso_class <= 'H');
  CHECK(c.terrain.profile != CFG_PROF_CSV || c.terrain.file[0]);
  int n = 0;
  cfg_visit(&c, count_key, &n);
  CHECK(n > 40);
  return 0;
}
