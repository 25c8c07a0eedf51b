/* Static settlement: the rest state of the station under gravity with the terrain held at Y0,
 *
 *   f(q) = analytic_forces(v, q, q' = 0, Y0) = 0,   q = (theta, phi),
 *
 * i.e. eq. (1) and (4) with every velocity and acceleration term zero:
 *   (F - m1 g) A - m g (L/2) cos th = 0,   (F - m1 g) Lt sin b - k phi = 0,  F = kt (Y0 - z1).
 *
 * f = -dV/dq has several zeros (the printed k = 10.05 N m/rad has a saddle with the arm hanging
 * near phi = -44 deg and minima near phi = +149 deg and -210 deg), so a Newton solve alone does
 * not say where the station comes to rest. The branch is decided by a damped release from
 * rebound: q(0) = 0, q'(0) = 0, integrated with a fixed-step RK4 while its stable step is at
 * least EQ_RK4_MIN_STEP, else by CVODE's BDF (release.c, whose cost does not grow with the
 * tyre stiffness), on
 *
 *   q'' = M^-1 f(q, q', Y0) - c q',   c = 2 * 2 pi * 1 Hz (mass-proportional artificial damping),
 *
 * until it nearly stops, then polished by KINSOL (Newton with line search, analytic Jacobian
 * -K of linearize_internal.h). When KINSOL from rebound already found a stable state at the place
 * the release comes to rest, that state is returned as it is.
 */
#include "linearize_internal.h"
#include "strut_internal.h"

#include <kinsol/kinsol.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#define EQ_FNORM_TOL 1e-13    /* KINSOL stop: max |f| / (m g L/2 + m1 g L) */
#define EQ_ACCEPT_REL 1e-10   /* a KINSOL result is accepted below this relative residual */
#define EQ_RELAX_MAX_S 2000.0 /* simulated time the release may take, s */
#define EQ_SAME_RAD 1e-3      /* Newton and release agree when within this, rad */
#define EQ_RELAX_HZ 1.0       /* artificial damping c = 2 * 2 pi * this, 1/s */
#define EQ_RK4_MIN_STEP                                                                            \
  1e-4                     /* RK4 while its stable step is at least this (at most 2e7 steps
                                 over EQ_RELAX_MAX_S), CVODE BDF (release.c) below */
#define EQ_ROUND_RAD 1e-12 /* or accepted when the Newton distance to rest is below this */

typedef struct eq_user {
  const cfg_vehicle *v;
  double Y0;
  char msg[256]; /* last KINSOL error message */
} eq_user;

/* ---------------------------------------------------------------- residual */

static double force_ref(const cfg_vehicle *v) {
  const cfg_station *s = &v->station[0];
  return v->hull.m * v->g * 0.5 * s->L + s->m1 * v->g * s->L;
}

static double residual_abs(const cfg_vehicle *v, const double q[2], double Y0) {
  double zero[2] = {0.0, 0.0}, f[2];
  analytic_forces(v, q, zero, Y0, f);
  return fmax(fabs(f[0]), fabs(f[1]));
}

/* ---------------------------------------------------------------- KINSOL polish */

static int kin_f(N_Vector u, N_Vector fu, void *user) {
  eq_user *p = user;
  double *q = N_VGetArrayPointer(u), *f = N_VGetArrayPointer(fu);
  double zero[2] = {0.0, 0.0};
  if (!isfinite(q[0]) || !isfinite(q[1])) return 1; /* recoverable: line search backs off */
  analytic_forces(p->v, q, zero, p->Y0, f);
  return isfinite(f[0]) && isfinite(f[1]) ? 0 : 1;
}

static int kin_jac(N_Vector u, N_Vector fu, SUNMatrix J, void *user, N_Vector t1, N_Vector t2) {
  (void)fu;
  (void)t1;
  (void)t2;
  eq_user *p = user;
  double K[4];
  analytic_static_stiffness(p->v, N_VGetArrayPointer(u), p->Y0, K);
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++)
      SM_ELEMENT_D(J, i, j) = -K[i * 2 + j];
  return 0;
}

static void kin_err(int code, const char *module, const char *function, char *msg, void *user) {
  eq_user *p = user;
  snprintf(p->msg, sizeof p->msg, "%s %s (%d): %s", module, function, code, msg);
}

/* Newton from q (in/out). PX_OK when the relative residual is below EQ_ACCEPT_REL; PX_ERUN
 * otherwise, with err filled (err may be NULL for attempts whose failure is not fatal). */
