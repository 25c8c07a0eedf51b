/* Reading only the columns a comparison needs (cmp_check_columns, cmp_csv_options.keep): the
 * result is the same as with every column held, the columns not held are listed as left out,
 * and the reader's memory is for the kept columns alone. Oracle: the full read of the same
 * files (every metric equal, bit for bit) and the headers themselves. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "compare.h"

static char dir[] = "/tmp/pitchx-keep-XXXXXX";
static char refp[64], testp[64];

/* ref: t, theta_ddot, theta, ref_only; test: t, extra, theta, theta_ddot, test_only */
static void write_traces(void) {
  FILE *a = fopen(refp, "w"), *b = fopen(testp, "w");
  assert_non_null(a);
  assert_non_null(b);
  fprintf(a, "t_s,theta_ddot_rad_s2,theta_rad,ref_only_m\n");
  fprintf(b, "t_s,extra_N,theta_rad,theta_ddot_rad_s2,test_only_m\n");
  for (int i = 0; i < 4000; i++) {
    double t = 1e-3 * i, y = sin(2 * M_PI * 3 * t), th = 0.01 * cos(2 * M_PI * 1.3 * t);
    fprintf(a, "%.6f,%.12g,%.12g,%g\n", t, y, th, 5.0 * i);
    fprintf(b, "%.6f,%g,%.12g,%.12g,%g\n", t, 7.0 * i, th * 1.0001, y * 0.999, 3.0 * i);
  }
  fclose(a);
  fclose(b);
}

static void keep_matches_full(void **state) {
  (void)state;
  px_err e = {0};
  cmp_table rh, th, rf, tf, rk, tk;
  double est = 0;
  assert_int_equal(cmp_read_csv_head(refp, NULL, &rh, &est, &e), PX_OK);
  assert_true(est > 3900 && est < 4100); /* the 4000 rows, from the size and the first row */
  assert_int_equal(rh.n, 0);
  assert_int_equal(cmp_read_csv_head(testp, NULL, &th, &est, &e), PX_OK);
  assert_int_equal(th.ncol, 5);
  unsigned char kr[CMP_MAX_COLS] = {0}, kt[CMP_MAX_COLS] = {0};
  cmp_options o;
  cmp_options_init(&o, NULL);
  assert_int_equal(cmp_check_columns(&rh, &th, &o, kr, kt, &e), PX_OK);
  assert_true(kr[0] && kr[1] && kr[2] && !kr[3]);
  assert_true(kt[0] && !kt[1] && kt[2] && kt[3] && !kt[4]);
  cmp_csv_options cr = {-1, 1.0, kr, CMP_MAX_COLS}, ct = {-1, 1.0, kt, CMP_MAX_COLS};
  assert_int_equal(cmp_read_csv_opt(refp, &cr, &rk, &e), PX_OK);
  assert_int_equal(cmp_read_csv_opt(testp, &ct, &tk, &e), PX_OK);
  assert_int_equal(rk.ncol, 3);
  assert_int_equal(tk.ncol, 3);
  assert_int_equal(tk.ndropped, 2);
  assert_string_equal(tk.dropped[0], "extra_N");
  assert_int_equal(cmp_read_csv(refp, &rf, &e), PX_OK);
  assert_int_equal(cmp_read_csv(testp, &tf, &e), PX_OK);
  cmp_result a, b;
  assert_int_equal(cmp_compare(&rf, &tf, &o, &a, &e), cmp_compare(&rk, &tk, &o, &b, &e));
  assert_int_equal(a.nchan, b.nchan);
  for (size_t c = 0; c < a.nchan; c++) {
    assert_string_equal(a.chan[c].name, b.chan[c].name);
    assert_true(a.chan[c].rms_err == b.chan[c].rms_err && a.chan[c].corr == b.chan[c].corr);
    assert_true(a.chan[c].band_max_dB == b.chan[c].band_max_dB);
  }
  assert_int_equal(a.ncrit, b.ncrit);
  for (size_t i = 0; i < a.ncrit; i++)
    assert_true(a.crit[i].value == b.crit[i].value && a.crit[i].pass == b.crit[i].pass);
  assert_int_equal(a.nleft, b.nleft); /* the columns not held are still said to be left out */
  for (size_t i = 0; i < a.nleft; i++) {
    int found = 0;
    for (size_t k = 0; k < b.nleft; k++)
      found |= !strcmp(a.left[i].name, b.left[k].name) && a.left[i].side == b.left[k].side;
    assert_true(found);
  }
  /* a gated column missing from a header is refused from the headers alone */
  cmp_options g;
  cmp_options_init(&g, NULL);
  assert_int_equal(cmp_options_add_gate(&g, "ref_only_m:rms=0.01", &e), PX_OK);
  assert_int_equal(cmp_check_columns(&rh, &th, &g, kr, kt, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "'ref_only_m'"));
  assert_non_null(strstr(e.msg, testp));
  cmp_result_free(&a);
  cmp_result_free(&b);
  cmp_table *all[] = {&rh, &th, &rf, &tf, &rk, &tk};
  for (size_t i = 0; i < 6; i++)
    cmp_table_free(all[i]);
}

static int setup(void **state) {
  (void)state;
  if (!mkdtemp(dir)) return -1;
  snprintf(refp, sizeof refp, "%s/ref.csv", dir);
  snprintf(testp, sizeof testp, "%s/test.csv", dir);
  write_traces();
  return 0;
}

static int teardown(void **state) {
  (void)state;
  unlink(refp);
  unlink(testp);
  rmdir(dir);
  return 0;
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(keep_matches_full)};
  return cmocka_run_group_tests(tests, setup, teardown);
}
