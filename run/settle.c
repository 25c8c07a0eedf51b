/* Shared steps: the terrain under the wheel, and the analytic settlement on Y(0). */
#include "run.h"

#include <math.h>
#include <string.h>

/* The road under the run, x in [start_m, start_m + v duration_s]: a peak-to-peak height above
 * RUN_TERRAIN_MAX_PP_M is no road for this station (a wheel travel of tens of centimetres):
 * most likely a profile in millimetres read as metres. PX_EINPUT. */
int run_terrain_plausible(const cfg_config *c, const terrain *tr, px_err *err) {
  double x0 = tr->start_m, x1 = tr->start_m + tr->v * c->run.duration_s;
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < tr->n; i++)
    if (tr->x[i] >= x0 && tr->x[i] <= x1) {
      lo = fmin(lo, tr->z[i]);
      hi = fmax(hi, tr->z[i]);
    }
  if (!(hi - lo > RUN_TERRAIN_MAX_PP_M)) return PX_OK;
  return px_errorf(err, PX_EINPUT,
                   "%s: terrain: the road under the run spans %.4g m peak to peak (%.4g .. %.4g "
                   "m), which looks like a unit mistake (a profile in millimetres read as "
                   "metres?); accepted: at most %g m peak to peak (terrain %s)",
                   c->name, hi - lo, lo, hi, RUN_TERRAIN_MAX_PP_M,
                   cfg_profile_names[c->terrain.profile]);
}

int run_settle(const cfg_config *c, terrain *tr, analytic_equilibrium *eq, px_err *err) {
  int rc = terrain_build(&c->terrain, c->run.duration_s, tr, err);
  if (!rc) rc = run_terrain_plausible(c, tr, err);
  if (rc) return rc;
  double Y0;
  terrain_eval(tr, 0.0, &Y0, NULL, NULL);
  return analytic_equilibrium_solve(&c->vehicle, Y0, eq, err);
}

void run_print_stats(FILE *f, const char *model, const cfg_config *c, const run_stats *st) {
  double frac = tire_summary_fraction(&st->tire);
  if (c->vehicle.station[0].tire ==
      CFG_TIRE_UNILATERAL) /* kt (Y - z1) < 0 is a gap, never a force */
    fprintf(f,
            "pitchx: %s: wheel lifted off (unilateral tyre) %.2f %% of the time (largest gap "
            "%.6g m, largest compression %.6g N)\n",
            model, 100.0 * frac, fmax(0.0, -st->tire.min_force_N) / c->vehicle.station[0].kt,
            st->tire.max_force_N);
  else
    fprintf(f,
            "pitchx: %s: tyre spring in tension %.2f %% of the time (most tensile %.6g N, "
            "largest compression %.6g N)%s\n",
            model, 100.0 * frac, st->tire.min_force_N, st->tire.max_force_N,
            c->vehicle.station[0].tire == CFG_TIRE_BILATERAL && frac > 0
                ? "; the bilateral tyre pulls the wheel down there: that is wheel lift-off"
                : "");
  if (st->rhs_evals < 0 && st->rejected >= 0) { /* an engine with an adaptive step */
    fprintf(f,
            "pitchx: %s: engine steps %ld (%ld of them rejected and taken again), step %.3g to "
            "%.3g s, wall %.3f s\n",
            model, st->steps, st->rejected, st->step_min_s, st->step_max_s, st->wall_s);
    return;
  }
  if (st->rhs_evals < 0 && st->restarts >= 0) { /* fixed steps split at the terrain's kinks */
    fprintf(f,
            "pitchx: %s: engine steps %ld (%ld of them from steps split at a terrain kink), "
            "wall %.3f s\n",
            model, st->steps, st->restarts, st->wall_s);
    return;
  }
  if (st->rhs_evals < 0) { /* an engine: fixed steps, nothing adaptive to count */
    fprintf(f, "pitchx: %s: engine steps %ld, wall %.3f s\n", model, st->steps, st->wall_s);
    return;
  }
  fprintf(f,
          "pitchx: %s: steps %ld, rhs evaluations %ld, error-test failures %ld, restarts %ld, "
          "contact events %ld, wall %.3f s\n",
          model, st->steps, st->rhs_evals, st->err_fails, st->restarts, st->root_events,
          st->wall_s);
}
