/* cfg_load: preset or INI file, then --set overrides, then validation and derived values.
 *
 * Every rejection is one line: "FILE:LINE: [section] key: read 'VALUE'; accepted: WHAT", with
 * "--set #N" in place of FILE:LINE for the N-th override.
 */
#include "ini_internal.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* where a key was last given */
enum { FROM_NONE = 0, FROM_FILE, FROM_SET };

typedef struct loader {
  cfg_config *c;
  const char *name;            /* the file (or "preset NAME") in messages */
  int section;                 /* index into cfg_sections, -1 before the first header */
  int from[CFG_MAX_KEYS];      /* FROM_* */
  int at[CFG_MAX_KEYS];        /* line number or --set index */
  char text[CFG_MAX_KEYS][72]; /* the value as read, shortened for messages */
  int recoil_line;             /* line of the first [recoil] header, 0 when none */
} loader;

static void where(const loader *L, int from, int at, char *buf, size_t n) {
  if (from == FROM_FILE)
    snprintf(buf, n, "%s:%d", L->name, at);
  else if (from == FROM_SET)
    snprintf(buf, n, "--set #%d", at);
  else
    snprintf(buf, n, "%s", L->name);
}

static void key_where(const loader *L, int i, char *buf, size_t n) {
  where(L, L->from[i], L->at[i], buf, n);
}

static int section_index(const char *name) {
  for (int s = 0; s < cfg_nsections; s++)
    if (strcmp(cfg_sections[s], name) == 0) return s;
  return -1;
}

/* the keys of one section, ", "-joined */
static void list_keys(const char *section, char *buf, size_t n) {
  buf[0] = '\0';
  for (int i = 0; i < cfg_nkeys; i++) {
    if (strcmp(cfg_keys[i].section, section) != 0) continue;
    size_t used = strlen(buf);
    snprintf(buf + used, n - used, "%s%s", used ? ", " : "", cfg_keys[i].key);
  }
}

static void list_required(char *buf, size_t n) {
  buf[0] = '\0';
  for (int i = 0; i < cfg_nkeys; i++) {
    if (!cfg_keys[i].required) continue;
    size_t used = strlen(buf);
    snprintf(buf + used, n - used, "%s%s", used ? ", " : "", cfg_keys[i].key);
  }
}

static int close_enough(const char *typed, const char *known, int d) {
  size_t n = strlen(typed) > strlen(known) ? strlen(typed) : strlen(known);
  int limit = (int)(n / 3) > 2 ? (int)(n / 3) : 2;
  return d <= limit;
}

/* ---------------------------------------------------------------- unknown names */

static int unknown_section(const char *loc, const char *name, px_err *err) {
  int best = -1, bestd = 1 << 20;
  for (int s = 0; s < cfg_nsections; s++) {
    int d = cfg_edit_distance(name, cfg_sections[s]);
    if (d < bestd) best = s, bestd = d;
  }
  char hint[160] = "";
  if (best >= 0 && close_enough(name, cfg_sections[best], bestd))
    snprintf(hint, sizeof hint, " did you mean [%s]?", cfg_sections[best]);
  char acc[256] = "";
  for (int s = 0; s < cfg_nsections; s++) {
    size_t used = strlen(acc);
    snprintf(acc + used, sizeof acc - used, "%s[%s]", s ? ", " : "", cfg_sections[s]);
  }
  char shown[72];
  px_shorten(shown, sizeof shown, name);
  return px_errorf(err, PX_EINPUT, "%s: unknown section [%s];%s accepted: %s", loc, shown, hint,
                   acc);
}

static int unknown_key(const char *loc, const char *section, const char *key, px_err *err) {
  char shown[72], keys[768];
  px_shorten(shown, sizeof shown, key);
  list_keys(section, keys, sizeof keys);
  /* the exact key, in another section */
  for (int i = 0; i < cfg_nkeys; i++) {
    if (strcmp(cfg_keys[i].key, key) == 0)
      return px_errorf(err, PX_EINPUT,
                       "%s: [%s] %s: this key belongs in [%s]; accepted in [%s]: %s", loc, section,
                       shown, cfg_keys[i].section, section, keys);
  }
  /* the nearest key: this section first, then the others */
  int best = -1, bestd = 1 << 20, best_other = -1, bestd_other = 1 << 20;
  for (int i = 0; i < cfg_nkeys; i++) {
    int d = cfg_edit_distance(key, cfg_keys[i].key);
    if (strcmp(cfg_keys[i].section, section) == 0) {
      if (d < bestd) best = i, bestd = d;
    } else if (d < bestd_other) {
      best_other = i, bestd_other = d;
    }
  }
  char hint[200] = "";
  if (best >= 0 && close_enough(key, cfg_keys[best].key, bestd))
    snprintf(hint, sizeof hint, " did you mean '%s'?", cfg_keys[best].key);
  else if (best_other >= 0 && close_enough(key, cfg_keys[best_other].key, bestd_other))
    snprintf(hint, sizeof hint, " did you mean '%s' in [%s]?", cfg_keys[best_other].key,
             cfg_keys[best_other].section);
  return px_errorf(err, PX_EINPUT, "%s: [%s] %s: unknown key;%s accepted in [%s]: %s", loc, section,
                   shown, hint, section, keys);
}

/* ---------------------------------------------------------------- one key = value */

static int bad_value(const char *loc, const cfg_key *k, const char *text, const char *why,
                     px_err *err) {
  char shown[72], acc[256];
  px_shorten(shown, sizeof shown, text);
  cfg_key_accepted(k, acc, sizeof acc);
  return px_errorf(err, PX_EINPUT, "%s: [%s] %s: read '%s'%s%s%s; accepted: %s", loc, k->section,
                   k->key, shown, why[0] ? " (" : "", why, why[0] ? ")" : "", acc);
}

static int set_key(loader *L, int from, int at, const char *section, const char *key,
                   const char *value, px_err *err) {
  char loc[4200];
  where(L, from, at, loc, sizeof loc);
  int i = cfg_key_find(section, key);
  if (i < 0) return unknown_key(loc, section, key, err);
  const cfg_key *k = &cfg_keys[i];
  if (from == FROM_FILE && L->from[i] == FROM_FILE) {
    char shown[72];
    px_shorten(shown, sizeof shown, value);
    return px_errorf(err, PX_EINPUT,
                     "%s: [%s] %s: read '%s'; accepted: each key once, it was already given at "
                     "line %d",
                     loc, section, key, shown, L->at[i]);
  }
  char why[128];
  if (cfg_key_set(k, value, L->c->dir, L->c, why, sizeof why)) {
    if (k->type == CFG_K_PATH && why[0] && value[0]) {
      char shown[72];
      px_shorten(shown, sizeof shown, value);
      return px_errorf(err, PX_EINPUT,
                       "%s: [%s] %s: read '%s' (%s); accepted: a path of at most "
                       "4095 bytes, once joined to the config's folder",
                       loc, section, key, shown, why);
    }
    return bad_value(loc, k, value, why, err);
  }
  L->from[i] = from;
  L->at[i] = at;
  px_shorten(L->text[i], sizeof L->text[i], value);
  L->c->given[i] = 1;
  L->c->given_at[i] = from == FROM_FILE ? at : -at;
  return PX_OK;
}

