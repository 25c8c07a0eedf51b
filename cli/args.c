/* The shared option parser and printing helpers of the pitchx subcommands. */
#include "args.h"
#include "pages.h"
#include "terrain.h"

#include <errno.h>
#include <string.h>

/* "--set section.key=value, --out FILE, --model NAME, -h, --help" */
static void accepted_options(const cli_spec *spec, char *buf, size_t n) {
  snprintf(buf, n, "--set section.key=value");
  size_t used = strlen(buf);
  if (spec->out_metavar && used < n)
    used += (size_t)snprintf(buf + used, n - used, ", --out %s", spec->out_metavar);
  if (spec->allow_long && used < n)
    used += (size_t)snprintf(buf + used, n - used, ", --allow-long");
  for (int i = 0; i < spec->noptions && used < n; i++)
    used += (size_t)snprintf(buf + used, n - used, ", %s%s%s", spec->options[i].name,
                             spec->options[i].metavar ? " " : "",
                             spec->options[i].metavar ? spec->options[i].metavar : "");
  if (used < n) snprintf(buf + used, n - used, ", -h, --help");
}

/* Matches "--name" or "--name=value"; *inline_value points past '=' or is NULL. */
static int match(const char *arg, const char *name, const char **inline_value) {
  size_t n = strlen(name);
  if (strncmp(arg, name, n) != 0) return 0;
  if (arg[n] == '\0') {
    *inline_value = NULL;
    return 1;
  }
  if (arg[n] == '=') {
    *inline_value = arg + n + 1;
    return 1;
  }
  return 0;
}

/* the value of an option: inline after '=' or the next argument */
static int take_value(int argc, char **argv, int *i, const char *inline_value, const char *name,
                      const char *metavar, const char **out, px_err *err) {
  if (inline_value) {
    *out = inline_value;
    return PX_OK;
  }
  if (*i + 1 >= argc)
    return px_errorf(err, PX_EINPUT, "option '%s' needs a value; accepted: %s %s", name, name,
                     metavar);
  *out = argv[++*i];
  return PX_OK;
}

/* name is one of spec->repeatable's words */
static int repeats(const cli_spec *spec, const char *name) {
  size_t n = strlen(name);
  for (const char *p = spec->repeatable; p && (p = strstr(p, name)); p += n)
    if ((p == spec->repeatable || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
  return 0;
}

int cli_parse(const cli_spec *spec, int argc, char **argv, cli_args *a, px_err *err) {
  memset(a, 0, sizeof *a);
  char acc[768];
  accepted_options(spec, acc, sizeof acc);
  /* help wins over every other complaint */
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--") == 0) break;
    if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
      a->help = 1;
      return PX_OK;
    }
  }
  int only_operands = 0;
  for (int i = 1; i < argc; i++) {
    const char *arg = argv[i], *iv = NULL;
    if (only_operands || arg[0] != '-' || strcmp(arg, "-") == 0) {
      int max = spec->max_operands < CLI_MAX_OPERANDS ? spec->max_operands : CLI_MAX_OPERANDS;
      char lim[160] = "";
      if (max > 1)
        snprintf(lim, sizeof lim, ", beyond the limit of %d operands%s%s%s", max,
                 spec->operand_limit ? " (" : "", spec->operand_limit ? spec->operand_limit : "",
                 spec->operand_limit ? ")" : "");
      if (a->noperands >= max)
        return px_errorf(err, PX_EINPUT, "unexpected operand '%.200s'%s; accepted: %s%s%s", arg,
                         lim, spec->operands && spec->operands[0] ? spec->operands : "no operands",
                         spec->operands && spec->operands[0] ? " and options " : ", options ", acc);
      a->operands[a->noperands++] = arg;
      continue;
    }
    if (strcmp(arg, "--") == 0) {
      only_operands = 1;
      continue;
    }
    if (match(arg, "--set", &iv)) {
      const char *v = NULL;
      if (take_value(argc, argv, &i, iv, "--set", "section.key=value", &v, err)) return PX_EINPUT;
      if (a->nsets >= CLI_MAX_SETS)
        return px_errorf(err, PX_EINPUT, "more than %d --set options; accepted: at most %d",
                         CLI_MAX_SETS, CLI_MAX_SETS);
      a->sets[a->nsets++] = v;
      continue;
    }
    if (spec->out_metavar && match(arg, "--out", &iv)) {
      if (a->out)
        return px_errorf(err, PX_EINPUT, "option '--out' given twice; accepted: one --out %s",
                         spec->out_metavar);
      if (take_value(argc, argv, &i, iv, "--out", spec->out_metavar, &a->out, err))
        return PX_EINPUT;
      if (!a->out[0])
        return px_errorf(err, PX_EINPUT, "option '--out' has an empty value; accepted: --out %s",
                         spec->out_metavar);
      continue;
    }
    if (spec->allow_long && strcmp(arg, "--allow-long") == 0) {
      a->allow_long = 1;
      continue;
    }
    int found = 0;
    for (int j = 0; j < spec->noptions && j < CLI_MAX_OPTIONS; j++) {
      const cli_option *o = &spec->options[j];
      if (!match(arg, o->name, &iv)) continue;
      found = 1;
      if (a->values[j] && !repeats(spec, o->name))
        return px_errorf(err, PX_EINPUT, "option '%s' given twice; accepted: one %s%s%s", o->name,
                         o->name, o->metavar ? " " : "", o->metavar ? o->metavar : "");
      if (!o->metavar) {
        if (iv)
          return px_errorf(err, PX_EINPUT, "option '%s' takes no value; read '%.200s'", o->name,
                           arg);
        a->values[j] = "";
      } else if (take_value(argc, argv, &i, iv, o->name, o->metavar, &a->values[j], err)) {
        return PX_EINPUT;
      }
      break;
    }
    if (!found) return px_errorf(err, PX_EINPUT, "unknown option '%.200s'; accepted: %s", arg, acc);
  }
  if (a->noperands < spec->min_operands)
    return px_errorf(err, PX_EINPUT, "missing operand; accepted: pitchx %s %s [options]",
                     spec->name, spec->operands ? spec->operands : "");
  return PX_OK;
}

