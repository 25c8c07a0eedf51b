/* bench_analytic: wall time and accuracy of the analytic integrators on the paper's run.
 *
 * 30 s of the station (preset paper-knm: k = 10.05 kN m/rad) at 20 km/h over the built-in apg
 * course (the KRC 1.5-inch RMS course, a kink every 0.05 m = 9 ms), from rest at the static
 * equilibrium, output at 1 kHz. For each case: the median wall time of REPEATS runs, steps, RHS
 * evaluations, restarts and max |theta - reference| on the output grid. The reference is
 * cvode-bdf at rtol 1e-12, checked against rk4 at a 1/32 ms step. A plain-C RK4 loop (the fused
 * right-hand side, kink splitting, no rows, no sink, no SUNDIALS) gives the floor.
 *
 * Usage: bench_analytic [repeats [filter]]   (default 5 repeats; filter: run only the cases
 * whose label contains it). Times are medians of wall time and of process CPU time (the
 * machine may be shared: CPU time is the steadier figure).
 */
#include "bench_stats.h"
#include "analytic.h"

#include <arkode/arkode_butcher_dirk.h>
#include <arkode/arkode_butcher_erk.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct theta_sink {
  double *theta;
  size_t n, cap;
} theta_sink;

static int keep_theta(void *user, const double row[TR_NCOL]) {
  theta_sink *s = user;
  if (s->n < s->cap) s->theta[s->n] = row[TR_THETA];
  s->n++;
  return PX_OK;
}

static double max_diff(const double *a, const double *b, size_t n) {
  double m = 0;
  for (size_t i = 0; i < n; i++) {
    double d = fabs(a[i] - b[i]);
    if (d > m || isnan(d)) m = d;
  }
  return m;
}

/* ---------------------------------------------------------------- the floor */

/* Plain RK4 at step h (dividing 1 ms), kinks split, theta kept at each ms. */
static long floor_rk4(const cfg_vehicle *cs, const terrain *tr, const double x0[4], double T,
                      double h, double *theta, size_t nout) {
  analytic_fused p;
  analytic_fused_init(&p, cs);
  size_t hint = 0, khint = 0;
  double x[4] = {x0[0], x0[1], x0[2], x0[3]}, t = 0;
  long nrhs = 0, nsub = lround(1e-3 / h);
  double kink = terrain_next_kink(tr, 0, &khint);
  theta[0] = x[0];
  for (size_t n = 1; n < nout && t < T; n++) {
    double ta = (double)(n - 1) * 1e-3;
    for (long j = 0; j < nsub; j++) {
      double t1 = j + 1 == nsub ? (double)n * 1e-3 : ta + (double)(j + 1) * h;
      t = ta + (double)j * h;
      while (t < t1) {
        double te = kink < t1 - 1e-9 ? kink : t1, dt = te - t, Y, xs[4], k[4][4];
        const double c[4] = {0, 0.5, 0.5, 1};
        for (int s = 0; s < 4; s++) {
          for (int i = 0; i < 4; i++)
            xs[i] = x[i] + (s ? c[s] * dt * k[s - 1][i] : 0.0);
          terrain_eval(tr, t + c[s] * dt, &Y, NULL, &hint);
          k[s][0] = xs[2];
          k[s][1] = xs[3];
          analytic_fused_accel(&p, xs, Y, k[s] + 2);
        }
        nrhs += 4;
        for (int i = 0; i < 4; i++)
          x[i] += dt / 6.0 * (k[0][i] + 2.0 * (k[1][i] + k[2][i]) + k[3][i]);
        if (te >= kink - 1e-9) kink = terrain_next_kink(tr, te + 1e-9, &khint);
        t = te;
      }
    }
    theta[n] = x[0];
  }
  return nrhs;
}

/* ---------------------------------------------------------------- cases */

