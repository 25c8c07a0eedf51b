/* The station in MuJoCo: the MJCF text, its compilation from a virtual file system, the
 * handlers, the passive callback and one step.
 *
 * MuJoCo's mju_error calls the installed mju_user_error and then carries on (or, with no
 * handler, exits the process); its warnings go to mju_user_warning (or, with none, to stdout
 * and a MUJOCO_LOG.TXT in the working directory). The handlers installed here record MuJoCo's
 * text: an error siglongjmps back into mujoco__guard, which marks the station failed and
 * returns PX_ERUN; a warning is counted in d->warning by MuJoCo itself and turned into PX_ERUN
 * by the step that raised it.
 */
#include "mujoco_internal.h"
#include "vehicle.h"

#include <math.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* MuJoCo 2.2.2 exports mj_implicit (mj_step's integrator for mjINT_IMPLICIT) without declaring
 * it in mujoco.h; 2.3 declares it with this signature. */
#if mjVERSION_HEADER < 230
MJAPI void mj_implicit(const mjModel *m, mjData *d);
#endif

/* ---------------------------------------------------------------- handlers */

typedef struct guard_ctx {
  sigjmp_buf env;
  char msg[512];
} guard_ctx;

#define LIVE_MAX 16
static _Thread_local guard_ctx *g_guard; /* innermost active guard of this thread */
static char g_lastwarn[512];             /* MuJoCo's last warning text */
static mujoco_station *g_live[LIVE_MAX]; /* live stations: the passive callback's lookup */
static int g_nlive;
static void (*g_old_err)(const char *);
static void (*g_old_warn)(const char *);
static mjfGeneric g_old_passive;

static void on_error(const char *msg) {
  if (g_guard) {
    snprintf(g_guard->msg, sizeof g_guard->msg, "MuJoCo error: %s", msg);
    siglongjmp(g_guard->env, 1);
  }
  /* outside a guard there is nothing to return to, and MuJoCo would carry on after this call
     with whatever it failed to make: one line and the run's exit status */
  px_eprintf("pitchx: mujoco: MuJoCo error outside the engine's calls: %s\n", msg);
  _exit(PX_ERUN);
}

static void on_warning(const char *msg) {
  snprintf(g_lastwarn, sizeof g_lastwarn, "%s", msg);
  for (char *p = g_lastwarn; *p; p++)
    if (*p == '\n' || *p == '\r') *p = ' ';
}

static mujoco_station *live_find(const mjModel *m) {
  for (int i = 0; i < g_nlive; i++)
    if (g_live[i]->m == m) return g_live[i];
  return NULL;
}

/* The recoil pulses on the hull (docs/model.md, "Weapon recoil"): F = -F_R (the bore's
 * direction) at the trunnion, both from the hull body's pose MuJoCo computed (xpos, xmat), by
 * mj_applyFT into qfrc_passive. F_R at d->time from the piece that holds s->t_piece (the
 * step's midpoint: RK4's last stage at a step's end on the drop sees the hold). */
static void add_recoil(const mjModel *m, mjData *d, mujoco_station *s) {
  const mjtNum *o = d->xpos + 3 * s->hull, *R = d->xmat + 9 * s->hull;
  for (int i = 0; i < s->v.nload; i++) {
    const cfg_ext_load *l = &s->v.load[i];
    if (l->kind != CFG_LOAD_RECOIL_PULSE) continue;
    double F = vehicle_recoil_force_in(l, d->time, s->t_piece);
    if (F == 0.0) continue;
    double ce = cos(l->u.recoil.elevation_rad), se = sin(l->u.recoil.elevation_rad);
    mjtNum at[3], f[3], tq[3] = {0.0, 0.0, 0.0};
    for (int j = 0; j < 3; j++) {
      at[j] = o[j] + R[3 * j] * l->x_m + R[3 * j + 2] * l->z_m;
      f[j] = -F * (R[3 * j] * ce + R[3 * j + 2] * se);
    }
    mj_applyFT(m, d, f, tq, at, s->hull, d->qfrc_passive);
  }
}

