/* Every rejection path of the strict INI reader and its validation: status, and a one-line
 * message naming the file, line, key, what was read and what is accepted. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "config.h"

#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* a complete, valid [station] (lines 1..11) */
#define STATION                                                                                    \
  "[station]\n"                                                                                    \
  "sprung_mass_kg = 2000\n"                                                                        \
  "unsprung_mass_kg = 250\n"                                                                       \
  "tire_stiffness_N_per_m = 8e6\n"                                                                 \
  "torsion_stiffness_Nm_per_rad = 10050\n"                                                         \
  "torsion_damping_Nms_per_rad = 1000\n"                                                           \
  "hinge_to_station_m = 3\n"                                                                       \
  "arm_length_m = 0.35\n"                                                                          \
  "rebound_angle_deg = 42\n"                                                                       \
  "pivot_drop_m = 0.25\n"

static cfg_config cfg;

static void no_newline(const px_err *e) {
  assert_null(strchr(e->msg, '\n'));
  assert_true(strlen(e->msg) > 0);
}

/* Loads text as "cases/t.ini" with the given sets; expects PX_EINPUT and every substring. */
static void expect(const char *text, const char *const *sets, int nsets, ...) {
  px_err e = {0};
  int rc = cfg_load_buffer("cases/t.ini", text, strlen(text), sets, nsets, &cfg, &e);
  if (rc != PX_EINPUT) print_error("text:\n%s\nrc=%d msg=%s\n", text, rc, e.msg);
  assert_int_equal(rc, PX_EINPUT);
  assert_int_equal(e.code, PX_EINPUT);
  no_newline(&e);
  va_list ap;
  va_start(ap, nsets);
  for (const char *s; (s = va_arg(ap, const char *));) {
    if (!strstr(e.msg, s)) print_error("message '%s' lacks '%s'\n", e.msg, s);
    assert_non_null(strstr(e.msg, s));
  }
  va_end(ap);
}

static void expect_ok(const char *text, const char *const *sets, int nsets) {
  px_err e = {0};
  int rc = cfg_load_buffer("cases/t.ini", text, strlen(text), sets, nsets, &cfg, &e);
  if (rc) print_error("unexpected: %s\n", e.msg);
  assert_int_equal(rc, PX_OK);
}

static void syntax(void **state) {
  (void)state;
  expect(STATION "sprung_mass_kg 2000\n", NULL, 0, "cases/t.ini:11:1:", "no '='",
         "accepted: key = value", NULL);
  expect("[station\n", NULL, 0, "cases/t.ini:1:1:", "without ']'", "accepted: [section]", NULL);
  expect("  [station] x\n", NULL, 0, "cases/t.ini:1:13:", "text after the section header", NULL);
  expect("[ ]\n", NULL, 0, "cases/t.ini:1:1:", "empty section name", NULL);
  expect(STATION "  = 5\n", NULL, 0, "cases/t.ini:11:3:", "empty key", NULL);
  expect("sprung_mass_kg = 1\n", NULL, 0, "cases/t.ini:1:", "sprung_mass_kg", "before any section",
         NULL);
  /* comments, blanks, CRLF, a trailing comment after a blank, '#' inside a value */
  expect_ok("# head\r\n; semi\r\n\r\n" STATION "gravity_m_per_s2 = 9.81 # m/s^2\n"
            "[terrain] ; the course\nprofile = csv\nfile = a#b.csv\n",
            NULL, 0);
  assert_true(cfg.vehicle.g == 9.81);
  assert_string_equal(cfg.terrain.file_as_read, "a#b.csv");
  assert_string_equal(cfg.terrain.file, "cases/a#b.csv");
  assert_string_equal(cfg.name, "t");
  assert_string_equal(cfg.dir, "cases");
}