typedef struct bcase {
  const char *label;
  cfg_integrator in;
  double rtol;  /* adaptive: rtol (atol = rtol / 100); rk4: unused */
  double step;  /* rk4: step; adaptive: max_step_s */
  int nokinks;  /* 1: no kink stops */
  int outstops; /* stop times at every output */
  int adams_newton, dirk_table, erk_table;
  int nvec;         /* analytic_sim_opts.nvec_ops + 1 (0: the default) */
  int kink_reinit;  /* analytic_sim_opts.kink_reinit + 1 (0: the default) */
  int restart_step; /* analytic_sim_opts.restart_step + 1 (0: the default) */
} bcase;

int main(int argc, char **argv) {
  int repeats = argc > 1 ? atoi(argv[1]) : 5;
  const char *filter = argc > 2 ? argv[2] : NULL;
  if (repeats < 1) repeats = 1;
  cfg_config c;
  px_err e = {0};
  terrain tr;
  if (cfg_preset("paper-knm", &c, &e) || terrain_build(&c.terrain, c.run.duration_s, &tr, &e)) {
    fprintf(stderr, "bench_analytic: %s\n", e.msg);
    return PX_EINPUT;
  }
  double Y0;
  terrain_eval(&tr, 0.0, &Y0, NULL, NULL);
  analytic_equilibrium eq;
  if (analytic_equilibrium_solve(&c.vehicle, Y0, &eq, &e)) {
    fprintf(stderr, "bench_analytic: %s\n", e.msg);
    return PX_ERUN;
  }
  double q[2] = {eq.theta, eq.phi};
  double x0[4] = {q[0], q[1], 0, 0};
  size_t nout = (size_t)llround(c.run.duration_s * c.run.output_hz) + 1;
  double *ref = calloc(nout, sizeof *ref), *th = calloc(nout, sizeof *th);
  double *ref2 = calloc(nout, sizeof *ref2);
  if (!ref || !th || !ref2) return PX_ERUN;
  printf("# bench_analytic: preset paper-knm, %g s at %g km/h over %s (%zu samples), output "
         "%g Hz, x0 = static equilibrium theta %.6f rad, phi %.6f rad; median of %d runs\n\n",
         c.run.duration_s, c.terrain.speed_kmh, tr.description, tr.n, c.run.output_hz, q[0], q[1],
         repeats);

  /* reference, and its check */
  run_stats st;
  c.analytic.integrator = CFG_INT_CVODE_BDF;
  c.analytic.rtol = 1e-12;
  c.analytic.atol = 1e-14;
  theta_sink ts = {ref, 0, nout};
  if (analytic_simulate(&c, &tr, x0, (trace_sink){keep_theta, &ts}, &st, &e)) {
    fprintf(stderr, "bench_analytic: reference: %s\n", e.msg);
    return PX_ERUN;
  }
  double ref_wall = st.wall_s;
  long ref_steps = st.steps;
  floor_rk4(&c.vehicle, &tr, x0, c.run.duration_s, 1e-3 / 32, ref2, nout);
  printf("reference: cvode-bdf rtol 1e-12 atol 1e-14 (%ld steps, %.3f s); against the floor "
         "rk4 at 1/32 ms: max |dtheta| = %.2e rad\n\n",
         ref_steps, ref_wall, max_diff(ref, ref2, nout));

  /* the floor */
  double w[64], cw[64];
  const double fsteps[2] = {1e-3, 2.5e-4};
  printf("| case | wall, ms | CPU, ms | steps | rhs evals | restarts | CPU ns per rhs | max "
         "abs(theta - ref), rad |\n|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int f = 0; f < 2 && (!filter || strstr("floor", filter)); f++) {
    long nrhs = 0;
    for (int r = 0; r < repeats && r < 64; r++) {
      double t0 = px_now(), c0 = bench_cpu_now();
      nrhs = floor_rk4(&c.vehicle, &tr, x0, c.run.duration_s, fsteps[f], th, nout);
      w[r] = px_now() - t0;
      cw[r] = bench_cpu_now() - c0;
    }
    int nr = repeats < 64 ? repeats : 64;
    double m = bench_median(w, nr), mc = bench_median(cw, nr);
    printf("| floor: plain-C RK4, h %g ms, no rows | %.2f | %.2f | %ld | %ld | - | %.0f | %.2e "
           "|\n",
           fsteps[f] * 1e3, 1e3 * m, 1e3 * mc, nrhs / 4, nrhs, 1e9 * mc / (double)nrhs,
           max_diff(th, ref, nout));
  }

#define RK(l, h, ...)                                                                              \
  { .label = l, .in = CFG_INT_RK4, .rtol = 1e-8, .step = h, __VA_ARGS__ }
#define AD(l, i, r, ...)                                                                           \
  { .label = l, .in = i, .rtol = r, .step = 1e-3, __VA_ARGS__ }
  const bcase cases[] = {
      RK("rk4 h 1 ms", 1e-3, .nokinks = 0),
      RK("rk4 h 0.25 ms", 2.5e-4, .nokinks = 0),
      RK("rk4 h 1 ms, kinks not split", 1e-3, .nokinks = 1),
      AD("cvode-bdf rtol 1e-6", CFG_INT_CVODE_BDF, 1e-6, .nokinks = 0),
      AD("cvode-bdf rtol 1e-8", CFG_INT_CVODE_BDF, 1e-8, .nokinks = 0),
      AD("cvode-bdf rtol 1e-8, installed vector ops", CFG_INT_CVODE_BDF, 1e-8, .nvec = 1),
      AD("cvode-bdf rtol 1e-8, no kink stops", CFG_INT_CVODE_BDF, 1e-8, .nokinks = 1),
      AD("cvode-bdf rtol 1e-8, stop at every output", CFG_INT_CVODE_BDF, 1e-8, .outstops = 1),
      AD("cvode-adams rtol 1e-6", CFG_INT_CVODE_ADAMS, 1e-6, .nokinks = 0),
      AD("cvode-adams rtol 1e-8", CFG_INT_CVODE_ADAMS, 1e-8, .nokinks = 0),
      AD("cvode-adams rtol 1e-8, installed vector ops", CFG_INT_CVODE_ADAMS, 1e-8, .nvec = 1),
      AD("cvode-adams rtol 1e-8, last step kept at kinks", CFG_INT_CVODE_ADAMS, 1e-8,
         .restart_step = 2),
      AD("cvode-adams rtol 1e-8, no kink stops", CFG_INT_CVODE_ADAMS, 1e-8, .nokinks = 1),
      AD("cvode-adams rtol 1e-8, dense Newton", CFG_INT_CVODE_ADAMS, 1e-8, .adams_newton = 1),
      AD("arkode-erk rtol 1e-6", CFG_INT_ARKODE_ERK, 1e-6, .nokinks = 0),
      AD("arkode-erk rtol 1e-8", CFG_INT_ARKODE_ERK, 1e-8, .nokinks = 0),
      AD("arkode-erk rtol 1e-8, Dormand-Prince", CFG_INT_ARKODE_ERK, 1e-8,
         .erk_table = ARKODE_DORMAND_PRINCE_7_4_5),
      AD("arkode-erk rtol 1e-8, Dormand-Prince, ReInit at kinks, installed vector ops (before)",
         CFG_INT_ARKODE_ERK, 1e-8, .erk_table = ARKODE_DORMAND_PRINCE_7_4_5, .nvec = 1,
         .kink_reinit = 2),
      AD("arkode-erk rtol 1e-8, installed vector ops", CFG_INT_ARKODE_ERK, 1e-8, .nvec = 1),
      AD("arkode-erk rtol 1e-8, fused installed vector ops", CFG_INT_ARKODE_ERK, 1e-8, .nvec = 2),
      AD("arkode-erk rtol 1e-8, ReInit at kinks", CFG_INT_ARKODE_ERK, 1e-8, .kink_reinit = 2),
      AD("arkode-erk rtol 1e-8, ReInit at kinks, last step kept", CFG_INT_ARKODE_ERK, 1e-8,
         .kink_reinit = 2, .restart_step = 2),
      AD("arkode-erk rtol 1e-8, ReInit at kinks, planned step kept", CFG_INT_ARKODE_ERK, 1e-8,
         .kink_reinit = 2, .restart_step = 3),
      AD("arkode-erk rtol 1e-8, Fehlberg 13-7-8", CFG_INT_ARKODE_ERK, 1e-8,
         .erk_table = ARKODE_FEHLBERG_13_7_8),
      AD("arkode-erk rtol 1e-8, Verner 8-5-6", CFG_INT_ARKODE_ERK, 1e-8,
         .erk_table = ARKODE_VERNER_8_5_6),
      AD("arkode-erk rtol 1e-8, no kink stops", CFG_INT_ARKODE_ERK, 1e-8, .nokinks = 1),
      AD("arkode-erk rtol 1e-8, stop at every output", CFG_INT_ARKODE_ERK, 1e-8, .outstops = 1),
      AD("arkode-dirk rtol 1e-6", CFG_INT_ARKODE_DIRK, 1e-6, .nokinks = 0),
      AD("arkode-dirk rtol 1e-8", CFG_INT_ARKODE_DIRK, 1e-8, .nokinks = 0),
      AD("arkode-dirk rtol 1e-8, installed vector ops", CFG_INT_ARKODE_DIRK, 1e-8, .nvec = 1),
      AD("arkode-dirk rtol 1e-8, ReInit at kinks", CFG_INT_ARKODE_DIRK, 1e-8, .kink_reinit = 2),
      AD("arkode-dirk rtol 1e-8, no kink stops", CFG_INT_ARKODE_DIRK, 1e-8, .nokinks = 1),
      AD("arkode-dirk rtol 1e-8, SDIRK_5_3_4", CFG_INT_ARKODE_DIRK, 1e-8,
         .dirk_table = ARKODE_SDIRK_5_3_4),
  };
#undef RK
#undef AD
  for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
    const bcase *b = &cases[i];
    if (filter && !strstr(b->label, filter)) continue;
    c.analytic.integrator = b->in;
    c.analytic.rtol = b->rtol;
    c.analytic.atol = b->rtol / 100;
    c.analytic.max_step_s = b->step;
    analytic_sim_opts o;
    analytic_sim_opts_default(&o);
    o.kink_stops = !b->nokinks;
    o.stop_at_outputs = b->outstops;
    o.adams_newton = b->adams_newton;
    if (b->dirk_table) o.dirk_table = b->dirk_table;
    if (b->erk_table) o.erk_table = b->erk_table;
    if (b->nvec) o.nvec_ops = b->nvec - 1;
    if (b->kink_reinit) o.kink_reinit = b->kink_reinit - 1;
    if (b->restart_step) o.restart_step = b->restart_step - 1;
    int rc = PX_OK;
    for (int r = 0; r < repeats && r < 64 && !rc; r++) {
      theta_sink s = {th, 0, nout};
      double c0 = bench_cpu_now();
      rc = analytic_simulate_opts(&c, &tr, x0, (trace_sink){keep_theta, &s}, &st, &o, &e);
      cw[r] = bench_cpu_now() - c0;
      w[r] = st.wall_s;
    }
    if (rc) {
      printf("| %s | failed: %s |\n", b->label, e.msg);
      continue;
    }
    int nr = repeats < 64 ? repeats : 64;
    double m = bench_median(w, nr), mc = bench_median(cw, nr);
    printf("| %s | %.2f | %.2f | %ld | %ld | %ld | %.0f | %.2e |\n", b->label, 1e3 * m, 1e3 * mc,
           st.steps, st.rhs_evals, st.restarts, 1e9 * mc / (double)st.rhs_evals,
           max_diff(th, ref, nout));
  }
  printf("\ntyre (reference run): bilateral spring force tensile in %.1f %% of rows\n",
         100.0 * tire_summary_fraction(&st.tire));
  free(ref);
  free(ref2);
  free(th);
  terrain_free(&tr);
  return 0;
}
