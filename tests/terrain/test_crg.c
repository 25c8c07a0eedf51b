/* The OpenCRG reader: a .crg file in each of the four data formats, written here from the
 * built-in 1.5-inch KRC course, reads back to the same profile as the csv it came from (to the
 * last bit of the format's precision: doubles for LRFI/LDFI text of the csv's own digits and
 * KDBI, floats for KRBI); the line across v is linear between long sections and held beyond
 * them; banking adds bank v; and every malformed file is refused with the file, the line (or
 * byte offset) and what is accepted. */
#include "terrain.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[64];

/* a grid of nch channels per row, written in format fmt after header text hdr */
typedef struct grid {
  size_t nu, nch;
  double *val; /* nu * nch, row-major */
} grid;

static void put_be(FILE *f, double v, int dbl) {
  unsigned char b[8];
  if (dbl) {
    uint64_t u;
    memcpy(&u, &v, 8);
    for (int i = 0; i < 8; i++)
      b[i] = (unsigned char)(u >> (56 - 8 * i));
    fwrite(b, 1, 8, f);
  } else {
    float x = (float)v;
    uint32_t u;
    memcpy(&u, &x, 4);
    for (int i = 0; i < 4; i++)
      b[i] = (unsigned char)(u >> (24 - 8 * i));
    fwrite(b, 1, 4, f);
  }
}

static void write_crg(const char *path, const char *fmt, const char *hdr, const grid *g) {
  FILE *f = fopen(path, "wb");
  assert_non_null(f);
  fprintf(f, "%s", hdr);
  fprintf(f, "$$$$$$$$10$$$$$$$$20$$$$$$$$30$$$$$$$$40$$$$$$$$50$$$$$$$$60$$$$$$$$70$$$$$$$$80\n");
  if (fmt[0] == 'L') {
    int dbl = fmt[1] == 'D';
    size_t per = dbl ? 4 : 8;
    for (size_t i = 0; i < g->nu; i++)
      for (size_t c = 0; c < g->nch; c++) {
        double v = g->val[i * g->nch + c];
        if (isnan(v))
          fprintf(f, dbl ? "%20s" : "%10s", "*missing*");
        else
          fprintf(f, dbl ? "%20.6f" : "%10.6f", v);
        if ((c + 1) % per == 0 || c + 1 == g->nch) fputc('\n', f);
      }
  } else {
    int dbl = fmt[1] == 'D';
    size_t n = g->nu * g->nch, per = dbl ? 10 : 20;
    for (size_t i = 0; i < n; i++)
      put_be(f, g->val[i], dbl);
    for (size_t i = n; i % per; i++)
      put_be(f, NAN, dbl);
  }
  fclose(f);
}

/* the KRC 1.5-inch course in the centre, +0.1 m at v = -0.5, -0.2 m at v = +0.5 */
static grid krc_grid(void) {
  const terrain_course *k = terrain_course_of(CFG_PROF_KRC_1P5IN);
  grid g = {k->n, 3, malloc(3 * k->n * sizeof(double))};
  assert_non_null(g.val);
  for (size_t i = 0; i < k->n; i++) {
    g.val[3 * i] = k->z_m[i] + 0.1;
    g.val[3 * i + 1] = k->z_m[i];
    g.val[3 * i + 2] = k->z_m[i] - 0.2;
  }
  return g;
}

static const char *krc_header(const char *fmt, int numbered, int with_fmt) {
  static char h[2048];
  snprintf(h, sizeof h,
           "$CT\nthe KRC 1.5-inch course, three long sections\n$\n"
           "* a comment line\n"
           "$ROAD_CRG                  ! road parameters\n"
           "REFERENCE_LINE_START_U   = 0.0\n"
           "REFERENCE_LINE_END_U     = 304.65\n"
           "REFERENCE_LINE_INCREMENT = 0.05   ! mandatory\n"
           "REFERENCE_LINE_START_PHI = 0.3\nREFERENCE_LINE_END_PHI = 0.3\n"
           "LONG_SECTION_V_RIGHT     = -0.5\nLONG_SECTION_V_LEFT = 0.5\n"
           "LONG_SECTION_V_INCREMENT = 0.5\n"
           "$!**********************************************************************\n"
           "$KD_Definition\n%s%s"
           "U:reference line u,m,0,0.05\n"
           "%s$!****\n",
           with_fmt ? "#:" : "", with_fmt ? fmt : "",
           numbered ? "D:long section 1,m\nD:long section 2,m\nD:long section 3,m\n"
                    : "D:long section at v = -0.5,m\nD:long section at v = 0,m\n"
                      "D:long section at v = 0.5,m\n");
  if (with_fmt) {
    char *p = strstr(h, fmt);
    memmove(p + strlen(fmt) + 1, p + strlen(fmt), strlen(p + strlen(fmt)) + 1);
    p[strlen(fmt)] = '\n';
  }
  return h;
}

