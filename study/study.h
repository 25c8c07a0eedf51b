/* pitchx study: how much of the model-to-model deviation is the integrator, the step, the
 * model. The engine (study/study.c) and its outputs (study/report.c, study/report_html.c);
 * `pitchx study` is the command.
 *
 * Every run is held against one reference, the analytic model integrated by cvode-bdf at
 * rtol 1e-12 (checked against arkode-erk at the same tolerance), on the output grid
 * t_k = k / output_hz:
 *   err_X_max = max_k |X_run(t_k) - X_ref(t_k)|,  err_X_rms = sqrt(mean_k (X_run - X_ref)^2)
 * for X = theta, phi, theta''. A fixed-step method's observed order p is the least-squares
 * slope of log err against log h:  log err = p log h + log C, over the finest rungs that are
 * in the asymptotic range (study_fit_asymptotic).
 */
#ifndef PITCHX_STUDY_H
#define PITCHX_STUDY_H

#include "analytic.h"
#include "config.h"
#include "mbd.h"
#include "terrain.h"

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- building blocks */

/* Least-squares fit of log10(err) = order log10(h) + intercept over the points with finite
 * h > 0 and err > 0 (others are skipped). r2 is the coefficient of determination of the fit
 * in log-log space (1 when the n points lie on a line; NaN with fewer than 2 points or equal
 * h). Returns the number of points used. */
typedef struct study_fit {
  double order;     /* fitted slope p */
  double intercept; /* log10 C */
  double r2;        /* in [0, 1], NaN when undefined */
  int n;            /* points used */
} study_fit;
int study_fit_loglog(const double *h, const double *err, size_t n, study_fit *fit);

/* The order over the asymptotic range of a step ladder: the finest rungs whose local orders
 * agree. The usable rungs (finite h > 0, finite err > 0; at most STUDY_LADDER_MAX, the finest
 * kept) are sorted coarsest first, h_0 > h_1 > ...; the local order between rung k and k+1 is
 *   p_k = log(e_k / e_{k+1}) / log(h_k / h_{k+1})   (= log2(e_k / e_{k+1}) for halving steps).
 * The fit starts from the finest three rungs: they are in the asymptotic range when their fit
 * (study_fit_loglog) has order p > 0 and both their local orders satisfy
 *   |p_k - p| <= tol_rel p.
 * Then it extends to the next coarser rung k while |p_k - p| <= tol_rel p, p refitted over the
 * rungs taken each time. With fewer than three rungs that agree the ladder is not in the
 * asymptotic range: asymptotic = 0, fit.order NaN (no order is claimed). */
#define STUDY_LADDER_MAX 16
typedef struct study_asym {
  study_fit fit;  /* over the rungs used; every field NaN (n = 0) when !asymptotic */
  study_fit all;  /* over every usable rung (biased when coarse rungs are pre-asymptotic) */
  int asymptotic; /* 1 when at least the finest three rungs agree */
  int nrungs;     /* usable rungs */
  int first_used; /* index of the coarsest rung used (rungs first_used .. nrungs-1); nrungs
                     when !asymptotic */
  double tol_rel; /* the tolerance, a fraction of the fitted order */
  double h[STUDY_LADDER_MAX], e[STUDY_LADDER_MAX]; /* the usable rungs, coarsest first */
  double local_order[STUDY_LADDER_MAX];            /* p_k for k < nrungs - 1 */
} study_asym;
/* Returns the number of rungs used (>= 3), 0 when the ladder is not in the asymptotic range. */
int study_fit_asymptotic(const double *h, const double *err, size_t n, double tol_rel,
                         study_asym *a);

/* Richardson extrapolation to zero step of D(h) = D0 + C h^p from a coarse rung (h_c, D_c)
 * and a finer one (h_f, D_f), r = h_c / h_f:
 *   D0 = D_f + (D_f - D_c) / (r^p - 1)   (D0 = D_h + (D_h - D_2h) / (2^p - 1) for halving).
 * NaN when p is not finite and positive or r <= 1. */
