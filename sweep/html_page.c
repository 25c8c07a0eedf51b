/* sweep.html's page: the summary, the worst case and its link, the heat maps of each gated
 * criterion (html.c), the curves along each axis, the sensitivity of each criterion (the
 * Morris mu*-sigma chart, or the SRC / R^2 table of a grid or lhs design), the case table with
 * each run report linked. */
#include "exec_internal.h"
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int sweep_html_envelope(report_html *h, const sweep_table *t, const char *axes, px_err *err);

/* ---------------------------------------------------------------- Morris */

#define MC_X0 70
#define MC_Y0 20
#define MC_W 330
#define MC_H 250

/* a chart coordinate from a value on an axis drawn over [lo, hi] */
static double mc_map(double v, double lo, double hi, double len) {
  return (v - lo) / (hi - lo) * len;
}

/* the axes' tick numbers (report_axis_ticks) along x (axis 0) or y (axis 1) */
static void mc_ticks(FILE *o, int axis, double lo, double hi) {
  report_tick tk[REPORT_AXIS_MAX_TICKS];
  int n = report_axis_ticks(lo, hi, 0, tk, REPORT_AXIS_MAX_TICKS);
  for (int k = 0; k < n; k++) {
    double d = mc_map(tk[k].v, lo, hi, axis ? MC_H : MC_W);
    if (axis)
      fprintf(o,
              "<line data-role=\"legend\" x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" "
              "stroke=\"#444\"/><text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">%s</text>\n",
              MC_X0 - 4, MC_Y0 + MC_H - d, MC_X0, MC_Y0 + MC_H - d, MC_X0 - 6, MC_Y0 + MC_H - d + 4,
              tk[k].text);
    else
      fprintf(o,
              "<line data-role=\"legend\" x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" "
              "stroke=\"#444\"/><text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">%s</text>\n",
              MC_X0 + d, MC_Y0 + MC_H, MC_X0 + d, MC_Y0 + MC_H + 4, MC_X0 + d, MC_Y0 + MC_H + 16,
              tk[k].text);
  }
}

/* mu* (x) against sigma (y) of each factor for criterion col, as an SVG scatter: both axes
 * over [0, the largest mu* or sigma] (report_axis_range: all zero draws [-1, 1], not
 * 0 .. 1e-300), tick numbers on both, the line sigma = mu*, each point named; a name that
 * would overprint one placed before it moves down a line */
