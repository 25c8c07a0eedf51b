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

/* one line containing every part */
static void has_parts(const char *msg, const char *const *parts, size_t n) {
  assert_null(strchr(msg, '\n'));
  for (size_t i = 0; i < n; i++)
    if (!strstr(msg, parts[i])) fail_msg("'%s' lacks '%s'", msg, parts[i]);
}

/* a column the gates need, missing from one header: the message is one line naming the file
 * at its header's line (3 after two metadata lines, 1 without), the column, the columns read
 * and what is accepted */
static void missing_gated_located(void **state) {
  (void)state;
  char lacks[80], full[80], want[160], want_ref[160], want_map[160];
  snprintf(lacks, sizeof lacks, "%s/lacks.csv", dir);
  snprintf(full, sizeof full, "%s/full.csv", dir);
  FILE *a = fopen(lacks, "w"), *b = fopen(full, "w");
  assert_non_null(a);
  assert_non_null(b);
  fprintf(a, "# vehicle: test\n# speed_kmh: 20\nt_s,theta_ddot_rad_s2,z_m\n");
  fprintf(b, "t_s,theta_ddot_rad_s2,theta_rad\n");
  for (int i = 0; i < 100; i++)
    fprintf(a, "%g,%g,%g\n", 1e-3 * i, 0.5 * i, 0.1 * i),
        fprintf(b, "%g,%g,%g\n", 1e-3 * i, 0.5 * i, 0.2 * i);
  fclose(a);
  fclose(b);
  px_err e = {0};
  cmp_table rh, th;
  double est = 0;
  unsigned char kr[CMP_MAX_COLS] = {0}, kt[CMP_MAX_COLS] = {0};
  cmp_options o;
  cmp_options_init(&o, NULL);
  assert_int_equal(cmp_read_csv_head(full, NULL, &rh, &est, &e), PX_OK);
  assert_int_equal(cmp_read_csv_head(lacks, NULL, &th, &est, &e), PX_OK);
  assert_int_equal(rh.hdr_line, 1);
  assert_int_equal(th.hdr_line, 3);
  /* the test trace lacks the default gate theta_rad */
  assert_int_equal(cmp_check_columns(&rh, &th, &o, kr, kt, &e), PX_EINPUT);
  snprintf(want, sizeof want, "the test trace %s:3 (", lacks);
  const char *test_lacks[] = {want, "'theta_rad'", "its columns: t_s, theta_ddot_rad_s2, z_m",
                              "accepted: a channel both traces have (--map theta_rad=THEIRS)"};
  has_parts(e.msg, test_lacks, 4);
  /* the reference lacks it (the traces the other way round): the reference's header line */
  assert_int_equal(cmp_check_columns(&th, &rh, &o, kr, kt, &e), PX_EINPUT);
  snprintf(want_ref, sizeof want_ref, "the reference %s:3 (", lacks);
  const char *ref_lacks[] = {want_ref, "'theta_rad'", "its columns: t_s, theta_ddot_rad_s2, z_m",
                             "accepted: "};
  has_parts(e.msg, ref_lacks, 4);
  /* a --gate on a column of neither: the file at line 1 and what it has */
  assert_int_equal(cmp_options_add_gate(&o, "theta_rad:rms=0.01", &e), PX_OK);
  o.key[0] = '*';
  assert_int_equal(cmp_check_columns(&rh, &th, &o, kr, kt, &e), PX_EINPUT);
  has_parts(e.msg, test_lacks, 4);
  /* a map naming a column the test trace does not have */
  cmp_options m;
  cmp_options_init(&m, NULL);
  assert_int_equal(cmp_options_add_map(&m, "theta_rad=pitch_rad", &e), PX_OK);
  assert_int_equal(cmp_check_columns(&rh, &th, &m, kr, kt, &e), PX_EINPUT);
  snprintf(want_map, sizeof want_map, "the test trace %s:3 has no column 'pitch_rad'", lacks);
  const char *map_lacks[] = {want_map, "map 'theta_rad=pitch_rad'",
                             "accepted (its columns): t_s, theta_ddot_rad_s2, z_m"};
  has_parts(e.msg, map_lacks, 3);
  /* a library caller that compares whole tables without the header check: the same place */
  cmp_table rf, tf;
  cmp_result r;
  assert_int_equal(cmp_read_csv(full, &rf, &e), PX_OK);
  assert_int_equal(cmp_read_csv(lacks, &tf, &e), PX_OK);
  assert_int_equal(cmp_compare(&rf, &tf, NULL, &r, &e), PX_EINPUT);
  has_parts(e.msg, test_lacks, 4);
  cmp_result_free(&r);
  cmp_table_free(&rf);
  cmp_table_free(&tf);
  cmp_table_free(&rh);
  cmp_table_free(&th);
  unlink(lacks);
  unlink(full);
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
  const struct CMUnitTest tests[] = {cmocka_unit_test(keep_matches_full),
                                     cmocka_unit_test(missing_gated_located)};
  return cmocka_run_group_tests(tests, setup, teardown);
}
