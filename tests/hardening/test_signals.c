/* Interrupts: `pitchx paper`, `pitchx run` and `pitchx simulate --out` stopped by SIGINT (or
 * SIGTERM) exit 128 + the signal and leave no DIR, no DIR.tmp.PID or DIR.old.PID sibling, no
 * FILE.tmp.PID, and no engine process behind (the test is the child subreaper, so an orphaned
 * ODE child would be reparented to it and seen); an output directory that existed before is
 * left exactly as it was (names, sizes, mtimes), unless the signal came after its replacement
 * was complete.
 *
 * The random delay is drawn from PITCHX_HARDENING_SEED when it is set, else from the clock; it
 * is printed, so a failure can be replayed.
 */
#define _GNU_SOURCE
#include "harness.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static char T[4096];
static unsigned long seed;

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void nap_ms(double ms) {
  struct timespec ts = {(time_t)(ms / 1000),
                        (long)(1e6 * (ms - 1000 * (double)(time_t)(ms / 1000)))};
  nanosleep(&ts, NULL);
}

/* waits up to delay_s, or less when the child ends; returns 1 when it is still running */
static int run_for(hx_proc *p, double delay_s) {
  double t0 = now();
  while (now() - t0 < delay_s) {
    if (hx_poll(p)) return 0;
    nap_ms(1);
  }
  return 1;
}

/* no child of ours is left: the ODE engine process was killed and reaped. A stray is named
 * (pid, command, how it ended) before it is reaped, so a rare failure says what it was. */
static void no_stray_process(void) {
  siginfo_t si;
  memset(&si, 0, sizeof si);
  int r = waitid(P_ALL, 0, &si, WEXITED | WNOHANG | WNOWAIT);
  int none = r < 0 && errno == ECHILD;
  if (!none) {
    char path[64], comm[64] = "?";
    snprintf(path, sizeof path, "/proc/%d/comm", (int)si.si_pid);
    FILE *f = si.si_pid ? fopen(path, "r") : NULL;
    if (f) {
      if (!fgets(comm, sizeof comm, f)) comm[0] = '\0';
      comm[strcspn(comm, "\n")] = '\0';
      fclose(f);
    }
    if (si.si_pid == 0)
      print_error("a child process is still running after pitchx ended\n");
    else
      print_error("a stray child: pid %d (%s) %s %d\n", (int)si.si_pid, comm,
                  si.si_code == CLD_EXITED ? "exited with" : "killed by signal", si.si_status);
    if (si.si_pid) waitpid(si.si_pid, NULL, 0);
  }
  assert_true(none);
}

static void no_leftovers(void) {
  char buf[8192];
  int n = hx_leftovers(T, buf, sizeof buf);
  if (n) print_error("leftovers:\n%s", buf);
  assert_int_equal(n, 0);
}

