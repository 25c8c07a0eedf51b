/* bench_sweep: pitchx sweep's speed on a 12-case sweep (3 speeds x 4 KRC courses, 10 s each),
 * the built binary run as a user runs it; medians over REPEATS.
 *
 *   parallel efficiency  E = T1 / (2 T(--jobs 2)), wall times (target >= 0.9), where T1 is the
 *                        serial time: --jobs 1 held to one core (taskset -c 0). A case runs
 *                        its two models side by side (the engine in a child process), so
 *                        plain --jobs 1 already keeps both cores busy for part of each case
 *                        and T(--jobs 1) / T(--jobs 2) is a speed-up, printed too, not an
 *                        efficiency;
 *   per-case overhead    everything but the models and the compare: the CPU time of the
 *                        process tree running the 12 cases (`--jobs 1 --shard 0/1`: fork per
 *                        case, cfg_load, the case JSON; no gathering) less the start of the
 *                        same command with every case complete (once per sweep) and less
 *                        the CPU time of the same 12 run_both calls (settle, both models, compare) in this
 *                        process, per case, as a share of a case's CPU time (target < 5 %);
 *                        the gathering step (`--gather`: read, summarize, re-run the worst
 *                        case for its report, write) once per sweep, apart;
 *   Slurm and MPI        `--slurm --wait --jobs 2` (when SLURM_CONF names a cluster that
 *                        answers) and `mpirun -np 2 ... --mpi` (two ranks running cases,
 *                        when built with MPI; plain, and tuned as docs/sweep.md says)
 *                        against --jobs 2, wall (target within 15 %).
 *
 * Usage: bench_sweep PITCHX [repeats (default 3)] [scratch dir (default /tmp)] [case s (default 10)]
 *
 * The fixed costs (a process per case, the start of mpirun and its ranks, the gathering) are
 * the same whatever a case's length, so their share depends on it: the default case is 10 s of
 * a course (0.8 s of CPU); run it with 3 for the share on very short cases.
 */
#include "bench_stats.h"
#include "run.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#define MAXREP 20

