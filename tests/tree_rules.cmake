# Rules of the source tree that a compiler does not check (cmake -P, run by ctest):
#   RULE=includes  no file includes another module's internal header (a "NAME_internal.h" is
#                  included only from its own folder, by its bare name), and tests/ and bench/
#                  include no internal header at all: they use the public headers only; and
#                  their build files (tests/ and bench/ CMakeLists.txt and *.cmake, the fuzz
#                  targets' too) compile no module's source and add no module's folder to an
#                  include path: they link the module's library (pitchx_NAME);
#   RULE=dividers  section dividers are block comments, /* ---...--- name */, not // lines.
# usage: cmake -DSRC=<source dir> -DRULE=includes|dividers -P tree_rules.cmake
# Every violation is listed with its file and line text; the script fails when there is one.
if(NOT SRC OR NOT RULE)
  message(FATAL_ERROR "usage: cmake -DSRC=<source dir> -DRULE=includes|dividers -P tree_rules.cmake")
endif()

# the source folders: every top-level folder but hidden ones and build trees
file(GLOB tops RELATIVE ${SRC} ${SRC}/*)
set(files "")
foreach(top ${tops})
  if(NOT IS_DIRECTORY ${SRC}/${top} OR top MATCHES "^\\." OR EXISTS ${SRC}/${top}/CMakeCache.txt)
    continue()
  endif()
  file(GLOB_RECURSE found RELATIVE ${SRC} ${SRC}/${top}/*.c ${SRC}/${top}/*.h)
  list(APPEND files ${found})
endforeach()
list(LENGTH files nfiles)
if(nfiles LESS 100)
  message(FATAL_ERROR "tree_rules: only ${nfiles} C files under ${SRC}; is SRC the source tree?")
endif()

set(bad "")
foreach(f ${files})
  get_filename_component(dir ${f} DIRECTORY)
  if(RULE STREQUAL "includes")
    file(STRINGS ${SRC}/${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"][^\">]*_internal\\.h[\">]")
  elseif(RULE STREQUAL "dividers")
    file(STRINGS ${SRC}/${f} lines REGEX "^[ \t]*//[ \t]*----")
  else()
    message(FATAL_ERROR "tree_rules: unknown RULE ${RULE}; accepted: includes, dividers")
  endif()
  foreach(line ${lines})
    if(RULE STREQUAL "dividers")
      list(APPEND bad "${f}: a // section divider (use /* ---...--- name */): ${line}")
      continue()
    endif()
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^\">]*)[\">].*$" "\\1" inc "${line}")
    if(f MATCHES "^(tests|bench)/")
      list(APPEND bad "${f}: includes the internal header ${inc} (tests and bench use public headers only)")
    elseif(inc MATCHES "/" OR NOT EXISTS ${SRC}/${dir}/${inc})
      list(APPEND bad "${f}: includes ${inc}, another module's internal header")
    endif()
  endforeach()
endforeach()

# the build files of tests/ and bench/: a module's folder (one whose CMakeLists.txt calls
# pitchx_module) named through the source tree instead of its library
if(RULE STREQUAL "includes")
  set(modules "")
  foreach(top ${tops})
    if(EXISTS ${SRC}/${top}/CMakeLists.txt AND NOT EXISTS ${SRC}/${top}/CMakeCache.txt)
      file(STRINGS ${SRC}/${top}/CMakeLists.txt decl REGEX "^[ \t]*pitchx_module\\(")
      if(decl)
        list(APPEND modules ${top})
      endif()
    endif()
  endforeach()
  list(JOIN modules "|" alt)
  file(GLOB_RECURSE builds RELATIVE ${SRC} ${SRC}/tests/CMakeLists.txt ${SRC}/tests/*.cmake
    ${SRC}/tests/*/CMakeLists.txt ${SRC}/bench/CMakeLists.txt ${SRC}/bench/*.cmake)
  foreach(f ${builds})
    file(STRINGS ${SRC}/${f} lines
      REGEX "(PROJECT_SOURCE_DIR}|CMAKE_SOURCE_DIR}|\\.\\./\\.\\.)/(${alt})(/|[ \t)]|$)")
    foreach(line ${lines})
      string(STRIP "${line}" line)
      list(APPEND bad "${f}: builds from a module's folder (link pitchx_NAME instead): ${line}")
    endforeach()
  endforeach()
endif()

list(LENGTH bad nbad)
if(nbad GREATER 0)
  string(REPLACE ";" "\n  " text "${bad}")
  message(FATAL_ERROR "tree_rules ${RULE}: ${nbad} violation(s):\n  ${text}")
endif()
message(STATUS "tree_rules ${RULE}: ${nfiles} files, no violation")
