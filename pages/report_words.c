/* Words for the reports: each criterion, the verdict and the divergence of the models as
 * sentences, built only from what was compared (no number is written here by hand). */
#include "pages.h"
#include "pages_internal.h"

#include <math.h>
#include <stdarg.h>
#include <string.h>

/* ---------------------------------------------------------------- helpers */

/* appends to buf (capacity n, at most n - 1 bytes used) */
static void add(char *buf, size_t n, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static void add(char *buf, size_t n, const char *fmt, ...) {
  size_t len = strlen(buf);
  if (len + 1 >= n) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf + len, n - len, fmt, ap);
  va_end(ap);
}

static const cmp_channel *find(const cmp_result *c, const char *name) {
  for (size_t i = 0; i < c->nchan; i++)
    if (!strcmp(c->chan[i].name, name)) return &c->chan[i];
  return NULL;
}

/* ---------------------------------------------------------------- criteria */

size_t run_criterion_sentence(const cmp_result *c, const cmp_criterion *k, char *buf, size_t n) {
  const char *ch = k->channel;
  double v = k->value, tol = k->tolerance;
  buf[0] = '\0';
  if (!strncmp(k->name, "ride_", 5)) { /* run/ride.c words its own: a metric, not a channel */
    snprintf(buf, n, "%s", strncmp(k->message, "ride: ", 6) ? k->message : k->message + 6);
    return strlen(buf);
  }
  switch (k->kind) {
  case CMP_K_PEAK:
  case CMP_K_RMS:
    snprintf(buf, n, "%s %s deviation %+.3g %% is %s ±%.6g %%",
             k->kind == CMP_K_PEAK ? "peak |x| of" : "RMS", ch, 100 * v,
             fabs(v) <= tol ? "within" : "outside", 100 * tol);
    if (k->pass && !(fabs(v) <= tol))
      add(buf, n, ", but the difference is below the channel's noise floor");
    break;
  case CMP_K_NRMSE:
    snprintf(buf, n, "NRMSE of %s %.3g %% is %s the %.6g %% allowed", ch, 100 * v,
             v <= tol ? "within" : "above", 100 * tol);
    break;
  case CMP_K_CORR:
    snprintf(buf, n, "correlation of %s %.6f is %s the minimum %.6g", ch, v,
             v >= tol ? "at or above" : "below", tol);
    break;
  case CMP_K_TUBE:
    snprintf(buf, n, "%.3g %% of the points of %s lie outside its tube, %s the %.6g %% allowed",
             100 * v, ch, v <= tol ? "within" : "more than", 100 * tol);
    break;
  case CMP_K_BAND: {
    const cmp_channel *h = find(c, ch);
    snprintf(buf, n, "1/3-octave band levels of %s differ by at most %.3g dB", ch, v);
    if (h && isfinite(h->band_worst_Hz)) add(buf, n, " (at %.3g Hz)", h->band_worst_Hz);
    add(buf, n, ", %s ±%.6g dB", fabs(v) <= tol ? "within" : "outside", tol);
    break;
  }
  default:
    snprintf(buf, n, "%s %s measured %.6g against %.6g", ch, k->name, v, tol);
  }
  if (k->pass && (k->kind == CMP_K_NRMSE || k->kind == CMP_K_TUBE) && !(v <= tol))
    add(buf, n, ", but the difference is below the channel's noise floor");
  return strlen(buf);
}

size_t run_verdict_words(const cmp_result *c, char *buf, size_t n) {
  size_t pass = 0;
  for (size_t i = 0; i < c->ncrit; i++)
    pass += c->crit[i].pass != 0;
  snprintf(buf, n, "%zu of %zu criteria pass", pass, c->ncrit);
  const char *sep = "; failing: ";
  for (size_t i = 0; i < c->ncrit; i++) {
    if (c->crit[i].pass) continue;
    add(buf, n, "%s%s %s", sep, c->crit[i].channel, c->crit[i].name);
    sep = ", ";
  }
  return strlen(buf);
}

/* ---------------------------------------------------------------- divergence */

/* "in both models", "in the ode model only", ... for a state flag on each side (-1 unknown) */
static const char *where(int r, int t, const char *ref, const char *test, char *tmp, size_t n) {
  if (r == 1 && t == 1) return "in both models";
  if (r == 1 || t == 1) {
    snprintf(tmp, n, "in the %s model only", r == 1 ? ref : test);
    return tmp;
  }
  return NULL;
}

/* the first gated channel to leave its tube (NULL: none) */
static const cmp_channel *first_divergence(const cmp_result *c) {
  const cmp_channel *best = NULL;
  for (size_t i = 0; i < c->nchan; i++) {
    const cmp_channel *h = &c->chan[i];
    if (!h->criteria || !isfinite(h->t_diverge_s)) continue;
    if (!best || h->t_diverge_s < best->t_diverge_s) best = h;
  }
  return best;
}

static void state_words(const cmp_channel *h, const char *ref, const char *test, char *buf,
                        size_t n) {
  char tmp[96];
  const char *arm = where(h->div_ref_arm_up, h->div_test_arm_up, ref, test, tmp, sizeof tmp);
  if (arm)
    add(buf, n, ": the arm is past the horizontal %s", arm);
  else if (h->div_ref_arm_up == 0 && h->div_test_arm_up == 0)
    add(buf, n, ": the arm is below the horizontal in both models");
  else
    add(buf, n, ": the state there");
  if (isfinite(h->div_ref_phi) && isfinite(h->div_test_phi))
    add(buf, n, " (phi %.2g rad in the %s, %.2g rad in the %s", h->div_ref_phi, ref,
        h->div_test_phi, test);
  if (isfinite(h->div_ref_theta) && isfinite(h->div_test_theta))
    add(buf, n, "%stheta %.3g and %.3g rad", isfinite(h->div_ref_phi) ? "; " : " (",
        h->div_ref_theta, h->div_test_theta);
  if (isfinite(h->div_ref_phi) || isfinite(h->div_ref_theta)) add(buf, n, ")");
  const char *ten = where(h->div_ref_tension, h->div_test_tension, ref, test, tmp, sizeof tmp);
  if (ten) add(buf, n, " and the tyre is in tension %s", ten);
}

size_t run_divergence_sentence(const cmp_result *c, const char *ref, const char *test, char *buf,
                               size_t n) {
  buf[0] = '\0';
  const cmp_channel *h = first_divergence(c);
  if (!h) return 0;
  snprintf(buf, n, "The models part at t ≈ %.4g s, where %s first leaves its tube", h->t_diverge_s,
           h->name);
  state_words(h, ref, test, buf, n);
  for (size_t i = 0; i < c->nchan; i++) {
    const cmp_channel *o = &c->chan[i];
    if (o != h && o->criteria && isfinite(o->t_diverge_s))
      add(buf, n, "; %s leaves its tube at t ≈ %.4g s", o->name, o->t_diverge_s);
  }
  if (h->before_status == PX_OK || h->before_status == PX_FAIL)
    add(buf, n, ". Over the window before it (%.4g to %.4g s) %s (information, not the verdict).",
        c->t0_s, h->before_end_s,
        h->before_status == PX_OK ? "every gate passes" : "a gate fails as well");
  else
    add(buf, n, ". The window before it is too short to judge on its own.");
  return strlen(buf);
}
