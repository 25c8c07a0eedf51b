# libFuzzer target for the terrain csv parser: -DPITCHX_FUZZ=ON with clang; included from
# tests/fuzz/CMakeLists.txt, which compiles pitchx_terrain with the fuzzer's coverage. It
# links the library through terrain.h. Seed corpus: tests/fuzz/corpus/terrain.
if(PITCHX_FUZZ AND CMAKE_C_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_terrain_csv ${CMAKE_CURRENT_LIST_DIR}/fuzz_terrain_csv.c)
  target_compile_options(fuzz_terrain_csv PRIVATE -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(fuzz_terrain_csv PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_terrain_csv PRIVATE pitchx_terrain)
  # the seed corpus, once, as a smoke test
  add_test(NAME fuzz_terrain_csv_corpus
    COMMAND fuzz_terrain_csv -runs=0 ${CMAKE_CURRENT_LIST_DIR}/corpus/terrain)
endif()
