/* The hydro-gas strut as cfg_load checks it (config.h, cfg_hydrogas_scan): its own small
 * geometry in the hull frame, from the arm pivot P,
 *   psi = alpha + phi + delta,  R - P = r (sin psi, -cos psi),  C - P = (cx, cz),
 *   l(phi) = |R - C|,  dl/dphi = (R - C) . r (cos psi, sin psi) / l,
 * and the gas law of docs/model.md. The engines compute the same strut from their own
 * kinematics; this one only says whether a config can run. */
#include "config.h"

#include <math.h>

double cfg_hydrogas_length(const cfg_hydrogas *hg, double alpha, double phi) {
  double psi = alpha + phi + hg->delta;
  return hypot(hg->r * sin(psi) - hg->cx, -hg->r * cos(psi) - hg->cz);
}

/* the gas's moment about the pivot that holds the arm up at phi, N m: -F_gas dl/dphi */
static double gas_moment(const cfg_hydrogas *hg, double alpha, double l0, double phi) {
  double psi = alpha + phi + hg->delta;
  double ux = hg->r * sin(psi) - hg->cx, uz = -hg->r * cos(psi) - hg->cz;
  double l = hypot(ux, uz), dl = (ux * hg->r * cos(psi) + uz * hg->r * sin(psi)) / l;
  double V = hg->V0 - hg->A * (l0 - l);
  double F = hg->A * (hg->p0 * pow(hg->V0 / V, hg->n) - hg->patm);
  return -F * dl;
}

/* the wheel load's moment about the pivot at phi, N m (the hinged hull at theta = 0) */
static double load_moment(const cfg_vehicle *v, double phi) {
  const cfg_station *s = &v->station[0];
  double arm = s->Lt * sin(s->alpha + phi);
  return v->hull.m * v->g * 0.5 * s->L * arm / (s->L + arm);
}

void cfg_hydrogas_scan(const cfg_vehicle *v, cfg_hg_scan *o) {
  const cfg_station *s = &v->station[0];
  const cfg_hydrogas *hg = &s->hg;
  double pm = hg->phi_max;
  o->l0 = cfg_hydrogas_length(hg, s->alpha, 0.0);
  /* l^2 = r^2 + |c|^2 - 2 r (cx sin psi - cz cos psi): shortest at an end of the range or where
     (sin psi, -cos psi) points along (cx, cz) */
  double cand[3] = {0.0, pm, NAN};
  double star = atan2(hg->cx, -hg->cz) - s->alpha - hg->delta;
  star -= 2.0 * M_PI * floor(star / (2.0 * M_PI));
  if (star <= pm) cand[2] = star;
  o->l_min = INFINITY;
  o->phi_l_min = 0.0;
  for (int i = 0; i < 3; i++) {
    if (isnan(cand[i])) continue;
    double l = cfg_hydrogas_length(hg, s->alpha, cand[i]);
    if (l < o->l_min) o->l_min = l, o->phi_l_min = cand[i];
  }
  o->V_min = hg->V0 - hg->A * (o->l0 - o->l_min);
  o->x_max = o->l0 - cfg_hydrogas_length(hg, s->alpha, pm);
  o->phi_static = o->x_static = NAN;
  o->M_end = o->M_req = NAN;
  if (!(o->V_min > 0.0) || !(o->l_min > 0.0)) return;
  o->M_end = gas_moment(hg, s->alpha, o->l0, pm);
  o->M_req = load_moment(v, pm);
  /* the first phi where the gas holds the load: 1000 intervals, then bisection */
  const int N = 1000;
  double prev = 0.0, dprev = gas_moment(hg, s->alpha, o->l0, 0.0) - load_moment(v, 0.0);
  if (dprev >= 0.0) { /* held at full rebound already: the arm rests at or above phi = 0 */
    o->phi_static = 0.0;
  } else {
    for (int i = 1; i <= N; i++) {
      double ph = pm * i / N, dd = gas_moment(hg, s->alpha, o->l0, ph) - load_moment(v, ph);
      if (dd >= 0.0) {
        double lo = prev, hi = ph;
        for (int k = 0; k < 60; k++) {
          double mid = 0.5 * (lo + hi);
          if (gas_moment(hg, s->alpha, o->l0, mid) - load_moment(v, mid) >= 0.0)
            hi = mid;
          else
            lo = mid;
        }
        o->phi_static = hi;
        break;
      }
      prev = ph, dprev = dd;
    }
  }
  if (!isnan(o->phi_static)) o->x_static = o->l0 - cfg_hydrogas_length(hg, s->alpha, o->phi_static);
}

void cfg_hydrogas_arm_max(const cfg_vehicle *v, double *k, double *c) {
  const cfg_station *s = &v->station[0];
  const cfg_hydrogas *hg = &s->hg;
  double l0 = cfg_hydrogas_length(hg, s->alpha, 0.0), h = 1e-6;
  *k = *c = 0.0;
  for (int i = 0; i <= 32; i++) { /* the gas's moment's slope and c_lin dl^2 over the range */
    double ph = hg->phi_max * i / 32.0;
    double kk =
        (gas_moment(hg, s->alpha, l0, ph + h) - gas_moment(hg, s->alpha, l0, ph - h)) / (2.0 * h);
    double dl =
        (cfg_hydrogas_length(hg, s->alpha, ph + h) - cfg_hydrogas_length(hg, s->alpha, ph - h)) /
        (2.0 * h);
    if (isfinite(kk)) *k = fmax(*k, fabs(kk));
    *c = fmax(*c, hg->c_lin * dl * dl);
  }
}
