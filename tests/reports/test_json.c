/* JSON writer: exact layout of a small document, escaping and number round trips checked by
 * an independent parser (python3 json), misuse and write errors reported. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "helpers.h"
#include "report.h"

static void test_layout(void **state) {
  (void)state;
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  assert_non_null(f);
  report_json j;
  report_json_init(&j, f);
  report_json_begin_object(&j);
  report_json_kv_int(&j, "a", 1);
  report_json_key(&j, "b");
  report_json_begin_array(&j);
  report_json_bool(&j, 1);
  report_json_null(&j);
  report_json_string(&j, "x");
  report_json_end_array(&j);
  report_json_key(&j, "c");
  report_json_begin_object(&j);
  report_json_end_object(&j);
  report_json_key(&j, "d");
  report_json_begin_array(&j);
  report_json_begin_object(&j);
  report_json_kv_number(&j, "v", 0.5);
  report_json_end_object(&j);
  report_json_end_array(&j);
  report_json_end_object(&j);
  px_err e = {0, ""};
  assert_int_equal(report_json_finish(&j, &e), PX_OK);
  fclose(f);
  const char *want = "{\n"
                     "  \"a\": 1,\n"
                     "  \"b\": [\n"
                     "    true,\n"
                     "    null,\n"
                     "    \"x\"\n"
                     "  ],\n"
                     "  \"c\": {},\n"
                     "  \"d\": [\n"
                     "    {\n"
                     "      \"v\": 0.5\n"
                     "    }\n"
                     "  ]\n"
                     "}\n";
  assert_string_equal(buf, want);
  free(buf);
}

/* The document the python checker below expects, value for value. */
static int write_tricky(const char *path, long *nonfinite) {
  FILE *f = fopen(path, "wb");
  if (!f) return -1;
  report_json j;
  report_json_init(&j, f);
  report_json_begin_object(&j);
  report_json_key(&j, "strings");
  report_json_begin_array(&j);
  report_json_string(&j, "quote \" backslash \\ slash /");
  report_json_string(&j, "\x01\x1f\b\f\n\r\t|");
  report_json_string(&j, "UTF-8: \xce\xb8 \xcf\x86 \xe2\x9c\x93 \xf0\x9d\x9b\x89");
  report_json_string(&j, "bad \xff\xfe end");
  report_json_string(&j, "overlong \xc0\xaf surrogate \xed\xa0\x80.");
  report_json_string(&j, "\x7f del");
  report_json_string(&j, "truncated \xe2\x9c");
  report_json_string(&j, "");
  report_json_end_array(&j);
  report_json_key(&j, "numbers");
  report_json_begin_array(&j);
  const double v[] = {0.1,     -0.0,    1e-300, 5e-324, DBL_MAX, 123456789012345678.0,
                      1.0 / 3, -2.5e-7, 100.0};
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
    report_json_number(&j, v[i]);
  report_json_end_array(&j);
  report_json_kv_int(&j, "llong_min", LLONG_MIN);
  report_json_kv_number(&j, "n", NAN);
  report_json_kv_number(&j, "p", INFINITY);
  report_json_kv_number(&j, "m", -INFINITY);
  report_json_kv_string(&j, "k\"ey\n", "v");
  report_json_kv_string(&j, "null_string", NULL);
  report_json_kv_bool(&j, "f", 0);
  report_json_end_object(&j);
  px_err e = {0, ""};
  int rc = report_json_finish(&j, &e);
  *nonfinite = j.nonfinite;
  fclose(f);
  return rc;
}

