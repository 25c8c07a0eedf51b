/* The constitutive laws of the station's suspension elements, each written once: the tyre and
 * the torsion bar with its damper, as functions of the element's deflection and rate. Every
 * engine calls them (analytic/ in its equations and linearization, mbd/ as the forces it adds
 * to the ODE bodies before each step); the kinematics that give the deflection and the
 * dynamics the force enters stay each engine's own, which is what the cross-validation checks.
 * The recoil pulse, an external load on the hull, is a law of time. A law here is an input to both, like a spring curve entered in a multibody code, with its own
 * unit tests against hand-computed values (tests/vehicle/).
 *
 * The functions are C99 inline definitions (vehicle.c holds the one external definition of
 * each), so that the integrators' right-hand sides keep them inlined. Each keeps the order of
 * operations the engines had, so that moving them here changed no bit of any result
 * (scripts/same-output). SI units: m, rad, N, N m, J.
 */
#ifndef PITCHX_VEHICLE_H
#define PITCHX_VEHICLE_H

#include "config.h"

#include <math.h>

/* ---------------------------------------------------------------- tyre */

/* The tyre: a linear radial spring between the wheel centre and the ground under it, the
 * paper's point contact. delta = Y - z1 is its compression, m (Y the terrain height under the
 * wheel, enveloped by terrain/ when [terrain] envelope_m > 0; z1 the wheel's rise from
 * rebound). The force on the wheel, N, positive upward (pushing the wheel off the ground):
 *   bilateral:   F = kt delta                      (the paper: it can pull the wheel down)
 *   unilateral:  F = kt delta if kt delta >= 0, else 0   (the tyre only pushes) */
inline double vehicle_tire_force(double kt, cfg_tire law, double delta) {
  double f = kt * delta;
  if (law == CFG_TIRE_UNILATERAL && f < 0.0) return 0.0;
  return f;
}

/* dF/d(delta), N/m: kt, or 0 while a unilateral tyre is lifted off (kt delta < 0). At
 * delta = 0 the contact is closed (kt). */
inline double vehicle_tire_stiffness(double kt, cfg_tire law, double delta) {
  if (law == CFG_TIRE_UNILATERAL && kt * delta < 0.0) return 0.0;
  return kt;
}

/* The spring's potential energy, J: V = kt delta^2 / 2, or 0 while a unilateral tyre is lifted
 * off (delta < 0), so that dV/d(delta) = F. */
inline double vehicle_tire_energy(double kt, cfg_tire law, double delta) {
  if (law == CFG_TIRE_UNILATERAL && delta < 0.0) return 0.0;
  return 0.5 * kt * delta * delta;
}

/* ---------------------------------------------------------------- torsion bar */

/* The torsion bar and its parallel viscous damper at the arm pivot: phi is the arm's rotation
 * from rebound, rad (the bar's twist), phid its rate, rad/s; k in N m/rad, c in N m s/rad. The
 * torque on the arm, N m (the hull takes the reaction):
 *   T = -(k phi + c phi')
 * so dT/dphi = -k and dT/dphi' = -c (a linearization takes k and c as they are). */
inline double vehicle_torsion_torque(double k, double c, double phi, double phid) {
  return -(k * phi + c * phid);
}

/* The bar's elastic moment alone, N m: k phi (T = -(spring + damper)). The equations of
 * analytic/ subtract the two parts in turn, f - k phi - c phi', hence the parts. */
inline double vehicle_torsion_spring(double k, double phi) {
  return k * phi;
}

/* The damper's moment alone, N m: c phi'. Its power, -c phi'^2, is what the damper removes. */
inline double vehicle_torsion_damper(double c, double phid) {
  return c * phid;
}

/* The bar's potential energy, J: V = k phi^2 / 2. */
inline double vehicle_torsion_energy(double k, double phi) {
  return 0.5 * k * phi * phi;
}

/* ---------------------------------------------------------------- recoil pulse */

/* A gun's recoil on the hull (cfg_ext_load kind CFG_LOAD_RECOIL_PULSE, [recoil]; docs/model.md
 * "Weapon recoil"): the recoil brake's force along the bore, N, as a function of time t, s
 * (the run's t = 0 is the settled state), with the corners t0 = fire_time_s, t1 = t0 + rise_s,
 * t2 = t0 + duration_s:
 *   F_R(t) = 0                               t < t0            piece 0
 *            peak (t - t0) / rise_s          t0 <= t < t1      piece 1 (the rise)
 *            peak                            t1 <= t < t2      piece 2 (the hold)
 *            0                               t >= t2           piece 3
 * The law is continuous at t0 and t1 and drops at t2. An integrator must not step across a
 * corner: each engine stops on them, and evaluates within a step the piece that holds the
 * step (vehicle_recoil_force_in, the piece of the step's midpoint), so that a stage at a
 * step's end t2 sees the hold, not the drop, whatever the rounding of t. */
inline int vehicle_recoil_piece(const cfg_ext_load *l, double t) {
  double t0 = l->u.recoil.fire_time_s;
  if (t < t0) return 0;
  if (t < t0 + l->u.recoil.rise_s) return 1;
  if (t < t0 + l->u.recoil.duration_s) return 2;
  return 3;
}

