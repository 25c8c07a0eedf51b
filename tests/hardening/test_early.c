/* Refusals before any work, and endings said in words (the binary; docs/hardening.md, "Ride
 * and terrain: refusals before work"):
 *
 *  - pitchx ride on a 20 m sine course whose runs above 36 km/h are shorter than [ride] start_s
 *    + 1 s: exit 2 naming --speed-max before the first run (it ran three speeds, then exit 2);
 *    [ride] start_s beyond the longest run: exit 2 naming the key (it ran one, key unnamed);
 *  - pitchx ride whose limit is never reached, or already exceeded at the first speed: exit 0
 *    and every format says which, with the option to change (it printed "nan km/h");
 *  - [ride] point_x_m = 1e6 m, off any hull: exit 2 with the bound (it ran, 1.4e13 W);
 *  - pitchx terrain on a CSV or CRG of finite samples (+-1e308) whose differences overflow:
 *    exit 2 with the file, line or row and the bound +-1e5 m (it wrote inf and -nan rows);
 *  - compare --time-scale 1e-5: a window holding one reference sample, refused (it compared);
 *    a run's [compare] window of 11 samples, refused before the models run (it ran them);
 *  - --out with a 300-byte component: exit 2 at once for every command (it was exit 3 after
 *    the work);
 *  - compare with 16 tests: the limit of 15 said (it said only "unexpected operand");
 *  - ulimit -f: exit 3 and one line naming the file and the limit (SIGXFSZ killed it, silent);
 *    ulimit -v: the trace sink's stop says out of memory and how much (it gave only a status).
 */
#include "harness.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

static char T[4096];

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EARLY_CLANG_ASAN 1
#endif
#endif

static hx_proc *run(const char *args) {
  return hx_run_in(args, T, 240);
}

static char *slurp(const char *rel) {
  char path[4200];
  snprintf(path, sizeof path, "%s/%s", T, rel);
  char *s = hx_slurp(path, NULL);
  if (!s) fail_msg("cannot read %s", path);
  return s;
}

static int out_exists(const char *rel) {
  char path[4200];
  snprintf(path, sizeof path, "%s/%s", T, rel);
  return hx_exists(path);
}

/* exit 2, one line (notes aside) holding each of the n strings and "accepted", no output */
static void refused(const char *args, const char *out, int n, const char *const *has) {
  hx_proc *p = run(args);
  char last[8192];
  int lines = hx_error_lines(p, last, sizeof last);
  printf("%s\n  -> exit %d: %s\n", args, p->code, last);
  assert_int_equal(p->code, 2);
  assert_int_equal(lines, 1);
  for (int i = 0; i < n; i++)
    if (!strstr(last, has[i])) fail_msg("'%s' not in the refusal", has[i]);
  assert_non_null(strstr(last, "accepted"));
  if (out) assert_false(out_exists(out));
}

/* a 20 m sine course, 1 m waves of 5 mm: at v km/h a run lasts 72 / v s */
#define SINE                                                                                       \
  "ride paper-knm --set terrain.profile=sine --set terrain.sine_wavelength_m=1 "                   \
  "--set terrain.sine_amplitude_m=0.005 --set run.distance_m=20 "

static void ride_refuses_what_it_cannot_run(void **state) {
  (void)state;
  /* start_s 1 s needs 2 s of run: 20 m at 36 km/h; 40 km/h (the 5th speed) is 1.8 s */
  const char *a[] = {"--speed-max: read 48 km/h", "at 40 km/h", "1.8 s", "below 36.0",
                     "[ride] start_s"};
  refused(SINE "--set ride.start_s=1 --speed-from 8 --speed-step 8 --speed-max 48 --out r1", "r1",
          5, a);
  /* start_s 50 s: the longest run, at --speed-from 5 km/h, lasts 14.4 s */
  const char *b[] = {"[ride] start_s = 50 s", "--speed-from 5 km/h", "14.4 s", "start_s <= 13.4 s"};
  refused(SINE "--set ride.start_s=50 --out r2", "r2", 4, b);
  /* the whole KRC 1-inch course, 304.8 m: 219.5 s at 5 km/h */
  const char *c[] = {"[ride] start_s = 300 s", "219.", "whole"};
  refused("ride paper-knm --set terrain.profile=krc-1in --set ride.start_s=300 --out r3", "r3", 3,
          c);
  /* no evaluation line was printed: nothing ran */
  hx_proc *p = run(SINE "--set ride.start_s=1 --speed-from 8 --speed-step 8 --speed-max 48 "
                        "--out r1");
  assert_null(strstr(p->err, "W (analytic / ode)"));
}

