/* The station assembled in ODE: two bodies, two hinges, gravity, the torsion bar and the tyre.
 *
 *   hull: mass m at (L/2, 0, 0), I_cm,y = I - m (L/2)^2, hinge to the world at O, axis -y
 *   arm:  mass m1 at W = (L + Lt sin alpha, 0, -d - Lt cos alpha), hinge to the hull at
 *         P = (L, 0, -d), axis -y
 *   forces before every step n (time t_n = t0 + n h, state x_n):
 *     arm hinge torque  -(k phi_n + ct phi'_n)             (dJointAddHingeTorque)
 *     tyre force at W   kt (Y(t_n) - z1_n) e_z, z1 = W_z - W_z,rebound (max(0, .) if unilateral)
 *     gravity           (0, 0, -g) per unit mass            (dWorldSetGravity)
 *
 * With a crane payload ([payload], issue 22) a third body:
 *   payload: mass m_p, inertia MBD_PAYLOAD_INERTIA about its centre, at B + (0, 0, -l) in the
 *         rebound pose (B = (b_x, 0, b_z) the boom tip), hinged to the hull at B, axis -y: a
 *         rigid cable; its absolute angle is psi, the hinge's angle psi - theta
 *     sheave torque   -c_psi (psi' - theta') on the payload, its reaction on the hull
 *                     (dJointAddHingeTorque on the payload's hinge: a torque pair)
 *
 * ODE's dError exits and its dDebug aborts after calling the installed handler, so the
 * handlers installed here never return: they record ODE's message and siglongjmp back into
 * mbd__guard, which marks the station failed and returns PX_ERUN.
 */
#include "mbd_internal.h"
#include "vehicle.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- ODE handlers */

typedef struct guard_ctx {
  sigjmp_buf env;
  char msg[512];
} guard_ctx;

static _Thread_local guard_ctx *g_guard;  /* innermost active guard of this thread */
static _Thread_local char g_lastmsg[512]; /* last dMessage (warnings) */
static int g_refs;                        /* live stations; handlers installed while > 0 */
static dMessageFunction *g_old_err, *g_old_dbg, *g_old_msg;

static void on_fatal(int num, const char *msg, va_list ap) {
  char buf[400];
  vsnprintf(buf, sizeof buf, msg, ap);
  if (g_guard) {
    snprintf(g_guard->msg, sizeof g_guard->msg, "ODE error %d: %s", num, buf);
    siglongjmp(g_guard->env, 1);
  }
  /* outside a guard there is nothing to return to; remember it (ODE will exit) */
  snprintf(g_lastmsg, sizeof g_lastmsg, "ODE error %d outside a guard: %s", num, buf);
}

static void on_message(int num, const char *msg, va_list ap) {
  char buf[400];
  vsnprintf(buf, sizeof buf, msg, ap);
  snprintf(g_lastmsg, sizeof g_lastmsg, "ODE message %d: %s", num, buf);
}

int mbd__guard(mbd_station *s, int (*fn)(mbd_station *, void *), void *arg, px_err *err) {
  if (s->failed)
    return px_errorf(err, PX_ERUN, "mbd: the station is unusable after an engine error: %s",
                     s->odemsg);
  guard_ctx ctx;
  guard_ctx *prev = g_guard;
  ctx.msg[0] = '\0';
  if (sigsetjmp(ctx.env, 0) != 0) {
    g_guard = prev;
    s->failed = 1;
    s->torn = s->stepping; /* a jump out of a step leaves ODE's step state half done */
    s->stepping = 0;
    snprintf(s->odemsg, sizeof s->odemsg, "%s", ctx.msg);
    double x[4];
    mbd_coords(s, x);
    return px_errorf(err, PX_ERUN,
                     "mbd: the engine failed at t = %.9g s (theta = %.6g rad, phi = %.6g rad, "
                     "theta_dot = %.6g rad/s, phi_dot = %.6g rad/s): %s; reduce step_s (now %g "
                     "s) or use stepper = world",
                     mbd_time(s), x[0], x[1], x[2], x[3], ctx.msg, s->e.step_s);
  }
  g_guard = &ctx;
  int rc = fn(s, arg);
  g_guard = prev;
  return rc;
}