static int kin_solve(const cfg_vehicle *v, double Y0, double q[2], int *iters, px_err *err) {
  SUNContext ctx = NULL;
  N_Vector u = NULL, scale_u = NULL, scale_f = NULL;
  SUNMatrix J = NULL;
  SUNLinearSolver LS = NULL;
  void *kmem = NULL;
  eq_user user = {v, Y0, ""};
  int status = PX_ERUN, flag = 0;
  const char *call = "";
  *iters = 0;

#define KCHECK(expr)                                                                               \
  do {                                                                                             \
    call = #expr;                                                                                  \
    if ((flag = (expr)) < 0) goto fail;                                                            \
  } while (0)
  if (SUNContext_Create(NULL, &ctx) != 0) {
    call = "SUNContext_Create";
    goto fail;
  }
  u = N_VNew_Serial(2, ctx);
  scale_u = N_VNew_Serial(2, ctx);
  scale_f = N_VNew_Serial(2, ctx);
  J = SUNDenseMatrix(2, 2, ctx);
  if (!u || !scale_u || !scale_f || !J) {
    call = "N_VNew_Serial/SUNDenseMatrix (out of memory)";
    goto fail;
  }
  LS = SUNLinSol_Dense(u, J, ctx);
  kmem = KINCreate(ctx);
  if (!LS || !kmem) {
    call = "SUNLinSol_Dense/KINCreate (out of memory)";
    goto fail;
  }
  N_VGetArrayPointer(u)[0] = q[0];
  N_VGetArrayPointer(u)[1] = q[1];
  N_VConst(1.0, scale_u); /* angles in rad */
  N_VConst(1.0 / force_ref(v), scale_f);
  KCHECK(KINSetErrHandlerFn(kmem, kin_err, &user));
  KCHECK(KINInit(kmem, kin_f, u));
  KCHECK(KINSetUserData(kmem, &user));
  KCHECK(KINSetLinearSolver(kmem, LS, J));
  KCHECK(KINSetJacFn(kmem, kin_jac));
  KCHECK(KINSetMaxSetupCalls(kmem, 1)); /* exact Newton: a fresh Jacobian every iteration */
  KCHECK(KINSetNumMaxIters(kmem, 200));
  KCHECK(KINSetMaxNewtonStep(kmem, 1.0)); /* rad: at most about 57 deg per step */
  KCHECK(KINSetFuncNormTol(kmem, EQ_FNORM_TOL));
  KCHECK(KINSetScaledStepTol(kmem, 1e-15));
  flag = KINSol(kmem, u, KIN_LINESEARCH, scale_u, scale_f);
  call = "KINSol";
  long nni = 0;
  KINGetNumNonlinSolvIters(kmem, &nni);
  *iters = (int)nni;
  double qn[2] = {N_VGetArrayPointer(u)[0], N_VGetArrayPointer(u)[1]};
  double rel = residual_abs(v, qn, Y0) / force_ref(v);
  /* a line search that stalls at the rounding floor still leaves an accepted point */
  if (flag < 0 && !(rel <= EQ_ACCEPT_REL) && !(analytic_rest_distance(v, qn, Y0) <= EQ_ROUND_RAD))
    goto fail;
  /* or at the rounding floor: a stiff tyre (eps kt |z1| Lt in N m) keeps the residual above
   * EQ_ACCEPT_REL where the Newton distance to rest is already at eps in rad */
  if (!(rel <= EQ_ACCEPT_REL) && !(analytic_rest_distance(v, qn, Y0) <= EQ_ROUND_RAD)) {
    px_errorf(err, PX_ERUN,
              "equilibrium: KINSol returned %d at theta %.6g rad, phi %.6g rad with relative "
              "residual %.3g (accepted: <= %g)",
              flag, qn[0], qn[1], rel, EQ_ACCEPT_REL);
    goto cleanup;
  }
  q[0] = qn[0];
  q[1] = qn[1];
  status = PX_OK;
  goto cleanup;

fail:
  px_errorf(err, PX_ERUN, "equilibrium: %s failed with %d from theta %.6g rad, phi %.6g rad%s%s",
            call, flag, q[0], q[1], user.msg[0] ? ": " : "", user.msg);
cleanup:
#undef KCHECK
  KINFree(&kmem);
  if (LS) SUNLinSolFree(LS);
  if (J) SUNMatDestroy(J);
  if (u) N_VDestroy(u);
  if (scale_u) N_VDestroy(scale_u);
  if (scale_f) N_VDestroy(scale_f);
  if (ctx) SUNContext_Free(&ctx);
  return status;
}

/* ---------------------------------------------------------------- damped release, RK4 (soft stations) */

static void relax_rhs(const cfg_vehicle *v, double Y0, double c, const double x[4], double dx[4]) {
  double qdd[2];
  analytic_accel(v, x, x + 2, Y0, qdd);
  dx[0] = x[2];
  dx[1] = x[3];
  dx[2] = qdd[0] - c * x[2];
  dx[3] = qdd[1] - c * x[3];
}

