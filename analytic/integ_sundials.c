/* The adaptive integrators: CVODE (BDF with dense Newton, Adams with fixed-point iteration)
 * and ARKODE (ERKStep with the Cash-Karp 6-stage 5(4) table, ARKStep fully implicit with the
 * ARK4(3)6L[2]SA ESDIRK, 6 stages, order 4, stiffly accurate, and dense Newton: a third of
 * the cost of the default SDIRK 5-3-4 here, measured in docs/analytic-integrators.md), for
 *
 *   x = (theta, phi, th', phi'),  x' = (th', phi', q''(q, q', Y(t)))   eq. (1) and (4)
 *
 * Output: the solver is asked for each output time in NORMAL mode; it steps past it and
 * interpolates within its last step (CVodeGetDky / ARKODE's dense output), never beyond.
 * Stops: a stop time at every terrain kink (Y' jumps there), so that no step straddles one.
 * CVODE is reinitialized there, so that no multistep history straddles the jump; the one-step
 * methods go on from the stop without a ReInit (f itself is continuous at a kink, only its
 * time derivative jumps, and a one-step method carries no history across the stop).
 * Unilateral tyre: the contact changes are the roots of g = Y - z1; every solver is
 * reinitialized at each. Vectors: nvector_serial with the kernels of integ_nvec.c.
 */
#include "integ_internal.h"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

enum kind { K_CVODE, K_ERK, K_ARK };
enum adv { ADV_OUT, ADV_TSTOP, ADV_ROOT, ADV_FAIL };

typedef struct solver {
  enum kind kind;
  void *mem;
  SUNContext sctx;
  N_Vector y;
  SUNMatrix A;
  SUNLinearSolver LS;
  SUNNonlinearSolver NLS;
  /* right-hand side data */
  const analytic_fused *p;
  const terrain *tr;
  size_t hint;
  long nrhs;
  const cfg_vehicle *v; /* its recoil loads; NULL when it has none */
  double t_piece;       /* the midpoint of the span to the current stop: the loads' piece */
  /* counters accumulated over reinits (ReInit resets the solvers' own) */
  long base[4];     /* steps, error-test fails, convergence fails, Jacobian evaluations */
  char msg[512];    /* last message of the SUNDIALS error handler */
  double h_natural; /* the step the controller planned at the last output, before a stop time
                       cut one short; 0 until known */
} solver;

/* ---------------------------------------------------------------- callbacks */

static int f_rhs(sunrealtype t, N_Vector y, N_Vector yd, void *user) {
  solver *s = user;
  const double *x = NV_DATA_S(y); /* serial vectors (the installed accessor is unoptimized) */
  double *xd = NV_DATA_S(yd), Y;
  terrain_eval(s->tr, t, &Y, NULL, &s->hint);
  xd[0] = x[2];
  xd[1] = x[3];
  if (s->v)
    integ_accel_q(s->p, x, Y, analytic_recoil_q(s->v, t, s->t_piece, x[0]), xd + 2);
  else
    integ_accel(s->p, x, Y, xd + 2);
  s->nrhs++;
  /* recoverable: the solver retries with a smaller step, then reports the failure */
  return isfinite(xd[2]) && isfinite(xd[3]) ? 0 : 1;
}

static int g_root(sunrealtype t, N_Vector y, sunrealtype *g, void *user) {
  solver *s = user;
  double Y;
  terrain_eval(s->tr, t, &Y, NULL, &s->hint);
  g[0] = Y - integ_z1(s->p, NV_DATA_S(y));
  return 0;
}

/* keeps SUNDIALS off stderr: the message goes into the run's error instead */
static void on_error(int code, const char *module, const char *function, char *msg, void *user) {
  solver *s = user;
  (void)code;
  snprintf(s->msg, sizeof s->msg, "%s.%s: %s", module, function, msg);
}

/* ---------------------------------------------------------------- solver wrapper */

static const char *kind_name(enum kind k) {
  return k == K_CVODE ? "CVODE" : k == K_ERK ? "ARKODE ERKStep" : "ARKODE ARKStep";
}