/* ---------------------------------------------------------------- assembly */

/* Every value the engine reads, against the key table's ranges (config's one source of truth
 * for them), for a caller that fills a cfg_config by hand; plus the one bound that joins two
 * keys: the hull's inertia about its centre of mass must be positive. */
static int check_input(const cfg_config *c, px_err *err) {
  /* [station] and the loads this engine applies (the crane payload, a recoil pulse): config's
     own check */
  int rc0 = cfg_check_vehicle_applying("mbd", &c->vehicle, CFG_LOADS_CRANE | CFG_LOADS_RECOIL, err);
  if (rc0 == PX_OK) rc0 = cfg_check_loads_run("mbd", &c->vehicle, &c->run, err); /* [recoil] */
  if (rc0 != PX_OK) return rc0;
  const cfg_mbd *e = &c->mbd;
  static const char *const mbd_keys[] = {
      "step_s", "quick_iterations", "quick_sor",    "erp",
      "cfm",    "settle_tol_rad",   "settle_max_s", "arm_inertia_kgm2"};
  const double mbd_vals[] = {
      e->step_s, (double)e->quick_iterations, e->quick_sor,    e->erp,
      e->cfm,    e->settle_tol_rad,           e->settle_max_s, e->arm_inertia_kgm2};
  for (size_t i = 0; i < sizeof mbd_keys / sizeof mbd_keys[0]; i++) {
    int rc = cfg_check_number("mbd", "mbd", mbd_keys[i], mbd_vals[i], err);
    if (rc != PX_OK) return rc;
  }
  return PX_OK;
}

/* The payload's rotary inertia about its own centre, kg m^2: a near point mass (the analytic
 * model's is 0). It adds J psi'^2 / 2 to the energy, 1e-3 / (m_p l^2) of the payload's own
 * (5e-7 for paper-payload): far below the gates. */
#define MBD_PAYLOAD_INERTIA 1e-3

/* the crane payload, when the vehicle has one: its body at B + (0, 0, -l) in the rebound pose
 * (the cable hanging, psi = 0) and its hinge to the hull at B */
static void payload_assemble(mbd_station *s) {
  const cfg_ext_load *pl = cfg_vehicle_payload(&s->v);
  if (!pl) return;
  dMass mp;
  double j = MBD_PAYLOAD_INERTIA;
  dMassSetParameters(&mp, pl->u.crane.mass_kg, 0, 0, 0, j, j, j, 0, 0, 0);
  s->load = dBodyCreate(s->world);
  dBodySetMass(s->load, &mp);
  dBodySetPosition(s->load, pl->x_m, 0, pl->z_m - pl->u.crane.cable_m);
  s->hinge_b = dJointCreateHinge(s->world, 0);
  dJointAttach(s->hinge_b, s->load, s->hull); /* angle and torque: payload relative to hull */
  dJointSetHingeAnchor(s->hinge_b, pl->x_m, 0, pl->z_m);
  dJointSetHingeAxis(s->hinge_b, 0, -1, 0);
  s->psi = s->raw_psi = 0.0;
  s->nbody = 3;
}

