/* The MuJoCo model's table: the station in generalized coordinates in MuJoCo 2.2 (mujoco/),
 * settled by its own relaxation and Newton on qacc = 0 (mujoco_settle) and stepped at
 * [mujoco] step_s with [mujoco] integrator (mujoco_run). mjcb_passive and MuJoCo's error
 * handlers are process-wide: run/ runs each engine in its own forked child. */
#include "models.h"
#include "mujoco.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

_Static_assert(sizeof(mujoco_equilibrium) <= MODEL_EQ_DETAIL_MAX,
               "mujoco_equilibrium must fit model_eq's detail");

typedef struct instance {
  cfg_config c;
  mujoco_station *s;
  mujoco_equilibrium eq;
  double w0; /* wall clock at create: the run's wall time counts building and settling */
  int settled;
} instance;

static void model_free(void *mp) {
  instance *m = mp;
  if (!m) return;
  mujoco_free(m->s);
  free(m);
}

static int create(const cfg_config *c, const terrain *tr, void **out, px_err *err) {
  *out = NULL;
  double w0 = px_now();
  if (!c || !tr) return px_errorf(err, PX_EINPUT, "mujoco: config or terrain is NULL");
  instance *m = calloc(1, sizeof *m);
  if (!m) return px_errorf(err, PX_ERUN, "mujoco: out of memory for the model");
  m->c = *c;
  m->w0 = w0;
  int rc = mujoco_create(&m->c, tr, &m->s, err);
  if (rc) {
    model_free(m);
    return rc;
  }
  *out = m;
  return PX_OK;
}

static int settle(void *mp, model_eq *eq, px_err *err) {
  instance *m = mp;
  int rc = mujoco_settle(m->s, &m->eq, err);
  memset(eq, 0, sizeof *eq);
  eq->theta = m->eq.theta;
  eq->phi = m->eq.phi;
  eq->residual = m->eq.residual_Nm;
  eq->residual_unit = "N m";
  eq->detail_size = sizeof m->eq;
  memcpy(eq->detail.bytes, &m->eq, sizeof m->eq);
  m->settled = rc == PX_OK;
  return rc;
}

static int simulate(void *mp, trace_sink sink, run_stats *st, px_err *err) {
  instance *m = mp;
  run_stats_init(st);
  st->rhs_evals = st->jac_evals = st->err_fails = st->conv_fails = -1;
  st->root_events = st->restarts = -1;
  int rc = m->settled ? mujoco_run(m->s, &m->c, sink, st, err)
                      : px_errorf(err, PX_ERUN, "mujoco: simulate before a settlement");
  st->settle_s = m->eq.settle_s;
  st->wall_s = px_now() - m->w0;
  return rc;
}

/* ---------------------------------------------------------------- for the reports */

static const char *method(const cfg_config *c) {
  int i = c->mujoco.integrator;
  return i >= CFG_MJ_RK4 && i <= CFG_MJ_IMPLICIT ? cfg_mj_integrator_names[i] : "?";
}

static void settings(const cfg_config *c, char *buf, size_t n) {
  snprintf(buf, n, "%s, step %.3g s", method(c), c->mujoco.step_s);
}

static const mujoco_equilibrium *record(const model_eq *eq) {
  return eq->detail_size == sizeof(mujoco_equilibrium)
             ? (const mujoco_equilibrium *)(const void *)eq->detail.bytes
             : NULL;
}