/* mjcb_passive: the torsion bar and the tyre, from the state MuJoCo is evaluating, at d->time */
static void passive(const mjModel *m, mjData *d) {
  mujoco_station *s = live_find(m);
  if (!s) return;
  const cfg_station *p = &s->v.station[0];
  double Y;
  if (s->hold_y)
    Y = s->y0;
  else
    terrain_eval(s->tr, d->time, &Y, NULL, &s->hint);
  if (s->strut) /* or the hydro-gas strut in the bar's place, between its anchors */
    mujoco__strut_passive(s, m, d);
  else
    d->qfrc_passive[s->v_ph] +=
        vehicle_torsion_torque(p->k, p->ct, d->qpos[s->q_ph], d->qvel[s->v_ph]);
  mjtNum *w = d->xipos + 3 * s->arm;
  double z1 = w[2] - s->w_reb[2];
  mjtNum f[3] = {0.0, 0.0, vehicle_tire_force(p->kt, p->tire, Y - z1)}, tq[3] = {0.0, 0.0, 0.0};
  mj_applyFT(m, d, f, tq, w, s->arm, d->qfrc_passive);
  if (s->v.nload > 0 && !s->hold_y) add_recoil(m, d, s);
}

static int install(mujoco_station *s, px_err *err) {
  if (g_nlive >= LIVE_MAX)
    return px_errorf(err, PX_ERUN, "mujoco: more than %d stations at once", LIVE_MAX);
  if (g_nlive == 0) {
    g_old_err = mju_user_error;
    g_old_warn = mju_user_warning;
    g_old_passive = mjcb_passive;
    mju_user_error = on_error;
    mju_user_warning = on_warning;
    mjcb_passive = passive;
  }
  g_live[g_nlive++] = s;
  return PX_OK;
}

static void uninstall(mujoco_station *s) {
  for (int i = 0; i < g_nlive; i++)
    if (g_live[i] == s) {
      g_live[i] = g_live[--g_nlive];
      if (g_nlive == 0) {
        mju_user_error = g_old_err;
        mju_user_warning = g_old_warn;
        mjcb_passive = g_old_passive;
      }
      return;
    }
}

int mujoco__warned(const mujoco_station *s) {
  for (int i = 0; i < mjNWARNING; i++)
    if (s->d->warning[i].number > 0) return 1;
  return 0;
}

static int fail_at(const mujoco_station *s, px_err *err, double t, const double x[4],
                   const char *what) {
  return px_errorf(err, PX_ERUN,
                   "mujoco: %s at t = %.9g s%s (theta = %.6g rad, phi = %.6g rad, theta_dot = "
                   "%.6g rad/s, phi_dot = %.6g rad/s); reduce [mujoco] step_s (now %g s)%s",
                   what, t, s->hold_y ? " of the settling (Y held at Y(0))" : "", x[0], x[1], x[2],
                   x[3], s->e.step_s,
                   s->e.integrator == CFG_MJ_RK4 ? "" : " or use integrator = rk4");
}

int mujoco__fail(const mujoco_station *s, px_err *err, const char *what) {
  double x[4];
  mujoco_coords(s, x);
  return fail_at(s, err, mujoco_time(s), x, what);
}

int mujoco__guard(mujoco_station *s, int (*fn)(mujoco_station *, void *), void *arg, px_err *err) {
  if (s->failed)
    return px_errorf(err, PX_ERUN, "mujoco: the station is unusable after an engine error: %s",
                     s->enginemsg);
  guard_ctx ctx;
  guard_ctx *prev = g_guard;
  ctx.msg[0] = '\0';
  if (sigsetjmp(ctx.env, 0) != 0) {
    g_guard = prev;
    s->failed = 1; /* MuJoCo's stack of the step is left as the error found it */
    snprintf(s->enginemsg, sizeof s->enginemsg, "%s", ctx.msg);
    for (char *p = s->enginemsg; *p; p++)
      if (*p == '\n' || *p == '\r') *p = ' ';
    return s->d ? mujoco__fail(s, err, s->enginemsg)
                : px_errorf(err, PX_ERUN, "mujoco: %s", s->enginemsg);
  }
  g_guard = &ctx;
  int rc = fn(s, arg);
  g_guard = prev;
  return rc;
}

