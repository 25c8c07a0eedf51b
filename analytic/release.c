/* The damped release that picks the settlement's branch, integrated by CVODE's BDF.
 *
 *   x = (theta, phi, th', phi'),   q'' = M^-1 (f(q, q', Y0) - C(q) q') - c q',
 *   c = 2 * 2 pi * 1 Hz (mass-proportional),  C = the damping of the springs (below),
 *
 * from rebound at rest (x = 0). The tyre mode, omega ~ sqrt(kt/m1), is the stiff part: an
 * explicit step must stay below about 2.8/omega, so a fixed-step RK4 over the release costs
 * sqrt(kt/m1) steps per second of release (hours at kt = 1e15 N/m). BDF with a Newton solve
 * (dense, difference-quotient Jacobian) steps on the slow pitch and arm motion alone: its
 * region of absolute stability holds the whole left half-plane away from a bounded set near
 * the origin, so a fast decaying or damped-oscillating tyre mode does not limit the step, and
 * the number of steps does not grow with kt/m1 (measured in docs/analytic-equilibrium.md).
 * C makes the tyre mode a pair of real eigenvalues (critically damped): a lightly damped pair
 * would have to be followed by the error control until it decays, at sqrt(kt/m1) steps per
 * second again. The order is capped at 2 (A-stable) for what remains near the imaginary axis.
 * Damping only removes energy, so the release still ends in the basin it falls into from
 * rebound; more damping makes it follow the steepest descent more closely, never past a saddle.
 *
 * At rest: max |q'| < vel_tol rad/s and the Newton distance to rest |K^-1 f| < dist_tol rad,
 * with K = -df/dq positive definite there (never at a saddle). The distance is measured in
 * radians, so its rounding floor (eps times the angles) does not grow with kt, unlike the
 * residual in N m (eps kt |z1| Lt).
 */
#include "linearize_internal.h"
#include "strut_internal.h"

#include <cvode/cvode.h>
#include <float.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#define REL_RTOL 1e-8
#define REL_ATOL 1e-12

typedef struct rel_user {
  const cfg_vehicle *v;
  double Y0, c;
  char msg[256];
} rel_user;

/* The damping of the springs alone, C = c_z J^T J + c_b e2 e2^T: a damper beside the tyre,
 * c_z = 2 sqrt(kt m_z), m_z = 1 / (J M^-1 J^T) the mass the tyre sees along J = dz1/dq =
 * (A, Lt sin b), and one beside the bar, c_b = 2 sqrt(k m_b), m_b = 1 / (M^-1)_11: each
 * critically damps its spring on the mass it moves, so the fast tyre mode decays as real,
 * stiff eigenvalues instead of ringing near the imaginary axis. C is positive semi-definite
 * everywhere (it only removes energy), and no entry of it is formed by a cancellation of
 * kt-sized terms. */
static void spring_damping(const cfg_vehicle *v, const double q[2], const double M[4],
                           double C[4]) {
  const cfg_station *s = &v->station[0];
  double beta = s->alpha + q[1] + q[0];
  double J[2] = {s->Lt * sin(beta) + s->L * cos(q[0]) + s->d * sin(q[0]), s->Lt * sin(beta)};
  double det = M[0] * M[3] - M[1] * M[2];
  double JMJ = (M[3] * J[0] * J[0] - 2.0 * M[1] * J[0] * J[1] + M[0] * J[1] * J[1]) / det;
  double cz = JMJ > 0.0 ? 2.0 * sqrt(s->kt / JMJ) : 0.0;
  double kb = s->k; /* the bar's, or the strut's stiffness on phi here */
  if (s->element == CFG_ELEMENT_HYDROGAS) {
    double c_arm;
    strut_linear(&s->hg, s->alpha, strut_l0(&s->hg, s->alpha), q[1], &kb, &c_arm);
    kb = fabs(kb);
  }
  double cb = 2.0 * sqrt(kb * det / M[0]);
  C[0] = cz * J[0] * J[0];
  C[1] = C[2] = cz * J[0] * J[1];
  C[3] = cz * J[1] * J[1] + cb;
}

/* q'' = M^-1 (f(q, q', Y0) - C q') - c q' */
static int rel_rhs(sunrealtype t, N_Vector y, N_Vector yd, void *user) {
  (void)t;
  rel_user *p = user;
  const double *x = NV_DATA_S(y);
  double *dx = NV_DATA_S(yd), f[2], M[4], C[4];
  analytic_forces(p->v, x, x + 2, p->Y0, f);
  analytic_mass_matrix(p->v, x, M);
  spring_damping(p->v, x, M, C);
  f[0] -= C[0] * x[2] + C[1] * x[3];
  f[1] -= C[2] * x[2] + C[3] * x[3];
  double det = M[0] * M[3] - M[1] * M[2];
  dx[0] = x[2];
  dx[1] = x[3];
  dx[2] = (M[3] * f[0] - M[1] * f[1]) / det - p->c * x[2];
  dx[3] = (M[0] * f[1] - M[2] * f[0]) / det - p->c * x[3];
  return isfinite(dx[2]) && isfinite(dx[3]) ? 0 : 1;
}

static void rel_err(int code, const char *module, const char *function, char *msg, void *user) {
  rel_user *p = user;
  snprintf(p->msg, sizeof p->msg, "%s.%s (%d): %s", module, function, code, msg);
}

/* The rounding noise of q'' in rad/s^2: the tyre force kt (Y - z1) carries eps times the
 * size of z1's terms (the lengths L + Lt + d), which acts through the same lever on the
 * smallest inertia of M (about det M / tr M). Below it no error test can pass, so the absolute
 * tolerances are kept above it: 1e-3 s of it on the rates, 1e-5 s^2 on the angles. */
