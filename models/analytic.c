/* The analytic model's table: the paper's eq. (1)-(4) of analytic/, settled by KINSOL on Y(0)
 * (analytic_equilibrium_solve) and integrated from there by [analytic] integrator
 * (analytic_simulate). Nothing here computes: each operation calls analytic/ as run/ did. */
#include "models.h"
#include "analytic.h"

#include <math.h>
#include <stdio.h>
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
  int rc = analytic_equilibrium_solve(&m->c.vehicle, Y0, &m->eq, err);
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

/* ---------------------------------------------------------------- for the reports */

static const char *method(const cfg_config *c) {
  return cfg_integrator_names[c->analytic.integrator];
}

static void settings(const cfg_config *c, char *buf, size_t n) {
  snprintf(buf, n, "%s", method(c));
}

static const analytic_equilibrium *record(const model_eq *eq) {
  return eq->detail_size == sizeof(analytic_equilibrium)
             ? (const analytic_equilibrium *)(const void *)eq->detail.bytes
             : NULL;
}

/* the fields of `pitchx equilibrium`'s JSON, in its order */
static int eq_fields(const model_eq *eq, model_field *f, int max) {
  const analytic_equilibrium *e = record(eq);
  if (!e || max < 11) return 0;
  f[0] = (model_field){"Y0_m", MODEL_FIELD_NUMBER, e->Y0, 0, NULL};
  f[1] = (model_field){"theta_rad", MODEL_FIELD_NUMBER, e->theta, 0, NULL};
  f[2] = (model_field){"theta_deg", MODEL_FIELD_NUMBER, e->theta * 180.0 / M_PI, 0, NULL};
  f[3] = (model_field){"phi_rad", MODEL_FIELD_NUMBER, e->phi, 0, NULL};
  f[4] = (model_field){"phi_deg", MODEL_FIELD_NUMBER, e->phi * 180.0 / M_PI, 0, NULL};
  f[5] = (model_field){"residual_Nm", MODEL_FIELD_NUMBER, e->residual_Nm, 0, NULL};
  f[6] = (model_field){"residual_rel", MODEL_FIELD_NUMBER, e->residual_rel, 0, NULL};
  f[7] = (model_field){"iterations", MODEL_FIELD_INT, 0, e->iterations, NULL};
  f[8] = (model_field){"stable", MODEL_FIELD_BOOL, 0, e->stable, NULL};
  f[9] = (model_field){"implausible", MODEL_FIELD_BOOL, 0, e->implausible, NULL};
  f[10] = (model_field){"note", MODEL_FIELD_STRING, 0, 0, e->note};
  return 11;
}

static void eq_words(const model_eq *eq, char *how, char *residual, size_t n) {
  const analytic_equilibrium *e = record(eq);
  snprintf(how, n, "KINSOL");
  snprintf(residual, n, "residual %.2g of gravity moment", e ? e->residual_rel : NAN);
}

/* the cost guard's estimate: every method steps at most max_step_s (rk4 exactly that) and
   gives every output row; 15 us a step or row (docs/hardening.md's one-hour simulate runs).
   The settlement is bounded apart (ANALYTIC_RELEASE_MAX_STEPS, about a second). */
static void cost(const cfg_config *c, model_cost *out) {
  double rows = floor(c->run.duration_s * c->run.output_hz) + 1.0;
  out->steps = fmax(c->run.duration_s / c->analytic.max_step_s, rows);
  out->wall_s = out->steps * 1.5e-5;
  out->what = "analytic steps (run.duration_s / analytic.max_step_s, or the output rows)";
  out->short_name = "analytic steps";
  out->fix = "a larger analytic.max_step_s, a lower run.output_hz or a shorter run.duration_s";
}

/* analytic_modes_compute about the settlement, its modes in model_mode's terms */
static int linear_modes(void *mp, model_modes *out, px_err *err) {
  instance *m = mp;
  if (!m->settled) return px_errorf(err, PX_ERUN, "analytic: modes before a settlement");
  analytic_modes md;
  int rc = analytic_modes_compute(&m->c.vehicle, &m->eq, &md, err);
  memset(out, 0, sizeof *out);
  if (rc) return rc;
  _Static_assert(sizeof md.mode / sizeof md.mode[0] <= MODEL_MODES_MAX,
                 "analytic_modes must fit model_modes");
  out->n = md.n;
  out->stable = md.stable;
  for (int i = 0; i < md.n; i++) {
    const analytic_mode *a = &md.mode[i];
    out->mode[i] = (model_mode){.oscillatory = a->oscillatory,
                                .re = a->re,
                                .im = a->im,
                                .fn_hz = a->fn_hz,
                                .zeta = a->zeta,
                                .fd_hz = a->fd_hz,
                                .tau_s = a->tau_s,
                                .shape = {a->shape[0], a->shape[1]}};
  }
  return PX_OK;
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
    .method = method,
    .settings = settings,
    .eq_fields = eq_fields,
    .eq_words = eq_words,
    .library = "SUNDIALS",
    .cost = cost,
    .linear_modes = linear_modes,
};