/* status and words in stderr, ride.json, ride.csv and ride.html; never nan */
static void ride_says_how_it_ended(const char *limit, const char *out, const char *status,
                                   const char *words, const char *option) {
  char args[1024];
  snprintf(args, sizeof args,
           SINE "--set ride.start_s=1 --limit-w %s --speed-from 8 --speed-step 8 --speed-max 24 "
                "--out %s",
           limit, out);
  hx_proc *p = run(args);
  printf("%s\n  -> exit %d\n%s", args, p->code, p->err);
  assert_int_equal(p->code, 0);
  assert_null(strstr(p->err, "nan"));
  assert_non_null(strstr(p->err, words));
  assert_non_null(strstr(p->err, option));
  char rel[256], expect[256];
  snprintf(rel, sizeof rel, "%s/ride.json", out);
  char *j = slurp(rel);
  assert_null(strstr(j, "nan"));
  snprintf(expect, sizeof expect, "\"status\": \"%s\"", status);
  assert_non_null(strstr(j, expect));
  assert_non_null(strstr(j, "\"ride_limiting_speed_kmh\": null"));
  assert_non_null(strstr(j, words));
  free(j);
  snprintf(rel, sizeof rel, "%s/ride.csv", out);
  char *csv = slurp(rel);
  assert_null(strstr(csv, "nan"));
  /* one status column per model `pitchx --help` lists, each with the same ending */
  char names[16][32], head[1024] = "", row[1024] = ",";
  int nm = hx_models(names, 16);
  assert_true(nm >= 2);
  for (int m = 0; m < nm; m++) {
    snprintf(head + strlen(head), sizeof head - strlen(head), ",status_%s", names[m]);
    snprintf(row + strlen(row), sizeof row - strlen(row), ",%s", status);
  }
  strcat(head, "\n");
  strcat(row, "\n");
  assert_non_null(strstr(csv, head));
  snprintf(expect, sizeof expect, "%s", row);
  assert_non_null(strstr(csv, expect));
  free(csv);
  snprintf(rel, sizeof rel, "%s/ride.html", out);
  char *h = slurp(rel);
  assert_null(strstr(h, ">nan<"));
  assert_null(strstr(h, "nan nan"));
  assert_non_null(strstr(h, words));
  assert_non_null(strstr(h, option));
  free(h);
}

static void ride_limit_never_reached(void **state) {
  (void)state;
  /* measured: at most 10.0 W at 24 km/h on this road, far below 1000 W */
  ride_says_how_it_ended("1000", "n1", "not_reached", "never reached", "raise --speed-max");
}

static void ride_limit_exceeded_at_start(void **state) {
  (void)state;
  /* measured: 0.27 W at 8 km/h, above 0.1 W */
  ride_says_how_it_ended("0.1", "n2", "exceeded_at_start", "already exceeded at the first speed",
                         "lower --speed-from");
}

static void ride_point_on_the_hull(void **state) {
  (void)state;
  /* paper-knm: L = 3 m, I = m L^2/3, so the hull is 3 m and the bound 6 m */
  const char *a[] = {"point_x_m: read '1e6'", "to 6 m"};
  refused("run paper-knm --set ride.point_x_m=1e6 --out p1", "p1", 2, a);
  const char *b[] = {"point_x_m: read '6.1'", "to 6 m"};
  refused("ride paper-knm --set ride.point_x_m=6.1 --out p2", "p2", 2, b);
  /* I = 24000 kg m^2 = m (6 m)^2 / 3: a uniform hull of 6 m, bound 12 m */
  const char *c[] = {"point_x_m: read '12.5'", "to 12 m"};
  refused("run paper-knm --set station.pitch_inertia_kgm2=24000 --set ride.point_x_m=12.5 --out "
          "p3",
          "p3", 2, c);
  hx_proc *p = run("run paper-knm --set ride.point_x_m=6 --set run.duration_s=4 --out p4");
  assert_true(p->code == 0 || p->code == 1);
}

