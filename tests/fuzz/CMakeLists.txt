# libFuzzer targets: -DPITCHX_FUZZ=ON with clang. Each links its module's library through the
# public header like every other test (fuzz_ini: pitchx_config with pitchx_core; the others in
# the .cmake files below). So that libFuzzer sees the readers' coverage, this build compiles
# those libraries with the fuzzer's coverage and the sanitizers (-fsanitize=fuzzer-no-link),
# and whatever links them with the sanitizers' runtime: a build with -DPITCHX_FUZZ=ON is for
# fuzzing only (.ci/run builds it apart).
if(PITCHX_FUZZ AND CMAKE_C_COMPILER_ID MATCHES "Clang")
  foreach(lib pitchx_core pitchx_config pitchx_terrain pitchx_compare)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
      -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
  endforeach()
  add_executable(fuzz_ini fuzz_ini.c)
  target_compile_options(fuzz_ini PRIVATE -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(fuzz_ini PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_ini PRIVATE pitchx_config)
  # the seed corpus, once, as a smoke test
  add_test(NAME fuzz_ini_corpus COMMAND fuzz_ini -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/ini)
endif()

# the terrain csv parser (owned by terrain/)
include(${CMAKE_CURRENT_SOURCE_DIR}/terrain.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/trace.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/crg.cmake OPTIONAL)
