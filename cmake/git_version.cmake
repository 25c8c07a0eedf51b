# Writes OUT, a header defining PITCHX_GIT as `git describe --always --dirty --tags` of the
# source tree SRC ("unknown" outside a git tree), at every build (the pitchx_git_version
# target), and rewrites it only when the text changes, so an unchanged tree recompiles nothing.
# At configure time alone the version went stale: a commit built without re-running cmake
# reported the commit of the last configure, in every report and in the sweep's resume digest.
# usage: cmake -DSRC=<source dir> -DOUT=<header> -P git_version.cmake
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE git OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT git)
  set(git "unknown")
endif()
set(text "/* generated at build time by cmake/git_version.cmake */\n#define PITCHX_GIT \"${git}\"\n")
set(old "")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT}.tmp "${text}")
  file(RENAME ${OUT}.tmp ${OUT})
endif()