/* mujoco_equilibrium's fields, units in the names */
static int eq_fields(const model_eq *eq, model_field *f, int max) {
  const mujoco_equilibrium *e = record(eq);
  if (!e || max < 14) return 0;
  f[0] = (model_field){"Y0_m", MODEL_FIELD_NUMBER, e->Y0, 0, NULL};
  f[1] = (model_field){"theta_rad", MODEL_FIELD_NUMBER, e->theta, 0, NULL};
  f[2] = (model_field){"theta_deg", MODEL_FIELD_NUMBER, e->theta * 180 / M_PI, 0, NULL};
  f[3] = (model_field){"phi_rad", MODEL_FIELD_NUMBER, e->phi, 0, NULL};
  f[4] = (model_field){"phi_deg", MODEL_FIELD_NUMBER, e->phi * 180 / M_PI, 0, NULL};
  f[5] = (model_field){"residual_Nm", MODEL_FIELD_NUMBER, e->residual_Nm, 0, NULL};
  f[6] = (model_field){"residual_rad_s2", MODEL_FIELD_NUMBER, e->residual_rad_s2, 0, NULL};
  f[7] = (model_field){"relax_steps", MODEL_FIELD_INT, 0, e->relax_steps, NULL};
  f[8] = (model_field){"settle_simulated_s", MODEL_FIELD_NUMBER, e->settle_s, 0, NULL};
  f[9] = (model_field){"relax_resets", MODEL_FIELD_INT, 0, e->resets, NULL};
  f[10] = (model_field){"newton_iterations", MODEL_FIELD_INT, 0, e->newton_its, NULL};
  f[11] = (model_field){"newton_move_rad", MODEL_FIELD_NUMBER, e->newton_move_rad, 0, NULL};
  f[12] = (model_field){"omega2_lo_s2", MODEL_FIELD_NUMBER, e->omega2_lo_s2, 0, NULL};
  f[13] = (model_field){"omega2_hi_s2", MODEL_FIELD_NUMBER, e->omega2_hi_s2, 0, NULL};
  return 14;
}

static void eq_words(const model_eq *eq, char *how, char *residual, size_t n) {
  const mujoco_equilibrium *e = record(eq);
  snprintf(how, n, "relaxation + Newton");
  snprintf(residual, n, "residual %.2g N m", e ? e->residual_Nm : NAN);
}

/* the cost guard's estimate: the relaxation's bound and the run, at 3 us a step (rk4 at 1 ms
   on paper-knm: 0.09 s of CPU for 30 000 steps, docs/mujoco.md "Speed"; euler and implicit
   evaluate once a step, so less) */
_Static_assert((int)MUJOCO_SETTLE_MAX_S == 60, "cost's words say 60 s of settling");
static void cost(const cfg_config *c, model_cost *out) {
  out->steps = (MUJOCO_SETTLE_MAX_S + c->run.duration_s) / c->mujoco.step_s;
  out->wall_s = out->steps * 3e-6;
  out->what = "MuJoCo engine steps ((60 s of settling at most + run.duration_s) / mujoco.step_s)";
  out->short_name = "MuJoCo steps";
  out->fix = "a larger mujoco.step_s or a shorter run.duration_s";
}

static void assumption(const cfg_config *c, char *buf, size_t n) {
  snprintf(buf, n,
           "mujoco model: arm body rotary inertia %.6g kg m^2 about the wheel centre (the "
           "analytic model has a point mass)",
           c->mujoco.arm_inertia_kgm2);
}

/* the study's settings: the fixed step of every integrator; the arm's inertia */
static int knob(cfg_config *c, int what, model_knob *out) {
  if (what == MODEL_KNOB_ARM)
    *out = (model_knob){&c->mujoco.arm_inertia_kgm2, "mujoco.arm_inertia_kgm2", "kg m^2", 0};
  else if (what == MODEL_KNOB_ACCURACY)
    *out = (model_knob){&c->mujoco.step_s, "mujoco.step_s", "s", 0};
  else
    return PX_EINPUT;
  return PX_OK;
}

const model_ops model_mujoco_ops = {
    .version = MODEL_OPS_VERSION,
    .name = "mujoco",
    .summary = "generalized coordinates in MuJoCo",
    .engine_version = mujoco_engine_version,
    .exit_why = "MuJoCo's own error handler",
    .exit_hint = "reduce [mujoco] step_s or use integrator = rk4",
    .create = create,
    .settle = settle,
    .simulate = simulate,
    .free = model_free,
    .method = method,
    .settings = settings,
    .eq_fields = eq_fields,
    .eq_words = eq_words,
    .library = "MuJoCo",
    .assumption = assumption,
    .cost = cost,
    .knob = knob,
};
