/* The paper's equations (1) to (4), written once: kinematics, mass matrix, forces, energy.
 * Derivation, geometry and sign conventions: docs/model.md.
 *
 *   beta = alpha + phi + th
 *   A = Lt sin(beta) + L cos(th) + d sin(th)        = dz1/dth
 *   B = Lt cos(beta) - L sin(th) + d cos(th)        = dx1/dth
 *
 * eq. (1), moment balance of the whole station about the hinge O:
 *   I th'' + m1 z1'' A + m1 x1'' B + kt (z1 - Y) A + m1 g A + m g (L/2) cos(th) = 0
 *
 * eq. (2) and (3), the wheel centre's displacement from rebound:
 *   x1 = Lt sin(beta) - Lt sin(alpha) + d sin(th) - L (1 - cos(th))
 *   z1 = Lt cos(alpha) - Lt cos(beta) + d (1 - cos(th)) + L sin(th)
 *
 * eq. (4), moment balance of the arm and wheel about the pivot P:
 *   m1 z1'' Lt sin(beta) + m1 x1'' Lt cos(beta) + kt (z1 - Y) Lt sin(beta)
 *     + m1 g Lt sin(beta) + k phi + ct phi' = 0
 *
 * (the paper writes the tyre's moment arms Lt sin(alpha + phi) cos(th) + Lt cos(alpha + phi)
 * sin(th) + L cos(th) + d sin(th) and Lt sin(alpha + phi) cos(th) + Lt cos(alpha + phi) sin(th),
 * which are A and Lt sin(beta)). Differentiating (2) and (3) twice:
 *
 *   x1'' = B th'' + Lt cos(beta) phi'' + bx
 *   z1'' = A th'' + Lt sin(beta) phi'' + bz
 *   bx = -Lt sin(beta) beta'^2 - (d sin(th) + L cos(th)) th'^2,   beta' = th' + phi'
 *   bz =  Lt cos(beta) beta'^2 + (d cos(th) - L sin(th)) th'^2
 *
 * and substituting into (1) and (4) gives M(q) q'' = f(q, q', Y), q = (th, phi), with
 *
 *   M = [ I + m1 (A^2 + B^2)                 m1 Lt (A sin(beta) + B cos(beta)) ]
 *       [ m1 Lt (A sin(beta) + B cos(beta))  m1 Lt^2                           ]
 *
 *   f1 = -m1 (bz A + bx B) + F A - m1 g A - m g (L/2) cos(th)
 *   f2 = -m1 Lt (bz sin(beta) + bx cos(beta)) + F Lt sin(beta) - m1 g Lt sin(beta)
 *        - k phi - ct phi'
 *
 * where F = kt (Y - z1) is the tyre force (0 when unilateral and tensile).
 *
 * With station.suspension = hydrogas the strut takes the bar's place: f2's - k phi - ct phi'
 * becomes + F_s dl/dphi, the strut's generalized force (strut_internal.h), and its gas
 * potential the bar's k phi^2 / 2 (docs/model.md, "The hydro-gas strut").
 */
#include "analytic.h"
#include "strut_internal.h"
#include "vehicle.h"

#include <math.h>

/* Everything eq. (1)-(4) need of the configuration, from one sin/cos pair of theta and one of
 * beta: every public function below starts from it, so that a row (analytic_row) costs two
 * sincos, not the dozen trigonometric calls of evaluating each function on its own. */
typedef struct kin {
  double st, ct;       /* sin and cos of theta */
  double beta, sb, cb; /* beta and its sin and cos */
  double A, B;         /* A = dz1/dtheta, B = dx1/dtheta */
  double x1, z1;       /* wheel-centre displacement, eq. (2) and (3) */
  double bx, bz;       /* velocity-squared parts of x1'' and z1'' (0 without qd) */
} kin;

static void kinematics(const cfg_vehicle *v, const double q[2], const double qd[2], kin *k) {
  const cfg_station *s = &v->station[0];
  double th = q[0];
  k->st = sin(th);
  k->ct = cos(th);
  k->beta = s->alpha + q[1] + th;
  k->sb = sin(k->beta);
  k->cb = cos(k->beta);
  double st = k->st, ct = k->ct;
  k->A = s->Lt * k->sb + s->L * ct + s->d * st;  /* eq. (1), moment arm of z1 terms */
  k->B = -s->L * st + s->d * ct + s->Lt * k->cb; /* eq. (1), moment arm of x1 terms */
  /* eq. (2) */
  k->x1 = s->Lt * k->sb - s->Lt * sin(s->alpha) + s->d * st - s->L * (1.0 - ct);
  /* eq. (3) */
  k->z1 = s->Lt * cos(s->alpha) - s->Lt * k->cb + s->d * (1.0 - ct) + s->L * st;
  if (qd) {
    double bd = qd[0] + qd[1], w2 = qd[0] * qd[0];
    k->bx = -s->Lt * k->sb * bd * bd - (s->d * st + s->L * ct) * w2;
    k->bz = s->Lt * k->cb * bd * bd + (s->d * ct - s->L * st) * w2;
  } else {
    k->bx = k->bz = 0.0;
  }
}

