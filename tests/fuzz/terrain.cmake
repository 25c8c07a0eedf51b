# libFuzzer target for the terrain csv parser: -DPITCHX_FUZZ=ON with clang; included from
# tests/fuzz/CMakeLists.txt. The parser's source is compiled into the target so that the
# fuzzer sees its coverage. Seed corpus: tests/fuzz/corpus/terrain.
if(PITCHX_FUZZ AND CMAKE_C_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_terrain_csv ${CMAKE_CURRENT_LIST_DIR}/fuzz_terrain_csv.c
    ${PROJECT_SOURCE_DIR}/terrain/csv.c)
  target_include_directories(fuzz_terrain_csv PRIVATE ${PROJECT_SOURCE_DIR}/terrain)
  target_compile_options(fuzz_terrain_csv PRIVATE -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(fuzz_terrain_csv PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_terrain_csv PRIVATE pitchx_config)
  # the seed corpus, once, as a smoke test
  add_test(NAME fuzz_terrain_csv_corpus
    COMMAND fuzz_terrain_csv -runs=0 ${CMAKE_CURRENT_LIST_DIR}/corpus/terrain)
endif()