/* A step well inside RK4's stability region: the tyre mode is bounded by sqrt(kt/m1) (its
 * stiffness acts along dz1/dq, whose M^-1 norm is at most 1/m1), the bar by k/(m1 Lt^2), the
 * pitch by the gravity and tyre moments over I; the damping adds ct/(m1 Lt^2) and c. */
static double relax_step(const cfg_vehicle *v, double c) {
  const cfg_station *s = &v->station[0];
  double arm = s->L + s->Lt + s->d, ke, ce;
  element_k_c_max(s, &ke, &ce); /* the bar's k and ct, or the strut's largest */
  double w2 = s->kt / s->m1 + ke / (s->m1 * s->Lt * s->Lt) + v->g / s->Lt +
              (force_ref(v) + s->kt * arm * arm) / v->hull.I;
  double rate = sqrt(w2) + ce / (s->m1 * s->Lt * s->Lt) + c;
  return fmin(2e-3, 0.5 / rate);
}

/* Integrates x (in/out) from time *t until max |q'| < vel_tol rad/s and the relative static
 * residual < res_tol, or EQ_RELAX_MAX_S. PX_ERUN when it never comes to rest. */
static int relax(const cfg_vehicle *v, double Y0, double x[4], double *t, double res_tol,
                 double vel_tol, long *steps, px_err *err) {
  double c = 2.0 * 2.0 * M_PI * EQ_RELAX_HZ, h = relax_step(v, c), fr = force_ref(v);
  long n = 0;
  while (*t < EQ_RELAX_MAX_S) {
    double k1[4], k2[4], k3[4], k4[4], y[4];
    relax_rhs(v, Y0, c, x, k1);
    for (int i = 0; i < 4; i++)
      y[i] = x[i] + 0.5 * h * k1[i];
    relax_rhs(v, Y0, c, y, k2);
    for (int i = 0; i < 4; i++)
      y[i] = x[i] + 0.5 * h * k2[i];
    relax_rhs(v, Y0, c, y, k3);
    for (int i = 0; i < 4; i++)
      y[i] = x[i] + h * k3[i];
    relax_rhs(v, Y0, c, y, k4);
    for (int i = 0; i < 4; i++)
      x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    *t += h;
    (*steps)++;
    if (!isfinite(x[0]) || !isfinite(x[1]) || !isfinite(x[2]) || !isfinite(x[3]))
      return px_errorf(err, PX_ERUN,
                       "equilibrium: the damped release from rebound blew up at t = %.4g s "
                       "(step %.3g s); check the station parameters",
                       *t, h);
    if (++n % 16 == 0 && fmax(fabs(x[2]), fabs(x[3])) < vel_tol &&
        residual_abs(v, x, Y0) / fr < res_tol)
      return PX_OK;
  }
  return px_errorf(err, PX_ERUN,
                   "equilibrium: the damped release from rebound did not come to rest within "
                   "%.0f s (theta %.6g rad, phi %.6g rad, theta' %.3g, phi' %.3g rad/s)",
                   EQ_RELAX_MAX_S, x[0], x[1], x[2], x[3]);
}

/* ---------------------------------------------------------------- stability */

static int is_stable(const cfg_vehicle *v, const double q[2], double Y0) {
  analytic_equilibrium e;
  analytic_modes md;
  memset(&e, 0, sizeof e);
  e.theta = q[0];
  e.phi = q[1];
  e.Y0 = Y0;
  return analytic_modes_compute(v, &e, &md, NULL) == PX_OK && md.stable;
}

/* ---------------------------------------------------------------- plausibility */

static void check_plausible(const cfg_vehicle *v, analytic_equilibrium *eq) {
  const cfg_station *s = &v->station[0];
  double beta = s->alpha + eq->phi + eq->theta;
  /* arm direction from straight down, wrapped to (-180, 180] deg */
  double from_down = remainder(beta, 2.0 * M_PI) * 180.0 / M_PI;
  int above = cos(beta) < 0.0;
  double phi_deg = eq->phi * 180.0 / M_PI, th_deg = eq->theta * 180.0 / M_PI;
  if (fabs(phi_deg) <= 60.0 && !above) return;
  eq->implausible = 1;
  const char *where = above ? "above the horizontal" : "below the horizontal";
  if (s->k < 1000.0) {
    snprintf(eq->note, sizeof eq->note,
             "torsion_stiffness_Nm_per_rad = %g gives an arm rotation of %.0f deg and a body "
             "pitch of %.1f deg at rest, the arm %.0f deg from straight down (%s), far past any "
             "arm travel; did you mean %g N m/rad (%g kN m/rad, preset paper-knm)?",
             s->k, phi_deg, th_deg, fabs(from_down), where, s->k * 1e3, s->k);
  } else {
    snprintf(eq->note, sizeof eq->note,
             "the station rests with an arm rotation of %.0f deg and a body pitch of %.1f deg, "
             "the arm %.0f deg from straight down (%s), past a plausible arm travel (|phi| <= "
             "60 deg, arm below the horizontal); check torsion_stiffness_Nm_per_rad = %g and "
             "the masses",
             phi_deg, th_deg, fabs(from_down), where, s->k);
  }
}

