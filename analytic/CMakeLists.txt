file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(pitchx_analytic STATIC ${SRC})
target_include_directories(pitchx_analytic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pitchx_analytic PUBLIC pitchx_config pitchx_terrain
  SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::kinsol SUNDIALS::nvecserial
  SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense ${LAPACKE_LIB} m)
