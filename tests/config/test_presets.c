/* The presets hold exactly the paper's Section 5 numbers; a file that says the same gives the
 * same config; overrides apply and are validated; the defaults docs/config.md documents are
 * cfg_defaults'; cfg_visit's text reads back to the same config. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static cfg_config a, b;

static void section5(const cfg_vehicle *s, double k) {
  assert_true(s->hull.m == 2000.0);
  assert_true(s->station[0].m1 == 250.0);
  assert_true(s->station[0].alpha == 42.0 * M_PI / 180.0);
  assert_true(s->station[0].k == k);
  assert_true(s->station[0].ct == 1000.0);
  assert_true(s->station[0].kt == 8000e3);
  assert_true(s->station[0].L == 3.0);
  assert_true(s->station[0].Lt == 0.35);
  assert_true(s->station[0].d == 0.25);
  assert_true(s->g == 9.80665);
  assert_true(s->hull.I == 2000.0 * 3.0 * 3.0 / 3.0);
  assert_int_equal(s->hull.I_assumed, 1);
  assert_int_equal(s->station[0].tire, CFG_TIRE_BILATERAL);
}

static void presets(void **state) {
  (void)state;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper", &a, &e), PX_OK);
  section5(&a.vehicle, 10.05);
  assert_string_equal(a.name, "paper");
  assert_string_equal(a.source, "preset paper");
  assert_int_equal(a.terrain.profile, CFG_PROF_APG);
  assert_true(a.terrain.speed_kmh == 20.0 && a.run.duration_s == 30.0);
  assert_int_equal(a.nwarnings, 2);
  assert_non_null(strstr(a.warnings[0], "assumed I = m L^2/3 = 6000 kg m^2"));
  assert_non_null(strstr(a.warnings[1], "likely reading is 10050 N m/rad"));

  assert_int_equal(cfg_load("paper-knm", NULL, 0, &b, &e), PX_OK);
  section5(&b.vehicle, 10.05e3);
  assert_int_equal(b.nwarnings, 1);
  assert_int_equal(cfg_preset("nope", &b, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "accepted presets: paper, paper-knm"));
}

static void file_equals_preset(void **state) {
  (void)state;
  const char text[] = "[terrain]\nspeed_kmh = 20.0\nprofile = apg\n[run]\nduration_s = 30\n"
                      "[station]\nsprung_mass_kg = 2e3\nunsprung_mass_kg = 250\n"
                      "tire_stiffness_N_per_m = 8000000\ntorsion_stiffness_Nm_per_rad = 10050\n"
                      "torsion_damping_Nms_per_rad = 1000\nhinge_to_station_m = 3\n"
                      "arm_length_m = .35\nrebound_angle_deg = 42\npivot_drop_m = 0.25\n";
  px_err e = {0};
  assert_int_equal(cfg_load_buffer("x/paper-knm.ini", text, sizeof text - 1, NULL, 0, &a, &e),
                   PX_OK);
  assert_int_equal(cfg_preset("paper-knm", &b, &e), PX_OK);
  assert_memory_equal(&a.vehicle, &b.vehicle, sizeof a.vehicle);
  assert_memory_equal(&a.terrain, &b.terrain, sizeof a.terrain);
  assert_memory_equal(&a.run, &b.run, sizeof a.run);
  assert_string_equal(a.name, "paper-knm");
}

static void overrides(void **state) {
  (void)state;
  px_err e = {0};
  const char *s[] = {"station.pitch_inertia_kgm2=7000", "station.rebound_angle_deg=30",
                     "analytic.integrator=rk4", "--set-free" /* not reached */};
  assert_int_equal(cfg_load("paper-knm", s, 3, &a, &e), PX_OK);
  assert_true(a.vehicle.hull.I == 7000 && !a.vehicle.hull.I_assumed);
  assert_true(a.vehicle.station[0].alpha == 30 * M_PI / 180);
  assert_int_equal(a.analytic.integrator, CFG_INT_RK4);
  assert_int_equal(a.nwarnings, 0);
  assert_int_equal(cfg_load("paper-knm", s, 4, &a, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "--set #4: read '--set-free'"));
}