static void read_line(const char *path, double v_m, double **x, double **z, size_t *n) {
  terrain_crg g;
  px_err e = {0};
  if (terrain_read_crg(path, &g, &e)) fail_msg("%s", e.msg);
  if (terrain_crg_line(&g, v_m, path, x, z, n, &e)) fail_msg("%s", e.msg);
  terrain_crg_free(&g);
}

static void terrain_crg_four_formats_reproduce_the_krc_course(void **state) {
  (void)state;
  const char *fmts[4] = {"LRFI", "LDFI", "KRBI", "KDBI"};
  grid g = krc_grid();
  double *cx, *cz;
  size_t cn;
  px_err e = {0};
  if (terrain_read_csv(PITCHX_SOURCE_DIR "/terrain/data/krc_rms_1p5in.csv", &cx, &cz, &cn, &e))
    fail_msg("%s", e.msg);
  for (int f = 0; f < 4; f++) {
    char path[128];
    snprintf(path, sizeof path, "%s/krc.%s.crg", dir, fmts[f]);
    /* KRBI without a #: line: the default */
    write_crg(path, fmts[f], krc_header(fmts[f], f % 2, f != 2), &g);
    double *x, *z;
    size_t n;
    read_line(path, 0, &x, &z, &n);
    assert_int_equal(n, cn);
    for (size_t i = 0; i < n; i++) {
      double want = fmts[f][1] == 'R' && fmts[f][2] == 'B' ? (double)(float)cz[i] : cz[i];
      if (x[i] != cx[i] || z[i] != want)
        fail_msg("%s sample %zu: (%.17g, %.17g), csv (%.17g, %.17g)", fmts[f], i, x[i], z[i], cx[i],
                 want);
    }
    free(x);
    free(z);
  }
  /* profile = crg through terrain_build equals the built-in course */
  cfg_config c;
  cfg_defaults(&c);
  c.terrain.profile = CFG_PROF_CRG;
  snprintf(c.terrain.file, sizeof c.terrain.file, "%s/krc.KDBI.crg", dir);
  terrain a, b;
  assert_int_equal(terrain_build(&c.terrain, 50, &a, &e), PX_OK);
  c.terrain.profile = CFG_PROF_KRC_1P5IN;
  assert_int_equal(terrain_build(&c.terrain, 50, &b, &e), PX_OK);
  assert_int_equal(a.n, b.n);
  assert_memory_equal(a.x, b.x, a.n * sizeof *a.x);
  assert_memory_equal(a.z, b.z, a.n * sizeof *a.z);
  assert_non_null(strstr(a.description, "KDBI"));
  terrain_free(&a);
  terrain_free(&b);
  free(cx);
  free(cz);
  free(g.val);
}

static void terrain_crg_across_v(void **state) {
  (void)state;
  grid g = krc_grid();
  char path[128];
  snprintf(path, sizeof path, "%s/v.crg", dir);
  write_crg(path, "KDBI", krc_header("KDBI", 0, 1), &g);
  const terrain_course *k = terrain_course_of(CFG_PROF_KRC_1P5IN);
  /* the sections' offsets +0.1 m (v = -0.5), 0 (v = 0), -0.2 m (v = +0.5), read at the two
   * midpoints and off them, where (1 - s) and s differ: v = -0.4 is s = 0.2 of the way from
   * -0.5 to 0, 0.8 * 0.1 = 0.08 m; v = 0.1 is s = 0.2 from 0 to 0.5, 0.2 * -0.2 = -0.04 m;
   * v = 0.45 is s = 0.9, -0.18 m (swapped weights would give 0.02, -0.16 and -0.02 m) */
  const double vs[8] = {-2, -0.25, 0.25, 0.5, 7, -0.4, 0.1, 0.45};
  const double dz[8] = {0.1, 0.05, -0.1, -0.2, -0.2, 0.08, -0.04, -0.18};
  for (int q = 0; q < 8; q++) {
    double *x, *z;
    size_t n;
    read_line(path, vs[q], &x, &z, &n);
    for (size_t i = 0; i < n; i++)
      if (fabs(z[i] - (k->z_m[i] + dz[q])) > 1e-14)
        fail_msg("v %g sample %zu: %.17g, want %.17g", vs[q], i, z[i], k->z_m[i] + dz[q]);
    free(x);
    free(z);
  }
  free(g.val);
}

