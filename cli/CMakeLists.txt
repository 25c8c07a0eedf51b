# pitchx: one executable; main.c dispatches to cmd_*.c, args.c is the shared option parser.
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_executable(pitchx ${SRC})
target_include_directories(pitchx PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# every module library that exists (others may still be on their way)
foreach(lib pitchx_reports pitchx_compare pitchx_mbd pitchx_analytic pitchx_terrain
    pitchx_config)
  if(TARGET ${lib})
    target_link_libraries(pitchx PRIVATE ${lib})
  endif()
endforeach()
target_link_libraries(pitchx PRIVATE m)
target_compile_definitions(pitchx PRIVATE PITCHX_ODE_VERSION="${ODE_VERSION}")
# the binary at the top of the build tree, as the README runs it: build/pitchx
set_target_properties(pitchx PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# display strings are cut on purpose where they would not fit a table cell
target_compile_options(pitchx PRIVATE $<$<C_COMPILER_ID:GNU>:-Wno-format-truncation>)