static double accel_noise(const cfg_vehicle *v, const double q[2]) {
  const cfg_station *s = &v->station[0];
  double M[4], arm = s->L + s->Lt + s->d, ke, ce;
  element_k_c_max(s, &ke, &ce);
  analytic_mass_matrix(v, q, M);
  double mmin = (M[0] * M[3] - M[1] * M[2]) / (M[0] + M[3]);
  return 10.0 * DBL_EPSILON * (s->kt * arm * arm + ke) / mmin;
}

/* Newton distance to rest, max |K^-1 f| in rad; INFINITY where K is not positive definite */
double analytic_rest_distance(const cfg_vehicle *v, const double q[2], double Y0) {
  double K[4], f[2], zero[2] = {0.0, 0.0};
  analytic_static_stiffness(v, q, Y0, K);
  analytic_forces(v, q, zero, Y0, f);
  double det = K[0] * K[3] - K[1] * K[2];
  if (!(K[0] > 0.0) || !(det > 0.0) || !isfinite(det)) return INFINITY;
  double d0 = (K[3] * f[0] - K[1] * f[1]) / det, d1 = (K[0] * f[1] - K[2] * f[0]) / det;
  return fmax(fabs(d0), fabs(d1));
}

int analytic_release(const cfg_vehicle *v, double Y0, double x[4], double *t, double t_max,
                     double dist_tol, double vel_tol, long *steps, px_err *err) {
  SUNContext ctx = NULL;
  N_Vector y = NULL, atol = NULL;
  SUNMatrix A = NULL;
  SUNLinearSolver LS = NULL;
  void *mem = NULL;
  rel_user user = {v, Y0, 2.0 * 2.0 * M_PI * 1.0, ""};
  int rc = PX_ERUN, flag = 0;
  double dist = INFINITY;
  if (SUNContext_Create(NULL, &ctx) != 0 || !(y = N_VNew_Serial(4, ctx)) ||
      !(A = SUNDenseMatrix(4, 4, ctx)) || !(LS = SUNLinSol_Dense(y, A, ctx)) ||
      !(mem = CVodeCreate(CV_BDF, ctx))) {
    px_errorf(err, PX_ERUN, "equilibrium: CVODE could not be set up (out of memory)");
    goto cleanup;
  }
  for (int i = 0; i < 4; i++)
    NV_DATA_S(y)[i] = x[i];
  if (!(atol = N_VNew_Serial(4, ctx))) goto cleanup;
  double noise = accel_noise(v, x);
  NV_DATA_S(atol)[0] = NV_DATA_S(atol)[1] = fmax(REL_ATOL, 1e-5 * noise);
  NV_DATA_S(atol)[2] = NV_DATA_S(atol)[3] = fmax(REL_ATOL, 1e-3 * noise);
  if (CVodeSetErrHandlerFn(mem, rel_err, &user) < 0 || CVodeInit(mem, rel_rhs, *t, y) < 0 ||
      CVodeSetUserData(mem, &user) < 0 || CVodeSVtolerances(mem, REL_RTOL, atol) < 0 ||
      CVodeSetLinearSolver(mem, LS, A) < 0 || CVodeSetMaxOrd(mem, 2) < 0 ||
      CVodeSetStopTime(mem, t_max) < 0 || CVodeSetMaxNumSteps(mem, 1000000) < 0) {
    px_errorf(err, PX_ERUN, "equilibrium: CVODE setup failed: %s", user.msg);
    goto cleanup;
  }
  while (*t < t_max) {
    if (*steps >= ANALYTIC_RELEASE_MAX_STEPS) {
      px_errorf(err, PX_ERUN,
                "equilibrium: the damped release from rebound took %ld BDF steps (the limit) "
                "and reached t = %.4g s without coming to rest (theta %.6g rad, phi %.6g rad, "
                "speeds %.3g and %.3g rad/s; rounding noise of the accelerations %.3g rad/s^2); "
                "check the station parameters",
                *steps, *t, x[0], x[1], x[2], x[3], noise);
      goto cleanup;
    }
    double tr = *t;
    flag = CVode(mem, t_max, y, &tr, CV_ONE_STEP);
    (*steps)++;
    if (flag < 0) {
      px_errorf(err, PX_ERUN,
                "equilibrium: the damped release from rebound failed at t = %.4g s (theta "
                "%.6g rad, phi %.6g rad; rounding noise of the accelerations %.3g rad/s^2): %s; "
                "check the station parameters",
                *t, x[0], x[1], noise, user.msg[0] ? user.msg : "CVODE error");
      goto cleanup;
    }
    *t = tr;
    for (int i = 0; i < 4; i++)
      x[i] = NV_DATA_S(y)[i];
    if (fmax(fabs(x[2]), fabs(x[3])) < vel_tol &&
        (dist = analytic_rest_distance(v, x, Y0)) < dist_tol) {
      rc = PX_OK;
      goto cleanup;
    }
  }
  dist = analytic_rest_distance(v, x, Y0);
  px_errorf(err, PX_ERUN,
            "equilibrium: the damped release from rebound did not come to rest within %.0f s: "
            "speeds %.3g and %.3g rad/s (accepted below %.3g), distance to rest %.3g rad "
            "(accepted below %.3g; theta %.6g rad, phi %.6g rad; rounding noise of the "
            "accelerations %.3g rad/s^2)",
            t_max, x[2], x[3], vel_tol, dist, dist_tol, x[0], x[1], noise);
cleanup:
  CVodeFree(&mem);
  if (LS) SUNLinSolFree(LS);
  if (A) SUNMatDestroy(A);
  if (y) N_VDestroy(y);
  if (atol) N_VDestroy(atol);
  if (ctx) SUNContext_Free(&ctx);
  return rc;
}
