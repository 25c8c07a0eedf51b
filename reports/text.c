/* Text helpers shared by the writers: UTF-8 validation and number detection. */
#include "report_internal.h"

#include <ctype.h>
#include <stdlib.h>

int report_utf8_len(const unsigned char *s, unsigned *cp) {
  unsigned c = s[0];
  int n;
  unsigned v, min;
  if (c < 0x80) {
    *cp = c;
    return 1;
  }
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2, v = c & 0x1F, min = 0x80;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3, v = c & 0x0F, min = 0x800;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4, v = c & 0x07, min = 0x10000;
  } else {
    return 0;
  }
  for (int i = 1; i < n; i++) {
    if ((s[i] & 0xC0) != 0x80) return 0; /* also stops at the terminating NUL */
    v = (v << 6) | (s[i] & 0x3F);
  }
  if (v < min || v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF)) return 0;
  *cp = v;
  return n;
}

int report_is_number(const char *s) {
  if (!s) return 0;
  while (isspace((unsigned char)*s))
    s++;
  if (!*s) return 0;
  char *end;
  (void)strtod(s, &end);
  if (end == s) return 0;
  while (isspace((unsigned char)*end))
    end++;
  return *end == '\0';
}

int report_word_is(const char *s, const char *word) {
  if (!s) return 0;
  for (; *s && *word; s++, word++)
    if (tolower((unsigned char)*s) != tolower((unsigned char)*word)) return 0;
  return *s == '\0' && *word == '\0';
}
