file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(pitchx_reports STATIC ${SRC})
target_include_directories(pitchx_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pitchx_reports PUBLIC pitchx_config PkgConfig::PLPLOT m)
