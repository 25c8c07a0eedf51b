# End-to-end: the built pitchx as a user runs it, its reports checked by outside validators
# (python3-jsonschema, xmllint, headless chromium; each check skips cleanly where missing).
if(TARGET pitchx)
  foreach(t run paper compare examples ride)
    pitchx_test(e2e_${t} SOURCES test_${t}.c e2e.c ${PROJECT_SOURCE_DIR}/tests/reports/helpers.c
      LIBS pitchx_config)
    target_include_directories(e2e_${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests/reports)
    target_compile_definitions(e2e_${t} PRIVATE PITCHX_EXE="$<TARGET_FILE:pitchx>"
      E2E_FIGURES="${CMAKE_CURRENT_SOURCE_DIR}/figures.py")
    add_dependencies(e2e_${t} pitchx)
  endforeach()
  set_tests_properties(e2e_paper PROPERTIES TIMEOUT 600)
  # the ends of the physical ranges through pitchx run: refused before work or run, never exit 3
  add_test(NAME e2e_extremes COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/extremes.sh
    $<TARGET_FILE:pitchx>)
  set_tests_properties(e2e_extremes PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # issue 22's hydro-gas strut in every model: paper-hsu passes, its reports say so
  add_test(NAME e2e_hydrogas COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/hydrogas.sh
    $<TARGET_FILE:pitchx>)
  set_tests_properties(e2e_hydrogas PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
# pitchx run paper-recoil: the three engines agree at the default gates, report.json gives each
# model's peak pitch after firing, a pulse off the output grid is refused (exit 2, located)
# and with the hydro-gas strut the ODE row at the drop corner within 0.06 % of the analytic one
if(TARGET pitchx)
  add_test(NAME e2e_recoil COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/recoil.sh $<TARGET_FILE:pitchx>)
  set_tests_properties(e2e_recoil PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
# Every figure of every page legible as headless Chromium lays it out (issue 24): at least three
# tick labels per numeric axis, no two text boxes overlapping, no text cut at the figure's edge,
# the data inside the frame (tests/e2e/legible.py); skips (77) without chromium or python3.
if(TARGET pitchx)
  add_test(NAME e2e_legible
    COMMAND sh -c "command -v python3 >/dev/null 2>&1 || exit 77; exec python3 \"$@\"" sh
      ${CMAKE_CURRENT_SOURCE_DIR}/legible.py $<TARGET_FILE:pitchx>
      ${CMAKE_CURRENT_BINARY_DIR}/legible-pages)
  set_tests_properties(e2e_legible PROPERTIES SKIP_RETURN_CODE 77 LABELS "chromium;legible"
    TIMEOUT 300)
endif()
# The criteria as a reader gets them in report.md and report.html (issue 24): names in words,
# percentages, the margin column, correlation digits, the failing rows' reasons and list, the
# compare banner, PASS and FAIL sentences told apart (tests/e2e/criteria.py).
if(TARGET pitchx)
  add_test(NAME e2e_criteria
    COMMAND sh -c "command -v python3 >/dev/null 2>&1 || exit 77; exec python3 \"$@\"" sh
      ${CMAKE_CURRENT_SOURCE_DIR}/criteria.py $<TARGET_FILE:pitchx>
      ${CMAKE_CURRENT_BINARY_DIR}/criteria-pages)
  set_tests_properties(e2e_criteria PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
# report.html of a 10 s run: at most 1 MB (2.18 MB with a <polyline> per dash), and its curves
# keep the true peak and the worst difference exactly (tests/e2e/size.py)
if(TARGET pitchx)
  add_test(NAME e2e_report_size
    COMMAND sh -c "command -v python3 >/dev/null 2>&1 || exit 77; exec python3 \"$@\"" sh
      ${CMAKE_CURRENT_SOURCE_DIR}/size.py $<TARGET_FILE:pitchx>
      ${CMAKE_CURRENT_BINARY_DIR}/size-pages)
  set_tests_properties(e2e_report_size PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
