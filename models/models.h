/* pitchx models: every engine behind one versioned table of operations, and the registry that
 * lists them.
 *
 * An engine is a const model_ops (in the style of SUNDIALS' N_Vector ops and SQLite's
 * sqlite3_module with its iVersion): its name, its engine's version, a line for help texts and
 * four operations, create from the config and terrain, settle, simulate into a trace_sink,
 * free. A caller holds an opaque instance and never knows which engine it drives:
 *
 *   void *m = NULL;
 *   int rc = ops->create(c, tr, &m, err);         the config is copied, tr is borrowed
 *   if (!rc) rc = ops->settle(m, &eq, err);        static equilibrium on Y(0)
 *   if (!rc) rc = ops->simulate(m, sink, &st, err); from the settled state over duration_s
 *   ops->free(m);
 *
 * Naming: a table's `name` is the engine's name wherever the engine is meant: the trace name,
 * NAME.csv, `--model NAME`, "NAME: ..." messages. The folder that builds the model in that
 * engine keeps its own name (analytic/, mbd/ for ODE; a second multibody engine is its own
 * folder and its own table: mujoco/ with the name "mujoco").
 */
#ifndef PITCHX_MODELS_H
#define PITCHX_MODELS_H

#include "config.h"
#include "terrain.h"
#include "trace.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The version of model_ops this header describes. A table says which version it was written
 * for in its first field; fields are only ever added at the end, and a caller reads a field of
 * version v only from tables whose version >= v. model_register refuses a table of a newer
 * version than this build knows, or an older one than 1. */
#define MODEL_OPS_VERSION 4

/* The engine's own equilibrium record, kept whole for the engine's reports: at most this many
 * bytes (analytic: analytic_equilibrium; ode: mbd_equilibrium). */
#define MODEL_EQ_DETAIL_MAX 1024

/* The static settlement every engine gives, in the same terms. */
typedef struct model_eq {
  double theta, phi;         /* settled angles from rebound, rad */
  double residual;           /* how far from static, in residual_unit (>= 0) */
  const char *residual_unit; /* "N m" (a generalized force), "rad" (a step's motion), ... */
  char note[512];            /* a plain warning for people ("" when none) */
  size_t detail_size;        /* bytes of detail used (0: none) */
  union {                    /* the engine's own record, as its header declares it */
    unsigned char bytes[MODEL_EQ_DETAIL_MAX];
    double align_d;
    long align_l;
    void *align_p;
  } detail;
} model_eq;

/* One field of an engine's own record for the reports (report.json's "equilibrium"): a key
 * with its unit in the name and a value of one kind. s points into the record. */
typedef enum model_field_kind {
  MODEL_FIELD_NUMBER,
  MODEL_FIELD_INT,
  MODEL_FIELD_BOOL,
  MODEL_FIELD_STRING
} model_field_kind;
typedef struct model_field {
  const char *key;
  model_field_kind kind;
  double x;      /* NUMBER */
  long long i;   /* INT, BOOL (0 or 1) */
  const char *s; /* STRING */
} model_field;
#define MODEL_FIELD_MAX 32

/* What running a config through an engine will cost, from the config alone and before any
 * work: the cost guard's estimate (run/guard.c, docs/hardening.md "The cost guard"). */
typedef struct model_cost {
  double steps;  /* engine steps (or evaluations) at most, the settlement's bound included */
  double wall_s; /* wall time on one core, s, a rough figure (progress lines from 10 s) */
  /* for the guard's refusal: the steps in words with the keys that set them ("ODE engine
   * steps ((mbd.settle_max_s + run.duration_s) / mbd.step_s)"), their short name in the list
   * of estimates ("ODE steps") and how to lower them ("a larger mbd.step_s or a shorter
   * run.duration_s"); static strings */
  const char *what, *short_name, *fix;
} model_cost;

/* The linearized modes of an engine's station about its settlement (the optional linear_modes
 * operation): x' = A x with x = (theta, phi, theta', phi'); a complex pair counts once. */
