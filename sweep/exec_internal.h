/* Private to sweep/: running cases, their result files and the gathered table. */
#ifndef PITCHX_SWEEP_EXEC_INTERNAL_H
#define PITCHX_SWEEP_EXEC_INTERNAL_H

#include "sweep.h"

#include <stdio.h>
#include <sys/types.h>

/* ---------------------------------------------------------------- a small JSON reader */

/* The parsed value of a JSON text (RFC 8259; \u escapes outside ASCII are written as UTF-8,
 * surrogate pairs joined). Enough for the case files this module writes. */
enum { SJ_NULL, SJ_BOOL, SJ_NUM, SJ_STR, SJ_ARR, SJ_OBJ };
typedef struct sweep_jv {
  int type;
  double num; /* SJ_NUM, SJ_BOOL (0 or 1) */
  char *str;  /* SJ_STR */
  int n;      /* SJ_ARR, SJ_OBJ: members */
  char **keys;
  struct sweep_jv *items;
} sweep_jv;

/* PX_OK, or PX_EINPUT with "NAME: offset N: why" in err. Free with sweep_jv_free. */
int sweep_jv_parse(const char *name, const char *text, size_t len, sweep_jv *v, px_err *err);
void sweep_jv_free(sweep_jv *v);
const sweep_jv *sweep_jv_get(const sweep_jv *obj, const char *key); /* NULL when absent */
double sweep_jv_num(const sweep_jv *obj, const char *key);          /* NaN when absent */
const char *sweep_jv_str(const sweep_jv *obj, const char *key);     /* "" when absent */

/* ---------------------------------------------------------------- one case's result */

typedef struct sweep_crit {
  char channel[128];
  char name[32];
  char unit[16];
  double measured, tolerance, margin;
  int pass;
  int gated;     /* 1: the case's verdict is this criterion's too (an engine against the
                    reference); 0: information (a pair of engines) */
  char pair[96]; /* "ode_vs_analytic", "mujoco_vs_ode": TEST_vs_REF */
} sweep_crit;

#define SWEEP_NSTAT 8
extern const char *const sweep_stat_names[SWEEP_NSTAT]; /* analytic_steps, ... */
#define SWEEP_NTIME 5
#define SWEEP_EXTRA_MAX 6 /* models after the first two whose steps and times a case keeps */
extern const char *const sweep_time_names[SWEEP_NTIME]; /* settle_s, ..., case_s */

typedef struct sweep_case {
  int id;
  int present; /* its file was read */
  int status;  /* PX_OK pass, PX_FAIL fail, PX_EINPUT / PX_ERUN error */
  char message[1024];
  int ncrit;
  sweep_crit *crit;
  double stat[SWEEP_NSTAT]; /* engine statistics (NaN when not reached) */
  double time_s[SWEEP_NTIME];
  /* every model after the first two (the stats and times above are the reference's and the
     first engine's): its name, engine steps and run time, s (NaN when not in the file) */
  int nextra;
  char extra_name[SWEEP_EXTRA_MAX][32];
  double extra_steps[SWEEP_EXTRA_MAX], extra_time_s[SWEEP_EXTRA_MAX];
  int has_run; /* DIR/runs/ID holds its full run report */
  int stale;   /* its file is this case's but made from another config (its digest differs) */
} sweep_case;

const char *sweep_status_name(int status); /* "pass", "fail", "error" */

/* Runs case id in this process (cfg_load, run_both) and writes DIR/cases/ID.json atomically;
 * with keep_run (or when it fails or errs) also DIR/runs/ID/ (the full run report). Returns
 * the case's status; PX_ERUN only for its own write failures beyond the case (err). */
int sweep_case_run(const sweep_plan *p, const char *base, int id, const sweep_exec_opts *o,
                   int keep_run, px_err *err);

/* Writes DIR/cases/ID.json for a case that could not report itself (its process died). */
int sweep_case_write_error(const sweep_plan *p, int id, const char *dir, int status,
                           const char *message, px_err *err);

/* Reads DIR/cases/ID.json into c. PX_OK; PX_EINPUT when absent, unreadable, for another
 * case (its sets differ from the plan's), or stale (c->stale: its config_digest is not the
 * digest of the case's config now, sweep_case_digest): then c->present is 0. */
int sweep_case_read(const sweep_plan *p, int id, const char *dir, sweep_case *c, px_err *err);
void sweep_case_free(sweep_case *c);

/* ---------------------------------------------------------------- the gathered sweep */

typedef struct sweep_table {
  const sweep_spec *spec;
  const sweep_plan *plan;
  int ncases;
  sweep_case *cases;
  int ncol; /* criteria columns: the union over the cases, in first-seen order */
  sweep_crit *col;
  int *colidx;      /* ncases * ncol: the case's criterion index for each column, -1 none */
  int worst;        /* case id with the smallest margin among the completed, -1 none */
  int worst_report; /* 1 when DIR/runs/WORST/report.html is there (sweep_gather) */
  int npass, nfail, nerror;
  int det;
} sweep_table;

int sweep_table_gather(const sweep_spec *s, const sweep_plan *p, const char *dir, int det,
                       sweep_table *t, px_err *err);
void sweep_table_free(sweep_table *t);
/* y[ncases] of column col: each case's measured value (NaN for error or missing) */
void sweep_table_column(const sweep_table *t, int col, double *y);

int sweep_write_csv(const sweep_table *t, const char *path, px_err *err);
int sweep_write_json(const sweep_table *t, const char *path, px_err *err);
int sweep_write_junit(const sweep_table *t, const char *path, px_err *err);
int sweep_write_html(const sweep_table *t, const char *path, const char *axes, px_err *err);

/* The case's name: its swept values, "terrain.speed_kmh=10 terrain.profile=krc-1in" */
void sweep_case_name(const sweep_plan *p, int id, char *buf, size_t n);

/* PX_OK when DIR/SUB is absent or a folder (not a link to one); else PX_ERUN: looked at again
   just before a case's files are written, so that a link made while the sweep runs is not
   followed (sweep_dir_check looked before the start) */
int sweep_own_folder(const char *dir, const char *sub, px_err *err);

/* open(DIR/SUB/NAME) without following a link at SUB or NAME, nor blocking on a FIFO
   (O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC added); the descriptor, or -1 with errno */
int sweep_open_in(const char *dir, const char *sub, const char *name, int flags, mode_t mode);

/* sweep/worst.c: 1 when margin is at or below the smallest margin of the passing cases
 * finished so far in dir (and records it), 0 otherwise or on any error */
int sweep_worst_claim(const char *dir, double margin);

#endif