/* ---------------------------------------------------------------- the model */

#define MUJOCO_MAX_COND 1e12 /* the mass matrix's condition number accepted at create */

static const char *const integrator_xml[] = {"RK4", "Euler", "implicit"};

/* The MJCF text of the station (docs/mujoco.md has it for paper-knm). */
static char *make_xml(const cfg_vehicle *v, const cfg_mujoco *e, double xp) {
  const cfg_station *p = &v->station[0];
  const cfg_hull *h = &v->hull;
  double ic = h->I - h->m * 0.25 * p->L * p->L, ia = e->arm_inertia_kgm2;
  double wx = p->Lt * sin(p->alpha), wz = -p->Lt * cos(p->alpha);
  const char *fmt =
      "<mujoco model=\"pitchx-station\">\n"
      "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      "  <option timestep=\"%.17g\" integrator=\"%s\" gravity=\"0 0 %.17g\">\n"
      "    <flag contact=\"disable\" constraint=\"disable\"/>\n"
      "  </option>\n"
      "  <worldbody>\n"
      "    <body name=\"hull\" pos=\"0 0 0\">\n"
      "      <joint name=\"theta\" type=\"hinge\" pos=\"0 0 0\" axis=\"0 -1 0\"/>\n"
      "      <inertial pos=\"%.17g 0 0\" mass=\"%.17g\" diaginertia=\"%.17g %.17g %.17g\"/>\n"
      "      <site name=\"ride\" pos=\"%.17g 0 0\"/>\n"
      "      <body name=\"arm\" pos=\"%.17g 0 %.17g\">\n"
      "        <joint name=\"phi\" type=\"hinge\" pos=\"0 0 0\" axis=\"0 -1 0\"/>\n"
      "        <inertial pos=\"%.17g 0 %.17g\" mass=\"%.17g\" diaginertia=\"%.17g %.17g %.17g\"/>\n"
      "      </body>\n"
      "    </body>\n"
      "  </worldbody>\n"
      "  <sensor>\n"
      "    <framelinacc name=\"ride_acc\" objtype=\"site\" objname=\"ride\"/>\n"
      "  </sensor>\n"
      "</mujoco>\n";
  /* a box-like hull: yaw as pitch, roll a quarter (never excited: the tree is planar) */
  int n = snprintf(NULL, 0, fmt, e->step_s, integrator_xml[e->integrator], -v->g, 0.5 * p->L, h->m,
                   0.25 * ic, ic, ic, xp, p->L, -p->d, wx, wz, p->m1, ia, ia, ia);
  char *x = n > 0 ? malloc((size_t)n + 1) : NULL;
  if (x)
    snprintf(x, (size_t)n + 1, fmt, e->step_s, integrator_xml[e->integrator], -v->g, 0.5 * p->L,
             h->m, 0.25 * ic, ic, ic, xp, p->L, -p->d, wx, wz, p->m1, ia, ia, ia);
  return x;
}

/* The mass matrix at rebound against MuJoCo's precision: its factorization (mj_factorM) warns
 * "Inertia matrix is too close to singular" once a pivot falls below mjMINVAL, and the smaller
 * body's motion is rounding noise well before that. A station whose condition number is above
 * MUJOCO_MAX_COND is bad input (the stations of examples/ and the presets are below 1e5). */