double study_richardson(double h_c, double d_c, double h_f, double d_f, double p);

/* The errors of one run against the reference and its own theta'' peak and RMS. */
typedef struct study_metrics {
  double err_theta_max, err_theta_rms; /* rad */
  double err_phi_max, err_phi_rms;     /* rad */
  double err_thdd_max, err_thdd_rms;   /* rad/s^2 */
  double peak_thdd, rms_thdd;          /* max |theta''| and sqrt(mean theta''^2), rad/s^2 */
} study_metrics;

/* Compares run with ref row by row (both on the output grid). PX_EINPUT when the row counts
 * differ or a row's time differs by more than 1e-9 s. */
int study_metrics_compute(const trace *ref, const trace *run, study_metrics *m, px_err *err);

/* max |theta''| and RMS of one trace (no reference). */
void study_peak_rms(const trace *tr, double *peak, double *rms);

/* ---------------------------------------------------------------- the study */

enum study_role {
  STUDY_REFERENCE = 0,  /* cvode-bdf rtol 1e-12: the reference itself */
  STUDY_CHECK,          /* arkode-erk rtol 1e-12: the reference's self-check */
  STUDY_TOLERANCE,      /* an adaptive integrator of the analytic model on the tolerance ladder */
  STUDY_RK4,            /* rk4 on the step ladder */
  STUDY_WORLD,          /* an engine (ODE, MuJoCo) on its step ladder */
  STUDY_WORLD_USER,     /* an engine at the config's step, when no rung is that step */
  STUDY_WORLD_PROBE,    /* a coarser engine step or tolerance tried while looking for the
                          coarsest one that runs */
  STUDY_QUICK,          /* ODE dWorldQuickStep at the config's step_s */
  STUDY_ARM,            /* an engine at the user's setting with a 1000x smaller arm inertia */
  STUDY_ENGINE_TOL,     /* an engine in an adaptive mode on its tolerance ladder */
  STUDY_ENGINE_TOL_USER /* that engine at the config's tolerance, when no rung is it */
};

#define STUDY_MAX_ROWS 96
#define STUDY_METHOD_MAX 32

typedef struct study_row {
  char method[STUDY_METHOD_MAX]; /* "cvode-bdf", "rk4", "ode-world", "mujoco-rk4", ... */
  int role;                      /* enum study_role */
  int engine;                    /* index into study_result.engines; -1 the analytic model */
  double tol;                    /* an engine's tolerance (STUDY_ENGINE_TOL*), in its unit;
                                    NaN otherwise */
  double rtol;                   /* tolerance (adaptive methods), NaN for fixed steps */
  double step_s;                 /* step (fixed-step methods), NaN for adaptive methods */
  int quick_iterations;          /* ODE quick only, else 0 */
  int ok;                        /* 1 when the run completed */
  char note[512];                /* why it did not complete, "" otherwise */
  study_metrics m;               /* NaN when !ok */
  long steps;                    /* integrator or engine steps (-1 when unknown) */
  long rhs_evals;                /* RHS evaluations (analytic); -1 for ODE */
  double wall_s;                 /* wall time, s */
} study_row;

/* What the step ladder of one fixed-step method found; each order is study_fit_asymptotic's
 * over the method's rungs. */
typedef struct study_order {
  char method[STUDY_METHOD_MAX];
  study_asym theta_max; /* err_theta_max_rad against step_s */
  study_asym thdd_rms;  /* err_thdd_rms_rad_s2 against step_s */
  study_asym self;      /* max |theta_h - theta_{h/2}| against h: the order without a reference */
  study_asym work;      /* err_thdd_rms_rad_s2 against the mean step duration_s / steps: the
                           order against the work done, err ~ steps^-order */
  int is_tolerance;     /* 1: h is an engine's tolerance (in its unit), not a step */
  double floor_rad;     /* points with err_theta_max below this were left out of the theta fit */
  double floor_thdd_rad_s2; /* the same for err_thdd_rms (10x the reference's own) */
  int nself;                /* self-convergence points: self_e[i] = max_k |theta_h - theta_{h/2}| */
  double self_h[16], self_e[16]; /* at h = self_h[i], s and rad */
} study_order;

