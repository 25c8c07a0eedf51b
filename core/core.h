/* pitchx core: what every module shares and nothing else. Status codes and the error type
 * (px_strerror says once what each exit status means), atomic output files and folders, the
 * run statistics every engine reports, path joining, and what an interrupt
 * leaves behind (the temporaries and child processes registered here are removed and killed
 * on SIGINT, SIGTERM and SIGHUP once px_signals_install has run).
 *
 * No model code: config/ (the parameter set) builds on this, and every other module on both;
 * the trace the engines emit, whose columns are the vehicle's, is trace/'s (trace.h).
 */
#ifndef PITCHX_CORE_H
#define PITCHX_CORE_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <sys/types.h>
#include <time.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- status and errors */

/* Process exit statuses, and the status every fallible pitchx function returns. */
enum px_status {
  PX_OK = 0,     /* success; for a verification: every criterion passed */
  PX_FAIL = 1,   /* a verification failed its tolerances */
  PX_EINPUT = 2, /* bad input or usage */
  PX_ERUN = 3    /* the run could not complete: solver failure, I/O failure, full disk */
};

/* One error, one line: "FILE:LINE: [section] key: read 'X'; accepted: Y" or similar.
 * No trailing newline. Functions that fail fill it and return the status. */
typedef struct px_err {
  int code;       /* an enum px_status, PX_OK when nothing failed */
  char msg[4096]; /* one line, human readable, names file/line/key where they apply */
} px_err;

/* Formats msg (printf-style), sets e->code = code and returns code. e may be NULL. A message
 * longer than msg keeps its head and its tail from the last "accepted:" (or its last 600
 * bytes), joined by " [...] ", so the reason and what is accepted are never cut off. */