static void sections_and_keys(void **state) {
  (void)state;
  expect("[stations]\n", NULL, 0, "cases/t.ini:1:1:", "unknown section [stations]",
         "did you mean [station]?",
         "accepted: [station], [run], [analytic], [mbd], [terrain], "
         "[compare]",
         NULL);
  expect(STATION "sprung_mass_g = 3\n", NULL, 0, "cases/t.ini:11:", "[station] sprung_mass_g",
         "unknown key", "did you mean 'sprung_mass_kg'?", "accepted in [station]:", NULL);
  expect(STATION "[run]\nspeed_kmh = 20\n", NULL, 0, "cases/t.ini:12:", "[run] speed_kmh",
         "belongs in [terrain]", "accepted in [run]: duration_s, distance_m, output_hz", NULL);
  expect(STATION "wobble = 3\n", NULL, 0, "[station] wobble: unknown key; accepted in", NULL);
  /* duplicates: a key twice is rejected, a section twice is fine */
  expect(STATION "sprung_mass_kg = 2100\n", NULL, 0, "cases/t.ini:11:", "[station] sprung_mass_kg",
         "read '2100'", "already given at line 2", NULL);
  expect_ok(STATION "[run]\nduration_s = 2\n[station]\ngravity_m_per_s2 = 9.8\n", NULL, 0);
  assert_true(cfg.vehicle.g == 9.8 && cfg.run.duration_s == 2);
  expect(STATION "[run]\n[station]\npivot_drop_m = 0.3\n", NULL, 0,
         "cases/t.ini:13:", "pivot_drop_m", "already given at line 10", NULL);
}

