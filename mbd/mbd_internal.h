/* Private to mbd/: the station's layout and the guarded engine calls. */
#ifndef PITCHX_MBD_INTERNAL_H
#define PITCHX_MBD_INTERNAL_H

#include "mbd.h"

#include <ode/ode.h>
#include <setjmp.h>

#define MBD_NBODY_MAX 3 /* hull, arm and, with a crane payload, the payload */

struct mbd_station {
  cfg_vehicle v;     /* the vehicle as given (one station: cfg_check_vehicle) */
  cfg_mbd e;         /* engine settings */
  const terrain *tr; /* borrowed */
  size_t hint;       /* terrain segment cache */
  dWorldID world;
  dBodyID hull, arm;
  dJointID hinge_o, hinge_p; /* hull to world at O; arm to hull at P */
  double w_reb[3];           /* wheel centre in the rebound pose */
  long n;                    /* steps since t0; t = t0 + n h keeps the grid exact */
  double t0;
  int var_time; /* 1: an adaptive run, the time is t (not t0 + n step_s) */
  double t;
  /* 1 (an adaptive run): the damper sees the hinge rate at the step's start time, the engine's
     rate plus half the previous step's acceleration (docs/mbd.md, "the damper's rate") */
  int centred;
  double last_a[2], last_h;         /* the previous step's theta'', phi'' and size */
  double last_ab[MBD_NBODY_MAX][6]; /* and each body's linear and angular accelerations */
  double theta, phi;                /* unwrapped hinge angles */
  double raw_theta, raw_phi;        /* last wrapped readings */
  int hold_y;                       /* 1: Y held at Y0 (settling) */
  double y0;
  /* the crane payload (issue 22), when the vehicle has one: a third body, a point mass on a
     rigid cable, hinged to the hull at the boom tip B (mbd/station.c, payload_assemble) */
  int nbody;           /* bodies: 2, or 3 with the payload */
  dBodyID load;        /* the payload's body, 0 without */
  dJointID hinge_b;    /* payload to hull at B; its angle is psi - theta */
  double psi, raw_psi; /* the cable's absolute angle from the downward vertical, unwrapped */
  int failed;          /* an engine error left the world unusable */
  int stepping;        /* 1 inside dWorldStep/dWorldQuickStep */
  int torn;            /* an engine error jumped out of a step: the world cannot be destroyed */
  char odemsg[512];    /* last ODE message */
  /* station.suspension = hydrogas (strut.c): the strut's anchors in the hull's and the arm's
     body frames, its length at rebound, and the moment about the pivot it put on the arm in the
     last step, from the state at the step's start (the row's element column) */
  int strut;
  double strut_c[3], strut_r[3], strut_l0, strut_Q;
};

/* strut.c: the hydro-gas strut as a force between its two anchor points, from the bodies' own
 * positions and velocities. mbd__strut_build records the anchors (the bodies at rebound);
 * mbd__strut_apply adds F u/l at the arm anchor and -F u/l at the hull anchor
 * (dBodyAddForceAtPos), the rates centred like the torsion damper's in a centred run. */
void mbd__strut_build(mbd_station *s);
void mbd__strut_apply(mbd_station *s);

/* Runs fn(s, arg) with ODE's error and debug handlers returning here: when ODE reports an
 * error, fn is abandoned, s->failed is set and PX_ERUN is returned with ODE's message. */
int mbd__guard(mbd_station *s, int (*fn)(mbd_station *, void *), void *arg, px_err *err);

/* One step of step_s from t0 + n step_s without the guard (call inside mbd__guard). */
int mbd__step(mbd_station *s, px_err *err);

/* One step of h from the time t (forces and Y at t), without the guard; n counts it, and the
 * time becomes t + h when var_time is set. */
int mbd__step_h(mbd_station *s, double t, double h, px_err *err);

/* The engine state that a step reads and writes, saved and restored exactly: both bodies'
 * positions, quaternions, linear and angular velocities (dWorldStep keeps no joint state, and
 * the force accumulators are empty between steps), the unwrapped angles, the time and the
 * terrain cache. */
typedef struct mbd_snap {
  double p[MBD_NBODY_MAX][3], q[MBD_NBODY_MAX][4], v[MBD_NBODY_MAX][3], w[MBD_NBODY_MAX][3];
  double theta, phi, raw_theta, raw_phi, t, psi, raw_psi;
  size_t hint;
  double last_a[2], last_h, last_ab[MBD_NBODY_MAX][6];
} mbd_snap;
void mbd__restagger(mbd_station *s, double h, double vb[MBD_NBODY_MAX][6]);
void mbd__save(const mbd_station *s, mbd_snap *o);
void mbd__restore(mbd_station *s, const mbd_snap *o);

/* The adaptive run of mbd_run (adaptive.c): rows on the output grid, nrows of them. */
int mbd__run_adaptive(mbd_station *s, const cfg_config *c, trace_sink sink, run_stats *st,
                      long nrows, px_err *err);

/* Reads the hinge angles and unwraps them against the previous readings. */
void mbd__update_angles(mbd_station *s);

/* The station's bodies in order (hull, arm, payload when present) into b; returns nbody. */
int mbd__body_ids(const mbd_station *s, dBodyID b[MBD_NBODY_MAX]);

/* Kinetic energy of every body, J. */
double mbd__kinetic(const mbd_station *s);

void mbd__zero_velocities(mbd_station *s);

#endif
