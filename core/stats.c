/* Lift-off bookkeeping and the run statistics every model reports. */
#include "core.h"

#include <math.h>

/* ---------------------------------------------------------------- lift-off and stats */

void tire_summary_init(tire_summary *s) {
  s->rows = 0;
  s->tensile_rows = 0;
  s->min_force_N = INFINITY;
  s->max_force_N = -INFINITY;
}

void tire_summary_add(tire_summary *s, double f) {
  s->rows++;
  if (f < 0) s->tensile_rows++;
  if (f < s->min_force_N) s->min_force_N = f;
  if (f > s->max_force_N) s->max_force_N = f;
}

double tire_summary_fraction(const tire_summary *s) {
  return s->rows ? (double)s->tensile_rows / (double)s->rows : 0.0;
}

void run_stats_init(run_stats *s) {
  s->steps = s->rhs_evals = s->jac_evals = s->err_fails = s->conv_fails = -1;
  s->root_events = s->restarts = -1;
  s->rejected = -1;
  s->step_min_s = s->step_max_s = -1;
  s->settle_s = -1;
  s->wall_s = 0;
  tire_summary_init(&s->tire);
}
