/* Reproducibility: two runs of `pitchx paper --deterministic` write the same tree, file for
 * file and byte for byte: report.json, junit.xml, report.md, report.html and every CSV of both
 * readings. As a check that the comparison can see a difference at all, a run without
 * --deterministic must differ from them (its run times and timestamps).
 *
 * Two runs left to the scheduler mostly meet the same order of events, so two more cases pin
 * down what may vary: the two engine processes held in turn (SIGSTOP) so that each reading is
 * collected first once, which must change no byte; and each reading's folder against `pitchx
 * run` of that reading, which writes it in a process that has drawn nothing before.
 */
#define _POSIX_C_SOURCE 200809L
#include "harness.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <dirent.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

static char T[4096];

/* the files of one reading's folder: report.json, junit.xml, report.md, report.html,
 * terrain.csv and one NAME.csv for each model `pitchx --help` lists */
static int reading_files(void) {
  char names[16][32];
  int n = hx_models(names, 16);
  assert_true(n >= 2);
  return 5 + n;
}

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
    if (strcmp(e->d_name, ".pitchx-manifest") == 0) continue; /* names the command line */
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
  assert_int_equal(na, 4 + 2 * reading_files()); /* 4 combined + each reading's */
  assert_int_equal(d1 + d2, 0);

  run_paper("c", 0);
  snprintf(c, sizeof c, "%s/c", T);
  int nc = 0;
  int d3 = compare_trees(a, c, "", &nc, 0);
  printf("without --deterministic: %d of %d files differ (run times, timestamps)\n", d3, nc);
  assert_true(d3 > 0);
}

/* `pitchx paper --deterministic` with one of its two engine processes (held = 0: the first
 * forked, 1: the second) stopped with SIGSTOP from the moment it appears until pitchx has
 * reaped the other one, so that the other reading is collected, compared and written first.
 * Left to the scheduler the second engine usually ends first; on a loaded machine, now and
 * then, the first does. */
static void run_paper_held(const char *out, int held) {
  static hx_proc p;
  memset(&p, 0, sizeof p);
  hx_args(&p, "paper --deterministic --set run.duration_s=3 --out", T);
  hx_arg(&p, out);
  p.cwd = T;
  p.timeout_s = 120;
  assert_int_equal(hx_start(&p), 0);
  pid_t engine[2] = {0, 0}, kid[8];
  int stopped = 0, released = 0;
  while (!hx_poll(&p)) {
    int n = hx_children(p.pid, kid, 8);
    for (int i = 0; i < 2 && i < n; i++)
      if (!engine[i]) engine[i] = kid[i];
    if (!stopped && engine[held]) stopped = kill(engine[held], SIGSTOP) == 0;
    int other_listed = 0;
    for (int i = 0; i < n; i++)
      other_listed |= kid[i] == engine[1 - held];
    if (stopped && !released && engine[1 - held] && !other_listed)
      released = kill(engine[held], SIGCONT) == 0;
    struct timespec ts = {0, 200000};
    nanosleep(&ts, NULL);
  }
  if (stopped && !released) kill(engine[held], SIGCONT); /* never leave it stopped */
  printf("  %s: engine %d (pid %ld) held until engine %d (pid %ld) was reaped: %s\n", out, held + 1,
         (long)engine[held], 2 - held, (long)engine[1 - held], released ? "done" : "NOT DONE");
  if (p.code != 0) print_error("%s", p.err);
  assert_int_equal(p.code, 0);
  assert_true(stopped && released);
}

static int compare_both_ways(const char *x, const char *y, int *nfiles) {
  char a[4400], b[4400];
  int nb = 0;
  snprintf(a, sizeof a, "%s/%s", T, x);
  snprintf(b, sizeof b, "%s/%s", T, y);
  *nfiles = 0;
  return compare_trees(a, b, "", nfiles, 1) + compare_trees(b, a, "", &nb, 0);
}

/* the order the engine processes end in changes no byte */
static void engine_order(void **state) {
  (void)state;
  printf("paper --deterministic --set run.duration_s=3, each engine held in turn:\n");
  run_paper_held("first-held", 0);
  run_paper_held("second-held", 1);
  int n = 0, d = compare_both_ways("first-held", "second-held", &n);
  printf("%d files, %d differ\n", n, d);
  assert_int_equal(n, 4 + 2 * reading_files());
  assert_int_equal(d, 0);
}

/* a reading's folder of `pitchx paper` is what `pitchx run` of that reading writes: the same
 * function of the same numbers, whichever process writes it and whatever it wrote before */
static void paper_reading_is_run(void **state) {
  (void)state;
  static const char *names[2] = {"paper", "paper-knm"};
  run_paper("pr", 1);
  for (int k = 0; k < 2; k++) {
    static hx_proc p;
    memset(&p, 0, sizeof p);
    hx_args(&p, "run", T);
    hx_arg(&p, names[k]);
    hx_args(&p, "--deterministic --set run.duration_s=3 --out", T);
    char out[64], sub[64];
    snprintf(out, sizeof out, "run-%s", names[k]);
    snprintf(sub, sizeof sub, "pr/%s", names[k]);
    hx_arg(&p, out);
    p.cwd = T;
    p.timeout_s = 120;
    hx_run(&p);
    if (p.code != 0) print_error("%s", p.err);
    assert_int_equal(p.code, 0);
    printf("pitchx run %s against paper's %s/:\n", names[k], names[k]);
    int n = 0, d = compare_both_ways(out, sub, &n);
    printf("%d files, %d differ\n", n, d);
    assert_int_equal(n, reading_files());
    assert_int_equal(d, 0);
  }
}

static int setup(void **state) {
  (void)state;
  snprintf(T, sizeof T, "%s/repro", hx_scratch());
  return mkdir(T, 0777);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(deterministic_paper),
                                     cmocka_unit_test(engine_order),
                                     cmocka_unit_test(paper_reading_is_run)};
  return cmocka_run_group_tests(tests, setup, NULL);
}