static int assemble(mbd_station *s, void *arg) {
  (void)arg;
  const cfg_station *p = &s->v.station[0];
  s->world = dWorldCreate();
  dWorldSetGravity(s->world, 0, 0, -s->v.g);
  dWorldSetERP(s->world, s->e.erp);
  dWorldSetCFM(s->world, s->e.cfm);
  dWorldSetQuickStepNumIterations(s->world, s->e.quick_iterations);
  dWorldSetQuickStepW(s->world, s->e.quick_sor);

  /* hull: pitch inertia about its own centre of mass by parallel axes; a box-like hull has
   * about the same inertia in yaw and a quarter of it in roll (never excited: it stays planar) */
  dMass mh;
  const cfg_hull *h = &s->v.hull;
  double ic = h->I - h->m * 0.25 * p->L * p->L;
  dMassSetParameters(&mh, h->m, 0, 0, 0, 0.25 * ic, ic, ic, 0, 0, 0);
  s->hull = dBodyCreate(s->world);
  dBodySetMass(s->hull, &mh);
  dBodySetPosition(s->hull, 0.5 * p->L, 0, 0);

  /* arm + wheel: the unsprung mass at the wheel centre with a small rotary inertia */
  dMass ma;
  double ia = s->e.arm_inertia_kgm2;
  dMassSetParameters(&ma, p->m1, 0, 0, 0, ia, ia, ia, 0, 0, 0);
  s->w_reb[0] = p->L + p->Lt * sin(p->alpha);
  s->w_reb[1] = 0.0;
  s->w_reb[2] = -p->d - p->Lt * cos(p->alpha);
  s->arm = dBodyCreate(s->world);
  dBodySetMass(s->arm, &ma);
  dBodySetPosition(s->arm, s->w_reb[0], s->w_reb[1], s->w_reb[2]);

  /* axis -y: counter-clockwise in x-z (z up) is positive, as theta and phi are */
  s->hinge_o = dJointCreateHinge(s->world, 0);
  dJointAttach(s->hinge_o, s->hull, 0);
  dJointSetHingeAnchor(s->hinge_o, 0, 0, 0);
  dJointSetHingeAxis(s->hinge_o, 0, -1, 0);
  s->hinge_p = dJointCreateHinge(s->world, 0);
  dJointAttach(s->hinge_p, s->arm, s->hull); /* angle and torque: arm relative to hull */
  dJointSetHingeAnchor(s->hinge_p, p->L, 0, -p->d);
  dJointSetHingeAxis(s->hinge_p, 0, -1, 0);

  mbd__strut_build(s); /* station.suspension = hydrogas: the strut's anchors (strut.c) */

  s->theta = s->phi = s->raw_theta = s->raw_phi = 0.0;
  s->nbody = 2;
  payload_assemble(s);
  return PX_OK;
}

int mbd_create(const cfg_config *c, const terrain *tr, mbd_station **out, px_err *err) {
  if (!out) return px_errorf(err, PX_EINPUT, "mbd_create: out is NULL");
  *out = NULL;
  if (!c || !tr) return px_errorf(err, PX_EINPUT, "mbd_create: config or terrain is NULL");
  if (!tr->x || !tr->z || tr->n < 2)
    return px_errorf(err, PX_EINPUT, "mbd_create: terrain has %zu samples; accepted: >= 2", tr->n);
  int rc = check_input(c, err);
  if (rc != PX_OK) return rc;

  mbd_station *s = calloc(1, sizeof *s);
  if (!s) return px_errorf(err, PX_ERUN, "mbd_create: out of memory");
  s->v = c->vehicle;
  s->e = c->mbd;
  s->tr = tr;
  if (!dInitODE2(0)) {
    free(s);
    return px_errorf(err, PX_ERUN, "mbd_create: dInitODE2 failed");
  }
  if (g_refs++ == 0) {
    g_old_err = dGetErrorHandler();
    g_old_dbg = dGetDebugHandler();
    g_old_msg = dGetMessageHandler();
    dSetErrorHandler(on_fatal);
    dSetDebugHandler(on_fatal);
    dSetMessageHandler(on_message);
  }
  rc = mbd__guard(s, assemble, NULL, err);
  if (rc != PX_OK) {
    mbd_free(s);
    return rc;
  }
  *out = s;
  return PX_OK;
}

void mbd_free(mbd_station *s) {
  if (!s) return;
  /* after an engine error that jumped out of the middle of a step, tearing the world down
     fails ODE's own assertions ("m_job_list == NULL"), printed raw and
     aborting. Its memory is left to the process (the engine runs in a child that ends). */
  int torn = s->torn;
  if (s->world && !torn) dWorldDestroy(s->world); /* destroys the bodies and joints with it */
  if (!torn) dCloseODE();
  if (--g_refs == 0) {
    dSetErrorHandler(g_old_err);
    dSetDebugHandler(g_old_dbg);
    dSetMessageHandler(g_old_msg);
  }
  free(s);
}

