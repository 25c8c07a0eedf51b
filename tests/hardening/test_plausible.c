/* Plausibility refusals and warnings, and reports that say what was run (the binary).
 *
 *  - a sine road exciting 55.6 kHz on a 1 kHz grid: exit 2 naming the frequency and the Nyquist
 *    frequency (it passed before); a verdict from 6 samples: exit 2 (it passed before);
 *  - mbd.arm_inertia_kgm2 = 1e-300: refused at config time with the documented bound 1e-9;
 *  - a road in millimetres read as metres (+-70 m): exit 2, "unit mistake", before any model,
 *    from `pitchx run` and from `pitchx study` (which settles through run_settle);
 *  - k_t = 8e10 N/m puts the wheel-hop mode at about 2.4 kHz: a warning naming it, above the
 *    500 Hz Nyquist frequency of the 1 kHz grid; the oracle: the tyre moves a mass between m1
 *    and m1 + m, so the wheel hop lies between sqrt(kt/(m1 + m))/2 pi and sqrt(kt/m1)/2 pi;
 *  - a unilateral tyre: stderr, report.json and report.html give the lift-off fraction, never a
 *    tension; the oracle is the analytic.csv written beside them: the rows whose tyre force is
 *    0 make the fraction, and the tyre force is never negative;
 *  - `pitchx paper` with k = 5000 N m/rad for 1 s: report.md and report.html say 1 s and
 *    5000 N m/rad, never "for 30 s" or "as 10.05 kN m/rad".
 */
#include "harness.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cmocka.h>

static char T[4096];

static hx_proc *run(const char *args) {
  return hx_run_in(args, T, 120);
}

static char *slurp(const char *rel) {
  char path[4200];
  snprintf(path, sizeof path, "%s/%s", T, rel);
  FILE *f = fopen(path, "rb");
  assert_non_null(f);
  static char buf[1 << 24];
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = 0;
  return buf;
}

static void refused(const char *args, const char *n1, const char *n2) {
  hx_proc *p = run(args);
  char last[8192];
  int lines = hx_error_lines(p, last, sizeof last);
  printf("%s\n  -> exit %d: %s\n", args, p->code, last);
  assert_int_equal(p->code, 2);
  assert_int_equal(lines, 1);
  assert_non_null(strstr(last, n1));
  assert_non_null(strstr(last, n2));
  assert_non_null(strstr(last, "accepted"));
}

static void refusals(void **state) {
  (void)state;
  refused("run paper-knm --set terrain.profile=sine --set terrain.speed_kmh=1e6 --out o",
          "5.556e+04 Hz", "Nyquist frequency 500 Hz");
  refused("run paper-knm --set run.output_hz=0.5 --set run.duration_s=10 --out o",
          "6 output samples", "too few for a verdict");
  /* ODE's "INTERNAL ERROR ... m_job_list == NULL" reached stderr below about 1e-16 kg m^2 */
  refused("simulate paper-knm --model ode --set mbd.arm_inertia_kgm2=1e-300 --out o.csv",
          "arm_inertia_kgm2", "in [1e-09, 100]");
  refused("paper --set run.output_hz=0.5 --set run.duration_s=10 --out o", "6 output samples",
          "verdict");
  char csv[4200];
  snprintf(csv, sizeof csv, "%s/mm.csv", T);
  assert_int_equal(hx_write_str(csv, "x_m,z_m\n0,0\n10,70\n20,-70\n30,70\n40,0\n200,0\n"), 0);
  refused("run paper-knm --set terrain.profile=csv --set terrain.file={T}/mm.csv "
          "--set run.duration_s=5 --out o",
          "140 m peak to peak", "unit mistake");
  /* the study settles through the run's own steps: the same road, the same refusal, and no
   * folder (it ran the whole ladder on the road in metres and wrote it before) */
  refused("study paper-knm --set terrain.profile=csv --set terrain.file={T}/mm.csv "
          "--set run.duration_s=5 --out s",
          "140 m peak to peak", "unit mistake");
  struct stat sb;
  char out[4200];
  snprintf(out, sizeof out, "%s/s", T);
  assert_int_not_equal(stat(out, &sb), 0);
}

