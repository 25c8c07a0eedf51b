/* pitchx study: the runs, the errors against the reference, the order fits and the split.
 *
 *   err_X_max = max_k |X(t_k) - X_ref(t_k)|,  err_X_rms = sqrt(1/N sum_k (X - X_ref)^2)
 *   log10 err = p log10 h + log10 C   (least squares over the ladder's asymptotic range:
 *     the finest rungs whose local orders p_k = log2(e_k / e_{k+1}) agree, study_fit_asymptotic)
 *   D(h) = (Q_ode(h) - Q_ref) / Q_ref = D0 + C h^p,  D0 = D_h + (D_h - D_2h) / (2^p - 1)
 *
 * The reference is the analytic model (eq. (1)-(4)) by cvode-bdf at rtol 1e-12; every other
 * run starts from the same state: the analytic runs from the settled equilibrium (run_settle,
 * the run's own: terrain, its plausibility, analytic_equilibrium_solve), every engine's runs
 * from its own settlement (through its model_ops table: ODE, MuJoCo), except dWorldQuickStep,
 * which starts from dWorldStep's settled pose (its own kinetic relaxation does not converge on
 * this station; docs/study.md).
 */
#include "study.h"

#include "models.h"
#include "run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- fit */

int study_fit_loglog(const double *h, const double *err, size_t n, study_fit *fit) {
  study_fit f = {NAN, NAN, NAN, 0};
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (size_t i = 0; h && err && i < n; i++) {
    if (!(isfinite(h[i]) && h[i] > 0 && isfinite(err[i]) && err[i] > 0)) continue;
    double x = log10(h[i]), y = log10(err[i]);
    sx += x;
    sy += y;
    m++;
  }
  f.n = m;
  if (m >= 2) {
    double mx = sx / m, my = sy / m, syy = 0;
    for (size_t i = 0; i < n; i++) {
      if (!(isfinite(h[i]) && h[i] > 0 && isfinite(err[i]) && err[i] > 0)) continue;
      double dx = log10(h[i]) - mx, dy = log10(err[i]) - my;
      sxx += dx * dx;
      sxy += dx * dy;
      syy += dy * dy;
    }
    if (sxx > 0) {
      f.order = sxy / sxx;
      f.intercept = my - f.order * mx;
      /* R^2 = 1 - SS_res / SS_tot; SS_res = syy - sxy^2 / sxx */
      f.r2 = syy > 0 ? 1.0 - (syy - sxy * sxy / sxx) / syy : 1.0;
      if (f.r2 < 0) f.r2 = 0;
    }
  }
  if (fit) *fit = f;
  return m;
}

/* the least-squares fit over rungs a->h[lo .. a->nrungs-1] */
static void fit_from(study_asym *a, int lo) {
  study_fit_loglog(a->h + lo, a->e + lo, (size_t)(a->nrungs - lo), &a->fit);
}

/* |p_k - p| <= tol_rel p, with p > 0 */
static int order_agrees(double pk, double p, double tol_rel) {
  return isfinite(p) && p > 0 && isfinite(pk) && fabs(pk - p) <= tol_rel * p;
}

/* The usable rungs, coarsest first, the finest STUDY_LADDER_MAX kept; local orders
 *   p_k = log(e_k / e_{k+1}) / log(h_k / h_{k+1});
 * the fit over the finest three, extended while p_k stays within tol_rel of it. */
int study_fit_asymptotic(const double *h, const double *err, size_t n, double tol_rel,
                         study_asym *a) {
  memset(a, 0, sizeof *a);
  a->tol_rel = tol_rel;
  for (size_t i = 0; h && err && i < n; i++) {
    if (!(isfinite(h[i]) && h[i] > 0 && isfinite(err[i]) && err[i] > 0)) continue;
    if (a->nrungs == STUDY_LADDER_MAX) { /* full: the coarsest rung goes */
      if (h[i] >= a->h[0]) continue;
      memmove(a->h, a->h + 1, (STUDY_LADDER_MAX - 1) * sizeof a->h[0]);
      memmove(a->e, a->e + 1, (STUDY_LADDER_MAX - 1) * sizeof a->e[0]);
      a->nrungs--;
    }
    int k = a->nrungs++; /* insertion by decreasing h (ties keep their order) */
    while (k > 0 && a->h[k - 1] < h[i]) {
      a->h[k] = a->h[k - 1];
      a->e[k] = a->e[k - 1];
      k--;
    }
    a->h[k] = h[i];
    a->e[k] = err[i];
  }
  for (int k = 0; k + 1 < a->nrungs; k++)
    a->local_order[k] = log(a->e[k] / a->e[k + 1]) / log(a->h[k] / a->h[k + 1]);
  for (int k = a->nrungs > 0 ? a->nrungs - 1 : 0; k < STUDY_LADDER_MAX; k++)
    a->local_order[k] = NAN;
  study_fit_loglog(a->h, a->e, (size_t)a->nrungs, &a->all);
  int lo = a->nrungs - 3;
  if (lo >= 0) fit_from(a, lo);
  if (lo < 0 || !order_agrees(a->local_order[lo], a->fit.order, tol_rel) ||
      !order_agrees(a->local_order[lo + 1], a->fit.order, tol_rel)) {
    a->fit = (study_fit){NAN, NAN, NAN, 0};
    a->first_used = a->nrungs;
    return 0;
  }
  while (lo > 0 && order_agrees(a->local_order[lo - 1], a->fit.order, tol_rel))
    fit_from(a, --lo);
  a->asymptotic = 1;
  a->first_used = lo;
  return a->nrungs - lo;
}

