/* One self-contained HTML5 page: inline CSS, inline SVG figures, no script, and a Content
 * Security Policy that forbids every external fetch, so the page renders the same offline. */
#include "report.h"
#include "report_internal.h"

#include <errno.h>
#include <string.h>

/* ---------------------------------------------------------------- escaping */

/* & < > " ' as entities; control characters other than tab and newline, and invalid UTF-8,
 * become U+FFFD (HTML forbids the former, and the latter would make the page undecodable).
 * One character (or UTF-8 sequence) at p: its escaped text into out (at most 8 bytes, not
 * terminated); returns its length and sets *used to the bytes of p it stands for. */
static size_t esc_one(const unsigned char *p, char out[8], size_t *used) {
  static const char bad[] = "\xEF\xBF\xBD";
  const char *ent = NULL;
  unsigned c = *p, cp;
  *used = 1;
  switch (c) {
  case '&':
    ent = "&amp;";
    break;
  case '<':
    ent = "&lt;";
    break;
  case '>':
    ent = "&gt;";
    break;
  case '"':
    ent = "&quot;";
    break;
  case '\'':
    ent = "&#39;";
    break;
  default:
    break;
  }
  if (!ent && c < 0x20 && c != '\t' && c != '\n') ent = bad;
  if (!ent && c >= 0x80) {
    int n = report_utf8_len(p, &cp);
    if (n == 0) {
      ent = bad;
    } else {
      memcpy(out, p, (size_t)n);
      *used = (size_t)n;
      return (size_t)n;
    }
  }
  if (ent) {
    size_t n = strlen(ent);
    memcpy(out, ent, n);
    return n;
  }
  out[0] = (char)c;
  return 1;
}

static void esc(FILE *f, const char *s) {
  const unsigned char *p = (const unsigned char *)(s ? s : "");
  while (*p) {
    char one[8];
    size_t used, n = esc_one(p, one, &used);
    fwrite(one, 1, n, f);
    p += used;
  }
}

const char *report_html_escape(const char *s, char *buf, size_t n) {
  const unsigned char *p = (const unsigned char *)(s ? s : "");
  size_t k = 0;
  while (*p) {
    char one[8];
    size_t used, m = esc_one(p, one, &used);
    if (k + m + 1 > n) break; /* cut between characters, never inside an entity */
    memcpy(buf + k, one, m);
    k += m;
    p += used;
  }
  if (n) buf[k] = '\0';
  return buf;
}

/* ---------------------------------------------------------------- page */

static const char css[] =
    "body{margin:0;background:#f6f7f9;color:#1f2328;"
    "font:15px/1.5 system-ui,-apple-system,'Segoe UI',Roboto,'DejaVu Sans',Arial,sans-serif}\n"
    "main{max-width:980px;margin:0 auto;padding:24px 28px 48px;background:#fff;"
    "box-shadow:0 0 0 1px #e3e6ea}\n"
    "h1{font-size:26px;margin:8px 0 4px}h2{font-size:20px;margin:32px 0 8px;"
    "padding-bottom:4px;border-bottom:1px solid #e3e6ea}h3{font-size:17px;margin:20px 0 6px}"
    "h4{font-size:15px;margin:16px 0 4px}\n"
    "p{margin:6px 0 10px}\n"
    "table{border-collapse:collapse;margin:8px 0 16px;font-size:14px}\n"
    "div.table{max-width:100%;overflow-x:auto}\n"
    "table.wide{font-size:12px}table.wide th,table.wide td{padding:2px 5px}"
    "table.wide td.num{font-size:12px}\n"
    "caption{caption-side:top;text-align:left;font-weight:600;padding:0 0 4px}\n"
    "th,td{border:1px solid #d6dae0;padding:3px 10px;vertical-align:top}\n"
    "th{background:#f0f2f5;text-align:left;font-weight:600}\n"
    "td.num{text-align:right;font-variant-numeric:tabular-nums;"
    "font-family:ui-monospace,'DejaVu Sans Mono',Menlo,Consolas,monospace;font-size:13px}\n"
    "table.kv th{white-space:nowrap}\n"
    "td.pass{color:#116329;background:#dafbe1;font-weight:600}\n"
    "td.fail{color:#a40e26;background:#ffebe9;font-weight:600}\n"
    ".verdict{display:inline-block;padding:6px 14px;border-radius:6px;margin:8px 0;"
    "font-weight:600}\n"
    ".verdict.pass{background:#dafbe1;color:#116329;border:1px solid #8dd9a0}\n"
    ".verdict.fail{background:#ffebe9;color:#a40e26;border:1px solid #f3a6ae}\n"
    "p.outcome{padding:4px 10px;border-left:5px solid;border-radius:3px}\n"
    "p.outcome.pass{border-color:#1a7f37;background:#f0fbf3}"
    "p.outcome.fail{border-color:#cf222e;background:#fff3f2}\n"
    "p.outcome b{margin-right:6px}p.outcome.pass b{color:#116329}"
    "p.outcome.fail b{color:#a40e26}\n"
    "ul.fail{margin:4px 0 12px;padding-left:24px}ul.fail li{margin:2px 0}\n"
    "figure{margin:12px 0 20px}\n"
    "figure svg{display:block;max-width:100%;height:auto;border:1px solid #e3e6ea}\n"
    "figcaption{font-size:13px;color:#57606a;margin-top:4px}\n"
    "pre{background:#f6f8fa;border:1px solid #e3e6ea;padding:8px 12px;overflow-x:auto;"
    "font-size:13px}\n";