static void values(void **state) {
  (void)state;
  const char *bad_mass[][3] = {
      {"2000kg", "read '2000kg'", "trailing text 'kg'"},
      {"", "read ''", "empty value"},
      {"nan", "read 'nan'", "not finite"},
      {"inf", "read 'inf'", "not finite"},
      {"-infinity", "read '-infinity'", "not finite"},
      {"1e999", "read '1e999'", "out of the range"},
      {"abc", "read 'abc'", "not a number"},
      {"0", "read '0'", "accepted: a finite number in [1, 1e+07] (kg)"},
      {"-5 # negative", "read '-5'", "accepted: a finite number in [1, 1e+07] (kg)"},
  };
  for (size_t i = 0; i < sizeof bad_mass / sizeof bad_mass[0]; i++) {
    char text[512];
    snprintf(text, sizeof text, "[station]\nsprung_mass_kg = %s\n", bad_mass[i][0]);
    expect(text, NULL, 0, "cases/t.ini:2: [station] sprung_mass_kg:", bad_mass[i][1],
           bad_mass[i][2], "accepted: a finite number in [1, 1e+07] (kg)", NULL);
  }
  /* core's px_parse_number as the key table uses it: blanks around a value are trimmed before
   * it (in the file and in --set), hexadecimal reads as strtod reads it, an underflow reads as
   * its value (0 here), an overflow is refused with its own reason */
  expect("[station]\nsprung_mass_kg = 1e400\n", NULL, 0,
         "cases/t.ini:2: [station] sprung_mass_kg:", "read '1e400'", "out of the range of a double",
         NULL);
  expect("[station]\nsprung_mass_kg = 2000 kg\n", NULL, 0, "read '2000 kg'",
         "trailing text ' kg' after the number", NULL);
  const char *blank_sets[] = {"station.torsion_damping_Nms_per_rad= 0x10 "};
  expect_ok(STATION "gravity_m_per_s2 =   0x10   \n", blank_sets, 1);
  assert_true(cfg.vehicle.g == 16.0 && cfg.vehicle.station[0].ct == 16.0);
  const char *tiny_sets[] = {"station.torsion_damping_Nms_per_rad=1e-400"};
  expect_ok(STATION, tiny_sets, 1);
  assert_true(cfg.vehicle.station[0].ct == 0.0);
  expect(STATION "[run]\nduration_s = 2e6\n", NULL, 0, "cases/t.ini:12: [run] duration_s",
         "read '2e6'", "accepted: a finite number in (0, 1e+06] (s)", NULL);
  /* the smallest length: half of 1/output_hz, printed as a person would type it */
  expect(STATION "[run]\nduration_s = 1e-9\n", NULL, 0, "cases/t.ini:12: [run] duration_s",
         "read '1e-9'", "accepted: duration_s >= 0.0005 s (half an output period)", NULL);
  expect("[station]\nrebound_angle_deg = 90\n", NULL, 0, "[station] rebound_angle_deg", "read '90'",
         "in (0, 90) (deg)", NULL);
  expect("[station]\ntorsion_damping_Nms_per_rad = -1\n", NULL, 0, "in [0, 1e+06] (N m s/rad)",
         NULL);
  expect("[mbd]\nerp = 1.5\n", NULL, 0, "[mbd] erp", "in [0, 1]", NULL);
  expect("[analytic]\nrtol = 1\n", NULL, 0, "[analytic] rtol", "in [1e-15, 1)", NULL);
  expect("[station]\ntire_contact = sticky\n", NULL, 0, "[station] tire_contact", "read 'sticky'",
         "accepted: one of bilateral, unilateral", NULL);
  expect("[analytic]\nintegrator = cvode\n", NULL, 0,
         "accepted: one of cvode-bdf, cvode-adams, arkode-erk, arkode-dirk, rk4", NULL);
  expect("[terrain]\nprofile = gravel\n", NULL, 0,
         "one of apg, iso8608, csv, bump, sine, step, flat", NULL);
  expect("[terrain]\niso_class = Z\n", NULL, 0, "[terrain] iso_class", "read 'Z'", "A to H", NULL);
  expect("[mbd]\nquick_iterations = 1.5\n", NULL, 0, "read '1.5'", "not a decimal integer",
         "an integer in [1, 1e+09]", NULL);
  expect("[mbd]\nquick_iterations = 0\n", NULL, 0, "read '0'", "an integer in [1, 1e+09]", NULL);
  expect("[terrain]\nseed = -1\n", NULL, 0, "[terrain] seed", "read '-1'",
         "an unsigned decimal integer", NULL);
  expect("[terrain]\nseed = 99999999999999999999999\n", NULL, 0, "too large", NULL);
  expect_ok(STATION "[terrain]\niso_class = c\nseed = 7\n[mbd]\nquick_iterations = 3\n"
                    "[analytic]\nintegrator = arkode-dirk\n[station]\ntire_contact = unilateral\n",
            NULL, 0);
  assert_int_equal(cfg.terrain.iso_class, 'C');
  assert_int_equal(cfg.terrain.seed, 7);
  assert_int_equal(cfg.mbd.quick_iterations, 3);
  assert_int_equal(cfg.analytic.integrator, CFG_INT_ARKODE_DIRK);
  assert_int_equal(cfg.vehicle.station[0].tire, CFG_TIRE_UNILATERAL);
}

