pitchx_test(core_numbers SOURCES test_numbers.c LIBS pitchx_core)
# the version names the commit built (read at every build, cmake/git_version.cmake)
if(TARGET pitchx)
  add_test(NAME core_version_current
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/version_current.sh $<TARGET_FILE:pitchx>
      ${PROJECT_SOURCE_DIR})
  set_tests_properties(core_version_current PROPERTIES SKIP_RETURN_CODE 77)
endif()