#define MODEL_MODES_MAX 8
typedef struct model_mode {
  int oscillatory; /* 1: a complex pair; 0: a real (overdamped) eigenvalue */
  double re, im;   /* the eigenvalue, 1/s (im >= 0 for a pair) */
  double fn_hz;    /* |lambda| / 2 pi */
  double zeta;     /* -re / |lambda| */
  double fd_hz;    /* im / 2 pi (0 for a real eigenvalue) */
  double tau_s;    /* -1 / re for a real eigenvalue, 0 for a pair */
  double shape[2]; /* |theta|, |phi| parts of the eigenvector, normalized to max 1 */
} model_mode;
typedef struct model_modes {
  int n;                            /* modes listed, <= MODEL_MODES_MAX */
  model_mode mode[MODEL_MODES_MAX]; /* sorted by fn_hz */
  int stable;                       /* 1: every eigenvalue has a negative real part */
} model_modes;
/* A setting of an engine's config that the study turns (study/, docs/study.md): what
 * model_ops.knob gives. */
typedef enum model_knob_what {
  MODEL_KNOB_ACCURACY = 0, /* what sets the engine's numerical error under c: its fixed step or,
                              in an adaptive mode, its error tolerance */
  MODEL_KNOB_ARM = 1,      /* the arm's own rotary inertia (the analytic model has a point mass):
                              a known model difference */
  MODEL_KNOB_SPLIT = 2     /* where ACCURACY is a tolerance: the step of a ladder whose h -> 0
                              limit is the engine's converged answer, for the split of the
                              deviation (the knob may set the engine's step mode in c too) */
} model_knob_what;
typedef struct model_knob {
  double *value;    /* the field in the config passed to knob */
  const char *key;  /* the config key, "mbd.step_s", "mbd.tol_rad_s2", "mujoco.arm_inertia_kgm2" */
  const char *unit; /* its unit, "s", "rad/s^2", "kg m^2" */
  int is_tolerance; /* ACCURACY: 1 a tolerance (the step follows an error estimate), 0 a step */
} model_knob;