static void cross_checks(void **state) {
  (void)state;
  expect(STATION "pitch_inertia_kgm2 = 4500\n", NULL, 0,
         "cases/t.ini:11:", "[station] pitch_inertia_kgm2", "read '4500'",
         "m (L/2)^2 = 4500 kg m^2", NULL);
  expect_ok(STATION "pitch_inertia_kgm2 = 4500.5\n", NULL, 0);
  assert_false(cfg.vehicle.hull.I_assumed);
  /* the fixed step against the output grid (step = adaptive lands on every output time) */
  expect(STATION "[mbd]\nstep = fixed\nstep_s = 3e-5\n", NULL, 0, "cases/t.ini:13: [mbd] step_s",
         "read '3e-5'", "divides 1/output_hz = 0.001 s", "(33 steps)", "(34 steps)", NULL);
  expect_ok(STATION "[mbd]\nstep_s = 3e-5\n", NULL, 0);
  /* step = fixed without step_s: 5e-5 s */
  expect(STATION "[run]\noutput_hz = 7\n[mbd]\nstep = fixed\n", NULL, 0,
         "cases/t.ini:12: [run] output_hz", "read '7'", "step_s = 5.0000000000000002e-05 s", NULL);
  expect_ok(STATION "[run]\noutput_hz = 7\n", NULL, 0);
  expect_ok(STATION "[run]\noutput_hz = 400\n[mbd]\nstep_s = 1e-4\n", NULL, 0);
  expect(STATION "[terrain]\nprofile = csv\n", NULL, 0, "cases/t.ini:12: [terrain] file",
         "required when profile = csv", NULL);
  expect(STATION "[terrain]\niso_n_min_cpm = 3\n", NULL, 0,
         "cases/t.ini:12:", "[terrain] iso_n_max_cpm", "> iso_n_min_cpm = 3", NULL);
  expect(STATION "[compare]\nstart_s = 5\nend_s = 4\n", NULL, 0,
         "cases/t.ini:13:", "[compare] end_s", "read '4'", "start_s = 5", NULL);
  /* required keys */
  expect("[station]\nsprung_mass_kg = 2000\n", NULL, 0,
         "cases/t.ini:", "required keys missing: unsprung_mass_kg, tire_stiffness_N_per_m", NULL);
  expect("# only a comment\n[station]\n", NULL, 0, "cases/t.ini:", "sets no keys", "sprung_mass_kg",
         NULL);
}

static void sets(void **state) {
  (void)state;
  const char *s1[] = {"run.duration_s=5", "station.sprung_mass_kg=-5"};
  px_err e = {0};
  assert_int_equal(cfg_load("paper-knm", s1, 2, &cfg, &e), PX_EINPUT);
  assert_string_equal(e.msg, "--set #2: [station] sprung_mass_kg: read '-5'; accepted: a finite "
                             "number in [1, 1e+07] (kg)");
  const char *s2[] = {"run.duration_s=5", "foo"};
  expect(STATION, s2, 2, "--set #2: read 'foo'; accepted: section.key=value", NULL);
  const char *s3[] = {"station.sprung_mass_g=5"};
  expect(STATION, s3, 1, "--set #1: [station] sprung_mass_g", "did you mean 'sprung_mass_kg'?",
         NULL);
  const char *s4[] = {"stationx.sprung_mass_kg=5"};
  expect(STATION, s4, 1, "--set #1: unknown section [stationx]", NULL);
  const char *s5[] = {"mbd.step=fixed", "mbd.step_s=3e-5"};
  expect(STATION, s5, 2, "--set #2: [mbd] step_s", "read '3e-5'", NULL);
  const char *s6[] = {".x=1", "a.=1", "a.b"};
  for (int i = 0; i < 3; i++)
    expect(STATION, s6 + i, 1, "--set #1: read '", NULL);
  /* overrides in order; a later one wins; they may replace a file's value */
  const char *s7[] = {"station.sprung_mass_kg = 1000", "station.sprung_mass_kg=1500",
                      "terrain.profile=sine"};
  expect_ok(STATION, s7, 3);
  assert_true(cfg.vehicle.hull.m == 1500);
  assert_int_equal(cfg.terrain.profile, CFG_PROF_SINE);
}

/* ---------------------------------------------------------------- real files */

static char dir[256];

static void path_in(char *buf, size_t n, const char *name) {
  snprintf(buf, n, "%s/%s", dir, name);
}

static void write_file(const char *path, const char *data, size_t len) {
  FILE *f = fopen(path, "wb");
  assert_non_null(f);
  assert_int_equal(fwrite(data, 1, len, f), len);
  assert_int_equal(fclose(f), 0);
}

static void expect_path(const char *path, ...) {
  px_err e = {0};
  int rc = cfg_load(path, NULL, 0, &cfg, &e);
  assert_int_equal(rc, PX_EINPUT);
  no_newline(&e);
  assert_non_null(strstr(e.msg, path));
  va_list ap;
  va_start(ap, path);
  for (const char *s; (s = va_arg(ap, const char *));) {
    if (!strstr(e.msg, s)) print_error("message '%s' lacks '%s'\n", e.msg, s);
    assert_non_null(strstr(e.msg, s));
  }
  va_end(ap);
}

