/* sweep.html: the envelope. Per pair and criterion (a pair of engines as information) a heat map
 * over two chosen axes of its utilisation u = 1/margin (u <= 1 passes: |measured| / tolerance, for
 * corr (1 - measured)/(1 - tolerance)), the worst case over the other factors in each cell, with
 * the tolerance contour u = 1 drawn as the boundary between passing and failing cells, failing
 * cells hatched and outlined, each cell's u printed in it, and a colour bar with the scale and u =
 * 1 marked; the curves of the worst utilisation along each axis (a word factor drawn as
 * categories). The page around them is html_page.c. */
#include "exec_internal.h"
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- axes */

typedef struct axis {
  int f;       /* factor index */
  int n;       /* distinct levels */
  char **v;    /* their text (copies): ascending for a numeric factor, else first seen */
  int *at;     /* per case: its level index */
  int numeric; /* every level reads as a number */
  int digits;  /* significant digits that tell the levels apart (numeric) */
} axis;

static const char *value_of(const sweep_plan *p, int id, int f) {
  return strchr(sweep_case_sets(p, id)[f], '=') + 1;
}

static int by_value(const void *a, const void *b) {
  double x = strtod(*(char *const *)a, NULL), y = strtod(*(char *const *)b, NULL);
  return (x > y) - (x < y);
}

/* the fewest significant digits (3 .. 15) at which no two levels print alike */
static int axis_digits(const axis *a) {
  for (int d = 3; d < 15; d++) {
    int clash = 0;
    for (int k = 1; k < a->n && !clash; k++) {
      char x[40], y[40];
      snprintf(x, sizeof x, "%.*g", d, strtod(a->v[k - 1], NULL));
      snprintf(y, sizeof y, "%.*g", d, strtod(a->v[k], NULL));
      clash = !strcmp(x, y);
    }
    if (!clash) return d;
  }
  return 15;
}

/* a level as a reader sees it: a number with the digits that tell it apart, in plain
 * notation between 1e-4 and 1e7 (16.6666666666667 -> 16.7, 2000 stays 2000), a word as written
 * (escaped for HTML) */
static const char *axis_label(const axis *a, int k, char *buf, size_t n) {
  if (!a->numeric) return report_html_escape(a->v[k], buf, n);
  double v = strtod(a->v[k], NULL), m = fabs(v);
  if (m == 0 || m < 1e-4 || m >= 1e7) {
    snprintf(buf, n, "%.*g", a->digits, v);
    return buf;
  }
  int dec = a->digits - 1 - (int)floor(log10(m));
  snprintf(buf, n, "%.*f", dec < 0 ? 0 : dec > 15 ? 15 : dec, v);
  if (strchr(buf, '.')) { /* trailing zeros say nothing: 3.00 -> 3 */
    size_t l = strlen(buf);
    while (l && buf[l - 1] == '0')
      buf[--l] = '\0';
    if (l && buf[l - 1] == '.') buf[--l] = '\0';
  }
  return buf;
}

static int axis_build(const sweep_plan *p, int f, axis *a) {
  a->f = f, a->n = 0, a->numeric = 1;
  a->v = calloc((size_t)p->ncases + 1, sizeof *a->v);
  a->at = calloc((size_t)p->ncases + 1, sizeof *a->at);
  if (!a->v || !a->at) return -1;
  for (int i = 0; i < p->ncases; i++) {
    const char *s = f < p->nfactors ? value_of(p, i, f) : "";
    int k = 0;
    while (k < a->n && strcmp(a->v[k], s) != 0)
      k++;
    if (k == a->n && !(a->v[a->n++] = strdup(s))) return -1;
    char *end;
    double x = strtod(s, &end);
    if (end == s || *end || !isfinite(x)) a->numeric = 0;
  }
  if (a->numeric) qsort(a->v, (size_t)a->n, sizeof *a->v, by_value);
  for (int i = 0; i < p->ncases; i++) {
    const char *s = f < p->nfactors ? value_of(p, i, f) : "";
    int k = 0;
    while (k < a->n && strcmp(a->v[k], s) != 0)
      k++;
    a->at[i] = k;
  }
  a->digits = a->numeric ? axis_digits(a) : 0;
  return 0;
}

