/* Replays the fuzz seed corpus (and any crash inputs saved beside it) through the fuzz
 * target's checks, and the reader's limits at their edges. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "config.h"

#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int replay_dir(const char *d) {
  DIR *dp = opendir(d);
  if (!dp) return 0;
  int n = 0;
  for (struct dirent *de; (de = readdir(dp));) {
    if (de->d_name[0] == '.') continue;
    char p[1024];
    snprintf(p, sizeof p, "%s/%s", d, de->d_name);
    FILE *f = fopen(p, "rb");
    if (!f) continue;
    static uint8_t buf[1 << 16];
    size_t len = fread(buf, 1, sizeof buf, f);
    fclose(f);
    assert_int_equal(LLVMFuzzerTestOneInput(buf, len), 0); /* aborts on a broken check */
    n++;
  }
  closedir(dp);
  return n;
}

static void corpus(void **state) {
  (void)state;
  assert_true(replay_dir(PITCHX_SOURCE_DIR "/tests/fuzz/corpus/ini") >= 5);
  replay_dir(PITCHX_SOURCE_DIR "/tests/fuzz/crashes");
}

static void limits(void **state) {
  (void)state;
  static char text[CFG_LINE_MAX + 200];
  static cfg_config c;
  px_err e = {0};
  /* a comment line of exactly the limit is fine, one byte more is not */
  for (int extra = 0; extra < 2; extra++) {
    memset(text, 0, sizeof text);
    text[0] = '#';
    memset(text + 1, 'x', CFG_LINE_MAX - 1 + extra);
    strcat(text, "\n[station]\n");
    int rc = cfg_load_buffer("l.ini", text, strlen(text), NULL, 0, &c, &e);
    assert_int_equal(rc, PX_EINPUT);
    assert_non_null(strstr(e.msg, extra ? "l.ini:1: line is 4097 bytes" : "sets no keys"));
  }
  /* a key name of 129 bytes */
  memset(text, 0, sizeof text);
  strcpy(text, "[station]\n");
  memset(text + 10, 'k', 129);
  strcat(text, " = 1\n");
  assert_int_equal(cfg_load_buffer("k.ini", text, strlen(text), NULL, 0, &c, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "k.ini:2:1: key is 129 bytes long"));
  /* a long unknown value is shortened in the message, which stays one line */
  memset(text, 0, sizeof text);
  strcpy(text, "[station]\nsprung_mass_kg = ");
  memset(text + strlen(text), '9', 3000);
  strcat(text, "x\n");
  assert_int_equal(cfg_load_buffer("v.ini", text, strlen(text), NULL, 0, &c, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "...'"));
  assert_true(strlen(e.msg) < 400);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(corpus), cmocka_unit_test(limits)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
