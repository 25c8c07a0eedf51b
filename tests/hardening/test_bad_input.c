/* Bad input, table-driven: every row runs the built pitchx binary on one kind of bad config
 * file, --set override, terrain CSV, compared trace or command line, and checks that
 *  - it exits with status 2 (not signalled, not timed out) and writes nothing on stdout;
 *  - stderr holds exactly one line that is not a "pitchx: note: " line, that line is the last
 *    one, it starts with "pitchx" and contains no control bytes;
 *  - that line contains every substring of the row (the file, line and column, what was read,
 *    what is accepted);
 *  - the scratch tree is unchanged afterwards (names, types, sizes and mtimes of every entry):
 *    no output file, no temporary, and the existing output directory or file given as --out is
 *    untouched; a new --out path does not exist.
 * Rows that fail are all printed before the test fails, so one run shows the whole table.
 */
#include "harness.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char T[4096]; /* the scratch tree every row runs in (cwd) */

/* ---------------------------------------------------------------- fixtures */

#define STATION                                                                                    \
  "[station]\n"                                                                                    \
  "sprung_mass_kg = 2000\n"                                                                        \
  "unsprung_mass_kg = 250\n"                                                                       \
  "tire_stiffness_N_per_m = 8000e3\n"                                                              \
  "torsion_stiffness_Nm_per_rad = 10.05e3\n"                                                       \
  "torsion_damping_Nms_per_rad = 1000\n"                                                           \
  "hinge_to_station_m = 3\n"                                                                       \
  "arm_length_m = 0.35\n"                                                                          \
  "rebound_angle_deg = 42\n"                                                                       \
  "pivot_drop_m = 0.25\n"
/* line numbers in STATION: 1 [station], 2 sprung_mass_kg, ..., 9 rebound_angle_deg, 10 pivot */

typedef struct fixture {
  const char *name;
  const char *text; /* NULL: special, made in setup */
} fixture;

static const fixture fixtures[] = {
    /* config files */
    {"good.ini", STATION "[run]\nduration_s = 1\n"},
    {"empty.ini", ""},
    {"nosection.ini", "sprung_mass_kg = 2000\n"},
    {"dup.ini", STATION "sprung_mass_kg = 2100\n"},
    {"wrongsec.ini", STATION "[run]\nspeed_kmh = 20\n"},
    {"typo.ini", "[station]\nsprung_mass_g = 2000\n"},
    {"negmass.ini", "[station]\nsprung_mass_kg = -2000\n"},
    {"zeromass.ini", "[station]\nunsprung_mass_kg = 0\n"},
    {"angle90.ini", "[station]\nrebound_angle_deg = 90\n"},
    {"nan.ini", "[station]\ntire_stiffness_N_per_m = nan\n"},
    {"inf.ini", "[station]\narm_length_m = inf\n"},
    {"garbage.ini", "[station]\nsprung_mass_kg = 2000kg\n"},
    {"emptyval.ini", "[station]\nsprung_mass_kg =\n"},
    {"noeq.ini", "[station]\nsprung_mass_kg 2000\n"},
    {"unksec.ini", "[statoin]\nsprung_mass_kg = 2000\n"},
    {"badenum.ini", STATION "[analytic]\nintegrator = euler\n"},
    {"missingkey.ini", "[station]\nsprung_mass_kg = 2000\n"},
    {"inertia.ini", STATION "pitch_inertia_kgm2 = 4000\n"},
    {"step.ini", STATION "[mbd]\nstep = fixed\nstep_s = 3e-5\n"},
    {"csvref.ini", STATION "[run]\nduration_s = 1\n[terrain]\nprofile = csv\nfile = nonmono.csv\n"},
    {"csvnofile.ini", STATION "[terrain]\nprofile = csv\n"},
    /* terrain profiles */
    {"nonmono.csv", "x_m,z_m\n0,0\n1,0.1\n0.5,0\n"},
    {"few.csv", "x_m,z_m\n0,0\n1\n"},
    {"extra.csv", "x_m,z_m\n0,0,0\n1,0\n"},
    {"single.csv", "x_m,z_m\n0,0\n"},
    {"short.csv", "x_m,z_m\n0,0\n10,0\n"},
    {"nohdr.csv", "0,0\n10,0\n"},
    {"tnan.csv", "x_m,z_m\n0,0\n1,nan\n2,0\n"},
    {"tinf.csv", "x_m,z_m\n0,0\n1,-inf\n2,0\n"},
    {"tgarbage.csv", "x_m,z_m\n0,0\n1.5abc,0\n"},
    {"tempty.csv", ""},
    /* traces */
    {"A.csv", "t_s,a\n0,1\n0.1,2\n0.2,3\n0.3,4\n0.4,5\n0.5,6\n"},
    {"B.csv", "t_s,b\n0,1\n0.1,2\n0.2,3\n0.3,4\n0.4,5\n0.5,6\n"},
    {"Bt.csv", "t_s,a\n0,1\n0.1,2\n0.1,3\n0.3,4\n"},
    {"Bn.csv", "t_s,a\n0,1\n0.1,NaN\n0.2,3\n0.3,4\n"},
    {"Bi.csv", "t_s,a\n0,1\n0.1,2\n0.2,Inf\n0.3,4\n"},
    {"Bf.csv", "t_s,a\n0,1\n0.1\n0.2,3\n0.3,4\n"},
    {"B1.csv", "t_s,a\n0,1\n"},
    {"Bg.csv", "t_s,a\n0,1\n0.1,2x\n"},
    {"Bnohdr.csv", "0,1\n0.1,2\n0.2,3\n"},
    {"Bdup.csv", "t_s,a,a\n0,1,1\n0.1,2,2\n"},
    {"Bempty.csv", ""},
    {"Blate.csv", "t_s,a\n10,1\n10.1,2\n10.2,3\n10.3,4\n10.4,5\n"},
    {"Ameta.csv", "# exported by a solver\nt_s,a\n0,1\n0.1,2\n0.2,3\n0.3,4\n0.4,5\n0.5,6\n"},
    {"Bz.csv", "t_s,a,z_m\n0,1,0\n0.1,2,0\n0.2,3,0\n0.3,4,0\n0.4,5,0\n0.5,6,0\n"},
};

