/* pitchx analytic: the paper's nonlinear two-degree-of-freedom station model.
 *
 * Generalized coordinates q = (theta, phi): sprung pitch about the hinge O and arm rotation
 * relative to the body, both from the rebound configuration. beta = alpha + phi + theta.
 *
 *   x1 = Lt sin(beta) - Lt sin(alpha) + d sin(theta) - L (1 - cos(theta))        eq. (2)
 *   z1 = Lt cos(alpha) - Lt cos(beta) + d (1 - cos(theta)) + L sin(theta)        eq. (3)
 *
 *   I th'' + m1 z1'' A + m1 x1'' B + kt (z1 - Y) A + m1 g A + m g (L/2) cos th = 0  eq. (1)
 *   m1 z1'' Lt sin b + m1 x1'' Lt cos b + kt (z1 - Y) Lt sin b + m1 g Lt sin b
 *       + k phi + ct phi' = 0                                                     eq. (4)
 *
 * with A = Lt sin(beta) + L cos(theta) + d sin(theta) = dz1/dtheta and
 * B = -L sin(theta) + d cos(theta) + Lt cos(beta) = dx1/dtheta. Writing x1'' and z1'' through
 * the Jacobian gives M(q) q'' = f(q, q', Y) with M = diag(I, 0) + m1 J^T J (symmetric positive
 * definite). The tyre force F = kt (Y - z1) is bilateral as in the paper, or max(0, F).
 *
 * This module never includes mbd/: the two models share only config.h and terrain.h.
 */
#ifndef PITCHX_ANALYTIC_H
#define PITCHX_ANALYTIC_H

#include "config.h"
#include "terrain.h"
#include "trace.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- the model (model.c) */

/* Every function here takes the vehicle (cfg_config.vehicle) and reads its hull, its gravity and
 * station[0]: the paper's equations are one station's. The ones that can fail
 * (analytic_equilibrium_solve, analytic_modes_compute, analytic_simulate) refuse a vehicle of
 * another shape (cfg_check_vehicle_shape: nstation != 1, a load); the others are called on a
 * vehicle those accepted. */

/* Wheel-centre displacement from rebound, eq. (2) and (3). */
void analytic_wheel(const cfg_vehicle *v, const double q[2], double *x1, double *z1);

/* Tyre force, N, positive in compression: kt (Y - z1), or max(0, kt (Y - z1)) when the
 * contact is unilateral. */
double analytic_tire_force(const cfg_vehicle *v, double z1, double Y);

/* Mass matrix M(q), row-major 2x2, from the inertia terms of eq. (1) and (4). */
void analytic_mass_matrix(const cfg_vehicle *v, const double q[2], double M[4]);

/* Right-hand side f(q, q', Y) of M q'' = f: every term of eq. (1) and (4) that is not
 * multiplied by an acceleration, moved to the right. */
void analytic_forces(const cfg_vehicle *v, const double q[2], const double qd[2], double Y,
                     double f[2]);

/* q'' from eq. (1) and (4): solves the 2x2 system. */
void analytic_accel(const cfg_vehicle *v, const double q[2], const double qd[2], double Y,
                    double qdd[2]);

/* Energies of docs/model.md: T = I th'^2/2 + m1 |W'|^2/2,
 * V = m g (L/2) sin th + m1 g z1 + k phi^2/2 + kt (z1 - Y)^2/2 (the tyre term only while in
 * compression when unilateral). Returns T + V; T and V may be NULL. */
double analytic_energy(const cfg_vehicle *v, const double q[2], const double qd[2], double Y,
                       double *T, double *V);

/* Power balance of the same: d(T+V)/dt = -ct phi'^2 + F (Y') where F = kt (Y - z1) is the tyre
 * force actually acting. Returns the right-hand side. */
double analytic_power(const cfg_vehicle *v, const double q[2], const double qd[2], double Y,
                      double Ydot);

/* The recoil pulse's generalized force on theta, N m (docs/model.md, "Weapon recoil"): the
 * moment about O of F = -F_R (cos(eps + theta), sin(eps + theta)) acting at the trunnion T,
 *   Q_theta = T_x F_z - T_z F_x,   T = R(theta) (x_m, z_m) in world coordinates,
 * for the load l (kind CFG_LOAD_RECOIL_PULSE) at hull angle theta and brake force F_R, N.
 * The forces and accelerations above leave the loads out (they have no time): the
 * integrators and analytic_row add this term. */