static const char checker[] =
    "import json, math, sys\n"
    "def pairs(p):\n"
    "    keys = [k for k, _ in p]\n"
    "    assert len(keys) == len(set(keys)), keys\n"
    "    return dict(p)\n"
    "raw = open(sys.argv[1], 'rb').read()\n"
    "d = json.loads(raw.decode('utf-8', 'strict'), object_pairs_hook=pairs)\n"
    "R = '\\ufffd'\n"
    "assert d['strings'] == ['quote \" backslash \\\\ slash /',\n"
    "    '\\x01\\x1f\\b\\f\\n\\r\\t|', 'UTF-8: \\u03b8 \\u03c6 \\u2713 \\U0001d6c9',\n"
    "    'bad ' + R + R + ' end', 'overlong ' + R*2 + ' surrogate ' + R*3 + '.',\n"
    "    '\\x7f del', 'truncated ' + R*2, ''], d['strings']\n"
    "want = [0.1, -0.0, 1e-300, 5e-324, 1.7976931348623157e308, 123456789012345678.0,\n"
    "        1.0/3, -2.5e-7, 100.0]\n"
    "assert d['numbers'] == want, d['numbers']\n"
    "assert math.copysign(1, d['numbers'][1]) == -1\n"
    "assert d['llong_min'] == -2**63\n"
    "assert d['n'] is None and d['n_nonfinite'] == 'nan'\n"
    "assert d['p'] is None and d['p_nonfinite'] == 'inf'\n"
    "assert d['m'] is None and d['m_nonfinite'] == '-inf'\n"
    "assert d['k\"ey\\n'] == 'v' and d['null_string'] is None and d['f'] is False\n"
    "assert list(d) == ['strings', 'numbers', 'llong_min', 'n', 'n_nonfinite', 'p',\n"
    "    'p_nonfinite', 'm', 'm_nonfinite', 'k\"ey\\n', 'null_string', 'f'], list(d)\n"
    "assert '\\u03b8'.encode() in raw  # UTF-8 passes through, not \\u-escaped\n"
    "print('json checker: ok')\n";

static void test_python_roundtrip(void **state) {
  (void)state;
  char dir[4096], doc[4200], cmd[9000];
  assert_int_equal(th_tmpdir(dir), 0);
  snprintf(doc, sizeof doc, "%s/doc.json", dir);
  long nonfinite = 0;
  assert_int_equal(write_tricky(doc, &nonfinite), PX_OK);
  assert_int_equal(nonfinite, 3);
  if (!th_have_python("json")) {
    th_rmtree(dir);
    skip();
  }
  snprintf(cmd, sizeof cmd, "'%s'", doc);
  int rc = th_python(dir, checker, cmd, "python3 json checker");
  th_rmtree(dir);
  assert_int_equal(rc, 0);
}

static int finish_of(void (*build)(report_json *)) {
  FILE *f = fopen("/dev/null", "w");
  report_json j;
  report_json_init(&j, f);
  build(&j);
  px_err e = {0, ""};
  int rc = report_json_finish(&j, &e);
  fclose(f);
  return rc;
}

static void value_without_key(report_json *j) {
  report_json_begin_object(j);
  report_json_number(j, 1);
  report_json_end_object(j);
}
static void unbalanced(report_json *j) {
  report_json_begin_object(j);
  report_json_end_array(j);
}
static void unfinished(report_json *j) {
  report_json_begin_array(j);
  report_json_number(j, 1);
}
static void key_in_array(report_json *j) {
  report_json_begin_array(j);
  report_json_key(j, "k");
  report_json_end_array(j);
}
static void dangling_key(report_json *j) {
  report_json_begin_object(j);
  report_json_key(j, "k");
  report_json_end_object(j);
}
static void two_documents(report_json *j) {
  report_json_number(j, 1);
  report_json_number(j, 2);
}

static void test_misuse(void **state) {
  (void)state;
  assert_int_equal(finish_of(value_without_key), PX_EINPUT);
  assert_int_equal(finish_of(unbalanced), PX_EINPUT);
  assert_int_equal(finish_of(unfinished), PX_EINPUT);
  assert_int_equal(finish_of(key_in_array), PX_EINPUT);
  assert_int_equal(finish_of(dangling_key), PX_EINPUT);
  assert_int_equal(finish_of(two_documents), PX_EINPUT);
}

static void test_full_disk(void **state) {
  (void)state;
  FILE *f = fopen("/dev/full", "w");
  if (!f) skip();
  report_json j;
  report_json_init(&j, f);
  report_json_begin_object(&j);
  report_json_kv_string(&j, "k", "v");
  report_json_end_object(&j);
  px_err e = {0, ""};
  assert_int_equal(report_json_finish(&j, &e), PX_ERUN);
  assert_non_null(strstr(e.msg, "No space left"));
  fclose(f);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_layout),
      cmocka_unit_test(test_python_roundtrip),
      cmocka_unit_test(test_misuse),
      cmocka_unit_test(test_full_disk),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
