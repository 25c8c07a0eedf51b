/* pitchx CLI: the option parser every subcommand shares, and the helpers that print.
 *
 * A subcommand is `int cmd_NAME(int argc, char **argv)` (argv[0] is the subcommand's name)
 * that describes itself with a cli_spec, calls cli_parse, and returns an enum px_status that
 * becomes the exit status. Shared options, accepted anywhere after the subcommand:
 *   --set section.key=value   (also --set=section.key=value; repeatable, applied in order)
 *   --out FILE|DIR            (when the spec accepts it)
 *   --allow-long              (when the spec accepts it: past the cost guard)
 *   -h, --help
 * Errors are one line on stderr: usage errors as "pitchx CMD: ...", everything else as
 * "pitchx: ...".
 */
#ifndef PITCHX_CLI_ARGS_H
#define PITCHX_CLI_ARGS_H

#include "config.h"

#include <stdio.h>

#define CLI_MAX_OPERANDS 16
#define CLI_MAX_SETS 256
#define CLI_MAX_OPTIONS 24

/* A subcommand's own option, beyond the shared ones. */
typedef struct cli_option {
  const char *name;    /* long form with dashes, "--model" */
  const char *metavar; /* "NAME" when it takes a value, NULL for a flag */
  const char *help;    /* one line */
} cli_option;

typedef struct cli_spec {
  const char *name;     /* "terrain" */
  const char *operands; /* operands in the usage line, "CONFIG" */
  const char *summary;  /* one line: what the command does */
  int min_operands, max_operands;
  const char *operand_limit; /* what max_operands means, for a list ("the reference and at most 15
                                tests"); NULL: said as a count */
  const char *out_metavar;   /* "FILE" or "DIR" when --out is accepted, NULL when not */
  const char *out_help;      /* one line for --out */
  const cli_option *options; /* may be NULL */
  int noptions;              /* <= CLI_MAX_OPTIONS */
  const char *repeatable;    /* the options that may be given more than once, space-separated
                                ("--map --scale"; the command reads argv for them); any other
                                option given twice is a usage error, as --out is */
  const char *details;       /* further help paragraphs, may be NULL */
  int allow_long;            /* 1: accepts --allow-long (past the cost guard, run/guard.c) */
  const char *verifies;      /* what status 1 means for this command ("paper-knm fails a
                                criterion"); NULL for a command that verifies nothing. The
                                meanings themselves are px_strerror's. */
} cli_spec;

typedef struct cli_args {
  const char *operands[CLI_MAX_OPERANDS];
  int noperands;
  const char *sets[CLI_MAX_SETS]; /* "section.key=value", in the order given */
  int nsets;
  const char *out;                     /* --out, NULL when absent */
  int help;                            /* -h or --help was given */
  int allow_long;                      /* --allow-long was given */
  const char *values[CLI_MAX_OPTIONS]; /* per spec option: its value, "" for a flag that was
                                          given, NULL when absent */
} cli_args;

/* Parses argv[1..argc). PX_OK (also when help was asked for: check a->help first), or
 * PX_EINPUT with a one-line err.msg such as "unknown option '--x'; accepted: ...". */
int cli_parse(const cli_spec *spec, int argc, char **argv, cli_args *a, px_err *err);

/* A command's first step: parses argv; prints the help (exit 0) or a usage error (exit 2).
 * Returns -1 when the command should go on, else the exit status to return. */
int cli_start(const cli_spec *spec, int argc, char **argv, cli_args *a);

/* The subcommand's help: usage line, summary, options and exit statuses. */
void cli_usage(const cli_spec *spec, FILE *f);

/* Prints "pitchx: MSG" as one line on stderr; returns e->code (PX_ERUN when e is NULL or
 * has no code). */
int cli_fail(const px_err *e);

/* Prints "pitchx CMD: MSG (see 'pitchx CMD --help')" as one line on stderr; returns
 * PX_EINPUT. */
int cli_usage_fail(const cli_spec *spec, const px_err *e);

/* Loads the config named by operand a->operands[i] with a's --set overrides, and prints its
 * warnings on stderr as "pitchx: note: ..." lines. On failure prints the error (cli_fail)
 * and returns its status. */
int cli_load_config(const cli_args *a, int i, cfg_config *c);

/* The files a config run reads, as px_out_check's inputs: the config operand i and the
 * terrain file of profile = csv or crg. Returns their number (at most 2). */
int cli_config_inputs(const cli_args *a, int i, const cfg_config *c, const char **in);

/* px_out_check of path before any work; on a refusal prints it as a usage error and returns
 * PX_EINPUT, else PX_OK. NULL or "-" (stdout) passes. */
int cli_check_out(const cli_spec *spec, const char *path, int is_dir, const char *const *inputs,
                  int ninputs);

/* path escaped for printing (px_escape) in a static buffer: one call per printf */
const char *cli_show(const char *path);

/* After a run that could not complete (err holds the cause): writes the failure report
 * (run_write_failure) into px_outdir_failure_path(dir), so that an earlier complete output is
 * kept, and appends where it went to err's message: the cause first, then "; the failure is
 * reported in DIR/". */
void cli_report_failure(const char *dir, const char *command, const char *name, const char *source,
                        int det, px_err *err);

/* Output to stdout (path NULL or "-") or atomically to a file through px_out. */
typedef struct cli_out {
  FILE *f; /* write here */
  int atomic;
  px_out o;
} cli_out;
int cli_out_open(cli_out *o, const char *path, px_err *err);
int cli_out_commit(cli_out *o, px_err *err); /* PX_ERUN when any write failed */
void cli_out_abort(cli_out *o);

#endif
