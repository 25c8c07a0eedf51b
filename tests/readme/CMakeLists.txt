# The README's quoted figures against what the built pitchx measures (scripts/readme-check:
# pitchx paper, run, equilibrium, modes, study, the --help texts, the config keys and the
# benchmarks; about 20 s of CPU). Label `readme`: `ctest -L readme`. Skipped (77) without
# python3, except under PITCHX_CI=1, where a missing python3 is a failure. Not in the sanitizer
# build: it checks the README, not memory, and the plain build of .ci/run already runs it.
if(NOT PITCHX_SANITIZE)
  add_test(NAME readme_check
    COMMAND sh -c "command -v python3 >/dev/null || { [ \"\${PITCHX_CI:-0}\" = 1 ] && { echo 'readme_check: python3 is missing (PITCHX_CI=1)'; exit 1; }; echo 'readme_check: skipped, no python3'; exit 77; }; exec python3 \"$1\" \"$2\" --src \"$3\""
      readme-check ${PROJECT_SOURCE_DIR}/scripts/readme-check $<TARGET_FILE:pitchx> ${PROJECT_SOURCE_DIR})
  set_tests_properties(readme_check PROPERTIES LABELS readme SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