/* D0 = D_f + (D_f - D_c) / (r^p - 1), r = h_c / h_f */
double study_richardson(double h_c, double d_c, double h_f, double d_f, double p) {
  double r = h_c / h_f;
  if (!(isfinite(p) && p > 0 && isfinite(r) && r > 1)) return NAN;
  return d_f + (d_f - d_c) / (pow(r, p) - 1.0);
}

/* ---------------------------------------------------------------- metrics */

void study_peak_rms(const trace *tr, double *peak, double *rms) {
  double pk = 0, s = 0;
  for (size_t i = 0; i < tr->n; i++) {
    double a = tr->col[TR_THETA_DD][i];
    if (fabs(a) > pk) pk = fabs(a);
    s += a * a;
  }
  if (peak) *peak = tr->n ? pk : NAN;
  if (rms) *rms = tr->n ? sqrt(s / (double)tr->n) : NAN;
}

int study_metrics_compute(const trace *ref, const trace *run, study_metrics *m, px_err *err) {
  if (!ref || !run || !m) return px_errorf(err, PX_EINPUT, "study: NULL trace");
  if (ref->n != run->n || ref->n == 0)
    return px_errorf(err, PX_EINPUT, "study: the run has %zu rows, the reference %zu", run->n,
                     ref->n);
  static const int cols[3] = {TR_THETA, TR_PHI, TR_THETA_DD};
  double mx[3] = {0, 0, 0}, ss[3] = {0, 0, 0};
  for (size_t i = 0; i < ref->n; i++) {
    if (fabs(ref->col[TR_T][i] - run->col[TR_T][i]) > 1e-9)
      return px_errorf(err, PX_EINPUT,
                       "study: row %zu is at t = %.17g s, the reference's at %.17g s", i,
                       run->col[TR_T][i], ref->col[TR_T][i]);
    for (int j = 0; j < 3; j++) {
      double d = fabs(run->col[cols[j]][i] - ref->col[cols[j]][i]);
      if (!(d <= mx[j])) mx[j] = d; /* also takes a NaN */
      ss[j] += d * d;
    }
  }
  double n = (double)ref->n;
  m->err_theta_max = mx[0];
  m->err_theta_rms = sqrt(ss[0] / n);
  m->err_phi_max = mx[1];
  m->err_phi_rms = sqrt(ss[1] / n);
  m->err_thdd_max = mx[2];
  m->err_thdd_rms = sqrt(ss[2] / n);
  study_peak_rms(run, &m->peak_thdd, &m->rms_thdd);
  return PX_OK;
}

static void metrics_nan(study_metrics *m) {
  m->err_theta_max = m->err_theta_rms = m->err_phi_max = m->err_phi_rms = NAN;
  m->err_thdd_max = m->err_thdd_rms = m->peak_thdd = m->rms_thdd = NAN;
}

/* ---------------------------------------------------------------- plan */

void study_plan_default(study_plan *p) {
  p->tol_hi = 1e-3;
  p->tol_lo = 1e-10;
  p->dirk_tol_lo = 1e-10;
  p->step_hi = 1e-3;
  p->rk4_rungs = 5;
  p->world_rungs = 6;
  p->tol_up = 2;
  p->tol_rungs = 6;
  p->quick_iterations[0] = 10;
  p->quick_iterations[1] = 20;
  p->arm_run = 1;
  p->order_tol_rel = 0.15;
}

/* ---------------------------------------------------------------- runs */

typedef struct ctx {
  const cfg_config *c;
  cfg_config *w; /* scratch copy a run may change */
  const terrain *tr;
  double x0[4];
  const study_plan *plan;
  study_progress_fn progress;
  void *user;
  study_result *res;
  trace ref; /* the reference trace */
  trace run; /* the current run */
  int nrun;
  /* what the stages of study_run hand on */
  double *prev_theta; /* theta of the previous rung, for self-convergence */
  /* rk4, then each engine's ladder */
  double self_h[1 + STUDY_ENGINE_MAX][STUDY_MAX_ROWS], self_e[1 + STUDY_ENGINE_MAX][STUDY_MAX_ROWS];
  size_t nself[1 + STUDY_ENGINE_MAX];
  const model_ops *ops[STUDY_ENGINE_MAX]; /* the engines' tables */
  double user_h;                          /* the ODE engine's step, s (the quick runs) */
  double arm_peak[STUDY_ENGINE_MAX], arm_rms[STUDY_ENGINE_MAX];
} ctx;

