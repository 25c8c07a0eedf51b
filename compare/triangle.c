/* The triangle: which model stands apart, from the pairwise verdicts of n models (compare.h,
 * docs/compare.md "The triangle"). Pure: names and outcomes in, a sentence out. */
#include "compare.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

size_t cmp_pair_index(size_t n, size_t i, size_t j) {
  return i * n - i * (i + 1) / 2 + (j - i - 1);
}

/* the sentence under construction */
typedef struct text {
  char *buf;
  size_t cap, len;
} text;

static void put(text *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static void put(text *t, const char *fmt, ...) {
  if (t->len >= t->cap) return;
  va_list ap;
  va_start(ap, fmt);
  int k = vsnprintf(t->buf + t->len, t->cap - t->len, fmt, ap);
  va_end(ap);
  if (k > 0) t->len = t->len + (size_t)k < t->cap ? t->len + (size_t)k : t->cap - 1;
}

/* a deviation as a percentage with two significant digits, "n/a" when unknown */
static void put_dev(text *t, double dev) {
  if (isfinite(dev))
    put(t, "%.2g %%", 100.0 * dev);
  else
    put(t, "n/a");
}

/* "a", "a and b", "a, b and c": the names of the models flagged in set, in order */
static void put_names(text *t, size_t n, const char *const *names, const int *set) {
  size_t total = 0, k = 0;
  for (size_t i = 0; i < n; i++)
    total += set[i] != 0;
  for (size_t i = 0; i < n; i++) {
    if (!set[i]) continue;
    put(t, "%s%s", k == 0 ? "" : k + 1 == total ? " and " : ", ", names[i]);
    k++;
  }
}

static const char *count_word(size_t n) {
  static const char *const w[] = {"",     "one", "two",   "three", "four",
                                  "five", "six", "seven", "eight"};
  return n < sizeof w / sizeof w[0] ? w[n] : "all";
}

/* Of the pairs (i, j) with want(i, j) set, the one of largest (most = 1) or smallest deviation:
 * the first in pair order on a tie, a NaN never chosen over a number. 0 when none is wanted. */
static int pick(size_t n, const cmp_pair_outcome *pairs, const unsigned char *want, int most,
                int out[2], double *dev) {
  int found = 0;
  for (size_t i = 0; i < n; i++)
    for (size_t j = i + 1; j < n; j++) {
      size_t p = cmp_pair_index(n, i, j);
      if (!want[p]) continue;
      double d = pairs[p].dev;
      int better = !found || (isfinite(d) && (!isfinite(*dev) || (most ? d > *dev : d < *dev)));
      if (better) out[0] = (int)i, out[1] = (int)j, *dev = d, found = 1;
    }
  return found;
}

/* the model that agrees with none of the others while they all agree, -1 when none does */
static int apart_model(size_t n, const cmp_pair_outcome *pairs) {
  for (size_t k = 0; k < n; k++) {
    int ok = 1;
    for (size_t i = 0; i < n && ok; i++)
      for (size_t j = i + 1; j < n && ok; j++)
        ok = !!pairs[cmp_pair_index(n, i, j)].pass == (i != k && j != k);
    if (ok) return (int)k;
  }
  return -1;
}

static void sentence_apart(text *t, size_t n, const char *const *names,
                           const cmp_pair_outcome *pairs, cmp_triangle *o) {
  size_t k = (size_t)o->model;
  unsigned char want[CMP_TRIANGLE_MAX * CMP_TRIANGLE_MAX] = {0}, with_k[sizeof want] = {0};
  int others[CMP_TRIANGLE_MAX] = {0}, ignore[2];
  for (size_t i = 0; i < n; i++)
    for (size_t j = i + 1; j < n; j++)
      (i == k || j == k ? with_k : want)[cmp_pair_index(n, i, j)] = 1;
  for (size_t i = 0; i < n; i++)
    others[i] = i != k;
  pick(n, pairs, want, 1, o->pair, &o->dev);
  pick(n, pairs, with_k, 0, ignore, &o->apart_by);
  put(t, "%s%s differs from ", names[k], k == 0 ? " (the reference)" : "");
  put_names(t, n, names, others);
  put(t, " (by ");
  put_dev(t, o->apart_by);
  put(t, " at the least), which agree %swithin ", n > 3 ? "with each other " : "");
  put_dev(t, o->dev);
  put(t, ": look at %s", names[k]);
}

static void sentence_all(text *t, size_t n, const char *const *names, const cmp_pair_outcome *pairs,
                         cmp_triangle *o) {
  unsigned char want[CMP_TRIANGLE_MAX * CMP_TRIANGLE_MAX];
  memset(want, 1, sizeof want);
  pick(n, pairs, want, 1, o->pair, &o->dev);
  if (n == 2) {
    put(t, "%s and %s agree (deviation ", names[0], names[1]);
    put_dev(t, o->dev);
    put(t, ")");
    return;
  }
  pick(n, pairs, want, 0, o->near, &o->near_dev);
  put(t, "all %s agree (largest pair deviation ", count_word(n));
  put_dev(t, o->dev);
  put(t, ", %s and %s; closest %s and %s, ", names[o->pair[0]], names[o->pair[1]],
      names[o->near[0]], names[o->near[1]]);
  put_dev(t, o->near_dev);
  put(t, ")");
}

/* n = 3, two pairs agree: the model in both lies between the two that disagree */
static void sentence_between(text *t, const char *const *names, const cmp_pair_outcome *pairs,
                             cmp_triangle *o) {
  static const int pair_of[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int p = 0; p < 3; p++)
    if (!pairs[p].pass)
      o->pair[0] = pair_of[p][0], o->pair[1] = pair_of[p][1], o->dev = pairs[p].dev;
  o->model = 3 - o->pair[0] - o->pair[1];
  put(t, "%s and %s differ (", names[o->pair[0]], names[o->pair[1]]);
  put_dev(t, o->dev);
  put(t, "), though each agrees with %s, which lies between them: no single model stands apart",
      names[o->model]);
}

static void sentence_some(text *t, size_t n, const char *const *names,
                          const cmp_pair_outcome *pairs) {
  put(t, "no single model stands apart; the pairs that agree:");
  int k = 0;
  for (size_t i = 0; i < n; i++)
    for (size_t j = i + 1; j < n; j++) {
      const cmp_pair_outcome *p = &pairs[cmp_pair_index(n, i, j)];
      if (!p->pass) continue;
      put(t, "%s %s and %s (", k++ ? ";" : "", names[i], names[j]);
      put_dev(t, p->dev);
      put(t, ")");
    }
}

static void sentence_none(text *t, size_t n, const char *const *names,
                          const cmp_pair_outcome *pairs, cmp_triangle *o) {
  unsigned char want[CMP_TRIANGLE_MAX * CMP_TRIANGLE_MAX];
  memset(want, 1, sizeof want);
  pick(n, pairs, want, 0, o->pair, &o->dev);
  if (n == 2)
    put(t, "%s and %s differ (deviation ", names[0], names[1]);
  else
    put(t, "no two agree (smallest pair deviation ");
  put_dev(t, o->dev);
  if (n == 2)
    put(t, "): two models cannot say which one is off");
  else
    put(t, ", %s and %s)", names[o->pair[0]], names[o->pair[1]]);
}

static int check_names(size_t n, const char *const *names, px_err *err) {
  if (n < 2 || n > CMP_TRIANGLE_MAX || !names)
    return px_errorf(err, PX_EINPUT, "triangle: read %zu models; accepted: 2 to %d, names given", n,
                     CMP_TRIANGLE_MAX);
  for (size_t i = 0; i < n; i++) {
    if (!names[i] || !names[i][0])
      return px_errorf(err, PX_EINPUT, "triangle: model %zu has no name; accepted: a name each", i);
    for (size_t j = 0; j < i; j++)
      if (!strcmp(names[i], names[j]))
        return px_errorf(err, PX_EINPUT,
                         "triangle: models %zu and %zu are both '%s'; accepted: each name once", j,
                         i, names[i]);
  }
  return PX_OK;
}

int cmp_triangle_verdict(size_t n, const char *const *names, const cmp_pair_outcome *pairs,
                         cmp_triangle *o, px_err *err) {
  int rc = check_names(n, names, err);
  if (rc) return rc;
  memset(o, 0, sizeof *o);
  o->model = o->pair[0] = o->pair[1] = o->near[0] = o->near[1] = -1;
  o->dev = o->near_dev = o->apart_by = NAN;
  text t = {o->sentence, sizeof o->sentence, 0};
  size_t npair = n * (n - 1) / 2, agree = 0;
  for (size_t p = 0; p < npair; p++)
    agree += pairs[p].pass != 0;
  if (agree == npair) {
    o->kind = CMP_TRI_AGREE;
    sentence_all(&t, n, names, pairs, o);
  } else if (agree == 0) {
    o->kind = n == 2 ? CMP_TRI_DIFFER : CMP_TRI_NONE;
    sentence_none(&t, n, names, pairs, o);
  } else if ((o->model = apart_model(n, pairs)) >= 0) {
    o->kind = CMP_TRI_APART;
    sentence_apart(&t, n, names, pairs, o);
  } else if (n == 3) {
    o->kind = CMP_TRI_BETWEEN;
    sentence_between(&t, names, pairs, o);
  } else {
    o->kind = CMP_TRI_MIXED;
    sentence_some(&t, n, names, pairs);
  }
  return PX_OK;
}
