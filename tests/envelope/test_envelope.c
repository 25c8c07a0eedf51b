/* The validation envelope's base resolves the wheel hop that the KRC courses' steps excite
 * (docs/envelope.md).
 *
 * The case: the base named by examples/sweep-envelope.ini, krc-1in at 25 km/h, 32 m from
 * x = 268 m (4.6 s). Over 276 to 289 m the course's 7 to 8 cm steps within one 5 cm sample
 * drive the wheel hop at +-0.5 rad of arm swing, and the ODE model's first-order step error
 * concentrates there. Oracles, none of them the compare module's own numbers:
 *  - at the envelope's own step the run passes every default gate (exit 0), and the same case
 *    at the old default step 5e-5 s fails them (exit 1): the case discriminates;
 *  - the NRMSE of theta'' (error RMS over the reference's SD), computed here from the two
 *    traces, is below 1 % at the envelope's step and above it at 5e-5 s, and their ratio is
 *    that of a first-order method for a step ratio of 8: 8^p with p in [0.7, 1.4], i.e.
 *    between 4.3 and 18.4 (measured 12.1, p = 1.2: over this window the violent transient
 *    makes the coarse step a little pre-asymptotic; the whole-course fits give p = 0.95 to
 *    1.11, docs/envelope.md);
 *  - the analytic trace is the same in both runs (only the ODE step changed).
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

static void envelope_step_resolves_wheel_hop(void **state) {
  (void)state;
  char base[4400];
  envelope_base(base, sizeof base);
  double nr_fine = 0, nr_old = 0, *a_fine = NULL, *a_old = NULL;
  size_t n_fine = 0, n_old = 0;
  int rc_fine = run_case(base, "fine", "", &nr_fine, &a_fine, &n_fine);
  int rc_old = run_case(base, "old", "--set mbd.step_s=5e-5", &nr_old, &a_old, &n_old);
  printf("theta'' NRMSE: %.4g %% at the envelope's step (exit %d), %.4g %% at 5e-5 s (exit %d), "
         "ratio %.3g\n",
         100 * nr_fine, rc_fine, 100 * nr_old, rc_old, nr_old / nr_fine);
  assert_int_equal(rc_fine, 0);
  assert_int_equal(rc_old, 1);
  assert_true(nr_fine < 0.01);
  assert_true(nr_old > 0.01);
  assert_true(nr_old / nr_fine > pow(8.0, 0.7) && nr_old / nr_fine < pow(8.0, 1.4));
  assert_int_equal(n_fine, n_old);
  for (size_t i = 0; i < n_fine; i++)
    assert_true(a_fine[i] == a_old[i]);
  free(a_fine);
  free(a_old);
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(envelope_step_resolves_wheel_hop)};
  return cmocka_run_group_tests(tests, e2e_setup, e2e_teardown);
}