static study_row *row_new(ctx *x, const char *method, int role, double rtol, double step_s,
                          double tol) {
  study_result *r = x->res;
  if (r->nrows >= STUDY_MAX_ROWS) return NULL;
  study_row *w = &r->rows[r->nrows++];
  memset(w, 0, sizeof *w);
  snprintf(w->method, sizeof w->method, "%s", method);
  w->role = role;
  w->rtol = rtol;
  w->step_s = step_s;
  w->engine = -1;
  w->tol = tol;
  w->steps = w->rhs_evals = -1;
  metrics_nan(&w->m);
  if (x->progress) {
    char label[160];
    if (isfinite(rtol))
      snprintf(label, sizeof label, "%s rtol %.0e", method, rtol);
    else if (isfinite(tol))
      snprintf(label, sizeof label, "%s tol %.6g", method, tol);
    else
      snprintf(label, sizeof label, "%s step %.6g s", method, step_s);
    x->progress(x->user, x->nrun, label);
  }
  x->nrun++;
  return w;
}

static void trace_reset(trace *t) {
  t->n = 0;
}

/* the analytic model with one integrator; the trace goes to x->run (or x->ref) */
static int rung_analytic(ctx *x, study_row *w, cfg_integrator integ, double rtol, double atol,
                         double step_s, trace *into, px_err *err) {
  *x->w = *x->c;
  x->w->analytic.integrator = integ;
  if (isfinite(rtol)) {
    x->w->analytic.rtol = rtol;
    x->w->analytic.atol = atol;
  }
  if (isfinite(step_s)) x->w->analytic.max_step_s = step_s;
  run_stats st;
  run_stats_init(&st);
  trace_reset(into);
  double t0 = px_now();
  int rc = analytic_simulate(x->w, x->tr, x->x0, trace_sink_memory(into), &st, err);
  w->wall_s = px_now() - t0;
  if (rc != PX_OK) {
    snprintf(w->note, sizeof w->note, "%s", err->msg);
    return rc;
  }
  w->ok = 1;
  w->steps = st.steps;
  w->rhs_evals = st.rhs_evals;
  return PX_OK;
}

/* engine e through its table at the setting v of its knob (and the arm inertia arm unless NaN):
 * create, settle, simulate, free, as `pitchx run` does in its child */
static int rung_engine(ctx *x, int e, study_row *w, double v, double arm, model_eq *eq,
                       px_err *err) {
  const model_ops *ops = x->ops[e];
  model_knob k;
  *x->w = *x->c;
  if (ops->knob(x->w, x->res->engines[e].knob, &k) == PX_OK) *k.value = v;
  if (isfinite(arm) && ops->knob(x->w, MODEL_KNOB_ARM, &k) == PX_OK) *k.value = arm;
  run_stats st;
  run_stats_init(&st);
  trace_reset(&x->run);
  model_eq meq;
  void *m = NULL;
  double t0 = px_now();
  int rc = ops->create(x->w, x->tr, &m, err);
  if (rc == PX_OK) rc = ops->settle(m, &meq, err);
  if (rc == PX_OK) rc = ops->simulate(m, trace_sink_memory(&x->run), &st, err);
  ops->free(m);
  w->wall_s = px_now() - t0;
  w->engine = e;
  if (rc != PX_OK) {
    snprintf(w->note, sizeof w->note, "%s", err->msg);
    return rc;
  }
  w->ok = 1;
  w->steps = st.steps;
  if (eq) *eq = meq;
  return PX_OK;
}

/* dWorldQuickStep from a given settled pose: mbd_run's rows, without mbd_simulate's
 * settlement (the quick stepper does not settle on this station) */
static int quick_rows(ctx *x, study_row *w, double step_s, int iterations, const double pose[2],
                      px_err *err) {
  *x->w = *x->c;
  x->w->mbd.step = CFG_MBD_FIXED; /* the iterative solver's noise would hold an error estimate
                                     at min_step_s */
  x->w->mbd.stepper = CFG_STEPPER_QUICK;
  x->w->mbd.step_s = step_s;
  x->w->mbd.quick_iterations = iterations;
  mbd_station *s = NULL;
  long steps = 0;
  run_stats st;
  run_stats_init(&st);
  trace_reset(&x->run);
  double t0 = px_now();
  int rc = mbd_create(x->w, x->tr, &s, err);
  if (rc != PX_OK) goto cleanup;
  double xs[4] = {pose[0], pose[1], 0, 0};
  rc = mbd_set_state(s, 0.0, xs, err);
  if (rc != PX_OK) goto cleanup;
  rc = mbd_run(s, x->w, trace_sink_memory(&x->run), &st, err);
  steps = st.steps;
cleanup:
  w->wall_s = px_now() - t0;
  w->steps = steps;
  mbd_free(s);
  if (rc != PX_OK) {
    snprintf(w->note, sizeof w->note, "%s", err->msg);
    return rc;
  }
  w->ok = 1;
  return PX_OK;
}

static int measure(ctx *x, study_row *w, px_err *err) {
  return study_metrics_compute(&x->ref, &x->run, &w->m, err);
}

/* max |theta_a - theta_b| between two theta columns of n values */
static double theta_diff(const double *a, const double *b, size_t n) {
  double m = 0;
  for (size_t i = 0; i < n; i++) {
    double d = fabs(a[i] - b[i]);
    if (!(d <= m)) m = d;
  }
  return m;
}

