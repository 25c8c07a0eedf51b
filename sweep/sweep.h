/* pitchx sweep: designs over config keys, the sweep file, sensitivity measures and shards.
 *
 * A sweep is a list of cases; each case is an id (0 .. ncases-1) and one "section.key=value"
 * override per factor, the same strings `pitchx run --set` takes, so a case is run by
 * cfg_load(spec.base, sweep_case_sets(plan, id), plan.nfactors, ...). Nothing here runs a
 * model: the run pipeline takes the plan, runs the cases and hands the measured outputs
 * back to sweep_morris / sweep_src (docs/sweep.md).
 */
#ifndef PITCHX_SWEEP_H
#define PITCHX_SWEEP_H

#include "config.h"

#include <stddef.h>
#include <stdint.h>
#include <sys/types.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- limits */

#define SWEEP_MAX_FACTORS 32          /* factors in one sweep */
#define SWEEP_DEFAULT_MAX_CASES 10000 /* cases without max_cases / --max-cases */
#define SWEEP_KEY_MAX 260             /* "section.key" with its NUL */

/* ---------------------------------------------------------------- the sweep file */

typedef enum sweep_design {
  SWEEP_GRID = 0, /* full factorial over every factor's levels */
  SWEEP_LHS,      /* Latin hypercube: n samples over the factors' ranges */
  SWEEP_MORRIS    /* elementary effects: r trajectories over p levels of the ranges */
} sweep_design;

/* "grid", "lhs", "morris", indexed by sweep_design. */
extern const char *const sweep_design_names[3];

/* One factor: a config key with a list of values or a numeric range a:step:b. */
typedef struct sweep_factor {
  char key[SWEEP_KEY_MAX]; /* "terrain.speed_kmh" */
  int line;                /* line in the sweep file */
  int is_range;            /* 1: a:step:b; 0: a comma-separated list */
  double lo, step, hi;     /* the range as written (lo = a, hi = b; a may exceed b) */
  int nlevels;             /* grid levels: the list, or the range expanded */
  char **levels;           /* text of each grid level (a list's items as written; a range's
                              values as the shortest decimal, %.15g) */
  int numeric;             /* 1 when every level is a finite number */
} sweep_factor;

/* The [slurm] section: how `--slurm` submits the sweep as a job array. */
#define SWEEP_SLURM_MAX_EXTRA 16
typedef struct sweep_slurm {
  char partition[128]; /* partition, or a comma-separated list; "" the cluster's default */
  char time_limit[32]; /* per array task, Slurm's format (M, M:S, H:M:S, D-H, D-H:M, D-H:M:S,
                          UNLIMITED); "" the partition's default */
  int cpus_per_task;   /* default 1 */
  int max_parallel;    /* the %MAX of --array=0-(N-1)%MAX; 0 no limit */
  int nextra;
  char extra[SWEEP_SLURM_MAX_EXTRA][256]; /* further #SBATCH options, e.g. "--mem=2G" */
} sweep_slurm;

typedef struct sweep_spec {
  char name[4096];     /* the sweep file as given */
  char base[4096];     /* preset name, or the base INI path resolved against the
                          sweep file's folder */
  sweep_design design; /* default grid */
  int n;               /* lhs: samples */
  uint64_t seed;       /* lhs, morris: PRNG seed (default 1) */
  int r;               /* morris: trajectories (default 10) */
  int levels;          /* morris: p, even, >= 2 (default 4) */
  int candidates;      /* morris: trajectories drawn, of which the r most spread are kept
                          (Campolongo et al. 2007 criterion, greedy); default r: no selection */
  long max_cases;      /* the case limit in force */
  long ncases;         /* cases the design makes */
  int nfactors;
  sweep_factor factors[SWEEP_MAX_FACTORS]; /* in file order */
  sweep_slurm slurm;                       /* the [slurm] section (defaults when absent) */
} sweep_spec;