static int on_section(void *user, const char *name, int line, int col, px_err *err) {
  loader *L = user;
  int s = section_index(name);
  if (s < 0) {
    char loc[4200];
    snprintf(loc, sizeof loc, "%s:%d:%d", L->name, line, col);
    return unknown_section(loc, name, err);
  }
  L->section = s; /* a section may reopen; its keys still may not repeat */
  if (!strcmp(name, "recoil") && !L->recoil_line) L->recoil_line = line;
  return PX_OK;
}

static int on_pair(void *user, const char *key, const char *value, int line, px_err *err) {
  loader *L = user;
  if (L->section < 0) {
    char shown[72];
    px_shorten(shown, sizeof shown, key);
    return px_errorf(err, PX_EINPUT,
                     "%s:%d: %s: key before any section header; accepted: a [section] line "
                     "first (station, run, analytic, mbd, terrain, compare, ride, mujoco, "
                     "recoil, payload, hydrogas)",
                     L->name, line, shown);
  }
  return set_key(L, FROM_FILE, line, cfg_sections[L->section], key, value, err);
}

/* ---------------------------------------------------------------- --set section.key=value */

static int apply_set(loader *L, int n, const char *arg, px_err *err) {
  char shown[72];
  px_shorten(shown, sizeof shown, arg ? arg : "");
  const char *eq = arg ? strchr(arg, '=') : NULL;
  const char *dot = eq ? memchr(arg, '.', (size_t)(eq - arg)) : NULL;
  if (!eq || !dot || dot == arg || dot + 1 == eq)
    return px_errorf(err, PX_EINPUT,
                     "--set #%d: read '%s'; accepted: section.key=value, e.g. "
                     "station.sprung_mass_kg=2000",
                     n, shown);
  char section[CFG_INI_MAX_NAME + 1], key[CFG_INI_MAX_NAME + 1];
  size_t ns = (size_t)(dot - arg), nk = (size_t)(eq - dot - 1);
  if (ns > CFG_INI_MAX_NAME || nk > CFG_INI_MAX_NAME)
    return px_errorf(err, PX_EINPUT,
                     "--set #%d: read '%s'; accepted: section.key=value with names of at most "
                     "%d bytes",
                     n, shown, CFG_INI_MAX_NAME);
  memcpy(section, arg, ns);
  section[ns] = '\0';
  memcpy(key, dot + 1, nk);
  key[nk] = '\0';
  /* blanks around the names and the value are as harmless as in the file */
  char *sb = section, *kb = key;
  while (*sb == ' ' || *sb == '\t')
    sb++;
  while (*kb == ' ' || *kb == '\t')
    kb++;
  for (char *p = sb + strlen(sb); p > sb && (p[-1] == ' ' || p[-1] == '\t');)
    *--p = '\0';
  for (char *p = kb + strlen(kb); p > kb && (p[-1] == ' ' || p[-1] == '\t');)
    *--p = '\0';
  char value[CFG_INI_MAX_LINE + 1];
  const char *vb = eq + 1;
  while (*vb == ' ' || *vb == '\t')
    vb++;
  size_t nv = strlen(vb);
  while (nv > 0 && (vb[nv - 1] == ' ' || vb[nv - 1] == '\t'))
    nv--;
  if (nv > CFG_INI_MAX_LINE)
    return px_errorf(err, PX_EINPUT, "--set #%d: value is %zu bytes long; accepted: at most %d", n,
                     nv, CFG_INI_MAX_LINE);
  memcpy(value, vb, nv);
  value[nv] = '\0';
  if (section_index(sb) < 0) {
    char loc[32];
    snprintf(loc, sizeof loc, "--set #%d", n);
    return unknown_section(loc, sb, err);
  }
  return set_key(L, FROM_SET, n, sb, kb, value, err);
}

/* ---------------------------------------------------------------- after all keys are in */

static int key_index(const char *section, const char *key) {
  int i = cfg_key_find(section, key);
  return i < 0 ? 0 : i; /* the table has every key named below */
}

/* A rejection of key i once all keys are in: PX_EINPUT with "WHERE: MESSAGE", WHERE where i was
 * last given (key_where), MESSAGE as fmt makes it. msg holds any message below (another key's
 * WHERE at most), so that px_errorf shortens the whole line as it would unsplit. */