/* ---------------------------------------------------------------- the solve */

int analytic_equilibrium_solve(const cfg_vehicle *v, double Y0, analytic_equilibrium *eq,
                               px_err *err) {
  if (!v || !eq) return px_errorf(err, PX_EINPUT, "analytic_equilibrium_solve: NULL argument");
  int st = analytic_check_station(v, err);
  if (st != PX_OK) return st;
  if (!isfinite(Y0))
    return px_errorf(err, PX_EINPUT, "analytic_equilibrium_solve: Y0 read %g; accepted: finite",
                     Y0);
  memset(eq, 0, sizeof *eq);
  eq->Y0 = Y0;
  eq->newton_theta = eq->newton_phi = NAN;

  /* plain Newton from rebound: fast, but it may find the saddle */
  double qn[2] = {0.0, 0.0};
  int itn = 0;
  int newton_ok = kin_solve(v, Y0, qn, &itn, NULL) == PX_OK;
  int newton_stable = newton_ok && is_stable(v, qn, Y0);
  if (newton_ok) {
    eq->newton_theta = qn[0];
    eq->newton_phi = qn[1];
  }

  /* the damped release from rebound decides the branch; tighter rest criteria on retries */
  double x[4] = {0.0, 0.0, 0.0, 0.0}, t = 0.0;
  static const double dist_tol[3] = {1e-4, 1e-7, 1e-10}, vel_tol[3] = {1e-3, 1e-6, 1e-9};
  static const double res_tol[3] = {1e-4, 1e-7, 1e-10};
  /* a soft station: the fixed-step RK4 of before (its cost sqrt(kt/m1) is small); a stiff one
   * (a step below EQ_RK4_MIN_STEP): BDF, whose cost does not grow with the stiffness */
  int rk4 = relax_step(v, 2.0 * 2.0 * M_PI * EQ_RELAX_HZ) >= EQ_RK4_MIN_STEP;
  px_err last = {0, ""};
  long steps = 0;
  for (int attempt = 0; attempt < 3; attempt++) {
    st = rk4 ? relax(v, Y0, x, &t, res_tol[attempt], vel_tol[attempt], &steps, err)
             : analytic_release(v, Y0, x, &t, EQ_RELAX_MAX_S, dist_tol[attempt], vel_tol[attempt],
                                &steps, err);
    if (st != PX_OK) return st;
    double q[2];
    int it = 0;
    if (newton_stable && fabs(qn[0] - x[0]) < EQ_SAME_RAD && fabs(qn[1] - x[1]) < EQ_SAME_RAD) {
      q[0] = qn[0];
      q[1] = qn[1];
      it = itn;
      eq->newton_stable = 1;
    } else {
      q[0] = x[0];
      q[1] = x[1];
      if (kin_solve(v, Y0, q, &it, &last) != PX_OK) continue;
      if (fabs(q[0] - x[0]) > 50.0 * EQ_SAME_RAD || fabs(q[1] - x[1]) > 50.0 * EQ_SAME_RAD ||
          !is_stable(v, q, Y0)) {
        px_errorf(&last, PX_ERUN,
                  "equilibrium: Newton from the released state (theta %.6g, phi %.6g rad) "
                  "went to theta %.6g, phi %.6g rad, not a stable rest state nearby",
                  x[0], x[1], q[0], q[1]);
        continue;
      }
    }
    eq->theta = q[0];
    eq->phi = q[1];
    eq->residual_Nm = residual_abs(v, q, Y0);
    eq->residual_rel = eq->residual_Nm / force_ref(v);
    eq->iterations = it;
    eq->stable = 1;
    eq->settle_s = t;
    eq->release_steps = steps;
    check_plausible(v, eq);
    return PX_OK;
  }
  return px_errorf(err, PX_ERUN,
                   "equilibrium: no stable rest state found from rebound (Y0 = %g m) after a "
                   "%.1f s damped release; last: %s",
                   Y0, t, last.msg[0] ? last.msg : "none");
}
