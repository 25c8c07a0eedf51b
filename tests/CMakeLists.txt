# Each module's tests live in tests/<module>/ with their own CMakeLists.txt.
# Helper for a cmocka test executable registered with ctest.
function(pitchx_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  # tests/cmocka_skip.c: a skip() or a check whose tool is missing makes the binary exit 77,
  # which ctest lists as skipped (SKIP_RETURN_CODE below), never as a pass
  add_executable(${name} ${T_SOURCES} ${PROJECT_SOURCE_DIR}/tests/cmocka_skip.c)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${T_LIBS} PkgConfig::CMOCKA)
  target_link_options(${name} PRIVATE
    "LINKER:--wrap=_skip" "LINKER:--wrap=_cmocka_run_group_tests")
  target_compile_definitions(${name} PRIVATE
    PITCHX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PITCHX_BINARY_DIR="${PROJECT_BINARY_DIR}"
    $<$<BOOL:${PITCHX_SANITIZE}>:PITCHX_SANITIZED=1>)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "CMOCKA_MESSAGE_OUTPUT=stdout"
    SKIP_RETURN_CODE 77)
endfunction()

file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(child ${children})
  get_filename_component(d ${child} DIRECTORY)
  add_subdirectory(${d})
endforeach()

# The tree's own rules (tests/tree_rules.cmake): no module includes another module's internal
# header, tests/ and bench/ use public headers only, section dividers are block comments, and
# no module includes or links a module above it (layers).
foreach(rule includes dividers layers)
  add_test(NAME tree_${rule}
    COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DRULE=${rule}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/tree_rules.cmake)
endforeach()

# The umbrella header cmake/pitchx.h includes every installed module header (the list
# pitchx_module() collects), and compiles on its own as a consumer includes it.
get_property(pitchx_headers GLOBAL PROPERTY PITCHX_PUBLIC_HEADERS)
list(JOIN pitchx_headers "|" pitchx_headers_joined)
add_test(NAME umbrella_header
  COMMAND ${CMAKE_COMMAND} -DUMBRELLA=${PROJECT_SOURCE_DIR}/cmake/pitchx.h
    -DHEADERS=${pitchx_headers_joined} -P ${CMAKE_CURRENT_SOURCE_DIR}/umbrella.cmake)
add_executable(umbrella_compile umbrella_compile.c)
target_include_directories(umbrella_compile PRIVATE ${PROJECT_BINARY_DIR}/include)
get_property(pitchx_libs GLOBAL PROPERTY PITCHX_LIBRARIES)
target_link_libraries(umbrella_compile PRIVATE ${pitchx_libs})
add_test(NAME umbrella_compile COMMAND umbrella_compile)
