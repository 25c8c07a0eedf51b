pitchx_test(core_numbers SOURCES test_numbers.c LIBS pitchx_core)
