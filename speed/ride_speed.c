/* The ride-limiting speed (NRMM style): the lowest speed v at which the absorbed power P(v)
 * at the [ride] point reaches limit_w, for each model.
 *
 *   1. step v = from, from + step, ... <= max, one full run (every model) per speed, until
 *      every model has P(v) >= limit_w (or max is passed);
 *   2. the first step bracket [v_i, v_i+1] with P(v_i) < limit <= P(v_i+1) of each model is
 *      refined by bisection until hi - lo <= tol: the midpoint is run and replaces the side
 *      whose sign it shares. One run serves every model whose bracket holds the midpoint;
 *   3. every sign change of P - limit over the step grid is a crossing (upward or downward);
 *      more than one, or a downward one, means P is not monotonic in v and is said so.
 *
 * Each evaluation runs the whole course: a measured course from start_m to its end at that
 * speed (unless [run] distance_m > 0 was given: that distance), a generated profile the
 * config's distance (duration_s = distance_m / v). run_ride_course is one course's search, so
 * that a sweep case can call it.
 */
#include "speed.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- one evaluation */

static int add_eval(run_ride_course *rc, const run_ride_eval *e) {
  if (rc->nev == rc->cap) {
    size_t cap = rc->cap ? 2 * rc->cap : 32;
    run_ride_eval *p = realloc(rc->ev, cap * sizeof *p);
    if (!p) return PX_ERUN;
    rc->ev = p;
    rc->cap = cap;
  }
  rc->ev[rc->nev++] = *e;
  return PX_OK;
}

/* c at speed v, over the run length the search keeps (see the top) */
static int at_speed(const cfg_config *c0, double v, int whole, cfg_config *c, px_err *err) {
  *c = *c0;
  c->terrain.speed_kmh = v;
  if (whole) {
    c->run.whole_course = 1;
    return terrain_resolve_run(c, err);
  }
  c->run.duration_s = c0->run.distance_m / (v / 3.6);
  c->run.distance_m = c0->run.distance_m;
  return PX_OK;
}

int run_ride_eval_at(const cfg_config *c0, double v, int whole, run_ride_eval *e, px_err *err) {
  static cfg_config c;
  static run_result r;
  memset(e, 0, sizeof *e);
  e->speed_kmh = v;
  int rc = at_speed(c0, v, whole, &c, err);
  if (rc) return rc;
  double t0 = px_now();
  rc = run_both(&c, &r, err);
  if (rc == PX_OK || rc == PX_FAIL) {
    e->run_verdict = rc;
    e->distance_m = r.cfg.run.distance_m;
    if (!r.ride.evaluated) {
      rc = px_errorf(err, PX_EINPUT, "ride at %g km/h: %s", v, r.ride.why);
    } else {
      e->nmodel = r.nmodel;
      for (size_t k = 0; k < r.nmodel; k++) {
        e->p_w[k] = r.ride.m[k].absorbed_w;
        e->wk_rms[k] = r.ride.m[k].wk.rms;
      }
      rc = PX_OK;
    }
  }
  e->wall_s = px_now() - t0;
  run_free(&r);
  return rc;
}

/* ---------------------------------------------------------------- the search */

static int eval(const cfg_config *c, const run_ride_opts *o, int whole, double v,
                run_ride_course *rc, run_ride_eval *e, px_err *err) {
  int st = run_ride_eval_at(c, v, whole, e, err);
  if (st) return st;
  if (o->progress) { /* "a / b W (analytic / ode)" */
    char pw[256] = "", names[256] = "";
    for (size_t k = 0; k < e->nmodel; k++) {
      size_t u = strlen(pw), w = strlen(names);
      snprintf(pw + u, sizeof pw - u, "%s%.4g", k ? " / " : "", e->p_w[k]);
      snprintf(names + w, sizeof names - w, "%s%s", k ? " / " : "", rc->name[k]);
    }
    fprintf(o->progress, "pitchx: ride %s %.4g km/h: %s W (%s), %.1f s\n", rc->profile, v, pw,
            names, e->wall_s);
  }
  return add_eval(rc, e);
}