/* The split of the ODE model's deviation from the reference in one quantity Q (peak or RMS
 * theta''), D(h) = (Q_ode(h) - Q_ref) / Q_ref:  D(h) = D0 + C h^p, p = the world stepper's
 * order over its asymptotic range (orders[1].thdd_rms). D0 is the Richardson extrapolation of
 * the two finest rungs (study_richardson), D0 = D_h + (D_h - D_2h) / (2^p - 1): the part no
 * step can remove (model difference). At the user's step the deviation D(h_user) splits into
 * step error D(h_user) - D0 and D0. When that ladder is not in the asymptotic range, D0, the
 * parts and the check are NaN ("not in the asymptotic range"). */
typedef struct study_split {
  const char *quantity;     /* "peak_thdd" or "rms_thdd" */
  double ref_value;         /* Q_ref, rad/s^2 */
  double user_value;        /* Q_ode(h_user), rad/s^2 */
  double dev_user_rel;      /* D(h_user) */
  double dev_finest_rel;    /* D at the finest rung */
  double dev_zero_rel;      /* D0, extrapolated to zero step */
  double dev_zero_prev_rel; /* D0 by Richardson from the next-coarser pair of rungs: how
                               settled the extrapolation is */
  double step_part_rel;     /* D(h_user) - D0 */
  double model_part_rel;    /* D0 */
  double arm_delta_rel;     /* D with the small arm inertia minus D at h_user (NaN: not run) */
} study_split;

/* The split of one quantity q from the world ladder: h[0..n) the usable rungs' steps, coarsest
 * first, val[0..n) their values of Q, val[user] Q at the user's step (user may be n, one past the
 * rungs), ref = Q_ref, p the order (NaN: no extrapolation), arm_val Q with the small arm inertia
 * (NaN: not run). D0 from the two finest rungs (h[n-2], h[n-1]), its check from the next-coarser
 * pair (h[n-3], h[n-2]). */
void study_split_compute(study_split *sp, const char *q, double ref, const double *h,
                         const double *val, size_t n, size_t user, double p, double arm_val);

/* One engine's ladder (every registered engine whose table has a knob, model_ops v3): its
 * fixed step halved from the coarsest of plan.step_hi and the config's step (the first that
 * runs), or in an adaptive mode its tolerance halved from 2^plan.tol_up times the config's;
 * the split of its deviation from the reference and the arm-inertia variant. */
#define STUDY_ENGINE_MAX 4
typedef struct study_engine {
  char name[STUDY_METHOD_MAX];     /* the registry's name: "ode", "mujoco" */
  char method[STUDY_METHOD_MAX];   /* its rows' method: NAME-METHOD, "ode-world", "mujoco-rk4" */
  char key[64], unit[16];          /* the ladder's setting, "mbd.step_s" and "s" */
  int is_tolerance;                /* 1: a tolerance ladder (an adaptive step) */
  int knob;                        /* the table's knob it turns: MODEL_KNOB_ACCURACY, or
                                      MODEL_KNOB_SPLIT for the step ladder that splits the
                                      deviation of the engine before it (split_of) */
  int split_of;                    /* MODEL_KNOB_SPLIT: the entry on its tolerance ladder whose
                                      run at the config's settings it splits; -1 otherwise */
  double user_value;               /* the config's value of key */
  double ladder_start;             /* the coarsest rung that ran */
  int ladder_rungs;                /* rungs in the ladder */
  int user_row;                    /* the row at the config's value */
  int order;                       /* its fits: study_result.orders[order] */
  double eq_theta, eq_phi;         /* settled at the config's value, rad */
  char arm_key[64];                /* "mujoco.arm_inertia_kgm2"; "" when the engine has none */
  double arm_value;                /* the config's, kg m^2 */
  int arm_row;                     /* the variant's row, -1 when not run */
  char arm_note[256];              /* why the variant did not run ("" when it ran) */
  study_split split[2];            /* peak, rms */
  double split_order;              /* the order the split used, NaN: orders[order].thdd_rms's, or
                                    when that is not in its asymptotic range (a model difference
                                    levels the error off) the self-convergence order */
  int order_from_self;             /* 1 when split_order is the self-convergence order */
  double nrmse_user, nrmse_finest; /* RMS theta'' error / the reference's RMS theta'', at the
                                      config's setting and the finest rung */
} study_engine;

