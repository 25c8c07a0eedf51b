/* cmp_options: the map, scale and gate lists a comparison takes. */
#include "compare_internal.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

const char *const cmp_kind_names[CMP_K_N] = {"peak", "rms", "nrmse", "corr", "tube", "band"};

void cmp_options_init(cmp_options *o, const cfg_compare *c) {
  memset(o, 0, sizeof *o);
  o->arm_alpha_rad = NAN;
  if (c) {
    o->cfg = *c;
  } else {
    cfg_config *d = malloc(sizeof *d);
    if (d) {
      cfg_defaults(d);
      o->cfg = d->compare;
      free(d);
    }
  }
}

int cmp_options_set_floor(cmp_options *o, const char *ours, double noise, px_err *err) {
  if (!(noise >= 0) || !isfinite(noise) || !ours || !ours[0] || strlen(ours) >= CMP_NAME_MAX)
    return px_errorf(err, PX_EINPUT,
                     "noise floor %.6g for '%s'; accepted: a channel name and a finite value >= 0",
                     noise, ours ? ours : "");
  for (int i = 0; i < o->nfloor; i++)
    if (!strcmp(o->floor[i].ours, ours)) {
      o->floor[i].noise = noise;
      return PX_OK;
    }
  if (o->nfloor >= CMP_MAX_MAP)
    return px_errorf(err, PX_EINPUT, "noise floors: more than %d; accepted: fewer", CMP_MAX_MAP);
  snprintf(o->floor[o->nfloor].ours, CMP_NAME_MAX, "%s", ours);
  o->floor[o->nfloor++].noise = noise;
  return PX_OK;
}

double cmp_options_floor(const cmp_options *o, const char *ours) {
  double f = o->cfg.abs_floor;
  for (int i = 0; i < o->nfloor; i++)
    if (!strcmp(o->floor[i].ours, ours)) f = fmax(f, o->floor[i].noise);
  return f;
}

/* copies [s, e) with blanks trimmed into out (cap bytes); the trimmed length, or (size_t)-1 */
static size_t trimmed(const char *s, const char *e, char *out, size_t cap) {
  while (s < e && isspace((unsigned char)*s))
    s++;
  while (e > s && isspace((unsigned char)e[-1]))
    e--;
  size_t len = (size_t)(e - s);
  if (len == 0 || len >= cap) return (size_t)-1;
  memcpy(out, s, len);
  out[len] = 0;
  return len;
}

/* splits "a=b" with blanks trimmed into two names of at most CMP_NAME_MAX - 1 bytes */
static int split_spec(const char *what, const char *spec, char *a, char *b, px_err *err) {
  const char *eq = spec ? strchr(spec, '=') : NULL;
  if (!eq)
    return px_errorf(err, PX_EINPUT, "%s '%s': no '='; accepted: ours=%s", what, spec ? spec : "",
                     strcmp(what, "map") == 0 ? "theirs" : "factor");
  const char *s[2] = {spec, eq + 1}, *e[2] = {eq, spec + strlen(spec)};
  char *out[2] = {a, b};
  for (int i = 0; i < 2; i++) {
    if (trimmed(s[i], e[i], out[i], CMP_NAME_MAX) == (size_t)-1)
      return px_errorf(err, PX_EINPUT,
                       "%s '%s': %s side empty or of %d bytes or more; accepted: 1 to %d", what,
                       spec, i ? "right" : "left", CMP_NAME_MAX, CMP_NAME_MAX - 1);
  }
  return PX_OK;
}

int cmp_options_add_map(cmp_options *o, const char *spec, px_err *err) {
  cmp_map m;
  int st = split_spec("map", spec, m.ours, m.theirs, err);
  if (st) return st;
  if (o->nmap >= CMP_MAX_MAP)
    return px_errorf(err, PX_EINPUT, "map '%s': more than %d entries", spec, CMP_MAX_MAP);
  for (int i = 0; i < o->nmap; i++)
    if (!strcmp(o->map[i].ours, m.ours) || !strcmp(o->map[i].theirs, m.theirs))
      return px_errorf(err, PX_EINPUT, "map '%s': repeats map '%s=%s'; accepted: each name once",
                       spec, o->map[i].ours, o->map[i].theirs);
  o->map[o->nmap++] = m;
  return PX_OK;
}