static int conditioned(const mujoco_station *s, px_err *err) {
  mjtNum M[4];
  mj_fullM(s->m, M, s->d->qM);
  double a = M[0], b = M[1], c = M[3], tr = a + c, det = a * c - b * b;
  double disc = sqrt(fmax(0.0, 0.25 * tr * tr - det));
  double hi = 0.5 * tr + disc, lo = det / hi, cond = hi / lo; /* lo without cancellation */
  if (isfinite(cond) && lo > 0 && cond <= MUJOCO_MAX_COND && !s->d->warning[mjWARN_INERTIA].number)
    return PX_OK;
  return px_errorf(err, PX_EINPUT,
                   "mujoco: the station's mass matrix at rebound (MuJoCo's M: %.3g kg m^2 on "
                   "theta, %.3g on phi, %.3g coupled) has a condition number of %.3g; accepted: "
                   "at most %.0e (beyond it MuJoCo's factorization loses the arm's motion against "
                   "the hull's): bring [station] unsprung_mass_kg, arm_length_m, pivot_drop_m, "
                   "pitch_inertia_kgm2 or [mujoco] arm_inertia_kgm2 to a real station's "
                   "proportions (docs/mujoco.md)",
                   a, c, b, cond, MUJOCO_MAX_COND);
}

/* mj_loadXML from a VFS holding the one file: nothing touches the disk */
static int compile(mujoco_station *s, void *arg) {
  px_err *err = arg;
  mjVFS *vfs = malloc(sizeof *vfs);
  if (!vfs) return px_errorf(err, PX_ERUN, "mujoco: out of memory for the virtual file system");
  mj_defaultVFS(vfs);
  const char *name = "pitchx-station.xml";
  int len = (int)strlen(s->xml), rc = PX_OK;
  if (mj_makeEmptyFileVFS(vfs, name, len) != 0) {
    rc = px_errorf(err, PX_ERUN, "mujoco: mj_makeEmptyFileVFS refused the %d-byte model", len);
    goto done;
  }
  memcpy(vfs->filedata[mj_findFileVFS(vfs, name)], s->xml, (size_t)len);
  char msg[1000] = "";
  s->m = mj_loadXML(name, vfs, msg, sizeof msg);
  if (!s->m) {
    for (char *p = msg; *p; p++)
      if (*p == '\n' || *p == '\r') *p = ' ';
    /* the config's values made a model MuJoCo does not accept (a mass or inertia at or below
       mjMINVAL, 1e-15): bad input, found before any work */
    rc = px_errorf(err, PX_EINPUT,
                   "mujoco: MuJoCo's compiler refused the station made from [station] and "
                   "[mujoco] (it accepts masses and inertias above 1e-15): %s",
                   msg);
    goto done;
  }
  s->d = mj_makeData(s->m);
  if (!s->d) {
    rc = px_errorf(err, PX_ERUN, "mujoco: mj_makeData failed");
    goto done;
  }
  s->hull = mj_name2id(s->m, mjOBJ_BODY, "hull");
  s->arm = mj_name2id(s->m, mjOBJ_BODY, "arm");
  int jt = mj_name2id(s->m, mjOBJ_JOINT, "theta"), jp = mj_name2id(s->m, mjOBJ_JOINT, "phi");
  int sn = mj_name2id(s->m, mjOBJ_SENSOR, "ride_acc");
  s->q_th = s->m->jnt_qposadr[jt];
  s->q_ph = s->m->jnt_qposadr[jp];
  s->v_th = s->m->jnt_dofadr[jt];
  s->v_ph = s->m->jnt_dofadr[jp];
  s->s_acc = s->m->sensor_adr[sn];
  mujoco__strut_build(s); /* station.suspension = hydrogas: the strut's anchors (strut.c) */
  mj_forward(s->m, s->d);
  for (int i = 0; i < 3; i++)
    s->w_reb[i] = s->d->xipos[3 * s->arm + i];
  rc = conditioned(s, err);
done:
  mj_deleteVFS(vfs);
  free(vfs);
  return rc;
}

/* Every value the engine reads, against the key table's ranges, for a caller that fills a
 * cfg_config by hand; plus the parallel-axis bound on the hull's inertia. */
