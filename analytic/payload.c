/* The station with a crane payload (issue 22, section 3): a third degree of freedom, and the
 * equations written for n degrees of freedom, q = (theta, phi, psi), so that a vehicle of 2 + N
 * (issue 23) is the same code with a longer q. Derivation: docs/model.md, "The crane payload".
 *
 * The boom tip B = (bx, bz) in the hull frame is, in the world (O at the origin, z up),
 *   xB = bx cos(th) - bz sin(th),   zB = bx sin(th) + bz cos(th)
 * and the payload, a point mass mp on a rigid cable of length l at the cable's absolute angle
 * psi from the downward vertical, is at (xB + l sin(psi), zB - l cos(psi)). With
 *   C = l (xB sin(psi) - zB cos(psi)),   D = l (xB cos(psi) + zB sin(psi))
 * (dC/dth = -D, dC/dpsi = D) the payload adds
 *   T_p = mp/2 (rB^2 th'^2 + 2 C th' psi' + l^2 psi'^2),  rB^2 = bx^2 + bz^2
 *   V_p = mp g (zB - l cos(psi))
 * and Lagrange's equations give the mass matrix entries
 *   M[th][th] += mp rB^2,   M[th][psi] = M[psi][th] = mp C,   M[psi][psi] = mp l^2
 * and the right-hand side terms
 *   f_th  += -mp D psi'^2 - mp g xB + c (psi' - th')
 *   f_psi  =  mp D th'^2  - mp g l sin(psi) - c (psi' - th')
 * where c (psi' - th') is the sheave's damping torque: -c (psi' - th') on the cable, its
 * reaction on the hull. The station's own terms (eq. (1) to (4)) are model.c's, unchanged.
 *
 * The system M q'' = f is solved by LAPACK's dgesv (an LU with partial pivoting), for any n.
 * The paper's two degrees of freedom keep model.c's 2x2 solve and the integrators' fused one:
 * their results are unchanged to the bit (scripts/same-output).
 */
#include "analytic.h"
#include "vehicle.h"

#include <lapacke.h>
#undef I /* lapacke.h pulls in complex.h */

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* the payload's geometry at q: xB, zB, C, D (see above) */
typedef struct pkin {
  double mp, l, c, rB2;
  double xB, zB, sp, cp, C, D;
} pkin;

static void payload_kinematics(const cfg_ext_load *p, const double q[], pkin *k) {
  double st = sin(q[0]), ct = cos(q[0]);
  k->mp = p->u.crane.mass_kg;
  k->l = p->u.crane.cable_m;
  k->c = p->u.crane.damping_Nms;
  k->rB2 = p->x_m * p->x_m + p->z_m * p->z_m;
  k->xB = p->x_m * ct - p->z_m * st;
  k->zB = p->x_m * st + p->z_m * ct;
  k->sp = sin(q[2]);
  k->cp = cos(q[2]);
  k->C = k->l * (k->xB * k->sp - k->zB * k->cp);
  k->D = k->l * (k->xB * k->cp + k->zB * k->sp);
}

int analytic_ndof(const cfg_vehicle *v) {
  return cfg_vehicle_payload(v) ? 3 : 2;
}

void analytic_mass_matrix_n(const cfg_vehicle *v, const double q[], double M[]) {
  int n = analytic_ndof(v);
  double M2[4];
  analytic_mass_matrix(v, q, M2);
  memset(M, 0, sizeof(double) * (size_t)(n * n));
  M[0] = M2[0];
  M[1] = M2[1];
  M[n] = M2[2];
  M[n + 1] = M2[3];
  const cfg_ext_load *p = cfg_vehicle_payload(v);
  if (!p) return;
  pkin k;
  payload_kinematics(p, q, &k);
  M[0] += k.mp * k.rB2;
  M[2] = M[2 * n] = k.mp * k.C;
  M[2 * n + 2] = k.mp * k.l * k.l;
}

void analytic_forces_n(const cfg_vehicle *v, const double q[], const double qd[], double Y,
                       double f[]) {
  analytic_forces(v, q, qd, Y, f); /* the station's eq. (1) and (4) */
  const cfg_ext_load *p = cfg_vehicle_payload(v);
  if (!p) return;
  pkin k;
  payload_kinematics(p, q, &k);
  double rel = qd[2] - qd[0]; /* the cable's rate relative to the hull, psi' - theta' */
  double damp = k.c * rel;    /* the sheave's torque on the hull; minus it on the cable */
  f[0] += -k.mp * k.D * qd[2] * qd[2] - k.mp * v->g * k.xB + damp;
  f[2] = k.mp * k.D * qd[0] * qd[0] - k.mp * v->g * k.l * k.sp - damp;
}