static void files(void **state) {
  (void)state;
  char p[512];
  path_in(p, sizeof p, "missing.ini");
  expect_path(p, "cannot open: No such file or directory", NULL);
  path_in(p, sizeof p, "adir.ini");
  assert_int_equal(mkdir(p, 0777), 0);
  expect_path(p, "is a directory", NULL);
  path_in(p, sizeof p, "empty.ini");
  write_file(p, "", 0);
  expect_path(p, "the file is empty", "[station]", "sprung_mass_kg", "pivot_drop_m", NULL);
  path_in(p, sizeof p, "nul.ini");
  write_file(p, "[station]\nab\0cd = 1\n", 20);
  expect_path(p, ":2:3: NUL byte", NULL);
  path_in(p, sizeof p, "ctl.ini");
  write_file(p, "[station]\na\x01 = 1\n", 16);
  expect_path(p, ":2:2: control byte 0x01", NULL);
  /* a long line, and a sparse 2 GiB file refused by its size */
  char *big = malloc(6000);
  assert_non_null(big);
  memset(big, 'x', 6000);
  memcpy(big, "[station]\nsprung_mass_kg = ", 27);
  big[5010] = '\n';
  path_in(p, sizeof p, "long.ini");
  write_file(p, big, 5011);
  free(big);
  expect_path(p, ":2: line is 5000 bytes long; accepted: lines of at most 4096 bytes", NULL);
  path_in(p, sizeof p, "sparse.ini");
  int fd = open(p, O_WRONLY | O_CREAT | O_TRUNC, 0666);
  assert_true(fd >= 0);
  assert_int_equal(ftruncate(fd, 2147483648LL), 0);
  close(fd);
  expect_path(p, "2147483648 bytes", "at most 1048576 bytes", NULL);
  unlink(p);
  /* a good file: name, folder, csv path resolved against that folder */
  path_in(p, sizeof p, "good.ini");
  const char good[] = STATION "[terrain]\nprofile = csv\nfile = prof.csv\n";
  write_file(p, good, sizeof good - 1);
  px_err e = {0};
  assert_int_equal(cfg_load(p, NULL, 0, &cfg, &e), PX_OK);
  assert_string_equal(cfg.name, "good");
  assert_string_equal(cfg.source, p);
  assert_string_equal(cfg.dir, dir);
  char want[600];
  snprintf(want, sizeof want, "%s/prof.csv", dir);
  assert_string_equal(cfg.terrain.file, want);
  assert_string_equal(cfg.terrain.file_as_read, "prof.csv");
  const char *abs[] = {"terrain.file=/abs/prof.csv"};
  assert_int_equal(cfg_load(p, abs, 1, &cfg, &e), PX_OK);
  assert_string_equal(cfg.terrain.file, "/abs/prof.csv");
  /* a 1 MiB + 1 buffer is refused like a file */
  char *huge = calloc(CFG_FILE_MAX + 1, 1);
  assert_non_null(huge);
  assert_int_equal(cfg_load_buffer("h.ini", huge, CFG_FILE_MAX + 1, NULL, 0, &cfg, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "at most 1048576 bytes"));
  free(huge);
  /* unknown preset names the presets */
  assert_int_equal(cfg_load("paperr", NULL, 0, &cfg, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "accepted presets: paper, paper-knm"));
}

static int setup(void **state) {
  (void)state;
  snprintf(dir, sizeof dir, "/tmp/pitchx_cfg_XXXXXX");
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
      cmocka_unit_test(syntax), cmocka_unit_test(sections_and_keys),
      cmocka_unit_test(values), cmocka_unit_test(cross_checks),
      cmocka_unit_test(sets),   cmocka_unit_test(files),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