/* Reads a sweep file (the config's strict INI reader): a [sweep] section with base, design,
 * n, seed, r, levels, candidates, max_cases and one "section.key = list | a:step:b" line per
 * factor, and optionally a [slurm] section with partition, time_limit, cpus_per_task, max_parallel
 * and extra (whitespace-separated further sbatch options). Every factor value is checked by loading
 * the base with it as a --set; the case count is checked against max_cases, which
 * max_cases_override (> 0: --max-cases) replaces. On error fills err with one line "FILE:LINE:
 * [sweep] KEY: read '...'; accepted: ..." (the config reader's own message, relocated to the sweep
 * line, when a value does not fit its key) and returns PX_EINPUT. Writes nothing. Free with
 * sweep_spec_free even after an error. */
int sweep_load(const char *path, long max_cases_override, sweep_spec *s, px_err *err);
/* As sweep_load for text in memory; name stands for the file (and gives the folder a
 * relative base path is resolved against). */
int sweep_load_buffer(const char *name, const char *data, size_t len, long max_cases_override,
                      sweep_spec *s, px_err *err);
void sweep_spec_free(sweep_spec *s);

/* ---------------------------------------------------------------- the plan: cases */

typedef struct sweep_plan {
  sweep_design design;
  int nfactors, ncases;
  char (*keys)[SWEEP_KEY_MAX]; /* nfactors factor keys */
  char **sets;                 /* ncases * nfactors "section.key=value", case-major */
  double *x;                   /* ncases * nfactors values as numbers (NaN for words) */
  double *u;                   /* morris: ncases * nfactors positions in [0, 1]; else NULL */
  double *lo, *hi;             /* nfactors range bounds (NaN for lists) */
  int r, levels;               /* morris: trajectories, p; cases are r blocks of nfactors+1 */
} sweep_plan;

/* Builds the cases of a loaded spec.
 *   grid:   lexicographic, the first factor in file order varying slowest (nested loops in
 *           file order), levels in the order written;
 *   lhs:    case i, factor f: lo + (perm_f[i] + u_fi)/n (hi - lo), perm_f a permutation of
 *           0..n-1 (Fisher-Yates) and u in [0,1), drawn in factor order from xoshiro256**
 *           seeded through splitmix64 (the same on every machine);
 *   morris: r trajectories of nfactors+1 cases (Morris 1991; Campolongo et al. 2007 form
 *           B* = (J x* + (D/2)[(2B - J) D* + J]) P*), levels j/(p-1) of [lo, hi]; with
 *           candidates > r, that many are drawn and the r of largest spread kept, in the
 *           order they were drawn.
 * PX_OK, or PX_ERUN without memory. Free with sweep_plan_free. */
int sweep_plan_build(const sweep_spec *s, sweep_plan *p, px_err *err);
void sweep_plan_free(sweep_plan *p);

/* The nfactors overrides of case id, to pass as cfg_load's sets. */
const char *const *sweep_case_sets(const sweep_plan *p, int id);

/* The batch script of `--slurm` (and of its --dry-run): #SBATCH lines for the job name, the
 * array 0-(nshards-1)[%max_parallel], CPUs per task, partition, time limit, output files
 * (log_dir/%A_%a.out when log_dir is not NULL) and the extra options, then
 *   exec ARGV... --shard "$SLURM_ARRAY_TASK_ID/nshards"
 * with every argument single-quoted for sh. PX_OK, or PX_EINPUT when buf is too small,
 * nshards < 1 or log_dir holds a blank, quote, '%' or a backslash (sbatch would split
 * or expand it). */
int sweep_slurm_script(const sweep_slurm *sl, int nshards, const char *const *argv, int argc,
                       const char *log_dir, char *buf, size_t n, px_err *err);

/* ---------------------------------------------------------------- the designs' random stream */

/* The PRNG behind the lhs and morris designs, public so that a caller can redraw a plan's
 * cases or draw its own reproducible stream: xoshiro256** 1.0 (Blackman and Vigna 2018,
 * prng.di.unimi.it), its state seeded by four outputs of splitmix64 from the seed. Integer
 * arithmetic only (the reference code's), so a seed gives the same stream on every machine:
 * splitmix64 from state 0 gives 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4, ...; xoshiro256** from
 * s = {1, 2, 3, 4} gives rotl(2 * 5, 7) * 9 = 11520, then 0. */
typedef struct sweep_rng {
  uint64_t s[4];
} sweep_rng;

