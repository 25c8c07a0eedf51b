/* The hydro-gas strut in ODE (issue 22; docs/mbd.md, "The hydro-gas strut"): a force between
 * an anchor on the hull body and one on the arm body, each a point fixed in its body's frame,
 * from the bodies' own positions and velocities: nothing of the analytic model's phi formula.
 *   u = R - C (world),  l = |u|,  l' = u . (v_R - v_C) / l,  F = law(l0 - l, l')
 *   arm:  F u / l at R;   hull: -F u / l at C   (dBodyAddForceAtPos)
 * The law is vehicle.h's. */
#include "mbd_internal.h"
#include "vehicle.h"

#include <math.h>

void mbd__strut_build(mbd_station *s) {
  const cfg_station *p = &s->v.station[0];
  const cfg_hydrogas *g = &p->hg;
  s->strut = p->element == CFG_ELEMENT_HYDROGAS;
  if (!s->strut) return;
  /* the rebound pose (theta = phi = 0): the hull frame is the world's, P = (L, 0, -d) */
  double a = p->alpha + g->delta;
  double C[3] = {p->L + g->cx, 0.0, -p->d + g->cz};
  double R[3] = {p->L + g->r * sin(a), 0.0, -p->d - g->r * cos(a)};
  dVector3 lc, lr;
  dBodyGetPosRelPoint(s->hull, C[0], C[1], C[2], lc);
  dBodyGetPosRelPoint(s->arm, R[0], R[1], R[2], lr);
  for (int i = 0; i < 3; i++) {
    s->strut_c[i] = lc[i];
    s->strut_r[i] = lr[i];
  }
  s->strut_l0 = sqrt((R[0] - C[0]) * (R[0] - C[0]) + (R[2] - C[2]) * (R[2] - C[2]));
  s->strut_Q = 0.0;
}

/* body i's point at its local pl: world position and velocity; centred: the velocity at the
 * step's start, the engine's plus half the previous step's body acceleration */
static void point(const mbd_station *s, dBodyID b, int i, const double pl[3], double x[3],
                  double v[3]) {
  dVector3 w;
  dBodyGetRelPointPos(b, pl[0], pl[1], pl[2], w);
  const dReal *c = dBodyGetPosition(b), *lv = dBodyGetLinearVel(b), *av = dBodyGetAngularVel(b);
  double k = s->centred ? 0.5 * s->last_h : 0.0, vl[3], om[3], r[3];
  for (int j = 0; j < 3; j++) {
    x[j] = w[j];
    vl[j] = lv[j] + k * s->last_ab[i][j];
    om[j] = av[j] + k * s->last_ab[i][3 + j];
    r[j] = w[j] - c[j];
  }
  v[0] = vl[0] + om[1] * r[2] - om[2] * r[1];
  v[1] = vl[1] + om[2] * r[0] - om[0] * r[2];
  v[2] = vl[2] + om[0] * r[1] - om[1] * r[0];
}

void mbd__strut_apply(mbd_station *s) {
  const cfg_hydrogas *g = &s->v.station[0].hg;
  double R[3], C[3], vR[3], vC[3], u[3], du[3];
  point(s, s->arm, 1, s->strut_r, R, vR);
  point(s, s->hull, 0, s->strut_c, C, vC);
  for (int j = 0; j < 3; j++) {
    u[j] = R[j] - C[j];
    du[j] = vR[j] - vC[j];
  }
  double l = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  double ld = (u[0] * du[0] + u[1] * du[1] + u[2] * du[2]) / l;
  double F = vehicle_hydrogas_force(g, s->strut_l0 - l, ld);
  double f[3] = {F * u[0] / l, F * u[1] / l, F * u[2] / l};
  dBodyAddForceAtPos(s->arm, f[0], f[1], f[2], R[0], R[1], R[2]);
  dBodyAddForceAtPos(s->hull, -f[0], -f[1], -f[2], C[0], C[1], C[2]);
  /* its moment on the arm about the pivot, counter-clockwise in x-z as phi */
  dVector3 P;
  dJointGetHingeAnchor(s->hinge_p, P);
  s->strut_Q = (R[0] - P[0]) * f[2] - (R[2] - P[2]) * f[0];
}
