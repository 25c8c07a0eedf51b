/* The cases of a design: grid (full factorial), Latin hypercube, Morris trajectories. */
#include "sweep_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void sweep_morris_level(double lo, double hi, int p, int j, char *buf, size_t n) {
  double v = j == p - 1 ? hi : lo + j * (hi - lo) / (p - 1);
  snprintf(buf, n, "%.15g", v);
}

void sweep_plan_free(sweep_plan *p) {
  if (!p) return;
  free(p->keys);
  free(p->x);
  free(p->u);
  free(p->lo);
  free(p->hi);
  free(p->stride);
  free(p->width);
  free(p->scratch);
  free(p->cur);
  memset(p, 0, sizeof *p);
}

/* a level's number as the case's override reads it: NaN for words */
static double text_x(const char *text) {
  double v;
  return px_parse_finite(text, &v) ? v : NAN;
}

/* the value text of case id, factor f (made from the index: nothing is stored for a grid) */
static void value_text(const sweep_plan *p, int id, int f, char *buf, size_t n) {
  size_t at = (size_t)id * (size_t)p->nfactors + (size_t)f;
  if (p->design == SWEEP_GRID) {
    const sweep_factor *F = &p->factors[f];
    sweep_factor_level(F, (int)((id / p->stride[f]) % F->nlevels), buf, n);
  } else if (p->design == SWEEP_LHS) {
    sweep_fmt_exact(p->x[at], buf, n);
  } else {
    int j = (int)lround(p->u[at] * (p->levels - 1));
    sweep_morris_level(p->lo[f], p->hi[f], p->levels, j, buf, n);
  }
}

const char *const *sweep_case_sets(const sweep_plan *p, int id) {
  if (!p || id < 0 || id >= p->ncases || !p->cur) return NULL;
  char *w = p->scratch;
  for (int f = 0; f < p->nfactors; f++) {
    size_t room = p->width[f];
    int k = snprintf(w, room, "%s=", p->keys[f]);
    value_text(p, id, f, w + k, room - (size_t)k);
    p->cur[f] = w;
    w += room;
  }
  return (const char *const *)p->cur;
}

double sweep_plan_x(const sweep_plan *p, int id, int f) {
  if (!p || id < 0 || id >= p->ncases || f < 0 || f >= p->nfactors) return NAN;
  if (p->x) return p->x[(size_t)id * (size_t)p->nfactors + (size_t)f];
  char t[4200];
  value_text(p, id, f, t, sizeof t);
  return text_x(t);
}

/* lhs, morris: case i, factor f := the number of its text */
static void put(sweep_plan *p, int i, int f, const char *text) {
  p->x[(size_t)i * (size_t)p->nfactors + (size_t)f] = text_x(text);
}

/* ---------------------------------------------------------------- Latin hypercube */

/* per factor in file order: a permutation of the strata, then one u per sample */
static int build_lhs(const sweep_spec *s, sweep_plan *p) {
  int n = p->ncases, rc = PX_OK;
  int *perm = malloc((size_t)n * sizeof *perm);
  if (!perm) return PX_ERUN;
  px_rng g;
  px_rng_seed(&g, s->seed);
  for (int f = 0; f < s->nfactors && rc == PX_OK; f++) {
    const sweep_factor *F = &s->factors[f];
    px_rng_permute(&g, perm, n);
    for (int i = 0; i < n && rc == PX_OK; i++) {
      double q = (perm[i] + px_rng_unit(&g)) / n;
      double v = F->lo + q * (F->hi - F->lo);
      /* stay inside [lo, hi] whatever the rounding */
      if ((v - F->lo) * (v - F->hi) > 0) v = fabs(v - F->lo) < fabs(v - F->hi) ? F->lo : F->hi;
      char t[40];
      sweep_fmt_exact(v, t, sizeof t);
      put(p, i, f, t);
    }
  }
  free(perm);
  return rc;
}

/* ---------------------------------------------------------------- Morris trajectories */

/* Trajectory t: base levels j*_f in 0 .. p/2 - 1 (x* = j* / (p-1) <= 1 - D), directions
 * d_f = +-1 and a change order q (a permutation), drawn in that order. Row m, factor f:
 *   x = x*_f + (D/2) ((2 [q_f < m] - 1) d_f + 1),
 * row m of (J x* + (D/2)[(2B - J) D* + J]) P*: factor f moves by d_f D between rows q_f and
 * q_f + 1, and only then. In levels D = p/2. lev[m k + f] := the level of row m, factor f. */
