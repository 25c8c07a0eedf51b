/* The key table's default column (cfg_key_default) against what the reader uses: for every key
 * cfg_visit lists, a config that leaves the key out is loaded and the value the reader produced
 * must read as the table's default (a required key, whose default is "", must be refused
 * naming it); and docs/config.md's tables list the same keys with the same defaults (skipped
 * when the page is missing). Public config.h API only. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* [station] of paper-knm: the required keys, one a line */
static const char *const STATION[] = {"sprung_mass_kg = 2e3",
                                      "unsprung_mass_kg = 250",
                                      "tire_stiffness_N_per_m = 8e6",
                                      "torsion_stiffness_Nm_per_rad = 10050",
                                      "torsion_damping_Nms_per_rad = 1000",
                                      "hinge_to_station_m = 3",
                                      "arm_length_m = .35",
                                      "rebound_angle_deg = 42",
                                      "pivot_drop_m = 0.25"};
#define NSTATION (sizeof STATION / sizeof STATION[0])

/* [recoil] of paper-recoil, an optional section: given, so that cfg_visit lists its keys; all
 * but elevation_deg are required within it */
static const char *const RECOIL[] = {
    "fire_time_s = 2",    "rise_s = 0.005",     "duration_s = 0.04", "peak_force_N = 2e5",
    "trunnion_x_m = 1.5", "trunnion_z_m = 1.2", "elevation_deg = 0"};
#define NRECOIL (sizeof RECOIL / sizeof RECOIL[0])
#define NRECOIL_REQUIRED 6

typedef struct key_row {
  char section[32], key[64], value[4200];
  int is_default, required;
} key_row;

typedef struct key_list {
  int n;
  key_row row[CFG_MAX_KEYS];
} key_list;

static void list_key(void *user, const char *section, const char *key, const char *value,
                     int is_default) {
  key_list *l = user;
  assert_true(l->n < CFG_MAX_KEYS);
  key_row *r = &l->row[l->n++];
  snprintf(r->section, sizeof r->section, "%s", section);
  snprintf(r->key, sizeof r->key, "%s", key);
  snprintf(r->value, sizeof r->value, "%s", value);
  r->is_default = is_default;
}

/* the INI of the required station keys and a [recoil] section, less the line of key (when
 * it is one of them) */
static void ini_without(const char *section, const char *key, char *ini, size_t n) {
  snprintf(ini, n, "[station]\n");
  size_t klen = strlen(key);
  for (size_t i = 0; i < NSTATION + NRECOIL; i++) {
    const char *line = i < NSTATION ? STATION[i] : RECOIL[i - NSTATION];
    size_t used = strlen(ini);
    /* the strut chosen, so that cfg_visit lists the [hydrogas] keys too (a torsion bar leaves
       them out while at their defaults); in [station], before the [recoil] section */
    if (i == NSTATION && strcmp(key, "suspension") != 0)
      snprintf(ini + used, n - used, "suspension = hydrogas\n");
    used = strlen(ini);
    if (i == NSTATION) snprintf(ini + used, n - used, "[recoil]\n");
    int in = !strcmp(section, i < NSTATION ? "station" : "recoil");
    if (in && !strncmp(line, key, klen) && line[klen] == ' ') continue;
    used = strlen(ini);
    snprintf(ini + used, n - used, "%s\n", line);
  }
}

/* a value as text equals a default as text: numerically for numbers, else as text */
static int same_value(const char *section, const char *key, const char *value, const char *def) {
  if (!cfg_key_is_number(section, key)) return strcmp(value, def) == 0;
  char *e1 = NULL, *e2 = NULL;
  double v = strtod(value, &e1), d = strtod(def, &e2);
  return *value && *def && !*e1 && !*e2 && v == d;
}

/* every key of the table, each left out once: the reader's value is the table's default */
static void table_default_is_the_readers(void **state) {
  key_list *all = *state;
  static char ini[4096];
  static key_list got;
  px_err e = {0};
  cfg_config c;
  assert_true(all->n > 60);
  for (int i = 0; i < all->n; i++) {
    key_row *r = &all->row[i];
    const char *def = cfg_key_default(r->section, r->key);
    if (!def) fail_msg("[%s] %s: not in the key table (cfg_key_default)", r->section, r->key);
    ini_without(r->section, r->key, ini, sizeof ini);
    int st = cfg_load_buffer("keytable.ini", ini, strlen(ini), NULL, 0, &c, &e);
    if (st) { /* refused without it: required, and said so */
      assert_int_equal(st, PX_EINPUT);
      if (def[0]) fail_msg("[%s] %s: required, yet its default is '%s'", r->section, r->key, def);
      if (!strstr(e.msg, r->key))
        fail_msg("[%s] %s: refused without naming it: %s", r->section, r->key, e.msg);
      r->required = 1;
      continue;
    }
    if (!strcmp(r->key, "suspension")) { /* left out: a torsion bar, which lists no strut */
      assert_string_equal(def, "torsion");
      assert_int_equal(c.vehicle.station[0].element, CFG_ELEMENT_TORSION_BAR);
      continue;
    }
    got.n = 0;
    cfg_visit(&c, list_key, &got);
    assert_int_equal(got.n, all->n);
    const key_row *g = &got.row[i];
    assert_string_equal(g->key, r->key);
    if (!g->is_default) fail_msg("[%s] %s: left out, but not a default", r->section, r->key);
    if (!strcmp(r->key, "pitch_inertia_kgm2")) { /* derived: m L^2 / 3 */
      assert_string_equal(def, "");
      assert_true(strtod(g->value, NULL) ==
                  c.vehicle.hull.m * c.vehicle.station[0].L * c.vehicle.station[0].L / 3.0);
    } else if (!strcmp(r->section, "mujoco") && !strcmp(r->key, "step_s")) {
      /* derived: the table's 1 ms, at most 0.5 ms with the strut this ini chooses */
      assert_string_equal(def, "1e-3");
      assert_true(strtod(g->value, NULL) == 5e-4);
    } else if (!strcmp(r->key, "distance_m")) { /* derived: v duration_s, until the course */
      assert_string_equal(def, "0");            /* decides (0: the whole measured course) */
      assert_true(strtod(g->value, NULL) == c.terrain.speed_kmh / 3.6 * c.run.duration_s);
    } else if (!same_value(r->section, r->key, g->value, def)) {
      fail_msg("[%s] %s: left out, the reader gives '%s'; the key table's default is '%s'",
               r->section, r->key, g->value, def);
    }
  }
  int nreq = 0;
  for (int i = 0; i < all->n; i++)
    nreq += all->row[i].required;
  assert_int_equal(nreq, (int)NSTATION + NRECOIL_REQUIRED);
}