/* fits of one ladder over its rows (role, engine; x the step or, is_tol, the tolerance), with
 * the self-convergence values; errors within the floors (10x the reference's own) are left
 * out, as they measure the reference */
static void fit_method(const study_result *r, int role, int engine, int is_tol, const char *method,
                       const double *self_h, const double *self_e, size_t nself,
                       const double floor[2], double tol_rel, study_order *o) {
  double h[STUDY_MAX_ROWS], e1[STUDY_MAX_ROWS], e2[STUDY_MAX_ROWS], hw[STUDY_MAX_ROWS];
  size_t n = 0;
  for (size_t i = 0; i < r->nrows; i++) {
    const study_row *w = &r->rows[i];
    if (w->role != role || w->engine != engine || !w->ok) continue;
    h[n] = is_tol ? w->tol : w->step_s;
    hw[n] = w->steps > 0 ? r->duration_s / (double)w->steps : NAN;
    e1[n] = w->m.err_theta_max > floor[0] ? w->m.err_theta_max : NAN;
    e2[n] = w->m.err_thdd_rms > floor[1] ? w->m.err_thdd_rms : NAN;
    n++;
  }
  memset(o, 0, sizeof *o);
  snprintf(o->method, sizeof o->method, "%s", method);
  o->is_tolerance = is_tol;
  o->floor_rad = floor[0];
  o->floor_thdd_rad_s2 = floor[1];
  study_fit_asymptotic(h, e1, n, tol_rel, &o->theta_max);
  study_fit_asymptotic(h, e2, n, tol_rel, &o->thdd_rms);
  study_fit_asymptotic(hw, e2, n, tol_rel, &o->work);
  study_fit_asymptotic(self_h, self_e, nself, tol_rel, &o->self);
  for (size_t i = 0; i < nself && i < 16; i++) {
    o->self_h[i] = self_h[i];
    o->self_e[i] = self_e[i];
    o->nself = (int)i + 1;
  }
}

static const char *const tol_methods[4] = {"cvode-bdf", "cvode-adams", "arkode-erk", "arkode-dirk"};
static const cfg_integrator tol_integ[4] = {CFG_INT_CVODE_BDF, CFG_INT_CVODE_ADAMS,
                                            CFG_INT_ARKODE_ERK, CFG_INT_ARKODE_DIRK};

void study_split_compute(study_split *sp, const char *q, double ref, const double *h,
                         const double *val, size_t n, size_t user, double p, double arm_val) {
  sp->quantity = q;
  sp->ref_value = ref;
  sp->user_value = val[user];
  sp->dev_user_rel = (val[user] - ref) / ref;
  sp->arm_delta_rel = isfinite(arm_val) ? (arm_val - val[user]) / ref : NAN;
  if (n < 2) { /* fewer than two world rungs ran (failed or unstable ones are left out) */
    sp->dev_finest_rel = n ? (val[0] - ref) / ref : NAN;
    sp->dev_zero_rel = sp->dev_zero_prev_rel = sp->model_part_rel = sp->step_part_rel = NAN;
    return;
  }
  double dh = (val[n - 2] - ref) / ref, dh2 = (val[n - 1] - ref) / ref; /* the two finest */
  sp->dev_finest_rel = dh2;
  /* D0 = D_h + (D_h - D_2h) / (2^p - 1), p NaN (not asymptotic) gives NaN */
  sp->dev_zero_rel = study_richardson(h[n - 2], dh, h[n - 1], dh2, p);
  /* the same from the next-coarser pair: the two agree when the rungs are asymptotic */
  sp->dev_zero_prev_rel = NAN;
  if (n >= 3)
    sp->dev_zero_prev_rel = study_richardson(h[n - 3], (val[n - 3] - ref) / ref, h[n - 2], dh, p);
  sp->model_part_rel = sp->dev_zero_rel;
  sp->step_part_rel = sp->dev_user_rel - sp->dev_zero_rel;
}

/* A ladder longer than STUDY_MAX_ROWS rows. */
static int full(px_err *err) {
  return px_errorf(err, PX_EINPUT, "study: more than %d runs planned", STUDY_MAX_ROWS);
}

/* A run the study needs did not complete: err names it (the last row) and says why. */
static int fatal(const ctx *x, int rc, px_err *err) {
  const study_result *res = x->res;
  if (res->nrows > 0) {
    const study_row *v = &res->rows[res->nrows - 1];
    char msg[sizeof err->msg];
    snprintf(msg, sizeof msg, "%s", err->msg);
    if (isfinite(v->rtol))
      px_errorf(err, rc, "study: %s at rtol %.0e did not complete: %s", v->method, v->rtol, msg);
    else if (isfinite(v->tol))
      px_errorf(err, rc, "study: %s at %s = %.6g did not complete: %s", v->method,
                v->engine >= 0 ? res->engines[v->engine].key : "tol", v->tol, msg);
    else
      px_errorf(err, rc, "study: %s at step %.6g s did not complete: %s", v->method, v->step_s,
                msg);
  }
  return rc;
}

