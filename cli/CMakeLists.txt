# pitchx: one executable. main.c only dispatches; everything else (the commands, the shared
# option parser, the run pipeline and its reports) is the library pitchx_app, which the
# benchmarks and tests link too.
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
list(REMOVE_ITEM SRC ${CMAKE_CURRENT_SOURCE_DIR}/main.c)
add_library(pitchx_app STATIC ${SRC})
target_include_directories(pitchx_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pitchx_app PUBLIC pitchx_reports pitchx_compare pitchx_mbd
  pitchx_analytic pitchx_terrain pitchx_config m)
target_compile_definitions(pitchx_app PRIVATE PITCHX_ODE_VERSION="${ODE_VERSION}")

add_executable(pitchx main.c)
target_link_libraries(pitchx PRIVATE pitchx_app)
# the binary at the top of the build tree, as the README runs it: build/pitchx
set_target_properties(pitchx PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
