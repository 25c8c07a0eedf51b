file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(pitchx_mbd STATIC ${SRC})
target_include_directories(pitchx_mbd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pitchx_mbd PUBLIC pitchx_config pitchx_terrain PkgConfig::ODE m)
