pitchx_test(sweep_file SOURCES test_file.c LIBS pitchx_sweep)
pitchx_test(sweep_designs SOURCES test_designs.c LIBS pitchx_sweep)
pitchx_test(sweep_sensitivity SOURCES test_sensitivity.c LIBS pitchx_sweep)
pitchx_test(sweep_shard SOURCES test_shard.c LIBS pitchx_sweep)
pitchx_test(sweep_slurm SOURCES test_slurm.c LIBS pitchx_sweep)
pitchx_test(sweep_mutations SOURCES test_mutations.c LIBS pitchx_sweep)
pitchx_test(sweep_guard SOURCES test_guard.c LIBS pitchx_sweep)
# the real single-node cluster: skipped unless PITCHX_SLURM_TESTS=1 (root, slurm-wlm, munge)
add_test(NAME sweep_slurm_local COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/slurm_local.sh
  ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep_slurm_local PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
  RUN_SERIAL TRUE)
# pitchx sweep end to end: --jobs, a blown-up case, SIGKILL and --resume, Slurm and MPI
if(TARGET pitchx)
  foreach(m jobs blowup resume slurm mpi)
    add_test(NAME sweep_cli_${m} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli.sh ${m}
      $<TARGET_FILE:pitchx> ${PROJECT_SOURCE_DIR} ${PITCHX_HAVE_MPI})
    set_tests_properties(sweep_cli_${m} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  endforeach()
  set_tests_properties(sweep_cli_slurm sweep_cli_mpi PROPERTIES RUN_SERIAL TRUE)
  # the guard, the resume digest and the early refusals (sweep_guard.sh)
  foreach(m guard digest refuse)
    add_test(NAME sweep_guard_${m} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweep_guard.sh ${m}
      $<TARGET_FILE:pitchx>)
    set_tests_properties(sweep_guard_${m} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  endforeach()
  if(PITCHX_SANITIZE)
    # Open MPI's own libraries leak at MPI_Finalize (libmpi, libopen-pal and their plug-ins);
    # LeakSanitizer is switched off for the mpirun'd ranks only, every other check stays
    set_tests_properties(sweep_cli_mpi PROPERTIES ENVIRONMENT "PITCHX_MPI_NO_LEAK_CHECK=1")
  endif()
endif()
# sweep.html escapes the level texts of the user's sweep file
if(TARGET pitchx)
  add_test(NAME sweep_html_escape COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweep_html.sh
    $<TARGET_FILE:pitchx>)
  set_tests_properties(sweep_html_escape PROPERTIES TIMEOUT 300)
endif()
# sweep.html's figures: colour bars, failing cells hatched, ride verdicts drawn, categories,
# links, the SRC table, Morris rows sorted and rounded, tick numbers (about 10 s)
if(TARGET pitchx)
  add_test(NAME sweep_html_figures COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweep_html_figures.sh
    $<TARGET_FILE:pitchx>)
  set_tests_properties(sweep_html_figures PROPERTIES TIMEOUT 300)
endif()
# sweep per pair: the engine pair's columns, the per-model stats, the heat maps per pair
if(TARGET pitchx)
  add_test(NAME sweep_pairs COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweep_pairs.sh
    $<TARGET_FILE:pitchx>)
  set_tests_properties(sweep_pairs PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
