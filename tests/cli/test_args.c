/* The shared option parser: --set anywhere and in order, --set=, --out, command options,
 * operands after --, and the one-line complaints. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "args.h"

#include <string.h>

static const cli_option opts[] = {{"--model", "NAME", "which model"},
                                  {"--quiet", NULL, "say less"}};
static const cli_spec spec = {.name = "demo",
                              .operands = "CONFIG",
                              .summary = "demo",
                              .min_operands = 1,
                              .max_operands = 1,
                              .out_metavar = "DIR",
                              .options = opts,
                              .noptions = 2};

static void parses(void **state) {
  (void)state;
  char *argv[] = {"demo",        "--set",   "a.b=1", "paper", "--model=mbd",
                  "--set=c.d=2", "--quiet", "--out", "o"};
  cli_args a;
  px_err e = {0};
  assert_int_equal(cli_parse(&spec, 9, argv, &a, &e), PX_OK);
  assert_int_equal(a.noperands, 1);
  assert_string_equal(a.operands[0], "paper");
  assert_int_equal(a.nsets, 2);
  assert_string_equal(a.sets[0], "a.b=1");
  assert_string_equal(a.sets[1], "c.d=2");
  assert_string_equal(a.values[0], "mbd");
  assert_string_equal(a.values[1], "");
  assert_string_equal(a.out, "o");
  char *argv2[] = {"demo", "--", "--odd-name"};
  assert_int_equal(cli_parse(&spec, 3, argv2, &a, &e), PX_OK);
  assert_string_equal(a.operands[0], "--odd-name");
  char *argv3[] = {"demo", "--bad", "-h"};
  assert_int_equal(cli_parse(&spec, 3, argv3, &a, &e), PX_OK);
  assert_true(a.help);
}

static void rejects(void **state) {
  (void)state;
  cli_args a;
  px_err e = {0};
  char *u[] = {"demo", "x", "--x"};
  assert_int_equal(cli_parse(&spec, 3, u, &a, &e), PX_EINPUT);
  assert_string_equal(e.msg, "unknown option '--x'; accepted: --set section.key=value, --out "
                             "DIR, --model NAME, --quiet, -h, --help");
  char *q[] = {"demo", "x", "--quiet=1"};
  assert_int_equal(cli_parse(&spec, 3, q, &a, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "takes no value"));
  char *m[] = {"demo", "x", "--model"};
  assert_int_equal(cli_parse(&spec, 3, m, &a, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "'--model' needs a value; accepted: --model NAME"));
  char *o[] = {"demo", "x", "--out", "a", "--out=b"};
  assert_int_equal(cli_parse(&spec, 5, o, &a, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "given twice"));
  char *n[] = {"demo"};
  assert_int_equal(cli_parse(&spec, 1, n, &a, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "missing operand"));
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(parses), cmocka_unit_test(rejects)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