static void make_fixtures(void) {
  char p[4400];
  for (size_t i = 0; i < sizeof fixtures / sizeof fixtures[0]; i++) {
    snprintf(p, sizeof p, "%s/%s", T, fixtures[i].name);
    assert_int_equal(hx_write_str(p, fixtures[i].text), 0);
  }
  /* binary: an ELF-like header with NUL bytes */
  static const unsigned char bin[64] = {0x7f, 'E', 'L', 'F', 2,    1,    1,    0,   0,    0,
                                        0,    0,   0,   0,   0,    0,    3,    0,   0x3e, 0,
                                        1,    0,   0,   0,   0x10, 0x20, 0xff, 0xfe};
  const char *bins[] = {"binary.ini", "tbinary.csv", "Bbinary.csv"};
  for (int i = 0; i < 3; i++) {
    snprintf(p, sizeof p, "%s/%s", T, bins[i]);
    assert_int_equal(hx_write(p, bin, sizeof bin), 0);
  }
  /* 2 GiB sparse files: no data block is written */
  const char *sparse[] = {"sparse.ini", "tsparse.csv", "Bsparse.csv"};
  for (int i = 0; i < 3; i++) {
    snprintf(p, sizeof p, "%s/%s", T, sparse[i]);
    int fd = open(p, O_WRONLY | O_CREAT | O_TRUNC, 0666);
    assert_true(fd >= 0);
    assert_int_equal(ftruncate(fd, 2147483648LL), 0);
    close(fd);
  }
  /* a line of 1 MB (1 000 000 bytes: the config file stays under its 1 MiB limit, so the line
   * limit is what refuses it); the trace's line is 1 MiB + 10 bytes, over its 1 MiB limit */
  size_t big = 1100000;
  char *b = malloc(big + 64);
  assert_non_null(b);
  int k = snprintf(b, 64, "[station]\n# ");
  memset(b + k, 'x', 1000000 - 2);
  strcpy(b + k + 1000000 - 2, "\n");
  snprintf(p, sizeof p, "%s/longline.ini", T);
  assert_int_equal(hx_write_str(p, b), 0);
  k = snprintf(b, 64, "x_m,z_m\n0,");
  memset(b + k, '0', 1000000);
  strcpy(b + k + 1000000, "\n100,0\n");
  snprintf(p, sizeof p, "%s/tlong.csv", T);
  assert_int_equal(hx_write_str(p, b), 0);
  k = snprintf(b, 64, "t_s,a\n0,");
  memset(b + k, '1', 1048586);
  strcpy(b + k + 1048586, "\n1,0\n");
  snprintf(p, sizeof p, "%s/Blong.csv", T);
  assert_int_equal(hx_write_str(p, b), 0);
  free(b);
  /* paths that are directories */
  const char *dirs[] = {"cfgdir.ini", "tdir.csv", "Bdir.csv", "o-dir"};
  for (int i = 0; i < 4; i++) {
    snprintf(p, sizeof p, "%s/%s", T, dirs[i]);
    assert_int_equal(mkdir(p, 0777), 0);
  }
  /* the existing output directory and file, which a failed run must leave as they are */
  snprintf(p, sizeof p, "%s/o-dir/marker.txt", T);
  assert_int_equal(hx_write_str(p, "from an earlier run\n"), 0);
  /* an earlier run's folder is pitchx's own: its manifest lists what it holds */
  snprintf(p, sizeof p, "%s/o-dir/.pitchx-manifest", T);
  assert_int_equal(hx_write_str(p, "command: pitchx compare\nentry: marker.txt\n"), 0);
  snprintf(p, sizeof p, "%s/o-file.csv", T);
  assert_int_equal(hx_write_str(p, "t_s,terrain_m\n0,0\n"), 0);
}