/* M x = b for n unknowns by LAPACK dgesv (M and b overwritten); 0 or LAPACK's info */
static int solve_n(int n, double M[], double b[]) {
  lapack_int ipiv[ANALYTIC_NDOF_MAX];
  return (int)LAPACKE_dgesv(LAPACK_ROW_MAJOR, n, 1, M, n, ipiv, b, 1);
}

int analytic_accel_n(const cfg_vehicle *v, const double q[], const double qd[], double Y,
                     double qdd[]) {
  int n = analytic_ndof(v);
  double M[ANALYTIC_NDOF_MAX * ANALYTIC_NDOF_MAX];
  analytic_mass_matrix_n(v, q, M);
  analytic_forces_n(v, q, qd, Y, qdd);
  return solve_n(n, M, qdd);
}

double analytic_energy_n(const cfg_vehicle *v, const double q[], const double qd[], double Y,
                         double *T, double *V) {
  double t, u;
  analytic_energy(v, q, qd, Y, &t, &u);
  const cfg_ext_load *p = cfg_vehicle_payload(v);
  if (p) {
    pkin k;
    payload_kinematics(p, q, &k);
    /* the payload's velocity in the world, from its position's derivative */
    double xd = -k.zB * qd[0] + k.l * k.cp * qd[2];
    double zd = k.xB * qd[0] + k.l * k.sp * qd[2];
    t += 0.5 * k.mp * (xd * xd + zd * zd);
    u += k.mp * v->g * (k.zB - k.l * k.cp);
  }
  if (T) *T = t;
  if (V) *V = u;
  return t + u;
}

double analytic_power_n(const cfg_vehicle *v, const double q[], const double qd[], double Y,
                        double Ydot) {
  double pw = analytic_power(v, q, qd, Y, Ydot);
  const cfg_ext_load *p = cfg_vehicle_payload(v);
  if (p) {
    double rel = qd[2] - qd[0];
    pw -= p->u.crane.damping_Nms * rel * rel;
  }
  return pw;
}

/* ---------------------------------------------------------------- statics */

/* K = -df/dq at rest (qd = 0), n x n row-major, by central differences of analytic_forces_n */
static void stiffness_n(const cfg_vehicle *v, const double q[], double Y0, double K[]) {
  int n = analytic_ndof(v);
  double zero[ANALYTIC_NDOF_MAX] = {0}, qp[ANALYTIC_NDOF_MAX], fp[ANALYTIC_NDOF_MAX],
         fm[ANALYTIC_NDOF_MAX];
  for (int j = 0; j < n; j++) {
    double h = 1e-7 * fmax(1.0, fabs(q[j]));
    memcpy(qp, q, sizeof(double) * (size_t)n);
    qp[j] = q[j] + h;
    analytic_forces_n(v, qp, zero, Y0, fp);
    qp[j] = q[j] - h;
    analytic_forces_n(v, qp, zero, Y0, fm);
    for (int i = 0; i < n; i++)
      K[i * n + j] = -(fp[i] - fm[i]) / (2.0 * h);
  }
}

int analytic_statics_n(const cfg_vehicle *v, double Y0, double q[], int *iterations, px_err *err) {
  int rc = cfg_check_vehicle_shape("analytic", v, err);
  if (rc == PX_OK)
    rc = cfg_check_vehicle_loads("analytic", v, CFG_LOADS_CRANE | CFG_LOADS_RECOIL, err);
  if (rc != PX_OK) return rc;
  int n = analytic_ndof(v);
  double zero[ANALYTIC_NDOF_MAX] = {0}, f[ANALYTIC_NDOF_MAX],
         K[ANALYTIC_NDOF_MAX * ANALYTIC_NDOF_MAX];
  const cfg_station *s = &v->station[0];
  double scale = v->hull.m * v->g * 0.5 * s->L + s->m1 * v->g * s->L; /* the gravity moment */
  memset(q, 0, sizeof(double) * (size_t)n); /* from rebound, the cable hanging */
  for (int it = 1; it <= 50; it++) {
    analytic_forces_n(v, q, zero, Y0, f);
    double res = 0.0;
    for (int i = 0; i < n; i++)
      res = fmax(res, fabs(f[i]));
    if (iterations) *iterations = it;
    if (res <= 1e-10 * scale) {
      /* stable: K positive definite (Cholesky succeeds) */
      stiffness_n(v, q, Y0, K);
      if (LAPACKE_dpotrf(LAPACK_ROW_MAJOR, 'U', n, K, n) != 0)
        return px_errorf(err, PX_ERUN,
                         "analytic: the static point at theta %.6g rad, phi %.6g rad is not "
                         "stable (the stiffness is not positive definite)",
                         q[0], q[1]);
      return PX_OK;
    }
    stiffness_n(v, q, Y0, K); /* Newton: K dq = f */
    if (solve_n(n, K, f) != 0 || !isfinite(f[0])) break;
    for (int i = 0; i < n; i++)
      q[i] += f[i];
  }
  return px_errorf(err, PX_ERUN,
                   "analytic: no static point with the payload from rebound in 50 Newton steps "
                   "(theta %.6g rad, phi %.6g rad)",
                   q[0], q[1]);
}

