# Oracles for the MuJoCo model: the analytic model (equilibrium, simulation) through the compare
# module's default gates, the static equations of docs/model.md, energy, faults, and the
# engine child's death with its parent.
set(MJ_TEST_LIBS pitchx_mujoco pitchx_analytic pitchx_compare mujoco::mujoco m)
pitchx_test(mujoco_static SOURCES test_static.c mjref.c LIBS ${MJ_TEST_LIBS})
pitchx_test(mujoco_dynamic SOURCES test_dynamic.c mjref.c LIBS ${MJ_TEST_LIBS} pitchx_ride)
pitchx_test(mujoco_fault SOURCES test_fault.c mjref.c LIBS ${MJ_TEST_LIBS})
pitchx_test(mujoco_energy SOURCES test_energy.c mjref.c LIBS ${MJ_TEST_LIBS})
pitchx_test(mujoco_strut SOURCES test_strut.c mjref.c LIBS ${MJ_TEST_LIBS} pitchx_vehicle)
pitchx_test(mujoco_orphan SOURCES test_orphan.c LIBS pitchx_run)
add_dependencies(mujoco_orphan pitchx)
pitchx_test(mujoco_convergence SOURCES test_convergence.c mjref.c LIBS ${MJ_TEST_LIBS})
# pitchx run with the engine failing in its child: exit 3, one line naming it and the fix
if(TARGET pitchx)
  add_test(NAME mujoco_run_fault COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_fault.sh
    $<TARGET_FILE:pitchx> ${PROJECT_SOURCE_DIR})
  set_tests_properties(mujoco_run_fault PROPERTIES TIMEOUT 120)
endif()
# krc-1in at 40 km/h, whole course, at the defaults: MuJoCo passes, two runs byte-identical,
# the split statistics (docs/mujoco.md "Terrain kinks")
if(TARGET pitchx)
  add_test(NAME mujoco_envelope_case COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/envelope_case.sh
    $<TARGET_FILE:pitchx> ${PROJECT_SOURCE_DIR})
  set_tests_properties(mujoco_envelope_case PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
