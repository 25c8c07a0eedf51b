# The terrain csv fuzzer: include() from tests/fuzz/CMakeLists.txt (built only with
# -DPITCHX_FUZZ=ON and clang). Seed corpus: tests/fuzz/corpus/terrain.
if(PITCHX_FUZZ AND CMAKE_C_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_terrain_csv ${CMAKE_CURRENT_LIST_DIR}/fuzz_terrain_csv.c)
  target_compile_options(fuzz_terrain_csv PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_terrain_csv PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_terrain_csv PRIVATE pitchx_terrain)
endif()