/* ---------------------------------------------------------------- stepping */

static double wrap_pi(double a) {
  while (a > M_PI)
    a -= 2.0 * M_PI;
  while (a < -M_PI)
    a += 2.0 * M_PI;
  return a;
}

/* The motion is planar about y, so each body's rotation is R = [[c 0 -s] [0 1 0] [s 0 c]] with
 * a its angle counter-clockwise in x-z: a = atan2(R20, R00). This reads the same angles as
 * dJointGetHingeAngle at a third of the cost (checked every 64 steps in joint_check). */
static double planar_angle(dBodyID b) {
  const dReal *R = dBodyGetRotation(b);
  return atan2(R[8], R[0]);
}

void mbd__update_angles(mbd_station *s) {
  double a = planar_angle(s->hull), b = wrap_pi(planar_angle(s->arm) - a);
  s->theta += wrap_pi(a - s->raw_theta);
  s->phi += wrap_pi(b - s->raw_phi);
  s->raw_theta = a;
  s->raw_phi = b;
  if (s->load) { /* psi is absolute: the payload body's own planar angle */
    double c = planar_angle(s->load);
    s->psi += wrap_pi(c - s->raw_psi);
    s->raw_psi = c;
  }
}

int mbd__body_ids(const mbd_station *s, dBodyID b[MBD_NBODY_MAX]) {
  b[0] = s->hull;
  b[1] = s->arm;
  b[2] = s->load;
  return s->nbody;
}

static int runaway(const mbd_station *s) {
  const dReal *v[4] = {dBodyGetPosition(s->hull), dBodyGetPosition(s->arm),
                       dBodyGetAngularVel(s->hull), dBodyGetAngularVel(s->arm)};
  for (int i = 0; i < 4; i++) {
    double a2 = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    /* positions within 1 km, spin below 1e4 rad/s; NaN fails the comparison */
    if (!(a2 < (i < 2 ? 1e6 : 1e8))) return 1;
  }
  if (!(fabs(s->theta) < 2.0 * M_PI) || !isfinite(s->phi)) return 1;
  return 0;
}

/* every 64 steps: the pivot still joined (1 cm) and the motion still planar (the joints'
 * own angles agree with the planar readings to 1e-6 rad) */
