# analytic_simulate: energy oracles, integrators against each other, grid and failures
set(INTEG_DIR ${CMAKE_CURRENT_SOURCE_DIR})
foreach(t energy agree grid hydrogas)
  pitchx_test(analytic_integ_${t} SOURCES ${INTEG_DIR}/test_${t}.c
    LIBS pitchx_analytic pitchx_terrain pitchx_config)
endforeach()
