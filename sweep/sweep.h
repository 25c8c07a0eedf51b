/* pitchx sweep: designs over config keys, the sweep file, sensitivity measures and shards.
 *
 * A sweep is a list of cases; each case is an id (0 .. ncases-1) and one "section.key=value"
 * override per factor, the same strings `pitchx run --set` takes, so a case is run by
 * cfg_load(spec.base, sweep_case_sets(plan, id), plan.nfactors, ...). sweep/ also runs them:
 * sweep_exec (pool.c) runs each case as a complete run of the run pipeline (run.h) in a child
 * process, on this machine, a shard, Slurm or MPI, and the summary (summarize.c) gathers the
 * measured outputs into sweep_morris / sweep_src (docs/sweep.md).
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
  double lo, step, hi;     /* the range (lo = a, hi = b as written for grid; lhs and morris
                              sort them, lo <= hi) */
  double from, to;         /* the range as written: a, b (a may exceed b) */
  int nlevels;             /* grid levels: the list, or the range's count */
  char **levels;           /* a list's items as written; NULL for a range, whose levels are
                              made on demand (sweep_factor_level), so that a range of 1e9
                              values costs no memory */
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

/* The text of level j of a factor: a list's item as written, or a range's a + j step printed
 * %.15g (exactly b when within 1e-9 step of it). */
void sweep_factor_level(const sweep_factor *f, int j, char *buf, size_t n);

/* ---------------------------------------------------------------- the plan: cases */

