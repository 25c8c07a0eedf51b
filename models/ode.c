/* The ODE model's table: the station as hinged rigid bodies in ODE (mbd/), settled by its own
 * kinetic dynamic relaxation (mbd_settle) and stepped at [mbd] step_s (mbd_run): the steps of
 * mbd_simulate, one operation each, with the same statistics. */
#include "models.h"
#include "mbd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef PITCHX_ODE_VERSION
#define PITCHX_ODE_VERSION "unknown"
#endif

_Static_assert(sizeof(mbd_equilibrium) <= MODEL_EQ_DETAIL_MAX,
               "mbd_equilibrium must fit model_eq's detail");

typedef struct instance {
  cfg_config c;
  mbd_station *s;
  mbd_equilibrium eq;
  double w0; /* wall clock at create: the run's wall time counts building and settling */
  int settled;
} instance;

static const char *engine_version(void) {
  return PITCHX_ODE_VERSION;
}

static void model_free(void *mp) {
  instance *m = mp;
  if (!m) return;
  mbd_free(m->s);
  free(m);
}

static int create(const cfg_config *c, const terrain *tr, void **out, px_err *err) {
  *out = NULL;
  double w0 = px_now();
  if (!c || !tr) return px_errorf(err, PX_EINPUT, "mbd_simulate: config or terrain is NULL");
  int rc = mbd_check_run(c, err);
  if (rc) return rc;
  instance *m = calloc(1, sizeof *m);
  if (!m) return px_errorf(err, PX_ERUN, "ode: out of memory for the model");
  m->c = *c;
  m->w0 = w0;
  rc = mbd_create(&m->c, tr, &m->s, err);
  if (rc) {
    model_free(m);
    return rc;
  }
  *out = m;
  return PX_OK;
}

static int settle(void *mp, model_eq *eq, px_err *err) {
  instance *m = mp;
  int rc = mbd_settle(m->s, &m->eq, err);
  memset(eq, 0, sizeof *eq);
  eq->theta = m->eq.theta;
  eq->phi = m->eq.phi;
  eq->residual = m->eq.residual_rad;
  eq->residual_unit = "rad";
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
  int rc = m->settled ? mbd_run(m->s, &m->c, sink, st, err)
                      : px_errorf(err, PX_ERUN, "ode: simulate before a settlement");
  st->settle_s = m->eq.settle_s;
  st->wall_s = px_now() - m->w0;
  return rc;
}

/* ---------------------------------------------------------------- for the reports */

static const char *method(const cfg_config *c) {
  return c->mbd.stepper == CFG_STEPPER_WORLD ? "world" : "quick";
}

static void settings(const cfg_config *c, char *buf, size_t n) {
  if (c->mbd.step == CFG_MBD_ADAPTIVE)
    snprintf(buf, n, "%s, adaptive step %.3g to %.3g s, tol %.3g rad/s^2",
             c->mbd.stepper ? "quick" : "world", c->mbd.min_step_s, c->mbd.step_s,
             c->mbd.tol_rad_s2);
  else
    snprintf(buf, n, "%s, step %.3g s", c->mbd.stepper ? "quick" : "world", c->mbd.step_s);
}

static const mbd_equilibrium *record(const model_eq *eq) {
  return eq->detail_size == sizeof(mbd_equilibrium)
             ? (const mbd_equilibrium *)(const void *)eq->detail.bytes
             : NULL;
}

static int eq_fields(const model_eq *eq, model_field *f, int max) {
  const mbd_equilibrium *e = record(eq);
  if (!e || max < 7) return 0;
  f[0] = (model_field){"theta_rad", MODEL_FIELD_NUMBER, e->theta, 0, NULL};
  f[1] = (model_field){"theta_deg", MODEL_FIELD_NUMBER, e->theta * 180 / M_PI, 0, NULL};
  f[2] = (model_field){"phi_rad", MODEL_FIELD_NUMBER, e->phi, 0, NULL};
  f[3] = (model_field){"phi_deg", MODEL_FIELD_NUMBER, e->phi * 180 / M_PI, 0, NULL};
  f[4] = (model_field){"residual_rad_s2", MODEL_FIELD_NUMBER, e->residual_rad_s2, 0, NULL};
  f[5] = (model_field){"settle_steps", MODEL_FIELD_INT, 0, e->steps, NULL};
  f[6] = (model_field){"settle_simulated_s", MODEL_FIELD_NUMBER, e->settle_s, 0, NULL};
  return 7;
}

