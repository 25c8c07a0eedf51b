/* bench_paper: wall time of `pitchx paper` and where it goes.
 *
 *   end to end: the built pitchx binary run REPEATS times as a user runs it
 *               (`pitchx paper --deterministic --out DIR`), alternately with `--set
 *               mbd.step=fixed` (the fixed first-order ODE step of before issue 21) so that
 *               both see the same load: each one's median wall time, median CPU time of the
 *               whole process tree (getrusage of the reaped children), the median of each
 *               stage time pitchx prints on stderr, and the ratio of the medians;
 *   stages:     the same pipeline in this process through pitchx_run, one stage at a time,
 *               each stage's median process CPU time per reading and its share of the sum:
 *               settle (terrain, KINSOL, modes), analytic model, ode model (the engine
 *               process's CPU), compare, CSV files, plots, the other reports (JSON, JUnit,
 *               Markdown, HTML).
 *
 * Usage: bench_paper PITCHX [repeats (default 5)] [scratch dir (default /tmp)]
 */
#include "bench_stats.h"
#include "report.h"
#include "run.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define MAXREP 50

static double loadavg(void) {
  double l = -1;
  FILE *f = fopen("/proc/loadavg", "r");
  if (f) {
    if (fscanf(f, "%lf", &l) != 1) l = -1;
    fclose(f);
  }
  return l;
}

/* ---------------------------------------------------------------- end to end */

/* the figures of the "pitchx: time ..." line, in its order */
#define NFIELD 13
static const char *const field_names[NFIELD] = {"total",
                                                "settle",
                                                "analytic",
                                                "ode process paper",
                                                "ode process knm",
                                                "mujoco process paper",
                                                "mujoco process knm",
                                                "waited for the engines",
                                                "compare",
                                                "paper/ reports",
                                                "paper-knm/ reports (started)",
                                                "combined report",
                                                "after the models"};

static int parse_time_line(const char *err, double v[NFIELD]) {
  const char *p = strstr(err, "pitchx: time ");
  if (!p) return -1;
  int n = sscanf(p,
                 "pitchx: time %lf s: settle %lf s, analytic %lf s, engine processes: ode %lf s "
                 "and %lf s, mujoco %lf s and %lf s (%lf s waited for), compare %lf s, reading "
                 "reports %lf s and %lf s, combined report %lf s, total after the models %lf s",
                 &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], &v[9], &v[10],
                 &v[11], &v[12]);
  return n == NFIELD ? 0 : -1;
}

/* runs argv with stderr into buf; returns the exit status, -1 when it could not run */
static int run(char *const argv[], char *buf, size_t cap, double *wall, double *cpu) {
  int fd[2];
  if (pipe(fd) != 0) return -1;
  double c0 = bench_children_cpu(), t0 = px_now();
  pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    dup2(fd[1], 2);
    int dn = open("/dev/null", O_WRONLY);
    if (dn >= 0) dup2(dn, 1);
    close(fd[0]);
    execv(argv[0], argv);
    _exit(127);
  }
  close(fd[1]);
  size_t n = 0;
  ssize_t k;
  while ((k = read(fd[0], buf + n, cap - 1 - n)) > 0 && n + 1 < cap)
    n += (size_t)k;
  buf[n] = 0;
  close(fd[0]);
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR)
    ;
  *wall = px_now() - t0;
  *cpu = bench_children_cpu() - c0;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* one variant of the end-to-end runs: its --set (NULL: none) and its figures */
typedef struct variant {
  const char *name, *set;
  double wall[MAXREP], cpu[MAXREP], f[NFIELD][MAXREP];
  int nf;
} variant;

/* run i of `pitchx paper --deterministic [--set SET] --out OUT` into v */
static int end_to_end_once(const char *pitchx, const char *out, const char *set, variant *v,
                           int i) {
  static char errbuf[1 << 16];
  char *const plain[] = {(char *)pitchx, "paper", "--deterministic", "--out", (char *)out, NULL};
  char *const with[] = {(char *)pitchx, "paper", "--deterministic", "--set",
                        (char *)set,    "--out", (char *)out,       NULL};
  int rc = run(set ? with : plain, errbuf, sizeof errbuf, &v->wall[i], &v->cpu[i]);
  if (rc != 0 && rc != 1) {
    fprintf(stderr, "bench_paper: %s paper (%s) exited %d:\n%s", pitchx, v->name, rc, errbuf);
    return -1;
  }
  double x[NFIELD];
  if (parse_time_line(errbuf, x) == 0) {
    for (int k = 0; k < NFIELD; k++)
      v->f[k][v->nf] = x[k];
    v->nf++;
  }
  return 0;
}