double analytic_recoil_moment(const cfg_ext_load *l, double theta, double F_R);

/* The sum of analytic_recoil_moment over the vehicle's recoil loads at time t, each pulse's
 * piece chosen at t_piece (vehicle_recoil_force_in: the midpoint of the integrator's step, so
 * that a step ending on a corner sees the piece it lies in). 0 without loads. */
double analytic_recoil_q(const cfg_vehicle *v, double t, double t_piece, double theta);

/* The suspension element's moment on the arm about its pivot, N m (the trace's element column,
 * TR_TQ): the torsion bar's -(k phi + ct phi'), or the hydro-gas strut's generalized force
 * F dl/dphi (F = F_gas + F_d, docs/model.md). With the strut, analytic_energy's k phi^2/2 is the
 * gas potential and analytic_power's -ct phi'^2 the damper's F_d l'. */
double analytic_element_moment(const cfg_station *s, double phi, double phid);

/* The hydro-gas strut of station s (element CFG_ELEMENT_HYDROGAS) at phi, phid: its length l
 * and l0 at phi = 0, m; dl/dphi, m/rad; compression x = l0 - l, m; force F = F_gas + F_d
 * (pushing the anchors apart), N; generalized force on phi Q = F dl/dphi, N m; and at rest its
 * stiffness on phi -dQ/dphi and damping c_lin (dl/dphi)^2 (N m/rad, N m s/rad). */
typedef struct analytic_strut_state {
  double l, l0, dl, x, F, Q, k_arm, c_arm;
} analytic_strut_state;
void analytic_strut(const cfg_station *s, double phi, double phid, analytic_strut_state *o);

/* One output row (trace_columns) from time, terrain and state x = (theta, phi, th', phi'),
 * with the recoil loads' force at t (its right limit at a corner). */
void analytic_row(const cfg_vehicle *v, double t, double Y, const double x[4], double row[TR_NCOL]);

/* ---------------------------------------------------------------- the fused right-hand side */

/* The station's constants, precomputed for analytic_fused_accel, the form the integrators
 * evaluate: the same eq. (1) and (4) as analytic_accel with the kinematics computed once (two
 * sin/cos pairs per call instead of about a dozen trigonometric calls). For a caller that drives
 * the model with an integrator of its own. SI units throughout, as cfg_vehicle. */
typedef struct analytic_fused {
  double I, m1, kt, k, ct, L, Lt, alpha, d; /* the hull's I and station[0]'s, same units */
  double m1g;                               /* m1 g, N */
  double mgL2;                              /* m g L/2, N m */
  double z1c;                               /* Lt cos(alpha) + d, m: the constant part of z1 */
  int unilateral;                           /* 1: F = max(0, kt (Y - z1)) */
  int strut;                                /* 1: station.suspension = hydrogas, not k, ct */
  cfg_hydrogas hg;                          /* the strut, when strut */
  double l0;                                /* its length at phi = 0, m */
} analytic_fused;

/* Fills p from the vehicle's hull and station[0] (alpha in radians, as cfg_station holds it). */
void analytic_fused_init(analytic_fused *p, const cfg_vehicle *v);

/* z1 of eq. (3), m, at q = x[0..1] = (theta, phi), rad. */
double analytic_fused_z1(const analytic_fused *p, const double x[2]);

/* q'' = M(q)^-1 f(q, q', Y) of eq. (1) and (4), rad/s^2, at x = (theta, phi, theta', phi')
 * (rad, rad/s) and terrain height Y_m, m: what analytic_accel computes, to rounding. */
void analytic_fused_accel(const analytic_fused *p, const double x[4], double Y_m,
                          double qdd_rad_s2[2]);

/* ---------------------------------------------------------------- static settlement */

