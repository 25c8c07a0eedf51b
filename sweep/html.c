/* sweep.html: the envelope. Per gated criterion a heat map over two chosen axes of its
 * utilisation u = 1/margin (u <= 1 passes: |measured|/tolerance, for corr
 * (1 - measured)/(1 - tolerance)), the worst case over the other factors in each cell, with the
 * tolerance contour u = 1 drawn as the boundary between passing and failing cells; the curves
 * of the worst utilisation along each axis; the worst case named and linked to its full run
 * report; for a Morris design the mu*-sigma chart of each criterion. */
#include "exec_internal.h"
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------- axes */

typedef struct axis {
  int f;    /* factor index */
  int n;    /* distinct levels */
  char **v; /* their text (copies), first-seen order */
  int *at;  /* per case: its level index */
} axis;

static const char *value_of(const sweep_plan *p, int id, int f) {
  return strchr(sweep_case_sets(p, id)[f], '=') + 1;
}

static int axis_build(const sweep_plan *p, int f, axis *a) {
  a->f = f, a->n = 0;
  a->v = calloc((size_t)p->ncases + 1, sizeof *a->v);
  a->at = calloc((size_t)p->ncases + 1, sizeof *a->at);
  if (!a->v || !a->at) return -1;
  for (int i = 0; i < p->ncases; i++) {
    const char *s = f < p->nfactors ? value_of(p, i, f) : "";
    int k = 0;
    while (k < a->n && strcmp(a->v[k], s) != 0)
      k++;
    if (k == a->n && !(a->v[a->n++] = strdup(s))) return -1;
    a->at[i] = k;
  }
  return 0;
}

static void axis_free(axis *a) {
  for (int k = 0; a->v && k < a->n; k++)
    free(a->v[k]);
  free(a->v);
  free(a->at);
}

/* "KEY,KEY" or the first two factors (numeric ones first) */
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
  for (int k = 0; k < p->nfactors && n < 2; k++)
    if (s->factors[k].numeric) f[n++] = k;
  for (int k = 0; k < p->nfactors && n < 2; k++)
    if (!s->factors[k].numeric && k != f[0]) f[n++] = k;
}

/* ---------------------------------------------------------------- the heat map */

static double utilisation(const sweep_table *t, int i, int col) {
  int k = col >= 0 ? t->colidx[i * t->ncol + col] : -1;
  const sweep_case *c = &t->cases[i];
  if (!c->present || (c->status != PX_OK && c->status != PX_FAIL)) return NAN;
  if (col < 0) { /* the case's worst criterion */
    double u = 0;
    for (int q = 0; q < c->ncrit; q++)
      if (1 / c->crit[q].margin > u) u = 1 / c->crit[q].margin;
    return u;
  }
  return k < 0 ? NAN : 1 / c->crit[k].margin;
}

