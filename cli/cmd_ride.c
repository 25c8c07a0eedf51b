/* pitchx ride: the ride-limiting speed of every model (speed/ride_speed.c), on the config's
 * course or on each of a list of courses. */
#include "speed.h"
#include "args.h"
#include "commands.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define RIDE_MAX_COURSES 16

enum { O_LIMIT, O_FROM, O_STEP, O_MAX, O_TOL, O_COURSES, O_DET, O_N };

static const cli_option options[O_N] = {
    {"--limit-w", "W", "absorbed-power limit, W (default [ride] limit_w, 6)"},
    {"--speed-from", "KMH", "first stepped speed, km/h (default 5)"},
    {"--speed-step", "KMH", "speed step, km/h (default 5)"},
    {"--speed-max", "KMH", "highest stepped speed, km/h (default 100)"},
    {"--tol-kmh", "KMH", "bisection tolerance on the speed, km/h (default 0.1)"},
    {"--courses", "LIST",
     "comma-separated profiles, each searched in turn (e.g. "
     "krc-1in,krc-1p5in,krc-2in,krc-3in,krc-4in)"},
    {"--deterministic", NULL, "write run times as zero"},
};

static const cli_spec spec = {
    .name = "ride",
    .operands = "CONFIG",
    .summary = "Find each model's ride-limiting speed: the lowest speed at which the absorbed "
               "power at the [ride] point reaches the limit, stepping the speed up and bisecting "
               "the first crossing; every evaluation runs every model over the whole course. "
               "Writes ride.json, ride.csv and ride.html (and ride-roughness.svg for several "
               "courses).",
    .min_operands = 1,
    .max_operands = 1,
    .out_metavar = "DIR",
    .out_help = "output directory (default out/ride/<config name>): new, empty, or one pitchx "
                "wrote (.pitchx-manifest); replaced as a whole",
    .options = options,
    .noptions = O_N,
    .verifies = NULL,
    .allow_long = 1,
};

/* a number option: > 0 (or >= 0 for --speed-from is not allowed: a run needs a speed) */
static int number(const cli_args *a, int i, double dflt, double *v, px_err *err) {
  *v = dflt;
  if (!a->values[i]) return PX_OK;
  enum px_num_status st = px_parse_number(a->values[i], v, NULL);
  if (st != PX_NUM_OK || !(*v >= DBL_MIN))
    return px_errorf(err, PX_EINPUT,
                     "%s: read '%s'%s; accepted: a finite number > 0 (from %g, the smallest "
                     "normal double)",
                     options[i].name, a->values[i],
                     errno == ERANGE ? ", out of a double's range" : "", DBL_MIN);
  return PX_OK;
}

static int read_opts(const cli_args *a, const cfg_config *c, run_ride_opts *o, px_err *err) {
  memset(o, 0, sizeof *o);
  o->progress = stderr;
  int st = number(a, O_LIMIT, c->ride.limit_w, &o->limit_w, err);
  if (!st) st = number(a, O_FROM, 5, &o->from_kmh, err);
  if (!st) st = number(a, O_STEP, 5, &o->step_kmh, err);
  if (!st) st = number(a, O_MAX, 100, &o->max_kmh, err);
  if (!st) st = number(a, O_TOL, 0.1, &o->tol_kmh, err);
  if (!st && o->max_kmh < o->from_kmh)
    st = px_errorf(err, PX_EINPUT, "--speed-max: read %g; accepted: >= --speed-from %g km/h",
                   o->max_kmh, o->from_kmh);
  return st;
}

/* every course's config (the config's own, or one per --courses name), all read first */
static int load_courses(const cli_args *a, const cfg_config *c, cfg_config *cc, size_t *n,
                        px_err *err) {
  *n = 0;
  if (!a->values[O_COURSES]) {
    cc[0] = *c;
    *n = 1;
    return PX_OK;
  }
  char list[1024];
  snprintf(list, sizeof list, "%s", a->values[O_COURSES]);
  for (char *save = NULL, *tok = strtok_r(list, ",", &save); tok;
       tok = strtok_r(NULL, ",", &save)) {
    if (*n == RIDE_MAX_COURSES)
      return px_errorf(err, PX_EINPUT, "--courses: more than %d; accepted: fewer",
                       RIDE_MAX_COURSES);
    int known = 0;
    for (int k = 0; k < CFG_PROF_COUNT; k++)
      known |= strcmp(tok, cfg_profile_names[k]) == 0;
    if (!known)
      return px_errorf(err, PX_EINPUT,
                       "--courses: read '%.100s'; accepted: a comma-separated list of profiles "
                       "(terrain.profile's names: krc-1in, krc-1p5in, krc-2in, krc-3in, krc-4in, "
                       "apg, iso8608, csv, crg, ...)",
                       tok);
    char set[128];
    snprintf(set, sizeof set, "terrain.profile=%.100s", tok);
    const char *sets[CLI_MAX_SETS + 1];
    for (int i = 0; i < a->nsets; i++)
      sets[i] = a->sets[i];
    sets[a->nsets] = set;
    int st = cfg_load(a->operands[0], sets, a->nsets + 1, &cc[*n], err);
    if (st) return st;
    (*n)++;
  }
  if (*n == 0)
    return px_errorf(err, PX_EINPUT,
                     "--courses: read '%s'; accepted: a comma-separated list of 1 to %d profiles",
                     a->values[O_COURSES], RIDE_MAX_COURSES);
  return PX_OK;
}