static int check_input(const cfg_config *c, px_err *err) {
  int rc0 = cfg_check_vehicle("mujoco", &c->vehicle, err); /* [station]: config's own check */
  if (rc0 == PX_OK) rc0 = cfg_check_loads_run("mujoco", &c->vehicle, &c->run, err); /* recoil */
  if (rc0 != PX_OK) return rc0;
  const cfg_station *p = &c->vehicle.station[0];
  if (!(p->tire == CFG_TIRE_BILATERAL || p->tire == CFG_TIRE_UNILATERAL))
    return px_errorf(err, PX_EINPUT,
                     "mujoco: [station] tire_contact: read %d; accepted: bilateral, unilateral",
                     (int)p->tire);
  const cfg_mujoco *e = &c->mujoco;
  if (!(e->integrator >= CFG_MJ_RK4 && e->integrator <= CFG_MJ_IMPLICIT))
    return px_errorf(err, PX_EINPUT,
                     "mujoco: [mujoco] integrator: read %d; accepted: rk4, euler, implicit",
                     (int)e->integrator);
  int rc = cfg_check_number("mujoco", "mujoco", "arm_inertia_kgm2", e->arm_inertia_kgm2, err);
  if (rc == PX_OK) rc = cfg_check_number("mujoco", "ride", "point_x_m", c->ride.point_x_m, err);
  if (rc == PX_OK) rc = mujoco_check_run(c, err);
  return rc;
}

const char *mujoco_engine_version(void) {
  return mj_versionString();
}

int mujoco_create(const cfg_config *c, const terrain *tr, mujoco_station **out, px_err *err) {
  if (!out) return px_errorf(err, PX_EINPUT, "mujoco_create: out is NULL");
  *out = NULL;
  if (!c || !tr) return px_errorf(err, PX_EINPUT, "mujoco_create: config or terrain is NULL");
  if (!tr->x || !tr->z || tr->n < 2)
    return px_errorf(err, PX_EINPUT, "mujoco_create: terrain has %zu samples; accepted: >= 2",
                     tr->n);
  int rc = check_input(c, err);
  if (rc != PX_OK) return rc;
  mujoco_station *s = calloc(1, sizeof *s);
  if (!s) return px_errorf(err, PX_ERUN, "mujoco_create: out of memory");
  s->v = c->vehicle;
  s->e = c->mujoco;
  s->tr = tr;
  s->xp = cfg_ride_point_x(c);
  s->xml = make_xml(&s->v, &s->e, s->xp);
  if (!s->xml) {
    free(s);
    return px_errorf(err, PX_ERUN, "mujoco_create: out of memory for the model text");
  }
  rc = install(s, err);
  if (rc != PX_OK) {
    free(s->xml);
    free(s);
    return rc;
  }
  rc = mujoco__guard(s, compile, err, err);
  if (rc != PX_OK) {
    mujoco_free(s);
    return rc;
  }
  *out = s;
  return PX_OK;
}

void mujoco_free(mujoco_station *s) {
  if (!s) return;
  if (s->d) mj_deleteData(s->d);
  if (s->m) mj_deleteModel(s->m);
  uninstall(s);
  free(s->xml);
  free(s);
}

const char *mujoco_xml(const mujoco_station *s) {
  return s ? s->xml : NULL;
}

/* ---------------------------------------------------------------- stepping */

static int runaway(const mujoco_station *s) {
  const mjData *d = s->d;
  double th = d->qpos[s->q_th], ph = d->qpos[s->q_ph];
  double wt = d->qvel[s->v_th], wp = d->qvel[s->v_ph];
  /* angles within a turn of the hull and a finite arm, spin below 1e4 rad/s; NaN fails */
  return !(fabs(th) < 2.0 * M_PI && isfinite(ph) && fabs(wt) < 1e4 && fabs(wp) < 1e4);
}

