/* Linearized modes of the station about a static equilibrium.
 *
 *   x = (theta, phi, th', phi'),  x' = A x,
 *   A = [ 0           1             ]
 *       [ -M^-1 K     -M^-1 C       ],   C = diag(0, ct),
 *
 * with M the mass matrix of eq. (1) and (4) and K = -df/dq the analytic stiffness of
 * linearize_internal.h (f = 0 at the equilibrium, so dM^-1/dq f drops out). Eigenvalues by LAPACKE
 * dgeev. A complex pair lambda = re +- i im gives fn = |lambda|/2pi, zeta = -re/|lambda| and
 * fd = im/2pi; a real eigenvalue is an overdamped (non-oscillatory) motion with tau = -1/re.
 */
#include "linearize_internal.h"
#include "strut_internal.h"
#include "vehicle.h"

#include <lapacke.h>
#undef I /* lapacke.h pulls in complex.h; I is the station inertia field here */
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- linearization */

void analytic_static_stiffness(const cfg_vehicle *v, const double q[2], double Y, double K[4]) {
  const cfg_station *s = &v->station[0];
  double th = q[0], beta = s->alpha + q[1] + th;
  double sb = sin(beta), cb = cos(beta);
  double A = s->Lt * sb + s->L * cos(th) + s->d * sin(th);
  double B = -s->L * sin(th) + s->d * cos(th) + s->Lt * cb;
  double z1;
  analytic_wheel(v, q, NULL, &z1);
  double F = analytic_tire_force(v, z1, Y);
  /* the tyre's dF/d(Y - z1): 0 while lifted off */
  double kt = vehicle_tire_stiffness(s->kt, s->tire, Y - z1);
  double w = F - s->m1 * v->g; /* net upward force on the wheel, N */
  K[0] = kt * A * A - w * B - v->hull.m * v->g * 0.5 * s->L * sin(th);
  K[1] = kt * A * s->Lt * sb - w * s->Lt * cb;
  K[2] = K[1];
  if (s->element == CFG_ELEMENT_HYDROGAS) { /* the strut's -dQ/dphi in the bar's place */
    double k_arm, c_arm;
    strut_linear(&s->hg, s->alpha, strut_l0(&s->hg, s->alpha), q[1], &k_arm, &c_arm);
    K[3] = kt * s->Lt * s->Lt * sb * sb - w * s->Lt * cb + k_arm;
    return;
  }
  K[3] = kt * s->Lt * s->Lt * sb * sb - w * s->Lt * cb + s->k;
}

/* the element's linear damping on phi' at rest, N m s/rad: ct, or the strut's c_lin (dl/dphi)^2 */
static double element_damping(const cfg_station *s, double phi) {
  if (s->element != CFG_ELEMENT_HYDROGAS) return s->ct;
  double k_arm, c_arm;
  strut_linear(&s->hg, s->alpha, strut_l0(&s->hg, s->alpha), phi, &k_arm, &c_arm);
  return c_arm;
}

void analytic_static_state_matrix(const cfg_vehicle *v, const double q[2], double Y, double c_extra,
                                  double A[16]) {
  const cfg_station *s = &v->station[0];
  double M[4], K[4];
  analytic_mass_matrix(v, q, M);
  analytic_static_stiffness(v, q, Y, K);
  double det = M[0] * M[3] - M[1] * M[2];
  double Mi[4] = {M[3] / det, -M[1] / det, -M[2] / det, M[0] / det};
  double ct = element_damping(s, q[1]);
  memset(A, 0, 16 * sizeof *A);
  A[0 * 4 + 2] = 1.0;
  A[1 * 4 + 3] = 1.0;
  for (int i = 0; i < 2; i++) {
    for (int j = 0; j < 2; j++) {
      A[(2 + i) * 4 + j] = -(Mi[i * 2 + 0] * K[0 * 2 + j] + Mi[i * 2 + 1] * K[1 * 2 + j]);
    }
    /* damping: C = diag(0, ct), so only the phi' column */
    A[(2 + i) * 4 + 3] = -Mi[i * 2 + 1] * ct;
    A[(2 + i) * 4 + 2 + i] -= c_extra;
  }
}

