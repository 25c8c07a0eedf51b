/* The validation envelope runs at the global defaults, and they resolve the wheel hop that the
 * KRC courses' steps excite (docs/envelope.md).
 *
 * The case: the base named by examples/sweep-envelope.ini, krc-1in at 25 km/h, 32 m from
 * x = 268 m (4.6 s). Over 276 to 289 m the course's 7 to 8 cm steps within one 5 cm sample
 * drive the wheel hop at +-0.5 rad of arm swing, where the first-order fixed step's error
 * concentrates. Oracles, none of them the compare module's own numbers:
 *  - the base sets no [mbd] key (its own fine fixed step, 6.25e-6 s, is gone with issue 21):
 *    the envelope's 60 cases run at the global defaults, the adaptive, centred ODE step;
 *  - at the defaults the run passes every default gate (exit 0), and the same case at the old
 *    default, mbd.step = fixed (5e-5 s), fails them (exit 1): the case discriminates;
 *  - the NRMSE of theta'' (error RMS over the reference's SD), computed here from the two
 *    traces, is below 1 % at the defaults and above it at the fixed step, and the fixed step's
 *    is more than 10 times the default's (measured 5.60 % against 0.158 %, 35x; the fixed
 *    6.25e-6 s step the base had gives 0.464 % at 12 times the default's engine steps);
 *  - the analytic trace is the same in both runs (only the ODE step changed).
 * The whole envelope at the defaults (all 60 cases, whole courses, about 100 s of CPU) is
 * measured in docs/envelope.md; ctest envelope_all runs it when PITCHX_ENVELOPE=1.
 */
#include "e2e.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#define CASE_SETS                                                                                  \
  "--set terrain.profile=krc-1in --set terrain.speed_kmh=25 --set terrain.start_m=268 "            \
  "--set run.distance_m=32 --deterministic"

/* ---------------------------------------------------------------- traces */

/* column `name` of a pitchx trace CSV (header line, then numbers), n values; NULL on error */
static double *trace_column(const char *path, const char *name, size_t *n) {
  double *v = NULL;
  char *s = th_slurp(path, NULL);
  if (!s) goto cleanup;
  char *eol = strchr(s, '\n');
  if (!eol) goto cleanup;
  *eol = '\0';
  int col = -1, k = 0;
  for (char *f = strtok(s, ","); f; f = strtok(NULL, ","), k++)
    if (strcmp(f, name) == 0) col = k;
  if (col < 0) goto cleanup;
  size_t rows = th_count(eol + 1, "\n");
  v = malloc((rows + 1) * sizeof *v);
  if (!v) goto cleanup;
  *n = 0;
  for (char *line = eol + 1; *line && *n <= rows;) {
    char *p = line;
    for (int j = 0; j < col; j++)
      p = strchr(p, ',') + 1;
    v[(*n)++] = strtod(p, NULL);
    char *next = strchr(line, '\n');
    if (!next) break;
    line = next + 1;
  }
cleanup:
  free(s);
  return v;
}

/* NRMSE = sqrt(mean (t - r)^2) / sqrt(mean (r - mean r)^2) */
static double nrmse(const double *r, const double *t, size_t n) {
  double mean = 0, e2 = 0, sd2 = 0;
  for (size_t i = 0; i < n; i++)
    mean += r[i] / (double)n;
  for (size_t i = 0; i < n; i++) {
    e2 += (t[i] - r[i]) * (t[i] - r[i]) / (double)n;
    sd2 += (r[i] - mean) * (r[i] - mean) / (double)n;
  }
  return sqrt(e2) / sqrt(sd2);
}

/* ---------------------------------------------------------------- the envelope's base */

/* examples/<base of sweep-envelope.ini> into path */
static void envelope_base(char *path, size_t cap) {
  char sweep[4400];
  snprintf(sweep, sizeof sweep, "%s/examples/sweep-envelope.ini", PITCHX_SOURCE_DIR);
  char *s = th_slurp(sweep, NULL);
  assert_non_null(s);
  char *b = strstr(s, "\nbase = ");
  assert_non_null(b);
  b += strlen("\nbase = ");
  b[strcspn(b, " \r\n#")] = '\0';
  snprintf(path, cap, "%s/examples/%s", PITCHX_SOURCE_DIR, b);
  free(s);
}

/* one run of the case into e2e_dir/name; extra: more --set; returns the exit status and the
 * theta'' NRMSE from the traces; the analytic theta'' column goes to *ana (caller frees) */
static int run_case(const char *base, const char *name, const char *extra, double *nr, double **ana,
                    size_t *n) {
  char args[8192], pa[4400], po[4400];
  snprintf(args, sizeof args, "run '%s' " CASE_SETS " %s --out '%s/%s'", base, extra, e2e_dir,
           name);
  int rc = e2e_pitchx(args, NULL, NULL);
  snprintf(pa, sizeof pa, "%s/%s/analytic.csv", e2e_dir, name);
  snprintf(po, sizeof po, "%s/%s/ode.csv", e2e_dir, name);
  size_t na = 0, no = 0;
  *ana = trace_column(pa, "theta_ddot_rad_s2", &na);
  double *ode = trace_column(po, "theta_ddot_rad_s2", &no);
  assert_non_null(*ana);
  assert_non_null(ode);
  assert_int_equal(na, no);
  assert_true(na > 4000);
  *n = na;
  *nr = nrmse(*ana, ode, na);
  free(ode);
  return rc;
}

/* the base's text holds no [mbd] section and no mbd. key */
static void base_sets_no_mbd_key(const char *base) {
  char *s = th_slurp(base, NULL);
  assert_non_null(s);
  for (char *line = s; line && *line;) {
    char *next = strchr(line, '\n');
    if (next) *next++ = '\0';
    line += strspn(line, " \t");
    if (line[0] != '#' && (strncmp(line, "[mbd]", 5) == 0 || strncmp(line, "mbd.", 4) == 0))
      fail_msg("%s: '%s': the envelope's base sets the ODE step", base, line);
    line = next;
  }
  free(s);
}

static void envelope_step_resolves_wheel_hop(void **state) {
  (void)state;
  char base[4400];
  envelope_base(base, sizeof base);
  base_sets_no_mbd_key(base);
  double nr_def = 0, nr_old = 0, *a_def = NULL, *a_old = NULL;
  size_t n_def = 0, n_old = 0;
  int rc_def = run_case(base, "default", "", &nr_def, &a_def, &n_def);
  int rc_old = run_case(base, "old", "--set mbd.step=fixed", &nr_old, &a_old, &n_old);
  printf("theta'' NRMSE: %.4g %% at the defaults (exit %d), %.4g %% at the fixed 5e-5 s (exit "
         "%d), ratio %.3g\n",
         100 * nr_def, rc_def, 100 * nr_old, rc_old, nr_old / nr_def);
  assert_int_equal(rc_def, 0);
  assert_int_equal(rc_old, 1);
  assert_true(nr_def < 0.01);
  assert_true(nr_old > 0.01);
  assert_true(nr_old / nr_def > 10);
  assert_int_equal(n_def, n_old);
  for (size_t i = 0; i < n_def; i++)
    assert_true(a_def[i] == a_old[i]);
  free(a_def);
  free(a_old);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(envelope_step_resolves_wheel_hop)};
  return cmocka_run_group_tests(tests, e2e_setup, e2e_teardown);
}