static void morris_chart(report_html *h, const sweep_table *t, int col, double *y) {
  const sweep_plan *p = t->plan;
  sweep_morris_effect ef[SWEEP_MAX_FACTORS];
  px_err e = {0};
  sweep_table_column(t, col, y);
  if (sweep_morris(p, y, ef, &e)) {
    report_html_paragraph(h, e.msg);
    return;
  }
  double lo = 0, hi = 0;
  for (int f = 0; f < p->nfactors; f++) {
    if (isfinite(ef[f].mu_star)) hi = fmax(hi, ef[f].mu_star);
    if (isfinite(ef[f].sigma)) hi = fmax(hi, ef[f].sigma);
  }
  report_axis_range(&lo, &hi, 0, 0.08);
  FILE *o = h->f;
  fprintf(o,
          "<figure><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"430\" height=\"320\" "
          "viewBox=\"0 0 430 320\" class=\"pxplot\" role=\"img\" aria-label=\"Morris mu*-sigma "
          "of %s.%s\" data-frame=\"%d %d %d %d\" font-family=\"sans-serif\" "
          "font-size=\"11\">\n"
          "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"none\" stroke=\"#444\"/>\n",
          t->col[col].channel, t->col[col].name, MC_X0, MC_Y0, MC_X0 + MC_W, MC_Y0 + MC_H, MC_X0,
          MC_Y0, MC_W, MC_H);
  /* sigma = mu*, clipped to the frame */
  double a = fmax(lo, 0), b = hi;
  fprintf(o,
          "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#999\" "
          "stroke-dasharray=\"4\"/>\n",
          MC_X0 + mc_map(a, lo, hi, MC_W), MC_Y0 + MC_H - mc_map(a, lo, hi, MC_H),
          MC_X0 + mc_map(b, lo, hi, MC_W), MC_Y0 + MC_H - mc_map(b, lo, hi, MC_H));
  mc_ticks(o, 0, lo, hi);
  mc_ticks(o, 1, lo, hi);
  double placed[SWEEP_MAX_FACTORS][3];
  int np = 0;
  for (int f = 0; f < p->nfactors; f++) {
    if (!isfinite(ef[f].mu_star) || !isfinite(ef[f].sigma)) continue;
    double x = MC_X0 + mc_map(ef[f].mu_star, lo, hi, MC_W);
    double yy = MC_Y0 + MC_H - mc_map(ef[f].sigma, lo, hi, MC_H), ty = yy - 5;
    double len = 6.2 * (double)strlen(p->keys[f]),
           tx = x + len + 8 > MC_X0 + MC_W ? x - 6 - len : x + 6;
    tx = fmax(MC_X0 + 3, tx);    /* inside the frame, clear of the y numbers */
    for (int k = 0; k < np; k++) /* under a name placed before it, when the two would meet */
      if (fabs(placed[k][1] - ty) < 13 && tx < placed[k][0] + placed[k][2] + 4 &&
          tx + len + 4 > placed[k][0])
        ty = placed[k][1] + 14, k = -1;
    placed[np][0] = tx, placed[np][1] = ty, placed[np][2] = len, np++;
    fprintf(o,
            "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"#0072b2\"/>"
            "<text x=\"%.1f\" y=\"%.1f\">%s</text>\n",
            x, yy, tx, ty, p->keys[f]);
  }
  fprintf(o,
          "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">mu* (%s per factor range)</text>"
          "<text x=\"14\" y=\"%d\" transform=\"rotate(-90 14 %d)\" text-anchor=\"middle\">sigma "
          "(same unit)</text></svg>\n",
          MC_X0 + MC_W / 2, MC_Y0 + MC_H + 36, t->col[col].unit, MC_Y0 + MC_H / 2,
          MC_Y0 + MC_H / 2);
  fprintf(o,
          "<figcaption>Morris mu*-sigma of %s.%s (dashed: sigma = mu*)</figcaption>"
          "</figure>\n",
          t->col[col].channel, t->col[col].name);
}

/* ---------------------------------------------------------------- SRC */

/* grid and lhs: per criterion the SRC of each factor and R^2 (sweep_src), as sweep.json has
 * them; a criterion whose SRC cannot be computed says why */
static int src_table(report_html *h, const sweep_table *t, double *y) {
  const sweep_plan *p = t->plan;
  int nc = p->nfactors + 2;
  char(*cells)[160] = calloc((size_t)(t->ncol + 1) * (size_t)nc, sizeof *cells);
  const char **ptr = calloc((size_t)(t->ncol + 1) * (size_t)nc, sizeof *ptr);
  const char **head = calloc((size_t)nc, sizeof *head);
  char(*hk)[160] = calloc((size_t)nc, sizeof *hk);
  if (!cells || !ptr || !head || !hk) {
    free(cells), free(ptr), free(head), free(hk);
    return -1;
  }
  head[0] = "criterion", head[1] = "R^2";
  for (int f = 0; f < p->nfactors; f++) {
    snprintf(hk[f], sizeof hk[f], "SRC %s", p->keys[f]);
    head[2 + f] = hk[f];
  }
  for (int c = 0; c < t->ncol; c++) {
    char(*row)[160] = &cells[(size_t)c * (size_t)nc];
    double src[SWEEP_MAX_FACTORS], r2 = NAN;
    px_err e = {0};
    sweep_table_column(t, c, y);
    int rc = sweep_src(p, y, src, &r2, &e);
    snprintf(row[0], 160, "%s.%s", t->col[c].channel, t->col[c].name);
    if (rc)
      snprintf(row[1], 160, "not computed: %.140s", e.msg);
    else
      snprintf(row[1], 160, "%.3f", r2);
    for (int f = 0; f < p->nfactors; f++)
      if (rc || !isfinite(src[f]))
        snprintf(row[2 + f], 160, "-");
      else
        snprintf(row[2 + f], 160, "%+.3f", src[f]);
    for (int k = 0; k < nc; k++)
      ptr[(size_t)c * (size_t)nc + (size_t)k] = row[k];
  }
  report_html_heading(h, 2, "Sensitivity: standardized regression coefficients");
  report_html_table(h,
                    "SRC of each factor on each criterion's measured value (least squares over "
                    "the cases, SRC = b s_x / s_y); meaningful as a ranking where R^2 is high "
                    "(say > 0.7); a word factor has none (-)",
                    (size_t)nc, head, ptr, (size_t)t->ncol);
  free(cells), free(ptr), free(head), free(hk);
  return 0;
}

