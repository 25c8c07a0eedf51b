/* The trace type both models emit, lift-off bookkeeping and the run statistics. */
#include "core.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const trace_columns[TR_NCOL] = {
    "t_s",           "terrain_m",         "theta_rad",       "phi_rad", "theta_dot_rad_s",
    "phi_dot_rad_s", "theta_ddot_rad_s2", "phi_ddot_rad_s2", "x1_m",    "z1_m",
    "tire_force_N",  "torsion_torque_Nm", "az_m_s2"};

/* ---------------------------------------------------------------- trace */

void trace_init(trace *tr) {
  memset(tr, 0, sizeof *tr);
  trace_sink_clear_why(); /* a new trace: no earlier failure's cause */
}

void trace_free(trace *tr) {
  for (int j = 0; j < TR_NCOL; j++)
    free(tr->col[j]);
  memset(tr, 0, sizeof *tr);
}

static _Thread_local char sink_why[256];

const char *trace_sink_why(void) {
  return sink_why;
}

void trace_sink_set_why(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(sink_why, sizeof sink_why, fmt, ap);
  va_end(ap);
}

void trace_sink_clear_why(void) {
  sink_why[0] = '\0';
}

int trace_append(trace *tr, const double row[TR_NCOL]) {
  if (tr->n == tr->cap) {
    size_t cap = tr->cap ? 2 * tr->cap : 1024;
    for (int j = 0; j < TR_NCOL; j++) {
      double *p = realloc(tr->col[j], cap * sizeof *p);
      if (!p) {
        trace_sink_set_why("out of memory: the trace's %d columns could not grow from %zu to %zu "
                           "rows (%.0f MB in all)",
                           TR_NCOL, tr->cap, cap, (double)cap * TR_NCOL * sizeof *p / 1e6);
        return PX_ERUN;
      }
      tr->col[j] = p;
    }
    tr->cap = cap;
  }
  for (int j = 0; j < TR_NCOL; j++)
    tr->col[j][tr->n] = row[j];
  tr->n++;
  return PX_OK;
}

static int memory_sink(void *user, const double row[TR_NCOL]) {
  return trace_append(user, row);
}

trace_sink trace_sink_memory(trace *tr) {
  trace_sink s = {memory_sink, tr};
  return s;
}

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
