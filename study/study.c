/* pitchx study: the runs, the errors against the reference, the order fits and the split.
 *
 *   err_X_max = max_k |X(t_k) - X_ref(t_k)|,  err_X_rms = sqrt(1/N sum_k (X - X_ref)^2)
 *   log10 err = p log10 h + log10 C   (least squares over the ladder's asymptotic range:
 *     the finest rungs whose local orders p_k = log2(e_k / e_{k+1}) agree, study_fit_asymptotic)
 *   D(h) = (Q_ode(h) - Q_ref) / Q_ref = D0 + C h^p,  D0 = D_h + (D_h - D_2h) / (2^p - 1)
 *
 * The reference is the analytic model (eq. (1)-(4)) by cvode-bdf at rtol 1e-12; every other
 * run starts from the same state: the analytic runs from the settled equilibrium (run_settle,
 * the run's own: terrain, its plausibility, analytic_equilibrium_solve), the ODE runs from
 * their own settlement (mbd_simulate), except dWorldQuickStep, which starts from dWorldStep's settled pose (its own kinetic relaxation
 * does not converge on this station; docs/study.md).
 */
#include "study.h"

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
  double self_h[2][STUDY_MAX_ROWS], self_e[2][STUDY_MAX_ROWS]; /* rk4, ode-world */
  size_t nself[2];
  mbd_equilibrium meq; /* the ODE settled pose at the user's step */
  double user_h;       /* the user's step, s */
  int user_row;        /* its row, -1 until run */
  double arm_peak, arm_rms;
} ctx;