/* the sign changes of P - limit of model k over the step grid; the first upward one as the
 * bracket to refine */
static void crossings(run_ride_course *rc, int k, double limit, double *lo, double *hi) {
  *lo = *hi = NAN;
  rc->ncross[k] = 0;
  for (size_t i = 0; i + 1 < rc->nev; i++) {
    int a = rc->ev[i].p_w[k] >= limit, b = rc->ev[i + 1].p_w[k] >= limit;
    if (a == b) continue;
    if (rc->ncross[k] < RUN_RIDE_MAX_CROSS) {
      run_ride_cross *x = &rc->cross[k][rc->ncross[k]++];
      x->lo_kmh = rc->ev[i].speed_kmh;
      x->hi_kmh = rc->ev[i + 1].speed_kmh;
      x->upward = b;
    }
    if (b && isnan(*lo)) {
      *lo = rc->ev[i].speed_kmh;
      *hi = rc->ev[i + 1].speed_kmh;
    }
  }
  rc->monotonic[k] = rc->ncross[k] <= 1 && (rc->ncross[k] == 0 || rc->cross[k][0].upward);
}

static int all_above(const run_ride_eval *e, double limit) {
  for (size_t k = 0; k < e->nmodel; k++)
    if (!(e->p_w[k] >= limit)) return 0;
  return 1;
}

static int step_up(const cfg_config *c, const run_ride_opts *o, int whole, run_ride_course *rc,
                   px_err *err) {
  run_ride_eval e;
  for (int i = 0;; i++) {
    double v = o->from_kmh + i * o->step_kmh;
    if (v > o->max_kmh * (1 + 1e-12)) return PX_OK;
    int st = eval(c, o, whole, v, rc, &e, err);
    if (st) return st;
    if (all_above(&e, o->limit_w) && !o->full_range) return PX_OK;
  }
}

static int by_speed(const void *a, const void *b) {
  double x = ((const run_ride_eval *)a)->speed_kmh, y = ((const run_ride_eval *)b)->speed_kmh;
  return (x > y) - (x < y);
}

static int bisect(const cfg_config *c, const run_ride_opts *o, int whole, run_ride_course *rc,
                  double *lo, double *hi, px_err *err) {
  run_ride_eval e;
  for (;;) {
    int k = -1; /* the last model whose bracket is still wider than tol */
    for (int m = 0; m < (int)rc->nmodel; m++)
      if (isfinite(lo[m]) && hi[m] - lo[m] > o->tol_kmh) k = m;
    if (k < 0) return PX_OK;
    double mid = 0.5 * (lo[k] + hi[k]);
    int st = eval(c, o, whole, mid, rc, &e, err);
    if (st) return st;
    for (int m = 0; m < (int)rc->nmodel; m++) {
      if (!(isfinite(lo[m]) && mid > lo[m] && mid < hi[m])) continue;
      if (e.p_w[m] >= o->limit_w)
        hi[m] = mid;
      else
        lo[m] = mid;
    }
  }
}

static void distance_given(void *user, const char *section, const char *key, const char *value,
                           int is_default) {
  (void)value;
  if (!strcmp(section, "run") && !strcmp(key, "distance_m") && !is_default) *(int *)user = 1;
}

/* 1: every evaluation covers the course whole (a measured course, no distance_m given) */
static int search_whole(const cfg_config *c) {
  const terrain_course *tc = terrain_course_of(c->terrain.profile);
  int given = 0;
  cfg_visit(c, distance_given, &given);
  int measured = tc || c->terrain.profile == CFG_PROF_CSV || c->terrain.profile == CFG_PROF_CRG;
  return measured && !(given && c->run.distance_m > 0);
}