/* "| `key` | accepted | default | meaning |" -> key and default (trimmed); 0: not a row */
static int doc_row(char *line, char **key, char **def) {
  if (strncmp(line, "| `", 3) != 0) return 0;
  char *tick = strchr(line + 3, '`');
  char *acc = tick ? strchr(tick, '|') : NULL;
  char *d = acc ? strchr(acc + 1, '|') : NULL;
  char *end = d ? strchr(d + 1, '|') : NULL;
  if (!end) return 0;
  *tick = *end = '\0';
  for (d++; *d == ' ';)
    d++;
  for (char *e = d + strlen(d); e > d && e[-1] == ' ';)
    *--e = '\0';
  *key = line + 3;
  *def = d;
  return 1;
}

static int find_row(const key_list *l, const char *section, const char *key) {
  for (int i = 0; i < l->n; i++)
    if (!strcmp(l->row[i].section, section) && !strcmp(l->row[i].key, key)) return i;
  return -1;
}

/* docs/config.md: a row per key of the table, once, under its section, with its default */
static void doc_lists_the_table(void **state) {
  key_list *all = *state;
  FILE *f = fopen(PITCHX_SOURCE_DIR "/docs/config.md", "r");
  if (!f) skip();
  char line[8192], section[64] = "";
  int seen[CFG_MAX_KEYS] = {0}, rows = 0;
  table_default_is_the_readers(state); /* sets required */
  while (fgets(line, sizeof line, f)) {
    char *key, *def;
    if (sscanf(line, "### [%63[a-z]]", section) == 1 || !section[0] || !doc_row(line, &key, &def))
      continue;
    int i = find_row(all, section, key);
    if (i < 0 && !strcmp(section, "payload")) { /* an optional section: not listed without it */
      const char *tdef = cfg_key_default(section, key);
      if (!tdef) fail_msg("docs/config.md: [%s] %s is not a key of the table", section, key);
      if (tdef[0] ? !same_value(section, key, def, tdef) : strcmp(def, "**required**") != 0)
        fail_msg("docs/config.md: [%s] %s has the default '%s'; the key table's is '%s'", section,
                 key, def, tdef);
      continue;
    }
    rows++;
    if (i < 0) fail_msg("docs/config.md: [%s] %s is not a key of the table", section, key);
    seen[i]++;
    const key_row *r = &all->row[i];
    const char *tdef = cfg_key_default(section, key);
    if (r->required ? strcmp(def, "**required**") != 0
        : !tdef[0]  ? strcmp(def, "—") != 0 && strcmp(def, "(none)") != 0
                    : !same_value(section, key, def, tdef))
      fail_msg("docs/config.md: [%s] %s has the default '%s'; the key table's is '%s'%s", section,
               key, def, tdef, r->required ? " (required)" : "");
  }
  fclose(f);
  for (int i = 0; i < all->n; i++)
    if (seen[i] != 1)
      fail_msg("docs/config.md: [%s] %s has %d rows; accepted: 1", all->row[i].section,
               all->row[i].key, seen[i]);
  assert_int_equal(rows, all->n);
}

/* the table's keys, in cfg_visit order, from a config of the required keys and a [recoil]
 * section (without one, cfg_visit leaves [recoil] out: checked here too) */
static int setup(void **state) {
  static key_list all;
  static char ini[4096];
  cfg_config c;
  px_err e = {0};
  ini_without("", "", ini, sizeof ini);
  if (cfg_load_buffer("keytable.ini", ini, strlen(ini), NULL, 0, &c, &e)) {
    fprintf(stderr, "setup: %s\n", e.msg);
    return -1;
  }
  all.n = 0;
  cfg_visit(&c, list_key, &all);
  *state = &all;
  static key_list bare;
  bare.n = 0;
  if (cfg_load_buffer("bare.ini", ini, strstr(ini, "[recoil]") - ini, NULL, 0, &c, &e) ||
      c.vehicle.nload != 0) {
    fprintf(stderr, "setup: without [recoil]: %s\n", e.msg);
    return -1;
  }
  cfg_visit(&c, list_key, &bare);
  for (int i = 0; i < bare.n; i++)
    if (!strcmp(bare.row[i].section, "recoil")) return -1;
  if (bare.n + (int)NRECOIL != all.n) return -1;
  return 0;
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(table_default_is_the_readers),
                                     cmocka_unit_test(doc_lists_the_table)};
  return cmocka_run_group_tests(tests, setup, NULL);
}
