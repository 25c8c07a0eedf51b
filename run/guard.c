/* The cost guard: what a run will cost, from its config alone, before any work; and the
 * progress lines of a long run.
 *
 * Estimates (docs/hardening.md, "The cost guard"), with n = duration_s * output_hz + 1 output
 * rows per model:
 *   engine steps        each model's table's own (model_ops.cost, version 2): ODE
 *                       (settle_max_s + duration_s) / step_s, analytic at least
 *                       max(duration_s / max_step_s, n), MuJoCo (60 s + duration_s) /
 *                       mujoco.step_s + the terrain kinks crossed (mujoco.kinks = split); a
 *                       table without cost the largest of the others';
 *                       simulate counts its one model, run, paper and study every model
 *                       the run runs (run_begin's: the registry's, at most RUN_MODEL_MAX);
 *                       with [mbd] step = adaptive ODE's step_s is the largest step, so its
 *                       estimate is a lower bound (the upper: duration_s / min_step_s)
 *   memory              run, paper (per reading), study: n * 512 B x (models / 2), the
 *                       registry's models (both traces of 96 B a row
 *                       with the growth slack of the arrays, the engine's shared rows, the
 *                       comparison's tables and spectra; measured: +25.6 MB for 50 000 rows in
 *                       hardening_memory); simulate streams: a constant
 *   output              run: n * 530 B (analytic.csv, ode.csv at 244 B a row, terrain.csv),
 *                       244 B more per further model's NAME.csv;
 *                       simulate: n * 244 B
 *   wall                each table's own (ODE 2.3 us a step, analytic 15 us a row or step,
 *                       MuJoCo 3 us a step), the slowest model's (they run side by side);
 *                       study: the reference's ladder of 20 and ODE's of 100 runs added
 * Limits (refused with PX_EINPUT unless allowed): RUN_GUARD_MAX_STEPS per model,
 * RUN_GUARD_MAX_MEMORY_B in memory, RUN_GUARD_MAX_OUTPUT_B written.
 */
#include "run.h"
#include "core.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define ODE_LADDER_STEP_S 2.3e-6 /* study's ladder of ODE runs at 1 ms: ODE's cost a step */
#define MEMORY_ROW_B 512.0
#define RUN_OUTPUT_ROW_B 530.0
#define CSV_ROW_B 244.0
#define PROGRESS_EVERY_S 5.0

static const char *const kind_names[RUN_GUARD_COUNT] = {"run", "paper", "simulate", "study"};

/* The cost of c in table m: its own estimate, or (a table without cost) the largest of the
 * registered tables' estimates, in steps and in wall time, said so in the words. */
static void model_estimate(const cfg_config *c, const model_ops *m, model_cost *out) {
  void (*own)(const cfg_config *, model_cost *) = MODEL_OP2(m, cost);
  if (own) {
    own(c, out);
    return;
  }
  model_cost most = {0, 0, NULL, NULL, NULL};
  for (size_t i = 0; i < model_count(); i++) {
    void (*f)(const cfg_config *, model_cost *) = MODEL_OP2(model_at(i), cost);
    model_cost k;
    if (!f) continue;
    f(c, &k);
    most.steps = fmax(most.steps, k.steps);
    most.wall_s = fmax(most.wall_s, k.wall_s);
  }
  *out = most;
  out->what = "engine steps (its table gives no cost: the largest of the other engines' "
              "estimates)";
  out->short_name = "steps (the other engines' largest)";
  out->fix = "the engine's own step keys or a shorter run.duration_s";
}