/* the self-convergence point of ladder s from the run just made, at 2h */
static void self_point(ctx *x, int s, double h) {
  x->self_h[s][x->nself[s]] = 2 * h;
  x->self_e[s][x->nself[s]++] = theta_diff(x->prev_theta, x->run.col[TR_THETA], x->run.n);
}

static void keep_theta(ctx *x) {
  memcpy(x->prev_theta, x->run.col[TR_THETA], x->run.n * sizeof *x->prev_theta);
}

/* ---------------------------------------------------------------- study_run's stages */

/* the terrain and the settled start shared by every analytic run */
static int stage_start(ctx *x, terrain *tr, px_err *err) {
  const cfg_config *c = x->c;
  study_result *res = x->res;
  /* the run's own settlement: the terrain, its plausibility (a road in millimetres read as
     metres is refused, PX_EINPUT) and the equilibrium on Y(0) */
  analytic_equilibrium eq;
  int rc = run_settle(c, tr, &eq, err);
  if (rc != PX_OK) return rc;
  x->tr = tr;
  snprintf(res->terrain, sizeof res->terrain, "%s", tr->description);
  res->eq_theta = eq.theta;
  res->eq_phi = eq.phi;
  x->x0[0] = eq.theta;
  x->x0[1] = eq.phi;
  long nout = (long)llround(c->run.duration_s * c->run.output_hz) + 1;
  x->prev_theta = malloc((size_t)nout * sizeof *x->prev_theta);
  if (!x->prev_theta) return px_errorf(err, PX_ERUN, "study: no memory");
  return PX_OK;
}

/* the reference and its self-check */
static int stage_reference(ctx *x, px_err *err) {
  study_result *res = x->res;
  study_row *w = row_new(x, "reference-cvode-bdf", STUDY_REFERENCE, res->ref_rtol, NAN, NAN);
  int rc = rung_analytic(x, w, CFG_INT_CVODE_BDF, res->ref_rtol, res->ref_atol, NAN, &x->ref, err);
  if (rc != PX_OK) return fatal(x, rc, err);
  memset(&w->m, 0, sizeof w->m);
  study_peak_rms(&x->ref, &w->m.peak_thdd, &w->m.rms_thdd);
  w = row_new(x, "check-arkode-erk", STUDY_CHECK, res->ref_rtol, NAN, NAN);
  rc = rung_analytic(x, w, CFG_INT_ARKODE_ERK, res->ref_rtol, res->ref_atol, NAN, &x->run, err);
  if (rc == PX_OK) rc = measure(x, w, err);
  if (rc != PX_OK) return fatal(x, rc, err);
  res->check = w->m;
  return PX_OK;
}

/* adaptive integrators over the tolerance ladder; atol = rtol / 100 as for the reference */
static int stage_tolerances(ctx *x, px_err *err) {
  const study_plan *plan = x->plan;
  for (int i = 0; i < 4; i++) {
    double lo = tol_integ[i] == CFG_INT_ARKODE_DIRK ? plan->dirk_tol_lo : plan->tol_lo;
    for (double tol = plan->tol_hi; tol >= lo * 0.999; tol /= 10) {
      study_row *w = row_new(x, tol_methods[i], STUDY_TOLERANCE, tol, NAN, NAN);
      if (!w) return full(err);
      int rc = rung_analytic(x, w, tol_integ[i], tol, tol * 1e-2, NAN, &x->run, err);
      if (rc == PX_OK) rc = measure(x, w, err);
      if (rc != PX_OK) return fatal(x, rc, err);
    }
  }
  return PX_OK;
}

/* rk4 over the step ladder */
static int stage_rk4(ctx *x, px_err *err) {
  for (int k = 0; k < x->plan->rk4_rungs; k++) {
    double h = x->plan->step_hi / ldexp(1.0, k);
    study_row *w = row_new(x, "rk4", STUDY_RK4, NAN, h, NAN);
    if (!w) return full(err);
    int rc = rung_analytic(x, w, CFG_INT_RK4, NAN, NAN, h, &x->run, err);
    if (rc == PX_OK) rc = measure(x, w, err);
    if (rc != PX_OK) return fatal(x, rc, err);
    if (k > 0) self_point(x, 0, h);
    keep_theta(x);
  }
  return PX_OK;
}

/* a row of engine e at the setting v of its knob (a step, or a tolerance) */
static study_row *engine_row(ctx *x, int e, int role_step, int role_tol, double v,
                             const char *suffix) {
  const study_engine *en = &x->res->engines[e];
  char name[STUDY_METHOD_MAX + 16];
  snprintf(name, sizeof name, "%s%s", en->method, suffix);
  study_row *w = en->is_tolerance ? row_new(x, name, role_tol, NAN, NAN, v)
                                  : row_new(x, name, role_step, NAN, v, NAN);
  if (w) w->engine = e;
  return w;
}

static int same_setting(double a, double b) {
  return fabs(a - b) <= 1e-12 * fabs(b);
}

