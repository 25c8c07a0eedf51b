/* Benchmark of the MuJoCo model against the engine's floor.
 *
 *   model: mujoco_run of the preset paper-knm, 30 s over the built-in 1.5-inch course (apg)
 *          at the default step and integrator, rows into a memory trace (settling timed apart)
 *   floor: a bare loop of mj_step on the same mjModel (compiled from the same MJCF text,
 *          mujoco_xml), with no passive callback (no tyre, no torsion bar), no terrain and no
 *          output
 * Prints the median wall and process CPU time over the repeats and the ratio model / floor
 * (target at most 1.2, issue 20).
 * Usage: bench_mujoco [repeats (default 5)] [duration_s (default 30)]
 */
#include "bench_stats.h"
#include "mujoco.h"

#include <mujoco/mujoco.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the bare loop: mj_step n times on the model of xml, from rebound */
static int bare_loop(const char *xml, long steps, double *wall, double *cpu) {
  mjVFS *vfs = malloc(sizeof *vfs);
  if (!vfs) return PX_ERUN;
  mj_defaultVFS(vfs);
  int len = (int)strlen(xml);
  if (mj_makeEmptyFileVFS(vfs, "s.xml", len) != 0) {
    free(vfs);
    return PX_ERUN;
  }
  memcpy(vfs->filedata[mj_findFileVFS(vfs, "s.xml")], xml, (size_t)len);
  char msg[1000] = "";
  mjModel *m = mj_loadXML("s.xml", vfs, msg, sizeof msg);
  mj_deleteVFS(vfs);
  free(vfs);
  if (!m) {
    fprintf(stderr, "bench_mujoco: %s\n", msg);
    return PX_ERUN;
  }
  mjData *d = mj_makeData(m);
  double t0 = px_now(), c0 = bench_cpu_now();
  for (long i = 0; i < steps; i++)
    mj_step(m, d);
  *wall = px_now() - t0;
  *cpu = bench_cpu_now() - c0;
  mj_deleteData(d);
  mj_deleteModel(m);
  return PX_OK;
}

int main(int argc, char **argv) {
  int reps = argc > 1 ? atoi(argv[1]) : 5;
  double dur = argc > 2 ? atof(argv[2]) : 30.0;
  if (reps < 1 || reps > 100 || !(dur > 0)) {
    fprintf(stderr, "usage: bench_mujoco [repeats 1..100] [duration_s > 0]\n");
    return PX_EINPUT;
  }
  cfg_config c;
  px_err err = {0};
  terrain tr = {0};
  trace out;
  trace_init(&out);
  int rc = cfg_preset("paper-knm", &c, &err);
  if (rc == PX_OK) {
    c.run.duration_s = dur;
    rc = terrain_build(&c.terrain, dur, &tr, &err);
  }
  if (rc != PX_OK) {
    fprintf(stderr, "bench_mujoco: %s\n", err.msg);
    return rc;
  }
  double tm[100], ts[100], tb[100], cm[100], cs[100], cb[100];
  long steps = 0;
  for (int r = 0; r < reps && rc == PX_OK; r++) {
    mujoco_station *s = NULL;
    double t0 = px_now(), c0 = bench_cpu_now();
    rc = mujoco_create(&c, &tr, &s, &err);
    if (rc == PX_OK) rc = mujoco_settle(s, NULL, &err);
    ts[r] = px_now() - t0;
    cs[r] = bench_cpu_now() - c0;
    run_stats st;
    run_stats_init(&st);
    out.n = 0;
    t0 = px_now();
    c0 = bench_cpu_now();
    if (rc == PX_OK) rc = mujoco_run(s, &c, trace_sink_memory(&out), &st, &err);
    tm[r] = px_now() - t0;
    cm[r] = bench_cpu_now() - c0;
    char *xml = s ? strdup(mujoco_xml(s)) : NULL;
    mujoco_free(s); /* the callback and handlers go with the last station */
    if (rc != PX_OK || !xml) {
      fprintf(stderr, "bench_mujoco: %s\n", err.msg);
      free(xml);
      rc = rc ? rc : PX_ERUN;
      break;
    }
    steps = st.steps;
    rc = bare_loop(xml, steps, &tb[r], &cb[r]);
    free(xml);
  }
  if (rc == PX_OK) {
    double *v[6] = {tm, ts, tb, cm, cs, cb};
    for (int i = 0; i < 6; i++)
      qsort(v[i], (size_t)reps, sizeof tm[0], bench_cmp_double);
    int h = reps / 2;
    printf("bench_mujoco: paper-knm, %g s over apg at step_s = %g s (%s), MuJoCo %s, %d "
           "repeats, medians (wall | process CPU)\n",
           dur, c.mujoco.step_s, cfg_mj_integrator_names[c.mujoco.integrator],
           mujoco_engine_version(), reps);
    printf("  settling          %8.4f s | %8.4f s\n", ts[h], cs[h]);
    printf("  model run         %8.4f s | %8.4f s, %ld steps, %.3f | %.3f M steps/s\n", tm[h],
           cm[h], steps, 1e-6 * (double)steps / tm[h], 1e-6 * (double)steps / cm[h]);
    printf("  bare mj_step loop %8.4f s | %8.4f s, %ld steps, %.3f | %.3f M steps/s\n", tb[h],
           cb[h], steps, 1e-6 * (double)steps / tb[h], 1e-6 * (double)steps / cb[h]);
    printf("  model / bare      %8.3f | %8.3f of the floor's time (target <= 1.2)\n", tm[h] / tb[h],
           cm[h] / cb[h]);
  }
  trace_free(&out);
  terrain_free(&tr);
  return rc;
}