static void terrain_crg_banking_and_missing(void **state) {
  (void)state;
  const char *hdr = "$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 0.5\nREFERENCE_LINE_START_U = 10\n$\n"
                    "$KD_DEFINITION\n#:LRFI\nD:reference line banking,m/m\n"
                    "D:long section at v = -1,m\nD:long section at v = 1,m\n$\n";
  double val[12] = {0.02, NAN, 1.0, 0.02, NAN, 2.0, 0.04, 0.5, 3.0, -0.01, 0.25, 4.0};
  grid g = {4, 3, val};
  char path[128];
  snprintf(path, sizeof path, "%s/b.crg", dir);
  write_crg(path, "LRFI", hdr, &g);
  /* v = 1: the left section, plus banking times v */
  double *x, *z;
  size_t n;
  read_line(path, 1, &x, &z, &n);
  assert_int_equal(n, 4);
  const double want[4] = {1.02, 2.02, 3.04, 3.99};
  for (int i = 0; i < 4; i++) {
    assert_true(fabs(x[i] - (10 + 0.5 * i)) < 1e-15);
    assert_true(fabs(z[i] - want[i]) < 1e-15);
  }
  free(x);
  free(z);
  /* v = 0 needs the missing values of the right section in rows 1 and 2 */
  terrain_crg c;
  px_err e = {0};
  assert_int_equal(terrain_read_crg(path, &c, &e), PX_OK);
  assert_int_equal(terrain_crg_line(&c, 0, path, &x, &z, &n, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "row 1 (u = 10 m) has no elevation at v = 0 m"));
  terrain_crg_free(&c);
}

/* each bad file: the message names the file and the line (or byte) and what is accepted */
#define ROAD "$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1\n$\n"
#define KD "$KD_DEFINITION\n#:LRFI\nD:long section at v = 0,m\n$\n"
#define DATA "$$$$\n       1.0\n       2.0\n"
static void terrain_crg_bad_files(void **state) {
  (void)state;
  struct {
    const char *text, *want[3];
  } cases[] = {
      {KD DATA, {"x.crg:1: REFERENCE_LINE_INCREMENT missing", "accepted: mandatory"}},
      {"$ROAD_CRG\nREFERENCE_LINE_INCREMENT = -1\n$\n" KD DATA,
       {"x.crg:2: REFERENCE_LINE_INCREMENT is not > 0"}},
      {"$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1m\n$\n" KD DATA, {"x.crg:2:", "is not a number"}},
      {ROAD "$FOO\n" KD DATA, {"x.crg:4: block '$FOO'; accepted: $CT, $ROAD_CRG"}},
      {ROAD "$KD_DEFINITION\n#:KRFI\n" DATA,
       {"x.crg:5: data format '#:KRFI'; accepted: #:LRFI, #:LDFI"}},
      {ROAD "$KD_DEFINITION\nD:long section at v = x,m\n" DATA,
       {"x.crg:5: channel", "accepted: D:long"}},
      {ROAD "$KD_DEFINITION\nD:reference line curvature,1/m\n" DATA,
       {"x.crg:5: channel 'D:reference"}},
      {ROAD "$ROAD_CRG_MODS\nREFLINE_OFFSET_Z = 1\n" KD DATA,
       {"x.crg:5: $ROAD_CRG_MODS", "not supported"}},
      {ROAD "$ROAD_CRG_OPTS\nBORDER_MODE_V = 1\n" KD DATA,
       {"x.crg:5: $ROAD_CRG_OPTS BORDER_MODE_V = 1"}},
      {"just text\n" ROAD KD DATA, {"x.crg:1: 'just text' outside any block"}},
      {ROAD KD, {"x.crg:7: no $$$$ line"}},
      {"$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1\nREFERENCE_LINE_START_S = 0.01\n$\n" KD DATA,
       {"x.crg:3: REFERENCE_LINE_START_S 0.01: the reference line has a slope"}},
      {"$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1\nREFERENCE_LINE_START_PHI = 0\n"
       "REFERENCE_LINE_END_PHI = 0.5\n$\n" KD DATA,
       {"x.crg:4: REFERENCE_LINE_END_PHI 0.5 differs", "the reference line turns"}},
      {ROAD "$KD_DEFINITION\n#:LRFI\nD:long section 1,m\n$\n" DATA,
       {"x.crg:6: channel 'long section 1' is numbered but LONG_SECTION_V_RIGHT"}},
      {ROAD KD "$$$$\n       1.0\n", {"x.crg:9: 1 rows of data; accepted: at least 2"}},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const char *t = cases[i].text;
    terrain_crg g;
    px_err e = {0};
    int rc = terrain_parse_crg_buffer("x.crg", t, strlen(t), &g, &e);
    if (rc != PX_EINPUT) fail_msg("case %zu: rc %d for:\n%s", i, rc, t);
    for (int w = 0; w < 3 && cases[i].want[w]; w++)
      if (!strstr(e.msg, cases[i].want[w]))
        fail_msg("case %zu: '%s' lacks '%s'", i, e.msg, cases[i].want[w]);
    assert_null(strchr(e.msg, '\n'));
  }
  /* the good one of them reads */
  terrain_crg g;
  px_err e = {0};
  assert_int_equal(terrain_parse_crg_buffer("x.crg", ROAD KD DATA, strlen(ROAD KD DATA), &g, &e),
                   PX_OK);
  assert_true(g.nu == 2 && g.nv == 1 && g.z[1] == 2.0 && g.u[1] == 1.0);
  terrain_crg_free(&g);
}

