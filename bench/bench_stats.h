/* What every benchmark measures with: process and children CPU time, and the median of
 * repeated runs. Linked into each benchmark by pitchx_bench (bench/CMakeLists.txt). */
#ifndef PITCHX_BENCH_STATS_H
#define PITCHX_BENCH_STATS_H

double bench_cpu_now(void);      /* this process's CPU time, s (CLOCK_PROCESS_CPUTIME_ID) */
double bench_self_cpu(void);     /* this process's user + system time, s (getrusage) */
double bench_children_cpu(void); /* user + system time of the reaped children, s */
int bench_cmp_double(const void *a, const void *b); /* qsort order of doubles */
double bench_median(const double *v, int n);        /* of n > 0 values, v left as it is */

#endif