/* Whether an engine's model part is real and how much of it the arm's inertia explains, in one
 * sentence for the summary and the page. */
void study_engine_words(const study_engine *e, char *buf, size_t n);

typedef struct study_result {
  char config[256];
  char terrain[512];
  double duration_s, output_hz, user_step_s;
  double ref_rtol, ref_atol;
  double eq_theta, eq_phi;         /* analytic equilibrium, rad */
  double ode_eq_theta, ode_eq_phi; /* ODE settled pose at the user's step, rad */
  double arm_inertia_kgm2, settle_tol_rad;
  size_t nrows;
  study_row rows[STUDY_MAX_ROWS];
  study_metrics check; /* the reference's self-check (arkode-erk against cvode-bdf) */
  int norders;
  study_order orders[1 + STUDY_ENGINE_MAX]; /* rk4, then each engine's */
  int nengines;
  study_engine engines[STUDY_ENGINE_MAX]; /* in registry order: ode, mujoco */
  study_split split[2];                   /* peak, rms: the ODE engine's (engines[] "ode") */
  double split_order; /* the p the split used: ode's thdd_rms order, NaN when that ladder is not
                         in the asymptotic range */
  int quick_works;    /* 1 when at least one quick run completed */
  double wall_s;      /* the whole study */
} study_result;

/* Ladder bounds (docs/study.md says why). */
typedef struct study_plan {
  double tol_hi, tol_lo;   /* tolerance ladder, decades (1e-3 .. 1e-10) */
  double dirk_tol_lo;      /* arkode-dirk stops here (it is the slow one) */
  double step_hi;          /* coarsest step tried, s (1e-3) */
  int rk4_rungs;           /* rk4 steps step_hi / 2^k, k < rk4_rungs */
  int world_rungs;         /* each engine's step rungs from the coarsest stable step */
  int tol_up;              /* an engine's tolerance ladder starts at 2^tol_up x the config's */
  int tol_rungs;           /* rungs of an engine's tolerance ladder */
  int quick_iterations[2]; /* the two quick iteration counts */
  int arm_run;             /* 1: also run the small-arm-inertia variant */
  double order_tol_rel;    /* study_fit_asymptotic's tolerance (0.15: local orders within 15 %
                              of the fitted order) */
} study_plan;

void study_plan_default(study_plan *p);

/* Progress callback: called before each run with its index and a one-line label. */
typedef void (*study_progress_fn)(void *user, int i, const char *label);

/* Runs the whole study for config c. PX_OK; PX_EINPUT (bad config); PX_ERUN when a run the
 * study needs (reference, ladders, the user's step) could not complete: err names it. Quick
 * runs and coarse probes may fail: they are recorded, not fatal. */
int study_run(const cfg_config *c, const study_plan *plan, study_progress_fn progress, void *user,
              study_result *res, px_err *err);

/* ---------------------------------------------------------------- outputs */

/* Writes study.csv, study.json and study.html of r (the study of config c) into the folder
 * dir, which exists; each file atomically. */
int study_write(const study_result *r, const cfg_config *c, const char *dir, px_err *err);

/* The summary `pitchx study` prints: every run, the fitted orders and the split. */
void study_print_summary(const study_result *r, FILE *f);

#ifdef __cplusplus
}
#endif
#endif