/* heights that overflow: +-1e308 are finite, but their difference is not (inf and -nan rows
 * came out); the bound 1e5 m pinned from both sides */
static void terrain_heights_that_overflow(void **state) {
  (void)state;
  char path[4200];
  snprintf(path, sizeof path, "%s/big.csv", T);
  assert_int_equal(hx_write_str(path, "x_m,z_m\n0,1e308\n1,-1e308\n2,1e308\n3,0\n"), 0);
  const char *a[] = {"big.csv:2:1:", "z_m 1e+308", "1e5 m"};
  refused("terrain paper-knm --set terrain.profile=csv --set terrain.file={T}/big.csv --set "
          "run.duration_s=0.5 --out t1.csv",
          "t1.csv", 3, a);
  /* x from -1e308 to 1e308: the step overflows */
  snprintf(path, sizeof path, "%s/dx.csv", T);
  assert_int_equal(hx_write_str(path, "x_m,z_m\n-1e308,0\n1e308,0\n"), 0);
  const char *b[] = {"dx.csv:3:1:", "step in x"};
  refused("terrain paper-knm --set terrain.profile=csv --set terrain.file={T}/dx.csv --set "
          "run.duration_s=0.5 --out t2.csv",
          "t2.csv", 2, b);
  snprintf(path, sizeof path, "%s/edge.csv", T);
  assert_int_equal(hx_write_str(path, "x_m,z_m\n0,0\n1,1.01e5\n9,0\n"), 0);
  const char *c[] = {"edge.csv:3:1:", "1e5 m"};
  refused("terrain paper-knm --set terrain.profile=csv --set terrain.file={T}/edge.csv --set "
          "run.duration_s=0.5 --out t3.csv",
          "t3.csv", 2, c);
  assert_int_equal(hx_write_str(path, "x_m,z_m\n0,0\n1,0.99e5\n9,0\n"), 0);
  hx_proc *p = run("terrain paper-knm --set terrain.profile=csv --set terrain.file={T}/edge.csv "
                   "--set run.duration_s=0.5 --out t3.csv");
  assert_int_equal(p->code, 0);
  /* an OpenCRG text file (LRFI, 10-character fields) with 1e308 and -1e308 in rows 1 and 2 */
  char crg[4096] = "$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1\n$\n$KD_DEFINITION\n#:LRFI\n"
                   "D:long section at v = 0,m\n$\n$$$$\n     1e308\n    -1e308\n";
  for (int i = 2; i < 50; i++)
    strcat(crg, "  0.000000\n");
  snprintf(path, sizeof path, "%s/big.crg", T);
  assert_int_equal(hx_write_str(path, crg), 0);
  const char *d[] = {"big.crg: row 1 (u = 0 m)", "1e+308", "1e5 m"};
  refused("terrain paper-knm --set terrain.profile=crg --set terrain.file={T}/big.crg --set "
          "run.duration_s=0.5 --out t4.csv",
          "t4.csv", 3, d);
}

/* the hostile pass (docs/hardening.md): generated heights whose differences overflow, an
 * envelope longer than any wheel, a ride trace too coarse for the metrics, an estimate of
 * bisections that cannot happen, a --limit-w below the doubles' normal range */
