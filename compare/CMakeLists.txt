pitchx_module(compare DEPS pitchx_trace pitchx_config PkgConfig::FFTW m)
