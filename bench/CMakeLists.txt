# Benchmarks: `cmake --build <dir> --target bench` builds every benchmark and runs each in turn.
# Add a benchmark with one line: pitchx_bench(<name> SOURCES <file.c> LIBS <libraries>).
function(pitchx_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${B_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/bench_stats.c)
  target_link_libraries(${name} PRIVATE ${B_LIBS})
  set_property(GLOBAL APPEND PROPERTY PITCHX_BENCHES ${name})
  set_property(GLOBAL PROPERTY PITCHX_BENCH_ARGS_${name} "${B_ARGS}")
endfunction()

pitchx_bench(bench_analytic SOURCES bench_analytic.c LIBS pitchx_analytic pitchx_terrain pitchx_config)
pitchx_bench(bench_terrain SOURCES bench_terrain.c LIBS pitchx_terrain pitchx_config)
pitchx_bench(bench_mbd SOURCES bench_mbd.c LIBS pitchx_mbd PkgConfig::ODE)
pitchx_bench(bench_mujoco SOURCES bench_mujoco.c LIBS pitchx_mujoco mujoco::mujoco)
if(TARGET pitchx_run)
  # the paper pipeline: the pitchx binary end to end, and its stages through pitchx_run
  pitchx_bench(bench_paper SOURCES bench_paper.c LIBS pitchx_run ARGS $<TARGET_FILE:pitchx> 5)
  add_dependencies(bench_paper pitchx)
  # pitchx sweep: --jobs efficiency, per-case overhead, Slurm and MPI against --jobs
  pitchx_bench(bench_sweep SOURCES bench_sweep.c LIBS pitchx_run ARGS $<TARGET_FILE:pitchx> 3)
  add_dependencies(bench_sweep pitchx)
endif()

get_property(benches GLOBAL PROPERTY PITCHX_BENCHES)
set(commands "")
foreach(b ${benches})
  get_property(args GLOBAL PROPERTY PITCHX_BENCH_ARGS_${b})
  list(APPEND commands COMMAND $<TARGET_FILE:${b}> ${args})
endforeach()
add_custom_target(bench ${commands} DEPENDS ${benches} USES_TERMINAL
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR} COMMENT "running the benchmarks: ${benches}")