static study_row *row_new(ctx *x, const char *method, int role, double rtol, double step_s) {
  study_result *r = x->res;
  if (r->nrows >= STUDY_MAX_ROWS) return NULL;
  study_row *w = &r->rows[r->nrows++];
  memset(w, 0, sizeof *w);
  snprintf(w->method, sizeof w->method, "%s", method);
  w->role = role;
  w->rtol = rtol;
  w->step_s = step_s;
  w->steps = w->rhs_evals = -1;
  metrics_nan(&w->m);
  if (x->progress) {
    char label[160];
    if (isfinite(rtol))
      snprintf(label, sizeof label, "%s rtol %.0e", method, rtol);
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

/* the ODE model through mbd_simulate: builds, settles, runs; the ladder's rungs (ladder 1) at
 * [mbd] step = fixed, the step ladder of the first-order stepper, whatever the user's step mode
 * (its h -> 0 limit is the model difference); the user's own runs (ladder 0) in the user's */
static int rung_world(ctx *x, study_row *w, double step_s, double arm_kgm2, mbd_equilibrium *eq,
                      int ladder, px_err *err) {
  *x->w = *x->c;
  if (ladder) x->w->mbd.step = CFG_MBD_FIXED;
  x->w->mbd.stepper = CFG_STEPPER_WORLD;
  x->w->mbd.step_s = step_s;
  if (isfinite(arm_kgm2)) x->w->mbd.arm_inertia_kgm2 = arm_kgm2;
  run_stats st;
  run_stats_init(&st);
  trace_reset(&x->run);
  double t0 = px_now();
  int rc = mbd_simulate(x->w, x->tr, trace_sink_memory(&x->run), &st, eq, err);
  w->wall_s = px_now() - t0;
  if (rc != PX_OK) {
    snprintf(w->note, sizeof w->note, "%s", err->msg);
    return rc;
  }
  w->ok = 1;
  w->steps = st.steps;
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

/* fits of one fixed-step method over its rows (role), with the self-convergence values; errors
 * within the floors (10x the reference's own) are left out, as they measure the reference */
static void fit_method(const study_result *r, int role, const char *method, const double *self_h,
                       const double *self_e, size_t nself, const double floor[2], double tol_rel,
                       study_order *o) {
  double h[STUDY_MAX_ROWS], e1[STUDY_MAX_ROWS], e2[STUDY_MAX_ROWS];
  size_t n = 0;
  for (size_t i = 0; i < r->nrows; i++) {
    const study_row *w = &r->rows[i];
    if (w->role != role || !w->ok) continue;
    h[n] = w->step_s;
    e1[n] = w->m.err_theta_max > floor[0] ? w->m.err_theta_max : NAN;
    e2[n] = w->m.err_thdd_rms > floor[1] ? w->m.err_thdd_rms : NAN;
    n++;
  }
  memset(o, 0, sizeof *o);
  snprintf(o->method, sizeof o->method, "%s", method);
  o->floor_rad = floor[0];
  o->floor_thdd_rad_s2 = floor[1];
  study_fit_asymptotic(h, e1, n, tol_rel, &o->theta_max);
  study_fit_asymptotic(h, e2, n, tol_rel, &o->thdd_rms);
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
  study_row *w = row_new(x, "reference-cvode-bdf", STUDY_REFERENCE, res->ref_rtol, NAN);
  int rc = rung_analytic(x, w, CFG_INT_CVODE_BDF, res->ref_rtol, res->ref_atol, NAN, &x->ref, err);
  if (rc != PX_OK) return fatal(x, rc, err);
  memset(&w->m, 0, sizeof w->m);
  study_peak_rms(&x->ref, &w->m.peak_thdd, &w->m.rms_thdd);
  w = row_new(x, "check-arkode-erk", STUDY_CHECK, res->ref_rtol, NAN);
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
      study_row *w = row_new(x, tol_methods[i], STUDY_TOLERANCE, tol, NAN);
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
    study_row *w = row_new(x, "rk4", STUDY_RK4, NAN, h);
    if (!w) return full(err);
    int rc = rung_analytic(x, w, CFG_INT_RK4, NAN, NAN, h, &x->run, err);
    if (rc == PX_OK) rc = measure(x, w, err);
    if (rc != PX_OK) return fatal(x, rc, err);
    if (k > 0) self_point(x, 0, h);
    keep_theta(x);
  }
  return PX_OK;
}

/* ODE dWorldStep: the coarsest stable step, then halving */
static int stage_world(ctx *x, px_err *err) {
  mbd_equilibrium rung_eq;
  memset(&rung_eq, 0, sizeof rung_eq);
  double h = x->plan->step_hi;
  int tries = 0, rc;
  study_row *w;
  for (;;) {
    w = row_new(x, "ode-world", STUDY_WORLD, NAN, h);
    if (!w) return full(err);
    rc = rung_world(x, w, h, NAN, &rung_eq, 1, err);
    if (rc == PX_OK) break;
    if (rc != PX_ERUN || ++tries >= 8) return fatal(x, rc, err);
    w->role = STUDY_WORLD_PROBE;
    h /= 2;
  }
  for (int k = 0; k < x->plan->world_rungs; k++) {
    if (k > 0) {
      h /= 2;
      w = row_new(x, "ode-world", STUDY_WORLD, NAN, h);
      if (!w) return full(err);
      rc = rung_world(x, w, h, NAN, &rung_eq, 1, err);
      if (rc != PX_OK) return fatal(x, rc, err);
    }
    rc = measure(x, w, err);
    if (rc != PX_OK) return fatal(x, rc, err);
    if (x->c->mbd.step == CFG_MBD_FIXED && fabs(h - x->user_h) <= 1e-12 * x->user_h) {
      x->user_row = (int)(w - x->res->rows);
      x->meq = rung_eq;
    }
    if (k > 0) self_point(x, 1, h);
    keep_theta(x);
  }
  return PX_OK;
}

/* the user's step (its settled pose starts the quick runs), unless a rung was that step */
static int stage_user_step(ctx *x, px_err *err) {
  if (x->user_row < 0) {
    study_row *w = row_new(x, "ode-world", STUDY_WORLD_USER, NAN, x->user_h);
    if (!w) return full(err);
    x->user_row = (int)(w - x->res->rows);
    int rc = rung_world(x, w, x->user_h, NAN, &x->meq, 0, err);
    if (rc == PX_OK) rc = measure(x, w, err);
    if (rc != PX_OK) return fatal(x, rc, err);
  }
  x->res->ode_eq_theta = x->meq.theta;
  x->res->ode_eq_phi = x->meq.phi;
  return PX_OK;
}

/* model difference: the arm's own inertia, 1000x smaller */
static int stage_arm(ctx *x, px_err *err) {
  x->arm_peak = x->arm_rms = NAN;
  if (!x->plan->arm_run) return PX_OK;
  study_row *w = row_new(x, "ode-world-arm/1000", STUDY_ARM, NAN, x->user_h);
  if (!w) return full(err);
  int rc = rung_world(x, w, x->user_h, x->c->mbd.arm_inertia_kgm2 * 1e-3, NULL, 0, err);
  if (rc == PX_OK) rc = measure(x, w, err);
  if (rc != PX_OK) return fatal(x, rc, err);
  x->arm_peak = w->m.peak_thdd;
  x->arm_rms = w->m.rms_thdd;
  return PX_OK;
}

/* dWorldQuickStep at the user's step, from dWorldStep's settled pose; a run that fails is
 * recorded, not fatal */
static int stage_quick(ctx *x, px_err *err) {
  double pose[2] = {x->meq.theta, x->meq.phi};
  for (int i = 0; i < 2; i++) {
    int iterations = x->plan->quick_iterations[i];
    char name[STUDY_METHOD_MAX];
    snprintf(name, sizeof name, "ode-quick-it%d", iterations);
    study_row *w = row_new(x, name, STUDY_QUICK, NAN, x->user_h);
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
  fit_method(res, STUDY_RK4, "rk4", x->self_h[0], x->self_e[0], x->nself[0], floor, tol,
             &res->orders[0]);
  fit_method(res, STUDY_WORLD, "ode-world", x->self_h[1], x->self_e[1], x->nself[1], floor, tol,
             &res->orders[1]);
  res->norders = 2;
}

/* the split of the ODE deviation in peak and RMS theta'' */
static void stage_split(ctx *x) {
  study_result *res = x->res;
  double hh[STUDY_MAX_ROWS], pk[STUDY_MAX_ROWS], rm[STUDY_MAX_ROWS];
  size_t n = 0, ui = 0;
  for (size_t i = 0; i < res->nrows; i++) {
    const study_row *v = &res->rows[i];
    if (v->role != STUDY_WORLD || !v->ok) continue;
    hh[n] = v->step_s;
    pk[n] = v->m.peak_thdd;
    rm[n] = v->m.rms_thdd;
    n++;
  }
  hh[n] = x->user_h;
  pk[n] = res->rows[x->user_row].m.peak_thdd;
  rm[n] = res->rows[x->user_row].m.rms_thdd;
  ui = n;
  /* the order over the asymptotic range; NaN (no extrapolation) when there is none */
  double p = res->orders[1].thdd_rms.fit.order;
  res->split_order = p;
  const study_row *r0 = &res->rows[0];
  study_split_compute(&res->split[0], "peak_thdd", r0->m.peak_thdd, hh, pk, n, ui, p, x->arm_peak);
  study_split_compute(&res->split[1], "rms_thdd", r0->m.rms_thdd, hh, rm, n, ui, p, x->arm_rms);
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
  x.user_row = -1;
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

  if ((rc = stage_start(&x, &tr, err)) || (rc = stage_reference(&x, err)) ||
      (rc = stage_tolerances(&x, err)) || (rc = stage_rk4(&x, err)) ||
      (rc = stage_world(&x, err)) || (rc = stage_user_step(&x, err)) || (rc = stage_arm(&x, err)) ||
      (rc = stage_quick(&x, err)))
    goto cleanup;
  stage_orders(&x);
  stage_split(&x);

cleanup:
  res->wall_s = px_now() - wall0;
  free(x.prev_theta);
  free(x.w);
  trace_free(&x.ref);
  trace_free(&x.run);
  terrain_free(&tr);
  return rc;
}
