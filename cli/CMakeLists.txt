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
