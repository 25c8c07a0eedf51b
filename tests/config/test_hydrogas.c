/* [station] suspension and [hydrogas] (issue 22): the preset paper-hsu holds the unit;
 * a torsion bar lists neither the strut's keys nor suspension (its outputs unchanged); the
 * load-time refusals of a strut that empties its gas, passes through zero length, or cannot
 * hold the static load in the arm's range, each one line at file:line, key, value read and what
 * is accepted. Expected figures are the issue's, typed here. Public config.h API only. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void near(double got, double want, double rel) {
  if (!(fabs(got - want) <= rel * fabs(want))) fail_msg("got %.17g, want %.17g", got, want);
}

static void preset_paper_hsu(void **state) {
  (void)state;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-hsu", &c, &e), PX_OK);
  const cfg_station *s = &c.vehicle.station[0];
  assert_int_equal(s->element, CFG_ELEMENT_HYDROGAS);
  const cfg_hydrogas *g = &s->hg;
  assert_true(g->A == 1.9635e-3 && g->V0 == 3.0e-4 && g->p0 == 2.5e6 && g->n == 1.4);
  assert_true(g->patm == 101325.0 && g->c_lin == 4000.0 && g->K_comp == 5e4 && g->K_reb == 1.5e5);
  assert_true(g->r == 0.25 && g->cx == -0.55 && g->cz == 0.35);
  near(g->delta, 2.0 * M_PI / 3.0, 1e-15);
  /* paper-knm's station otherwise */
  assert_true(s->kt == 8e6 && s->L == 3.0 && s->Lt == 0.35 && s->d == 0.25 && s->m1 == 250.0);
  /* the l0 = 0.6372 m, from the config's geometry */
  near(cfg_hydrogas_length(g, s->alpha, 0.0), 0.6372, 5e-5);
  cfg_hg_scan sc;
  cfg_hydrogas_scan(&c.vehicle, &sc);
  assert_true(sc.V_min > 0.0 && sc.l_min > 0.0);
  /* the load-time estimate of the static point (theta = 0): near the 0.2601 rad */
  assert_true(fabs(sc.phi_static - 0.2601) < 0.01);
  assert_int_equal(cfg_check_vehicle("t", &c.vehicle, &e), PX_OK);
}

static int lists_key(const cfg_config *c, const char *section, const char *key);

typedef struct seen {
  const char *section, *key;
  int n;
} seen;
static void count(void *user, const char *section, const char *key, const char *v, int d) {
  (void)v, (void)d;
  seen *s = user;
  if (!strcmp(section, s->section) && (!s->key || !strcmp(key, s->key))) s->n++;
}
static int lists_key(const cfg_config *c, const char *section, const char *key) {
  seen s = {section, key, 0};
  cfg_visit(c, count, &s);
  return s.n;
}

static void torsion_lists_no_strut(void **state) {
  (void)state;
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_preset("paper-knm", &c, &e), PX_OK);
  assert_int_equal(c.vehicle.station[0].element, CFG_ELEMENT_TORSION_BAR);
  assert_int_equal(lists_key(&c, "station", "suspension"), 0);
  assert_int_equal(lists_key(&c, "hydrogas", NULL), 0);
  assert_int_equal(c.nwarnings, 1); /* the assumed inertia only */
  /* given, it is listed; a [hydrogas] key with a torsion bar is said to be unused */
  const char *sets[] = {"station.suspension=torsion", "hydrogas.gas_volume_m3=4e-4"};
  assert_int_equal(cfg_load("paper-knm", sets, 2, &c, &e), PX_OK);
  assert_int_equal(lists_key(&c, "station", "suspension"), 1);
  assert_int_equal(lists_key(&c, "hydrogas", NULL), 1);
  assert_int_equal(c.nwarnings, 2);
  assert_non_null(strstr(c.warnings[0], "gas_volume_m3 given with station.suspension = torsion"));
  /* the strut lists all its keys */
  assert_int_equal(cfg_preset("paper-hsu", &c, &e), PX_OK);
  assert_int_equal(lists_key(&c, "hydrogas", NULL), 13);
}

