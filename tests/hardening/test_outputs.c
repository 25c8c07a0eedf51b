/* tests/hardening: the output contract (issue 11, "Data loss"), the output checks before any
 * work, the engine process that dies with pitchx, FIFOs, and the messages of the second round.
 *
 * Every refusal is checked for its exit status, one error line holding the expected words, and
 * a scratch tree left as it was (names, types, sizes, mtimes). The refusals "before any work"
 * run a 3000 s simulation: had the models run first, the row would meet its 60 s timeout. */
#include "harness.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static char T[4096];

/* long enough that running the models first would meet the timeout; --allow-long so that the
 * cost guard (whose memory estimate grows with the registered models: 3000 s of three is above
 * its 2 GB) does not refuse it first */
#define LONG "--set run.duration_s=3000 --allow-long"
#define SHORT "--set run.duration_s=1"
/* dWorldQuickStep over-relaxed: the engine runs away (exit 3) within 0.11 s (a step too large
 * for the tyre is refused before work now, exit 2) */
#define RUNAWAY                                                                                    \
  "--set run.duration_s=4 --set mbd.stepper=quick --set mbd.quick_iterations=50 "                  \
  "--set mbd.quick_sor=1.9 --set mbd.step_s=1e-4"

static void nap_ms(double ms) {
  struct timespec ts = {(time_t)(ms / 1000), (long)(ms * 1e6) % 1000000000L};
  nanosleep(&ts, NULL);
}

static void path_in_T(char *buf, size_t n, const char *rel) {
  snprintf(buf, n, "%s/%s", T, rel);
}

static void put(const char *rel, const char *text) {
  char p[4400];
  path_in_T(p, sizeof p, rel);
  assert_int_equal(hx_write_str(p, text), 0);
}

static void dir_in_T(const char *rel) {
  char p[4400];
  path_in_T(p, sizeof p, rel);
  assert_int_equal(mkdir(p, 0777), 0);
}

/* runs args in T; returns the last error line in last */
static int run_in_T(hx_proc *p, const char *args, char *last, size_t n) {
  memset(p, 0, sizeof *p);
  hx_args(p, args, T);
  p->cwd = T;
  p->timeout_s = 60;
  hx_run(p);
  hx_error_lines(p, last, n);
  printf("  %-70.70s exit %d: %s\n", args, p->code, last);
  return p->code;
}

/* exit 2, one error line with every word, nothing changed in T */
static void refused(const char *args, const char *w1, const char *w2) {
  static hx_proc p;
  char last[8192];
  char *before = hx_snapshot(T);
  run_in_T(&p, args, last, sizeof last);
  char *after = hx_snapshot(T);
  assert_false(p.timed_out);
  assert_int_equal(p.code, 2);
  assert_int_equal(hx_error_lines(&p, last, sizeof last), 1);
  if (w1) assert_non_null(strstr(last, w1));
  if (w2) assert_non_null(strstr(last, w2));
  assert_int_equal(hx_snapshot_diff(before, after), 0);
  free(before);
  free(after);
}

#define STATION                                                                                    \
  "[station]\nsprung_mass_kg = 2000\nunsprung_mass_kg = 250\ntire_stiffness_N_per_m = 8000e3\n"    \
  "torsion_stiffness_Nm_per_rad = 10.05e3\ntorsion_damping_Nms_per_rad = 1000\n"                   \
  "hinge_to_station_m = 3\narm_length_m = 0.35\nrebound_angle_deg = 42\npivot_drop_m = 0.25\n"

/* ---------------------------------------------------------------- data loss */

static void foreign_folders_refused(void **state) {
  (void)state;
  dir_in_T("victim");
  dir_in_T("victim/src");
  put("victim/thesis.tex", "x\n");
  refused("run paper-knm " LONG " --out victim", "'victim'", "choose another --out");
  char args[4400];
  snprintf(args, sizeof args, "run paper-knm " LONG " --out %s", T); /* --out "$PWD" */
  refused(args, T, "holds no .pitchx-manifest");
  refused("compare victim/thesis.tex victim/thesis.tex --out victim", "contains the input",
          "victim/thesis.tex");
}

