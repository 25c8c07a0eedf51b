/* libFuzzer target for the terrain csv parser (terrain_parse_csv_buffer).
 *
 * Invariants checked on every input: the parser returns PX_OK with n >= 2 finite samples and
 * x strictly increasing, or PX_EINPUT with one line naming the input, and no outputs. */
#include "terrain.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  double *x = NULL, *z = NULL;
  size_t n = 0;
  px_err e = {0};
  int rc = terrain_parse_csv_buffer("fuzz.csv", (const char *)data, size, &x, &z, &n, &e);
  if (rc == PX_OK) {
    if (n < 2 || !x || !z) abort();
    for (size_t i = 0; i < n; i++)
      if (!isfinite(x[i]) || !isfinite(z[i]) || (i && !(x[i] > x[i - 1]))) abort();
  } else {
    if (rc != PX_EINPUT || x || z || n) abort();
    if (strncmp(e.msg, "fuzz.csv:", 9) != 0 || strchr(e.msg, '\n')) abort();
  }
  free(x);
  free(z);
  return 0;
}
