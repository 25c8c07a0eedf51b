foreach(t csv time spectral tube)
  pitchx_test(compare_${t} SOURCES test_${t}.c LIBS pitchx_compare)
endforeach()