int mujoco__forward(mujoco_station *s, px_err *err) {
  mjModel *m = s->m;
  mjData *d = s->d;
  d->time = s->t0 + (double)s->n * s->e.step_s;
  s->t_piece = d->time + 1e-9; /* the loads' right limit at a corner, as the rows take it */
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  mj_forward(m, d);
  mj_checkAcc(m, d);
  if (mujoco__warned(s)) {
    char what[600];
    snprintf(what, sizeof what, "MuJoCo warned (%s)", g_lastwarn);
    return mujoco__fail(s, err, what);
  }
  return PX_OK;
}

/* the row of the state at t (after the forward pass at t: positions, qacc and sensors) */
void mujoco__row(mujoco_station *s, double t, const double x[4], double row[TR_NCOL]) {
  const cfg_station *p = &s->v.station[0];
  const mjData *d = s->d;
  double Y, x1, z1;
  terrain_eval(s->tr, t, &Y, NULL, &s->row_hint);
  mujoco_wheel(s, &x1, &z1);
  row[TR_T] = t;
  row[TR_Y] = Y;
  row[TR_THETA] = x[0];
  row[TR_PHI] = x[1];
  row[TR_THETA_D] = x[2];
  row[TR_PHI_D] = x[3];
  row[TR_THETA_DD] = d->qacc[s->v_th];
  row[TR_PHI_DD] = d->qacc[s->v_ph];
  row[TR_X1] = x1;
  row[TR_Z1] = z1;
  row[TR_FT] = vehicle_tire_force(p->kt, p->tire, Y - z1);
  row[TR_TQ] = s->strut ? s->strut_Q : vehicle_torsion_torque(p->k, p->ct, x[1], x[3]);
  /* framelinacc reads a - g in world axes (MuJoCo's cacc starts from -gravity) */
  row[TR_AZ] = d->sensordata[s->s_acc + 2] + s->m->opt.gravity[2];
}

int mujoco__step_span(mujoco_station *s, double t, double h, double row[TR_NCOL], px_err *err) {
  mjModel *m = s->m;
  mjData *d = s->d;
  double x0[4];
  mujoco_coords(s, x0); /* MuJoCo resets the data on a bad value: keep what it was */
  m->opt.timestep = h;  /* the integrators step by opt.timestep */
  d->time = t;
  s->t_piece = t + 0.5 * h; /* every stage of the step, its end included, in the step's piece */
  /* mj_step's stages, with the sensors (the ride point) only where a row needs them */
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  mj_forwardSkip(m, d, mjSTAGE_NONE, row ? 0 : 1);
  mj_checkAcc(m, d);
  if (mujoco__warned(s)) {
    char what[600];
    snprintf(what, sizeof what, "MuJoCo warned (%s)", g_lastwarn);
    return fail_at(s, err, t, x0, what);
  }
  if (!(isfinite(d->qacc[s->v_th]) && isfinite(d->qacc[s->v_ph])))
    return fail_at(s, err, t, x0, "the accelerations qacc are not finite");
  if (row) mujoco__row(s, t, x0, row);
  switch (s->e.integrator) {
  case CFG_MJ_EULER:
    mj_Euler(m, d);
    break;
  case CFG_MJ_IMPLICIT:
    mj_implicit(m, d);
    break;
  default:
    mj_RungeKutta(m, d, 4);
    break;
  }
  d->time = t + h;
  if (mujoco__warned(s)) {
    char what[600];
    snprintf(what, sizeof what, "MuJoCo warned (%s)", g_lastwarn);
    return fail_at(s, err, t, x0, what);
  }
  const double *q = d->qpos, *v = d->qvel;
  if (!(isfinite(q[s->q_th]) && isfinite(q[s->q_ph]) && isfinite(v[s->v_th]) &&
        isfinite(v[s->v_ph])))
    return fail_at(s, err, t, x0, "the step from this state gave a state that is not finite");
  if (runaway(s))
    return fail_at(s, err, t + h, (double[4]){q[s->q_th], q[s->q_ph], v[s->v_th], v[s->v_ph]},
                   "the state ran away");
  return PX_OK;
}