/* ---------------------------------------------------------------- the cases */

/* every case with its status and message, its run report linked where it was kept */
static void case_table(report_html *h, const sweep_table *t) {
  FILE *o = h->f;
  fputs("<div class=\"table\"><table>\n<caption>Every case</caption>\n<thead><tr><th "
        "scope=\"col\">case</th><th scope=\"col\">swept values</th><th scope=\"col\">status</th>"
        "<th scope=\"col\">message</th><th scope=\"col\">run report</th></tr></thead>\n<tbody>\n",
        o);
  for (int i = 0; i < t->ncases; i++) {
    const sweep_case *c = &t->cases[i];
    char raw[1024], name[4096], msg[4096];
    sweep_case_name(t->plan, i, raw, sizeof raw);
    report_html_escape(raw, name, sizeof name);
    report_html_escape(c->message, msg, sizeof msg);
    const char *st = c->present ? sweep_status_name(c->status) : "missing";
    int linked = c->has_run || (i == t->worst && t->worst_report);
    fprintf(o, "<tr><td class=\"num\">%d</td><td>%s</td><td%s>%s</td><td>%s</td><td>", i, name,
            !strcmp(st, "pass")   ? " class=\"pass\""
            : !strcmp(st, "fail") ? " class=\"fail\""
                                  : "",
            st, msg);
    if (linked) fprintf(o, "<a href=\"runs/%d/report.html\">runs/%d/report.html</a>", i, i);
    fputs("</td></tr>\n", o);
  }
  fputs("</tbody>\n</table></div>\n", o);
}

int sweep_write_html(const sweep_table *t, const char *path, const char *axes, px_err *err) {
  px_out o;
  int rc = px_out_open(&o, path, err);
  if (rc) return rc;
  double *y = malloc(((size_t)t->ncases + 1) * sizeof *y);
  report_html h;
  report_html_begin(&h, o.f, "pitchx sweep: the validation envelope");
  char line[2048];
  int missing = t->ncases - t->npass - t->nfail - t->nerror;
  snprintf(line, sizeof line,
           "%s over %s (%s design): %d cases, %d pass, %d fail, %d error, %d "
           "missing",
           t->spec->name, t->spec->base, sweep_design_names[t->spec->design], t->ncases, t->npass,
           t->nfail, t->nerror, missing);
  report_html_verdict(&h, t->nfail + t->nerror + missing == 0, line);
  if (t->worst >= 0) {
    char raw[1024], name[4096]; /* the case's values come from the user's sweep file */
    sweep_case_name(t->plan, t->worst, raw, sizeof raw);
    report_html_escape(raw, name, sizeof name);
    if (t->worst_report)
      fprintf(o.f,
              "<p>The worst case (smallest margin): case %d, %s: "
              "<a href=\"runs/%d/report.html\">its full run report</a>.</p>\n",
              t->worst, name, t->worst);
    else
      fprintf(o.f,
              "<p>The worst case (smallest margin): case %d, %s: its full run report could "
              "not be written (the sweep ends with exit status 3).</p>\n",
              t->worst, name);
  }
  if (!y || sweep_html_envelope(&h, t, axes, err)) rc = PX_ERUN;
  if (rc == PX_OK && t->plan->design == SWEEP_MORRIS) {
    report_html_heading(&h, 2, "Sensitivity: Morris mu* and sigma");
    for (int c = 0; c < t->ncol; c++)
      morris_chart(&h, t, c, y);
  } else if (rc == PX_OK && src_table(&h, t, y)) {
    rc = px_errorf(err, PX_ERUN, "sweep: no memory");
  }
  if (rc == PX_OK) case_table(&h, t);
  int hr = report_html_end(&h, err);
  free(y);
  return px_out_finish(&o, rc ? rc : hr, err);
}
