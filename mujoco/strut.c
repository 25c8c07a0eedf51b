/* The hydro-gas strut in MuJoCo (issue 22; docs/mujoco.md, "The hydro-gas strut"): a force
 * between an anchor fixed in the hull body's frame and one fixed in the arm body's frame, from
 * the data MuJoCo's forward pass holds at the point it is evaluating:
 *   X = xpos + xmat X_local,  v_X = jacp(X) qvel (mj_jac),
 *   u = R - C,  l = |u|,  l' = u . (v_R - v_C) / l,  F = law(l0 - l, l')
 *   arm: F u / l at R;  hull: -F u / l at C   (mj_applyFT into qfrc_passive)
 * The law is vehicle.h's. */
#include "mujoco_internal.h"
#include "vehicle.h"

#include <math.h>

void mujoco__strut_build(mujoco_station *s) {
  const cfg_station *p = &s->v.station[0];
  const cfg_hydrogas *g = &p->hg;
  s->strut = p->element == CFG_ELEMENT_HYDROGAS;
  if (!s->strut) return;
  /* the MJCF's frames at qpos = 0: the hull's at O, the arm's at P = (L, 0, -d), both along the
     world's axes */
  double a = p->alpha + g->delta;
  s->strut_c[0] = p->L + g->cx;
  s->strut_c[1] = 0.0;
  s->strut_c[2] = -p->d + g->cz;
  s->strut_r[0] = g->r * sin(a);
  s->strut_r[1] = 0.0;
  s->strut_r[2] = -g->r * cos(a);
  double ux = p->L + s->strut_r[0] - s->strut_c[0], uz = -p->d + s->strut_r[2] - s->strut_c[2];
  s->strut_l0 = sqrt(ux * ux + uz * uz);
  s->strut_Q = 0.0;
}

/* body b's point at local pl: its world position x and velocity v from MuJoCo's data */
static void point(const mjModel *m, const mjData *d, int b, const double pl[3], mjtNum x[3],
                  double v[3]) {
  const mjtNum *o = d->xpos + 3 * b, *R = d->xmat + 9 * b;
  for (int i = 0; i < 3; i++)
    x[i] = o[i] + R[3 * i] * pl[0] + R[3 * i + 1] * pl[1] + R[3 * i + 2] * pl[2];
  mjtNum jacp[3 * 8];
  int nv = m->nv < 8 ? m->nv : 8; /* the station's tree has 2 dofs */
  mj_jac(m, d, jacp, NULL, x, b);
  for (int i = 0; i < 3; i++) {
    v[i] = 0.0;
    for (int j = 0; j < nv; j++)
      v[i] += jacp[i * m->nv + j] * d->qvel[j];
  }
}

void mujoco__strut_passive(mujoco_station *s, const mjModel *m, mjData *d) {
  const cfg_hydrogas *g = &s->v.station[0].hg;
  mjtNum R[3], C[3];
  double vR[3], vC[3], u[3], du[3];
  point(m, d, s->arm, s->strut_r, R, vR);
  point(m, d, s->hull, s->strut_c, C, vC);
  for (int j = 0; j < 3; j++) {
    u[j] = R[j] - C[j];
    du[j] = vR[j] - vC[j];
  }
  double l = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  double ld = (u[0] * du[0] + u[1] * du[1] + u[2] * du[2]) / l;
  double F = vehicle_hydrogas_force(g, s->strut_l0 - l, ld);
  mjtNum f[3] = {F * u[0] / l, F * u[1] / l, F * u[2] / l}, fm[3] = {-f[0], -f[1], -f[2]};
  mjtNum tq[3] = {0.0, 0.0, 0.0};
  mj_applyFT(m, d, f, tq, R, s->arm, d->qfrc_passive);
  mj_applyFT(m, d, fm, tq, C, s->hull, d->qfrc_passive);
  /* its moment on the arm about the pivot (the arm frame's origin), counter-clockwise in x-z */
  const mjtNum *P = d->xpos + 3 * s->arm;
  s->strut_Q = (R[0] - P[0]) * f[2] - (R[2] - P[2]) * f[0];
}
