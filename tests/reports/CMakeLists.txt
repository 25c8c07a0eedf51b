foreach(t json junit schema decimate plot html csv render fmt axis)
  pitchx_test(reports_${t} SOURCES test_${t}.c helpers.c LIBS pitchx_reports)
endforeach()
# starts headless Chromium twice (about 2 s of CPU); skips when chromium is missing
set_tests_properties(reports_render PROPERTIES LABELS "chromium" TIMEOUT 240)
