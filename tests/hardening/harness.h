/* tests/hardening: running the built pitchx binary as a user would, and looking at what it
 * left on disk. */
#ifndef PITCHX_TESTS_HARDENING_HARNESS_H
#define PITCHX_TESTS_HARDENING_HARNESS_H

#include <stddef.h>
#include <sys/resource.h>
#include <sys/types.h>

/* One run of the binary. Fill the inputs, call hx_run (or hx_start ... hx_wait). */
typedef struct hx_proc {
  /* inputs */
  const char *argv[64];    /* argv[0] is ignored (PITCHX_EXE is used), NULL-terminated */
  const char *cwd;         /* working directory of the child, NULL: the test's */
  const char *stdout_path; /* NULL: a file in the scratch dir (read back into out) */
  double timeout_s;        /* killed with SIGKILL after this, 0: 120 s */
  long fsize_limit;        /* > 0: RLIMIT_FSIZE in bytes and SIGXFSZ ignored in the child */
  int ignore_sigint;       /* 1: SIGINT ignored in the child, as for `cmd &` in a script */
  int as_nobody;           /* 1 (as root): the child drops to uid/gid 65534 before exec, so that
                    permission bits stop it as they stop a user */
  /* outputs */
  pid_t pid;
  int status;       /* raw wait status */
  int exited, code; /* WIFEXITED, WEXITSTATUS */
  int signaled, sig;
  int timed_out;
  struct rusage ru; /* of this child alone (wait4) */
  char out[65536];  /* stdout, cut */
  char err[65536];  /* stderr, cut */
  double wall_s;
  /* private */
  char store[16384];
  size_t used;
  int nargs;
  char outp[4096], errp[4096];
  double t0;
} hx_proc;

/* A scratch directory (mkdtemp under TMPDIR or /tmp) for stdout/stderr capture. */
const char *hx_scratch(void);

/* Splits a space-separated argument string into p->argv (after argv[0]); the text is copied
 * into p-owned storage. "{T}" in a token is replaced by dir. Returns the argument count. */
int hx_args(hx_proc *p, const char *args, const char *dir);
/* Appends one argument (copied). */
void hx_arg(hx_proc *p, const char *a);

int hx_start(hx_proc *p); /* 0 or -1 */
int hx_poll(hx_proc *p);  /* 1 when the child has ended (outputs filled), 0 still running */
int hx_wait(hx_proc *p);  /* waits (with the timeout); 0 */
int hx_run(hx_proc *p);   /* hx_start + hx_wait */
/* pitchx with args ("{T}" replaced by dir) run in dir as its working folder, waited for up to
 * timeout_s; the one result of the last call (static), returned */
hx_proc *hx_run_in(const char *args, const char *dir, double timeout_s);

/* The child processes of pid (the engine and report writer processes of pitchx), found by
 * the parent field (4) of every /proc/PID/stat, oldest first (start time, then pid); a zombie is
 * still listed until its parent reaps it. Writes at most max pids; returns their number. */
int hx_children(pid_t pid, pid_t *out, int max);
/* 1 when process pid has a handler set for SIGINT, SIGTERM and SIGHUP (SigCgt in
 * /proc/PID/status): pitchx has passed px_signals_install. 0 otherwise. */
int hx_catches_interrupts(pid_t pid);
/* Waits (hx_poll) until p catches interrupts; 1 then, 0 when p ended first. */
int hx_wait_handlers(hx_proc *p);

/* The lines of p->err that are not "pitchx: note: " or "pitchx: warning: " lines: count, and the last one (without
 * its newline) in last[n]. Also checks that every note precedes the last line. Returns the
 * number of non-note lines, or -1 when a note follows the last non-note line. */
int hx_error_lines(const hx_proc *p, char *last, size_t n);

/* A listing of the tree under dir: one line "relpath type size mtime_ns" per entry, sorted.
 * Caller frees. */
char *hx_snapshot(const char *dir);
/* Prints the lines that differ between two snapshots; returns the number of them. */
int hx_snapshot_diff(const char *before, const char *after);

/* Paths under dir whose name contains ".tmp." or ".old." or starts with ".pxt-" or ".pxo-"
 * (leftovers of atomic output), one per line into buf; returns their number. */
int hx_leftovers(const char *dir, char *buf, size_t n);

/* The temporary of process pid in dir (.pxt-PID-XXXXXX, a file or a folder): 1 and its path in
 * out, 0 when there is none. */
int hx_find_tmp(const char *dir, pid_t pid, char *out, size_t n);

/* The registered models as `pitchx --help` lists them (its simulate line), at most max names
 * into names; returns their number (0 when the line is missing). */
int hx_models(char names[][32], int max);

/* rm -r */
void hx_remove_tree(const char *path);
/* writes len bytes to path; 0 or -1 */
int hx_write(const char *path, const void *data, size_t len);
int hx_write_str(const char *path, const char *text);
/* 1 when path exists (lstat) */
int hx_exists(const char *path);
/* reads a whole file into a malloc'd buffer (NUL-terminated); NULL when it cannot */
char *hx_slurp(const char *path, size_t *len);

#endif
