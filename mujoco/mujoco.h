/* pitchx mujoco: the station in MuJoCo 2.2, in generalized coordinates.
 *
 * The station is an MJCF text generated in memory from the config (mujoco_xml) and compiled
 * by MuJoCo's own loader from a virtual file system (no file on disk): two bodies in a
 * kinematic tree, each with one hinge joint, so the generalized coordinates are MuJoCo's qpos
 * = (theta, phi) themselves. Nothing of the analytic model's equations is used: MuJoCo builds
 * the mass matrix, the bias forces and the point accelerations from the bodies.
 *
 *   world frame: x along the body away from the hinge O, z up; both hinge axes (0, -1, 0), so a
 *   positive hinge angle is counter-clockwise in the x-z plane (as in mbd/ and docs/model.md):
 *   positive theta raises the far end, positive phi lifts the wheel. gravity (0, 0, -g).
 *
 *   body "hull": joint "theta" (hinge at O = origin), mass m at (L/2, 0, 0), pitch inertia about
 *                its centre of mass I - m (L/2)^2; a site "ride" at ([ride] point, 0, 0) with a
 *                framelinacc sensor (the ride point's acceleration, from MuJoCo's own
 *                recursive Newton-Euler pass).
 *   body "arm":  child of the hull at the pivot P = (L, 0, -d), joint "phi" (hinge at P), mass m1
 *                at the wheel centre W = P + Lt (sin alpha, 0, -cos alpha), rotary inertia
 *                [mujoco] arm_inertia_kgm2 (default 1e-15 kg m^2, MuJoCo's floor: the paper's
 *                point mass as nearly as the compiler permits).
 *   forces in mjcb_passive, from the state MuJoCo is evaluating and at d->time (so RK4's stages
 *   see t, t + h/2, t + h/2, t + h):
 *     torsion bar  vehicle_torsion_torque(k, ct, phi, phi') added to qfrc_passive[phi]
 *     tyre         vehicle_tire_force(kt, law, Y(t) - z1) e_z at W, by mj_applyFT on the arm;
 *                  z1 = W_z - W_z(rebound) read from MuJoCo's body positions.
 *
 * Each output row's accelerations are MuJoCo's qacc from mj_forward at the row's state and
 * time: the continuous-time acceleration at t_k, as the analytic model reports it.
 */
#ifndef PITCHX_MUJOCO_H
#define PITCHX_MUJOCO_H