static void hostile_ride_and_terrain(void **state) {
  (void)state;
  const char *a[] = {"terrain bump: sample", "1e5 m", "bump_height_m"};
  refused("terrain paper-knm --set terrain.profile=bump --set terrain.bump_height_m=-1e308 --set "
          "terrain.bump_at_m=0 --set terrain.envelope_m=0.3 --set run.duration_s=0.1 --out g1.csv",
          "g1.csv", 3, a);
  const char *b[] = {"terrain step: sample 2", "z 1e+308 m"};
  refused("terrain paper-knm --set terrain.profile=step --set terrain.step_height_m=1e308 --set "
          "terrain.step_at_m=0 --set run.duration_s=0.1 --out g2.csv",
          "g2.csv", 2, b);
  const char *c[] = {"terrain sine: sample", "sine_amplitude_m"};
  refused("terrain paper-knm --set terrain.profile=sine --set terrain.sine_amplitude_m=1e308 --set "
          "run.duration_s=0.1 --out g3.csv",
          "g3.csv", 2, c);
  const char *d[] = {"slope from the previous sample overflows"};
  refused("terrain paper-knm --set terrain.profile=step --set terrain.step_height_m=1e4 --set "
          "terrain.step_ramp_m=1e-310 --set terrain.step_at_m=0 --set run.duration_s=0.1 --out "
          "g4.csv",
          "g4.csv", 1, d);
  const char *e[] = {"envelope_m: read '1e300'", "[0, 10]"};
  refused("run paper-knm --set terrain.envelope_m=1e300 --set run.duration_s=1 --out g5", "g5", 2,
          e);
  const char *f[] = {"[run] output_hz = 100 Hz", "run.output_hz >= 250"};
  refused(SINE "--set ride.start_s=1 --set run.output_hz=100 --speed-from 8 --speed-step 8 "
               "--speed-max 24 --out g6",
          "g6", 2, f);
  const char *g[] = {"--limit-w: read '1e-308', out of a double's range"};
  refused(SINE "--limit-w 1e-308 --out g7", "g7", 1, g);
  /* one stepped speed (8 km/h; the next, 158, is beyond --speed-max 100): no bracket to
   * bisect, so the estimate is that one run (it counted 2 ceil(log2(150 / 0.001)) = 36 more) */
  hx_proc *p = run(SINE "--set ride.start_s=1 --limit-w 1000 --speed-from 8 --speed-step 150 "
                        "--tol-kmh 0.001 --out g8");
  assert_int_equal(p->code, 0);
  assert_non_null(strstr(p->err, "at most 1 runs of every model"));
  /* a step of 1e308 km/h: log2 of step / tol overflowed into a negative count */
  p = run(SINE "--set ride.start_s=1 --speed-from 8 --speed-step 1e308 --tol-kmh 0.001 --out g9");
  assert_int_equal(p->code, 0);
  assert_non_null(strstr(p->err, "at most 1 runs of every model"));
  /* a Nyquist refusal at a later stepped speed advises a lower --speed-max */
  const char *h[] = {"a --speed-max below 1e+306 km/h avoids it", "Nyquist"};
  refused(SINE "--set ride.start_s=1 --speed-from 8 --speed-step 1e306 --speed-max 1e308 --out "
               "g10",
          "g10", 2, h);
}

/* a comparison window with too few samples of a trace: refused before any comparison; the
 * floor, 64 samples of each trace, pinned from both sides */
static void compare_window_too_few_samples(void **state) {
  (void)state;
  hx_proc *p = run("run paper-knm --set run.duration_s=2 --out w");
  assert_true(p->code == 0 || p->code == 1);
  /* the test's 2 s scaled to 2e-5 s: the reference's 1 ms samples hold one there */
  const char *a[] = {"w/analytic.csv: the window [0, 2e-05] s", "holds 1 of its samples",
                     "at least 64 samples of each trace", "--time-scale"};
  refused("compare w/analytic.csv w/ode.csv --time-scale 1e-5 --out c1", "c1", 4, a);
  /* the second test's window is refused before the first is compared */
  refused("compare w/analytic.csv w/ode.csv w/ode.csv --time-scale 1e-5 --out c1", "c1", 4, a);
  /* 2 s x 0.031 = 0.062 s: 63 samples of 1 ms; 0.0315: 64 */
  const char *b[] = {"holds 63 of its samples"};
  refused("compare w/analytic.csv w/ode.csv --time-scale 0.031 --out c2", "c2", 1, b);
  p = run("compare w/analytic.csv w/ode.csv --time-scale 0.0315 --out c3");
  assert_true(p->code == 0 || p->code == 1);
  /* a run whose [compare] window holds 11 samples: refused before the models run */
  const char *c[] = {"[compare] start_s = 0.99 s", "leave 11 output samples", ">= 64"};
  refused("run paper-knm --set run.duration_s=1 --set compare.start_s=0.99 --out c4", "c4", 3, c);
  const char *d[] = {"leave 63 output samples"};
  refused("run paper-knm --set run.duration_s=1 --set compare.start_s=0.938 --out c5", "c5", 1, d);
  p = run("run paper-knm --set run.duration_s=1 --set compare.start_s=0.937 --out c6");
  assert_true(p->code == 0 || p->code == 1);
}