int cmp_options_add_scale(cmp_options *o, const char *spec, px_err *err) {
  cmp_scale s;
  char num[CMP_NAME_MAX];
  int st = split_spec("scale", spec, s.ours, num, err);
  if (st) return st;
  s.factor = 0;
  if (!px_parse_finite(num, &s.factor) || s.factor == 0)
    return px_errorf(err, PX_EINPUT, "scale '%s': factor '%s'; accepted: a finite nonzero number",
                     spec, num);
  if (o->nscale >= CMP_MAX_MAP)
    return px_errorf(err, PX_EINPUT, "scale '%s': more than %d entries", spec, CMP_MAX_MAP);
  for (int i = 0; i < o->nscale; i++)
    if (!strcmp(o->scale[i].ours, s.ours))
      return px_errorf(err, PX_EINPUT,
                       "scale '%s': repeats scale of '%s'; accepted: each name once", spec, s.ours);
  o->scale[o->nscale++] = s;
  return PX_OK;
}

int cmp_kind_from_name(const char *name) {
  for (int k = 0; k < CMP_K_N; k++)
    if (!strcmp(name, cmp_kind_names[k])) return k;
  return -1;
}

/* one "CHANNEL:CRITERION=TOL" in [s, e) */
static int add_one_gate(cmp_options *o, const char *s, const char *e, px_err *err) {
  char item[3 * CMP_NAME_MAX], chan[CMP_NAME_MAX], crit[32], num[64];
  if (trimmed(s, e, item, sizeof item) == (size_t)-1)
    return px_errorf(err, PX_EINPUT,
                     "gate '%.*s': empty or too long; accepted: CHANNEL:CRITERION=TOL",
                     (int)(e - s > 80 ? 80 : e - s), s);
  const char *colon = strrchr(item, ':'), *eq = strrchr(item, '=');
  if (!colon || !eq || eq < colon)
    return px_errorf(err, PX_EINPUT,
                     "gate '%s': accepted: CHANNEL:CRITERION=TOL, CRITERION one of "
                     "peak, rms, nrmse, corr, tube, band",
                     item);
  if (trimmed(item, colon, chan, sizeof chan) == (size_t)-1 ||
      trimmed(colon + 1, eq, crit, sizeof crit) == (size_t)-1 ||
      trimmed(eq + 1, item + strlen(item), num, sizeof num) == (size_t)-1)
    return px_errorf(err, PX_EINPUT, "gate '%s': an empty part; accepted: CHANNEL:CRITERION=TOL",
                     item);
  int kind = cmp_kind_from_name(crit);
  if (kind < 0)
    return px_errorf(err, PX_EINPUT,
                     "gate '%s': criterion '%s'; accepted: peak, rms, nrmse, corr, "
                     "tube, band",
                     item, crit);
  double tol = -1;
  int bad = !px_parse_finite(num, &tol) || tol < 0 || (kind == CMP_K_CORR && tol > 1) ||
            (kind == CMP_K_TUBE && tol > 1);
  if (bad)
    return px_errorf(err, PX_EINPUT, "gate '%s': tolerance '%s'; accepted: %s", item, num,
                     kind == CMP_K_CORR   ? "a minimum correlation in [0, 1]"
                     : kind == CMP_K_TUBE ? "an allowed fraction outside in [0, 1]"
                     : kind == CMP_K_BAND ? "a finite number of dB >= 0"
                                          : "a finite relative tolerance >= 0");
  for (int i = 0; i < o->ngate; i++)
    if (!strcmp(o->gate[i].channel, chan) && o->gate[i].kind == kind) {
      o->gate[i].tol = tol; /* the later one wins, as --set does */
      return PX_OK;
    }
  if (o->ngate >= CMP_MAX_GATES)
    return px_errorf(err, PX_EINPUT, "gate '%s': more than %d gates", item, CMP_MAX_GATES);
  cmp_gate *g = &o->gate[o->ngate++];
  snprintf(g->channel, sizeof g->channel, "%s", chan);
  g->kind = kind;
  g->tol = tol;
  return PX_OK;
}

int cmp_options_add_gate(cmp_options *o, const char *spec, px_err *err) {
  if (!spec || !*spec) return px_errorf(err, PX_EINPUT, "gate '': accepted: CHANNEL:CRITERION=TOL");
  const char *s = spec;
  for (;;) {
    const char *e = s + strcspn(s, ",;");
    int st = add_one_gate(o, s, e, err);
    if (st) return st;
    if (!*e) break;
    s = e + 1;
  }
  return PX_OK;
}
