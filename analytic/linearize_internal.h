/* Private to analytic/: the static linearization shared by equilibrium.c and modes.c.
 *
 * At q' = 0 the right-hand side of M q'' = f reduces to (eq. (1) and (4) with no velocity terms)
 *   f0 = (F - m1 g) A - m g (L/2) cos th,     F = kt (Y - z1), dz1/dq = (A, Lt sin b)
 *   f1 = (F - m1 g) Lt sin b - k phi
 * and with dA/dth = B, dA/dphi = Lt cos b, d(sin b)/dq = (cos b, cos b) its stiffness
 * K = -df/dq is
 *   K00 =  kt A^2           - (F - m1 g) B       - m g (L/2) sin th
 *   K01 =  kt A Lt sin b    - (F - m1 g) Lt cos b = K10
 *   K11 =  kt Lt^2 sin^2 b  - (F - m1 g) Lt cos b + k
 * (kt -> 0 and F -> 0 while a unilateral tyre is lifted off). Symmetric: f = -dV/dq.
 * Because the velocity terms of f are quadratic, df/dq' = diag(0, -ct) at q' = 0.
 */
#ifndef PITCHX_ANALYTIC_LINEARIZE_INTERNAL_H
#define PITCHX_ANALYTIC_LINEARIZE_INTERNAL_H

#include "analytic.h"

/* K = -df/dq at q' = 0, row-major 2x2, N m/rad. */
void analytic_static_stiffness(const cfg_vehicle *v, const double q[2], double Y, double K[4]);

/* State matrix of x' = (q', M^-1 f) about (q, q' = 0, Y), row-major 4x4,
 * x = (theta, phi, th', phi'), with an extra mass-proportional damping -c_extra q' added to
 * the accelerations (0 for the physical model). Uses M^-1 df/dq, which is the full derivative
 * of M^-1 f only where f = 0. */
void analytic_static_state_matrix(const cfg_vehicle *v, const double q[2], double Y, double c_extra,
                                  double A[16]);

/* Checks that every station field is finite and within the ranges of config.h that the
 * equations need (m, m1, I, kt, Lt, g > 0; k, ct, L, d >= 0). PX_EINPUT naming the field. */
int analytic_check_station(const cfg_vehicle *v, px_err *err);

/* release.c: the damped release from x (in/out) at *t (in/out) to t_max, BDF; PX_OK once
 * max |q'| < vel_tol and analytic_rest_distance < dist_tol; PX_ERUN (with err) when it does
 * not come to rest by t_max, fails, or *steps (in/out) reaches ANALYTIC_RELEASE_MAX_STEPS. */
#define ANALYTIC_RELEASE_MAX_STEPS 200000L
int analytic_release(const cfg_vehicle *v, double Y0, double x[4], double *t, double t_max,
                     double dist_tol, double vel_tol, long *steps, px_err *err);

/* max |K^-1 f(q, 0, Y0)| in rad, the Newton distance to rest; INFINITY unless K is positive
 * definite at q. */
double analytic_rest_distance(const cfg_vehicle *v, const double q[2], double Y0);

#endif