static int joint_check(const mbd_station *s) {
  dVector3 a, b;
  dJointGetHingeAnchor(s->hinge_p, a);
  dJointGetHingeAnchor2(s->hinge_p, b);
  double d2 =
      (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
  if (!(d2 < 1e-4)) return 1;
  double e1 = wrap_pi(dJointGetHingeAngle(s->hinge_o) - s->raw_theta);
  double e2 = wrap_pi(dJointGetHingeAngle(s->hinge_p) - s->raw_phi);
  return !(fabs(e1) < 1e-6 && fabs(e2) < 1e-6);
}

/* The recoil pulses on the hull body for the step [t, t + h] (docs/model.md, "Weapon
 * recoil"): F = -F_R (the bore's direction in the world) at the trunnion's world position, by
 * the hull body's own pose (the body frame is the rebound pose's world frame, origin at the
 * centre of mass (L/2, 0, 0)). The engine holds a force over its step as one kick h F, so F_R
 * is the pulse's exact mean over the span that kick stands for (vehicle_recoil_impulse_to):
 * [t, t + h] in the fixed run (v+ = v + h a(t)), [t - h/2, t + h/2] in the centred adaptive
 * run, whose velocities live at the half steps. So the impulse is exact in both, whatever the
 * step; the value at t instead lost peak h / 2 at the drop in the centred run (models_recoil:
 * -0.18 % of the impulse's moment at h = 3.3 us). Not while settling. */
static void add_recoil(mbd_station *s, double t, double h) {
  double a = s->centred ? t - 0.5 * h : t, b = a + h;
  for (int i = 0; i < s->v.nload; i++) {
    const cfg_ext_load *l = &s->v.load[i];
    if (l->kind != CFG_LOAD_RECOIL_PULSE) continue;
    double F = (vehicle_recoil_impulse_to(l, b) - vehicle_recoil_impulse_to(l, a)) / h;
    if (F == 0.0) continue;
    dVector3 at, dir;
    double e = l->u.recoil.elevation_rad;
    dBodyGetRelPointPos(s->hull, l->x_m - 0.5 * s->v.station[0].L, 0, l->z_m, at);
    dBodyVectorToWorld(s->hull, cos(e), 0, sin(e), dir);
    dBodyAddForceAtPos(s->hull, -F * dir[0], -F * dir[1], -F * dir[2], at[0], at[1], at[2]);
  }
}

int mbd__step_h(mbd_station *s, double t, double h, px_err *err) {
  const cfg_station *p = &s->v.station[0];
  double Y;
  if (s->hold_y)
    Y = s->y0;
  else
    terrain_eval(s->tr, t, &Y, NULL, &s->hint);

  /* torsion bar and damper on the arm (reaction on the hull), from the state at t */
  double vb[MBD_NBODY_MAX][6];
  if (s->centred) mbd__restagger(s, h, vb);
  double phid = dJointGetHingeAngleRate(s->hinge_p), thd = 0.0;
  double phic = phid; /* the rate the damper sees */
  if (s->centred) {   /* the rate at t: the engine's is half the previous step earlier */
    thd = dJointGetHingeAngleRate(s->hinge_o);
    phic = phid + 0.5 * s->last_h * s->last_a[1];
  }
  if (s->strut) /* or the hydro-gas strut in the bar's place, between its anchors */
    mbd__strut_apply(s);
  else
    dJointAddHingeTorque(s->hinge_p, vehicle_torsion_torque(p->k, p->ct, s->phi, phic));

  /* tyre: vertical spring between the wheel centre and the ground under it */
  double z1 = dBodyGetPosition(s->arm)[2] - s->w_reb[2];
  double F = vehicle_tire_force(p->kt, p->tire, Y - z1);
  dBodyAddForce(s->arm, 0, 0, F);
  if (s->v.nload > 0 && !s->hold_y) add_recoil(s, t, h);

  /* the sheave: -c_psi (psi' - theta') on the payload, its reaction on the hull */
  if (s->load)
    dJointAddHingeTorque(s->hinge_b, -cfg_vehicle_payload(&s->v)->u.crane.damping_Nms *
                                         dJointGetHingeAngleRate(s->hinge_b));

  s->stepping = 1;
  int ok =
      s->e.stepper == CFG_STEPPER_QUICK ? dWorldQuickStep(s->world, h) : dWorldStep(s->world, h);
  s->stepping = 0;
  s->n++;
  if (!ok) {
    s->failed = 1;
    snprintf(s->odemsg, sizeof s->odemsg, "the step could not allocate its memory");
    return px_errorf(err, PX_ERUN, "mbd: the engine step failed at t = %.9g s (out of memory)", t);
  }
  if (s->var_time) s->t = t + h;
  if (s->centred) {
    s->last_a[0] = (dJointGetHingeAngleRate(s->hinge_o) - thd) / h;
    s->last_a[1] = (dJointGetHingeAngleRate(s->hinge_p) - phid) / h;
    s->last_h = h;
    dBodyID b[MBD_NBODY_MAX];
    int nb = mbd__body_ids(s, b);
    for (int i = 0; i < nb; i++) {
      const dReal *v = dBodyGetLinearVel(b[i]), *w = dBodyGetAngularVel(b[i]);
      for (int j = 0; j < 3; j++) {
        s->last_ab[i][j] = (v[j] - vb[i][j]) / h;
        s->last_ab[i][3 + j] = (w[j] - vb[i][3 + j]) / h;
      }
    }
  }
  mbd__update_angles(s);
  if (runaway(s) || ((s->n & 63) == 0 && joint_check(s))) {
    double x[4];
    mbd_coords(s, x);
    return px_errorf(err, PX_ERUN,
                     "mbd: the state ran away at t = %.9g s (theta = %.6g rad, phi = %.6g rad, "
                     "theta_dot = %.6g rad/s, phi_dot = %.6g rad/s): reduce step_s (now %g s)",
                     mbd_time(s), x[0], x[1], x[2], x[3], h);
  }
  return PX_OK;
}

/* A centred (adaptive) run: the engine's velocities lie half the previous step h_p before the
 * step's start (v+ = v + h a, x+ = x + h v+ is the leapfrog with v at the half steps). Before
 * a step of another size h they are moved to half of h before it, v += (h_p - h) / 2 a_p with
 * the previous step's body accelerations, so that the next positions stay centred. vb gets the
 * velocities the step starts from. */
void mbd__restagger(mbd_station *s, double h, double vb[MBD_NBODY_MAX][6]) {
  dBodyID b[MBD_NBODY_MAX];
  int nb = mbd__body_ids(s, b);
  double d = s->last_h > 0 && h != s->last_h ? 0.5 * (s->last_h - h) : 0.0;
  for (int i = 0; i < nb; i++) {
    const dReal *v = dBodyGetLinearVel(b[i]), *w = dBodyGetAngularVel(b[i]);
    for (int j = 0; j < 3; j++) {
      vb[i][j] = v[j] + d * s->last_ab[i][j];
      vb[i][3 + j] = w[j] + d * s->last_ab[i][3 + j];
    }
    if (d != 0.0) {
      dBodySetLinearVel(b[i], vb[i][0], vb[i][1], vb[i][2]);
      dBodySetAngularVel(b[i], vb[i][3], vb[i][4], vb[i][5]);
    }
  }
  if (d != 0.0) s->last_h = h;
}

int mbd__step(mbd_station *s, px_err *err) {
  double h = s->e.step_s;
  return mbd__step_h(s, s->t0 + (double)s->n * h, h, err);
}

void mbd__save(const mbd_station *s, mbd_snap *o) {
  dBodyID b[MBD_NBODY_MAX];
  int nb = mbd__body_ids(s, b);
  for (int i = 0; i < nb; i++) {
    memcpy(o->p[i], dBodyGetPosition(b[i]), sizeof o->p[i]);
    memcpy(o->q[i], dBodyGetQuaternion(b[i]), sizeof o->q[i]);
    memcpy(o->v[i], dBodyGetLinearVel(b[i]), sizeof o->v[i]);
    memcpy(o->w[i], dBodyGetAngularVel(b[i]), sizeof o->w[i]);
  }
  o->theta = s->theta;
  o->phi = s->phi;
  o->raw_theta = s->raw_theta;
  o->raw_phi = s->raw_phi;
  o->psi = s->psi;
  o->raw_psi = s->raw_psi;
  o->t = s->t;
  o->hint = s->hint;
  o->last_a[0] = s->last_a[0];
  o->last_a[1] = s->last_a[1];
  o->last_h = s->last_h;
  memcpy(o->last_ab, s->last_ab, sizeof o->last_ab);
}

void mbd__restore(mbd_station *s, const mbd_snap *o) {
  dBodyID b[MBD_NBODY_MAX];
  int nb = mbd__body_ids(s, b);
  for (int i = 0; i < nb; i++) {
    dBodySetPosition(b[i], o->p[i][0], o->p[i][1], o->p[i][2]);
    dBodySetQuaternion(b[i], o->q[i]);
    dBodySetLinearVel(b[i], o->v[i][0], o->v[i][1], o->v[i][2]);
    dBodySetAngularVel(b[i], o->w[i][0], o->w[i][1], o->w[i][2]);
  }
  s->theta = o->theta;
  s->phi = o->phi;
  s->raw_theta = o->raw_theta;
  s->raw_phi = o->raw_phi;
  s->psi = o->psi;
  s->raw_psi = o->raw_psi;
  s->t = o->t;
  s->hint = o->hint;
  s->last_a[0] = o->last_a[0];
  s->last_a[1] = o->last_a[1];
  s->last_h = o->last_h;
  memcpy(s->last_ab, o->last_ab, sizeof s->last_ab);
}

static int step_fn(mbd_station *s, void *arg) {
  return mbd__step(s, (px_err *)arg);
}

int mbd_step(mbd_station *s, px_err *err) {
  if (!s) return px_errorf(err, PX_EINPUT, "mbd_step: station is NULL");
  return mbd__guard(s, step_fn, err, err);
}

/* ---------------------------------------------------------------- state */

double mbd_time(const mbd_station *s) {
  if (s->var_time) return s->t;
  return s->t0 + (double)s->n * s->e.step_s;
}

void mbd_coords(const mbd_station *s, double x[4]) {
  x[0] = s->theta;
  x[1] = s->phi;
  x[2] = dJointGetHingeAngleRate(s->hinge_o);
  x[3] = dJointGetHingeAngleRate(s->hinge_p);
}

void mbd_wheel(const mbd_station *s, double *x1, double *z1) {
  const dReal *w = dBodyGetPosition(s->arm);
  if (x1) *x1 = w[0] - s->w_reb[0];
  if (z1) *z1 = w[2] - s->w_reb[2];
}

static void body_state(dBodyID b, mbd_body *o) {
  dMass m;
  dBodyGetMass(b, &m);
  const dReal *R = dBodyGetRotation(b), *p = dBodyGetPosition(b), *v = dBodyGetLinearVel(b),
              *w = dBodyGetAngularVel(b);
  o->mass_kg = m.mass;
  for (int i = 0; i < 3; i++) {
    o->pos_m[i] = p[i];
    o->vel_m_s[i] = v[i];
    o->omega_rad_s[i] = w[i];
  }
  /* world inertia R I R^T (ODE stores 3x3 matrices as rows of 4) */
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double a = 0.0;
      for (int k = 0; k < 3; k++)
        for (int l = 0; l < 3; l++)
          a += R[4 * i + k] * m.I[4 * k + l] * R[4 * j + l];
      o->inertia_kgm2[3 * i + j] = a;
    }
}

