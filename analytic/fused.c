/* The fused right-hand side of the integrators (integ_internal.h), as public functions. */
#include "integ_internal.h"

void analytic_fused_init(analytic_fused *p, const cfg_vehicle *v) {
  const cfg_station *s = &v->station[0];
  p->I = v->hull.I;
  p->m1 = s->m1;
  p->kt = s->kt;
  p->k = s->k;
  p->ct = s->ct;
  p->L = s->L;
  p->Lt = s->Lt;
  p->alpha = s->alpha;
  p->d = s->d;
  p->m1g = s->m1 * v->g;
  p->mgL2 = v->hull.m * v->g * 0.5 * s->L;
  p->z1c = s->Lt * cos(s->alpha) + s->d;
  p->unilateral = s->tire == CFG_TIRE_UNILATERAL;
  p->strut = s->element == CFG_ELEMENT_HYDROGAS;
  p->hg = s->hg;
  p->l0 = p->strut ? strut_l0(&s->hg, s->alpha) : 0.0;
}

double analytic_fused_z1(const analytic_fused *p, const double x[2]) {
  return integ_z1(p, x);
}

void analytic_fused_accel(const analytic_fused *p, const double x[4], double Y_m,
                          double qdd_rad_s2[2]) {
  integ_accel(p, x, Y_m, qdd_rad_s2);
}