/* colour of u on a blue (0) .. yellow (1) .. red (>= 2) ramp; grey for no value */
static void colour(double u, char *buf, size_t n) {
  if (!isfinite(u)) {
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

static void heat_cells(FILE *f, const sweep_table *t, const axis *ax, int col, double *cell) {
  for (int k = 0; k < ax[0].n * ax[1].n; k++)
    cell[k] = NAN;
  for (int i = 0; i < t->ncases; i++) {
    double u = utilisation(t, i, col);
    double *c = &cell[ax[1].at[i] * ax[0].n + ax[0].at[i]];
    if (isfinite(u) && (!isfinite(*c) || u > *c)) *c = u;
  }
  (void)f;
}

#define HM_W 46
#define HM_H 26
#define HM_X0 150
#define HM_Y0 20

static void heat_svg(FILE *f, const sweep_table *t, const axis *ax, int col, const double *cell) {
  (void)col;
  int w = HM_X0 + ax[0].n * HM_W + 20, h = HM_Y0 + ax[1].n * HM_H + 60;
  fprintf(f,
          "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
          "class=\"pxplot\" font-family=\"sans-serif\" font-size=\"11\">\n",
          w, h);
  for (int r = 0; r < ax[1].n; r++) {
    int y = HM_Y0 + (ax[1].n - 1 - r) * HM_H;
    char vr[1024], vc[1024]; /* level texts come from the user's sweep file: escaped */
    report_html_escape(ax[1].v[r], vr, sizeof vr);
    fprintf(f, "<text x=\"%d\" y=\"%d\" text-anchor=\"end\">%s</text>\n", HM_X0 - 4,
            y + HM_H / 2 + 4, vr);
    for (int c = 0; c < ax[0].n; c++) {
      char col_[16];
      double u = cell[r * ax[0].n + c];
      colour(u, col_, sizeof col_);
      fprintf(f,
              "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"%s\"><title>%s=%s %s=%s: "
              "u %.3g</title></rect>\n",
              HM_X0 + c * HM_W, y, HM_W, HM_H, col_, t->plan->keys[ax[0].f],
              report_html_escape(ax[0].v[c], vc, sizeof vc), t->plan->keys[ax[1].f], vr, u);
    }
  }
  /* the tolerance contour u = 1: the edges between a passing and a failing cell */
  for (int r = 0; r < ax[1].n; r++)
    for (int c = 0; c < ax[0].n; c++) {
      double u = cell[r * ax[0].n + c];
      int x = HM_X0 + c * HM_W, y = HM_Y0 + (ax[1].n - 1 - r) * HM_H;
      if (c + 1 < ax[0].n && isfinite(u) && isfinite(cell[r * ax[0].n + c + 1]) &&
          (u > 1) != (cell[r * ax[0].n + c + 1] > 1))
        fprintf(f,
                "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"black\" "
                "stroke-width=\"3\"/>\n",
                x + HM_W, y, x + HM_W, y + HM_H);
      if (r + 1 < ax[1].n && isfinite(u) && isfinite(cell[(r + 1) * ax[0].n + c]) &&
          (u > 1) != (cell[(r + 1) * ax[0].n + c] > 1))
        fprintf(f,
                "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"black\" "
                "stroke-width=\"3\"/>\n",
                x, y, x + HM_W, y);
    }
  for (int c = 0; c < ax[0].n; c++) {
    char vc[1024];
    fprintf(f, "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">%s</text>\n",
            HM_X0 + c * HM_W + HM_W / 2, HM_Y0 + ax[1].n * HM_H + 14,
            report_html_escape(ax[0].v[c], vc, sizeof vc));
  }
  fprintf(f, "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">%s</text>\n",
          HM_X0 + ax[0].n * HM_W / 2, HM_Y0 + ax[1].n * HM_H + 34, t->plan->keys[ax[0].f]);
  fprintf(f, "<text x=\"4\" y=\"12\">%s (rows)</text>\n</svg>\n", t->plan->keys[ax[1].f]);
}

/* ---------------------------------------------------------------- curves */

static int curves(report_html *h, const sweep_table *t, const axis *a, int which) {
  double *x = calloc((size_t)a->n + 1, sizeof *x), *y = calloc((size_t)a->n + 1, sizeof *y);
  double *one = calloc((size_t)a->n + 1, sizeof *one);
  int rc = -1;
  if (!x || !y || !one) goto cleanup;
  int numeric = t->spec->factors[a->f].numeric;
  for (int k = 0; k < a->n; k++)
    x[k] = numeric ? strtod(a->v[k], NULL) : k, y[k] = NAN, one[k] = 1;
  for (int i = 0; i < t->ncases; i++) {
    double u = utilisation(t, i, -1);
    if (isfinite(u) && (!isfinite(y[a->at[i]]) || u > y[a->at[i]])) y[a->at[i]] = u;
  }
  char xl[300], id[32];
  snprintf(xl, sizeof xl, "%s%s", t->plan->keys[a->f], numeric ? "" : " (level index)");
  snprintf(id, sizeof id, "px-sweep-curve%d", which);
  report_plot pl = {.title = NULL,
                    .xlabel = xl,
                    .ylabel = "worst utilisation 1/margin (1)",
                    .nseries = 2,
                    .id = id};
  pl.series[0] = (report_series){x, y, (size_t)a->n, 0, "worst over the other factors", 0, 0};
  pl.series[1] = (report_series){x, one, (size_t)a->n, 0xd55e00, "tolerance (u = 1)", 1, 0};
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
  free(x);
  free(y);
  free(one);
  return rc;
}

/* ---------------------------------------------------------------- the envelope section */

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
  report_html_heading(h, 2, "The envelope: utilisation u = 1/margin of each gated criterion");
  report_html_paragraph(h, "Each cell: the worst case over the other factors; u <= 1 passes "
                           "(blue to yellow), u > 1 fails (orange to red), grey: no result. The "
                           "thick line is the tolerance contour u = 1.");
  for (int c = 0; c < t->ncol; c++) {
    char cap[512];
    heat_cells(h->f, t, ax, c, cell);
    snprintf(cap, sizeof cap, "%s.%s (tolerance %.4g %s)", t->col[c].channel, t->col[c].name,
             t->col[c].tolerance, t->col[c].unit);
    fputs("<figure>", h->f);
    heat_svg(h->f, t, ax, c, cell);
    report_html_paragraph(h, cap);
    fputs("</figure>\n", h->f);
  }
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
