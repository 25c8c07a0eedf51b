/* HTML page and Markdown tables: escaped text reads back as written through an independent
 * parser (python3 html.parser), nothing is fetched from outside the page, numbers are
 * right-aligned and pass/fail coloured; Markdown cells cannot break the table. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "report.h"

static const char nasty[] = "<script>alert('x')</script> & \"q\" \x01 \xff \xce\xb8''";

static int write_page(const char *path) {
  FILE *f = fopen(path, "w");
  if (!f) return -1;
  report_html h;
  report_html_begin(&h, f, "title <&>");
  report_html_heading(&h, 1, "Heading & <one>");
  report_html_verdict(&h, 0, "1 of 2 criteria failed");
  report_html_paragraph(&h, nasty);
  report_kv kv[] = {{"speed_m_s", "5.5555555555555554"}, {"k<ey>", "v&lue"}};
  report_html_kv_table(&h, "Run & config", kv, 2);
  const char *hd[] = {"criterion", "measured", "unit", "result"};
  const char *cells[] = {"peak", "0.0031", "1",    "pass",   "rms", "-1e-5",
                         "rad",  "FAIL",   "tube", "12 rad", NULL,  "n/a"};
  report_html_table(&h, "Criteria", 4, hd, cells, 3);
  report_html_figure(&h,
                     "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" "
                     "height=\"10\"><polyline points=\"0,0 5,5\"/></svg>",
                     "a <figure>");
  report_html_preformatted(&h, "line 1\n  line <2>");
  px_err e = {0, ""};
  int rc = report_html_end(&h, &e);
  fclose(f);
  return rc;
}

static const char checker[] =
    "import sys\n"
    "from html.parser import HTMLParser\n"
    "class P(HTMLParser):\n"
    "    def __init__(s):\n"
    "        super().__init__(convert_charrefs=True)\n"
    "        s.stack, s.text, s.tds, s.attrs = [], {}, [], []\n"
    "    def handle_starttag(s, tag, attrs):\n"
    "        s.stack.append(tag); s.attrs.append((tag, dict(attrs)))\n"
    "        if tag == 'td': s.tds.append([dict(attrs).get('class'), ''])\n"
    "    def handle_endtag(s, tag):\n"
    "        while s.stack and s.stack.pop() != tag: pass\n"
    "    def handle_data(s, d):\n"
    "        if s.stack:\n"
    "            s.text.setdefault(s.stack[-1], []).append(d)\n"
    "            if s.stack[-1] == 'td': s.tds[-1][1] += d\n"
    "raw = open(sys.argv[1], 'rb').read().decode('utf-8', 'strict')\n"
    "p = P(); p.feed(raw); p.close()\n"
    "R = '\\ufffd'\n"
    "t = lambda tag: ''.join(p.text.get(tag, []))\n"
    "assert t('title') == 'title <&>', t('title')\n"
    "assert t('h1') == 'Heading & <one>'\n"
    "assert t('p') == '<script>alert(\\'x\\')</script> & \"q\" ' + R + ' ' + R + ' \\u03b8\\'\\'', "
    "t('p')\n"
    "assert 'script' not in [a[0] for a in p.attrs]\n"
    "assert t('pre') == 'line 1\\n  line <2>'\n"
    "assert t('figcaption') == 'Figure 1. a <figure>'\n"
    "assert [a[0] for a in p.attrs].count('polyline') == 1\n"
    "assert p.tds == [['num', '5.5555555555555554'], [None, 'v&lue'],\n"
    "    [None, 'peak'], ['num', '0.0031'], ['num', '1'], ['pass', 'pass'],\n"
    "    [None, 'rms'], ['num', '-1e-5'], [None, 'rad'], ['fail', 'FAIL'],\n"
    "    [None, 'tube'], [None, '12 rad'], [None, ''], [None, 'n/a']], p.tds\n"
    "# self-contained: nothing that would fetch\n"
    "for tag, a in p.attrs:\n"
    "    assert not ({'src', 'href', 'srcset', 'data'} & set(a)), (tag, a)\n"
    "    assert tag not in ('link', 'script', 'iframe', 'img', 'object'), tag\n"
    "css = t('style')\n"
    "assert '@import' not in css and 'url(' not in css and '@font-face' not in css\n"
    "csp = [a for tag, a in p.attrs if tag == 'meta' and a.get('http-equiv') == "
    "'Content-Security-Policy']\n"
    "assert csp and \"default-src 'none'\" in csp[0]['content']\n"
    "print('html checker: ok')\n";

static void test_html_page(void **state) {
  (void)state;
  char dir[4096], doc[4200], cmd[9000];
  assert_int_equal(th_tmpdir(dir), 0);
  snprintf(doc, sizeof doc, "%s/page.html", dir);
  assert_int_equal(write_page(doc), PX_OK);
  char *page = th_slurp(doc, NULL);
  assert_non_null(page);
  assert_null(strstr(page, "<script"));
  assert_true(strncmp(page, "<!DOCTYPE html>\n", 16) == 0);
  free(page);
  if (!th_have_python("html.parser")) {
    th_rmtree(dir);
    skip();
  }
  snprintf(cmd, sizeof cmd, "'%s'", doc);
  int rc = th_python(dir, checker, cmd, "html checker");
  th_rmtree(dir);
  assert_int_equal(rc, 0);
}

static void test_html_errors(void **state) {
  (void)state;
  px_err e = {0, ""};
  FILE *f = fopen("/dev/full", "w");
  if (!f) skip();
  report_html h;
  report_html_begin(&h, f, "t");
  report_html_paragraph(&h, "p");
  assert_int_equal(report_html_end(&h, &e), PX_ERUN);
  fclose(f);
}

/* the string form: every special character as its entity (written out here), invalid UTF-8
   and control bytes as U+FFFD, and a cut only between characters */