int run_ride_course_search(const cfg_config *c, const run_ride_opts *o, run_ride_course *rc,
                           px_err *err) {
  memset(rc, 0, sizeof *rc);
  snprintf(rc->profile, sizeof rc->profile, "%s", cfg_profile_names[c->terrain.profile]);
  const terrain_course *tc = terrain_course_of(c->terrain.profile);
  rc->course_rms_m = tc ? tc->rms_m : NAN;
  int whole = search_whole(c);
  rc->whole_course = whole;
  rc->nmodel = model_count() < RUN_MODEL_MAX ? model_count() : RUN_MODEL_MAX; /* run_begin's */
  for (size_t k = 0; k < rc->nmodel; k++)
    rc->name[k] = model_at(k)->name;
  int st = step_up(c, o, whole, rc, err);
  if (st) return st;
  double lo[RUN_MODEL_MAX], hi[RUN_MODEL_MAX];
  for (int k = 0; k < (int)rc->nmodel; k++)
    crossings(rc, k, o->limit_w, &lo[k], &hi[k]);
  size_t nstep = rc->nev;
  st = bisect(c, o, whole, rc, lo, hi, err);
  if (st) return st;
  for (int k = 0; k < (int)rc->nmodel; k++) {
    rc->below_from[k] = rc->nev > 0 && rc->ev[0].p_w[k] >= o->limit_w;
    /* P >= limit at the first speed: the lowest such speed is at or below it, whatever a later
     * upward crossing (after a dip, listed in crossings) says */
    rc->status[k] = rc->below_from[k] ? RUN_RIDE_ABOVE_AT_START
                    : isfinite(lo[k]) ? RUN_RIDE_FOUND
                                      : RUN_RIDE_NOT_REACHED;
    int found = rc->status[k] == RUN_RIDE_FOUND;
    rc->lo_kmh[k] = found ? lo[k] : NAN;
    rc->hi_kmh[k] = found ? hi[k] : NAN;
    rc->limit_kmh[k] = found ? 0.5 * (lo[k] + hi[k]) : NAN;
  }
  rc->nstep = nstep;
  qsort(rc->ev, rc->nev, sizeof *rc->ev, by_speed);
  return PX_OK;
}

void run_ride_course_free(run_ride_course *rc) {
  free(rc->ev);
  rc->ev = NULL;
  rc->nev = rc->cap = 0;
}

/* ---------------------------------------------------------------- the cost before the work */

/* the ride metrics need start_s plus 1 s (MTVV's window) of trace, n rows at 1/output_hz
 * (ride_compute's own test, ride/metrics.c): 1 when the run of cv holds them */
static int ride_fits(const cfg_config *cv) {
  double dt = 1.0 / cv->run.output_hz, rows = (double)llround(cv->run.duration_s / dt) + 1;
  return rows * dt - cv->ride.start_s >= 1.0;
}

/* the run at the first speed (the longest) or at a later stepped speed v cannot hold the ride
 * metrics: which key to change, the figures, what is accepted */
static int ride_too_short(const cfg_config *c, const cfg_config *cv, const run_ride_opts *o,
                          double v, double vlast, px_err *err) {
  double d = cv->run.distance_m, need = c->ride.start_s + 1.0 - 1.0 / c->run.output_hz;
  double vfit = 3.6 * d / need; /* the fastest speed whose run lasts start_s + 1 s */
  if (v == o->from_kmh)
    return px_errorf(err, PX_EINPUT,
                     "%s: [ride] start_s = %g s needs a run of start_s + 1 s (MTVV's window), "
                     "but at --speed-from %g km/h, the slowest and longest run of the search, "
                     "the course (%.6g m%s) lasts %.4g s; accepted: [ride] start_s <= %.4g s, "
                     "a --speed-from of at most %.4g km/h, or a longer course (run.distance_m)",
                     c->source, c->ride.start_s, v, d, cv->run.whole_course ? ", whole" : "",
                     cv->run.duration_s, fmax(0.0, cv->run.duration_s + 1.0 / c->run.output_hz - 1),
                     vfit);
  return px_errorf(err, PX_EINPUT,
                   "--speed-max: read %g km/h; at %g km/h the course (%.6g m%s) lasts %.4g s, "
                   "less than [ride] start_s = %g s + 1 s (MTVV's window), so the search could "
                   "not evaluate it; accepted: --speed-max below %.4g km/h (the last stepped speed "
                   "that fits is %g km/h), a lower [ride] start_s (%s gives %g s), or a longer "
                   "course (run.distance_m)",
                   o->max_kmh, v, d, cv->run.whole_course ? ", whole" : "", cv->run.duration_s,
                   c->ride.start_s, vfit, vlast, c->source, c->ride.start_s);
}