static void inputs_never_outputs(void **state) {
  (void)state;
  dir_in_T("proj");
  put("proj/station.ini", STATION "[terrain]\nprofile = csv\nfile = road.csv\n[run]\n"
                                  "duration_s = 1\n");
  put("proj/road.csv", "x_m,z_m\n0,0\n100,0.01\n");
  refused("run proj/station.ini --out proj", "contains the input", "proj/station.ini");
  refused("run proj/station.ini --out proj/road.csv/x", "not a folder", NULL);
  put("self.ini", STATION "[run]\nduration_s = 3000\n");
  refused("simulate ./self.ini --model analytic --out self.ini", "is the input", "self.ini");
  put("self.csv", "x_m,z_m\n0,0\n100,0.01\n");
  refused("terrain paper-knm --set terrain.profile=csv --set terrain.file=self.csv --set "
          "run.duration_s=1 --out self.csv",
          "is the input", "self.csv");
  dir_in_T("inputs");
  put("inputs/a.csv", "t_s,a\n0,0\n1,1\n2,0\n3,1\n4,0\n");
  refused("compare inputs/a.csv inputs/a.csv --out inputs", "contains the input", "inputs/a.csv");
}

/* run twice, a user file added, a failure that keeps the output, a stale .error removed */
static void manifest_and_failure(void **state) {
  (void)state;
  static hx_proc p;
  char last[8192], path[4400];
  assert_int_equal(run_in_T(&p, "run paper-knm " SHORT " --out keep", last, sizeof last), 0);
  path_in_T(path, sizeof path, "keep/.pitchx-manifest");
  char *m = hx_slurp(path, NULL);
  assert_non_null(m);
  assert_non_null(strstr(m, "command: pitchx run paper-knm --set run.duration_s=1 --out keep\n"));
  assert_non_null(strstr(m, "\nentry: report.json\n"));
  assert_non_null(strstr(m, "\nentry: analytic.csv\n"));
  free(m);
  /* pitchx's own folder is replaced */
  assert_int_equal(run_in_T(&p, "run paper-knm " SHORT " --out keep", last, sizeof last), 0);
  /* a failure keeps it, and reports beside it, the cause first */
  path_in_T(path, sizeof path, "keep");
  char *before = hx_snapshot(path);
  assert_int_equal(run_in_T(&p, "run paper-knm " RUNAWAY " --out keep", last, sizeof last), 3);
  char *after = hx_snapshot(path);
  assert_int_equal(hx_snapshot_diff(before, after), 0);
  free(before);
  free(after);
  assert_int_equal(hx_error_lines(&p, last, sizeof last), 1);
  char *cause = strstr(last, "reduce step_s"), *where = strstr(last, "reported in keep.error/");
  assert_non_null(cause);
  assert_non_null(where);
  assert_true(cause < where);
  path_in_T(path, sizeof path, "keep.error/report.json");
  assert_true(hx_exists(path));
  /* complete again: the stale failure report goes */
  assert_int_equal(run_in_T(&p, "run paper-knm " SHORT " --out keep", last, sizeof last), 0);
  path_in_T(path, sizeof path, "keep.error");
  assert_false(hx_exists(path));
  /* a file the user put in it: refused, named */
  put("keep/notes.txt", "mine\n");
  refused("run paper-knm " LONG " --out keep", "'notes.txt'", "which pitchx did not write");
}

/* the default folders of run, study and compare are apart */
static void default_paths_apart(void **state) {
  (void)state;
  static hx_proc p;
  char last[8192], path[4400];
  dir_in_T("out");
  dir_in_T("out/study");
  dir_in_T("out/study/paper-knm");
  put("out/study/paper-knm/study.csv", "a study\n");
  put("out/study/paper-knm/.pitchx-manifest", "command: pitchx study\nentry: study.csv\n");
  path_in_T(path, sizeof path, "out/study");
  char *before = hx_snapshot(path);
  assert_int_equal(run_in_T(&p, "run paper-knm " SHORT, last, sizeof last), 0);
  char *after = hx_snapshot(path);
  assert_int_equal(hx_snapshot_diff(before, after), 0);
  free(before);
  free(after);
  path_in_T(path, sizeof path, "out/run/paper-knm/report.json");
  assert_true(hx_exists(path));
  assert_non_null(strstr(last, "reports in out/run/paper-knm/"));
  memset(&p, 0, sizeof p);
  hx_args(&p, "study --help", T);
  hx_run(&p);
  assert_non_null(strstr(p.out, "out/study/<config name>"));
}

