# libFuzzer target for the OpenCRG reader: -DPITCHX_FUZZ=ON with clang; included from
# tests/fuzz/CMakeLists.txt, which compiles pitchx_terrain with the fuzzer's coverage. It
# links the library through terrain.h. Seed corpus: tests/fuzz/corpus/crg (.ci/run derives the
# folder from the target name: fuzz_crg -> crg).
if(PITCHX_FUZZ AND CMAKE_C_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_crg ${CMAKE_CURRENT_LIST_DIR}/fuzz_crg.c)
  target_compile_options(fuzz_crg PRIVATE -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(fuzz_crg PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_crg PRIVATE pitchx_terrain)
  # the seed corpus, once, as a smoke test
  add_test(NAME fuzz_crg_corpus COMMAND fuzz_crg -runs=0 ${CMAKE_CURRENT_LIST_DIR}/corpus/crg)
endif()