/* runs sh -c cmd; wall and children CPU; exit status */
static int timed(const char *cmd, double *wall, double *cpu) {
  double c0 = bench_children_cpu(), t0 = px_now();
  int st = system(cmd);
  *wall = px_now() - t0;
  *cpu = bench_children_cpu() - c0;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static const char *const speeds[3] = {"10", "20", "30"};
static const char *const courses[4] = {"krc-1in", "krc-2in", "krc-3in", "krc-4in"};

static int write_sweep(const char *path) {
  FILE *f = fopen(path, "w");
  if (!f) return -1;
  fprintf(f, "[sweep]\nbase = paper-knm\nterrain.speed_kmh = 10, 20, 30\n"
             "terrain.profile = krc-1in, krc-2in, krc-3in, krc-4in\n"
             "[slurm]\ntime_limit = 0-00:10:00\n");
  return fclose(f);
}

/* the 12 cases' models and compares alone, in this process: CPU s (self + engine children) */
static double direct_cpu(const char *dur) {
  static cfg_config c;
  static run_result r;
  double c0 = bench_children_cpu() + bench_self_cpu();
  for (int i = 0; i < 12; i++) {
    char s1[64], s2[64];
    snprintf(s1, sizeof s1, "terrain.speed_kmh=%s", speeds[i / 4]);
    snprintf(s2, sizeof s2, "terrain.profile=%s", courses[i % 4]);
    char s3[64];
    snprintf(s3, sizeof s3, "run.duration_s=%s", dur);
    const char *sets[3] = {s1, s2, s3};
    px_err e = {0};
    if (cfg_load("paper-knm", sets, 3, &c, &e) || terrain_resolve_run(&c, &e)) {
      fprintf(stderr, "bench_sweep: %s\n", e.msg);
      exit(3);
    }
    run_both(&c, &r, &e);
    run_free(&r);
  }
  return bench_children_cpu() + bench_self_cpu() - c0;
}

static int slurm_up(void) {
  const char *conf = getenv("SLURM_CONF");
  return conf && access(conf, R_OK) == 0 && system("timeout 20 sinfo -h >/dev/null 2>&1") == 0;
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: bench_sweep PITCHX [repeats] [scratch dir]\n");
    return 2;
  }
  const char *px = argv[1];
  int rep = argc > 2 ? atoi(argv[2]) : 3;
  if (rep < 1 || rep > MAXREP) rep = 3;
  const char *tmp = argc > 3 ? argv[3] : "/tmp";
  const char *dur = argc > 4 ? argv[4] : "10";
  if (atof(dur) <= 0 || atof(dur) > 300) dur = "10";
  char file[4096], out[4096], cmd[16384];
  snprintf(file, sizeof file, "%s/bench-sweep-%d.ini", tmp, (int)getpid());
  snprintf(out, sizeof out, "%s/bench-sweep-%d", tmp, (int)getpid());
  if (write_sweep(file)) return 3;
  char common[128];
  snprintf(common, sizeof common, "--set run.duration_s=%s --deterministic", dur);
  enum { J1, J1ONE, J2, EXEC, FIXED, GATHER, SLURM, MPI, MPIT, NW };
  const char *what[NW] = {"--jobs 1",
                          "--jobs 1 on one core (taskset -c 0)",
                          "--jobs 2",
                          "--jobs 1 --shard 0/1 (cases only)",
                          "the same, every case complete (--resume)",
                          "--gather",
                          "--slurm --wait --jobs 2",
                          "mpirun -np 2 --mpi",
                          "mpirun -np 2 --mpi, tuned (docs/sweep.md)"};
  const char *opt[NW] = {"--jobs 1",
                         "--jobs 1",
                         "--jobs 2",
                         "--jobs 1 --shard 0/1",
                         "--jobs 1 --shard 0/1 --resume",
                         "--gather",
                         "--slurm --wait --jobs 2",
                         "--mpi",
                         "--mpi"};
  double wall[NW][MAXREP], cpu[NW][MAXREP], dcpu[MAXREP];
  int have[NW];
  for (int m = 0; m < NW; m++)
    have[m] = 1;
  have[J1ONE] = system("command -v taskset >/dev/null") == 0;
  have[SLURM] = slurm_up();
  have[MPI] = have[MPIT] = system("command -v mpirun >/dev/null") == 0;
  for (int k = 0; k < rep; k++) {
    for (int m = 0; m < NW; m++) {
      if (!have[m]) continue;
      /* two ranks, each running cases (rank 0 between its answers), as on two cores; tuned:
         the messaging layer that starts fastest and no wait after a non-zero exit */
      if (m == MPI || m == MPIT)
        snprintf(cmd, sizeof cmd,
                 "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun %s-np 2 "
                 "'%s' sweep '%s' %s --out '%s' --mpi 2>/dev/null >/dev/null",
                 m == MPIT ? "--mca pml ob1 --mca odls_base_sigkill_timeout 0 " : "", px, file,
                 common, out);
      else
        snprintf(cmd, sizeof cmd, "%s'%s' sweep '%s' %s --out '%s' %s 2>/dev/null >/dev/null",
                 m == J1ONE ? "taskset -c 0 " : "", px, file, common, out, opt[m]);
      int st = timed(cmd, &wall[m][k], &cpu[m][k]);
      if (st != 0 && st != 1) {
        fprintf(stderr, "bench_sweep: %s: exit %d\n", cmd, st);
        if (m != MPI && m != MPIT && m != SLURM) return 3;
        have[m] = 0;
      }
    }
    dcpu[k] = direct_cpu(dur);
  }
  double w[NW], c[NW];
  for (int m = 0; m < NW; m++)
    w[m] = have[m] ? bench_median(wall[m], rep) : 0, c[m] = have[m] ? bench_median(cpu[m], rep) : 0;
  double d = bench_median(dcpu, rep);
  printf("bench_sweep: 12 cases (3 speeds x 4 KRC courses, %s s each), median of %d\n", dur, rep);
  for (int m = 0; m < NW; m++) {
    if (!have[m]) {
      printf("  %-42s skipped (not available)\n", what[m]);
      continue;
    }
    printf("  %-42s wall %7.2f s  cpu %7.2f s\n", what[m], w[m], c[m]);
  }
  /* a case already runs its two models side by side (the engine in a child), so --jobs 1 uses
   * both cores for part of each case; the one-core run is the serial time */
  if (have[J1ONE])
    printf(
        "  parallel efficiency of --jobs 2, T(one core) / (2 T(--jobs 2)): %.3f (target >= 0.9)\n",
        w[J1ONE] / (2 * w[J2]));
  printf("  --jobs 2 against --jobs 1: speed-up %.3f (--jobs 1 keeps %.2f cores busy: cpu/wall)\n",
         w[J1] / w[J2], c[J1] / w[J1]);
  printf("  models + compare alone (run_both x 12): cpu %.2f s, %.3f s per case\n", d, d / 12);
  /* the process's start (sweep_load checks every factor value, the plan) is once per sweep */
  double per = (c[EXEC] - c[FIXED] - d) / 12;
  printf("  once per sweep: start and checks (every case complete), cpu %.3f s\n", c[FIXED]);
  printf("  per-case overhead: %.4f s per case = %.2f %% of a case's cpu (target < 5 %%)\n", per,
         100 * per / (d / 12 + per));
  printf("  gathering (once per sweep, incl. the worst case's report): wall %.2f s\n", w[GATHER]);
  if (have[SLURM]) printf("  slurm vs --jobs 2: %.3f (target <= 1.15)\n", w[SLURM] / w[J2]);
  if (have[MPI]) printf("  mpi vs --jobs 2: %.3f (target <= 1.15)\n", w[MPI] / w[J2]);
  if (have[MPIT]) printf("  mpi, tuned, vs --jobs 2: %.3f\n", w[MPIT] / w[J2]);
  snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s'", out, file);
  return system(cmd) == 0 ? 0 : 3;
}
