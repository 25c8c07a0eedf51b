/* Private to mujoco/: the station's layout and the guarded engine calls. */
#ifndef PITCHX_MUJOCO_INTERNAL_H
#define PITCHX_MUJOCO_INTERNAL_H

#include "mujoco.h"

#include <mujoco/mujoco.h>

struct mujoco_station {
  cfg_vehicle v;     /* the vehicle as given (one station: cfg_check_vehicle) */
  cfg_mujoco e;      /* engine settings */
  const terrain *tr; /* borrowed */
  size_t hint;       /* terrain segment cache of the passive callback */
  size_t row_hint;   /* and of the rows */
  double xp;         /* the [ride] point along the hull, m from O */
  char *xml;         /* the MJCF text compiled */
  mjModel *m;
  mjData *d;
  int hull, arm;              /* body ids */
  int q_th, q_ph, v_th, v_ph; /* qpos and dof addresses of the two hinges */
  int s_acc;                  /* sensordata address of the ride point's framelinacc */
  double w_reb[3];            /* wheel centre in the rebound pose */
  long n;                     /* steps since t0: t = t0 + n h keeps the grid exact */
  double t0;
  double t_piece; /* the recoil pulses' piece is the one holding this time: the midpoint of
                     the step being taken, just after d->time for a forward pass alone */
  int hold_y;     /* 1: Y held at y0 (settling) */
  double y0;
  int failed;          /* an engine error left the data unusable */
  char enginemsg[512]; /* the engine's last error or warning */
  /* station.suspension = hydrogas (strut.c): the strut's anchors in the hull's and the arm's
     body frames, its length at rebound, and the moment about the pivot it put on the arm in
     the last passive call (the row's element column) */
  int strut;
  double strut_c[3], strut_r[3], strut_l0, strut_Q;
};

/* strut.c: the hydro-gas strut as a force between its two anchor points, from MuJoCo's own
 * kinematics: mujoco__strut_build records the anchors in the bodies' frames (the MJCF's rebound
 * pose, qpos = 0); mujoco__strut_passive, inside mjcb_passive, reads them back from xpos and
 * xmat, their velocities from mj_jac, and adds F u/l at the arm anchor and -F u/l at the hull
 * anchor with mj_applyFT into qfrc_passive. */
void mujoco__strut_build(mujoco_station *s);
void mujoco__strut_passive(mujoco_station *s, const mjModel *m, mjData *d);

/* Runs fn(s, arg) with MuJoCo's error and warning handlers returning here: an error jumps
 * out of fn (the station is then marked failed) and a warning is reported when fn returns;
 * either gives PX_ERUN with the time, the state and MuJoCo's message. */
int mujoco__guard(mujoco_station *s, int (*fn)(mujoco_station *, void *), void *arg, px_err *err);

/* One engine step of size h from the current state at time t (call inside mujoco__guard):
 * mj_step's stages with opt.timestep = h; d->time is t + h after it, s->n is left alone. When
 * row is not NULL it gets the trace row of the step's start state and time. */
int mujoco__step_span(mujoco_station *s, double t, double h, double row[TR_NCOL], px_err *err);

/* One step of [mujoco] step_s on the grid t0 + n step_s, n counted (call inside mujoco__guard). When row is not NULL it gets the trace row of the
 * step's start state and time, from the forward pass there (every trace column). */
int mujoco__step(mujoco_station *s, double row[TR_NCOL], px_err *err);

/* The trace row of state x at t, from the forward pass just made there. */
void mujoco__row(mujoco_station *s, double t, const double x[4], double row[TR_NCOL]);

/* mj_forward at the current state and time, with the checks of a step (inside the guard). */
int mujoco__forward(mujoco_station *s, px_err *err);

/* The warnings MuJoCo counted in d->warning since the last clear; "" when none. */
int mujoco__warned(const mujoco_station *s);

/* PX_ERUN with the time and state, "mujoco: WHAT at t = ... (theta = ...): HINT". */
int mujoco__fail(const mujoco_station *s, px_err *err, const char *what);

#endif
