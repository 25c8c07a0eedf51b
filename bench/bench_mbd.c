/* Benchmark of the mbd model against the engine's floor.
 *
 *   model: mbd_simulate of the preset paper-knm, 30 s over the built-in 1.5-inch course (apg)
 *          at the default step (adaptive, at most 1e-4 s), or with `fixed` at [mbd] step =
 *          fixed, 5e-5 s, rows into a memory trace
 *   floor: a bare loop of dWorldStep on two bodies and two hinges, the same masses and step,
 *          with no forces, no terrain and no output (at step_s, for as many steps as the model
 *          took, its rejected ones included)
 * Prints the median wall and process CPU time over the repeats and the steps per second of
 * both (the machine may be shared: CPU time is the steadier figure).
 * Usage: bench_mbd [repeats (default 5)] [duration_s (default 30)] [fixed]
 */
#include "bench_stats.h"
#include "mbd.h"

#include <ode/ode.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double bare_loop(const cfg_config *c, long steps, double *cpu) {
  const cfg_vehicle *p = &c->vehicle;
  dInitODE2(0);
  dWorldID w = dWorldCreate();
  dWorldSetGravity(w, 0, 0, -p->g);
  dWorldSetERP(w, c->mbd.erp);
  dWorldSetCFM(w, c->mbd.cfm);
  dBodyID b1 = dBodyCreate(w), b2 = dBodyCreate(w);
  dMass m;
  double ic = p->hull.I - 0.25 * p->hull.m * p->station[0].L * p->station[0].L,
         ia = c->mbd.arm_inertia_kgm2;
  dMassSetParameters(&m, p->hull.m, 0, 0, 0, 0.25 * ic, ic, ic, 0, 0, 0);
  dBodySetMass(b1, &m);
  dBodySetPosition(b1, 0.5 * p->station[0].L, 0, 0);
  dMassSetParameters(&m, p->station[0].m1, 0, 0, 0, ia, ia, ia, 0, 0, 0);
  dBodySetMass(b2, &m);
  dBodySetPosition(b2, p->station[0].L + 0.2, 0, -0.5);
  dJointID j1 = dJointCreateHinge(w, 0), j2 = dJointCreateHinge(w, 0);
  dJointAttach(j1, b1, 0);
  dJointSetHingeAnchor(j1, 0, 0, 0);
  dJointSetHingeAxis(j1, 0, -1, 0);
  dJointAttach(j2, b2, b1);
  dJointSetHingeAnchor(j2, p->station[0].L, 0, -p->station[0].d);
  dJointSetHingeAxis(j2, 0, -1, 0);
  double t0 = px_now(), c0 = bench_cpu_now();
  for (long i = 0; i < steps; i++)
    dWorldStep(w, c->mbd.step_s);
  double dt = px_now() - t0;
  *cpu = bench_cpu_now() - c0;
  dWorldDestroy(w);
  dCloseODE();
  return dt;
}

int main(int argc, char **argv) {
  int reps = argc > 1 ? atoi(argv[1]) : 5;
  double dur = argc > 2 ? atof(argv[2]) : 30.0;
  if (reps < 1 || reps > 100 || !(dur > 0)) {
    fprintf(stderr, "usage: bench_mbd [repeats 1..100] [duration_s > 0] [fixed]\n");
    return PX_EINPUT;
  }
  cfg_config c;
  px_err err = {0};
  terrain tr = {0};
  trace out;
  trace_init(&out);
  int rc = cfg_preset("paper-knm", &c, &err);
  if (argc > 3 && strcmp(argv[3], "fixed") == 0) {
    c.mbd.step = CFG_MBD_FIXED;
    c.mbd.step_s = 5e-5;
  }
  if (rc == PX_OK) {
    c.run.duration_s = dur;
    rc = terrain_build(&c.terrain, dur, &tr, &err);
  }
  if (rc != PX_OK) {
    fprintf(stderr, "bench_mbd: %s\n", err.msg);
    return rc;
  }
  double tm[100], ts[100], tb[100], cm[100], cs[100], cb[100];
  long steps = 0;
  for (int r = 0; r < reps; r++) {
    /* settling alone, to take it out of the run's figure */
    mbd_station *s = NULL;
    double t0 = px_now(), c0 = bench_cpu_now();
    rc = mbd_create(&c, &tr, &s, &err);
    if (rc == PX_OK) rc = mbd_settle(s, NULL, &err);
    ts[r] = px_now() - t0;
    cs[r] = bench_cpu_now() - c0;
    mbd_free(s);
    run_stats st;
    out.n = 0;
    c0 = bench_cpu_now();
    if (rc == PX_OK) rc = mbd_simulate(&c, &tr, trace_sink_memory(&out), &st, NULL, &err);
    cm[r] = bench_cpu_now() - c0 - cs[r];
    if (rc != PX_OK) {
      fprintf(stderr, "bench_mbd: %s\n", err.msg);
      break;
    }
    steps = st.steps;
    tm[r] = st.wall_s - ts[r];
    tb[r] = bare_loop(&c, steps, &cb[r]);
  }
  if (rc == PX_OK) {
    double *v[6] = {tm, ts, tb, cm, cs, cb};
    for (int i = 0; i < 6; i++)
      qsort(v[i], (size_t)reps, sizeof tm[0], bench_cmp_double);
    int h = reps / 2;
    printf("bench_mbd: paper-knm, %g s over apg at step = %s, step_s = %g s, %d repeats, medians "
           "(wall | process CPU)\n",
           dur, c.mbd.step == CFG_MBD_FIXED ? "fixed" : "adaptive", c.mbd.step_s, reps);
    printf("  settling             %8.3f s | %8.3f s\n", ts[h], cs[h]);
    printf("  model run            %8.3f s | %8.3f s, %ld steps, %.3f | %.3f M steps/s\n", tm[h],
           cm[h], steps, 1e-6 * (double)steps / tm[h], 1e-6 * (double)steps / cm[h]);
    printf("  bare dWorldStep loop %8.3f s | %8.3f s, %ld steps, %.3f | %.3f M steps/s\n", tb[h],
           cb[h], steps, 1e-6 * (double)steps / tb[h], 1e-6 * (double)steps / cb[h]);
    printf("  model / bare         %8.3f | %8.3f of the floor's steps/s (target >= 0.90)\n",
           tb[h] / tm[h], cb[h] / cm[h]);
  }
  trace_free(&out);
  terrain_free(&tr);
  return rc;
}