typedef struct model_ops {
  int version;      /* MODEL_OPS_VERSION the table was written for */
  const char *name; /* "analytic", "ode", "mujoco": lower case, [a-z0-9-], unique in the registry */
  const char *summary; /* one line for help texts: "the paper's equations, SUNDIALS" */
  const char *(*engine_version)(void); /* the engine library's version, "7.1.1" */
  /* exit status of an engine that exits on its own error (run in a forked child): what says so
   * and the fix, as "(WHY); hint: HINT" */
  const char *exit_why, *exit_hint;

  /* A model instance of the config c (copied) on the terrain tr (borrowed: it must outlive the
   * instance). PX_EINPUT naming the key, PX_ERUN (no memory, the engine refused). *out NULL on
   * an error. */
  int (*create)(const cfg_config *c, const terrain *tr, void **out, px_err *err);
  /* The static equilibrium under gravity on Y(0), from rebound, by the engine's own method;
   * the instance then rests there at t = 0. PX_ERUN when none is found. */
  int (*settle)(void *m, model_eq *eq, px_err *err);
  /* Runs duration_s from the settled state, emitting one row per output time k / output_hz
   * (row 0 the settled state) through sink; st gets the run's statistics (st is initialized
   * here). Called once, after settle. */
  int (*simulate)(void *m, trace_sink sink, run_stats *st, px_err *err);
  /* Frees the instance; NULL is accepted. */
  void (*free)(void *m);

  /* ---- version 2: optional, each may be NULL (the reports then say it generically: the
   * table's name, model_eq's angles and residual); read only from tables of version >= 2 */
  /* How c runs the engine, a word for report.json's "runs" ("cvode-bdf", "world"). */
  const char *(*method)(const cfg_config *c);
  /* The same for people, with its settings ("world, step 5e-05 s"), at most n bytes. */
  void (*settings)(const cfg_config *c, char *buf, size_t n);
  /* The engine's own settlement record (eq->detail, as settle wrote it) as report fields in
   * order, at most max (MODEL_FIELD_MAX); returns their number. */
  int (*eq_fields)(const model_eq *eq, model_field *out, int max);
  /* The settlement in words: how it was found ("KINSOL") and its residual ("residual 3e-13 of
   * gravity moment"), each at most n bytes. */
  void (*eq_words)(const model_eq *eq, char *how, char *residual, size_t n);
  /* The engine library's name for people ("SUNDIALS", "ODE"): the reports say "NAME VERSION"
   * and key its version as lower-case "name_version" (sundials_version), each library once;
   * NULL: the table's name. */
  const char *library;
  /* What running c costs in this engine (model_cost; every field set). NULL: the cost guard
   * takes the largest estimate of the registered tables that give one, and says so. */
  void (*cost)(const cfg_config *c, model_cost *out);

  /* ---- version 3: optional, NULL-able; read only from tables of version >= 3 */
  /* The station linearized about the instance's settlement (after settle): its modes into
   * out. PX_ERUN when they cannot be computed. NULL: the engine gives no modes; the reports
   * then say so, the noise floors are abs_floor alone and the PSD figure marks no mode. */
  int (*linear_modes)(void *m, model_modes *out, px_err *err);
  /* What the engine's station assumes beyond the paper's, one sentence for report.json's
   * config.assumptions (at most n bytes; "" none). NULL: nothing. */
  void (*assumption)(const cfg_config *c, char *buf, size_t n);
  /* The setting what of c (model_knob_what) as a pointer into c, its key and unit: PX_OK, or
   * PX_EINPUT when the engine has no such setting (the analytic model: its accuracy is its
   * integrator's, which the study varies itself). The study halves ACCURACY for its ladder. */
  int (*knob)(cfg_config *c, int what, model_knob *out);

  /* ---- version 4: optional, NULL-able; read only from tables of version >= 4 */
  /* Refuses, before any work, a config whose vehicle the engine does not build (a suspension
   * element it does not implement): PX_EINPUT with one line "NAME: [station] suspension: read
   * ...; accepted: ...". create refuses the same. NULL: every config cfg_load accepts. */
  int (*check)(const cfg_config *c, px_err *err);
} model_ops;

/* The version-2 operation op of table m, or NULL when m predates it. */
#define MODEL_OP2(m, op) ((m)->version >= 2 ? (m)->op : NULL)
/* The version-3 operation op of table m, or NULL when m predates it. */
#define MODEL_OP3(m, op) ((m)->version >= 3 ? (m)->op : NULL)
/* The version-4 operation op of table m, or NULL when m predates it. */
#define MODEL_OP4(m, op) ((m)->version >= 4 ? (m)->op : NULL)

/* Every registered engine's check (version 4) of c, in registration order: the first refusal,
 * PX_EINPUT, or PX_OK. For a command that runs every engine, before any work. */
int model_check_all(const cfg_config *c, px_err *err);

/* The engines built in (models/registry.c lists them, one line each). */
extern const model_ops model_analytic_ops;
extern const model_ops model_ode_ops;
extern const model_ops model_mujoco_ops;

/* Adds ops to the registry (not copied: it must stay valid). PX_EINPUT when its version is not
 * in [1, MODEL_OPS_VERSION], an operation or the name is missing, the name is not
 * [a-z0-9-]+ or already taken; PX_ERUN when the registry is full (MODEL_MAX tables). Not
 * thread-safe: register before starting threads. */
#define MODEL_MAX 16
int model_register(const model_ops *ops, px_err *err);

/* The table named name, or NULL. */
const model_ops *model_find(const char *name);

/* Iteration in registration order, the built-in engines first: model_at(i) for i <
 * model_count(); the first is the reference (analytic), the default of `--model`. */
size_t model_count(void);
const model_ops *model_at(size_t i);

/* The registered names joined by sep ("analytic, ode"), truncated to n - 1 bytes. Returns buf. */
char *model_names(char *buf, size_t n, const char *sep);

#ifdef __cplusplus
}
#endif
#endif
