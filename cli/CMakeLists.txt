# pitchx: one executable. main.c only dispatches; the commands (one cmd_NAME.c each) and the
# shared option parser are the library pitchx_cli, which is not installed: other programs use
# the modules (pitchx::pitchx), not the commands.
file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
list(REMOVE_ITEM SRC ${CMAKE_CURRENT_SOURCE_DIR}/main.c)
add_library(pitchx_cli STATIC ${SRC})
target_include_directories(pitchx_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pitchx_cli PUBLIC pitchx_sweep_mpi pitchx_sweep pitchx_study pitchx_speed pitchx_run pitchx_pages)

add_executable(pitchx main.c)
target_link_libraries(pitchx PRIVATE pitchx_cli)
# the binary at the top of the build tree, as the README runs it: build/pitchx
set_target_properties(pitchx PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