static void axis_free(axis *a) {
  for (int k = 0; a->v && k < a->n; k++)
    free(a->v[k]);
  free(a->v);
  free(a->at);
}

/* "KEY,KEY", or the first two factors with more than one level (numeric ones first), then
 * those with one */
static void axes_choose(const sweep_plan *p, const sweep_spec *s, const char *want, int f[2]) {
  f[0] = 0, f[1] = p->nfactors > 1 ? 1 : p->nfactors;
  if (want) {
    for (int k = 0; k < p->nfactors; k++) {
      size_t l = strlen(p->keys[k]);
      if (strncmp(want, p->keys[k], l) == 0 && want[l] == ',') f[0] = k;
      const char *c = strchr(want, ',');
      if (c && strcmp(c + 1, p->keys[k]) == 0) f[1] = k;
    }
    return;
  }
  int n = 0;
  for (int single = 0; single < 2; single++)
    for (int num = 1; num >= 0; num--)
      for (int k = 0; k < p->nfactors && n < 2; k++)
        if (s->factors[k].numeric == num && (s->factors[k].nlevels == 1) == single &&
            (n == 0 || k != f[0]))
          f[n++] = k;
}

/* ---------------------------------------------------------------- the heat map */

/* u of criterion k of case c: 1/margin; a margin that is not finite (written null, with
 * margin_nonfinite "inf" when the measured value is exactly 0: ride_same_verdict agreeing,
 * tube_outside_frac 0) is u = 0 when the criterion passed, u = inf when it failed */
static double crit_u(const sweep_crit *k) {
  if (isfinite(k->margin)) return 1 / k->margin;
  return k->pass ? 0 : INFINITY;
}

static double utilisation(const sweep_table *t, int i, int col) {
  int k = col >= 0 ? t->colidx[i * t->ncol + col] : -1;
  const sweep_case *c = &t->cases[i];
  if (!c->present || (c->status != PX_OK && c->status != PX_FAIL)) return NAN;
  if (col < 0) { /* the case's worst gated criterion */
    double u = 0;
    for (int q = 0; q < c->ncrit; q++)
      if (c->crit[q].gated && crit_u(&c->crit[q]) > u) u = crit_u(&c->crit[q]);
    return u;
  }
  return k < 0 ? NAN : crit_u(&c->crit[k]);
}

/* colour of u on a blue (0) .. yellow (1) .. red (>= 2) ramp; grey for no value */
static void colour(double u, char *buf, size_t n) {
  if (!isfinite(u) && !(u > 0)) {
    snprintf(buf, n, "#bbbbbb");
    return;
  }
  double x = u < 0 ? 0 : u > 2 ? 2 : u;
  int r, g, b;
  if (x <= 1)
    r = (int)(40 + 215 * x), g = (int)(90 + 130 * x), b = (int)(200 - 170 * x);
  else
    r = 255, g = (int)(220 - 190 * (x - 1)), b = 30;
  snprintf(buf, n, "#%02x%02x%02x", r, g, b);
}

static void heat_cells(const sweep_table *t, const axis *ax, int col, double *cell) {
  for (int k = 0; k < ax[0].n * ax[1].n; k++)
    cell[k] = NAN;
  for (int i = 0; i < t->ncases; i++) {
    double u = utilisation(t, i, col);
    double *c = &cell[ax[1].at[i] * ax[0].n + ax[0].at[i]];
    if (!isnan(u) && (isnan(*c) || u > *c)) *c = u;
  }
}

#define HM_W 52
#define HM_H 26
#define HM_X0 150
#define HM_Y0 24
#define CB_H 150 /* the colour bar's height, px */

/* the colour bar right of the map: u from 0 to 2 (past 2: the top colour), failing half
 * hatched, u = 1 marked */