static void estimate(const cfg_config *c, run_guard_kind k, const model_ops *sim, run_estimate *e) {
  double T = c->run.duration_s, rows = floor(T * c->run.output_hz) + 1.0;
  memset(e, 0, sizeof *e);
  e->rows = rows;
  /* simulate: the one model; run, paper, study: every model run_begin runs */
  size_t n = model_count() < RUN_MODEL_MAX ? model_count() : RUN_MODEL_MAX;
  e->nmodel = sim ? 1 : n;
  for (size_t i = 0; i < e->nmodel; i++) {
    e->model[i] = sim ? sim : model_at(i);
    model_estimate(c, e->model[i], &e->cost[i]);
  }
  double readings = k == RUN_GUARD_PAPER ? 2.0 : 1.0;
  int streamed = k == RUN_GUARD_SIMULATE;
  /* the per-row figures are two models'; every further model holds and writes one more
     trace (NAME.csv) */
  double models = (double)n;
  e->memory_B = streamed ? 16e6 : readings * rows * MEMORY_ROW_B * (models / 2.0);
  e->output_B = streamed ? rows * CSV_ROW_B
                         : readings * rows * (RUN_OUTPUT_ROW_B + (models - 2.0) * CSV_ROW_B);
  if (k == RUN_GUARD_STUDY) e->output_B = 1e6;
  /* the models run side by side, each in its own process */
  double slowest = 0.0, engines = 0.0;
  for (size_t i = 0; i < e->nmodel; i++) {
    slowest = fmax(slowest, e->cost[i].wall_s);
    if (i > 0) engines = fmax(engines, e->cost[i].wall_s);
  }
  e->wall_s = readings * slowest;
  /* study: the run's engines, 20 reference runs and 100 ODE runs of 1 ms steps (its ladders) */
  if (k == RUN_GUARD_STUDY)
    e->wall_s = 20.0 * e->cost[0].wall_s + 100.0 * (T * 1e3) * ODE_LADDER_STEP_S + engines;
}

void run_guard_estimate(const cfg_config *c, run_guard_kind k, run_estimate *e) {
  estimate(c, k, NULL, e);
}

void run_guard_estimate_model(const cfg_config *c, const model_ops *m, run_estimate *e) {
  estimate(c, RUN_GUARD_SIMULATE, m, e);
}

static void human_bytes(double b, char *buf, size_t n) {
  if (b >= 1e9)
    snprintf(buf, n, "%.3g GB", b / 1e9);
  else
    snprintf(buf, n, "%.3g MB", b / 1e6);
}

static void human_time(double s, char *buf, size_t n) {
  if (s >= 86400.0 * 365)
    snprintf(buf, n, "%.2g years", s / (86400.0 * 365));
  else if (s >= 3600.0)
    snprintf(buf, n, "%.2g h", s / 3600.0);
  else
    snprintf(buf, n, "%.2g s", s);
}

