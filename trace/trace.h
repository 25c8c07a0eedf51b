/* pitchx trace: the rows every engine emits and the columns they hold (docs/reports.md,
 * "Trace columns").
 *
 * A trace is columns of doubles, one row per output sample. The columns are the vehicle's: the
 * hull's motion once, then each station's (its wheel, tyre and suspension element).
 * trace_column_count and trace_column_name give them for any vehicle; for the paper's
 * one-station vehicle they are exactly trace_columns, the 13 names analytic.csv and ode.csv
 * have always had. The fixed-width trace below holds that vehicle's 13 columns (TR_NCOL): the
 * only one a config can describe today (cfg_check_vehicle_shape).
 *
 * Between core/ (which holds no model code) and the engines: it reads config.h's vehicle for
 * the column names, nothing else. */
#ifndef PITCHX_TRACE_H
#define PITCHX_TRACE_H

#include "config.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- the columns of a vehicle */

/* Columns per station: terrain_m, phi_rad, phi_dot_rad_s, phi_ddot_rad_s2, x1_m, z1_m,
 * tire_force_N and the suspension element's column (torsion_torque_Nm for the torsion bar);
 * of the hull: t_s, theta_rad, theta_dot_rad_s, theta_ddot_rad_s2, az_m_s2. */
#define TRACE_STATION_COLS 8
#define TRACE_HULL_COLS 5
/* With a crane payload ([payload]), after all others: psi_rad, psi_dot_rad_s, psi_ddot_rad_s2
 * (the cable's absolute angle from the downward vertical and its rates). */
#define TRACE_PAYLOAD_COLS 3
#define TRACE_NAME_MAX 64 /* bytes a column name takes, its NUL included */

/* The number of columns of v's trace, TRACE_HULL_COLS + TRACE_STATION_COLS nstation (13 for
 * the paper's vehicle), + TRACE_PAYLOAD_COLS with a crane payload; 0 when nstation is outside
 * [1, CFG_STATION_MAX]. */
int trace_column_count(const cfg_vehicle *v);

/* The name of column j of v's trace into buf (n bytes): PX_OK, or PX_EINPUT for j outside
 * [0, trace_column_count(v)) or an element kind without a column name (buf ""). The rule: the
 * columns in today's order (t, terrain, theta, phi, their rates and accelerations, x1, z1, the
 * tyre force, the element, az), each station's column repeated for stations 1..n in place;
 * with one station the names are today's, with several each station's name starts with
 * "sK_" (K = 1..n): s1_phi_rad, s2_phi_rad. A prefix, because the unit ends every name: a
 * suffix would make phi_rad_s2 of phi_rad. */
int trace_column_name(const cfg_vehicle *v, int j, char *buf, size_t n);

/* ---------------------------------------------------------------- the one-station trace */

/* The trace of the paper's one-station vehicle, the output schema every engine emits, in column
 * order. The CSV header is exactly the names joined by ','. */
enum trace_col {
  TR_T = 0,    /* t_s */
  TR_Y,        /* terrain_m: base excitation Y(t) at the wheel */
  TR_THETA,    /* theta_rad: sprung pitch from rebound */
  TR_PHI,      /* phi_rad: arm angle from rebound, relative to the body, continuous */
  TR_THETA_D,  /* theta_dot_rad_s */
  TR_PHI_D,    /* phi_dot_rad_s */
  TR_THETA_DD, /* theta_ddot_rad_s2 */
  TR_PHI_DD,   /* phi_ddot_rad_s2 */
  TR_X1,       /* x1_m: wheel-centre x displacement from rebound, eq. (2) */
  TR_Z1,       /* z1_m: wheel-centre z displacement from rebound, eq. (3) */
  TR_FT,       /* tire_force_N: kt (Y - z1), positive in compression (pushes the wheel up);
                  0 when unilateral and lifted off */
  TR_TQ,       /* torsion_torque_Nm: -(k phi + ct phi_dot), torque of bar+damper on the arm */
  TR_AZ,       /* az_m_s2: vertical acceleration of the [ride] point on the hull, each model's
                  own (analytic: from its pitch state; ode: from the hull body's kinematics) */
  TR_NCOL
};
extern const char *const trace_columns[TR_NCOL];

/* Rows are emitted through a sink; a nonzero return from fn stops the run with that status
 * (for example PX_ERUN when a write failed). */
typedef int (*trace_sink_fn)(void *user, const double row[TR_NCOL]);
typedef struct trace_sink {
  trace_sink_fn fn;
  void *user;
} trace_sink;

/* A trace held in memory: columns of doubles plus a count. */
typedef struct trace {
  size_t n, cap;
  double *col[TR_NCOL];
} trace;

void trace_init(trace *tr);
void trace_free(trace *tr);
int trace_append(trace *tr, const double row[TR_NCOL]); /* PX_OK or PX_ERUN (no memory) */
trace_sink trace_sink_memory(trace *tr);                /* sink that appends to tr */
/* Why the last sink of this thread that failed stopped, "" when none said: trace_append sets
 * "out of memory: the trace's 13 columns could not grow to N rows (M MB)", so that a model's
 * "the trace sink stopped the run" message names the cause. trace_sink_set_why sets it (a
 * sink of another kind), trace_sink_clear_why clears it before a run. */
const char *trace_sink_why(void);
void trace_sink_set_why(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;
void trace_sink_clear_why(void);

#ifdef __cplusplus
}
#endif
#endif