static void expect_signal_exit(const hx_proc *p, int sig) {
  if (!p->exited || p->code != 128 + sig)
    print_error("exit %d signalled %d, stderr: %s\n", p->code, p->sig, p->err);
  assert_false(p->timed_out);
  assert_true(p->exited);
  assert_int_equal(p->code, 128 + sig);
  char last[4096];
  hx_error_lines(p, last, sizeof last);
  assert_non_null(strstr(last, sig == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)"));
}

static void path_in_T(char *buf, size_t n, const char *name) {
  snprintf(buf, n, "%s/%s", T, name);
}

/* an earlier run's output directory with one file in it */
static void make_existing(const char *name) {
  char p[4400];
  path_in_T(p, sizeof p, name);
  hx_remove_tree(p);
  assert_int_equal(mkdir(p, 0777), 0);
  char f[4500];
  snprintf(f, sizeof f, "%s/marker.txt", p);
  assert_int_equal(hx_write_str(f, "an earlier run\n"), 0);
  snprintf(f, sizeof f, "%s/.pitchx-manifest", p); /* pitchx's own, so it may be replaced */
  assert_int_equal(hx_write_str(f, "command: pitchx paper\nentry: marker.txt\n"), 0);
}

/* Starts pitchx and returns once it has installed its handlers. Every delay below counts from
 * there: a signal that comes before pitchx's main has run (on a loaded machine, exec and the
 * loading of some 30 shared libraries can take longer than the delays) meets the default
 * action, which no program can change, and tests nothing of pitchx. */
static void start(hx_proc *p, const char *args) {
  memset(p, 0, sizeof *p);
  hx_args(p, args, T);
  p->cwd = T;
  p->timeout_s = 120;
  assert_int_equal(hx_start(p), 0);
  if (!hx_wait_handlers(p)) print_error("pitchx ended before it set its handlers: %s\n", p->err);
  assert_false(p->exited || p->signaled);
}

/* waits until pitchx has forked its first child (the ODE engine: the models have begun);
 * 1, or 0 when it ended first */
static int wait_models(hx_proc *p) {
  pid_t kid[4];
  while (!hx_poll(p)) {
    if (hx_children(p->pid, kid, 4) > 0) return 1;
    nap_ms(0.2);
  }
  return 0;
}

/* ---------------------------------------------------------------- cases */

/* sig `after_s` after the engine process started (the models running) of a command writing
 * --out new: the signal's exit status, no `new`, no temporaries, no process left */
static void interrupt_in_models(const char *args, double after_s, int sig, const char *label) {
  static hx_proc p;
  start(&p, args);
  assert_true(wait_models(&p));
  assert_true(run_for(&p, after_s));
  kill(p.pid, sig);
  hx_wait(&p);
  printf("%s %.1f s into the models: exit %d after %.2f s\n", label, after_s, p.code, p.wall_s);
  expect_signal_exit(&p, sig);
  char d[4400];
  path_in_T(d, sizeof d, "new");
  assert_false(hx_exists(d));
  no_leftovers();
  no_stray_process();
}

/* SIGINT 0.5 s after `pitchx paper --out new` started its first engine process */
static void paper_early(void **state) {
  (void)state;
  interrupt_in_models("paper --out new", 0.5, SIGINT, "paper, SIGINT");
}

/* SIGINT as soon as the temporary tree exists, with an earlier output in place */
static void paper_while_writing(void **state) {
  (void)state;
  static hx_proc p;
  make_existing("old");
  char d[4400], tmp[4500];
  path_in_T(d, sizeof d, "old");
  char *before = hx_snapshot(d);
  start(&p, "paper --set run.duration_s=10 --out old");
  int seen = 0;
  while (!hx_poll(&p)) {
    if (hx_find_tmp(T, p.pid, tmp, sizeof tmp)) {
      seen = 1;
      kill(p.pid, SIGINT);
      hx_wait(&p);
      break;
    }
    nap_ms(0.5);
  }
  printf("paper, SIGINT once %s existed: seen %d, exit %d after %.2f s\n", tmp, seen, p.code,
         p.wall_s);
  assert_true(seen);
  expect_signal_exit(&p, SIGINT);
  char *after = hx_snapshot(d);
  assert_int_equal(hx_snapshot_diff(before, after), 0);
  free(before);
  free(after);
  no_leftovers();
  no_stray_process();
}

static int complete_paper_dir(const char *d) {
  static const char *top[] = {"report.json", "junit.xml", "report.md", "report.html"};
  static const char *per[] = {"analytic.csv", "ode.csv",   "terrain.csv", "report.json",
                              "junit.xml",    "report.md", "report.html"};
  static const char *sub[] = {"paper", "paper-knm"};
  char p[4600];
  for (int i = 0; i < 4; i++) {
    snprintf(p, sizeof p, "%s/%s", d, top[i]);
    if (!hx_exists(p)) return 0;
  }
  for (int s = 0; s < 2; s++)
    for (int i = 0; i < 7; i++) {
      snprintf(p, sizeof p, "%s/%s/%s", d, sub[s], per[i]);
      if (!hx_exists(p)) return 0;
    }
  snprintf(p, sizeof p, "%s/marker.txt", d);
  return !hx_exists(p);
}

/* SIGINT at a random point of the whole run (from the handlers' installation on), with an
 * earlier output in place */
static void paper_random(void **state) {
  (void)state;
  static hx_proc p;
  make_existing("old2");
  char d[4400];
  path_in_T(d, sizeof d, "old2");
  char *before = hx_snapshot(d);
  srand((unsigned)seed);
  double delay = 0.3 + 2.2 * rand() / (double)RAND_MAX;
  start(&p, "paper --set run.duration_s=10 --out old2");
  int running = run_for(&p, delay);
  if (running) {
    kill(p.pid, SIGINT);
    hx_wait(&p);
  }
  char *after = hx_snapshot(d);
  int same = hx_snapshot_diff(before, after) == 0, complete = complete_paper_dir(d);
  printf("paper, SIGINT at %.3f s (seed %lu): %s, exit %d after %.2f s; old2 %s\n", delay, seed,
         running ? "sent" : "not sent (already done)", p.code, p.wall_s,
         same       ? "unchanged"
         : complete ? "replaced by a complete new report"
                    : "DAMAGED");
  assert_false(p.timed_out);
  if (running && p.code != 0) {
    expect_signal_exit(&p, SIGINT);
    /* before the commit: the old directory; after it (the signal is held across the renames
     * and delivered once the new directory is in place): the complete new one */
    assert_true(same || complete);
  } else {
    assert_int_equal(p.code, 0);
    assert_true(complete);
  }
  free(before);
  free(after);
  no_leftovers();
  no_stray_process();
}

/* returns 1 when dir holds a temporary file (.pxt-PID-XXXXXX) */
static int has_tmp_file(const char *dir) {
  DIR *d = opendir(dir);
  if (!d) return 0;
  struct dirent *e;
  int found = 0;
  while (!found && (e = readdir(d)))
    found = strncmp(e->d_name, ".pxt-", 5) == 0;
  closedir(d);
  return found;
}

/* SIGINT while `pitchx run` has a half-written file inside its temporary tree */
static void run_mid_file(void **state) {
  (void)state;
  static hx_proc p;
  start(&p, "run paper-knm --set run.duration_s=3 --out sub/new");
  char d[4400], tmp[4500];
  path_in_T(d, sizeof d, "sub/new");
  int seen = 0;
  while (!hx_poll(&p)) {
    if (hx_find_tmp(T, p.pid, tmp, sizeof tmp) && has_tmp_file(tmp)) {
      seen = 1;
      kill(p.pid, SIGINT);
      hx_wait(&p);
      break;
    }
    nap_ms(0.2);
  }
  printf("run, SIGINT while a file in %s was being written: seen %d, exit %d after %.2f s\n", tmp,
         seen, p.code, p.wall_s);
  assert_true(seen);
  expect_signal_exit(&p, SIGINT);
  assert_false(hx_exists(d));
  no_leftovers();
  no_stray_process();
  /* the parent folder sub/ is made only when the output is complete: it does not exist */
  char s[4400];
  path_in_T(s, sizeof s, "sub");
  assert_false(hx_exists(s));
}

/* SIGTERM 0.3 s into the models of `pitchx run`: exit 143 */
static void run_sigterm(void **state) {
  (void)state;
  interrupt_in_models("run paper-knm --out new", 0.3, SIGTERM, "run, SIGTERM");
}

/* SIGINT while `pitchx simulate --out FILE` streams rows into FILE.tmp.PID */
static void simulate_streaming(void **state) {
  (void)state;
  static hx_proc p;
  start(&p, "simulate paper-knm --out trace.csv");
  char f[4400], tmp[4500];
  path_in_T(f, sizeof f, "trace.csv");
  int seen = 0;
  while (!hx_poll(&p)) {
    struct stat st;
    if (hx_find_tmp(T, p.pid, tmp, sizeof tmp) && stat(tmp, &st) == 0 && st.st_size > 0) {
      seen = 1;
      kill(p.pid, SIGINT);
      hx_wait(&p);
      break;
    }
    nap_ms(0.5);
  }
  printf("simulate, SIGINT while %s was growing: seen %d, exit %d after %.2f s\n", tmp, seen,
         p.code, p.wall_s);
  assert_true(seen);
  expect_signal_exit(&p, SIGINT);
  assert_false(hx_exists(f));
  no_leftovers();
}

static int setup(void **state) {
  (void)state;
  snprintf(T, sizeof T, "%s/sig", hx_scratch());
  if (mkdir(T, 0777) != 0) return -1;
  const char *s = getenv("PITCHX_HARDENING_SEED");
  seed = s && s[0] ? strtoul(s, NULL, 10) : (unsigned long)time(NULL) ^ (unsigned long)getpid();
  /* orphans of pitchx are reparented to us, so no_stray_process sees them */
  if (prctl(PR_SET_CHILD_SUBREAPER, 1) != 0) return -1;
  return 0;
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(paper_early),  cmocka_unit_test(paper_while_writing),
      cmocka_unit_test(paper_random), cmocka_unit_test(run_mid_file),
      cmocka_unit_test(run_sigterm),  cmocka_unit_test(simulate_streaming),
  };
  return cmocka_run_group_tests(tests, setup, NULL);
}
