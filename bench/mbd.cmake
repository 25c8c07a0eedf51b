# bench_mbd: the mbd model against a bare dWorldStep loop (include from bench/CMakeLists.txt)
add_executable(bench_mbd ${CMAKE_CURRENT_LIST_DIR}/bench_mbd.c)
target_link_libraries(bench_mbd PRIVATE pitchx_mbd PkgConfig::ODE)
