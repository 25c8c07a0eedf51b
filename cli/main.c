/* pitchx: the command line. Parses the subcommand and dispatches through one table. */
#include "commands.h"
#include "config.h"
#include "core.h"
#include "models.h"

#include <stdio.h>
#include <signal.h>
#include <string.h>

typedef struct command {
  const char *name;
  int (*run)(int argc, char **argv);
  const char *summary;
} command;

/* one line per subcommand; declare cmd_NAME in commands.h and write it in cmd_NAME.c */
static const command commands[] = {
    {"terrain", cmd_terrain, "write the base excitation Y(t) on the output grid as CSV"},
    {"equilibrium", cmd_equilibrium, "static settlement under gravity, as JSON"},
    {"modes", cmd_modes, "linearized modes about the equilibrium, as JSON"},
    {"simulate", cmd_simulate,
     "run one model (%s) and write its trace as CSV"}, /* the registry's */
    {"run", cmd_run, "run every model, compare them with the reference, write every report"},
    {"compare", cmd_compare, "compare any two traces in time and frequency, with a verdict"},
    {"paper", cmd_paper, "reproduce the paper's validation (both readings, every model)"},
    {"ride", cmd_ride, "the ride-limiting speed (absorbed power at the limit) of every model"},
    {"study", cmd_study, "split the model deviation into integrator, step and model parts"},
    {"sweep", cmd_sweep, "run a sweep of cases (grid, lhs, morris) and write the envelope"},
};
static const int ncommands = (int)(sizeof commands / sizeof commands[0]);

static void usage(FILE *f) {
  fprintf(f, "usage: pitchx COMMAND [options]   (pitchx COMMAND --help for each)\n"
             "       pitchx --version | --help\n\n"
             "commands:\n");
  for (int i = 0; i < ncommands; i++) {
    char line[512], models[256] = "";
    for (size_t k = 0, n = model_count(); k < n; k++) { /* "analytic or ode", "a, b or c" */
      size_t u = strlen(models);
      snprintf(models + u, sizeof models - u, "%s%s",
               k == 0       ? ""
               : k + 1 == n ? " or "
                            : ", ",
               model_at(k)->name);
    }
    snprintf(line, sizeof line, commands[i].summary, models);
    fprintf(f, "  %-12s %s\n", commands[i].name, line);
  }
  fprintf(f, "\nexit status:\n");
  for (int s = PX_OK; s <= PX_ERUN; s++)
    fprintf(f, "  %-3d %s\n", s, px_strerror(s));
  fprintf(f, "  %-3d %s\n", 128 + 2, px_strerror(128 + 2));
}

static void command_list(char *buf, size_t n) {
  buf[0] = '\0';
  for (int i = 0; i < ncommands; i++) {
    size_t used = strlen(buf);
    snprintf(buf + used, n - used, "%s%s", i ? ", " : "", commands[i].name);
  }
}

int main(int argc, char **argv) {
  px_stderr_lines();             /* every line of stderr leaves in one write() */
  px_signals_install();          /* an interrupt removes temporaries and exits 128 + signal */
  signal(SIGXFSZ, SIG_IGN);      /* past ulimit -f a write fails with EFBIG, said as one line */
  px_set_invocation(argc, argv); /* for the manifest of every output folder */
  char list[512];
  command_list(list, sizeof list);
  if (argc < 2) {
    px_eprintf("pitchx: no command given; accepted: %s, --version, --help\n", list);
    return PX_EINPUT;
  }
  const char *name = argv[1];
  int global = !strcmp(name, "--version") || !strcmp(name, "--help") || !strcmp(name, "-h");
  if (global && argc > 2) {
    char shown[1024];
    px_eprintf("pitchx: %s takes nothing after it; read '%s'; accepted: pitchx %s\n", name,
               px_escape(argv[2], shown, sizeof shown), name);
    return PX_EINPUT;
  }
  if (strcmp(name, "--version") == 0) {
    printf("pitchx %s\n", px_version());
    return fflush(stdout) == 0 ? PX_OK : PX_ERUN;
  }
  if (strcmp(name, "--help") == 0 || strcmp(name, "-h") == 0) {
    usage(stdout);
    return fflush(stdout) == 0 ? PX_OK : PX_ERUN;
  }
  for (int i = 0; i < ncommands; i++)
    if (strcmp(name, commands[i].name) == 0) return commands[i].run(argc - 1, argv + 1);
  char shown[1024];
  px_escape(name, shown, 201);
  if (name[0] == '-')
    px_eprintf("pitchx: unknown option '%s'; accepted: --version, --help, or a command: %s\n",
               shown, list);
  else
    px_eprintf("pitchx: unknown command '%s'; accepted: %s\n", shown, list);
  return PX_EINPUT;
}