/* ---------------------------------------------------------------- the table */

typedef struct row {
  const char *what;      /* the kind of bad input */
  const char *args;      /* after the binary; cwd is the scratch tree */
  char out;              /* --out appended: 'N' a new path, 'D' the existing dir, 'F' the existing
                            file, '-' none (the default output path must not appear either) */
  const char *expect[6]; /* substrings of the error line */
} row;

#define SIM "simulate paper-knm --set run.duration_s=1 "
#define CSV                                                                                        \
  "simulate paper-knm --set run.duration_s=1 --set terrain.profile=csv --set terrain.file="
#define CMP "compare A.csv "

static const row rows[] = {
    /* config files */
    {"empty config file",
     "simulate empty.ini",
     'N',
     {"empty.ini: the file is empty", "accepted: an INI file", "sprung_mass_kg"}},
    {"binary config file", "simulate binary.ini", 'N', {"binary.ini:1:", "accepted:"}},
    {"key before any section",
     "simulate nosection.ini",
     'N',
     {"nosection.ini:1", "sprung_mass_kg", "accepted"}},
    {"duplicate key", "simulate dup.ini", 'F', {"dup.ini:11", "sprung_mass_kg", "line 2"}},
    {"key in the wrong section",
     "simulate wrongsec.ini",
     'N',
     {"wrongsec.ini:12", "[run] speed_kmh", "belongs in [terrain]", "accepted in [run]"}},
    {"unit typo in a key name",
     "simulate typo.ini",
     'N',
     {"typo.ini:2", "sprung_mass_g", "did you mean 'sprung_mass_kg'", "accepted in [station]"}},
    {"negative mass",
     "simulate negmass.ini",
     'N',
     {"negmass.ini:2", "sprung_mass_kg", "read '-2000'",
      "accepted: a finite number in [1, 1e+07] (kg)"}},
    {"zero mass",
     "simulate zeromass.ini",
     'N',
     {"zeromass.ini:2", "unsprung_mass_kg", "read '0'", "in [0.1, 1e+06] (kg)"}},
    {"rebound angle 90 deg",
     "simulate angle90.ini",
     'N',
     {"angle90.ini:2", "rebound_angle_deg", "read '90'", "(0, 90) (deg)"}},
    {"NaN in a config",
     "simulate nan.ini",
     'N',
     {"nan.ini:2", "tire_stiffness_N_per_m", "read 'nan'", "accepted: a finite number"}},
    {"Inf in a config",
     "simulate inf.ini",
     'N',
     {"inf.ini:2", "arm_length_m", "read 'inf'", "accepted: a finite number"}},
    {"trailing garbage (2000kg)",
     "simulate garbage.ini",
     'N',
     {"garbage.ini:2", "read '2000kg'", "trailing text 'kg'",
      "accepted: a finite number in [1, 1e+07]"}},
    {"empty value", "simulate emptyval.ini", 'N', {"emptyval.ini:2", "sprung_mass_kg", "accepted"}},
    {"line without '='", "simulate noeq.ini", 'N', {"noeq.ini:2", "accepted"}},
    {"unknown section", "simulate unksec.ini", 'N', {"unksec.ini:1", "statoin", "station"}},
    {"enumeration not in the list",
     "simulate badenum.ini",
     'N',
     {"badenum.ini:12", "integrator", "euler", "cvode-bdf", "rk4"}},
    {"required keys missing",
     "simulate missingkey.ini",
     'N',
     {"missingkey.ini", "unsprung_mass_kg", "pivot_drop_m"}},
    {"pitch inertia below m (L/2)^2",
     "simulate inertia.ini",
     'N',
     {"inertia.ini:11", "pitch_inertia_kgm2", "read '4000'", "4500"}},
    {"a fixed step_s that does not divide 1/output_hz",
     "simulate step.ini",
     'N',
     {"step.ini:13", "step_s", "read '3e-5'", "(33 steps)", "(34 steps)"}},
    {"config line of 1 MB", "simulate longline.ini", 'N', {"longline.ini:2", "4096"}},
    {"config 2 GiB sparse file",
     "simulate sparse.ini",
     'N',
     {"sparse.ini", "2147483648", "1048576", "accepted"}},
    {"config path is a directory",
     "simulate cfgdir.ini",
     'N',
     {"cfgdir.ini", "is a directory", "accepted"}},
    {"config file missing",
     "simulate nosuch.ini",
     'N',
     {"nosuch.ini", "cannot open", "No such file", "accepted"}},
    {"unknown preset",
     "simulate paper-nm",
     'N',
     {"'paper-nm'", "no such preset", "accepted presets: paper, paper-knm"}},
    {"apg run longer than the course",
     "simulate paper-knm --set run.duration_s=60",
     'N',
     {"304.65 m", "60 s at 20 km/h", "54.837 s"}},
    /* --set */
    {"--set without '='",
     SIM "--set station.sprung_mass_kg",
     'N',
     {"--set #2", "read 'station.sprung_mass_kg'", "accepted: section.key=value"}},
    {"--set of an unknown key",
     SIM "--set station.sprung_mas_kg=1",
     'N',
     {"--set #2", "sprung_mas_kg", "did you mean 'sprung_mass_kg'"}},
    {"--set of an unknown section",
     "simulate paper-knm --set statoin.sprung_mass_kg=1",
     'N',
     {"--set #1", "statoin", "accepted"}},
    {"--set negative mass",
     "simulate paper-knm --set station.sprung_mass_kg=-5",
     'N',
     {"--set #1", "read '-5'", "accepted: a finite number in [1, 1e+07] (kg)"}},
    {"--set rebound angle 0",
     "simulate paper-knm --set station.rebound_angle_deg=0",
     'N',
     {"--set #1", "rebound_angle_deg", "read '0'", "(0, 90)"}},
    {"--set NaN",
     "simulate paper-knm --set station.pivot_drop_m=NaN",
     'N',
     {"--set #1", "pivot_drop_m", "read 'NaN'", "finite"}},
    {"--set trailing garbage",
     "simulate paper-knm --set run.duration_s=1s",
     'N',
     {"--set #1", "duration_s", "read '1s'", "accepted"}},
    {"--set inertia below the bound",
     "simulate paper-knm --set station.pitch_inertia_kgm2=4499",
     'N',
     {"--set #1", "read '4499'", "m (L/2)^2 = 4500"}},
    {"--set a fixed step_s that does not divide",
     "simulate paper-knm --set mbd.step=fixed --set mbd.step_s=0.0003",
     'N',
     {"--set #2", "step_s", "read '0.0003'", "(3 steps)", "(4 steps)"}},
    /* command line */
    {"unknown option",
     "simulate paper-knm --bogus",
     'N',
     {"pitchx simulate: unknown option '--bogus'", "accepted: --set"}},
    {"missing operand", "simulate", 'N', {"pitchx simulate: missing operand", "CONFIG"}},
    {"extra operand", "run paper-knm paper", 'D', {"pitchx run: unexpected operand 'paper'"}},
    {"bad --model",
     "simulate paper-knm --model adams",
     'N',
     {"--model: read 'adams'", "accepted: analytic, ode"}},
    {"option without its value", "simulate paper-knm --set", '-', {"'--set' needs a value"}},
    {"unknown command",
     "simluate paper-knm",
     'N',
     {"unknown command 'simluate'", "accepted:", "simulate"}},
    {"bad config for run", "run garbage.ini", 'D', {"garbage.ini:2", "read '2000kg'"}},
    /* issue 22: no engine simulates the crane payload yet, so none may run without it */
    {"payload preset before any engine runs it",
     "run paper-payload",
     'D',
     {"preset paper-payload:19: [payload] mass_kg: read '500'", "no engine simulates"}},
    {"payload by --set, out of range",
     "simulate paper-knm --set payload.cable_length_m=0",
     'N',
     {"--set #1", "[payload] cable_length_m", "read '0'", "[0.01, 100] (m)"}},
    {"bad --set for paper",
     "paper --set station.sprung_mass_kg=0",
     'D',
     {"--set #1", "sprung_mass_kg", "read '0'"}},
    /* terrain CSV */
    {"terrain x not increasing",
     CSV "nonmono.csv",
     'N',
     {"nonmono.csv:4:1", "x_m 0.5", "accepted: x strictly increasing"}},
    {"terrain x not increasing, file named in a config",
     "simulate csvref.ini",
     'N',
     {"nonmono.csv:4:1", "accepted: x strictly increasing"}},
    {"terrain row with too few fields",
     CSV "few.csv",
     'N',
     {"few.csv:3:", "too few fields", "accepted: 2 fields x_m,z_m"}},
    {"terrain row with too many fields", CSV "extra.csv", 'N', {"extra.csv:2:", "accepted"}},
    {"terrain single row", CSV "single.csv", 'N', {"single.csv:2", "accepted: at least 2 rows"}},
    {"terrain shorter than the run",
     CSV "short.csv --set run.duration_s=3",
     'N',
     {"short.csv", "covers 10 m", "needs 16.6667 m", "1.800 s"}},
    {"terrain without header",
     CSV "nohdr.csv",
     'N',
     {"nohdr.csv:1:1", "'0,0'", "accepted: exactly the header x_m,z_m"}},
    {"terrain NaN", CSV "tnan.csv", 'N', {"tnan.csv:3:", "nan", "accepted"}},
    {"terrain -Inf", CSV "tinf.csv", 'N', {"tinf.csv:3:", "inf", "accepted"}},
    {"terrain trailing garbage",
     CSV "tgarbage.csv",
     'N',
     {"tgarbage.csv:3:", "1.5abc", "trailing garbage", "accepted"}},
    {"terrain empty file", CSV "tempty.csv", 'N', {"tempty.csv", "accepted"}},
    {"terrain binary file", CSV "tbinary.csv", 'N', {"tbinary.csv:1:", "accepted"}},
    {"terrain 2 GiB sparse file",
     CSV "tsparse.csv",
     'N',
     {"tsparse.csv", "2147483648", "268435456"}},
    {"terrain line of 1 MB", CSV "tlong.csv", 'N', {"tlong.csv:2:", "4096"}},
    {"terrain path is a directory", CSV "tdir.csv", 'N', {"tdir.csv", "is a directory"}},
    {"terrain file missing", CSV "tnosuch.csv", 'N', {"tnosuch.csv", "No such file"}},
    {"profile = csv without file",
     "simulate csvnofile.ini",
     'N',
     {"csvnofile.ini", "[terrain] file: missing", "accepted"}},
    /* compared traces */
    {"compare: no common column",
     CMP "B.csv",
     'D',
     {"B.csv:1 (t_s, b)", "A.csv:1 (t_s, a)", "accepted: equal names, or a map"}},
    {"compare: a gated column the reference lacks, its header on line 2",
     "compare Ameta.csv Bz.csv --gate z_m:rms=0.01",
     'D',
     {"gated channel 'z_m'", "the reference Ameta.csv:2 (its columns: t_s, a)",
      "accepted: a channel both traces have"}},
    {"compare: --map to a missing column",
     CMP "A.csv --map a=zz",
     'D',
     {"'a=zz'", "no column 'zz'", "t_s, a"}},
    {"compare: time not increasing",
     CMP "Bt.csv",
     'D',
     {"Bt.csv:4:1", "accepted: strictly increasing time"}},
    {"compare: NaN", CMP "Bn.csv", 'D', {"Bn.csv:3:5", "'NaN'", "accepted: finite"}},
    {"compare: Inf", CMP "Bi.csv", 'D', {"Bi.csv:4:5", "'Inf'", "accepted: finite"}},
    {"compare: row with too few fields", CMP "Bf.csv", 'D', {"Bf.csv:3:", "accepted: exactly"}},
    {"compare: single row", CMP "B1.csv", 'D', {"B1.csv:2", "accepted: at least 2 rows"}},
    {"compare: trailing garbage", CMP "Bg.csv", 'D', {"Bg.csv:3:5", "'2x'", "accepted"}},
    {"compare: no header", CMP "Bnohdr.csv", 'D', {"Bnohdr.csv:1", "header", "accepted"}},
    {"compare: duplicate column", CMP "Bdup.csv", 'D', {"Bdup.csv:1", "'a'", "accepted"}},
    {"compare: empty file", CMP "Bempty.csv", 'D', {"Bempty.csv", "accepted"}},
    {"compare: binary file", CMP "Bbinary.csv", 'D', {"Bbinary.csv:1", "accepted"}},
    {"compare: 2 GiB sparse file",
     CMP "Bsparse.csv",
     'D',
     {"Bsparse.csv", "2147483648", "536870912"}},
    {"compare: line of 1 MiB + 10", CMP "Blong.csv", 'D', {"Blong.csv:2", "1048576"}},
    {"compare: path is a directory", CMP "Bdir.csv", 'D', {"Bdir.csv", "is a directory"}},
    {"compare: missing file", CMP "Bnosuch.csv", 'D', {"Bnosuch.csv", "No such file"}},
    {"compare: missing operand", "compare A.csv", 'D', {"pitchx compare: missing operand"}},
    {"compare: no common window", CMP "Blate.csv", 'D', {"accepted"}},
    {"compare: bad number option",
     CMP "A.csv --from 1x",
     'D',
     {"--from: read '1x'", "accepted: a finite number"}},
    {"compare: --set without --config",
     CMP "A.csv --set compare.start_s=1",
     'D',
     {"--set needs --config"}},
};