static int check(const cfg_config *c, run_guard_kind k, const model_ops *sim, int allow_long,
                 px_err *err) {
  run_estimate e;
  if (k == RUN_GUARD_RUN || k == RUN_GUARD_PAPER || k == RUN_GUARD_STUDY) {
    int rc = cfg_plausible_verdict(c, err);
    if (rc) return rc;
  }
  estimate(c, k, sim, &e);
  run_progress_enable(e.wall_s >= RUN_PROGRESS_MIN_S);
  const char *what = NULL, *fix = NULL;
  double value = 0, limit = 0;
  if (!(e.memory_B <= RUN_GUARD_MAX_MEMORY_B)) {
    what = "bytes held in memory (output rows x 256 B per model and reading)";
    fix = "a lower run.output_hz or a shorter run.duration_s (pitchx simulate streams a long "
          "run to CSV at a constant memory)";
    value = e.memory_B;
    limit = RUN_GUARD_MAX_MEMORY_B;
  }
  for (size_t i = 0; !what && i < e.nmodel; i++)
    if (!(e.cost[i].steps <= RUN_GUARD_MAX_STEPS)) {
      what = e.cost[i].what;
      fix = e.cost[i].fix;
      value = e.cost[i].steps;
      limit = RUN_GUARD_MAX_STEPS;
    }
  if (!what && !(e.output_B <= RUN_GUARD_MAX_OUTPUT_B)) {
    what = "bytes written (output rows x 244 B per CSV)";
    fix = "a lower run.output_hz or a shorter run.duration_s";
    value = e.output_B;
    limit = RUN_GUARD_MAX_OUTPUT_B;
  }
  if (!what || allow_long) return PX_OK;
  char mem[32], out[32], wall[32], steps[RUN_MODEL_MAX * 64] = "", cmd[96];
  for (size_t i = 0, used = 0; i < e.nmodel && used < sizeof steps; i++)
    used += (size_t)snprintf(steps + used, sizeof steps - used, "%.3g %s, ", e.cost[i].steps,
                             e.cost[i].short_name);
  human_bytes(e.memory_B, mem, sizeof mem);
  human_bytes(e.output_B, out, sizeof out);
  human_time(e.wall_s, wall, sizeof wall);
  if (sim && sim != model_at(0))
    snprintf(cmd, sizeof cmd, "simulate --model %s", sim->name);
  else
    snprintf(cmd, sizeof cmd, "%s", kind_names[k]);
  return px_errorf(err, PX_EINPUT,
                   "%s: pitchx %s would take an estimated %.3g %s, above the limit of %.3g "
                   "(estimates: %.3g output rows, %s%s in memory, %s written, about %s); to "
                   "proceed: %s, or give --allow-long (docs/hardening.md, the cost guard)",
                   c->name, cmd, value, what, limit, e.rows, steps, mem, out, wall, fix);
}

int run_guard_check(const cfg_config *c, run_guard_kind k, int allow_long, px_err *err) {
  return check(c, k, NULL, allow_long, err);
}

int run_guard_check_model(const cfg_config *c, const model_ops *m, int allow_long, px_err *err) {
  return check(c, RUN_GUARD_SIMULATE, m, allow_long, err);
}

/* ---------------------------------------------------------------- progress */

static int progress_on;

/* PITCHX_PROGRESS_EVERY_S: the interval of the progress lines, s, a decimal in [0.01, 3600];
 * when set, progress is on for every run whatever its estimate (for tests and slow machines).
 * Anything else is ignored with one warning. 0 when unset or ignored. */
static double progress_env(void) {
  static int read_once;
  static double every;
  if (read_once) return every;
  read_once = 1;
  const char *v = getenv("PITCHX_PROGRESS_EVERY_S");
  if (!v || !*v) return every = 0.0;
  double x = NAN;
  if (!px_parse_finite(v, &x) || !(x >= 0.01 && x <= 3600.0)) {
    px_eprintf("pitchx: warning: PITCHX_PROGRESS_EVERY_S: '%.40s' ignored; accepted: a number of "
               "seconds in [0.01, 3600]\n",
               v);
    return every = 0.0;
  }
  return every = x;
}

void run_progress_enable(int on) {
  progress_on = on || progress_env() > 0;
}

int run_progress_enabled(void) {
  return progress_on;
}

void run_progress_note(run_progress *p, double t_sim) {
  if (!progress_on || !(p->duration_s > 0)) return;
  double now = px_now();
  if (p->t0 == 0) p->t0 = p->last = now;
  double every = progress_env() > 0 ? progress_env() : PROGRESS_EVERY_S;
  if (now - p->last < every) return;
  p->last = now;
  double frac = fmin(1.0, fmax(0.0, t_sim / p->duration_s)), spent = now - p->t0;
  char left[64] = "";
  if (frac > 0.0) snprintf(left, sizeof left, ", about %.0f s left", spent * (1.0 - frac) / frac);
  px_eprintf("pitchx: progress: %s %.1f %% (t = %.6g of %.6g s), %.0f s so far%s\n", p->model,
             100.0 * frac, t_sim, p->duration_s, spent, left);
}