double mbd_point_vz(const mbd_station *s, double x_p_m) {
  /* the hull's body frame is the world frame of the rebound pose, origin at the centre of
     mass (L/2, 0, 0): the point x_p along the hull from O is (x_p - L/2, 0, 0) there */
  dVector3 v;
  dBodyGetRelPointVel(s->hull, x_p_m - 0.5 * s->v.station[0].L, 0, 0, v);
  return v[2];
}

double mbd_point_x(const mbd_station *s, const cfg_config *c) {
  (void)s;
  return cfg_ride_point_x(c);
}

void mbd_bodies(const mbd_station *s, mbd_body b[2]) {
  body_state(s->hull, &b[0]);
  body_state(s->arm, &b[1]);
}

double mbd__kinetic(const mbd_station *s) {
  mbd_body b[MBD_NBODY_MAX];
  mbd_bodies(s, b);
  if (s->load) body_state(s->load, &b[2]);
  double T = 0.0;
  for (int k = 0; k < s->nbody; k++) {
    const double *v = b[k].vel_m_s, *w = b[k].omega_rad_s, *I = b[k].inertia_kgm2;
    T += 0.5 * b[k].mass_kg * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        T += 0.5 * w[i] * I[3 * i + j] * w[j];
  }
  return T;
}

void mbd__zero_velocities(mbd_station *s) {
  dBodySetLinearVel(s->hull, 0, 0, 0);
  dBodySetAngularVel(s->hull, 0, 0, 0);
  dBodySetLinearVel(s->arm, 0, 0, 0);
  dBodySetAngularVel(s->arm, 0, 0, 0);
  if (s->load) {
    dBodySetLinearVel(s->load, 0, 0, 0);
    dBodySetAngularVel(s->load, 0, 0, 0);
  }
}

