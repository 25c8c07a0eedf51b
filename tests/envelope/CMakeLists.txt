# The validation envelope (examples/sweep-envelope.ini) at the global defaults: envelope_step, a
# short krc-1in case through the built pitchx that fails at the old fixed 5e-5 s ODE step and
# passes at the defaults, its base setting no [mbd] key; envelope_all, all 60 whole-course
# cases, only with PITCHX_ENVELOPE=1 (docs/envelope.md).
if(TARGET pitchx)
  pitchx_test(envelope_step SOURCES test_envelope.c ${PROJECT_SOURCE_DIR}/tests/e2e/e2e.c
    ${PROJECT_SOURCE_DIR}/tests/reports/helpers.c LIBS pitchx_config m)
  target_include_directories(envelope_step PRIVATE ${PROJECT_SOURCE_DIR}/tests/reports
    ${PROJECT_SOURCE_DIR}/tests/e2e)
  target_compile_definitions(envelope_step PRIVATE PITCHX_EXE="$<TARGET_FILE:pitchx>"
    E2E_FIGURES="${PROJECT_SOURCE_DIR}/tests/e2e/figures.py")
  add_dependencies(envelope_step pitchx)
endif()
if(TARGET pitchx)
  add_test(NAME envelope_all COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/envelope_all.sh
    $<TARGET_FILE:pitchx> ${PROJECT_SOURCE_DIR})
  set_tests_properties(envelope_all PROPERTIES SKIP_RETURN_CODE 77 LABELS heavy TIMEOUT 1800)
endif()