static void draw_trajectory(px_rng *g, int k, int P, int *q, int *base, int *dir, int *lev) {
  int half = P / 2;
  for (int f = 0; f < k; f++)
    base[f] = (int)px_rng_below(g, (uint64_t)half);
  for (int f = 0; f < k; f++)
    dir[f] = px_rng_below(g, 2) ? 1 : -1;
  px_rng_permute(g, q, k);
  for (int m = 0; m <= k; m++)
    for (int f = 0; f < k; f++)
      lev[m * k + f] = base[f] + (dir[f] > 0 ? (q[f] < m ? half : 0) : (q[f] < m ? 0 : half));
}

/* Campolongo et al. (2007): the spread of two trajectories is the sum over their point pairs
 * of the Euclidean distance (unit coordinates); of M candidates keep r with the largest sum of
 * squared spreads. Greedy: drop, one at a time, the candidate whose squared spreads to the
 * others sum least (the lowest index on a tie). keep[M] := 1 for the r kept. */
static int select_spread(const int *lev, int M, int r, int k, int P, unsigned char *keep) {
  double *d2 = malloc((size_t)M * M * sizeof *d2), *c = calloc((size_t)M, sizeof *c);
  if (!d2 || !c) {
    free(d2);
    free(c);
    return PX_ERUN;
  }
  int rows = (k + 1) * k;
  for (int a = 0; a < M; a++) {
    keep[a] = 1;
    for (int b = a; b < M; b++) {
      double sum = 0;
      for (int i = 0; i <= k && a != b; i++)
        for (int j = 0; j <= k; j++) {
          double e = 0;
          for (int z = 0; z < k; z++) {
            double du = (double)(lev[a * rows + i * k + z] - lev[b * rows + j * k + z]) / (P - 1);
            e += du * du;
          }
          sum += sqrt(e);
        }
      d2[(size_t)a * M + b] = d2[(size_t)b * M + a] = sum * sum;
      c[a] += a != b ? sum * sum : 0;
      c[b] += a != b ? sum * sum : 0;
    }
  }
  for (int left = M; left > r; left--) {
    int worst = -1;
    for (int a = 0; a < M; a++)
      if (keep[a] && (worst < 0 || c[a] < c[worst])) worst = a;
    if (worst < 0) break;
    keep[worst] = 0;
    for (int a = 0; a < M; a++)
      c[a] -= d2[(size_t)a * M + worst];
  }
  free(d2);
  free(c);
  return PX_OK;
}

static int build_morris(const sweep_spec *s, sweep_plan *p) {
  int k = s->nfactors, P = s->levels, M = s->candidates > s->r ? s->candidates : s->r;
  int rows = (k + 1) * k, rc = PX_OK;
  int *q = malloc((size_t)k * sizeof *q), *base = malloc((size_t)k * sizeof *base);
  int *dir = malloc((size_t)k * sizeof *dir), *lev = malloc((size_t)M * rows * sizeof *lev);
  unsigned char *keep = malloc((size_t)M);
  if (!q || !base || !dir || !lev || !keep) rc = PX_ERUN;
  px_rng g;
  px_rng_seed(&g, s->seed);
  for (int t = 0; t < M && rc == PX_OK; t++)
    draw_trajectory(&g, k, P, q, base, dir, &lev[(size_t)t * rows]);
  if (rc == PX_OK && M > s->r)
    rc = select_spread(lev, M, s->r, k, P, keep);
  else if (rc == PX_OK)
    memset(keep, 1, (size_t)M);
  for (int t = 0, out = 0; t < M && rc == PX_OK; t++) {
    if (!keep[t]) continue;
    for (int m = 0; m <= k && rc == PX_OK; m++) {
      int i = out * (k + 1) + m;
      for (int f = 0; f < k && rc == PX_OK; f++) {
        int j = lev[(size_t)t * rows + m * k + f];
        char text[40];
        sweep_morris_level(s->factors[f].lo, s->factors[f].hi, P, j, text, sizeof text);
        p->u[(size_t)i * k + f] = (double)j / (P - 1);
        put(p, i, f, text);
      }
    }
    out++;
  }
  free(q);
  free(base);
  free(dir);
  free(lev);
  free(keep);
  return rc;
}