typedef struct analytic_equilibrium {
  double theta, phi;   /* rad, from rebound */
  double Y0;           /* terrain height it was solved for, m */
  double residual_Nm;  /* max |generalized force| at the solution, N m */
  double residual_rel; /* residual_Nm over the gravity moment m g L/2 + m1 g L */
  int iterations;      /* Newton iterations used */
  int stable;          /* 1 when every eigenvalue of the linearized state matrix has a
                          negative real part (or zero damping with real frequencies) */
  int implausible;     /* 1 when the arm sits past a plausible travel (|phi| > 60 deg or
                          the arm above the horizontal) */
  char note[512];      /* plain warning when implausible, with the likely unit slip */
  /* added by equilibrium.c: how the branch was chosen */
  double newton_theta, newton_phi; /* where plain KINSOL from rebound converged, rad (NaN when
                                      it did not converge) */
  int newton_stable;  /* 1 when that Newton-from-rebound state was stable and is the one
                        returned; 0 when the damped release decided the branch */
  double settle_s;    /* simulated time of the damped release from rebound, s */
  long release_steps; /* steps the release took (RK4 or BDF) (bounded by the slow motion, not by the
                         tyre stiffness; docs/analytic-equilibrium.md) */
} analytic_equilibrium;

/* Equilibrium under gravity with Y held at Y0, from the rebound configuration, by KINSOL
 * (Newton with line search) with a check that it is the stable one the station comes to rest
 * in. PX_ERUN when no stable equilibrium is found. */
int analytic_equilibrium_solve(const cfg_vehicle *v, double Y0, analytic_equilibrium *eq,
                               px_err *err);

/* ---------------------------------------------------------------- linearized modes */

typedef struct analytic_mode {
  int oscillatory; /* 1: a complex pair; 0: a real (overdamped) eigenvalue */
  double re, im;   /* the eigenvalue, 1/s (im >= 0 for a pair) */
  double fn_hz;    /* |lambda| / 2 pi */
  double zeta;     /* -re / |lambda| */
  double fd_hz;    /* im / 2 pi (0 for a real eigenvalue) */
  double tau_s;    /* -1 / re for a real eigenvalue, 0 for a pair */
  double shape[2]; /* |theta|, |phi| parts of the eigenvector, normalized to max 1 */
} analytic_mode;

typedef struct analytic_modes {
  int n;                 /* modes listed (pairs count once), <= 4 */
  analytic_mode mode[4]; /* sorted by fn_hz */
  double A[16];          /* 4x4 state matrix, row-major, x = (theta, phi, th', phi') */
  double eig_re[4], eig_im[4];
  int stable;
} analytic_modes;

/* Eigenvalues of the state matrix linearized about eq (LAPACKE dgeev). */
int analytic_modes_compute(const cfg_vehicle *v, const analytic_equilibrium *eq, analytic_modes *md,
                           px_err *err);

/* ---------------------------------------------------------------- n degrees of freedom (payload.c) */

/* The station with the loads that add degrees of freedom: q = (theta, phi) for the paper's
 * station, q = (theta, phi, psi) with a crane payload ([payload]; psi, rad, the cable's
 * absolute angle from the downward vertical). The same equations as above plus the payload's
 * (docs/model.md, "The crane payload"); arrays of analytic_ndof(v) entries, matrices n x n
 * row-major. The integrators and the equilibrium above stay the paper's two degrees of
 * freedom; these are the payload's model, statics and modes. */
#define ANALYTIC_NDOF_MAX 3

/* 2, or 3 with a crane payload. */
int analytic_ndof(const cfg_vehicle *v);

/* M(q), n x n: the station's 2x2 of analytic_mass_matrix plus the payload's terms. */
void analytic_mass_matrix_n(const cfg_vehicle *v, const double q[], double M[]);

/* f(q, q', Y), n entries: analytic_forces plus the payload's inertia, weight and sheave terms. */
void analytic_forces_n(const cfg_vehicle *v, const double q[], const double qd[], double Y,
                       double f[]);

/* q'' = M^-1 f by LAPACK dgesv: 0, or LAPACK's info (> 0: M singular). */
int analytic_accel_n(const cfg_vehicle *v, const double q[], const double qd[], double Y,
                     double qdd[]);

/* T + V of analytic_energy plus the payload's mp |v_p|^2 / 2 and mp g z_p (T, V may be NULL). */
double analytic_energy_n(const cfg_vehicle *v, const double q[], const double qd[], double Y,
                         double *T, double *V);