void cli_usage(const cli_spec *spec, FILE *f) {
  fprintf(f, "usage: pitchx %s%s%s [--set section.key=value]...", spec->name,
          spec->operands && spec->operands[0] ? " " : "", spec->operands ? spec->operands : "");
  if (spec->out_metavar) fprintf(f, " [--out %s]", spec->out_metavar);
  for (int i = 0; i < spec->noptions; i++)
    fprintf(f, " [%s%s%s]", spec->options[i].name, spec->options[i].metavar ? " " : "",
            spec->options[i].metavar ? spec->options[i].metavar : "");
  fprintf(f, "\n\n%s\n", spec->summary ? spec->summary : "");
  if (spec->details) fprintf(f, "\n%s", spec->details);
  fprintf(f, "\noptions:\n");
  fprintf(f, "  %-28s %s\n", "--set section.key=value",
          "override one config key after the config is read (repeatable, in order)");
  if (spec->out_metavar) {
    char o[64];
    snprintf(o, sizeof o, "--out %s", spec->out_metavar);
    fprintf(f, "  %-28s %s\n", o, spec->out_help ? spec->out_help : "write here atomically");
  }
  if (spec->allow_long)
    fprintf(f, "  %-28s %s\n", "--allow-long",
            "run even when the estimated steps, memory or output exceed the cost guard's limits");
  for (int i = 0; i < spec->noptions; i++) {
    char o[96];
    snprintf(o, sizeof o, "%s%s%s", spec->options[i].name, spec->options[i].metavar ? " " : "",
             spec->options[i].metavar ? spec->options[i].metavar : "");
    fprintf(f, "  %-28s %s\n", o, spec->options[i].help);
  }
  fprintf(f, "  %-28s %s\n", "-h, --help", "print this help and exit");
  fprintf(f, "\nexit status:\n");
  for (int s = PX_OK; s <= PX_ERUN; s++) {
    if (s == PX_FAIL && !spec->verifies) continue;
    fprintf(f, "  %-3d %s%s%s\n", s, px_strerror(s), s == PX_FAIL ? ": " : "",
            s == PX_FAIL ? spec->verifies : "");
  }
  fprintf(f, "  %-3d %s\n", 128 + 2, px_strerror(128 + 2));
}

/* one line: newlines in a message would split it; the names of temporary folders are shown
   as the final paths, and control bytes of file names escaped */
static void print_line(const char *prefix, const char *msg, const char *suffix) {
  static char plain[8192], shown[4 * 8192];
  px_outdir_unmask(msg, plain, sizeof plain);
  for (char *p = plain; *p; p++)
    if (*p == '\n' || *p == '\r') *p = ' ';
  px_escape(plain, shown, sizeof shown);
  px_eprintf("%s%s%s\n", prefix, shown, suffix); /* one write: lines of ranks never mix */
}

const char *cli_show(const char *path) {
  static char buf[4 * 4096 + 1];
  return px_escape(path, buf, sizeof buf);
}

