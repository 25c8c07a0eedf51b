foreach(t json junit schema)
  pitchx_test(reports_${t} SOURCES test_${t}.c helpers.c LIBS pitchx_reports)
endforeach()