static void refused2(const char *set, const char *set2, const char *want1, const char *want2) {
  cfg_config c;
  px_err e = {0};
  const char *sets[] = {set, set2};
  assert_int_equal(cfg_load("paper-hsu", sets, set2 ? 2 : 1, &c, &e), PX_EINPUT);
  if (!strstr(e.msg, want1) || !strstr(e.msg, want2) || strchr(e.msg, '\n'))
    fail_msg("%s: %s", set, e.msg);
}

static void refused(const char *set, const char *want1, const char *want2) {
  refused2(set, NULL, want1, want2);
}

static void strut_refusals(void **state) {
  (void)state;
  /* 0.2 L of gas: x at 30 deg is 0.1282 m, A x = 2.516e-4 m^3 > V0 */
  refused("hydrogas.gas_volume_m3=2e-4",
          "--set #1: [hydrogas] gas_volume_m3: read '2e-4': the gas volume reaches V",
          "accepted: V0 > A x_max = 0.0002516 m^3");
  /* the unit over 40 deg: its gas is used up at 36.4 deg */
  refused("hydrogas.arm_travel_deg=40", "[hydrogas] arm_travel_deg: read '40': the gas volume",
          "accepted: V0 > A x_max");
  /* |C - P| = r: the anchors meet where the arm anchor turns onto the hull anchor */
  /* the hull anchor on the arm anchor's circle, where it passes at phi = 0.3 rad:
     r (sin psi, -cos psi), psi = 42 deg + 0.3 rad + 120 deg = 3.1274 rad */
  refused2("hydrogas.hull_anchor_x_m=0.0035397", "hydrogas.hull_anchor_z_m=0.2499747",
           "--set #1: [hydrogas] hull_anchor_x_m: read '0.0035397': the strut passes through "
           "zero length in the arm's range",
           "accepted: anchors r = 0.25 m from the pivot and |C - P| = 0.25 m");
  /* 0.4 MPa of charge: 2263 N m at the end of the range against the load's 2938 N m */
  refused("hydrogas.charge_pressure_Pa=4e5",
          "[hydrogas] charge_pressure_Pa: read '4e5': the static point needs more stroke than "
          "the unit has",
          "accepted: a charge, volume or area");
  /* located in a file: the line of the key to blame */
  static const char ini[] = "[station]\nsprung_mass_kg = 2000\nunsprung_mass_kg = 250\n"
                            "tire_stiffness_N_per_m = 8e6\ntorsion_stiffness_Nm_per_rad = 1e4\n"
                            "torsion_damping_Nms_per_rad = 1000\nhinge_to_station_m = 3\n"
                            "arm_length_m = 0.35\nrebound_angle_deg = 42\npivot_drop_m = 0.25\n"
                            "suspension = hydrogas\n[hydrogas]\ngas_volume_m3 = 1.5e-4\n";
  cfg_config c;
  px_err e = {0};
  assert_int_equal(cfg_load_buffer("s.ini", ini, strlen(ini), NULL, 0, &c, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "s.ini:13: [hydrogas] gas_volume_m3: read '1.5e-4'"));
  /* none of the strut's keys given: the suspension line is blamed */
  const char *sets[] = {"hydrogas.gas_volume_m3=3e-4"};
  char ini2[1024];
  snprintf(ini2, sizeof ini2, "%.*s[hydrogas]\narm_travel_deg = 50\n",
           (int)(strlen(ini) - strlen("[hydrogas]\ngas_volume_m3 = 1.5e-4\n")), ini);
  assert_int_equal(cfg_load_buffer("s.ini", ini2, strlen(ini2), sets, 1, &c, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "--set #1: [hydrogas] gas_volume_m3: read '3e-4'"));
  /* the ranges of the key table */
  refused("hydrogas.polytropic_index=2.5", "--set #1: [hydrogas] polytropic_index: read '2.5'",
          "accepted: a finite number in [1, 2]");
  refused("station.suspension=spring", "[station] suspension: read 'spring'",
          "accepted: one of torsion, hydrogas");
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(preset_paper_hsu),
                                     cmocka_unit_test(torsion_lists_no_strut),
                                     cmocka_unit_test(strut_refusals)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
