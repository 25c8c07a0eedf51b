# The CSV trace reader's fuzzer: include() from tests/fuzz/CMakeLists.txt (built only with
# -DPITCHX_FUZZ=ON and clang), which compiles pitchx_compare with the fuzzer's coverage. It
# links the library through compare.h. Seed corpus: tests/fuzz/corpus/trace.
if(PITCHX_FUZZ AND CMAKE_C_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_trace_csv ${CMAKE_CURRENT_LIST_DIR}/fuzz_trace_csv.c)
  target_compile_options(fuzz_trace_csv PRIVATE -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(fuzz_trace_csv PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_trace_csv PRIVATE pitchx_compare)
  add_test(NAME fuzz_trace_csv_corpus COMMAND fuzz_trace_csv -runs=0
    ${CMAKE_CURRENT_LIST_DIR}/corpus/trace)
endif()