static void colour_bar(FILE *f, int x, int y, int fig) {
  for (int k = 0; k < 30; k++) {
    char c[16];
    colour(2.0 * (k + 0.5) / 30, c, sizeof c);
    fprintf(f, "<rect x=\"%d\" y=\"%.1f\" width=\"14\" height=\"%.1f\" fill=\"%s\"/>\n", x,
            y + CB_H - (k + 1) * CB_H / 30.0, CB_H / 30.0 + 0.3, c);
  }
  fprintf(f,
          "<rect x=\"%d\" y=\"%d\" width=\"14\" height=\"%d\" fill=\"url(#px-hatch%d)\"/>\n"
          "<rect x=\"%d\" y=\"%d\" width=\"14\" height=\"%d\" fill=\"none\" stroke=\"#444\"/>\n",
          x, y, CB_H / 2, fig, x, y, CB_H);
  static const char *const lab[5] = {"0", "0.5", "1 (tolerance)", "1.5", ">= 2"};
  for (int k = 0; k < 5; k++) {
    double yy = y + CB_H - k * CB_H / 4.0;
    fprintf(f,
            "<line data-role=\"legend\" x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" stroke=\"%s\" "
            "stroke-width=\"%d\"/><text x=\"%d\" y=\"%.1f\">%s</text>\n",
            k == 2 ? x - 3 : x + 14, yy, x + 18, yy, k == 2 ? "black" : "#444", k == 2 ? 3 : 1,
            x + 21, yy + 4, lab[k]);
  }
  fprintf(f, "<text x=\"%d\" y=\"%d\">u = 1/margin</text>\n", x - 4, y - 14);
}