/* engine e's ladder: from the coarsest setting that runs (plan.step_hi or the config's step,
 * whichever is coarser; 2^tol_up x the config's tolerance), then halving */
static int stage_engine(ctx *x, int e, px_err *err) {
  study_engine *en = &x->res->engines[e];
  const int tol = en->is_tolerance, ladder = tol ? STUDY_ENGINE_TOL : STUDY_WORLD;
  double v =
      tol ? en->user_value * ldexp(1.0, x->plan->tol_up) : fmax(x->plan->step_hi, en->user_value);
  int rungs = tol ? x->plan->tol_rungs : x->plan->world_rungs, tries = 0, rc;
  model_eq eq;
  study_row *w;
  for (;;) {
    w = engine_row(x, e, ladder, ladder, v, "");
    if (!w) return full(err);
    rc = rung_engine(x, e, w, v, NAN, &eq, err);
    if (rc == PX_OK) break;
    if (rc != PX_ERUN || ++tries >= 8) return fatal(x, rc, err);
    w->role = STUDY_WORLD_PROBE;
    v /= 2;
  }
  en->ladder_start = v;
  en->ladder_rungs = rungs;
  for (int k = 0; k < rungs; k++) {
    if (k > 0) {
      v /= 2;
      w = engine_row(x, e, ladder, ladder, v, "");
      if (!w) return full(err);
      rc = rung_engine(x, e, w, v, NAN, &eq, err);
      if (rc != PX_OK) return fatal(x, rc, err);
    }
    rc = measure(x, w, err);
    if (rc != PX_OK) return fatal(x, rc, err);
    if (en->split_of < 0 && same_setting(v, en->user_value)) {
      en->user_row = (int)(w - x->res->rows);
      en->eq_theta = eq.theta;
      en->eq_phi = eq.phi;
    }
    if (k > 0) self_point(x, 1 + e, v);
    keep_theta(x);
  }
  return PX_OK;
}

/* engine e at the config's setting, unless a rung was that setting */
static int stage_engine_user(ctx *x, int e, px_err *err) {
  study_engine *en = &x->res->engines[e];
  if (en->split_of >= 0) { /* the run it splits: the config's own, on the tolerance ladder */
    const study_engine *src = &x->res->engines[en->split_of];
    en->user_row = src->user_row;
    en->eq_theta = src->eq_theta;
    en->eq_phi = src->eq_phi;
    return PX_OK;
  }
  if (en->user_row >= 0) return PX_OK;
  study_row *w = engine_row(x, e, STUDY_WORLD_USER, STUDY_ENGINE_TOL_USER, en->user_value, "");
  if (!w) return full(err);
  en->user_row = (int)(w - x->res->rows);
  model_eq eq;
  int rc = rung_engine(x, e, w, en->user_value, NAN, &eq, err);
  if (rc == PX_OK) rc = measure(x, w, err);
  if (rc != PX_OK) return fatal(x, rc, err);
  en->eq_theta = eq.theta;
  en->eq_phi = eq.phi;
  return PX_OK;
}

/* model difference: the arm's own inertia, 1000x smaller, where the engine's range allows it */
static int stage_engine_arm(ctx *x, int e, px_err *err) {
  study_engine *en = &x->res->engines[e];
  x->arm_peak[e] = x->arm_rms[e] = NAN;
  if (en->split_of >= 0) { /* the variant of the run it splits */
    x->arm_peak[e] = x->arm_peak[en->split_of];
    x->arm_rms[e] = x->arm_rms[en->split_of];
    en->arm_row = x->res->engines[en->split_of].arm_row;
    memcpy(en->arm_note, x->res->engines[en->split_of].arm_note, sizeof en->arm_note);
    return PX_OK;
  }
  if (!x->plan->arm_run || !en->arm_key[0]) {
    snprintf(en->arm_note, sizeof en->arm_note, "%s",
             en->arm_key[0] ? "not run (the plan's arm_run is 0)"
                            : "the engine has no arm inertia setting");
    return PX_OK;
  }
  char section[64];
  snprintf(section, sizeof section, "%s", en->arm_key);
  char *dot = strchr(section, '.');
  double v = en->arm_value * 1e-3;
  px_err cerr = {0};
  if (dot) *dot = '\0';
  if (!dot || cfg_check_number("study", section, dot + 1, v, &cerr) != PX_OK) {
    char note[sizeof en->arm_note];
    snprintf(note, sizeof note,
             "not run: %s.%s = %.3g kg m^2 is at the engine's floor (a thousandth of it is "
             "outside the accepted range): already the analytic model's point mass as nearly as "
             "the engine permits",
             section, dot ? dot + 1 : "", en->arm_value);
    memcpy(en->arm_note, note, sizeof note);
    return PX_OK;
  }
  study_row *w = engine_row(x, e, STUDY_ARM, STUDY_ARM, en->user_value, "-arm/1000");
  if (!w) return full(err);
  en->arm_row = (int)(w - x->res->rows);
  int rc = rung_engine(x, e, w, en->user_value, v, NULL, err);
  if (rc == PX_OK) rc = measure(x, w, err);
  if (rc != PX_OK) return fatal(x, rc, err);
  x->arm_peak[e] = w->m.peak_thdd;
  x->arm_rms[e] = w->m.rms_thdd;
  return PX_OK;
}