static void terrain_crg_bad_data(void **state) {
  (void)state;
  const char *head = "$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 1\nREFERENCE_LINE_END_U = 2\n$\n"
                     "$KD_DEFINITION\n#:%s\nD:long section at v = 0,m\n"
                     "D:reference line phi,rad\n$\n$$$$\n";
  char buf[4096];
  terrain_crg g;
  px_err e = {0};
  /* text: a field that is not a number, with line and column */
  snprintf(buf, sizeof buf, head, "LRFI");
  strcat(buf, "       1.0       0.0\n       1.5      abc0\n");
  assert_int_equal(terrain_parse_crg_buffer("t.crg", buf, strlen(buf), &g, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "t.crg:12:11: field '      abc0' is not a number"));
  /* text: fewer rows than START_U .. END_U */
  snprintf(buf, sizeof buf, head, "LRFI");
  strcat(buf, "       1.0       0.0\n       1.5       0.0\n");
  assert_int_equal(terrain_parse_crg_buffer("t.crg", buf, strlen(buf), &g, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "t.crg:11: 2 rows of data where START_U .. END_U give 3"));
  /* text: the heading changes: the line turns */
  snprintf(buf, sizeof buf, head, "LRFI");
  strcat(buf, "       1.0       0.0\n       1.5       0.0\n       1.2       0.1\n");
  assert_int_equal(terrain_parse_crg_buffer("t.crg", buf, strlen(buf), &g, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "t.crg:8: channel 'reference line phi' reads 0.1 at u = 2 m (row "
                                "3): the reference line turns"));
  /* binary: not a whole record, then a value in the padding, with byte offsets */
  snprintf(buf, sizeof buf, head, "KDBI");
  size_t h = strlen(buf);
  memset(buf + h, 0, 40);
  assert_int_equal(terrain_parse_crg_buffer("b.crg", buf, h + 40, &g, &e), PX_EINPUT);
  assert_non_null(strstr(e.msg, "b.crg: byte "));
  assert_non_null(strstr(e.msg, "40 bytes of binary data; accepted: whole records of 80 bytes"));
  memset(buf + h, 0, 80); /* ten zeros: 6 values of 3 rows x 2, then 4 zeros of "padding" */
  assert_int_equal(terrain_parse_crg_buffer("b.crg", buf, h + 80, &g, &e), PX_EINPUT);
  char want[80];
  snprintf(want, sizeof want, "b.crg: byte %zu: value 0 after the last row", h + 48);
  assert_non_null(strstr(e.msg, want));
}

static int setup(void **state) {
  (void)state;
  snprintf(dir, sizeof dir, "/tmp/pitchx-crg-XXXXXX");
  return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  char cmd[128];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  return system(cmd);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(terrain_crg_four_formats_reproduce_the_krc_course),
      cmocka_unit_test(terrain_crg_across_v),
      cmocka_unit_test(terrain_crg_banking_and_missing),
      cmocka_unit_test(terrain_crg_bad_files),
      cmocka_unit_test(terrain_crg_bad_data),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