/* One splitmix64 output; advances *state. */
uint64_t sweep_splitmix64(uint64_t *state);
/* s[i] = splitmix64 outputs 1..4 from state = seed (the designs use the sweep's seed). */
void sweep_rng_seed(sweep_rng *g, uint64_t seed);
/* The next 64-bit output of xoshiro256**. */
uint64_t sweep_rng_next(sweep_rng *g);
/* (next >> 11) 2^-53: uniform on [0, 1) with 53 bits. */
double sweep_rng_unit(sweep_rng *g);
/* Uniform on [0, n), unbiased (outputs in the top partial block of 2^64 are redrawn); 0 for
 * n <= 1. */
uint64_t sweep_rng_below(sweep_rng *g, uint64_t n);
/* a := a uniform random permutation of 0..n-1 (Fisher-Yates from the last element down, with
 * sweep_rng_below(i + 1) for element i). */
void sweep_rng_permute(sweep_rng *g, int *a, int n);

/* ---------------------------------------------------------------- sensitivity */

/* Morris elementary effects of factor f, with positions u in [0, 1] (the range mapped to
 * the unit interval): EE = (y(u + D e_f) - y(u)) / D, D = p/(2(p-1)). mu = mean EE,
 * mu_star = mean |EE| (Campolongo et al. 2007), sigma = sample standard deviation (n - 1)
 * of EE; all in the output's unit per the factor's whole range. NaN when nee is too small
 * (sigma needs two). */
typedef struct sweep_morris_effect {
  double mu, mu_star, sigma;
  int nee; /* elementary effects used (a NaN output drops the ones it is part of) */
} sweep_morris_effect;

/* y[ncases] in case order (NaN for a case that failed). out[nfactors]. PX_EINPUT when the
 * plan is not a Morris design. */
int sweep_morris(const sweep_plan *p, const double *y, sweep_morris_effect *out, px_err *err);

/* Standardized regression coefficients: least squares y = b0 + sum b_f x_f over the cases
 * with a finite y (LAPACKE dgels), SRC_f = b_f s_f / s_y (sample standard deviations), and
 * R^2 = 1 - SS_res / SS_tot. Factors whose levels are words or constant get NaN and are left
 * out of the fit. y[ncases]; src[nfactors]. PX_EINPUT when there are not more finite cases
 * than coefficients, y is constant or the factors are collinear; PX_ERUN without memory. */
int sweep_src(const sweep_plan *p, const double *y, double *src, double *r2, px_err *err);

/* ---------------------------------------------------------------- shards and gathering */

/* Shard i of n (0 <= i < n): case ids i, i + n, i + 2n, ... below ncases, in ascending order
 * into ids (which may be NULL). Returns their count (ncases/n or one more), -1 for a bad i,
 * n. Every id is in exactly one shard; consecutive cases, which cost alike, are spread. */
int sweep_shard(int i, int n, int ncases, int *ids);

/* Parses "I/N" (--shard) with 0 <= I < N. PX_OK or PX_EINPUT with a message. */
int sweep_shard_parse(const char *text, int *i, int *n, px_err *err);

/* The gathering order is ascending case id, whatever order workers, array tasks or ranks
 * finished in. have[ncases] marks the cases whose result is present: returns how many are
 * missing and lists them in buf as ranges ("3, 7-9"), shortened with "..." past n bytes. */
int sweep_missing(const unsigned char *have, int ncases, char *buf, size_t n);

/* ---------------------------------------------------------------- running a sweep */

/* How `pitchx sweep` runs the cases (sweep/exec.c, pool.c) and gathers them (gather.c). */
typedef struct sweep_exec_opts {
  const char *dir;         /* the results folder: DIR/cases/ID.json, DIR/runs/ID/ */
  int jobs;                /* worker processes, >= 1 */
  int deterministic;       /* every time written as 0 */
  int resume;              /* skip the cases whose result file is complete */
  int keep_runs;           /* keep every case's full run report under DIR/runs/ID/ */
  const char *const *sets; /* the user's --set overrides, applied after the case's */
  int nsets;
  int shard_i, shard_n; /* run shard I of N only (shard_n 0: every case) */
  int progress;         /* 0 none, 1 a line per case, 2 one updating line (terminal) */
  int report_only;      /* write the case's run report DIR/runs/ID/ only, never its result
                           file (the gathering's re-run of the worst case) */
} sweep_exec_opts;