/* ---------------------------------------------------------------- running a row */

static int check_row(const row *r, int idx) {
  static hx_proc p;
  memset(&p, 0, sizeof p);
  hx_args(&p, r->args, T);
  const char *outs = r->out == 'N' ? "o-new" : r->out == 'D' ? "o-dir" : "o-file.csv";
  if (r->out != '-') {
    hx_arg(&p, "--out");
    hx_arg(&p, outs);
  }
  p.cwd = T;
  p.timeout_s = 60;
  char *before = hx_snapshot(T);
  hx_run(&p);
  char *after = hx_snapshot(T);
  char last[4096];
  int nerr = hx_error_lines(&p, last, sizeof last);
  int bad = 0;
  printf("[%2d] %-44s exit %d: %s\n", idx, r->what, p.code, last);
#define FAIL(...)                                                                                  \
  do {                                                                                             \
    printf("     FAIL: " __VA_ARGS__);                                                             \
    printf("\n");                                                                                  \
    bad = 1;                                                                                       \
  } while (0)
  if (p.timed_out) FAIL("timed out");
  if (!p.exited) FAIL("killed by signal %d", p.sig);
  if (p.code != 2) FAIL("exit status %d, expected 2", p.code);
  if (p.out[0]) FAIL("stdout not empty: '%.200s'", p.out);
  if (nerr != 1) FAIL("%d non-note lines on stderr (or a note after the error): '%s'", nerr, p.err);
  size_t n = strlen(p.err);
  if (n == 0 || p.err[n - 1] != '\n') FAIL("stderr does not end with a newline");
  if (strncmp(last, "pitchx", 6) != 0) FAIL("the error line does not start with 'pitchx'");
  for (const unsigned char *c = (const unsigned char *)last; *c; c++)
    if (*c < 0x20 || *c == 0x7f) {
      FAIL("control byte 0x%02x in the error line", *c);
      break;
    }
  for (int k = 0; k < 6 && r->expect[k]; k++)
    if (!strstr(last, r->expect[k])) FAIL("'%s' missing from the error line", r->expect[k]);
  if (hx_snapshot_diff(before, after)) FAIL("the scratch tree changed (lines above)");
  char newp[4200];
  snprintf(newp, sizeof newp, "%s/o-new", T);
  if (r->out == 'N' && hx_exists(newp)) FAIL("o-new exists");
  free(before);
  free(after);
  return bad;
}

static void bad_inputs(void **state) {
  (void)state;
  int nrows = (int)(sizeof rows / sizeof rows[0]);
  int failed = 0;
  for (int i = 0; i < nrows; i++)
    failed += check_row(&rows[i], i + 1);
  printf("%d rows, %d failed\n", nrows, failed);
  assert_true(nrows >= 30);
  assert_int_equal(failed, 0);
}

static int setup(void **state) {
  (void)state;
  snprintf(T, sizeof T, "%s/bad", hx_scratch());
  if (mkdir(T, 0777) != 0) return -1;
  make_fixtures();
  return 0;
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(bad_inputs)};
  return cmocka_run_group_tests(tests, setup, NULL);
}
