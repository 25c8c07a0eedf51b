#include "e2e.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cmocka.h>

#include "cmocka_skip.h"

char e2e_dir[4096];

int e2e_setup(void **state) {
  (void)state;
  return th_tmpdir(e2e_dir);
}

int e2e_teardown(void **state) {
  (void)state;
  th_rmtree(e2e_dir);
  return 0;
}

int e2e_pitchx(const char *args, const char *out, const char *err) {
  char cmd[8192];
  snprintf(cmd, sizeof cmd, "'%s' %s", PITCHX_EXE, args);
  return th_run2(cmd, out ? out : "/dev/null", err ? err : "/dev/null");
}

void e2e_tool_missing(const char *file, int line) {
  const char *why = "the check's tool (python3, jsonschema, junitparser, xmllint or chromium) "
                    "is missing";
  if (px_test_ci()) {
    print_error("%s:%d: %s, and PITCHX_CI=1 refuses a skipped check: install it "
                "(scripts/install-deps)\n",
                file, line, why);
    _fail(file, line);
  }
  px_test_check_skipped(file, line, why);
}

int e2e_exists(const char *path) {
  struct stat sb;
  return stat(path, &sb) == 0;
}

int e2e_schema(const char *json_path) {
  if (!th_have_python("jsonschema")) return -1;
  char cmd[8192];
  snprintf(cmd, sizeof cmd,
           "python3 -c 'import json,sys,jsonschema; s=json.load(open(sys.argv[1])); "
           "jsonschema.validators.validator_for(s)(s).validate(json.load(open(sys.argv[2])))' "
           "'%s/reports/schema/report.schema.json' '%s'",
           PITCHX_SOURCE_DIR, json_path);
  int rc = th_run(cmd, NULL);
  return rc == 0 ? 0 : 1;
}

int e2e_junit(const char *xml_path) {
  if (!th_have("xmllint")) return -1;
  char cmd[8192];
  snprintf(cmd, sizeof cmd, "xmllint --noout --schema '%s/reports/junit/jenkins-junit.xsd' '%s'",
           PITCHX_SOURCE_DIR, xml_path);
  return th_run(cmd, NULL) == 0 ? 0 : 1;
}

int e2e_json_true(const char *json_path, const char *expr) {
  if (!th_have("python3")) return -1;
  /* the expression goes through a script file: it is full of quotes */
  char script[4400];
  snprintf(script, sizeof script, "%s.check.py", json_path);
  FILE *f = fopen(script, "w");
  if (!f) return 2;
  fprintf(f,
          "import json, sys\nr = json.load(open(sys.argv[1]))\nok = (%s)\n"
          "print('check:', ok)\nsys.exit(0 if ok else 1)\n",
          expr);
  fclose(f);
  char cmd[9000];
  snprintf(cmd, sizeof cmd, "python3 '%s' '%s'", script, json_path);
  int rc = th_run(cmd, NULL);
  remove(script);
  return rc;
}

int e2e_figures(const char *args) {
  if (!th_have("python3")) return -1;
  char cmd[9000];
  snprintf(cmd, sizeof cmd, "python3 '%s' %s", E2E_FIGURES, args);
  return th_run(cmd, NULL);
}

int e2e_rendered_plots(const char *html_path) {
  if (!th_have("chromium") || !th_have("python3")) return -1;
  char dir[4096];
  if (th_tmpdir(dir)) return -1;
  char cmd[16384], dom[4200];
  snprintf(dom, sizeof dom, "%s/dom.html", dir);
  snprintf(cmd, sizeof cmd,
           "timeout 120 chromium --headless --no-sandbox --disable-gpu "
           "--disable-background-networking --disable-component-update --disable-sync "
           "--no-first-run --user-data-dir='%s/profile' --dump-dom 'file://%s' > '%s' "
           "2>/dev/null",
           dir, html_path, dom);
  /* chromium itself (not the page) can fail to start under load: up to three tries, each
     with a fresh profile; what the page shows is judged only on a DOM it dumped */
  int rc = -1;
  for (int k = 0; k < 3 && rc != 0; k++) {
    if (k) fprintf(stderr, "e2e: chromium exited with %d; trying again (%d of 3)\n", rc, k + 1);
    char rm[4300];
    snprintf(rm, sizeof rm, "rm -rf '%s/profile'", dir);
    if (k) th_run(rm, NULL);
    rc = system(cmd);
  }
  int n = -1;
  if (rc == 0) {
    /* count svg elements that contain a drawn path or polyline, in the rendered DOM */
    snprintf(cmd, sizeof cmd,
             "python3 -c 'import sys,re; d=open(sys.argv[1]).read(); "
             "s=re.findall(r\"<svg[\\s\\S]*?</svg>\", d); "
             "sys.exit(min(100, sum(1 for x in s if re.search(r\"<(path|polyline)[^>]*"
             "(d|points)=\\\"[^\\\"]{40,}\", x))))' '%s'",
             dom);
    n = th_run(cmd, NULL);
  }
  th_rmtree(dir);
  return n;
}

int e2e_models(char names[][32], int max) {
  char cmd[4400];
  snprintf(cmd, sizeof cmd, "'%s' --help", PITCHX_EXE);
  FILE *f = popen(cmd, "r");
  if (!f) return 0;
  char line[1024];
  int n = 0;
  while (fgets(line, sizeof line, f)) {
    const char *s = strstr(line, "run one model (");
    if (!s || n) continue;
    s += strlen("run one model (");
    while (*s && *s != ')' && n < max) {
      size_t k = strcspn(s, ",) ");
      if (k > 0 && k < 32 && strncmp(s, "or", k) != 0) {
        memcpy(names[n], s, k);
        names[n++][k] = '\0';
      }
      s += k;
      while (*s == ',' || *s == ' ')
        s++;
    }
  }
  pclose(f);
  return n;
}