static void print_end_to_end(const variant *v, int reps) {
  double ws[MAXREP], cs[MAXREP];
  memcpy(ws, v->wall, sizeof(double) * (size_t)reps);
  memcpy(cs, v->cpu, sizeof(double) * (size_t)reps);
  qsort(ws, (size_t)reps, sizeof *ws, bench_cmp_double);
  qsort(cs, (size_t)reps, sizeof *cs, bench_cmp_double);
  printf("| end to end, %s | median | min | max |\n|---|---:|---:|---:|\n", v->name);
  printf("| wall, s (target < 1) | %.3f | %.3f | %.3f |\n", bench_median(v->wall, reps), ws[0],
         ws[reps - 1]);
  printf("| CPU of the process tree, s | %.3f | %.3f | %.3f |\n\n", bench_median(v->cpu, reps),
         cs[0], cs[reps - 1]);
  if (v->nf) {
    printf("| stage as pitchx reports it (wall, s), %s | median |\n|---|---:|\n", v->name);
    for (int k = 1; k < NFIELD; k++)
      printf("| %s | %.3f |\n", field_names[k], bench_median(v->f[k], v->nf));
    printf("\n");
  }
}

/* ---------------------------------------------------------------- stages */

enum { S_SETTLE, S_ANALYTIC, S_ODE, S_COMPARE, S_CSV, S_PLOTS, S_REPORTS, S_N, S_ALLFILES };
static const char *const stage_names[S_N] = {
    "settle (terrain, KINSOL, modes)",
    "analytic model",
    "ode model (engine process CPU)",
    "compare",
    "CSV files (analytic, ode, terrain)",
    "plots (5 SVG figures)",
    "JSON, JUnit, Markdown, HTML (run_write_reports less the two above)"};