/* compare with 16 tests: the limit said (it said only "unexpected operand") */
static void compare_operand_limit(void **state) {
  (void)state;
  char args[2048] = "compare w/analytic.csv";
  for (int i = 0; i < 16; i++)
    strcat(args, " w/ode.csv");
  strcat(args, " --out c16");
  const char *a[] = {"unexpected operand 'w/ode.csv', beyond the limit of 16 operands",
                     "(the reference and at most 15 tests)"};
  refused(args, "c16", 2, a);
  /* 15 tests are compared */
  char *cut = strstr(args, " w/ode.csv --out");
  memmove(cut, cut + strlen(" w/ode.csv"), strlen(cut + strlen(" w/ode.csv")) + 1);
  hx_proc *p = run(args);
  printf("%s\n  -> exit %d\n", args, p->code);
  assert_true(p->code == 0 || p->code == 1);
}

/* an --out component longer than the file system's name limit (255 bytes here): exit 2 at
 * once for every command with --out (it was exit 3 after the work); 255 bytes accepted, 256
 * refused; an existing folder of 250 bytes, whose failure report would be NAME.error, refused */
static void out_name_too_long(void **state) {
  (void)state;
  char name[301], args[1024];
  memset(name, 'a', 300);
  name[300] = 0;
  const char *cmds[] = {"run paper-knm --set run.duration_s=1",
                        "paper --set run.duration_s=1",
                        "ride paper-knm",
                        "simulate paper-knm --set run.duration_s=1",
                        "terrain paper-knm --set run.duration_s=1",
                        "study paper-knm --set run.duration_s=1",
                        "equilibrium paper-knm",
                        "modes paper-knm",
                        "compare w/analytic.csv w/ode.csv",
                        "sweep s.ini"}; /* the sweep checks its folder itself */
  char sp[4400];
  snprintf(sp, sizeof sp, "%s/s.ini", T);
  assert_int_equal(
      hx_write_str(sp,
                   "[sweep]\nbase = paper-knm\nrun.duration_s = 1\nterrain.speed_kmh = 10, 20\n"),
      0);
  const char *a[] = {"is 300 bytes", "at most 255 bytes"};
  for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++) {
    snprintf(args, sizeof args, "%s --out %s", cmds[i], name);
    refused(args, name, 2, a);
    snprintf(args, sizeof args, "%s --out d/%s/x", cmds[i], name);
    refused(args, "d", 2, a);
  }
  name[256] = 0;
  const char *b[] = {"is 256 bytes", "at most 255 bytes"};
  snprintf(args, sizeof args, "run paper-knm --set run.duration_s=1 --out %s", name);
  refused(args, name, 2, b);
  name[255] = 0;
  snprintf(args, sizeof args, "run paper-knm --set run.duration_s=1 --out %s", name);
  hx_proc *p = run(args);
  assert_true(p->code == 0 || p->code == 1);
  assert_true(out_exists(name));
  name[250] = 0;
  char path[4400];
  snprintf(path, sizeof path, "%s/%s", T, name);
  assert_int_equal(mkdir(path, 0777), 0);
  snprintf(path, sizeof path, "%s/%s/x", T, name);
  assert_int_equal(hx_write_str(path, "x"), 0);
  const char *c[] = {"is 250 bytes", "less 6 for the existing folder's failure report"};
  snprintf(args, sizeof args, "run paper-knm --set run.duration_s=1 --out %s", name);
  refused(args, NULL, 2, c);
  /* a FIFO as --out is named as what it is, not "a file" */
  snprintf(path, sizeof path, "%s/fifo", T);
  assert_int_equal(mkfifo(path, 0600), 0);
  const char *d[] = {"'fifo' is a FIFO (named pipe)"};
  refused("run paper-knm --set run.duration_s=1 --out fifo", NULL, 1, d);
  refused("sweep s.ini --out fifo", NULL, 1, d);
}

/* pitchx with args (space-separated) in T under one resource limit, SIGXFSZ at its default
 * (death, as in a shell after ulimit -f): the wait status; stderr into err */