/* ---------------------------------------------------------------- entry point */
/* ---------------------------------------------------------------- entry point */

/* the scratch of sweep_case_sets: per factor its key, '=' and the longest value text */
static int plan_scratch(const sweep_spec *s, sweep_plan *p) {
  size_t total = 0;
  p->width = calloc((size_t)p->nfactors, sizeof *p->width);
  if (!p->width) return PX_ERUN;
  for (int f = 0; f < p->nfactors; f++) {
    const sweep_factor *F = &s->factors[f];
    size_t w = 48; /* a number: %.15g or the shortest exact decimal */
    for (int j = 0; !F->is_range && j < F->nlevels; j++)
      if (strlen(F->levels[j]) + 1 > w) w = strlen(F->levels[j]) + 1;
    p->width[f] = strlen(p->keys[f]) + 1 + w;
    total += p->width[f];
  }
  p->scratch = malloc(total);
  p->cur = calloc((size_t)p->nfactors, sizeof *p->cur);
  return p->scratch && p->cur ? PX_OK : PX_ERUN;
}

int sweep_plan_build(const sweep_spec *s, sweep_plan *p, px_err *err) {
  memset(p, 0, sizeof *p);
  if (!s || s->nfactors < 1 || s->ncases < 1 || s->ncases > s->max_cases)
    return px_errorf(err, PX_EINPUT, "sweep_plan_build: the spec is not a loaded sweep");
  int k = s->nfactors, rc = PX_OK;
  size_t cells = (size_t)s->ncases * (size_t)k;
  p->design = s->design;
  p->nfactors = k;
  p->ncases = (int)s->ncases;
  p->factors = s->factors;
  p->base = s->base;
  p->r = s->design == SWEEP_MORRIS ? s->r : 0;
  p->levels = s->design == SWEEP_MORRIS ? s->levels : 0;
  p->keys = calloc((size_t)k, sizeof *p->keys);
  p->lo = calloc((size_t)k, sizeof *p->lo);
  p->hi = calloc((size_t)k, sizeof *p->hi);
  p->stride = calloc((size_t)k, sizeof *p->stride);
  /* a grid's cases are made from their index: only lhs and morris hold a table */
  if (s->design != SWEEP_GRID) p->x = calloc(cells, sizeof *p->x);
  if (s->design == SWEEP_MORRIS) p->u = calloc(cells, sizeof *p->u);
  if (!p->keys || !p->lo || !p->hi || !p->stride || (s->design != SWEEP_GRID && !p->x) ||
      (s->design == SWEEP_MORRIS && !p->u)) {
    rc = PX_ERUN;
    goto cleanup;
  }
  long stride = 1;
  for (int f = k - 1; f >= 0; f--) {
    snprintf(p->keys[f], SWEEP_KEY_MAX, "%s", s->factors[f].key);
    p->lo[f] = s->factors[f].is_range ? s->factors[f].lo : NAN;
    p->hi[f] = s->factors[f].is_range ? s->factors[f].hi : NAN;
    p->stride[f] = stride; /* grid: factor f at level (i / stride_f) mod nlevels_f */
    stride *= s->factors[f].nlevels > 0 ? s->factors[f].nlevels : 1;
  }
  if ((rc = plan_scratch(s, p))) goto cleanup;
  if (s->design == SWEEP_LHS)
    rc = build_lhs(s, p);
  else if (s->design == SWEEP_MORRIS)
    rc = build_morris(s, p);
cleanup:
  if (rc) {
    sweep_plan_free(p);
    return px_errorf(err, rc, "%s: out of memory for %ld cases", s->name, s->ncases);
  }
  return PX_OK;
}

double sweep_plan_memory_B(const sweep_spec *s) {
  double cells = (double)s->ncases * s->nfactors;
  if (s->design == SWEEP_GRID) return 0;
  if (s->design == SWEEP_LHS) return 8.0 * cells + 4.0 * (double)s->ncases;
  double M = s->candidates > s->r ? s->candidates : s->r, rows = (s->nfactors + 1.0) * s->nfactors;
  return 16.0 * cells + 4.0 * M * rows + (M > s->r ? 16.0 * M * M : 0);
}

void sweep_plan_user_sets(sweep_plan *p, const char *const *sets, int nsets) {
  p->user_sets = sets;
  p->nuser_sets = nsets;
}