/* M(q) from the inertia terms of eq. (1) and (4) */
static void mass_matrix(const cfg_vehicle *v, const kin *k, double M[4]) {
  const cfg_station *s = &v->station[0];
  double c = s->m1 * s->Lt * (k->A * k->sb + k->B * k->cb);
  M[0] = v->hull.I + s->m1 * (k->A * k->A + k->B * k->B);
  M[1] = c;
  M[2] = c;
  M[3] = s->m1 * s->Lt * s->Lt;
}

/* f(q, q', Y): the terms of eq. (1) and (4) not multiplied by an acceleration, moved right */
static void forces(const cfg_vehicle *v, const kin *k, const double q[2], const double qd[2],
                   double Y, double f[2]) {
  const cfg_station *s = &v->station[0];
  double F = analytic_tire_force(v, k->z1, Y); /* kt (Y - z1) = -kt (z1 - Y) of eq. (1), (4) */
  /* eq. (1): velocity parts of the m1 inertia moments, tyre, unsprung and sprung weight */
  f[0] = -s->m1 * (k->bz * k->A + k->bx * k->B) + F * k->A - s->m1 * v->g * k->A -
         v->hull.m * v->g * 0.5 * s->L * k->ct;
  /* eq. (4): the same about the arm pivot, plus the torsion bar and its damper */
  if (s->element == CFG_ELEMENT_HYDROGAS) { /* or the strut in its place */
    f[1] = -s->m1 * s->Lt * (k->bz * k->sb + k->bx * k->cb) + F * s->Lt * k->sb -
           s->m1 * v->g * s->Lt * k->sb +
           strut_moment(&s->hg, s->alpha, strut_l0(&s->hg, s->alpha), q[1], qd[1]);
    return;
  }
  f[1] = -s->m1 * s->Lt * (k->bz * k->sb + k->bx * k->cb) + F * s->Lt * k->sb -
         s->m1 * v->g * s->Lt * k->sb - vehicle_torsion_spring(s->k, q[1]) -
         vehicle_torsion_damper(s->ct, qd[1]);
}

/* the suspension element's potential energy, J: the bar's k phi^2 / 2 or the strut's gas */
static double element_energy(const cfg_station *s, double phi) {
  if (s->element != CFG_ELEMENT_HYDROGAS) return vehicle_torsion_energy(s->k, phi);
  strut_kin sk;
  strut_kinematics(&s->hg, s->alpha, phi, &sk);
  return vehicle_hydrogas_energy(&s->hg, strut_l0(&s->hg, s->alpha) - sk.l);
}

/* the power the element's damper takes, W (<= 0): -ct phi'^2, or the strut's F_d l' */
static double element_damper_power(const cfg_station *s, double phi, double phid) {
  if (s->element != CFG_ELEMENT_HYDROGAS) return -vehicle_torsion_damper(s->ct, phid) * phid;
  strut_kin sk;
  strut_kinematics(&s->hg, s->alpha, phi, &sk);
  double ld = sk.dl * phid;
  return vehicle_hydrogas_damper_force(&s->hg, ld) * ld;
}

void analytic_strut(const cfg_station *s, double phi, double phid, analytic_strut_state *o) {
  strut_kin sk;
  strut_kinematics(&s->hg, s->alpha, phi, &sk);
  o->l0 = strut_l0(&s->hg, s->alpha);
  o->l = sk.l;
  o->dl = sk.dl;
  o->x = o->l0 - sk.l;
  o->F = vehicle_hydrogas_force(&s->hg, o->x, sk.dl * phid);
  o->Q = o->F * sk.dl;
  strut_linear(&s->hg, s->alpha, o->l0, phi, &o->k_arm, &o->c_arm);
}

/* the element's moment on the arm, N m (the trace's element column): the bar's
 * -(k phi + ct phi') or the strut's F dl/dphi */
double analytic_element_moment(const cfg_station *s, double phi, double phid) {
  if (s->element != CFG_ELEMENT_HYDROGAS) return vehicle_torsion_torque(s->k, s->ct, phi, phid);
  return strut_moment(&s->hg, s->alpha, strut_l0(&s->hg, s->alpha), phi, phid);
}

/* q'' = M^-1 f, the 2x2 system by Cramer's rule */
static void solve2(const double M[4], const double f[2], double qdd[2]) {
  double det = M[0] * M[3] - M[1] * M[2];
  qdd[0] = (M[3] * f[0] - M[1] * f[1]) / det;
  qdd[1] = (M[0] * f[1] - M[2] * f[0]) / det;
}

void analytic_wheel(const cfg_vehicle *v, const double q[2], double *x1, double *z1) {
  kin k;
  kinematics(v, q, NULL, &k);
  if (x1) *x1 = k.x1; /* eq. (2) */
  if (z1) *z1 = k.z1; /* eq. (3) */
}

