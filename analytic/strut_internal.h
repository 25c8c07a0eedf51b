/* Private to analytic/: the hydro-gas strut's kinematics in the paper's coordinates, and the
 * generalized force it puts on the equations (docs/model.md, "The hydro-gas strut").
 *
 * Both anchors are fixed in the hull frame but for the arm's rotation phi about the pivot P:
 *   psi = alpha + phi + delta,   R - P = r (sin psi, -cos psi),   C - P = (cx, cz),
 *   u = R - C,  l = |u|,  l0 = l(phi = 0),  x = l0 - l,
 *   dl/dphi  = u . r (cos psi, sin psi) / l
 *   d2l/dphi2 = (r^2 + u . r (-sin psi, cos psi) - (dl/dphi)^2) / l
 * and l' = dl/dphi phi'. l depends on phi alone, so the strut's force F (pushing the anchors
 * apart) has the generalized force Q = (F dl/dphi, 0) on q = (theta, phi): its work F dl is
 * done on phi only, and the reaction on the hull is inside the theta equation's moment balance
 * of the whole station (the hull anchor's share cancels the arm anchor's there, as the
 * torsion bar's torque does). At rest its stiffness on phi is
 *   -dQ/dphi = k_gas (dl/dphi)^2 - F_gas d2l/dphi2,   k_gas = n p A^2 / V,
 * and its damping at l' = 0 is c_lin (dl/dphi)^2 (the orifice's l'|l'| has no slope there). */
#ifndef PITCHX_ANALYTIC_STRUT_INTERNAL_H
#define PITCHX_ANALYTIC_STRUT_INTERNAL_H

#include "vehicle.h"

#include <math.h>

typedef struct strut_kin {
  double l, dl, ddl; /* length, m; dl/dphi, m/rad; d2l/dphi2, m/rad^2 */
} strut_kin;

static inline void strut_kinematics(const cfg_hydrogas *g, double alpha, double phi, strut_kin *o) {
  double psi = alpha + phi + g->delta, sp = sin(psi), cp = cos(psi);
  double ux = g->r * sp - g->cx, uz = -g->r * cp - g->cz;
  double l = sqrt(ux * ux + uz * uz);
  double dl = g->r * (ux * cp + uz * sp) / l;
  o->l = l;
  o->dl = dl;
  o->ddl = (g->r * g->r + g->r * (uz * cp - ux * sp) - dl * dl) / l;
}

/* l0, the strut's length at full rebound (phi = 0), m */
static inline double strut_l0(const cfg_hydrogas *g, double alpha) {
  strut_kin k;
  strut_kinematics(g, alpha, 0.0, &k);
  return k.l;
}

/* the strut's generalized force on phi, N m: F(x, l') dl/dphi */
static inline double strut_moment(const cfg_hydrogas *g, double alpha, double l0, double phi,
                                  double phid) {
  strut_kin k;
  strut_kinematics(g, alpha, phi, &k);
  return vehicle_hydrogas_force(g, l0 - k.l, k.dl * phid) * k.dl;
}

/* its stiffness -dQ/dphi at rest, N m/rad, and damping c_lin (dl/dphi)^2, N m s/rad */
static inline void strut_linear(const cfg_hydrogas *g, double alpha, double l0, double phi,
                                double *k_arm, double *c_arm) {
  strut_kin k;
  strut_kinematics(g, alpha, phi, &k);
  double x = l0 - k.l;
  *k_arm =
      vehicle_hydrogas_gas_stiffness(g, x) * k.dl * k.dl - vehicle_hydrogas_gas_force(g, x) * k.ddl;
  *c_arm = g->c_lin * k.dl * k.dl;
}

/* the largest of the strut's stiffness and damping over the arm's range 0 <= phi <= phi_max
 * (33 points), for the step bounds of the settling integrators */
static inline void strut_linear_max(const cfg_hydrogas *g, double alpha, double *k_max,
                                    double *c_max) {
  double l0 = strut_l0(g, alpha);
  *k_max = *c_max = 0.0;
  for (int i = 0; i <= 32; i++) {
    double k, c;
    strut_linear(g, alpha, l0, g->phi_max * i / 32.0, &k, &c);
    *k_max = fmax(*k_max, fabs(k));
    *c_max = fmax(*c_max, c);
  }
}

/* the element's stiffness and damping on phi for the settling integrators' step bounds: the
 * bar's k and ct, or the strut's largest over the arm's range */
static inline void element_k_c_max(const cfg_station *s, double *k, double *c) {
  if (s->element == CFG_ELEMENT_HYDROGAS) {
    strut_linear_max(&s->hg, s->alpha, k, c);
    return;
  }
  *k = s->k;
  *c = s->ct;
}

#endif