/* rotation by a counter-clockwise in x-z (about -y) of the point (x, z) */
static void rot_xz(double a, double x, double z, double *xo, double *zo) {
  double c = cos(a), sn = sin(a);
  *xo = c * x - sn * z;
  *zo = sn * x + c * z;
}

int mbd_set_state(mbd_station *s, double t, const double x[4], px_err *err) {
  if (!s || !x) return px_errorf(err, PX_EINPUT, "mbd_set_state: NULL argument");
  for (int i = 0; i < 4; i++)
    if (!isfinite(x[i]))
      return px_errorf(err, PX_EINPUT, "mbd_set_state: x[%d] = %g; accepted: finite", i, x[i]);
  if (!isfinite(t)) return px_errorf(err, PX_EINPUT, "mbd_set_state: t = %g; accepted: finite", t);
  const cfg_station *p = &s->v.station[0];
  double th = x[0], be = x[0] + x[1], wt = x[2], wb = x[2] + x[3];
  dMatrix3 R;
  /* hull: rotate about O */
  double cx, cz;
  rot_xz(th, 0.5 * p->L, 0.0, &cx, &cz);
  dRFromAxisAndAngle(R, 0, -1, 0, th);
  dBodySetRotation(s->hull, R);
  dBodySetPosition(s->hull, cx, 0, cz);
  /* v = omega x r with omega = (0, -w, 0): v = (-w r_z, 0, w r_x) */
  dBodySetLinearVel(s->hull, -wt * cz, 0, wt * cx);
  dBodySetAngularVel(s->hull, 0, -wt, 0);
  /* arm: the pivot moves with the hull, the arm turns by theta + phi about it */
  double px, pz, ax, az;
  rot_xz(th, p->L, -p->d, &px, &pz);
  rot_xz(be, s->w_reb[0] - p->L, s->w_reb[2] + p->d, &ax, &az);
  dRFromAxisAndAngle(R, 0, -1, 0, be);
  dBodySetRotation(s->arm, R);
  dBodySetPosition(s->arm, px + ax, 0, pz + az);
  dBodySetLinearVel(s->arm, -wt * pz - wb * az, 0, wt * px + wb * ax);
  dBodySetAngularVel(s->arm, 0, -wb, 0);

  s->raw_theta = planar_angle(s->hull);
  s->raw_phi = wrap_pi(planar_angle(s->arm) - s->raw_theta);
  s->theta = th;
  s->phi = x[1];
  s->t0 = t;
  s->t = t;
  s->n = 0;
  s->hint = 0;
  return PX_OK;
}

