/* `pitchx compare` alone: cli/cmd_compare.c and cli/args.c linked against pitchx_pages and
 * what it uses, never the pipeline (pitchx_run), so that the build fails when the compare path
 * needs run/ again (ctest cli_compare_without_run runs it against pitchx compare). */
#include "commands.h"
#include "core.h"

#include <stdio.h>

int main(int argc, char **argv) {
  px_stderr_lines();
  px_signals_install();
  px_set_invocation(argc, argv);
  if (argc < 2) {
    px_eprintf("cli_compare_only: usage: cli_compare_only compare REF.csv TEST.csv ...\n");
    return PX_EINPUT;
  }
  return cmd_compare(argc - 1, argv + 1);
}