static pid_t dead_pid(void) {
  pid_t c = fork();
  if (c == 0) _exit(0);
  waitpid(c, NULL, 0);
  return c;
}

static void stale_removed_long_names(void **state) {
  (void)state;
  static hx_proc p;
  char last[8192], rel[600], args[1200];
  long dead = (long)dead_pid();
  snprintf(rel, sizeof rel, "stale.tmp.%ld", dead);
  dir_in_T(rel);
  snprintf(rel, sizeof rel, "stale.old.%ld/x", dead);
  rel[strlen(rel) - 2] = '\0';
  dir_in_T(rel);
  strcat(rel, "/big.csv");
  put(rel, "16 MB once\n");
  snprintf(rel, sizeof rel, ".pxt-%ld-abcdef", dead);
  dir_in_T(rel);
  snprintf(rel, sizeof rel, ".pxt-%ld-live00", (long)getpid()); /* this process is alive */
  dir_in_T(rel);
  assert_int_equal(run_in_T(&p, "run paper-knm " SHORT " --out stale", last, sizeof last), 0);
  char buf[8192];
  int n = hx_leftovers(T, buf, sizeof buf);
  printf("  left: %s", buf);
  assert_int_equal(n, 1); /* the live one only */
  assert_non_null(strstr(buf, "live00"));
  char path[4400];
  path_in_T(path, sizeof path, rel);
  rmdir(path);
  /* a legal 250-byte name, as a folder and as a file */
  char name[260];
  memset(name, 'n', 250);
  name[250] = '\0';
  snprintf(args, sizeof args, "run paper-knm " SHORT " --out %s", name);
  assert_int_equal(run_in_T(&p, args, last, sizeof last), 0);
  name[0] = 'f';
  snprintf(args, sizeof args, "simulate paper-knm " SHORT " --out %s", name);
  assert_int_equal(run_in_T(&p, args, last, sizeof last), 0);
  path_in_T(path, sizeof path, name);
  assert_true(hx_exists(path));
}

/* ---------------------------------------------------------------- before any work */

static void output_problems_first(void **state) {
  (void)state;
  put("afile", "x\n");
  dir_in_T("adir");
  refused("run paper-knm " LONG " --out afile", "'afile' is a file", "accepted:");
  refused("run paper-knm " LONG " --out o/.", "'o/.'", "accepted:");
  refused("simulate paper-knm " LONG " --out adir", "'adir' is a folder", "accepted: a file");
  refused("run paper-knm " LONG " --out new/../x", "'.' or '..'", NULL);
  dir_in_T("ro");
  char ro[4400];
  path_in_T(ro, sizeof ro, "ro");
  if (mount("tmpfs", ro, "tmpfs", MS_RDONLY, NULL) == 0) {
    refused("run paper-knm " LONG " --out ro/x", "read-only file system", "accepted:");
    umount(ro);
  } else {
    printf("  cannot mount a read-only tmpfs here (%s): that case skipped\n", strerror(errno));
  }
  rmdir(ro);
  /* the parents of --out a/b/c are made only with the finished output */
  static hx_proc p;
  memset(&p, 0, sizeof p);
  hx_args(&p, "run paper-knm " SHORT " --out a/b/c", T);
  p.cwd = T;
  p.fsize_limit = 65536;
  hx_run(&p);
  assert_int_equal(p.code, 3);
  char a[4400];
  path_in_T(a, sizeof a, "a");
  assert_false(hx_exists(a));
}

/* ---------------------------------------------------------------- no orphans, no hangs */