static int run_limited(const char *args, int res, rlim_t lim, char *err, size_t n) {
  char buf[1024], *argv[64] = {PITCHX_EXE};
  snprintf(buf, sizeof buf, "%s", args);
  int k = 1;
  for (char *save = NULL, *t = strtok_r(buf, " ", &save); t && k < 63;
       t = strtok_r(NULL, " ", &save))
    argv[k++] = t;
  argv[k] = NULL;
  char ep[4200];
  snprintf(ep, sizeof ep, "%s/limited.err", T);
  pid_t pid = fork();
  if (pid == 0) {
    struct rlimit rl = {lim, lim};
    int fd = open(ep, O_WRONLY | O_CREAT | O_TRUNC, 0644), nul = open("/dev/null", O_WRONLY);
    if (fd < 0 || nul < 0 || chdir(T) != 0 || setrlimit(res, &rl) != 0) _exit(97);
    signal(SIGXFSZ, SIG_DFL);
    dup2(fd, 2);
    dup2(nul, 1);
    execv(PITCHX_EXE, argv);
    _exit(98);
  }
  int status = 0;
  assert_true(pid > 0);
  assert_int_equal(waitpid(pid, &status, 0), pid);
  char *e = hx_slurp(ep, NULL);
  snprintf(err, n, "%s", e ? e : "");
  free(e);
  printf("%s (limit %llu)\n  -> %s %d: %s", args, (unsigned long long)lim,
         WIFEXITED(status) ? "exit" : "signal",
         WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status), err);
  return status;
}

/* the last line of text (without its newline) */
static const char *last_line(char *text) {
  size_t n = strlen(text);
  while (n && text[n - 1] == '\n')
    text[--n] = 0;
  char *l = strrchr(text, '\n');
  return l ? l + 1 : text;
}

/* ulimit -f: one line naming the file and the limit, exit 3 (it died of SIGXFSZ, silent);
 * ulimit -v: the cause of the trace sink's stop, out of memory and how much */
static void limits_said(void **state) {
  (void)state;
  static char err[65536];
  const char *cmds[] = {"run paper-knm --set run.duration_s=5 --out f1",
                        "simulate paper-knm --set run.duration_s=5 --out f2.csv",
                        "terrain paper-knm --set run.duration_s=50 --out f3.csv"};
  const char *files[] = {"f1/analytic.csv", "f2.csv", "f3.csv"};
  for (int i = 0; i < 3; i++) {
    int st = run_limited(cmds[i], RLIMIT_FSIZE, 100 * 1024, err, sizeof err);
    assert_true(WIFEXITED(st));
    assert_int_equal(WEXITSTATUS(st), 3);
    const char *l = last_line(err);
    assert_non_null(strstr(l, files[i]));
    assert_non_null(strstr(l, "the file size limit (ulimit -f) is 102400 bytes"));
  }
#if defined(__SANITIZE_ADDRESS__) || defined(EARLY_CLANG_ASAN)
  printf("address sanitizer: RLIMIT_AS would stop its shadow memory; the memory case is skipped\n");
#else
  /* 60 s at 20 kHz: 1.2e6 rows, the analytic trace's 13 columns double past 1048576 rows */
  int st = run_limited("run paper-knm --set terrain.profile=sine --set run.output_hz=20000 --set "
                       "run.duration_s=60 --allow-long --out m1",
                       RLIMIT_AS, (rlim_t)300 << 20, err, sizeof err);
  assert_true(WIFEXITED(st));
  assert_int_equal(WEXITSTATUS(st), 3);
  const char *l = last_line(err);
  assert_non_null(strstr(l, "the trace sink stopped the run"));
  assert_non_null(strstr(l, "out of memory"));
  assert_non_null(strstr(l, "rows ("));
  assert_non_null(strstr(l, " MB in all)"));
#endif
}

static int setup(void **state) {
  (void)state;
  snprintf(T, sizeof T, "%s/early", hx_scratch());
  return mkdir(T, 0777);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(ride_refuses_what_it_cannot_run),
      cmocka_unit_test(ride_limit_never_reached),
      cmocka_unit_test(ride_limit_exceeded_at_start),
      cmocka_unit_test(ride_point_on_the_hull),
      cmocka_unit_test(terrain_heights_that_overflow),
      cmocka_unit_test(hostile_ride_and_terrain),
      cmocka_unit_test(compare_window_too_few_samples),
      cmocka_unit_test(compare_operand_limit),
      cmocka_unit_test(out_name_too_long),
      cmocka_unit_test(limits_said),
  };
  return cmocka_run_group_tests(tests, setup, NULL);
}
