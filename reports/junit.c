/* JUnit XML in the dialect Jenkins reads (reports/junit/jenkins-junit.xsd): one <testsuites>
 * holding one <testsuite> per reading, one <testcase> per criterion. */
#include "report.h"
#include "report_internal.h"

#include <errno.h>
#include <string.h>

/* ---------------------------------------------------------------- escaping */

/* XML 1.0 text or attribute value: & < > " ' as entities; tab, newline and carriage return
 * as character references inside attributes (so they survive attribute normalisation);
 * other control characters and invalid UTF-8 are not representable in XML 1.0 and become
 * U+FFFD. */
static void xml_put(FILE *f, const char *s, int attr) {
  const unsigned char *p = (const unsigned char *)(s ? s : "");
  while (*p) {
    unsigned c = *p, cp;
    switch (c) {
    case '&':
      fputs("&amp;", f);
      p++;
      continue;
    case '<':
      fputs("&lt;", f);
      p++;
      continue;
    case '>':
      fputs("&gt;", f);
      p++;
      continue;
    case '"':
      fputs(attr ? "&quot;" : "\"", f);
      p++;
      continue;
    case '\'':
      fputs(attr ? "&apos;" : "'", f);
      p++;
      continue;
    case '\t':
    case '\n':
    case '\r':
      if (attr)
        fprintf(f, "&#%u;", c);
      else
        fputc((int)c, f);
      p++;
      continue;
    default:
      break;
    }
    if (c < 0x20) {
      fputs("\xEF\xBF\xBD", f);
      p++;
    } else if (c < 0x80) {
      fputc((int)c, f);
      p++;
    } else {
      int n = report_utf8_len(p, &cp);
      if (n == 0 || cp == 0xFFFE || cp == 0xFFFF) {
        fputs("\xEF\xBF\xBD", f);
        p += n ? n : 1;
      } else {
        fwrite(p, 1, (size_t)n, f);
        p += n;
      }
    }
  }
}

static void attr(FILE *f, const char *name, const char *value) {
  fprintf(f, " %s=\"", name);
  xml_put(f, value, 1);
  fputc('"', f);
}

static void attr_num(FILE *f, const char *name, double v, int deterministic) {
  if (deterministic)
    fprintf(f, " %s=\"0\"", name);
  else
    fprintf(f, " %s=\"%.6f\"", name, v);
}

/* ---------------------------------------------------------------- document */

/* "measured X UNIT against tolerance Y UNIT": the measurement with the digits it deserves
 * (%.6g), the tolerance as configured (the shortest text that reads back to it). */
static void measured_line(char *buf, size_t n, const report_case *c) {
  const char *u = c->unit ? c->unit : "";
  char tol[32];
  report_fmt_shortest(tol, c->tolerance);
  snprintf(buf, n, "measured %.6g%s%s against tolerance %s%s%s", c->measured, *u ? " " : "", u, tol,
           *u ? " " : "", u);
}

/* the body of an element: the sentence (when there is one), the numbers, the extra line */
static void body(FILE *f, const report_case *c, const char *numbers) {
  if (c->sentence && *c->sentence) {
    xml_put(f, c->sentence, 0);
    fputc('\n', f);
  }
  xml_put(f, numbers, 0);
  if (c->message && *c->message) {
    fputc('\n', f);
    xml_put(f, c->message, 0);
  }
}

static void write_case(FILE *f, const char *suite, const report_case *c, int deterministic) {
  char numbers[256];
  measured_line(numbers, sizeof numbers, c);
  const char *headline = c->sentence && *c->sentence ? c->sentence : numbers;
  fputs("    <testcase", f);
  attr(f, "classname", c->classname ? c->classname : suite);
  attr(f, "name", c->name);
  attr_num(f, "time", c->time_s, deterministic);
  fputs(">\n", f);
  if (c->error) {
    /* the reason is the whole story: there are no numbers to hold against a tolerance */
    fputs("      <error type=\"run\"", f);
    attr(f, "message", c->message && *c->message ? c->message : headline);
    fputs(">", f);
    xml_put(f, c->message && *c->message ? c->message : headline, 0);
    fputs("</error>\n", f);
  } else if (c->skipped) {
    fputs("      <skipped>", f); /* the Jenkins schema gives <skipped> text, no attributes */
    body(f, c, numbers);
    fputs("</skipped>\n", f);
  } else if (!c->passed) {
    fputs("      <failure type=\"tolerance\"", f);
    attr(f, "message", headline);
    fputs(">", f);
    body(f, c, numbers);
    fputs("</failure>\n", f);
  } else {
    fputs("      <system-out>", f);
    body(f, c, numbers);
    fputs("</system-out>\n", f);
  }
  fputs("    </testcase>\n", f);
}