static void counters(const solver *s, long c[4]) {
  long v[4] = {0, 0, 0, 0};
  switch (s->kind) {
  case K_CVODE:
    CVodeGetNumSteps(s->mem, &v[0]);
    CVodeGetNumErrTestFails(s->mem, &v[1]);
    CVodeGetNumNonlinSolvConvFails(s->mem, &v[2]);
    if (s->LS) CVodeGetNumJacEvals(s->mem, &v[3]);
    break;
  case K_ERK:
    ERKStepGetNumSteps(s->mem, &v[0]);
    ERKStepGetNumErrTestFails(s->mem, &v[1]);
    break;
  case K_ARK:
    ARKStepGetNumSteps(s->mem, &v[0]);
    ARKStepGetNumErrTestFails(s->mem, &v[1]);
    ARKStepGetNumNonlinSolvConvFails(s->mem, &v[2]);
    ARKStepGetNumJacEvals(s->mem, &v[3]);
    break;
  }
  memcpy(c, v, sizeof v);
}

/* Setup status check: names the call that failed. */
#define TRY(call)                                                                                  \
  do {                                                                                             \
    int flag_ = (call);                                                                            \
    if (flag_ < 0) {                                                                               \
      rc = px_errorf(err, PX_ERUN, "analytic: %s setup failed in %s (flag %d): %s",                \
                     kind_name(s->kind), #call, flag_, s->msg[0] ? s->msg : "no message");         \
      goto cleanup;                                                                                \
    }                                                                                              \
  } while (0)

#define TRYPTR(ptr, call)                                                                          \
  do {                                                                                             \
    if (!((ptr) = (call))) {                                                                       \
      rc = px_errorf(err, PX_ERUN, "analytic: %s setup failed in %s (out of memory?)",             \
                     kind_name(s->kind), #call);                                                   \
      goto cleanup;                                                                                \
    }                                                                                              \
  } while (0)

static void solver_free(solver *s) {
  if (s->mem) {
    if (s->kind == K_CVODE)
      CVodeFree(&s->mem);
    else if (s->kind == K_ERK)
      ERKStepFree(&s->mem);
    else
      ARKStepFree(&s->mem);
  }
  if (s->LS) SUNLinSolFree(s->LS);
  if (s->A) SUNMatDestroy(s->A);
  if (s->NLS) SUNNonlinSolFree(s->NLS);
  if (s->y) N_VDestroy(s->y);
  if (s->sctx) SUNContext_Free(&s->sctx);
  s->mem = NULL;
  s->LS = NULL;
  s->A = NULL;
  s->NLS = NULL;
  s->y = NULL;
}

static int solver_create(solver *s, const integ_run *r, const double x0[4], px_err *err) {
  int rc = PX_OK;
  const cfg_analytic *a = &r->c->analytic;
  cfg_integrator in = a->integrator;
  s->kind = in == CFG_INT_ARKODE_ERK ? K_ERK : in == CFG_INT_ARKODE_DIRK ? K_ARK : K_CVODE;
  if (SUNContext_Create(NULL, &s->sctx) != 0) {
    s->sctx = NULL;
    return px_errorf(err, PX_ERUN, "analytic: SUNContext_Create failed");
  }
  TRYPTR(s->y, N_VNew_Serial(4, s->sctx));
  /* clones inherit the operations table */
  if (r->o.nvec_ops >= 1) TRY(N_VEnableFusedOps_Serial(s->y, SUNTRUE));
  if (r->o.nvec_ops >= 2) integ_nvec_fast(s->y);
  memcpy(N_VGetArrayPointer(s->y), x0, 4 * sizeof *x0);
  int unilateral = r->p.unilateral;
  if (s->kind == K_CVODE) {
    int bdf = in == CFG_INT_CVODE_BDF;
    TRYPTR(s->mem, CVodeCreate(bdf ? CV_BDF : CV_ADAMS, s->sctx));
    TRY(CVodeSetErrHandlerFn(s->mem, on_error, s));
    TRY(CVodeInit(s->mem, f_rhs, 0.0, s->y));
    TRY(CVodeSetUserData(s->mem, s));
    TRY(CVodeSStolerances(s->mem, a->rtol, a->atol));
    TRY(CVodeSetMaxStep(s->mem, a->max_step_s));
    TRY(CVodeSetMaxNumSteps(s->mem, r->o.max_num_steps));
    if (bdf || r->o.adams_newton) {
      TRYPTR(s->A, SUNDenseMatrix(4, 4, s->sctx));
      TRYPTR(s->LS, SUNLinSol_Dense(s->y, s->A, s->sctx));
      TRY(CVodeSetLinearSolver(s->mem, s->LS, s->A));
    } else {
      TRYPTR(s->NLS, SUNNonlinSol_FixedPoint(s->y, 0, s->sctx));
      TRY(CVodeSetNonlinearSolver(s->mem, s->NLS));
    }
    if (unilateral) TRY(CVodeRootInit(s->mem, 1, g_root));
  } else if (s->kind == K_ERK) {
    TRYPTR(s->mem, ERKStepCreate(f_rhs, 0.0, s->y, s->sctx));
    TRY(ERKStepSetErrHandlerFn(s->mem, on_error, s));
    TRY(ERKStepSetUserData(s->mem, s));
    TRY(ERKStepSStolerances(s->mem, a->rtol, a->atol));
    TRY(ERKStepSetTableNum(s->mem, (ARKODE_ERKTableID)r->o.erk_table));
    TRY(ERKStepSetMaxStep(s->mem, a->max_step_s));
    TRY(ERKStepSetMaxNumSteps(s->mem, r->o.max_num_steps));
    if (unilateral) TRY(ERKStepRootInit(s->mem, 1, g_root));
  } else {
    TRYPTR(s->mem, ARKStepCreate(NULL, f_rhs, 0.0, s->y, s->sctx));
    TRY(ARKStepSetErrHandlerFn(s->mem, on_error, s));
    TRY(ARKStepSetUserData(s->mem, s));
    TRY(ARKStepSStolerances(s->mem, a->rtol, a->atol));
    TRY(ARKStepSetTableNum(s->mem, (ARKODE_DIRKTableID)r->o.dirk_table, ARKODE_ERK_NONE));
    TRYPTR(s->A, SUNDenseMatrix(4, 4, s->sctx));
    TRYPTR(s->LS, SUNLinSol_Dense(s->y, s->A, s->sctx));
    TRY(ARKStepSetLinearSolver(s->mem, s->LS, s->A));
    TRY(ARKStepSetMaxStep(s->mem, a->max_step_s));
    TRY(ARKStepSetMaxNumSteps(s->mem, r->o.max_num_steps));
    if (unilateral) TRY(ARKStepRootInit(s->mem, 1, g_root));
  }
  return PX_OK;
cleanup:
  return rc;
}

static int set_stop(solver *s, double tstop) {
  if (s->kind == K_CVODE) return CVodeSetStopTime(s->mem, tstop);
  if (s->kind == K_ERK) return ERKStepSetStopTime(s->mem, tstop);
  return ARKStepSetStopTime(s->mem, tstop);
}

/* Restarts at (t, y): the counters the solver resets are carried over. With keep_step the first
 * step after the restart is the last accepted one, so that the solver neither estimates an
 * initial step (several right-hand sides) nor ramps up from a tiny one. */
static int reinit(solver *s, double t, int keep_step) {
  long before[4], after[4];
  counters(s, before);
  double h = 0.0;
  int flag = 0;
  if (keep_step == 1) {
    if (s->kind == K_CVODE)
      flag = CVodeGetLastStep(s->mem, &h);
    else if (s->kind == K_ERK)
      flag = ERKStepGetLastStep(s->mem, &h);
    else
      flag = ARKStepGetLastStep(s->mem, &h);
    if (flag < 0) return flag;
  } else if (keep_step == 3) {
    h = s->h_natural;
  } else if (keep_step == 2) {
    if (s->kind == K_CVODE)
      flag = CVodeGetCurrentStep(s->mem, &h);
    else if (s->kind == K_ERK)
      flag = ERKStepGetCurrentStep(s->mem, &h);
    else
      flag = ARKStepGetCurrentStep(s->mem, &h);
    if (flag < 0) return flag;
  }
  if (s->kind == K_CVODE)
    flag = CVodeReInit(s->mem, t, s->y);
  else if (s->kind == K_ERK)
    flag = ERKStepReInit(s->mem, f_rhs, t, s->y);
  else
    flag = ARKStepReInit(s->mem, NULL, f_rhs, t, s->y);
  if (flag >= 0 && h > 0.0) {
    if (s->kind == K_CVODE)
      flag = CVodeSetInitStep(s->mem, h);
    else if (s->kind == K_ERK)
      flag = ERKStepSetInitStep(s->mem, h);
    else
      flag = ARKStepSetInitStep(s->mem, h);
  }
  counters(s, after);
  for (int i = 0; i < 4; i++)
    s->base[i] += before[i] - after[i];
  return flag;
}

static enum adv advance(solver *s, double tout, double *tret, int *flag) {
  *flag = -99;
  *tret = NAN;
  switch (s->kind) {
  case K_CVODE:
    *flag = CVode(s->mem, tout, s->y, tret, CV_NORMAL);
    if (*flag == CV_SUCCESS) return ADV_OUT;
    if (*flag == CV_TSTOP_RETURN) return ADV_TSTOP;
    if (*flag == CV_ROOT_RETURN) return ADV_ROOT;
    break;
  case K_ERK:
    *flag = ERKStepEvolve(s->mem, tout, s->y, tret, ARK_NORMAL);
    break;
  case K_ARK:
    *flag = ARKStepEvolve(s->mem, tout, s->y, tret, ARK_NORMAL);
    break;
  }
  if (s->kind != K_CVODE) {
    if (*flag == ARK_SUCCESS) return ADV_OUT;
    if (*flag == ARK_TSTOP_RETURN) return ADV_TSTOP;
    if (*flag == ARK_ROOT_RETURN) return ADV_ROOT;
  }
  return ADV_FAIL;
}

static const char *hint_for(const char *flagname) {
  if (strstr(flagname, "TOO_MUCH_WORK"))
    return "the step budget between two stops ran out: loosen [analytic] rtol, or check that "
           "the parameters make the station stand (torsion_stiffness_Nm_per_rad in N m/rad)";
  if (strstr(flagname, "TOO_MUCH_ACC"))
    return "rtol/atol are below what double precision can deliver: raise [analytic] rtol or "
           "atol";
  if (strstr(flagname, "RHSFUNC") || strstr(flagname, "RHS"))
    return "q'' went non-finite: a station parameter may be NaN or zero (I, m1, Lt), or the "
           "motion ran away";
  if (strstr(flagname, "ERR_FAIL") || strstr(flagname, "CONV_FAIL"))
    return "the solver could not keep the error in bounds: try cvode-bdf, a smaller "
           "[analytic] max_step_s, or check the terrain for steps";
  return "see the SUNDIALS message above; try another [analytic] integrator";
}

static char *flag_name(enum kind k, int flag) {
  if (k == K_CVODE) return CVodeGetReturnFlagName(flag);
  if (k == K_ERK) return ERKStepGetReturnFlagName(flag);
  return ARKStepGetReturnFlagName(flag);
}

static int fail(solver *s, int flag, double t, px_err *err) {
  char *name = flag_name(s->kind, flag);
  const double *x = N_VGetArrayPointer(s->y);
  int rc = px_errorf(err, PX_ERUN,
                     "analytic: %s failed at t = %.9g s (%s): theta = %.9g rad, phi = %.9g rad; "
                     "hint: %s [%s]",
                     kind_name(s->kind), t, name ? name : "unknown flag", x[0], x[1],
                     hint_for(name ? name : ""), s->msg[0] ? s->msg : "no solver message");
  free(name);
  return rc;
}

/* ---------------------------------------------------------------- the loop */

int integ_sundials(integ_run *r, const double x0[4], px_err *err) {
  solver sv, *s = &sv;
  long roots = 0, restarts = 0;
  memset(s, 0, sizeof *s);
  s->p = &r->p;
  s->tr = r->tr;
  s->v = r->c->vehicle.nload > 0 ? &r->c->vehicle : NULL;
  int rc = solver_create(s, r, x0, err);
  if (rc) goto cleanup;

  double t = 0.0, tend = integ_tout(r, r->N), stop = NAN;
  double kink = integ_next_kink(r, 0.0);
  long k = 1;
  while (k <= r->N) {
    double tout = integ_tout(r, k);
    double want = kink < tend ? kink : tend;
    if (r->o.stop_at_outputs && tout < want) want = tout;
    if (want != stop) {
      int flag = set_stop(s, want);
      if (flag < 0) {
        rc = fail(s, flag, t, err);
        goto cleanup;
      }
      stop = want;
      s->t_piece = 0.5 * (t + want); /* no step passes a stop, and every corner is one */
    }
    double tret;
    int flag;
    enum adv a = advance(s, tout, &tret, &flag);
    const double *x = N_VGetArrayPointer(s->y);
    if (a == ADV_FAIL) {
      rc = fail(s, flag, tret, err);
      goto cleanup;
    }
    if (!(isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]) && isfinite(x[3]))) {
      rc = px_errorf(err, PX_ERUN,
                     "analytic: %s state went non-finite at t = %.9g s; hint: a station "
                     "parameter may be NaN, or the motion ran away",
                     kind_name(s->kind), tret);
      goto cleanup;
    }
    t = tret;
    if (a == ADV_OUT) {
      double hc = 0.0;
      if (s->kind == K_CVODE)
        CVodeGetCurrentStep(s->mem, &hc);
      else if (s->kind == K_ERK)
        ERKStepGetCurrentStep(s->mem, &hc);
      else
        ARKStepGetCurrentStep(s->mem, &hc);
      s->h_natural = hc;
    }
    int at_out = a == ADV_OUT || fabs(tret - tout) <= INTEG_KINK_EPS_S;
    if (at_out) {
      rc = integ_emit(r, tout, x);
      if (rc) {
        px_errorf(err, rc, "analytic: the trace sink stopped the run at t = %.9g s (status %d%s%s)",
                  tout, rc, trace_sink_why()[0] ? ": " : "", trace_sink_why());
        goto cleanup;
      }
      k++;
    }
    int restart = 0;
    if (a == ADV_ROOT) {
      roots++;
      restart = 2;
    }
    if (a == ADV_TSTOP || tret >= kink - INTEG_KINK_EPS_S) {
      if (tret >= kink - INTEG_KINK_EPS_S) {
        kink = integ_next_kink(r, tret);
        if (!restart) restart = 1;
      }
      stop = NAN; /* the solvers disable a stop time once it is reached */
    }
    /* a one-step method needs no ReInit at a kink (f is continuous there); a root and the
       multistep history always get one, and so does every stop of a run with a recoil pulse,
       whose force drops at its end: ARKODE would start the next step from the right-hand side
       it evaluated at the stop with the piece before it */
    if (restart == 1 && s->kind != K_CVODE && !r->o.kink_reinit && !s->v) {
      restarts++;
    } else if (restart && k <= r->N) {
      int f2 = reinit(s, tret, r->o.restart_step);
      if (f2 < 0) {
        rc = fail(s, f2, tret, err);
        goto cleanup;
      }
      restarts++;
      stop = NAN;
    }
  }

cleanup:
  if (s->mem) {
    long c[4];
    counters(s, c);
    r->st->steps = s->base[0] + c[0];
    r->st->err_fails = s->base[1] + c[1];
    r->st->conv_fails = s->base[2] + c[2];
    r->st->jac_evals = s->base[3] + c[3];
    r->st->rhs_evals = s->nrhs;
    r->st->root_events = roots;
    r->st->restarts = restarts;
  }
  solver_free(s);
  return rc;
}
