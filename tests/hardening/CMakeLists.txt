# Hardening tests: the built pitchx binary against bad input, interrupts, full disks, and for
# reproducibility and memory. Each test runs the binary (path PITCHX_EXE) in a scratch tree.
if(TARGET pitchx)
  foreach(t bad_input signals disk repro memory outputs guard plausible progress probe bigcompare)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.c)
      pitchx_test(hardening_${t} SOURCES test_${t}.c harness.c LIBS)
      target_compile_definitions(hardening_${t} PRIVATE PITCHX_EXE="$<TARGET_FILE:pitchx>")
      add_dependencies(hardening_${t} pitchx)
      # generous: under ctest -j8 on two cores a test gets a quarter of a core
      set_tests_properties(hardening_${t} PROPERTIES TIMEOUT 300)
    endif()
  endforeach()
endif()
# The settlement's cost against the tyre stiffness (a library test, no binary).
pitchx_test(hardening_settle SOURCES test_settle.c LIBS pitchx::analytic pitchx::config m)
set_tests_properties(hardening_settle PROPERTIES TIMEOUT 120)
# The noise floor of a run: the flat road passes, a scaled copy and a wrong shape fail.
pitchx_test(hardening_floor SOURCES test_floor.c LIBS pitchx_run)
set_tests_properties(hardening_floor PROPERTIES TIMEOUT 120)
# Every stderr line in one write() (strace; skipped without it).
if(TARGET pitchx)
  add_test(NAME hardening_oneline COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/oneline.sh
    $<TARGET_FILE:pitchx> ${PROJECT_SOURCE_DIR})
  set_tests_properties(hardening_oneline PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
# The output folder of pitchx sweep: links, FIFOs and devices in its place, the writer lock,
# a worst-case report that cannot be written, another command's folder.
if(TARGET pitchx)
  foreach(m links lock disk other cmdlock)
    add_test(NAME hardening_sweepfs_${m} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweepfs.sh ${m}
      $<TARGET_FILE:pitchx>)
    set_tests_properties(hardening_sweepfs_${m} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
endif()
# Refusals before work of ride, terrain, compare and --out, and ride's endings in words.
if(TARGET pitchx)
  pitchx_test(hardening_early SOURCES test_early.c harness.c LIBS)
  target_compile_definitions(hardening_early PRIVATE PITCHX_EXE="$<TARGET_FILE:pitchx>")
  add_dependencies(hardening_early pitchx)
  set_tests_properties(hardening_early PROPERTIES TIMEOUT 300)
endif()