static int progress_row(void *user, const double row[TR_NCOL]) {
  run_progress *p = user;
  if ((++p->rows & 255) == 0) run_progress_note(p, row[TR_T]);
  return p->inner.fn(p->inner.user, row);
}

trace_sink run_progress_sink(run_progress *p, trace_sink inner, const char *model,
                             double duration_s) {
  p->inner = inner;
  p->model = model;
  p->duration_s = duration_s;
  p->t0 = p->last = 0;
  p->rows = 0;
  if (!progress_on) return inner;
  return (trace_sink){progress_row, p};
}

/* ---------------------------------------------------------------- modes against the grid */

int run_warn_modes(FILE *f, const cfg_config *c, const model_modes *md) {
  double nyq = 0.5 * c->run.output_hz;
  int n = 0;
  for (int i = 0; i < md->n; i++) {
    const model_mode *m = &md->mode[i];
    if (!m->oscillatory || !(m->fd_hz >= nyq)) continue;
    fprintf(f,
            "pitchx: warning: %s: a mode at %.4g Hz (damping ratio %.3g) lies above the output "
            "grid's Nyquist frequency %.4g Hz (run.output_hz / 2): the traces alias it, and "
            "the comparison cannot see it; raise run.output_hz above %.4g Hz\n",
            c->name, m->fd_hz, m->zeta, nyq, 2.0 * m->fd_hz);
    n++;
  }
  return n;
}

/* ---------------------------------------------------------------- the noise floor */

/* the time-derivative order of a channel from its unit suffix: _rad or _m 0, _rad_s or _m_s 1,
 * _rad_s2 or _m_s2 2; -1 for any other unit (forces, torques: abs_floor alone) */
static int derivative_order(const char *name) {
  static const char *const suffix[3][2] = {
      {"_rad", "_m"}, {"_rad_s", "_m_s"}, {"_rad_s2", "_m_s2"}};
  size_t n = strlen(name);
  for (int k = 2; k >= 0; k--)
    for (int u = 0; u < 2; u++) {
      size_t ls = strlen(suffix[k][u]);
      if (n > ls && !strcmp(name + n - ls, suffix[k][u])) return k;
    }
  return -1;
}

double run_noise_floor(const cfg_config *c, const model_modes *md, const char *channel) {
  static const double factor[3] = {RUN_NOISE_C0, RUN_NOISE_C1, RUN_NOISE_C2};
  int k = derivative_order(channel), q = !strncmp(channel, "theta", 5) ? 0
                                         : !strncmp(channel, "phi", 3) ? 1
                                                                       : -1;
  double s = 0.0; /* max over the modes of |lambda|^k times the channel's share of the mode */
  for (int i = 0; md && i < md->n; i++) {
    const model_mode *m = &md->mode[i];
    double share = q >= 0 ? m->shape[q] : 1.0, w = 2.0 * M_PI * m->fn_hz;
    s = fmax(s, pow(w, k) * share);
  }
  if (k < 0 || !(s > 0) || !isfinite(s)) return 0.0;
  return factor[k] * s * fmax(c->mbd.settle_tol_rad, RUN_NOISE_MIN_RAD);
}

void run_noise_floors(const cfg_config *c, const model_modes *md, cmp_options *o) {
  for (int j = 1; j < TR_NCOL; j++) {
    double f = run_noise_floor(c, md, trace_columns[j]);
    px_err ignore;
    if (f > 0) cmp_options_set_floor(o, trace_columns[j], f, &ignore);
  }
  if (!md) {
    snprintf(o->floor_source, sizeof o->floor_source,
             "none: the reference model gives no linearized modes (its table has no "
             "linear_modes operation), so every channel has abs_floor alone");
    return;
  }
  snprintf(o->floor_source, sizeof o->floor_source,
           "the ODE model's settling residual: C_k max over the modes of (w^k shape) x "
           "max(mbd.settle_tol_rad, %g rad) (docs/compare.md, the noise floor)",
           RUN_NOISE_MIN_RAD);
}
