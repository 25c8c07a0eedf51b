/* Benchmark of the ISO 8608 profile build (terrain_build, profile iso8608, class C, the
 * default band and iso_dx_m 0.05 m) by road length: 1, 10 and 100 km, and the one-hour road at
 * 60 km/h (60 km), also at the spacing a 1 kHz run derives (v / output_hz = 16.7 mm). The build is
 * one inverse FFT of M points (terrain/iso8608.c), so the time should grow as M log M: the table
 * gives, per length, the median wall and process CPU time over the repeats, the FFT size M, the CPU
 * time per M log2 M (flat for n log n growth) and the growth exponent d log t / d log L against the
 * previous length (1 for linear, n log n gives a little above 1; the old sum of sinusoids gave 2).
 * Usage: bench_terrain [repeats (default 5)]
 */
#include "bench_stats.h"
#include "terrain.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(clockid_t id) {
  struct timespec ts;
  clock_gettime(id, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* median wall and CPU seconds of building length_m of road, the table's sample count */
static int measure(double length_m, double dx, int repeats, double *wall, double *cpu, size_t *n) {
  cfg_config c;
  cfg_defaults(&c);
  c.terrain.profile = CFG_PROF_ISO8608;
  c.terrain.speed_kmh = 60;
  c.terrain.iso_dx_m = dx;
  double w[100], u[100];
  for (int r = 0; r < repeats; r++) {
    terrain tr;
    px_err e = {0};
    double w0 = now(CLOCK_MONOTONIC), u0 = now(CLOCK_PROCESS_CPUTIME_ID);
    if (terrain_build(&c.terrain, length_m / (60 / 3.6), &tr, &e)) {
      fprintf(stderr, "bench_terrain: %s\n", e.msg);
      return 1;
    }
    w[r] = now(CLOCK_MONOTONIC) - w0;
    u[r] = now(CLOCK_PROCESS_CPUTIME_ID) - u0;
    *n = tr.n;
    terrain_free(&tr);
  }
  qsort(w, (size_t)repeats, sizeof w[0], bench_cmp_double);
  qsort(u, (size_t)repeats, sizeof u[0], bench_cmp_double);
  *wall = w[repeats / 2];
  *cpu = u[repeats / 2];
  return 0;
}

int main(int argc, char **argv) {
  int repeats = argc > 1 ? atoi(argv[1]) : 5;
  if (repeats < 1 || repeats > 100) {
    fprintf(stderr, "usage: bench_terrain [repeats 1..100]\n");
    return 2;
  }
  /* the last row: the spacing cfg_load derives at 60 km/h and 1 kHz, v / output_hz */
  const double km[5] = {1, 10, 100, 60, 60}, dx[5] = {0.05, 0.05, 0.05, 0.05, 1 / 60.0};
  const char *what[5] = {"1 km", "10 km", "100 km", "1 h at 60 km/h (60 km)",
                         "1 h at 60 km/h, dx v/1kHz"};
  printf("bench_terrain: iso8608 class C, band [0.011, 2.83] cycles/m, dx 0.05 m; medians of "
         "%d repeats\n",
         repeats);
  printf("%-24s %10s %10s %10s %10s %16s %8s\n", "road", "samples", "FFT_M", "wall_s", "cpu_s",
         "cpu_ns_per_MlogM", "growth");
  double prev_t = 0, prev_l = 0;
  for (int i = 0; i < 5; i++) {
    double wall, cpu;
    size_t n;
    if (measure(1e3 * km[i], dx[i], repeats, &wall, &cpu, &n)) return 3;
    size_t m = terrain_iso8608_period(0.011, dx[i], n);
    double mlogm = (double)m * log2((double)m);
    char growth[32] = "-";
    if (i > 0 && i < 3)
      snprintf(growth, sizeof growth, "%.2f", log(cpu / prev_t) / log(km[i] / prev_l));
    printf("%-24s %10zu %10zu %10.4f %10.4f %16.2f %8s\n", what[i], n, m, wall, cpu,
           1e9 * cpu / mlogm, growth);
    prev_t = cpu;
    prev_l = km[i];
  }
  return 0;
}