/* the engine process of `pitchx run` (its first child), 0 when pitchx ended first */
static pid_t engine_of(hx_proc *p) {
  pid_t kids[8];
  for (int i = 0; i < 20000; i++) {
    if (hx_children(p->pid, kids, 8) > 0) return kids[0];
    if (hx_poll(p)) return 0;
    nap_ms(1);
  }
  return 0;
}

/* 1 when pid has ended (gone, or a zombie waiting for this subreaper) */
static int ended(pid_t pid) {
  char path[64], st[512];
  snprintf(path, sizeof path, "/proc/%ld/stat", (long)pid);
  FILE *f = fopen(path, "r");
  if (!f) return 1;
  size_t n = fread(st, 1, sizeof st - 1, f);
  fclose(f);
  st[n] = '\0';
  const char *rp = strrchr(st, ')');
  return rp && rp[1] == ' ' && rp[2] == 'Z';
}

static void engine_dies_with_pitchx(void **state) {
  (void)state;
  static hx_proc p;
  memset(&p, 0, sizeof p);
  hx_args(&p, "run paper-knm " LONG " --set terrain.profile=flat --out orphan", T);
  p.cwd = T;
  hx_start(&p);
  pid_t eng = engine_of(&p);
  assert_true(eng > 0);
  kill(p.pid, SIGKILL);
  hx_wait(&p);
  int gone = 0;
  for (int i = 0; i < 1000 && !gone; i++) { /* within a second */
    gone = ended(eng);
    if (!gone) nap_ms(1);
  }
  printf("  engine %ld after kill -9 of pitchx %ld: %s\n", (long)eng, (long)p.pid,
         gone ? "gone" : "still running");
  if (!gone) kill(eng, SIGKILL);
  waitpid(eng, NULL, 0); /* reaped here, as the subreaper */
  assert_true(gone);
}

/* SIGKILL (as the OOM killer sends) or SIGXCPU (ulimit -t) of the engine: the right hint */
static void engine_signal_hint(int sig, const char *want) {
  static hx_proc p;
  memset(&p, 0, sizeof p);
  hx_args(&p, "run paper-knm --set run.duration_s=60 --set terrain.profile=flat --out sig", T);
  p.cwd = T;
  hx_start(&p);
  pid_t eng = engine_of(&p);
  assert_true(eng > 0);
  nap_ms(100);
  kill(eng, sig);
  hx_wait(&p);
  char last[8192];
  hx_error_lines(&p, last, sizeof last);
  printf("  engine killed by %d: exit %d: %s\n", sig, p.code, last);
  assert_int_equal(p.code, 3);
  assert_non_null(strstr(last, want));
  assert_null(strstr(last, "reduce step_s"));
}

static void engine_signals(void **state) {
  (void)state;
  engine_signal_hint(SIGKILL, "out-of-memory");
  engine_signal_hint(SIGXCPU, "CPU-time limit");
}

static void fifos_refused(void **state) {
  (void)state;
  char f[4400];
  path_in_T(f, sizeof f, "pipe.ini");
  assert_int_equal(mkfifo(f, 0666), 0);
  path_in_T(f, sizeof f, "pipe.csv");
  assert_int_equal(mkfifo(f, 0666), 0);
  put("ok.csv", "t_s,a\n0,0\n1,1\n2,0\n3,1\n4,0\n");
  refused("run ./pipe.ini", "pipe.ini", "not a regular file");
  refused("compare ok.csv pipe.csv --out cmp", "pipe.csv", "not a regular file");
  refused("compare pipe.csv ok.csv --out cmp", "pipe.csv", "not a regular file");
}

/* ---------------------------------------------------------------- messages */