/* ---------------------------------------------------------------- the crane payload */

int mbd_payload(const mbd_station *s, double *psi, double *psid, mbd_body *b) {
  if (!s || !s->load) return 0;
  if (psi) *psi = s->psi;
  if (psid) *psid = -dBodyGetAngularVel(s->load)[1]; /* about -y, as the hinges */
  if (b) body_state(s->load, b);
  return 1;
}

int mbd_set_payload(mbd_station *s, double psi, double psid, px_err *err) {
  if (!s || !s->load) return px_errorf(err, PX_EINPUT, "mbd_set_payload: no payload body");
  if (!isfinite(psi) || !isfinite(psid))
    return px_errorf(err, PX_EINPUT, "mbd_set_payload: psi %g rad, psi' %g rad/s; accepted: finite",
                     psi, psid);
  const cfg_ext_load *pl = cfg_vehicle_payload(&s->v);
  double l = pl->u.crane.cable_m, wt = dJointGetHingeAngleRate(s->hinge_o);
  double bx, bz;
  rot_xz(s->theta, pl->x_m, pl->z_m, &bx, &bz); /* B moves with the hull */
  double px = bx + l * sin(psi), pz = bz - l * cos(psi);
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0, -1, 0, psi);
  dBodySetRotation(s->load, R);
  dBodySetPosition(s->load, px, 0, pz);
  /* B's velocity (-w bz, w bx) plus the cable's turn about B */
  dBodySetLinearVel(s->load, -wt * bz + psid * l * cos(psi), 0, wt * bx + psid * l * sin(psi));
  dBodySetAngularVel(s->load, 0, -psid, 0);
  s->raw_psi = planar_angle(s->load);
  s->psi = psi;
  return PX_OK;
}