static void test_html_escape(void **state) {
  (void)state;
  char buf[64];
  assert_string_equal(report_html_escape("a<b>&\"c'", buf, sizeof buf),
                      "a&lt;b&gt;&amp;&quot;c&#39;");
  assert_string_equal(report_html_escape("x\x01y\xff\xc3\xa9", buf, sizeof buf),
                      "x\xef\xbf\xbdy\xef\xbf\xbd\xc3\xa9");
  assert_string_equal(report_html_escape("ab<c", buf, 6), "ab"); /* "&lt;" does not fit */
  assert_string_equal(report_html_escape("ab<c", buf, 7), "ab&lt;");
  assert_string_equal(report_html_escape(NULL, buf, sizeof buf), "");
}

/* splits a GFM row on the pipes that are not escaped */
static int md_cells(const char *line, char cells[][64], int max) {
  int n = -1, k = 0;
  for (const char *p = line; *p && *p != '\n'; p++) {
    if (*p == '\\' && p[1]) {
      if (n >= 0 && k < 62) cells[n][k++] = p[1];
      p++;
    } else if (*p == '|') {
      if (n >= 0) cells[n][k] = '\0';
      if (++n >= max) return -1;
      k = 0;
    } else if (n >= 0 && k < 62) {
      cells[n][k++] = *p;
    }
  }
  return n; /* the trailing pipe opens no cell */
}

static void test_markdown(void **state) {
  (void)state;
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  const char *hd[] = {"criterion", "measured", "note"};
  const char *cells[] = {"a|b", "0.5", "two\nlines", "c\\d", "1e-3", NULL};
  px_err e = {0, ""};
  assert_int_equal(report_md_table(f, 3, hd, cells, 2, &e), PX_OK);
  fclose(f);
  char lines[4][512];
  int nl = 0;
  for (char *p = buf, *q; nl < 4 && (q = strchr(p, '\n')); p = q + 1, nl++) {
    snprintf(lines[nl], sizeof lines[nl], "%.*s", (int)(q - p), p);
  }
  assert_int_equal(nl, 4); /* header, delimiter, 2 rows: the newline in a cell did not split */
  char c[8][64];
  assert_int_equal(md_cells(lines[0], c, 8), 3);
  assert_int_equal(md_cells(lines[1], c, 8), 3);
  assert_string_equal(c[0], " --- ");
  assert_string_equal(c[1], " ---: "); /* numeric column right-aligned */
  assert_string_equal(c[2], " --- ");
  assert_int_equal(md_cells(lines[2], c, 8), 3);
  assert_string_equal(c[0], " a|b ");
  assert_string_equal(c[2], " two lines ");
  assert_int_equal(md_cells(lines[3], c, 8), 3);
  assert_string_equal(c[0], " c\\d ");
  assert_string_equal(c[2], "  ");
  free(buf);
  assert_int_equal(report_md_table(stdout, 0, hd, cells, 0, &e), PX_EINPUT);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_html_page),
      cmocka_unit_test(test_html_errors),
      cmocka_unit_test(test_html_escape),
      cmocka_unit_test(test_markdown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
