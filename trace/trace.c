/* The trace every engine emits: the column names of a vehicle, and the one-station trace held
 * in memory. */
#include "trace.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const trace_columns[TR_NCOL] = {
    "t_s",           "terrain_m",         "theta_rad",       "phi_rad", "theta_dot_rad_s",
    "phi_dot_rad_s", "theta_ddot_rad_s2", "phi_ddot_rad_s2", "x1_m",    "z1_m",
    "tire_force_N",  "torsion_torque_Nm", "az_m_s2"};

/* ---------------------------------------------------------------- the columns of a vehicle */

/* today's order: 1 a station's column, 0 the hull's; the station's names without a prefix */
static const struct {
  const char *name; /* NULL: the station's suspension element, named by its kind */
  int station;
} order[TR_NCOL] = {{"t_s", 0},
                    {"terrain_m", 1},
                    {"theta_rad", 0},
                    {"phi_rad", 1},
                    {"theta_dot_rad_s", 0},
                    {"phi_dot_rad_s", 1},
                    {"theta_ddot_rad_s2", 0},
                    {"phi_ddot_rad_s2", 1},
                    {"x1_m", 1},
                    {"z1_m", 1},
                    {"tire_force_N", 1},
                    {NULL, 1},
                    {"az_m_s2", 0}};

/* the column of a suspension element's kind: what it applies between hull and arm */
static const char *element_column(cfg_element e) {
  switch (e) {
  case CFG_ELEMENT_TORSION_BAR:
    return "torsion_torque_Nm";
  case CFG_ELEMENT_HYDROGAS: /* the strut's moment on the arm about its pivot, F dl/dphi */
    return "strut_torque_Nm";
  }
  return NULL;
}

/* the crane payload's columns, after every other (issue 22): its cable's absolute angle */
static const char *const payload_columns[TRACE_PAYLOAD_COLS] = {"psi_rad", "psi_dot_rad_s",
                                                                "psi_ddot_rad_s2"};

int trace_column_count(const cfg_vehicle *v) {
  if (!v || v->nstation < 1 || v->nstation > CFG_STATION_MAX) return 0;
  return TRACE_HULL_COLS + TRACE_STATION_COLS * v->nstation +
         (cfg_vehicle_payload(v) ? TRACE_PAYLOAD_COLS : 0);
}

int trace_column_name(const cfg_vehicle *v, int j, char *buf, size_t n) {
  if (buf && n) buf[0] = '\0';
  int ncol = trace_column_count(v);
  if (!buf || n == 0 || j < 0 || j >= ncol) return PX_EINPUT;
  int ns = v->nstation, k = 0;
  int base = TRACE_HULL_COLS + TRACE_STATION_COLS * ns; /* the payload's columns follow */
  if (j >= base) {
    int w = snprintf(buf, n, "%s", payload_columns[j - base]);
    if (w < 0 || (size_t)w >= n) buf[0] = '\0';
    return w < 0 || (size_t)w >= n ? PX_EINPUT : PX_OK;
  }
  for (int i = 0; i < TR_NCOL; i++) {
    int span = order[i].station ? ns : 1; /* columns this entry takes */
    if (j >= k + span) {
      k += span;
      continue;
    }
    int st = j - k; /* the station, 0-based, of a station's column */
    const char *name = order[i].name ? order[i].name : element_column(v->station[st].element);
    if (!name) return PX_EINPUT;
    int w = order[i].station && ns > 1 ? snprintf(buf, n, "s%d_%s", st + 1, name)
                                       : snprintf(buf, n, "%s", name);
    if (w < 0 || (size_t)w >= n) {
      buf[0] = '\0';
      return PX_EINPUT;
    }
    return PX_OK;
  }
  return PX_EINPUT; /* not reached: j < ncol */
}

/* ---------------------------------------------------------------- the one-station trace */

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
