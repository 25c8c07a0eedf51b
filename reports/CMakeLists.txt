pitchx_module(reports PUBLIC_HEADERS report.h DEPS pitchx_core PkgConfig::PLPLOT m)