/* Runs every case of the plan (of the shard) that is not complete yet, o->jobs at a time,
 * each in its own process: a case that crashes, is killed or blows up is written as an error
 * with its message and the others go on. Returns PX_OK when every case ran (pass, fail or
 * error alike), PX_ERUN (err) when the folder or the processes could not be made. */
int sweep_exec(const sweep_spec *s, const sweep_plan *p, const sweep_exec_opts *o, px_err *err);

/* Runs one case (id) in a forked process of its own and waits for it; its result file is
 * written by that process, or here when it could not (killed, crashed). What an MPI worker
 * calls. Returns the case's status (PX_OK, PX_FAIL, PX_EINPUT, PX_ERUN). */
int sweep_exec_case(const sweep_spec *s, const sweep_plan *p, const sweep_exec_opts *o, int id);

/* The two halves of sweep_exec_case, for a caller that does something else while the case
 * runs (MPI's rank 0 answers the other ranks): sweep_exec_start forks the case's process and
 * returns its pid, or -1 when no process could be made (the case's error file is written
 * then); sweep_exec_reap takes the wait status of that pid, once it has been reaped, and
 * returns the case's status as sweep_exec_case does. */
pid_t sweep_exec_start(const sweep_spec *s, const sweep_plan *p, const sweep_exec_opts *o, int id);
int sweep_exec_reap(const sweep_plan *p, const sweep_exec_opts *o, int id, pid_t pid, int ws);

/* The results folder's own entries (docs/hardening.md, "Output folders of sweep and ride"):
 * the case files are read only when they are regular files of at most SWEEP_CASE_FILE_MAX
 * bytes (a case file is about 3 kB); the writer lock is DIR/SWEEP_LOCK_FILE. */
#define SWEEP_CASE_FILE_MAX (1L << 20)
#define SWEEP_LOCK_FILE ".pitchx-lock"

/* Before any work: every entry of DIR that pitchx reads, writes, renames or removes (cases/,
 * runs/, slurm/, the case files and cases/.worst-margin, runs/ID/ with its manifest and
 * report.html, sweep.*, the manifest and the lock file) is absent or of its own kind, looked at
 * without following links: a symbolic link, FIFO, device or folder where pitchx keeps a regular
 * file (or anything but a folder where it keeps a folder), or a case file over the cap, is
 * PX_EINPUT naming the path and what to do. A DIR that does not exist is PX_OK. */
int sweep_dir_check(const char *dir, px_err *err);

/* Removes every DIR/cases/ID.json (a run without --resume starts afresh). */
void sweep_clear_cases(const char *dir);

/* 1 when DIR/cases/ID.json is there and belongs to this plan's case id. */
int sweep_case_done(const sweep_plan *p, const char *dir, int id);

/* Gathers DIR/cases/ in ascending case id and writes sweep.csv, sweep.json, junit.xml and
 * sweep.html into dir (each atomically), re-running the worst case for its full report when
 * it was not kept. With missing cases: PX_EINPUT naming them (sweep_missing), nothing
 * written, unless partial. axes: "KEY,KEY" for the heat maps (NULL: the first two numeric
 * factors). Returns the sweep's status: PX_OK every case passed, PX_FAIL one failed its
 * tolerances, PX_ERUN one could not complete (or writing failed, err). *nmissing, when not
 * NULL, receives the count of missing cases. */
int sweep_gather(const sweep_spec *s, const sweep_plan *p, const sweep_exec_opts *o, int partial,
                 const char *axes, int *nmissing, px_err *err);

/* --slurm: writes the batch script (sweep_slurm_script, logs under DIR/slurm/) as
 * DIR/slurm/job.sh and submits it with sbatch (found on PATH; --wait when wait). argv: the
 * command every array task runs, before its --shard. dry_run prints the script on stdout and
 * submits nothing. PX_EINPUT without sbatch on PATH; PX_ERUN when sbatch failed. */
int sweep_slurm_submit(const sweep_spec *s, int nshards, const char *const *argv, int argc,
                       const char *dir, int wait, int dry_run, px_err *err);

/* 1 and the path in buf when prog is an executable file in a folder of $PATH. */
int sweep_which(const char *prog, char *buf, size_t n);

#ifdef __cplusplus
}
#endif
#endif