static void eq_words(const model_eq *eq, char *how, char *residual, size_t n) {
  const mbd_equilibrium *e = record(eq);
  snprintf(how, n, "relaxation");
  snprintf(residual, n, "residual %.2g rad/s^2", e ? e->residual_rad_s2 : NAN);
}

/* the cost guard's estimate: the settling's bound and the run, at 2.3 us a step
   (docs/hardening.md's one-hour simulate runs) */
static void cost(const cfg_config *c, model_cost *out) {
  out->steps = (c->mbd.settle_max_s + c->run.duration_s) / c->mbd.step_s;
  out->wall_s = out->steps * 2.3e-6;
  /* with [mbd] step = adaptive step_s is the largest step: a lower bound of the run's steps
     (the upper: duration_s / min_step_s) */
  out->what = c->mbd.step == CFG_MBD_ADAPTIVE
                  ? "ODE engine steps at the largest step ((mbd.settle_max_s + run.duration_s) / "
                    "mbd.step_s; mbd.step = adaptive takes at least that many, at most "
                    "run.duration_s / mbd.min_step_s)"
                  : "ODE engine steps ((mbd.settle_max_s + run.duration_s) / mbd.step_s)";
  out->short_name = "ODE steps";
  out->fix = "a larger mbd.step_s or a shorter run.duration_s";
}

static void assumption(const cfg_config *c, char *buf, size_t n) {
  snprintf(buf, n,
           "ode model: arm body rotary inertia %.6g kg m^2 about the wheel "
           "centre (the analytic model has a point mass)",
           c->mbd.arm_inertia_kgm2);
}

/* the study's settings: the step (fixed) or the tolerance (adaptive); the arm's inertia */
static int knob(cfg_config *c, int what, model_knob *out) {
  if (what == MODEL_KNOB_ARM) {
    *out = (model_knob){&c->mbd.arm_inertia_kgm2, "mbd.arm_inertia_kgm2", "kg m^2", 0};
    return PX_OK;
  }
  if (what == MODEL_KNOB_SPLIT) { /* the fixed first-order step: its h -> 0 limit is the ODE
                                    model's converged answer, which no tolerance ladder gives */
    if (c->mbd.step != CFG_MBD_ADAPTIVE) return PX_EINPUT;
    c->mbd.step = CFG_MBD_FIXED;
    *out = (model_knob){&c->mbd.step_s, "mbd.step_s", "s", 0};
    return PX_OK;
  }
  if (what != MODEL_KNOB_ACCURACY) return PX_EINPUT;
  if (c->mbd.step == CFG_MBD_ADAPTIVE)
    *out = (model_knob){&c->mbd.tol_rad_s2, "mbd.tol_rad_s2", "rad/s^2", 1};
  else
    *out = (model_knob){&c->mbd.step_s, "mbd.step_s", "s", 0};
  return PX_OK;
}

const model_ops model_ode_ops = {
    .version = MODEL_OPS_VERSION,
    .name = "ode",
    .summary = "rigid bodies in ODE",
    .engine_version = engine_version,
    .exit_why = "ODE's own error handler",
    .exit_hint = "reduce step_s",
    .create = create,
    .settle = settle,
    .simulate = simulate,
    .free = model_free,
    .method = method,
    .settings = settings,
    .eq_fields = eq_fields,
    .eq_words = eq_words,
    .library = "ODE",
    .cost = cost,
    .assumption = assumption,
    .knob = knob,
};