/* failures, errors and skipped of one suite (an error or a skip is not also a failure) */
typedef struct junit_counts {
  size_t tests, failures, errors, skipped;
  double time_s;
} junit_counts;

static void count_case(junit_counts *k, const report_case *c) {
  k->tests++;
  if (c->error)
    k->errors++;
  else if (c->skipped)
    k->skipped++;
  else if (!c->passed)
    k->failures++;
  k->time_s += c->time_s;
}

static void count_attrs(FILE *f, const junit_counts *k, int skipped) {
  fprintf(f, " tests=\"%zu\" failures=\"%zu\" errors=\"%zu\"", k->tests, k->failures, k->errors);
  if (skipped) fprintf(f, " skipped=\"%zu\"", k->skipped);
}

static void write_suite(FILE *f, const report_suite *su, const char *stamp, int deterministic) {
  junit_counts k = {0, 0, 0, 0, 0};
  for (size_t i = 0; i < su->ncases; i++)
    count_case(&k, &su->cases[i]);
  fputs("  <testsuite", f);
  attr(f, "name", su->name);
  count_attrs(f, &k, 1);
  attr_num(f, "time", k.time_s, deterministic);
  attr(f, "timestamp", stamp);
  fputs(">\n", f);
  if (su->nprops && su->props) {
    fputs("    <properties>\n", f);
    for (size_t i = 0; i < su->nprops; i++) {
      fputs("      <property", f);
      attr(f, "name", su->props[i].key ? su->props[i].key : "");
      attr(f, "value", su->props[i].value ? su->props[i].value : "");
      fputs("/>\n", f);
    }
    fputs("    </properties>\n", f);
  }
  for (size_t i = 0; i < su->ncases; i++)
    write_case(f, su->name, &su->cases[i], deterministic);
  fputs("  </testsuite>\n", f);
}

int report_junit_write_suites(FILE *f, const char *name, const report_suite *suites, size_t nsuites,
                              time_t timestamp, int deterministic, px_err *err) {
  if (!f || !name || (!suites && nsuites))
    return px_errorf(err, PX_EINPUT, "report_junit_write_suites: missing stream, name or suites");
  junit_counts all = {0, 0, 0, 0, 0};
  for (size_t s = 0; s < nsuites; s++) {
    if (!suites[s].name || (!suites[s].cases && suites[s].ncases))
      return px_errorf(err, PX_EINPUT, "junit: suite %zu has no name or no cases array", s);
    for (size_t i = 0; i < suites[s].ncases; i++) {
      if (!suites[s].cases[i].name)
        return px_errorf(err, PX_EINPUT, "junit: suite '%s' case %zu has no name", suites[s].name,
                         i);
      count_case(&all, &suites[s].cases[i]);
    }
  }

  char stamp[32] = "1970-01-01T00:00:00";
  if (!deterministic) {
    struct tm tm;
    if (gmtime_r(&timestamp, &tm)) strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &tm);
  }

  fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites", f);
  attr(f, "name", name);
  count_attrs(f, &all, 0); /* the schema has no skipped on <testsuites> */
  attr_num(f, "time", all.time_s, deterministic);
  fputs(">\n", f);
  for (size_t s = 0; s < nsuites; s++)
    write_suite(f, &suites[s], stamp, deterministic);
  fputs("</testsuites>\n", f);
  if (fflush(f) != 0 || ferror(f))
    return px_errorf(err, PX_ERUN, "junit: write failed: %s", px_write_strerror(errno));
  return PX_OK;
}

int report_junit_write(FILE *f, const char *suite, const report_case *cases, size_t n,
                       time_t timestamp, int deterministic, px_err *err) {
  if (!suite) return px_errorf(err, PX_EINPUT, "report_junit_write: suite name is NULL");
  report_suite s = {suite, cases, n, NULL, 0};
  return report_junit_write_suites(f, suite, &s, 1, timestamp, deterministic, err);
}