double analytic_tire_force(const cfg_vehicle *v, double z1, double Y) {
  const cfg_station *s = &v->station[0];
  return vehicle_tire_force(s->kt, s->tire, Y - z1);
}

void analytic_mass_matrix(const cfg_vehicle *v, const double q[2], double M[4]) {
  kin k;
  kinematics(v, q, NULL, &k);
  mass_matrix(v, &k, M);
}

void analytic_forces(const cfg_vehicle *v, const double q[2], const double qd[2], double Y,
                     double f[2]) {
  kin k;
  kinematics(v, q, qd, &k);
  forces(v, &k, q, qd, Y, f);
}

void analytic_accel(const cfg_vehicle *v, const double q[2], const double qd[2], double Y,
                    double qdd[2]) {
  kin k;
  double M[4], f[2];
  kinematics(v, q, qd, &k);
  mass_matrix(v, &k, M);
  forces(v, &k, q, qd, Y, f);
  solve2(M, f, qdd);
}

double analytic_energy(const cfg_vehicle *v, const double q[2], const double qd[2], double Y,
                       double *T, double *V) {
  const cfg_station *s = &v->station[0];
  kin k;
  kinematics(v, q, NULL, &k);
  double x1d = k.B * qd[0] + s->Lt * k.cb * qd[1];
  double z1d = k.A * qd[0] + s->Lt * k.sb * qd[1];
  double t = 0.5 * v->hull.I * qd[0] * qd[0] + 0.5 * s->m1 * (x1d * x1d + z1d * z1d);
  double u = v->hull.m * v->g * 0.5 * s->L * k.st + s->m1 * v->g * k.z1 + element_energy(s, q[1]) +
             vehicle_tire_energy(s->kt, s->tire, Y - k.z1);
  if (T) *T = t;
  if (V) *V = u;
  return t + u;
}

double analytic_power(const cfg_vehicle *v, const double q[2], const double qd[2], double Y,
                      double Ydot) {
  const cfg_station *s = &v->station[0];
  double z1;
  analytic_wheel(v, q, NULL, &z1);
  return element_damper_power(s, q[1], qd[1]) + analytic_tire_force(v, z1, Y) * Ydot;
}

/* ---------------------------------------------------------------- weapon recoil */

double analytic_recoil_moment(const cfg_ext_load *l, double theta, double F_R) {
  double c = cos(theta), s = sin(theta), e = l->u.recoil.elevation_rad + theta;
  double Tx = c * l->x_m - s * l->z_m, Tz = s * l->x_m + c * l->z_m; /* T in the world */
  double Fx = -F_R * cos(e), Fz = -F_R * sin(e);                     /* along the bore, back */
  return Tx * Fz - Tz * Fx;
}

double analytic_recoil_q(const cfg_vehicle *v, double t, double t_piece, double theta) {
  double Q = 0.0;
  for (int i = 0; i < v->nload; i++) {
    const cfg_ext_load *l = &v->load[i];
    if (l->kind != CFG_LOAD_RECOIL_PULSE) continue;
    double F = vehicle_recoil_force_in(l, t, t_piece);
    if (F != 0.0) Q += analytic_recoil_moment(l, theta, F);
  }
  return Q;
}

/* The right limit of the loads at an output time: their piece just after t (1e-9 s, far
   below an output interval and far above the rounding of a corner's time) */
#define ROW_PIECE_AFTER_S 1e-9

void analytic_row(const cfg_vehicle *v, double t, double Y, const double x[4],
                  double row[TR_NCOL]) {
  const cfg_station *s = &v->station[0];
  kin k;
  double M[4], f[2], qdd[2];
  kinematics(v, x, x + 2, &k); /* once for q'', x1, z1 and the tyre force */
  mass_matrix(v, &k, M);
  forces(v, &k, x, x + 2, Y, f);
  if (v->nload > 0) f[0] += analytic_recoil_q(v, t, t + ROW_PIECE_AFTER_S, x[0]); /* on theta */
  solve2(M, f, qdd);
  row[TR_T] = t;
  row[TR_Y] = Y;
  row[TR_THETA] = x[0];
  row[TR_PHI] = x[1];
  row[TR_THETA_D] = x[2];
  row[TR_PHI_D] = x[3];
  row[TR_THETA_DD] = qdd[0];
  row[TR_PHI_DD] = qdd[1];
  row[TR_X1] = k.x1;
  row[TR_Z1] = k.z1;
  row[TR_FT] = analytic_tire_force(v, k.z1, Y);
  row[TR_TQ] = analytic_element_moment(s, x[1], x[3]);
  /* the station's point on the hull, x_p = L: z_p = x_p sin(theta), so
     a_z = x_p (theta'' cos(theta) - theta'^2 sin(theta)) (integ_emit scales it to [ride]) */
  row[TR_AZ] = s->L * (qdd[0] * cos(x[0]) - x[2] * x[2] * sin(x[0]));
}