static void heat_svg(FILE *f, const sweep_table *t, const axis *ax, int col, const double *cell) {
  int gw = ax[0].n * HM_W, gh = ax[1].n * HM_H, cbx = HM_X0 + gw + 40;
  int w = cbx + 120, h = HM_Y0 + (gh > CB_H ? gh : CB_H) + 56;
  char aria[400];
  snprintf(aria, sizeof aria, "%s.%s: utilisation u over %s and %s", t->col[col].channel,
           t->col[col].name, t->plan->keys[ax[0].f], t->plan->keys[ax[1].f]);
  fprintf(f,
          "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
          "viewBox=\"0 0 %d %d\" class=\"pxplot\" role=\"img\" aria-label=\"%s\" "
          "data-frame=\"%d %d %d %d\" data-xaxis=\"cat\" data-yaxis=\"cat\" "
          "font-family=\"sans-serif\" font-size=\"11\">\n"
          "<defs><pattern id=\"px-hatch%d\" width=\"6\" height=\"6\" "
          "patternUnits=\"userSpaceOnUse\" patternTransform=\"rotate(45)\"><line x1=\"0\" "
          "y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#000\" stroke-opacity=\"0.45\" "
          "stroke-width=\"1.6\"/></pattern></defs>\n",
          w, h, w, h, aria, HM_X0, HM_Y0, HM_X0 + gw, HM_Y0 + gh, col);
  for (int r = 0; r < ax[1].n; r++) {
    int y = HM_Y0 + (ax[1].n - 1 - r) * HM_H;
    char vr[1024], raw_r[1024], raw_c[1024]; /* level texts from the user's file */
    fprintf(f, "<text x=\"%d\" y=\"%d\" text-anchor=\"end\">%s</text>\n", HM_X0 - 4,
            y + HM_H / 2 + 4, axis_label(&ax[1], r, vr, sizeof vr));
    report_html_escape(ax[1].v[r], raw_r, sizeof raw_r);
    for (int c = 0; c < ax[0].n; c++) {
      char col_[16], val[32];
      double u = cell[r * ax[0].n + c];
      int x = HM_X0 + c * HM_W, fails = u > 1;
      colour(u, col_, sizeof col_);
      snprintf(val, sizeof val, isnan(u) ? "none" : isinf(u) ? "fail" : "%.3g", u);
      report_html_escape(ax[0].v[c], raw_c, sizeof raw_c);
      fprintf(f,
              "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"%s\"><title>%s=%s %s=%s: "
              "u %s</title></rect>\n",
              x, y, HM_W, HM_H, col_, t->plan->keys[ax[0].f], raw_c, t->plan->keys[ax[1].f], raw_r,
              val);
      if (fails)
        fprintf(f,
                "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"url(#px-hatch%d)\" "
                "stroke=\"#000\" stroke-width=\"1.5\"/>\n",
                x + 1, y + 1, HM_W - 2, HM_H - 2, col);
      fprintf(f, "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\" font-size=\"10\"%s>%s</text>\n",
              x + HM_W / 2, y + HM_H / 2 + 4, fails ? " font-weight=\"bold\"" : "", val);
    }
  }
  /* the tolerance contour u = 1: the edges between a passing and a failing cell */
  for (int r = 0; r < ax[1].n; r++)
    for (int c = 0; c < ax[0].n; c++) {
      double u = cell[r * ax[0].n + c];
      int x = HM_X0 + c * HM_W, y = HM_Y0 + (ax[1].n - 1 - r) * HM_H;
      if (c + 1 < ax[0].n && !isnan(u) && !isnan(cell[r * ax[0].n + c + 1]) &&
          (u > 1) != (cell[r * ax[0].n + c + 1] > 1))
        fprintf(f,
                "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"black\" "
                "stroke-width=\"3\"/>\n",
                x + HM_W, y, x + HM_W, y + HM_H);
      if (r + 1 < ax[1].n && !isnan(u) && !isnan(cell[(r + 1) * ax[0].n + c]) &&
          (u > 1) != (cell[(r + 1) * ax[0].n + c] > 1))
        fprintf(f,
                "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"black\" "
                "stroke-width=\"3\"/>\n",
                x, y, x + HM_W, y);
    }
  fprintf(f, "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"none\" stroke=\"#444\"/>\n",
          HM_X0, HM_Y0, gw, gh);
  for (int c = 0; c < ax[0].n; c++) {
    char vc[1024];
    fprintf(f, "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">%s</text>\n",
            HM_X0 + c * HM_W + HM_W / 2, HM_Y0 + gh + 14, axis_label(&ax[0], c, vc, sizeof vc));
  }
  fprintf(f, "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">%s</text>\n", HM_X0 + gw / 2,
          HM_Y0 + gh + 34, t->plan->keys[ax[0].f]);
  fprintf(f, "<text x=\"4\" y=\"14\">%s (rows)</text>\n", t->plan->keys[ax[1].f]);
  colour_bar(f, cbx, HM_Y0 + 10, col);
  fputs("</svg>\n", f);
}

/* ---------------------------------------------------------------- curves */

static int curves(report_html *h, const sweep_table *t, const axis *a, int which) {
  double *x = calloc((size_t)a->n + 2, sizeof *x), *y = calloc((size_t)a->n + 2, sizeof *y);
  double *one = calloc((size_t)a->n + 2, sizeof *one), lx[2], ly[2] = {1, 1};
  char(*lab)[64] = calloc((size_t)a->n + 1, sizeof *lab);
  const char **cats = calloc((size_t)a->n + 1, sizeof *cats);
  int rc = -1;
  if (!x || !y || !one || !lab || !cats) goto cleanup;
  for (int k = 0; k < a->n; k++) {
    x[k] = a->numeric ? strtod(a->v[k], NULL) : k, y[k] = NAN, one[k] = 1;
    snprintf(lab[k], sizeof lab[k], "%s", a->v[k]); /* PLplot escapes its own text */
    cats[k] = lab[k];
  }
  for (int i = 0; i < t->ncases; i++) {
    double u = fmin(utilisation(t, i, -1), 1e6); /* a failed word verdict: off the scale */
    if (!isnan(u) && (isnan(y[a->at[i]]) || u > y[a->at[i]])) y[a->at[i]] = u;
  }
  char id[32];
  snprintf(id, sizeof id, "px-sweep-curve%d", which);
  report_plot pl = {.title = NULL,
                    .xlabel = t->plan->keys[a->f],
                    .ylabel = "worst utilisation 1/margin (1)",
                    .nseries = 2,
                    .id = id,
                    .points = 1};
  pl.series[0] = (report_series){x, y, (size_t)a->n, 0, "worst over the other factors", 0, 0};
  pl.series[1] = (report_series){x, one, (size_t)a->n, 0xd55e00, "tolerance (u = 1)", 1, 0};
  if (!a->numeric) { /* categories: one point each, no line between them; u = 1 across */
    pl.xcats = cats, pl.nxcats = a->n, pl.nolines = 1;
    lx[0] = -0.5, lx[1] = a->n - 0.5;
    pl.series[1] = (report_series){lx, ly, 2, 0xd55e00, "tolerance (u = 1)", 1, 0};
  }
  char *svg = NULL;
  px_err e = {0};
  if (report_plot_lines(&pl, &svg, &e) == PX_OK) {
    report_html_figure(h, svg, "The worst utilisation of any gated criterion along this axis");
    free(svg);
  } else {
    report_html_paragraph(h, e.msg);
  }
  rc = 0;
cleanup:
  free(x), free(y), free(one), free(lab), free(cats);
  return rc;
}

/* ---------------------------------------------------------------- the envelope section */

/* the pairs in the order their first column appears; returns their number (at most max) */
static int pair_list(const sweep_table *t, const char **pairs, int *gated, int max) {
  int n = 0;
  for (int c = 0; c < t->ncol; c++) {
    int k = 0;
    while (k < n && strcmp(pairs[k], t->col[c].pair) != 0)
      k++;
    if (k == n && n < max) pairs[n] = t->col[c].pair, gated[n++] = t->col[c].gated;
  }
  return n;
}

/* the heat maps grouped by pair: the links to each pair's section (plain anchors: the page
 * needs no script), then per pair a heading, gated or information, and its criteria's maps */
static void heat_pairs(report_html *h, const sweep_table *t, const axis *ax, double *cell) {
  const char *pairs[16];
  int gated[16], np = pair_list(t, pairs, gated, 16);
  fputs("<p>Pairs:", h->f);
  for (int k = 0; k < np; k++) {
    char name[256];
    report_html_escape(pairs[k], name, sizeof name);
    fprintf(h->f, " <a href=\"#pair-%s\">%s</a> (%s)%s", name, name,
            gated[k] ? "gated" : "information", k + 1 < np ? "," : "");
  }
  fputs("</p>\n", h->f);
  for (int k = 0; k < np; k++) {
    char name[256], head[400];
    report_html_escape(pairs[k], name, sizeof name);
    fprintf(h->f, "<div id=\"pair-%s\">\n", name);
    snprintf(head, sizeof head, "%s (%s)", pairs[k],
             gated[k] ? "gated: the case's verdict is its criteria's too"
                      : "information: a pair of engines, not gated");
    report_html_heading(h, 3, head);
    for (int c = 0; c < t->ncol; c++) {
      if (strcmp(t->col[c].pair, pairs[k]) != 0) continue;
      char cap[512];
      heat_cells(t, ax, c, cell);
      snprintf(cap, sizeof cap, "%s.%s (tolerance %.4g %s)%s", t->col[c].channel, t->col[c].name,
               t->col[c].tolerance, t->col[c].unit, t->col[c].gated ? "" : ", information");
      fputs("<figure>", h->f);
      heat_svg(h->f, t, ax, c, cell);
      report_html_paragraph(h, cap);
      fputs("</figure>\n", h->f);
    }
    fputs("</div>\n", h->f);
  }
}

int sweep_html_envelope(report_html *h, const sweep_table *t, const char *want, px_err *err) {
  int f[2];
  axes_choose(t->plan, t->spec, want, f);
  axis ax[2] = {{0}, {0}};
  double *cell = NULL;
  int rc = PX_OK;
  int two = t->plan->nfactors >= 2; /* a heat map needs two axes; one factor gets its curve */
  if (axis_build(t->plan, f[0], &ax[0]) || (two && axis_build(t->plan, f[1], &ax[1])) ||
      !(cell = calloc((size_t)ax[0].n * (size_t)(two ? ax[1].n : 1) + 1, sizeof *cell))) {
    rc = px_errorf(err, PX_ERUN, "sweep: no memory");
    goto cleanup;
  }
  if (!two) goto curves_only;
  report_html_heading(h, 2, "The envelope: utilisation u = 1/margin of each criterion, per pair");
  report_html_paragraph(h, "Each cell: the worst case over the other factors, its u printed in "
                           "it; u <= 1 passes (blue to yellow), u > 1 fails (orange to red, "
                           "hatched and outlined, u in bold), grey: no result. The thick line is "
                           "the tolerance contour u = 1; the bar beside each map is its scale.");
  heat_pairs(h, t, ax, cell);
curves_only:
  report_html_heading(h, 2, "Along each axis");
  for (int k = 0; k < 2 && k < t->plan->nfactors; k++)
    curves(h, t, &ax[k], k);
cleanup:
  axis_free(&ax[0]);
  axis_free(&ax[1]);
  free(cell);
  return rc;
}
