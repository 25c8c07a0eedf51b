# pitchx study tests: the order fit on closed-form oscillators (ODE's dWorldStep and RK4), the
# reference's self-check, and the outputs of the `pitchx study` command.
set(STUDY_SRC ${CMAKE_SOURCE_DIR}/cli/study.c)
set(STUDY_LIBS pitchx_mbd pitchx_analytic pitchx_terrain pitchx_config m)

pitchx_test(study_order SOURCES test_order.c ${STUDY_SRC} LIBS ${STUDY_LIBS})
target_include_directories(study_order PRIVATE ${CMAKE_SOURCE_DIR}/cli)

pitchx_test(study_reference SOURCES test_reference.c ${STUDY_SRC} LIBS ${STUDY_LIBS})
target_include_directories(study_reference PRIVATE ${CMAKE_SOURCE_DIR}/cli)

if(TARGET pitchx)
  pitchx_test(study_outputs SOURCES test_outputs.c LIBS pitchx_config)
  target_compile_definitions(study_outputs PRIVATE PITCHX_EXE="$<TARGET_FILE:pitchx>")
  add_dependencies(study_outputs pitchx)
endif()
