pitchx_module(reports PUBLIC_HEADERS report.h DEPS pitchx_trace pitchx_core PkgConfig::PLPLOT m)
