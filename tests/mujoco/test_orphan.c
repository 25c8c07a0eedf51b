/* mujoco_orphan: no MuJoCo process outlives its parent.
 * - The generic engine child of run/ (run_model_start, what pitchx run will use for every
 *   registered model) running the MuJoCo table over 600 s of a sine road: its parent is killed
 *   with SIGKILL, and the child must die of SIGKILL within 2 s (px_signals_fork's
 *   PR_SET_PDEATHSIG), not run on to the end of its 600 s (about 7 s of CPU).
 * - `pitchx simulate --model mujoco` over 600 s, killed with SIGKILL: nothing of it remains.
 * The test is the child subreaper, so an orphan is reparented to it and seen by waitpid. */
#define _GNU_SOURCE
#include "models.h"
#include "run.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static void nap_ms(long ms) {
  struct timespec ts = {ms / 1000, (ms % 1000) * 1000000L};
  nanosleep(&ts, NULL);
}

/* waits up to ms for pid (ours or reparented to us) to end; its status, or -1 */
static int reap_within(pid_t pid, long ms) {
  for (long t = 0; t < ms; t += 10) {
    int status;
    pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return status;
    nap_ms(10);
  }
  return -1;
}

/* no descendant is left: waitpid(-1) has nothing to wait for */
static void no_stray(void) {
  for (int i = 0; i < 100; i++) {
    int status;
    pid_t r = waitpid(-1, &status, WNOHANG);
    if (r < 0 && errno == ECHILD) return;
    if (r == 0) nap_ms(20);
  }
  fail_msg("a process of the run is still there after its parent was killed");
}

static void engine_child_dies_with_parent(void **st) {
  (void)st;
  int fd[2];
  assert_int_equal(pipe(fd), 0);
  pid_t parent = fork();
  assert_true(parent >= 0);
  if (parent == 0) {
    close(fd[0]);
    cfg_config c;
    px_err e = {0};
    const char *sets[] = {"run.duration_s=600", "terrain.profile=sine"};
    if (cfg_load("paper-knm", sets, 2, &c, &e)) _exit(10);
    terrain tr;
    if (terrain_build(&c.terrain, c.run.duration_s, &tr, &e)) _exit(11);
    run_child ch;
    if (run_model_start(&model_mujoco_ops, &c, &tr, &ch, &e)) {
      fprintf(stderr, "%s\n", e.msg);
      _exit(12);
    }
    if (write(fd[1], &ch.pid, sizeof ch.pid) != (ssize_t)sizeof ch.pid) _exit(13);
    for (;;)
      pause();
  }
  close(fd[1]);
  pid_t child = -1;
  assert_int_equal(read(fd[0], &child, sizeof child), (ssize_t)sizeof child);
  close(fd[0]);
  assert_true(child > 0);
  nap_ms(300); /* the engine is settling or running */
  assert_int_equal(kill(child, 0), 0);
  assert_int_equal(kill(parent, SIGKILL), 0);
  int ps = reap_within(parent, 2000);
  assert_true(ps != -1 && WIFSIGNALED(ps) && WTERMSIG(ps) == SIGKILL);
  int cs = reap_within(child, 2000); /* reparented to us when it outlived its parent */
  printf("  parent %d killed; the MuJoCo child %d: %s\n", (int)parent, (int)child,
         cs == -1          ? "still running"
         : WIFSIGNALED(cs) ? strsignal(WTERMSIG(cs))
                           : "exited");
  if (cs == -1) kill(child, SIGKILL);
  assert_true(cs != -1 && WIFSIGNALED(cs) && WTERMSIG(cs) == SIGKILL);
  no_stray();
}

static void simulate_leaves_nothing(void **st) {
  (void)st;
  pid_t p = fork();
  assert_true(p >= 0);
  if (p == 0) {
    int null = open("/dev/null", O_WRONLY);
    if (null >= 0) {
      dup2(null, 1);
      dup2(null, 2);
    }
    execl(PITCHX_BINARY_DIR "/pitchx", "pitchx", "simulate", "paper-knm", "--model", "mujoco",
          "--set", "run.duration_s=600", "--set", "terrain.profile=sine", "--allow-long",
          (char *)NULL);
    _exit(127);
  }
  nap_ms(500);
  assert_int_equal(kill(p, SIGKILL), 0);
  int s = reap_within(p, 2000);
  assert_true(s != -1 && WIFSIGNALED(s) && WTERMSIG(s) == SIGKILL); /* it was still running */
  no_stray();
}

int main(void) {
  if (prctl(PR_SET_CHILD_SUBREAPER, 1) != 0) return 1;
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(engine_child_dies_with_parent),
      cmocka_unit_test(simulate_leaves_nothing),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
