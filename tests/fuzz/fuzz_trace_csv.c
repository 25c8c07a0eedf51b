/* libFuzzer target for the CSV trace reader (compare/csv.c): any input either parses into a
 * table that keeps the reader's promises, or is refused with PX_EINPUT and one line that
 * names the input and what is accepted. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "compare.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  cmp_table t;
  px_err e = {0};
  int st = cmp_parse_csv((const char *)data, size, "fuzz.csv", &t, &e);
  if (st == PX_OK) {
    if (t.ncol < 2 || t.n < 2 || cmp_table_check(&t, &e) != PX_OK) abort();
    for (size_t j = 0; j < t.ncol; j++)
      if (!t.name[j][0] || strlen(t.name[j]) >= CMP_NAME_MAX ||
          cmp_table_find(&t, t.name[j]) != (int)j)
        abort();
  } else {
    if (st != PX_EINPUT || e.code != st || t.ncol != 0 || t.n != 0) abort();
    if (strncmp(e.msg, "fuzz.csv", 8) != 0 || !strstr(e.msg, "accepted") || strchr(e.msg, '\n'))
      abort();
  }
  cmp_table_free(&t);
  return 0;
}
