/* pitchx mbd: the station as two hinged rigid bodies in ODE, the Open Dynamics Engine.
 *
 * Nothing here uses the analytic model's equations: the station is assembled from bodies,
 * joints and forces, the way a multibody user builds it, and ODE integrates it.
 *
 *   world frame: x along the body away from the hinge O, z up, y = the pitch axis's line;
 *   both hinge axes are (0, -1, 0), so a positive hinge angle is counter-clockwise in the
 *   x-z plane (x right, z up): positive theta raises the far end, positive phi lifts the wheel.
 *   gravity (0, 0, -g).
 *
 *   body 1 "hull":  mass m, centre of mass at (L/2, 0, 0), pitch inertia about its centre of
 *                   mass I - m (L/2)^2 (parallel axes), hinged to the world at O = origin.
 *   body 2 "arm":   mass m1 at the wheel centre W = P + Lt (sin alpha, 0, -cos alpha) with the
 *                   arm pivot P = (L, 0, -d), inertia arm_inertia_kgm2 about W, hinged to the
 *                   hull at P. Both built in the rebound pose, where both angles read zero.
 *   torsion bar:    dJointAddHingeTorque(arm hinge, -(k phi + ct phi')) before every step.
 *   tyre:           vertical force kt (Y - z1) at W, z1 = W_z - W_z(rebound), Y read at the
 *                   step's start time (max(0, .) when the contact is unilateral).
 *
 * ODE steps with first-order symplectic (semi-implicit) Euler: v+ = v + h M^-1 (f(x, t) +
 * J^T lambda), x+ = x + h v+. The accelerations reported at t_k are (v(t_k + h) - v(t_k)) / h,
 * which is exactly the acceleration the engine applied from the state at t_k. The ride
 * point's vertical acceleration az_m_s2 is taken the same way from the hull body's point
 * velocity: (v_z,p(t_k + h) - v_z,p(t_k)) / h with v_z,p from mbd_point_vz.
 */
#ifndef PITCHX_MBD_H
#define PITCHX_MBD_H

#include "config.h"
#include "terrain.h"
#include "trace.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The static settlement found by dynamic relaxation (mbd_settle). */
typedef struct mbd_equilibrium {
  double theta, phi;      /* settled angles from rebound, rad (phi unwrapped) */
  double Y0;              /* terrain height held while settling, m (Y at t = 0) */
  long steps;             /* engine steps spent settling */
  double settle_s;        /* simulated settling time, s */
  long resets;            /* kinetic-damping velocity resets */
  double residual_rad;    /* max |dtheta|, |dphi| over one undamped step released from rest at
                             the settled pose, rad (h^2 times the residual acceleration) */
  double residual_rad_s2; /* the same as an acceleration: max |theta''|, |phi''|, rad/s^2 */
} mbd_equilibrium;

/* The state of one rigid body in world coordinates (for energy checks and plots). */
typedef struct mbd_body {
  double mass_kg;
  double inertia_kgm2[9]; /* inertia about the centre of mass in world axes, row-major */
  double pos_m[3];        /* centre of mass */
  double vel_m_s[3];
  double omega_rad_s[3];
} mbd_body;

/* An assembled station: world, two bodies, two hinges, the forces' parameters, the time. */
typedef struct mbd_station mbd_station;

/* Validates c->vehicle (one station: cfg_check_vehicle) and c->mbd (PX_EINPUT naming the key) and assembles the station in the
 * rebound pose at t = 0. The terrain is borrowed and must outlive the station. Initializes ODE
 * (dInitODE2, reference counted) and installs ODE error, debug and message handlers that
 * return here instead of exiting or aborting. */
int mbd_create(const cfg_config *c, const terrain *tr, mbd_station **out, px_err *err);

/* Destroys the world and closes ODE (the last station restores the previous handlers). NULL
 * is accepted. */
void mbd_free(mbd_station *s);