/* [station] of paper-knm: the required keys, which have no default */
static const char STATION[] =
    "[station]\nsprung_mass_kg = 2e3\nunsprung_mass_kg = 250\n"
    "tire_stiffness_N_per_m = 8000000\ntorsion_stiffness_Nm_per_rad = 10050\n"
    "torsion_damping_Nms_per_rad = 1000\nhinge_to_station_m = 3\narm_length_m = .35\n"
    "rebound_angle_deg = 42\npivot_drop_m = 0.25\n";

/* The rows "| `key` | accepted | default | meaning |" of docs/config.md under "### [section]",
 * appended to ini as "[section]\nkey = default\n" where a default is documented (not
 * **required**, — or (none)). distance_m is left out: a file gives at most one of duration_s
 * and distance_m. [recoil] is left out: an optional section, which a default would give
 * (cfg_visit lists its keys only when it is given: tests/config/test_keytable.c). Returns the
 * number of rows; *ndefaults counts the defaults appended. */
static int doc_rows(char *ini, size_t n, int *ndefaults) {
  FILE *f = fopen(PITCHX_SOURCE_DIR "/docs/config.md", "r");
  assert_non_null(f);
  char line[4096], section[64] = "";
  int rows = 0;
  *ndefaults = 0;
  while (fgets(line, sizeof line, f)) {
    if (sscanf(line, "### [%63[a-z]]", section) == 1) continue;
    if (strncmp(line, "| `", 3) != 0 || !section[0] || !strcmp(section, "recoil")) continue;
    char *key = line + 3, *tick = strchr(key, '`');
    char *acc = tick ? strchr(tick, '|') : NULL;
    char *def = acc ? strchr(acc + 1, '|') : NULL;
    char *end = def ? strchr(def + 1, '|') : NULL;
    assert_non_null(end);
    *tick = *end = '\0';
    def++;
    while (*def == ' ')
      def++;
    for (char *e = def + strlen(def); e > def && e[-1] == ' ';)
      *--e = '\0';
    /* [payload] is optional and its keys are listed only with it: config_keytable checks its
       rows against the table */
    if (strcmp(section, "payload") == 0) continue;
    rows++;
    if (strcmp(def, "**required**") == 0 || strcmp(def, "—") == 0 || strcmp(def, "(none)") == 0 ||
        strcmp(key, "distance_m") == 0)
      continue;
    size_t used = strlen(ini);
    snprintf(ini + used, n - used, "[%s]\n%s = %s\n", section, key, def);
    (*ndefaults)++;
  }
  fclose(f);
  return rows;
}

static void count_keys(void *user, const char *section, const char *key, const char *value,
                       int is_default) {
  (void)section, (void)key, (void)value, (void)is_default;
  (*(int *)user)++;
}

/* The defaults docs/config.md documents, written into a file, give the config cfg_defaults
 * gives when the file leaves them out; and the page has a row for every key cfg_visit lists. */