static void messages(void **state) {
  (void)state;
  static hx_proc p;
  char last[8192];
  /* ODE's own text never reaches stderr raw: an arm inertia the engine cannot take is
     refused when the config is read (its lower bound, docs/hardening.md) */
  run_in_T(&p, "run paper-knm " SHORT " --set mbd.arm_inertia_kgm2=1e-300 --out ai", last,
           sizeof last);
  assert_int_equal(p.code, 2);
  assert_null(strstr(p.err, "ODE INTERNAL ERROR"));
  assert_int_equal(hx_error_lines(&p, last, sizeof last), 1);
  assert_non_null(strstr(last, "accepted: a finite number in [1e-09, 100]"));
  /* control bytes of a file name are shown escaped */
  memset(&p, 0, sizeof p);
  p.cwd = T;
  hx_arg(&p, "equilibrium");
  hx_arg(&p, "nope\xff\x1b[31m.ini");
  hx_run(&p);
  assert_int_equal(p.code, 2);
  assert_non_null(strstr(p.err, "nope\\xff\\x1b[31m.ini"));
  assert_null(strchr(p.err, 0x1b));
  assert_null(strchr(p.err, '\xff'));
  /* a long path keeps its reason and what is accepted */
  char args[8192], dir[300];
  memset(dir, 'd', 200);
  dir[200] = '\0';
  size_t u = (size_t)snprintf(args, sizeof args, "run ");
  for (int i = 0; i < 14; i++)
    u += (size_t)snprintf(args + u, sizeof args - u, "%s/", dir);
  snprintf(args + u, sizeof args - u, "missing.ini");
  run_in_T(&p, args, last, sizeof last);
  assert_int_equal(p.code, 2);
  assert_non_null(strstr(last, "missing.ini: cannot open: No such file or directory"));
  assert_non_null(strstr(last, "accepted: a readable INI file"));
  refused("run paper-knm --set mbd.quick_iterations=2000000000", "[1, 1e+09]", "--set #1");
  refused("run paper-knm --set mbd.step=fixed --set run.output_hz=1e6", "--set #2: [run] output_hz",
          "accepted:");
  refused("run paper-knm --set run.duration_s=1e-9", "--set #1: [run] duration_s", "accepted:");
  refused("simulate paper-knm --model ode --model analytic", "'--model' given twice", NULL);
  /* 100 rows: a compared window holds at least 64 samples of each trace */
  static char tr[4096] = "t_s,a\n";
  for (int i = 0; i < 100; i++)
    snprintf(tr + strlen(tr), sizeof tr - strlen(tr), "%d,%d\n", i, i % 2);
  put("tr.csv", tr);
  refused("compare tr.csv tr.csv --from -1 --out c1", "--from: read '-1'", "accepted:");
  refused("compare tr.csv tr.csv --segment 1e9 --out c2", "--segment: read '1e9'",
          "of at most the compared window");
  refused("--version extra", "'extra'", "accepted: pitchx --version");
}

/* SIGINT ignored at the start (`cmd &` in a script) stays ignored; SIGTERM still works */
static void sigint_ignored_at_start(void **state) {
  (void)state;
  static hx_proc p;
  memset(&p, 0, sizeof p);
  hx_args(&p, "run paper-knm " SHORT " --out bg", T);
  p.cwd = T;
  p.ignore_sigint = 1;
  hx_start(&p);
  pid_t eng = engine_of(&p);
  if (eng > 0) kill(p.pid, SIGINT);
  hx_wait(&p);
  printf("  SIGINT ignored at start: exit %d\n", p.code);
  assert_true(p.exited);
  assert_int_equal(p.code, 0);
}

static int setup(void **state) {
  (void)state;
  prctl(PR_SET_CHILD_SUBREAPER, 1); /* an orphaned engine becomes ours, and is seen */
  snprintf(T, sizeof T, "%s/outputs", hx_scratch());
  return mkdir(T, 0777);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(foreign_folders_refused),
      cmocka_unit_test(inputs_never_outputs),
      cmocka_unit_test(manifest_and_failure),
      cmocka_unit_test(default_paths_apart),
      cmocka_unit_test(stale_removed_long_names),
      cmocka_unit_test(output_problems_first),
      cmocka_unit_test(engine_dies_with_pitchx),
      cmocka_unit_test(engine_signals),
      cmocka_unit_test(fifos_refused),
      cmocka_unit_test(messages),
      cmocka_unit_test(sigint_ignored_at_start),
  };
  return cmocka_run_group_tests(tests, setup, NULL);
}