#include "config.h"
#include "terrain.h"
#include "trace.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The static settlement (mujoco_settle): a kinetic dynamic relaxation in MuJoCo from rebound,
 * then Newton on qacc(q, q' = 0) = 0 with a central-difference Jacobian of MuJoCo's qacc. */
typedef struct mujoco_equilibrium {
  double theta, phi;      /* settled angles from rebound, rad */
  double Y0;              /* terrain height held while settling, m (Y at t = 0) */
  long relax_steps;       /* engine steps of the relaxation */
  double settle_s;        /* simulated relaxation time, s */
  long resets;            /* kinetic-damping velocity resets */
  int newton_its;         /* Newton iterations after the relaxation */
  double newton_move_rad; /* how far Newton moved the relaxed state, rad (max of both) */
  double residual_Nm;     /* max |M qacc| at the result: the generalized force left, N m */
  double residual_rad_s2; /* max |qacc| at the result, rad/s^2 */
  double omega2_lo_s2;    /* eigenvalues of -d qacc / d q at the result, 1/s^2: both > 0 at */
  double omega2_hi_s2;    /* a stable equilibrium (the squared undamped frequencies) */
} mujoco_equilibrium;

typedef struct mujoco_station mujoco_station;

/* The MuJoCo library's version, "2.2.2" (mj_versionString). */
const char *mujoco_engine_version(void);

/* Checks c->vehicle (one station: cfg_check_vehicle), c->mujoco and the output grid (PX_EINPUT naming the key), generates the
 * MJCF text and compiles it, in the rebound pose at t = 0. The terrain is borrowed. Installs
 * MuJoCo's error and warning handlers (mju_user_error, mju_user_warning) and mjcb_passive
 * while any station lives (one process-wide pointer each: create and free stations from one
 * thread; pitchx runs each engine in its own child). */
int mujoco_create(const cfg_config *c, const terrain *tr, mujoco_station **out, px_err *err);

/* Frees the station; the last one restores the previous handlers. NULL is accepted. */
void mujoco_free(mujoco_station *s);

/* The MJCF text the station was compiled from (owned by the station). */
const char *mujoco_xml(const mujoco_station *s);

/* The checks mujoco_run makes of c's output grid: PX_EINPUT when [mujoco] step_s does not
 * divide 1 / output_hz or the run's length is not positive. */
int mujoco_check_run(const cfg_config *c, px_err *err);

/* The relaxation's bound: simulated time, s (MUJOCO_SETTLE_MAX_S / [mujoco] step_s steps). */
#define MUJOCO_SETTLE_MAX_S 60.0

/* Settles with Y held at Y(0), then leaves the station at rest at t = 0. PX_ERUN when the
 * relaxation does not come to rest in MUJOCO_SETTLE_MAX_S simulated, Newton does not converge, the result is
 * not a stable equilibrium, or the engine fails. eq may be NULL. */
int mujoco_settle(mujoco_station *s, mujoco_equilibrium *eq, px_err *err);

/* One engine step from the current time (mj_step's stages: mj_checkPos, mj_checkVel,
 * mj_forward, mj_checkAcc, then the integrator). PX_ERUN naming the time and state when MuJoCo
 * warns, calls its error handler, or the state or qacc is not finite or runs away. */
int mujoco_step(mujoco_station *s, px_err *err);

/* Current time, s, and x = (theta, phi, theta', phi') (MuJoCo's qpos, qvel). */
double mujoco_time(const mujoco_station *s);
void mujoco_coords(const mujoco_station *s, double x[4]);

/* Wheel-centre displacement from rebound (x1, z1), m, from MuJoCo's body positions (valid
 * after a step or mujoco_set_state). */
void mujoco_wheel(const mujoco_station *s, double *x1, double *z1);

/* The state of the two bodies for energy checks: mass, world positions of the centres of mass
 * (m), their velocities (m/s) and the pitch rates about -y (rad/s); b[0] hull, b[1] arm. */
typedef struct mujoco_body {
  double mass_kg;
  double inertia_yy_kgm2; /* about the centre of mass, in the pitch plane */
  double pos_m[3], vel_m_s[3];
  double omega_rad_s; /* counter-clockwise in x-z, rad/s */
} mujoco_body;
void mujoco_bodies(const mujoco_station *s, mujoco_body b[2]);

/* Places the station at x = (theta, phi, theta', phi') at time t (mj_forward). PX_EINPUT when
 * not finite. */
int mujoco_set_state(mujoco_station *s, double t, const double x[4], px_err *err);

/* Runs c->run.duration_s from the current state and time 0 (after mujoco_settle or
 * mujoco_set_state), emitting one row per output time k / output_hz with every trace column.
 * c must be the station's config. With [mujoco] kinks = split an engine step never straddles a
 * terrain kink: a step of step_s that would is taken in pieces ending at each kink. st->steps
 * gets the engine steps (every piece counted), st->restarts the kinks a step was split at (-1
 * with kinks = straddle); other fields untouched. */
int mujoco_run(mujoco_station *s, const cfg_config *c, trace_sink sink, run_stats *st, px_err *err);

/* Engine steps done with a bare mj_step (no tyre, no torsion bar: mjcb_passive off) from the
 * current state, n times, for the bench's floor; PX_ERUN on an engine error. */
int mujoco_bare_steps(mujoco_station *s, long n, px_err *err);

#ifdef __cplusplus
}
#endif
#endif
