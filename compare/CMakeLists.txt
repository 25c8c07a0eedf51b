file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(pitchx_compare STATIC ${SRC})
target_include_directories(pitchx_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pitchx_compare PUBLIC pitchx_config PkgConfig::FFTW m)