/* ---------------------------------------------------------------- linearized modes */

static int cmp_fn(const void *a, const void *b) {
  const analytic_mode *x = a, *y = b;
  return (x->fn_hz > y->fn_hz) - (x->fn_hz < y->fn_hz);
}

int analytic_modes_n(const cfg_vehicle *v, const double q[], double Y0, analytic_mode mode[],
                     int *nmode, px_err *err) {
  int n = analytic_ndof(v), m = 2 * n;
  double M[ANALYTIC_NDOF_MAX * ANALYTIC_NDOF_MAX], K[ANALYTIC_NDOF_MAX * ANALYTIC_NDOF_MAX],
      Cd[ANALYTIC_NDOF_MAX * ANALYTIC_NDOF_MAX];
  analytic_mass_matrix_n(v, q, M);
  stiffness_n(v, q, Y0, K);
  /* C = -df/dq' at rest, by central differences (the dampers; the velocity-squared terms
     vanish at rest) */
  double qd[ANALYTIC_NDOF_MAX] = {0}, fp[ANALYTIC_NDOF_MAX], fm[ANALYTIC_NDOF_MAX];
  for (int j = 0; j < n; j++) {
    qd[j] = 1e-6;
    analytic_forces_n(v, q, qd, Y0, fp);
    qd[j] = -1e-6;
    analytic_forces_n(v, q, qd, Y0, fm);
    qd[j] = 0.0;
    for (int i = 0; i < n; i++)
      Cd[i * n + j] = -(fp[i] - fm[i]) / 2e-6;
  }
  /* M^-1 [K C]: n right-hand sides at once */
  double B[ANALYTIC_NDOF_MAX * 2 * ANALYTIC_NDOF_MAX];
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      B[i * m + j] = K[i * n + j];
      B[i * m + n + j] = Cd[i * n + j];
    }
  lapack_int ipiv[ANALYTIC_NDOF_MAX];
  if (LAPACKE_dgesv(LAPACK_ROW_MAJOR, n, m, M, n, ipiv, B, m) != 0)
    return px_errorf(err, PX_ERUN, "analytic: the mass matrix is singular at the static point");
  double A[4 * ANALYTIC_NDOF_MAX * ANALYTIC_NDOF_MAX] = {0};
  for (int i = 0; i < n; i++) {
    A[i * m + n + i] = 1.0;
    for (int j = 0; j < m; j++)
      A[(n + i) * m + j] = -B[i * m + j];
  }
  double re[2 * ANALYTIC_NDOF_MAX], im[2 * ANALYTIC_NDOF_MAX];
  if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', m, A, m, re, im, NULL, 1, NULL, 1) != 0)
    return px_errorf(err, PX_ERUN, "analytic: LAPACKE_dgeev failed on the state matrix");
  int k = 0;
  for (int j = 0; j < m; j++) {
    if (im[j] < 0.0) continue;
    analytic_mode *md = &mode[k++];
    memset(md, 0, sizeof *md);
    double mag = hypot(re[j], im[j]);
    md->oscillatory = im[j] > 0.0;
    md->re = re[j];
    md->im = im[j];
    md->fn_hz = mag / (2.0 * M_PI);
    md->zeta = mag > 0.0 ? -re[j] / mag : 0.0;
    md->fd_hz = im[j] / (2.0 * M_PI);
    md->tau_s = im[j] > 0.0 || re[j] == 0.0 ? 0.0 : -1.0 / re[j];
  }
  *nmode = k;
  qsort(mode, (size_t)k, sizeof mode[0], cmp_fn);
  return PX_OK;
}
