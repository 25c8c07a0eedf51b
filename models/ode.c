/* The ODE model's table: the station as hinged rigid bodies in ODE (mbd/), settled by its own
 * kinetic dynamic relaxation (mbd_settle) and stepped at [mbd] step_s (mbd_run): the steps of
 * mbd_simulate, one operation each, with the same statistics. */
#include "models.h"
#include "mbd.h"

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
};