int run_ride_guard(const cfg_config *c, const run_ride_opts *o, int allow_long, run_ride_cost *cost,
                   px_err *err) {
  memset(cost, 0, sizeof *cost);
  double span = (o->max_kmh - o->from_kmh) / o->step_kmh;
  if (!(span + 1 <= RUN_RIDE_MAX_SPEEDS))
    return px_errorf(err, PX_EINPUT,
                     "--speed-step: read %g km/h, which steps %.3g speeds from %g to %g km/h; "
                     "accepted: at most %d stepped speeds ((speed-max - speed-from) / step + 1)",
                     o->step_kmh, floor(span) + 1, o->from_kmh, o->max_kmh, RUN_RIDE_MAX_SPEEDS);
  if (!(o->tol_kmh >= RUN_RIDE_MIN_TOL_KMH && o->tol_kmh <= o->step_kmh))
    return px_errorf(err, PX_EINPUT,
                     "--tol-kmh: read %g km/h; accepted: from %g km/h to the speed step (%g km/h)",
                     o->tol_kmh, RUN_RIDE_MIN_TOL_KMH, o->step_kmh);
  if (!(c->run.output_hz >= RIDE_MIN_RATE_HZ))
    return px_errorf(err, PX_EINPUT,
                     "%s: [run] output_hz = %g Hz: the ride metrics need a trace sampled at %g Hz "
                     "or more (ride_compute); accepted: run.output_hz >= %g",
                     c->source, c->run.output_hz, RIDE_MIN_RATE_HZ, RIDE_MIN_RATE_HZ);
  static cfg_config cv;
  int whole = search_whole(c), rc = PX_OK;
  double first_s = 0;
  for (int i = 0; !rc && i <= (int)floor(span * (1 + 1e-12)); i++) {
    double v = o->from_kmh + i * o->step_kmh;
    run_estimate e;
    rc = at_speed(c, v, whole, &cv, err);
    if (!rc && (rc = run_guard_check(&cv, RUN_GUARD_RUN, allow_long, err))) {
      char why[sizeof err->msg], alt[96];
      snprintf(why, sizeof why, "%s", err->msg);
      if (i == 0)
        snprintf(alt, sizeof alt, "the first stepped speed, --speed-from");
      else
        snprintf(alt, sizeof alt, "a --speed-max below %g km/h avoids it", v);
      return px_errorf(err, rc,
                       "%s: the ride search's run at %g km/h (%g s) would take what pitchx run "
                       "refuses (%s): %s",
                       c->name, v, cv.run.duration_s, alt, why);
    }
    if (rc) break;
    if (!ride_fits(&cv)) return ride_too_short(c, &cv, o, v, v - o->step_kmh, err);
    run_guard_estimate(&cv, RUN_GUARD_RUN, &e);
    if (i == 0) first_s = e.wall_s;
    cost->runs++;
    cost->wall_s += e.wall_s;
  }
  if (rc) return rc;
  /* each model's bracket of one step halves until tol; the slowest run (the first speed's) each;
   * with one stepped speed there is no bracket (log2 of each, so that step / tol cannot
   * overflow) */
  int nb = cost->runs >= 2 && o->step_kmh > o->tol_kmh
               ? 2 * (int)ceil(log2(o->step_kmh) - log2(o->tol_kmh))
               : 0;
  cost->runs += nb;
  cost->wall_s += nb * first_s;
  run_progress_enable(first_s >= RUN_PROGRESS_MIN_S); /* within a run, as pitchx run does */
  return PX_OK;
}
