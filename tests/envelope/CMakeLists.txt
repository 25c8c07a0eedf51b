# The validation envelope's base (examples/sweep-envelope.ini): a short krc-1in case through the
# built pitchx that fails at the old 5e-5 s ODE step and passes at the envelope's own
# (docs/envelope.md).
if(TARGET pitchx)
  pitchx_test(envelope_step SOURCES test_envelope.c ${PROJECT_SOURCE_DIR}/tests/e2e/e2e.c
    ${PROJECT_SOURCE_DIR}/tests/reports/helpers.c LIBS pitchx_config m)
  target_include_directories(envelope_step PRIVATE ${PROJECT_SOURCE_DIR}/tests/reports
    ${PROJECT_SOURCE_DIR}/tests/e2e)
  target_compile_definitions(envelope_step PRIVATE PITCHX_EXE="$<TARGET_FILE:pitchx>"
    E2E_FIGURES="${PROJECT_SOURCE_DIR}/tests/e2e/figures.py")
  add_dependencies(envelope_step pitchx)
endif()