int mujoco__step(mujoco_station *s, double row[TR_NCOL], px_err *err) {
  double h = s->e.step_s, t = s->t0 + (double)s->n * h;
  int rc = mujoco__step_span(s, t, h, row, err);
  if (rc != PX_OK) return rc;
  s->n++;
  s->d->time = s->t0 + (double)s->n * h; /* the grid's own time, no accumulated sum */
  return PX_OK;
}

static int step_fn(mujoco_station *s, void *argp) {
  px_err *err = argp;
  int rc = mujoco__step(s, NULL, err);
  /* the integrators leave the positions' kinematics at their last stage: recompute them at
     the new state for mujoco_wheel and mujoco_bodies (the next step's forward does it again) */
  return rc == PX_OK ? mujoco__forward(s, err) : rc;
}

int mujoco_step(mujoco_station *s, px_err *err) {
  if (!s) return px_errorf(err, PX_EINPUT, "mujoco_step: station is NULL");
  return mujoco__guard(s, step_fn, err, err);
}

/* ---------------------------------------------------------------- state */

double mujoco_time(const mujoco_station *s) {
  return s->t0 + (double)s->n * s->e.step_s;
}

void mujoco_coords(const mujoco_station *s, double x[4]) {
  x[0] = s->d->qpos[s->q_th];
  x[1] = s->d->qpos[s->q_ph];
  x[2] = s->d->qvel[s->v_th];
  x[3] = s->d->qvel[s->v_ph];
}

void mujoco_wheel(const mujoco_station *s, double *x1, double *z1) {
  const mjtNum *w = s->d->xipos + 3 * s->arm;
  if (x1) *x1 = w[0] - s->w_reb[0];
  if (z1) *z1 = w[2] - s->w_reb[2];
}

void mujoco_bodies(const mujoco_station *s, mujoco_body b[2]) {
  int id[2] = {s->hull, s->arm};
  for (int k = 0; k < 2; k++) {
    int i = id[k];
    mjtNum v[6];
    /* the centre of mass's velocity, world axes: rotation then translation */
    mj_objectVelocity(s->m, s->d, mjOBJ_BODY, i, v, 0);
    b[k].mass_kg = s->m->body_mass[i];
    b[k].inertia_yy_kgm2 = s->m->body_inertia[3 * i + 1];
    for (int j = 0; j < 3; j++) {
      b[k].pos_m[j] = s->d->xipos[3 * i + j];
      b[k].vel_m_s[j] = v[3 + j];
    }
    b[k].omega_rad_s = -v[1];
  }
}

typedef struct set_arg {
  double t;
  const double *x;
  px_err *err;
} set_arg;

static int set_fn(mujoco_station *s, void *argp) {
  set_arg *a = argp;
  mjData *d = s->d;
  mj_resetData(s->m, d);
  d->qpos[s->q_th] = a->x[0];
  d->qpos[s->q_ph] = a->x[1];
  d->qvel[s->v_th] = a->x[2];
  d->qvel[s->v_ph] = a->x[3];
  s->t0 = a->t;
  s->n = 0;
  s->hint = s->row_hint = 0;
  return mujoco__forward(s, a->err);
}

int mujoco_set_state(mujoco_station *s, double t, const double x[4], px_err *err) {
  if (!s || !x) return px_errorf(err, PX_EINPUT, "mujoco_set_state: NULL argument");
  for (int i = 0; i < 4; i++)
    if (!isfinite(x[i]))
      return px_errorf(err, PX_EINPUT, "mujoco_set_state: x[%d] = %g; accepted: finite", i, x[i]);
  if (!isfinite(t))
    return px_errorf(err, PX_EINPUT, "mujoco_set_state: t = %g; accepted: finite", t);
  set_arg a = {t, x, err};
  return mujoco__guard(s, set_fn, &a, err);
}