/* the cost of every course's search, before any: refused above the limit unless --allow-long */
static int guard_all(const cli_args *a, const cfg_config *cc, size_t n, const run_ride_opts *o,
                     px_err *err) {
  run_ride_cost all = {0, 0};
  for (size_t i = 0; i < n; i++) {
    run_ride_cost one;
    int st = run_ride_guard(&cc[i], o, a->allow_long, &one, err);
    if (st) return st;
    all.runs += one.runs;
    all.wall_s += one.wall_s;
  }
  if (all.wall_s > RUN_RIDE_MAX_WALL_S && !a->allow_long)
    return px_errorf(err, PX_EINPUT,
                     "%s: the ride search would take at most %d runs of every model, estimated "
                     "%.0f min, above the limit of %.0f min; to proceed: fewer courses, a larger "
                     "--speed-step or --tol-kmh, a lower --speed-max, or --allow-long",
                     cc[0].name, all.runs, all.wall_s / 60, RUN_RIDE_MAX_WALL_S / 60);
  px_eprintf("pitchx: ride: %zu course(s), at most %d runs of every model, estimated at "
             "most %.0f s\n",
             n, all.runs, all.wall_s);
  return PX_OK;
}

static int search_all(const cfg_config *cc, size_t ncc, const run_ride_opts *o, run_ride_course *rc,
                      size_t *n, px_err *err) {
  for (*n = 0; *n < ncc; (*n)++) {
    int st = run_ride_course_search(&cc[*n], o, &rc[*n], err);
    if (st) {
      run_ride_course_free(&rc[*n]);
      return st;
    }
  }
  return PX_OK;
}

int cmd_ride(int argc, char **argv) {
  cli_args a;
  px_err err = {0};
  int started = cli_start(&spec, argc, argv, &a);
  if (started >= 0) return started;
  static cfg_config c;
  int rc = cli_load_config(&a, 0, &c);
  if (rc) return rc;
  run_ride_opts o;
  if ((rc = read_opts(&a, &c, &o, &err))) return cli_usage_fail(&spec, &err);
  char dir[4096];
  snprintf(dir, sizeof dir, "%s%s", a.out ? a.out : "out/ride/", a.out ? "" : c.name);
  const char *in[2];
  int nin = cli_config_inputs(&a, 0, &c, in);
  if (cli_check_out(&spec, dir, 1, in, nin)) return PX_EINPUT;
  static cfg_config cc[RIDE_MAX_COURSES];
  static run_ride_course courses[RIDE_MAX_COURSES];
  size_t ncc = 0, n = 0;
  if ((rc = load_courses(&a, &c, cc, &ncc, &err))) return cli_fail(&err);
  if ((rc = guard_all(&a, cc, ncc, &o, &err))) return cli_fail(&err);
  double t0 = px_now();
  px_outdir od;
  int od_open = 0;
  rc = search_all(cc, ncc, &o, courses, &n, &err);
  if (!rc && !(rc = px_outdir_begin(&od, dir, &err))) {
    od_open = 1;
    rc = run_write_ride(courses, n, &o, &c, od.tmp, a.values[O_DET] != NULL, &err);
    if (!rc && !(rc = px_outdir_commit(&od, &err))) od_open = 0;
  }
  for (size_t i = 0; i < n && !rc; i++)
    for (int k = 0; k < (int)courses[i].nmodel; k++) {
      char why[512];
      run_ride_explain(&courses[i], k, &o, why, sizeof why);
      px_eprintf("pitchx: ride %s: %s: %s%s\n", courses[i].profile, courses[i].name[k], why,
                 courses[i].monotonic[k] ? "" : "; absorbed power is NOT monotonic in speed");
    }
  if (!rc)
    px_eprintf("pitchx: ride: %zu course(s), reports in %s/ (%.1f s)\n", n, dir, px_now() - t0);
  if (od_open) px_outdir_abort(&od);
  for (size_t i = 0; i < n; i++)
    run_ride_course_free(&courses[i]);
  return rc ? cli_fail(&err) : PX_OK;
}