/* dWorldQuickStep at the user's step, from dWorldStep's settled pose; a run that fails is
 * recorded, not fatal */
static int stage_quick(ctx *x, const study_engine *ode, px_err *err) {
  double pose[2] = {ode->eq_theta, ode->eq_phi};
  for (int i = 0; i < 2; i++) {
    int iterations = x->plan->quick_iterations[i];
    char name[STUDY_METHOD_MAX];
    snprintf(name, sizeof name, "ode-quick-it%d", iterations);
    study_row *w = row_new(x, name, STUDY_QUICK, NAN, x->user_h, NAN);
    if (!w) return full(err);
    w->quick_iterations = iterations;
    px_err qerr = {0};
    if (quick_rows(x, w, x->user_h, iterations, pose, &qerr) == PX_OK &&
        measure(x, w, &qerr) == PX_OK)
      x->res->quick_works = 1;
    else {
      w->ok = 0;
      snprintf(w->note, sizeof w->note, "%s", qerr.msg);
      metrics_nan(&w->m);
    }
  }
  return PX_OK;
}

/* orders: the fits leave out errors within 10x of the reference's own uncertainty */
static void stage_orders(ctx *x) {
  study_result *res = x->res;
  double floor[2] = {10 * res->check.err_theta_max, 10 * res->check.err_thdd_rms};
  double tol = x->plan->order_tol_rel;
  fit_method(res, STUDY_RK4, -1, 0, "rk4", x->self_h[0], x->self_e[0], x->nself[0], floor, tol,
             &res->orders[0]);
  res->norders = 1;
  for (int e = 0; e < res->nengines; e++) {
    study_engine *en = &res->engines[e];
    en->order = res->norders++;
    fit_method(res, en->is_tolerance ? STUDY_ENGINE_TOL : STUDY_WORLD, e, en->is_tolerance,
               en->method, x->self_h[1 + e], x->self_e[1 + e], x->nself[1 + e], floor, tol,
               &res->orders[en->order]);
  }
}

/* the split of engine e's deviation in peak and RMS theta'' */
static void stage_split(ctx *x, int e) {
  study_result *res = x->res;
  study_engine *en = &res->engines[e];
  double hh[STUDY_MAX_ROWS], pk[STUDY_MAX_ROWS], rm[STUDY_MAX_ROWS];
  size_t n = 0;
  int ladder = en->is_tolerance ? STUDY_ENGINE_TOL : STUDY_WORLD;
  for (size_t i = 0; i < res->nrows; i++) {
    const study_row *v = &res->rows[i];
    if (v->role != ladder || v->engine != e || !v->ok) continue;
    hh[n] = en->is_tolerance ? v->tol : v->step_s;
    pk[n] = v->m.peak_thdd;
    rm[n] = v->m.rms_thdd;
    n++;
  }
  hh[n] = en->user_value;
  pk[n] = res->rows[en->user_row].m.peak_thdd;
  rm[n] = res->rows[en->user_row].m.rms_thdd;
  /* the order over the asymptotic range of the error against the reference; when a model
     difference keeps that error from falling (it levels off at the difference), the
     self-convergence order, which no model difference touches; NaN (no extrapolation) when
     neither ladder is in its asymptotic range */
  const study_order *od = &res->orders[en->order];
  double p = od->thdd_rms.fit.order;
  en->order_from_self = !od->thdd_rms.asymptotic && od->self.asymptotic;
  if (en->order_from_self) p = od->self.fit.order;
  en->split_order = p;
  double rms_ref = res->rows[0].m.rms_thdd;
  en->nrmse_user = res->rows[en->user_row].m.err_thdd_rms / rms_ref;
  en->nrmse_finest = NAN;
  for (size_t i = 0; i < res->nrows; i++) /* the last rung of the ladder is its finest */
    if (res->rows[i].role == ladder && res->rows[i].engine == e && res->rows[i].ok)
      en->nrmse_finest = res->rows[i].m.err_thdd_rms / rms_ref;
  const study_row *r0 = &res->rows[0];
  study_split_compute(&en->split[0], "peak_thdd", r0->m.peak_thdd, hh, pk, n, n, p, x->arm_peak[e]);
  study_split_compute(&en->split[1], "rms_thdd", r0->m.rms_thdd, hh, rm, n, n, p, x->arm_rms[e]);
}

/* an entry for the table ops on its knob what (split_of: the entry it splits, or -1); 0 when
 * the table has no such knob or the entries are full */
