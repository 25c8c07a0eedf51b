/* Status codes, errors, the version and the clock. */
#include "core.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#ifndef PITCHX_VERSION
#define PITCHX_VERSION "0.0.0"
#endif
#if defined(__has_include)
#if __has_include("pitchx_git.h")
#include "pitchx_git.h" /* PITCHX_GIT, written at every build (cmake/git_version.cmake) */
#endif
#endif
#ifndef PITCHX_GIT
#define PITCHX_GIT "unknown"
#endif

/* a message longer than dst: its head, " [...] ", and its tail from the last "accepted:"
   (or its last 600 bytes) */
static void keep_tail(char *dst, size_t n, const char *full, size_t len) {
  static const char gap[] = " [...] ";
  const char *acc = NULL;
  for (const char *p = strstr(full, "accepted:"); p; p = strstr(p + 1, "accepted:"))
    acc = p;
  size_t tail = acc ? len - (size_t)(acc - full) : 600;
  if (tail > n / 2) tail = n / 2;
  size_t head = n - 1 - tail - (sizeof gap - 1);
  memcpy(dst, full, head);
  memcpy(dst + head, gap, sizeof gap - 1);
  memcpy(dst + head + sizeof gap - 1, full + len - tail, tail);
  dst[n - 1] = '\0';
}

int px_errorf(px_err *e, int code, const char *fmt, ...) {
  if (!e) return code;
  va_list ap, ap2;
  va_start(ap, fmt);
  va_copy(ap2, ap);
  int len = vsnprintf(e->msg, sizeof e->msg, fmt, ap);
  va_end(ap);
  if (len >= (int)sizeof e->msg) {
    char *full = malloc((size_t)len + 1);
    if (full) {
      vsnprintf(full, (size_t)len + 1, fmt, ap2);
      keep_tail(e->msg, sizeof e->msg, full, (size_t)len);
      free(full);
    }
  }
  va_end(ap2);
  e->code = code;
  return code;
}

int px_eprintf(const char *fmt, ...) {
  char local[8192], *buf = local;
  va_list ap, ap2;
  va_start(ap, fmt);
  va_copy(ap2, ap);
  int len = vsnprintf(local, sizeof local, fmt, ap);
  va_end(ap);
  if (len >= (int)sizeof local) {
    buf = malloc((size_t)len + 1);
    if (buf)
      vsnprintf(buf, (size_t)len + 1, fmt, ap2);
    else
      buf = local, len = (int)sizeof local - 1; /* the head, still in one write */
  }
  va_end(ap2);
  if (len < 0) return -1;
  fflush(stderr); /* what stdio holds goes first, so the order is kept */
  size_t done = 0;
  while (done < (size_t)len) {
    ssize_t k = write(STDERR_FILENO, buf + done, (size_t)len - done);
    if (k <= 0) break;
    done += (size_t)k;
  }
  if (buf != local) free(buf);
  return done == (size_t)len ? len : -1;
}

void px_stderr_lines(void) {
  static char buf[1 << 16];
  setvbuf(stderr, buf, _IOLBF, sizeof buf);
}

/* length of the valid UTF-8 sequence at s (1..4), 0 when it is not one */
static int utf8_len(const unsigned char *s) {
  int n = s[0] < 0x80             ? 1
          : (s[0] & 0xE0) == 0xC0 ? 2
          : (s[0] & 0xF0) == 0xE0 ? 3
          : (s[0] & 0xF8) == 0xF0 ? 4
                                  : 0;
  if (n == 2 && s[0] < 0xC2) return 0; /* overlong */
  for (int i = 1; i < n; i++)
    if ((s[i] & 0xC0) != 0x80) return 0;
  if (n == 3 && s[0] == 0xE0 && s[1] < 0xA0) return 0;
  if (n == 3 && s[0] == 0xED && s[1] >= 0xA0) return 0; /* surrogates */
  if (n == 4 && ((s[0] == 0xF0 && s[1] < 0x90) || s[0] > 0xF4 || (s[0] == 0xF4 && s[1] >= 0x90)))
    return 0;
  return n;
}

void px_shorten(char *dst, size_t n, const char *src) {
  size_t len = strlen(src);
  if (len < n) {
    memcpy(dst, src, len + 1);
  } else {
    memcpy(dst, src, n - 4);
    memcpy(dst + n - 4, "...", 4);
  }
}

const char *px_escape(const char *s, char *buf, size_t n) {
  size_t o = 0;
  const unsigned char *p = (const unsigned char *)(s ? s : "");
  while (*p && o + 1 < n) {
    int k = utf8_len(p);
    if (k == 1 && *p >= 0x20 && *p != 0x7f) {
      buf[o++] = (char)*p++;
    } else if (k > 1) {
      if (o + (size_t)k >= n) break;
      memcpy(buf + o, p, (size_t)k);
      o += (size_t)k;
      p += k;
    } else {
      if (o + 4 >= n) break;
      snprintf(buf + o, 5, "\\x%02x", *p++);
      o += 4;
    }
  }
  buf[o] = '\0';
  return buf;
}

const char *px_version(void) {
  return PITCHX_VERSION " (git " PITCHX_GIT ")";
}

double px_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

const char *px_strerror(int status) {
  switch (status) {
  case PX_OK:
    return "success";
  case PX_FAIL:
    return "a verification failed its tolerances";
  case PX_EINPUT:
    return "bad input or usage (one line on stderr)";
  case PX_ERUN:
    return "the run could not complete (solver failure, I/O error, full disk)";
  default:
    return status > 128 ? "interrupted (128 + the signal: 130 SIGINT, 143 SIGTERM, 129 SIGHUP)"
                        : "unknown status";
  }
}
