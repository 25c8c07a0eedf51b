foreach(t json junit schema decimate plot html csv)
  pitchx_test(reports_${t} SOURCES test_${t}.c helpers.c LIBS pitchx_reports)
endforeach()
