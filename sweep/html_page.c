/* sweep.html's page: the summary, the worst case and its link, the heat maps of each gated
 * criterion (html.c), the curves along each axis, the Morris mu*-sigma chart, the case table. */
#include "exec_internal.h"
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int sweep_html_envelope(report_html *h, const sweep_table *t, const char *axes, px_err *err);

/* mu* (x) against sigma (y) of each factor for criterion col, as an SVG scatter */
static void morris_chart(report_html *h, const sweep_table *t, int col, double *y) {
  const sweep_plan *p = t->plan;
  sweep_morris_effect ef[SWEEP_MAX_FACTORS];
  px_err e = {0};
  sweep_table_column(t, col, y);
  if (sweep_morris(p, y, ef, &e)) {
    report_html_paragraph(h, e.msg);
    return;
  }
  double mx = 1e-300;
  for (int f = 0; f < p->nfactors; f++) {
    if (isfinite(ef[f].mu_star) && ef[f].mu_star > mx) mx = ef[f].mu_star;
    if (isfinite(ef[f].sigma) && ef[f].sigma > mx) mx = ef[f].sigma;
  }
  FILE *o = h->f;
  fprintf(
      o,
      "<figure><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"420\" height=\"340\" "
      "class=\"pxplot\" font-family=\"sans-serif\" font-size=\"11\">\n"
      "<rect x=\"60\" y=\"20\" width=\"320\" height=\"260\" fill=\"none\" stroke=\"#444\"/>\n"
      "<line x1=\"60\" y1=\"280\" x2=\"380\" y2=\"20\" stroke=\"#999\" stroke-dasharray=\"4\"/>\n");
  for (int f = 0; f < p->nfactors; f++) {
    if (!isfinite(ef[f].mu_star) || !isfinite(ef[f].sigma)) continue;
    double x = 60 + 320 * ef[f].mu_star / mx, yy = 280 - 260 * ef[f].sigma / mx;
    fprintf(o,
            "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"#0072b2\"/>"
            "<text x=\"%.1f\" y=\"%.1f\">%s</text>\n",
            x, yy, x + 6, yy - 4, p->keys[f]);
  }
  fprintf(o,
          "<text x=\"220\" y=\"305\" text-anchor=\"middle\">mu* (%s per factor range, 0 .. %.3g)"
          "</text><text x=\"14\" y=\"150\" transform=\"rotate(-90 14 150)\" "
          "text-anchor=\"middle\">sigma (same unit)</text></svg>\n",
          t->col[col].unit, mx);
  fprintf(o,
          "<figcaption>Morris mu*-sigma of %s.%s (dashed: sigma = mu*)</figcaption>"
          "</figure>\n",
          t->col[col].channel, t->col[col].name);
}

static int case_table(report_html *h, const sweep_table *t) {
  const char *head[] = {"case", "swept values", "status", "message", "run report"};
  char(*cells)[1024] = calloc((size_t)t->ncases * 5 + 1, sizeof *cells);
  const char **ptr = calloc((size_t)t->ncases * 5 + 1, sizeof *ptr);
  if (!cells || !ptr) {
    free(cells);
    free(ptr);
    return -1;
  }
  for (int i = 0; i < t->ncases; i++) {
    const sweep_case *c = &t->cases[i];
    snprintf(cells[5 * i], 1024, "%d", i);
    sweep_case_name(t->plan, i, cells[5 * i + 1], 1024);
    snprintf(cells[5 * i + 2], 1024, "%s", c->present ? sweep_status_name(c->status) : "missing");
    snprintf(cells[5 * i + 3], 1024, "%s", c->message);
    int linked = c->has_run || (i == t->worst && t->worst_report);
    snprintf(cells[5 * i + 4], 1024, "%s", "");
    if (linked) snprintf(cells[5 * i + 4], 1024, "runs/%d/report.html", i);
    for (int k = 0; k < 5; k++)
      ptr[5 * i + k] = cells[5 * i + k];
  }
  report_html_table(h, "Every case", 5, head, ptr, (size_t)t->ncases);
  free(cells);
  free(ptr);
  return 0;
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
  for (int c = 0; rc == PX_OK && t->plan->design == SWEEP_MORRIS && c < t->ncol; c++)
    morris_chart(&h, t, c, y);
  if (rc == PX_OK && case_table(&h, t)) rc = px_errorf(err, PX_ERUN, "sweep: no memory");
  int hr = report_html_end(&h, err);
  free(y);
  return px_out_finish(&o, rc ? rc : hr, err);
}