/* d(T+V)/dt: analytic_power minus the sheave's c_psi (psi' - theta')^2. */
double analytic_power_n(const cfg_vehicle *v, const double q[], const double qd[], double Y,
                        double Ydot);

/* The static point f(q, 0, Y0) = 0 by Newton from rebound (q = 0, the cable hanging), checked
 * stable (the stiffness -df/dq positive definite). PX_OK, PX_EINPUT (a vehicle of another
 * shape), PX_ERUN (no convergence, or not stable). *iterations may be NULL. */
int analytic_statics_n(const cfg_vehicle *v, double Y0, double q[], int *iterations, px_err *err);

/* The modes of the n-DOF station linearized at the static point q: eigenvalues of the 2n x 2n
 * state matrix [0 I; -M^-1 K  -M^-1 C] (K = -df/dq, C = -df/dq'), a pair counted once, sorted
 * by fn_hz, into mode[0..*nmode) (at most 2 ANALYTIC_NDOF_MAX entries; shape left 0). */
int analytic_modes_n(const cfg_vehicle *v, const double q[], double Y0, analytic_mode mode[],
                     int *nmode, px_err *err);

/* ---------------------------------------------------------------- integration */

/* Integrates from x0 = (theta, phi, th', phi') at t = 0 over [0, run.duration_s] with the
 * integrator of c->analytic, emitting one row per output time k / output_hz through sink
 * (the first row is x0 at t = 0). Terrain kinks are honoured as stop times; unilateral
 * contact changes are located as roots. PX_ERUN with time, state and a hint when the solver
 * fails. */
int analytic_simulate(const cfg_config *c, const terrain *tr, const double x0[4], trace_sink sink,
                      run_stats *st, px_err *err);

/* What analytic_simulate fixes at its defaults, for measuring what each choice costs and saves
 * (bench/bench_analytic, docs/analytic-integrators.md). */
typedef struct analytic_sim_opts {
  int kink_stops;      /* 1 (default): stop (and reinit) at every terrain kink; 0: step over */
  int stop_at_outputs; /* 0 (default): dense output within the last step; 1: a stop time at
                          every output time as well */
  long max_num_steps;  /* SUNDIALS steps allowed between two stops (default 1e8) */
  int adams_newton;    /* cvode-adams: 0 (default) fixed-point iteration; 1 dense Newton */
  int dirk_table;      /* arkode-dirk Butcher table, an ARKODE_DIRKTableID of
                          arkode/arkode_butcher_dirk.h (default ARKODE_ARK436L2SA_DIRK_6_3_4) */
  int erk_table;       /* arkode-erk Butcher table, an ARKODE_ERKTableID of
                          arkode/arkode_butcher_erk.h (default ARKODE_CASH_KARP_6_4_5) */
  int nvec_ops;        /* vector kernels: 0 nvector_serial as installed; 1 the same with its
                          fused operations (N_VEnableFusedOps_Serial); 2 (default) pitchx's own
                          kernels (serial layout, optimized build) */
  int restart_step;    /* first step after a ReInit: 0 (default) the solver estimates it; 1 the
                          last step taken (GetLastStep); 2 the step planned next
                          (GetCurrentStep); 3 the step planned at the last output, before a
                          stop time cut one short. CVODE restarts at order 1, where 1 to 3
                          cost it error-test failures (docs/performance.md) */
  int kink_reinit;     /* one-step methods (arkode-erk, arkode-dirk) at a kink stop: 1 ReInit
                          there; 0 (default) go on without one. The right-hand side is
                          continuous across a kink (Y is; only Y' jumps), so the stop alone
                          keeps every step on one side of it. CVODE always reinitializes. */
} analytic_sim_opts;

/* Fills o with the defaults analytic_simulate uses. */
void analytic_sim_opts_default(analytic_sim_opts *o);

/* analytic_simulate with explicit options (o NULL: the defaults, exactly analytic_simulate). */
int analytic_simulate_opts(const cfg_config *c, const terrain *tr, const double x0[4],
                           trace_sink sink, run_stats *st, const analytic_sim_opts *o, px_err *err);

#ifdef __cplusplus
}
#endif
#endif