typedef struct sweep_plan {
  sweep_design design;
  int nfactors, ncases;
  char (*keys)[SWEEP_KEY_MAX]; /* nfactors factor keys */
  double *x;                   /* lhs, morris: ncases * nfactors values as numbers (NaN for
                                  words), case-major; NULL for a grid (sweep_plan_x) */
  double *u;                   /* morris: ncases * nfactors positions in [0, 1]; else NULL */
  double *lo, *hi;             /* nfactors range bounds (NaN for lists) */
  int r, levels;               /* morris: trajectories, p; cases are r blocks of nfactors+1 */
  /* the rest is private to sweep/: */
  const sweep_factor *factors;  /* the spec's (a plan lives no longer than its spec) */
  const char *base;             /* the spec's base config */
  const char *const *user_sets; /* the user's --set lines, applied after the case's */
  int nuser_sets;               /* (sweep_plan_user_sets) */
  long *stride;                 /* grid: case i has factor f at (i / stride_f) mod n_f */
  size_t *width;                /* the scratch of sweep_case_sets, per factor */
  char *scratch;
  char **cur;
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

/* The nfactors overrides of case id, to pass as cfg_load's sets, made from the index (a grid
 * holds no table: its memory does not grow with the number of cases). The strings live in the
 * plan until the next call on the same plan. NULL for an id outside the plan. */
const char *const *sweep_case_sets(const sweep_plan *p, int id);
/* Case id's value of factor f as a number (NaN for a word, or outside the plan). */
double sweep_plan_x(const sweep_plan *p, int id, int f);
/* Bytes the plan of a loaded spec will hold (docs/sweep.md): grid 0; lhs 8 n k + 4 n;
 * morris 16 ncases k + 4 M (k+1) k (+ 16 M^2 with candidates M > r). */
double sweep_plan_memory_B(const sweep_spec *s);
/* The user's --set lines that every case applies after its own (sets must outlive p). */
void sweep_plan_user_sets(sweep_plan *p, const char *const *sets, int nsets);

/* The batch script of `--slurm` (and of its --dry-run): #SBATCH lines for the job name, the
 * array 0-(nshards-1)[%max_parallel], CPUs per task, partition, time limit, output files
 * (log_dir/%A_%a.out when log_dir is not NULL) and the extra options, then
 *   exec ARGV... --shard "$SLURM_ARRAY_TASK_ID/nshards"
 * with every argument single-quoted for sh. PX_OK, or PX_EINPUT when buf is too small,
 * nshards < 1 or log_dir holds a blank, quote, '%' or a backslash (sbatch would split
 * or expand it). */
int sweep_slurm_script(const sweep_slurm *sl, int nshards, const char *const *argv, int argc,
                       const char *log_dir, char *buf, size_t n, px_err *err);

/* ---------------------------------------------------------------- the cost guard, the digest */

/* Limits of a whole sweep (sweep/guard.c, docs/sweep.md "The cost guard"), refused with
 * PX_EINPUT before anything runs unless --allow-long. */
#define SWEEP_GUARD_MAX_CASE_S 1e5   /* the cases' estimated times added up: about 28 h */
#define SWEEP_GUARD_MAX_MEMORY_B 2e9 /* the plan, the gathered cases, a case per job */
#define SWEEP_GUARD_MAX_OUTPUT_B 4e9 /* case files and kept run reports */
#define SWEEP_CASE_MIN_S 0.05        /* a case's least time: fork, settling, compare, write */
#define SWEEP_CASE_TABLE_B 8192.0    /* a gathered case in memory (its criteria included) */
#define SWEEP_CASE_FILE_B 4096.0     /* one DIR/cases/ID.json */

typedef struct sweep_estimate {
  double cases;
  double case_s;            /* every case's estimate added up, s */
  double wall_s;            /* case_s / jobs */
  double memory_B;          /* the plan + cases x SWEEP_CASE_TABLE_B + jobs x the largest case */
  double output_B;          /* case files, every run report with --keep-runs, else the largest */
  double case_max_s;        /* the longest case */
  double case_max_memory_B; /* the largest case's memory */
  int worst_id;             /* the longest case, -1 none */
  int jobs;
} sweep_estimate;

/* Before the plan is made: the user's --set lines on the base (cfg_load's own message, "--set
 * #N: ...", as `pitchx run` gives it; a --set of a swept key is noted on stderr, as it replaces
 * the factor's value in every case), and the sweep bounded from
 * its number of cases alone, each case at its least (SWEEP_CASE_MIN_S, SWEEP_CASE_TABLE_B,
 * SWEEP_CASE_FILE_B): so a grid of 1e9 cases is refused at once. PX_EINPUT with one line. */
int sweep_guard_spec(const sweep_spec *s, const char *const *sets, int nsets, int jobs,
                     int allow_long, sweep_estimate *e, px_err *err);
/* Every case's resolved config (sweep_case_config, terrain_resolve_run) through the run's
 * guard (run_guard_check: the plausibility of the verdict and the limits of one run), each
 * estimate added up and the sums against the limits. PX_EINPUT "SWEEP: case ID (NAME): why"
 * for the first case refused, or the totals. */
int sweep_guard_cases(const sweep_spec *s, const sweep_plan *p, int jobs, int keep_runs,
                      int allow_long, sweep_estimate *e, px_err *err);

/* Case id's config as it runs: cfg_load of the base with the case's overrides, then the
 * user's (sweep_plan_user_sets); a refusal names the factor or the user's --set #N. */
int sweep_case_config(const sweep_plan *p, int id, cfg_config *c, px_err *err);
/* FNV-1a 64 of "pitchx VERSION\n", then "section.key=value\n" for every key of c (cfg_visit,
 * table order), then the bytes of the csv or crg terrain file it reads. */
uint64_t sweep_config_digest(const cfg_config *c);
/* sweep_config_digest of case id's config. */
int sweep_case_digest(const sweep_plan *p, int id, uint64_t *digest, px_err *err);
/* FNV-1a 64 of n bytes (offset basis 0xcbf29ce484222325, prime 0x100000001b3). */
uint64_t sweep_fnv1a64(const void *data, size_t n);

/* ---------------------------------------------------------------- the designs' random stream */

/* The lhs and morris designs draw from core's px_rng (core.h), seeded with the sweep's seed:
 * px_rng_seed, px_rng_unit, px_rng_below, px_rng_permute. */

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

/* How `pitchx sweep` runs the cases (sweep/pool.c, case.c) and gathers them (gather.c). */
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
 * submits nothing. PX_EINPUT without sbatch on PATH, or when sbatch failed (nothing was
 * submitted); PX_ERUN when the script could not be written. */
int sweep_slurm_submit(const sweep_spec *s, int nshards, const char *const *argv, int argc,
                       const char *dir, int wait, int dry_run, px_err *err);

/* Before --slurm writes or submits anything: PX_EINPUT with what to do (SLURM_CONF,
 * scripts/slurm-local) when $SLURM_CONF names no file or `scontrol ping` (on PATH) fails or
 * gives no answer in 20 s; PX_OK otherwise (also without scontrol: sbatch's failure is then
 * PX_EINPUT too, as nothing was submitted). */
int sweep_slurm_ping(px_err *err);

/* 1 and the path in buf when prog is an executable file in a folder of $PATH. */
int sweep_which(const char *prog, char *buf, size_t n);

#ifdef __cplusplus
}
#endif
#endif
