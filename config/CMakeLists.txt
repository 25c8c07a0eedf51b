file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(pitchx_config STATIC ${SRC})
target_include_directories(pitchx_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(pitchx_config PRIVATE
  PITCHX_VERSION="${PITCHX_VERSION}" PITCHX_GIT="${PITCHX_GIT}")
target_link_libraries(pitchx_config PUBLIC m)
