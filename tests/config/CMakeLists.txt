pitchx_test(config_ini SOURCES test_ini.c LIBS pitchx_config)
pitchx_test(config_presets SOURCES test_presets.c LIBS pitchx_config)
pitchx_test(config_atomic SOURCES test_atomic.c LIBS pitchx_config)
pitchx_test(config_fuzz_regress SOURCES test_fuzz_regress.c
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_ini.c LIBS pitchx_config)
pitchx_test(config_keytable SOURCES test_keytable.c LIBS pitchx_config)
pitchx_test(config_rules SOURCES test_rules.c LIBS pitchx_config)
pitchx_test(config_ranges SOURCES test_ranges.c LIBS pitchx_config)
pitchx_test(config_hydrogas SOURCES test_hydrogas.c LIBS pitchx_config)