static int add_engine(ctx *x, const model_ops *ops, int what, int split_of) {
  study_result *res = x->res;
  int (*knob)(cfg_config *, int, model_knob *) = MODEL_OP3(ops, knob);
  model_knob k;
  *x->w = *x->c;
  if (res->nengines >= STUDY_ENGINE_MAX || !knob || knob(x->w, what, &k) != PX_OK) return 0;
  int e = res->nengines++;
  study_engine *en = &res->engines[e];
  memset(en, 0, sizeof *en);
  x->ops[e] = ops;
  const char *(*method)(const cfg_config *) = MODEL_OP2(ops, method);
  snprintf(en->name, sizeof en->name, "%s", ops->name);
  if (method) /* the split's ladder runs the method of the knob's config: "ode-world-fixed" */
    snprintf(en->method, sizeof en->method, "%s-%s%s", ops->name, method(x->c),
             what == MODEL_KNOB_SPLIT ? "-fixed" : "");
  else
    snprintf(en->method, sizeof en->method, "%s%s", ops->name,
             what == MODEL_KNOB_SPLIT ? "-fixed" : "");
  snprintf(en->key, sizeof en->key, "%s", k.key);
  snprintf(en->unit, sizeof en->unit, "%s", k.unit);
  en->is_tolerance = k.is_tolerance;
  en->knob = what;
  en->split_of = split_of;
  en->user_value = *k.value;
  en->user_row = en->arm_row = -1;
  en->eq_theta = en->eq_phi = NAN;
  en->split_order = NAN;
  if (knob(x->w, MODEL_KNOB_ARM, &k) == PX_OK) {
    snprintf(en->arm_key, sizeof en->arm_key, "%s", k.key);
    en->arm_value = *k.value;
  }
  return 1;
}

/* every registered engine whose table has a knob (model_ops v3), in registry order; after an
 * engine on a tolerance ladder, the step ladder that splits its deviation (MODEL_KNOB_SPLIT:
 * a tolerance ladder need not converge at any order, docs/study.md) */
static void find_engines(ctx *x) {
  for (size_t i = 0; i < model_count(); i++) {
    const model_ops *ops = model_at(i);
    if (!add_engine(x, ops, MODEL_KNOB_ACCURACY, -1)) continue;
    int e = x->res->nengines - 1;
    if (x->res->engines[e].is_tolerance) add_engine(x, ops, MODEL_KNOB_SPLIT, e);
  }
}

/* every engine's ladder, its user setting and its arm variant; the ODE engine's quick runs */
static int stage_engines(ctx *x, px_err *err) {
  int rc = PX_OK;
  for (int e = 0; e < x->res->nengines && rc == PX_OK; e++) {
    if ((rc = stage_engine(x, e, err)) || (rc = stage_engine_user(x, e, err)) ||
        (rc = stage_engine_arm(x, e, err)))
      break;
    if (strcmp(x->res->engines[e].name, "ode") == 0 && x->res->engines[e].split_of < 0)
      rc = stage_quick(x, &x->res->engines[e], err);
  }
  return rc;
}

/* ---------------------------------------------------------------- the study */

int study_run(const cfg_config *c, const study_plan *plan, study_progress_fn progress, void *user,
              study_result *res, px_err *err) {
  if (!c || !res) return px_errorf(err, PX_EINPUT, "study_run: NULL argument");
  study_plan defp;
  if (!plan) {
    study_plan_default(&defp);
    plan = &defp;
  }
  double wall0 = px_now();
  memset(res, 0, sizeof *res);
  static ctx x; /* large (the self-convergence tables); study_run is not reentrant */
  memset(&x, 0, sizeof x);
  x.c = c;
  x.plan = plan;
  x.progress = progress;
  x.user = user;
  x.res = res;
  x.user_h = c->mbd.step_s;
  trace_init(&x.ref);
  trace_init(&x.run);
  terrain tr = {0};
  int rc = PX_OK;
  x.w = malloc(sizeof *x.w);
  if (!x.w) return px_errorf(err, PX_ERUN, "study: no memory");

  snprintf(res->config, sizeof res->config, "%s", c->name);
  res->duration_s = c->run.duration_s;
  res->output_hz = c->run.output_hz;
  res->user_step_s = c->mbd.step_s;
  res->ref_rtol = 1e-12;
  res->ref_atol = 1e-14;
  res->arm_inertia_kgm2 = c->mbd.arm_inertia_kgm2;
  res->settle_tol_rad = c->mbd.settle_tol_rad;
  res->ode_eq_theta = res->ode_eq_phi = NAN;
  res->split_order = NAN;

  find_engines(&x);
  if ((rc = model_check_all(c, err)) || (rc = stage_start(&x, &tr, err)) ||
      (rc = stage_reference(&x, err)) || (rc = stage_tolerances(&x, err)) ||
      (rc = stage_rk4(&x, err)) || (rc = stage_engines(&x, err)))
    goto cleanup;
  stage_orders(&x);
  for (int e = 0; e < res->nengines; e++) {
    stage_split(&x, e);
    if (strcmp(res->engines[e].name, "ode") == 0) { /* the ODE engine's, where it always was */
      memcpy(res->split, res->engines[e].split, sizeof res->split);
      res->split_order = res->engines[e].split_order;
      res->ode_eq_theta = res->engines[e].eq_theta;
      res->ode_eq_phi = res->engines[e].eq_phi;
    }
  }

cleanup:
  res->wall_s = px_now() - wall0;
  free(x.prev_theta);
  free(x.w);
  trace_free(&x.ref);
  trace_free(&x.run);
  terrain_free(&tr);
  return rc;
}