static int key_fail(const loader *L, int i, px_err *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static int key_fail(const loader *L, int i, px_err *err, const char *fmt, ...) {
  char loc[4200], msg[8192];
  key_where(L, i, loc, sizeof loc);
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  return px_errorf(err, PX_EINPUT, "%s: %s", loc, msg);
}

long cfg_steps_per_output(double output_hz, double step_s) {
  if (!(isfinite(output_hz) && output_hz > 0 && isfinite(step_s) && step_s > 0)) return 0;
  double r = (1.0 / output_hz) / step_s, n = round(r);
  if (n >= 1 && n <= 9e18 && fabs(r - n) <= 1e-9 * r) return (long)n;
  return 0;
}

/* step = fixed: 1/output_hz must hold a whole number of mbd steps (an adaptive step lands on
 * every output time by itself) */
static int check_step(loader *L, px_err *err) {
  const cfg_config *c = L->c;
  double period = 1.0 / c->run.output_hz, h = c->mbd.step_s;
  if (cfg_steps_per_output(c->run.output_hz, h) > 0) return PX_OK;
  double r = period / h;
  int ih = key_index("mbd", "step_s"), ihz = key_index("run", "output_hz");
  int i = L->from[ih] != FROM_NONE ? ih : ihz;
  char near[256];
  double lo = floor(r), hi = ceil(r);
  if (lo < 1) lo = 1;
  if (hi < 1) hi = 1;
  if (lo == hi)
    snprintf(near, sizeof near, "%.17g (%.0f steps)", period / lo, lo);
  else
    snprintf(near, sizeof near, "%.17g (%.0f steps) or %.17g (%.0f steps)", period / hi, hi,
             period / lo, lo);
  char stext[80];
  snprintf(stext, sizeof stext, "%.17g", h);
  if (i == ihz) /* the rate was given and the step was not: blame the rate */
    return key_fail(L, i, err,
                    "[run] output_hz: read '%s' with [mbd] step_s = %s s; accepted: a rate "
                    "whose period 1/output_hz holds a whole number of step_s (within 1e-9 "
                    "relative), e.g. output_hz = %.17g, or a [mbd] step_s of %s",
                    L->text[ihz], stext, 1.0 / (h * (lo > 1 ? lo : 1)), near);
  return key_fail(L, i, err,
                  "[mbd] step_s: read '%s' with [run] output_hz = %.17g; accepted: a step "
                  "that divides 1/output_hz = %.17g s into a whole number of steps (within 1e-9 "
                  "relative), e.g. %s",
                  L->from[ih] != FROM_NONE ? L->text[ih] : stext, c->run.output_hz, period, near);
}

/* the fixed steps against the wheel hop (cfg_hop_estimate): near its stability bound a step
 * runs away, so it is refused here, with a step at most half the bound that divides
 * 1/output_hz */
static int check_stable(loader *L, px_err *err) {
  const cfg_config *c = L->c;
  cfg_hop hp;
  cfg_hop_estimate(c, &hp);
  int ode = !(c->mbd.step_s < hp.h_ode);
  if (!ode && !(c->analytic.integrator == CFG_INT_RK4 && !(c->analytic.max_step_s < hp.h_rk4)))
    return PX_OK;
  int i = ode ? key_index("mbd", "step_s") : key_index("analytic", "max_step_s");
  double h = ode ? c->mbd.step_s : c->analytic.max_step_s, lim = ode ? hp.h_ode : hp.h_rk4;
  double w = ode ? hp.omega_ode : hp.omega, period = 1.0 / c->run.output_hz;
  double n = ceil(period / (0.5 * (ode ? hp.bound_ode : hp.bound_rk4)));
  char shown[80];
  px_fmt_shortest(shown, sizeof shown, h, NULL);
  return key_fail(L, i, err,
                  "%s: read '%s' s; the wheel hop, omega = sqrt((kt + k/Lt^2)/%s) = %.4g rad/s "
                  "(%.4g Hz, damping ratio %.3g), makes %s unstable from about %.3g s; "
                  "accepted: %s below %.3g s (%.0f %% of that), e.g. %.6g s (%.0f step%s per "
                  "output interval 1/output_hz = %.6g s)",
                  ode ? "[mbd] step_s" : "[analytic] max_step_s (integrator = rk4)",
                  L->from[i] != FROM_NONE ? L->text[i] : shown, ode ? "(m1 + J/Lt^2)" : "m1", w,
                  w / (2.0 * M_PI), ode ? hp.zeta_ode : hp.zeta,
                  ode ? "ODE's semi-implicit Euler" : "rk4", ode ? hp.bound_ode : hp.bound_rk4,
                  ode ? "step_s" : "max_step_s", lim, 100.0 * CFG_HOP_MARGIN, period / n, n,
                  n == 1 ? "" : "s", period);
}

/* [mujoco] step_s against the same wheel hop: the MuJoCo model's wheel is the point mass m1
 * (its arm's inertia, 1e-15 kg m^2 by default, adds J/Lt^2 and only lowers omega, so the bound
 * from m1 alone is the conservative one); rk4 has the rk4 bound, euler and implicit (implicit in
 * the velocity only, the tyre's spring still explicit) the semi-implicit Euler bound
 * 2 / (omega (zeta + sqrt(zeta^2 + 1))). The engine ran away in its settling there (exit 3
 * after the other engines' work) before this check. */
static int check_stable_mujoco(loader *L, px_err *err) {
  const cfg_config *c = L->c;
  cfg_hop hp;
  cfg_hop_estimate(c, &hp);
  int rk4 = c->mujoco.integrator == CFG_MJ_RK4;
  double bound = rk4 ? hp.bound_rk4 : 2.0 / (hp.omega * (hp.zeta + sqrt(hp.zeta * hp.zeta + 1.0)));
  double h = c->mujoco.step_s, lim = CFG_HOP_MARGIN * bound;
  if (h < lim) return PX_OK;
  int i = key_index("mujoco", "step_s");
  /* the example: the fewest steps of 1, 2, 4, 5 x 10^k per output interval at most half the
   * bound, so that its printed value divides 1/output_hz exactly as [mujoco] step_s must */
  double period = 1.0 / c->run.output_hz, n = 1;
  static const double mant[4] = {1, 2, 4, 5};
  for (int k = 0; period / n > 0.5 * bound && k < 80; k++)
    n = mant[k % 4] * pow(10.0, k / 4);
  char shown[80];
  px_fmt_shortest(shown, sizeof shown, h, NULL);
  return key_fail(L, i, err,
                  "[mujoco] step_s (integrator = %s): read '%s' s; the wheel hop, omega = "
                  "sqrt((kt + k/Lt^2)/m1) = %.4g rad/s (%.4g Hz, damping ratio %.3g), makes "
                  "MuJoCo's %s unstable from about %.3g s; accepted: step_s below %.3g s (%.0f %% "
                  "of that), e.g. %.6g s (%.0f step%s per output interval 1/output_hz = %.6g s)",
                  cfg_mj_integrator_names[c->mujoco.integrator],
                  L->from[i] != FROM_NONE ? L->text[i] : shown, hp.omega, hp.omega / (2.0 * M_PI),
                  hp.zeta, rk4 ? "rk4" : "semi-implicit step", bound, lim, 100.0 * CFG_HOP_MARGIN,
                  period / n, n, n == 1 ? "" : "s", period);
}

/* profiles whose table is a measured course of its own length (not generated on demand) */
static int measured_profile(cfg_profile p) {
  return p == CFG_PROF_APG || p == CFG_PROF_CSV || p == CFG_PROF_CRG ||
         (p >= CFG_PROF_KRC_1IN && p <= CFG_PROF_KRC_4IN);
}

/* [run] duration_s or distance_m, v = speed_kmh / 3.6: duration_s = distance_m / v. A file (or
 * preset) gives at most one; a --set of one replaces the other as the file gave it; both by
 * --set is refused. Neither (or distance_m = 0): a measured course runs whole
 * (terrain_resolve_run), a generated profile the default duration_s. */
static int run_length(loader *L, px_err *err) {
  cfg_config *c = L->c;
  int idur = key_index("run", "duration_s"), idist = key_index("run", "distance_m");
  if (L->from[idur] != FROM_NONE && L->from[idist] != FROM_NONE) {
    if (L->from[idur] == L->from[idist]) {
      int later = L->at[idist] > L->at[idur] ? idist : idur, other = later == idur ? idist : idur;
      char oloc[4200];
      key_where(L, other, oloc, sizeof oloc);
      return key_fail(L, later, err,
                      "[run] %s: read '%s' with %s also given at %s; accepted: one of "
                      "duration_s and distance_m",
                      cfg_keys[later].key, L->text[later], cfg_keys[other].key, oloc);
    }
    int dropped = L->from[idur] == FROM_SET ? idist : idur; /* the --set wins */
    L->from[dropped] = FROM_NONE;
    c->given[dropped] = 0;
  }
  double v = c->terrain.speed_kmh / 3.6;
  int measured = measured_profile(c->terrain.profile);
  c->run.whole_course = 0;
  if (L->from[idur] != FROM_NONE) {
    c->run.distance_m = v * c->run.duration_s;
  } else if (L->from[idist] != FROM_NONE && c->run.distance_m > 0) {
    c->run.duration_s = c->run.distance_m / v;
    if (!(c->run.duration_s <= 1e6))
      return key_fail(L, idist, err,
                      "[run] distance_m: read '%s' at speed_kmh %.17g gives %.6g s; accepted: "
                      "a distance the run covers in at most 1e6 s (m)",
                      L->text[idist], c->terrain.speed_kmh, c->run.duration_s);
  } else if (L->from[idist] != FROM_NONE && !measured) {
    return key_fail(L, idist, err,
                    "[run] distance_m: read '%s' (the whole course) with profile = %s, which "
                    "has no length of its own; accepted: a distance > 0 m, or a measured course "
                    "(apg, krc-*, csv, crg)",
                    L->text[idist], cfg_profile_names[c->terrain.profile]);
  } else {
    c->run.whole_course = measured; /* terrain_resolve_run replaces the default duration_s */
    c->run.distance_m = v * c->run.duration_s;
  }
  return PX_OK;
}

/* [recoil], an optional section: given (a header or any of its keys, in the file or by --set),
 * every key but elevation_deg is required; the pulse must rise within its duration, end
 * within the run, keep its corners on the output grid and act on the hull (the trunnion
 * within twice the hull's length of O); then it is the vehicle's load. Absent: no load, and
 * cfg_visit does not list the section's keys (docs/config.md, "[recoil]"). */
static int finish_recoil(loader *L, px_err *err) {
  cfg_config *c = L->c;
  int first = -1, given = 0;
  char missing[256] = "";
  for (int i = 0; i < cfg_nkeys; i++) {
    if (strcmp(cfg_keys[i].section, "recoil") != 0) continue;
    if (first < 0) first = i;
    if (L->from[i] != FROM_NONE) {
      given = 1;
      continue;
    }
    if (!strcmp(cfg_keys[i].key, "elevation_deg")) continue;
    size_t used = strlen(missing);
    snprintf(missing + used, sizeof missing - used, "%s%s", used ? ", " : "", cfg_keys[i].key);
  }
  if (!given && !L->recoil_line) return PX_OK;
  if (missing[0]) {
    char loc[4200];
    if (L->recoil_line)
      snprintf(loc, sizeof loc, "%s:%d", L->name, L->recoil_line);
    else
      where(L, FROM_NONE, 0, loc, sizeof loc);
    return px_errorf(err, PX_EINPUT,
                     "%s: [recoil] required keys missing: %s; accepted: a [recoil] section that "
                     "gives fire_time_s, rise_s, duration_s, peak_force_N, trunnion_x_m and "
                     "trunnion_z_m (elevation_deg: 0 when left out), or no [recoil] section",
                     loc, missing);
  }
  cfg_ext_load *l = &c->recoil_section;
  l->kind = CFG_LOAD_RECOIL_PULSE;
  int irise = key_index("recoil", "rise_s"), ix = key_index("recoil", "trunnion_x_m");
  px_err e2 = {0};
  if (cfg_check_recoil(L->name, l, &e2) != PX_OK)
    return key_fail(L, irise, err,
                    "[recoil] rise_s: read '%s'; accepted: at most duration_s = "
                    "%.17g s (the pulse rises, then holds its peak)",
                    L->text[irise], l->u.recoil.duration_s);
  if (cfg_check_recoil_run("recoil", l, &c->run, &e2) != PX_OK) {
    int ifire = key_index("recoil", "fire_time_s");
    char where_[4200];
    key_where(L, ifire, where_, sizeof where_);
    return px_errorf(err, PX_EINPUT, "%s: %s", where_, e2.msg + strlen("recoil: "));
  }
  const cfg_hull *h = &c->vehicle.hull;
  double hull = fmax(c->vehicle.station[0].L, sqrt(3.0 * h->I / h->m));
  for (int j = 0; j < 2; j++) {
    double v = j ? l->z_m : l->x_m;
    if (!(fabs(v) <= 2.0 * hull))
      return key_fail(L, ix + j, err,
                      "[recoil] %s: read '%s', off the hull; accepted: -%.6g to %.6g m, twice the "
                      "hull length max(L, sqrt(3 I / m)) = %.6g m",
                      j ? "trunnion_z_m" : "trunnion_x_m", L->text[ix + j], 2.0 * hull, 2.0 * hull,
                      hull);
  }
  if (c->vehicle.nload >= CFG_LOAD_MAX)
    return px_errorf(err, PX_EINPUT,
                     "%s: [recoil]: the vehicle holds %d loads already; accepted: "
                     "at most %d",
                     L->name, c->vehicle.nload, CFG_LOAD_MAX);
  c->vehicle.load[c->vehicle.nload++] = *l;
  (void)first;
  return PX_OK;
}

/* ---------------------------------------------------------------- [payload] */

/* 1 when a key of section was given (by the source or a --set) */
static int section_given(const unsigned char *given, const char *section) {
  for (int i = 0; i < cfg_nkeys && i < CFG_MAX_KEYS; i++)
    if (given[i] && strcmp(cfg_keys[i].section, section) == 0) return 1;
  return 0;
}

/* [payload] given: every key but damping_Nms_per_rad is required; the section becomes the
 * vehicle's crane payload (vehicle.load). No section: nothing changes (nload stays 0). */
static int payload_from_keys(loader *L, px_err *err) {
  cfg_config *c = L->c;
  if (!section_given(c->given, "payload")) return PX_OK;
  static const char *const req[] = {"mass_kg", "boom_tip_x_m", "boom_tip_z_m", "cable_length_m"};
  char missing[256] = "";
  int first = -1;
  for (int i = 0; i < cfg_nkeys; i++)
    if (strcmp(cfg_keys[i].section, "payload") == 0 && L->from[i] != FROM_NONE && first < 0)
      first = i;
  for (size_t r = 0; r < sizeof req / sizeof req[0]; r++) {
    if (L->from[key_index("payload", req[r])] != FROM_NONE) continue;
    size_t used = strlen(missing);
    snprintf(missing + used, sizeof missing - used, "%s%s", used ? ", " : "", req[r]);
  }
  if (missing[0])
    return key_fail(L, first, err,
                    "[payload] required keys missing: %s; accepted: a [payload] section that "
                    "gives all of mass_kg, boom_tip_x_m, boom_tip_z_m, cable_length_m "
                    "(damping_Nms_per_rad defaults to 0)",
                    missing);
  cfg_vehicle *v = &c->vehicle;
  if (v->nload >= CFG_LOAD_MAX)
    return key_fail(L, first, err,
                    "[payload]: read a load past the vehicle's %d; accepted: at "
                    "most %d external loads",
                    CFG_LOAD_MAX, CFG_LOAD_MAX);
  v->load[v->nload] = c->payload_keys;
  v->load[v->nload].kind = CFG_LOAD_CRANE_PAYLOAD;
  v->nload++;
  return PX_OK;
}

/* While no engine simulates the crane payload, a config that gives one is refused here, at
 * its first [payload] line, before any work: no engine may run it without the payload. The
 * analytic model has the payload's equations, statics and modes (analytic/payload.c), the ODE
 * station builder its body (mbd/), both tested on vehicles built by hand; remove this when
 * every registered engine simulates it and the trace carries psi. */
static int payload_not_simulated_yet(loader *L, px_err *err) {
  if (!cfg_vehicle_payload(&L->c->vehicle)) return PX_OK;
  int first = -1;
  for (int i = 0; i < cfg_nkeys && first < 0; i++)
    if (strcmp(cfg_keys[i].section, "payload") == 0 && L->from[i] != FROM_NONE) first = i;
  return key_fail(L, first, err,
                  "[payload] %s: read '%s'; accepted: no [payload] section yet (no engine "
                  "simulates the crane payload: the analytic model has its equations, statics "
                  "and modes, ODE its body, MuJoCo none; no trace has its psi columns; issue "
                  "22)",
                  cfg_keys[first].key, L->text[first]);
}

/* ---------------------------------------------------------------- the hydro-gas strut */

/* the [hydrogas] key to blame: the first of keys that a --set gave, else the first the file
 * gave, else station.suspension */
static int hydrogas_blame(const loader *L, const char *const *keys, int n) {
  for (int from = FROM_SET; from >= FROM_FILE; from--)
    for (int j = 0; j < n; j++) {
      int i = key_index("hydrogas", keys[j]);
      if (L->from[i] == from) return i;
    }
  return key_index("station", "suspension");
}

/* station.suspension = hydrogas: over the arm's range 0 <= phi <= arm_travel_deg the gas keeps
 * a volume (V > 0), the strut a length, and the gas holds the static wheel load
 * (cfg_hydrogas_scan; docs/config.md, "[hydrogas]") */
static int check_hydrogas(loader *L, px_err *err) {
  const cfg_config *c = L->c;
  const cfg_station *s = &c->vehicle.station[0];
  const cfg_hydrogas *hg = &s->hg;
  if (s->element != CFG_ELEMENT_HYDROGAS) return PX_OK;
  cfg_hg_scan sc;
  cfg_hydrogas_scan(&c->vehicle, &sc);
  double range_deg = hg->phi_max * 180.0 / M_PI;
  if (!(sc.l_min > 1e-3 * sc.l0)) {
    static const char *const k[] = {"hull_anchor_x_m", "hull_anchor_z_m", "arm_anchor_radius_m",
                                    "arm_anchor_offset_deg", "arm_travel_deg"};
    int i = hydrogas_blame(L, k, 5);
    return key_fail(L, i, err,
                    "[%s] %s: read '%s': the strut passes through zero length in the arm's range "
                    "(l = %.4g m at phi = %.4g rad, l0 = %.4g m, phi from 0 to %.4g deg); "
                    "accepted: anchors r = %.4g m from the pivot and |C - P| = %.4g m that keep "
                    "the strut longer than 0.1 %% of l0 over the range",
                    cfg_keys[i].section, cfg_keys[i].key, L->text[i][0] ? L->text[i] : "(default)",
                    sc.l_min, sc.phi_l_min, sc.l0, range_deg, hg->r, hypot(hg->cx, hg->cz));
  }
  if (!(sc.V_min > 0.0)) {
    static const char *const k[] = {"gas_volume_m3", "piston_area_m2", "arm_travel_deg",
                                    "hull_anchor_x_m", "hull_anchor_z_m"};
    int i = hydrogas_blame(L, k, 5);
    return key_fail(L, i, err,
                    "[%s] %s: read '%s': the gas volume reaches V = V0 - A x = %.4g m^3 <= 0 in "
                    "the arm's range (compression x = %.4g m at phi = %.4g rad, phi from 0 to "
                    "%.4g deg); accepted: V0 > A x_max = %.4g m^3 (A = %.6g m^2), or a shorter "
                    "arm_travel_deg",
                    cfg_keys[i].section, cfg_keys[i].key, L->text[i][0] ? L->text[i] : "(default)",
                    sc.V_min, sc.l0 - sc.l_min, sc.phi_l_min, range_deg, hg->A * (sc.l0 - sc.l_min),
                    hg->A);
  }
  if (isnan(sc.phi_static)) {
    static const char *const k[] = {"charge_pressure_Pa", "gas_volume_m3", "piston_area_m2",
                                    "arm_travel_deg"};
    int i = hydrogas_blame(L, k, 4);
    return key_fail(L, i, err,
                    "[%s] %s: read '%s': the static point needs more stroke than the unit has: "
                    "at the end of the arm's range (phi = %.4g rad, compression %.4g m) the gas "
                    "holds %.4g N m of the %.4g N m the wheel load asks about the pivot; "
                    "accepted: a charge, volume or area whose gas holds the load within the "
                    "range (a higher charge_pressure_Pa), or a longer arm_travel_deg",
                    cfg_keys[i].section, cfg_keys[i].key, L->text[i][0] ? L->text[i] : "(default)",
                    hg->phi_max, sc.x_max, sc.M_end, sc.M_req);
  }
  return PX_OK;
}

/* [hydrogas] keys given while station.suspension = torsion: read and unused, said so */
static void warn_unused_hydrogas(loader *L) {
  if (L->c->vehicle.station[0].element == CFG_ELEMENT_HYDROGAS) return;
  for (int i = 0; i < cfg_nkeys; i++)
    if (L->from[i] != FROM_NONE && strcmp(cfg_keys[i].section, "hydrogas") == 0) {
      cfg_warn(L->c,
               "[hydrogas] %s given with station.suspension = torsion: the strut is not used "
               "(suspension = hydrogas uses it)",
               cfg_keys[i].key);
      return;
    }
}

static int finish(loader *L, px_err *err) {
  cfg_config *c = L->c;
  cfg_hull *h = &c->vehicle.hull;
  const cfg_station *s = &c->vehicle.station[0];

  char missing[768] = "";
  for (int i = 0; i < cfg_nkeys; i++) {
    if (!cfg_keys[i].required || L->from[i] != FROM_NONE) continue;
    size_t used = strlen(missing);
    snprintf(missing + used, sizeof missing - used, "%s%s", used ? ", " : "", cfg_keys[i].key);
  }
  if (missing[0]) {
    char req[768];
    list_required(req, sizeof req);
    return px_errorf(err, PX_EINPUT,
                     "%s: [station] required keys missing: %s; accepted: a [station] section "
                     "that gives all of %s",
                     L->name, missing, req);
  }

  /* I about the hinge must exceed m (L/2)^2: the body's inertia about its own centre of
   * gravity, at L/2, stays positive (parallel axes) */
  int iI = key_index("station", "pitch_inertia_kgm2");
  if (L->from[iI] == FROM_NONE) {
    h->I = h->m * s->L * s->L / 3.0;
    h->I_assumed = 1;
  } else {
    double bound = h->m * (s->L / 2) * (s->L / 2);
    h->I_assumed = 0;
    if (!(h->I > bound))
      return key_fail(L, iI, err,
                      "[station] pitch_inertia_kgm2: read '%s'; accepted: a finite number > "
                      "m (L/2)^2 = %.17g kg m^2 (the centre of gravity is at L/2, so the "
                      "inertia about it must stay positive)",
                      L->text[iI], bound);
  }
  /* the ride point lies on the hull: at most twice its length from the hinge, the length
   * being L or that of a uniform body of inertia I about its end, sqrt(3 I / m) (P grows as
   * x^2: x = 1e6 m gave 1.4e13 W) */
  double hull = fmax(s->L, sqrt(3.0 * h->I / h->m));
  int ipx = key_index("ride", "point_x_m");
  if (!(c->ride.point_x_m <= 2.0 * hull))
    return key_fail(L, ipx, err,
                    "[ride] point_x_m: read '%s', off the hull; accepted: 0 (the station, x = "
                    "L) to %.6g m, twice the hull length max(L, sqrt(3 I / m)) = %.6g m (L = "
                    "%.6g m, I = %.6g kg m^2, m = %.6g kg)",
                    L->text[ipx], 2.0 * hull, hull, s->L, h->I, h->m);

  int iprof = key_index("terrain", "profile"), ifile = key_index("terrain", "file");
  int csv = c->terrain.profile == CFG_PROF_CSV;
  if ((csv || c->terrain.profile == CFG_PROF_CRG) && L->from[ifile] == FROM_NONE)
    return key_fail(L, iprof, err,
                    "[terrain] file: missing; accepted: %s, required when profile = %s",
                    csv ? "a CSV file path (header x_m,z_m)" : "an OpenCRG file path (.crg)",
                    csv ? "csv" : "crg");
  if (run_length(L, err)) return PX_EINPUT;

  /* iso8608 without iso_dx_m: the largest spacing <= the 0.05 m default whose kink rate
   * v / dx is a whole multiple q of output_hz, dx = v / (q output_hz), so that the images of
   * the piecewise-linear table sit at multiples of output_hz, above the output band
   * (docs/terrain.md, "The table's spacing") */
  int idx = key_index("terrain", "iso_dx_m");
  if (c->terrain.profile == CFG_PROF_ISO8608 && L->from[idx] == FROM_NONE) {
    double step = c->terrain.speed_kmh / 3.6 / c->run.output_hz; /* m per output step */
    double q = ceil(step / c->terrain.iso_dx_m * (1 - 1e-12));
    c->terrain.iso_dx_m = step / (q < 1 ? 1 : q);
  }

  /* [mujoco] step_s without a value: 1 ms with the paper's bilateral tyre, 0.25 ms with the
   * unilateral one, whose force has a kink at lift-off that costs RK4 its order: at 1 ms the
   * unilateral paper-knm fails three default gates against the analytic model (theta'' NRMSE
   * 1.88 %), at 0.25 ms it passes all 19 (docs/mujoco.md, "Step") */
  int imj = key_index("mujoco", "step_s");
  if (L->from[imj] == FROM_NONE && s->tire == CFG_TIRE_UNILATERAL) c->mujoco.step_s = 2.5e-4;
  /* and at most 0.5 ms with the hydro-gas strut: its quadratic orifice is an explicit force in
   * MuJoCo (mjcb_passive), and at 60 km/h on krc-1in its theta'' peak is +0.74 % off the
   * analytic model's at 1 ms (NRMSE 0.877 %), +0.053 % at 0.5 ms (NRMSE 0.0119 %); all 30 strut
   * cases of examples/sweep-suspension.ini pass at 0.5 ms, the smallest peak margin 8.6
   * (docs/mujoco.md, "The hydro-gas strut") */
  if (L->from[imj] == FROM_NONE && s->element == CFG_ELEMENT_HYDROGAS && c->mujoco.step_s > 5e-4)
    c->mujoco.step_s = 5e-4;

  /* [mbd] step_s without a value: 1e-4 s, the largest step of the adaptive default; 5e-5 s with
   * step = fixed, the first-order step of before [mbd] step, bit for bit (docs/mbd.md,
   * "Defaults and why") */
  int imb = key_index("mbd", "step_s");
  if (L->from[imb] == FROM_NONE && c->mbd.step == CFG_MBD_FIXED) c->mbd.step_s = 5e-5;

  int imin = key_index("terrain", "iso_n_min_cpm"), imax = key_index("terrain", "iso_n_max_cpm");
  if (!(c->terrain.iso_n_max_cpm > c->terrain.iso_n_min_cpm)) {
    int i = L->from[imax] != FROM_NONE ? imax : imin;
    char shown[80];
    snprintf(shown, sizeof shown, "%.17g", c->terrain.iso_n_max_cpm);
    return key_fail(L, i, err,
                    "[terrain] iso_n_max_cpm: read '%s'; accepted: a finite number > "
                    "iso_n_min_cpm = %.17g (cycles/m)",
                    L->from[imax] != FROM_NONE ? L->text[imax] : shown, c->terrain.iso_n_min_cpm);
  }

  int iend = key_index("compare", "end_s");
  if (c->compare.end_s > 0 && !(c->compare.end_s > c->compare.start_s))
    return key_fail(L, iend, err,
                    "[compare] end_s: read '%s'; accepted: 0 (the end) or a number > "
                    "start_s = %.17g (s)",
                    L->text[iend], c->compare.start_s);

  /* the strut before the steps: the hop estimate takes its stiffness over the arm's range */
  if (check_hydrogas(L, err) != PX_OK) return PX_EINPUT;
  if ((c->mbd.step == CFG_MBD_FIXED && check_step(L, err)) || check_stable(L, err) ||
      check_stable_mujoco(L, err))
    return PX_EINPUT;
  int ilo = key_index("mbd", "min_step_s"), ihi = key_index("mbd", "step_s");
  if (c->mbd.step == CFG_MBD_ADAPTIVE && !(c->mbd.min_step_s <= c->mbd.step_s)) {
    char lo[40], hi[40];
    snprintf(lo, sizeof lo, "%.17g", c->mbd.min_step_s);
    snprintf(hi, sizeof hi, "%.17g", c->mbd.step_s);
    int blame_min = L->from[ilo] != FROM_NONE;
    return key_fail(L, blame_min ? ilo : ihi, err,
                    "[mbd] %s: read '%s' with [mbd] %s = %s s; accepted: step = adaptive needs "
                    "min_step_s (the smallest step) <= step_s (the largest)",
                    blame_min ? "min_step_s" : "step_s", blame_min ? L->text[ilo] : L->text[ihi],
                    blame_min ? "step_s" : "min_step_s", blame_min ? hi : lo);
  }
  int idur = key_index("run", "duration_s");
  if (L->from[idur] != FROM_NONE && llround(c->run.duration_s * c->run.output_hz) < 1) {
    char half[40]; /* the bound as a person types it: 0.0005, not 0.00050000000000000001 */
    px_fmt_shortest(half, sizeof half, 0.5 / c->run.output_hz, NULL);
    return key_fail(L, idur, err,
                    "[run] duration_s: read '%s' with [run] output_hz = %.17g: no output "
                    "step; accepted: duration_s >= %s s (half an output period)",
                    L->text[idur], c->run.output_hz, half);
  }

  if (finish_recoil(L, err) != PX_OK) return PX_EINPUT;

  /* the [station] section fills the hull and station[0], so this holds for every config
   * read; checked so that a vehicle of another shape is refused here, not run as station 0 */
  if (payload_from_keys(L, err)) return PX_EINPUT;
  if (cfg_check_vehicle_shape(L->name, &c->vehicle, err) != PX_OK) return PX_EINPUT;
  if (payload_not_simulated_yet(L, err)) return PX_EINPUT;
  warn_unused_hydrogas(L);

  if (h->I_assumed)
    cfg_warn(c,
             "pitch_inertia_kgm2 not given: assumed I = m L^2/3 = %.6g kg m^2 (uniform body "
             "about its end)",
             h->I);
  if (s->k < 1000.0)
    cfg_warn(c,
             "torsion_stiffness_Nm_per_rad = %.6g N m/rad, like the 10.05 printed in the paper, "
             "cannot hold the station up; the likely reading is %.6g N m/rad (kN m/rad; preset "
             "paper-knm)",
             s->k, s->k * 1e3);
  return PX_OK;
}

/* ---------------------------------------------------------------- entry points */

static void init_loader(loader *L, cfg_config *c, const char *name) {
  memset(L, 0, sizeof *L);
  L->c = c;
  L->name = name;
  L->section = -1;
}

static int apply_sets(loader *L, const char *const *sets, int nsets, px_err *err) {
  for (int j = 0; j < nsets; j++) {
    int rc = apply_set(L, j + 1, sets ? sets[j] : NULL, err);
    if (rc) return rc;
  }
  return PX_OK;
}

/* name, source and dir for a file path */
static void name_file(cfg_config *c, const char *path) {
  snprintf(c->source, sizeof c->source, "%s", path);
  const char *slash = strrchr(path, '/');
  const char *base = slash ? slash + 1 : path;
  size_t nb = strlen(base);
  if (nb > 4 && strcmp(base + nb - 4, ".ini") == 0) nb -= 4;
  if (nb >= sizeof c->name) nb = sizeof c->name - 1;
  memcpy(c->name, base, nb);
  c->name[nb] = '\0';
  if (!slash) {
    strcpy(c->dir, ".");
  } else if (slash == path) {
    strcpy(c->dir, "/");
  } else {
    size_t nd = (size_t)(slash - path);
    if (nd >= sizeof c->dir) nd = sizeof c->dir - 1;
    memcpy(c->dir, path, nd);
    c->dir[nd] = '\0';
  }
}

static int load_text(const char *name, const char *data, size_t len, const char *const *sets,
                     int nsets, cfg_config *c, px_err *err) {
  loader *L = malloc(sizeof *L);
  if (!L) return px_errorf(err, PX_ERUN, "%s: out of memory", name);
  init_loader(L, c, name);
  cfg_ini_handler h = {on_section, on_pair, L};
  int npairs = 0;
  int rc = cfg_ini_parse(name, data, len, &h, &npairs, err);
  if (rc) goto cleanup;
  if (npairs == 0) {
    char req[768];
    list_required(req, sizeof req);
    int blank = 1;
    for (size_t i = 0; i < len; i++)
      if (data[i] != ' ' && data[i] != '\t' && data[i] != '\r' && data[i] != '\n') blank = 0;
    rc = px_errorf(err, PX_EINPUT,
                   "%s: %s; accepted: an INI file whose [station] section gives at least %s", name,
                   blank ? "the file is empty"
                         : "the file sets no keys (only comments, blank lines and headers)",
                   req);
    goto cleanup;
  }
  rc = apply_sets(L, sets, nsets, err);
  if (rc) goto cleanup;
  rc = finish(L, err);
cleanup:
  free(L);
  return rc;
}

int cfg_load_buffer(const char *name, const char *data, size_t len, const char *const *sets,
                    int nsets, cfg_config *c, px_err *err) {
  if (!c) return px_errorf(err, PX_EINPUT, "cfg_load_buffer: no config to fill");
  if (!name) name = "(buffer)";
  cfg_defaults(c);
  name_file(c, name);
  if (len > CFG_INI_MAX_FILE)
    return px_errorf(err, PX_EINPUT, "%s: %zu bytes; accepted: a file of at most %d bytes (1 MiB)",
                     name, len, CFG_INI_MAX_FILE);
  return load_text(name, data, len, sets, nsets, c, err);
}

/* Reads a whole file of at most CFG_INI_MAX_FILE bytes; a larger regular file is refused by
 * its size before a byte is read. */
int cfg_ini_read_file(const char *path, char **out, size_t *len, px_err *err) {
  struct stat st;
  *out = NULL;
  *len = 0;
  if (stat(path, &st) != 0)
    return px_errorf(err, PX_EINPUT, "%s: cannot open: %s; accepted: a readable INI file", path,
                     strerror(errno));
  if (S_ISDIR(st.st_mode))
    return px_errorf(err, PX_EINPUT, "%s: is a directory; accepted: an INI file", path);
  if (!S_ISREG(st.st_mode)) /* a FIFO with no writer would block open() for ever */
    return px_errorf(err, PX_EINPUT,
                     "%s: is not a regular file (a FIFO, socket or device); accepted: an INI file",
                     path);
  if (S_ISREG(st.st_mode) && st.st_size > CFG_INI_MAX_FILE)
    return px_errorf(err, PX_EINPUT,
                     "%s: file is %lld bytes; accepted: an INI file of at most %d bytes (1 MiB)",
                     path, (long long)st.st_size, CFG_INI_MAX_FILE);
  FILE *f = fopen(path, "rb");
  if (!f)
    return px_errorf(err, PX_EINPUT, "%s: cannot open: %s; accepted: a readable INI file", path,
                     strerror(errno));
  int rc = PX_OK;
  char *buf = malloc(CFG_INI_MAX_FILE + 1);
  if (!buf) {
    rc = px_errorf(err, PX_ERUN, "%s: out of memory", path);
    goto cleanup;
  }
  size_t n = fread(buf, 1, CFG_INI_MAX_FILE + 1, f);
  if (ferror(f)) {
    rc = px_errorf(err, PX_EINPUT, "%s: cannot read: %s; accepted: a readable INI file", path,
                   strerror(errno));
    goto cleanup;
  }
  if (n > CFG_INI_MAX_FILE) {
    rc = px_errorf(err, PX_EINPUT,
                   "%s: more than %d bytes; accepted: an INI file of at most %d bytes (1 MiB)",
                   path, CFG_INI_MAX_FILE, CFG_INI_MAX_FILE);
    goto cleanup;
  }
  *out = buf;
  *len = n;
  buf = NULL;
cleanup:
  free(buf);
  fclose(f);
  return rc;
}

static int is_file_arg(const char *arg) {
  size_t n = strlen(arg);
  return strchr(arg, '/') != NULL || (n >= 4 && strcmp(arg + n - 4, ".ini") == 0);
}

int cfg_load_preset(const char *name, const char *const *sets, int nsets, cfg_config *c,
                    px_err *err) {
  const char *text = cfg_preset_ini(name);
  if (!text) {
    cfg_defaults(c);
    return px_errorf(err, PX_EINPUT,
                     "config '%s': no such preset and not a file (a file path contains '/' or "
                     "ends in '.ini'); accepted presets: paper, paper-knm, paper-hsu, "
                     "paper-recoil, paper-payload",
                     name);
  }
  char label[300];
  snprintf(label, sizeof label, "preset %s", name);
  cfg_defaults(c);
  int rc = load_text(label, text, strlen(text), sets, nsets, c, err);
  /* name/source after load_text, which leaves them as set here */
  snprintf(c->name, sizeof c->name, "%s", name);
  snprintf(c->source, sizeof c->source, "preset %s", name);
  return rc;
}

int cfg_load(const char *arg, const char *const *sets, int nsets, cfg_config *c, px_err *err) {
  if (!c) return px_errorf(err, PX_EINPUT, "cfg_load: no config to fill");
  if (!arg || !arg[0]) {
    cfg_defaults(c);
    return px_errorf(err, PX_EINPUT,
                     "config: empty argument; accepted: a preset (paper, paper-knm, paper-hsu, "
                     "paper-recoil) or an INI "
                     "file path");
  }
  if (nsets < 0) nsets = 0;
  if (!is_file_arg(arg)) return cfg_load_preset(arg, sets, nsets, c, err);
  cfg_defaults(c);
  char *buf = NULL;
  size_t len = 0;
  int rc = cfg_ini_read_file(arg, &buf, &len, err);
  if (rc) return rc;
  name_file(c, arg);
  rc = load_text(arg, buf, len, sets, nsets, c, err);
  free(buf);
  return rc;
}

/* 1 when cfg_visit lists key k of c: every key, but those of [recoil] only when c has a
 * recoil load (the section is optional: without it the config, its echo and its hash are
 * those of before the section existed) */
static int key_listed(const cfg_config *c, const cfg_key *k) {
  if (strcmp(k->section, "recoil") != 0) return 1;
  for (int i = 0; i < c->vehicle.nload; i++)
    if (c->vehicle.load[i].kind == CFG_LOAD_RECOIL_PULSE) return 1;
  return 0;
}

/* The keys of a suspension element not in use are left out of cfg_visit while at their
 * defaults: station.suspension and [hydrogas] for a torsion bar that gave neither, so that a
 * torsion-bar config lists what it listed before the strut (scripts/same-output). */
static int cfg_key_in_use(const cfg_config *c, int i) {
  if (c->given[i] || c->vehicle.station[0].element == CFG_ELEMENT_HYDROGAS) return 1;
  const cfg_key *k = &cfg_keys[i];
  if (strcmp(k->section, "hydrogas") == 0) return 0;
  return !(strcmp(k->section, "station") == 0 && strcmp(k->key, "suspension") == 0);
}

char *cfg_key_where(const cfg_config *c, const char *section, const char *key, char *buf,
                    size_t n) {
  int i = c && section && key ? cfg_key_find(section, key) : -1;
  int at = i >= 0 ? c->given_at[i] : 0;
  const char *src = c ? c->source : "";
  if (at > 0)
    snprintf(buf, n, "%s:%d", src, at);
  else if (at < 0)
    snprintf(buf, n, "--set #%d", -at);
  else
    snprintf(buf, n, "%s", src);
  return buf;
}

void cfg_visit(const cfg_config *c, cfg_visit_fn fn, void *user) {
  if (!c || !fn) return;
  char value[4200];
  int payload = section_given(c->given, "payload");
  for (int i = 0; i < cfg_nkeys && i < CFG_MAX_KEYS; i++) {
    if (!key_listed(c, &cfg_keys[i])) continue;
    /* an optional section's keys only when it was given: without [payload] the list (and so
       every report, hash and sweep) is what it was before the section existed */
    if (!payload && strcmp(cfg_keys[i].section, "payload") == 0) continue;
    if (!cfg_key_in_use(c, i)) continue;
    cfg_key_format(&cfg_keys[i], c, value, sizeof value);
    fn(user, cfg_keys[i].section, cfg_keys[i].key, value, !c->given[i]);
  }
}
