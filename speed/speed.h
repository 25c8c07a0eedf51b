/* pitchx speed: the ride-limiting-speed search of `pitchx ride`. Every model of a run over a
 * course at stepped speeds, each model's crossing of the absorbed-power limit bracketed and
 * bisected (docs/ride.md); its report page is pages/'s (run_write_ride). */
#ifndef PITCHX_SPEED_H
#define PITCHX_SPEED_H

#include "pages.h"
#include "run.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Every model's absorbed power and Wk RMS over the whole course (whole = 1) or c's distance at
 * speed v. PX_OK, PX_EINPUT (e.g. the run too short for the metrics), PX_ERUN. */
int run_ride_eval_at(const cfg_config *c, double v_kmh, int whole, run_ride_eval *e, px_err *err);
/* The search on c's course (the top of speed/ride_speed.c). rc freed by run_ride_course_free. */
int run_ride_course_search(const cfg_config *c, const run_ride_opts *o, run_ride_course *rc,
                           px_err *err);
void run_ride_course_free(run_ride_course *rc);

/* The most a search can cost, before any work (speed/ride_speed.c): every stepped speed's run
 * checked by the cost guard's limits and the verdict's plausibility, and the estimated wall
 * time of all of them plus the bisections of both models, 2 ceil(log2(step / tol)) runs at the
 * first (slowest) speed's cost. PX_EINPUT for more than RUN_RIDE_MAX_SPEEDS stepped speeds, a
 * tolerance outside [RUN_RIDE_MIN_TOL_KMH, step], or a run above the guard's limits (unless
 * allow_long). The caller adds up the courses against RUN_RIDE_MAX_WALL_S. */
#define RUN_RIDE_MAX_SPEEDS 1000
#define RUN_RIDE_MIN_TOL_KMH 1e-3
#define RUN_RIDE_MAX_WALL_S 7200.0 /* a whole `pitchx ride`, estimated: 2 h */
typedef struct run_ride_cost {
  int runs;      /* at most this many runs of both models */
  double wall_s; /* estimated, at most */
} run_ride_cost;
int run_ride_guard(const cfg_config *c, const run_ride_opts *o, int allow_long, run_ride_cost *cost,
                   px_err *err);

#ifdef __cplusplus
}
#endif
#endif
