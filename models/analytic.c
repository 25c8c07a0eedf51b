/* The analytic model's table: the paper's eq. (1)-(4) of analytic/, settled by KINSOL on Y(0)
 * (analytic_equilibrium_solve) and integrated from there by [analytic] integrator
 * (analytic_simulate). Nothing here computes: each operation calls analytic/ as run/ did. */
#include "models.h"
#include "analytic.h"

#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_config.h>

_Static_assert(sizeof(analytic_equilibrium) <= MODEL_EQ_DETAIL_MAX,
               "analytic_equilibrium must fit model_eq's detail");

typedef struct instance {
  cfg_config c;
  const terrain *tr;
  analytic_equilibrium eq;
  int settled;
} instance;

static const char *engine_version(void) {
  return SUNDIALS_VERSION;
}

static int create(const cfg_config *c, const terrain *tr, void **out, px_err *err) {
  *out = NULL;
  if (!c || !tr) return px_errorf(err, PX_EINPUT, "analytic: config or terrain is NULL");
  instance *m = calloc(1, sizeof *m);
  if (!m) return px_errorf(err, PX_ERUN, "analytic: out of memory for the model");
  m->c = *c;
  m->tr = tr;
  *out = m;
  return PX_OK;
}

static int settle(void *mp, model_eq *eq, px_err *err) {
  instance *m = mp;
  double Y0;
  terrain_eval(m->tr, 0.0, &Y0, NULL, NULL);
  int rc = analytic_equilibrium_solve(&m->c.station, Y0, &m->eq, err);
  memset(eq, 0, sizeof *eq);
  eq->theta = m->eq.theta;
  eq->phi = m->eq.phi;
  eq->residual = m->eq.residual_Nm;
  eq->residual_unit = "N m";
  if (m->eq.implausible) snprintf(eq->note, sizeof eq->note, "%s", m->eq.note);
  eq->detail_size = sizeof m->eq;
  memcpy(eq->detail.bytes, &m->eq, sizeof m->eq);
  m->settled = rc == PX_OK;
  return rc;
}

static int simulate(void *mp, trace_sink sink, run_stats *st, px_err *err) {
  instance *m = mp;
  if (!m->settled) return px_errorf(err, PX_ERUN, "analytic: simulate before a settlement");
  double x0[4] = {m->eq.theta, m->eq.phi, 0.0, 0.0};
  run_stats_init(st);
  return analytic_simulate(&m->c, m->tr, x0, sink, st, err);
}

static void model_free(void *m) {
  free(m);
}

const model_ops model_analytic_ops = {
    .version = MODEL_OPS_VERSION,
    .name = "analytic",
    .summary = "the paper's equations, SUNDIALS",
    .engine_version = engine_version,
    .exit_why = "the model's own error handler",
    .exit_hint = "report it: the analytic model exits on no error of its own",
    .create = create,
    .settle = settle,
    .simulate = simulate,
    .free = model_free,
};
