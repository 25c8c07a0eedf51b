/* Helpers shared by the report writers (not part of the public API). */
#ifndef PITCHX_REPORT_INTERNAL_H
#define PITCHX_REPORT_INTERNAL_H

#include <stddef.h>

/* Length (1..4) of the valid UTF-8 sequence starting at s, or 0 when the bytes there are not
 * valid UTF-8 (overlong forms, surrogates, code points past U+10FFFF, truncated sequences).
 * *cp receives the code point when valid. */
int report_utf8_len(const unsigned char *s, unsigned *cp);

/* 1 when s is, in full, a number strtod accepts (leading/trailing blanks allowed, "nan" and
 * "inf" included); 0 otherwise, and for NULL or "". */
int report_is_number(const char *s);

/* Case-insensitive equality with an ASCII word. */
int report_word_is(const char *s, const char *word);

#endif