int px_errorf(px_err *e, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Copies s into buf (size n > 0, always terminated) with every control byte (< 0x20, 0x7f)
 * and every byte that is not part of valid UTF-8 written as \xHH, so a file name can never
 * move the cursor, change colours or split a line. Valid UTF-8 and backslashes are kept.
 * Returns buf. Every message that prints a path goes through it (cli_fail escapes the whole
 * line). */
const char *px_escape(const char *s, char *buf, size_t n);
/* Copies src into dst (size n >= 4): whole when it fits, else its first n - 4 bytes and
 * "...", so that a value shown in a message has a bounded length. */
void px_shorten(char *dst, size_t n, const char *src);

/* Writes the formatted text to stderr in one write() (retried only for the rest of a short
 * write), after flushing stderr, so that lines of parallel processes (pool children, MPI ranks,
 * Slurm tasks sharing a log) never interleave inside a line. Returns the bytes written, -1 on
 * failure. Every message line pitchx prints goes through it or through a line-buffered
 * stderr (px_stderr_lines). */
int px_eprintf(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;
/* Makes stderr line-buffered with a buffer larger than any message, so that a line built by
 * several stdio calls leaves in one write() at its newline. The program calls it first. */
void px_stderr_lines(void);

/* pitchx version string, e.g. "0.1.0 (git abc123)". */
const char *px_version(void);

/* ---------------------------------------------------------------- atomic output */

/* A file written under a temporary name beside it (DIR/.pxt-PID-XXXXXX, short whatever the
 * file's name) and renamed into place by px_out_commit, so that an error never leaves half a
 * file behind. Any write error (ENOSPC, EFBIG, EIO) is remembered and reported by commit;
 * messages name the final path. */
typedef struct px_out {
  FILE *f;
  char path[4096];
  char tmp[4200]; /* "" when path is an existing non-regular file (/dev/stdout, a FIFO,
                     /dev/full), which is written in place */
  void *priv;     /* the writer behind f, which remembers the first write error */
} px_out;
int px_out_open(px_out *o, const char *path, px_err *err); /* PX_ERUN when it cannot */
int px_out_commit(px_out *o, px_err *err); /* flush, fsync, check, rename; PX_ERUN on failure */
void px_out_abort(px_out *o);              /* close and remove the temporary */

/* The output contract (docs/hardening.md, "Outputs"): pitchx replaces only what it wrote.
 * Every output folder holds PX_MANIFEST, which lists the command, the version and every
 * entry pitchx wrote. An existing folder is replaced only when it is empty or holds nothing
 * but the entries of its manifest. */
#define PX_MANIFEST ".pitchx-manifest"

/* The command line, as the manifest records it (main calls it first). */
void px_set_invocation(int argc, char **argv);

/* Everything about an output path that can be known before any work, as usage errors
 * (PX_EINPUT, naming the path and how to proceed): an empty path, a last component "." or
 * "..", "." or ".." in the part still to be created, a parent that is not a folder, a
 * read-only or unwritable nearest existing folder, and any overlap with inputs[0..ninputs)
 * (the output is, contains, or lies inside an input; NULL entries and names that do not
 * exist, such as presets, are skipped). is_dir: a folder output (refused onto a file, or onto
 * a folder that is not empty and is not pitchx's own, see PX_MANIFEST); else a file output
 * (refused onto a folder). */
int px_out_check(const char *path, int is_dir, const char *const *inputs, int ninputs, px_err *err);
/* Every component of path within the file system's name limit: PX_EINPUT naming the component
 * and the limit otherwise (px_out_check does this too; for a command that checks its folder
 * itself, as pitchx sweep does). */
int px_out_names_fit(const char *path, px_err *err);
/* "a file", "a folder", "a FIFO (named pipe)", "a symbolic link", "a socket", "a character
 * device", ...: what an entry of that st_mode is, for a message */
const char *px_kind_name(mode_t mode);

/* A whole output directory built under a short temporary folder (.pxt-PID-XXXXXX in the
 * nearest existing folder of the path, so that no parent is created before the commit and a
 * 255-byte name still fits) and swapped into place by px_outdir_commit: the manifest is
 * written, missing parents are made, an old DIR (pitchx's own, checked again) is moved aside
 * to .pxo-PID-XXXXXX and removed only once the new one is in place, and a stale DIR.error of
 * an earlier failure is removed. A failed commit removes the parents it made.
 * px_outdir_begin also removes stale .pxt-PID-* and .pxo-PID-* entries (and the DIR.tmp.PID,
 * DIR.old.PID of older versions) whose process is gone (kill(pid, 0) says ESRCH). */
typedef struct px_outdir {
  char path[4096]; /* final directory */
  char tmp[4200];  /* where files are written meanwhile; join file names to this */
} px_outdir;
int px_outdir_begin(px_outdir *d, const char *path, px_err *err);
int px_outdir_commit(px_outdir *d, px_err *err);
void px_outdir_abort(px_outdir *d); /* removes the temporary tree */
/* Removes the output directory path when pitchx wrote it (px_outdir's manifest lists every
 * entry); a folder with anything else in it is refused (PX_EINPUT) and left as it is. A path
 * that does not exist is PX_OK. */
int px_outdir_remove(const char *path, px_err *err);

/* Where the report of a run that could not complete goes: path itself when it does not exist
 * or is empty, else path + ".error", so that a previous complete output is kept. Writes it to
 * buf (PX_EINPUT when it does not fit). */
int px_outdir_failure_path(const char *path, char *buf, size_t n, px_err *err);

/* Copies msg into buf with every temporary folder name of a px_outdir of this process (or
 * of its parent before a fork) replaced by its final path, so that a write error names the
 * file the user asked for. Returns buf. */
const char *px_outdir_unmask(const char *msg, char *buf, size_t n);

/* The writer lock of an output folder (docs/hardening.md, "Output folders of sweep and ride"):
 * an open-file-description lock (fcntl F_OFD_SETLK) on lock file path, taken at once or
 * refused. key NULL: exclusive, one writer. key given: shared with every holder of the same key
 * (the shards of one sweep: Slurm array tasks), refused while an exclusive holder or holders of
 * another key have it. The file (opened with O_NOFOLLOW | O_NONBLOCK, refused when it is a
 * link, FIFO or device) records the holder's pid, host, key and command line; a refusal is
 * PX_EINPUT "output folder 'FOLDER' is being written by pid N on HOST ('pitchx ...'); accepted:
 * one writer at a time ...". remove: the lock file is removed again at release (a file beside
 * the output, which must not stay). The kernel releases the lock when the process ends, even
 * by kill -9; forked children share it until they end. */
typedef struct px_lock {
  int fd; /* -1 when none is held */
  pid_t owner;
  int remove;
  char path[4200];
  char dir[4200];                   /* the folder that holds the lock file */
  struct timespec t_was[2], t_made; /* its times before and after the file came (remove) */
} px_lock;
int px_lock_take(px_lock *l, const char *folder, const char *path, const char *key, int remove,
                 px_err *err);
void px_lock_release(px_lock *l); /* only the owner removes the file */

/* The writer lock of an output folder written through px_outdir (run, paper, study, ride,
 * compare), taken before any work and held until the process ends: the lock file is
 * NEAREST/.pxl-HASH in the nearest existing folder of path (where px_outdir builds the new
 * folder; HASH is FNV-1a 64 of the output's absolute path, so every spelling of one output
 * meets the same file), removed again at exit or on a signal, and a leftover of kill -9 is
 * removed by the next px_outdir_begin there once nobody holds it. A second writer into the
 * same output is PX_EINPUT naming the holder. */
int px_outdir_lock(const char *path, px_err *err);

/* What exit status `status` means, in one short phrase: "success", "a verification failed its
 * tolerances", "bad input or usage", "the run could not complete (solver failure, I/O error,
 * full disk)", "interrupted" (128 + signal). The one place these meanings are written. */
const char *px_strerror(int status);
/* strerror(e) of a failed write with what a person can act on: for EFBIG the file size limit
 * (RLIMIT_FSIZE, `ulimit -f`) in bytes, which main makes a write error instead of SIGXFSZ. A
 * per-thread buffer, valid until the next call. */
const char *px_write_strerror(int e);

/* ---------------------------------------------------------------- numbers */

/* The strict reading of a number, written once: 1 when the whole of s (NUL-terminated) reads
 * by strtod as one finite number, which goes to *v; 0 (and *v untouched) when s is empty, holds
 * anything after the number (a blank included), or reads as infinite or NaN (overflow
 * included). errno is as strtod left it (ERANGE on underflow too), for a caller that refuses
 * that as well. */
int px_parse_finite(const char *s, double *v);

/* What px_parse_number found, in the order it checks: the whole of s read as one number
 * (PX_NUM_OK), or one that underflowed (PX_NUM_UNDERFLOW: strtod's ERANGE with a finite value,
 * 0 or subnormal, which is still written to *v: a caller that refuses it does so itself), or
 * the first thing wrong: s empty, no number at its start, text after the number (*rest points
 * at it; a trailing blank counts), a number too large for a double (ERANGE, +-HUGE_VAL), or
 * "inf"/"nan" written out. Leading blanks are skipped, as strtod does, and hexadecimal
 * ("0x10" = 16) is read, as strtod does; every strict reading of a number in pitchx (the key
 * table, the command-line options, the compare's --scale and --gate, the environment) is
 * this one, each with its own range and message. */
enum px_num_status {
  PX_NUM_OK = 0,
  PX_NUM_UNDERFLOW,
  PX_NUM_EMPTY,
  PX_NUM_NONE,
  PX_NUM_TRAILING,
  PX_NUM_OVERFLOW,
  PX_NUM_NONFINITE
};
/* *v is written for PX_NUM_OK and PX_NUM_UNDERFLOW only; rest may be NULL; errno is as strtod
 * left it. */
enum px_num_status px_parse_number(const char *s, double *v, const char **rest);

/* The strict reading of a decimal integer, written once: s is an optional sign (only with
 * sign_ok: '+' or '-') and one or more digits 0-9, nothing else (no blank, no "0x"); *mag gets
 * its magnitude and *negative the sign. PX_NUM_OK, PX_NUM_EMPTY (s empty), PX_NUM_NONE
 * (anything else in s, a lone sign included) or PX_NUM_OVERFLOW (the magnitude above
 * ULLONG_MAX); *mag and *negative are written for PX_NUM_OK only. The key table's integers
 * and the sweep file's counts read through it, each with its own range. */
enum px_num_status px_parse_decimal(const char *s, int sign_ok, unsigned long long *mag,
                                    int *negative);

/* The shortest %.Pg text of v that reads back to it, written once: P from min_prec (from 1
 * for a subnormal v, whose few bits read back from fewer digits) up to 17, the first P whose
 * text strtod reads back (with back: back(strtod(text)) == back_to, for a number shown in
 * another unit than the one it is held in, as a key in degrees held in radians) and, with
 * plain, that has no exponent where %g can do without one (1e-4 <= |v| < 1e16: "100000", not
 * "1e+05"). %.17g when none does (and for infinite or NaN v). Writes buf (size n) and returns
 * the length snprintf gave. The three uses differ on purpose: reports/ (JSON, JUnit) start at
 * min_prec 15, so that %g prints 100000 and 1e+15 as %.15g does (the first of 15, 16, 17
 * digits that reads back has the fewest digits); the sweep's factor values ask for plain
 * text, since they become case folder names and --set values a person reads; the key
 * table's degrees read back through deg * pi / 180 to the radians they are held in. */
typedef struct px_shortest {
  int min_prec;           /* 1 to 17 (below 1 taken as 1) */
  int plain;              /* no exponent for 1e-4 <= |v| < 1e16 */
  double (*back)(double); /* NULL: the text must read back to v itself */
  double back_to;         /* what back(strtod(text)) must equal */
} px_shortest;
int px_fmt_shortest(char *buf, size_t n, double v, const px_shortest *rule); /* rule NULL: P
                                                                                 from 1, %g */

/* ---------------------------------------------------------------- random stream */

/* The one PRNG of pitchx: the sweep's lhs and morris designs (sweep/) and the random phases of
 * the ISO 8608 road (terrain/) draw from it, and a caller can redraw a plan's cases or draw its
 * own reproducible stream. xoshiro256** 1.0 (Blackman and Vigna 2018, prng.di.unimi.it), its
 * state seeded by four outputs of splitmix64 from the seed. Integer
 * arithmetic only (the reference code's), so a seed gives the same stream on every machine:
 * splitmix64 from state 0 gives 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4, ...; xoshiro256** from
 * s = {1, 2, 3, 4} gives rotl(2 * 5, 7) * 9 = 11520, then 0. */
typedef struct px_rng {
  uint64_t s[4];
} px_rng;

/* One splitmix64 output; advances *state. */
uint64_t px_splitmix64(uint64_t *state);
/* s[i] = splitmix64 outputs 1..4 from state = seed (the designs use the sweep's seed, the
 * ISO 8608 road its [terrain] seed). */
void px_rng_seed(px_rng *g, uint64_t seed);
/* The next 64-bit output of xoshiro256**. */
uint64_t px_rng_next(px_rng *g);
/* (next >> 11) 2^-53: uniform on [0, 1) with 53 bits. */
double px_rng_unit(px_rng *g);
/* Uniform on [0, n), unbiased (outputs in the top partial block of 2^64 are redrawn); 0 for
 * n <= 1. */
uint64_t px_rng_below(px_rng *g, uint64_t n);
/* a := a uniform random permutation of 0..n-1 (Fisher-Yates from the last element down, with
 * px_rng_below(i + 1) for element i). */
void px_rng_permute(px_rng *g, int *a, int n);

/* FNV-1a 64: h continued over n bytes of data (h = PX_FNV1A64_OFFSET to begin; prime
 * 0x100000001b3). "" gives the offset, "a" 0xaf63dc4c8601ec8c. The one hash of pitchx: the
 * sweep's config digest, its lock key, and the name of a command's lock file. */
#define PX_FNV1A64_OFFSET 0xcbf29ce484222325ULL
uint64_t px_fnv1a64(uint64_t h, const void *data, size_t n);

/* ---------------------------------------------------------------- paths */

/* Joins dir and name as "dir/name" into buf (PX_EINPUT when it does not fit). */
int px_path_join(char *buf, size_t n, const char *dir, const char *name, px_err *err);

/* mkdir -p of the parent folders of path (not path itself, which px_outdir creates).
 * PX_EINPUT when path is too long or a parent is not a folder, PX_ERUN when a folder cannot
 * be made. */
int px_mkdir_parents(const char *path, px_err *err);

/* Ends a file written through px_out after a writer returned rc: commits it when rc is PX_OK;
 * otherwise removes the temporary and makes sure err names the file. Returns the status. */
int px_out_finish(px_out *o, int rc, px_err *err);

/* ---------------------------------------------------------------- interrupts */

/* px_signals_install, at the start of main, sets a handler for SIGINT, SIGTERM and SIGHUP
 * that removes every registered temporary (a .pxt-PID-XXXXXX file or folder of
 * px_out/px_outdir), kills and reaps every registered child process, and ends the process with
 * _exit(128 + signal): 130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP.
 *
 * Each registration records the pid that made it. A forked child inherits the handler and the
 * table, but never removes or kills what its parent registered: in a process other than the
 * one that installed the handler, the handler restores the default action and re-raises, so
 * the parent sees "killed by signal N".
 *
 * The handler calls only async-signal-safe functions (unlink, unlinkat, rmdir, openat, close,
 * kill, waitpid, getpid, sigaction, raise, _exit) plus getdents64, a thin system-call wrapper
 * (Linux, glibc >= 2.30) used instead of opendir/readdir, which allocate. Registering and
 * unregistering are not reentrant with each other, but the handler only reads slots whose
 * path is complete: a slot becomes visible by its `used` flag, written last. Without
 * px_signals_install the registrations are kept but nothing acts on them. */

/* Max temporaries and children registered at once (further registrations return -1). */
#define PX_SIGNALS_MAX_TMP 32
#define PX_SIGNALS_MAX_CHILD 8

/* Sets the handler (a signal that is ignored when the process starts, as under nohup, stays
 * ignored). 0, or -1 when sigaction failed. */
int px_signals_install(void);

/* A temporary file or directory tree to remove on a signal. path is copied (at most 4199
 * bytes); a relative path is taken against the working directory, which pitchx never
 * changes. 0, or -1 when the table is full or the path too long. */
int px_signals_register_tmp(const char *path);
/* Forgets path (registered by this process), after it was renamed into place or removed. */
void px_signals_unregister_tmp(const char *path);

/* A child process to SIGKILL and reap on a signal. */
int px_signals_register_child(pid_t pid);
/* fork() with SIGINT, SIGTERM and SIGHUP held until the child is registered, so an interrupt
 * never falls between the fork and the registration; the child dies with its parent, even of
 * kill -9 (Linux: PR_SET_PDEATHSIG, and a check that the parent is still the one that forked).
 * Returns fork()'s value. */
pid_t px_signals_fork(void);
void px_signals_unregister_child(pid_t pid);

/* ---------------------------------------------------------------- run statistics */

/* Lift-off bookkeeping over output rows (both models, identical definition). */
typedef struct tire_summary {
  size_t rows;         /* rows seen */
  size_t tensile_rows; /* rows with the bilateral spring force kt (Y - z1) < 0 */
  double min_force_N;  /* most tensile (most negative) kt (Y - z1) seen */
  double max_force_N;  /* largest compressive force seen */
} tire_summary;
void tire_summary_init(tire_summary *s);
void tire_summary_add(tire_summary *s, double spring_force_N);
double tire_summary_fraction(const tire_summary *s); /* tensile_rows / rows */

/* Solver statistics every model reports (fields a model does not have stay -1). */
typedef struct run_stats {
  long steps;       /* integrator or engine steps */
  long rhs_evals;   /* right-hand-side evaluations */
  long jac_evals;   /* Jacobian evaluations */
  long err_fails;   /* error-test failures */
  long conv_fails;  /* nonlinear-solver convergence failures */
  long root_events; /* located contact events */
  long restarts;    /* solver restarts (stop times at terrain kinks, events) */
  long rejected;    /* an engine's adaptive step: steps taken again (rejected), -1 when n/a;
                       steps counts every step, the rejected and the discarded ones too */
  double step_min_s, step_max_s; /* an adaptive engine: smallest and largest accepted step, s;
                                    -1 when n/a */
  double settle_s;               /* time spent settling (simulated s for mbd), -1 when n/a */
  double wall_s;                 /* wall time of the run, s */
  tire_summary tire;
} run_stats;
void run_stats_init(run_stats *s);

/* Monotonic wall clock, s. */
double px_now(void);

#ifdef __cplusplus
}
#endif
#endif
