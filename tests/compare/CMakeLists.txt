foreach(t csv time spectral tube keep triangle)
  pitchx_test(compare_${t} SOURCES test_${t}.c LIBS pitchx_compare)
endforeach()
pitchx_test(compare_discriminate SOURCES test_discriminate.c
  LIBS pitchx_compare pitchx_analytic pitchx_mbd pitchx_terrain)
