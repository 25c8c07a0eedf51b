/* Reproducibility: two runs of `pitchx paper --deterministic` write the same tree, file for
 * file and byte for byte: report.json, junit.xml, report.md, report.html (its plot ids are
 * numbered in the order the plots are drawn, so they repeat too) and every CSV of both
 * readings. As a check that the comparison can see a difference at all, a run without
 * --deterministic must differ from them (its run times and timestamps).
 */
#include "harness.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static char T[4096];

static void run_paper(const char *out, int det) {
  static hx_proc p;
  memset(&p, 0, sizeof p);
  hx_args(&p, "paper --set run.duration_s=3 --out", T);
  hx_arg(&p, out);
  if (det) hx_arg(&p, "--deterministic");
  p.cwd = T;
  p.timeout_s = 120;
  hx_run(&p);
  if (p.code != 0) print_error("%s", p.err);
  assert_int_equal(p.code, 0);
}

/* compares the files of a/rel and b/rel recursively; returns the number that differ and
 * counts the files seen */
static int compare_trees(const char *a, const char *b, const char *rel, int *nfiles, int verbose) {
  char pa[4400], pb[4400];
  snprintf(pa, sizeof pa, "%s/%s", a, rel);
  snprintf(pb, sizeof pb, "%s/%s", b, rel);
  DIR *d = opendir(pa);
  assert_non_null(d);
  int ndiff = 0;
  struct dirent *e;
  while ((e = readdir(d))) {
    if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
    char r[4400], fa[4400], fb[4400];
    snprintf(r, sizeof r, "%s%s%s", rel, rel[0] ? "/" : "", e->d_name);
    snprintf(fa, sizeof fa, "%s/%s", a, r);
    snprintf(fb, sizeof fb, "%s/%s", b, r);
    struct stat sa, sb;
    assert_int_equal(lstat(fa, &sa), 0);
    if (lstat(fb, &sb) != 0) {
      if (verbose) printf("  %s: only in the first tree\n", r);
      ndiff++;
      continue;
    }
    if (S_ISDIR(sa.st_mode)) {
      ndiff += compare_trees(a, b, r, nfiles, verbose);
      continue;
    }
    size_t la, lb;
    char *ca = hx_slurp(fa, &la), *cb = hx_slurp(fb, &lb);
    assert_non_null(ca);
    assert_non_null(cb);
    (*nfiles)++;
    int same = la == lb && memcmp(ca, cb, la) == 0;
    if (verbose) printf("  %-24s %8zu bytes  %s\n", r, la, same ? "identical" : "DIFFERS");
    ndiff += !same;
    free(ca);
    free(cb);
  }
  closedir(d);
  return ndiff;
}

static void deterministic_paper(void **state) {
  (void)state;
  run_paper("a", 1);
  run_paper("b", 1);
  char a[4400], b[4400], c[4400];
  snprintf(a, sizeof a, "%s/a", T);
  snprintf(b, sizeof b, "%s/b", T);
  int na = 0, nb = 0;
  printf("paper --deterministic --set run.duration_s=3, twice:\n");
  int d1 = compare_trees(a, b, "", &na, 1);
  int d2 = compare_trees(b, a, "", &nb, 0); /* nothing only in b */
  printf("%d files, %d differ\n", na, d1 + d2);
  assert_int_equal(na, 18); /* 4 combined + 7 per reading */
  assert_int_equal(d1 + d2, 0);

  run_paper("c", 0);
  snprintf(c, sizeof c, "%s/c", T);
  int nc = 0;
  int d3 = compare_trees(a, c, "", &nc, 0);
  printf("without --deterministic: %d of %d files differ (run times, timestamps)\n", d3, nc);
  assert_true(d3 > 0);
}

static int setup(void **state) {
  (void)state;
  snprintf(T, sizeof T, "%s/repro", hx_scratch());
  return mkdir(T, 0777);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(deterministic_paper)};
  return cmocka_run_group_tests(tests, setup, NULL);
}