void report_html_begin(report_html *h, FILE *f, const char *title) {
  memset(h, 0, sizeof *h);
  h->f = f;
  if (!f) return;
  fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
        "style-src 'unsafe-inline'; img-src data:\">\n"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>",
        f);
  esc(f, title);
  fprintf(f, "</title>\n<style>\n%s</style>\n</head>\n<body>\n<main>\n", css);
}

void report_html_heading(report_html *h, int level, const char *text) {
  if (!h->f) return;
  if (level < 1) level = 1;
  if (level > 4) level = 4;
  fprintf(h->f, "<h%d>", level);
  esc(h->f, text);
  fprintf(h->f, "</h%d>\n", level);
}

void report_html_paragraph(report_html *h, const char *text) {
  if (!h->f) return;
  fputs("<p>", h->f);
  esc(h->f, text);
  fputs("</p>\n", h->f);
}

void report_html_verdict(report_html *h, int passed, const char *text) {
  if (!h->f) return;
  fprintf(h->f, "<div class=\"verdict %s\">%s", passed ? "pass" : "fail", passed ? "PASS" : "FAIL");
  if (text && *text) {
    fputs(" &mdash; ", h->f);
    esc(h->f, text);
  }
  fputs("</div>\n", h->f);
}

void report_html_outcome(report_html *h, int passed, const char *text) {
  if (!h->f) return;
  fprintf(h->f, "<p class=\"outcome %s\"><b>%s</b>", passed ? "pass" : "fail",
          passed ? "PASS" : "FAIL");
  esc(h->f, text);
  fputs("</p>\n", h->f);
}

void report_html_list(report_html *h, const char *const *items, size_t n) {
  if (!h->f || !n) return;
  fputs("<ul class=\"fail\">\n", h->f);
  for (size_t i = 0; i < n; i++) {
    fputs("<li>", h->f);
    esc(h->f, items[i]);
    fputs("</li>\n", h->f);
  }
  fputs("</ul>\n", h->f);
}

static void cell(FILE *f, const char *s) {
  const char *cls = report_word_is(s, "pass")   ? " class=\"pass\""
                    : report_word_is(s, "fail") ? " class=\"fail\""
                    : report_is_number(s)       ? " class=\"num\""
                                                : "";
  fprintf(f, "<td%s>", cls);
  esc(f, s);
  fputs("</td>", f);
}

static void caption(FILE *f, const char *text) {
  if (!text || !*text) return;
  fputs("<caption>", f);
  esc(f, text);
  fputs("</caption>\n", f);
}

void report_html_kv_table(report_html *h, const char *cap, const report_kv *kv, size_t n) {
  if (!h->f) return;
  h->tables++;
  fputs("<table class=\"kv\">\n", h->f);
  caption(h->f, cap);
  for (size_t i = 0; i < n; i++) {
    fputs("<tr><th scope=\"row\">", h->f);
    esc(h->f, kv[i].key);
    fputs("</th>", h->f);
    cell(h->f, kv[i].value);
    fputs("</tr>\n", h->f);
  }
  fputs("</table>\n", h->f);
}

void report_html_table(report_html *h, const char *cap, size_t ncols, const char *const *header,
                       const char *const *cells, size_t nrows) {
  if (!h->f) return;
  h->tables++;
  /* a wide table gets a smaller type, and scrolls inside its box rather than pushing the page
   * or hiding its last columns */
  fputs(ncols > 8 ? "<div class=\"table\"><table class=\"wide\">\n"
                  : "<div class=\"table\"><table>\n",
        h->f);
  caption(h->f, cap);
  if (header) {
    fputs("<thead><tr>", h->f);
    for (size_t c = 0; c < ncols; c++) {
      fputs("<th scope=\"col\">", h->f);
      esc(h->f, header[c]);
      fputs("</th>", h->f);
    }
    fputs("</tr></thead>\n", h->f);
  }
  fputs("<tbody>\n", h->f);
  for (size_t r = 0; r < nrows; r++) {
    fputs("<tr>", h->f);
    for (size_t c = 0; c < ncols; c++)
      cell(h->f, cells ? cells[r * ncols + c] : NULL);
    fputs("</tr>\n", h->f);
  }
  fputs("</tbody>\n</table></div>\n", h->f);
}

void report_html_figure(report_html *h, const char *svg, const char *cap) {
  if (!h->f) return;
  h->figures++;
  fputs("<figure>\n", h->f);
  if (svg) fputs(svg, h->f);
  fprintf(h->f, "\n<figcaption>Figure %d.", h->figures);
  if (cap && *cap) {
    fputc(' ', h->f);
    esc(h->f, cap);
  }
  fputs("</figcaption>\n</figure>\n", h->f);
}

void report_html_preformatted(report_html *h, const char *text) {
  if (!h->f) return;
  fputs("<pre>", h->f);
  esc(h->f, text);
  fputs("</pre>\n", h->f);
}

int report_html_end(report_html *h, px_err *err) {
  if (!h || !h->f) return px_errorf(err, PX_EINPUT, "report_html_end: page not begun");
  fputs("</main>\n</body>\n</html>\n", h->f);
  if (fflush(h->f) != 0 || ferror(h->f))
    return px_errorf(err, PX_ERUN, "html: write failed: %s", px_write_strerror(errno));
  return PX_OK;
}