static void documented_defaults_are_the_defaults(void **state) {
  (void)state;
  static char ini[32768];
  int ndefaults = 0;
  snprintf(ini, sizeof ini, "%s", STATION);
  int rows = doc_rows(ini, sizeof ini, &ndefaults);
  px_err e = {0};
  if (cfg_load_buffer("docs.ini", ini, strlen(ini), NULL, 0, &a, &e)) fail_msg("%s", e.msg);
  assert_int_equal(cfg_load_buffer("x.ini", STATION, sizeof STATION - 1, NULL, 0, &b, &e), PX_OK);
  const struct {
    const char *name;
    const void *pa, *pb;
    size_t n;
  } sec[] = {{"station", &a.vehicle, &b.vehicle, sizeof a.vehicle},
             {"analytic", &a.analytic, &b.analytic, sizeof a.analytic},
             {"mbd", &a.mbd, &b.mbd, sizeof a.mbd},
             {"terrain", &a.terrain, &b.terrain, sizeof a.terrain},
             {"compare", &a.compare, &b.compare, sizeof a.compare},
             {"ride", &a.ride, &b.ride, sizeof a.ride}};
  for (size_t i = 0; i < sizeof sec / sizeof sec[0]; i++)
    if (memcmp(sec[i].pa, sec[i].pb, sec[i].n) != 0)
      fail_msg("[%s]: a documented default differs from cfg_defaults", sec[i].name);
  /* [run]: given, duration_s also derives distance_m; left out, the course decides later */
  assert_true(a.run.duration_s == b.run.duration_s && a.run.output_hz == b.run.output_hz);
  int nkeys = 0;
  cfg_visit(&a, count_keys, &nkeys);
  assert_int_equal(rows, nkeys);
  assert_true(ndefaults > 40);
}

typedef struct visited {
  int n;
  char sets[CFG_MAX_KEYS][4400];
  const char *ptr[CFG_MAX_KEYS];
  int saw_deg, saw_default_g;
  int nkeys; /* every key visited */
} visited;

static void collect(void *user, const char *section, const char *key, const char *value,
                    int is_default) {
  visited *v = user;
  v->nkeys++;
  if (strcmp(key, "rebound_angle_deg") == 0) v->saw_deg = strcmp(value, "42") == 0;
  if (strcmp(key, "gravity_m_per_s2") == 0) v->saw_default_g = is_default;
  if (strcmp(key, "pitch_inertia_kgm2") == 0 && is_default) return; /* derived */
  if (strcmp(key, "distance_m") == 0 && is_default) return;         /* v duration_s */
  if (!value[0]) return;                                            /* no csv file */
  snprintf(v->sets[v->n], sizeof v->sets[0], "%s.%s=%s", section, key, value);
  v->ptr[v->n] = v->sets[v->n];
  v->n++;
}

/* every visited value, fed back as --set, gives the same config */
static void visit_round_trip(void **state) {
  (void)state;
  visited *v = calloc(1, sizeof *v);
  assert_non_null(v);
  px_err e = {0};
  const char *s[] = {"terrain.profile=iso8608", "terrain.iso_class=e", "mbd.cfm=3.3e-7",
                     "station.rebound_angle_deg=42"};
  assert_int_equal(cfg_load("paper", s, 4, &a, &e), PX_OK);
  cfg_visit(&a, collect, v);
  assert_true(v->saw_deg);
  assert_true(v->saw_default_g);
  assert_int_equal(v->n, v->nkeys - 4); /* less derived I and distance, empty file and gate */
  assert_int_equal(cfg_load("paper", v->ptr, v->n, &b, &e), PX_OK);
  assert_memory_equal(&a.vehicle, &b.vehicle, sizeof a.vehicle);
  assert_memory_equal(&a.run, &b.run, sizeof a.run);
  assert_memory_equal(&a.analytic, &b.analytic, sizeof a.analytic);
  assert_memory_equal(&a.mbd, &b.mbd, sizeof a.mbd);
  assert_memory_equal(&a.terrain, &b.terrain, sizeof a.terrain);
  assert_memory_equal(&a.compare, &b.compare, sizeof a.compare);
  free(v);
}

static void edit_distance(void **state) {
  (void)state;
  assert_int_equal(cfg_edit_distance("kitten", "sitting"), 3);
  assert_int_equal(cfg_edit_distance("", "abc"), 3);
  assert_int_equal(cfg_edit_distance("sprung_mass_g", "sprung_mass_kg"), 1);
  assert_int_equal(cfg_edit_distance("Speed_KMH", "speed_kmh"), 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(presets),          cmocka_unit_test(file_equals_preset),
      cmocka_unit_test(overrides),        cmocka_unit_test(documented_defaults_are_the_defaults),
      cmocka_unit_test(visit_round_trip), cmocka_unit_test(edit_distance),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
