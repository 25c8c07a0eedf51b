# Oracles for the mbd model: the analytic model (equilibrium, modes, simulation), energy,
# convergence order, hinge unwrapping, faults. Each executable runs in seconds.
set(MBD_TEST_LIBS pitchx_mbd pitchx_analytic m)
pitchx_test(mbd_static SOURCES test_static.c ref.c LIBS ${MBD_TEST_LIBS})
pitchx_test(mbd_dynamic SOURCES test_dynamic.c ref.c LIBS ${MBD_TEST_LIBS})
pitchx_test(mbd_convergence SOURCES test_convergence.c ref.c LIBS ${MBD_TEST_LIBS})
pitchx_test(mbd_energy SOURCES test_energy.c ref.c LIBS ${MBD_TEST_LIBS})
pitchx_test(mbd_payload SOURCES test_payload.c ref.c LIBS ${MBD_TEST_LIBS})
pitchx_test(mbd_strut SOURCES test_strut.c ref.c LIBS ${MBD_TEST_LIBS} pitchx_vehicle)
pitchx_test(mbd_wrap SOURCES test_wrap.c ref.c LIBS ${MBD_TEST_LIBS})
pitchx_test(mbd_fault SOURCES test_fault.c ref.c LIBS ${MBD_TEST_LIBS})
pitchx_test(mbd_vibration SOURCES test_vibration.c ref.c LIBS ${MBD_TEST_LIBS})
pitchx_test(mbd_adaptive SOURCES test_adaptive.c ref.c LIBS ${MBD_TEST_LIBS})
pitchx_test(mbd_tolerance SOURCES test_tolerance.c ref.c LIBS ${MBD_TEST_LIBS})
if(TARGET pitchx)
  add_test(NAME mbd_fixed_hash COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/fixed_hash.sh
    $<TARGET_FILE:pitchx>)
  set_tests_properties(mbd_fixed_hash PROPERTIES SKIP_RETURN_CODE 77)
endif()
if(TARGET pitchx)
  add_test(NAME mbd_worst_cases COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/worst_cases.sh
    $<TARGET_FILE:pitchx> ${PROJECT_SOURCE_DIR}/examples/krc-ride-course.ini)
  set_tests_properties(mbd_worst_cases PROPERTIES SKIP_RETURN_CODE 77 LABELS heavy)
endif()
