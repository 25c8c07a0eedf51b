/* The built pitchx binary: exit statuses, one-line errors on stderr, and no output file when
 * the input was bad. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static char dir[256];
static char out_txt[100000], err_txt[8192];

static void slurp(const char *p, char *buf, size_t n) {
  buf[0] = '\0';
  FILE *f = fopen(p, "rb");
  if (!f) return;
  size_t k = fread(buf, 1, n - 1, f);
  buf[k] = '\0';
  fclose(f);
}

/* runs pitchx with args (NULL-terminated), returns its exit status */
static int run(const char *first, ...) {
  const char *argv[32] = {PITCHX_EXE};
  int n = 1;
  va_list ap;
  va_start(ap, first);
  for (const char *a = first; a && n < 31; a = va_arg(ap, const char *))
    argv[n++] = a;
  va_end(ap);
  argv[n] = NULL;
  char o[512], e[512];
  snprintf(o, sizeof o, "%s/stdout", dir);
  snprintf(e, sizeof e, "%s/stderr", dir);
  pid_t pid = fork();
  assert_true(pid >= 0);
  if (pid == 0) {
    int fo = open(o, O_WRONLY | O_CREAT | O_TRUNC, 0666);
    int fe = open(e, O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fo < 0 || fe < 0) _exit(99);
    dup2(fo, 1);
    dup2(fe, 2);
    execv(PITCHX_EXE, (char *const *)argv);
    _exit(98);
  }
  int status = 0;
  assert_int_equal(waitpid(pid, &status, 0), pid);
  assert_true(WIFEXITED(status));
  slurp(o, out_txt, sizeof out_txt);
  slurp(e, err_txt, sizeof err_txt);
  return WEXITSTATUS(status);
}

static int exists(const char *p) {
  struct stat st;
  return stat(p, &st) == 0;
}

static void one_line(const char *prefix) {
  size_t n = strlen(err_txt);
  if (n == 0 || strchr(err_txt, '\n') != err_txt + n - 1)
    print_error("stderr is not one line: '%s'\n", err_txt);
  assert_true(n > 0 && strchr(err_txt, '\n') == err_txt + n - 1);
  assert_memory_equal(err_txt, prefix, strlen(prefix));
}

static void bad_input(void **state) {
  (void)state;
  char ini[512], out[512];
  snprintf(ini, sizeof ini, "%s/bad.ini", dir);
  snprintf(out, sizeof out, "%s/terrain.csv", dir);
  FILE *f = fopen(ini, "w");
  assert_non_null(f);
  fputs("[station]\nsprung_mass_kg = 2000kg\n", f);
  fclose(f);
  assert_int_equal(run("terrain", ini, "--out", out, NULL), 2);
  one_line("pitchx: ");
  assert_non_null(strstr(err_txt, "bad.ini:2: [station] sprung_mass_kg: read '2000kg'"));
  assert_false(exists(out));

  assert_int_equal(
      run("terrain", "paper-knm", "--set", "station.sprung_mass_kg=-5", "--out", out, NULL), 2);
  one_line("pitchx: --set #1: [station] sprung_mass_kg: read '-5'; accepted: a finite number "
           "in [1, 1e+07] (kg)\n");
  assert_false(exists(out));

  assert_int_equal(run("terrain", "paper-knm", "--bogus", "--out", out, NULL), 2);
  one_line("pitchx terrain: unknown option '--bogus'; accepted: --set section.key=value, --out "
           "FILE");
  assert_false(exists(out));

  assert_int_equal(run("terrain", NULL), 2);
  one_line("pitchx terrain: missing operand");
  assert_int_equal(run("terrain", "a", "b", NULL), 2);
  one_line("pitchx terrain: unexpected operand 'b'");
  assert_int_equal(run("terrain", "paper", "--set", NULL), 2);
  one_line("pitchx terrain: option '--set' needs a value");
  assert_int_equal(run("nosuch", NULL), 2);
  one_line("pitchx: unknown command 'nosuch'; accepted: terrain");
  assert_int_equal(run(NULL), 2);
  one_line("pitchx: no command given");
  /* the output cannot be written: status 3, one line */
  assert_int_equal(
      run("terrain", "paper-knm", "--set=run.duration_s=0.5", "--out", "/dev/full", NULL), 3);
  assert_non_null(strstr(err_txt, "pitchx: /dev/full: cannot write: No space left on device\n"));
}

static void help_and_version(void **state) {
  (void)state;
  assert_int_equal(run("--version", NULL), 0);
  assert_memory_equal(out_txt, "pitchx 0.", 9);
  assert_int_equal(run("terrain", "paper-knm", "--help", NULL), 0);
  assert_non_null(strstr(out_txt, "usage: pitchx terrain CONFIG"));
  assert_non_null(strstr(out_txt, "--set section.key=value"));
  assert_non_null(strstr(out_txt, "exit status:"));
  assert_int_equal(run("terrain", "-h", NULL), 0);
  assert_int_equal(run("--help", NULL), 0);
  assert_non_null(strstr(out_txt, "terrain"));
}

/* the grid t_k = k/output_hz, x = v t, and a sine profile's values */
static void terrain_csv(void **state) {
  (void)state;
  char out[512];
  snprintf(out, sizeof out, "%s/sine.csv", dir);
  assert_int_equal(run("terrain", "paper-knm", "--set", "terrain.profile=sine", "--set",
                       "terrain.sine_wavelength_m=2", "--set=terrain.sine_amplitude_m=0.03",
                       "--set", "run.duration_s=2", "--set", "run.output_hz=50", "--out", out,
                       NULL),
                   0);
  assert_int_equal(strlen(out_txt), 0);
  static char csv[100000];
  slurp(out, csv, sizeof csv);
  assert_memory_equal(csv, "t_s,x_m,terrain_m\n", 18);
  char *p = csv + 18;
  int k = 0;
  double v = 20 / 3.6, maxerr = 0;
  for (double t, x, z; sscanf(p, "%lf,%lf,%lf", &t, &x, &z) == 3; k++) {
    assert_true(t == k / 50.0);
    assert_true(fabs(x - v * t) <= 1e-12);
    double err = fabs(z - 0.03 * sin(2 * M_PI * x / 2));
    if (err > maxerr) maxerr = err;
    p = strchr(p, '\n');
    if (!p) break;
    p++;
  }
  assert_int_equal(k, 101);
  /* linear interpolation of the sampled sine: well inside 2 % of the amplitude */
  assert_true(maxerr < 6e-4);
  /* stdout when there is no --out */
  assert_int_equal(run("terrain", "paper-knm", "--set", "run.duration_s=0.002", NULL), 0);
  assert_memory_equal(out_txt, "t_s,x_m,terrain_m\n0,0,", 22);
}

static int setup(void **state) {
  (void)state;
  snprintf(dir, sizeof dir, "/tmp/pitchx_cli_XXXXXX");
  return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  char cmd[600];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  return system(cmd) == 0 ? 0 : -1;
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(bad_input),
      cmocka_unit_test(help_and_version),
      cmocka_unit_test(terrain_csv),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
