foreach(t eval shapes csv apg envelope iso8608 corpus)
  pitchx_test(terrain_${t} SOURCES test_${t}.c LIBS pitchx_terrain)
endforeach()