int cli_config_inputs(const cli_args *a, int i, const cfg_config *c, const char **in) {
  int n = 0;
  if (i >= 0 && i < a->noperands) in[n++] = a->operands[i];
  if ((c->terrain.profile == CFG_PROF_CSV || c->terrain.profile == CFG_PROF_CRG) &&
      c->terrain.file[0])
    in[n++] = c->terrain.file;
  return n;
}

int cli_check_out(const cli_spec *spec, const char *path, int is_dir, const char *const *inputs,
                  int ninputs) {
  px_err err = {0};
  if (!path || !strcmp(path, "-")) return PX_OK;
  if (px_out_check(path, is_dir, inputs, ninputs, &err)) return cli_usage_fail(spec, &err);
  /* one writer at a time into an output folder (docs/hardening.md) */
  if (is_dir && px_outdir_lock(path, &err)) return cli_usage_fail(spec, &err);
  return PX_OK;
}

int cli_fail(const px_err *e) {
  print_line("pitchx: ", e && e->msg[0] ? e->msg : "failed", "");
  return e && e->code ? e->code : PX_ERUN;
}

int cli_usage_fail(const cli_spec *spec, const px_err *e) {
  char prefix[160], suffix[160];
  snprintf(prefix, sizeof prefix, "pitchx %s: ", spec->name);
  snprintf(suffix, sizeof suffix, " (see 'pitchx %s --help')", spec->name);
  print_line(prefix, e && e->msg[0] ? e->msg : "bad usage", suffix);
  return PX_EINPUT;
}

int cli_load_config(const cli_args *a, int i, cfg_config *c) {
  px_err err = {0};
  const char *arg = i >= 0 && i < a->noperands ? a->operands[i] : NULL;
  int rc = cfg_load(arg, a->sets, a->nsets, c, &err);
  if (!rc) rc = terrain_resolve_run(c, &err); /* the whole course when no run length was given */
  if (rc) return cli_fail(&err);
  for (int w = 0; w < c->nwarnings; w++)
    print_line("pitchx: note: ", c->warnings[w], "");
  return PX_OK;
}

/* ---------------------------------------------------------------- output */

int cli_out_open(cli_out *o, const char *path, px_err *err) {
  memset(o, 0, sizeof *o);
  if (!path || strcmp(path, "-") == 0) {
    o->f = stdout;
    return PX_OK;
  }
  int rc = px_out_open(&o->o, path, err);
  if (rc) return rc;
  o->atomic = 1;
  o->f = o->o.f;
  return PX_OK;
}

int cli_out_commit(cli_out *o, px_err *err) {
  if (o->atomic) {
    o->f = NULL;
    return px_out_commit(&o->o, err);
  }
  errno = 0;
  if (fflush(stdout) != 0 || ferror(stdout))
    return px_errorf(err, PX_ERUN, "stdout: cannot write: %s",
                     errno ? px_write_strerror(errno) : "write error");
  return PX_OK;
}

void cli_out_abort(cli_out *o) {
  if (o->atomic) px_out_abort(&o->o);
  o->f = NULL;
}

int cli_start(const cli_spec *spec, int argc, char **argv, cli_args *a) {
  px_err err = {0};
  if (cli_parse(spec, argc, argv, a, &err)) return cli_usage_fail(spec, &err);
  if (a->help) {
    cli_usage(spec, stdout);
    return fflush(stdout) == 0 ? PX_OK : PX_ERUN;
  }
  return -1;
}

/* ---------------------------------------------------------------- a run that failed */

void cli_report_failure(const char *dir, const char *command, const char *name, const char *source,
                        int det, px_err *err) {
  char fdir[4096];
  static char cause[sizeof err->msg];
  px_err werr = {0};
  px_outdir od;
  snprintf(cause, sizeof cause, "%s", err->msg);
  int rc = px_outdir_failure_path(dir, fdir, sizeof fdir, &werr);
  if (!rc) rc = px_outdir_begin(&od, fdir, &werr);
  if (!rc && (rc = run_write_failure(od.tmp, command, name, source, err, det, &werr)))
    px_outdir_abort(&od);
  if (!rc) rc = px_outdir_commit(&od, &werr);
  if (rc) {
    static char why[sizeof err->msg];
    px_outdir_unmask(werr.msg, why, sizeof why);
    px_errorf(err, err->code, "%s; the failure could not be reported: %s", cause, why);
  } else if (strcmp(fdir, dir) != 0) {
    px_errorf(err, err->code,
              "%s; the failure is reported in %s/ (the earlier output in %s/ is "
              "kept)",
              cause, fdir, dir);
  } else {
    px_errorf(err, err->code, "%s; the failure is reported in %s/", cause, fdir);
  }
}