static void mode_above_nyquist(void **state) {
  (void)state;
  /* MuJoCo's rk4 at its default 1 ms and ODE at its default largest step 1e-4 s are refused on
   * this hop (docs/config.md, "Steps the station can run at"); the steps the refusals give */
  hx_proc *p = run("run paper-knm --set station.tire_stiffness_N_per_m=8e10 --set "
                   "mujoco.step_s=5e-5 --set mbd.step_s=5e-5 --set run.duration_s=0.2 --out o");
  assert_true(p->code == 0 || p->code == 1);
  const char *w = strstr(p->err, "pitchx: warning: paper-knm: a mode at ");
  assert_non_null(w);
  double f = atof(w + strlen("pitchx: warning: paper-knm: a mode at "));
  /* the tyre moves a mass between the wheel's m1 = 250 kg and m1 + m = 2250 kg */
  double hi = sqrt(8e10 / 250.0) / (2 * M_PI), lo = sqrt(8e10 / 2250.0) / (2 * M_PI);
  printf("warning: %.80s...; the wheel hop lies in [%.0f, %.0f] Hz\n", w, lo, hi);
  assert_true(f > lo && f < hi);
  assert_non_null(strstr(w, "Nyquist frequency 500 Hz"));
  /* the default station: no such warning */
  p = run("run paper-knm --set run.duration_s=0.2 --out o");
  assert_null(strstr(p->err, "warning: paper-knm: a mode"));
}

static void unilateral_liftoff(void **state) {
  (void)state;
  hx_proc *p = run("run paper-knm --set station.tire_contact=unilateral --set run.duration_s=3 "
                   "--out u");
  assert_true(p->code == 0 || p->code == 1);
  assert_null(strstr(p->err, "tension"));
  assert_non_null(strstr(p->err, "wheel lifted off (unilateral tyre)"));
  /* the oracle: analytic.csv's tyre force column (11th) */
  char *csv = slurp("u/analytic.csv");
  size_t rows = 0, zero = 0;
  double fmin = INFINITY;
  char *line = strchr(csv, '\n');
  while (line && line[1]) {
    line++;
    char *q = line;
    for (int k = 0; k < 10 && q; k++)
      q = strchr(q, ',') ? strchr(q, ',') + 1 : NULL;
    assert_non_null(q);
    double f = strtod(q, NULL);
    fmin = fmin < f ? fmin : f;
    rows++;
    zero += f == 0.0;
    line = strchr(line, '\n');
  }
  double frac = (double)zero / (double)rows;
  char *json = slurp("u/report.json");
  const char *k = strstr(json, "\"tire_liftoff_fraction\":");
  assert_non_null(k);
  double jfrac = strtod(k + strlen("\"tire_liftoff_fraction\":"), NULL);
  printf("csv: %zu rows, %zu with no tyre force (%.4f), min force %g N; json lift-off %.4f\n", rows,
         zero, frac, fmin, jfrac);
  assert_true(fmin >= 0.0);
  assert_true(frac > 0.0);
  assert_true(fabs(frac - jfrac) <= 2.0 / (double)rows);
  assert_non_null(strstr(json, "\"tire_tensile_fraction\": 0,"));
  char *html = slurp("u/report.html");
  assert_non_null(strstr(html, "wheel lifted off (unilateral tyre)"));
  assert_null(strstr(html, "most tensile"));
}

static void paper_prose_from_the_run(void **state) {
  (void)state;
  hx_proc *p = run("paper --set station.torsion_stiffness_Nm_per_rad=5000 --set "
                   "run.duration_s=1 --out pp");
  assert_true(p->code == 0 || p->code == 1);
  static const char *files[] = {"pp/report.md", "pp/report.html"};
  for (int i = 0; i < 2; i++) {
    char *t = slurp(files[i]);
    assert_null(strstr(t, "for 30 s"));
    assert_null(strstr(t, "as 10.05 kN m/rad"));
    assert_non_null(strstr(t, "for 1 s"));
    assert_non_null(strstr(t, "5000 N m/rad (paper)"));
  }
  /* the presets as they are: the two readings named as printed and in kN m/rad */
  p = run("paper --set run.duration_s=1 --out pq");
  char *t = slurp("pq/report.md");
  assert_non_null(strstr(t, "for 1 s"));
  assert_non_null(strstr(t, "as printed (paper) and as 10.05 kN m/rad"));
}

static int setup(void **state) {
  (void)state;
  snprintf(T, sizeof T, "%s/plausible", hx_scratch());
  return mkdir(T, 0777);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(refusals),
      cmocka_unit_test(mode_above_nyquist),
      cmocka_unit_test(unilateral_liftoff),
      cmocka_unit_test(paper_prose_from_the_run),
  };
  return cmocka_run_group_tests(tests, setup, NULL);
}