int analytic_check_station(const cfg_vehicle *v, px_err *err) {
  /* the paper's equations are one station's: another vehicle is refused, not run as station 0 */
  int rc = cfg_check_vehicle_shape("analytic", v, err);
  if (rc == PX_OK) rc = cfg_check_vehicle_loads("analytic", v, CFG_LOADS_RECOIL, err);
  if (rc != PX_OK) return rc;
  const cfg_station *s = &v->station[0];
  struct {
    const char *name;
    double v;
    int strict; /* 1: > 0, 0: >= 0 */
  } f[] = {{"sprung_mass_kg", v->hull.m, 1},
           {"unsprung_mass_kg", s->m1, 1},
           {"pitch_inertia_kgm2", v->hull.I, 1},
           {"tire_stiffness_N_per_m", s->kt, 1},
           {"torsion_stiffness_Nm_per_rad", s->k, 0},
           {"torsion_damping_Nms_per_rad", s->ct, 0},
           {"hinge_to_station_m", s->L, 0},
           {"arm_length_m", s->Lt, 1},
           {"pivot_drop_m", s->d, 0},
           {"gravity_m_per_s2", v->g, 1}};
  for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
    if (!isfinite(f[i].v) || f[i].v < 0.0 || (f[i].strict && f[i].v == 0.0))
      return px_errorf(err, PX_EINPUT, "[station] %s: read %g; accepted: a finite number %s 0",
                       f[i].name, f[i].v, f[i].strict ? ">" : ">=");
  }
  if (!isfinite(s->alpha))
    return px_errorf(err, PX_EINPUT, "[station] rebound_angle_deg: read %g; accepted: finite",
                     s->alpha * 180.0 / M_PI);
  return PX_OK;
}

/* ---------------------------------------------------------------- modes */

static int cmp_mode(const void *a, const void *b) {
  const analytic_mode *x = a, *y = b;
  return (x->fn_hz > y->fn_hz) - (x->fn_hz < y->fn_hz);
}

int analytic_modes_compute(const cfg_vehicle *v, const analytic_equilibrium *eq, analytic_modes *md,
                           px_err *err) {
  if (!v || !eq || !md) return px_errorf(err, PX_EINPUT, "analytic_modes_compute: NULL argument");
  int st = analytic_check_station(v, err);
  if (st != PX_OK) return st;
  if (!isfinite(eq->theta) || !isfinite(eq->phi) || !isfinite(eq->Y0))
    return px_errorf(err, PX_EINPUT,
                     "analytic_modes_compute: equilibrium theta %g rad, phi %g rad, Y0 %g m; "
                     "accepted: finite values",
                     eq->theta, eq->phi, eq->Y0);
  memset(md, 0, sizeof *md);
  double q[2] = {eq->theta, eq->phi};
  analytic_static_state_matrix(v, q, eq->Y0, 0.0, md->A);

  double a[16], vr[16];
  memcpy(a, md->A, sizeof a);
  lapack_int info =
      LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', 4, a, 4, md->eig_re, md->eig_im, NULL, 1, vr, 4);
  if (info != 0)
    return px_errorf(err, PX_ERUN,
                     "analytic_modes_compute: LAPACKE_dgeev returned %d at theta %.6g rad, phi "
                     "%.6g rad (the state matrix has a non-finite entry or did not converge)",
                     (int)info, eq->theta, eq->phi);

  double scale = 0.0;
  for (int j = 0; j < 4; j++)
    scale = fmax(scale, hypot(md->eig_re[j], md->eig_im[j]));
  /* stable: no eigenvalue with a positive real part beyond round-off, none at zero, and a
   * positive definite stiffness (so that ct = 0 counts as stable with real frequencies) */
  double K[4];
  analytic_static_stiffness(v, q, eq->Y0, K);
  int stable = K[0] > 0.0 && K[0] * K[3] - K[1] * K[2] > 0.0;
  for (int j = 0; j < 4; j++) {
    double mag = hypot(md->eig_re[j], md->eig_im[j]);
    if (md->eig_re[j] > 1e-9 * scale || mag <= 1e-12 * scale) stable = 0;
  }
  md->stable = stable;

  int n = 0;
  for (int j = 0; j < 4; j++) {
    double re = md->eig_re[j], im = md->eig_im[j];
    if (im < 0.0) continue; /* the conjugate of a pair listed at j - 1 */
    analytic_mode *m = &md->mode[n++];
    double mag = hypot(re, im);
    double v[2]; /* |theta|, |phi| parts of the eigenvector */
    for (int i = 0; i < 2; i++)
      v[i] = im > 0.0 && j + 1 < 4 ? hypot(vr[i * 4 + j], vr[i * 4 + j + 1]) : fabs(vr[i * 4 + j]);
    double vmax = fmax(v[0], v[1]);
    m->oscillatory = im > 0.0;
    m->re = re;
    m->im = im;
    m->fn_hz = mag / (2.0 * M_PI);
    m->zeta = mag > 0.0 ? -re / mag : 0.0;
    m->fd_hz = im / (2.0 * M_PI);
    m->tau_s = im > 0.0 || re == 0.0 ? 0.0 : -1.0 / re;
    m->shape[0] = vmax > 0.0 ? v[0] / vmax : 0.0;
    m->shape[1] = vmax > 0.0 ? v[1] / vmax : 0.0;
    if (im > 0.0) j++; /* skip the conjugate */
  }
  md->n = n;
  qsort(md->mode, (size_t)n, sizeof md->mode[0], cmp_mode);
  return PX_OK;
}