static int stages(const cfg_config *c, const char *dir, double s[S_N + 1], px_err *err) {
  static run_result r;
  char path[4400];
  double c0 = bench_cpu_now();
  int rc = run_begin(c, &r, err);
  s[S_SETTLE] = bench_cpu_now() - c0;
  if (rc) goto done;
  c0 = bench_cpu_now();
  rc = run_reference(&r, err);
  s[S_ANALYTIC] = bench_cpu_now() - c0;
  if (rc) goto done;
  /* the wait for the engine process is not this process's CPU; the reaped child's is */
  double k0 = bench_children_cpu();
  while (!run_engines_done(&r))
    nanosleep(&(struct timespec){0, 2000000}, NULL);
  s[S_ODE] = bench_children_cpu() - k0;
  c0 = bench_cpu_now();
  rc = run_finish(&r, err);
  s[S_COMPARE] = bench_cpu_now() - c0;
  if (rc != PX_OK && rc != PX_FAIL) goto done;
  c0 = bench_cpu_now();
  if ((rc = px_path_join(path, sizeof path, dir, "analytic.csv", err)) ||
      (rc = report_write_trace_csv(path, &r.model[0].out, err)) ||
      (rc = px_path_join(path, sizeof path, dir, "ode.csv", err)) ||
      (rc = report_write_trace_csv(path, &r.model[1].out, err)) ||
      (rc = px_path_join(path, sizeof path, dir, "terrain.csv", err)) ||
      (rc = run_write_terrain_csv(&r, path, err)))
    goto done;
  s[S_CSV] = bench_cpu_now() - c0;
  run_figs figs;
  c0 = bench_cpu_now();
  if ((rc = run_figures(&r, &figs, err))) goto done;
  s[S_PLOTS] = bench_cpu_now() - c0;
  run_figs_free(&figs);
  c0 = bench_cpu_now();
  rc = run_write_reports(&r, dir, 1, err); /* everything: CSV and plots again, then the rest */
  s[S_N] = bench_cpu_now() - c0;
  s[S_REPORTS] = s[S_N] - s[S_CSV] - s[S_PLOTS];
  if (s[S_REPORTS] < 0) s[S_REPORTS] = 0;
done:
  run_free(&r);
  return rc == PX_FAIL ? PX_OK : rc;
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: bench_paper PITCHX [repeats] [scratch dir]\n");
    return PX_EINPUT;
  }
  const char *pitchx = argv[1];
  int reps = argc > 2 ? atoi(argv[2]) : 5;
  const char *scratch = argc > 3 ? argv[3] : "/tmp";
  if (reps < 1 || reps > MAXREP) reps = 5;
  char out[4200], stage_dir[4200];
  snprintf(out, sizeof out, "%s/bench_paper.%d", scratch, (int)getpid());
  snprintf(stage_dir, sizeof stage_dir, "%s/bench_paper_stages.%d", scratch, (int)getpid());
  double l0 = loadavg();

  /* end to end: the defaults and [mbd] step = fixed (the fixed 5e-5 s ODE step of before
     issue 21), alternately, so that both see the same load */
  static variant v[2];
  v[0].name = "defaults";
  v[1].name = "--set mbd.step=fixed";
  v[1].set = "mbd.step=fixed";
  for (int i = 0; i < reps; i++)
    for (int k = 0; k < 2; k++)
      if (end_to_end_once(pitchx, out, v[k].set, &v[k], i)) return PX_ERUN;
  printf("# bench_paper: `pitchx paper --deterministic` (both readings, every model, the "
         "comparison, plots and every report), %d runs of each variant, alternately, medians; "
         "load average %.2f before\n\n",
         reps, l0);
  for (int k = 0; k < 2; k++)
    print_end_to_end(&v[k], reps);
  printf("\nratio of the medians, defaults / step = fixed: wall %.3f, CPU %.3f\n",
         bench_median(v[0].wall, reps) / bench_median(v[1].wall, reps),
         bench_median(v[0].cpu, reps) / bench_median(v[1].cpu, reps));

  /* stage by stage, in this process */
  static cfg_config c[2];
  const char *names[2] = {"paper", "paper-knm"};
  px_err e = {0};
  for (int k = 0; k < 2; k++)
    if (cfg_load(names[k], NULL, 0, &c[k], &e)) {
      fprintf(stderr, "bench_paper: %s\n", e.msg);
      return PX_EINPUT;
    }
  if (mkdir(stage_dir, 0777) != 0 && errno != EEXIST) {
    fprintf(stderr, "bench_paper: cannot create %s: %s\n", stage_dir, strerror(errno));
    return PX_ERUN;
  }
  int sreps = reps < 3 ? reps : 3;
  double sv[2][S_N + 1][MAXREP];
  for (int i = 0; i < sreps; i++)
    for (int k = 0; k < 2; k++) {
      double s[S_N + 1] = {0};
      if (stages(&c[k], stage_dir, s, &e)) {
        fprintf(stderr, "bench_paper: stages of %s: %s\n", names[k], e.msg);
        return PX_ERUN;
      }
      for (int j = 0; j <= S_N; j++)
        sv[k][j][i] = s[j];
    }
  double med[2][S_N + 1], sum = 0, part[2] = {0, 0};
  for (int k = 0; k < 2; k++)
    for (int j = 0; j <= S_N; j++) {
      med[k][j] = bench_median(sv[k][j], sreps);
      if (j < S_N) part[k] += med[k][j], sum += med[k][j];
    }
  printf("\n| stage, one at a time (CPU, s, median of %d) | paper | paper-knm | share of the sum "
         "|\n|---|---:|---:|---:|\n",
         sreps);
  for (int j = 0; j < S_N; j++)
    printf("| %s | %.3f | %.3f | %.1f %% |\n", stage_names[j], med[0][j], med[1][j],
           100 * (med[0][j] + med[1][j]) / sum);
  printf("| sum | %.3f | %.3f | 100 %% |\n", part[0], part[1]);
  printf("| (all of one reading's files, run_write_reports) | %.3f | %.3f | |\n", med[0][S_N],
         med[1][S_N]);
  printf("\nload average %.2f after\n", loadavg());
  char cmd[9000];
  snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s'", out, stage_dir);
  if (system(cmd) != 0) fprintf(stderr, "bench_paper: could not remove %s\n", out);
  return 0;
}