/* Settles under gravity with Y held at Y(t) of the current time by kinetic dynamic relaxation
 * (all velocities zeroed whenever the kinetic energy passes a peak) until one whole release
 * cycle moves theta and phi by less than settle_tol_rad, then leaves the station at rest at
 * t = 0. PX_ERUN when settle_max_s of simulated time runs out or the engine fails. eq may be
 * NULL. */
int mbd_settle(mbd_station *s, mbd_equilibrium *eq, px_err *err);

/* One engine step from the current time t: forces from the state at t and Y(t), then
 * dWorldStep or dWorldQuickStep. PX_ERUN with time, state and a hint when the engine reports
 * an error or the state is not finite or runs away. */
int mbd_step(mbd_station *s, px_err *err);

/* Current time, s, and generalized state x = (theta, phi, theta', phi') read from the hinges
 * (angles unwrapped and continuous through any number of turns). */
double mbd_time(const mbd_station *s);
void mbd_coords(const mbd_station *s, double x[4]);

/* Wheel-centre displacement from rebound (x1, z1), m, read from the arm body. */
void mbd_wheel(const mbd_station *s, double *x1, double *z1);

/* Vertical velocity, m/s, of the point x_p_m (m, from the hinge O along the hull) of the hull
 * body, read from ODE (dBodyGetRelPointVel: v_com + omega x r). Nothing of the hinged-hull
 * formula is used: the point is a point of the rigid body. */
double mbd_point_vz(const mbd_station *s, double x_p_m);

/* The [ride] point of c on the hull, m from O: [ride] point_x_m, or the station L for 0. */
double mbd_point_x(const mbd_station *s, const cfg_config *c);

/* Both bodies' states: b[0] the hull, b[1] the arm with the wheel. */
void mbd_bodies(const mbd_station *s, mbd_body b[2]);

/* Places the bodies rigidly at x = (theta, phi, theta', phi') (hull rotated by theta about O,
 * arm by theta + phi about the moved pivot) and sets the time. PX_EINPUT when not finite. */
int mbd_set_state(mbd_station *s, double t, const double x[4], px_err *err);

/* The crane payload (issue 22), when the vehicle has one (mbd_create builds it as a third body
 * hinged to the hull at the boom tip): 1 and its absolute angle psi, rad, its rate, rad/s, and
 * its body's state (each may be NULL); 0 without a payload. */
int mbd_payload(const mbd_station *s, double *psi, double *psid, mbd_body *b);

/* Places the payload body at the cable angle psi (rad, absolute) turning at psid (rad/s), hung
 * from the boom tip where the hull is now (after mbd_set_state). PX_EINPUT without a payload
 * or for a value not finite. */
int mbd_set_payload(mbd_station *s, double psi, double psid, px_err *err);

/* The checks mbd_run and mbd_simulate make of c's output grid before any work: PX_EINPUT when
 * step_s does not divide 1 / output_hz or the run's length is not positive. */
int mbd_check_run(const cfg_config *c, px_err *err);

/* Runs c->run.duration_s from the station's current state and time 0 (after mbd_settle, or
 * a pose placed with mbd_set_state), emitting the rows of mbd_simulate. c must be the config
 * the station was created with. st->steps gets the engine steps of the run (the last row's
 * extra step included); the other fields of st are left as they are. */
int mbd_run(mbd_station *s, const cfg_config *c, trace_sink sink, run_stats *st, px_err *err);

/* Builds, settles and runs c->run.duration_s, emitting rows on t_k = k / output_hz (row 0 is
 * the settled state at t = 0) with the trace_columns. step_s must divide 1 / output_hz
 * (PX_EINPUT otherwise). st (steps after settling, wall_s, settle_s as simulated settle time,
 * tire summary of the bilateral kt (Y - z1)) and eq_out may be NULL. */
int mbd_simulate(const cfg_config *c, const terrain *tr, trace_sink sink, run_stats *st,
                 mbd_equilibrium *eq_out, px_err *err);

#ifdef __cplusplus
}
#endif
#endif