/* F_R of piece `piece`'s formula at t, N (no check that t lies in the piece). */
inline double vehicle_recoil_piece_force(const cfg_ext_load *l, int piece, double t) {
  if (piece == 1)
    return l->u.recoil.peak_force_N * (t - l->u.recoil.fire_time_s) / l->u.recoil.rise_s;
  if (piece == 2) return l->u.recoil.peak_force_N;
  return 0.0;
}

/* F_R(t), N: the piece of t_piece (the midpoint of the engine's step) at t. */
inline double vehicle_recoil_force_in(const cfg_ext_load *l, double t, double t_piece) {
  return vehicle_recoil_piece_force(l, vehicle_recoil_piece(l, t_piece), t);
}

/* F_R(t), N: right-continuous (at t2 it is 0). */
inline double vehicle_recoil_force(const cfg_ext_load *l, double t) {
  return vehicle_recoil_force_in(l, t, t);
}

/* The pulse's impulse, N s, in closed form: the integral of F_R over all t,
 *   J = peak (rise_s / 2 + duration_s - rise_s) = peak (duration_s - rise_s / 2). */
inline double vehicle_recoil_impulse(const cfg_ext_load *l) {
  return l->u.recoil.peak_force_N * (l->u.recoil.duration_s - 0.5 * l->u.recoil.rise_s);
}

/* The impulse delivered up to t, N s, in closed form: G(t) = int_-inf^t F_R, so
 *   G = 0 (t < t0),  peak (t - t0)^2 / (2 rise_s) (rise),  peak (rise_s / 2 + t - t1) (hold),
 *   and vehicle_recoil_impulse from t2 on.
 * G(b) - G(a) is the pulse's exact mean over [a, b] times b - a: what an engine that holds a
 * force constant over a step applies (mbd/). */
inline double vehicle_recoil_impulse_to(const cfg_ext_load *l, double t) {
  double t0 = l->u.recoil.fire_time_s, r = l->u.recoil.rise_s, P = l->u.recoil.peak_force_N;
  if (t < t0) return 0.0;
  if (t < t0 + r) return P * (t - t0) * (t - t0) / (2.0 * r);
  if (t < t0 + l->u.recoil.duration_s) return P * (0.5 * r + (t - t0 - r));
  return vehicle_recoil_impulse(l);
}

/* The first corner (t0, t1, t2) after t + eps_s, s; INFINITY when none is left. */
inline double vehicle_recoil_next_corner(const cfg_ext_load *l, double t, double eps_s) {
  double t0 = l->u.recoil.fire_time_s;
  double c[3] = {t0, t0 + l->u.recoil.rise_s, t0 + l->u.recoil.duration_s};
  for (int i = 0; i < 3; i++)
    if (c[i] > t + eps_s) return c[i];
  return INFINITY;
}

/* ---------------------------------------------------------------- hydro-gas strut */

/* The hydro-gas suspension unit (issue 22; docs/model.md, "The hydro-gas strut"): a strut
 * between an arm anchor and a hull anchor whose force F pushes them apart along the strut,
 * F = F_gas(x) + F_d(l'), x = l0 - l its compression from full rebound (m), l' its rate of
 * lengthening (m/s). The engines give x and l' from their own kinematics.
 *
 * The gas, polytropic: V = V0 - A x, p = p0 (V0 / V)^n, F_gas = A (p - p_atm), N. */
inline double vehicle_hydrogas_gas_force(const cfg_hydrogas *g, double x) {
  double V = g->V0 - g->A * x;
  return g->A * (g->p0 * pow(g->V0 / V, g->n) - g->patm);
}

/* dF_gas/dx = n p A^2 / V, N/m: the gas's stiffness against compression. */
inline double vehicle_hydrogas_gas_stiffness(const cfg_hydrogas *g, double x) {
  double V = g->V0 - g->A * x;
  return g->n * g->p0 * pow(g->V0 / V, g->n) * g->A * g->A / V;
}

/* The damper, a bleed in parallel with an orifice behind a check valve:
 *   F_d = -(c_lin l' + K l' |l'|),  K = K_comp while the strut shortens (l' < 0), else K_reb,
 * N, so that F_d l' <= 0 (it only takes power). dF_d/dl' at l' = 0 is -c_lin. */
inline double vehicle_hydrogas_damper_force(const cfg_hydrogas *g, double ldot) {
  double K = ldot < 0.0 ? g->K_comp : g->K_reb;
  return -(g->c_lin * ldot + K * ldot * fabs(ldot));
}

/* The strut's force, N: F_gas(x) + F_d(l'), positive pushing the anchors apart. */
inline double vehicle_hydrogas_force(const cfg_hydrogas *g, double x, double ldot) {
  return vehicle_hydrogas_gas_force(g, x) + vehicle_hydrogas_damper_force(g, ldot);
}

/* The gas's potential energy from full rebound, J, with dE/dx = F_gas:
 *   E = p0 V0^n / (n - 1) (V^(1-n) - V0^(1-n)) - p_atm A x   (n != 1)
 *   E = p0 V0 ln(V0 / V) - p_atm A x                           (n = 1, the isothermal limit) */
inline double vehicle_hydrogas_energy(const cfg_hydrogas *g, double x) {
  double V = g->V0 - g->A * x;
  if (g->n == 1.0) return g->p0 * g->V0 * log(g->V0 / V) - g->patm * g->A * x;
  return g->p0 * pow(g->V0, g->n) / (g->n - 1.0) * (pow(V, 1.0 - g->n) - pow(g->V0, 1.0 - g->n)) -
         g->patm * g->A * x;
}

#endif
